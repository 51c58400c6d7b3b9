#ifndef FLEXROUTE_GEOMETRY_MANUFACTURINGRULES_H
#define FLEXROUTE_GEOMETRY_MANUFACTURINGRULES_H

#include <vector>

namespace flexroute
{
    /** \brief The manufacturing constraints h_m of the paper's Eq. 7.

        Every bend radius must be one of the allowed radii (bending dies), each >= r_min; every
        straight run between two bends must be at least l_min long, and the first and last straight
        runs at least l_min / 2. */
    class ManufacturingRules
    {
    public:
        /** \brief Validates and stores the rules. An empty \e bendRadii means {minBendRadius}.
            The allowed radii are sorted ascending and de-duplicated.
            \throws InvalidArgument if r_min <= 0 or not finite, l_min < 0 or not finite, or any
            allowed radius is not finite or below r_min. */
        ManufacturingRules(double minBendRadius, double minStraightLength, std::vector<double> bendRadii = {});

        /** \brief r_min [mm]. */
        double minBendRadius() const { return minBendRadius_; }

        /** \brief l_min [mm]. */
        double minStraightLength() const { return minStraightLength_; }

        /** \brief The allowed bend radii, ascending, each >= r_min. Never empty. */
        const std::vector<double> &bendRadii() const { return bendRadii_; }

        /** \brief True when \e radius equals an allowed radius to relative tolerance kRuleTolerance. */
        bool isAllowedRadius(double radius) const;

    private:
        double minBendRadius_;
        double minStraightLength_;
        std::vector<double> bendRadii_;
    };
}  // namespace flexroute

#endif
