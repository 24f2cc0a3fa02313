#!/usr/bin/env python3
"""The longest function bodies of the libraries, app/ and the Python bindings (not tests/ or
bench/): the lines from a top-level function's opening brace to its closing one, counted by
matching braces after comments and string literals are blanked. A brace counts as a function's
when the text before it ends with a parameter list (and const, noexcept, a trailing return
type) and is not an if/for/while/switch/catch; lambdas and blocks inside a function belong
to it. A rough count, for the rule "no function over 120 lines":

  scripts/dev/function_lengths.py [HOW_MANY]   (from the repository root; default 15)
"""
import glob
import re
import sys


def blank(source):
    s = re.sub(r"//[^\n]*", "", source)
    s = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), s, flags=re.S)
    s = re.sub(r'R"\((.*?)\)"', lambda m: '""' + "\n" * m.group(1).count("\n"), s, flags=re.S)
    s = re.sub(r'"(\\.|[^"\\\n])*"', '""', s)
    return re.sub(r"'(\\.|[^'\\\n])*'", "''", s)


def functions(path):
    s = blank(open(path).read())
    stack, line = [], 1
    for i, c in enumerate(s):
        if c == "\n":
            line += 1
        elif c == "{":
            before = s[max(0, i - 300):i].rstrip()
            is_function = bool(re.search(r"\)\s*(const|noexcept|override|final|mutable|->\s*[\w:<>,\s&*]+|\s)*$", before))
            is_function = is_function and not re.search(r"\b(if|for|while|switch|catch)\s*\([^;{}]*\)\s*$", before)
            stack.append((is_function, line, before[-80:]))
        elif c == "}" and stack:
            is_function, first, before = stack.pop()
            if is_function and not any(outer[0] for outer in stack):
                name = re.search(r"([\w:~<>]+)\s*\([^()]*(\([^()]*\)[^()]*)*\)[^()]*$", before)
                yield line - first + 1, path, first, name.group(1) if name else before.strip()[-40:]


def main():
    how_many = int(sys.argv[1]) if len(sys.argv) > 1 else 15
    paths = [p for pattern in ("*/src/**/*.cpp", "*/src/**/*.hpp", "*/include/**/*.hpp", "app/*.cpp")
             for p in glob.glob(pattern, recursive=True)
             if not p.startswith(("build", "tests/", "bench/"))]
    rows = sorted((f for p in sorted(set(paths)) for f in functions(p)), reverse=True)
    for lines, path, first, name in rows[:how_many]:
        print(f"{lines:5d}  {path}:{first}  {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
