#ifndef FLEXROUTE_PLANNERS_ROADMAP_H
#define FLEXROUTE_PLANNERS_ROADMAP_H

#include <cstdint>
#include <optional>
#include <vector>

#include "flexroute/planners/DirectionGrid.h"
#include "flexroute/planners/MemoryGauge.h"
#include "flexroute/planners/NodeTable.h"
#include "flexroute/planners/RouteRequest.h"
#include "flexroute/planners/RoutingCost.h"
#include "flexroute/planners/RoutingEnvironment.h"
#include "flexroute/planners/SpatialGrid.h"
#include "flexroute/planners/Stencil.h"
#include "flexroute/geometry/Pose.h"
#include "flexroute/geometry/Route.h"
#include "flexroute/geometry/Steering.h"
#include "flexroute/scenarios/RoutingSettings.h"

namespace flexroute
{
    /** \brief An exact construction-segment connection between a port and a roadmap node. */
    struct PortConnection
    {
        std::uint64_t node{0};  ///< the roadmap node (unused for the direct start-goal connection)
        double cost{0.0};       ///< Eq. 12 of its segments
        SteeredPath path;       ///< from the start port to the node, or from the node to the goal port
    };

    /** \brief One step of a roadmap path, as the searches return it. */
    struct RouteStep
    {
        enum class Kind
        {
            StartPort,  ///< start connection \e index
            Edge,       ///< stencil edge \e index placed at \e node
            GoalPort,   ///< goal connection \e index
            Direct      ///< the direct start-goal connection
        };
        Kind kind{Kind::Edge};
        int index{0};
        std::uint64_t node{0};
    };

    /** \brief The routing roadmap G = (V_p × V_D, E) of the paper's §3.4, created lazily.

        A node is a grid point and a direction, with id point·|V_D| + direction. Nodes get dense slots
        (0 and 1 are the virtual start and goal) only when a search touches them; the full product is
        never allocated. Edges are the stencil E_0 translated to the node; each edge placement is
        tested against the world at most once (validity cache per slot and stencil edge; with w_φ > 0
        its clearance integral is cached next to it).

        Ports anywhere: the start pose is joined to nearby nodes by the exact steering of the
        statespace (port legs >= l_min/2), likewise the goal; when a port is itself a node (on the grid
        to 1e-9, direction in V_D to 1e-12) the port is that node and nothing else. Candidate nodes are
        the grid points within one cell of the port's ray up to portReach, with directions within
        portAngle of the port direction (the nearest direction always included), kept when the steered
        path stays inside the bounds and is not a detour (length <= 1.5·distance + 2·l_min + h); each
        is tested against the world only when a search first needs it. The direct start-goal
        steering is a connection too.

        Edge cost: Eq. 12 of the edge's construction segment (RoutingCost: w_L·length + w_φ·A·∫φ ds,
        + w_N if the edge is a bend), ∫φ ds by composite Simpson at the settings' quadrature step
        from a table of each stencil edge's nodes (QuadratureTable). A straight grid step only
        continues a straight run and costs no w_N (charging it would make w_N a length penalty
        quantised to grid steps). The port connections cost RoutingCost::pathCost of their steered
        path: w_N per bend.

        Not thread-safe: one search at a time. */
    class Roadmap
    {
    public:
        static constexpr std::uint32_t kStartSlot = 0;
        static constexpr std::uint32_t kGoalSlot = 1;
        static constexpr std::uint32_t kNoSlot = NodeTable::kNone;

        /** \brief The roadmap of \e request in \e environment.
            \throws InvalidArgument if env.isSegmentFree is empty, w_φ > 0 without env.clearanceCost,
            a setting (RoutingSettingError) or the request is invalid, or a port lies outside the bounds. */
        Roadmap(RoutingEnvironment environment, const RouteRequest &request, const RoutingSettings &settings);

        /** \brief V_p. */
        const SpatialGrid &grid() const { return grid_; }
        /** \brief V_D. */
        const DirectionGrid &directions() const { return directions_; }
        /** \brief E_0. */
        const Stencil &stencil() const { return stencil_; }
        /** \brief The validated settings. */
        const RoutingSettings &settings() const { return settings_; }
        /** \brief The request: the ports (directions normalised), the rules and the tube radius. */
        const RouteRequest &request() const { return request_; }
        /** \brief Eq. 12 with the settings' weights and quadrature step and the request's tube radius. */
        const RoutingCost &cost() const { return cost_; }
        /** \brief The environment (isPortSegmentFree filled in). */
        const RoutingEnvironment &environment() const { return environment_; }
        /** \brief Q_S (direction normalised). */
        const Pose &start() const { return request_.start; }
        /** \brief Q_G (direction normalised). */
        const Pose &goal() const { return request_.goal; }

        /** \brief The id of node (point, direction). */
        std::uint64_t nodeId(std::int64_t point, int direction) const
        {
            return static_cast<std::uint64_t>(point) * directionCount_ + static_cast<std::uint64_t>(direction);
        }
        /** \brief The grid point index of \e node. */
        std::int64_t pointOf(std::uint64_t node) const { return static_cast<std::int64_t>(node / directionCount_); }
        /** \brief The direction index of \e node. */
        int directionOf(std::uint64_t node) const { return static_cast<int>(node % directionCount_); }

        /** \brief The slot of a node, or kNoSlot when it was never created. */
        std::uint32_t findSlot(std::uint64_t node) const
        {
            const std::uint32_t s = table_.find(node);
            return s == NodeTable::kNone ? kNoSlot : s + 2;
        }
        /** \brief The slot of a node, created when absent. */
        std::uint32_t slot(std::uint64_t node);
        /** \brief The node of a real slot (>= 2). */
        std::uint64_t nodeOfSlot(std::uint32_t slot) const { return slotNode_[slot - 2]; }
        /** \brief Slots in use, the two virtual ones included. */
        std::size_t slotCount() const { return slotNode_.size() + 2; }

