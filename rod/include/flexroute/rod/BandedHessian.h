#ifndef FLEXROUTE_ROD_BANDEDHESSIAN_H
#define FLEXROUTE_ROD_BANDEDHESSIAN_H

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace flexroute
{
    /** \brief The rod's symmetric Hessian in 3×3 blocks with a fixed block band (lower triangle,
        compressed column storage with the pattern built once), so that a factorisation can analyse
        the pattern once and assembly writes values in place. */
    class BandedHessian
    {
    public:
        /** \brief \e blocks blocks of 3 DOF; block (i, j) may be non-zero when |i − j| <= blockBandwidth.
            \throws InvalidArgument if blocks < 1 or blockBandwidth < 0. */
        explicit BandedHessian(int blocks = 1, int blockBandwidth = 2);

        /** \brief Number of scalar rows (3 · blocks). */
        int size() const { return 3 * blocks_; }

        /** \brief Sets every stored value to zero (the pattern stays). */
        void setZero();

        /** \brief Adds \e m at block (row, col); for row == col only the lower triangle of the
            symmetrised block is stored, for row < col the transpose is added at (col, row).
            Precondition: 0 <= row, col < blocks and |row − col| <= blockBandwidth (checked by assert). */
        void addBlock(int row, int col, const Eigen::Matrix3d &m);

        /** \brief Adds \e value to the diagonal entry \e index. */
        void addDiagonal(int index, double value);

        /** \brief The diagonal entry \e index. */
        double diagonal(int index) const;

        /** \brief The lower triangle as a compressed sparse matrix. */
        const Eigen::SparseMatrix<double> &lower() const { return matrix_; }

        /** \brief The full symmetric matrix, dense (for tests and small problems). */
        Eigen::MatrixXd toDense() const;

    private:
        double &at(int row, int col);  // row >= col

        int blocks_;
        int blockBandwidth_;
        Eigen::SparseMatrix<double> matrix_;
    };
}  // namespace flexroute

#endif
