#ifndef FLEXROUTE_PLANNERS_ROADMAPSEARCH_H
#define FLEXROUTE_PLANNERS_ROADMAPSEARCH_H

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <vector>

#include "flexroute/planners/IndexedHeap.h"
#include "flexroute/planners/PoseBound.h"
#include "flexroute/planners/Roadmap.h"
#include "flexroute/planners/RouterResult.h"
#include "flexroute/planners/Sweep.h"
#include "flexroute/scenarios/RoutingSettings.h"

namespace flexroute
{
    /** \brief The heuristic of a search's keys (g + h). */
    enum class SearchHeuristic
    {
        None,        ///< Dijkstra: h = 0
        Euclidean,   ///< h = w_L·|p − p_target|, admissible
        /** \brief h = π_G (forward) or π_S (backward) of the R³ sweep, Euclidean where it is +inf; with
            SearchSpec::directionAware the maximum of that and the pose bound. */
        SweepField,
        PoseBound    ///< h = PoseBound::cost to the target pose (>= Euclidean), admissible
    };

    /** \brief The heuristic a strategy uses: Euclidean for AStarEuclid, the sweep's field for
        AStarSweep and BiAStar, the pose bound for AStarPose, none for the Dijkstras. */
    SearchHeuristic heuristicOf(SearchStrategy strategy);

    /** \brief Whether the strategy searches from both ports (BiDijkstra, BiAStar). */
    bool isBidirectional(SearchStrategy strategy);

    /** \brief What to search: a strategy of §3.5 and, optionally, the sweep's fields for the π
        heuristics and for the exclusion of Eq. 13. */
    struct SearchSpec
    {
        SearchStrategy strategy{SearchStrategy::AStarSweep};
        /** \brief The sweep; required by AStarSweep and BiAStar and by exclusion. */
        const SweepResult *sweep{nullptr};
        /** \brief Nodes whose grid point has π_SG > threshold are excluded (V_μ with threshold
            (1 + μ)·π*); +inf disables the exclusion entirely (nodes with π_SG = inf are then kept). */
        double threshold{std::numeric_limits<double>::infinity()};
        /** \brief Test edges lazily (unidirectional strategies only; see RoadmapSearch). */
        bool lazyEdgeTests{true};
        /** \brief SweepField takes the maximum with the pose bound (RoutingSettings::directionAwareHeuristic). */
        bool directionAware{true};
    };

    /** \brief Limits of one search. */
    struct SearchControl
    {
        std::chrono::steady_clock::time_point deadline{std::chrono::steady_clock::time_point::max()};
        const std::atomic<bool> *cancel{nullptr};
        /** \brief Cap of what the search, the roadmap and fixedBytes may hold at their peak, a
            vector's reallocation (old and new block alive) included: the search stops with
            MemoryLimit before an allocation that could pass it. */
        std::size_t memoryLimit{std::numeric_limits<std::size_t>::max()};
        std::size_t fixedBytes{0};  ///< memory held beside the search for its whole run (the sweep's fields)
        RouterProgressCallback progress;
        std::chrono::steady_clock::time_point started{std::chrono::steady_clock::now()};
        double exclusionFactor{0.0};  ///< reported in progress only
    };

    /** \brief The outcome of one roadmap search. */
    struct SearchOutcome
    {
        enum class Status
        {
            Found,
            Exhausted,
            TimeLimit,
            MemoryLimit,
            Cancelled
        };
        Status status{Status::Exhausted};
        double cost{std::numeric_limits<double>::infinity()};
        std::vector<RouteStep> steps;
        std::uint64_t extractions{0};    ///< N_E: extractions that close a node
        std::uint64_t collidingExtractions{0};  ///< extractions whose step collided (back into the heap)
        std::uint64_t heapSize{0};       ///< N_I (both heaps for bidirectional searches)
        std::uint64_t nodesTouched{0};
        std::uint64_t excludedFinite{0}; ///< neighbours skipped with finite π_SG above the threshold
        std::uint64_t excludedInfinite{0};  ///< neighbours skipped with π_SG = inf
        std::uint64_t reopened{0};       ///< closed nodes reopened (AStarPose only)
    };

