#ifndef FLEXROUTE_SCENE_MAKESCENECOMMAND_H
#define FLEXROUTE_SCENE_MAKESCENECOMMAND_H

#include <string>
#include <vector>

namespace flexroute::scene
{
    /** \brief Runs `make-scene ARGS` as a command: parses \e args (without the program name), generates
        and writes the scene, prints a summary on stdout. Returns the exit status: 0 written, 1 the
        generation or writing failed, 2 bad arguments (message and usage on stderr, naming \e program). */
    int runMakeSceneCommand(const std::string &program, const std::vector<std::string> &args);
}  // namespace flexroute::scene

#endif
