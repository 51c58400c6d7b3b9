#include "flexroute/planners/Stencil.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <limits>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        /** Smallest value >= lower of the form numerator/g + integer, returned as its numerator over g. */
        long long smallestInClass(long long residue, int g, double lower)
        {
            // value = (residue + g·k)/g >= lower  <=>  k >= (lower·g - residue)/g
            const double k = std::ceil((lower * g - static_cast<double>(residue)) / g);
            long long numerator = residue + g * static_cast<long long>(std::max(k, 0.0));
            while (static_cast<double>(numerator) / g < lower)  // guard the rounding of the division
                numerator += g;
            if (numerator <= 0)
                numerator += g;
            return numerator;
        }

        double farthestPoint(const ConstructionSegment &segment)
        {
            // The segment lies in the triangle start-corner-end, so its farthest point from the origin
            // is bounded by the farthest of these three.
            return std::max({segment.start().norm(), segment.corner().norm(), segment.end().norm()});
        }
    }  // namespace

    Stencil::Stencil(const DirectionGrid &directions, const ManufacturingRules &rules, double spacing)
      : spacing_(spacing)
    {
        if (!std::isfinite(spacing) || spacing <= 0.0)
            throw InvalidArgument("stencil grid spacing " + formatNumber(spacing) + " must be finite and > 0");
        const int n = directions.size();
        const double minLeg = rules.minStraightLength() / 2.0;
        edges_.resize(n);
        incoming_.resize(n);
        for (int d = 0; d < n; ++d)
        {
            StencilEdge straight;
            straight.dirIn = d;
            straight.dirOut = d;
            straight.offset = directions.integer(d);
            straight.length = spacing * directions.integer(d).cast<double>().norm();
            straight.radius = std::numeric_limits<double>::infinity();
            straight.segment = ConstructionSegment::line(Eigen::Vector3d::Zero(), directions.unit(d), straight.length);
            straight.corner = straight.segment.end();
            edges_[d].push_back(straight);
            for (int dOut = 0; dOut < n; ++dOut)
            {
                if (dOut == d || dOut == directions.opposite(d))
                    continue;
                for (double radius : rules.bendRadii())
                    edges_[d].push_back(makeBend(directions, d, dOut, radius, minLeg));
            }
        }
        edgesPerDirection_ = static_cast<int>(edges_[0].size());
        for (int d = 0; d < n; ++d)
            for (int k = 0; k < edgesPerDirection_; ++k)
            {
                incoming_[edges_[d][k].dirOut].push_back({d, k});
                reach_ = std::max(reach_, farthestPoint(edges_[d][k].segment));
            }
    }

    StencilEdge Stencil::makeBend(const DirectionGrid &directions, int dirIn, int dirOut, double radius,
                                  double minLeg) const
    {
        const Eigen::Vector3i &v = directions.integer(dirIn);
        const Eigen::Vector3i &w = directions.integer(dirOut);
        const Eigen::Vector3d &u = directions.unit(dirIn);
        const Eigen::Vector3d &uOut = directions.unit(dirOut);
        const double theta = std::atan2(u.cross(uOut).norm(), u.dot(uOut));
        const double tangent = radius * std::tan(theta / 2.0);
        const double needA = (tangent + minLeg) / (spacing_ * v.cast<double>().norm());
        const double needB = (tangent + minLeg) / (spacing_ * w.cast<double>().norm());
        const int g = componentGcd(v.cross(w));

        long long bestA = 0, bestB = 0;
        double bestLength = std::numeric_limits<double>::infinity();
        for (int p = 0; p < g; ++p)
            for (int q = 0; q < g; ++q)
            {
                const Eigen::Vector3i combination = p * v + q * w;
                if (combination.x() % g != 0 || combination.y() % g != 0 || combination.z() % g != 0)
                    continue;
                const long long a = smallestInClass(p, g, needA);
                const long long b = smallestInClass(q, g, needB);
                const double length = static_cast<double>(a) / g * v.cast<double>().norm() +
                                      static_cast<double>(b) / g * w.cast<double>().norm();
                if (length < bestLength || (length == bestLength && (a < bestA || (a == bestA && b < bestB))))
                {
                    bestLength = length;
                    bestA = a;
                    bestB = b;
                }
            }

        StencilEdge edge;
        edge.dirIn = dirIn;
        edge.dirOut = dirOut;
        const Eigen::Matrix<long long, 3, 1> sum = bestA * v.cast<long long>() + bestB * w.cast<long long>();
        edge.offset = (sum / g).cast<int>();
        edge.radius = radius;
        const double a = static_cast<double>(bestA) / g;
        const double b = static_cast<double>(bestB) / g;
        edge.corner = a * spacing_ * v.cast<double>();
        edge.segment = ConstructionSegment::bendAtCorner(edge.corner, u, uOut, radius, a * spacing_ * v.cast<double>().norm(),
                                                         b * spacing_ * w.cast<double>().norm());
        edge.length = edge.segment.length();
        return edge;
    }

    std::size_t Stencil::memoryBytes() const
    {
        std::size_t bytes = (edges_.capacity() + incoming_.capacity()) * sizeof(std::vector<StencilEdge>);
        for (const std::vector<StencilEdge> &edges : edges_)
            bytes += edges.capacity() * sizeof(StencilEdge);
        for (const std::vector<EdgeRef> &incoming : incoming_)
            bytes += incoming.capacity() * sizeof(EdgeRef);
        return bytes;
    }
}  // namespace flexroute
