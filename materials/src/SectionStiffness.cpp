#include "flexroute/materials/SectionStiffness.h"

#include <cmath>
#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        constexpr double kSquareMetresPerSquareMillimetre = 1.0e-6;

        void requirePositive(double value, const char *name)
        {
            if (!std::isfinite(value) || value <= 0.0)
                throw InvalidArgument(std::string(name) + " " + formatNumber(value) + " must be finite and > 0");
        }
    }  // namespace

    double cowperShearCoefficient(double poissonsRatio, double radiusRatio)
    {
        if (!std::isfinite(poissonsRatio) || poissonsRatio <= -1.0)
            throw InvalidArgument("Poisson's ratio " + formatNumber(poissonsRatio) + " must be finite and > -1");
        if (!std::isfinite(radiusRatio) || radiusRatio < 0.0 || radiusRatio >= 1.0)
            throw InvalidArgument("radius ratio " + formatNumber(radiusRatio) + " must be in [0, 1)");
        const double nu = poissonsRatio;
        const double m2 = radiusRatio * radiusRatio;
        const double a = (1.0 + m2) * (1.0 + m2);
        return 6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2);
    }

    SectionStiffness sectionStiffness(const ElasticMaterial &material, const CircularSection &section)
    {
        material.validate();
        section.validate();
        const double e = material.youngsModulus;
        const double g = material.effectiveShearModulus();
        const double area = section.area();
        const double inertia = section.secondMomentOfArea();
        SectionStiffness stiffness;
        stiffness.bendingStiffness = e * inertia;
        stiffness.torsionalStiffness = 2.0 * g * inertia;
        stiffness.axialStiffness = e * area;
        stiffness.shearStiffness =
            cowperShearCoefficient(material.effectivePoissonsRatio(), section.radiusRatio()) * g * area;
        stiffness.massPerLength = material.density * area + material.addedMassPerLength;
        return stiffness;
    }

    double solidAxialStiffness(double bendingStiffness, double radiusMm)
    {
        requirePositive(bendingStiffness, "bending stiffness (EI)");
        requirePositive(radiusMm, "radius");
        const double r2 = kSquareMetresPerSquareMillimetre * radiusMm * radiusMm;
        return 4.0 * bendingStiffness / r2;
    }

    double solidShearStiffness(double bendingStiffness, double torsionalStiffness, double radiusMm)
    {
        requirePositive(bendingStiffness, "bending stiffness (EI)");
        requirePositive(torsionalStiffness, "torsional stiffness (GJ)");
        requirePositive(radiusMm, "radius");
        const double nu = bendingStiffness / torsionalStiffness - 1.0;  // E / (2 G) − 1 with E = EI/I, G = GJ/(2I)
        const double r2 = kSquareMetresPerSquareMillimetre * radiusMm * radiusMm;
        return cowperShearCoefficient(nu, 0.0) * 2.0 * torsionalStiffness / r2;
    }
}  // namespace flexroute
