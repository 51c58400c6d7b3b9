#include "flexroute/statespace/RouteMotionValidator.h"

#include <algorithm>
#include <string>
#include <vector>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        // Below this turning angle a cut bend is replaced by its straight in-leg continuation (the
        // position error is below radius · angle² / 2, far under kGeometryTolerance for any radius).
        constexpr double kNegligibleAngle = 1e-8;

        const RouteStateSpace *requireRouteSpace(const ompl::base::SpaceInformation *si)
        {
            if (si == nullptr)
                throw InvalidArgument("RouteMotionValidator: space information is null");
            const auto *space = dynamic_cast<const RouteStateSpace *>(si->getStateSpace().get());
            if (space == nullptr)
                throw InvalidArgument("RouteMotionValidator: state space '" + si->getStateSpace()->getName() +
                                      "' is not a flexroute::RouteStateSpace");
            return space;
        }

        /** The first \e length (0 < length < segment.length()) of \e segment. */
        ConstructionSegment cutSegment(const ConstructionSegment &segment, double length)
        {
            if (segment.isLine() || length <= segment.legIn())
                return ConstructionSegment::line(segment.start(), segment.startDirection(), length);
            const double arcLength = segment.length() - segment.legIn() - segment.legOut();
            const double alongArc = length - segment.legIn();
            if (alongArc < arcLength)
            {
                if (alongArc / segment.radius() <= kNegligibleAngle)
                    return ConstructionSegment::line(segment.start(), segment.startDirection(), length);
                return ConstructionSegment::bend(segment.start(), segment.startDirection(),
                                                 segment.evaluate(length).tangent, segment.radius(), segment.legIn(),
                                                 0.0);
            }
            return ConstructionSegment::bend(segment.start(), segment.startDirection(), segment.endDirection(),
                                             segment.radius(), segment.legIn(), alongArc - arcLength);
        }
    }  // namespace

    RouteMotionValidator::RouteMotionValidator(ompl::base::SpaceInformation *si, CollisionTest isFree)
      : MotionValidator(si), space_(requireRouteSpace(si)), isFree_(std::move(isFree))
    {
    }

    RouteMotionValidator::RouteMotionValidator(const ompl::base::SpaceInformationPtr &si, CollisionTest isFree)
      : RouteMotionValidator(si.get(), std::move(isFree))
    {
    }

    Route RouteMotionValidator::prefix(const Route &route, double length)
    {
        std::vector<ConstructionSegment> segments;
        double remaining = length;
        for (const ConstructionSegment &segment : route.segments())
        {
            if (!(remaining > 0.0))
                break;
            if (remaining >= segment.length())
                segments.push_back(segment);
            else
                segments.push_back(cutSegment(segment, remaining));
            remaining -= segment.length();
        }
        return Route(std::move(segments));
    }

    unsigned int RouteMotionValidator::sampleCount(const SteeredPath &path) const
    {
        return std::max(1u, space_->validSegmentCountOfLength(path.length));
    }

    unsigned int RouteMotionValidator::firstInvalidSample(const ompl::base::State *s1, const ompl::base::State *s2,
                                                          const SteeredPath &path, unsigned int n) const
    {
        ompl::base::State *probe = si_->allocState();
        unsigned int j = 1;
        for (; j < n; ++j)
        {
            space_->interpolateAlong(s1, s2, path, static_cast<double>(j) / n, probe);
            if (!si_->isValid(probe))
                break;
        }
        si_->freeState(probe);
        return j;
    }

    bool RouteMotionValidator::isPathFree(const ompl::base::State *s1, const ompl::base::State *s2,
                                          const SteeredPath &path, const Route &route) const
    {
        if (isFree_)
            return isFree_(route);
        const unsigned int n = sampleCount(path);
        return firstInvalidSample(s1, s2, path, n) == n;
    }

    bool RouteMotionValidator::isSteeredMotionValid(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const SteeredPath path = space_->steer(s1, s2);
        if (!path.connected())
            return false;
        if (path.count == 0)
            return true;  // identical poses: nothing to sweep
        const Route route = path.toRoute();
        return route.checkManufacturing(space_->rules()).empty() && isPathFree(s1, s2, path, route);
    }

    bool RouteMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const bool valid = si_->isValid(s2) && si_->isValid(s1) && isSteeredMotionValid(s1, s2);
        if (valid)
            ++valid_;
        else
            ++invalid_;
        return valid;
    }

    bool RouteMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                           std::pair<ompl::base::State *, double> &lastValid) const
    {
        const auto reportStart = [&]() {
            if (lastValid.first != nullptr && lastValid.first != s1)
                si_->copyState(lastValid.first, s1);
            lastValid.second = 0.0;
            ++invalid_;
            return false;
        };

        if (!si_->isValid(s1))
            return reportStart();
        const SteeredPath path = space_->steer(s1, s2);
        if (!path.connected())
            return reportStart();
        const bool endValid = si_->isValid(s2);
        if (path.count == 0)
        {
            if (endValid)
            {
                ++valid_;
                return true;
            }
            return reportStart();
        }
        const Route route = path.toRoute();
        if (!route.checkManufacturing(space_->rules()).empty())
            return reportStart();

        // Sample j = 0..n at arc length j/n · L; sample 0 is s1 (valid), sample n is s2.
        // With a collision test the states along the route are only sampled when it reports a collision.
        const unsigned int n = sampleCount(path);
        unsigned int firstInvalidInside = isFree_ ? n : firstInvalidSample(s1, s2, path, n);
        const bool routeFree = isFree_ ? isFree_(route) : firstInvalidInside == n;
        if (routeFree && endValid)
        {
            ++valid_;
            return true;
        }
        if (isFree_)
            firstInvalidInside = firstInvalidSample(s1, s2, path, n);
        const unsigned int firstInvalid = firstInvalidInside < n ? firstInvalidInside : (endValid ? n + 1 : n);

        // Largest sample index whose route prefix is free, among the samples before the first invalid
        // state. Freeness is monotone in the prefix length, so bisect. Without a collision test the
        // samples are the test.
        unsigned int best = std::min(firstInvalid - 1, n);
        if (!routeFree && isFree_)
        {
            unsigned int low = 0;  // the empty prefix is free
            unsigned int high = std::min(best, n - 1);
            while (low < high)
            {
                const unsigned int middle = low + (high - low + 1) / 2;
                if (isFree_(prefix(route, route.length() * middle / n)))
                    low = middle;
                else
                    high = middle - 1;
            }
            best = low;
        }

        // Planners (KPIECE, for one) add the last valid state to their tree as the motion s1 -> state,
        // i.e. the route steered to it, which is not the prefix checked above. Accept a state only when
        // that motion is valid itself; otherwise back off towards s1.
        ompl::base::State *candidate = si_->allocState();
        for (; best > 0; best /= 2)
        {
            space_->interpolateAlong(s1, s2, path, static_cast<double>(best) / n, candidate);
            if (si_->isValid(candidate) && isSteeredMotionValid(s1, candidate))
                break;
        }
        const double t = static_cast<double>(best) / n;
        if (lastValid.first != nullptr)
        {
            if (best > 0)
                si_->copyState(lastValid.first, candidate);
            else if (lastValid.first != s1)
                si_->copyState(lastValid.first, s1);
        }
        si_->freeState(candidate);
        lastValid.second = t;
        ++invalid_;
        return false;
    }
}  // namespace flexroute
