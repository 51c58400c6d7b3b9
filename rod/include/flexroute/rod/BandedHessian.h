#ifndef FLEXROUTE_ROD_BANDEDHESSIAN_H
#define FLEXROUTE_ROD_BANDEDHESSIAN_H

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace flexroute
{
    /** \brief The rod's symmetric Hessian in 3×3 blocks with a fixed block band, stored as the dense
        lower band (column j holds rows j .. j + bandwidth()), so that assembly writes values in place
        and BandedCholesky factorises it without any pattern analysis. */
    class BandedHessian
    {
    public:
        /** \brief \e blocks blocks of 3 DOF; block (i, j) may be non-zero when |i − j| <= blockBandwidth.
            \throws InvalidArgument if blocks < 1 or blockBandwidth < 0. */
        explicit BandedHessian(int blocks = 1, int blockBandwidth = 2);

        /** \brief Number of scalar rows (3 · blocks). */
        int size() const { return 3 * blocks_; }
        /** \brief Number of 3×3 blocks per row. */
        int blocks() const { return blocks_; }
        /** \brief Scalar half bandwidth: 3 · blockBandwidth + 2. */
        int bandwidth() const { return bandwidth_; }

        /** \brief Sets every stored value to zero. */
        void setZero();

        /** \brief Adds \e m at block (row, col); for row == col only the lower triangle of the
            symmetrised block is stored, for row < col the transpose is added at (col, row).
            Precondition: 0 <= row, col < blocks and |row − col| <= blockBandwidth (checked by assert). */
        void addBlock(int row, int col, const Eigen::Matrix3d &m);

        /** \brief Adds \e value to the diagonal entry \e index. */
        void addDiagonal(int index, double value) { at(index, index) += value; }

        /** \brief The diagonal entry \e index. */
        double diagonal(int index) const { return band_[static_cast<std::size_t>(index) * (bandwidth_ + 1)]; }

        /** \brief Entry (row, col) of the lower band, row − bandwidth() <= col <= row. */
        double lowerEntry(int row, int col) const
        {
            return band_[static_cast<std::size_t>(col) * (bandwidth_ + 1) + (row - col)];
        }

        /** \brief Sets row and column \e index to zero and the diagonal entry to \e diagonalValue (a
            degree of freedom that the system does not have). */
        void isolate(int index, double diagonalValue);

        /** \brief y = H x. */
        Eigen::VectorXd multiply(const Eigen::VectorXd &x) const;

        /** \brief The lower triangle as a compressed sparse matrix (for tests and other solvers). */
        Eigen::SparseMatrix<double> lower() const;

        /** \brief The full symmetric matrix, dense (for tests and small problems). */
        Eigen::MatrixXd toDense() const;

        /** \brief The stored band: column j at [j (b + 1), (j + 1)(b + 1)), entry k is row j + k. */
        const std::vector<double> &band() const { return band_; }

    private:
        double &at(int row, int col);  // row >= col

        int blocks_;
        int blockBandwidth_;
        int bandwidth_;
        std::vector<double> band_;
    };
}  // namespace flexroute

#endif
