#!/usr/bin/python3
"""Fig. 7(a) of the paper on the generated engine bay: the AC hose routed (nominal only) under the
length {1, 0, 0}, clearance {0.01, 1, 0} and segment-count {1, 0, 1000} priorities must give three
different routes, each passing the independent `flexroute verify`, with the length priority the
shortest, the clearance priority the largest minimum clearance and the segment priority the fewest
bends, each compared with the other two. The three routes are the paper's grid search (`--polish
false`); the length priority is then also routed with polishing (the default), which must verify and
be no longer than its grid route.

usage: engine_bay_priorities.py FLEXROUTE WORKDIR [GRID_SPACING]
The bay is generated with `flexroute make-scene engine-bay --seed 1`; GRID_SPACING (default 40 mm, the
scenario's own is 20 mm) keeps the clearance priority's search short."""
import json
import os
import shutil
import subprocess
import sys

PRIORITIES = {"length": (1, 0, 0), "clearance": (0.01, 1, 0), "segments": (1, 0, 1000)}


def run(command):
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    return result.returncode, result.stdout, result.stderr


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def bends(nominal):
    return sum(1 for segment in nominal["segments"] if segment["type"] == "arc")


def distance_between(a, b):
    """Largest distance from a sample of route a to the nearest sample of route b (one-sided Hausdorff)."""
    pa = [s["position"] for s in a["samples"]][::5]
    pb = [s["position"] for s in b["samples"]][::5]
    return max(min(sum((x - y) ** 2 for x, y in zip(p, q)) ** 0.5 for q in pb) for p in pa)


def route_and_verify(flexroute, scenario, out_dir, name, polish):
    """Routes the scenario (nominal only, with --polish POLISH), checks it with `flexroute verify` and
    returns its nominal block."""
    code, out, err = run([flexroute, "route", scenario, "-o", out_dir, "--nominal-only", "--quiet",
                          "--polish", polish])
    if code != 0:
        fail("%s priority: route exited %d\n%s%s" % (name, code, out, err))
    route_file = os.path.join(out_dir, "route.json")
    code, out, err = run([flexroute, "verify", scenario, route_file, "--quiet"])
    if code != 0:
        fail("%s priority: verify exited %d:\n%s%s" % (name, code, out, err))
    with open(route_file) as f:
        nominal = json.load(f)["nominal"]
    print("%-9s length %8.2f mm  min clearance %6.2f mm  bends %d  (%s)" % (
        name, nominal["length"], nominal["min_clearance"], bends(nominal), out.strip().splitlines()[-1]))
    return nominal


def main():
    flexroute, workdir = sys.argv[1], sys.argv[2]
    spacing = sys.argv[3] if len(sys.argv) > 3 else "40"
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    code, out, err = run([flexroute, "make-scene", "engine-bay", "--seed", "1", "--out", workdir + "/bay"])
    if code != 0:
        fail("make-scene exited %d: %s" % (code, err))
    with open(workdir + "/bay/engine-bay.yaml") as f:
        text = f.read()
    if "\nrouting:\n" not in text:
        fail("the generated scenario has no routing block")

    routes = {}
    for name, (w_length, w_clearance, w_segments) in PRIORITIES.items():
        # A scenario per priority beside the mesh, so that `verify` checks Eq. 12 with the same weights.
        scenario = "%s/bay/engine-bay-%s.yaml" % (workdir, name)
        with open(scenario, "w") as f:
            f.write(text.replace("\nrouting:\n", "\nrouting:\n  weights: {length: %s, clearance: %s, segments: %s}\n"
                                 "  grid_spacing: %s\n" % (w_length, w_clearance, w_segments, spacing), 1)
                    .replace("  grid_spacing: 20\n", "", 1))
        routes[name] = route_and_verify(flexroute, scenario, os.path.join(workdir, name), name, "false")
        if name == "length":
            polished = route_and_verify(flexroute, scenario, os.path.join(workdir, "length-polished"),
                                        "polished", "true")
            if not polished["length"] <= routes[name]["length"]:
                fail("the polished length-priority route is longer than its grid route")

    names = list(PRIORITIES)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            apart = max(distance_between(routes[a], routes[b]), distance_between(routes[b], routes[a]))
            print("%s vs %s: %.1f mm apart at most" % (a, b, apart))
            if apart < 30.0:
                fail("the %s and %s routes are the same corridor (%.1f mm apart)" % (a, b, apart))
    for other in ("clearance", "segments"):
        if not routes["length"]["length"] < routes[other]["length"]:
            fail("the length priority is not shorter than the %s priority" % other)
    for other in ("length", "segments"):
        if not routes["clearance"]["min_clearance"] > routes[other]["min_clearance"]:
            fail("the clearance priority's min clearance is not larger than the %s priority's" % other)
    for other in ("length", "clearance"):
        if not bends(routes["segments"]) < bends(routes[other]):
            fail("the segment priority has no fewer bends than the %s priority" % other)
    print("PASS")


if __name__ == "__main__":
    main()
