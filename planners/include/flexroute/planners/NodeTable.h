#ifndef FLEXROUTE_PLANNERS_NODETABLE_H
#define FLEXROUTE_PLANNERS_NODETABLE_H

#include <cstdint>
#include <limits>
#include <vector>

namespace flexroute
{
    /** \brief An open-addressing hash map from 64-bit roadmap node ids to dense 32-bit slots, so the
        lazily created nodes of V_p × V_D can be kept in plain arrays. Slots are handed out in
        creation order, so everything indexed by slot is deterministic. */
    class NodeTable
    {
    public:
        static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

        NodeTable() { rehash(1024); }

        /** \brief The slot of \e key, or kNone. */
        std::uint32_t find(std::uint64_t key) const
        {
            std::size_t i = hash(key) & mask_;
            while (true)
            {
                const Entry &e = table_[i];
                if (e.slot == kNone)
                    return kNone;
                if (e.key == key)
                    return e.slot;
                i = (i + 1) & mask_;
            }
        }

        /** \brief The slot of \e key, created as size() if absent; \e created tells which. */
        std::uint32_t insert(std::uint64_t key, bool &created)
        {
            if ((count_ + 1) * 2 > table_.size())
                rehash(table_.size() * 2);
            std::size_t i = hash(key) & mask_;
            while (true)
            {
                Entry &e = table_[i];
                if (e.slot == kNone)
                {
                    e.key = key;
                    e.slot = static_cast<std::uint32_t>(count_++);
                    created = true;
                    return e.slot;
                }
                if (e.key == key)
                {
                    created = false;
                    return e.slot;
                }
                i = (i + 1) & mask_;
            }
        }

        /** \brief Number of keys. */
        std::size_t size() const { return count_; }
        /** \brief Bytes held by the table. */
        std::size_t memoryBytes() const { return table_.capacity() * sizeof(Entry); }
        /** \brief The most the table holds while \e incoming more keys go in: a rehash keeps the old
            table alive while it fills the new one, twice as large. */
        std::size_t peakBytes(std::size_t incoming) const
        {
            std::size_t size = table_.size();
            if ((count_ + incoming) * 2 <= size)
                return table_.capacity() * sizeof(Entry);
            while ((count_ + incoming) * 2 > size)
                size *= 2;
            return (size + size / 2) * sizeof(Entry);
        }

    private:
        struct Entry
        {
            std::uint64_t key{0};
            std::uint32_t slot{kNone};
        };

        static std::uint64_t hash(std::uint64_t x)
        {
            x += 0x9e3779b97f4a7c15ULL;
            x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
            x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
            return x ^ (x >> 31);
        }

        void rehash(std::size_t capacity)
        {
            std::vector<Entry> old;
            old.swap(table_);
            table_.assign(capacity, Entry{});
            mask_ = capacity - 1;
            for (const Entry &e : old)
                if (e.slot != kNone)
                {
                    std::size_t i = hash(e.key) & mask_;
                    while (table_[i].slot != kNone)
                        i = (i + 1) & mask_;
                    table_[i] = e;
                }
        }

        std::vector<Entry> table_;
        std::size_t mask_{0};
        std::size_t count_{0};
    };
}  // namespace flexroute

#endif
