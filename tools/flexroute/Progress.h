#ifndef FLEXROUTE_TOOLS_PROGRESS_H
#define FLEXROUTE_TOOLS_PROGRESS_H

#include <chrono>
#include <string>

namespace flexroute::cli
{
    /** \brief Progress lines on stderr ("[  0.42 s] stage: detail"), silenced by --quiet. */
    class Progress
    {
    public:
        explicit Progress(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()) {}

        /** \brief Prints one progress line unless quiet. */
        void stage(const std::string &stage, const std::string &detail = "") const;

        /** \brief Prints a fraction-done line, at most every 0.5 s per stage, unless quiet. */
        void fraction(const std::string &stage, double fraction);

        double elapsed() const;

    private:
        bool quiet_;
        std::chrono::steady_clock::time_point start_;
        std::string lastStage_;
        double lastReport_{-1.0};
    };
}  // namespace flexroute::cli

#endif
