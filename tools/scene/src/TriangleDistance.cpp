#include "flexroute/scene/TriangleDistance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace flexroute::scene
{
    Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &a,
                                           const Eigen::Vector3d &b, const Eigen::Vector3d &c)
    {
        const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
        const double d1 = ab.dot(ap), d2 = ac.dot(ap);
        if (d1 <= 0.0 && d2 <= 0.0)
            return a;
        const Eigen::Vector3d bp = p - b;
        const double d3 = ab.dot(bp), d4 = ac.dot(bp);
        if (d3 >= 0.0 && d4 <= d3)
            return b;
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        {
            const double denominator = d1 - d3;
            return denominator > 0.0 ? Eigen::Vector3d(a + (d1 / denominator) * ab) : a;
        }
        const Eigen::Vector3d cp = p - c;
        const double d5 = ab.dot(cp), d6 = ac.dot(cp);
        if (d6 >= 0.0 && d5 <= d6)
            return c;
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        {
            const double denominator = d2 - d6;
            return denominator > 0.0 ? Eigen::Vector3d(a + (d2 / denominator) * ac) : a;
        }
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        {
            const double denominator = (d4 - d3) + (d5 - d6);
            return denominator > 0.0 ? Eigen::Vector3d(b + ((d4 - d3) / denominator) * (c - b)) : b;
        }
        const double sum = va + vb + vc;
        if (!(sum > 0.0))
        {
            // Degenerate triangle that slipped through the region tests: fall back on its edges.
            Eigen::Vector3d best = a;
            for (const auto &[from, to] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
            {
                const Eigen::Vector3d edge = to - from;
                const double length2 = edge.squaredNorm();
                const double s = length2 > 0.0 ? std::clamp((p - from).dot(edge) / length2, 0.0, 1.0) : 0.0;
                const Eigen::Vector3d candidate = from + s * edge;
                if ((candidate - p).squaredNorm() < (best - p).squaredNorm())
                    best = candidate;
            }
            return best;
        }
        return a + (vb / sum) * ab + (vc / sum) * ac;
    }

    double segmentSegmentDistance(const Eigen::Vector3d &p1, const Eigen::Vector3d &q1, const Eigen::Vector3d &p2,
                                  const Eigen::Vector3d &q2)
    {
        // Ericson 5.1.9.
        const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
        const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
        constexpr double epsilon = 1e-18;
        double s = 0.0, t = 0.0;
        if (a <= epsilon && e <= epsilon)
            return r.norm();
        if (a <= epsilon)
            t = std::clamp(f / e, 0.0, 1.0);
        else
        {
            const double c = d1.dot(r);
            if (e <= epsilon)
                s = std::clamp(-c / a, 0.0, 1.0);
            else
            {
                const double b = d1.dot(d2);
                const double denominator = a * e - b * b;
                s = denominator > epsilon * a * e ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
                t = (b * s + f) / e;
                if (t < 0.0)
                {
                    t = 0.0;
                    s = std::clamp(-c / a, 0.0, 1.0);
                }
                else if (t > 1.0)
                {
                    t = 1.0;
                    s = std::clamp((b - c) / a, 0.0, 1.0);
                }
            }
        }
        return ((p1 + s * d1) - (p2 + t * d2)).norm();
    }

    namespace
    {
        bool segmentPiercesTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &q, const Eigen::Vector3d &a,
                                    const Eigen::Vector3d &b, const Eigen::Vector3d &c)
        {
            const Eigen::Vector3d normal = (b - a).cross(c - a);
            const double sideP = normal.dot(p - a), sideQ = normal.dot(q - a);
            if ((sideP > 0.0 && sideQ > 0.0) || (sideP < 0.0 && sideQ < 0.0) || sideP == sideQ)
                return false;  // same side, or parallel (then the edge distances decide)
            const double s = sideP / (sideP - sideQ);
            const Eigen::Vector3d x = p + s * (q - p);
            const double u = normal.dot((b - a).cross(x - a));
            const double v = normal.dot((c - b).cross(x - b));
            const double w = normal.dot((a - c).cross(x - c));
            return u >= 0.0 && v >= 0.0 && w >= 0.0;
        }
    }  // namespace

    double segmentTriangleDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &q, const Eigen::Vector3d &a,
                                   const Eigen::Vector3d &b, const Eigen::Vector3d &c)
    {
        if (segmentPiercesTriangle(p, q, a, b, c))
            return 0.0;
        double best = (closestPointOnTriangle(p, a, b, c) - p).norm();
        best = std::min(best, (closestPointOnTriangle(q, a, b, c) - q).norm());
        best = std::min(best, segmentSegmentDistance(p, q, a, b));
        best = std::min(best, segmentSegmentDistance(p, q, b, c));
        return std::min(best, segmentSegmentDistance(p, q, c, a));
    }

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
}  // namespace flexroute::scene
