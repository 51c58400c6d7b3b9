#ifndef FLEXROUTE_TESTS_PLANNERS_SYNTHETICSCENES_H
#define FLEXROUTE_TESTS_PLANNERS_SYNTHETICSCENES_H

// Small synthetic scenes for the router tests: obstacles are unions of axis-aligned boxes and a
// segment is free when densely sampled points along it keep the tube radius from every box.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "flexroute/geometry/ManufacturingRules.h"
#include "flexroute/planners/RoutingEnvironment.h"

namespace flexroute::test
{
    /** The radius of the component the synthetic scenes are routed for [mm]. */
    inline constexpr double kTubeRadius = 3.0;

    /** Its manufacturing rules: r_min 20, l_min 4. */
    inline ManufacturingRules componentRules() { return ManufacturingRules(20.0, 4.0); }

    struct Box
    {
        Eigen::Vector3d min;
        Eigen::Vector3d max;
        double distance(const Eigen::Vector3d &p) const
        {
            const Eigen::Vector3d outside = (min - p).cwiseMax(p - max).cwiseMax(0.0);
            const double inside = std::min((p - min).minCoeff(), (max - p).minCoeff());
            return outside.norm() > 0.0 ? outside.norm() : -inside;
        }
    };

    struct Scene
    {
        Bounds bounds;
        std::vector<Box> boxes;
        double tubeRadius{kTubeRadius};
        double sampleStep{0.5};

        double distance(const Eigen::Vector3d &p) const
        {
            double d = 1e9;
            for (const Box &b : boxes)
                d = std::min(d, b.distance(p));
            return d;
        }

        bool segmentFree(const ConstructionSegment &segment) const
        {
            const int n = std::max(1, static_cast<int>(std::ceil(segment.length() / sampleStep)));
            for (int i = 0; i <= n; ++i)
                if (distance(segment.evaluate(segment.length() * i / n).position) < tubeRadius)
                    return false;
            return true;
        }

        RoutingEnvironment environment() const
        {
            RoutingEnvironment env;
            env.bounds = bounds;
            env.isSegmentFree = [this](const ConstructionSegment &s) { return segmentFree(s); };
            env.clearanceCost = [this](const Eigen::Vector3d &p) {
                const double d = std::max(0.0, distance(p));
                return 1.0 / (1.0 + d * d);
            };
            return env;
        }
    };

    inline Bounds makeBounds(const Eigen::Vector3d &min, const Eigen::Vector3d &max)
    {
        Bounds b;
        b.min = min;
        b.max = max;
        return b;
    }

    /** Free box 0..160 x 0..80 x 0..80. */
    inline Scene freeScene()
    {
        Scene scene;
        scene.bounds = makeBounds({0, 0, 0}, {160, 80, 80});
        return scene;
    }

    /** A wall at x = 60 (4 thick) spanning the bounds with a square hole of side 24 centred at
        (y, z) = (60, 30), away from the straight line y = z = 40. */
    inline Scene wallScene()
    {
        Scene scene = freeScene();
        const double x0 = 58, x1 = 62, hy0 = 48, hy1 = 72, hz0 = 18, hz1 = 42;
        scene.boxes.push_back({{x0, -10, -10}, {x1, hy0, 90}});   // below the hole in y
        scene.boxes.push_back({{x0, hy1, -10}, {x1, 90, 90}});    // above the hole in y
        scene.boxes.push_back({{x0, hy0, -10}, {x1, hy1, hz0}});  // under the hole in z
        scene.boxes.push_back({{x0, hy0, hz1}, {x1, hy1, 90}});   // over the hole in z
        return scene;
    }

    /** A block [76, 84] x [36, 44] x [36, 44] on the line y = z = 40 of the free box: the straight
        route between ports on that line is blocked, every other corridor is open. */
    inline Scene blockScene()
    {
        Scene scene = freeScene();
        scene.boxes.push_back({{76, 36, 36}, {84, 44, 44}});
        return scene;
    }

    /** A closed box shell (2 thick) around [80, 110] x [25, 55] x [25, 55]. */
    inline Scene sealedScene()
    {
        Scene scene = freeScene();
        const Eigen::Vector3d lo(78, 23, 23), hi(112, 57, 57);
        const double t = 2.0;
        scene.boxes.push_back({lo, {lo.x() + t, hi.y(), hi.z()}});
        scene.boxes.push_back({{hi.x() - t, lo.y(), lo.z()}, hi});
        scene.boxes.push_back({lo, {hi.x(), lo.y() + t, hi.z()}});
        scene.boxes.push_back({{lo.x(), hi.y() - t, lo.z()}, hi});
        scene.boxes.push_back({lo, {hi.x(), hi.y(), lo.z() + t}});
        scene.boxes.push_back({{lo.x(), lo.y(), hi.z() - t}, hi});
        return scene;
    }
}  // namespace flexroute::test

#endif
