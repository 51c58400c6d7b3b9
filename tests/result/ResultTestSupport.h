// Shared fixtures of the result and outputs tests: a hand-made three-bend route, its scenario and
// world, a route result built from first principles, and a minimal XML well-formedness checker.
#ifndef FLEXROUTE_TESTS_RESULT_SUPPORT_H
#define FLEXROUTE_TESTS_RESULT_SUPPORT_H

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/common/Constants.h"
#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/geometry/Route.h"
#include "flexroute/result/RouteResult.h"
#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"

namespace flexroute::test
{

    /** Corners P0 = 0, P1 = (100,0,0), P2 = (100,100,0), P3 = (100,100,100), P4 = (0,100,100):
        +x, then +y (plane normal +z), then +z (normal +x), then −x (normal −y); CLR 20, 90° bends.
        Hand-computed: tangent length 20; L = 80, 60, 60, final 80; R = 0, +90°, −90°.
        \e secondCornerY moves P2 (and P3) along y to shorten the middle straight. */
    inline Route threeBendRoute(double radius = 20.0, double secondCornerY = 100.0)
    {
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d p1(100, 0, 0), p2(100, secondCornerY, 0), p3(100, secondCornerY, 100);
        Route route;
        route.append(ConstructionSegment::line(Eigen::Vector3d::Zero(), x, 30.0));
        const double half = 0.5 * secondCornerY;  // the middle straight is split evenly between the segments
        route.append(ConstructionSegment::bendAtCorner(p1, x, y, radius, 70.0, half));
        route.append(ConstructionSegment::bendAtCorner(p2, y, z, radius, half, 30.0));
        route.append(ConstructionSegment::bendAtCorner(p3, z, -x, radius, 70.0, 100.0));
        return route;
    }

