#include "flexroute/scenarios/DistanceField.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexroute/common/Errors.h"

#include "Parallel.h"
#include "SolidBvh.h"

namespace flexroute
{
    namespace
    {
        constexpr float kUnset = std::numeric_limits<float>::infinity();

        /** Exact 1D squared distance transform of sampled function f (Felzenszwalb & Huttenlocher
            2012): out[q] = min_p (q - p)^2 + f[p] over the finite f[p]; +inf if none is finite. */
        void distanceTransform1d(const float *f, std::size_t stride, int n, float *out, std::vector<int> &v,
                                 std::vector<double> &z)
        {
            v.resize(n);
            z.resize(n + 1);
            int k = -1;
            for (int q = 0; q < n; ++q)
            {
                const double fq = f[q * stride];
                if (!std::isfinite(fq))
                    continue;
                while (k >= 0)
                {
                    const int p = v[k];
                    const double s = ((fq + double(q) * q) - (double(f[p * stride]) + double(p) * p)) / (2.0 * (q - p));
                    if (s <= z[k])
                        --k;
                    else
                    {
                        ++k;
                        v[k] = q;
                        z[k] = s;
                        break;
                    }
                }
                if (k < 0)
                {
                    k = 0;
                    v[0] = q;
                    z[0] = -std::numeric_limits<double>::infinity();
                }
                z[k + 1] = std::numeric_limits<double>::infinity();
            }
            if (k < 0)
            {
                for (int q = 0; q < n; ++q)
                    out[q] = kUnset;
                return;
            }
            int j = 0;
            for (int q = 0; q < n; ++q)
            {
                while (z[j + 1] < q)
                    ++j;
                const double dq = q - v[j];
                out[q] = static_cast<float>(dq * dq + f[v[j] * stride]);
            }
        }
    }  // namespace

    DistanceField::DistanceField(const Eigen::AlignedBox3d &region, double cellSize, double cap,
                                 const std::vector<const Obstacle *> &solids,
                                 const std::vector<const TriangleBvh *> &surfaces, int threads, std::size_t maxNodes,
                                 const StopToken &stop)
      : region_(region), h_(cellSize), cap_(cap), stop_(stop)
    {
        if (!std::isfinite(cellSize) || cellSize <= 0.0)
            throw InvalidArgument("DistanceField: cell size must be finite and > 0, got " + formatNumber(cellSize));
        if (!std::isfinite(cap) || cap <= 0.0)
            throw InvalidArgument("DistanceField: cap must be finite and > 0, got " + formatNumber(cap));
        if (region.isEmpty() || !region.min().allFinite() || !region.max().allFinite())
            throw InvalidArgument("DistanceField: the region must be a finite, non-empty box");
        threads = std::max(1, threads);
        const double pad = cap + h_;
        origin_ = region.min() - Eigen::Vector3d::Constant(pad);
        double nodes = 1.0;
        for (int a = 0; a < 3; ++a)
        {
            const double cells = std::ceil((region.sizes()[a] + 2.0 * pad) / h_);
            if (cells > 1e6)
                throw InvalidArgument("DistanceField: too many cells along axis " + std::to_string(a));
            n_[a] = static_cast<int>(cells) + 1;
            nodes *= n_[a];
        }
        if (nodes > static_cast<double>(maxNodes))
            throw InvalidArgument("DistanceField: " + formatNumber(nodes) + " nodes exceed the limit of " +
                                  std::to_string(maxNodes) + "; use a larger cell size");
        poll();
        values_.assign(static_cast<std::size_t>(nodes), kUnset);
        poll();
        rasterizeSurfaces(surfaces, threads);
        propagate(threads);
        addSolids(solids, threads);
        float maxAbs = 0.0f;
        for (float v : values_)
            maxAbs = std::max(maxAbs, std::abs(v));  // one pass at memory speed: no poll needed
        const double rounding = 4.0 * std::ldexp(1.0, -24) * maxAbs + 1e-12;
        errorBound_ = h_ * std::sqrt(3.0) + rounding;
    }

    void DistanceField::poll() const
    {
        if (stop_.stopRequested())
            throw Cancelled("DistanceField: stopped on request");
    }

    template <typename Body>
    void DistanceField::forEachNode(int threads, const Body &body) const
    {
        // Chunks of 2^20 nodes between polls: a large field is hundreds of millions of nodes, and
        // a request to stop must not wait for a whole pass over them.
        constexpr std::size_t chunk = std::size_t{1} << 20;
        const std::size_t chunks = (values_.size() + chunk - 1) / chunk;
        detail::parallelBlocks(chunks, threads, [&](std::size_t first, std::size_t last) {
            for (std::size_t c = first; c < last; ++c)
            {
                poll();
                const std::size_t end = std::min(values_.size(), (c + 1) * chunk);
                for (std::size_t i = c * chunk; i < end; ++i)
                    body(i);
            }
        });
    }

