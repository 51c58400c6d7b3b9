#ifndef FLEXROUTE_PLANNERS_STENCIL_H
#define FLEXROUTE_PLANNERS_STENCIL_H

#include <vector>

#include <Eigen/Core>

#include "flexroute/planners/DirectionGrid.h"
#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/geometry/ManufacturingRules.h"

namespace flexroute
{
    /** \brief One edge of the connectivity stencil E_0: a construction segment that starts at the
        grid origin heading direction \e dirIn and ends on the grid point \e offset (in grid steps)
        heading \e dirOut. Translate \e segment by a node's position to place it. */
    struct StencilEdge
    {
        int dirIn{0};   ///< direction index at the start
        int dirOut{0};  ///< direction index at the end
        Eigen::Vector3i offset{Eigen::Vector3i::Zero()};  ///< end point in grid steps
        double length{0.0};      ///< arc length [mm]
        double radius{0.0};      ///< bend radius, +inf for the straight step
        ConstructionSegment segment;  ///< relative to the origin
        Eigen::Vector3d corner{Eigen::Vector3d::Zero()};  ///< relative corner (end point for a line)
        /** \brief True for a bend, false for the straight step. */
        bool isBend() const { return segment.isBend(); }
    };

    /** \brief The connectivity stencil E_0 of the paper's §3.4, computed once per (V_D, allowed bend
        radii, l_min, grid spacing) and translated to every node.

        For each direction d (integer vector v) the stencil holds
        - the straight step to the next grid point along d (offset v, length h·|v|), and
        - for every other direction d' (integer v', d' != ±d) and every allowed radius r, the bend with
          the shortest legs that starts at the origin heading d and ends on a grid point heading d'.

        Construction of the bends (corner form). A bend from the origin is fixed by its corner
        c = a·h·v and its end e = c + b·h·v' for real a, b > 0. The end is a grid point exactly when
        a·v + b·v' ∈ Z³. The pairs (a, b) with that property form a lattice L ⊇ Z² in the plane;
        L/Z² has g elements, where g is the gcd of the components of v × v' (the index of the
        lattice spanned by v, v' in the plane's integer points), and each class is (p/g, q/g) + Z²
        with p·v + q·v' ≡ 0 (mod g), 0 <= p, q < g. The legs must satisfy a·h·|v| >= T + l_min/2 and
        b·h·|v'| >= T + l_min/2, T = r·tan(θ/2) the tangent length for the turning angle θ. In each
        class the smallest a and b meeting those bounds are taken independently; among the g classes
        the one with the shortest total length wins (ties: smaller a, then smaller b). Thus the corner
        need not be a grid point (e.g. v = (1,1,0), v' = (1,-1,0) allows a = b = 1/2 + k), but the end
        always is, and every bend keeps straight legs of at least l_min/2 at both ends so that any
        chain of stencil edges satisfies the interior straight rule l >= l_min. */
    class Stencil
    {
    public:
        /** \brief A reference to an edge as (start direction, index into edges(start direction)). */
        struct EdgeRef
        {
            int dirIn;
            int index;
        };

        /** \brief Builds E_0.
            \throws InvalidArgument if spacing <= 0 or not finite. */
        Stencil(const DirectionGrid &directions, const ManufacturingRules &rules, double spacing);

        /** \brief The edges leaving a node heading \e dirIn; index 0 is the straight step. */
        const std::vector<StencilEdge> &edges(int dirIn) const { return edges_[dirIn]; }

        /** \brief The edges arriving heading \e dirOut (for backward search). */
        const std::vector<EdgeRef> &incoming(int dirOut) const { return incoming_[dirOut]; }

        /** \brief The edge \e ref refers to. */
        const StencilEdge &edge(const EdgeRef &ref) const { return edges_[ref.dirIn][ref.index]; }

        /** \brief Number of edges per direction: 1 + (|V_D| - 2)·|radii|. */
        int edgesPerDirection() const { return edgesPerDirection_; }

        /** \brief The grid spacing h the stencil was built for [mm]. */
        double spacing() const { return spacing_; }

        /** \brief Largest distance from the origin to any point of any stencil edge [mm]. */
        double reach() const { return reach_; }

        /** \brief Bytes held by the edges and their reverse index. */
        std::size_t memoryBytes() const;

    private:
        StencilEdge makeBend(const DirectionGrid &directions, int dirIn, int dirOut, double radius,
                             double minLeg) const;

        double spacing_;
        int edgesPerDirection_{0};
        double reach_{0.0};
        std::vector<std::vector<StencilEdge>> edges_;
        std::vector<std::vector<EdgeRef>> incoming_;
    };
}  // namespace flexroute

#endif
