#!/usr/bin/env bash
# Benchmark: bench eval on a 200,000-pose TUM pair (100 Hz random walk; the estimate scaled,
# shifted and noisy), APE with sim3 plus RPE with delta 1 m over all pairs. Target (#14): under 0.5 s.
# Usage: scripts/bench-eval.sh [POSES]   (builds first if needed)
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-200000}
[ -x build/bench ] || scripts/build.sh
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
python3 - "$n" "$dir" <<'PY'
import math, random, sys
n, d = int(sys.argv[1]), sys.argv[2]
random.seed(7)
x = y = z = 0.0; yaw = 0.0
with open(f"{d}/gt.txt", "w") as g, open(f"{d}/est.txt", "w") as e:
    for i in range(n):
        t = 1000.0 + i * 0.01
        yaw += random.gauss(0, 0.01); x += 0.01 * math.cos(yaw) + random.gauss(0, 0.001)
        y += 0.01 * math.sin(yaw) + random.gauss(0, 0.001); z += random.gauss(0, 0.001)
        qz, qw = math.sin(yaw / 2), math.cos(yaw / 2)
        g.write(f"{t:.4f} {x:.6f} {y:.6f} {z:.6f} 0 0 {qz:.9f} {qw:.9f}\n")
        # estimate: scale 0.5, shifted, 5 mm noise, rotated 0.3 rad about z
        c, s = math.cos(0.3), math.sin(0.3)
        ex, ey = c * x - s * y, s * x + c * y
        q2z, q2w = math.sin(yaw / 2 + 0.15), math.cos(yaw / 2 + 0.15)
        e.write(f"{t:.4f} {0.5*ex+3+random.gauss(0,0.005):.6f} {0.5*ey-1+random.gauss(0,0.005):.6f} "
                f"{0.5*z+2+random.gauss(0,0.005):.6f} 0 0 {q2z:.9f} {q2w:.9f}\n")
PY
echo "pair: $n poses each"
# The best of three runs of a command (seconds): the machine's noise is one-sided.
best3() {
  local best=""
  for _ in 1 2 3; do
    local s e
    s=$(date +%s.%N)
    "$@" > "$dir/out.txt"
    e=$(date +%s.%N)
    best=$(python3 -c "import sys; t=float(sys.argv[2])-float(sys.argv[1]); b=sys.argv[3]; print(t if not b or t < float(b) else b)" "$s" "$e" "$best")
  done
  echo "$best"
}
plain=(build/bench eval --gt "$dir/gt.txt" --est "$dir/est.txt" --align sim3 --delta 1 --delta-unit m --all-pairs)
t_plain=$(best3 "${plain[@]}")
sed -n '1,12p' "$dir/out.txt"
# The same without huge pages (the light commands restart themselves on them: docs/architecture.md).
t_small=$(BENCH_NO_HUGE_PAGES=1 best3 "${plain[@]}")
python3 -c "import sys; a,b=map(float,sys.argv[1:]); print(f'bench eval: {a:.3f} s, best of 3 (target < 0.5 s; the Python reference takes about 125 s here); on 4 KiB pages {b:.3f} s: huge pages {b/a:.2f}x faster')" "$t_plain" "$t_small"
# The same with the robust alignment and the time-offset search (#17: robust alignment + offset
# + relative errors at 5 lengths under 3 s).
t_robust=$(best3 build/bench eval --gt "$dir/gt.txt" --est "$dir/est.txt" --align sim3 --delta 1 --delta-unit m --all-pairs --robust ransac \
  --time-offset estimate --lengths auto)
grep -E "time offset|ransac|APE transl|sub-trajectories" "$dir/out.txt"
python3 -c "import sys; a,b=map(float,sys.argv[1:]); print(f'bench eval --robust ransac --time-offset estimate --lengths auto: {b:.3f} s, {b/a:.2f}x the plain evaluation')" "$t_plain" "$t_robust"
