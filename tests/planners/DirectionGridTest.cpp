#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "flexroute/planners/DirectionGrid.h"
#include "flexroute/planners/IndexedHeap.h"
#include "flexroute/planners/SpatialGrid.h"
#include "flexroute/common/Errors.h"

using namespace flexroute;

namespace
{
    /** Independent count: integer vectors in the cube whose components have gcd 1. */
    int bruteForceCount(int n)
    {
        int count = 0;
        for (int x = -n; x <= n; ++x)
            for (int y = -n; y <= n; ++y)
                for (int z = -n; z <= n; ++z)
                {
                    int g = 0;
                    for (int d = 1; d <= n; ++d)
                        if (x % d == 0 && y % d == 0 && z % d == 0)
                            g = d;
                    if ((x != 0 || y != 0 || z != 0) && g == 1)
                        ++count;
                }
        return count;
    }
}  // namespace

TEST(DirectionGrid, CountsMatchThePaper)
{
    EXPECT_EQ(DirectionGrid(1).size(), 26);
    EXPECT_EQ(DirectionGrid(2).size(), 98);
    EXPECT_EQ(DirectionGrid(3).size(), 290);
    EXPECT_EQ(DirectionGrid(4).size(), bruteForceCount(4));
}

TEST(DirectionGrid, DirectionsAreDistinctUnitPrimitiveAndClosedUnderNegation)
{
    for (int n = 1; n <= 3; ++n)
    {
        const DirectionGrid grid(n);
        std::set<std::array<int, 3>> seen;
        for (int i = 0; i < grid.size(); ++i)
        {
            const Eigen::Vector3i v = grid.integer(i);
            EXPECT_EQ(componentGcd(v), 1);
            EXPECT_LE(v.cwiseAbs().maxCoeff(), n);
            EXPECT_NEAR(grid.unit(i).norm(), 1.0, 1e-15);
            EXPECT_NEAR((grid.unit(i) - v.cast<double>() / v.cast<double>().norm()).norm(), 0.0, 1e-15);
            EXPECT_TRUE(seen.insert({v.x(), v.y(), v.z()}).second);
            EXPECT_EQ(grid.integer(grid.opposite(i)), Eigen::Vector3i(-v));
            EXPECT_EQ(grid.indexOf(v * 3), i);
            EXPECT_EQ(grid.find(grid.unit(i)), i);
            EXPECT_EQ(grid.nearest(grid.unit(i) * 7.0), i);
        }
    }
}

TEST(DirectionGrid, LookupOfVectorsOutsideTheGrid)
{
    const DirectionGrid grid(1);
    EXPECT_EQ(grid.indexOf(Eigen::Vector3i::Zero()), -1);
    EXPECT_EQ(grid.indexOf(Eigen::Vector3i(2, 1, 0)), -1);
    EXPECT_EQ(grid.find(Eigen::Vector3d(2, 1, 0).normalized()), -1);
    EXPECT_EQ(grid.integer(grid.nearest(Eigen::Vector3d(1.0, 0.1, 0.0))), Eigen::Vector3i(1, 0, 0));
    EXPECT_THROW(DirectionGrid(0), InvalidArgument);
}

TEST(SpatialGrid, PointsIndicesAndBounds)
{
    Bounds bounds;
    bounds.min = Eigen::Vector3d(-20, -100, -100);
    bounds.max = Eigen::Vector3d(420, 200, 100);
    const SpatialGrid grid(bounds, 10.0);
    EXPECT_EQ(grid.counts(), Eigen::Vector3i(45, 31, 21));
    EXPECT_EQ(grid.pointCount(), 45 * 31 * 21);
    const Eigen::Vector3i c(3, 7, 11);
    EXPECT_EQ(grid.coordinates(grid.index(c)), c);
    EXPECT_NEAR((grid.position(c) - Eigen::Vector3d(10, -30, 10)).norm(), 0.0, 1e-12);
    ASSERT_TRUE(grid.gridPointAt(Eigen::Vector3d(0, 0, 0)).has_value());
    EXPECT_EQ(*grid.gridPointAt(Eigen::Vector3d(0, 0, 0)), Eigen::Vector3i(2, 10, 10));
    EXPECT_FALSE(grid.gridPointAt(Eigen::Vector3d(0.5, 0, 0)).has_value());
    EXPECT_EQ(grid.nearest(Eigen::Vector3d(1000, -1000, 4.9)), Eigen::Vector3i(44, 0, 10));
    EXPECT_THROW(SpatialGrid(bounds, 0.0), InvalidArgument);
    EXPECT_THROW(SpatialGrid(bounds, -1.0), InvalidArgument);
    EXPECT_THROW(SpatialGrid(bounds, 1e-6), InvalidArgument);
}

TEST(IndexedHeap, ExtractsInKeyOrderWithDecreaseAndIncreaseKey)
{
    IndexedHeap heap;
    std::vector<double> key(500);
    std::uint64_t state = 12345;
    const auto next = [&state]() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 33) / static_cast<double>(1ULL << 31);
    };
    for (std::uint32_t i = 0; i < key.size(); ++i)
    {
        key[i] = next();
        heap.push(i, key[i]);
    }
    for (std::uint32_t i = 0; i < key.size(); i += 3)
    {
        key[i] = next() * 2.0;  // both directions
        heap.push(i, key[i]);
        EXPECT_TRUE(heap.contains(i));
        EXPECT_EQ(heap.key(i), key[i]);
    }
    std::vector<std::pair<double, std::uint32_t>> expected;
    for (std::uint32_t i = 0; i < key.size(); ++i)
        expected.emplace_back(key[i], i);
    std::sort(expected.begin(), expected.end());
    for (const auto &e : expected)
    {
        ASSERT_FALSE(heap.empty());
        EXPECT_EQ(heap.topKey(), e.first);
        EXPECT_EQ(heap.pop(), e.second);
        EXPECT_FALSE(heap.contains(e.second));
    }
    EXPECT_TRUE(heap.empty());
}
