#ifndef FLEXROUTE_SCENARIOS_SCENARIOERROR_H
#define FLEXROUTE_SCENARIOS_SCENARIOERROR_H

#include "flexroute/common/InputError.h"

namespace flexroute
{
    /** \brief A scenario that breaks a rule of the `flexroute-scenario/1` or `/2` format
        (docs/scenario.md), or a mesh file it references: "<file>: <key path>: <problem>". The
        command line prints it and exits with status 2. One type with the mesh readers' errors
        (meshes/), so that a mesh's problem is caught, and named, as the scenario's. */
    using ScenarioError = InputError;
}  // namespace flexroute

#endif