        /** \brief Cost of stencil edge \e k placed at the node of real slot \e slot; +inf when it leaves
            the bounds or collides. Cached. */
        double edgeCost(std::uint32_t slot, int k);
        /** \brief edgeCost without the world's tube test (the bounds are checked): +inf only when the
            edge leaves the bounds or is already known to collide. Cached; for lazy searches. */
        double untestedEdgeCost(std::uint32_t slot, int k);
        /** \brief Whether stencil edge \e k at real slot \e slot is inside the bounds and collision
            free (tested on first call, cached). */
        bool edgeFree(std::uint32_t slot, int k);
        /** \brief w_L·length (+ w_N for a bend) of stencil edge \e k of direction \e direction: a
            lower bound of edgeCost that needs no geometry. */
        double edgeLowerBound(int direction, int k) const { return lowerBound_[direction][k]; }
        /** \brief Stencil edge \e k placed at \e node. */
        ConstructionSegment placedEdge(std::uint64_t node, int k) const;

        /** \brief Computes the port connections (called once; NominalRouter times it as preparation). */
        void connectPorts();
        /** \brief Candidate connections from the start port (see the class comment). */
        const std::vector<PortConnection> &startConnections() const { return startConnections_; }
        /** \brief Candidate connections to the goal port. */
        const std::vector<PortConnection> &goalConnections() const { return goalConnections_; }
        /** \brief The collision-free direct start-goal steering, if any. */
        const std::optional<PortConnection> &directConnection() const { return direct_; }
        /** \brief Whether start connection \e index is collision free (tested on first call, cached).
            Connections are tested lazily: candidates only have to be steerable and inside the bounds. */
        bool startConnectionFree(int index);
        /** \brief Whether goal connection \e index is collision free (tested on first call, cached). */
        bool goalConnectionFree(int index);
        /** \brief Tests every port connection now (bidirectional searches need them all). */
        void validateConnections();
        /** \brief Index of the start connection to \e node, or -1. */
        int startConnectionIndex(std::uint64_t node) const { return connectionIndex(startIndex_, node); }
        /** \brief Index of the goal connection from \e node, or -1. */
        int goalConnectionIndex(std::uint64_t node) const { return connectionIndex(goalIndex_, node); }

        /** \brief True when the whole centre-line of \e segment is inside the bounds (it lies in the
            triangle of its start, corner and end). */
        bool insideBounds(const ConstructionSegment &segment) const;

        /** \brief The route of a roadmap path. \throws InvalidArgument if the steps do not chain. */
        Route buildRoute(const std::vector<RouteStep> &steps) const;

        /** \brief Edge placements tested against the world (the tube test) so far. */
        std::uint64_t edgesChecked() const { return edgesChecked_; }
        /** \brief Bytes held by nodes, caches and the stencil's tables. */
        std::size_t memoryBytes() const;
        /** \brief Adds the nodes and caches to \e gauge when at most \e incomingSlots nodes (and as
            many edge-cache blocks) are created before the next check. */
        void addTo(MemoryGauge &gauge, std::size_t incomingSlots) const;

    private:
        static int connectionIndex(const std::vector<std::pair<std::uint64_t, int>> &index, std::uint64_t node);
        std::vector<PortConnection> connectPort(const Pose &port, bool isStart) const;
        bool connectionFree(const SteeredPath &path, bool isStart) const;

        RoutingEnvironment environment_;
        RouteRequest request_;
        RoutingSettings settings_;
        SpatialGrid grid_;
        DirectionGrid directions_;
        Stencil stencil_;
        Steering steering_;
        std::uint64_t directionCount_;
        RoutingCost cost_;
        std::vector<std::vector<double>> lowerBound_;
        /** The clearance quadrature of every stencil edge (w_φ > 0 only), relative to the edge's
            start node: entry d·K + k is stencil edge k of direction d. */
        QuadratureTable quadrature_;
        double placedClearanceIntegral(std::uint32_t slot, int k) const;

        NodeTable table_;
        std::vector<std::uint64_t> slotNode_;
        std::vector<std::uint32_t> cacheBlock_;
        // Edge cache states: nothing known; inside the bounds and costed, tube test pending; tested.
        static constexpr std::uint8_t kUnknown = 0, kCosted = 1, kFree = 2, kBlocked = 3;
        std::size_t cacheIndex(std::uint32_t slot, int k);
        void costEdge(std::uint32_t slot, int k, std::size_t at);
        void testEdge(std::uint32_t slot, int k, std::size_t at);
        double cachedCost(std::uint32_t slot, int k, std::size_t at) const;
        std::vector<std::uint8_t> validity_;   // per block, one of the states above
        std::vector<double> clearance_;        // per block when w_φ > 0
        std::uint64_t edgesChecked_{0};

        std::vector<PortConnection> startConnections_;
        std::vector<PortConnection> goalConnections_;
        std::vector<std::pair<std::uint64_t, int>> startIndex_;
        std::vector<std::pair<std::uint64_t, int>> goalIndex_;
        std::optional<PortConnection> direct_;
        enum class ConnectionState : std::uint8_t
        {
            Untested,
            Free,
            Blocked
        };
        bool testedConnectionFree(std::vector<ConnectionState> &states, const std::vector<PortConnection> &connections,
                                  int index, bool isStart);
        std::vector<ConnectionState> startValidity_;
        std::vector<ConnectionState> goalValidity_;
    };
}  // namespace flexroute

#endif
