// rodPropertiesOf: a scenario component's material (SI, as quoted) and radius (mm) as the rod's properties.

#include <cmath>

#include <gtest/gtest.h>

#include "flexroute/common/Errors.h"
#include "flexroute/refinement/ComponentRod.h"

using namespace flexroute;

namespace
{
    Component hoseComponent()
    {
        Component component;
        component.radius = 17.2;  // mm
        Material material;
        material.bendingStiffness = 0.48;
        material.torsionalStiffness = 0.0;  // absent: EI / 1.3
        material.massPerLength = 0.49;
        component.material = material;
        return component;
    }
}  // namespace

TEST(ComponentRod, ComponentMaterialAndRadiusConvertToSI)
{
    const RodProperties properties = rodPropertiesOf(hoseComponent());
    EXPECT_DOUBLE_EQ(properties.radius, 17.2);  // mm, like every length of the rod's API
    EXPECT_DOUBLE_EQ(properties.bendingStiffness, 0.48);
    EXPECT_DOUBLE_EQ(properties.effectiveTorsionalStiffness(), 0.48 / 1.3);
    EXPECT_FALSE(properties.axialStiffness.has_value());
}

TEST(ComponentRod, BadMaterialIsRejectedWithTheOffendingValue)
{
    Component component = hoseComponent();
    component.material.reset();
    EXPECT_THROW(rodPropertiesOf(component), InvalidArgument);
    component = hoseComponent();
    component.material->bendingStiffness = -1.0;
    try
    {
        rodPropertiesOf(component);
        FAIL() << "negative EI accepted";
    }
    catch (const InvalidArgument &error)
    {
        EXPECT_NE(std::string(error.what()).find("-1"), std::string::npos) << error.what();
    }
    component = hoseComponent();
    component.material->massPerLength = std::nan("");
    EXPECT_THROW(rodPropertiesOf(component), InvalidArgument);
}
