#ifndef FLEXROUTE_SCENARIOS_SCENARIOREADER_H
#define FLEXROUTE_SCENARIOS_SCENARIOREADER_H

#include <cstddef>
#include <string>

#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    /** \brief The largest scenario text the reader accepts [bytes] (4 MiB, some 80,000 primitives).
        Bulk geometry belongs in mesh files; the cap bounds the YAML parser's memory (yaml-cpp needs
        about 100 bytes of memory per byte of YAML) and time (about 1.5 s per MiB). */
    constexpr std::size_t kMaxScenarioBytes = std::size_t{4} << 20;

    /** \brief The most YAML values (scalars, nulls, aliases, lists and maps) a scenario may hold:
        1,500,000. yaml-cpp builds about 450 bytes and 8 us per value, and text can hold one value
        per byte (4 MiB of `,` in a flow list is 4 M nulls: 1.9 GB and 30 s), while a scenario's
        keys keep it below about 0.25 values per byte (4 MiB of spheres: 0.86 M values). Counted
        by a pre-scan with the parser alone, before any value is built. */
    constexpr std::size_t kMaxScenarioValues = 1500000;

    /** \brief Reads and validates a `flexroute-scenario/1` file (YAML; JSON is accepted as YAML).

        Mesh files are resolved against the folder of \e path. Every rule of docs/scenario.md is checked
        except the two that need the loaded world (a mesh holding no triangles, a port whose
        cross-section intersects an obstacle); the World checks those when it is built.
        The returned Scenario has Scenario::sourceFile = \e path, unit port directions and axes, and
        every default applied (Scenario::bounds stays empty when the file has no `bounds:`).
        \throws ScenarioError naming \e path, the key path (e.g. `obstacles[3].torus.minor_radius`)
        and the problem when the file is missing, unreadable, larger than kMaxScenarioBytes or
        kMaxScenarioValues, not YAML, or breaks any rule of the format. Never crashes on any input. */
    Scenario readScenario(const std::string &path);

    /** \brief Parses and validates scenario text, as readScenario does for a file's contents.

        \param text the YAML (or JSON) text of one scenario.
        \param fileNameForMessages the name put in front of every error message and stored as
               Scenario::sourceFile (may be empty: messages then say `<scenario>`).
        \param baseDirForMeshes the folder relative mesh paths are resolved against (empty: the
               current working directory). Every mesh file must exist and open for reading.
        \throws ScenarioError as readScenario does. */
    Scenario parseScenario(const std::string &text, const std::string &fileNameForMessages,
                           const std::string &baseDirForMeshes);

    /** \brief RoutingSettings::validate on Scenario::routing, reported as a scenario error. The reader
        checks each `routing:` key against the file format; the router's ranges go further
        (direction_resolution <= 16, and settings changed after reading), so commands call this
        before routing. \throws ScenarioError "<file>: routing.<key>: <problem>", e.g.
        "three-tori.yaml: routing.direction_resolution: must be in [1, 16], got 17". */
    void validateRoutingSettings(const Scenario &scenario);
}  // namespace flexroute

#endif
