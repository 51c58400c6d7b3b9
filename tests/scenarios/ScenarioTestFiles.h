#ifndef FLEXROUTE_TESTS_SCENARIOS_SCENARIOTESTFILES_H
#define FLEXROUTE_TESTS_SCENARIOS_SCENARIOTESTFILES_H

// Files of the scenario-library tests: where the reference models live, scratch files the tests
// write, and the message a malformed mesh gives.

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "flexroute/scenarios/MeshLoader.h"
#include "flexroute/scenarios/ScenarioError.h"

namespace flexroute::scenariotest
{
    /** Where Debian's assimp-testmodels package installs its models. */
    inline const std::string kAssimpModels = "/usr/share/assimp/models";

    /** Writes \e bytes to <build>/test-output/<folder>/<name> and returns its path. */
    inline std::string writeTestFile(const std::string &folder, const std::string &name, const std::string &bytes)
    {
        const std::filesystem::path directory = std::filesystem::path(FLEXROUTE_BINARY_DIR) / "test-output" / folder;
        std::filesystem::create_directories(directory);
        const std::filesystem::path path = directory / name;
        std::ofstream(path, std::ios::binary) << bytes;
        return path.string();
    }

    /** A path in the temporary directory private to this process (test processes run in parallel). */
    inline std::string tempPath(const std::string &prefix, const std::string &name)
    {
        return (std::filesystem::temp_directory_path() /
                ("flexroute_" + prefix + "_" + std::to_string(::getpid()) + "_" + name))
            .string();
    }

    /** The message of the ScenarioError that reading \e path as the mesh at \e keyPath raises ("" if
        none); the error must name the mesh's file key. */
    inline std::string meshErrorOf(const std::string &path, const std::string &keyPath)
    {
        try
        {
            MeshReader::readFile(path, keyPath);
        }
        catch (const ScenarioError &error)
        {
            EXPECT_EQ(error.keyPath(), keyPath + ".file");
            return error.what();
        }
        return "";
    }

    /** Mesh files a test writes into <build>/test-output/<folder>/ and reads as the mesh at \e keyPath. */
    struct MeshTestFiles
    {
        std::string folder;
        std::string keyPath;

        /** Writes \e bytes as file \e name and reads it. */
        TriangleMesh read(const std::string &name, const std::string &bytes) const
        {
            return MeshReader::readFile(writeTestFile(folder, name, bytes), keyPath);
        }

        /** Writes \e bytes as file \e name: the message reading it raises ("" if none). */
        std::string error(const std::string &name, const std::string &bytes) const
        {
            return meshErrorOf(writeTestFile(folder, name, bytes), keyPath);
        }
    };
}  // namespace flexroute::scenariotest

#endif
