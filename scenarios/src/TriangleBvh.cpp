#include "flexroute/scenarios/TriangleBvh.h"

#include <algorithm>
#include <utility>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include "flexroute/common/Errors.h"

#include "Parallel.h"

namespace flexroute
{
    namespace
    {
        constexpr std::uint32_t kLeafSize = 4;

        double squaredDistanceToBox(const Eigen::AlignedBox3d &box, const Eigen::Vector3d &p)
        {
            return (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.0).squaredNorm();
        }
    }  // namespace

    namespace
    {
        /** The point of the three edges of (a, b, c) nearest to \e p: the answer for a degenerate triangle. */
        Eigen::Vector3d closestPointOnEdges(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                            const Eigen::Vector3d &c)
        {
            Eigen::Vector3d best = a;
            for (const auto &[from, to] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
            {
                const Eigen::Vector3d edge = to - from;
                const double length2 = edge.squaredNorm();
                const double s = length2 > 0.0 ? std::clamp((p - from).dot(edge) / length2, 0.0, 1.0) : 0.0;
                const Eigen::Vector3d candidate = from + s * edge;
                if ((candidate - p).squaredNorm() < (best - p).squaredNorm())
                    best = candidate;
            }
            return best;
        }
    }  // namespace

    Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                           const Eigen::Vector3d &c)
    {
        const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
        const double d1 = ab.dot(ap), d2 = ac.dot(ap);
        if (d1 <= 0.0 && d2 <= 0.0)
            return a;
        const Eigen::Vector3d bp = p - b;
        const double d3 = ab.dot(bp), d4 = ac.dot(bp);
        if (d3 >= 0.0 && d4 <= d3)
            return b;
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
            return d1 - d3 > 0.0 ? Eigen::Vector3d(a + (d1 / (d1 - d3)) * ab) : a;
        const Eigen::Vector3d cp = p - c;
        const double d5 = ab.dot(cp), d6 = ac.dot(cp);
        if (d6 >= 0.0 && d5 <= d6)
            return c;
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
            return d2 - d6 > 0.0 ? Eigen::Vector3d(a + (d2 / (d2 - d6)) * ac) : a;
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        {
            const double denominator = (d4 - d3) + (d5 - d6);
            return denominator > 0.0 ? Eigen::Vector3d(b + ((d4 - d3) / denominator) * (c - b)) : b;
        }
        if (!(va + vb + vc > 0.0))
            return closestPointOnEdges(p, a, b, c);  // a degenerate triangle that passed the region tests
        const double denom = 1.0 / (va + vb + vc);
        return a + ab * (vb * denom) + ac * (vc * denom);
    }

    namespace
    {
        /** Squared distance between segments [p1, q1] and [p2, q2] (Ericson §5.1.9, degenerate cases included). */
        double segmentSegmentDistanceSquared(const Eigen::Vector3d &p1, const Eigen::Vector3d &q1, const Eigen::Vector3d &p2,
                                             const Eigen::Vector3d &q2)
        {
            const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
            const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
            const double eps = 1e-300;
            double s = 0.0, t = 0.0;
            if (a <= eps && e <= eps)
                return r.squaredNorm();
            if (a <= eps)
                t = std::clamp(f / e, 0.0, 1.0);
            else
            {
                const double c = d1.dot(r);
                if (e <= eps)
                    s = std::clamp(-c / a, 0.0, 1.0);
                else
                {
                    const double b = d1.dot(d2), denom = a * e - b * b;
                    s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
                    t = (b * s + f) / e;
                    if (t < 0.0)
                    {
                        t = 0.0;
                        s = std::clamp(-c / a, 0.0, 1.0);
                    }
                    else if (t > 1.0)
                    {
                        t = 1.0;
                        s = std::clamp((b - c) / a, 0.0, 1.0);
                    }
                }
            }
            return (p1 + s * d1 - (p2 + t * d2)).squaredNorm();
        }

        /** True when segment [p, q] meets triangle (a, b, c) (crossing through its plane inside it). */
        bool segmentCrossesTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &q, const Eigen::Vector3d &a,
                                    const Eigen::Vector3d &b, const Eigen::Vector3d &c)
        {
            const Eigen::Vector3d n = (b - a).cross(c - a);
            const double dp = n.dot(p - a), dq = n.dot(q - a);
            if ((dp > 0.0 && dq > 0.0) || (dp < 0.0 && dq < 0.0) || dp == dq)
                return false;  // both on one side, or parallel (then endpoints/edges decide)
            const Eigen::Vector3d x = p + (dp / (dp - dq)) * (q - p);
            return (b - a).cross(x - a).dot(n) >= 0.0 && (c - b).cross(x - b).dot(n) >= 0.0 &&
                   (a - c).cross(x - c).dot(n) >= 0.0;
        }

