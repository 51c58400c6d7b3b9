#ifndef FLEXROUTE_PLANNERS_ROUTINGCOST_H
#define FLEXROUTE_PLANNERS_ROUTINGCOST_H

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/geometry/CurvePiece.h"
#include "flexroute/geometry/Route.h"
#include "flexroute/geometry/Steering.h"
#include "flexroute/scenarios/RoutingSettings.h"

namespace flexroute
{
    /** \brief φ(p), the clearance cost field of Eq. 9 (e.g. World::clearanceCost, 1 / (1 + d(p)²)). */
    using ClearanceCost = std::function<double(const Eigen::Vector3d &)>;

    /** \brief Composite Simpson's rule on an interval [0, L]: an even number of intervals of equal
        step at most the quadrature step h, node i at i·step with weight factor(i)·step/3. */
    struct SimpsonRule
    {
        int intervals{2};
        double step{0.0};

        /** \brief 2·max(1, ⌈L / 2h⌉) intervals of L / intervals, for L >= 0 and h > 0. */
        static SimpsonRule forLength(double length, double maxStep);

        /** \brief 1, 4, 2, 4, ..., 2, 4, 1. */
        double factor(int i) const { return i == 0 || i == intervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0); }

        /** \brief A bound of the rule's error for steps <= \e maxStep: |∫f − S(f)| <= maxStep²/6 · V(f'),
            with V(f') the total variation of f' over the interval (∫|f''| ds where f is smooth, plus
            |jump of f'| at each kink). It is Peano's kernel theorem for the second kernel of Simpson's
            rule, whose largest magnitude is step²/6 (attained by f = |s − midpoint| on one panel),
            and it holds for any partition into panels, so also for a sum of Simpson rules on
            consecutive intervals. Unlike the classical step⁴·f'''' bound it needs no smoothness
            beyond a derivative of bounded variation: φ along a route has kinks (cells of an
            interpolated distance field, the clamp d >= 0, curvature jumps at joints). */
        static double errorBound(double maxStep, double slopeVariation)
        {
            return maxStep * maxStep / 6.0 * slopeVariation;
        }
    };

    /** \brief Eq. 12 of Hermansson et al. (2016), the routing cost, written once for the roadmap,
        the R³ sweep, the port connections, the OMPL objective and the verifier:

            π = w_L·L + w_φ·A·∫φ ds + w_N·N

        with L the length, A = π·r² the tube's cross-section (the volume integral ∫_S φ dV over the
        tube approximated by A times the centre-line integral, exact when φ is constant across the
        tube), φ the clearance cost field, and N the number of bends (docs/router.md, "The reading
        of N": a straight line only continues a straight run and costs no w_N). ∫φ ds is the
        composite Simpson rule (SimpsonRule) with steps of at most the quadrature step on each
        construction segment, a line–arc–line bend being one interval. φ is only called when
        w_φ > 0.

        The one rule has three evaluation orders, each bit-identical to what the router computed
        before this module existed, because any reordering moves route costs by an ulp and may
        break ties: clearanceIntegral (nodes from ConstructionSegment::evaluate, the weighted sum
        times step/3), lineCost (a straight grid edge of the sweep, nodes from its end points) and
        QuadratureTable (nodes and weights stored once per stencil edge). They agree to rounding.

        For a route given as curve pieces (route.json merges straight runs, so its pieces are not
        the router's construction segments), clearanceAlong integrates piece by piece and
        estimates V(φ'), with which SimpsonRule::errorBound bounds the difference to the router's
        sum. Thread-safe when φ is. */
    class RoutingCost
    {
    public:
        /** \brief ∫φ ds along curve pieces and what bounds its quadrature error. */
        struct PieceQuadrature
        {
            double integral{0.0};        ///< Σ over pieces of the Simpson rule at the quadrature step
            double slopeVariation{0.0};  ///< V(dφ/ds) along the pieces, from the same nodes
        };

        /** \brief Eq. 12 with \e weights for a tube of \e tubeRadius [mm], ∫φ ds by Simpson with steps of
            at most \e quadratureStep [mm] over \e clearanceCost (may be empty when w_φ = 0).
            \throws InvalidArgument (RoutingSettingError for a weight) if a weight is negative or not
            finite, the radius or the step is not finite and > 0, or φ is missing while w_φ > 0. */
        RoutingCost(const RoutingWeights &weights, double tubeRadius, double quadratureStep, ClearanceCost clearanceCost);

        const RoutingWeights &weights() const { return weights_; }
        /** \brief r [mm]. */
        double tubeRadius() const { return tubeRadius_; }
        /** \brief A = π·r² [mm²]. */
        double crossSection() const { return crossSection_; }
        /** \brief The largest Simpson step [mm]. */
        double quadratureStep() const { return quadratureStep_; }
        /** \brief φ. */
        const ClearanceCost &clearanceCost() const { return clearanceCost_; }
        /** \brief w_φ > 0: the clearance term is computed (φ is called). */
        bool hasClearanceTerm() const { return weights_.clearance > 0.0; }

        /** \brief w_N for a bend, 0 for a line. */
        double bendWeight(const ConstructionSegment &segment) const { return segment.isBend() ? weights_.segments : 0.0; }
        /** \brief w_φ·A·integral. */
        double clearanceTerm(double integral) const { return weights_.clearance * crossSection_ * integral; }
        /** \brief ∫φ ds along \e segment (0 for a zero-length one). */
        double clearanceIntegral(const ConstructionSegment &segment) const;
        /** \brief w_L·L + w_N (a bend) + w_φ·A·∫φ ds of one construction segment. */
        double segmentCost(const ConstructionSegment &segment) const;
        /** \brief The sum of segmentCost over a steered path (a port connection, an OMPL motion). */
        double pathCost(const SteeredPath &path) const;
        /** \brief The sum of segmentCost over a route's construction segments: the router's cost of it. */
        double routeCost(const Route &route) const;
        /** \brief w_L·|b − a| + w_φ·A·∫φ ds along the straight line a → b: a grid edge of the R³ sweep
            (no w_N: it is straight). */
        double lineCost(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
        {
            const double length = (b - a).norm();
            double cost = weights_.length * length;
            if (weights_.clearance > 0.0 && length > 0.0)
                cost += lineClearanceTerm(a, b, length);
            return cost;
        }

        /** \brief w_L·length + w_N·bends + w_φ·A·clearanceIntegral. */
        double cost(double length, int bends, double clearanceIntegral) const;
        /** \brief ∫φ ds along \e pieces (each piece its own Simpson rule at the quadrature step, nodes
            from CurvePiece::evaluate) and V(dφ/ds) along them estimated from the differences of φ
            between consecutive nodes (a lower estimate: it resolves the field's features when the
            step is well below them). Requires φ. */
        PieceQuadrature clearanceAlong(const std::vector<CurvePiece> &pieces) const;

    private:
        double lineClearanceTerm(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double length) const;

        RoutingWeights weights_;
        double tubeRadius_;
        double crossSection_;
        double quadratureStep_;
        ClearanceCost clearanceCost_;
    };

    /** \brief The Simpson nodes and weights of fixed segments, computed once and evaluated wherever
        a segment is placed: the roadmap's stencil edges, whose clearance integrals would otherwise
        re-evaluate the segment's geometry at every placement. */
    class QuadratureTable
    {
    public:
        /** \brief Adds the nodes of \e segment (SimpsonRule with steps <= \e maxStep; weights
            factor·step/3 folded in) and returns its entry. */
        std::size_t add(const ConstructionSegment &segment, double maxStep);
        /** \brief ∫φ ds along the segment of \e entry moved by \e offset. */
        double integral(std::size_t entry, const Eigen::Vector3d &offset, const ClearanceCost &clearanceCost) const;
        /** \brief Entries added. */
        std::size_t size() const { return begin_.empty() ? 0 : begin_.size() - 1; }
        /** \brief Bytes held. */
        std::size_t memoryBytes() const;

    private:
        std::vector<Eigen::Vector3d> points_;
        std::vector<double> weights_;
        std::vector<std::size_t> begin_;  // entry e owns nodes [begin_[e], begin_[e + 1]); empty before the first add
    };
}  // namespace flexroute

#endif