    inline Scenario threeBendScenario(std::vector<ObstacleSpec> obstacles = {})
    {
        Scenario scenario;
        scenario.name = "three-bends";
        scenario.component.radius = 2.0;
        scenario.component.clearance = 1.0;
        scenario.component.minBendRadius = 20.0;
        scenario.component.bendRadii = {20.0, 30.0};
        scenario.component.minStraightLength = 10.0;
        scenario.start = Pose::make(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
        scenario.goal = Pose::make(Eigen::Vector3d(0, 100, 100), -Eigen::Vector3d::UnitX());
        scenario.bounds = Bounds{Eigen::Vector3d(-20, -20, -20), Eigen::Vector3d(140, 140, 140)};
        if (obstacles.empty())
            obstacles.push_back({SphereSpec{Eigen::Vector3d(40, 60, 40), 10.0}, "obstacles[0].sphere"});
        scenario.obstacles = std::move(obstacles);
        return scenario;
    }

    /** A route result per docs/route.md for \e route in \e world, its figures computed here from first
        principles (the test's own builder, independent of buildRouteResult()). */
    inline RouteResult routeResult(const Route &route, const Scenario &scenario, const World &world)
    {
        NominalResult nominal;
        double shortest = INFINITY, first = 0, current = 0, minClearance = INFINITY, minRadius = INFINITY;
        int arcs = 0;
        for (const CurvePiece &p : route.pieces())
        {
            if (p.isArc())
            {
                if (arcs == 0)
                    first = current;
                else
                    shortest = std::min(shortest, current);
                ++arcs;
                current = 0;
                minRadius = std::min(minRadius, p.radius);
            }
            else
                current += p.length;
            nominal.segments.push_back(p);
        }
        for (const CurveSample &sample : route.sample(1.0))
        {
            const double clearance = world.distance(sample.position) - scenario.component.radius;
            minClearance = std::min(minClearance, clearance);
            nominal.samples.push_back({sample.s, sample.position, sample.tangent, sample.curvature, clearance});
        }
        nominal.length = route.length();
        nominal.cost = route.length();
        nominal.minBendRadius = arcs ? minRadius : INFINITY;
        nominal.minStraightLength = arcs ? std::min({shortest, 2 * first, 2 * current}) : INFINITY;
        nominal.minClearance = minClearance;
        nominal.bends = arcs;
        ComponentResult component;
        component.name = scenario.name;
        component.status = ResultStatus::Solved;
        component.nominal = std::move(nominal);
        component.stats.time = {0.1, 0.0, 0.2, 0.0, 0.3};  // prepare, sweep, search, refine, total
        RouteResult result;
        result.scenario = scenario.name;
        result.status = ResultStatus::Solved;
        result.components.push_back(std::move(component));
        return result;
    }

    /** The nominal part of a result made by routeResult(). */
    inline NominalResult &nominalOf(RouteResult &result)
    {
        return *result.components.front().nominal;
    }

    /** A parsed XML element (enough for SVG and VTP checks). */
    struct XmlElement
    {
        std::string name;
        std::map<std::string, std::string> attributes;
        std::string text;
        std::vector<XmlElement> children;

        std::vector<const XmlElement *> findAll(const std::string &tag) const
        {
            std::vector<const XmlElement *> out;
            if (name == tag)
                out.push_back(this);
            for (const XmlElement &child : children)
                for (const XmlElement *e : child.findAll(tag))
                    out.push_back(e);
            return out;
        }
    };

    /** A minimal well-formedness parser: prolog, comments, nested elements with quoted attributes,
        matching end tags, a single root, no stray '<' or '&' in text. Throws std::runtime_error. */
    class XmlParser
    {
    public:
        explicit XmlParser(const std::string &text) : t_(text) {}

        XmlElement parse()
        {
            skipMisc();
            XmlElement root = element();
            skipMisc();
            if (i_ != t_.size())
                fail("content after the root element");
            return root;
        }

    private:
        [[noreturn]] void fail(const std::string &what) const
        {
            throw std::runtime_error("XML error at byte " + std::to_string(i_) + ": " + what);
        }
        bool starts(const char *s) const { return t_.compare(i_, std::strlen(s), s) == 0; }
        void skipSpace()
        {
            while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_])))
                ++i_;
        }
        void skipMisc()
        {
            for (;;)
            {
                skipSpace();
                if (starts("<?"))
                    skipPast("?>");
                else if (starts("<!--"))
                    skipPast("-->");
                else
                    return;
            }
        }
        void skipPast(const char *end)
        {
            const std::size_t at = t_.find(end, i_);
            if (at == std::string::npos)
                fail(std::string("missing ") + end);
            i_ = at + std::strlen(end);
        }
        std::string name()
        {
            const std::size_t from = i_;
            while (i_ < t_.size() && (std::isalnum(static_cast<unsigned char>(t_[i_])) || t_[i_] == '_' || t_[i_] == '-' ||
                                      t_[i_] == ':' || t_[i_] == '.'))
                ++i_;
            if (i_ == from)
                fail("expected a name");
            return t_.substr(from, i_ - from);
        }
        XmlElement element()
        {
            if (!starts("<"))
                fail("expected '<'");
            ++i_;
            XmlElement e;
            e.name = name();
            for (;;)
            {
                skipSpace();
                if (starts("/>"))
                {
                    i_ += 2;
                    return e;
                }
                if (starts(">"))
                {
                    ++i_;
                    break;
                }
                const std::string key = name();
                skipSpace();
                if (!starts("="))
                    fail("expected '=' after attribute " + key);
                ++i_;
                skipSpace();
                if (i_ >= t_.size() || (t_[i_] != '"' && t_[i_] != '\''))
                    fail("unquoted attribute " + key);
                const char quote = t_[i_++];
                const std::size_t end = t_.find(quote, i_);
                if (end == std::string::npos)
                    fail("unterminated attribute " + key);
                const std::string value = t_.substr(i_, end - i_);
                if (value.find('<') != std::string::npos)
                    fail("'<' in attribute " + key);
                if (!e.attributes.emplace(key, value).second)
                    fail("duplicate attribute " + key);
                i_ = end + 1;
            }
            for (;;)
            {
                if (i_ >= t_.size())
                    fail("unterminated element " + e.name);
                if (starts("<!--"))
                    skipPast("-->");
                else if (starts("</"))
                {
                    i_ += 2;
                    if (name() != e.name)
                        fail("mismatched end tag for " + e.name);
                    skipSpace();
                    if (!starts(">"))
                        fail("expected '>'");
                    ++i_;
                    return e;
                }
                else if (starts("<"))
                    e.children.push_back(element());
                else
                {
                    if (t_[i_] == '&' && !(starts("&amp;") || starts("&lt;") || starts("&gt;") || starts("&quot;") || starts("&apos;")))
                        fail("bare '&'");
                    e.text.push_back(t_[i_++]);
                }
            }
        }

        const std::string &t_;
        std::size_t i_{0};
    };

    /** Distance from \e p to a curve piece, exact (line segment or circular arc). */
    inline double distanceToPiece(const Eigen::Vector3d &p, const CurvePiece &piece)
    {
        if (!piece.isArc())
        {
            const double u = std::clamp((p - piece.start).dot(piece.startTangent), 0.0, piece.length);
            return (p - (piece.start + u * piece.startTangent)).norm();
        }
        const Eigen::Vector3d n = piece.normal.normalized();
        const Eigen::Vector3d a = (piece.start - piece.center).normalized(), b = n.cross(a);
        const Eigen::Vector3d q = p - piece.center;
        const double h = q.dot(n);
        const Eigen::Vector3d inPlane = q - h * n;
        double phi = std::atan2(inPlane.dot(b), inPlane.dot(a));
        if (phi < 0)
            phi += 2 * kPi;
        if (phi <= piece.angle)
            return std::hypot(h, inPlane.norm() - piece.radius);
        return std::min((p - piece.start).norm(), (p - piece.end).norm());
    }

    inline double distanceToRoute(const Eigen::Vector3d &p, const Route &route)
    {
        double best = INFINITY;
        for (const CurvePiece &piece : route.pieces())
            best = std::min(best, distanceToPiece(p, piece));
        return best;
    }
}  // namespace flexroute::test

#endif
