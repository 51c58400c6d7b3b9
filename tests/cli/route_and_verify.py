#!/usr/bin/python3
"""Routes a scenario with the flexroute CLI, checks the exit status, verifies the result with
`flexroute verify` (an independent check), and routes it a second time to check that route.json is
byte-identical apart from timings (determinism).

usage: route_and_verify.py FLEXROUTE SCENARIO EXPECTED_EXIT WORKDIR
SCENARIO 'engine-bay' is generated first with `flexroute make-scene engine-bay --seed 1`."""
import json
import os
import shutil
import subprocess
import sys


def run(command):
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    return result.returncode, result.stdout, result.stderr


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k != "time"}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    flexroute, scenario, expected, workdir = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    if scenario == "engine-bay":
        code, out, err = run([flexroute, "make-scene", "engine-bay", "--seed", "1", "--out", workdir + "/bay"])
        if code != 0:
            fail("make-scene exited %d: %s" % (code, err))
        scenario = workdir + "/bay/engine-bay.yaml"

    outputs = []
    for attempt in ("first", "second"):
        out_dir = os.path.join(workdir, attempt)
        code, out, err = run([flexroute, "route", scenario, "-o", out_dir, "--quiet"])
        print(out.strip())
        if code != expected:
            fail("route exited %d, expected %d\n%s%s" % (code, expected, out, err))
        with open(os.path.join(out_dir, "route.json")) as f:
            outputs.append(json.load(f))

    first, second = outputs
    if expected == 0:
        code, out, err = run([flexroute, "verify", scenario, os.path.join(workdir, "first", "route.json"), "--quiet"])
        if code != 0:
            fail("verify exited %d:\n%s%s" % (code, out, err))
        print(out.strip().splitlines()[-1])
    else:
        if first["status"] != "no_route" or not first["message"]:
            fail("expected status no_route with a message, got %r / %r" % (first["status"], first["message"]))
    if without_timings(first) != without_timings(second):
        fail("two runs gave different route.json (apart from timings)")
    print("PASS")


if __name__ == "__main__":
    main()
