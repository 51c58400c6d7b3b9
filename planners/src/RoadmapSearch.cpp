#include "flexroute/planners/RoadmapSearch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    bool isBidirectional(SearchStrategy strategy)
    {
        return strategy == SearchStrategy::BiDijkstra || strategy == SearchStrategy::BiAStar;
    }

    SearchHeuristic heuristicOf(SearchStrategy strategy)
    {
        switch (strategy)
        {
            case SearchStrategy::AStarEuclid:
                return SearchHeuristic::Euclidean;
            case SearchStrategy::AStarSweep:
            case SearchStrategy::BiAStar:
                return SearchHeuristic::SweepField;
            case SearchStrategy::AStarPose:
                return SearchHeuristic::PoseBound;
            case SearchStrategy::Dijkstra:
            case SearchStrategy::BiDijkstra:
                break;
        }
        return SearchHeuristic::None;
    }

    RoadmapSearch::RoadmapSearch(Roadmap &roadmap, const SearchSpec &spec)
      : roadmap_(roadmap), spec_(spec), startPosition_(roadmap.start().position), goalPosition_(roadmap.goal().position),
        lazy_(spec.lazyEdgeTests && !isBidirectional(spec.strategy)),
        reopen_(heuristicOf(spec.strategy) == SearchHeuristic::PoseBound),
        poseBound_(roadmap.request().rules.minBendRadius(), roadmap.settings().weights)
    {
        if (!spec.sweep && (heuristicOf(spec.strategy) == SearchHeuristic::SweepField || std::isfinite(spec.threshold)))
            throw InvalidArgument(std::string("search strategy ") + toString(spec.strategy) +
                                  " with these options needs the R3 sweep fields");
    }

    void RoadmapSearch::prepare(Side &side, bool forward, SearchHeuristic heuristic, std::uint32_t source)
    {
        const std::size_t n = roadmap_.slotCount();
        side.g.assign(n, kInfinity);
        side.parent.assign(n, 0);
        side.via.assign(n, Via::none());
        side.closed.assign(n, 0);
        side.testOnRelax.assign(n, 0);
        if (heuristic != SearchHeuristic::None)
            side.h.assign(n, std::numeric_limits<double>::quiet_NaN());
        side.heap.clear();
        side.forward = forward;
        side.heuristic = heuristic;
        side.g[source] = 0.0;
        side.heap.push(source, 0.0);
    }

    void RoadmapSearch::grow(Side &side)
    {
        const std::size_t n = roadmap_.slotCount();
        if (side.g.size() >= n)
            return;
        const std::size_t size = std::max(n, side.g.size() + side.g.size() / 2);
        side.g.resize(size, kInfinity);
        side.parent.resize(size, 0);
        side.via.resize(size, Via::none());
        side.closed.resize(size, 0);
        side.testOnRelax.resize(size, 0);
        if (side.heuristic != SearchHeuristic::None)
            side.h.resize(size, std::numeric_limits<double>::quiet_NaN());
    }

    double RoadmapSearch::heuristic(Side &side, std::uint32_t slot) const
    {
        if (side.heuristic == SearchHeuristic::None || slot < 2)
            return 0.0;
        double &h = side.h[slot];
        if (std::isnan(h))
            h = computeHeuristic(side, slot);
        return h;
    }

    double RoadmapSearch::computeHeuristic(const Side &side, std::uint32_t slot) const
    {
        const std::uint64_t node = roadmap_.nodeOfSlot(slot);
        const std::int64_t point = roadmap_.pointOf(node);
        const Eigen::Vector3d p = roadmap_.grid().position(roadmap_.grid().coordinates(point));
        const Eigen::Vector3d &d = roadmap_.directions().unit(roadmap_.directionOf(node));
        // Forward: from the node to the goal pose; backward: from the start pose to the node.
        const auto poseCost = [&]() {
            return side.forward ? poseBound_.cost(p, d, goalPosition_, roadmap_.goal().direction)
                                : poseBound_.cost(startPosition_, roadmap_.start().direction, p, d);
        };
        if (side.heuristic == SearchHeuristic::PoseBound)
            return poseCost();
        if (side.heuristic == SearchHeuristic::SweepField)
        {
            const double field = side.forward ? spec_.sweep->fromGoal[point] : spec_.sweep->fromStart[point];
            const double pose = spec_.directionAware ? poseCost() : 0.0;
            if (std::isfinite(field))
                return std::max(field, pose);
            if (spec_.directionAware)
                return pose;  // >= the Euclidean term
        }
        return roadmap_.settings().weights.length * (p - (side.forward ? goalPosition_ : startPosition_)).norm();
    }

    bool RoadmapSearch::excluded(std::int64_t point, SearchOutcome &outcome) const
    {
        if (!std::isfinite(spec_.threshold))
            return false;
        const double combined = spec_.sweep->combined(point);
        if (combined <= spec_.threshold)
            return false;
        if (std::isfinite(combined))
            ++outcome.excludedFinite;
        else
            ++outcome.excludedInfinite;
        return true;
    }

    void RoadmapSearch::relax(Side &side, Side *other, std::uint32_t from, std::uint32_t to, double cost, Via via,
                              SearchOutcome &outcome)
    {
        if (side.closed[to] && !reopen_)
            return;
        const double candidate = side.g[from] + cost;
        if (!(candidate < side.g[to]))
            return;
        if (side.closed[to])
        {
            side.closed[to] = 0;  // a cheaper cost reached a closed node: reopen it (AStarPose)
            ++outcome.reopened;
        }
        if (side.g[to] == kInfinity)
            ++outcome.nodesTouched;
        side.g[to] = candidate;
        side.parent[to] = from;
        side.via[to] = via;
        side.heap.push(to, candidate + heuristic(side, to));
        if (other && other->g[to] < kInfinity && candidate + other->g[to] < best_)
        {
            best_ = candidate + other->g[to];
            meeting_ = to;
        }
    }

    void RoadmapSearch::expandForward(Side &side, Side *other, std::uint32_t u, SearchOutcome &outcome)
    {
        if (u == Roadmap::kStartSlot)
        {
            const std::vector<PortConnection> &connections = roadmap_.startConnections();
            for (std::size_t i = 0; i < connections.size(); ++i)
            {
                // Unidirectional: tested when the node is extracted (parentStepHolds).
                if ((other && !roadmap_.startConnectionFree(static_cast<int>(i))) ||
                    excluded(roadmap_.pointOf(connections[i].node), outcome))
                    continue;
                const std::uint32_t s = roadmap_.slot(connections[i].node);
                grow(side);
                if (other)
                    grow(*other);
                relax(side, other, u, s, connections[i].cost, Via::port(static_cast<int>(i)), outcome);
            }
            if (roadmap_.directConnection())
                relax(side, other, u, Roadmap::kGoalSlot, roadmap_.directConnection()->cost, Via::direct(), outcome);
            return;
        }
        if (u == Roadmap::kGoalSlot)
            return;
        const std::uint64_t node = roadmap_.nodeOfSlot(u);
        const SpatialGrid &grid = roadmap_.grid();
        const Eigen::Vector3i p = grid.coordinates(roadmap_.pointOf(node));
        const int direction = roadmap_.directionOf(node);
        const std::vector<StencilEdge> &edges = roadmap_.stencil().edges(direction);
        for (std::size_t k = 0; k < edges.size(); ++k)
        {
            const Eigen::Vector3i q = p + edges[k].offset;
            if (!grid.contains(q))
                continue;
            const std::int64_t qi = grid.index(q);
            if (excluded(qi, outcome))
                continue;
            const std::uint64_t target = roadmap_.nodeId(qi, edges[k].dirOut);
            std::uint32_t v = roadmap_.findSlot(target);
            const int ki = static_cast<int>(k);
            if (v != Roadmap::kNoSlot && ((side.closed[v] && !reopen_) ||
                                          side.g[u] + roadmap_.edgeLowerBound(direction, ki) >= side.g[v]))
                continue;
            const bool untested = lazy_ && (v == Roadmap::kNoSlot || !side.testOnRelax[v]);
            const double cost = untested ? roadmap_.untestedEdgeCost(u, ki) : roadmap_.edgeCost(u, ki);
            if (cost == kInfinity)
                continue;
            if (v == Roadmap::kNoSlot)
            {
                v = roadmap_.slot(target);
                grow(side);
                if (other)
                    grow(*other);
            }
            relax(side, other, u, v, cost, Via::edge(ki), outcome);
        }
        const int j = roadmap_.goalConnectionIndex(node);
        if (j >= 0 && roadmap_.goalConnectionFree(j))
            relax(side, other, u, Roadmap::kGoalSlot, roadmap_.goalConnections()[static_cast<std::size_t>(j)].cost,
                  Via::port(j), outcome);
    }

    void RoadmapSearch::expandBackward(Side &side, Side *other, std::uint32_t u, SearchOutcome &outcome)
    {
        if (u == Roadmap::kGoalSlot)
        {
            const std::vector<PortConnection> &connections = roadmap_.goalConnections();
            for (std::size_t j = 0; j < connections.size(); ++j)
            {
                if (!roadmap_.goalConnectionFree(static_cast<int>(j)) ||
                    excluded(roadmap_.pointOf(connections[j].node), outcome))
                    continue;
                const std::uint32_t s = roadmap_.slot(connections[j].node);
                grow(side);
                grow(*other);
                relax(side, other, u, s, connections[j].cost, Via::port(static_cast<int>(j)), outcome);
            }
            if (roadmap_.directConnection())
                relax(side, other, u, Roadmap::kStartSlot, roadmap_.directConnection()->cost, Via::direct(), outcome);
            return;
        }
        if (u == Roadmap::kStartSlot)
            return;
        const std::uint64_t node = roadmap_.nodeOfSlot(u);
        const SpatialGrid &grid = roadmap_.grid();
        const Eigen::Vector3i q = grid.coordinates(roadmap_.pointOf(node));
        const Stencil &stencil = roadmap_.stencil();
        for (const Stencil::EdgeRef &ref : stencil.incoming(roadmap_.directionOf(node)))
        {
            const StencilEdge &edge = stencil.edge(ref);
            const Eigen::Vector3i p = q - edge.offset;
            if (!grid.contains(p))
                continue;
            const std::int64_t pi = grid.index(p);
            if (excluded(pi, outcome))
                continue;
            const std::uint64_t source = roadmap_.nodeId(pi, ref.dirIn);
            std::uint32_t v = roadmap_.findSlot(source);
            if (v != Roadmap::kNoSlot &&
                (side.closed[v] || side.g[u] + roadmap_.edgeLowerBound(ref.dirIn, ref.index) >= side.g[v]))
                continue;
            if (v == Roadmap::kNoSlot)
            {
                v = roadmap_.slot(source);
                grow(side);
                grow(*other);
            }
            const double cost = roadmap_.edgeCost(v, ref.index);
            if (cost == kInfinity)
                continue;
            relax(side, other, u, v, cost, Via::edge(ref.index), outcome);
        }
        const int i = roadmap_.startConnectionIndex(node);
        if (i >= 0 && roadmap_.startConnectionFree(i))
            relax(side, other, u, Roadmap::kStartSlot, roadmap_.startConnections()[static_cast<std::size_t>(i)].cost,
                  Via::port(i), outcome);
    }

    bool RoadmapSearch::parentStepHolds(const Side &side, std::uint32_t u)
    {
        if (u < 2)
            return true;  // goal connections are tested before they are relaxed, the direct one is free
        const Via via = side.via[u];
        if (via.isEdge())
            return roadmap_.edgeFree(side.parent[u], via.edgeIndex());
        if (via.isPort())
            return roadmap_.startConnectionFree(via.portIndex());
        return true;
    }

    void RoadmapSearch::repair(Side &side, std::uint32_t u)
    {
        // u's cost rested on a step that collides. Every closed predecessor has offered u a cost
        // (possibly turned away then, as u looked cheaper): u takes the cheapest of those whose step
        // is free, testing them in order of cost. From now on u's incoming edges are tested when
        // relaxed, so a node that collides with every step is extracted at most once in vain.
        side.g[u] = kInfinity;
        side.via[u] = Via::none();
        side.testOnRelax[u] = 1;
        struct Offer
        {
            double cost;
            std::uint32_t from;
            Via via;
        };
        std::vector<Offer> offers;
        const std::uint64_t node = roadmap_.nodeOfSlot(u);
        const SpatialGrid &grid = roadmap_.grid();
        const Eigen::Vector3i q = grid.coordinates(roadmap_.pointOf(node));
        const Stencil &stencil = roadmap_.stencil();
        for (const Stencil::EdgeRef &ref : stencil.incoming(roadmap_.directionOf(node)))
        {
            const Eigen::Vector3i p = q - stencil.edge(ref).offset;
            if (!grid.contains(p))
                continue;
            const std::uint32_t v = roadmap_.findSlot(roadmap_.nodeId(grid.index(p), ref.dirIn));
            if (v == Roadmap::kNoSlot || !side.closed[v])
                continue;
            const double cost = side.g[v] + roadmap_.untestedEdgeCost(v, ref.index);
            if (cost < kInfinity)
                offers.push_back({cost, v, Via::edge(ref.index)});
        }
        const int i = roadmap_.startConnectionIndex(node);
        if (i >= 0)
            offers.push_back(
                {roadmap_.startConnections()[static_cast<std::size_t>(i)].cost, Roadmap::kStartSlot, Via::port(i)});
        std::stable_sort(offers.begin(), offers.end(), [](const Offer &a, const Offer &b) { return a.cost < b.cost; });
        for (const Offer &offer : offers)
        {
            side.parent[u] = offer.from;
            side.via[u] = offer.via;
            if (parentStepHolds(side, u))
            {
                side.g[u] = offer.cost;
                side.heap.push(u, offer.cost + heuristic(side, u));
                return;
            }
        }
        side.via[u] = Via::none();
    }

    std::vector<RouteStep> RoadmapSearch::forwardSteps(const Side &side, std::uint32_t to) const
    {
        std::vector<RouteStep> steps;
        for (std::uint32_t v = to; v != Roadmap::kStartSlot; v = side.parent[v])
        {
            const Via via = side.via[v];
            const std::uint32_t p = side.parent[v];
            RouteStep step;
            if (via.isDirect())
                step.kind = RouteStep::Kind::Direct;
            else if (via.isPort())
            {
                step.kind = v == Roadmap::kGoalSlot ? RouteStep::Kind::GoalPort : RouteStep::Kind::StartPort;
                step.index = via.portIndex();
            }
            else
            {
                step.kind = RouteStep::Kind::Edge;
                step.index = via.edgeIndex();
                step.node = roadmap_.nodeOfSlot(p);
            }
            steps.push_back(step);
        }
        std::reverse(steps.begin(), steps.end());
        return steps;
    }

    std::vector<RouteStep> RoadmapSearch::backwardSteps(const Side &side, std::uint32_t from) const
    {
        std::vector<RouteStep> steps;
        for (std::uint32_t v = from; v != Roadmap::kGoalSlot; v = side.parent[v])
        {
            const Via via = side.via[v];
            const std::uint32_t s = side.parent[v];
            RouteStep step;
            if (via.isDirect())
                step.kind = RouteStep::Kind::Direct;
            else if (via.isPort())
            {
                step.kind = s == Roadmap::kGoalSlot ? RouteStep::Kind::GoalPort : RouteStep::Kind::StartPort;
                step.index = via.portIndex();
            }
            else
            {
                step.kind = RouteStep::Kind::Edge;
                step.index = via.edgeIndex();
                step.node = roadmap_.nodeOfSlot(v);
            }
            steps.push_back(step);
        }
        return steps;
    }

    void RoadmapSearch::addTo(MemoryGauge &gauge, const Side &side, std::size_t incomingSlots) const
    {
        const std::size_t slotsAfter = roadmap_.slotCount() + incomingSlots;
        const std::size_t incoming = slotsAfter > side.g.size() ? slotsAfter - side.g.size() : 0;
        gauge.add(side.g, incoming);
        gauge.add(side.parent, incoming);
        gauge.add(side.via, incoming);
        gauge.add(side.closed, incoming);
        gauge.add(side.testOnRelax, incoming);
        gauge.add(side.h, side.heuristic != SearchHeuristic::None ? incoming : 0);
        side.heap.addTo(gauge, slotsAfter, incomingSlots);
    }

    bool RoadmapSearch::overMemoryCap(const SearchControl &control, const Side &forward, const Side *backward) const
    {
        // Nodes one pop can create: a stencil edge's end each, and the port connections' nodes.
        const std::size_t perPop = static_cast<std::size_t>(roadmap_.stencil().edgesPerDirection()) +
                                   roadmap_.startConnections().size() + roadmap_.goalConnections().size() + 1;
        const std::size_t incomingSlots = kMemoryCheckInterval * perPop;
        MemoryGauge gauge;
        gauge.addFixed(control.fixedBytes);
        roadmap_.addTo(gauge, incomingSlots);
        addTo(gauge, forward, incomingSlots);
        if (backward)
            addTo(gauge, *backward, incomingSlots);
        return gauge.peak() > control.memoryLimit;
    }

    SearchOutcome RoadmapSearch::run(const SearchControl &control)
    {
        SearchOutcome outcome;
        best_ = kInfinity;
        meeting_ = 0;
        const bool bidirectional = isBidirectional(spec_.strategy);
        const SearchHeuristic kind = heuristicOf(spec_.strategy);
        if (bidirectional)
            roadmap_.validateConnections();  // meeting costs must never rest on an untested connection
        Side forward;
        Side backward;
        prepare(forward, true, kind, Roadmap::kStartSlot);
        if (bidirectional)
            prepare(backward, false, kind, Roadmap::kGoalSlot);
        bool expandForwardNext = true;
        std::uint64_t iteration = 0;

        const auto finishHeapSize = [&]() {
            outcome.heapSize = forward.heap.size() + (bidirectional ? backward.heap.size() : 0);
        };
        while (true)
        {
            const std::uint64_t tick = iteration++;
            if (tick % kMemoryCheckInterval == 0)  // from the first iteration on: a search of a few nodes still stops
            {
                if (control.cancel && control.cancel->load(std::memory_order_relaxed))
                {
                    outcome.status = SearchOutcome::Status::Cancelled;
                    break;
                }
                if (std::chrono::steady_clock::now() > control.deadline)
                {
                    outcome.status = SearchOutcome::Status::TimeLimit;
                    break;
                }
                if (overMemoryCap(control, forward, bidirectional ? &backward : nullptr))
                {
                    outcome.status = SearchOutcome::Status::MemoryLimit;
                    break;
                }
                if (control.progress && (tick & 4095u) == 0)
                {
                    RouterProgress progress;
                    progress.phase = "search";
                    progress.heapExtractions = outcome.extractions;
                    progress.exclusionFactor = control.exclusionFactor;
                    progress.elapsed =
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - control.started).count();
                    control.progress(progress);
                }
            }
            if (!bidirectional)
            {
                if (forward.heap.empty())
                {
                    outcome.status = SearchOutcome::Status::Exhausted;
                    break;
                }
                const std::uint32_t u = forward.heap.pop();
                if (!parentStepHolds(forward, u))
                {
                    ++outcome.collidingExtractions;
                    repair(forward, u);
                    continue;
                }
                ++outcome.extractions;
                forward.closed[u] = 1;
                if (reopen_)
                    forward.testOnRelax[u] = 1;  // a cheaper offer that reopens it must rest on a tested step
                if (u == Roadmap::kGoalSlot)
                {
                    outcome.status = SearchOutcome::Status::Found;
                    outcome.cost = forward.g[u];
                    outcome.steps = forwardSteps(forward, u);
                    break;
                }
                expandForward(forward, nullptr, u, outcome);
                continue;
            }
            const bool forwardEmpty = forward.heap.empty();
            const bool backwardEmpty = backward.heap.empty();
            bool stop = forwardEmpty || backwardEmpty;
            if (!stop && best_ < kInfinity)
            {
                if (spec_.strategy == SearchStrategy::BiDijkstra)
                    stop = forward.heap.topKey() + backward.heap.topKey() >= best_;
                else
                    stop = forward.heap.topKey() >= best_ || backward.heap.topKey() >= best_;
            }
            if (stop)
            {
                if (best_ < kInfinity)
                {
                    outcome.status = SearchOutcome::Status::Found;
                    outcome.cost = best_;
                    outcome.steps = forwardSteps(forward, meeting_);
                    const std::vector<RouteStep> rest = backwardSteps(backward, meeting_);
                    outcome.steps.insert(outcome.steps.end(), rest.begin(), rest.end());
                }
                else
                    outcome.status = SearchOutcome::Status::Exhausted;
                break;
            }
            Side &side = expandForwardNext ? forward : backward;
            Side &opposite = expandForwardNext ? backward : forward;
            expandForwardNext = !expandForwardNext;
            const std::uint32_t u = side.heap.pop();
            side.closed[u] = 1;
            ++outcome.extractions;
            if (side.forward)
                expandForward(side, &opposite, u, outcome);
            else
                expandBackward(side, &opposite, u, outcome);
        }
        finishHeapSize();
        return outcome;
    }
}  // namespace flexroute
