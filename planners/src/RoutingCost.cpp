#include "flexroute/planners/RoutingCost.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        void requirePositiveLength(double value, const char *name)
        {
            if (!std::isfinite(value) || value <= 0.0)
                throw InvalidArgument(std::string("routing cost: ") + name + " = " + formatNumber(value) +
                                      " must be finite and > 0");
        }
    }  // namespace

    SimpsonRule SimpsonRule::forLength(double length, double maxStep)
    {
        SimpsonRule rule;
        rule.intervals = 2 * std::max(1, static_cast<int>(std::ceil(length / (2.0 * maxStep))));
        rule.step = length / rule.intervals;
        return rule;
    }

    RoutingCost::RoutingCost(const RoutingWeights &weights, double tubeRadius, double quadratureStep,
                             ClearanceCost clearanceCost)
      : weights_(weights)
      , tubeRadius_(tubeRadius)
      , crossSection_(kPi * tubeRadius * tubeRadius)
      , quadratureStep_(quadratureStep)
      , clearanceCost_(std::move(clearanceCost))
    {
        weights_.validate();
        requirePositiveLength(tubeRadius, "tube radius");
        requirePositiveLength(quadratureStep, "quadrature step");
        if (weights_.clearance > 0.0 && !clearanceCost_)
            throw InvalidArgument("routing cost: the clearance cost field phi is required when the clearance weight " +
                                  formatNumber(weights_.clearance) + " > 0");
    }

    double RoutingCost::clearanceIntegral(const ConstructionSegment &segment) const
    {
        const double length = segment.length();
        if (length <= 0.0)
            return 0.0;
        const SimpsonRule rule = SimpsonRule::forLength(length, quadratureStep_);
        double sum = clearanceCost_(segment.evaluate(0.0).position) + clearanceCost_(segment.evaluate(length).position);
        for (int i = 1; i < rule.intervals; ++i)
            sum += rule.factor(i) * clearanceCost_(segment.evaluate(i * rule.step).position);
        return sum * rule.step / 3.0;
    }

    double RoutingCost::segmentCost(const ConstructionSegment &segment) const
    {
        double cost = weights_.length * segment.length() + bendWeight(segment);
        if (weights_.clearance > 0.0)
            cost += clearanceTerm(clearanceIntegral(segment));
        return cost;
    }

    double RoutingCost::pathCost(const SteeredPath &path) const
    {
        double cost = 0.0;
        for (int i = 0; i < path.count; ++i)
            cost += segmentCost(path.segments[static_cast<std::size_t>(i)]);
        return cost;
    }

    double RoutingCost::routeCost(const Route &route) const
    {
        double cost = 0.0;
        for (const ConstructionSegment &segment : route.segments())
            cost += segmentCost(segment);
        return cost;
    }

    double RoutingCost::lineClearanceTerm(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double length) const
    {
        const SimpsonRule rule = SimpsonRule::forLength(length, quadratureStep_);
        const Eigen::Vector3d direction = (b - a) / length;
        double sum = clearanceCost_(a) + clearanceCost_(b);
        for (int i = 1; i < rule.intervals; ++i)
            sum += rule.factor(i) * clearanceCost_(a + (i * rule.step) * direction);
        return clearanceTerm(sum) * rule.step / 3.0;
    }

    double RoutingCost::cost(double length, int bends, double clearanceIntegral) const
    {
        return weights_.length * length + weights_.segments * static_cast<double>(bends) + clearanceTerm(clearanceIntegral);
    }

    RoutingCost::PieceQuadrature RoutingCost::clearanceAlong(const std::vector<CurvePiece> &pieces) const
    {
        if (!clearanceCost_)
            throw InvalidArgument("routing cost: clearanceAlong needs the clearance cost field phi");
        PieceQuadrature result;
        // The slope of φ between consecutive nodes; its changes, summed, estimate V(φ').
        bool haveNode = false, haveSlope = false;
        double previousPhi = 0.0, previousSlope = 0.0;
        for (const CurvePiece &piece : pieces)
        {
            if (!(piece.length > 0.0))
                continue;
            const SimpsonRule rule = SimpsonRule::forLength(piece.length, quadratureStep_);
            double sum = 0.0;
            for (int i = 0; i <= rule.intervals; ++i)
            {
                const double phi = clearanceCost_(piece.evaluate(i == rule.intervals ? piece.length : i * rule.step).position);
                sum += rule.factor(i) * phi;
                if (i == 0 && haveNode)
                    continue;  // the joint: the previous piece's last node
                if (haveNode)
                {
                    const double slope = (phi - previousPhi) / rule.step;
                    if (haveSlope)
                        result.slopeVariation += std::abs(slope - previousSlope);
                    previousSlope = slope;
                    haveSlope = true;
                }
                previousPhi = phi;
                haveNode = true;
            }
            result.integral += sum * rule.step / 3.0;
        }
        return result;
    }

    std::size_t QuadratureTable::add(const ConstructionSegment &segment, double maxStep)
    {
        if (begin_.empty())
            begin_.push_back(0);
        const double length = segment.length();
        const SimpsonRule rule = SimpsonRule::forLength(length, maxStep);
        for (int i = 0; i <= rule.intervals; ++i)
        {
            points_.push_back(segment.evaluate(i == rule.intervals ? length : i * rule.step).position);
            weights_.push_back(rule.factor(i) * rule.step / 3.0);
        }
        begin_.push_back(points_.size());
        return begin_.size() - 2;
    }

    double QuadratureTable::integral(std::size_t entry, const Eigen::Vector3d &offset,
                                     const ClearanceCost &clearanceCost) const
    {
        double sum = 0.0;
        for (std::size_t i = begin_[entry]; i < begin_[entry + 1]; ++i)
            sum += weights_[i] * clearanceCost(offset + points_[i]);
        return sum;
    }

    std::size_t QuadratureTable::memoryBytes() const
    {
        return points_.capacity() * sizeof(Eigen::Vector3d) + weights_.capacity() * sizeof(double) +
               begin_.capacity() * sizeof(std::size_t);
    }
}  // namespace flexroute
