#include "flexroute/statespace/RouteStateSpace.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Tolerance.h"

namespace flexroute
{
    namespace
    {
        constexpr double kUnitNormSlack = 1e-12;
        // [mm] keeps forward-snapped states clear of Steering's l_min/2 leg tests.
        constexpr double kSteerableMargin = 1e-6;

        std::atomic<std::uint64_t> nextInstanceId{1};

        using PairKey = std::array<double, 12>;

        void writeKey(const ompl::base::State *state, double *out)
        {
            const auto *pose = state->as<PoseStateSpace::StateType>();
            std::memcpy(out, pose->position().values, 3 * sizeof(double));
            std::memcpy(out + 3, pose->direction().values, 3 * sizeof(double));
        }

        /** The last steered pair of this thread: which space, which coordinates, which path. */
        struct InterpolationCache
        {
            std::uint64_t owner{0};
            PairKey key{};
            SteeredPath path;
        };

        InterpolationCache &threadCache()
        {
            thread_local InterpolationCache cache;
            return cache;
        }

        void storePoint(ompl::base::State *state, const CurvePoint &point)
        {
            auto *pose = state->as<PoseStateSpace::StateType>();
            double *p = pose->position().values;
            double *d = pose->direction().values;
            for (int i = 0; i < 3; ++i)
            {
                p[i] = point.position[i];
                d[i] = point.tangent[i];
            }
        }

        CurvePoint evaluatePath(const SteeredPath &path, double s)
        {
            for (int i = 0; i < path.count - 1; ++i)
            {
                const double length = path.segments[i].length();
                if (s <= length)
                    return path.segments[i].evaluate(s);
                s -= length;
            }
            return path.segments[path.count - 1].evaluate(s);
        }
    }  // namespace

    RouteStateSpace::RouteStateSpace(const ManufacturingRules &rules, double directionWeight)
      : PoseStateSpace(directionWeight), steering_(rules), instanceId_(nextInstanceId.fetch_add(1))
    {
        setName("Route" + getName());
        type_ = ompl::base::STATE_SPACE_TYPE_COUNT + 3;
    }

    Pose RouteStateSpace::steeringPose(const ompl::base::State *state)
    {
        Pose pose = getPose(state);
        requireFinite(pose.position, "route state position");
        if (!(std::abs(pose.direction.squaredNorm() - 1.0) <= kUnitNormSlack))
            pose.direction = normalizedDirection(pose.direction, "route state direction");
        return pose;
    }

    SteeredPath RouteStateSpace::steer(const ompl::base::State *state1, const ompl::base::State *state2) const
    {
        return steering_.steer(steeringPose(state1), steeringPose(state2));
    }

    Route RouteStateSpace::steeredRoute(const ompl::base::State *state1, const ompl::base::State *state2) const
    {
        return steer(state1, state2).toRoute();
    }

    double RouteStateSpace::distance(const ompl::base::State *state1, const ompl::base::State *state2) const
    {
        return steer(state1, state2).length;
    }

    const SteeredPath &RouteStateSpace::cachedPath(const ompl::base::State *from, const ompl::base::State *to) const
    {
        PairKey key;
        writeKey(from, key.data());
        writeKey(to, key.data() + 6);
        InterpolationCache &cache = threadCache();
        // Bitwise comparison: the cache answers only for exactly the same coordinates.
        if (cache.owner != instanceId_ || std::memcmp(cache.key.data(), key.data(), sizeof key) != 0)
        {
            cache.path = steer(from, to);
            cache.key = key;
            cache.owner = instanceId_;
        }
        return cache.path;
    }

