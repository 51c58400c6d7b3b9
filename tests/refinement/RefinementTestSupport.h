#ifndef FLEXROUTE_TESTS_REFINEMENT_REFINEMENTTESTSUPPORT_H
#define FLEXROUTE_TESTS_REFINEMENT_REFINEMENTTESTSUPPORT_H

// The scene shared by the refinement tests: the paper's hose (radius 17.2 mm) as an 800 mm straight
// span, 1 mm above a box under its middle, so that sagging makes contact; φ of paper Eq. 9 to the box.

#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "flexroute/rod/BoxContact.h"
#include "flexroute/rod/CenterLine.h"

namespace flexroute::test
{
    constexpr double kHoseSpan = 800.0;   ///< [mm]
    constexpr double kHoseRadius = 17.2;  ///< [mm]
    constexpr double kBoxGap = 1.0;       ///< [mm] between the unloaded hose and the box top

    /** The straight span along x with \e elements elements. */
    inline CenterLine straightSpan(int elements)
    {
        std::vector<Eigen::Vector3d> nodes;
        for (int i = 0; i <= elements; ++i)
            nodes.emplace_back(kHoseSpan * i / elements, 0.0, 0.0);
        return CenterLine::fromPolyline(nodes);
    }

    /** The box under the middle of the span, kBoxGap below the hose's surface. */
    inline const BoxContact &boxBelow()
    {
        static const BoxContact box(Eigen::Vector3d(300.0, -100.0, -300.0),
                                    Eigen::Vector3d(500.0, 100.0, -kHoseRadius - kBoxGap));
        return box;
    }

    /** φ = 1 / (1 + d²) with d the surface clearance [mm] to the box (paper Eq. 9). */
    inline double boxClearanceCost(const Eigen::Vector3d &p)
    {
        const double d = std::max(0.0, boxBelow().query(p).distance - kHoseRadius);
        return 1.0 / (1.0 + d * d);
    }
}  // namespace flexroute::test

#endif
