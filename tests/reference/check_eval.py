#!/usr/bin/env python3
"""check_eval.py BENCH: `bench eval --json` on generated trajectory pairs against the independent
evaluator (tests/reference/evaluator.py), every figure to 1e-9 relative (1e-12 absolute), on every
clone: alignment sim3 / se3 / none, association evo / tum (a pair exactly max_diff apart, which
evo keeps and TUM's strict test drops) / index, n_to_align, RPE in frames and in metres, its
consecutive and all-pairs modes, last-pose and pairwise errors with rotation errors of both signs
about every axis, rpg's sub-trajectory errors with the yaw in the world frame, and the KITTI
devkit's segment metric on a generated drive longer than 800 m. Exit 0 when all agree; else the
first differences."""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import evaluator as ref  # noqa: E402

BENCH = sys.argv[1]
rng = np.random.default_rng(7)
failures = []


def rot(axis, a):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K


def quat(R):
    w = math.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return x, y, z, w


def walk(n, step=0.1, dt=0.1):
    stamps, poses = [], []
    p, R = np.zeros(3), np.eye(3)
    for i in range(n):
        p = p + step * np.array([1.0, 0.6 * math.sin(0.1 * i), 0.3 * math.cos(0.07 * i)]) + 0.02 * rng.normal(size=3)
        R = R @ rot(rng.normal(size=3), 0.04 * rng.normal())
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, p
        stamps.append(1000 + i * dt)
        poses.append(T)
    return stamps, poses


def estimate(stamps, poses, noise=0.01, turn=0.01, drop=0.1, jitter=0.002, scale=0.7):
    """The truth in another frame and scale, with position noise, small turns about every axis in
    both directions, dropped frames and stamps off by a little."""
    S = rot([0.3, -1, 0.5], 0.9)
    t0 = np.array([2.0, -1.0, 0.5])
    out_s, out_p = [], []
    for t, T in zip(stamps, poses):
        if rng.random() < drop:
            continue
        Q = np.eye(4)
        Q[:3, :3] = S @ T[:3, :3] @ rot(rng.normal(size=3), turn * rng.normal())
        Q[:3, 3] = scale * S @ (T[:3, 3] + noise * rng.normal(size=3)) + t0
        out_s.append(t + jitter * rng.uniform(-1, 1))
        out_p.append(Q)
    return out_s, out_p


def write_tum(path, stamps, poses):
    with open(path, "w") as f:
        for t, T in zip(stamps, poses):
            x, y, z, w = quat(T[:3, :3])
            f.write("%.9f %.12f %.12f %.12f %.15f %.15f %.15f %.15f\n" % (t, T[0, 3], T[1, 3], T[2, 3], x, y, z, w))


def write_kitti(path, poses):
    with open(path, "w") as f:
        for T in poses:
            f.write(" ".join("%.12e" % v for v in T[:3, :4].ravel()) + "\n")


