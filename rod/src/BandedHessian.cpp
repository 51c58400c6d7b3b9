#include "flexroute/rod/BandedHessian.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    BandedHessian::BandedHessian(int blocks, int blockBandwidth)
      : blocks_(blocks), blockBandwidth_(blockBandwidth), bandwidth_(3 * blockBandwidth + 2)
    {
        if (blocks < 1 || blockBandwidth < 0)
            throw InvalidArgument("banded Hessian with " + std::to_string(blocks) + " blocks and bandwidth " +
                                  std::to_string(blockBandwidth));
        band_.assign(static_cast<std::size_t>(size()) * (bandwidth_ + 1), 0.0);
    }

    void BandedHessian::setZero() { std::fill(band_.begin(), band_.end(), 0.0); }

    double &BandedHessian::at(int row, int col)
    {
        assert(row >= col && row / 3 - col / 3 <= blockBandwidth_ && row < size());
        return band_[static_cast<std::size_t>(col) * (bandwidth_ + 1) + (row - col)];
    }

    void BandedHessian::addBlock(int row, int col, const Eigen::Matrix3d &m)
    {
        if (row < col)
        {
            addBlock(col, row, m.transpose());
            return;
        }
        assert(row < blocks_ && row - col <= blockBandwidth_);
        const std::size_t stride = static_cast<std::size_t>(bandwidth_) + 1;
        for (int b = 0; b < 3; ++b)
        {
            // Column 3 col + b holds rows from itself down: row 3 row + a sits at offset 3 (row − col) + a − b.
            double *column = &band_[(3 * static_cast<std::size_t>(col) + b) * stride] + 3 * (row - col) - b;
            if (row == col)
            {
                for (int a = b; a < 3; ++a)
                    column[a] += 0.5 * (m(a, b) + m(b, a));
            }
            else
            {
                for (int a = 0; a < 3; ++a)
                    column[a] += m(a, b);
            }
        }
    }

    void BandedHessian::isolate(int index, double diagonalValue)
    {
        const int first = std::max(0, index - bandwidth_);
        const int last = std::min(size() - 1, index + bandwidth_);
        for (int col = first; col < index; ++col)
            at(index, col) = 0.0;
        for (int row = index + 1; row <= last; ++row)
            at(row, index) = 0.0;
        at(index, index) = diagonalValue;
    }

    Eigen::VectorXd BandedHessian::multiply(const Eigen::VectorXd &x) const
    {
        const int n = size();
        Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
        for (int col = 0; col < n; ++col)
        {
            const double *column = &band_[static_cast<std::size_t>(col) * (bandwidth_ + 1)];
            y[col] += column[0] * x[col];
            const int last = std::min(n - 1, col + bandwidth_);
            for (int row = col + 1; row <= last; ++row)
            {
                y[row] += column[row - col] * x[col];
                y[col] += column[row - col] * x[row];
            }
        }
        return y;
    }

    Eigen::SparseMatrix<double> BandedHessian::lower() const
    {
        const int n = size();
        std::vector<Eigen::Triplet<double>> entries;
        for (int col = 0; col < n; ++col)
            for (int row = col; row <= std::min(n - 1, col + bandwidth_); ++row)
                if (row / 3 - col / 3 <= blockBandwidth_)
                    entries.emplace_back(row, col, lowerEntry(row, col));
        Eigen::SparseMatrix<double> matrix(n, n);
        matrix.setFromTriplets(entries.begin(), entries.end());
        return matrix;
    }

    Eigen::MatrixXd BandedHessian::toDense() const
    {
        const int n = size();
        Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
        for (int col = 0; col < n; ++col)
            for (int row = col; row <= std::min(n - 1, col + bandwidth_); ++row)
            {
                dense(row, col) = lowerEntry(row, col);
                dense(col, row) = dense(row, col);
            }
        return dense;
    }
}  // namespace flexroute
