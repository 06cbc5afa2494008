"""Every shell command of README.md and docs/*.md, run as written, so that the
documentation cannot drift from the code.

The ```sh (and ```bash) blocks are split into commands: a trailing backslash
or an unfinished compound command (a `for ... done` over several lines)
continues onto the next line, a `# comment` at a line's end is dropped, and
lines that are only comments are skipped; output examples in the docs are
written as comment lines (`# springbok viewer: http://...`), so they go with
them. Each doc file gets its own scratch copy of the source tree's tracked
files (git ls-files, modification times kept), laid out as a clone looks after
the README's set-up commands: `build/` is a link to the built tree and
`viewer/node_modules` a link to the installed viewer packages. The copy is of
the working tree, so edited docs are checked before they are committed. The
file's commands run there in order, each in its own `bash -e -c`, so a file
written by one command (walk.h5) is there for the next; a command that only
sets shell variables (M="mpirun ...") sets them for the file's later commands.

Set-up commands (install, build) are never run: the build this test runs in
is theirs. Slow commands (long evolutions, benchmarks, the aarch64 cross test,
long renders) run only with SPRINGBOK_DOC_COMMANDS=all; others that cannot run
here (a Slurm cluster, a previous build, hours of evolution) are always
skipped. COMMANDS below says which and why. `springbok view` serves until
Ctrl-C: it passes when it prints its address and is still serving, and is
then stopped.

One line per command: PASS, FAIL (exit status and the last lines of its
stderr) or SKIP (why), with the doc file and line. Exits 1 when a command
fails, 77 (skipped) when the source tree is not a git checkout.

usage: doc_commands_test.py SOURCE_DIR BUILD_DIR SCRATCH_DIR [DOC.md ...]
  the slow set too:  SPRINGBOK_DOC_COMMANDS=all ctest --test-dir build -L docs
  (or run the script directly, naming doc files to run only those)
"""
import fcntl
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

SKIP_EXIT = 77
RUN_ALL = os.environ.get("SPRINGBOK_DOC_COMMANDS") == "all"
TIMEOUT_S = 150           # a command of the default set
SLOW_TIMEOUT_S = 1800     # a slow one (the aarch64 cross-build and its tests)
SERVE_TIMEOUT_S = 60      # for `springbok view` to print its address
STDERR_LINES = 6          # shown for a failure

# Exact commands never run: they install packages and build into build/,
# which is what made the build this test runs in. The demo ends in an
# evolution whose run.h5 and champion.toml later README commands use: with
# SPRINGBOK_DOC_COMMANDS=all that evolution (the last line of
# launch/demo.sh) runs in its place.
SETUP_COMMANDS = {
    "bash launch/demo.sh": (
        "set-up: installs and builds (this build); its evolution (~50 s) runs"
        " with SPRINGBOK_DOC_COMMANDS=all",
        "launch/local.sh 2 evolve --config launch/configs/default.toml"
        " --out run.h5 --champion-scene champion.toml"),
    "bash launch/test.sh": (
        "set-up: installs, builds and runs ctest, of which this test is part", None),
    "bash launch/build.sh": ("set-up: builds into build/ (this build)", None),
    "launch/install-deps.sh && launch/build.sh": (
        "set-up: installs and builds into build/ (this build)", None),
    "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release"
    " && cmake --build build -j2 --target springbok": (
        "set-up: builds into build/ (this build)", None),
}

