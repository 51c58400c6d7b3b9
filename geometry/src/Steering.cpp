#include "flexroute/geometry/Steering.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Tolerance.h"

namespace flexroute
{
    namespace
    {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        /** Turning angles must stay inside (kAngleMargin, π - kAngleMargin), as ConstructionSegment requires. */
        constexpr double kAngleMargin = 2e-9;
        /** Two-bend turning angles stay below π - kTwoBendAngleCap: beyond it the corner form is
            ill-conditioned (T = r·tan(θ/2) > 200 r, and round-off in θ would break the leg rules). */
        constexpr double kTwoBendAngleCap = 0.01;
        /** Two tangent lines "meet" when they pass closer than this, relative to the problem's scale:
            poses taken from a steered route carry round-off of that order, and treating them as skew
            would send them to the two-bend search for a needlessly long detour. The end point is
            snapped, so the route still ends exactly at p_b. */
        constexpr double kMeetTolerance = 1e-9;

        /** The problem in the frame of one steering call: w = p_b - p_a, the two unit directions, and the
            leg rules h = l_min/2 (end legs) and l = l_min (between the arcs). */
        struct Problem
        {
            Eigen::Vector3d w;
            Eigen::Vector3d da;
            Eigen::Vector3d db;
            double k;  // da·db
            double h;
            double l;
            double scale;
        };

        /** tan(θ/2) from cos θ and sin θ >= 0, stable over the whole range. */
        double halfAngleTangent(double c, double s)
        {
            return c >= 0.0 ? s / (1.0 + c) : (1.0 - c) / s;
        }

        /** The two-bend polyline p_a -> c1 -> c2 -> p_b with corner distances t1 (from p_a) and t2 (to p_b),
            and everything derived from it for radii r1, r2. */
        struct TwoBendState
        {
            double t1{0.0};
            double t2{0.0};
            Eigen::Vector3d m{Eigen::Vector3d::UnitX()};
            double d{0.0};  // |c2 - c1|
            double c1{0.0}, s1{0.0}, c2{0.0}, s2{0.0};
            double theta1{0.0}, theta2{0.0};
            double tan1{0.0}, tan2{0.0};  // tangent lengths
            double length{kInfinity};
            bool valid{false};  // geometry defined and both angles inside the allowed range
        };

        TwoBendState evaluateCorners(const Problem &p, double r1, double r2, double t1, double t2)
        {
            TwoBendState st;
            st.t1 = t1;
            st.t2 = t2;
            const Eigen::Vector3d v = p.w - t1 * p.da - t2 * p.db;
            st.d = v.norm();
            if (!(st.d > 1e-12 * p.scale))
                return st;
            st.m = v / st.d;
            st.c1 = p.da.dot(st.m);
            st.c2 = st.m.dot(p.db);
            st.s1 = p.da.cross(st.m).norm();
            st.s2 = st.m.cross(p.db).norm();
            st.theta1 = std::atan2(st.s1, st.c1);
            st.theta2 = std::atan2(st.s2, st.c2);
            if (!(st.theta1 > kAngleMargin && st.theta1 < kPi - kTwoBendAngleCap && st.theta2 > kAngleMargin &&
                  st.theta2 < kPi - kTwoBendAngleCap))
                return st;
            st.tan1 = r1 * halfAngleTangent(st.c1, st.s1);
            st.tan2 = r2 * halfAngleTangent(st.c2, st.s2);
            st.length = t1 + t2 + st.d - 2.0 * (st.tan1 + st.tan2) + r1 * st.theta1 + r2 * st.theta2;
            st.valid = std::isfinite(st.length);
            return st;
        }

        /** Slack allowed on the leg rules when solving (the segments clamp legs at 0 within 1e-9). */
        double ruleSlack(const Problem &p)
        {
            return 1e-12 * p.scale;
        }

        bool middleStraightHolds(const Problem &p, const TwoBendState &st)
        {
            return st.d - st.tan1 - st.tan2 - p.l >= -ruleSlack(p);
        }

