#include "OutputDirectory.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flexroute/scenarios/ScenarioError.h"

namespace flexroute::cli
{
    namespace fs = std::filesystem;

    namespace
    {
        constexpr const char *kManifestName = "manifest.json";
        constexpr const char *kStagingInfix = ".flexroute-";
        /** How many files of another flexroute's making a message lists before "...". */
        constexpr std::size_t kListedEntries = 3;
        /** Attempts to lock DIR while another run swaps it under us. */
        constexpr int kLockAttempts = 5;

        std::string errnoText(int error)
        {
            return std::strerror(error);
        }

        /** FLEXROUTE_TEST_OUTPUT_HOOK=STEP:ACTION (see OutputDirectory): stop or kill this process at STEP. */
        void testHook(const std::string &step)
        {
            const char *hook = std::getenv("FLEXROUTE_TEST_OUTPUT_HOOK");
            if (hook == nullptr)
                return;
            const std::string value = hook;
            if (value == step + ":kill")
                std::raise(SIGKILL);
            if (value == step + ":stop")
                std::raise(SIGSTOP);
        }

        std::string kindOf(const fs::file_status &status)
        {
            switch (status.type())
            {
                case fs::file_type::regular: return "a file";
                case fs::file_type::directory: return "a directory";
                case fs::file_type::symlink: return "a symbolic link";
                case fs::file_type::block:
                case fs::file_type::character: return "a device";
                case fs::file_type::fifo: return "a FIFO";
                case fs::file_type::socket: return "a socket";
                default: return "not a regular file";
            }
        }

        bool isOldPartialFile(const std::string &name)
        {
            const std::string suffix = ".partial";
            return name.size() > suffix.size() + 1 && name.front() == '.' &&
                   name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
        }

        /** Writes all of \e contents to \e fd; returns 0 or the errno of the failure. */
        int writeAll(int fd, const std::string &contents)
        {
            std::size_t done = 0;
            while (done < contents.size())
            {
                const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
                if (n < 0)
                {
                    if (errno == EINTR)
                        continue;
                    return errno;
                }
                done += static_cast<std::size_t>(n);
            }
            return 0;
        }

        /** Locks the directory \e path (flock, not waiting); returns its descriptor or -1. */
        int lockDirectory(const std::string &path)
        {
            const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW);
            if (fd < 0)
                return -1;
            if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
            {
                ::close(fd);
                return -1;
            }
            return fd;
        }

        void syncDirectory(const std::string &path)
        {
            const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            if (fd >= 0)
            {
                ::fsync(fd);
                ::close(fd);
            }
        }

