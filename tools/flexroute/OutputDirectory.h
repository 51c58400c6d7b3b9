#ifndef FLEXROUTE_TOOLS_OUTPUTDIRECTORY_H
#define FLEXROUTE_TOOLS_OUTPUTDIRECTORY_H

#include <string>
#include <utility>
#include <vector>

namespace flexroute::cli
{
    /** \brief Collects a command's output files and writes them all-or-nothing: each file goes to a
        hidden temporary name in the directory first, and only when every file is written are they
        renamed into place. On failure (or when commit() is never called) nothing is left behind. */
    class OutputDirectory
    {
    public:
        explicit OutputDirectory(std::string path) : path_(std::move(path)) {}
        ~OutputDirectory();

        /** \brief Queues \e contents for the file \e name inside the directory. */
        void add(const std::string &name, std::string contents);

        /** \brief Creates the directory if needed and writes every queued file atomically.
            \throws std::runtime_error naming the path when a file cannot be written. */
        void commit();

        const std::string &path() const { return path_; }

    private:
        void removeTemporaries();

        std::string path_;
        std::vector<std::pair<std::string, std::string>> files_;
        std::vector<std::string> temporaries_;
    };
}  // namespace flexroute::cli

#endif
