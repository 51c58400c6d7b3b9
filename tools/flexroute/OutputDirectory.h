#ifndef FLEXROUTE_TOOLS_OUTPUTDIRECTORY_H
#define FLEXROUTE_TOOLS_OUTPUTDIRECTORY_H

#include <string>
#include <utility>
#include <vector>

namespace flexroute::cli
{
    /** \brief The result directory of `flexroute route -o DIR`, replaced as a whole (docs/hardening.md,
        "Output directory").

        The constructor checks and claims DIR before any work: DIR must be new, empty, or hold only
        files a flexroute run writes (resultFileNames(), leftovers `.NAME.partial` of older versions);
        its parent must accept a new folder. It locks DIR (flock) so that a second run into it is
        refused, removes what crashed runs left beside it, and creates a hidden staging folder
        `.DIR.flexroute-PID` beside DIR. commit() writes every queued file and `manifest.json`
        (naming them) into the staging folder, then exchanges it with DIR in one rename
        (renameat2 RENAME_EXCHANGE) and removes the old set: DIR always holds one complete set, the
        old or the new one, also after kill -9. Without commit() (an error, Ctrl-C) nothing changes:
        the destructor removes the staging folder, and DIR itself when this run created it.

        Every problem is a ScenarioError ("command line: -o: DIR: what is wrong"; exit status 2).

        A test hook (documented in docs/hardening.md): FLEXROUTE_TEST_OUTPUT_HOOK=STEP:ACTION makes the
        process SIGKILL (ACTION `kill`) or SIGSTOP (`stop`) itself at STEP: `claimed` (after the
        constructor), `file-N` (after N files are written), `written` (every file and the manifest
        written), `switched` (after the exchange, before the old set is removed). */
    class OutputDirectory
    {
    public:
        /** \brief Checks and claims \e path (the -o value). \throws ScenarioError naming -o. */
        explicit OutputDirectory(const std::string &path);
        ~OutputDirectory();
        OutputDirectory(const OutputDirectory &) = delete;
        OutputDirectory &operator=(const OutputDirectory &) = delete;

        /** \brief Queues \e contents for the file \e name (one of resultFileNames()). */
        void add(const std::string &name, std::string contents);

        /** \brief Writes every queued file and the manifest, then switches DIR to the new set.
            \throws ScenarioError naming -o when a file cannot be written (disk full, quota) or the
            switch fails; DIR is then unchanged. */
        void commit();

        /** \brief DIR as given on the command line. */
        const std::string &path() const { return given_; }

        /** \brief Every file name a flexroute result directory may hold. */
        static const std::vector<std::string> &resultFileNames();

    private:
        [[noreturn]] void fail(const std::string &problem) const;
        void checkTarget();
        void createMissingParents();
        void lockTarget();
        void checkContents() const;
        void removeLeftovers() const;
        void createStaging();
        void writeFile(const std::string &name, const std::string &contents) const;
        void switchToStaging();
        void release();

        std::string given_;    ///< the -o value, for messages
        std::string target_;   ///< DIR, absolute, symbolic links resolved
        std::string parent_;
        std::string name_;     ///< DIR's last component
        std::string staging_;  ///< the hidden sibling the new set is written into
        std::vector<std::string> createdParents_;  ///< parents this run created, outermost first
        bool createdTarget_{false};
        bool committed_{false};
        int targetLock_{-1};
        int stagingLock_{-1};
        std::vector<std::pair<std::string, std::string>> files_;
    };
}  // namespace flexroute::cli

#endif