def bench_eval(gt, est, *flags):
    r = subprocess.run([BENCH, "eval", "--gt", gt, "--est", est, "--json", *flags], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("bench eval %s failed: %s" % (" ".join(flags), r.stderr))
    return json.loads(r.stdout)


def close(name, got, want, rel=1e-9, absolute=1e-12):
    if not (abs(got - want) <= absolute + rel * abs(want)):
        failures.append("%s: bench %.15g, reference %.15g" % (name, got, want))


def compare(case, j, r):
    close(case + " matched", j["association"]["matched"], r["matched"], 0, 0)
    close(case + " scale", j["alignment"]["scale"], r["scale"])
    for k in ("rmse", "mean", "median", "std", "min", "max"):
        close(case + " ape.translation." + k, j["ape"]["translation_m"][k], r["ape_t"][k])
        close(case + " ape.rotation." + k, j["ape"]["rotation_deg"][k], r["ape_r"][k], 1e-8, 1e-9)
    close(case + " last_pose.translation", j["last_pose"]["translation_m"], r["last_t"])
    for a, b in (("rotation_deg", "last_r"), ("yaw_deg", "last_yaw"), ("pitch_deg", "last_pitch"), ("roll_deg", "last_roll")):
        close(case + " last_pose." + a, j["last_pose"][a], r[b], 1e-8, 1e-9)
    close(case + " pairwise.translation", j["pairwise"]["translation_m"], r["pair_t"])
    for a, b in (("rotation_deg", "pair_r"), ("yaw_deg", "pair_yaw"), ("pitch_deg", "pair_pitch"), ("roll_deg", "pair_roll")):
        close(case + " pairwise." + a, j["pairwise"][a], r[b], 1e-8, 1e-9)
    close(case + " rpe.pairs", j["rpe"]["pairs"], r["rpe_pairs"], 0, 0)
    if "rpe_t" in r:
        for k in ("rmse", "mean", "median", "max"):
            close(case + " rpe.translation." + k, j["rpe"]["translation_m"][k], r["rpe_t"][k])
            close(case + " rpe.rotation." + k, j["rpe"]["rotation_deg"][k], r["rpe_r"][k], 1e-8, 1e-9)


def subtrajectory_yaw(gt, est, length):
    """rpg_trajectory_evaluation's relative errors over `length` metres of the ground truth's path:
    for each start, the end whose path length is nearest (the first on ties) within 0.2 length;
    translation |t(E)| and the yaw of E turned into the world frame at the end, E as the RPE's."""
    pos = np.array([p[:3, 3] for p in gt])
    d = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pos, axis=0), axis=1))])
    t_err, yaw = [], []
    for i in range(len(gt)):
        err = np.abs(d - (d[i] + length))
        err[:i] = np.inf
        j = int(np.argmin(err))
        if not err[j] < 0.2 * length:
            continue
        E = ref.rel(ref.rel(gt[i], gt[j]), ref.rel(est[i], est[j]))
        Rj = est[j][:3, :3]
        Ew = Rj @ E[:3, :3] @ Rj.T
        t_err.append(np.linalg.norm(E[:3, 3]))
        yaw.append(math.degrees(abs(ref.ypr(Ew)[0])))
    return t_err, yaw