    /** \brief One search of the routing roadmap between the virtual start node (joined to the start
        connections) and the virtual goal node, with the strategies of the paper's §3.5:

        - Dijkstra: keys g; stops when the goal is extracted. Exact.
        - bidirectional Dijkstra: forward from the start, backward over the reversed stencil from the
          goal, expanded alternately; stops when top_F + top_B >= the best meeting cost. Exact.
        - A* Euclidean: h = w_L·|p - p_G| (admissible and consistent: every edge costs at least
          w_L times the distance it advances). Exact.
        - A* with π_G: h = π_G(p) of the sweep (w_L·|p - p_G| where π_G = inf). Not admissible (the
          26-connected grid metric overestimates Euclidean distances by up to about 8 %), so the route
          may be slightly more expensive than the optimum; never cheaper.
        - bidirectional A* with π_G forward and π_S backward; stops when either top key >= the best
          meeting cost (exact for admissible heuristics, near-optimal with these).
        - A* with the pose bound (AStarPose): h = PoseBound::cost to the goal pose, the length of the
          shortest curvature-bounded curve's lower bound and the least number of bends, which is
          admissible but not consistent; closed nodes are reopened when a cheaper cost reaches them
          (a reopened node's incoming steps are then always tested), so the first extraction of the
          goal is the roadmap optimum. Exact.

        With SearchSpec::directionAware, the π heuristics take the maximum of the field and the pose
        bound (to the goal pose forward, from the start pose backward): still not admissible (the
        field is not), far better informed where the ports point away from the grid path. Heuristic
        values are computed once per node and side.

        Unidirectional searches test edges and start connections against the world lazily: a
        neighbour is relaxed with the edge's cost (bounds and clearance included) and only the step a
        node is extracted through is tested; if it collides, the node takes the best cost its closed
        predecessors offer through a free step (tested in order of cost) and goes back into the heap,
        and its incoming edges are tested on relaxation from then on. So every node is closed with the
        same cost as if every edge had been tested on relaxation, with far fewer tests where most
        steps are free.
        Bidirectional searches test every edge when relaxing it (a meeting cost must rest on tested
        steps) and all port connections up front.
        Closed nodes are never reopened. Ties are broken by slot number, so results are deterministic.
        Neighbours outside the grid, outside V_μ or closed are skipped before their edge is tested;
        an edge is also skipped untested when its geometric lower bound cannot improve the neighbour. */
    class RoadmapSearch
    {
    public:
        /** \brief \throws InvalidArgument if the strategy or the exclusion needs the sweep and
            spec.sweep is null. */
        RoadmapSearch(Roadmap &roadmap, const SearchSpec &spec);

        /** \brief Runs the search. */
        SearchOutcome run(const SearchControl &control);

    private:
        /** How a node was reached from its parent: a stencil edge, a port connection (of the port
            on the node's side of the path) or the direct start–goal connection. Four bytes, one per
            node and side. */
        class Via
        {
        public:
            static Via none() { return Via(kNone); }
            static Via edge(int stencilEdge) { return Via(stencilEdge); }
            static Via port(int connection) { return Via(-(connection + 2)); }
            static Via direct() { return Via(kDirect); }

            bool isEdge() const { return code_ >= 0; }
            bool isPort() const { return code_ <= -2 && code_ != kDirect; }
            bool isDirect() const { return code_ == kDirect; }
            /** \brief The stencil edge (isEdge()). */
            int edgeIndex() const { return code_; }
            /** \brief The port connection (isPort()). */
            int portIndex() const { return -(code_ + 2); }

        private:
            static constexpr std::int32_t kNone = -1;
            static constexpr std::int32_t kDirect = std::numeric_limits<std::int32_t>::min();
            explicit Via(std::int32_t code) : code_(code) {}
            std::int32_t code_;  // >= 0 stencil edge, -1 none, <= -2 port connection -(code + 2), kDirect
        };
        static_assert(sizeof(Via) == sizeof(std::int32_t), "Side::via holds one Via per node");

        struct Side
        {
            std::vector<double> g;
            std::vector<std::uint32_t> parent;
            std::vector<Via> via;
            std::vector<std::uint8_t> closed;
            std::vector<std::uint8_t> testOnRelax;  // lazy searches: a step into it collided once (or it was closed, reopening searches)
            std::vector<double> h;                   // the heuristic per slot, NaN until computed
            IndexedHeap heap;
            bool forward{true};
            SearchHeuristic heuristic{SearchHeuristic::None};
        };

        void prepare(Side &side, bool forward, SearchHeuristic heuristic, std::uint32_t source);
        void grow(Side &side);
        double heuristic(Side &side, std::uint32_t slot) const;
        double computeHeuristic(const Side &side, std::uint32_t slot) const;
        bool excluded(std::int64_t point, SearchOutcome &outcome) const;
        void relax(Side &side, Side *other, std::uint32_t from, std::uint32_t to, double cost, Via via,
                   SearchOutcome &outcome);
        void expandForward(Side &side, Side *other, std::uint32_t u, SearchOutcome &outcome);
        void expandBackward(Side &side, Side *other, std::uint32_t u, SearchOutcome &outcome);
        bool parentStepHolds(const Side &side, std::uint32_t u);
        void repair(Side &side, std::uint32_t u);
        std::vector<RouteStep> forwardSteps(const Side &side, std::uint32_t to) const;
        std::vector<RouteStep> backwardSteps(const Side &side, std::uint32_t from) const;
        /** Pops between two checks of the limits (time, cancellation, memory). */
        static constexpr std::uint64_t kMemoryCheckInterval = 16;
        void addTo(MemoryGauge &gauge, const Side &side, std::size_t incomingSlots) const;
        bool overMemoryCap(const SearchControl &control, const Side &forward, const Side *backward) const;

        Roadmap &roadmap_;
        SearchSpec spec_;
        Eigen::Vector3d startPosition_;
        Eigen::Vector3d goalPosition_;
        bool lazy_;
        bool reopen_;
        PoseBound poseBound_;
        double best_{std::numeric_limits<double>::infinity()};
        std::uint32_t meeting_{0};
    };
}  // namespace flexroute

#endif
