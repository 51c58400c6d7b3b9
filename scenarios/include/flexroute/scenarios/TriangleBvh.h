#ifndef FLEXROUTE_SCENARIOS_TRIANGLEBVH_H
#define FLEXROUTE_SCENARIOS_TRIANGLEBVH_H

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/meshes/TriangleMesh.h"

namespace flexroute
{
    /** \brief The closest point of a triangle surface to a query point. */
    struct TriangleHit
    {
        double distance{0.0};   ///< unsigned Euclidean distance
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        std::int64_t triangle{-1};  ///< index in TriangleBvh order (see corner())
    };

    /** \brief An axis-aligned bounding-volume hierarchy over the triangles of a mesh, for exact
        point-to-surface distance queries.

        Median split on the longest axis of the centroids, at most four triangles per leaf, nodes in
        pre-order so that sub-trees can be built on separate threads into disjoint ranges (the result
        does not depend on the thread count). The triangles are stored as corner triples in leaf
        order, so that consecutive ranges are spatially coherent (the world cuts them into FCL
        sub-models). Queries are const and thread safe. */
    class TriangleBvh
    {
    public:
        /** \brief Builds the hierarchy over \e mesh (which must hold at least one triangle) using up
            to \e threads threads (>= 1). \throws InvalidArgument on an empty mesh or threads < 1. */
        TriangleBvh(const TriangleMesh &mesh, int threads = 1);

        /** \brief Nearest surface point to \e p. */
        TriangleHit closest(const Eigen::Vector3d &p) const;

        /** \brief The exact distance from \e p to the surface when it is below \e limit, else
            \e limit: min(d(p), limit). Faster than closest() for a small limit (subtrees farther than
            the limit are never opened). */
        double distanceBelow(const Eigen::Vector3d &p, double limit) const;

        /** \brief The nearest surface point to \e p when it lies closer than \e limit; triangle -1
            (and distance \e limit) when none does. Subtrees beyond the limit are never opened. */
        TriangleHit closestBelow(const Eigen::Vector3d &p, double limit) const;

        /** \brief True when some triangle comes closer than \e radius to the segment [a, b] (exact
            segment–triangle distance: endpoints vs faces, segment vs edges, and crossing). */
        bool segmentWithin(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const;

        /** \brief Number of triangles. */
        std::size_t triangleCount() const { return corners_.size() / 3; }
        /** \brief Corner \e k (0..2) of triangle \e t (in hierarchy order). */
        const Eigen::Vector3d &corner(std::size_t t, int k) const { return corners_[3 * t + k]; }
        /** \brief The box around all triangles. */
        const Eigen::AlignedBox3d &boundingBox() const { return nodes_.front().box; }
        /** \brief Heap memory held [bytes]. */
        std::size_t memoryBytes() const;

    private:
        /** Nearest triangle among those closer than sqrt(limitSq) (triangle = -1 when none). */
        TriangleHit closestWithin(const Eigen::Vector3d &p, double limitSq) const;

        struct Node
        {
            Eigen::AlignedBox3d box;
            std::uint32_t first{0};  // leaf: first triangle; inner: index of the right child
            std::uint32_t count{0};  // leaf: triangle count; inner: 0
        };

        /** Build scratch: a triangle with its centroid, kept together so that the splits read
            contiguous memory. */
        struct BuildItem
        {
            Eigen::Vector3d centroid;
            std::uint32_t triangle;
        };

        std::size_t subtreeNodes(std::size_t triangles) const;
        void build(std::size_t node, BuildItem *begin, BuildItem *end, const TriangleMesh &mesh, int parallelDepth);

        std::vector<Node> nodes_;
        std::vector<Eigen::Vector3d> corners_;
        BuildItem *orderBase_{nullptr};  // build scratch: triangles in leaf order
    };

    /** \brief Exact distance between segment [p, q] and triangle (a, b, c). */
    double segmentTriangleDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &q, const Eigen::Vector3d &a,
                                   const Eigen::Vector3d &b, const Eigen::Vector3d &c);

    /** \brief The point of triangle (a, b, c) nearest to \e p (Ericson, Real-Time Collision
        Detection §5.1.5; exact in the Voronoi regions of vertices, edges and face; degenerate
        triangles fall back on their edges, so the answer is always finite for finite input). */
    Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                           const Eigen::Vector3d &c);
}  // namespace flexroute

#endif
