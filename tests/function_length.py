#!/usr/bin/env python3
"""Functions that read top to bottom: none over 80 lines in any folder under harness/, algorithms/ and apps/
(every layer: the harness, the blocks, the baselines, the methods, the analyses and the command line), from
the opening brace to the closing one.

The functions that were longer when the limit came in are listed in LONGER_WHEN_LIMITED with their
length then: each may shrink but not grow, and one that drops to the limit must leave the list (so the
list only shortens). Any other function over the limit fails.

  function_length.py SOURCE_DIR     prints "function length: PASS" or one line per violation, exit 1
  function_length.py --self-test    plants a long function, a grown listed one and a stale entry in a
                                    scratch tree and checks that each is reported
  function_length.py --longest N SOURCE_DIR [FOLDER ...]
                                    the N longest functions of FOLDERs (default: the checked ones), as
                                    "lines name (file)": a closing note's before/after list
"""
import os
import re
import sys
import tempfile

LIMIT = 80
FOLDERS = ["harness", "algorithms", "apps"]
LONGER_WHEN_LIMITED = {
}

NAMESPACE_OPEN = re.compile(r"^\s*(inline\s+)?namespace\b[^;]*\{\s*$")
NAME = re.compile(r"([A-Za-z_][A-Za-z0-9_:]*)\s*\(")


def strip(line):
    line = re.sub(r"'(\\.|[^'\\])'", "''", line)
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    return re.sub(r"//.*", "", line)


def functions(path):
    """[(name, lines)] of the brace blocks at namespace level that follow a parenthesised signature."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().split("\n")
    out, depth, start, name = [], 0, None, None
    for i, raw in enumerate(lines):
        s = strip(raw)
        if depth == 0 and (NAMESPACE_OPEN.match(s) or (s.strip() == "}" and "namespace" in raw)):
            continue
        if depth == 0 and start is None and "{" in s:
            j = i  # the signature starts after the previous statement, block or blank line
            while j > 0 and strip(lines[j - 1]).strip() and not strip(lines[j - 1]).rstrip().endswith((";", "}", "{")):
                j -= 1
            signature = " ".join(strip(x) for x in lines[j:i + 1])
            names = NAME.findall(signature.split("{")[0])
            start, name = i, (names[0].split("::")[-1] if names else None)
        depth += s.count("{") - s.count("}")
        if depth == 0 and start is not None:
            if name:
                out.append((name, i - start + 1))
            start = None
    return out


def violations(root, longer=None):
    longer = LONGER_WHEN_LIMITED if longer is None else longer
    out, seen = [], set()
    for folder in FOLDERS:
        for dirpath, _, files in os.walk(os.path.join(root, folder)):
            for file in sorted(files):
                if not file.endswith(".cpp"):
                    continue
                rel = os.path.relpath(os.path.join(dirpath, file), root).replace(os.sep, "/")
                for name, n in functions(os.path.join(dirpath, file)):
                    listed = longer.get((rel, name))
                    if listed is not None:
                        seen.add((rel, name))
                        if n > listed:
                            out.append(f"{rel}: {name} is {n} lines, longer than its {listed} when the limit came in")
                        elif n <= LIMIT:
                            out.append(f"{rel}: {name} is down to {n} lines: remove it from LONGER_WHEN_LIMITED")
                    elif n > LIMIT:
                        out.append(f"{rel}: {name} is {n} lines (limit {LIMIT}): split it into named steps")
    for key in longer:
        if key not in seen:
            out.append(f"{key[0]}: no function {key[1]} any more: remove it from LONGER_WHEN_LIMITED")
    return out


def self_test():
    with tempfile.TemporaryDirectory() as root:
        for folder in FOLDERS + ["harness/runner"]:
            os.makedirs(os.path.join(root, folder), exist_ok=True)
        def body(n):
            return "".join("  x += 1;\n" for _ in range(n - 2))
        # A planted list: one function that grew past its listed length, one that is gone.
        grown_file, grown, listed, stale = "harness/runner/grown.cpp", "grown_one", 120, "gone_one"
        planted = {(grown_file, grown): listed, ("harness/runner/gone.cpp", stale): 100}
        with open(os.path.join(root, grown_file), "w") as f:
            f.write(f"namespace rgbd {{\nint {grown}(int x) {{\n" + body(listed + 7) + "}\n}  // namespace rgbd\n")
        with open(os.path.join(root, "harness/runner/new.cpp"), "w") as f:  # a new long one, a short one
            f.write("int long_one(int x) {\n" + body(81) + "}\nint short_one(int x) {\n" + body(10) + "}\n")
        got = violations(root, planted)
        expect = [f"{grown} is {listed + 7} lines", "long_one is 81 lines", f"no function {stale} any more"]
        missing = [e for e in expect if not any(e in g for g in got)]
        wrong = [g for g in got if "short_one" in g]
        if missing or wrong:
            print("self-test FAIL: not reported:", missing, "wrongly reported:", wrong)
            return 1
    print("function length self-test: PASS")
    return 0


def longest(root, n, folders):
    rows = []
    for folder in folders:
        for dirpath, _, files in os.walk(os.path.join(root, folder)):
            for file in files:
                if file.endswith(".cpp"):
                    rel = os.path.relpath(os.path.join(dirpath, file), root).replace(os.sep, "/")
                    rows += [(lines, name, rel) for name, lines in functions(os.path.join(dirpath, file))]
    for lines, name, rel in sorted(rows, key=lambda r: (-r[0], r[1], r[2]))[:n]:
        print(f"{lines:4d} {name} ({rel})")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if sys.argv[1:2] == ["--longest"] and len(sys.argv) >= 4:
        return longest(sys.argv[3], int(sys.argv[2]), sys.argv[4:] or FOLDERS)
    found = violations(sys.argv[1])
    for v in found:
        print(v)
    print("function length: PASS" if not found else f"function length: {len(found)} violation(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
