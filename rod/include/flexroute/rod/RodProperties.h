#ifndef FLEXROUTE_ROD_RODPROPERTIES_H
#define FLEXROUTE_ROD_RODPROPERTIES_H

#include <optional>

#include "flexroute/materials/CircularSection.h"
#include "flexroute/materials/ElasticMaterial.h"

namespace flexroute
{
    /** \brief Mechanical properties of the rod: the section's stiffnesses and mass as datasheets and the
        scenario format quote them (EI, GJ [N m²], EA, GA [N], mass per length [kg/m]) and the outer
        radius of the cross-section in millimetres, like every length of the API.

        No stiffness is capped. Absent values follow from what is given, for the solid circular section
        of this radius: GJ = EI / 1.3 (ν = 0.3); EA = 4 EI / r²; GA = κ(ν) EA / (2 (1 + ν)) with
        ν = EI / GJ − 1 and Cowper's κ of a solid circle (= κ(ν) 2 GJ / r² when EA is the default too;
        docs/materials.md). fromMaterial()
        fills every field from a material and a hollow or solid section. The contact stiffness K^C
        [N/m^{2.5}] defaults to the value at which the weight per length produces a Hertz
        penetration of 1 % of the radius. */
    struct RodProperties
    {
        double bendingStiffness{0.0};              ///< EI [N m²], > 0
        double torsionalStiffness{0.0};            ///< GJ [N m²]; <= 0 means EI / 1.3
        std::optional<double> axialStiffness;      ///< EA [N], > 0 when given
        std::optional<double> shearStiffness;      ///< GA [N], > 0 when given
        double massPerLength{0.0};                 ///< [kg/m], >= 0
        double radius{1.0};                        ///< outer radius of the cross-section [mm], > 0
        std::optional<double> contactStiffness;    ///< K^C [N/m^{2.5}], > 0 when given

        /** \brief EI, GJ, EA, GA and the mass of \e material on \e section (materials/), radius = the
            section's outer radius. \throws InvalidArgument as sectionStiffness(). */
        static RodProperties fromMaterial(const ElasticMaterial &material, const CircularSection &section);

        /** \brief Checks every field. \throws InvalidArgument naming the offending field and value. */
        void validate() const;

        /** \brief GJ, with the EI / 1.3 default applied. */
        double effectiveTorsionalStiffness() const;
        /** \brief EA, with the solid-section default 4 EI / r² applied. */
        double effectiveAxialStiffness() const;
        /** \brief GA, with the default κ(ν) EA / (2 (1 + ν)) applied (EA given or defaulted). */
        double effectiveShearStiffness() const;
    };
}  // namespace flexroute

#endif
