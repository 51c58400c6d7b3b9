#!/usr/bin/env python3
"""Writes the bad-input cases that cannot be committed (FIFOs, symbolic-link loops, sparse
multi-GiB files, 4 MiB scenarios) into DIR: DIR/<case>.yaml and what they reference.
usage: generate.py DIR    (the cases are listed in generated.tsv beside this script)"""
import os, random, shutil, struct, sys

HEAD = """format: flexroute-scenario/1
name: bad
bounds: {min: [-50, -50, -50], max: [250, 50, 50]}
component: {radius: 2, min_bend_radius: 10, min_straight_length: 4}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [200, 0, 0], direction: [1, 0, 0]}
routing: {grid_spacing: 10, direction_resolution: 1, time_limit: 4}
obstacles:
"""

def scenario(out, name, mesh):
    with open(os.path.join(out, name + ".yaml"), "w") as f:
        f.write(HEAD + "  - mesh: {file: %s, translation: [100, 30, 0]}\n" % mesh)

def sparse(path, size, start=b""):
    with open(path, "wb") as f:
        f.write(start)
        f.truncate(size)

def main():
    out = sys.argv[1]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.join(out, "parts"))
    os.mkfifo(os.path.join(out, "fifo"))
    tri = struct.pack("<9f", 0, 0, 0, 10, 0, 0, 0, 10, 0)
    # A glTF whose buffer is a FIFO two folders up (inside the scenario's tree: the FIFO check must hold).
    with open(os.path.join(out, "parts", "fifo.gltf"), "w") as f:
        f.write('{"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}], '
                '"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], '
                '"buffers": [{"byteLength": 36, "uri": "../fifo"}], "bufferViews": [{"buffer": 0, "byteLength": 36}], '
                '"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]}')
    scenario(out, "mesh-gltf-buffer-fifo", "parts/fifo.gltf")
    # An OBJ whose material library is a FIFO: never opened, so the mesh loads and routes.
    with open(os.path.join(out, "parts", "mtllib-fifo.obj"), "w") as f:
        f.write("mtllib ../fifo\nv 0 0 0\nv 10 0 0\nv 0 10 0\nf 1 2 3\n")
    scenario(out, "mesh-obj-mtllib-fifo", "parts/mtllib-fifo.obj")
    os.symlink("loop-b.stl", os.path.join(out, "loop-a.stl"))
    os.symlink("loop-a.stl", os.path.join(out, "loop-b.stl"))
    scenario(out, "mesh-symlink-loop", "loop-a.stl")
    three = 3 << 30
    sparse(os.path.join(out, "sparse.stl"), three, b"solid big\n")
    scenario(out, "mesh-sparse-3gib-stl", "sparse.stl")
    sparse(os.path.join(out, "sparse.off"), three, b"OFF\n100000000 1 0\n")
    scenario(out, "mesh-sparse-3gib-off", "sparse.off")
    sparse(os.path.join(out, "sparse.ply"), three, b"ply\nformat ascii 1.0\nelement vertex 100000000\nproperty float x\n")
    scenario(out, "mesh-sparse-3gib-ply", "sparse.ply")
    sparse(os.path.join(out, "sparse.gltf"), three, b'{"asset": {"version": "2.0"}, "extras": "')
    scenario(out, "mesh-sparse-3gib-gltf", "sparse.gltf")
    # Within the 4 MiB cap, text that is almost all YAML values: 4 M nulls (`,` in a flow list), 2 M
    # numbers, and nested lists each short but together as many (issue 20: 1.9 GB and 39 s before).
    room = (4 << 20) - len(HEAD) - 1024
    with open(os.path.join(out, "flow-list-commas-4mib.yaml"), "w") as f:
        f.write(HEAD.replace("obstacles:\n", "extensions: {junk: [" + "," * room + "]}\n"))
    with open(os.path.join(out, "flow-list-numbers-4mib.yaml"), "w") as f:
        f.write(HEAD.replace("obstacles:\n", "extensions: {junk: [" + "0," * (room // 2) + "]}\n"))
    with open(os.path.join(out, "nested-lists-4mib.yaml"), "w") as f:
        f.write(HEAD.replace("obstacles:\n", "extensions: {junk: [" + "[,,,,,,,,,,,,,,,,,,,,]," * (room // 23) + "]}\n"))

if __name__ == "__main__":
    main()
