#!/usr/bin/env python3
"""The router suite of issue 14, before and after side by side in one run.

Routes every scenario of scenarios/suite/ (the meshed one gets its meshes written here, next to a
copy of the file), the engine bay under the three priorities of Fig. 7(a) and three-tori (Table 1's
A* pi_G + sweep row) with two flexroute CLIs, alternating them case by case, and prints one
markdown table: status, length, bends, N_E, N_E per route node and the routing time (the router's
sweep + search, from route.json) of each, and the `stats.proof` of a no_route answer.

    tools/bench/router_suite.py --before /work/baseline/flexroute-before \
        --after build/tools/flexroute [--repeat 3] [--only REGEX] [--work DIR]

Each run is `flexroute route FILE -o DIR --nominal-only --quiet --threads 2 --time-limit LIMIT`
(plus the weight overrides of the engine-bay priorities). With --repeat N every case runs N times
per binary and the table shows the median routing time (the other figures are deterministic).
"""
import argparse
import json
import math
import os
import re
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def write_stl(path, triangles):
    with open(path, 'wb') as out:
        out.write(b'flexroute router suite'.ljust(80, b' '))
        out.write(struct.pack('<I', len(triangles)))
        for a, b, c in triangles:
            out.write(struct.pack('<3f', 0.0, 0.0, 0.0))
            for p in (a, b, c):
                out.write(struct.pack('<3f', *p))
            out.write(b'\0\0')


def quad(a, b, c, d):
    return [(a, b, c), (a, c, d)]


def plate_with_hole(x0, x1, lo, hi, hole_lo, hole_hi):
    """A closed surface: the slab x0..x1 over y, z in lo..hi with a square hole (y, z) hole_lo..hole_hi."""
    tris = []
    (ylo, zlo), (yhi, zhi) = lo, hi
    (hy0, hz0), (hy1, hz1) = hole_lo, hole_hi
    for x in (x0, x1):
        def p(y, z):
            return (x, y, z)
        # The frame around the hole: four rectangles.
        tris += quad(p(ylo, zlo), p(yhi, zlo), p(yhi, hz0), p(ylo, hz0))
        tris += quad(p(ylo, hz1), p(yhi, hz1), p(yhi, zhi), p(ylo, zhi))
        tris += quad(p(ylo, hz0), p(hy0, hz0), p(hy0, hz1), p(ylo, hz1))
        tris += quad(p(hy1, hz0), p(yhi, hz0), p(yhi, hz1), p(hy1, hz1))
    for (ya, za), (yb, zb) in (((ylo, zlo), (yhi, zlo)), ((yhi, zlo), (yhi, zhi)), ((yhi, zhi), (ylo, zhi)),
                               ((ylo, zhi), (ylo, zlo)), ((hy0, hz0), (hy1, hz0)), ((hy1, hz0), (hy1, hz1)),
                               ((hy1, hz1), (hy0, hz1)), ((hy0, hz1), (hy0, hz0))):
        tris += quad((x0, ya, za), (x0, yb, zb), (x1, yb, zb), (x1, ya, za))
    return tris


def torus(center, axis, major, minor, n_major, n_minor):
    n = math.sqrt(sum(a * a for a in axis))
    w = [a / n for a in axis]
    helper = (0.0, 0.0, 1.0) if abs(w[2]) < 0.9 else (1.0, 0.0, 0.0)
    u = [w[1] * helper[2] - w[2] * helper[1], w[2] * helper[0] - w[0] * helper[2], w[0] * helper[1] - w[1] * helper[0]]
    nu = math.sqrt(sum(a * a for a in u))
    u = [a / nu for a in u]
    v = [w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0]]

    def point(i, j):
        t = 2 * math.pi * i / n_major
        s = 2 * math.pi * j / n_minor
        radial = major + minor * math.cos(s)
        return tuple(center[k] + radial * (math.cos(t) * u[k] + math.sin(t) * v[k]) + minor * math.sin(s) * w[k]
                     for k in range(3))
    tris = []
    for i in range(n_major):
        for j in range(n_minor):
            tris += quad(point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1))
    return tris


def make_meshes(directory):
    os.makedirs(os.path.join(directory, 'meshes'), exist_ok=True)
    write_stl(os.path.join(directory, 'meshes', 'wall.stl'),
              plate_with_hole(148.0, 152.0, (-130.0, -130.0), (130.0, 130.0), (3.0, -37.0), (47.0, 7.0)))
    write_stl(os.path.join(directory, 'meshes', 'grommet.stl'),
              torus((150.0, 25.0, -15.0), (1.0, 0.15, -0.1), 16.0, 6.0, 96, 48))


