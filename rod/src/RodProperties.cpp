#include "flexroute/rod/RodProperties.h"

#include <cmath>
#include <string>

#include "flexroute/statespace/Errors.h"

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

    RodProperties RodProperties::fromComponent(const Component &component)
    {
        if (!component.material)
            throw InvalidArgument("component.material is required for the rod model");
        const Material &material = *component.material;
        RodProperties properties;
        properties.bendingStiffness = material.bendingStiffness;
        properties.torsionalStiffness = material.torsionalStiffness;
        properties.axialStiffness = material.axialStiffness;
        properties.shearStiffness = material.shearStiffness;
        properties.massPerLength = material.massPerLength;
        properties.radius = component.radius * 1.0e-3;  // mm -> m
        properties.validate();
        return properties;
    }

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
