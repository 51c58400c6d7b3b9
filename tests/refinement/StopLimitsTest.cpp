// Stopping the rod's long computations early: StopToken, the equilibrium solver, both optimisers
// and the LocalRefiner, with a raised cancellation flag or an expired deadline.
//
// Where a stop has to land in the middle of a computation, the trigger is deterministic (a contact
// field or objective that raises the flag on its k-th call) and the bound is counted in work done
// after the trigger; where the claim is about wall time, a contact field that sleeps per query makes
// every iteration slow enough that the bound does not depend on the machine.

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "flexroute/rod/BoxContact.h"
#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/optimizers/IpoptMinimizer.h"
#include "flexroute/refinement/LocalRefiner.h"
#include "flexroute/optimizers/NelderMead.h"
#include "flexroute/common/StopToken.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

#include "RefinementTestSupport.h"
#include "rod/RodTestSupport.h"

namespace flexroute
{
    namespace
    {
        using Clock = std::chrono::steady_clock;
        constexpr int kElements = 40;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        /** The box, counting its queries; raises \e flag on query number \e trigger (0 = never) and
            sleeps \e delay per query when set. */
        class InstrumentedBox : public ContactField
        {
        public:
            InstrumentedBox(std::atomic<bool> *flag, long trigger, std::chrono::microseconds delay = {})
              : flag_(flag), trigger_(trigger), delay_(delay)
            {
            }

            ContactQuery query(const Eigen::Vector3d &point) const override
            {
                const long count = ++queries_;
                if (trigger_ > 0 && count == trigger_)
                    flag_->store(true);
                if (delay_.count() > 0)
                    std::this_thread::sleep_for(delay_);
                return test::boxBelow().query(point);
            }

            long queries() const { return queries_.load(); }

        private:
            std::atomic<bool> *flag_;
            long trigger_;
            std::chrono::microseconds delay_;
            mutable std::atomic<long> queries_{0};
        };

        /** Raises \e flag after \e delay on its own thread; joins on destruction. */
        class DelayedRaise
        {
        public:
            DelayedRaise(std::atomic<bool> &flag, std::chrono::milliseconds delay)
              : thread_([&flag, delay, this] {
                  std::this_thread::sleep_for(delay);
                  raisedAt_ = Clock::now();
                  flag.store(true);
              })
            {
            }
            ~DelayedRaise()
            {
                if (thread_.joinable())
                    thread_.join();
            }
            /** Seconds from the raise until now (call after the stopped work returned). */
            double latency()
            {
                const Clock::time_point now = Clock::now();
                thread_.join();
                thread_ = std::thread();
                return std::chrono::duration<double>(now - raisedAt_).count();
            }

        private:
            Clock::time_point raisedAt_;
            std::thread thread_;
        };
    }  // namespace

    TEST(StopTokenTest, ReportsTheFlagBeforeTheDeadline)
    {
        EXPECT_EQ(StopToken().reason(), StopReason::None);
        EXPECT_FALSE(StopToken().hasDeadline());
        std::atomic<bool> flag{false};
        const StopToken past(&flag, Clock::now() - std::chrono::seconds(1));
        EXPECT_EQ(past.reason(), StopReason::TimeLimit);
        flag = true;
        EXPECT_EQ(past.reason(), StopReason::Cancelled);  // the flag wins
        EXPECT_EQ(past.withoutDeadline().reason(), StopReason::Cancelled);
        flag = false;
        EXPECT_EQ(past.withoutDeadline().reason(), StopReason::None);
        EXPECT_EQ(StopToken::after(3600.0, &flag).reason(), StopReason::None);
        EXPECT_EQ(StopToken::after(0.0).reason(), StopReason::TimeLimit);
        EXPECT_FALSE(StopToken::after(kInfinity).hasDeadline());
        const Clock::time_point soon = Clock::now() + std::chrono::seconds(5);
        EXPECT_EQ(StopToken::after(3600.0).until(soon).deadline(), soon);
        EXPECT_EQ(StopToken(nullptr, soon).until(soon + std::chrono::seconds(1)).deadline(), soon);
        EXPECT_THROW(StopToken::after(-1.0), InvalidArgument);
        EXPECT_THROW(StopToken::after(std::nan("")), InvalidArgument);
        EXPECT_STREQ(toString(StopReason::TimeLimit), "time_limit");
    }