# What does not run by default: the first pattern (a regular expression
# searched in the command) that matches decides. "slow" runs with
# SPRINGBOK_DOC_COMMANDS=all (over ~60 s on 2 cores, or needing the output
# of one that is); "skip" never runs here. Times are for a 2-core VM.
COMMANDS = [
    (r"^(\S+=\S+ )*(sbatch|squeue|scancel|scontrol) ", "skip",
     "a Slurm command: tests/slurm/ runs each on a one-node cluster of its own (ctest -L slurm)"),
    (r"^cd /scratch/", "skip", "a cluster user's run folder; tests/slurm/ submits from a scratch folder of its own"),
    (r"^module load ", "skip", "a site's module system"),
    (r"/opt/springbok/", "skip",
     "an install into a site's prefix; tests/slurm/install_case.sh installs into a temporary one and submits from it"),
    (r"OLD/springbok", "skip", "compares with a previous build in OLD/"),
    (r"^npm ci --prefix viewer$", "skip",
     "re-downloads the viewer's npm packages; viewer/install.sh above installs them"),
    (r"launch/learning_curves\.sh", "skip",
     "a learning-curve set: 15 evolutions of 2,000-10,000 evaluations (28 min to hours)"),
    (r"(^|\s)curves/", "skip", "reads curves/, written by the learning-curve sets"),
    (r"^launch/gallery\.sh", "slow", "renders and audits every champion of the gallery (~2 min)"),
    (r"launch/test_aarch64\.sh", "slow",
     "cross-builds the core for aarch64 and runs its tests under QEMU (minutes)"),
    (r"^build/springbok bench( --json)?\b", "slow", "a benchmark (~90 s; one target ~50 s)"),
    (r"^build/springbok_benchmarks", "slow", "Google Benchmark over every row (minutes)"),
    (r"bench/python_(batch|control_overhead)\.py", "slow", "the Python module against C++, in turn (~30 s each)"),
    (r"bench/dispatch_islands\.sh", "slow", "nine dispatch-bench runs a worker count (~1 min each)"),
    (r"^bench/morphology_grids\.sh", "slow", "64 evaluations of each encoding on six grids, up to 10 x 10 x 10 (~1 min)"),
    (r"\bbench\.json\b", "slow", "reads bench.json of `build/springbok bench --json`"),
    (r"study --threads 2 --out accuracy", "slow",
     "the whole accuracy study (~40 s; 3.5 min on a loaded machine)"),
    (r"evolve --config launch/configs/default\.toml --seed 7 --generations 50", "slow",
     "50 generations of the default task (~100 s)"),
    (r"^build/springbok evolve --resume run\.h5 --generations 80", "slow",
     "goes on from the 50-generation run above (~40 s)"),
    (r"^build/springbok inspect run\.h5$", "slow", "reads run.h5 of the demo's evolution"),
    (r"^build/springbok replay run\.h5$", "slow", "replays the champion of the demo's evolution"),
    (r"^build/springbok report run\.h5 --out report$", "slow",
     "charts of the demo's evolution and its champion's video (~60 s)"),
    (r"^launch/local\.sh 2 evolve --resume run\.h5", "slow",
     "goes on from run.h5 of the demo's evolution (~40 s)"),
    (r"simulate champion\.toml", "slow", "simulates champion.toml of the demo's evolution"),
    (r"--max-evaluations 3000 ", "slow", "a run of 3,000 evaluations with the robust fitness (~80 s)"),
    (r"^build/springbok audit champion\.toml$", "slow", "audits the champion of the 3,000-evaluation run above"),
    (r"render walk\.h5 --out walk\.(gif|mp4)$", "slow", "renders 301 frames at 1280x720 (~90 s)"),
    (r"--out impact\.mp4", "slow", "renders 121 frames at 1280x720 (~55 s)"),
    (r"^ctest --test-dir build -L viewer\b", "slow",
     "the viewer's ctest tests again (~45 s; they run in this ctest anyway)"),
]

# Tools outside the project's set-up that some commands use: without them the
# command is skipped, not failed.
OPTIONAL_TOOLS = {
    "pvpython": "ParaView is optional (Debian paraview)",
    "jq": "needs jq (Debian jq)",
    "valgrind": "needs valgrind (Debian valgrind)",
}

# Why valgrind cannot run springbok's binaries on this machine ("" when it
# can), found once by main(): Valgrind 3.19 stops with SIGILL on RDTSCP, which
# libhwy runs as it loads, where the CPU does not report the instruction (a
# virtual machine may hide it).
VALGRIND_BLOCKER = ""


