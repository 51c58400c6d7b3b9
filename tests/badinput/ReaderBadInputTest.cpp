// Runs every case of the bad-input corpus (manifest.tsv) through readScenario and World::build and
// checks that each fails at the stage the manifest names, with a ScenarioError whose message holds
// the manifest's substring, or, for stage "route", that both accept the file (the router or the
// command line decides; the badinput.* ctests check the command line's exit status).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"

namespace
{
    namespace fs = std::filesystem;

    struct BadInputCase
    {
        std::string file;
        int exitStatus{0};
        std::string stage;
        std::string message;
    };

    std::ostream &operator<<(std::ostream &out, const BadInputCase &c) { return out << c.file; }

    fs::path corpusDir() { return fs::path(FLEXROUTE_BADINPUT_DIR); }

    std::vector<std::string> splitTabs(const std::string &line)
    {
        std::vector<std::string> fields;
        std::stringstream stream(line);
        std::string field;
        while (std::getline(stream, field, '\t'))
            fields.push_back(field);
        return fields;
    }

    std::vector<BadInputCase> loadManifest()
    {
        std::vector<BadInputCase> cases;
        std::ifstream in(corpusDir() / "manifest.tsv");
        std::string line;
        while (std::getline(in, line))
        {
            if (line.empty() || line[0] == '#')
                continue;
            const std::vector<std::string> fields = splitTabs(line);
            if (fields.size() != 4)
            {
                cases.push_back({"<malformed manifest line: " + line + ">", -1, "", ""});
                continue;
            }
            cases.push_back({fields[0], std::stoi(fields[1]), fields[2], fields[3]});
        }
        return cases;
    }

    std::string caseName(const testing::TestParamInfo<BadInputCase> &info)
    {
        std::string name = info.param.file;
        std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
        return name;
    }

    /** World options that keep the distance field small: these tests are about messages. */
    flexroute::WorldOptions lightWorld()
    {
        flexroute::WorldOptions options;
        options.threads = 1;
        options.maxFieldNodes = 200'000;
        return options;
    }

    class BadInput : public testing::TestWithParam<BadInputCase>
    {
    };

    TEST_P(BadInput, FailsAtTheManifestStageWithItsMessage)
    {
        const BadInputCase &c = GetParam();
        ASSERT_TRUE(c.stage == "reader" || c.stage == "world" || c.stage == "route") << "stage '" << c.stage << "'";
        const std::string path = (corpusDir() / "cases" / c.file).string();
        ASSERT_TRUE(fs::is_regular_file(path)) << path;
        if (c.stage == "reader")
        {
            try
            {
                flexroute::readScenario(path);
                FAIL() << "readScenario accepted " << path;
            }
            catch (const flexroute::ScenarioError &error)
            {
                const std::string what = error.what();
                EXPECT_NE(what.find(c.message), std::string::npos) << "message: " << what;
                EXPECT_EQ(what.rfind(path, 0), 0u) << "the message must start with the file name: " << what;
                EXPECT_EQ(what.find('\n'), std::string::npos) << "the message must be one line: " << what;
            }
            return;
        }
        flexroute::Scenario scenario;
        ASSERT_NO_THROW(scenario = flexroute::readScenario(path));
        if (c.stage == "world")
        {
            try
            {
                flexroute::World::build(scenario, lightWorld());
                FAIL() << "World::build accepted " << path;
            }
            catch (const flexroute::ScenarioError &error)
            {
                const std::string what = error.what();
                EXPECT_NE(what.find(c.message), std::string::npos) << "message: " << what;
                EXPECT_EQ(what.rfind(path, 0), 0u) << "the message must start with the file name: " << what;
            }
            return;
        }
        EXPECT_NO_THROW(flexroute::World::build(scenario, lightWorld()));
    }

    INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(loadManifest()), caseName);

    TEST(BadInputManifest, ListsEveryCaseFileOnceAndHasAtLeastForty)
    {
        const std::vector<BadInputCase> cases = loadManifest();
        EXPECT_GE(cases.size(), 40u);
        std::set<std::string> listed;
        for (const BadInputCase &c : cases)
        {
            EXPECT_TRUE(listed.insert(c.file).second) << c.file << " is listed twice";
            EXPECT_TRUE(c.exitStatus == 0 || c.exitStatus == 1 || c.exitStatus == 2) << c.file;
            if (c.stage != "route")
            {
                EXPECT_EQ(c.exitStatus, 2) << c.file << ": a reader or world failure is invalid input";
            }
        }
        for (const auto &entry : fs::directory_iterator(corpusDir() / "cases"))
        {
            if (entry.is_regular_file())
            {
                EXPECT_EQ(listed.count(entry.path().filename().string()), 1u)
                    << entry.path() << " is in cases/ but not in manifest.tsv";
            }
        }
    }
}  // namespace
