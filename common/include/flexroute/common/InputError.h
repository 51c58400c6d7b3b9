#ifndef FLEXROUTE_COMMON_INPUTERROR_H
#define FLEXROUTE_COMMON_INPUTERROR_H

#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    /** \brief An input file that breaks a rule of its format: a scenario file (docs/scenario.md) or
        a mesh file it references, named by the key path of the scenario that references it.

        what() is one line: "<file>: <key path>: <problem>", e.g.
        "three-tori.yaml: obstacles[3].torus.minor_radius: must be < major_radius (20), got 25".
        The command line prints it and exits with status 2. */
    class InputError : public InvalidArgument
    {
    public:
        InputError(std::string file, std::string keyPath, std::string problem)
          : InvalidArgument(compose(file, keyPath, problem))
          , file_(std::move(file))
          , keyPath_(std::move(keyPath))
          , problem_(std::move(problem))
        {
        }

        const std::string &file() const { return file_; }
        const std::string &keyPath() const { return keyPath_; }
        const std::string &problem() const { return problem_; }

    private:
        static std::string compose(const std::string &file, const std::string &keyPath, const std::string &problem)
        {
            std::string text = file.empty() ? std::string("<scenario>") : file;
            if (!keyPath.empty())
                text += ": " + keyPath;
            return text + ": " + problem;
        }

        std::string file_;
        std::string keyPath_;
        std::string problem_;
    };
}  // namespace flexroute

#endif
