#!/usr/bin/env python3
"""An independent evaluator, written from the published definitions (evo's "evo mode", TUM's
evaluate_ate.py association, the KITTI odometry devkit's segment metric, rpg's sub-trajectories)
in numpy, for the tests that check `bench eval` on every clone (#45): the reference trajectory
pairs of ../shared are real data checked against the real tools' printed figures when present;
these generated pairs are checked against this second computation everywhere. It shares no code
with src/core (other language, other algorithms where there is a choice: eigen-decomposition of
the rotation for angles, an SVD per fit, explicit loops), so one bug is not in both."""
import math

import numpy as np


def quat_to_R(qx, qy, qz, qw):
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def read_tum(path):
    stamps, poses = [], []
    for line in open(path):
        f = line.split()
        if not f or f[0].startswith("#"):
            continue
        v = [float(x) for x in f]
        T = np.eye(4)
        T[:3, :3] = quat_to_R(*v[4:8])
        T[:3, 3] = v[1:4]
        stamps.append(v[0])
        poses.append(T)
    return np.array(stamps), poses


def read_kitti(path):
    poses = []
    for line in open(path):
        v = [float(x) for x in line.split()]
        if len(v) != 12:
            continue
        T = np.eye(4)
        T[:3, :4] = np.array(v).reshape(3, 4)
        poses.append(T)
    return poses


def angle(R):
    """Rotation angle from the axis-angle of R's rotation: arccos of (trace - 1) / 2, taken through
    atan2 of the skew part for accuracy near 0 and pi."""
    s = 0.5 * np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    c = 0.5 * (np.trace(R) - 1.0)
    return math.atan2(s, c)


def ypr(R):
    return (math.atan2(R[1, 0], R[0, 0]), math.asin(max(-1.0, min(1.0, -R[2, 0]))), math.atan2(R[2, 1], R[2, 2]))


def associate_evo(ts_gt, ts_est, max_diff):
    """evo: for each stamp of the shorter trajectory, the nearest of the other (the first on ties)
    when within max_diff; not one-to-one."""
    pairs = []
    if len(ts_est) > len(ts_gt):
        for i, t in enumerate(ts_gt):
            j = int(np.argmin(np.abs(ts_est - t)))
            if abs(ts_est[j] - t) <= max_diff:
                pairs.append((i, j))
    else:
        for j, t in enumerate(ts_est):
            i = int(np.argmin(np.abs(ts_gt - t)))
            if abs(ts_gt[i] - t) <= max_diff:
                pairs.append((i, j))
    return pairs


def associate_tum(ts_gt, ts_est, max_diff):
    """TUM's associate.py: every pair strictly within max_diff, by distance, taken greedily."""
    cand = sorted((abs(a - b), ia, ib) for ia, a in enumerate(ts_gt) for ib, b in enumerate(ts_est) if abs(a - b) < max_diff)
    used_a, used_b, out = set(), set(), []
    for _, ia, ib in cand:
        if ia in used_a or ib in used_b:
            continue
        used_a.add(ia)
        used_b.add(ib)
        out.append((ia, ib))
    return sorted(out)


def umeyama(x, y, with_scale):
    """Least-squares y ~ s R x + t (Umeyama 1991); x, y: 3 x n."""
    mx, my = x.mean(axis=1, keepdims=True), y.mean(axis=1, keepdims=True)
    xc, yc = x - mx, y - my
    n = x.shape[1]
    cov = yc @ xc.T / n
    U, D, Vt = np.linalg.svd(cov)
    S = np.eye(3)
    if np.linalg.det(U) * np.linalg.det(Vt) < 0:
        S[2, 2] = -1
    R = U @ S @ Vt
    s = np.trace(np.diag(D) @ S) / (np.sum(xc * xc) / n) if with_scale else 1.0
    t = my - s * R @ mx
    return s, R, t.ravel()


def stats(v):
    v = np.asarray(v, dtype=float)
    return {"rmse": math.sqrt(np.mean(v * v)), "mean": float(np.mean(v)), "median": float(np.median(v)), "std": float(np.std(v)),
            "min": float(np.min(v)), "max": float(np.max(v))}


def rel(a, b):
    return np.linalg.inv(a) @ b


