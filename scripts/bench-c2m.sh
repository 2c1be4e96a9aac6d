#!/usr/bin/env bash
# Benchmark: bench c2m against CloudCompare's C2M (Debian package cloudcompare, headless) on a
# cloud of 810,000 points and a mesh of 100,352 triangles (a wavy terrain; the cloud scattered
# around it with noise and 2 % outliers), end to end (load, distances, save) in one run. Prints
# both times, the ratio and the largest per-point difference of the signed distances.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
command -v CloudCompare >/dev/null || { echo "CloudCompare is not installed (apt-get install cloudcompare)"; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
/usr/bin/python3 - "$dir" <<'PY'
import sys, numpy as np
d = sys.argv[1]
rng = np.random.default_rng(1)
n = 225                                   # (n-1)^2 * 2 = 100,352 triangles
x, y = np.meshgrid(np.linspace(0, 50, n), np.linspace(0, 50, n))
z = 2 * np.sin(x / 4) * np.cos(y / 5) + 0.5 * np.sin(x * y / 40)
v = np.stack([x, y, z], -1).reshape(-1, 3).astype("<f4")
i = np.arange(n * n).reshape(n, n)
a, b, c, e = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, 1:].ravel(), i[1:, :-1].ravel()
tri = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, e], 1)]).astype("<i4")
with open(f"{d}/mesh.ply", "wb") as f:
    f.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n"
            f"element face {len(tri)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
    f.write(v.tobytes())
    rec = np.zeros(len(tri), dtype=[("n", "u1"), ("i", "<i4", 3)]); rec["n"] = 3; rec["i"] = tri
    f.write(rec.tobytes())
m = 810000
px, py = rng.uniform(0, 50, m), rng.uniform(0, 50, m)
pz = 2 * np.sin(px / 4) * np.cos(py / 5) + 0.5 * np.sin(px * py / 40) + rng.normal(0, 0.05, m)
out = rng.random(m) < 0.02
pz[out] += rng.uniform(-3, 3, out.sum())
p = np.stack([px, py, pz], 1).astype("<f4")
with open(f"{d}/cloud.ply", "wb") as f:
    f.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {m}\nproperty float x\nproperty float y\nproperty float z\nend_header\n".encode())
    f.write(p.tobytes())
print(f"mesh {len(tri)} triangles, cloud {m} points")
PY
t0=$(date +%s.%N)
build/bench c2m --cloud "$dir/cloud.ply" --mesh "$dir/mesh.ply" --out "$dir/ours.ply" > "$dir/ours.txt"
t1=$(date +%s.%N)
QT_QPA_PLATFORM=offscreen CloudCompare -SILENT -AUTO_SAVE OFF -C_EXPORT_FMT PLY -PLY_EXPORT_FMT BINARY_LE -O "$dir/cloud.ply" \
  -O "$dir/mesh.ply" -C2M_DIST -SAVE_CLOUDS FILE "$dir/cc.ply" > "$dir/cc.log" 2>&1
t2=$(date +%s.%N)
cat "$dir/ours.txt"
/usr/bin/python3 - "$dir" "$t0" "$t1" "$t2" <<'PY'
import sys, numpy as np
d, t0, t1, t2 = sys.argv[1], *map(float, sys.argv[2:])
def scalar(path):
    with open(path, "rb") as f:
        head = b""
        while not head.endswith(b"end_header\n"): head += f.readline()
        props = [l.split()[-1].decode() for l in head.splitlines() if l.startswith(b"property")]
        data = np.frombuffer(f.read(), dtype="<f4").reshape(-1, len(props))
    return data[:, 3]
a, b = scalar(f"{d}/ours.ply"), scalar(f"{d}/cc.ply")
diff = np.abs(a - b)
print(f"bench c2m {t1-t0:.2f} s, CloudCompare {t2-t1:.2f} s, ratio CloudCompare/bench {(t2-t1)/(t1-t0):.2f}")
print(f"largest per-point difference {diff.max():.3g} m (mean {diff.mean():.3g}); points differing > 1e-5 m: {(diff > 1e-5).sum()}")
PY
