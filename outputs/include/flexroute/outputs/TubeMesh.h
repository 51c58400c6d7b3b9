#ifndef FLEXROUTE_OUTPUTS_TUBEMESH_H
#define FLEXROUTE_OUTPUTS_TUBEMESH_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexroute/result/SampledConfiguration.h"

namespace flexroute
{
    /** \brief An indexed triangle mesh of a tube with per-vertex normals and the clearance of the
        centre-line sample each vertex belongs to. */
    struct TubeMesh
    {
        std::string name;
        std::vector<Eigen::Vector3f> positions;
        std::vector<Eigen::Vector3f> normals;
        std::vector<float> clearance;  ///< per vertex [mm]
        std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from outside
    };

    /** \brief The tube of \e radius around the sampled centre-line: one ring of \e sides vertices per
        sample, oriented by rotation-minimising frames (double reflection, Wang et al. 2008) so the
        tube does not twist, the ring's first vertex \e phase [rad] about the tangent from the
        frame's reference direction, and flat end caps (fans over the end rings with separate
        vertices carrying axial normals). The tube is a closed, consistently oriented manifold once
        coincident vertices are merged: every edge is used by exactly two triangles.
        \throws InvalidArgument if fewer than two samples, a tangent is zero or not finite, radius is
        not finite and > 0, sides < 3 or phase is not finite. */
    TubeMesh makeTubeMesh(const SampledConfiguration &configuration, double radius, int sides = 16,
                          double phase = 0.0);

    /** \brief The tubes of a component's configurations (nominal, refined, ...), configuration i with
        phase i/n of a facet step: the configurations share their port poses, and tubes with equal
        rings there would share vertices and edges (non-manifold where a reader merges coincident
        vertices, as VTK does). So each tube stays a separate closed, manifold solid in one file.
        \throws InvalidArgument as makeTubeMesh. */
    std::vector<TubeMesh> makeComponentTubes(const std::vector<SampledConfiguration> &configurations, double radius,
                                             int sides = 16);

    /** \brief A binary STL of all \e meshes (80-byte header, triangle count, 50 bytes per facet
        with its face normal); each mesh is one connected solid of the file. \throws InvalidArgument if the meshes hold more than 2^32 − 1 triangles. */
    std::string stlBinary(const std::vector<TubeMesh> &meshes);

    /** \brief A glTF 2.0 binary (.glb) with one mesh and one node per TubeMesh (named after it),
        children of a root node that scales millimetres to glTF's metres. POSITION (with min/max),
        NORMAL, a COLOR_0 clearance ramp and uint32 indices. */
    std::string glbFile(const std::vector<TubeMesh> &meshes);

    /** \brief The colour ramp shared by the GLB and the viewer: clearance <= 0 is red, then through
        orange, yellow and green to blue at \e full mm and above. Returns linear RGB in [0, 1]. */
    Eigen::Vector3f clearanceColour(double clearance, double full);
}  // namespace flexroute

#endif
