#ifndef FLEXROUTE_MATERIALS_MATERIALPRESETS_H
#define FLEXROUTE_MATERIALS_MATERIALPRESETS_H

#include <string>
#include <vector>

#include "flexroute/materials/ElasticMaterial.h"

namespace flexroute
{
    /** \brief A named material of the project's table (docs/materials.md gives the source of every
        number and the range it was taken from). */
    struct MaterialPreset
    {
        std::string name;          ///< e.g. "epdm-hose"
        ElasticMaterial material;  ///< E, ν, ρ; no added mass
        std::string source;        ///< short citation of the handbook or standard
    };

    /** \brief All presets, in a fixed order: epdm-hose, pvc-cable, aluminium-tube, steel-brake-line, ... */
    const std::vector<MaterialPreset> &materialPresets();

    /** \brief The preset called \e name. \throws InvalidArgument naming \e name and listing the known presets. */
    const MaterialPreset &materialPreset(const std::string &name);
}  // namespace flexroute

#endif