def rpe_pairs(est, delta, unit, all_pairs, rel_tol=0.1):
    n = len(est)
    if unit == "frames":
        d = int(delta)
        return [(i, i + d) for i in (range(n - d) if all_pairs else range(0, n - d, d))]
    pos = np.array([p[:3, 3] for p in est])
    dist = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pos, axis=0), axis=1))])
    if all_pairs:
        out = []
        for i in range(n - 1):
            err = np.abs((dist[i + 1:] - dist[i]) - delta)
            k = int(np.argmin(err))
            if err[k] <= rel_tol * delta:
                out.append((i, i + 1 + k))
        return out
    ids, path = [], 0.0
    for i in range(n):
        if i > 0:
            path += np.linalg.norm(pos[i] - pos[i - 1])
        if path >= delta:
            ids.append(i)
            path = 0.0
    return list(zip(ids[:-1], ids[1:]))


def evaluate(gt_stamps, gt, est_stamps, est, alignment="sim3", association="evo", max_diff=0.01, n_to_align=-1, delta=1, unit="frames",
             all_pairs=False):
    if association == "index":
        pairs = [(i, i) for i in range(min(len(gt), len(est)))]
    elif association == "tum":
        pairs = associate_tum(np.asarray(gt_stamps), np.asarray(est_stamps), max_diff)
    else:
        pairs = associate_evo(np.asarray(gt_stamps), np.asarray(est_stamps), max_diff)
    G = [gt[i] for i, _ in pairs]
    E = [est[j] for _, j in pairs]
    n = len(G)
    s, R, t = 1.0, np.eye(3), np.zeros(3)
    if alignment != "none":
        k = n if n_to_align < 0 else min(n_to_align, n)
        x = np.array([p[:3, 3] for p in E[:k]]).T
        y = np.array([p[:3, 3] for p in G[:k]]).T
        s, R, t = umeyama(x, y, alignment == "sim3")
    A = []
    for p in E:
        q = np.eye(4)
        q[:3, :3] = R @ p[:3, :3]
        q[:3, 3] = s * R @ p[:3, 3] + t
        A.append(q)
    trans = [np.linalg.norm(G[i][:3, 3] - A[i][:3, 3]) for i in range(n)]
    rots = [math.degrees(angle(G[i][:3, :3].T @ A[i][:3, :3])) for i in range(n)]
    errs = [ypr(rel(G[i], A[i])[:3, :3]) for i in range(n)]
    rp = rpe_pairs(A, delta, unit, all_pairs)
    rpe_t, rpe_r = [], []
    for i, j in rp:
        Ei = rel(rel(G[i], G[j]), rel(A[i], A[j]))
        rpe_t.append(np.linalg.norm(Ei[:3, 3]))
        rpe_r.append(math.degrees(angle(Ei[:3, :3])))
    out = {
        "matched": n, "scale": s, "ape_t": stats(trans), "ape_r": stats(rots), "last_t": trans[-1], "last_r": rots[-1],
        "last_yaw": math.degrees(abs(errs[-1][0])), "last_pitch": math.degrees(abs(errs[-1][1])), "last_roll": math.degrees(abs(errs[-1][2])),
        "pair_t": float(np.mean(trans)), "pair_r": float(np.mean(rots)),
        "pair_yaw": math.degrees(np.mean([abs(e[0]) for e in errs])), "pair_pitch": math.degrees(np.mean([abs(e[1]) for e in errs])),
        "pair_roll": math.degrees(np.mean([abs(e[2]) for e in errs])), "rpe_pairs": len(rp),
    }
    if rp:
        out["rpe_t"] = stats(rpe_t)
        out["rpe_r"] = stats(rpe_r)
    return out


def kitti_segments(gt, est, lengths=(100, 200, 300, 400, 500, 600, 700, 800), step=10):
    """The KITTI odometry devkit's errors: per segment of each length starting every `step`
    frames, |t(E)| / length and angle(R(E)) / length, E = (est_a^-1 est_b)^-1 (gt_a^-1 gt_b)."""
    pos = np.array([p[:3, 3] for p in gt])
    dist = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pos, axis=0), axis=1))])
    t_err, r_err = [], []
    for first in range(0, len(gt), step):
        for L in lengths:
            last = next((i for i in range(first, len(gt)) if dist[i] > dist[first] + L), -1)
            if last < 0:
                continue
            E = np.linalg.inv(rel(est[first], est[last])) @ rel(gt[first], gt[last])
            d = 0.5 * (E[0, 0] + E[1, 1] + E[2, 2] - 1.0)
            r_err.append(math.acos(max(min(d, 1.0), -1.0)) / L)
            t_err.append(np.linalg.norm(E[:3, 3]) / L)
    return {"segments": len(t_err), "t_percent": 100 * float(np.mean(t_err)), "r_deg_per_m": math.degrees(float(np.mean(r_err)))}
