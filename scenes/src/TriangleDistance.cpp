#include "flexroute/scenes/TriangleDistance.h"

#include <algorithm>

namespace flexroute::scenes
{
    double segmentSoupDistance(const TriangleSoup &soup, const Eigen::Vector3d &p, const Eigen::Vector3d &q,
                               double cutoff)
    {
        // The 1 mm pad keeps float rounding of the box from skipping a triangle nearer than cutoff.
        const Eigen::Array3f low = (p.cwiseMin(q).array() - cutoff - 1.0).cast<float>();
        const Eigen::Array3f high = (p.cwiseMax(q).array() + cutoff + 1.0).cast<float>();
        const std::vector<float> &xyz = soup.coordinates();
        double best = cutoff;
        for (std::size_t t = 0; t < soup.size(); ++t)
        {
            const float *v = &xyz[9 * t];
            bool farAway = false;
            for (int axis = 0; axis < 3 && !farAway; ++axis)
            {
                const float lo = std::min({v[axis], v[3 + axis], v[6 + axis]});
                const float hi = std::max({v[axis], v[3 + axis], v[6 + axis]});
                farAway = hi < low[axis] || lo > high[axis];
            }
            if (farAway)
                continue;
            best = std::min(best, segmentTriangleDistance(p, q, soup.vertex(t, 0), soup.vertex(t, 1), soup.vertex(t, 2)));
        }
        return best;
    }
}  // namespace flexroute::scenes
