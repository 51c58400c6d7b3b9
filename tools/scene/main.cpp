// flexroute-make-scene: the generators as a standalone program (also `flexroute make-scene`).
#include <filesystem>
#include <string>
#include <vector>

#include "flexroute/scene/MakeSceneCommand.h"

int main(int argc, char **argv)
{
    const std::string program = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "flexroute-make-scene";
    return flexroute::scene::runMakeSceneCommand(program, std::vector<std::string>(argv + 1, argv + argc));
}
