#include "flexroute/optimizers/NelderMead.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

#include "StopRequested.h"

namespace flexroute
{
    namespace
    {
        struct Coefficients
        {
            double reflection{1.0};
            double expansion{2.0};
            double contraction{0.5};
            double shrink{0.5};
        };

        Coefficients coefficientsFor(int n, bool adaptive)
        {
            Coefficients c;
            if (adaptive && n >= 2)
            {
                c.expansion = 1.0 + 2.0 / n;
                c.contraction = 0.75 - 0.5 / n;
                c.shrink = 1.0 - 1.0 / n;
            }
            return c;
        }

        struct Vertex
        {
            Eigen::VectorXd z;  // scaled, inside the scaled box
            Eigen::VectorXd x;  // the evaluated point
            double f{kInfinity};
            double violation{kInfinity};  // 0 when feasible (always 0 without a violation function)
        };

        /** Feasibility-first order: a smaller violation wins; f decides among equal violations. */
        bool better(const Vertex &a, const Vertex &b)
        {
            if (a.violation != b.violation)
                return a.violation < b.violation;
            return a.f < b.f;
        }

        void sortSimplex(std::vector<Vertex> &simplex)
        {
            std::stable_sort(simplex.begin(), simplex.end(), better);
        }

        struct BudgetExhausted
        {
        };

        /** One or two simplex runs over one problem; owns the evaluation count and the best point. */
        class SimplexSearch
        {
        public:
            SimplexSearch(const MinimizationProblem &problem, const NelderMeadOptions &options)
              : problem_(problem)
              , options_(options)
              , n_(problem.bounds.size())
              , coefficients_(coefficientsFor(n_, options.adaptive))
              , zLower_(problem.bounds.toScaled(problem.bounds.lower()))
              , zUpper_(problem.bounds.toScaled(problem.bounds.upper()))
            {
            }

            MinimizerResult run()
            {
                MinimizerResult result;
                Termination termination = Termination::EvaluationBudget;
                StopReason stopReason = StopReason::None;
                // The start point stands (unevaluated, +inf) if the search is stopped before its first value.
                best_.z = problem_.bounds.toScaled(problem_.start);
                best_.x = problem_.start;
                try
                {
                    best_ = evaluate(best_.z);
                    termination = simplexRun(best_);
                    if (termination == Termination::Converged && options_.restart)
                        termination = simplexRun(best_);
                }
                catch (const BudgetExhausted &)
                {
                    termination = Termination::EvaluationBudget;
                }
                catch (const detail::StopRequested &stop)
                {
                    termination = Termination::Stopped;
                    stopReason = stop.reason;
                }
                if (!std::isfinite(best_.f) && stopReason == StopReason::None)
                    termination = Termination::Failed;
                result.x = best_.x;
                result.f = best_.f;
                result.evaluations = evaluations_;
                result.iterations = iterations_;
                result.termination = termination;
                result.stopReason = stopReason;
                result.message = "nelder-mead: " + terminationText(result) + " after " +
                                 std::to_string(evaluations_) + " evaluations, " + std::to_string(iterations_) +
                                 " iterations" + (stalledRuns_ > 0 ? " (" + std::to_string(stalledRuns_) +
                                 " run(s) stopped on the stall rule)" : "") +
                                 (best_.violation > 0.0 ? ", best point infeasible" : "");
                return result;
            }

        private:
            Vertex evaluate(const Eigen::VectorXd &z)
            {
                if (evaluations_ >= options_.maxEvaluations)
                    throw BudgetExhausted{};
                detail::throwIfStopRequested(problem_.stop);
                Vertex v;
                v.z = z.cwiseMax(zLower_).cwiseMin(zUpper_);
                v.x = problem_.bounds.project(problem_.bounds.fromScaled(v.z));
                const double f = problem_.objective(v.x);
                ++evaluations_;
                detail::throwIfStopRequested(problem_.stop);  // the evaluation may have been cut short: discard it
                v.f = std::isfinite(f) ? f : kInfinity;  // failed evaluations (inf, NaN) are +inf
                const double violation = problem_.violation ? problem_.violation(v.x) : 0.0;
                v.violation = std::isfinite(v.f) && violation >= 0.0 && std::isfinite(violation) ? violation : kInfinity;
                if (better(v, best_))
                    best_ = v;
                return v;
            }

            std::vector<Vertex> initialSimplex(const Vertex &start)
            {
                std::vector<Vertex> simplex{start};
                for (int i = 0; i < n_; ++i)
                {
                    Eigen::VectorXd z = start.z;
                    const double step = options_.initialStep;
                    if (z[i] + step <= zUpper_[i])
                        z[i] += step;
                    else if (z[i] - step >= zLower_[i])
                        z[i] -= step;
                    else  // the box is narrower than the step: go to the farther bound
                        z[i] = (zUpper_[i] - z[i] >= z[i] - zLower_[i]) ? zUpper_[i] : zLower_[i];
                    simplex.push_back(evaluate(z));
                }
                sortSimplex(simplex);
                return simplex;
            }

