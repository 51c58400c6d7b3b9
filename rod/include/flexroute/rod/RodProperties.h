#ifndef FLEXROUTE_ROD_RODPROPERTIES_H
#define FLEXROUTE_ROD_RODPROPERTIES_H

#include <optional>

namespace flexroute
{
    /** \brief Mechanical properties of the rod in SI units (N, m, kg) — the rod's internal units.

        Lengths of the world (routes, radii) are millimetres; rodPropertiesOf() (refinement/) converts a
        scenario's component.
        Axial and shear stiffness are optional: the rod caps them (and uses the cap when absent) at
        axialCapFactor · EI / h² with h the rest element length, which keeps the axial strain far
        below 1e-3 for any realistic load while keeping the Hessian well conditioned (see docs/rod.md).
        The contact stiffness K^C [N/m^{2.5}] defaults to the value at which the weight per length
        produces a Hertz penetration of 1 % of the radius. */
    struct RodProperties
    {
        double bendingStiffness{0.0};              ///< EI [N m²], > 0
        double torsionalStiffness{0.0};            ///< GJ [N m²]; <= 0 means EI / 1.3
        std::optional<double> axialStiffness;      ///< EA [N], > 0 when given (capped)
        std::optional<double> shearStiffness;      ///< GA [N], > 0 when given (capped)
        double massPerLength{0.0};                 ///< ρA [kg/m], >= 0
        double radius{0.001};                      ///< outer radius of the cross-section [m], > 0
        std::optional<double> contactStiffness;    ///< K^C [N/m^{2.5}], > 0 when given
        double axialCapFactor{1.0e3};              ///< cap of EA and GA in units of EI / h², > 0

        /** \brief Checks every field. \throws InvalidArgument naming the offending field and value. */
        void validate() const;

        /** \brief GJ, with the EI / 1.3 default applied. */
        double effectiveTorsionalStiffness() const;
    };
}  // namespace flexroute

#endif
