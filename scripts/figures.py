#!/usr/bin/python3
"""Figures of a results folder (Debian's python3-matplotlib): grouped bar charts per metric
(datasets x pipelines, error bars from repeats), top-view trajectory overlays after alignment,
translation error over time, cumulative time per registered camera, the C2M histogram with the cumulative share and the Table-1
thresholds, box plots of the relative error per sub-trajectory length (runs evaluated with relative_lengths), and
ATE against each swept parameter of a parameter sweep with 95 % CI bands, and the robustness curves of perturbed
datasets (ATE and registered fraction against each perturbation's level, one line per pipeline, ringed where it
breaks). PDF and PNG, deterministic, sized for a two-column paper (3.4 in wide).

usage: scripts/figures.py RESULTS_DIR [OUT_DIR] [REPORT_JSON]   (default OUT_DIR: RESULTS_DIR/figures)
REPORT_JSON: `bench report --format json` of the same folder (bench report --figures passes it); the sweep and
robustness figures (which settings count, the break levels) come from it.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams.update({"font.size": 7, "axes.titlesize": 7, "legend.fontsize": 6, "figure.dpi": 200,
                     "svg.hashsalt": "bench", "pdf.compression": 6, "lines.linewidth": 0.8})
METRICS = [("ate_rmse", "ATE rmse (m)"), ("last_translation", "Last-pose translation error (m)"),
           ("last_yaw", "Last-pose yaw error (deg)"), ("last_pitch", "Last-pose pitch error (deg)"),
           ("last_roll", "Last-pose roll error (deg)"),
           ("pairwise_translation", "Pairwise translation error (m)"), ("pairwise_yaw", "Pairwise yaw error (deg)"),
           ("pairwise_pitch", "Pairwise pitch error (deg)"), ("pairwise_roll", "Pairwise roll error (deg)"),
           ("wall_time", "Computation time (s)")]


def save(fig, out, name, made, drawn=True):
    """Writes the figure as PDF and PNG and adds its name to `made`; only closes it when nothing was drawn."""
    if not drawn:
        plt.close(fig)
        return
    fig.tight_layout()
    for ext in ("pdf", "png"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), metadata={"CreationDate": None} if ext == "pdf" else None)
    plt.close(fig)
    made.append(name)


def label(ax, xlabel, ylabel, title, legend=True):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    if legend:
        ax.legend(frameon=False)


def first_run(run_dir, d, p):
    """The folder of a cell's first repeat (the per-run figures show one run)."""
    return os.path.join(run_dir, "runs", d, p, "rep-0")


def first_metrics(run_dir, d, p):
    """metrics.json of a cell's first repeat, or None when it has none."""
    path = os.path.join(first_run(run_dir, d, p), "metrics.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def load_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                rows.append([float(x) for x in line.split()])
    return rows


def bars(summary, out):
    ds, ps = summary["datasets"], summary["pipelines"]
    rows = {(r["dataset"], r["pipeline"]): r for r in summary["rows"]}
    made = []
    for key, title in METRICS:
        if not any(key in r["metrics"] for r in summary["rows"]):
            continue
        fig, ax = plt.subplots(figsize=(3.4, 2.0))
        width = 0.8 / max(1, len(ps))
        for k, p in enumerate(ps):
            xs, ys, es, failed = [], [], [], []
            for i, d in enumerate(ds):
                r = rows.get((d, p))
                if r and r["ok"] and key in r["metrics"]:
                    xs.append(i + k * width)
                    ys.append(r["metrics"][key]["mean"])
                    es.append(r["metrics"][key]["std"])
                elif r:
                    failed.append(i + k * width)
            ax.bar(xs, ys, width, yerr=es, capsize=1.5, label=p)
            for x in failed:  # a failed cell is marked, never drawn as zero
                ax.text(x, 0, "×", ha="center", va="bottom", color="red")
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(ds))])
        ax.set_xticklabels(ds, rotation=20, ha="right")
        ax.set_ylabel(title)
        ax.legend(frameon=False)
        save(fig, out, f"bars_{key}", made)
    return made


