#!/usr/bin/env bash
# Fuzzes every parser of untrusted input under ASan + UBSan (clang's libFuzzer):
#   scripts/fuzz.sh [SECONDS]   each target for SECONDS (default 60), from the committed seed
#                               corpus in tests/fuzz/corpus/<target>; new inputs it finds go to
#                               build-fuzz/corpus/<target> (not committed).
# Targets: trajectory (TUM, KITTI, EuRoC, COLMAP images.txt), mesh (PLY ASCII/binary, OBJ, CAO,
# WRL, PLY clouds), obj (OBJ and the polygon triangulation: faces of many vertices), archive (the
# download cache's archive reader: zip, tar, gz; member names, sizes, CRCs), yaml (the config's YAML layer), config (the whole config), dataset_files (intrinsics, 4x4 poses, cameras, XML), image_file (image headers' sizes, 16-bit PNG depth), catalog (the dataset catalogue). A finding (crash, sanitizer report, an exception
# other than bench::Error, a leak) fails the script and leaves the input in build-fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing (scripts/install-deps.sh installs clang)"; exit 1; }
cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j "$(nproc)" >/dev/null
status=0
for t in trajectory mesh obj archive yaml config dataset_files image_file catalog; do
  mkdir -p "build-fuzz/corpus/$t"
  if (cd build-fuzz && ./"fuzz_$t" -max_total_time="$SECONDS_EACH" -max_len=65536 -rss_limit_mb=2048 -timeout=10 \
        -print_final_stats=1 "corpus/$t" "../tests/fuzz/corpus/$t" > "fuzz_$t.log" 2>&1); then
    echo "fuzz: $t: $(grep -E '^stat::number_of_executed_units' "build-fuzz/fuzz_$t.log" | awk '{print $2}') inputs in ${SECONDS_EACH} s, nothing found"
  else
    echo "fuzz: $t: FINDING (build-fuzz/fuzz_$t.log):"
    grep -E 'ERROR|SUMMARY|Test unit written|terminate|uncaught' "build-fuzz/fuzz_$t.log" | head -8
    status=1
  fi
done
exit $status