        /** Derivatives of the tangent lengths with respect to t1, t2 (differentiating m = v/|v|, v = w - t1·d_a - t2·d_b:
            dT1/dt1 = T1/D, dT1/dt2 = r1 (k - c1 c2) / (s1 (1 + c1) D), symmetric for T2). */
        struct TangentJacobian
        {
            double dT1dt1, dT1dt2, dT2dt1, dT2dt2;
        };

        TangentJacobian tangentJacobian(const Problem &p, double r1, double r2, const TwoBendState &st)
        {
            const double cross = (p.k - st.c1 * st.c2) / st.d;
            return {st.tan1 / st.d, r1 * cross / (st.s1 * (1.0 + st.c1)), r2 * cross / (st.s2 * (1.0 + st.c2)),
                    st.tan2 / st.d};
        }

        /** Solves t1 = h + e1 + T1(t1, t2), t2 = h + e2 + T2(t1, t2) by Newton's method from \e guess (or
            from below when the guess is invalid); the smallest root is found when started from below. */
        bool solveLegs(const Problem &p, double r1, double r2, double e1, double e2, TwoBendState &st)
        {
            double t1 = p.h + e1;
            double t2 = p.h + e2;
            if (st.valid && st.t1 >= t1 && st.t2 >= t2)
            {
                t1 = st.t1;
                t2 = st.t2;
            }
            const double tolerance = 1e-13 * p.scale;
            for (int iteration = 0; iteration < 40; ++iteration)
            {
                st = evaluateCorners(p, r1, r2, t1, t2);
                if (!st.valid)
                    return false;
                const double res1 = t1 - p.h - e1 - st.tan1;
                const double res2 = t2 - p.h - e2 - st.tan2;
                if (std::abs(res1) <= tolerance && std::abs(res2) <= tolerance)
                    return true;
                const TangentJacobian jt = tangentJacobian(p, r1, r2, st);
                const double j11 = 1.0 - jt.dT1dt1, j12 = -jt.dT1dt2, j21 = -jt.dT2dt1, j22 = 1.0 - jt.dT2dt2;
                const double det = j11 * j22 - j12 * j21;
                if (!(std::abs(det) > 1e-14))
                    return false;
                const double step1 = (j22 * res1 - j12 * res2) / det;
                const double step2 = (j11 * res2 - j21 * res1) / det;
                t1 -= step1;
                t2 -= step2;
                if (!(t1 >= p.h + e1 - tolerance) || !(t2 >= p.h + e2 - tolerance) || t1 + t2 > 1e6 * p.scale)
                    return false;
            }
            return false;
        }

        /** The reduced objective: the two-bend length as a function of the extra leg lengths (e1, e2) >= 0,
            with its gradient (implicit differentiation through solveLegs). +inf when infeasible. */
        struct ReducedPoint
        {
            double e1{0.0}, e2{0.0};
            double value{kInfinity};
            double g1{0.0}, g2{0.0};
            double margin{kNaN};  // D - T1 - T2 - l_min when the legs were solved (negative: infeasible)
            TwoBendState state;
        };