    TEST(EquilibriumStopTest, RaisedFlagEndsAColdSolveBeforeItsFirstStep)
    {
        CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        rod.setContactField(&test::boxBelow());
        std::atomic<bool> flag{true};
        EquilibriumSolver solver;
        const SolveReport report = solver.solve(rod, StopToken(&flag));
        EXPECT_EQ(report.status, SolveStatus::Stopped) << report.message;
        EXPECT_EQ(report.stopReason, StopReason::Cancelled);
        EXPECT_TRUE(report.stopped());
        EXPECT_FALSE(report.converged());
        EXPECT_EQ(report.iterations, 0);
        // The rod keeps the last converged state: the unloaded initial one.
        const RodState initial = rod.initialState();
        for (std::size_t i = 0; i < initial.positions.size(); ++i)
            EXPECT_EQ(rod.state().positions[i], initial.positions[i]);
    }

    TEST(EquilibriumStopTest, ExpiredDeadlineEndsAWarmSolveWithoutTheColdFallback)
    {
        CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        rod.setContactField(&test::boxBelow());
        EquilibriumSolver solver;  // coldFallback is on
        ASSERT_TRUE(solver.options().coldFallback);
        const SolveReport report = solver.solveWarm(rod, StopToken(nullptr, Clock::now()));
        EXPECT_EQ(report.status, SolveStatus::Stopped) << report.message;
        EXPECT_EQ(report.stopReason, StopReason::TimeLimit);
        EXPECT_EQ(report.iterations, 0);
        EXPECT_NE(report.message.find("time limit"), std::string::npos) << report.message;
    }

