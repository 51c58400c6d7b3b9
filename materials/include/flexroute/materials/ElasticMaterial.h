#ifndef FLEXROUTE_MATERIALS_ELASTICMATERIAL_H
#define FLEXROUTE_MATERIALS_ELASTICMATERIAL_H

#include <optional>

namespace flexroute
{
    /** \brief A linear elastic, isotropic material in SI units, as datasheets quote it: Young's modulus,
        either the shear modulus or Poisson's ratio (never both), the density, and a mass per length
        that the component carries without stiffness (coolant, conductors).

        The fields mirror the `material:` keys of format flexroute-scenario/2 (docs/materials.md). */
    struct ElasticMaterial
    {
        double youngsModulus{0.0};             ///< E [Pa], > 0
        std::optional<double> shearModulus;    ///< G [Pa], > 0; exclusive with poissonsRatio
        std::optional<double> poissonsRatio;   ///< ν in (−1, 0.5]; exclusive with shearModulus
        double density{0.0};                   ///< ρ [kg/m³], >= 0
        double addedMassPerLength{0.0};        ///< [kg/m], >= 0

        /** \brief \throws InvalidArgument naming the first offending field (youngs_modulus,
            shear_modulus, poissons_ratio, density, added_mass_per_length) and its value, or when both
            or neither of shear_modulus and poissons_ratio are given. */
        void validate() const;

        /** \brief G: the given shear modulus, or E / (2 (1 + ν)). \pre validate() passes. */
        double effectiveShearModulus() const;

        /** \brief ν: the given Poisson's ratio, or E / (2 G) − 1 (not restricted to (−1, 0.5] when
            derived from a given G: an anisotropic material may have any positive E and G).
            \pre validate() passes. */
        double effectivePoissonsRatio() const;
    };
}  // namespace flexroute

#endif
