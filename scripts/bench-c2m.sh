#!/usr/bin/env bash
# Benchmark: bench c2m against CloudCompare's C2M (Debian package cloudcompare, headless), end to
# end (load, distances, save) in one run, on two scenes it generates itself:
#   terrain  a wavy height field, 100,352 triangles; 810,000 points with 5 cm noise and 2 % outliers
#   city     a city block: 144 closed boxes (buildings, sharp edges and corners) standing 20 cm
#            above a closed ground slab (touching solids are not a surface with an inside), 274,752
#            triangles; 900,000 points near the walls, roofs and open ground with 5 cm noise and
#            3 % outliers up to 3 m away
#   city10m  the scale case: the same block finer, 1,000,832 triangles, and 10,000,000 points
#            (BENCH_C2M_LARGE=0 leaves it out)
# For each: both times end to end and their ratio, the distance computation alone as each tool
# reports it, both peak memories, the largest per-point difference of |d|, and on the cities the
# points each tool signs against the truth (inside a box or the slab is negative), counted where
# |d| > 1e-6 m; on the two small scenes the issue's targets (#19: >= 3x end to end, >= 5x the
# distances alone, memory <= CloudCompare's). Each tool runs REPS times (default 3; the 10 M case
# REPS_LARGE, default 1), in turn, and the medians are compared: timings on this VM drift by tens
# of percent from one run to the next, for both tools.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
command -v CloudCompare >/dev/null || { echo "CloudCompare is not installed (apt-get install cloudcompare)"; exit 1; }
# BENCH_C2M_DIR=DIR keeps the generated scenes and outputs in DIR (to profile or rerun one tool).
if [ -n "${BENCH_C2M_DIR:-}" ]; then dir=$BENCH_C2M_DIR; mkdir -p "$dir"; else dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT; fi

/usr/bin/python3 - "$dir" <<'PY'
import os, sys, numpy as np
d = sys.argv[1]

def write_mesh(path, v, tri):
    v = np.asarray(v, dtype="<f4"); tri = np.asarray(tri, dtype="<i4")
    with open(path, "wb") as f:
        f.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n"
                f"element face {len(tri)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
        f.write(v.tobytes())
        rec = np.zeros(len(tri), dtype=[("n", "u1"), ("i", "<i4", 3)]); rec["n"] = 3; rec["i"] = tri
        f.write(rec.tobytes())

def write_cloud(path, p):
    p = np.asarray(p, dtype="<f4")
    with open(path, "wb") as f:
        f.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {len(p)}\nproperty float x\nproperty float y\nproperty float z\nend_header\n".encode())
        f.write(p.tobytes())

# --- terrain ---------------------------------------------------------------------------------
rng = np.random.default_rng(1)
n = 225                                   # (n-1)^2 * 2 = 100,352 triangles
x, y = np.meshgrid(np.linspace(0, 50, n), np.linspace(0, 50, n))
z = 2 * np.sin(x / 4) * np.cos(y / 5) + 0.5 * np.sin(x * y / 40)
v = np.stack([x, y, z], -1).reshape(-1, 3)
i = np.arange(n * n).reshape(n, n)
a, b, c, e = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, 1:].ravel(), i[1:, :-1].ravel()
write_mesh(f"{d}/terrain-mesh.ply", v, np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, e], 1)]))
m = 810000
px, py = rng.uniform(0, 50, m), rng.uniform(0, 50, m)
pz = 2 * np.sin(px / 4) * np.cos(py / 5) + 0.5 * np.sin(px * py / 40) + rng.normal(0, 0.05, m)
out = rng.random(m) < 0.02
pz[out] += rng.uniform(-3, 3, out.sum())
write_cloud(f"{d}/terrain-cloud.ply", np.stack([px, py, pz], 1))

# --- city ------------------------------------------------------------------------------------
def box(lo, hi, cells):
    """A closed box, outward normals, its faces a lattice of cells[k] quads along axis k. The
    vertices are the lattice points on the surface, each computed once, so faces share them."""
    nx, ny, nz = cells
    idx = -np.ones((nx + 1, ny + 1, nz + 1), dtype=np.int64)
    g = np.stack(np.meshgrid(np.arange(nx + 1), np.arange(ny + 1), np.arange(nz + 1), indexing="ij"), -1)
    surf = (g[..., 0] % nx == 0) | (g[..., 1] % ny == 0) | (g[..., 2] % nz == 0)
    idx[surf] = np.arange(surf.sum())
    pts = lo + (hi - lo) * g[surf] / np.array(cells, dtype=float)
    tris = []
    for axis in range(3):
        u, w = [k for k in range(3) if k != axis]
        for side in (0, cells[axis]):
            s = [slice(None)] * 3; s[axis] = side
            q = idx[tuple(s)]            # 2-D lattice over (u, w)
            a, b, c, e = q[:-1, :-1].ravel(), q[1:, :-1].ravel(), q[1:, 1:].ravel(), q[:-1, 1:].ravel()
            t = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, e], 1)])
            # (u, w, axis) right-handed: counter-clockwise seen from +axis; flip for the low side
            # and for the (x, z) pair, which is left-handed about y.
            outward = (side != 0) != (axis == 1)
            tris.append(t if outward else t[:, [0, 2, 1]])
    return pts, np.concatenate(tris)

