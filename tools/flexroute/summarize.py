#!/usr/bin/python3
"""Summarise a flexroute-bench SQLite database (made by ompl_benchmark_statistics).

usage: summarize.py RESULTS.db OUTDIR

Writes OUTDIR/summary.md, OUTDIR/summary.csv, OUTDIR/cost-vs-time.png and OUTDIR/success-vs-time.png.
Reads the database with Python's standard sqlite3 module; plots with Debian's matplotlib.

Definitions (per scenario and planner):
  success             the run ended with an exact solution whose path passes PathGeometric::check()
                      (columns solved, approximate_solution, solution_valid, solution_cost);
  first solution      the first progress sample with a finite "best cost" when the planner reports one,
                      else the run's total time (planners that stop at their first solution);
  median / best cost  median and minimum of solution_cost over successful runs;
  cost at budget      median over ALL runs of the cost held at the time limit (failed runs count as
                      +inf, so it is inf when fewer than half of the runs succeed);
  median length       median route length (mm) over successful runs.
"""
import csv
import math
import os
import sqlite3
import statistics
import sys

INF = float('inf')


def columns(cur, table):
    cur.execute('PRAGMA table_info(%s)' % table)
    return {row[1] for row in cur.fetchall()}


def as_float(value):
    if value is None:
        return None
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


def load(db):
    conn = sqlite3.connect(db)
    cur = conn.cursor()
    run_cols = columns(cur, 'runs')
    prog_cols = columns(cur, 'progress')
    get = lambda name: name if name in run_cols else 'NULL'
    cur.execute('SELECT id, name, timelimit FROM experiments ORDER BY id')
    experiments = cur.fetchall()
    cur.execute('SELECT id, name FROM plannerConfigs ORDER BY id')
    planners = dict(cur.fetchall())
    cur.execute('SELECT id, experimentid, plannerid, %s, %s, %s, %s, %s, time FROM runs ORDER BY id'
                % (get('solved'), get('approximate_solution'), get('solution_valid'),
                   get('solution_cost'), get('route_length')))
    runs = cur.fetchall()
    progress = {}
    if 'best_cost' in prog_cols:
        cur.execute('SELECT runid, time, best_cost FROM progress ORDER BY runid, time')
        for runid, time, cost in cur.fetchall():
            progress.setdefault(runid, []).append((float(time), as_float(cost)))
    conn.close()
    return experiments, planners, runs, progress


def run_record(row, progress):
    runid, _, _, solved, approximate, valid, cost, length, time = row
    cost = as_float(cost)
    success = (solved is not None and int(solved) == 1 and not (approximate is not None and int(approximate) == 1)
               and (valid is None or int(valid) == 1) and cost is not None)
    time = float(time)
    samples = progress.get(runid)
    events = []  # (time, cost held from then on)
    if success:
        finite = [(t, c) for t, c in (samples or []) if c is not None and math.isfinite(c) and t <= time]
        if finite:
            events = [(t, c) for t, c in finite]
        events.append((time, cost))
    return {'success': success, 'cost': cost if success else None, 'length': as_float(length) if success else None,
            'time': time, 'first': events[0][0] if events else None, 'events': events}


def cost_at(record, t):
    held = INF
    for time, cost in record['events']:
        if time <= t:
            held = cost
    return held


def median(values):
    return statistics.median(values) if values else None


def summarise(experiments, planners, runs, progress):
    table = []
    series = {}
    for expid, expname, timelimit in experiments:
        for plannerid in sorted({r[2] for r in runs if r[1] == expid}):
            records = [run_record(r, progress) for r in runs if r[1] == expid and r[2] == plannerid]
            ok = [r for r in records if r['success']]
            budget = median([cost_at(r, float(timelimit)) for r in records])
            name = planners[plannerid]
            table.append({
                'scenario': expname, 'planner': name, 'runs': len(records),
                'success_rate': len(ok) / len(records),
                'median_time_first_solution': median([r['first'] for r in ok]),
                'median_cost': median([r['cost'] for r in ok]),
                'best_cost': min([r['cost'] for r in ok]) if ok else None,
                'cost_at_budget': budget,
                'median_route_length': median([r['length'] for r in ok]),
                'time_limit': float(timelimit)})
            series[(expname, name)] = (float(timelimit), records)
    return table, series


def fmt(value, digits=2):
    if value is None:
        return '-'
    if isinstance(value, float) and math.isinf(value):
        return 'inf'
    return ('%.' + str(digits) + 'f') % value


FIELDS = ['scenario', 'planner', 'runs', 'success_rate', 'median_time_first_solution', 'median_cost',
          'best_cost', 'cost_at_budget', 'median_route_length', 'time_limit']


def write_tables(table, outdir):
    with open(os.path.join(outdir, 'summary.csv'), 'w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=FIELDS)
        writer.writeheader()
        for row in table:
            writer.writerow({k: ('' if row[k] is None else row[k]) for k in FIELDS})
    with open(os.path.join(outdir, 'summary.md'), 'w') as f:
        f.write('| scenario | planner | runs | success | first solution [s] (median) | median cost | best cost '
                '| cost at budget (median) | median route length [mm] |\n')
        f.write('|---|---|---:|---:|---:|---:|---:|---:|---:|\n')
        for row in table:
            f.write('| %s | %s | %d | %.0f %% | %s | %s | %s | %s | %s |\n' % (
                row['scenario'], row['planner'], row['runs'], 100.0 * row['success_rate'],
                fmt(row['median_time_first_solution'], 3), fmt(row['median_cost']), fmt(row['best_cost']),
                fmt(row['cost_at_budget']), fmt(row['median_route_length'])))


def write_plots(series, outdir):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    scenarios = sorted({s for s, _ in series})
    for kind in ('cost', 'success'):
        fig, axes = plt.subplots(len(scenarios), 1, figsize=(8, 4 * len(scenarios)), squeeze=False)
        for ax, scenario in zip(axes[:, 0], scenarios):
            for (s, planner), (limit, records) in sorted(series.items()):
                if s != scenario:
                    continue
                times = [limit * i / 200.0 for i in range(201)]
                if kind == 'cost':
                    values = [statistics.median([cost_at(r, t) for r in records]) for t in times]
                    values = [v if math.isfinite(v) else float('nan') for v in values]
                else:
                    values = [sum(1 for r in records if r['success'] and r['first'] <= t) / len(records)
                              for t in times]
                ax.plot(times, values, label=planner, drawstyle='steps-post')
            ax.set_title(scenario)
            ax.set_xlabel('time [s]')
            ax.set_ylabel('median cost (successful so far)' if kind == 'cost' else 'fraction of runs solved')
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize='small')
        fig.tight_layout()
        fig.savefig(os.path.join(outdir, '%s-vs-time.png' % kind), dpi=100)
        plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    experiments, planners, runs, progress = load(sys.argv[1])
    table, series = summarise(experiments, planners, runs, progress)
    write_tables(table, sys.argv[2])
    write_plots(series, sys.argv[2])
    print('summarize.py: %d rows -> %s' % (len(table), os.path.join(sys.argv[2], 'summary.md')))
    return 0


if __name__ == '__main__':
    sys.exit(main())
