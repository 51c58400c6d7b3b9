#ifndef FLEXROUTE_SCENARIOS_COMPONENT_H
#define FLEXROUTE_SCENARIOS_COMPONENT_H

#include <optional>
#include <vector>

#include "flexroute/geometry/ManufacturingRules.h"

namespace flexroute
{
    /** \brief `component.material`, converted to SI values as read (N·m², N, kg/m). */
    struct Material
    {
        double bendingStiffness{0.0};   ///< EI [N m²]
        double torsionalStiffness{0.0}; ///< GJ [N m²]; default EI / 1.3
        std::optional<double> axialStiffness;  ///< EA [N]; the rod chooses a default when absent
        std::optional<double> shearStiffness;  ///< GA [N]; the rod chooses a default when absent
        double massPerLength{0.0};      ///< [kg/m]
    };

    /** \brief `component:` — the flexible 1D component. */
    struct Component
    {
        double radius{1.0};             ///< [mm]
        double clearance{0.0};          ///< [mm], extra gap demanded except on the port legs
        double minBendRadius{1.0};      ///< r_min [mm]
        std::vector<double> bendRadii;  ///< allowed radii, ascending; defaults to {r_min}
        double minStraightLength{0.0};  ///< l_min [mm]
        std::optional<Material> material;
        bool preformed{true};

        /** \brief The manufacturing rules h_m of this component. */
        ManufacturingRules rules() const { return ManufacturingRules(minBendRadius, minStraightLength, bendRadii); }
    };
}  // namespace flexroute

#endif
