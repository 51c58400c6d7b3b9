#ifndef FLEXROUTE_SCENES_SCENEERROR_H
#define FLEXROUTE_SCENES_SCENEERROR_H

#include <stdexcept>

namespace flexroute::scenes
{
    /** \brief Thrown when a generated scene fails its own checks (a port too close to a triangle, a
        blocked corridor, geometry outside the bounds) or when its files cannot be written. The
        message says which check failed and by how much, or which file. */
    class SceneError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };
}  // namespace flexroute::scenes

#endif