    void RouteStateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                      ompl::base::State *state) const
    {
        if (t <= 0.0)
            copyState(state, from);
        else if (t >= 1.0)
            copyState(state, to);
        else
        {
            // The cached path is read only after steering; writing state (which may alias from/to)
            // cannot invalidate it.
            const SteeredPath &path = cachedPath(from, to);
            interpolateWithMode(from, to, path, t, state);
        }
    }

    void RouteStateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                      bool &firstTime, SteeredPath &path, ompl::base::State *state) const
    {
        if (firstTime)
        {
            path = steer(from, to);
            firstTime = false;
        }
        interpolateWithMode(from, to, path, t, state);
    }

    double RouteStateSpace::interpolationArcLength(const SteeredPath &path, const Pose &to, double t) const
    {
        if (!path.connected() || path.count == 0)
            return 0.0;
        const double wanted = std::clamp(t, 0.0, 1.0) * path.length;
        if (mode_ == InterpolationMode::Exact)
            return wanted;

        // Arc length intervals that are not steerable tails: each arc with l_min/2 on either side,
        // widened by a margin so that Steering's leg tests are not decided by rounding.
        const double half = 0.5 * rules().minStraightLength() + kSteerableMargin;
        std::array<std::pair<double, double>, 3> unsteerable{};
        int arcs = 0;
        double offset = 0.0;
        for (int i = 0; i < path.count; ++i)
        {
            const ConstructionSegment &segment = path.segments[i];
            if (segment.isBend())
                unsteerable[arcs++] = {offset + segment.legIn() - half,
                                       offset + segment.length() - segment.legOut() + half};
            offset += segment.length();
        }

        // Candidates in order: t·L moved out of the intervals, then the end of each later interval;
        // the first one from which Steering keeps the promise d(point, to) <= L - s wins, else L.
        const double tolerance = kGeometryTolerance * std::max(1.0, path.length);
        double s = wanted;
        int next = 0;
        while (true)
        {
            for (; next < arcs && s > unsteerable[next].first; ++next)
                s = std::max(s, unsteerable[next].second);
            if (s >= path.length - kSteerableMargin)
                return path.length;
            const CurvePoint point = evaluatePath(path, s);
            if (steering_.steer(Pose{point.position, point.tangent}, to).length <= path.length - s + tolerance)
                return s;
            if (next >= arcs)
                return path.length;
            s = unsteerable[next].second;
        }
    }

    void RouteStateSpace::interpolateWithMode(const ompl::base::State *from, const ompl::base::State *to,
                                              const SteeredPath &path, double t, ompl::base::State *state) const
    {
        if (mode_ == InterpolationMode::Exact || t <= 0.0 || t >= 1.0 || !path.connected() || path.count == 0)
        {
            interpolateAlong(from, to, path, t, state);
            return;
        }
        const double s = interpolationArcLength(path, steeringPose(to), t);
        interpolateAlong(from, to, path, s >= path.length ? 1.0 : s / path.length, state);
    }

    void RouteStateSpace::interpolateAlong(const ompl::base::State *from, const ompl::base::State *to,
                                           const SteeredPath &path, double t, ompl::base::State *state) const
    {
        if (t >= 1.0 && path.connected())
        {
            copyState(state, to);
            return;
        }
        if (t <= 0.0 || path.count == 0)
        {
            copyState(state, from);  // also unconnected and identical pairs
            return;
        }
        storePoint(state, evaluatePath(path, t * path.length));
    }

    unsigned int RouteStateSpace::validSegmentCount(const ompl::base::State *state1,
                                                    const ompl::base::State *state2) const
    {
        return validSegmentCountOfLength(distance(state1, state2));
    }

    unsigned int RouteStateSpace::validSegmentCountOfLength(double length) const
    {
        const double segment = getLongestValidSegmentLength();
        if (!(segment > 0.0) || !std::isfinite(segment))
            throw InvalidArgument("RouteStateSpace::validSegmentCount: longest valid segment is " +
                                  formatNumber(segment) + "; bound the position and call setup() first");
        if (!std::isfinite(length))
            return longestValidSegmentCountFactor_;
        const double limit = static_cast<double>(std::numeric_limits<unsigned int>::max() /
                                                 std::max(1u, longestValidSegmentCountFactor_));
        const double segments = std::min(std::ceil(length / segment), limit);
        return longestValidSegmentCountFactor_ * static_cast<unsigned int>(segments);
    }

    void RouteStateSpace::sanityChecks() const
    {
        const double zero = std::numeric_limits<double>::epsilon();
        const double eps = std::numeric_limits<float>::epsilon();
        const unsigned int flags =
            ~static_cast<unsigned int>(STATESPACE_INTERPOLATION | STATESPACE_TRIANGLE_INEQUALITY |
                                       STATESPACE_DISTANCE_BOUND | STATESPACE_DISTANCE_SYMMETRIC);
        StateSpace::sanityChecks(zero, eps, flags);
    }
}  // namespace flexroute
