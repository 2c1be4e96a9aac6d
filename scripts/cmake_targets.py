"""The harness's library targets as the top-level CMakeLists.txt declares them, read once for the
scripts that check or draw the layers (check-layers.py, architecture.py).

`read_targets(root)` returns (libs, links, outside): libs maps each `bench_X` library and the
`bench` / `bench-full` executables to their source files (libraries in declaration order first),
links maps each to the bench libraries it links, and outside to {outside library: private?}
for the targets and variables it links that are not bench libraries (their CMake spelling).
"""
import os
import re


def source_root(script):
    """The tree to read: $BENCH_SOURCE_ROOT (for the checks' own tests on a scratch copy) or the
    folder above the script."""
    return os.environ.get("BENCH_SOURCE_ROOT") or os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(script)), ".."))


def read_targets(root):
    text = re.sub(r"#[^\n]*", "", open(os.path.join(root, "CMakeLists.txt")).read())
    # Lists set in included files (cmake/core_sources.cmake): substituted where they are used.
    for name in re.findall(r"include\(\$\{CMAKE_SOURCE_DIR\}/(cmake/[\w.]+)\)", text):
        sub = re.sub(r"#[^\n]*", "", open(os.path.join(root, name)).read())
        for var, body in re.findall(r"set\((\w+)\s+([^)]*)\)", sub):
            text = text.replace("${%s}" % var, body)
    libs, links, outside = {}, {}, {}
    for m in re.finditer(r"add_library\(\s*(bench_\w+)\s+STATIC\s+([^)]*)\)", text):
        libs[m.group(1)] = m.group(2).split()
    for m in re.finditer(r"add_executable\(\s*(bench|bench-full)\s+([^)]*)\)", text):
        libs[m.group(1)] = m.group(2).split()
    for m in re.finditer(r"target_link_libraries\(\s*(bench_\w+|bench|bench-full)\s+([^)]*)\)", text):
        lib, private = m.group(1), False
        for t in m.group(2).split():
            if t in ("PUBLIC", "INTERFACE", "PRIVATE"):
                private = t == "PRIVATE"
            elif t.startswith("bench_"):
                links.setdefault(lib, set()).add(t)
            else:
                outside.setdefault(lib, {})[t] = private
    return libs, links, outside


def closure(links, lib):
    """Every bench library `lib` reaches through its links (not itself)."""
    seen, todo = set(), [lib]
    while todo:
        for dep in links.get(todo.pop(), ()):
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return seen
