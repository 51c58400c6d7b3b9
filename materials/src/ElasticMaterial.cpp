#include "flexroute/materials/ElasticMaterial.h"

#include <cmath>
#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        void require(bool ok, const char *field, double value, const char *rule)
        {
            if (!ok)
                throw InvalidArgument(std::string("material ") + field + " " + formatNumber(value) + " must be " + rule);
        }
    }  // namespace

    void ElasticMaterial::validate() const
    {
        require(std::isfinite(youngsModulus) && youngsModulus > 0.0, "youngs_modulus", youngsModulus,
                "finite and > 0 [Pa]");
        if (shearModulus && poissonsRatio)
            throw InvalidArgument("material: give shear_modulus or poissons_ratio, not both (G = E / (2 (1 + nu)))");
        if (!shearModulus && !poissonsRatio)
            throw InvalidArgument("material: shear_modulus or poissons_ratio is required with youngs_modulus");
        if (shearModulus)
            require(std::isfinite(*shearModulus) && *shearModulus > 0.0, "shear_modulus", *shearModulus,
                    "finite and > 0 [Pa]");
        if (poissonsRatio)
            require(std::isfinite(*poissonsRatio) && *poissonsRatio > -1.0 && *poissonsRatio <= 0.5, "poissons_ratio",
                    *poissonsRatio, "in (-1, 0.5]");
        require(std::isfinite(density) && density >= 0.0, "density", density, "finite and >= 0 [kg/m^3]");
        require(std::isfinite(addedMassPerLength) && addedMassPerLength >= 0.0, "added_mass_per_length",
                addedMassPerLength, "finite and >= 0 [kg/m]");
    }

    double ElasticMaterial::effectiveShearModulus() const
    {
        return shearModulus ? *shearModulus : youngsModulus / (2.0 * (1.0 + *poissonsRatio));
    }

    double ElasticMaterial::effectivePoissonsRatio() const
    {
        return poissonsRatio ? *poissonsRatio : youngsModulus / (2.0 * *shearModulus) - 1.0;
    }
}  // namespace flexroute
