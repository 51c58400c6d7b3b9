#include "flexroute/rod/RodProperties.h"

#include <cmath>
#include <string>

#include "flexroute/common/Errors.h"
#include "flexroute/materials/SectionStiffness.h"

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

    RodProperties RodProperties::fromMaterial(const ElasticMaterial &material, const CircularSection &section)
    {
        const SectionStiffness stiffness = sectionStiffness(material, section);
        RodProperties properties;
        properties.bendingStiffness = stiffness.bendingStiffness;
        properties.torsionalStiffness = stiffness.torsionalStiffness;
        properties.axialStiffness = stiffness.axialStiffness;
        properties.shearStiffness = stiffness.shearStiffness;
        properties.massPerLength = stiffness.massPerLength;
        properties.radius = section.outerRadius;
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
        requirePositive(radius, "radius [mm]");
        if (contactStiffness)
            requirePositive(*contactStiffness, "contact stiffness");
    }

    double RodProperties::effectiveTorsionalStiffness() const
    {
        return torsionalStiffness > 0.0 ? torsionalStiffness : bendingStiffness / 1.3;
    }

    double RodProperties::effectiveAxialStiffness() const
    {
        return axialStiffness ? *axialStiffness : solidAxialStiffness(bendingStiffness, radius);
    }

    double RodProperties::effectiveShearStiffness() const
    {
        if (shearStiffness)
            return *shearStiffness;
        if (!axialStiffness)
            return solidShearStiffness(bendingStiffness, effectiveTorsionalStiffness(), radius);
        // E A is known: G A = E A / (2 (1 + ν)) with ν = EI / GJ − 1, times the solid circle's κ(ν).
        const double nu = bendingStiffness / effectiveTorsionalStiffness() - 1.0;
        return cowperShearCoefficient(nu, 0.0) * *axialStiffness / (2.0 * (1.0 + nu));
    }
}  // namespace flexroute
