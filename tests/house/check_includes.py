#!/usr/bin/python3
"""Every library of lib/ includes only its own headers and those of the libraries it declares.

A library's `DEPS graceloop::X` in lib/NAME/CMakeLists.txt is what gives it X's include folder;
a header reached through another library's public link compiles today but breaks when that link
changes. This check fails for each `#include "X/..."` in lib/NAME/ and its subfolders (lib/dynamics/forces/)
whose X (another domain of lib/) is not among NAME's direct DEPS, naming the file and line.
Usage: check_includes.py SOURCE_DIR
"""
import pathlib
import re
import sys


def main(src):
    lib = pathlib.Path(src) / "lib"
    domains = {p.parent.name for p in lib.glob("*/CMakeLists.txt")}
    problems = []
    for name in sorted(domains):
        declared = set(re.findall(r"graceloop::([a-z_]+)", (lib / name / "CMakeLists.txt").read_text()))
        for f in sorted((lib / name).rglob("*.[ch]pp")):
            for no, line in enumerate(f.read_text().splitlines(), 1):
                m = re.match(r'\s*#\s*include\s+"([a-z_]+)/', line)
                if m and m.group(1) in domains and m.group(1) != name and m.group(1) not in declared:
                    problems.append(f"{f.relative_to(src)}:{no}: includes {m.group(1)}/ but lib/{name}/CMakeLists.txt "
                                    f"does not declare graceloop::{m.group(1)} (declared: {', '.join(sorted(declared)) or 'none'})")
    for p in problems:
        print(p)
    print(f"{len(domains)} libraries checked: " + ("every include declared" if not problems else f"{len(problems)} undeclared"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
