// The roadmap memory cap (issue 20, item 9) against an independent count: this executable replaces
// the global operator new / delete to measure the live heap, so the peak of a solve that stops at the
// cap is compared with the cap itself — vectors' growth (old and new block alive together), the node
// table's rehash, the search's arrays and heaps, the caches. Its own executable so the replacement
// touches no other test.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <new>

#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/scenarios/World.h"

namespace
{
    std::atomic<bool> counting{false};
    std::atomic<long long> live{0};
    std::atomic<long long> peak{0};

    void counted(void *p, long long sign)
    {
        if (!p || !counting.load(std::memory_order_relaxed))
            return;
        const long long now = live.fetch_add(sign * static_cast<long long>(malloc_usable_size(p))) +
                              sign * static_cast<long long>(malloc_usable_size(p));
        long long seen = peak.load();
        while (now > seen && !peak.compare_exchange_weak(seen, now))
        {
        }
    }

    /** The peak of the live heap above its level at the start, while \e work runs. */
    template <class Work>
    long long peakHeapOf(Work &&work)
    {
        live = 0;
        peak = 0;
        counting = true;
        work();
        counting = false;
        return peak.load();
    }
}  // namespace

void *operator new(std::size_t size)
{
    void *p = std::malloc(size == 0 ? 1 : size);
    if (!p)
        throw std::bad_alloc();
    counted(p, +1);
    return p;
}

void operator delete(void *p) noexcept
{
    counted(p, -1);
    std::free(p);
}

void operator delete(void *p, std::size_t) noexcept { operator delete(p); }

using namespace flexroute;

TEST(RouterMemoryCap, PeakHeapOfASolveStoppedByTheCapStaysBelowIt)
{
    // Issue 20 item 9 in small: an open 1 m box on a 2 mm grid, Dijkstra without the sweep, floods
    // the roadmap until the cap stops it.
    Scenario s;
    s.name = "memory-cap";
    Bounds b;
    b.min = Eigen::Vector3d::Zero();
    b.max = Eigen::Vector3d::Constant(1000.0);
    s.bounds = b;
    s.component.radius = 2.0;
    s.component.minBendRadius = 8.0;
    s.component.bendRadii = {8.0};
    s.component.minStraightLength = 4.0;
    s.start = Pose::make({100, 100, 100}, {1, 0, 0});
    s.goal = Pose::make({900, 900, 900}, {0, 0, 1});
    s.routing.gridSpacing = 2.0;
    s.routing.strategy = SearchStrategy::Dijkstra;
    s.routing.sweep = false;
    const std::shared_ptr<const World> world = World::build(s);
    for (const std::size_t cap : {std::size_t(8) << 20, std::size_t(24) << 20, std::size_t(96) << 20})
    {
        RoutingSettings settings = s.routing;
        settings.memoryLimit = cap;
        RouterResult result;
        const long long heap = peakHeapOf([&]() {
            result = NominalRouter(makeWorldEnvironment(world, s.component), RouteRequest::fromScenario(s), settings)
                         .solve();
        });
        EXPECT_EQ(result.status, RouterStatus::MemoryLimit) << result.message;
        EXPECT_NE(result.message.find("memory cap"), std::string::npos) << result.message;
        EXPECT_LE(heap, static_cast<long long>(cap)) << "cap " << (cap >> 20) << " MiB, peak " << heap / 1048576.0 << " MiB";
        // The cap is a cap, not a guess far below it: the search used a fair part of it.
        EXPECT_GE(heap, static_cast<long long>(cap / 4)) << "peak " << heap / 1048576.0 << " MiB";
        ::testing::Test::RecordProperty("peak_bytes_" + std::to_string(cap >> 20) + "MiB", std::to_string(heap));
    }
}
