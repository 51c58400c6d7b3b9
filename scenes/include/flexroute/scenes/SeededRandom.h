#ifndef FLEXROUTE_SCENES_SEEDEDRANDOM_H
#define FLEXROUTE_SCENES_SEEDEDRANDOM_H

#include <cstdint>
#include <random>

namespace flexroute::scenes
{
    /** \brief A deterministic random source: std::mt19937_64 (whose output sequence the C++ standard
        fixes) with our own mapping of its bits to numbers, because the standard distributions
        (std::uniform_real_distribution and friends) may differ between standard libraries. The same
        seed gives the same sequence everywhere. */
    class SeededRandom
    {
    public:
        /** \brief Starts the sequence of \e seed. */
        explicit SeededRandom(std::uint64_t seed) : engine_(seed)
        {
        }

        /** \brief A double in [0, 1) from the top 53 bits of the next engine output. */
        double uniform01()
        {
            return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
        }

        /** \brief A double in [low, high) (low when high <= low). */
        double uniform(double low, double high)
        {
            return high > low ? low + (high - low) * uniform01() : low;
        }

        /** \brief An integer in [0, count), nearly uniform (bias below 2^-53 * count); 0 when count is 0. */
        std::uint64_t below(std::uint64_t count)
        {
            if (count == 0)
                return 0;
            const auto index = static_cast<std::uint64_t>(uniform01() * static_cast<double>(count));
            return index < count ? index : count - 1;
        }

    private:
        std::mt19937_64 engine_;
    };
}  // namespace flexroute::scenes

#endif