        std::string manifestText(const std::vector<std::pair<std::string, std::string>> &files)
        {
            std::string text = "{\n  \"format\": \"flexroute-output/1\",\n  \"complete\": true,\n  \"files\": [";
            for (std::size_t i = 0; i < files.size(); ++i)
                text += std::string(i == 0 ? "\n" : ",\n") + "    {\"name\": \"" + files[i].first +
                        "\", \"bytes\": " + std::to_string(files[i].second.size()) + "}";
            return text + "\n  ]\n}\n";
        }
    }  // namespace

    const std::vector<std::string> &OutputDirectory::resultFileNames()
    {
        static const std::vector<std::string> names = {
            "route.json",    "bends.csv", "clearance.csv", "clearance.svg",          "component.stl",
            "component.glb", "route.vtp", "viewer.html",   "report.md",              "clearance-profiles.csv",
            "feedback-profiles.csv",      kManifestName};
        return names;
    }

    OutputDirectory::OutputDirectory(const std::string &path) : given_(path)
    {
        try
        {
            if (path.empty())
                throw ScenarioError("command line", "-o", "the output directory is \"\"; give the directory to write into");
            checkTarget();
            createMissingParents();
            lockTarget();
            checkContents();
            removeLeftovers();
            createStaging();
        }
        catch (...)
        {
            release();
            throw;
        }
        testHook("claimed");
    }

    OutputDirectory::~OutputDirectory()
    {
        release();
    }

    void OutputDirectory::fail(const std::string &problem) const
    {
        throw ScenarioError("command line", "-o", given_ + ": " + problem);
    }

    void OutputDirectory::checkTarget()
    {
        std::error_code error;
        fs::path target = fs::absolute(given_, error);
        if (error)
            fail("cannot be resolved: " + error.message());
        target = target.lexically_normal();
        if (!target.has_filename())
            target = target.parent_path();
        target = fs::weakly_canonical(target, error);
        if (error)
            fail("cannot be resolved: " + error.message());
        if (!target.has_filename() || target == target.root_path())
            fail("is the root folder; give a directory below it");
        const fs::file_status link = fs::symlink_status(target, error);
        if (link.type() == fs::file_type::symlink)
            fail("is a symbolic link to nothing (dangling)");
        if (fs::exists(link) && !fs::is_directory(link))
            fail("is " + kindOf(link) + ", not a directory");
        const fs::path cwd = fs::current_path(error);
        if (!error)
        {
            const fs::path here = fs::weakly_canonical(cwd, error);
            const auto [mismatch, rest] = std::mismatch(target.begin(), target.end(), here.begin(), here.end());
            (void)rest;
            if (!error && mismatch == target.end())
                fail("is the current directory or holds it; flexroute replaces DIR as a whole, so give a "
                     "directory of its own");
        }
        target_ = target.string();
        parent_ = target.parent_path().string();
        name_ = target.filename().string();
    }

    void OutputDirectory::createMissingParents()
    {
        std::vector<fs::path> missing;
        std::error_code error;
        for (fs::path folder = parent_; !folder.empty(); folder = folder.parent_path())
        {
            const fs::file_status status = fs::status(folder, error);
            if (fs::exists(status))
            {
                if (!fs::is_directory(status))
                    fail("its parent " + folder.string() + " is " + kindOf(status) + ", not a directory");
                break;
            }
            missing.push_back(folder);
            if (folder == folder.root_path())
                break;
        }
        for (auto it = missing.rbegin(); it != missing.rend(); ++it)
        {
            if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST)
                fail("cannot create its parent " + it->string() + ": " + errnoText(errno));
            createdParents_.push_back(it->string());
        }
    }

    void OutputDirectory::lockTarget()
    {
        for (int attempt = 0; attempt < kLockAttempts; ++attempt)
        {
            if (::mkdir(target_.c_str(), 0777) == 0)
                createdTarget_ = true;
            else if (errno != EEXIST)
                fail("cannot be created: " + errnoText(errno));
            const int fd = ::open(target_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW);
            if (fd < 0)
                fail("cannot be opened: " + errnoText(errno));
            if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
            {
                const int lockError = errno;
                ::close(fd);
                if (lockError == EWOULDBLOCK)
                    fail("another flexroute run is writing this directory (it holds the lock); wait for it to "
                         "end or choose another directory");
                fail("cannot be locked: " + errnoText(lockError));
            }
            struct stat locked{}, named{};
            // Another run may have switched DIR between our open and our lock: lock the one DIR names.
            if (::fstat(fd, &locked) == 0 && ::stat(target_.c_str(), &named) == 0 && locked.st_dev == named.st_dev &&
                locked.st_ino == named.st_ino)
            {
                targetLock_ = fd;
                return;
            }
            ::close(fd);
        }
        fail("changes while it is being locked (another run switching it?); try again");
    }

    void OutputDirectory::checkContents() const
    {
        const std::vector<std::string> &known = resultFileNames();
        std::vector<std::string> foreign;
        std::size_t count = 0;
        std::error_code error;
        for (fs::directory_iterator it(target_, error), end; !error && it != end; it.increment(error))
        {
            const std::string name = it->path().filename().string();
            std::error_code statusError;
            const fs::file_status status = it->symlink_status(statusError);
            const bool ours = fs::is_regular_file(status) &&
                              (std::find(known.begin(), known.end(), name) != known.end() || isOldPartialFile(name));
            if (ours)
                continue;
            if (++count <= kListedEntries)
                foreign.push_back(name + " (" + (fs::is_regular_file(status) ? "not a file flexroute writes" : kindOf(status)) +
                                  ")");
        }
        if (error)
            fail("cannot be listed: " + error.message());
        if (foreign.empty())
            return;
        std::string list;
        for (const std::string &entry : foreign)
            list += (list.empty() ? "" : ", ") + entry;
        if (count > foreign.size())
            list += " and " + std::to_string(count - foreign.size()) + " more";
        fail("holds " + list + "; flexroute replaces DIR as a whole, so give a new or empty directory, or one a "
             "flexroute run wrote");
    }

    void OutputDirectory::removeLeftovers() const
    {
        const std::string prefix = "." + name_ + kStagingInfix;
        std::error_code error;
        for (fs::directory_iterator it(parent_, error), end; !error && it != end; it.increment(error))
        {
            const std::string name = it->path().filename().string();
            std::error_code statusError;
            if (name.rfind(prefix, 0) != 0 || !fs::is_directory(it->symlink_status(statusError)))
                continue;
            const int fd = lockDirectory(it->path().string());
            if (fd < 0)
                continue;  // a live run's (or not ours to remove)
            std::error_code ignored;
            fs::remove_all(it->path(), ignored);
            ::close(fd);
        }
    }

    void OutputDirectory::createStaging()
    {
        const std::string base = parent_ + "/." + name_ + kStagingInfix + std::to_string(::getpid());
        for (int suffix = 0;; ++suffix)
        {
            staging_ = suffix == 0 ? base : base + "-" + std::to_string(suffix);
            if (::mkdir(staging_.c_str(), 0777) == 0)
                break;
            const int error = errno;
            if (error != EEXIST || suffix > 100)
            {
                staging_.clear();
                fail("cannot create a folder beside it in " + parent_ + ": " + errnoText(error));
            }
        }
        stagingLock_ = lockDirectory(staging_);
        if (stagingLock_ < 0)
            fail("cannot lock the staging folder " + staging_ + ": " + errnoText(errno));
    }

    void OutputDirectory::add(const std::string &name, std::string contents)
    {
        files_.emplace_back(name, std::move(contents));
    }

    void OutputDirectory::writeFile(const std::string &name, const std::string &contents) const
    {
        const std::string file = staging_ + "/" + name;
        const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0)
            fail("cannot write " + name + ": " + errnoText(errno) + "; nothing written");
        int error = writeAll(fd, contents);
        if (error == 0 && ::fsync(fd) != 0)
            error = errno;
        if (::close(fd) != 0 && error == 0)
            error = errno;
        if (error != 0)
            fail("cannot write " + name + ": " + errnoText(error) + "; nothing written");
    }

    void OutputDirectory::commit()
    {
        for (std::size_t i = 0; i < files_.size(); ++i)
        {
            writeFile(files_[i].first, files_[i].second);
            testHook("file-" + std::to_string(i + 1));
        }
        writeFile(kManifestName, manifestText(files_));
        syncDirectory(staging_);
        testHook("written");
        switchToStaging();
        committed_ = true;
        testHook("switched");
        std::error_code ignored;
        fs::remove_all(staging_, ignored);  // the old set
        syncDirectory(parent_);
    }

    void OutputDirectory::switchToStaging()
    {
        if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0)
            return;
        const int error = errno;
        if (error == ENOENT &&
            ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0)
        {
            staging_.clear();  // DIR had gone: there is no old set
            return;
        }
        fail("cannot switch to the new result (rename " + staging_ + " <-> " + target_ + "): " + errnoText(error) +
             "; nothing written");
    }

    void OutputDirectory::release()
    {
        std::error_code ignored;
        if (!committed_ && !staging_.empty())
            fs::remove_all(staging_, ignored);
        if (!committed_ && createdTarget_)
            ::rmdir(target_.c_str());
        if (!committed_)
            for (auto it = createdParents_.rbegin(); it != createdParents_.rend(); ++it)
                ::rmdir(it->c_str());
        staging_.clear();
        createdParents_.clear();
        createdTarget_ = false;
        if (targetLock_ >= 0)
            ::close(targetLock_);
        if (stagingLock_ >= 0)
            ::close(stagingLock_);
        targetLock_ = stagingLock_ = -1;
    }
}  // namespace flexroute::cli
