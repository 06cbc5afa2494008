#!/usr/bin/python3
"""The source tree's rooms (its top-level folders of C++) and the rules between them.

    rooms.py SOURCE_DIR           checks the rules; prints each broken one and exits 1
    rooms.py SOURCE_DIR --graph   prints which rooms each room includes, as a markdown table

The rules are read off two things a build cannot hide: each file's
#include "room/..." lines, and each library's target_link_libraries line (its
springbok_* libraries, followed to the end). tests/ and the build folders are
not rooms: a test may reach anything.
"""
import re
import sys
from pathlib import Path

NOT_ROOMS = {"tests", "docs", "launch", "scenes", "viewer"}
SOURCE_SUFFIXES = {".cpp", ".hpp", ".h", ".in", ".inl"}

# libraries a library must never reach, however indirectly, and why
NEVER_LINKED = {
    "springbok_worker": {"springbok_evolution", "springbok_master", "springbok_run"},   # a worker decodes and scores
    "springbok_proto": {"springbok_evolution", "springbok_master", "springbok_run"},    # plain wire types
    "springbok_body": {"springbok_evolution"},                                          # the GA uses bodies, not the reverse
    "springbok_run_files": {"springbok_master", "springbok_worker", "springbok_mpi"},   # reads runs, never runs one
}
# rooms a room may include; a room not listed here may include any room (cycles are checked apart)
MAY_INCLUDE = {
    "core": set(),
    "mpi": set(),
    "body": {"core"},
    "proto": {"core", "body"},        # the body's value types (genomes, fitness) are what crosses the wire
    "worker": {"core", "body", "proto", "mpi"},
    "study": {"core", "body"},
    "evolution": {"core", "body", "proto"},
    "run": {"core", "body", "evolution", "proto", "mpi", "master", "worker", "io"},   # never cli: it parses, the run runs
    "python": {"core", "body", "evolution", "proto", "io", "run"},   # the engine, genomes and run files; no MPI
}
MPI_ROOM = "mpi"

INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*([<"])([^>"]+)[>"]', re.M)
MPI_NAME = re.compile(r"\bMPI_[A-Za-z_]+")
COMMENT_OR_STRING = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"', re.S)


def rooms_of(root):
    rooms = []
    for d in sorted(p for p in root.iterdir() if p.is_dir()):
        if d.name in NOT_ROOMS or d.name.startswith((".", "build")):
            continue
        if any(f.suffix in SOURCE_SUFFIXES for f in d.rglob("*")):
            rooms.append(d.name)
    return rooms


def sources(root, room):
    return sorted(f for f in (root / room).rglob("*") if f.suffix in SOURCE_SUFFIXES and f.is_file())


def include_edges(root, rooms):
    """{room: {included room: [(file, line), ...]}} and {room: [(file, line)]} of <mpi.h>"""
    edges = {r: {} for r in rooms}
    mpi_headers = {r: [] for r in rooms}
    for room in rooms:
        for f in sources(root, room):
            text = f.read_text(errors="replace")
            for m in INCLUDE.finditer(text):
                line = text.count("\n", 0, m.start()) + 1
                where = f"{f.relative_to(root)}:{line}"
                bracket, path = m.group(1), m.group(2)
                if bracket == "<" and path == "mpi.h":
                    mpi_headers[room].append(where)
                first = path.split("/", 1)[0]
                if bracket == '"' and "/" in path and first in rooms and first != room:
                    edges[room].setdefault(first, []).append(where)
    return edges, mpi_headers


def mpi_names(root, rooms):
    """MPI_ names in code (not in comments or strings) outside the MPI room"""
    found = []
    for room in rooms:
        if room == MPI_ROOM:
            continue
        for f in sources(root, room):
            code = COMMENT_OR_STRING.sub(lambda m: "\n" * m.group(0).count("\n"), f.read_text(errors="replace"))
            for m in MPI_NAME.finditer(code):
                found.append(f"{f.relative_to(root)}:{code.count(chr(10), 0, m.start()) + 1}: {m.group(0)}")
    return found


def link_lines(root, rooms):
    """{springbok library: springbok libraries it links}"""
    links = {}
    for room in rooms:
        cmake = root / room / "CMakeLists.txt"
        if not cmake.exists():
            continue
        text = re.sub(r"#[^\n]*", "", cmake.read_text())
        for m in re.finditer(r"target_link_libraries\(\s*(\w+)([^)]*)\)", text):
            links.setdefault(m.group(1), set()).update(re.findall(r"\bspringbok_\w+", m.group(2)))
    return links


def linked(links, target):
    seen, todo = set(), [target]
    while todo:
        for dep in links.get(todo.pop(), ()):
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return seen


def cycle(edges):
    """one include cycle between rooms, as a list of rooms, or None"""
    state = {}

    def visit(room, path):
        state[room] = "open"
        for other in sorted(edges.get(room, {})):
            if state.get(other) == "open":
                return path[path.index(other):] + [other]
            if other not in state:
                found = visit(other, path + [other])
                if found:
                    return found
        state[room] = "done"
        return None

    for room in sorted(edges):
        if room not in state:
            found = visit(room, [room])
            if found:
                return found
    return None


def check(root):
    rooms = rooms_of(root)
    edges, mpi_headers = include_edges(root, rooms)
    broken = []
    for room, allowed in MAY_INCLUDE.items():
        for other, where in sorted(edges.get(room, {}).items()):
            if other not in allowed:
                broken.append(f"{room}/ includes {other}/ ({', '.join(where[:3])}); it may include only "
                              f"{', '.join(sorted(allowed)) or 'itself'}")
    for room, where in mpi_headers.items():
        if room != MPI_ROOM and where:
            broken.append(f"{room}/ includes <mpi.h> ({', '.join(where[:3])}): only {MPI_ROOM}/ may")
    for where in mpi_names(root, rooms):
        broken.append(f"{where}: an MPI name outside {MPI_ROOM}/")
    links = link_lines(root, rooms)
    for target, never in NEVER_LINKED.items():
        if target not in links:
            broken.append(f"no target_link_libraries line for {target}: the rule on what it links checks nothing")
        for bad in sorted(linked(links, target) & never):
            broken.append(f"{target} links {bad} (through its target_link_libraries lines)")
    if (loop := cycle(edges)):
        broken.append("rooms include each other in a cycle: " + " -> ".join(loop))
    for line in broken:
        print("room rule broken:", line)
    if not broken:
        print(f"room rules hold over {len(rooms)} rooms: {', '.join(rooms)}")
    return 1 if broken else 0


def graph(root):
    rooms = rooms_of(root)
    edges, _ = include_edges(root, rooms)
    print("| room | includes (files' #include lines into each room) |")
    print("|---|---|")
    for room in rooms:
        into = ", ".join(f"{other} ({len(where)})" for other, where in
                         sorted(edges[room].items(), key=lambda kv: (-len(kv[1]), kv[0])))
        print(f"| {room}/ | {into or '—'} |")
    return 0


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3 and sys.argv[2] != "--graph"):
        sys.exit(__doc__)
    root = Path(sys.argv[1]).resolve()
    sys.exit(graph(root) if len(sys.argv) == 3 else check(root))
