#ifndef FLEXROUTE_GEOMETRY_STEERING_H
#define FLEXROUTE_GEOMETRY_STEERING_H

#include <array>
#include <limits>

#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/geometry/ManufacturingRules.h"
#include "flexroute/geometry/Pose.h"
#include "flexroute/geometry/Route.h"

namespace flexroute
{
    /** \brief The result of steering: up to three construction segments, no heap allocation. */
    struct SteeredPath
    {
        enum class Kind
        {
            None,      ///< the pair cannot be joined within the family: length is +inf
            Identity,  ///< the two poses coincide: no segment, length 0
            Straight,  ///< one line
            OneBend,   ///< one bend segment (the two tangent lines meet with long enough legs)
            TwoBend    ///< bend – straight – bend (the straight may have zero length)
        };
        Kind kind{Kind::None};
        int count{0};
        std::array<ConstructionSegment, 3> segments{};
        double length{std::numeric_limits<double>::infinity()};

        bool connected() const { return kind != Kind::None; }
        /** \brief The segments as a Route (empty for None and Identity). */
        Route toRoute() const;
    };

    /** \brief Steering in R³×S² with construction-segment motions, in the spirit of OMPL's Dubins
        curves: joins (p_a, d_a) to (p_b, d_b) with the shortest member of a small family, every
        bend radius allowed by the rules, and every steered path starting and ending with a straight
        leg of at least l_min/2 when it has a bend (so that chaining paths at their poses keeps the
        l_min rule between bends).

        Family, tried in order and the shortest kept:
        - straight, when d_a = d_b and p_b lies ahead on the line;
        - one bend, when the two tangent lines meet at a corner with legs >= tangent length + l_min/2;
        - two bends (bend – straight – bend, each bend in its own plane), the shortest found; each of
          the two bends turns by at most π - 0.01 rad (tighter hairpins make the corner form
          ill-conditioned), and the straight between the arcs is at least l_min.
        The two-bend search works in the corner form: corners c1 = p_a + t1·d_a, c2 = p_b - t2·d_b. It
        starts from the minimal legs (t_i = T_i + l_min/2, solved by Newton's method), grows the legs along
        three rays when that fails (e.g. the goal behind the start), then minimises over the extra leg
        lengths by line searches (e1, e2, then a pattern move) on the analytic gradient. The search is
        local: on rare pairs (1 in 300 random 3-D pairs, 2 in 126 planar ones in the tests, where the
        other basin puts the near-hairpin at the other bend) the result is up to 0.2 % longer than the
        best member of the family. One bend is taken whenever it is feasible,
        with the allowed radius that gives the shortest route (the largest that fits).
        Deterministic: the same inputs give the same path bit for bit. Thread-safe (const). */
    class Steering
    {
    public:
        explicit Steering(ManufacturingRules rules);

        const ManufacturingRules &rules() const { return rules_; }

        /** \brief Steers from \e a to \e b. Directions must be unit length (as Pose::make gives).
            \throws InvalidArgument on non-finite or zero-length input. */
        SteeredPath steer(const Pose &a, const Pose &b) const;

        /** \brief Length of the steered path; +inf when not connected. */
        double distance(const Pose &a, const Pose &b) const { return steer(a, b).length; }

    private:
        ManufacturingRules rules_;
    };
}  // namespace flexroute

#endif
