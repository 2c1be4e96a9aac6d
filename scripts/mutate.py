#!/usr/bin/env python3
"""The mutation check (#45): each mutation of tests/mutations.txt applied alone to the source,
what it touches rebuilt (bench, bench-full and the test executables it names), those tests run,
the source restored. A mutation is killed when one of its tests fails, survived when all pass;
a mutation whose text is not in its file exactly once, or whose build fails, is an error of the
list (it would pass for killed otherwise). Prints one line each and a summary; exit 1 on a
survivor or an error. Restores every file even when interrupted.

--check: only the list, without building (the ctest test `mutation_list`, so a file moved or a
line rewritten breaks the list in the suite, not in the nightly): every file exists and holds
its `from` text exactly once, `to` differs from it, every test executable is a target of
tests/CMakeLists.txt, and every name is given once."""
import os
import re
import signal
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
BUILD = os.environ.get("BENCH_MUTATE_BUILD", os.path.join(ROOT, "build"))
# A killed mutation is a failed test, whose scratch folders the tests keep for a look
# (tests/test_paths.h): here every one is expected, so none is kept.
TEST_ENV = dict(os.environ, BENCH_KEEP_SCRATCH="0")


def parse(path):
    blocks, cur = [], None
    for no, line in enumerate(open(path), 1):
        s = line.rstrip("\n")
        if not s.strip() or s.lstrip().startswith("#"):
            continue
        m = re.match(r"^\[([\w.-]+)\]$", s.strip())
        if m:
            cur = {"name": m.group(1), "line": no}
            blocks.append(cur)
            continue
        k, sep, v = s.partition(": ")
        if not sep or cur is None or k not in ("file", "from", "to", "tests", "why"):
            sys.exit("%s:%d: expected [name] or one of file:, from:, to:, tests:, why:" % (path, no))
        cur[k] = v
    for b in blocks:
        for k in ("file", "from", "to", "tests"):
            if k not in b:
                sys.exit("%s:%d: [%s] has no %s:" % (path, b["line"], b["name"], k))
    return blocks


def list_problems(blocks):
    problems, seen = [], set()
    targets = set(re.findall(r"bench_test\((\w+)", open(os.path.join(ROOT, "tests", "CMakeLists.txt")).read()))
    for b in blocks:
        where = "tests/mutations.txt:%d: [%s]" % (b["line"], b["name"])
        if b["name"] in seen:
            problems.append("%s is given twice" % where)
        seen.add(b["name"])
        path = os.path.join(ROOT, b["file"])
        if not os.path.isfile(path):
            problems.append("%s: %s does not exist" % (where, b["file"]))
        else:
            n = open(path).read().count(b["from"])
            if n != 1:
                problems.append("%s: its text occurs %d times in %s (must be once)" % (where, n, b["file"]))
        if b["from"] == b["to"]:
            problems.append("%s: to: is the same as from:" % where)
        for t in b["tests"].split():
            exe = t.split(":")[0]
            if not t.startswith("ctest:") and exe not in targets:
                problems.append("%s: %s is not a test executable of tests/CMakeLists.txt" % (where, exe))
    return problems


def run(cmd, log, timeout):
    with open(log, "w") as f:
        try:
            return subprocess.run(cmd, cwd=BUILD, stdout=f, stderr=subprocess.STDOUT, timeout=timeout, env=TEST_ENV).returncode
        except subprocess.TimeoutExpired:
            return 124


def main():
    names = sys.argv[1:]
    blocks = parse(os.environ.get("BENCH_MUTATIONS") or os.path.join(ROOT, "tests", "mutations.txt"))
    if names == ["--check"]:
        problems = list_problems(blocks)
        for p in problems:
            print("mutate: " + p)
        if not problems:
            print("mutate: the list's %d mutations name existing text and tests" % len(blocks))
        return 1 if problems else 0
    if names:
        blocks = [b for b in blocks if b["name"] in names]
    logs = os.path.join(BUILD, "mutate")
    os.makedirs(logs, exist_ok=True)
    originals = {}

    def restore(*_):
        for p, text in originals.items():
            with open(p, "w") as f:
                f.write(text)
        originals.clear()

    signal.signal(signal.SIGINT, lambda *a: (restore(), sys.exit(130)))
    signal.signal(signal.SIGTERM, lambda *a: (restore(), sys.exit(143)))
    killed, survived, errors = [], [], []
    t_all = time.time()
    for b in blocks:
        path = os.path.join(ROOT, b["file"])
        if not os.path.isfile(path):
            errors.append(b["name"])
            print("ERROR     %-30s %s does not exist" % (b["name"], b["file"]), flush=True)
            continue
        text = open(path).read()
        if text.count(b["from"]) != 1:
            errors.append(b["name"])
            print("ERROR     %-30s %s: the text occurs %d times (must be once)" % (b["name"], b["file"], text.count(b["from"])), flush=True)
            continue
        tests = b["tests"].split()
        exes = sorted({t.split(":")[0] for t in tests if not t.startswith("ctest:")})
        t0 = time.time()
        originals[path] = text
        try:
            with open(path, "w") as f:
                f.write(text.replace(b["from"], b["to"]))
            log = os.path.join(logs, b["name"])
            if run(["cmake", "--build", ".", "--target", "bench", "bench-full", *exes], log + ".build.log", 3600) != 0:
                errors.append(b["name"])
                print("ERROR     %-30s the mutated tree does not build (%s.build.log)" % (b["name"], log), flush=True)
                continue
            failed = None
            for t in tests:
                if t.startswith("ctest:"):
                    rc = run(["ctest", "-R", t[6:], "--output-on-failure", "--timeout", "900"], log + ".test.log", 1800)
                    # ctest passes with no test found: that is an error of the list, not a kill
                    if rc == 0 and "No tests were found" in open(log + ".test.log").read():
                        rc = -1
                else:
                    exe, _, flt = t.partition(":")
                    cmd = [os.path.join("tests", exe)] + (["--gtest_filter=" + flt] if flt else [])
                    rc = run(cmd, log + ".test.log", 1800)
                    if rc == 0 and flt and "[  PASSED  ] 0 tests" in open(log + ".test.log").read():
                        rc = -1
                if rc == -1:
                    failed = "no such test: " + t
                    break
                if rc != 0:
                    failed = t
                    break
            dt = time.time() - t0
            if failed and failed.startswith("no such test"):
                errors.append(b["name"])
                print("ERROR     %-30s %s" % (b["name"], failed), flush=True)
            elif failed:
                killed.append(b["name"])
                print("killed    %-30s by %s (%.0f s)" % (b["name"], failed, dt), flush=True)
            else:
                survived.append(b["name"])
                print("SURVIVED  %-30s %s: %s (%.0f s; %s)" % (b["name"], b["file"], b.get("why", ""), dt, b["tests"]), flush=True)
        finally:
            restore()
    # The tree as it was, built again (the restored files are newer than the mutated objects).
    run(["cmake", "--build", ".", "--target", "bench", "bench-full"], os.path.join(logs, "restore.log"), 3600)
    print("mutate: %d mutations, %d killed, %d survived, %d errors (%.0f s)" % (len(blocks), len(killed), len(survived), len(errors),
                                                                           time.time() - t_all))
    if survived:
        print("mutate: survivors: " + " ".join(survived))
    return 1 if survived or errors else 0


if __name__ == "__main__":
    sys.exit(main())
