#include "flexroute/rod/CenterLine.h"

#include <cmath>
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