    void DistanceField::rasterizeSurfaces(const std::vector<const TriangleBvh *> &surfaces, int threads)
    {
        const double band = 0.5 * std::sqrt(3.0) * h_;
        detail::parallelBlocks(static_cast<std::size_t>(n_[2]), threads, [&](std::size_t kBegin, std::size_t kEnd) {
            for (const TriangleBvh *surface : surfaces)
                for (std::size_t t = 0; t < surface->triangleCount(); ++t)
                {
                    if (t % 4096 == 0)
                        poll();
                    const Eigen::Vector3d &a = surface->corner(t, 0), &b = surface->corner(t, 1), &c = surface->corner(t, 2);
                    const Eigen::Vector3d lo = (a.cwiseMin(b).cwiseMin(c) - origin_).array() - band;
                    const Eigen::Vector3d hi = (a.cwiseMax(b).cwiseMax(c) - origin_).array() + band;
                    int from[3], to[3];
                    if (!nodeRange(lo, hi, from, to))
                        continue;  // the triangle's band misses the grid
                    from[2] = std::max<int>(from[2], static_cast<int>(kBegin));
                    to[2] = std::min<int>(to[2], static_cast<int>(kEnd) - 1);
                    for (int k = from[2]; k <= to[2]; ++k)
                        for (int j = from[1]; j <= to[1]; ++j)
                            for (int i = from[0]; i <= to[0]; ++i)
                            {
                                const Eigen::Vector3d p = nodePosition(i, j, k);
                                const float d = static_cast<float>((closestPointOnTriangle(p, a, b, c) - p).norm());
                                float &slot = values_[index(i, j, k)];
                                slot = std::min(slot, d);
                            }
                }
        });
    }

    bool DistanceField::nodeRange(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, int from[3], int to[3]) const
    {
        for (int axis = 0; axis < 3; ++axis)
        {
            // Clamped in double before the conversion: a surface far beyond the grid (or not finite)
            // would overflow int.
            const double first = std::ceil(lo[axis] / h_), last = std::floor(hi[axis] / h_);
            if (!(first <= last) || first > n_[axis] - 1 || last < 0.0)
                return false;
            from[axis] = static_cast<int>(std::max(0.0, first));
            to[axis] = static_cast<int>(std::min<double>(n_[axis] - 1, last));
        }
        return true;
    }

    void DistanceField::propagate(int threads)
    {
        const float band = static_cast<float>(0.5 * std::sqrt(3.0) * h_);
        // Squared index distance to S (nodes within the band), separable over the three axes.
        std::vector<float> squared(values_.size());
        poll();
        forEachNode(threads, [&](std::size_t i) { squared[i] = values_[i] <= band ? 0.0f : kUnset; });
        const std::size_t nx = n_[0], ny = n_[1], nz = n_[2];
        auto pass = [&](std::size_t lines, int length, auto start, std::size_t stride) {
            detail::parallelBlocks(lines, threads, [&](std::size_t begin, std::size_t end) {
                std::vector<float> in(length), out(length);
                std::vector<int> v;
                std::vector<double> z;
                for (std::size_t line = begin; line < end; ++line)
                {
                    if (line % 1024 == 0)
                        poll();
                    const std::size_t base = start(line);
                    for (int q = 0; q < length; ++q)
                        in[q] = squared[base + q * stride];
                    distanceTransform1d(in.data(), 1, length, out.data(), v, z);
                    for (int q = 0; q < length; ++q)
                        squared[base + q * stride] = out[q];
                }
            });
        };
        pass(ny * nz, n_[0], [&](std::size_t line) { return line * nx; }, 1);
        pass(nx * nz, n_[1], [&](std::size_t line) { return (line / nx) * nx * ny + line % nx; }, nx);
        pass(nx * ny, n_[2], [&](std::size_t line) { return line; }, nx * ny);
        const float cap = static_cast<float>(cap_);
        forEachNode(threads, [&](std::size_t i) {
            float &value = values_[i];
            if (value > band)
                value = std::min(value, static_cast<float>(h_ * std::sqrt(double(squared[i]))));
            value = std::min(value, cap);
        });
    }


    void DistanceField::addSolids(const std::vector<const Obstacle *> &solids, int threads)
    {
        if (solids.empty())
            return;
        std::vector<Eigen::AlignedBox3d> boxes;
        for (const Obstacle *solid : solids)
            boxes.push_back(solid->boundingBox());
        const detail::SolidBvh bvh(std::move(boxes));
        detail::parallelBlocks(static_cast<std::size_t>(n_[2]), threads, [&](std::size_t kBegin, std::size_t kEnd) {
            for (int k = static_cast<int>(kBegin); k < static_cast<int>(kEnd); ++k)
                for (int j = 0; j < n_[1]; ++j)
                {
                    poll();
                    for (int i = 0; i < n_[0]; ++i)
                    {
                        const Eigen::Vector3d p = nodePosition(i, j, k);
                        float &slot = values_[index(i, j, k)];
                        const double best = bvh.minimum(p, slot, [&](std::uint32_t s) { return solids[s]->signedDistance(p); });
                        slot = static_cast<float>(best);
                    }
                }
        });
    }

    double DistanceField::value(const Eigen::Vector3d &p) const
    {
        const Eigen::Vector3d g = (p - origin_) / h_;
        int cell[3];
        double t[3];
        for (int a = 0; a < 3; ++a)
        {
            const double x = std::clamp(g[a], 0.0, double(n_[a] - 1));
            cell[a] = std::min(static_cast<int>(x), n_[a] - 2);
            t[a] = x - cell[a];
        }
        const std::size_t base = index(cell[0], cell[1], cell[2]);
        const std::size_t sx = 1, sy = n_[0], sz = static_cast<std::size_t>(n_[0]) * n_[1];
        const float *v = values_.data() + base;
        const double x00 = v[0] + t[0] * (v[sx] - v[0]);
        const double x10 = v[sy] + t[0] * (v[sy + sx] - v[sy]);
        const double x01 = v[sz] + t[0] * (v[sz + sx] - v[sz]);
        const double x11 = v[sz + sy] + t[0] * (v[sz + sy + sx] - v[sz + sy]);
        const double y0 = x00 + t[1] * (x10 - x00);
        const double y1 = x01 + t[1] * (x11 - x01);
        return y0 + t[2] * (y1 - y0);
    }
}  // namespace flexroute
