#include "MeshCollisionModels.h"

#include <algorithm>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/math/bv/AABB.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include "Parallel.h"

namespace flexroute::detail
{
    struct MeshCollisionModels::Model
    {
        std::shared_ptr<fcl::CollisionGeometryd> geometry;
        Eigen::AlignedBox3d box;
    };

    namespace
    {
        template <typename BV>
        std::shared_ptr<fcl::CollisionGeometryd> buildModel(const TriangleBvh &surface, std::size_t first, std::size_t last,
                                                            std::size_t &bytes)
        {
            auto model = std::make_shared<fcl::BVHModel<BV>>();
            const std::size_t count = last - first;
            std::vector<fcl::Vector3d> points;
            std::vector<fcl::Triangle> triangles;
            points.reserve(3 * count);
            triangles.reserve(count);
            for (std::size_t t = first; t < last; ++t)
            {
                const auto base = points.size();
                for (int k = 0; k < 3; ++k)
                    points.push_back(surface.corner(t, k));
                triangles.emplace_back(base, base + 1, base + 2);
            }
            model->beginModel(static_cast<int>(count), static_cast<int>(points.size()));
            model->addSubModel(points, triangles);
            model->endModel();
            model->computeLocalAABB();
            bytes = static_cast<std::size_t>(model->getNumBVs()) * sizeof(fcl::BVNode<BV>) +
                    points.size() * sizeof(fcl::Vector3d) + triangles.size() * sizeof(fcl::Triangle);
            return model;
        }
    }  // namespace

    MeshCollisionModels::MeshCollisionModels(const std::vector<const TriangleBvh *> &surfaces, MeshBvhType type,
                                             std::size_t chunkTriangles, int threads)
    {
        struct Job
        {
            const TriangleBvh *surface;
            std::size_t first, last;
        };
        std::vector<Job> jobs;
        chunkTriangles = std::max<std::size_t>(1, chunkTriangles);
        for (const TriangleBvh *surface : surfaces)
        {
            const std::size_t n = surface->triangleCount();
            const std::size_t parts = (n + chunkTriangles - 1) / chunkTriangles;
            for (std::size_t p = 0; p < parts; ++p)
                jobs.push_back({surface, n * p / parts, n * (p + 1) / parts});
        }
        // Largest first, so that uneven jobs balance over the threads.
        std::stable_sort(jobs.begin(), jobs.end(),
                         [](const Job &x, const Job &y) { return x.last - x.first > y.last - y.first; });
        models_.resize(jobs.size());
        std::vector<std::size_t> bytes(jobs.size(), 0);
        parallelJobs(jobs.size(), threads, [&](std::size_t j) {
            auto model = std::make_unique<Model>();
            const Job &job = jobs[j];
            model->geometry = type == MeshBvhType::FclObbrss ? buildModel<fcl::OBBRSSd>(*job.surface, job.first, job.last, bytes[j])
                                                          : buildModel<fcl::AABBd>(*job.surface, job.first, job.last, bytes[j]);
            for (std::size_t t = job.first; t < job.last; ++t)
                for (int k = 0; k < 3; ++k)
                    model->box.extend(job.surface->corner(t, k));
            models_[j] = std::move(model);
        });
        for (std::size_t b : bytes)
            memoryBytes_ += b;
    }

    MeshCollisionModels::~MeshCollisionModels() = default;

    std::size_t MeshCollisionModels::modelCount() const { return models_.size(); }

    bool MeshCollisionModels::capsuleHits(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const
    {
        Eigen::AlignedBox3d reach(a.cwiseMin(b), a.cwiseMax(b));
        reach.min().array() -= radius;
        reach.max().array() -= -radius;
        const Eigen::Vector3d axis = b - a;
        const double length = axis.norm();
        fcl::Transform3d pose = fcl::Transform3d::Identity();
        pose.translation() = 0.5 * (a + b);
        if (length > 0.0)
            pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
        const fcl::Capsuled capsule(radius, length);
        const fcl::CollisionRequestd request;
        for (const auto &model : models_)
        {
            if (!model->box.intersects(reach))
                continue;
            fcl::CollisionResultd result;
            if (fcl::collide(&capsule, pose, model->geometry.get(), fcl::Transform3d::Identity(), request, result) > 0)
                return true;
        }
        return false;
    }
}  // namespace flexroute::detail
