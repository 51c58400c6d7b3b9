#!/usr/bin/python3
"""Runs a short `flexroute bench` on a small scenario with every registered planner and checks that
every run finished, the log converted to a database with one row per run, the summary lists every
planner, and every GridRouter run left a finite "best cost" progress sample (Planner Arena's cost
curve). usage: check_bench.py FLEXROUTE SCENARIO OUTDIR"""
import csv
import os
import shutil
import sqlite3
import subprocess
import sys

PLANNERS = ['RRTConnect', 'RRT', 'RRTstar', 'InformedRRTstar', 'PRM', 'PRMstar', 'LazyPRMstar', 'BITstar', 'KPIECE1',
            'flexroute::GridRouter', 'flexroute::GridRouter[dijkstra]']
# BIT* renames itself kBITstar (its k-nearest variant); Benchmark prefixes every name with geometric_.
LOGGED = {p: 'geometric_' + ('kBITstar' if p == 'BITstar' else p) for p in PLANNERS}
RUNS = 2

exe, scenario, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
# A bad planner specification is invalid input, reported before anything is written.
bad = subprocess.run([exe, 'bench', scenario, '-o', out, '--planners', 'RRTConnect,NoSuchPlanner[x=1]'],
                     capture_output=True, text=True)
if bad.returncode != 2 or 'NoSuchPlanner' not in bad.stderr or os.path.exists(out):
    print('bad planner: exit %d, stderr %r, output written: %s' % (bad.returncode, bad.stderr, os.path.exists(out)))
    sys.exit(1)
subprocess.run([exe, 'bench', scenario, '-o', out, '--runs', str(RUNS), '--time-limit', '2', '--seed', '3',
                '--planners', ','.join(PLANNERS)], check=True)
conn = sqlite3.connect(os.path.join(out, 'results.db'))
rows = conn.execute('SELECT plannerConfigs.name, COUNT(*) FROM runs JOIN plannerConfigs '
                    'ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name').fetchall()
counts = dict(rows)
failures = []
for planner, logged in LOGGED.items():
    if counts.get(logged) != RUNS:
        failures.append('%s: %s runs in the database, expected %d' % (logged, counts.get(logged), RUNS))
if sum(counts.values()) != RUNS * len(PLANNERS):
    failures.append('database holds %d runs, expected %d' % (sum(counts.values()), RUNS * len(PLANNERS)))
with open(os.path.join(out, 'summary.csv')) as f:
    listed = {row['planner'] for row in csv.DictReader(f)}
for logged in LOGGED.values():
    if logged not in listed:
        failures.append('%s missing from summary.csv' % logged)
md = open(os.path.join(out, 'summary.md')).read()
for logged in LOGGED.values():
    if '| %s |' % logged not in md:
        failures.append('%s missing from summary.md' % logged)
for png in ('cost-vs-time.png', 'success-vs-time.png'):
    if not os.path.getsize(os.path.join(out, png)) > 1000:
        failures.append(png + ' missing or empty')
# GridRouter is resolution complete and the open-box roadmap holds the straight route: A* with the
# sweep must solve every run within the limit, and Dijkstra (slower by design) at least one, so that
# a loaded machine cannot turn the check into a timing test.
for logged, needed in ((LOGGED['flexroute::GridRouter'], RUNS), (LOGGED['flexroute::GridRouter[dijkstra]'], 1)):
    solved = conn.execute('SELECT COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id '
                          'WHERE plannerConfigs.name = ? AND solution_cost IS NOT NULL', (logged,)).fetchone()[0]
    if solved < needed:
        failures.append('%s solved %d of %d runs, expected at least %d' % (logged, solved, RUNS, needed))
# Each run's progress ends with the sample taken when solve() returned: a GridRouter run, which ends
# with its route, has a finite best cost there even when it took less than one sampling period.
for logged in (LOGGED['flexroute::GridRouter'], LOGGED['flexroute::GridRouter[dijkstra]']):
    rows = conn.execute('SELECT runs.id, MAX(CASE WHEN typeof(progress.best_cost) = \'real\' AND '
                        'progress.best_cost < 1e300 THEN 1 ELSE 0 END), runs.solution_cost FROM runs '
                        'JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id '
                        'JOIN progress ON progress.runid = runs.id WHERE plannerConfigs.name = ? GROUP BY runs.id',
                        (logged,)).fetchall()
    if len(rows) != RUNS:
        failures.append('%s: progress data for %d of %d runs' % (logged, len(rows), RUNS))
    for run, finite, cost in rows:
        if cost is not None and not finite:
            failures.append('%s run %d: solved, but no finite best cost in its progress' % (logged, run))
if failures:
    print('\n'.join(failures))
    sys.exit(1)
print('ok: %d planners x %d runs' % (len(PLANNERS), RUNS))