def city(name, slab_cells, box_cells, m, seed):
    """The city block: closed boxes on a closed slab; m points near the visible faces."""
    rng = np.random.default_rng(seed)
    verts, faces, boxes = [], [], []
    def add(lo, hi, cells):
        p, t = box(np.array(lo, float), np.array(hi, float), cells)
        t += sum(len(x) for x in verts)
        verts.append(p); faces.append(t); boxes.append((np.array(lo, float), np.array(hi, float)))
    L, cell = 144.0, 12.0
    add([0, 0, -0.5], [L, L, 0], (slab_cells, slab_cells, 1))               # the ground slab
    for gx in range(12):
        for gy in range(12):
            w, dpt, h = rng.uniform(6, 10), rng.uniform(6, 10), rng.uniform(3, 20)
            x0, y0 = gx * cell + rng.uniform(1, cell - 1 - w), gy * cell + rng.uniform(1, cell - 1 - dpt)
            add([x0, y0, 0.2], [x0 + w, y0 + dpt, 0.2 + h], box_cells)
    v = np.concatenate(verts); t = np.concatenate(faces)
    write_mesh(f"{d}/{name}-mesh.ply", v, t)
    # Points near the visible surfaces: walls and roofs of the buildings, the ground outside them.
    area = []
    for k, (lo, hi) in enumerate(boxes[1:]):
        sx, sy, sz = hi - lo
        area.append(sx * sy + 2 * (sx + sy) * sz)
    area = np.array(area); ground = L * L - sum((hi - lo)[0] * (hi - lo)[1] for lo, hi in boxes[1:])
    share_ground = ground / (ground + area.sum())
    pts = []
    ng = int(m * share_ground)
    while sum(len(p) for p in pts) < ng:                       # open ground: rejection outside footprints
        q = np.stack([rng.uniform(0, L, ng), rng.uniform(0, L, ng), np.zeros(ng)], 1)
        free = np.ones(ng, bool)
        for lo, hi in boxes[1:]:
            free &= ~((q[:, 0] >= lo[0]) & (q[:, 0] <= hi[0]) & (q[:, 1] >= lo[1]) & (q[:, 1] <= hi[1]))
        pts.append(q[free])
    pts = [np.concatenate(pts)[:ng]]
    counts = rng.multinomial(m - ng, area / area.sum())
    for (lo, hi), k in zip(boxes[1:], counts):
        sx, sy, sz = hi - lo
        fa = np.array([sx * sy, sy * sz, sy * sz, sx * sz, sx * sz])   # roof, walls -x +x -y +y
        f = rng.choice(5, k, p=fa / fa.sum()); r = rng.random((k, 3))
        q = lo + r * (hi - lo)
        q[f == 0, 2] = hi[2]; q[f == 1, 0] = lo[0]; q[f == 2, 0] = hi[0]; q[f == 3, 1] = lo[1]; q[f == 4, 1] = hi[1]
        pts.append(q)
    p = np.concatenate(pts)
    p += rng.normal(0, 0.05, p.shape)
    out = rng.random(m) < 0.03
    dirs = rng.normal(size=(out.sum(), 3)); dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    p[out] += dirs * rng.uniform(0, 3, out.sum())[:, None]
    write_cloud(f"{d}/{name}-cloud.ply", p)
    inside = np.zeros(m, bool)
    for lo, hi in boxes:
        inside |= np.all((p > lo) & (p < hi), axis=1)
    np.save(f"{d}/{name}-inside.npy", inside)
    inside_share = inside.mean()
    print(f"{name}: {len(t)} triangles, {m} points ({inside_share*100:.1f} % inside)")

print("terrain: 100352 triangles, 810000 points")
city("city", 160, (9, 9, 12), 900000, 2)
if os.environ.get("BENCH_C2M_LARGE", "1") != "0":
    # The scale case: ten million points against a million triangles.
    city("city10m", 320, (16, 16, 24), 10000000, 3)
PY

