// make-scene: writes a procedural scene (the engine bay) as a binary STL and its scenario file; shared by
// flexroute-make-scene and `flexroute make-scene`.
#include "flexroute/scene/MakeSceneCommand.h"
#include "flexroute/scene/EngineBay.h"
#include "flexroute/scene/MakeSceneArguments.h"
#include "flexroute/scene/SceneError.h"
#include "flexroute/statespace/Errors.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace
{
    double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    void printSummary(const flexroute::scene::EngineBayScene &scene, const std::string &directory,
                      double generateSeconds, double writeSeconds)
    {
        const flexroute::scene::AxisAlignedBox box = scene.mesh.bounds();
        std::printf("engine-bay: %zu triangles (%d hoses, %d brackets, %d bolts)\n", scene.mesh.size(), scene.hoseCount,
                    scene.bracketCount, scene.boltCount);
        std::printf("  bounding box  [%.1f, %.1f, %.1f] .. [%.1f, %.1f, %.1f] mm\n", box.min.x(), box.min.y(),
                    box.min.z(), box.max.x(), box.max.y(), box.max.z());
        std::printf("  port clearance start %.1f mm, goal %.1f mm (required > %.1f)\n", scene.startClearance,
                    scene.goalClearance, scene.requiredPortClearance);
        for (const flexroute::scene::SceneCorridor &corridor : scene.corridors)
            std::printf("  corridor '%s': centre-line distance %.1f mm (> %.1f)\n", corridor.name.c_str(),
                        corridor.clearance, corridor.requiredClearance);
        std::printf("  generated and verified in %.3f s, written in %.3f s\n", generateSeconds, writeSeconds);
        const std::filesystem::path folder(directory);
        std::printf("  wrote %s\n  wrote %s\n", (folder / flexroute::scene::engineBayStlName).string().c_str(),
                    (folder / flexroute::scene::engineBayScenarioName).string().c_str());
    }
}  // namespace

namespace flexroute::scene
{
    int runMakeSceneCommand(const std::string &program, const std::vector<std::string> &args)
    {
        flexroute::scene::MakeSceneArguments arguments;
        try
        {
            arguments = flexroute::scene::MakeSceneArguments::parse(args);
        }
        catch (const flexroute::InvalidArgument &error)
        {
            std::cerr << program << ": " << error.what() << "\n" << flexroute::scene::makeSceneUsage(program);
            return 2;
        }
        if (arguments.helpRequested)
        {
            std::cout << flexroute::scene::makeSceneUsage(program);
            return 0;
        }
        try
        {
            const auto start = std::chrono::steady_clock::now();
            const flexroute::scene::EngineBayScene scene = flexroute::scene::generateEngineBay(arguments.options);
            const double generateSeconds = secondsSince(start);
            const auto writeStart = std::chrono::steady_clock::now();
            flexroute::scene::writeEngineBay(scene, arguments.options, arguments.outputDirectory);
            printSummary(scene, arguments.outputDirectory, generateSeconds, secondsSince(writeStart));
        }
        catch (const std::exception &error)
        {
            std::cerr << program << ": " << error.what() << "\n";
            return 1;
        }
        return 0;
    }
}  // namespace flexroute::scene