    TEST(EquilibriumStopTest, FlagRaisedMidSolveStopsWithinOneEvaluation)
    {
        // Unstopped, the cold solve of the hose sagging onto the box takes many evaluations.
        std::atomic<bool> unused{false};
        InstrumentedBox counting(&unused, 0);
        CosseratRod reference(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        reference.setContactField(&counting);
        EquilibriumSolver solver;
        const SolveReport full = solver.solve(reference);
        ASSERT_TRUE(full.converged()) << full.message;
        const long total = counting.queries();
        const long nodes = kElements + 1;
        ASSERT_GT(total, 10 * nodes);

        // Raised half way, it stops once the energy evaluation under way is complete (the flag is
        // polled before every assembly and line-search trial): at most one query per node more, and
        // one per node for the assembly that reports the returned state.
        std::atomic<bool> flag{false};
        InstrumentedBox trigger(&flag, total / 2);
        CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        rod.setContactField(&trigger);
        const SolveReport stopped = solver.solve(rod, StopToken(&flag));
        EXPECT_EQ(stopped.status, SolveStatus::Stopped) << stopped.message;
        EXPECT_EQ(stopped.stopReason, StopReason::Cancelled);
        EXPECT_LE(trigger.queries(), total / 2 + 2 * nodes);
        EXPECT_LT(stopped.iterations, full.iterations);
        EXPECT_TRUE(std::isfinite(stopped.residual));
        for (const Eigen::Vector3d &p : rod.state().positions)
            EXPECT_TRUE(p.allFinite());
    }

    TEST(EquilibriumStopTest, DeadlineEndsASlowSolvePromptly)
    {
        // 41 queries of >= 0.1 ms per evaluation: well over 4 ms per Newton step.
        std::atomic<bool> unused{false};
        InstrumentedBox slow(&unused, 0, std::chrono::microseconds(100));
        CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        rod.setContactField(&slow);
        EquilibriumSolver solver;
        const Clock::time_point start = Clock::now();
        const SolveReport report = solver.solve(rod, StopToken(nullptr, start + std::chrono::milliseconds(50)));
        const double elapsed = secondsSince(start);
        EXPECT_EQ(report.status, SolveStatus::Stopped) << report.message;
        EXPECT_EQ(report.stopReason, StopReason::TimeLimit);
        EXPECT_GE(elapsed, 0.05);
        EXPECT_LT(elapsed, 0.05 + 0.1) << "one evaluation is about 41 x 0.1 ms";
    }

    TEST(NelderMeadStopTest, FlagRaisedInTheObjectiveReturnsTheBestFinishedPoint)
    {
        // f = |x − (1, 2)|²; the flag goes up during the 25th evaluation, which is discarded.
        std::atomic<bool> flag{false};
        std::vector<double> values;
        std::vector<Eigen::VectorXd> points;
        MinimizationProblem problem;
        problem.bounds = BoxBounds(Eigen::Vector2d(-5.0, -5.0), Eigen::Vector2d(5.0, 5.0), Eigen::Vector2d(1.0, 1.0));
        problem.start = Eigen::Vector2d(-3.0, 4.0);
        problem.objective = [&](const Eigen::VectorXd &x) {
            if (values.size() + 1 == 25)
                flag = true;
            const double f = (x - Eigen::Vector2d(1.0, 2.0)).squaredNorm();
            values.push_back(f);
            points.push_back(x);
            return f;
        };
        problem.stop = StopToken(&flag);
        NelderMead minimizer;
        const MinimizerResult result = minimizer.minimize(problem);
        EXPECT_EQ(result.termination, Termination::Stopped) << result.message;
        EXPECT_EQ(result.stopReason, StopReason::Cancelled);
        EXPECT_EQ(result.evaluations, 25);
        ASSERT_EQ(values.size(), 25u);
        std::size_t best = 0;
        for (std::size_t i = 1; i + 1 < values.size(); ++i)
            if (values[i] < values[best])
                best = i;
        EXPECT_EQ(result.f, values[best]);
        EXPECT_TRUE(result.x == points[best]);
        EXPECT_NE(result.message.find("cancelled"), std::string::npos) << result.message;
    }

    TEST(NelderMeadStopTest, ExpiredDeadlineReturnsTheUnevaluatedStart)
    {
        int calls = 0;
        MinimizationProblem problem;
        problem.bounds = BoxBounds(Eigen::Vector2d(-5.0, -5.0), Eigen::Vector2d(5.0, 5.0), Eigen::Vector2d(1.0, 1.0));
        problem.start = Eigen::Vector2d(-3.0, 4.0);
        problem.objective = [&](const Eigen::VectorXd &x) { return ++calls, x.squaredNorm(); };
        problem.stop = StopToken(nullptr, Clock::now());
        const MinimizerResult result = NelderMead().minimize(problem);
        EXPECT_EQ(result.termination, Termination::Stopped);
        EXPECT_EQ(result.stopReason, StopReason::TimeLimit);
        EXPECT_EQ(calls, 0);
        EXPECT_EQ(result.evaluations, 0);
        EXPECT_TRUE(result.x == problem.start);
        EXPECT_EQ(result.f, kInfinity);
    }

    TEST(IpoptStopTest, FlagRaisedInTheObjectiveEndsAtTheLastIterate)
    {
        // min (x−1)² + (y−2)² s.t. x + y <= 1: Ipopt needs several iterations (each 2n + 1 evaluations).
        std::atomic<bool> flag{false};
        int calls = 0;
        const int trigger = 12;
        std::vector<double> values;
        MinimizationProblem problem;
        problem.bounds = BoxBounds(Eigen::Vector2d(-5.0, -5.0), Eigen::Vector2d(5.0, 5.0), Eigen::Vector2d(1.0, 1.0));
        problem.start = Eigen::Vector2d(-3.0, -4.0);
        problem.objective = [&](const Eigen::VectorXd &x) {
            if (++calls == trigger)
                flag = true;
            const double f = (x - Eigen::Vector2d(1.0, 2.0)).squaredNorm();
            values.push_back(f);
            return f;
        };
        problem.constraintCount = 1;
        problem.constraints = [](const Eigen::VectorXd &x) { return Eigen::VectorXd::Constant(1, 1.0 - x.sum()); };
        problem.stop = StopToken(&flag);

        // Unstopped it needs more evaluations than the trigger.
        MinimizationProblem unstopped = problem;
        unstopped.stop = StopToken();
        int unstoppedCalls = 0;
        unstopped.objective = [&](const Eigen::VectorXd &x) {
            ++unstoppedCalls;
            return (x - Eigen::Vector2d(1.0, 2.0)).squaredNorm();
        };
        const MinimizerResult full = IpoptMinimizer().minimize(unstopped);
        ASSERT_EQ(full.termination, Termination::Converged) << full.message;
        ASSERT_GT(unstoppedCalls, trigger);

        const MinimizerResult result = IpoptMinimizer().minimize(problem);
        EXPECT_EQ(result.termination, Termination::Stopped) << result.message;
        EXPECT_EQ(result.stopReason, StopReason::Cancelled);
        EXPECT_EQ(calls, trigger) << "no evaluation after the one that raised the flag";
        // The last accepted iterate: a finished evaluation, no worse than the start.
        ASSERT_TRUE(std::isfinite(result.f));
        EXPECT_NE(std::find(values.begin(), values.end() - 1, result.f), values.end() - 1);
        EXPECT_LE(result.f, values.front());
        EXPECT_EQ(result.g.size(), 1);
        EXPECT_DOUBLE_EQ(result.g[0], 1.0 - result.x.sum());
    }

    TEST(IpoptStopTest, ExpiredDeadlineReturnsTheStartAsNotEvaluated)
    {
        int calls = 0;
        MinimizationProblem problem;
        problem.bounds = BoxBounds(Eigen::Vector2d(-5.0, -5.0), Eigen::Vector2d(5.0, 5.0), Eigen::Vector2d(1.0, 1.0));
        problem.start = Eigen::Vector2d(-3.0, 4.0);
        problem.objective = [&](const Eigen::VectorXd &x) { return ++calls, x.squaredNorm(); };
        problem.stop = StopToken(nullptr, Clock::now());
        const MinimizerResult result = IpoptMinimizer().minimize(problem);
        EXPECT_EQ(result.termination, Termination::Stopped) << result.message;
        EXPECT_EQ(result.stopReason, StopReason::TimeLimit);
        EXPECT_EQ(calls, 0);
        EXPECT_TRUE(result.x == problem.start);
        EXPECT_EQ(result.f, kInfinity);
    }

    TEST(RefinerStopTest, CancelledAtFullGravityReportsTheOptimisersBestFinishedDesign)
    {
        // One gravity stage, so every evaluation is at full gravity; the contact field raises the
        // flag part way through Nelder–Mead.
        std::atomic<bool> unused{false};
        InstrumentedBox counting(&unused, 0);
        CosseratRod reference(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        reference.setContactField(&counting);
        LocalRefinerOptions options;
        options.gravityStages = 1;
        NelderMeadOptions nm;
        nm.maxEvaluations = 60;
        NelderMead minimizer(nm);
        const RefinementResult full = LocalRefiner(reference, test::boxClearanceCost, options)
                                          .refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        ASSERT_EQ(full.stopReason, StopReason::None);
        ASSERT_TRUE(full.after.feasible);
        const long total = counting.queries();

        std::atomic<bool> flag{false};
        InstrumentedBox trigger(&flag, total * 3 / 4);
        CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        rod.setContactField(&trigger);
        const RefinementResult result =
            LocalRefiner(rod, test::boxClearanceCost, options).refine(minimizer, RefinementWeights{1.0, 1.0, 1.0}, &flag);
        EXPECT_EQ(result.stopReason, StopReason::Cancelled);
        EXPECT_LE(trigger.queries(), total * 3 / 4 + 2 * (kElements + 1)) << "no solve after the stopped one";
        ASSERT_EQ(result.stages.size(), 1u);
        EXPECT_EQ(result.stages[0].minimizer.termination, Termination::Stopped);
        EXPECT_EQ(result.stages[0].minimizer.stopReason, StopReason::Cancelled);
        EXPECT_LT(result.evaluations, full.evaluations);
        // q* is the optimiser's best vertex (the same feasibility-first ranking), a converged
        // configuration at full gravity that is no worse than q, and the rod is left in it.
        ASSERT_TRUE(result.after.converged);
        EXPECT_TRUE(result.after.x == result.stages[0].minimizer.x);
        EXPECT_EQ(result.after.f, result.stages[0].minimizer.f);
        EXPECT_LE(result.after.f, result.before.f);
        EXPECT_DOUBLE_EQ(rod.lengthScale(), result.after.x[0]);
        EXPECT_DOUBLE_EQ(rod.results().minClearance, result.after.minClearance);
        EXPECT_TRUE(rod.gravity().isApprox(Eigen::Vector3d(0.0, 0.0, -9.81)));
    }

    TEST(RefinerStopTest, TimeLimitDuringTheRampReportsTheStartDesign)
    {
        // Three gravity stages on a slow contact field: the limit runs out before the full-gravity
        // stage, so the only full-gravity configuration is q.
        std::atomic<bool> unused{false};
        InstrumentedBox slow(&unused, 0, std::chrono::microseconds(50));
        CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        rod.setContactField(&slow);
        LocalRefinerOptions options;
        options.timeLimit = 0.4;
        NelderMead minimizer;
        const Clock::time_point start = Clock::now();
        const RefinementResult result =
            LocalRefiner(rod, test::boxClearanceCost, options).refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        const double elapsed = secondsSince(start);
        EXPECT_EQ(result.stopReason, StopReason::TimeLimit);
        EXPECT_GE(elapsed, 0.4);
        EXPECT_LT(elapsed, 0.4 + 0.15);
        ASSERT_FALSE(result.stages.empty());
        EXPECT_LT(result.stages.size(), 3u);
        EXPECT_EQ(result.stages.back().minimizer.termination, Termination::Stopped);
        EXPECT_EQ(result.stages.back().minimizer.stopReason, StopReason::TimeLimit);
        ASSERT_TRUE(result.before.converged);
        EXPECT_TRUE(result.after.x == result.before.x);
        EXPECT_EQ(result.after.minClearance, result.before.minClearance);
        EXPECT_DOUBLE_EQ(rod.results().minClearance, result.before.minClearance);
    }

    TEST(RefinerStopTest, TimeLimitBeforeTheFirstEquilibriumReportsNothingConverged)
    {
        std::atomic<bool> unused{false};
        InstrumentedBox slow(&unused, 0, std::chrono::microseconds(100));
        CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        rod.setContactField(&slow);
        LocalRefinerOptions options;
        options.timeLimit = 0.02;
        IpoptMinimizer minimizer;
        const RefinementResult result =
            LocalRefiner(rod, test::boxClearanceCost, options).refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        EXPECT_EQ(result.stopReason, StopReason::TimeLimit);
        EXPECT_TRUE(result.stages.empty());
        EXPECT_FALSE(result.before.converged);
        EXPECT_FALSE(result.after.converged);
        EXPECT_EQ(result.failedSolves, 0) << "a stopped solve is not a failed one";
        EXPECT_LT(result.seconds, 0.02 + 0.1);
    }

    TEST(RefinerStopTest, CtrlCEndsASlowRefinementPromptlyWithEitherOptimizer)
    {
        for (const bool ipopt : {false, true})
        {
            std::atomic<bool> unused{false};
            InstrumentedBox slow(&unused, 0, std::chrono::microseconds(50));
            CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
            rod.setContactField(&slow);
            LocalRefiner refiner(rod, test::boxClearanceCost, LocalRefinerOptions{});
            NelderMead nelderMead;
            IpoptMinimizer ipoptMinimizer;
            Minimizer &minimizer = ipopt ? static_cast<Minimizer &>(ipoptMinimizer) : nelderMead;
            std::atomic<bool> flag{false};
            DelayedRaise raise(flag, std::chrono::milliseconds(300));
            const RefinementResult result = refiner.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0}, &flag);
            const double latency = raise.latency();
            EXPECT_EQ(result.stopReason, StopReason::Cancelled) << minimizer.name();
            EXPECT_LT(latency, 0.1) << minimizer.name() << ": one evaluation is about 41 x 0.05 ms";
            std::printf("[refiner stop] %s returned %.1f ms after the flag\n", minimizer.name().c_str(), 1e3 * latency);
        }
    }

    TEST(RefinerStopTest, RejectsANonPositiveTimeLimit)
    {
        CosseratRod rod(test::straightSpan(kElements), test::hose(test::kHoseRadius), true);
        for (const double limit : {0.0, -1.0, std::nan("")})
        {
            LocalRefinerOptions options;
            options.timeLimit = limit;
            EXPECT_THROW(LocalRefiner(rod, test::boxClearanceCost, options), InvalidArgument) << limit;
        }
    }
}  // namespace flexroute
