#ifndef FLEXROUTE_ROD_BANDEDCHOLESKY_H
#define FLEXROUTE_ROD_BANDEDCHOLESKY_H

#include <vector>

#include <Eigen/Core>

#include "flexroute/rod/BandedHessian.h"

namespace flexroute
{
    /** \brief Cholesky factorisation L Lᵀ of a BandedHessian plus an optional diagonal (H + diag(s)),
        in the band (no fill outside it, O(n b²) work for half bandwidth b). It succeeds exactly when
        the matrix is numerically positive definite; when it fails at column k, negativeCurvature()
        returns a z with zᵀ(H + diag(s))z <= 0 built from the partial factor (as in Moré–Sorensen). */
    class BandedCholesky
    {
    public:
        /** \brief Factorises \e matrix + diag(\e shift) (\e shift empty: no shift, else one entry per
            row). Returns false when a pivot is <= 1e-14 times the largest diagonal entry or not finite. */
        bool factorize(const BandedHessian &matrix, const Eigen::VectorXd &shift = Eigen::VectorXd());

        /** \brief Whether the last factorize() succeeded. */
        bool succeeded() const { return failedColumn_ < 0; }

        /** \brief x = (L Lᵀ)⁻¹ b. \pre succeeded(). */
        Eigen::VectorXd solve(const Eigen::VectorXd &b) const;

        /** \brief After a failed factorize(): z = [−L₁₁⁻ᵀ l; 1; 0] with zᵀ A z = the failed pivot (<= 0),
            a direction of non-positive curvature. Empty after a success. */
        Eigen::VectorXd negativeCurvature() const;

        /** \brief The failed pivot (A's Schur complement at the failed column), 0 after a success. */
        double failedPivot() const { return failedPivot_; }

    private:
        double &l(int row, int col) { return factor_[static_cast<std::size_t>(col) * (bandwidth_ + 1) + (row - col)]; }
        double l(int row, int col) const
        {
            return factor_[static_cast<std::size_t>(col) * (bandwidth_ + 1) + (row - col)];
        }

        int size_{0};
        int bandwidth_{0};
        std::vector<double> factor_;
        int failedColumn_{-1};
        double failedPivot_{0.0};
    };
}  // namespace flexroute

#endif