def cases(work, binary):
    suite = os.path.join(work, 'suite')
    os.makedirs(suite, exist_ok=True)
    for name in sorted(os.listdir(os.path.join(SOURCE, 'scenarios', 'suite'))):
        if name.endswith('.yaml'):
            shutil.copy(os.path.join(SOURCE, 'scenarios', 'suite', name), suite)
    make_meshes(suite)
    result = [(name[:-5], os.path.join(suite, name), []) for name in sorted(os.listdir(suite)) if name.endswith('.yaml')]
    bay = os.path.join(work, 'bay')
    if not os.path.exists(os.path.join(bay, 'engine-bay.yaml')):
        subprocess.run([binary, 'make-scene', 'engine-bay', '--seed', '1', '--out', bay], check=True,
                       stdout=subprocess.DEVNULL)
    for priority, weights in (('length', ('1', '0', '0')), ('clearance', ('0.01', '1', '0')),
                              ('segments', ('1', '0', '1000'))):
        result.append(('engine-bay-' + priority, os.path.join(bay, 'engine-bay.yaml'),
                       ['--weight-length', weights[0], '--weight-clearance', weights[1],
                        '--weight-segments', weights[2]]))
    result.append(('three-tori', os.path.join(SOURCE, 'scenarios', 'three-tori.yaml'), []))
    return result


def route(binary, scenario, extra, out, time_limit):
    shutil.rmtree(out, ignore_errors=True)
    command = [binary, 'route', scenario, '-o', out, '--nominal-only', '--quiet', '--threads', '2',
               '--time-limit', str(time_limit)] + extra
    completed = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    path = os.path.join(out, 'route.json')
    if not os.path.exists(path):
        return {'status': 'exit %d' % completed.returncode, 'message': completed.stderr.strip()[-200:]}
    with open(path) as f:
        doc = json.load(f)
    stats = doc.get('stats', {})
    time = stats.get('time', {})
    nominal = doc.get('nominal') or {}
    bends = sum(1 for s in nominal.get('segments', []) if s.get('type') == 'arc')
    nodes = stats.get('route_nodes', 0)
    return {'status': doc.get('status'), 'message': doc.get('message', ''), 'length': nominal.get('length'),
            'bends': bends if nominal else None, 'cost': nominal.get('cost'), 'N_E': stats.get('heap_extractions'),
            'per_node': stats.get('heap_extractions', 0) / nodes if nodes else None,
            'routing': time.get('sweep', 0.0) + time.get('search', 0.0), 'proof': stats.get('proof', '')}


def cell(run, times):
    if run['status'] != 'solved' and run['status'] != 'no_route':
        return [run['status'], '', '', '', '', '']
    routing = statistics.median(times)
    if run['status'] == 'no_route':
        return ['no_route' + (' (%s)' % run['proof'] if run['proof'] else ''), '', '',
                '{:,}'.format(run['N_E']), '', '%.3f' % routing]
    return ['solved', '%.2f' % run['length'], str(run['bends']), '{:,}'.format(run['N_E']),
            '%.1f' % run['per_node'] if run['per_node'] is not None else '', '%.3f' % routing]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--before', default='/work/baseline/flexroute-before')
    parser.add_argument('--after', default=os.path.join(SOURCE, 'build', 'tools', 'flexroute'))
    parser.add_argument('--work', default=None, help='working folder (default: a fresh temporary one)')
    parser.add_argument('--repeat', type=int, default=1)
    parser.add_argument('--only', default='', help='regular expression on the case names')
    parser.add_argument('--time-limit', type=float, default=120.0)
    parser.add_argument('--after-only', action='store_true', help='run the after binary only')
    args = parser.parse_args()
    work = args.work or tempfile.mkdtemp(prefix='flexroute-router-suite-')
    binaries = [('after', args.after)] if args.after_only else [('before', args.before), ('after', args.after)]
    rows = []
    for name, scenario, extra in cases(work, args.after):
        if args.only and not re.search(args.only, name):
            continue
        runs = {label: [] for label, _ in binaries}
        for _ in range(args.repeat):
            for label, binary in binaries:
                runs[label].append(route(binary, scenario, extra, os.path.join(work, 'out', label, name),
                                         args.time_limit))
        row = [name]
        for label, _ in binaries:
            row += cell(runs[label][-1], [r.get('routing', math.nan) for r in runs[label]])
        rows.append(row)
        print(' | '.join(row), file=sys.stderr, flush=True)
    header = ['scene']
    for label, _ in binaries:
        header += [label + ': status', 'length [mm]', 'bends', 'N_E', 'N_E/node', 'routing [s]']
    print('| ' + ' | '.join(header) + ' |')
    print('|' + '---|' * len(header))
    for row in rows:
        print('| ' + ' | '.join(row) + ' |')


if __name__ == '__main__':
    main()
