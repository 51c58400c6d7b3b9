#ifndef FLEXROUTE_PLANNERS_DIRECTIONGRID_H
#define FLEXROUTE_PLANNERS_DIRECTIONGRID_H

#include <vector>

#include <Eigen/Core>

namespace flexroute
{
    /** \brief The directional grid V_D ⊂ S² of the paper's §3.4: the primitive integer vectors v
        (gcd(|v_x|, |v_y|, |v_z|) = 1) with max|v_i| <= N_D, normalised. N_D = 1, 2, 3 give 26, 98
        and 290 directions.

        Directions are indexed 0..size()-1 in lexicographic order of (v_x, v_y, v_z), so indices are
        the same on every run. Every direction's opposite is also in the grid. */
    class DirectionGrid
    {
    public:
        /** \brief Builds V_D for hit resolution \e resolution (N_D).
            \throws InvalidArgument if resolution < 1 or > 16. */
        explicit DirectionGrid(int resolution);

        /** \brief N_D. */
        int resolution() const { return resolution_; }

        /** \brief |V_D|. */
        int size() const { return static_cast<int>(integer_.size()); }

        /** \brief The primitive integer vector of direction \e index (0 <= index < size()). */
        const Eigen::Vector3i &integer(int index) const { return integer_[index]; }

        /** \brief The unit vector of direction \e index. */
        const Eigen::Vector3d &unit(int index) const { return unit_[index]; }

        /** \brief The index of the direction of the non-zero integer vector \e v (reduced to its
            primitive vector first), or -1 when that primitive vector is not in V_D or v = 0. */
        int indexOf(const Eigen::Vector3i &v) const;

        /** \brief The index of the opposite direction -d. */
        int opposite(int index) const { return opposite_[index]; }

        /** \brief The index of the direction closest in angle to \e direction (any non-zero vector;
            ties go to the lower index). */
        int nearest(const Eigen::Vector3d &direction) const;

        /** \brief The index of a direction equal to the unit vector \e direction to within
            \e tolerance (component-wise), or -1. */
        int find(const Eigen::Vector3d &direction, double tolerance = 1e-12) const;

    private:
        int lookupIndex(const Eigen::Vector3i &primitive) const;

        int resolution_;
        std::vector<Eigen::Vector3i> integer_;
        std::vector<Eigen::Vector3d> unit_;
        std::vector<int> opposite_;
        std::vector<int> lookup_;  // (2N+1)³ table: primitive vector -> index, -1 otherwise
    };

    /** \brief gcd of the absolute values of the components (0 for the zero vector). */
    int componentGcd(const Eigen::Vector3i &v);
}  // namespace flexroute

#endif
