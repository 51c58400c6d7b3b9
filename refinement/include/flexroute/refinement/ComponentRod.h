#ifndef FLEXROUTE_REFINEMENT_COMPONENTROD_H
#define FLEXROUTE_REFINEMENT_COMPONENTROD_H

#include "flexroute/rod/RodProperties.h"
#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    /** \brief The rod properties of a scenario's component: its material (SI, as quoted) and radius (mm).
        \throws InvalidArgument if the component has no material or a value is out of range. */
    RodProperties rodPropertiesOf(const Component &component);
}  // namespace flexroute

#endif
