"""The catalogue of bad input in docs/RELIABILITY.md, run row by row, so that
what it says a user reads is what the build prints.

A row of its tables whose second cell is a command in backticks is run with
bash in a scratch folder, `springbok` on PATH being this build's binary and
$FIXTURES the folder tests/docs/bad_inputs/ of the source tree; the third cell
is the exit status it must end with, the fourth, in backticks, text its
stdout and stderr must hold, as written (`...` stands for any text). Rows
whose command cell is not in backticks (checked by a named test instead) are
left to that test.

usage: reliability_test.py SOURCE_DIR BUILD_DIR SCRATCH_DIR
"""
import os
import re
import shutil
import subprocess
import sys

ROW = re.compile(r"^\|([^|]*)\|\s*`([^`]+)`\s*\|\s*(\d+)\s*\|\s*`([^`]+)`\s*\|")


def rows(doc):
    with open(doc, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            match = ROW.match(line)
            if match:
                # a table cell writes a pipe as \|
                command = match.group(2).replace("\\|", "|")
                yield number, match.group(1).strip(), command, int(match.group(3)), match.group(4)


def holds(output, expected):
    """`expected` in `output`, `...` standing for any text."""
    pattern = ".*?".join(re.escape(part) for part in expected.split("..."))
    return re.search(pattern, output, re.DOTALL) is not None


def main(argv):
    source, build, scratch = argv[1:4]
    shutil.rmtree(scratch, ignore_errors=True)
    bin_dir = os.path.join(scratch, "bin")
    os.makedirs(bin_dir)
    os.symlink(os.path.join(build, "springbok"), os.path.join(bin_dir, "springbok"))
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ["PATH"],
               FIXTURES=os.path.join(source, "tests", "docs", "bad_inputs"), SOURCE_DIR=source)
    failed = checked = 0
    for number, what, command, status, expected in rows(os.path.join(source, "docs", "RELIABILITY.md")):
        folder = os.path.join(scratch, f"row{number}")
        os.makedirs(folder)
        run = subprocess.run(["bash", "-c", command], cwd=folder, env=env, capture_output=True, text=True,
                             timeout=600)
        output = run.stdout + run.stderr
        checked += 1
        if run.returncode == status and holds(output, expected):
            print(f"PASS RELIABILITY.md:{number} {what}")
            continue
        failed += 1
        print(f"FAIL RELIABILITY.md:{number} {what}: `{command}` exited {run.returncode} (not {status})"
              f" or did not print `{expected}`; it printed:\n{output}")
    print(f"{checked - failed} of {checked} rows hold")
    return 1 if failed or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
