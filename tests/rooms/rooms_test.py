#!/usr/bin/python3
"""rooms.py on this source tree (the rules hold), then on copies of it with one
rule broken each (each is caught, by name). Usage: rooms_test.py SOURCE_DIR"""
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

root = Path(sys.argv[1]).resolve()
rooms_py = Path(__file__).with_name("rooms.py")


def run(tree):
    done = subprocess.run([sys.executable, str(rooms_py), str(tree)], capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


def copy_of_sources(scratch):
    # the rooms' C++ and CMake files only: what the rules read
    keep = shutil.ignore_patterns("build*", ".git", "node_modules", "__pycache__", "*.py", "*.md", "*.json",
                                  "*.toml", "*.h5", "*.js", "*.html", "*.png")
    tree = Path(scratch) / "tree"
    tree.mkdir()
    for d in root.iterdir():
        if d.is_dir() and not d.name.startswith((".", "build")) and d.name != "tests":
            shutil.copytree(d, tree / d.name, ignore=keep)
    return tree


def append(path, text):
    with open(path, "a") as f:
        f.write(text)


# (what is broken, how, what the check must say)
BREAKS = [
    ("a worker includes the GA", lambda t: append(t / "worker/worker.cpp", '\n#include "evolution/config.hpp"\n'),
     "worker/ includes evolution/"),
    ("proto includes the GA", lambda t: append(t / "proto/codec.hpp", '\n#include "evolution/individual.hpp"\n'),
     "proto/ includes evolution/"),
    ("core includes another room", lambda t: append(t / "core/model.hpp", '\n#include "body/genome.hpp"\n'),
     "core/ includes body/"),
    ("cli includes <mpi.h>", lambda t: append(t / "cli/main.cpp", "\n#include <mpi.h>\n"),
     "cli/ includes <mpi.h>"),
    ("cli names an MPI type", lambda t: append(t / "cli/main.cpp", "\nstatic int world() { return MPI_COMM_WORLD; }\n"),
     "MPI_COMM_WORLD: an MPI name outside mpi/"),
    ("the worker links the GA", lambda t: append(t / "worker/CMakeLists.txt",
                                                 "\ntarget_link_libraries(springbok_worker PUBLIC springbok_io)\n"),
     "springbok_worker links springbok_evolution"),
    ("two rooms include each other", lambda t: append(t / "io/run_file.hpp", '\n#include "run/console_log.hpp"\n'),
     "rooms include each other in a cycle"),
]

failures = []
code, out = run(root)
if code != 0:
    failures.append(f"the rules do not hold on {root}:\n{out}")
with tempfile.TemporaryDirectory() as scratch:
    pristine = copy_of_sources(scratch)
    code, out = run(pristine)
    if code != 0:
        failures.append(f"the copy of the sources does not pass as the tree does:\n{out}")
    for i, (what, damage, said) in enumerate(BREAKS):
        tree = Path(scratch) / f"broken{i}"
        shutil.copytree(pristine, tree)
        damage(tree)
        code, out = run(tree)
        if code != 1 or said not in out:
            failures.append(f"{what}: expected exit 1 saying {said!r}, got exit {code}:\n{out}")
        else:
            print(f"caught: {what}")

for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