scenes="terrain city"
[ "${BENCH_C2M_LARGE:-1}" = 0 ] || scenes="$scenes city10m"
for scene in $scenes; do
  # REPS runs of each tool, in turn (this VM's timings drift by tens of percent between runs);
  # the medians are compared. The 10 M case runs once unless REPS_LARGE says otherwise.
  reps=${REPS:-3}; [ "$scene" = city10m ] && reps=${REPS_LARGE:-1}
  e2e_ours=(); e2e_cc=(); dist_ours=(); dist_cc=(); mb_ours=(); mb_cc=()
  for rep in $(seq "$reps"); do
    t0=$(date +%s.%N)
    /usr/bin/time -f "%M" -o "$dir/$scene-ours.rss" build/bench c2m --cloud "$dir/$scene-cloud.ply" --mesh "$dir/$scene-mesh.ply" \
      --out "$dir/$scene-ours.ply" > "$dir/$scene-ours.txt"
    t1=$(date +%s.%N)
    QT_QPA_PLATFORM=offscreen /usr/bin/time -f "%M" -o "$dir/$scene-cc.rss" CloudCompare -SILENT -AUTO_SAVE OFF -C_EXPORT_FMT PLY \
      -PLY_EXPORT_FMT BINARY_LE -O "$dir/$scene-cloud.ply" -O "$dir/$scene-mesh.ply" -C2M_DIST -SAVE_CLOUDS FILE "$dir/$scene-cc.ply" \
      > "$dir/$scene-cc.log" 2>&1
    t2=$(date +%s.%N)
    e2e_ours+=("$(awk "BEGIN {print $t1 - $t0}")"); e2e_cc+=("$(awk "BEGIN {print $t2 - $t1}")")
    dist_ours+=("$(sed -n 's/^time: .*distances \([0-9.]*\) s.*/\1/p' "$dir/$scene-ours.txt")")
    dist_cc+=("$(grep -o 'Time: [0-9.]*' "$dir/$scene-cc.log" | awk '{s += $2} END {print s}')")
    mb_ours+=("$(( $(tail -1 "$dir/$scene-ours.rss") / 1024 ))"); mb_cc+=("$(( $(tail -1 "$dir/$scene-cc.rss") / 1024 ))")
  done
  if [ "$reps" = 1 ]; then echo "== $scene (one run of each tool)"; else echo "== $scene ($reps runs of each tool, medians compared)"; fi
  grep -E "^(mesh|signed)" "$dir/$scene-ours.txt"
  join() { local IFS=,; echo "$*"; }
  /usr/bin/python3 - "$dir" "$scene" "$(join "${e2e_ours[@]}")" "$(join "${e2e_cc[@]}")" "$(join "${dist_ours[@]}")" "$(join "${dist_cc[@]}")" \
    "$(join "${mb_ours[@]}")" "$(join "${mb_cc[@]}")" <<'PY'
import os, statistics, sys, numpy as np
d, scene = sys.argv[1], sys.argv[2]
e2e_ours, e2e_cc, dist_ours, dist_cc, mb_ours, mb_cc = ([float(x) for x in a.split(",")] for a in sys.argv[3:])
med = statistics.median
show = lambda v, f="{:.3f}": " / ".join(f.format(x) for x in v)
print(f"end to end: bench c2m {show(e2e_ours, '{:.2f}')} s, CloudCompare {show(e2e_cc, '{:.2f}')} s")
print(f"distance computation: bench c2m {show(dist_ours)} s (tree, pseudo-normals and queries), CloudCompare {show(dist_cc, '{:.2f}')} s (approximate + exact pass)")
print(f"peak memory: bench c2m {max(mb_ours):.0f} MB, CloudCompare {max(mb_cc):.0f} MB")
def scalar(path):
    with open(path, "rb") as f:
        head = b""
        while not head.endswith(b"end_header\n"): head += f.readline()
        props = [l.split()[-1].decode() for l in head.splitlines() if l.startswith(b"property")]
        data = np.frombuffer(f.read(), dtype="<f4").reshape(-1, len(props))
    return data[:, 3]
a, b = scalar(f"{d}/{scene}-ours.ply"), scalar(f"{d}/{scene}-cc.ply")
diff = np.abs(np.abs(a) - np.abs(b))
e2e, dist = med(e2e_cc) / med(e2e_ours), med(dist_cc) / max(med(dist_ours), 0.0005)
ours_mb, cc_mb = max(mb_ours), max(mb_cc)
print(f"ratio CloudCompare/bench (medians): end to end {e2e:.2f}, distances alone {dist:.2f}")
if len(dist_ours) > 1:  # the fastest run of each: this VM's noise only ever adds time (reported; the targets use the medians)
    print(f"ratio of the fastest runs: end to end {min(e2e_cc) / min(e2e_ours):.2f}, distances alone {min(dist_cc) / max(min(dist_ours), 0.0005):.2f}")
if scene != "city10m":  # the issue's targets (#19); the 10 M case is reported, not targeted
    met = lambda ok: "met" if ok else "NOT met"
    print(f"targets: end to end {e2e:.2f}x (>= 3x: {met(e2e >= 3)}), distances {dist:.2f}x (>= 5x: {met(dist >= 5)}), "
          f"memory {ours_mb:.0f} / {cc_mb:.0f} MB (<= CloudCompare's: {met(ours_mb <= cc_mb)})")
print(f"largest per-point difference of |d| {diff.max():.3g} m (mean {diff.mean():.3g}); signs differ on {int(((a < 0) != (b < 0)).sum())} points")
truth = f"{d}/{scene}-inside.npy"
if os.path.exists(truth):
    inside = np.load(truth)
    keep = (np.abs(a) > 1e-6) & (np.abs(b) > 1e-6)
    wa, wb = ((a < 0) != inside) & keep, ((b < 0) != inside) & keep
    print(f"signed against the truth (inside a solid = negative) on {int(keep.sum())} points: bench c2m {int(wa.sum())}, CloudCompare {int(wb.sum())}")
PY
done
