#include "flexroute/rod/CenterLine.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include <string>

#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Pose.h"
#include "flexroute/geometry/Route.h"

namespace flexroute
{
    CenterLine CenterLine::fromRoute(const Route &route, int elements)
    {
        if (elements < 2)
            throw InvalidArgument("rod elements " + std::to_string(elements) + " must be >= 2");
        if (route.empty() || !(route.length() > 0.0))
            throw InvalidArgument("rod from an empty route (length " + formatNumber(route.length()) + ")");
        CenterLine line;
        const double length = route.length();
        for (int i = 0; i <= elements; ++i)
        {
            const double s = i == elements ? length : length * i / elements;
            line.nodes.push_back(route.evaluate(s).position);
            line.arcLength.push_back(s);
        }
        line.startTangent = normalizedDirection(route.evaluate(0.0).tangent, "route start tangent");
        line.endTangent = normalizedDirection(route.evaluate(length).tangent, "route end tangent");
        line.validate();
        return line;
    }

    CenterLine CenterLine::fromPolyline(const std::vector<Eigen::Vector3d> &nodes)
    {
        if (nodes.size() < 3)
            throw InvalidArgument("a rod needs >= 3 nodes, got " + std::to_string(nodes.size()));
        CenterLine line;
        line.nodes = nodes;
        line.arcLength.push_back(0.0);
        for (std::size_t i = 1; i < nodes.size(); ++i)
            line.arcLength.push_back(line.arcLength.back() + (nodes[i] - nodes[i - 1]).norm());
        line.startTangent = normalizedDirection(nodes[1] - nodes[0], "first chord");
        line.endTangent = normalizedDirection(nodes.back() - nodes[nodes.size() - 2], "last chord");
        line.validate();
        return line;
    }

    namespace
    {
        constexpr int kHermiteSamples = 4096;  // chords of the dense polyline that measures the curve

        /** Dense samples of the Hermite curve with tangent magnitude \e scale; returns its length. */
        double hermiteSamples(const Eigen::Vector3d &p0, const Eigen::Vector3d &t0, const Eigen::Vector3d &p1,
                              const Eigen::Vector3d &t1, double scale, std::vector<Eigen::Vector3d> *points)
        {
            double length = 0.0;
            Eigen::Vector3d previous = p0;
            if (points)
                points->assign(1, p0);
            for (int k = 1; k <= kHermiteSamples; ++k)
            {
                const double u = static_cast<double>(k) / kHermiteSamples;
                const double u2 = u * u, u3 = u2 * u;
                const Eigen::Vector3d p = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * scale * t0 +
                                          (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * scale * t1;
                length += (p - previous).norm();
                previous = p;
                if (points)
                    points->push_back(p);
            }
            return length;
        }
    }  // namespace

    CenterLine CenterLine::between(const Eigen::Vector3d &startPosition, const Eigen::Vector3d &startTangent,
                                   const Eigen::Vector3d &endPosition, const Eigen::Vector3d &endTangent, double length,
                                   int elements)
    {
        if (elements < 2)
            throw InvalidArgument("rod elements " + std::to_string(elements) + " must be >= 2");
        requireFinite(startPosition, "start position");
        requireFinite(endPosition, "end position");
        const Eigen::Vector3d t0 = normalizedDirection(startTangent, "start tangent");
        const Eigen::Vector3d t1 = normalizedDirection(endTangent, "end tangent");
        const double distance = (endPosition - startPosition).norm();
        if (!std::isfinite(length) || !(length > distance))
            throw InvalidArgument("rod length " + formatNumber(length) + " mm must exceed the distance " +
                                  formatNumber(distance) + " mm of its ends");
        // The length grows with the tangent magnitude from ~distance (a straight chord): bracket, bisect.
        double low = 0.0;
        double high = std::max(distance, 1e-3 * length);
        for (int k = 0; k < 200 && hermiteSamples(startPosition, t0, endPosition, t1, high, nullptr) < length; ++k)
            high *= 2.0;
        for (int k = 0; k < 200 && high - low > 1e-13 * high; ++k)
        {
            const double mid = 0.5 * (low + high);
            (hermiteSamples(startPosition, t0, endPosition, t1, mid, nullptr) < length ? low : high) = mid;
        }
        std::vector<Eigen::Vector3d> points;
        const double total = hermiteSamples(startPosition, t0, endPosition, t1, 0.5 * (low + high), &points);
        CenterLine line;
        line.startTangent = t0;
        line.endTangent = t1;
        double covered = 0.0;
        std::size_t k = 0;
        for (int i = 0; i <= elements; ++i)
        {
            const double target = total * i / elements;
            while (k + 2 < points.size() && covered + (points[k + 1] - points[k]).norm() < target)
            {
                covered += (points[k + 1] - points[k]).norm();
                ++k;
            }
            const double chord = (points[k + 1] - points[k]).norm();
            const double t = std::clamp((target - covered) / chord, 0.0, 1.0);
            line.nodes.push_back(i == 0 ? startPosition : (i == elements ? endPosition : Eigen::Vector3d(points[k] + t * (points[k + 1] - points[k]))));
            line.arcLength.push_back(length * i / elements);
        }
        line.validate();
        return line;
    }

    void CenterLine::validate() const
    {
        if (nodes.size() < 3)
            throw InvalidArgument("a rod needs >= 3 nodes, got " + std::to_string(nodes.size()));
        if (arcLength.size() != nodes.size())
            throw InvalidArgument("centre-line has " + std::to_string(arcLength.size()) + " arc lengths for " +
                                  std::to_string(nodes.size()) + " nodes");
        for (std::size_t i = 0; i < nodes.size(); ++i)
        {
            requireFinite(nodes[i], "centre-line node");
            if (!std::isfinite(arcLength[i]))
                throw InvalidArgument("arc length " + formatNumber(arcLength[i]) + " of node " + std::to_string(i) +
                                      " is not finite");
        }
        if (arcLength.front() != 0.0)
            throw InvalidArgument("arc length of node 0 is " + formatNumber(arcLength.front()) + ", must be 0");
        for (std::size_t i = 1; i < nodes.size(); ++i)
        {
            if (!(arcLength[i] > arcLength[i - 1]))
                throw InvalidArgument("arc length " + formatNumber(arcLength[i]) + " of node " + std::to_string(i) +
                                      " does not increase");
            if (!((nodes[i] - nodes[i - 1]).norm() > 1e-9 * arcLength.back()))
                throw InvalidArgument("zero-length chord between nodes " + std::to_string(i - 1) + " and " +
                                      std::to_string(i));
        }
        for (const Eigen::Vector3d *tangent : {&startTangent, &endTangent})
            if (!tangent->allFinite() || std::abs(tangent->norm() - 1.0) > 1e-9)
                throw InvalidArgument("port tangent of norm " + formatNumber(tangent->norm()) + " must be unit length");
    }
}  // namespace flexroute
