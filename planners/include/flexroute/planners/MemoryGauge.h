#ifndef FLEXROUTE_PLANNERS_MEMORYGAUGE_H
#define FLEXROUTE_PLANNERS_MEMORYGAUGE_H

#include <cstddef>
#include <vector>

namespace flexroute
{
    /** \brief The heap a set of growing containers holds, and the most it can hold before the next
        check when each takes at most a known number of elements more: what the memory cap is
        compared with (issue 20, item 9).

        A std::vector that outgrows its capacity allocates a new block (at most twice what it then
        needs: libstdc++'s push_back doubles, resize takes max(2·size, n)) and copies while the old
        block (smaller than what it needs) is still alive, so a vector that needs n elements peaks
        below 3·n. Stopping when peak() passes the cap keeps the real peak under it. */
    class MemoryGauge
    {
    public:
        /** \brief \e capacity elements of \e elementBytes held, \e needed wanted before the next check. */
        void add(std::size_t capacity, std::size_t needed, std::size_t elementBytes)
        {
            held_ += capacity * elementBytes;
            peak_ += (needed <= capacity ? capacity : 3 * needed) * elementBytes;
        }

        /** \brief A vector that takes at most \e incoming elements more before the next check. */
        template <class T>
        void add(const std::vector<T> &v, std::size_t incoming)
        {
            add(v.capacity(), v.size() + incoming, sizeof(T));
        }

        /** \brief Memory that neither grows nor shrinks before the next check. */
        void addFixed(std::size_t bytes)
        {
            held_ += bytes;
            peak_ += bytes;
        }

        /** \brief A block that peaks at \e peakBytes before the next check (a hash table's rehash). */
        void addGrowing(std::size_t heldBytes, std::size_t peakBytes)
        {
            held_ += heldBytes;
            peak_ += peakBytes;
        }

        /** \brief Bytes held now. */
        std::size_t held() const { return held_; }
        /** \brief Bytes that may be held, at most, before the next check. */
        std::size_t peak() const { return peak_; }

    private:
        std::size_t held_{0};
        std::size_t peak_{0};
    };
}  // namespace flexroute

#endif
