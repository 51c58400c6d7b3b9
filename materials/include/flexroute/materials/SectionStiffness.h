#ifndef FLEXROUTE_MATERIALS_SECTIONSTIFFNESS_H
#define FLEXROUTE_MATERIALS_SECTIONSTIFFNESS_H

#include "flexroute/materials/CircularSection.h"
#include "flexroute/materials/ElasticMaterial.h"

namespace flexroute
{
    /** \brief The stiffnesses and the mass per length of a rod's cross-section in SI units, as the
        scenario format quotes them: EI, GJ [N m²], EA, GA [N], mass per length [kg/m]. */
    struct SectionStiffness
    {
        double bendingStiffness{0.0};    ///< EI [N m²]
        double torsionalStiffness{0.0};  ///< GJ [N m²]
        double axialStiffness{0.0};      ///< EA [N]
        double shearStiffness{0.0};      ///< GA [N] (κ G A, the effective shear stiffness)
        double massPerLength{0.0};       ///< [kg/m]
    };

    /** \brief Cowper's (1966) shear coefficient of a hollow circle,
        κ = 6 (1 + ν)(1 + m²)² / ((7 + 6ν)(1 + m²)² + (20 + 12ν) m²), m = r_i / r_o;
        6 (1 + ν) / (7 + 6ν) for a solid circle (m = 0), 2 (1 + ν) / (4 + 3ν) for a thin ring (m → 1).
        \throws InvalidArgument unless ν > −1 and 0 <= m < 1 (both finite). */
    double cowperShearCoefficient(double poissonsRatio, double radiusRatio);

    /** \brief EI = E I, GJ = 2 G I, EA = E A, GA = κ G A (Cowper), mass = ρ A + added
        (docs/materials.md). \throws InvalidArgument as ElasticMaterial::validate() and
        CircularSection::validate(). */
    SectionStiffness sectionStiffness(const ElasticMaterial &material, const CircularSection &section);

    /** \brief EA of a solid circular section of outer radius \e radiusMm [mm] with bending stiffness
        EI [N m²]: E = EI / I, EA = E A = 4 EI / r². The default when only EI is known.
        \throws InvalidArgument unless both are finite and > 0. */
    double solidAxialStiffness(double bendingStiffness, double radiusMm);

    /** \brief GA of a solid circular section of outer radius \e radiusMm [mm] with bending and
        torsional stiffness EI, GJ [N m²]: G = GJ / (2 I), ν = EI / GJ − 1, GA = κ(ν) G A =
        κ(ν) 2 GJ / r² with Cowper's κ of a solid circle. The default when only EI and GJ are known.
        \throws InvalidArgument unless all three are finite and > 0. */
    double solidShearStiffness(double bendingStiffness, double torsionalStiffness, double radiusMm);
}  // namespace flexroute

#endif
