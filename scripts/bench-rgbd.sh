#!/usr/bin/env bash
# Benchmark: the RGB-D variant on the 600 7-Scenes frames, on the synthetic room (600 frames of a
# hand-held walk with loops, Kinect-like depth: bench synth --scene room) and on the synthetic corridor
# (noise-free, with depth noise, and with depth from a camera 25 mm beside the colour one, without
# and with noise: read as if registered and with the offset estimated from the data), with and without its keyframe bundle adjustment and with
# K = 0 / 10 previous keyframes, beside Open3D's RGB-D odometry, the monocular SfM baseline and COLMAP on the same frames
# (configs/rgbd.yaml; COLMAP on every 4th 7-Scenes frame). Prints ATE rmse after Sim(3) (mean ±
# std over the repeats), frames per second end to end, the per-stage split, and the two targets
# of #18: RGB-D ATE <= 0.8x the monocular one on the same 7-Scenes frames, >= 45 frames/s; and #46's
# halves: the RGB-D setting chosen on one half of the 7-Scenes frames, reported on the other, both
# ways round (ATE <= 0.8x the monocular, RPE <= Open3D's, >= 60 frames/s).
# SKIP_COLMAP=1 / SKIP_SFM=1 / SKIP_OPEN3D=1 leave those out; DATASETS=7scenes-a,7scenes-b runs those datasets
# only; REPEATS=N (default 1) runs seeds 1..N. Needs
# ../shared (or BENCH_SHARED_DIR) for 7-Scenes.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
out=${BENCH_RESULTS:-results}
cfg=$(mktemp --suffix=.yaml)
trap 'rm -f "$cfg"' EXIT
/usr/bin/python3 - configs/rgbd.yaml "$cfg" "${REPEATS:-1}" "${SKIP_COLMAP:-0}" "${SKIP_SFM:-0}" "$out" "${SKIP_OPEN3D:-0}" "${DATASETS:-}" <<'PY'
import sys, yaml
src, dst, repeats, skip_colmap, skip_sfm, out, skip_open3d, datasets = sys.argv[1:]
c = yaml.safe_load(open(src))
c["output"], c["repeats"] = out, int(repeats)
skip = {n for n, s in (("colmap", skip_colmap), ("sfm", skip_sfm), ("open3d", skip_open3d)) if s == "1"}
if datasets:  # DATASETS=a,b: those datasets only (a pipeline limited to others is left out)
    wanted = datasets.split(",")
    unknown = [d for d in wanted if d not in [x["name"] for x in c["datasets"]]]
    if unknown: sys.exit(f"bench-rgbd.sh: DATASETS names {', '.join(unknown)}: not in configs/rgbd.yaml")
    c["datasets"] = [x for x in c["datasets"] if x["name"] in wanted]
kept = []
for p in c["pipelines"]:
    if p["name"] in skip: continue
    if "only" in p:
        p["only"] = [d for d in p["only"] if d in [x["name"] for x in c["datasets"]]]
        if not p["only"]: continue
    kept.append(p)
c["pipelines"] = kept
yaml.safe_dump(c, open(dst, "w"), sort_keys=False)
PY
build/bench run "$cfg" > "$out/bench-rgbd.log" 2>&1 || true   # failed cells still give a table
echo "== configs/rgbd.yaml (the run's log: $out/bench-rgbd.log)"
/usr/bin/python3 - "$out/rgbd" <<'PY'
import glob, json, statistics, sys
run = sys.argv[1]
s = json.load(open(f"{run}/summary.json"))
def ms(v):
    return (statistics.mean(v), statistics.stdev(v) if len(v) > 1 else 0.0) if v else (float("nan"), 0.0)
print(f'{"dataset":20} {"pipeline":10} {"runs":>4} {"frames":>7} {"ATE sim3 cm":>14} {"fps":>12}  stages of rep-0 (ms/frame)')
ate, frames, fps = {}, {}, {}
for r in s["rows"]:
    d, p = r["dataset"], r["pipeline"]
    reps = sorted(glob.glob(f"{run}/runs/{d}/{p}/rep-*/metrics.json"))
    ms_ = [json.load(open(f)) for f in reps]
    ok = [m for m in ms_ if m["status"] == "ok"]
    if not ok:
        print(f'{d:20} {p:10} FAILED: {(ms_[0].get("error", "") if ms_ else "no run")[:70]}')
        continue
    a = ms([100 * m["eval"]["ape"]["translation_m"]["rmse"] for m in ok])
    f = ms([m["frames"]["total"] / m["timing"]["wall_s"] for m in ok])
    ate[(d, p)] = a[0]
    fps[(d, p)] = f[0]
    n = ok[0]["frames"]["total"]
    frames[(d, p)] = n  # the frames this cell ran on: a comparison names them (every 4th frame is another cell)
    split = " ".join(f"{k} {1000*v/n:.1f}" for k, v in ok[0]["timing"].get("stages_s", {}).items())
    print(f'{d:20} {p:10} {len(ok):4d} {n:7d} {a[0]:7.2f} ± {a[1]:4.2f} {f[0]:6.1f} ± {f[1]:3.1f}  {split}')
def rpe(d, p):
    v = [json.load(open(f)) for f in sorted(glob.glob(f"{run}/runs/{d}/{p}/rep-*/metrics.json"))]
    v = [m["eval"]["rpe"]["translation_m"]["rmse"] for m in v if m["status"] == "ok"]
    return statistics.mean(v) if v else None
for d in ("7scenes-redkitchen", "7scenes-a", "7scenes-b", "room", "corridor", "corridor-dn"):
    if (d, "rgbd") in ate and (d, "open3d") in ate:
        a, b = rpe(d, "rgbd"), rpe(d, "open3d")
        print(f'{d} ({frames[(d, "rgbd")]} frames): rgbd / open3d ATE = {ate[(d, "rgbd")] / ate[(d, "open3d")]:.2f}, '
              f'RPE per frame {1000*a:.2f} / {1000*b:.2f} mm = {a / b:.2f} (target <= 1)')
