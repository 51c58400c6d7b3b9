#include "flexroute/rod/BandedHessian.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    BandedHessian::BandedHessian(int blocks, int blockBandwidth) : blocks_(blocks), blockBandwidth_(blockBandwidth)
    {
        if (blocks < 1 || blockBandwidth < 0)
            throw InvalidArgument("banded Hessian with " + std::to_string(blocks) + " blocks and bandwidth " +
                                  std::to_string(blockBandwidth));
        const int n = size();
        matrix_.resize(n, n);
        std::vector<int> columnSizes(n);
        for (int column = 0; column < n; ++column)
        {
            const int lastRow = 3 * std::min(blocks_ - 1, column / 3 + blockBandwidth_) + 2;
            columnSizes[column] = lastRow - column + 1;
        }
        matrix_.reserve(columnSizes);
        for (int column = 0; column < n; ++column)
            for (int row = column; row < column + columnSizes[column]; ++row)
                matrix_.insert(row, column) = 0.0;
        matrix_.makeCompressed();
    }

    void BandedHessian::setZero()
    {
        std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0);
    }

    double &BandedHessian::at(int row, int col)
    {
        assert(row >= col && row / 3 - col / 3 <= blockBandwidth_);
        return matrix_.valuePtr()[matrix_.outerIndexPtr()[col] + (row - col)];
    }

    void BandedHessian::addBlock(int row, int col, const Eigen::Matrix3d &m)
    {
        if (row == col)
        {
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b <= a; ++b)
                    at(3 * row + a, 3 * col + b) += 0.5 * (m(a, b) + m(b, a));
            return;
        }
        if (row < col)
        {
            addBlock(col, row, m.transpose());
            return;
        }
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                at(3 * row + a, 3 * col + b) += m(a, b);
    }

    void BandedHessian::addDiagonal(int index, double value) { at(index, index) += value; }

    double BandedHessian::diagonal(int index) const
    {
        return matrix_.valuePtr()[matrix_.outerIndexPtr()[index]];
    }

    Eigen::MatrixXd BandedHessian::toDense() const
    {
        const Eigen::MatrixXd lowerPart = Eigen::MatrixXd(matrix_);
        Eigen::MatrixXd dense = lowerPart + lowerPart.transpose();
        dense.diagonal() -= lowerPart.diagonal();
        return dense;
    }
}  // namespace flexroute
