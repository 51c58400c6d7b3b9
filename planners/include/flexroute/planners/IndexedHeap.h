#ifndef FLEXROUTE_PLANNERS_INDEXEDHEAP_H
#define FLEXROUTE_PLANNERS_INDEXEDHEAP_H

#include <cstdint>
#include <limits>
#include <vector>

#include "flexroute/planners/MemoryGauge.h"

namespace flexroute
{
    /** \brief A binary min-heap of items 0..n-1 keyed by (key, item) with decrease-key: each item's
        position in the heap is stored, so an item already on the heap is found in O(1) (the paper's
        §3.6.3 "search tree maintenance"). Ties on the key are broken by the smaller item number, so
        the extraction order is deterministic. */
    class IndexedHeap
    {
    public:
        static constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();

        /** \brief True when no item is on the heap. */
        bool empty() const { return heap_.empty(); }
        /** \brief Number of items on the heap. */
        std::size_t size() const { return heap_.size(); }

        /** \brief Removes all items (keeps capacity). */
        void clear()
        {
            for (const Entry &e : heap_)
                position_[e.item] = kAbsent;
            heap_.clear();
        }

        /** \brief True when \e item is on the heap (O(1)). */
        bool contains(std::uint32_t item) const { return item < position_.size() && position_[item] != kAbsent; }

        /** \brief The key of an item on the heap (precondition: contains(item)). */
        double key(std::uint32_t item) const { return heap_[position_[item]].key; }

        /** \brief Inserts \e item or, if present, changes its key (up or down). */
        void push(std::uint32_t item, double key)
        {
            if (item >= position_.size())
                position_.resize(static_cast<std::size_t>(item) + 1 + position_.size() / 2, kAbsent);
            if (position_[item] == kAbsent)
            {
                position_[item] = static_cast<std::uint32_t>(heap_.size());
                heap_.push_back({key, item});
                siftUp(position_[item]);
                return;
            }
            const std::uint32_t at = position_[item];
            const double old = heap_[at].key;
            heap_[at].key = key;
            if (key < old)
                siftUp(at);
            else
                siftDown(at);
        }

        /** \brief The item with the least (key, item) (precondition: !empty()). */
        std::uint32_t top() const { return heap_.front().item; }
        /** \brief The key of top() (precondition: !empty()). */
        double topKey() const { return heap_.front().key; }

        /** \brief Removes and returns the top item (precondition: !empty()). */
        std::uint32_t pop()
        {
            const std::uint32_t item = heap_.front().item;
            position_[item] = kAbsent;
            const Entry last = heap_.back();
            heap_.pop_back();
            if (!heap_.empty())
            {
                heap_[0] = last;
                position_[last.item] = 0;
                siftDown(0);
            }
            return item;
        }

        /** \brief Bytes held. */
        std::size_t memoryBytes() const
        {
            return heap_.capacity() * sizeof(Entry) + position_.capacity() * sizeof(std::uint32_t);
        }

        /** \brief Adds the heap to \e gauge: at most \e incoming more entries and items below
            \e itemsAfter before the next check. */
        void addTo(MemoryGauge &gauge, std::size_t itemsAfter, std::size_t incoming) const
        {
            gauge.add(heap_, incoming);
            const std::size_t positions = itemsAfter > position_.size() ? itemsAfter + position_.size() / 2 : 0;
            gauge.add(position_.capacity(), std::max(position_.size(), positions), sizeof(std::uint32_t));
        }

    private:
        struct Entry
        {
            double key;
            std::uint32_t item;
        };

        static bool less(const Entry &a, const Entry &b)
        {
            return a.key < b.key || (a.key == b.key && a.item < b.item);
        }

        void place(std::uint32_t at, const Entry &e)
        {
            heap_[at] = e;
            position_[e.item] = at;
        }

        void siftUp(std::uint32_t at)
        {
            const Entry e = heap_[at];
            while (at > 0)
            {
                const std::uint32_t parent = (at - 1) / 2;
                if (!less(e, heap_[parent]))
                    break;
                place(at, heap_[parent]);
                at = parent;
            }
            place(at, e);
        }

        void siftDown(std::uint32_t at)
        {
            const Entry e = heap_[at];
            const std::uint32_t n = static_cast<std::uint32_t>(heap_.size());
            while (true)
            {
                std::uint32_t child = 2 * at + 1;
                if (child >= n)
                    break;
                if (child + 1 < n && less(heap_[child + 1], heap_[child]))
                    ++child;
                if (!less(heap_[child], e))
                    break;
                place(at, heap_[child]);
                at = child;
            }
            place(at, e);
        }

        std::vector<Entry> heap_;
        std::vector<std::uint32_t> position_;
    };
}  // namespace flexroute

#endif
