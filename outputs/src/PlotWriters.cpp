#include "flexroute/outputs/PlotWriters.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "flexroute/common/Format.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    using detail::fixed;
    using detail::general;

    namespace
    {
        constexpr double kVtkInfinity = 1e30;
        const char *const kColours[] = {"#1f5fbf", "#d9480f", "#2b8a3e", "#862e9c"};

        /** A "nice" tick step (1, 2 or 5 times a power of ten) for about \e ticks intervals over \e span. */
        double niceStep(double span, int ticks)
        {
            const double raw = span / ticks;
            const double power = std::pow(10.0, std::floor(std::log10(raw)));
            for (double m : {1.0, 2.0, 5.0, 10.0})
                if (raw <= m * power)
                    return m * power;
            return 10.0 * power;
        }

        struct Axis
        {
            double lo, hi, step;
            double map(double v, double from, double to) const { return from + (v - lo) / (hi - lo) * (to - from); }
        };

        Axis niceAxis(double lo, double hi, int ticks)
        {
            if (!(hi > lo))
            {
                lo -= 1.0;
                hi += 1.0;
            }
            const double step = niceStep(hi - lo, ticks);
            return {std::floor(lo / step) * step, std::ceil(hi / step) * step, step};
        }

        std::string tickLabel(double value, double step)
        {
            const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
            return fixed(std::abs(value) < 1e-12 * step ? 0.0 : value, decimals);
        }

        double vtkValue(double value)
        {
            if (std::isnan(value))
                return 0.0;
            return std::isfinite(value) ? value : std::copysign(kVtkInfinity, value);
        }
    }  // namespace

    std::string clearanceCsv(const std::vector<SampledConfiguration> &configurations)
    {
        std::ostringstream out;
        out << "# flexroute clearance along the centre-line: clearance = distance from the component surface to "
               "the nearest obstacle [mm] (negative = penetration); s, x, y, z in mm\n";
        out << "config,s,x,y,z,clearance\n";
        for (const SampledConfiguration &configuration : configurations)
            for (const ConfigurationSample &sample : configuration.samples)
                out << configuration.name << ',' << fixed(sample.s) << ',' << fixed(sample.position.x()) << ','
                    << fixed(sample.position.y()) << ',' << fixed(sample.position.z()) << ',' << fixed(sample.clearance)
                    << '\n';
        return out.str();
    }

    std::string clearanceSvg(const std::vector<SampledConfiguration> &configurations, std::optional<double> requiredClearance)
    {
        double sMax = 0.0, cLo = 0.0, cHi = 0.0;
        bool any = false;
        for (const SampledConfiguration &configuration : configurations)
            for (const ConfigurationSample &sample : configuration.samples)
            {
                any = true;
                sMax = std::max(sMax, sample.s);
                if (std::isfinite(sample.clearance))
                {
                    cLo = std::min(cLo, sample.clearance);
                    cHi = std::max(cHi, sample.clearance);
                }
            }
        if (!any)
            throw InvalidArgument("clearance plot: no configuration has a sample");
        if (requiredClearance && std::isfinite(*requiredClearance))
            cHi = std::max(cHi, *requiredClearance);
        const Axis x = niceAxis(0.0, sMax, 8), y = niceAxis(cLo, cHi, 6);
        const double width = 800, height = 420, left = 70, right = 20, top = 30, bottom = 60;
        const double x0 = left, x1 = width - right, y0 = height - bottom, y1 = top;
        std::ostringstream out;
        out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << width << "\" height=\"" << height
            << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
            << "<title>clearance along the centre-line</title>\n"
            << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height << "\" fill=\"white\"/>\n";
        out << "<g id=\"grid\" stroke=\"#e0e0e0\" stroke-width=\"1\">\n";
        for (double v = x.lo; v <= x.hi + 1e-9 * x.step; v += x.step)
            out << "<line x1=\"" << fixed(x.map(v, x0, x1), 2) << "\" y1=\"" << y0 << "\" x2=\"" << fixed(x.map(v, x0, x1), 2)
                << "\" y2=\"" << y1 << "\"/>\n";
        for (double v = y.lo; v <= y.hi + 1e-9 * y.step; v += y.step)
            out << "<line x1=\"" << x0 << "\" y1=\"" << fixed(y.map(v, y0, y1), 2) << "\" x2=\"" << x1 << "\" y2=\""
                << fixed(y.map(v, y0, y1), 2) << "\"/>\n";
        out << "</g>\n<g id=\"axes\" stroke=\"black\" stroke-width=\"1\">\n"
            << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x1 << "\" y2=\"" << y0 << "\"/>\n"
            << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x0 << "\" y2=\"" << y1 << "\"/>\n</g>\n";
        out << "<g id=\"ticks\" text-anchor=\"middle\">\n";
        for (double v = x.lo; v <= x.hi + 1e-9 * x.step; v += x.step)
        {
            const std::string px = fixed(x.map(v, x0, x1), 2);
            out << "<line x1=\"" << px << "\" y1=\"" << y0 << "\" x2=\"" << px << "\" y2=\"" << y0 + 5
                << "\" stroke=\"black\"/><text x=\"" << px << "\" y=\"" << y0 + 18 << "\">" << tickLabel(v, x.step)
                << "</text>\n";
        }
        for (double v = y.lo; v <= y.hi + 1e-9 * y.step; v += y.step)
        {
            const std::string py = fixed(y.map(v, y0, y1), 2);
            out << "<line x1=\"" << x0 - 5 << "\" y1=\"" << py << "\" x2=\"" << x0 << "\" y2=\"" << py
                << "\" stroke=\"black\"/><text x=\"" << x0 - 8 << "\" y=\"" << py
                << "\" text-anchor=\"end\" dominant-baseline=\"middle\">" << tickLabel(v, y.step) << "</text>\n";
        }
        out << "</g>\n<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << height - 15
            << "\" text-anchor=\"middle\">arc length s [mm]</text>\n"
            << "<text x=\"18\" y=\"" << (y0 + y1) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 "
            << (y0 + y1) / 2 << ")\">clearance [mm]</text>\n";
        const std::string zero = fixed(y.map(0.0, y0, y1), 2);
        out << "<line id=\"zero\" x1=\"" << x0 << "\" y1=\"" << zero << "\" x2=\"" << x1 << "\" y2=\"" << zero
            << "\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
        if (requiredClearance && std::isfinite(*requiredClearance) && *requiredClearance > 0.0)
        {
            const std::string py = fixed(y.map(*requiredClearance, y0, y1), 2);
            out << "<line id=\"required\" x1=\"" << x0 << "\" y1=\"" << py << "\" x2=\"" << x1 << "\" y2=\"" << py
                << "\" stroke=\"#c92a2a\" stroke-dasharray=\"6 4\"/>\n";
        }
        for (std::size_t c = 0; c < configurations.size(); ++c)
        {
            const SampledConfiguration &configuration = configurations[c];
            out << "<polyline class=\"curve\" id=\"curve-" << detail::escapeXml(configuration.name) << "\" fill=\"none\" stroke=\""
                << kColours[c % 4] << "\" stroke-width=\"1.8\" points=\"";
            for (std::size_t i = 0; i < configuration.samples.size(); ++i)
            {
                const ConfigurationSample &sample = configuration.samples[i];
                const double value = std::isfinite(sample.clearance) ? sample.clearance : (sample.clearance > 0 ? y.hi : y.lo);
                out << (i ? " " : "") << fixed(x.map(sample.s, x0, x1), 2) << ',' << fixed(y.map(value, y0, y1), 2);
            }
            out << "\"/>\n";
        }
        out << "<g id=\"legend\">\n";
        double ly = top + 12;
        for (std::size_t c = 0; c < configurations.size(); ++c, ly += 18)
            out << "<line x1=\"" << x1 - 150 << "\" y1=\"" << ly << "\" x2=\"" << x1 - 120 << "\" y2=\"" << ly << "\" stroke=\""
                << kColours[c % 4] << "\" stroke-width=\"2\"/><text x=\"" << x1 - 112 << "\" y=\"" << ly
                << "\" dominant-baseline=\"middle\">" << detail::escapeXml(configurations[c].name) << "</text>\n";
        if (requiredClearance && std::isfinite(*requiredClearance) && *requiredClearance > 0.0)
            out << "<line x1=\"" << x1 - 150 << "\" y1=\"" << ly << "\" x2=\"" << x1 - 120 << "\" y2=\"" << ly
                << "\" stroke=\"#c92a2a\" stroke-dasharray=\"6 4\"/><text x=\"" << x1 - 112 << "\" y=\"" << ly
                << "\" dominant-baseline=\"middle\">required " << general(*requiredClearance) << " mm</text>\n";
        out << "</g>\n</svg>\n";
        return out.str();
    }

    std::string routeVtp(const std::vector<SampledConfiguration> &configurations)
    {
        std::size_t points = 0;
        for (const SampledConfiguration &configuration : configurations)
            points += configuration.samples.size();
        std::ostringstream out;
        out << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
            << "  <PolyData>\n"
            << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"0\" NumberOfLines=\""
            << configurations.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
            << "      <PointData Scalars=\"clearance\" Vectors=\"tangent\">\n";
        auto scalarArray = [&](const char *name, const char *type, auto value) {
            out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
            for (std::size_t c = 0; c < configurations.size(); ++c)
                for (const ConfigurationSample &sample : configurations[c].samples)
                    out << "          " << value(c, sample) << '\n';
            out << "        </DataArray>\n";
        };
        scalarArray("clearance", "Float64", [](std::size_t, const ConfigurationSample &p) { return general(vtkValue(p.clearance), 17); });
        scalarArray("curvature", "Float64", [](std::size_t, const ConfigurationSample &p) { return general(vtkValue(p.curvature), 17); });
        scalarArray("s", "Float64", [](std::size_t, const ConfigurationSample &p) { return general(p.s, 17); });
        scalarArray("config", "Int32", [](std::size_t c, const ConfigurationSample &) { return std::to_string(c); });
        out << "        <DataArray type=\"Float64\" Name=\"tangent\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (const SampledConfiguration &configuration : configurations)
            for (const ConfigurationSample &p : configuration.samples)
                out << "          " << general(p.tangent.x(), 17) << ' ' << general(p.tangent.y(), 17) << ' '
                    << general(p.tangent.z(), 17) << '\n';
        out << "        </DataArray>\n      </PointData>\n"
            << "      <CellData Scalars=\"config\">\n"
            << "        <DataArray type=\"Int32\" Name=\"config\" format=\"ascii\">\n";
        for (std::size_t c = 0; c < configurations.size(); ++c)
            out << "          " << c << '\n';
        out << "        </DataArray>\n      </CellData>\n"
            << "      <Points>\n        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (const SampledConfiguration &configuration : configurations)
            for (const ConfigurationSample &p : configuration.samples)
                out << "          " << general(p.position.x(), 17) << ' ' << general(p.position.y(), 17) << ' '
                    << general(p.position.z(), 17) << '\n';
        out << "        </DataArray>\n      </Points>\n      <Lines>\n"
            << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
        for (std::size_t i = 0; i < points; ++i)
            out << "          " << i << '\n';
        out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
        std::size_t offset = 0;
        for (const SampledConfiguration &configuration : configurations)
        {
            offset += configuration.samples.size();
            out << "          " << offset << '\n';
        }
        out << "        </DataArray>\n      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
        return out.str();
    }
}  // namespace flexroute
