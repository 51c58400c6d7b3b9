#include "flexroute/planners/Roadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        RoutingSettings validated(const RoutingSettings &settings)
        {
            settings.validate();
            return settings;
        }

        /** The roadmap's Eq. 12; φ is the environment's. */
        RoutingCost routingCost(const RoutingEnvironment &environment, const RouteRequest &request,
                                const RoutingSettings &settings)
        {
            if (settings.weights.clearance > 0.0 && !environment.clearanceCost)
                throw InvalidArgument("routing environment: clearanceCost is required when the clearance weight " +
                                      formatNumber(settings.weights.clearance) + " > 0");
            return RoutingCost(settings.weights, request.tubeRadius, settings.quadratureStep(), environment.clearanceCost);
        }

        RouteRequest normalised(RouteRequest request)
        {
            request.validate();
            request.start = Pose::make(request.start.position, request.start.direction);
            request.goal = Pose::make(request.goal.position, request.goal.direction);
            return request;
        }
    }  // namespace

    Roadmap::Roadmap(RoutingEnvironment environment, const RouteRequest &request, const RoutingSettings &settings)
      : environment_(std::move(environment))
      , request_(normalised(request))
      , settings_(validated(settings))
      , grid_(environment_.bounds, settings_.gridSpacing)
      , directions_(settings_.directionResolution)
      , stencil_(directions_, request_.rules, settings_.gridSpacing)
      , steering_(request_.rules)
      , directionCount_(static_cast<std::uint64_t>(directions_.size()))
      , cost_(routingCost(environment_, request_, settings_))
    {
        if (!environment_.isSegmentFree)
            throw InvalidArgument("routing environment: isSegmentFree is required");
        if (!environment_.isPortSegmentFree)
            environment_.isPortSegmentFree = environment_.isSegmentFree;
        if (!grid_.inBounds(request_.start.position))
            throw InvalidArgument("start port is outside the routing bounds");
        if (!grid_.inBounds(request_.goal.position))
            throw InvalidArgument("goal port is outside the routing bounds");
        lowerBound_.resize(directions_.size());
        for (int d = 0; d < directions_.size(); ++d)
            for (const StencilEdge &edge : stencil_.edges(d))
                lowerBound_[d].push_back(settings_.weights.length * edge.length + cost_.bendWeight(edge.segment));
        if (cost_.hasClearanceTerm())
            for (int d = 0; d < directions_.size(); ++d)
                for (const StencilEdge &edge : stencil_.edges(d))
                    quadrature_.add(edge.segment, cost_.quadratureStep());
    }

    double Roadmap::placedClearanceIntegral(std::uint32_t slot, int k) const
    {
        const std::uint64_t node = nodeOfSlot(slot);
        const std::size_t edge = static_cast<std::size_t>(directionOf(node)) *
                                     static_cast<std::size_t>(stencil_.edgesPerDirection()) +
                                 static_cast<std::size_t>(k);
        return quadrature_.integral(edge, grid_.position(grid_.coordinates(pointOf(node))), cost_.clearanceCost());
    }

    std::uint32_t Roadmap::slot(std::uint64_t node)
    {
        bool created = false;
        const std::uint32_t s = table_.insert(node, created);
        if (created)
        {
            slotNode_.push_back(node);
            cacheBlock_.push_back(kNoSlot);
        }
        return s + 2;
    }

    ConstructionSegment Roadmap::placedEdge(std::uint64_t node, int k) const
    {
        const Eigen::Vector3i point = grid_.coordinates(pointOf(node));
        return stencil_.edges(directionOf(node))[k].segment.translated(grid_.position(point));
    }

    std::size_t Roadmap::cacheIndex(std::uint32_t slot, int k)
    {
        const std::size_t perBlock = static_cast<std::size_t>(stencil_.edgesPerDirection());
        std::uint32_t &block = cacheBlock_[slot - 2];
        if (block == kNoSlot)
        {
            block = static_cast<std::uint32_t>(validity_.size() / perBlock);
            validity_.resize(validity_.size() + perBlock, kUnknown);
            if (cost_.hasClearanceTerm())
                clearance_.resize(clearance_.size() + perBlock, 0.0);
        }
        return static_cast<std::size_t>(block) * perBlock + static_cast<std::size_t>(k);
    }

    void Roadmap::costEdge(std::uint32_t slot, int k, std::size_t at)
    {
        const ConstructionSegment segment = placedEdge(nodeOfSlot(slot), k);
        if (!insideBounds(segment))
        {
            validity_[at] = kBlocked;
            return;
        }
        validity_[at] = kCosted;
        if (cost_.hasClearanceTerm())
            clearance_[at] = placedClearanceIntegral(slot, k);
    }

    void Roadmap::testEdge(std::uint32_t slot, int k, std::size_t at)
    {
        const std::uint8_t state = validity_[at];
        if (state == kFree || state == kBlocked)
            return;
        const ConstructionSegment segment = placedEdge(nodeOfSlot(slot), k);
        if (state == kUnknown && !insideBounds(segment))
        {
            validity_[at] = kBlocked;
            return;
        }
        ++edgesChecked_;
        const bool free = environment_.isSegmentFree(segment);
        if (free && state == kUnknown && cost_.hasClearanceTerm())
            clearance_[at] = placedClearanceIntegral(slot, k);
        validity_[at] = free ? kFree : kBlocked;
    }

    double Roadmap::cachedCost(std::uint32_t slot, int k, std::size_t at) const
    {
        if (validity_[at] == kBlocked)
            return kInfinity;
        double cost = lowerBound_[directionOf(nodeOfSlot(slot))][k];
        if (cost_.hasClearanceTerm())
            cost += cost_.clearanceTerm(clearance_[at]);
        return cost;
    }

    double Roadmap::edgeCost(std::uint32_t slot, int k)
    {
        const std::size_t at = cacheIndex(slot, k);
        testEdge(slot, k, at);
        return cachedCost(slot, k, at);
    }

    double Roadmap::untestedEdgeCost(std::uint32_t slot, int k)
    {
        const std::size_t at = cacheIndex(slot, k);
        if (validity_[at] == kUnknown)
            costEdge(slot, k, at);
        return cachedCost(slot, k, at);
    }

    bool Roadmap::edgeFree(std::uint32_t slot, int k)
    {
        const std::size_t at = cacheIndex(slot, k);
        testEdge(slot, k, at);
        return validity_[at] == kFree;
    }

    bool Roadmap::insideBounds(const ConstructionSegment &segment) const
    {
        return grid_.inBounds(segment.start()) && grid_.inBounds(segment.end()) && grid_.inBounds(segment.corner());
    }

    bool Roadmap::connectionFree(const SteeredPath &path, bool isStart) const
    {
        for (int i = 0; i < path.count; ++i)
        {
            const ConstructionSegment &segment = path.segments[i];
            if (!insideBounds(segment))
                return false;
            const bool atPort = isStart ? i == 0 : i == path.count - 1;
            const bool free = atPort ? environment_.isPortSegmentFree(segment) : environment_.isSegmentFree(segment);
            if (!free)
                return false;
        }
        return true;
    }

    std::vector<PortConnection> Roadmap::connectPort(const Pose &port, bool isStart) const
    {
        std::vector<PortConnection> connections;
        const std::optional<Eigen::Vector3i> onGrid = grid_.gridPointAt(port.position);
        const int onDirection = directions_.find(port.direction);
        if (onGrid && onDirection >= 0)
        {
            PortConnection identity;
            identity.node = nodeId(grid_.index(*onGrid), onDirection);
            identity.path.kind = SteeredPath::Kind::Identity;
            identity.path.count = 0;
            identity.path.length = 0.0;
            connections.push_back(identity);
            return connections;
        }

        const double h = grid_.spacing();
        const ManufacturingRules &rules = request_.rules;
        const double reach = settings_.portReach > 0.0
                                 ? settings_.portReach
                                 : 4.0 * h + 2.0 * rules.bendRadii().back() + rules.minStraightLength();
        // Ahead of the start port along its direction; behind the goal port.
        const Eigen::Vector3d ray = isStart ? port.direction : Eigen::Vector3d(-port.direction);
        std::set<std::int64_t> points;
        for (double s = 0.0; s <= reach + 1e-9; s += h / 2.0)
        {
            const Eigen::Vector3i centre = grid_.nearest(port.position + s * ray);
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dz = -1; dz <= 1; ++dz)
                    {
                        const Eigen::Vector3i c = centre + Eigen::Vector3i(dx, dy, dz);
                        if (grid_.contains(c))
                            points.insert(grid_.index(c));
                    }
        }
        std::vector<int> candidateDirections;
        const double cosLimit = std::cos(settings_.portAngle);
        const int nearestDirection = directions_.nearest(port.direction);
        for (int d = 0; d < directions_.size(); ++d)
            if (d == nearestDirection || directions_.unit(d).dot(port.direction) >= cosLimit)
                candidateDirections.push_back(d);

        for (std::int64_t point : points)
        {
            const Eigen::Vector3d position = grid_.position(grid_.coordinates(point));
            for (int d : candidateDirections)
            {
                const Pose node{position, directions_.unit(d)};
                const SteeredPath path = isStart ? steering_.steer(port, node) : steering_.steer(node, port);
                if (!path.connected() || path.kind == SteeredPath::Kind::Identity)
                    continue;
                // Loops around the port are never useful and cost collision checks.
                const double distance = (position - port.position).norm();
                if (path.length > 1.5 * distance + 2.0 * rules.minStraightLength() + h)
                    continue;
                bool inside = true;
                for (int i = 0; i < path.count && inside; ++i)
                    inside = insideBounds(path.segments[i]);
                if (!inside)
                    continue;
                PortConnection connection;
                connection.node = nodeId(point, d);
                connection.cost = cost_.pathCost(path);
                connection.path = path;
                connections.push_back(connection);
            }
        }
        return connections;
    }

    void Roadmap::connectPorts()
    {
        startConnections_ = connectPort(request_.start, true);
        goalConnections_ = connectPort(request_.goal, false);
        startIndex_.clear();
        goalIndex_.clear();
        for (std::size_t i = 0; i < startConnections_.size(); ++i)
            startIndex_.emplace_back(startConnections_[i].node, static_cast<int>(i));
        for (std::size_t i = 0; i < goalConnections_.size(); ++i)
            goalIndex_.emplace_back(goalConnections_[i].node, static_cast<int>(i));
        std::sort(startIndex_.begin(), startIndex_.end());
        std::sort(goalIndex_.begin(), goalIndex_.end());
        startValidity_.assign(startConnections_.size(), ConnectionState::Untested);
        goalValidity_.assign(goalConnections_.size(), ConnectionState::Untested);
        direct_.reset();
        const SteeredPath path = steering_.steer(request_.start, request_.goal);
        if (path.connected() && path.kind != SteeredPath::Kind::Identity)
        {
            // The only segment of a one-segment path touches both ports.
            bool free = true;
            for (int i = 0; i < path.count && free; ++i)
            {
                const ConstructionSegment &segment = path.segments[i];
                const bool atPort = i == 0 || i == path.count - 1;
                free = insideBounds(segment) &&
                       (atPort ? environment_.isPortSegmentFree(segment) : environment_.isSegmentFree(segment));
            }
            if (free)
                direct_ = PortConnection{0, cost_.pathCost(path), path};
        }
    }

    bool Roadmap::testedConnectionFree(std::vector<ConnectionState> &states,
                                       const std::vector<PortConnection> &connections, int index, bool isStart)
    {
        ConnectionState &state = states.at(static_cast<std::size_t>(index));
        if (state == ConnectionState::Untested)
        {
            ++edgesChecked_;
            state = connectionFree(connections[static_cast<std::size_t>(index)].path, isStart) ? ConnectionState::Free
                                                                                             : ConnectionState::Blocked;
        }
        return state == ConnectionState::Free;
    }

    bool Roadmap::startConnectionFree(int index)
    {
        return testedConnectionFree(startValidity_, startConnections_, index, true);
    }

    bool Roadmap::goalConnectionFree(int index)
    {
        return testedConnectionFree(goalValidity_, goalConnections_, index, false);
    }

    void Roadmap::validateConnections()
    {
        for (std::size_t i = 0; i < startConnections_.size(); ++i)
            startConnectionFree(static_cast<int>(i));
        for (std::size_t j = 0; j < goalConnections_.size(); ++j)
            goalConnectionFree(static_cast<int>(j));
    }

    int Roadmap::connectionIndex(const std::vector<std::pair<std::uint64_t, int>> &index, std::uint64_t node)
    {
        const auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(node, std::numeric_limits<int>::min()));
        return it != index.end() && it->first == node ? it->second : -1;
    }

    Route Roadmap::buildRoute(const std::vector<RouteStep> &steps) const
    {
        Route route;
        const auto appendPath = [&route](const SteeredPath &path) {
            for (int i = 0; i < path.count; ++i)
                route.append(path.segments[i]);
        };
        for (const RouteStep &step : steps)
        {
            switch (step.kind)
            {
                case RouteStep::Kind::StartPort:
                    appendPath(startConnections_.at(static_cast<std::size_t>(step.index)).path);
                    break;
                case RouteStep::Kind::GoalPort:
                    appendPath(goalConnections_.at(static_cast<std::size_t>(step.index)).path);
                    break;
                case RouteStep::Kind::Direct:
                    appendPath(direct_.value().path);
                    break;
                case RouteStep::Kind::Edge:
                    route.append(placedEdge(step.node, step.index));
                    break;
            }
        }
        return route;
    }

    std::size_t Roadmap::memoryBytes() const
    {
        MemoryGauge gauge;
        addTo(gauge, 0);
        return gauge.held();
    }

    void Roadmap::addTo(MemoryGauge &gauge, std::size_t incomingSlots) const
    {
        gauge.addGrowing(table_.memoryBytes(), table_.peakBytes(incomingSlots));
        gauge.add(slotNode_, incomingSlots);
        gauge.add(cacheBlock_, incomingSlots);
        const std::size_t incomingEntries = incomingSlots * static_cast<std::size_t>(stencil_.edgesPerDirection());
        gauge.add(validity_, incomingEntries);
        gauge.add(clearance_, cost_.hasClearanceTerm() ? incomingEntries : 0);
        gauge.addFixed(quadrature_.memoryBytes() + stencil_.memoryBytes());
        for (const std::vector<double> &bounds : lowerBound_)
            gauge.addFixed(bounds.capacity() * sizeof(double));
    }
}  // namespace flexroute
