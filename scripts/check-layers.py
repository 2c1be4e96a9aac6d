#!/usr/bin/env python3
"""Checks that folders are libraries and that includes follow the links (docs/architecture.md).

Reads the library targets of the top-level CMakeLists.txt (`add_library(bench_X STATIC files)` and
`target_link_libraries(bench_X ...)`), and fails when
  - a library holds two folders, or a folder's sources are spread over libraries that do not all
    link one of them (a folder may have a light base, e.g. its options, and bodies above it that
    link it: each file then belongs to the library that builds it, a header to the library of its
    .cc, a header without a .cc to the folder's base);
  - a file includes a header of a library its own library does not link (directly or through what
    it links), e.g. src/runner including src/report, or a folder's base including its body.
The CLI (src/cli) and tests may include anything. Exit 0 when clean, 1 with one line per finding.
"""
import os
import re
import sys

from cmake_targets import closure, read_targets, source_root

ROOT = source_root(__file__)
TOP_FOLDERS = ("src", "datasets", "pipelines")  # src/<name> is a folder; datasets/ and pipelines/ are one each
FREE = ("src/cli",)  # may include every library


def folder_of(path):
    parts = path.split("/")
    if parts[0] == "src" and len(parts) > 2:
        return "src/" + parts[1]
    return parts[0] if parts[0] in TOP_FOLDERS else None


def main():
    targets, links, _ = read_targets(ROOT)
    libs = {name: files for name, files in targets.items() if name.startswith("bench_")}
    problems = []
    reach = {lib: closure(links, lib) | {lib} for lib in libs}
    lib_of_file, libs_of_folder = {}, {}
    for lib, files in sorted(libs.items()):
        folders = {folder_of(f) for f in files}
        folders.discard(None)
        if len(folders) > 1:
            problems.append("%s holds sources of %s: one folder per library" % (lib, ", ".join(sorted(folders))))
        for f in files:
            lib_of_file[f] = lib
        for f in folders:
            libs_of_folder.setdefault(f, set()).add(lib)
    base_of_folder = {}
    for folder, owners in sorted(libs_of_folder.items()):
        bases = [b for b in owners if all(b in reach[o] for o in owners)]
        if not bases:
            problems.append("%s is built into %s, and none of them is linked by the others: one library per folder, "
                            "or a base the others link" % (folder, ", ".join(sorted(owners))))
            continue
        base_of_folder[folder] = bases[0]

    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')

    def includes_of(rel):
        path = os.path.join(ROOT, rel)
        if not os.path.exists(path):
            return []
        return [m.group(1) for m in (include.match(line) for line in open(path)) if m]

    header_owner = {}

    def lib_of(rel, seen=()):
        if rel in lib_of_file:
            return lib_of_file[rel]
        stem = os.path.splitext(rel)[0] + ".cc"
        if stem in lib_of_file:
            return lib_of_file[stem]
        folder = folder_of(rel)
        if folder not in libs_of_folder:
            return None
        # A header without a .cc: the lowest of its folder's libraries that links what it includes
        # (the base unless it needs the body, e.g. a body's interface header).
        if rel not in header_owner:
            if rel in seen:
                return base_of_folder.get(folder)
            needed = {lib_of(h, seen + (rel,)) for h in includes_of(rel) if folder_of(h) in libs_of_folder}
            needed.discard(None)
            owners = sorted(libs_of_folder[folder], key=lambda lib: len(reach[lib]))
            header_owner[rel] = next((lib for lib in owners if needed <= reach[lib]), owners[-1])
        return header_owner[rel]

    for top in TOP_FOLDERS:
        for dirpath, _, names in os.walk(os.path.join(ROOT, top)):
            for name in sorted(names):
                if not name.endswith((".h", ".cc")):
                    continue
                rel = os.path.relpath(os.path.join(dirpath, name), ROOT)
                here = folder_of(rel)
                if here is None or here in FREE:
                    continue
                own = lib_of(rel)
                if own is None:
                    if name.endswith(".cc") and here not in libs_of_folder:
                        problems.append("%s: its folder %s is in no library" % (rel, here))
                    continue
                for lineno, line in enumerate(open(os.path.join(ROOT, rel)), 1):
                    m = include.match(line)
                    if not m:
                        continue
                    there = folder_of(m.group(1))
                    if there is None or there not in libs_of_folder:
                        continue
                    target = lib_of(m.group(1))
                    if target is not None and target not in reach[own]:
                        problems.append("%s:%d: includes %s, but %s (%s) does not link %s (%s)" %
                                        (rel, lineno, m.group(1), own, here, target, there))
    for p in problems:
        print("check-layers: " + p)
    if problems:
        return 1
    split = sum(1 for owners in libs_of_folder.values() if len(owners) > 1)
    print("check-layers: %d libraries over %d folders (%d with a light base); every include follows the links" %
          (len(libs), len(libs_of_folder), split))
    return 0


if __name__ == "__main__":
    sys.exit(main())
