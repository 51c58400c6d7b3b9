#include "flexroute/refinement/ComponentRod.h"

#include "flexroute/common/Errors.h"

namespace flexroute
{
    RodProperties rodPropertiesOf(const Component &component)
    {
        if (!component.material)
            throw InvalidArgument("component.material is required for the rod model");
        const Material &material = *component.material;
        RodProperties properties;
        properties.bendingStiffness = material.bendingStiffness;
        properties.torsionalStiffness = material.torsionalStiffness;
        properties.axialStiffness = material.axialStiffness;
        properties.shearStiffness = material.shearStiffness;
        properties.massPerLength = material.massPerLength;
        properties.radius = component.radius;  // mm
        properties.validate();
        return properties;
    }
}  // namespace flexroute
