// A mutation fuzzer over the library scenarios (scenarios/*.yaml) with a fixed budget and fixed seeds:
// kMutantsPerScenario mutants of each file (numbers replaced by extremes or scaled by powers of ten,
// lines deleted, duplicated, swapped, keys misspelt, YAML punctuation inserted, bytes flipped, the text
// cut short) go through what `flexroute validate` runs: readScenario's parser, World::build, the
// routing settings and the routing grid. Each must be accepted or refused with a ScenarioError that
// names the file; any other exception is a finding (a crash or hang ends the test too). The first
// kRoutedPerScenario accepted mutants of each scenario are routed (nominal route, as `route
// --nominal-only`), and every solved one must pass verifyRoute after write -> read of route.json.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/RouteRequest.h"
#include "flexroute/planners/SpatialGrid.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/result/RouteJsonReader.h"
#include "flexroute/result/RouteJsonWriter.h"
#include "flexroute/result/RouteResultBuilder.h"
#include "flexroute/result/RouteVerifier.h"
#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"

namespace
{
    namespace fs = std::filesystem;
    using namespace flexroute;

#ifdef FLEXROUTE_SANITIZED
    // The sanitized build is 5-7x slower: a quarter of the mutants, the same seeds (a prefix).
    constexpr int kMutantsPerScenario = 50;
    constexpr int kRoutedPerScenario = 2;
#else
    constexpr int kMutantsPerScenario = 200;
    constexpr int kRoutedPerScenario = 6;
#endif
    constexpr double kRouteTimeLimit = 2.0;                // [s] of each routed mutant
    constexpr std::size_t kRouteMemoryLimit = 256u << 20;  // the router's cap for the routed mutants

    const std::vector<std::string> kExtremes = {
        "0",      "-0",     "-1",    "1e308", "-1e308", "1e-308", "5e-324", ".nan", ".inf", "-.inf", "1e9",
        "1e10",   "-1e10",  "1e-9",  "2147483648", "-2147483649", "99999999999999999999", "abc", "null",
        "[]",     "{}",     "''",    "[1, 2]", "0x10", "1_000", "true"};
    const std::vector<std::string> kPunctuation = {":", "- ", "[", "]", "{", "}", ",", "&a ", "*a", "!!str ",
                                                   "#", "'", "\"", "|", ">", "? ", "\t", "%", "@", "\\"};

    std::vector<std::string> linesOf(const std::string &text)
    {
        std::vector<std::string> lines;
        std::stringstream in(text);
        for (std::string line; std::getline(in, line);)
            lines.push_back(line);
        return lines;
    }

    std::string joined(const std::vector<std::string> &lines)
    {
        std::string text;
        for (const std::string &line : lines)
            text += line + "\n";
        return text;
    }

    /** Applies one random mutation to \e text. */
    class Mutator
    {
    public:
        explicit Mutator(std::uint64_t seed) : random_(seed) {}

        std::string mutate(std::string text)
        {
            const int operations = 1 + pick(3);
            for (int i = 0; i < operations && !text.empty(); ++i)
                text = once(text);
            return text;
        }

    private:
        int pick(int n) { return static_cast<int>(std::uniform_int_distribution<int>(0, n - 1)(random_)); }

        std::string once(const std::string &text)
        {
            switch (pick(9))
            {
                case 0: return replaceNumber(text, [&](const std::string &) { return kExtremes[pick(int(kExtremes.size()))]; });
                case 1:
                    return replaceNumber(text, [&](const std::string &number) {
                        return number + "e" + std::to_string(pick(25) - 12);
                    });
                case 2: return editLines(text, [&](std::vector<std::string> &l) { l.erase(l.begin() + pick(int(l.size()))); });
                case 3:
                    return editLines(text, [&](std::vector<std::string> &l) {
                        const int i = pick(int(l.size()));
                        l.insert(l.begin() + i, l[i]);
                    });
                case 4:
                    return editLines(text, [&](std::vector<std::string> &l) {
                        std::swap(l[pick(int(l.size()))], l[pick(int(l.size()))]);
                    });
                case 5: return misspellKey(text);
                case 6:
                {
                    const auto at = static_cast<std::size_t>(pick(int(text.size())));
                    return text.substr(0, at) + kPunctuation[pick(int(kPunctuation.size()))] + text.substr(at);
                }
                case 7:
                {
                    std::string out = text;
                    out[pick(int(out.size()))] = static_cast<char>(pick(256));
                    return out;
                }
                default: return text.substr(0, pick(int(text.size())));
            }
        }

        std::string replaceNumber(const std::string &text, const std::function<std::string(const std::string &)> &with)
        {
            static const std::regex number(R"((^|[\s\[,:])(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)(?=[\s\],}]|$))");
            std::vector<std::smatch> matches;
            for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
                matches.push_back(*it);
            if (matches.empty())
                return text;
            const std::smatch &m = matches[pick(int(matches.size()))];
            const auto at = static_cast<std::size_t>(m.position(2));
            return text.substr(0, at) + with(m.str(2)) + text.substr(at + static_cast<std::size_t>(m.length(2)));
        }

