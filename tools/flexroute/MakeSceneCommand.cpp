// flexroute make-scene NAME ...: the scene generators of tools/scene.
#include "Commands.h"
#include "flexroute/scene/MakeSceneCommand.h"

namespace flexroute::cli
{
    int runMakeScene(const std::vector<std::string> &args)
    {
        return scene::runMakeSceneCommand("flexroute make-scene", args);
    }
}  // namespace flexroute::cli