        bool reducedEvaluate(const Problem &p, double r1, double r2, double e1, double e2, ReducedPoint &point,
                             const TwoBendState *guess)
        {
            point.e1 = e1;
            point.e2 = e2;
            point.value = kInfinity;
            TwoBendState st;
            if (guess != nullptr)
                st = *guess;
            point.margin = kNaN;
            if (!solveLegs(p, r1, r2, e1, e2, st))
                return false;
            point.margin = st.d - st.tan1 - st.tan2 - p.l;
            point.state = st;  // kept when only the middle straight fails, as a warm start for continuation
            if (!middleStraightHolds(p, st))
                return false;
            const TangentJacobian jt = tangentJacobian(p, r1, r2, st);
            const double d = st.d;
            const double cross = p.k - st.c1 * st.c2;
            // Partial derivatives of the length with t1, t2 (corners moving along the two tangent lines).
            const double dTheta1dt1 = st.s1 / d;
            const double dTheta1dt2 = cross / (st.s1 * d);
            const double dTheta2dt1 = cross / (st.s2 * d);
            const double dTheta2dt2 = st.s2 / d;
            const double dl1 = 1.0 - st.c1 - 2.0 * (jt.dT1dt1 + jt.dT2dt1) + r1 * dTheta1dt1 + r2 * dTheta2dt1;
            const double dl2 = 1.0 - st.c2 - 2.0 * (jt.dT1dt2 + jt.dT2dt2) + r1 * dTheta1dt2 + r2 * dTheta2dt2;
            // dt/de = J^-1 with J = I - dT/dt, so dL/de = J^-T dL/dt.
            const double j11 = 1.0 - jt.dT1dt1, j12 = -jt.dT1dt2, j21 = -jt.dT2dt1, j22 = 1.0 - jt.dT2dt2;
            const double det = j11 * j22 - j12 * j21;
            point.g1 = (j22 * dl1 - j21 * dl2) / det;
            point.g2 = (j11 * dl2 - j12 * dl1) / det;
            point.value = st.length;
            point.state = st;
            return std::isfinite(point.g1) && std::isfinite(point.g2);
        }

        /** Where a step along a search line lands. */
        enum class Slope
        {
            Infeasible,  ///< reducedEvaluate fails (no legs, too short a middle straight, no finite gradient)
            Descending,  ///< feasible, the directional derivative < 0
            Ascending    ///< feasible, the directional derivative >= 0
        };

        /** The bracket end that moved last (Illinois halves the other end's value when one end moves twice). */
        enum class BracketEnd
        {
            None,
            Left,
            Right
        };

        /** Minimises the reduced objective along the direction (u1, u2) through \e current, keeping
            e >= 0: brackets the point where it stops descending (a zero of the directional derivative or
            the edge of the feasible set), then closes the bracket by regula falsi (Illinois) on the
            derivative, or on the middle-straight margin at the edge, bisecting otherwise. Keeps the best
            feasible point seen. Deterministic. */
        void lineMinimise(const Problem &p, double r1, double r2, double u1, double u2, ReducedPoint &current)
        {
            double slope0 = current.g1 * u1 + current.g2 * u2;
            if (slope0 > 0.0)
            {
                u1 = -u1;
                u2 = -u2;
                slope0 = -slope0;
            }
            if (!(slope0 < 0.0))
                return;
            // Largest step before a coordinate reaches 0.
            double stepMax = kInfinity;
            if (u1 < 0.0)
                stepMax = std::min(stepMax, current.e1 / -u1);
            if (u2 < 0.0)
                stepMax = std::min(stepMax, current.e2 / -u2);
            if (!(stepMax > 0.0))
                return;
            const ReducedPoint origin = current;
            ReducedPoint best = current;
            ReducedPoint probe;
            double derivative = kNaN, margin = kNaN;
            auto classify = [&](double step) {
                const double e1 = step == stepMax && u1 < 0.0 && origin.e1 / -u1 == stepMax
                                      ? 0.0
                                      : std::max(0.0, origin.e1 + step * u1);
                const double e2 = step == stepMax && u2 < 0.0 && origin.e2 / -u2 == stepMax
                                      ? 0.0
                                      : std::max(0.0, origin.e2 + step * u2);
                const bool ok = reducedEvaluate(p, r1, r2, e1, e2, probe, &best.state);
                margin = probe.margin;
                if (!ok)
                    return Slope::Infeasible;
                if (probe.value < best.value)
                    best = probe;
                derivative = probe.g1 * u1 + probe.g2 * u2;
                return derivative < 0.0 ? Slope::Descending : Slope::Ascending;
            };
            double left = 0.0, right = kInfinity;
            double gLeft = slope0, gRight = kNaN;
            double mLeft = origin.margin, mRight = kNaN;
            double step = std::min(stepMax, std::max(0.05 * p.scale, 0.5 * (origin.e1 + origin.e2)));
            for (int expand = 0; expand < 40; ++expand)
            {
                const double x = std::min(left + step, stepMax);
                const Slope slope = classify(x);
                if (slope == Slope::Descending)
                {
                    left = x;
                    gLeft = derivative;
                    mLeft = margin;
                    if (x >= stepMax)
                        break;  // still descending at the bound e_i = 0
                    step *= 2.0;
                    continue;
                }
                right = x;
                gRight = slope == Slope::Ascending ? derivative : kNaN;
                mRight = margin;
                break;
            }
            if (!std::isfinite(right))
            {
                current = best;
                return;
            }
            BracketEnd movedLast = BracketEnd::None;
            for (int iteration = 0; iteration < 80 && right - left > 1e-9 * p.scale; ++iteration)
            {
                const double width = right - left;
                double x = 0.5 * (left + right);
                if (std::isfinite(gRight))
                    x = left + width * (-gLeft) / (gRight - gLeft);
                else if (std::isfinite(mRight) && mLeft >= 0.0 && mRight < 0.0)
                    x = left + width * mLeft / (mLeft - mRight);  // the edge: zero of the smooth margin
                x = std::clamp(x, left + 1e-3 * width, right - 1e-3 * width);
                const Slope slope = classify(x);
                if (slope == Slope::Ascending && std::abs(derivative) < 1e-12)
                    break;
                if (slope != Slope::Infeasible && !std::isfinite(gRight) && std::abs(margin) < 1e-11 * p.scale)
                    break;  // on the edge of the feasible set, to round-off
                if (slope == Slope::Descending)
                {
                    left = x;
                    gLeft = derivative;
                    mLeft = margin;
                    if (movedLast == BracketEnd::Left)
                    {
                        gRight *= 0.5;
                        mRight *= 0.5;
                    }
                    movedLast = BracketEnd::Left;
                }
                else
                {
                    right = x;
                    gRight = slope == Slope::Ascending ? derivative : kNaN;
                    mRight = margin;
                    if (movedLast == BracketEnd::Right)
                    {
                        gLeft *= 0.5;
                        mLeft *= 0.5;
                    }
                    movedLast = BracketEnd::Right;
                }
            }
            current = best;
        }