        std::string editLines(const std::string &text, const std::function<void(std::vector<std::string> &)> &edit)
        {
            std::vector<std::string> lines = linesOf(text);
            if (lines.empty())
                return text;
            edit(lines);
            return joined(lines);
        }

        std::string misspellKey(const std::string &text)
        {
            static const std::regex key(R"(([A-Za-z_]+):)");
            std::vector<std::smatch> matches;
            for (auto it = std::sregex_iterator(text.begin(), text.end(), key); it != std::sregex_iterator(); ++it)
                matches.push_back(*it);
            if (matches.empty())
                return text;
            const std::smatch &m = matches[pick(int(matches.size()))];
            std::string out = text;
            out[static_cast<std::size_t>(m.position(1) + pick(int(m.length(1))))] = static_cast<char>('a' + pick(26));
            return out;
        }

        std::mt19937_64 random_;
    };

    std::string readText(const fs::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /** The mutant, cut short for a failure message. */
    std::string shown(const std::string &mutant)
    {
        return mutant.size() > 3000 ? mutant.substr(0, 3000) + "\n..." : mutant;
    }

    /** What `flexroute validate` runs: the world, or null when the mutant is refused (a ScenarioError
        naming the file; the grid check's InvalidArgument, which validate reports as one). */
    std::shared_ptr<const World> validated(const std::string &mutant, const std::string &file, const fs::path &dir,
                                           Scenario &scenario)
    {
        try
        {
            scenario = parseScenario(mutant, file, dir.string());
            WorldOptions options;
            options.threads = 1;
            auto world = World::build(scenario, options);
            validateRoutingSettings(scenario);
            RouteRequest::fromScenario(scenario).validate();
            const SpatialGrid grid(world->bounds(), scenario.routing.gridSpacing);  // as checkRoutingGrid
            (void)grid;
            return world;
        }
        catch (const ScenarioError &error)
        {
            EXPECT_EQ(std::string(error.what()).rfind(file + ": ", 0), 0u) << error.what();
            return nullptr;
        }
        catch (const InvalidArgument &)
        {
            return nullptr;  // the grid check: `validate` reports it as routing.grid_spacing (exit 2)
        }
    }

    /** The nominal route of an accepted mutant, as `route --nominal-only` makes and writes it. */
    void routeAndVerify(const Scenario &scenario, const std::shared_ptr<const World> &world, const std::string &mutant,
                        int &solved)
    {
        RoutingSettings settings = scenario.routing;
        settings.threads = 1;
        settings.timeLimit = std::min(settings.timeLimit, kRouteTimeLimit);
        settings.memoryLimit = kRouteMemoryLimit;
        NominalRouter router(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                             settings);
        const RouterResult routed = router.solve();
        const RouteResult result = buildRouteResult(scenario, *world, routed, nullptr, RunTimes{0.0, 0.0});
        const RouteResult read = readRouteJson(writeRouteJson(result));
        if (!routed.solved())
            return;
        ++solved;
        const VerificationReport report = verifyRoute(scenario, *world, read);
        EXPECT_TRUE(report.ok()) << report.text() << "--- mutant:\n" << shown(mutant);
    }
}  // namespace

class MutatedLibraryScenario : public ::testing::TestWithParam<std::string>
{
};

TEST_P(MutatedLibraryScenario, EveryMutantIsAcceptedOrRefusedAndSolvedOnesVerify)
{
    const fs::path path = fs::path(FLEXROUTE_SOURCE_DIR) / "scenarios" / (GetParam() + ".yaml");
    const std::string original = readText(path);
    ASSERT_FALSE(original.empty()) << path;
    const std::uint64_t seed = std::hash<std::string>{}(GetParam()) ^ 20u;  // fixed per scenario
    int accepted = 0, routed = 0, solved = 0;
    for (int i = 0; i < kMutantsPerScenario; ++i)
    {
        const std::string mutant = Mutator(seed + static_cast<std::uint64_t>(i)).mutate(original);
        Scenario scenario;
        std::shared_ptr<const World> world;
        try
        {
            world = validated(mutant, path.string(), path.parent_path(), scenario);
            if (world && routed < kRoutedPerScenario)
            {
                ++routed;
                routeAndVerify(scenario, world, mutant, solved);
            }
        }
        catch (const std::exception &error)
        {
            ADD_FAILURE() << "mutant " << i << ": " << typeid(error).name() << ": " << error.what() << "\n--- mutant:\n"
                          << shown(mutant);
        }
        accepted += world ? 1 : 0;
    }
    std::printf("%s: %d mutants, %d accepted, %d routed, %d solved and verified\n", GetParam().c_str(),
                kMutantsPerScenario, accepted, routed, solved);
}

INSTANTIATE_TEST_SUITE_P(LibraryScenarios, MutatedLibraryScenario,
                         ::testing::Values("three-tori", "open-box", "wall-hole", "l-duct", "sag-contact", "sealed-box"));