def valgrind_blocker(build):
    if shutil.which("valgrind") is None:
        return ""
    probe = subprocess.run(["valgrind", "--tool=none", str(build / "springbok"), "--version"],
                           capture_output=True, text=True)
    if probe.returncode != 0 and "Unrecognised instruction" in probe.stderr:
        return ("valgrind cannot run springbok on this CPU: it stops on an instruction "
                "libhwy runs as it loads (RDTSCP, which the CPU does not report)")
    return ""


# commands that serve until Ctrl-C, and the address they print once serving
SERVE_PATTERN = re.compile(r"\bspringbok view\b")
ADDRESS_PATTERN = re.compile(r"http://127\.0\.0\.1:\d+/")
FENCE_PATTERN = re.compile(r"^```\s*(\S*)")
SHELL_LANGUAGES = ("sh", "bash")
ASSIGNMENT_PATTERN = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*=")


class Command:
    def __init__(self, doc, line, text):
        self.doc, self.line, self.text = doc, line, text

    def where(self):
        return f"{self.doc}:{self.line}"

    def one_line(self):
        """The command on one line, as it is matched and reported: a line
        break inside a compound command becomes `; ` where bash reads it so."""
        lines = [" ".join(l.split()) for l in self.text.replace("\\\n", " ").splitlines()]
        joined = lines[0]
        for line in lines[1:]:
            ends_open = re.search(r"(\bdo|\bthen|\belse|[;|&{(])$", joined)
            joined += (" " if ends_open else "; ") + line
        return joined


# --- extraction -------------------------------------------------------------

def strip_comment(line):
    """The line without a `# comment`: a # that starts a word outside quotes."""
    quote, i = None, 0
    while i < len(line):
        ch = line[i]
        if ch == "\\" and quote != "'":
            i += 2                                # an escaped character
            continue
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1].isspace()):
            return line[:i].rstrip()
        i += 1
    return line.rstrip()


def is_complete(text):
    """Whether bash parses the text as whole commands (a `for` has its `done`)."""
    check = subprocess.run(["bash", "-n", "-c", text], capture_output=True, text=True)
    return "unexpected end of file" not in check.stderr


def shell_blocks(path):
    """(first line number, lines) of each ```sh or ```bash block of a file."""
    blocks, inside, ours, start, lines = [], False, False, 0, []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        fence = FENCE_PATTERN.match(line)
        if fence and not inside:
            inside, ours = True, fence.group(1) in SHELL_LANGUAGES
            start, lines = number + 1, []
        elif fence:
            if ours:
                blocks.append((start, lines))
            inside = False
        elif inside and ours:
            lines.append(line)
    return blocks


def block_commands(doc, start, lines):
    """The commands of one block, each with the line it starts on."""
    commands, pending, first = [], [], 0
    for offset, raw in enumerate(lines):
        line = strip_comment(raw)
        if not line.strip() and not pending:
            continue
        if not pending:
            first = start + offset
        pending.append(line)                      # bash joins backslash-newline itself
        text = "\n".join(pending)
        if not line.endswith("\\") and is_complete(text):
            commands.append(Command(doc, first, text.strip()))
            pending = []
    if pending:                                   # unfinished: let bash say why
        commands.append(Command(doc, first, "\n".join(pending).strip()))
    return commands


def doc_commands(source, doc):
    commands = []
    for start, lines in shell_blocks(source / doc):
        commands.extend(block_commands(doc, start, lines))
    return commands


def doc_files(source, wanted):
    docs = ["README.md"] + sorted(f"docs/{p.name}" for p in (source / "docs").glob("*.md"))
    return [d for d in docs if not wanted or d in wanted]


# --- the scratch copy -------------------------------------------------------

def tracked_files(source):
    listing = subprocess.run(["git", "-C", str(source), "ls-files", "-z"],
                             capture_output=True, text=True)
    if listing.returncode != 0:
        return None
    return [name for name in listing.stdout.split("\0") if name]


