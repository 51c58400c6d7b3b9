#include "Progress.h"

#include <cstdio>

namespace flexroute::cli
{
    double Progress::elapsed() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

    void Progress::stage(const std::string &stage, const std::string &detail) const
    {
        if (quiet_)
            return;
        if (detail.empty())
            std::fprintf(stderr, "[%7.2f s] %s\n", elapsed(), stage.c_str());
        else
            std::fprintf(stderr, "[%7.2f s] %s: %s\n", elapsed(), stage.c_str(), detail.c_str());
    }

    void Progress::fraction(const std::string &stage, double fraction)
    {
        if (quiet_)
            return;
        const double now = elapsed();
        const bool newStage = stage != lastStage_;
        if (!newStage && now - lastReport_ < 0.5 && fraction < 1.0)
            return;
        lastStage_ = stage;
        lastReport_ = now;
        std::fprintf(stderr, "[%7.2f s] %s: %3.0f %%\n", now, stage.c_str(), 100.0 * fraction);
    }
}  // namespace flexroute::cli