            // Lagarias et al.: the new vertex replaces the worst one and goes after all vertices of
            // equal value.
            static void replaceWorst(std::vector<Vertex> &simplex, Vertex v)
            {
                simplex.pop_back();
                const auto at = std::upper_bound(simplex.begin(), simplex.end(), v, better);
                simplex.insert(at, std::move(v));
            }

            bool converged(const std::vector<Vertex> &simplex) const
            {
                double size = 0.0;
                for (const Vertex &v : simplex)
                    size = std::max(size, (v.z - simplex.front().z).lpNorm<Eigen::Infinity>());
                const Vertex &best = simplex.front();
                const Vertex &worst = simplex.back();
                const double tolerance = options_.fTolerance;
                return size <= options_.xTolerance &&
                       worst.violation - best.violation <= tolerance * (1.0 + best.violation) &&
                       worst.f - best.f <= tolerance * (1.0 + std::abs(best.f));
            }

            /** True when \e now improves on \e before by more than the value tolerance. */
            bool improved(const Vertex &now, const Vertex &before) const
            {
                if (now.violation != before.violation)
                    return now.violation < before.violation;
                return now.f < before.f - options_.fTolerance * (1.0 + std::abs(before.f));
            }

            Termination simplexRun(const Vertex &start)
            {
                std::vector<Vertex> simplex = initialSimplex(start);
                Vertex reference = simplex.front();
                int sinceImprovement = 0;
                while (!converged(simplex))
                {
                    if (options_.stallIterations > 0 && sinceImprovement >= options_.stallIterations)
                    {
                        ++stalledRuns_;
                        break;
                    }
                    ++iterations_;
                    iterate(simplex);
                    if (improved(simplex.front(), reference))
                    {
                        reference = simplex.front();
                        sinceImprovement = 0;
                    }
                    else
                        ++sinceImprovement;
                }
                return Termination::Converged;
            }

            void iterate(std::vector<Vertex> &simplex)
            {
                Eigen::VectorXd centroid = Eigen::VectorXd::Zero(n_);
                for (int i = 0; i < n_; ++i)
                    centroid += simplex[i].z;
                centroid /= n_;
                const Vertex worst = simplex.back();
                const Vertex best = simplex.front();
                const Vertex secondWorst = simplex[n_ - 1];
                const Coefficients &c = coefficients_;

                Vertex reflected = evaluate(centroid + c.reflection * (centroid - worst.z));
                if (!better(reflected, best) && better(reflected, secondWorst))
                    return replaceWorst(simplex, std::move(reflected));
                if (better(reflected, best))
                {
                    Vertex expanded = evaluate(centroid + c.reflection * c.expansion * (centroid - worst.z));
                    return replaceWorst(simplex, better(expanded, reflected) ? std::move(expanded) : std::move(reflected));
                }
                if (better(reflected, worst))
                {
                    Vertex outside = evaluate(centroid + c.contraction * (reflected.z - centroid));
                    if (!better(reflected, outside))
                        return replaceWorst(simplex, std::move(outside));
                }
                else
                {
                    Vertex inside = evaluate(centroid + c.contraction * (worst.z - centroid));
                    if (better(inside, worst))
                        return replaceWorst(simplex, std::move(inside));
                }
                shrink(simplex);
            }

            void shrink(std::vector<Vertex> &simplex)
            {
                const Eigen::VectorXd anchor = simplex.front().z;
                for (int i = 1; i <= n_; ++i)
                    simplex[i] = evaluate(anchor + coefficients_.shrink * (simplex[i].z - anchor));
                sortSimplex(simplex);
            }

            const MinimizationProblem &problem_;
            const NelderMeadOptions &options_;
            int n_;
            Coefficients coefficients_;
            Eigen::VectorXd zLower_;
            Eigen::VectorXd zUpper_;
            Vertex best_;
            int evaluations_{0};
            int iterations_{0};
            int stalledRuns_{0};
        };
    }  // namespace

    void NelderMeadOptions::validate() const
    {
        if (!(initialStep > 0.0) || !std::isfinite(initialStep))
            throw InvalidArgument("NelderMeadOptions: initialStep must be finite and > 0, got " +
                                  formatNumber(initialStep));
        if (!(xTolerance >= 0.0) || !std::isfinite(xTolerance))
            throw InvalidArgument("NelderMeadOptions: xTolerance must be finite and >= 0, got " +
                                  formatNumber(xTolerance));
        if (!(fTolerance >= 0.0) || !std::isfinite(fTolerance))
            throw InvalidArgument("NelderMeadOptions: fTolerance must be finite and >= 0, got " +
                                  formatNumber(fTolerance));
        if (maxEvaluations < 1)
            throw InvalidArgument("NelderMeadOptions: maxEvaluations must be >= 1, got " +
                                  std::to_string(maxEvaluations));
        if (stallIterations < 0)
            throw InvalidArgument("NelderMeadOptions: stallIterations must be >= 0, got " +
                                  std::to_string(stallIterations));
    }

    NelderMead::NelderMead(NelderMeadOptions options) : options_(options) { options_.validate(); }

    MinimizerResult NelderMead::minimize(const MinimizationProblem &problem)
    {
        problem.validate();
        MinimizationProblem projected = problem;
        projected.start = problem.bounds.project(problem.start);
        return SimplexSearch(projected, options_).run();
    }
}  // namespace flexroute
