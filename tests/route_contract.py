"""The keys of shared/spec/route.md's route.json; everything else flexroute writes is an extra.
Shared by the test scripts that strip a route.json to the contract (tests/badinput/verify_cases.py,
tests/fuzz/make_route_seeds.py)."""

CONTRACT = {
    "": {"format", "scenario", "status", "message", "nominal", "refined", "stats"},
    "nominal": {"length", "cost", "min_bend_radius", "min_straight_length", "min_clearance", "segments", "samples"},
    "refined": {"design", "length", "min_bend_radius", "min_clearance", "contact_energy", "feasible",
                "feedback_iterations", "samples"},
    "stats": {"strategy", "sweep", "heap_extractions", "heap_size", "roadmap_nodes", "edges_checked", "time"},
}


def contract_only(route):
    """\\e route (a parsed route.json) with the contract's keys only."""
    out = {k: v for k, v in route.items() if k in CONTRACT[""]}
    for part in ("nominal", "refined", "stats"):
        if part in out:
            out[part] = {k: v for k, v in out[part].items() if k in CONTRACT[part]}
    return out
