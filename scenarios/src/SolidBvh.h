#ifndef FLEXROUTE_SCENARIOS_SRC_SOLIDBVH_H
#define FLEXROUTE_SCENARIOS_SRC_SOLIDBVH_H

// Internal: a bounding-volume hierarchy over the boxes of the solid primitives, so that the
// minimum signed distance over n solids costs about log n box tests instead of n. Queries return
// exactly what the linear scan returns (the minimum is order independent, and a solid is skipped
// only when its box is farther than the best value so far, which bounds its signed distance from
// below), and break ties towards the lowest index as the scan did: results are bit for bit those
// of the scan.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include <Eigen/Geometry>

#include "flexroute/scenarios/Obstacle.h"

namespace flexroute::detail
{
    class SolidBvh
    {
    public:
        SolidBvh() = default;

        explicit SolidBvh(std::vector<Eigen::AlignedBox3d> boxes) : boxes_(std::move(boxes))
        {
            order_.resize(boxes_.size());
            std::iota(order_.begin(), order_.end(), 0u);
            if (!boxes_.empty())
            {
                nodes_.reserve(2 * boxes_.size());
                build(0, static_cast<std::uint32_t>(order_.size()));
            }
        }

        bool empty() const { return boxes_.empty(); }

        /** min(best, min over solids s of distance(s)), visiting only solids whose box is nearer
            than the best so far; \e distance(s) must be >= the distance from p to box s. */
        template <typename Distance>
        double minimum(const Eigen::Vector3d &p, double best, const Distance &distance) const
        {
            visit(p, [&](std::uint32_t s) { return distanceToBox(boxes_[s], p) < best; },
                  [&](std::uint32_t s) { best = std::min(best, distance(s)); }, [&] { return best; });
            return best;
        }

        /** The solid whose \e measure(s).distance is least (ties: the lowest index), kept in
            \e best when it is below best.distance; returns its index or -1. */
        template <typename Result, typename Measure>
        std::int64_t closest(const Eigen::Vector3d &p, Result &best, const Measure &measure) const
        {
            std::int64_t index = -1;
            visit(p, [&](std::uint32_t s) { return distanceToBox(boxes_[s], p) <= best.distance; },
                  [&](std::uint32_t s) {
                      Result r = measure(s);
                      if (r.distance < best.distance || (r.distance == best.distance && index >= 0 && s < index))
                      {
                          best = r;
                          index = s;
                      }
                  },
                  [&] { return best.distance; }, true);
            return index;
        }

    private:
        struct Node
        {
            Eigen::AlignedBox3d box;
            std::uint32_t begin, end;  // range in order_ (leaf), or the right child in begin (inner)
            bool leaf;
        };
        static constexpr std::uint32_t kLeafSize = 4;

        std::uint32_t build(std::uint32_t begin, std::uint32_t end)
        {
            const auto index = static_cast<std::uint32_t>(nodes_.size());
            nodes_.push_back({Eigen::AlignedBox3d(), begin, end, true});
            Eigen::AlignedBox3d box, centres;
            for (std::uint32_t i = begin; i < end; ++i)
            {
                box.extend(boxes_[order_[i]]);
                centres.extend(boxes_[order_[i]].center());
            }
            nodes_[index].box = box;
            if (end - begin <= kLeafSize)
                return index;
            int axis = 0;
            centres.sizes().maxCoeff(&axis);
            const std::uint32_t middle = begin + (end - begin) / 2;
            // nth_element with a total order (centre, then index): the tree depends on the boxes only.
            std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                             [&](std::uint32_t a, std::uint32_t b) {
                                 const double ca = boxes_[a].center()[axis], cb = boxes_[b].center()[axis];
                                 return ca < cb || (ca == cb && a < b);
                             });
            nodes_[index].leaf = false;
            build(begin, middle);  // the left child is index + 1
            nodes_[index].begin = build(middle, end);
            return index;
        }

        /** Depth first, nearer child first; \e open(node box test via bound), \e use(solid). */
        template <typename Admit, typename Use, typename Bound>
        void visit(const Eigen::Vector3d &p, const Admit &admit, const Use &use, const Bound &bound,
                   bool inclusive = false) const
        {
            if (nodes_.empty())
                return;
            std::uint32_t stack[64];
            int top = 0;
            stack[top++] = 0;
            auto within = [&](std::uint32_t n) {
                const double d = distanceToBox(nodes_[n].box, p);
                return inclusive ? d <= bound() : d < bound();
            };
            while (top > 0)
            {
                const std::uint32_t n = stack[--top];
                if (!within(n))
                    continue;
                const Node &node = nodes_[n];
                if (node.leaf)
                {
                    for (std::uint32_t i = node.begin; i < node.end; ++i)
                        if (admit(order_[i]))
                            use(order_[i]);
                    continue;
                }
                const std::uint32_t left = n + 1, right = node.begin;
                const bool leftFirst = distanceToBox(nodes_[left].box, p) <= distanceToBox(nodes_[right].box, p);
                stack[top++] = leftFirst ? right : left;
                stack[top++] = leftFirst ? left : right;
            }
        }

        std::vector<Eigen::AlignedBox3d> boxes_;
        std::vector<std::uint32_t> order_;
        std::vector<Node> nodes_;
    };
}  // namespace flexroute::detail

#endif