        /** Descent from a feasible \e point: line searches along e1, e2 and then along the round's total
            move (a pattern move that follows curved valleys), until the projected gradient vanishes or a
            round stops improving. */
        void descend(const Problem &p, double r1, double r2, ReducedPoint &point)
        {
            for (int round = 0; round < 6; ++round)
            {
                const double before = point.value;
                const double e1 = point.e1, e2 = point.e2;
                const double tiny = 1e-9;
                const bool stationary1 = (point.g1 >= 0.0 && point.e1 <= 0.0) || std::abs(point.g1) < tiny;
                const bool stationary2 = (point.g2 >= 0.0 && point.e2 <= 0.0) || std::abs(point.g2) < tiny;
                if (stationary1 && stationary2)
                    break;
                lineMinimise(p, r1, r2, 1.0, 0.0, point);
                lineMinimise(p, r1, r2, 0.0, 1.0, point);
                const double d1 = point.e1 - e1, d2 = point.e2 - e2;
                const double move = std::hypot(d1, d2);
                if (move > 1e-9 * p.scale && d1 != 0.0 && d2 != 0.0)
                    lineMinimise(p, r1, r2, d1 / move, d2 / move, point);
                if (!(point.value < before - 1e-12 * p.scale))
                    break;
            }
        }

        /** How a ray in (e1, e2) is grown: Newton warm-started from the previous root (stays on the
            minimal-leg root's branch), or solved from below at every step (the small-angle branch). */
        enum class RayGrowth
        {
            Continuation,
            FromBelow
        };