def trajectories(run_dir, summary, out):
    made = []
    for d in summary["datasets"]:
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(6.8, 2.4))
        drawn = False
        for p in summary["pipelines"]:
            rep = first_run(run_dir, d, p)
            est, gt = os.path.join(rep, "trajectory_aligned.txt"), os.path.join(rep, "groundtruth_matched.txt")
            if not (os.path.exists(est) and os.path.exists(gt)):
                continue
            e, g = load_tum(est), load_tum(gt)
            if not drawn:
                a1.plot([r[1] for r in g], [r[2] for r in g], "k--", label="ground truth")
            a1.plot([r[1] for r in e], [r[2] for r in e], label=p)
            err = [((a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2 + (a[3] - b[3]) ** 2) ** 0.5 for a, b in zip(e, g)]
            a2.plot([r[0] - e[0][0] for r in e], err, label=p)
            drawn = True
        if drawn:
            a1.set_aspect("equal", adjustable="datalim")
            label(a1, "x (m)", "y (m)", f"{d}: top view after alignment")
            label(a2, "time (s)", "translation error (m)", "error over time", legend=False)
        save(fig, out, f"trajectory_{d}", made, drawn)
    return made


def registration_time(run_dir, summary, out):
    """Cumulative computation time per registered camera (the comparison paper's Figure 17)."""
    made = []
    for d in summary["datasets"]:
        fig, ax = plt.subplots(figsize=(3.4, 2.0))
        drawn = False
        for p in summary["pipelines"]:
            m = first_metrics(run_dir, d, p)
            reg = m.get("extra", {}).get("registration_s") if m else None
            if not reg:
                continue
            ax.plot(range(1, len(reg) + 1), reg, label=p)
            drawn = True
        label(ax, "registered cameras", "cumulative time (s)", d, legend=drawn)
        save(fig, out, f"registration_{d}", made, drawn)
    return made


def c2m(run_dir, summary, out):
    made = []
    for d in summary["datasets"]:
        for p in summary["pipelines"]:
            m = first_metrics(run_dir, d, p)
            if not m or "c2m" not in m:
                continue
            h = m["c2m"]["histogram"]
            edges, counts = h["edges_m"], h["counts"]
            total = max(1, m["c2m"]["points"])
            fig, ax = plt.subplots(figsize=(3.4, 2.0))
            ax.bar(edges[:-1], counts, width=[b - a for a, b in zip(edges[:-1], edges[1:])], align="edge")
            ax.set_xlabel("cloud-to-mesh distance (m)")
            ax.set_ylabel("points")
            ax2 = ax.twinx()
            cum, acc = [], 0
            for c in counts:
                acc += c
                cum.append(100.0 * acc / total)
            ax2.plot(edges[1:], cum, "r-")
            ax2.set_ylabel("share within (%)")
            for w in m["c2m"]["within"]:
                if w["max_distance_m"] <= edges[-1]:
                    ax2.axvline(w["max_distance_m"], color="gray", linestyle=":")
            ax.set_title(f"C2M {d} / {p}")
            save(fig, out, f"c2m_{d}_{p}", made)
    return made


def relative_lengths(run_dir, summary, out):
    """Box plots of the relative translation error (%) per sub-trajectory length (rpg style), one
    figure per dataset, a box per pipeline (first repeat) in each length group; from the boxes
    (min, quartiles, median, max) metrics.json keeps. Only for runs evaluated with relative_lengths."""
    made = []
    for d in summary["datasets"]:
        groups = {}
        for p in summary["pipelines"]:
            m = first_metrics(run_dir, d, p)
            for e in (m or {}).get("eval", {}).get("relative_lengths", []):
                if e.get("pairs", 0) and "translation_percent_box" in e:
                    groups.setdefault(e["length_m"], []).append((p, e["translation_percent_box"]))
        if not groups:
            continue
        ps = [p for p in summary["pipelines"] if any(q == p for g in groups.values() for q, _ in g)]
        fig, ax = plt.subplots(figsize=(3.4, 2.2))
        width = 0.8 / max(1, len(ps))
        colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for gi, length in enumerate(sorted(groups)):
            for p, b in groups[length]:
                k = ps.index(p)
                stats = [{"whislo": b[0], "q1": b[1], "med": b[2], "q3": b[3], "whishi": b[4], "fliers": []}]
                bp = ax.bxp(stats, positions=[gi + (k - (len(ps) - 1) / 2) * width], widths=width * 0.9, patch_artist=True, showfliers=False)
                for box in bp["boxes"]:
                    box.set_facecolor(colors[k % len(colors)])
        ax.set_xticks(range(len(groups)))
        ax.set_xticklabels([f"{x:g}" for x in sorted(groups)])
        ax.set_xlabel("sub-trajectory length (m)")
        ax.set_ylabel("translation error (%)")
        for k, p in enumerate(ps):
            ax.plot([], [], "s", color=colors[k % len(colors)], label=p)
        ax.legend(frameon=False)
        ax.set_title(f"Relative error per length: {d}")
        save(fig, out, f"relative_lengths_{d}", made)
    return made


def sweeps(report, datasets, out):
    """Parameter sweeps (pipelines with sweep:) as the report model has them: ATE against each swept
    parameter, one line per dataset with its 95 % CI band; with several parameters, each point is
    the best sound combination of the others at that value (the profile). A value without a sound
    combination (all failed, diverged or registered too little) is marked x, never drawn as zero."""
    made = []
    if report is None:
        return made
    for sw in report.get("sweeps", []):
        base, params, combos = sw["base"], sw["params"], sw["combinations"]
        for p in params:
            # The values as written (JSON text): numbers along a numeric axis, anything else in order.
            xs_all = {json.dumps(c["values"][p]) for c in combos}
            numeric = all(isinstance(json.loads(x), (int, float)) and not isinstance(json.loads(x), bool) for x in xs_all)
            xs_all = sorted(xs_all, key=(lambda x: json.loads(x)) if numeric else None)
            pos = {x: (json.loads(x) if numeric else i) for i, x in enumerate(xs_all)}
            fig, ax = plt.subplots(figsize=(3.4, 2.0))
            for d in datasets:
                pts, failed = [], []
                for x in xs_all:
                    cells = [c["cells"].get(d) for c in combos if json.dumps(c["values"][p]) == x]
                    good = [c for c in cells if isinstance(c, dict) and c.get("sound", True)]
                    if good:
                        b = min(good, key=lambda c: c["mean"])
                        pts.append((pos[x], b["mean"], b["ci95"][0], b["ci95"][1]))
                    elif any(c is not None for c in cells):
                        failed.append(pos[x])
                if not pts and not failed:
                    continue
                line = ax.plot([q[0] for q in pts], [q[1] for q in pts], "o-", markersize=2, label=d)[0]
                ax.fill_between([q[0] for q in pts], [q[2] for q in pts], [q[3] for q in pts], alpha=0.25, color=line.get_color())
                for x in failed:  # on the axis line (axes coordinates), never a value of zero
                    ax.plot([x], [0], marker="x", color="red", markersize=4, clip_on=False, transform=ax.get_xaxis_transform())
            if not numeric:
                ax.set_xticks(list(pos.values()))
                ax.set_xticklabels([x.strip('"') for x in xs_all])
            ax.set_xlabel(p)
            ax.set_ylabel("ATE rmse (m)")
            ax.set_title(f"Sweep: {base}" + (" (others at their best)" if len(params) > 1 else ""))
            ax.legend(frameon=False)
            name = f"sweep_{base}_{p}"
            save(fig, out, name, made)
    return made


def robustness(report, out):
    """Robustness curves (datasets with perturb:) as the report model has them: per base dataset and
    axis, ATE rmse (95 % CI band) and registered fraction against the level, one line per pipeline;
    a failed level is an x on the axis, never a zero; the level where a pipeline breaks is ringed."""
    made = []
    if report is None:
        return made
    for view in report.get("robustness", []):
        for a in view["axes"]:
            levels = a["levels"]
            order = sorted(range(len(levels)), key=lambda i: levels[i])
            fig, axes = plt.subplots(1, 2, figsize=(6.8, 2.2))
            for k, p in enumerate(view.get("pipelines", sorted(a["pipelines"]))):
                cur = a["pipelines"][p]
                colour = f"C{k % 10}"
                brk = cur.get("breaks_at")
                for ax, key in ((axes[0], "ate_rmse"), (axes[1], "registered")):
                    pts, failed = [], []
                    for i in order:
                        c = cur[key][i]
                        if isinstance(c, dict):
                            pts.append((levels[i], c["mean"], c["ci95"][0], c["ci95"][1]))
                        elif c == "failed":
                            failed.append(levels[i])
                    if pts:
                        ax.plot([q[0] for q in pts], [q[1] for q in pts], "o-", markersize=2, color=colour, label=p)
                        ax.fill_between([q[0] for q in pts], [q[2] for q in pts], [q[3] for q in pts], alpha=0.2, color=colour)
                    for x in failed:  # on the axis line (axes coordinates), never a value of zero
                        ax.plot([x], [0], marker="x", color="red", markersize=4, clip_on=False, transform=ax.get_xaxis_transform())
                    if brk is not None:
                        at = [q for q in pts if q[0] == brk]
                        ring = dict(marker="o", markersize=7, markerfacecolor="none", markeredgecolor=colour, clip_on=False)
                        if at:
                            ax.plot([brk], [at[0][1]], **ring)
                        else:  # it broke by failing: the ring goes round the x on the axis
                            ax.plot([brk], [0], transform=ax.get_xaxis_transform(), **ring)
            axes[0].set_ylabel("ATE rmse (m)")
            axes[1].set_ylabel("Registered fraction")
            axes[1].set_ylim(0, 1.05)
            axes[1].axhline(view.get("break_fraction", 0.8), color="grey", linestyle=":", linewidth=0.6)
            for ax in axes:
                ax.set_xlabel(a["axis"])
            axes[0].set_title(f"Robustness: {view['base']}, {a['axis']}")
            axes[0].legend(frameon=False)
            name = f"robustness_{view['base']}_{a['axis']}"
            save(fig, out, name, made)
    return made


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(run_dir, "figures")
    path = os.path.join(run_dir, "summary.json")
    if not os.path.exists(path):
        sys.exit(f"{path}: no summary (run bench run or bench summary first)")
    summary = json.load(open(path))
    report = json.load(open(sys.argv[3])) if len(sys.argv) > 3 else None
    os.makedirs(out, exist_ok=True)
    made = (bars(summary, out) + trajectories(run_dir, summary, out) + registration_time(run_dir, summary, out) + c2m(run_dir, summary, out)
            + relative_lengths(run_dir, summary, out) + sweeps(report, summary["datasets"], out) + robustness(report, out))
    print(f"{len(made)} figures (PDF and PNG) in {out}")
    if report is None and any(isinstance(r.get("perturbation"), dict) or isinstance(r.get("sweep"), dict) for r in summary["rows"]):
        print("sweep and robustness figures: give the report (bench report RESULTS_DIR --figures OUT_DIR does)")


if __name__ == "__main__":
    main()
