#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "flexroute/planners/Stencil.h"

using namespace flexroute;

namespace
{
    struct StencilCase
    {
        int resolution;
        std::vector<double> radii;
        double minStraight;
        double spacing;
    };

    /** The shortest admissible bend found by enumerating every grid end point and solving
        e = a·v + b·v' for the leg multiples (independent of the class construction). */
    double bruteForceShortestLegs(const Eigen::Vector3i &v, const Eigen::Vector3i &w, double needA, double needB,
                                  double foundSum)
    {
        const Eigen::Vector3d vd = v.cast<double>();
        const Eigen::Vector3d wd = w.cast<double>();
        const int extent = static_cast<int>(std::ceil(foundSum)) + 1;
        double best = std::numeric_limits<double>::infinity();
        Eigen::Matrix2d m;
        m << vd.dot(vd), vd.dot(wd), vd.dot(wd), wd.dot(wd);
        const Eigen::Matrix2d inverse = m.inverse();
        for (int x = -extent; x <= extent; ++x)
            for (int y = -extent; y <= extent; ++y)
                for (int z = -extent; z <= extent; ++z)
                {
                    const Eigen::Vector3d e(x, y, z);
                    const Eigen::Vector2d ab = inverse * Eigen::Vector2d(vd.dot(e), wd.dot(e));
                    if ((ab[0] * vd + ab[1] * wd - e).norm() > 1e-9)
                        continue;
                    if (ab[0] * vd.norm() < needA - 1e-9 || ab[1] * wd.norm() < needB - 1e-9)
                        continue;
                    best = std::min(best, ab[0] * vd.norm() + ab[1] * wd.norm());
                }
        return best;
    }
}  // namespace

TEST(Stencil, EveryEdgeIsAValidSegmentEndingOnTheGridWithTheRightDirection)
{
    for (const StencilCase &c : {StencilCase{1, {20.0, 35.0}, 4.0, 10.0}, StencilCase{2, {40.0}, 10.0, 10.0},
                                 StencilCase{2, {15.0}, 0.0, 7.5}})
    {
        const DirectionGrid directions(c.resolution);
        const ManufacturingRules rules(c.radii.front(), c.minStraight, c.radii);
        const Stencil stencil(directions, rules, c.spacing);
        const int expectedPerDirection = 1 + (directions.size() - 2) * static_cast<int>(c.radii.size());
        EXPECT_EQ(stencil.edgesPerDirection(), expectedPerDirection);
        int incomingTotal = 0;
        for (int d = 0; d < directions.size(); ++d)
        {
            incomingTotal += static_cast<int>(stencil.incoming(d).size());
            const auto &edges = stencil.edges(d);
            ASSERT_EQ(static_cast<int>(edges.size()), expectedPerDirection);
            EXPECT_TRUE(edges[0].segment.isLine());
            EXPECT_EQ(edges[0].offset, directions.integer(d));
            for (const StencilEdge &edge : edges)
            {
                const ConstructionSegment &s = edge.segment;
                EXPECT_EQ(edge.dirIn, d);
                EXPECT_LT(s.start().norm(), 1e-9);
                EXPECT_LT((s.startDirection() - directions.unit(d)).norm(), 1e-12);
                EXPECT_LT((s.endDirection() - directions.unit(edge.dirOut)).norm(), 1e-12);
                EXPECT_LT((s.end() - c.spacing * edge.offset.cast<double>()).norm(), 1e-9);
                EXPECT_NEAR(edge.length, s.length(), 1e-12);
                if (!s.isBend())
                    continue;
                EXPECT_NE(edge.dirOut, d);
                EXPECT_NE(edge.dirOut, directions.opposite(d));
                EXPECT_TRUE(rules.isAllowedRadius(s.radius()));
                const double theta = std::acos(std::clamp(directions.unit(d).dot(directions.unit(edge.dirOut)), -1.0, 1.0));
                const double tangent = s.radius() * std::tan(theta / 2.0);
                EXPECT_NEAR(s.tangentLength(), tangent, 1e-9);
                EXPECT_GE(s.legIn(), c.minStraight / 2.0 - 1e-9);
                EXPECT_GE(s.legOut(), c.minStraight / 2.0 - 1e-9);
                EXPECT_GE(s.cornerDistanceIn(), tangent + c.minStraight / 2.0 - 1e-9);
                EXPECT_GE(s.cornerDistanceOut(), tangent + c.minStraight / 2.0 - 1e-9);
                // The corner lies on the start ray.
                EXPECT_LT((edge.corner - s.cornerDistanceIn() * directions.unit(d)).norm(), 1e-9);
            }
        }
        EXPECT_EQ(incomingTotal, directions.size() * expectedPerDirection);
    }
}

TEST(Stencil, BendsHaveTheShortestLegsThatEndOnTheGrid)
{
    const DirectionGrid directions(2);
    const double spacing = 10.0;
    const double minStraight = 10.0;
    const ManufacturingRules rules(40.0, minStraight);
    const Stencil stencil(directions, rules, spacing);
    int checked = 0;
    int fractionalCorners = 0;
    for (int d = 0; d < directions.size(); d += 11)
        for (const StencilEdge &edge : stencil.edges(d))
        {
            if (!edge.isBend())
                continue;
            const Eigen::Vector3i &v = directions.integer(d);
            const Eigen::Vector3i &w = directions.integer(edge.dirOut);
            const double need = (edge.segment.tangentLength() + minStraight / 2.0) / spacing;
            const double found = (edge.segment.cornerDistanceIn() + edge.segment.cornerDistanceOut()) / spacing;
            EXPECT_NEAR(bruteForceShortestLegs(v, w, need, need, found), found, 1e-9)
                << "from " << v.transpose() << " to " << w.transpose();
            const Eigen::Vector3d corner = edge.corner / spacing;
            if ((corner - corner.array().round().matrix()).norm() > 1e-6)
                ++fractionalCorners;
            ++checked;
        }
    EXPECT_GT(checked, 800);
    EXPECT_GT(fractionalCorners, 0);  // the finer lattice of corners is used
}

TEST(Stencil, NinetyDegreeBendHandComputed)
{
    // +x to +y, r = 40, l_min = 10, h = 10: tangent 40, corner distances need 45 -> 5 cells (50 mm)
    // each, so straight legs of 10 mm and a quarter arc.
    const DirectionGrid directions(1);
    const Stencil stencil(directions, ManufacturingRules(40.0, 10.0), 10.0);
    const int px = directions.indexOf(Eigen::Vector3i(1, 0, 0));
    const int py = directions.indexOf(Eigen::Vector3i(0, 1, 0));
    bool found = false;
    for (const StencilEdge &edge : stencil.edges(px))
        if (edge.dirOut == py)
        {
            found = true;
            EXPECT_EQ(edge.offset, Eigen::Vector3i(5, 5, 0));
            EXPECT_NEAR(edge.length, 10.0 + 10.0 + 40.0 * 3.14159265358979323846 / 2.0, 1e-9);
            EXPECT_NEAR((edge.corner - Eigen::Vector3d(50, 0, 0)).norm(), 0.0, 1e-12);
        }
    EXPECT_TRUE(found);
}
