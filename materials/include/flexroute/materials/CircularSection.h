#ifndef FLEXROUTE_MATERIALS_CIRCULARSECTION_H
#define FLEXROUTE_MATERIALS_CIRCULARSECTION_H

namespace flexroute
{
    /** \brief A solid or hollow circular cross-section [mm]: outer radius r_o and inner radius r_i
        (0 for a solid section). Areas and second moments are returned in SI (m², m⁴), ready to be
        multiplied by moduli in Pa. */
    struct CircularSection
    {
        double outerRadius{0.0};  ///< r_o [mm], > 0
        double innerRadius{0.0};  ///< r_i [mm], 0 <= r_i < r_o

        /** \brief \throws InvalidArgument naming the offending radius (radius or inner_radius) and its value. */
        void validate() const;

        /** \brief A = π (r_o² − r_i²) [m²]. */
        double area() const;

        /** \brief I = π (r_o⁴ − r_i⁴) / 4 [m⁴], about a diameter; the polar moment is 2 I. */
        double secondMomentOfArea() const;

        /** \brief m = r_i / r_o. */
        double radiusRatio() const { return innerRadius / outerRadius; }
    };
}  // namespace flexroute

#endif
