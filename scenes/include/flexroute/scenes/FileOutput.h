#ifndef FLEXROUTE_SCENES_FILEOUTPUT_H
#define FLEXROUTE_SCENES_FILEOUTPUT_H

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace flexroute::scenes
{
    /** \brief Writes \e bytes to \e path through "<path>.tmp", renamed onto \e path only after every
        byte has been written and flushed, so a failure never leaves a partial \e path behind.
        \throws flexroute::scenes::SceneError naming the file if it cannot be written or renamed. */
    void writeFileAtomically(const std::string &path, const std::vector<char> &bytes);

    /** \brief As above, with the content produced by \e writer on a binary stream; an exception from
        \e writer removes the temporary file and propagates.
        \throws flexroute::scenes::SceneError naming the file if it cannot be written or renamed. */
    void writeFileAtomically(const std::string &path, const std::function<void(std::ostream &)> &writer);
}  // namespace flexroute::scenes

#endif
