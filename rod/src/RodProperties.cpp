#include "flexroute/rod/RodProperties.h"

#include <cmath>
#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        void requirePositive(double value, const char *name)
        {
            if (!std::isfinite(value) || value <= 0.0)
                throw InvalidArgument(std::string(name) + " " + formatNumber(value) + " must be finite and > 0");
        }
    }  // namespace

    void RodProperties::validate() const
    {
        requirePositive(bendingStiffness, "bending_stiffness (EI)");
        if (!std::isfinite(torsionalStiffness))
            throw InvalidArgument("torsional_stiffness (GJ) " + formatNumber(torsionalStiffness) + " must be finite");
        if (axialStiffness)
            requirePositive(*axialStiffness, "axial_stiffness (EA)");
        if (shearStiffness)
            requirePositive(*shearStiffness, "shear_stiffness (GA)");
        if (!std::isfinite(massPerLength) || massPerLength < 0.0)
            throw InvalidArgument("mass_per_length " + formatNumber(massPerLength) + " must be finite and >= 0");
        requirePositive(radius, "radius");
        if (contactStiffness)
            requirePositive(*contactStiffness, "contact stiffness");
        requirePositive(axialCapFactor, "axial cap factor");
    }

    double RodProperties::effectiveTorsionalStiffness() const
    {
        return torsionalStiffness > 0.0 ? torsionalStiffness : bendingStiffness / 1.3;
    }
}  // namespace flexroute