        /** The shortest two-bend polyline for radii r1, r2 found, or an invalid state. Starts from the
            minimal legs; when they fail (e.g. the goal behind the start) each of three rays in (e1, e2) —
            both legs, the first, the second — is grown until feasible, and the best descent is kept
            (the feasible set need not be connected, so one start is not enough). */
        TwoBendState solveTwoBend(const Problem &p, double r1, double r2)
        {
            ReducedPoint minimal;
            if (reducedEvaluate(p, r1, r2, 0.0, 0.0, minimal, nullptr))
            {
                descend(p, r1, r2, minimal);
                return minimal.state;
            }
            // Grow along three rays: first by continuation from the minimal-leg root (warm starts keep
            // Newton on that branch of roots); if no ray gets feasible so, again solving from below at
            // every step (the small-angle branch). The first feasible point of each ray is descended
            // from and the best kept.
            const bool minimalSolved = minimal.state.valid;
            const double base = 1e-3 * p.scale;
            const double rays[3][2] = {{1.0, 1.0}, {1.0, 0.0}, {0.0, 1.0}};
            std::array<ReducedPoint, 3> starts;
            int found = 0;
            for (const RayGrowth growth : {RayGrowth::Continuation, RayGrowth::FromBelow})
            {
                if (found > 0)
                    break;
                if (growth == RayGrowth::Continuation && !minimalSolved)
                    continue;  // no root to continue from
                for (const auto &ray : rays)
                {
                    ReducedPoint candidate;
                    TwoBendState previous = minimal.state;
                    bool feasible = false;
                    for (int grow = 0; grow < 32 && !feasible; ++grow)
                    {
                        const double e = base * std::ldexp(1.0, grow);
                        const TwoBendState *guess =
                            growth == RayGrowth::Continuation && previous.valid ? &previous : nullptr;
                        feasible = reducedEvaluate(p, r1, r2, e * ray[0], e * ray[1], candidate, guess);
                        previous = candidate.state;
                        if (growth == RayGrowth::Continuation && !previous.valid)
                            break;  // the branch ended
                    }
                    if (feasible)
                        starts[static_cast<std::size_t>(found++)] = candidate;
                }
            }
            // Descend from the two best starts (ordered by length; ties keep the ray order).
            std::stable_sort(starts.begin(), starts.begin() + found,
                             [](const ReducedPoint &x, const ReducedPoint &y) { return x.value < y.value; });
            ReducedPoint best;
            for (int i = 0; i < std::min(found, 1); ++i)
            {
                ReducedPoint candidate = starts[static_cast<std::size_t>(i)];
                descend(p, r1, r2, candidate);
                if (candidate.value < best.value - 1e-12 * p.scale)
                    best = candidate;
            }
            return best.state;
        }
    }  // namespace

    Route SteeredPath::toRoute() const
    {
        Route route;
        for (int i = 0; i < count; ++i)
            route.append(segments[static_cast<std::size_t>(i)]);
        return route;
    }

    Steering::Steering(ManufacturingRules rules) : rules_(std::move(rules))
    {
    }

    namespace
    {
        bool tryStraight(const Problem &p, const Eigen::Vector3d &pa, const Eigen::Vector3d &pb, SteeredPath &path)
        {
            if (!((p.da - p.db).norm() <= kGeometryTolerance))
                return false;
            const double along = p.w.dot(p.da);
            if (!(along > 0.0) || !((p.w - along * p.da).norm() <= kGeometryTolerance))
                return false;
            path.kind = SteeredPath::Kind::Straight;
            path.count = 1;
            path.segments[0] = ConstructionSegment::line(pa, p.da, along).withEnds(pa, pb);
            path.length = path.segments[0].length();
            return true;
        }

