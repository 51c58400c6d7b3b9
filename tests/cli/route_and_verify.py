#!/usr/bin/python3
"""Routes a scenario with the flexroute CLI, checks the exit status, verifies the result with
`flexroute verify` (an independent check), and checks determinism: route.json is byte-identical
apart from the values of its "time" objects over three runs, with --threads 1, --threads 2, and
--threads 2 again.

usage: route_and_verify.py FLEXROUTE SCENARIO EXPECTED_EXIT WORKDIR
SCENARIO 'engine-bay' is generated first with `flexroute make-scene engine-bay --seed 1`.
With FLEXROUTE_SANITIZED=1 (the sanitizer build, several times slower) it routes once, with
--threads 2, and checks the exit status, the verification and the no-route report only: the
determinism comparison is left to the Release suite."""
import json
import os
import re
import shutil
import subprocess
import sys


def run(command):
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    return result.returncode, result.stdout, result.stderr


# The "time" objects ({"prepare": ..., "total": ...} in stats, {"route": ..., "refine": ...} per
# feedback iteration) hold wall times; they contain no nested object.
TIME_OBJECT = re.compile(r'"time": \{[^{}]*\}')
# stats.polish.time is the polishing's wall time in seconds, a number.
TIME_NUMBER = re.compile(r'"time": -?[0-9][0-9.eE+-]*')


def without_timings(text):
    return TIME_NUMBER.sub('"time": 0', TIME_OBJECT.sub('"time": {}', text))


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

    sanitized = os.environ.get("FLEXROUTE_SANITIZED") == "1"
    attempts = (("first", 2),) if sanitized else (("first", 1), ("second", 2), ("third", 2))
    texts = []
    for attempt, threads in attempts:
        out_dir = os.path.join(workdir, attempt)
        code, out, err = run([flexroute, "route", scenario, "-o", out_dir, "--quiet", "--threads", str(threads)])
        print("[--threads %d] %s" % (threads, out.strip()))
        if code != expected:
            fail("route exited %d, expected %d\n%s%s" % (code, expected, out, err))
        with open(os.path.join(out_dir, "route.json"), "rb") as f:
            texts.append(f.read().decode("utf-8"))

    first = json.loads(texts[0])
    if expected == 0:
        code, out, err = run([flexroute, "verify", scenario, os.path.join(workdir, "first", "route.json"), "--quiet"])
        if code != 0:
            fail("verify exited %d:\n%s%s" % (code, out, err))
        print(out.strip().splitlines()[-1])
    else:
        if first["status"] != "no_route" or not first["message"]:
            fail("expected status no_route with a message, got %r / %r" % (first["status"], first["message"]))
    if sanitized:
        print("PASS (sanitized build: one run, no determinism comparison)")
        return
    if TIME_OBJECT.search(texts[0]) is None:
        fail("route.json has no \"time\" object: the timing filter of this test is out of date")
    reference = without_timings(texts[0])
    for name, text in (("--threads 2", texts[1]), ("a second run with --threads 2", texts[2])):
        if without_timings(text) != reference:
            fail("route.json with --threads 1 and %s differ (apart from timings)" % name)
    print("PASS: route.json identical with --threads 1, 2 and 2 (apart from %d time objects)"
          % len(TIME_OBJECT.findall(texts[0])))


if __name__ == "__main__":
    main()
