"""Replaces the one occurrence of ORIGINAL in FILE with REPLACEMENT.

Fails, naming the lines, when ORIGINAL occurs more or less than once: a
mutant must say exactly which operator it breaks.

usage: apply_mutant.py FILE ORIGINAL REPLACEMENT [--check]
  --check  only checks that ORIGINAL occurs exactly once
"""
import sys


def main(argv):
    path, original, replacement = argv[1:4]
    check_only = "--check" in argv[4:]
    with open(path, encoding="utf-8") as f:
        text = f.read()
    count = text.count(original)
    if count != 1:
        lines = [str(n) for n, line in enumerate(text.splitlines(), 1) if original in line]
        where = f" (lines {', '.join(lines)})" if lines else ""
        print(f"{path}: `{original}` occurs {count} times{where}, not once", file=sys.stderr)
        return 1
    if not check_only:
        with open(path, "w", encoding="utf-8") as f:
            f.write(text.replace(original, replacement))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
