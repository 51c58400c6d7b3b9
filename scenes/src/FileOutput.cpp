#include "flexroute/scenes/FileOutput.h"

#include "flexroute/scenes/SceneError.h"

#include <cstdio>
#include <fstream>

namespace flexroute::scenes
{
    void writeFileAtomically(const std::string &path, const std::function<void(std::ostream &)> &writer)
    {
        const std::string temporary = path + ".tmp";
        {
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            if (!out)
                throw SceneError("cannot open '" + temporary + "' for writing");
            try
            {
                writer(out);
                out.flush();
            }
            catch (...)
            {
                out.close();
                std::remove(temporary.c_str());
                throw;
            }
            if (!out)
            {
                out.close();
                std::remove(temporary.c_str());
                throw SceneError("failed writing '" + temporary + "' (disk full or I/O error)");
            }
        }
        if (std::rename(temporary.c_str(), path.c_str()) != 0)
        {
            std::remove(temporary.c_str());
            throw SceneError("cannot rename '" + temporary + "' to '" + path + "'");
        }
    }

    void writeFileAtomically(const std::string &path, const std::vector<char> &bytes)
    {
        writeFileAtomically(path, [&](std::ostream &out) {
            out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        });
    }
}  // namespace flexroute::scenes
