#include "MeshFile.h"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flexroute/common/InputError.h"

namespace flexroute::mesh_file
{
    namespace
    {
        std::string kindOf(mode_t mode)
        {
            if (S_ISDIR(mode))
                return "is a directory";
            if (S_ISFIFO(mode))
                return "is a FIFO (named pipe)";
            if (S_ISSOCK(mode))
                return "is a socket";
            if (S_ISCHR(mode) || S_ISBLK(mode))
                return "is a device";
            return "is not a regular file";
        }

        std::string openProblem(int error)
        {
            switch (error)
            {
                case ENOENT:
                case ENOTDIR: return "does not exist";
                case ELOOP: return "is a loop of symbolic links (or a chain too long to follow)";
                case EACCES: return "cannot be read (permission denied)";
                default: return "cannot be opened (" + std::generic_category().message(error) + ")";
            }
        }

        /** Closes the descriptor on every path out. */
        class Descriptor
        {
        public:
            explicit Descriptor(int fd) : fd_(fd) {}
            ~Descriptor()
            {
                if (fd_ >= 0)
                    ::close(fd_);
            }
            Descriptor(const Descriptor &) = delete;
            Descriptor &operator=(const Descriptor &) = delete;
            int get() const { return fd_; }

        private:
            int fd_;
        };

        std::string mebibytes(std::uintmax_t bytes)
        {
            return std::to_string(bytes) + " bytes (" + std::to_string(bytes >> 20) + " MiB)";
        }
    }  // namespace

    std::string quotedPath(const std::string &path) { return "'" + path + "'"; }

    std::string whyNotARegularFile(const std::string &path)
    {
        struct stat info;
        if (::stat(path.c_str(), &info) != 0)
        {
            const int error = errno;
            struct stat link;
            if (error == ENOENT && ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
                return "is a dangling symbolic link";
            return openProblem(error);
        }
        return S_ISREG(info.st_mode) ? "" : kindOf(info.st_mode);
    }

    std::string readRegularFile(const std::string &path, const std::string &what, Budget &budget,
                                const std::string &keyPath)
    {
        auto fail = [&](const std::string &problem) {
            throw InputError("", keyPath + ".file", what + " " + quotedPath(path) + " " + problem);
        };
        // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever.
        const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
        if (fd.get() < 0)
            fail(openProblem(errno));
        struct stat info;
        if (::fstat(fd.get(), &info) != 0)
            fail(openProblem(errno));
        if (!S_ISREG(info.st_mode))
            fail(kindOf(info.st_mode));
        const auto size = static_cast<std::uintmax_t>(info.st_size);
        if (size > budget.bytes)
            fail("is " + mebibytes(size) + ", more than the " + mebibytes(budget.bytes) +
                 " a mesh may read (its own file and the files it references together)");
        std::string bytes(static_cast<std::size_t>(size), '\0');
        std::size_t done = 0;
        while (done < bytes.size())
        {
            const ssize_t n = ::read(fd.get(), bytes.data() + done, bytes.size() - done);
            if (n < 0 && errno == EINTR)
                continue;
            if (n < 0)
                fail("cannot be read (" + std::generic_category().message(errno) + ")");
            if (n == 0)
                break;  // shrank while being read: parse what is there
            done += static_cast<std::size_t>(n);
        }
        bytes.resize(done);
        budget.bytes -= done;
        return bytes;
    }

    void requireTriangles(std::uintmax_t count, const Budget &budget, const std::string &path, const std::string &keyPath)
    {
        if (count > budget.triangles)
            throw MeshTriangleLimitError(keyPath, path, budget.triangleLimit);
    }

    void requireVertices(std::uintmax_t count, const Budget &budget, const std::string &path, const std::string &keyPath)
    {
        if (count > budget.vertices)
            throw InputError("", keyPath + ".file",
                                "mesh file " + quotedPath(path) + " holds more than " +
                                    std::to_string(budget.vertices) + " vertices (the limit of one mesh file)");
    }
}  // namespace flexroute::mesh_file
