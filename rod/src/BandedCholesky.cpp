#include "flexroute/rod/BandedCholesky.h"

#include <algorithm>
#include <cmath>

namespace flexroute
{
    bool BandedCholesky::factorize(const BandedHessian &matrix, const Eigen::VectorXd &shift)
    {
        size_ = matrix.size();
        bandwidth_ = matrix.bandwidth();
        factor_ = matrix.band();
        failedColumn_ = -1;
        failedPivot_ = 0.0;
        const int n = size_;
        const int b = bandwidth_;
        double largest = 0.0;
        for (int j = 0; j < n; ++j)
        {
            if (shift.size() == n)
                l(j, j) += shift[j];
            largest = std::max(largest, std::abs(l(j, j)));
        }
        const double tiny = 1e-14 * largest;
        // Right-looking, column by column: column j is final when reached; update the trailing band.
        for (int j = 0; j < n; ++j)
        {
            const double pivot = l(j, j);
            if (!(pivot > tiny) || !std::isfinite(pivot))
            {
                failedColumn_ = j;
                failedPivot_ = std::isfinite(pivot) ? pivot : -1.0;
                return false;
            }
            const double root = std::sqrt(pivot);
            const int last = std::min(n - 1, j + b);
            double *column = &factor_[static_cast<std::size_t>(j) * (b + 1)];
            column[0] = root;
            for (int i = 1; i <= last - j; ++i)
                column[i] /= root;
            for (int k = j + 1; k <= last; ++k)
            {
                const double lkj = column[k - j];
                if (lkj == 0.0)
                    continue;
                double *target = &factor_[static_cast<std::size_t>(k) * (b + 1)];
                for (int i = k; i <= last; ++i)
                    target[i - k] -= column[i - j] * lkj;
            }
        }
        return true;
    }

    Eigen::VectorXd BandedCholesky::solve(const Eigen::VectorXd &rhs) const
    {
        const int n = size_;
        const int b = bandwidth_;
        Eigen::VectorXd x = rhs;
        for (int j = 0; j < n; ++j)  // L y = rhs
        {
            const double *column = &factor_[static_cast<std::size_t>(j) * (b + 1)];
            x[j] /= column[0];
            const int last = std::min(n - 1, j + b);
            for (int i = j + 1; i <= last; ++i)
                x[i] -= column[i - j] * x[j];
        }
        for (int j = n - 1; j >= 0; --j)  // Lᵀ x = y
        {
            const double *column = &factor_[static_cast<std::size_t>(j) * (b + 1)];
            const int last = std::min(n - 1, j + b);
            double sum = x[j];
            for (int i = j + 1; i <= last; ++i)
                sum -= column[i - j] * x[i];
            x[j] = sum / column[0];
        }
        return x;
    }

    Eigen::VectorXd BandedCholesky::negativeCurvature() const
    {
        if (failedColumn_ < 0)
            return Eigen::VectorXd();
        // With A = [A11 a; aᵀ c] and A11 = L11 L11ᵀ, the partial factor holds l = L11⁻¹ a in row k of
        // the columns before k and c − lᵀl at (k, k); z = [−A11⁻¹ a; 1] = [−L11⁻ᵀ l; 1] gives
        // zᵀ A z = c − lᵀ l, the failed pivot.
        const int k = failedColumn_;
        const int b = bandwidth_;
        Eigen::VectorXd z = Eigen::VectorXd::Zero(size_);
        z[k] = 1.0;
        for (int j = std::max(0, k - b); j < k; ++j)
            z[j] = -l(k, j);
        for (int j = k - 1; j >= 0; --j)  // L11ᵀ y = l, in place: z[0..k) = −y
        {
            const int last = std::min(k - 1, j + b);
            double sum = z[j];
            for (int i = j + 1; i <= last; ++i)
                sum -= l(i, j) * z[i];
            z[j] = sum / l(j, j);
        }
        return z;
    }
}  // namespace flexroute