for d in ("7scenes-redkitchen", "7scenes-a", "7scenes-b", "7scenes-stride4", "room", "corridor", "corridor-dn"):
    if (d, "rgbd") in ate and (d, "sfm") in ate:
        print(f'{d} (rgbd on {frames[(d, "rgbd")]} frames, sfm on {frames[(d, "sfm")]}): rgbd / sfm ATE = '
              f'{ate[(d, "rgbd")] / ate[(d, "sfm")]:.2f} (target <= 0.8 on 7-Scenes)')
# The halves (#46 item 2): the RGB-D setting chosen on one half of the 7-Scenes frames (the rgbd*
# cell with the lowest ATE there) is reported on the other half, both ways round, against the
# targets: ATE <= 0.8x the monocular baseline's, RPE <= Open3D's, >= 60 frames/s.
def against(d, p):
    out = [f'ATE {ate[(d, p)]:.2f} cm']
    out.append(f'{ate[(d, p)] / ate[(d, "sfm")]:.2f}x sfm (target <= 0.8)' if (d, "sfm") in ate else "sfm FAILED or not run: no ratio")
    a, b = rpe(d, p), rpe(d, "open3d") if (d, "open3d") in ate else None
    out.append(f'RPE {1000*a:.2f} mm, {a / b:.2f}x open3d (target <= 1)' if b else "open3d FAILED or not run: no RPE ratio")
    out.append(f'{fps[(d, p)]:.1f} frames/s (target >= 60)')
    return ", ".join(out)
halves = ("7scenes-a", "7scenes-b")
variants = sorted({p for (d, p) in ate if d in halves and p.startswith("rgbd")})
for chosen_on, reported_on in (halves, halves[::-1]):
    if chosen_on not in {d for d, _ in frames}:
        continue
    both = [p for p in variants if (chosen_on, p) in ate and (reported_on, p) in ate]
    if not both:
        print(f'halves: chosen on {chosen_on}: FAILED (no rgbd setting ran on both halves)')
        continue
    best = min(both, key=lambda p: ate[(chosen_on, p)])
    print(f'halves: chosen on {chosen_on} ({ate[(chosen_on, best)]:.2f} cm there, of {len(both)}): {best}; '
          f'on {reported_on} ({frames[(reported_on, best)]} frames): {against(reported_on, best)}')
for d in halves:
    if (d, "rgbd") in ate:
        print(f'halves: the default (rgbd) on {d} ({frames[(d, "rgbd")]} frames): {against(d, "rgbd")}')
# The error two different pipelines share on a dataset (each trajectory's position errors after its
# own alignment, frame by frame: the root of the mean of their dot products): what is left when each
# pipeline's own errors, independent of the other's, average out — the ground truth's own error (or
# the camera's, which every pipeline shares). An ATE near it cannot be told apart from another near
# it; a target below it cannot be met by any method whose errors are its own.
def errors(d, p):
    f = f"{run}/runs/{d}/{p}/rep-0"
    try:
        est, gt = (open(f"{f}/{n}").read().split("\n") for n in ("trajectory_aligned.txt", "groundtruth_matched.txt"))
    except OSError:
        return None
    rows = lambda lines: [list(map(float, l.split())) for l in lines if l.strip() and not l.startswith("#")]
    return {round(a[0], 6): [a[i] - b[i] for i in (1, 2, 3)] for a, b in zip(rows(est), rows(gt))}
for d in ("7scenes-a", "7scenes-b", "room"):
    pairs = [(a, b) for a, b in (("rgbd", "sfm"), ("rgbd", "open3d"), ("sfm", "open3d")) if (d, a) in ate and (d, b) in ate]
    shared = []
    for a, b in pairs:
        ea, eb = errors(d, a), errors(d, b)
        if ea is None or eb is None:
            shared.append(f'{a}/{b} FAILED (no aligned trajectory of rep-0 for {a if ea is None else b})')
            continue
        common = sorted(set(ea) & set(eb))
        if not common:
            shared.append(f'{a}/{b} FAILED (no frame both estimated)')
            continue
        dot = statistics.mean(sum(x * y for x, y in zip(ea[k], eb[k])) for k in common)
        shared.append(f'{a}/{b} {1000 * dot ** 0.5:.1f} mm' if dot > 0 else f'{a}/{b} none')
    if shared:
        print(f'{d}: the error pipelines share (rep-0, on the frames both estimated): {", ".join(shared)}')
for d, what in (("corridor-off", ""), ("corridor-offdn", ", depth noise 5 mm at 1 m")):
    if (d, "rgbd") in ate and (d, "rgbd-offset") in ate:
        e = [json.load(open(f))["extra"].get("depth_offset_m") for f in sorted(glob.glob(f"{run}/runs/{d}/rgbd-offset/rep-*/metrics.json"))]
        e = ", ".join(f"({1000*v[0]:.1f}, {1000*v[1]:.1f})" for v in e if v)
        print(f'{d} (depth camera 25 mm right, not registered{what}): rgbd {10*ate[(d, "rgbd")]:.2f} mm as if registered, '
              f'{10*ate[(d, "rgbd-offset")]:.2f} mm with the offset estimated: {e} mm (truth (25.0, 0.0))')
if ("corridor-dn", "rgbd") in ate and ("corridor", "sfm") in ate:
    print(f'corridor-dn rgbd {10*ate[("corridor-dn", "rgbd")]:.2f} mm vs noise-free monocular {10*ate[("corridor", "sfm")]:.2f} mm (target: <=)')
PY
