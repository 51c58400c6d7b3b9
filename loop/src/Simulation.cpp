#include "flexroute/loop/Simulation.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "RefinedShapes.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/common/StopToken.h"
#include "flexroute/refinement/ComponentRod.h"
#include "flexroute/refinement/WorldContactField.h"
#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"

namespace flexroute
{
    namespace
    {
        /// route.json holds exact doubles: the ports of a route read back agree to round-off.
        constexpr double kPortPositionTolerance = 1e-6;  // [mm]
        constexpr double kPortDirectionTolerance = 1e-9;
        constexpr double kJoulesPerNewtonMillimetreInSimulation = 1.0e-3;  // the rod's energies are in N mm
        constexpr double kMinLengthScale = 0.5;  // CosseratRod::setLengthScale's range
        constexpr double kMaxLengthScale = 2.0;

        std::string vectorText(const Eigen::Vector3d &v)
        {
            return "[" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + "]";
        }

        ConstructionSegment segmentOf(const CurvePiece &piece)
        {
            if (piece.type == CurvePiece::Type::Line)
            {
                const Eigen::Vector3d chord = piece.end - piece.start;
                if (!(chord.norm() > 0.0))
                    throw InvalidArgument("a line of zero length");
                return ConstructionSegment::line(piece.start, chord / chord.norm(), chord.norm());
            }
            return ConstructionSegment::bend(piece.start, piece.startTangent, piece.endTangent, piece.radius, 0.0, 0.0);
        }

        void requirePort(const char *which, const Eigen::Vector3d &position, const Eigen::Vector3d &direction,
                         const Pose &port)
        {
            const double gap = (position - port.position).norm();
            const double turn = (direction.normalized() - port.direction).norm();
            if (!(gap <= kPortPositionTolerance) || !(turn <= kPortDirectionTolerance))
                throw InvalidArgument(std::string("the route's ") + which + " " + vectorText(position) +
                                      " heading " + vectorText(direction) + " is not the scenario's " + which +
                                      " port " + vectorText(port.position) + " heading " +
                                      vectorText(port.direction));
        }

        /** The figures of the rod's converged configuration, as LocalRefiner reports them. */
        RefinedConfiguration configurationOf(const CosseratRod &rod, const SimulationDesign &design,
                                             double minBendRadius)
        {
            RefinedConfiguration c;
            c.x = Eigen::Vector3d(design.lengthScale, design.twistStart, design.twistGoal);
            c.f = kInfinity;  // no objective: nothing is optimised
            c.converged = true;
            c.state = rod.state();
            c.results = rod.results();
            c.minClearance = c.results.minClearance;
            c.minBendRadius = c.results.minBendRadius;
            c.contactEnergy = kJoulesPerNewtonMillimetreInSimulation * c.results.contactEnergy;
            c.feasible = c.minClearance >= 0.0 && c.minBendRadius >= minBendRadius;
            return c;
        }
    }  // namespace

    void SimulationDesign::validate() const
    {
        if (!(std::isfinite(lengthScale) && lengthScale >= kMinLengthScale && lengthScale <= kMaxLengthScale))
            throw InvalidArgument("length_scale must be in [0.5, 2], got " + formatNumber(lengthScale));
        if (!std::isfinite(twistStart))
            throw InvalidArgument("twist_start must be a finite angle [rad], got " + formatNumber(twistStart));
        if (!std::isfinite(twistGoal))
            throw InvalidArgument("twist_goal must be a finite angle [rad], got " + formatNumber(twistGoal));
    }

    Route routeFromPieces(const std::vector<CurvePiece> &segments)
    {
        if (segments.empty())
            throw InvalidArgument("segments: the route has no pieces");
        Route route;
        for (std::size_t i = 0; i < segments.size(); ++i)
        {
            try
            {
                route.append(segmentOf(segments[i]));
            }
            catch (const InvalidArgument &error)
            {
                throw InvalidArgument("segments[" + std::to_string(i) + "]: " + error.what());
            }
        }
        return route;
    }

    void requireRouteAtPorts(const Route &route, const Scenario &scenario)
    {
        const Pose start = route.startPose();
        const Pose end = route.endPose();
        requirePort("start", start.position, start.direction, scenario.start);
        requirePort("goal", end.position, end.direction, scenario.goal);
    }

    RoutingLoopResult simulateRoute(const Scenario &scenario, const World &world, const RouterResult &nominal,
                                    const SimulationDesign &design, const LoopWeights &weights,
                                    const LoopOptions &options, const std::atomic<bool> *cancel)
    {
        options.validate();
        design.validate();
        if (!nominal.solved())
            throw InvalidArgument("simulateRoute: the nominal route is not solved");
        if (!scenario.component.material)
            throw InvalidArgument("component.material is required to simulate the component (stiffness, mass)");
        const RefinementSettings settings = scenario.refinement.value_or(RefinementSettings{});
        const std::size_t memory = refinementMemoryEstimate(settings.elements, options.refiner.archiveSize);
        if (memory > options.refineMemoryLimit)
            throw InvalidArgument("refinement.elements = " + std::to_string(settings.elements) + " needs about " +
                                  std::to_string(memory >> 20) + " MiB, above the memory cap of " +
                                  std::to_string(options.refineMemoryLimit >> 20) + " MiB");
        const auto begin = std::chrono::steady_clock::now();
        const Component &component = scenario.component;
        const CenterLine line = CenterLine::fromRoute(nominal.route, settings.elements);
        CosseratRod rod(line, rodPropertiesOf(component), component.preformed);
        rod.setGravity(settings.gravity);
        const WorldContactField field(std::shared_ptr<const World>(std::shared_ptr<const World>(), &world));
        rod.setContactField(&field);
        // The order LocalRefiner applies its variables in.
        rod.setLengthScale(design.lengthScale);
        rod.setTwist(CosseratRod::End::Start, design.twistStart);
        rod.setTwist(CosseratRod::End::Goal, design.twistGoal);

        EquilibriumSolver solver(options.refiner.solver);
        const SolveReport report = solver.solve(rod, StopToken(cancel));

        RoutingLoopResult result;
        result.router = nominal;
        result.finalWeights = weights;
        result.minBendRadiusLimit = component.minBendRadius;
        result.nominalProfile = detail::nominalProfile(line, world, component.radius);
        result.timings.refine = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        result.timings.total = result.timings.refine;
        if (report.stopped())
        {
            result.status = LoopStatus::Cancelled;
            result.message = "simulation stopped";
            return result;
        }
        if (!report.converged())
        {
            result.status = LoopStatus::NominalOnly;
            result.message = "the equilibrium solve did not converge at this design (residual " +
                             formatNumber(report.residual) + " after " + std::to_string(report.iterations) +
                             " Newton steps): nominal route only";
            return result;
        }
        const RefinedShape shape = detail::shapeOf(configurationOf(rod, design, component.minBendRadius), world,
                                                   component.radius, options.sampleSpacing);
        result.status = LoopStatus::Simulated;
        result.optimizer = "none";
        result.refined = true;
        result.before = shape;
        result.after = shape;
        result.message = std::string("equilibrium at the given design (no optimisation): ") +
                         (shape.feasible ? "feasible" : "NOT feasible");
        return result;
    }
}  // namespace flexroute
