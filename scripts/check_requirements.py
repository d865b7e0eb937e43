"""Checks every exact pin `name==version` of a requirements file against the running Python.

Prints one line (how many pins hold, or which do not) and exits 1 when any pin is missing or
has another version. Used by `scripts/setup` and its `--check` mode.
"""

import re
import sys
from importlib import metadata


def pins(path):
    for line in open(path, encoding="utf-8"):
        line = line.split("#", 1)[0].strip()
        if line:
            name, _, version = line.partition("==")
            yield name.strip(), version.strip()


def canonical(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def main(path):
    installed = {canonical(d.metadata["Name"]): d.version for d in metadata.distributions()}
    wrong = []
    total = 0
    for name, version in pins(path):
        total += 1
        have = installed.get(canonical(name))
        if have != version:
            wrong.append(f"{name}=={version} (have {have or 'none'})")
    if wrong:
        print(f"{len(wrong)} of {total} pins do not hold: " + ", ".join(wrong))
        return 1
    print(f"all {total} pins hold")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "requirements.txt"))
