#ifndef FLEXROUTE_SCENARIOS_SRC_PARALLEL_H
#define FLEXROUTE_SCENARIOS_SRC_PARALLEL_H

// Internal: a fixed partition of [0, count) into contiguous blocks run on up to `threads` threads.
// The partition depends only on count and threads, never on timing, so results are deterministic
// whenever each index's work is independent.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace flexroute::detail
{
    template <typename Body>  // Body(std::size_t begin, std::size_t end)
    void parallelBlocks(std::size_t count, int threads, const Body &body)
    {
        const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(threads, count));
        if (workers <= 1)
        {
            if (count > 0)
                body(0, count);
            return;
        }
        std::vector<std::thread> pool;
        std::exception_ptr failure;
        std::mutex failureMutex;
        for (std::size_t w = 0; w < workers; ++w)
        {
            const std::size_t begin = count * w / workers, end = count * (w + 1) / workers;
            pool.emplace_back([&, begin, end] {
                try
                {
                    body(begin, end);
                }
                catch (...)
                {
                    std::lock_guard<std::mutex> lock(failureMutex);
                    if (!failure)
                        failure = std::current_exception();
                }
            });
        }
        for (auto &t : pool)
            t.join();
        if (failure)
            std::rethrow_exception(failure);
    }

    /** Runs job(i) for i in [0, count) on up to `threads` threads, handing out jobs one by one
        (for jobs of uneven size). The first exception (lowest job index) is rethrown. */
    template <typename Job>
    void parallelJobs(std::size_t count, int threads, const Job &job)
    {
        std::atomic<std::size_t> next{0};
        std::vector<std::exception_ptr> failures(count);
        const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(threads, count));
        auto run = [&] {
            for (std::size_t i = next++; i < count; i = next++)
            {
                try
                {
                    job(i);
                }
                catch (...)
                {
                    failures[i] = std::current_exception();
                }
            }
        };
        std::vector<std::thread> pool;
        for (std::size_t w = 1; w < workers; ++w)
            pool.emplace_back(run);
        run();
        for (auto &t : pool)
            t.join();
        for (auto &f : failures)
            if (f)
                std::rethrow_exception(f);
    }
}  // namespace flexroute::detail

#endif
