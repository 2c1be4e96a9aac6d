#!/usr/bin/env python3
"""Draws the library layers of docs/architecture.md from the CMake targets, so the picture cannot drift.

Reads every `add_library(bench_X STATIC ...)` and its `target_link_libraries` in the top-level
CMakeLists.txt (as scripts/check-layers.py does) and prints one line per library, from the bottom:
its folder(s), the bench libraries it links directly (those reached through another of them left
out), the outside libraries it links (private ones marked), and "light" when nothing it reaches
links OpenCV, Ceres, PCL, ViSP or Open3D; then the two executables, `bench` (which must be light,
docs/architecture.md "Two executables") and `bench-full`. With --check FILE, compares the block
between `<!-- libraries: scripts/architecture.py -->` and `<!-- end libraries -->` in FILE with the
drawing and exits 1 naming the first line that differs (the ctest test `layers`); with
--write FILE, replaces that block.
"""
import os
import re
import sys

from cmake_targets import closure as reach_of, read_targets, source_root

ROOT = source_root(__file__)
BEGIN, END = "<!-- libraries: scripts/architecture.py -->", "<!-- end libraries -->"
OUTSIDE = {  # how a CMake target or variable is called in the picture
    "${OpenCV_LIBS}": "OpenCV", "Ceres::ceres": "Ceres", "Eigen3::Eigen": "Eigen", "${PCL_LIBRARIES}": "PCL",
    "${VISP_LIBRARIES}": "ViSP", "${GeographicLib_LIBRARIES}": "GeographicLib", "CURL::libcurl": "libcurl",
    "LibArchive::LibArchive": "libarchive", "OpenSSL::Crypto": "OpenSSL", "SQLite::SQLite3": "SQLite",
    "yaml-cpp": "yaml-cpp", "nlohmann_json::nlohmann_json": "nlohmann-json", "Threads::Threads": None, "ZLIB::ZLIB": "zlib",
}


EXECUTABLES = ["bench", "bench-full"]


def folder_of(path):
    parts = path.split("/")
    if parts[0] == "src" and len(parts) > 2:
        return "src/" + parts[1]
    return parts[0] + "/" if parts[0] in ("datasets", "pipelines") else None


def drawing():
    files, links, cmake_outside = read_targets(ROOT)
    libs = [name for name in files if name.startswith("bench_")]
    outside = {}
    for lib, deps in cmake_outside.items():
        for t, private in deps.items():
            if t not in OUTSIDE:
                raise SystemExit("architecture.py: %s links %s, which has no name in OUTSIDE" % (lib, t))
            if OUTSIDE[t]:
                outside.setdefault(lib, {})[OUTSIDE[t]] = private
    closure = {lib: reach_of(links, lib) for lib in libs + EXECUTABLES}
    heavy_outside = {"OpenCV", "Ceres", "PCL", "ViSP", "Open3D"}

    def light(lib):
        return not any(heavy_outside & set(outside.get(x, {})) for x in closure[lib] | {lib})

    # From the bottom: a library after everything it links (ties in CMakeLists.txt's order).
    order, placed = [], set()
    while len(order) < len(libs):
        for lib in libs:
            if lib not in placed and closure[lib] <= placed:
                order.append(lib)
                placed.add(lib)
                break
        else:
            raise SystemExit("architecture.py: the links form a loop")
    width = max(len(lib) for lib in libs + [e + " (exe)" for e in EXECUTABLES]) + 1
    fwidth = max(len(", ".join(sorted({folder_of(f) for f in files[lib]} - {None}))) for lib in libs) + 1
    lines = []
    for lib in order + EXECUTABLES:
        direct = links.get(lib, set())
        shown = sorted(d for d in direct if not any(d in closure[o] for o in direct if o != d))
        folders = ", ".join(sorted({folder_of(f) for f in files[lib]} - {None}))
        out = ", ".join(n + (" (private)" if p else "") for n, p in sorted(outside.get(lib, {}).items()))
        name = lib if lib in libs else lib + " (exe)"
        line = " %s %s %s" % (name.ljust(width), folders.ljust(fwidth), " ".join(shown))
        if out:
            line += "  [" + out + "]"
        if light(lib):
            line += "  light"
        lines.append(line.rstrip())
    return ["```"] + lines + ["```"]


def block_of(path):
    text = open(path).read().split("\n")
    try:
        b, e = text.index(BEGIN), text.index(END)
    except ValueError:
        raise SystemExit("architecture.py: %s has no %s ... %s block" % (path, BEGIN, END))
    return text, b, e


def main(argv):
    draw = drawing()
    if not [l for l in draw if l.startswith(" bench (exe)") and l.endswith("light")]:
        print("architecture.py: the bench executable links a heavy library (OpenCV, Ceres, PCL, ViSP, Open3D)")
        return 1
    if len(argv) == 3 and argv[1] in ("--check", "--write"):
        text, b, e = block_of(argv[2])
        if argv[1] == "--write":
            open(argv[2], "w").write("\n".join(text[:b + 1] + draw + text[e:]))
            return 0
        have = text[b + 1:e]
        for i, (x, y) in enumerate(zip(have + [""] * len(draw), draw + [""] * len(have))):
            if x != y:
                print("architecture.py: %s:%d says\n  %s\nbut CMakeLists.txt draws\n  %s\n(scripts/architecture.py --write %s)" %
                      (argv[2], b + 2 + i, x, y, argv[2]))
                return 1
        print("architecture.py: %s draws the %d libraries CMakeLists.txt builds" % (argv[2], len(draw) - 2))
        return 0
    print("\n".join(draw))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