def make_working_copy(source, build, files, target):
    """The tracked files as a clone after set-up sees them. Modification times
    are kept so that viewer/install.sh finds node_modules newer than its lock
    file, as after the set-up, and does not reinstall through the link."""
    if target.exists():
        shutil.rmtree(target)
    for name in files:
        origin = source / name
        if not origin.exists() and not origin.is_symlink():
            continue                              # deleted in the working tree
        (target / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(origin, target / name, follow_symlinks=False)
    (target / "build").symlink_to(build)
    modules = source / "viewer" / "node_modules"
    if modules.is_dir():
        (target / "viewer" / "node_modules").symlink_to(modules)


# --- running ----------------------------------------------------------------

def classify(command):
    """(kind, reason, stand-in): kind is run, setup, slow or skip."""
    text = command.one_line()
    if text in SETUP_COMMANDS:
        reason, stand_in = SETUP_COMMANDS[text]
        return "setup", reason, stand_in
    for pattern, kind, reason in COMMANDS:
        if re.search(pattern, text):
            return kind, reason, None
    tool = text.split()[0]
    if tool in OPTIONAL_TOOLS and shutil.which(tool) is None:
        return "skip", OPTIONAL_TOOLS[tool], None
    if tool == "valgrind" and VALGRIND_BLOCKER:
        return "skip", VALGRIND_BLOCKER, None
    return "run", "", None


def stop_group(process):
    """Ends a command we started and everything it started (mpirun's ranks,
    the viewer's node): SIGINT as Ctrl-C would, then SIGKILL for whatever of
    its process group is left."""
    for sig in (signal.SIGINT, signal.SIGKILL):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            break
        try:
            process.wait(5)
        except subprocess.TimeoutExpired:
            pass
    process.wait()


def start(script, cwd, logs):
    """Starts a command in a session of its own, so that it can be stopped
    with all it starts; its stderr goes to a log."""
    with open(logs.stderr, "w") as stderr:
        return subprocess.Popen(["bash", "-e", "-c", script], cwd=cwd,
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=stderr, start_new_session=True, text=True)


def run_to_end(script, cwd, logs, timeout):
    """The exit status, or None when it timed out."""
    process = start(script, cwd, logs)
    try:
        out, _ = process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        stop_group(process)
        logs.stdout.write_text("")
        return None
    logs.stdout.write_text(out)
    return process.returncode


def run_serving(script, cwd, logs, timeout):
    """None when it printed its address and is still serving, else its exit
    status (-1: it printed no address in time)."""
    process = start(script, cwd, logs)
    served = threading.Event()

    def watch():
        with open(logs.stdout, "w") as out:
            for line in process.stdout:
                out.write(line)
                if ADDRESS_PATTERN.search(line):
                    served.set()
    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    deadline = time.monotonic() + timeout
    while not served.is_set() and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
    time.sleep(1)                                 # still serving a moment later?
    serving = served.is_set() and process.poll() is None
    status = process.poll()
    stop_group(process)
    watcher.join(5)                               # its log complete before it is read
    return None if serving else (-1 if status is None else status)


class Logs:
    """Where a command's output goes: LOG_DIR/DOC-LINE.stdout and .stderr."""
    def __init__(self, directory, command):
        stem = f"{command.doc.replace('/', '_')}-{command.line}"
        self.stdout, self.stderr = directory / f"{stem}.stdout", directory / f"{stem}.stderr"

    def last_lines(self):
        """The end of stderr, or of stdout when stderr is empty."""
        for path in (self.stderr, self.stdout):
            lines = [l for l in path.read_text(errors="replace").splitlines() if l.strip()]
            if lines:
                return lines[-STDERR_LINES:]
        return []


def report(status, command, note):
    print(f"{status:4} {command.where():24} {command.one_line()}  ({note})", flush=True)


def run_command(command, script, cwd, log_dir, slow, note=""):
    """Runs one command and reports it; True when it passed."""
    logs = Logs(log_dir, command)
    began = time.monotonic()
    if SERVE_PATTERN.search(command.text):
        status = run_serving(script, cwd, logs, SERVE_TIMEOUT_S + (SLOW_TIMEOUT_S if slow else 0))
        passed, why = status is None, f"exit {status}, not serving"
    else:
        status = run_to_end(script, cwd, logs, SLOW_TIMEOUT_S if slow else TIMEOUT_S)
        passed = status == 0
        why = "timed out" if status is None else f"exit {status}"
    seconds = f"{time.monotonic() - began:.1f} s" + note
    if passed:
        report("PASS", command, seconds)
        return True
    report("FAIL", command, f"{why} after {seconds}; output in {logs.stderr.parent}")
    for line in logs.last_lines():
        print(f"       | {line}", flush=True)
    return False


def run_doc(doc, commands, cwd, log_dir):
    """Runs a doc file's commands in order; counts of PASS, FAIL and SKIP."""
    counts = {"PASS": 0, "FAIL": 0, "SKIP": 0}
    variables, seen = [], {}
    for command in commands:
        kind, reason, stand_in = classify(command)
        note = ""
        if kind == "setup" and stand_in and RUN_ALL:
            note = f"; in place of `{command.one_line()}`, its evolution"
            command, kind = Command(command.doc, command.line, stand_in), "slow"
        if kind in ("setup", "skip") or (kind == "slow" and not RUN_ALL):
            slow = "; runs with SPRINGBOK_DOC_COMMANDS=all" if kind == "slow" else ""
            report("SKIP", command, reason + slow)
            counts["SKIP"] += 1
            continue
        text = command.one_line()
        if text in seen:
            report("SKIP", command, f"the same command as line {seen[text]}")
            counts["SKIP"] += 1
            continue
        seen[text] = command.line
        script = "\n".join(variables + [command.text])
        passed = run_command(command, script, cwd, log_dir, kind == "slow", note)
        counts["PASS" if passed else "FAIL"] += 1
        if passed and is_assignment(command.text):
            variables.append(command.text)
    return counts


def is_assignment(text):
    """Whether a command only sets shell variables (M="mpirun ...")."""
    try:
        words = shlex.split(text)
    except ValueError:
        return False
    return bool(words) and all(ASSIGNMENT_PATTERN.match(w) for w in words)


def hold_scratch(scratch):
    """Waits for any other run in the same scratch folder (another ctest of
    this build) to finish: two would delete each other's working copies."""
    lock = open(scratch / "lock", "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        print(f"waiting for another run in {scratch} to finish", flush=True)
        fcntl.flock(lock, fcntl.LOCK_EX)
    return lock


def run_docs(source, build, scratch, docs):
    """Runs every doc file's commands in a fresh working copy of its own;
    the counts of PASS, FAIL and SKIP over them all."""
    files = tracked_files(source)
    logs = scratch / "logs"
    if logs.exists():
        shutil.rmtree(logs)
    logs.mkdir(parents=True)
    totals = {"PASS": 0, "FAIL": 0, "SKIP": 0}
    for doc in docs:
        commands = doc_commands(source, doc)
        if not commands:
            continue
        cwd = scratch / doc.replace("/", "_").removesuffix(".md")
        make_working_copy(source, build, files, cwd)
        print(f"== {doc} ({len(commands)} commands, in {cwd})", flush=True)
        for key, count in run_doc(doc, commands, cwd, logs).items():
            totals[key] += count
    return totals


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    source, build, scratch = (Path(a).resolve() for a in argv[1:4])
    if tracked_files(source) is None:
        print(f"{source} is not a git checkout: no tracked files to copy", file=sys.stderr)
        return SKIP_EXIT
    scratch.mkdir(parents=True, exist_ok=True)
    lock = hold_scratch(scratch)                  # held until the process ends
    global VALGRIND_BLOCKER
    VALGRIND_BLOCKER = valgrind_blocker(build)
    print("doc commands: " + ("all" if RUN_ALL else
          "the default set (SPRINGBOK_DOC_COMMANDS=all adds the slow ones)"), flush=True)
    began = time.monotonic()
    totals = run_docs(source, build, scratch, doc_files(source, set(argv[4:])))
    print(f"{totals['PASS']} passed, {totals['FAIL']} failed, {totals['SKIP']} skipped"
          f" in {time.monotonic() - began:.0f} s", flush=True)
    lock.close()
    return 1 if totals["FAIL"] else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
