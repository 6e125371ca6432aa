#!/usr/bin/python3
"""No HDF5 path or attribute name of a graceloop file spelled as a literal outside its declaration.

Every dataset and attribute of a file graceloop writes is declared once in lib/io/layout.hpp
(C++: layout::gfr::solution_x, ...; Python: tools/layout.json through tools/graceloop_layout.py).
A literal "/sgrs/total_asd" in a writer or a reader is a second declaration that a rename does
not reach. This check fails for each such literal, naming file:line:

- a path literal: a string literal that looks like an absolute HDF5 path, "/name" or
  "/group/name" (letters, digits, `_` and `{placeholder}` segments, possibly ending in `/` to be
  concatenated);
- an attribute-name literal: in C++, a name-like literal ("complete") on a line that calls
  attribute(), has_attribute(), attribute_number() or set_string_attribute(); in Python, a
  name-like literal used as `X.attrs["name"]`, `X.attrs.get("name")` or `"name" in X.attrs`,
  or so on a name the same file binds to attributes (`a = f.attrs`, then `a.get("name")`).

Scanned: lib/ and apps/ (*.cpp, *.hpp), the Python of tools/ (*.py and the scripts with a python
shebang; *.py in its folders too, e.g. the package tools/graceloop_report/) and tests/ (*.py). Not scanned, and why:
- lib/io/layout.hpp and lib/io/layout.cpp: the declarations themselves;
- tests/house/: this check (its docstring names examples) and the other house checks;
- tests/faults/h5edit.py: a tool that damages a file at the path its caller gives; the shell
  scripts of tests/faults name the damaged paths on purpose and are not scanned (no *.py);
- C++ tests (tests/**/*.cpp): they check files against the declarations and build damaged
  inputs by hand on purpose.
Literals that are not HDF5 paths are left alone: file-system paths under /proc, /dev, /tmp,
/usr, /etc, /bin, /sys, /opt and /var, and anything with a `.`, `-` or `:` in it (file names,
URLs, "FILE:/dataset"), which no declared HDF5 path contains. Not caught: a path put together
at run time from pieces that are no path literal each (`"/" + name`), and an attribute name
passed through a variable of another file.
Usage: check_layout_literals.py SOURCE_DIR
"""
import pathlib
import re
import sys

DECLARATIONS = {"lib/io/layout.hpp", "lib/io/layout.cpp"}
NOT_SCANNED_DIRS = ("tests/house/",)
NOT_SCANNED_FILES = {"tests/faults/h5edit.py"}
FILE_SYSTEM = ("proc", "dev", "tmp", "usr", "etc", "bin", "sys", "opt", "var")

CPP_STRING = re.compile(r'(?<![\w\'])"((?:[^"\\\n]|\\.)*)"')
PY_STRING = re.compile(r'(?<![\w])[rbuf]{0,2}(["\'])((?:(?!\1)[^\\\n]|\\.)*)\1')
HDF5_PATH = re.compile(r"/(?:[A-Za-z_][A-Za-z0-9_]*|\{[A-Za-z0-9_\[\]'\"]*\})(?:/(?:[A-Za-z0-9_]+|\{[^{}]*\}))*/?")
NAME = re.compile(r"[a-z][a-z0-9_]*")
CPP_ATTRIBUTE_CALL = re.compile(r"\b(?:has_attribute|attribute_number|attribute|set_string_attribute)\s*\(")
PY_ATTRS = [re.compile(r'\battrs\s*\[\s*[rbuf]?["\']([a-z][a-z0-9_]*)["\']'),
            re.compile(r'\battrs\.get\(\s*[rbuf]?["\']([a-z][a-z0-9_]*)["\']'),
            re.compile(r'["\']([a-z][a-z0-9_]*)["\']\s+(?:not\s+)?in\s+[\w.\[\]"\']*\battrs\b')]
PY_ATTRS_ALIAS = re.compile(r'^\s*(\w+)\s*=\s*[\w.\[\]"\']*\.attrs\s*$')


def alias_patterns(name):
    """The patterns of PY_ATTRS for a name bound to an object's attributes."""
    n = re.escape(name)
    return [re.compile(r'\b' + n + r'\s*\[\s*[rbuf]?["\']([a-z][a-z0-9_]*)["\']'),
            re.compile(r'\b' + n + r'\.get\(\s*[rbuf]?["\']([a-z][a-z0-9_]*)["\']'),
            re.compile(r'["\']([a-z][a-z0-9_]*)["\']\s+(?:not\s+)?in\s+' + n + r'\b')]


def is_hdf5_path(s):
    if not HDF5_PATH.fullmatch(s):
        return False
    first = s[1:].split("/", 1)[0]
    return first not in FILE_SYSTEM


def sources(src):
    for d in ("lib", "apps"):
        for f in sorted((src / d).rglob("*.[ch]pp")):
            yield f, "cpp"
    for f in sorted((src / "tools").iterdir()):
        if f.is_file() and (f.suffix == ".py" or (not f.suffix and f.read_bytes()[:40].startswith(b"#!") and
                                                   b"python" in f.read_bytes()[:40])):
            yield f, "py"
    for f in sorted((src / "tools").glob("*/**/*.py")):  # the packages, e.g. tools/graceloop_report/
        yield f, "py"
    for f in sorted((src / "tests").rglob("*.py")):
        yield f, "py"


def scanned(rel):
    return rel not in DECLARATIONS and rel not in NOT_SCANNED_FILES and not rel.startswith(NOT_SCANNED_DIRS)


def cpp_problems(line):
    out = []
    literals = [m.group(1) for m in CPP_STRING.finditer(line)]
    out += [f'path literal "{s}"' for s in literals if is_hdf5_path(s)]
    if CPP_ATTRIBUTE_CALL.search(line):
        out += [f'attribute name literal "{s}"' for s in literals if NAME.fullmatch(s)]
    return out


def py_problems(line, attrs_patterns):
    code = line.split("#", 1)[0] if not re.search(r'["\'][^"\']*#', line) else line
    out = [f'path literal "{m.group(2)}"' for m in PY_STRING.finditer(code) if is_hdf5_path(m.group(2))]
    names = {m.group(1) for p in attrs_patterns for m in p.finditer(code)}
    out += [f'attribute name literal "{n}"' for n in sorted(names)]
    return out


def main(src):
    src = pathlib.Path(src).resolve()
    problems, files = [], 0
    for f, language in sources(src):
        rel = f.relative_to(src).as_posix()
        if not scanned(rel):
            continue
        files += 1
        lines = f.read_text(encoding="utf-8").splitlines()
        patterns = PY_ATTRS + [p for line in lines for m in [PY_ATTRS_ALIAS.match(line)] if m for p in alias_patterns(m.group(1))]
        for no, line in enumerate(lines, 1):
            found = cpp_problems(line) if language == "cpp" else py_problems(line, patterns)
            problems += [f"{rel}:{no}: {p}: name it by its declaration (lib/io/layout.hpp, tools/graceloop_layout.py)"
                         for p in found]
    for p in problems:
        print(p)
    print(f"{files} files checked: " + ("no layout literals" if not problems else f"{len(problems)} layout literals"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