        bool tryOneBend(const Problem &p, const std::vector<double> &radii, const Eigen::Vector3d &pa,
                        const Eigen::Vector3d &pb, SteeredPath &path)
        {
            const double det = 1.0 - p.k * p.k;
            if (!(det > 1e-15))
                return false;
            const double wa = p.w.dot(p.da);
            const double wb = p.w.dot(p.db);
            const double t = (wa - p.k * wb) / det;
            const double u = (wb - p.k * wa) / det;
            if ((p.w - t * p.da - u * p.db).norm() > kMeetTolerance * p.scale)
                return false;
            const double theta = std::atan2(p.da.cross(p.db).norm(), p.k);
            if (!(theta > kAngleMargin && theta < kPi - kAngleMargin))
                return false;
            const double halfTan = std::tan(0.5 * theta);
            double bestLength = kInfinity;
            double bestRadius = 0.0;
            for (double r : radii)
            {
                const double tangent = r * halfTan;
                const double need = tangent + p.h - ruleSlack(p);
                if (t < need || u < need)
                    continue;
                const double length = t + u - 2.0 * tangent + r * theta;
                if (length < bestLength)
                {
                    bestLength = length;
                    bestRadius = r;
                }
            }
            if (!std::isfinite(bestLength))
                return false;
            const Eigen::Vector3d corner = pa + t * p.da;
            path.kind = SteeredPath::Kind::OneBend;
            path.count = 1;
            path.segments[0] =
                ConstructionSegment::bendAtCorner(corner, p.da, p.db, bestRadius, t, u).withEnds(pa, pb);
            path.length = path.segments[0].length();
            return true;
        }

        void buildTwoBend(const Problem &p, const TwoBendState &st, double r1, double r2, const Eigen::Vector3d &pa,
                          const Eigen::Vector3d &pb, SteeredPath &path)
        {
            const Eigen::Vector3d c1 = pa + st.t1 * p.da;
            const Eigen::Vector3d c2 = pb - st.t2 * p.db;
            const ConstructionSegment first = ConstructionSegment::bendAtCorner(c1, p.da, st.m, r1, st.t1, st.tan1 + p.h);
            ConstructionSegment last = ConstructionSegment::bendAtCorner(c2, st.m, p.db, r2, st.tan2 + p.h, st.t2);
            const double middle = std::max(0.0, st.d - st.tan1 - st.tan2 - p.l);
            const ConstructionSegment firstSnapped = first.withEnds(pa, first.end());
            const ConstructionSegment line = ConstructionSegment::line(firstSnapped.end(), st.m, middle);
            last = last.withEnds(line.end(), pb);
            path.kind = SteeredPath::Kind::TwoBend;
            path.count = 3;
            path.segments[0] = firstSnapped;
            path.segments[1] = line;
            path.segments[2] = last;
            path.length = 0.0;
            for (int i = 0; i < 3; ++i)
                path.length += path.segments[static_cast<std::size_t>(i)].length();
        }
    }  // namespace

    SteeredPath Steering::steer(const Pose &a, const Pose &b) const
    {
        requireFinite(a.position, "start position");
        requireFinite(b.position, "goal position");
        Problem p;
        p.da = normalizedDirection(a.direction, "start direction");
        p.db = normalizedDirection(b.direction, "goal direction");
        p.w = b.position - a.position;
        p.k = std::clamp(p.da.dot(p.db), -1.0, 1.0);
        p.l = rules_.minStraightLength();
        p.h = 0.5 * p.l;
        const std::vector<double> &radii = rules_.bendRadii();
        p.scale = std::max({1.0, p.w.norm(), p.l, radii.back()});

        SteeredPath path;
        if (p.w.norm() <= kGeometryTolerance && (p.da - p.db).norm() <= kGeometryTolerance)
        {
            path.kind = SteeredPath::Kind::Identity;
            path.length = 0.0;
            return path;
        }
        if (tryStraight(p, a.position, b.position, path) || tryOneBend(p, radii, a.position, b.position, path))
            return path;

        TwoBendState best;
        double bestR1 = 0.0, bestR2 = 0.0;
        for (double r1 : radii)
            for (double r2 : radii)
            {
                const TwoBendState st = solveTwoBend(p, r1, r2);
                if (st.valid && st.length < best.length)
                {
                    best = st;
                    bestR1 = r1;
                    bestR2 = r2;
                }
            }
        if (best.valid)
            buildTwoBend(p, best, bestR1, bestR2, a.position, b.position, path);
        return path;
    }
}  // namespace flexroute
