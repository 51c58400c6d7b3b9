#ifndef FLEXROUTE_TESTS_FUZZ_ROUTEFUZZSCENARIO_H
#define FLEXROUTE_TESTS_FUZZ_ROUTEFUZZSCENARIO_H

// The scenario every route.json of the route_json_fuzzer is verified against: the seeds in
// tests/fuzz/corpus/route were routed from it (tests/fuzz/make_route_seeds.py), so mutants of them
// reach the verifier's deep checks. Shared with the regression test that replays the corpus.
namespace flexroute::fuzz
{
    inline const char *routeFuzzScenarioText()
    {
        return R"(format: flexroute-scenario/1
name: route-fuzz
bounds: {min: [-30, -40, -40], max: [130, 60, 40]}
obstacles:
  - box: {center: [50, 0, 0], size: [20, 40, 80]}
component:
  radius: 2
  min_bend_radius: 10
  min_straight_length: 4
  material: {bending_stiffness: 0.05, mass_per_length: 0.2}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [100, 0, 0], direction: [1, 0, 0]}
routing: {grid_spacing: 10, direction_resolution: 1, time_limit: 10, weights: {length: 1, clearance: 1, segments: 5}}
refinement: {gravity: [0, 0, -9.81], elements: 12, feedback_iterations: 1}
)";
    }
}  // namespace flexroute::fuzz

#endif
