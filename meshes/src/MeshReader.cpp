#include "flexroute/meshes/MeshReader.h"

#include <algorithm>
#include <cctype>

#include "GltfReader.h"
#include "MeshFile.h"
#include "MeshText.h"
#include "ObjReader.h"
#include "OffReader.h"
#include "PlyReader.h"
#include "StlReader.h"

namespace flexroute
{
    namespace
    {
        enum class MeshFormat
        {
            Stl,
            Obj,
            Ply,
            Off,
            Gltf
        };

        const char *const kSupported = ".stl, .obj, .ply, .off, .gltf or .glb";

        InputError fileError(const std::string &keyPath, const std::string &problem)
        {
            return InputError("", keyPath + ".file", problem);
        }

        MeshFormat formatOfExtension(const std::string &path, const std::string &keyPath)
        {
            const std::string extension = mesh_text::lowercaseExtension(path);
            if (extension == ".stl")
                return MeshFormat::Stl;
            if (extension == ".obj")
                return MeshFormat::Obj;
            if (extension == ".ply")
                return MeshFormat::Ply;
            if (extension == ".off")
                return MeshFormat::Off;
            if (extension == ".gltf" || extension == ".glb")
                return MeshFormat::Gltf;
            throw fileError(keyPath, "mesh file '" + path + "': " +
                                         (extension.empty() ? std::string("has no extension")
                                                            : "the format " + mesh_text::quoted(extension) + " is not supported") +
                                         "; mesh files are " + kSupported);
        }

        const char *formatName(MeshFormat format)
        {
            switch (format)
            {
                case MeshFormat::Stl: return "STL";
                case MeshFormat::Obj: return "OBJ";
                case MeshFormat::Ply: return "PLY";
                case MeshFormat::Off: return "OFF";
                default: return "glTF";
            }
        }

        /** What \e bytes recognisably are, by their first bytes ("" when nothing is recognised;
            OBJ and STL have no magic to recognise them by). */
        std::string recognisedContent(std::string_view bytes)
        {
            std::string_view start = bytes.substr(0, 512);
            if (start.substr(0, 3) == "\xEF\xBB\xBF")
                start.remove_prefix(3);
            if (GltfReader::isGlb(start))
                return "glTF";
            if (start.substr(0, 4) == std::string_view("PK\x03\x04", 4))
                return "a zip archive (3MF, ...)";
            if (start.substr(0, 18) == "Kaydara FBX Binary")
                return "FBX";
            if (start.substr(0, 7) == "BLENDER")
                return "Blender";
            if (PlyReader::startsWithMagic(start) && start.size() > 3 && std::isspace(static_cast<unsigned char>(start[3])))
                return "PLY";
            if (OffReader::startsWithHeader(start))
                return "OFF";
            const std::size_t first = start.find_first_not_of(" \t\r\n");
            if (first != std::string_view::npos && start[first] == '<')
                return "XML (COLLADA, AMF, X3D, ...)";
            if (first != std::string_view::npos && start[first] == '{')
                return "glTF";  // JSON
            return "";
        }

        /** A file whose extension says \e format but whose content is recognisably another format
            is refused: flexroute reads each format with its own reader only. */
        void requireContentMatches(MeshFormat format, std::string_view bytes, const std::string &path,
                                   const std::string &keyPath)
        {
            if (format == MeshFormat::Stl && StlReader::isBinary(bytes))
                return;  // a binary STL's 80-byte header may hold anything
            const std::string content = recognisedContent(bytes);
            if (!content.empty() && content != formatName(format))
                throw fileError(keyPath, "mesh file '" + path + "' is named " + formatName(format) +
                                             " but holds " + content + " content; mesh files are " + kSupported);
        }

    }  // namespace

    bool MeshReader::isBinaryStl(const std::string &path)
    {
        mesh_file::Budget budget = mesh_file::budgetOf(MeshLimits{});
        try
        {
            return StlReader::isBinary(mesh_file::readRegularFile(path, "mesh file", budget, ""));
        }
        catch (const InputError &)
        {
            return false;
        }
    }

    void MeshReader::dropDegenerateTriangles(TriangleMesh &mesh)
    {
        std::size_t kept = 0;
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
            if (!a.allFinite() || !b.allFinite() || !c.allFinite())
                continue;
            const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
            if ((b - a).cross(c - a).norm() <= 1e-12 * longest || longest == 0.0)
                continue;
            mesh.triangles[kept++] = t;
        }
        mesh.triangles.resize(kept);
    }

    TriangleMesh MeshReader::readFile(const std::string &path, const std::string &keyPath, const MeshLimits &limits,
                                      std::size_t *trianglesRead)
    {
        const MeshFormat format = formatOfExtension(path, keyPath);
        mesh_file::Budget budget = mesh_file::budgetOf(limits);
        const std::string bytes = mesh_file::readRegularFile(path, "mesh file", budget, keyPath);
        requireContentMatches(format, bytes, path, keyPath);
        TriangleMesh mesh;
        switch (format)
        {
            case MeshFormat::Stl: mesh = StlReader::parse(bytes, path, keyPath, budget); break;
            case MeshFormat::Obj: mesh = ObjReader::parse(bytes, path, keyPath, budget); break;
            case MeshFormat::Ply: mesh = PlyReader::parse(bytes, path, keyPath, budget); break;
            case MeshFormat::Off: mesh = OffReader::parse(bytes, path, keyPath, budget); break;
            case MeshFormat::Gltf: mesh = GltfReader::parse(bytes, path, keyPath, budget, limits.referenceRoot); break;
        }
        if (trianglesRead != nullptr)
            *trianglesRead = mesh.triangles.size();
        dropDegenerateTriangles(mesh);
        if (mesh.triangles.empty())
            throw fileError(keyPath, "mesh file '" + path + "' holds no triangles");
        return mesh;
    }
}  // namespace flexroute
