#ifndef FLEXROUTE_SCENARIOS_DISTANCEFIELD_H
#define FLEXROUTE_SCENARIOS_DISTANCEFIELD_H

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/scenarios/Obstacle.h"
#include "flexroute/scenarios/TriangleBvh.h"
#include "flexroute/common/StopToken.h"

namespace flexroute
{
    /** \brief A regular grid of distances to the nearest obstacle over a region, with trilinear lookup.

        The grid spacing is h; it covers the region padded by cap + h on every side. Node values:
        - solid primitives: their exact signed distance (each node, skipped where the primitive's box
          is already farther than the node's value);
        - triangle surfaces: the exact distance at every node within δ = h·√3/2 of a triangle (the
          triangles are voxelized: each one visits the nodes of its box grown by δ); every other
          node gets min(distance to a triangle that visited it, h · EDT), where EDT is the exact
          Euclidean distance transform (Felzenszwalb–Huttenlocher, separable, O(N)) to the set S of
          nodes within δ. Every surface point lies within δ of a node of S, so such a node's true
          distance d satisfies |value − d| <= δ;
        - the node value is clamped to the cap (surfaces beyond the grid are at least cap away from
          the region).

        \b Bound: every node value v_i near the region satisfies min(d_i, cap) − δ <= v_i <= d_i + δ
        (surfaces outside the grid are at least cap away). Trilinear interpolation of a 1-Lipschitz
        function adds at most h·√3/2 (Jensen: Σ w_i |p − c_i| <= h·sqrt(Σ t_a(1 − t_a))). Hence for p
        in the region, with B = errorBound() = δ + h·√3/2 + float rounding = h·√3 + rounding:
            min(d(p), cap) − B <= value(p) <= d(p) + B,
        i.e. |value(p) − d(p)| <= B wherever d(p) <= cap. d is the signed distance to solids and the
        unsigned distance to surfaces, minimised over all obstacles. Values are floats.

        Built in parallel (z-slabs of the grid, and lines of the transform); the result does not
        depend on the thread count. */
    class DistanceField
    {
    public:
        /** \brief Builds the field. \e cellSize h > 0, \e cap > 0, \e threads >= 1.
            \throws InvalidArgument on a non-positive cell size or cap, a region that is empty or not
            finite, or more than \e maxNodes nodes. \throws Cancelled when \e stop asks to stop
            (polled per slab and line of the grid). */
        DistanceField(const Eigen::AlignedBox3d &region, double cellSize, double cap,
                      const std::vector<const Obstacle *> &solids, const std::vector<const TriangleBvh *> &surfaces,
                      int threads, std::size_t maxNodes = 64'000'000, const StopToken &stop = {});

        /** \brief Trilinear value at \e p; meaningful (within errorBound()) for p in region(). Points
            outside the grid are clamped onto it. */
        double value(const Eigen::Vector3d &p) const;

        /** \brief The guaranteed bound B: min(d, cap) − B <= value <= d + B in region(). */
        double errorBound() const { return errorBound_; }
        /** \brief The clamp value (the field never exceeds it). */
        double cap() const { return cap_; }
        /** \brief Grid spacing h. */
        double cellSize() const { return h_; }
        /** \brief The region the bound holds in. */
        const Eigen::AlignedBox3d &region() const { return region_; }
        /** \brief Node counts per axis. */
        const std::array<int, 3> &dimensions() const { return n_; }
        /** \brief Node value at grid index (i, j, k). */
        double nodeValue(int i, int j, int k) const { return values_[index(i, j, k)]; }
        /** \brief Position of node (i, j, k). */
        Eigen::Vector3d nodePosition(int i, int j, int k) const { return origin_ + h_ * Eigen::Vector3d(i, j, k); }
        /** \brief Heap memory held [bytes]. */
        std::size_t memoryBytes() const { return values_.capacity() * sizeof(float); }

    private:
        std::size_t index(int i, int j, int k) const
        {
            return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
        }
        void rasterizeSurfaces(const std::vector<const TriangleBvh *> &surfaces, int threads);
        /** \throws Cancelled when stop_ asks to stop. */
        void poll() const;
        /** Runs body(i) for every node index, on \e threads threads, polling between chunks. */
        template <typename Body>
        void forEachNode(int threads, const Body &body) const;
        /** The node index range [from, to] per axis inside the grid of the box [lo, hi] (relative to
            origin_); false when the box misses the grid or is not finite. */
        bool nodeRange(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, int from[3], int to[3]) const;
        void propagate(int threads);
        void addSolids(const std::vector<const Obstacle *> &solids, int threads);

        Eigen::AlignedBox3d region_;
        Eigen::Vector3d origin_;
        double h_;
        double cap_;
        double errorBound_{0.0};
        std::array<int, 3> n_{};
        std::vector<float> values_;
        StopToken stop_;
    };
}  // namespace flexroute

#endif