        /** Slab test of segment [a, a + d] against the box grown by r (a superset of "within r"). */
        bool segmentNearBox(const Eigen::AlignedBox3d &box, const Eigen::Vector3d &a, const Eigen::Vector3d &d, double r)
        {
            double t0 = 0.0, t1 = 1.0;
            for (int i = 0; i < 3; ++i)
            {
                const double lo = box.min()[i] - r, hi = box.max()[i] + r;
                if (std::abs(d[i]) < 1e-300)
                {
                    if (a[i] < lo || a[i] > hi)
                        return false;
                    continue;
                }
                double ta = (lo - a[i]) / d[i], tb = (hi - a[i]) / d[i];
                if (ta > tb)
                    std::swap(ta, tb);
                t0 = std::max(t0, ta);
                t1 = std::min(t1, tb);
                if (t0 > t1)
                    return false;
            }
            return true;
        }
    }  // namespace

    double segmentTriangleDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &q, const Eigen::Vector3d &a,
                                   const Eigen::Vector3d &b, const Eigen::Vector3d &c)
    {
        if (segmentCrossesTriangle(p, q, a, b, c))
            return 0.0;
        double best = std::min((closestPointOnTriangle(p, a, b, c) - p).squaredNorm(),
                               (closestPointOnTriangle(q, a, b, c) - q).squaredNorm());
        best = std::min(best, segmentSegmentDistanceSquared(p, q, a, b));
        best = std::min(best, segmentSegmentDistanceSquared(p, q, b, c));
        best = std::min(best, segmentSegmentDistanceSquared(p, q, c, a));
        return std::sqrt(best);
    }

    bool TriangleBvh::segmentWithin(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const
    {
        const Eigen::Vector3d d = b - a;
        std::uint32_t stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top > 0)
        {
            const Node &node = nodes_[stack[--top]];
            if (!segmentNearBox(node.box, a, d, radius))
                continue;
            if (node.count > 0)
            {
                for (std::uint32_t t = node.first; t < node.first + node.count; ++t)
                {
                    const Eigen::Vector3d &x = corners_[3 * t], &y = corners_[3 * t + 1], &z = corners_[3 * t + 2];
                    // Cheap reject: the triangle lies in a ball around its centroid.
                    const Eigen::Vector3d centroid = (x + y + z) / 3.0;
                    const double ball = std::sqrt(std::max({(x - centroid).squaredNorm(), (y - centroid).squaredNorm(),
                                                            (z - centroid).squaredNorm()}));
                    const double along = std::clamp((centroid - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
                    if ((a + along * d - centroid).norm() >= radius + ball)
                        continue;
                    if (segmentTriangleDistance(a, b, x, y, z) < radius)
                        return true;
                }
                continue;
            }
            stack[top++] = node.first;
            stack[top++] = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
        }
        return false;
    }

    TriangleBvh::TriangleBvh(const TriangleMesh &mesh, int threads)
    {
        if (mesh.triangles.empty())
            throw InvalidArgument("TriangleBvh: the mesh has no triangle");
        if (threads < 1)
            throw InvalidArgument("TriangleBvh: threads must be >= 1, got " + std::to_string(threads));
        const std::size_t n = mesh.triangles.size();
        std::vector<BuildItem> order(n);
        detail::parallelBlocks(n, threads, [&](std::size_t begin, std::size_t end) {
            for (std::size_t t = begin; t < end; ++t)
            {
                const auto &tri = mesh.triangles[t];
                order[t].centroid = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
                order[t].triangle = static_cast<std::uint32_t>(t);
            }
        });
        nodes_.resize(subtreeNodes(n));
        orderBase_ = order.data();
        int parallelDepth = 0;
        while ((1 << parallelDepth) < threads)
            ++parallelDepth;
        build(0, order.data(), order.data() + n, mesh, parallelDepth);
        orderBase_ = nullptr;
        corners_.resize(3 * n);
        detail::parallelBlocks(n, threads, [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k)
                for (int j = 0; j < 3; ++j)
                    corners_[3 * k + j] = mesh.vertices[mesh.triangles[order[k].triangle][j]];
        });
    }

    std::size_t TriangleBvh::subtreeNodes(std::size_t triangles) const
    {
        // Halving gives at most two distinct sizes per level, so this memo stays tiny.
        static thread_local std::map<std::size_t, std::size_t> memo;
        if (triangles <= kLeafSize)
            return 1;
        const auto found = memo.find(triangles);
        if (found != memo.end())
            return found->second;
        const std::size_t left = triangles / 2;
        const std::size_t count = 1 + subtreeNodes(left) + subtreeNodes(triangles - left);
        memo.emplace(triangles, count);
        return count;
    }

    void TriangleBvh::build(std::size_t node, BuildItem *begin, BuildItem *end, const TriangleMesh &mesh,
                            int parallelDepth)
    {
        const std::size_t count = static_cast<std::size_t>(end - begin);
        Node &self = nodes_[node];
        if (count <= kLeafSize)
        {
            self.first = static_cast<std::uint32_t>(begin - orderBase_);
            self.count = static_cast<std::uint32_t>(count);
            self.box.setEmpty();
            for (const BuildItem *t = begin; t != end; ++t)
                for (std::uint32_t v : mesh.triangles[t->triangle])
                    self.box.extend(mesh.vertices[v]);
            return;
        }
        Eigen::AlignedBox3d centroidBox;
        for (const BuildItem *t = begin; t != end; ++t)
            centroidBox.extend(t->centroid);
        int axis = 0;
        centroidBox.sizes().maxCoeff(&axis);
        BuildItem *mid = begin + count / 2;
        std::nth_element(begin, mid, end, [axis](const BuildItem &x, const BuildItem &y) {
            return x.centroid[axis] < y.centroid[axis] || (x.centroid[axis] == y.centroid[axis] && x.triangle < y.triangle);
        });
        const std::size_t left = node + 1;
        const std::size_t right = left + subtreeNodes(count / 2);
        self.first = static_cast<std::uint32_t>(right);
        self.count = 0;
        if (parallelDepth > 0)
        {
            std::thread worker([&] { build(left, begin, mid, mesh, parallelDepth - 1); });
            build(right, mid, end, mesh, parallelDepth - 1);
            worker.join();
        }
        else
        {
            build(left, begin, mid, mesh, 0);
            build(right, mid, end, mesh, 0);
        }
        nodes_[node].box = nodes_[left].box.merged(nodes_[right].box);
    }

    TriangleHit TriangleBvh::closest(const Eigen::Vector3d &p) const
    {
        return closestWithin(p, std::numeric_limits<double>::infinity());
    }

    double TriangleBvh::distanceBelow(const Eigen::Vector3d &p, double limit) const
    {
        if (!(limit > 0.0))
            return limit;
        const TriangleHit hit = closestWithin(p, limit * limit);
        return hit.triangle >= 0 ? std::min(hit.distance, limit) : limit;
    }

    TriangleHit TriangleBvh::closestBelow(const Eigen::Vector3d &p, double limit) const
    {
        TriangleHit hit;
        if (limit > 0.0)
            hit = closestWithin(p, limit * limit);
        if (hit.triangle < 0)
            hit.distance = limit;
        return hit;
    }

    TriangleHit TriangleBvh::closestWithin(const Eigen::Vector3d &p, double limitSq) const
    {
        TriangleHit best;
        double bestSq = limitSq;
        std::pair<std::uint32_t, double> stack[128];
        int top = 0;
        stack[top++] = {0u, squaredDistanceToBox(nodes_[0].box, p)};
        while (top > 0)
        {
            const auto [index, lowerSq] = stack[--top];
            if (lowerSq >= bestSq)
                continue;
            const Node &node = nodes_[index];
            if (node.count > 0)
            {
                for (std::uint32_t t = node.first; t < node.first + node.count; ++t)
                {
                    const Eigen::Vector3d q = closestPointOnTriangle(p, corners_[3 * t], corners_[3 * t + 1], corners_[3 * t + 2]);
                    const double dSq = (q - p).squaredNorm();
                    if (dSq < bestSq)
                    {
                        bestSq = dSq;
                        best.point = q;
                        best.triangle = t;
                    }
                }
                continue;
            }
            const std::uint32_t left = index + 1, right = node.first;
            const double dl = squaredDistanceToBox(nodes_[left].box, p);
            const double dr = squaredDistanceToBox(nodes_[right].box, p);
            // Push the farther child first so the nearer one is explored first.
            if (dl <= dr)
            {
                stack[top++] = {right, dr};
                stack[top++] = {left, dl};
            }
            else
            {
                stack[top++] = {left, dl};
                stack[top++] = {right, dr};
            }
        }
        best.distance = std::sqrt(bestSq);
        return best;
    }

    std::size_t TriangleBvh::memoryBytes() const
    {
        return nodes_.capacity() * sizeof(Node) + corners_.capacity() * sizeof(Eigen::Vector3d);
    }
}  // namespace flexroute