with tempfile.TemporaryDirectory() as tmp:
    gs, gp = walk(300)
    es, ep = estimate(gs, gp)
    gt_f, est_f = os.path.join(tmp, "gt.txt"), os.path.join(tmp, "est.txt")
    write_tum(gt_f, gs, gp)
    write_tum(est_f, es, ep)
    # What the files hold (printed with 9-15 decimals) is what both evaluate.
    Gs, G = ref.read_tum(gt_f)
    Es, E = ref.read_tum(est_f)
    cases = [
        ("sim3", [], {}),
        ("se3", ["--align", "se3"], {"alignment": "se3"}),
        ("none", ["--align", "none"], {"alignment": "none"}),
        ("n_to_align 25", ["--n-to-align", "25"], {"n_to_align": 25}),
        ("tum association", ["--association", "tum", "--max-diff", "0.02"], {"association": "tum", "max_diff": 0.02}),
        ("rpe 3 frames", ["--delta", "3"], {"delta": 3}),
        ("rpe 2 frames, all pairs", ["--delta", "2", "--all-pairs"], {"delta": 2, "all_pairs": True}),
        ("rpe 1.5 m", ["--delta", "1.5", "--delta-unit", "m"], {"delta": 1.5, "unit": "m"}),
        ("rpe 1 m, all pairs", ["--delta", "1", "--delta-unit", "m", "--all-pairs"], {"delta": 1.0, "unit": "m", "all_pairs": True}),
    ]
    for name, flags, opts in cases:
        compare(name, bench_eval(gt_f, est_f, *flags), ref.evaluate(Gs, G, Es, E, **opts))
    # Index association: the files as they are, pose i against pose i.
    compare("index association", bench_eval(gt_f, est_f, "--association", "index"), ref.evaluate(Gs, G, Es, E, association="index"))

    # A pair exactly max_diff apart: evo keeps it (<=), TUM's associate.py drops it (<).
    b_gt, b_est = os.path.join(tmp, "b_gt.txt"), os.path.join(tmp, "b_est.txt")
    bs = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    write_tum(b_gt, bs, gp[:6])
    write_tum(b_est, [1.0, 2.0, 3.5, 4.0, 5.0, 6.0], ep[:6])  # 3.5 is 0.5 from 3 and from 4: both taken or neither
    for mode in ("evo", "tum"):
        j = bench_eval(b_gt, b_est, "--association", mode, "--max-diff", "0.5")
        bg, bG = ref.read_tum(b_gt)
        be, bE = ref.read_tum(b_est)
        want = len((ref.associate_evo if mode == "evo" else ref.associate_tum)(bg, be, 0.5))
        close("boundary pair, %s association" % mode, j["association"]["matched"], want, 0, 0)
    if len(ref.associate_evo(np.array(bs), np.array([1, 2, 3.5, 4, 5, 6.0]), 0.5)) == len(ref.associate_tum(np.array(bs), np.array([1, 2, 3.5, 4, 5, 6.0]), 0.5)):
        failures.append("the boundary case does not tell evo's <= from TUM's <")

    # rpg's sub-trajectory errors at 5 m: translation and the yaw in the world frame.
    j = bench_eval(gt_f, est_f, "--lengths", "5")
    r = ref.evaluate(Gs, G, Es, E)
    pairs = ref.associate_evo(Gs, Es, 0.01)
    Gm = [G[i] for i, _ in pairs]
    s, R, t = ref.umeyama(np.array([E[k][:3, 3] for _, k in pairs]).T, np.array([g[:3, 3] for g in Gm]).T, True)
    Am = []
    for _, k in pairs:
        q = np.eye(4)
        q[:3, :3] = R @ E[k][:3, :3]
        q[:3, 3] = s * R @ E[k][:3, 3] + t
        Am.append(q)
    te, ye = subtrajectory_yaw(Gm, Am, 5.0)
    L = j["relative_lengths"][0]
    close("rpg 5 m pairs", L["pairs"], len(te), 0, 0)
    close("rpg 5 m translation mean", L["translation_m"]["mean"], float(np.mean(te)))
    close("rpg 5 m yaw mean (world frame)", L["yaw_deg"]["mean"], float(np.mean(ye)), 1e-8, 1e-9)

    # KITTI segments on a drive of about 1.2 km (KITTI files: no stamps, index association).
    ks, kp = walk(1200, step=1.0)
    _, kq = estimate(ks, kp, noise=0.3, turn=0.002, drop=0, jitter=0, scale=1.0)
    k_gt, k_est = os.path.join(tmp, "k_gt.txt"), os.path.join(tmp, "k_est.txt")
    write_kitti(k_gt, kp)
    write_kitti(k_est, kq)
    j = bench_eval(k_gt, k_est, "--kitti-segments", "--align", "none")
    kr = ref.kitti_segments(ref.read_kitti(k_gt), ref.read_kitti(k_est))
    close("kitti segments", j["kitti_segments"]["segments"], kr["segments"], 0, 0)
    close("kitti translation %", j["kitti_segments"]["translation_percent"], kr["t_percent"])
    close("kitti rotation deg/m", j["kitti_segments"]["rotation_deg_per_m"], kr["r_deg_per_m"])
    if kr["segments"] < 100:
        failures.append("the generated drive gives only %d KITTI segments" % kr["segments"])

if failures:
    print("check_eval: %d figure(s) differ from the independent evaluator:" % len(failures))
    for f in failures[:40]:
        print("  " + f)
    sys.exit(1)
print("check_eval: every figure of bench eval equals the independent evaluator's (%d cases)" % (len(cases) + 5))
