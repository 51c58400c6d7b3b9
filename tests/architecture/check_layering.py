#!/usr/bin/python3
"""The house rules of docs/architecture.md, checked against the code and the CMake files.

1. Every room (a top-level folder with a CMakeLists.txt declaring flexroute_library(ROOM ...)) includes
   only flexroute headers of rooms its target links, directly or through PUBLIC dependencies.
2. The room dependency graph has no cycle.
3. docs/architecture.md's table "| room | links |" names exactly each room's direct flexroute links.
4. No public header includes FCL or Ipopt.
5. tools/ declares no library target (programs only).
Usage: check_layering.py SOURCE_DIR. Prints every breach; exit 1 if any."""
import os
import re
import sys

LIBRARY = re.compile(r"flexroute_library\(\s*(\w+)(.*?)\)\s*$", re.S | re.M)
DEPS = re.compile(r"(PUBLIC_DEPS|PRIVATE_DEPS)((?:\s+[^\s)]+)*)")
INCLUDE = re.compile(r'#\s*include\s*[<"]flexroute/([a-z]+)/')
FORBIDDEN_PUBLIC = re.compile(r'#\s*include\s*[<"](fcl/|coin/|Ip[A-Z]\w*\.hpp)')


def rooms_of(root):
    rooms = {}
    for entry in sorted(os.listdir(root)):
        cmake = os.path.join(root, entry, "CMakeLists.txt")
        if entry in ("tests", "tools", "examples", "build") or not os.path.isfile(cmake):
            continue
        text = open(cmake).read()
        match = LIBRARY.search(text)
        if not match:
            continue
        name, body = match.group(1), match.group(2)
        public, private = set(), set()
        for kind, deps in DEPS.findall(body):
            for dep in deps.split():
                if dep.startswith("flexroute::"):
                    (public if kind == "PUBLIC_DEPS" else private).add(dep.split("::")[1])
        rooms[name] = {"folder": entry, "public": public, "private": private}
    return rooms


def public_closure(rooms, room, seen=None):
    seen = set() if seen is None else seen
    for dep in rooms[room]["public"]:
        if dep not in seen:
            seen.add(dep)
            public_closure(rooms, dep, seen)
    return seen


def allowed(rooms, room):
    result = {room}
    for dep in rooms[room]["public"] | rooms[room]["private"]:
        result.add(dep)
        result |= public_closure(rooms, dep)
    return result


def find_cycle(rooms):
    state = {}

    def visit(room, path):
        state[room] = "open"
        for dep in sorted(rooms[room]["public"] | rooms[room]["private"]):
            if dep not in rooms:
                continue
            if state.get(dep) == "open":
                return path + [room, dep]
            if dep not in state:
                cycle = visit(dep, path + [room])
                if cycle:
                    return cycle
        state[room] = "done"
        return None

    for room in sorted(rooms):
        if room not in state:
            cycle = visit(room, [])
            if cycle:
                return cycle
    return None


def documented_links(root):
    table = {}
    for line in open(os.path.join(root, "docs", "architecture.md")):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 3 and cells[0].startswith("`") and cells[0].endswith("/`"):
            links = set(re.findall(r"`([a-z]+)`", cells[2]))
            table[cells[0].strip("`/")] = links
    return table


def main():
    root = sys.argv[1]
    rooms = rooms_of(root)
    breaches = []
    for room, info in sorted(rooms.items()):
        permitted = allowed(rooms, room)
        folder = os.path.join(root, info["folder"])
        for base, _, files in os.walk(folder):
            for name in files:
                if not name.endswith((".h", ".hpp", ".cpp")):
                    continue
                path = os.path.join(base, name)
                text = open(path, encoding="utf-8", errors="replace").read()
                for used in sorted(set(INCLUDE.findall(text))):
                    if used not in permitted:
                        breaches.append("%s includes flexroute/%s/ but %s does not link it"
                                        % (os.path.relpath(path, root), used, room))
                if "/include/" in path and FORBIDDEN_PUBLIC.search(text):
                    breaches.append("%s: a public header includes FCL or Ipopt" % os.path.relpath(path, root))
    cycle = find_cycle(rooms)
    if cycle:
        breaches.append("dependency cycle: " + " -> ".join(cycle))
    documented = documented_links(root)
    for room, info in sorted(rooms.items()):
        links = info["public"] | info["private"]
        if room not in documented:
            breaches.append("docs/architecture.md has no row for %s/" % room)
        elif documented[room] != links:
            breaches.append("docs/architecture.md says %s/ links %s; its CMakeLists.txt links %s"
                            % (room, sorted(documented[room]), sorted(links)))
    for room in sorted(set(documented) - set(rooms)):
        breaches.append("docs/architecture.md names %s/, which is not a room" % room)
    for base, _, files in os.walk(os.path.join(root, "tools")):
        for name in files:
            if name == "CMakeLists.txt" and re.search(r"\b(add_library|flexroute_library)\s*\(",
                                                      open(os.path.join(base, name)).read()):
                breaches.append("%s declares a library: tools/ holds programs only"
                                % os.path.relpath(os.path.join(base, name), root))
    for breach in breaches:
        print("BREACH", breach)
    print("%d rooms checked, %d breaches" % (len(rooms), len(breaches)))
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
