#include "OutputDirectory.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace flexroute::cli
{
    namespace fs = std::filesystem;

    OutputDirectory::~OutputDirectory()
    {
        removeTemporaries();
    }

    void OutputDirectory::add(const std::string &name, std::string contents)
    {
        files_.emplace_back(name, std::move(contents));
    }

    void OutputDirectory::commit()
    {
        std::error_code error;
        fs::create_directories(path_, error);
        if (error)
            throw std::runtime_error("cannot create output directory " + path_ + ": " + error.message());
        for (const auto &[name, contents] : files_)
        {
            const std::string temporary = (fs::path(path_) / ("." + name + ".partial")).string();
            temporaries_.push_back(temporary);
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
            out.close();
            if (!out)
                throw std::runtime_error("cannot write " + temporary);
        }
        for (std::size_t i = 0; i < files_.size(); ++i)
        {
            fs::rename(temporaries_[i], fs::path(path_) / files_[i].first, error);
            if (error)
                throw std::runtime_error("cannot move output into " + path_ + ": " + error.message());
        }
        temporaries_.clear();
    }

    void OutputDirectory::removeTemporaries()
    {
        std::error_code ignored;
        for (const auto &temporary : temporaries_)
            fs::remove(temporary, ignored);
        temporaries_.clear();
    }
}  // namespace flexroute::cli
