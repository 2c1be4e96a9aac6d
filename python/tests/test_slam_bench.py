"""slam_bench (#43): the evaluator in Python gives the CLI's figures to 1e-12 for every option
set tried; its errors name the option or the file; the loaders give a real bench run's runs,
cells and folder as DataFrames, failures as rows with their reason (never a 0 figure), and
refuse a file that is not a results database."""
import json
import math
import subprocess
import warnings

import numpy as np
import pytest

import slam_bench as sb


def write_tum(path, stamps, xyz, quats):
    with open(path, "w") as f:
        f.write("# timestamp tx ty tz qx qy qz qw\n")
        for t, p, q in zip(stamps, xyz, quats):
            f.write("%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n" % (t, *p, *q))


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    """A ground truth (a 300-pose loop) and an estimate of it: scaled, rotated, noisy, one pose
    of ten dropped, its stamps 3 ms off."""
    d = tmp_path_factory.mktemp("pair")
    rng = np.random.default_rng(7)
    n = 300
    t = np.arange(n) / 30.0
    a = np.linspace(0, 2 * np.pi, n)
    xyz = np.stack([2 * np.cos(a), np.sin(a), 0.2 * np.sin(3 * a)], axis=1)
    yaw = a + np.pi / 2
    q = np.stack([np.zeros(n), np.zeros(n), np.sin(yaw / 2), np.cos(yaw / 2)], axis=1)
    write_tum(d / "gt.txt", t, xyz, q)
    c, s = math.cos(0.3), math.sin(0.3)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    est = 0.5 * (xyz + rng.normal(0, 0.02, xyz.shape)) @ R.T + np.array([1.0, -2.0, 0.5])
    qe = q + rng.normal(0, 0.01, q.shape)
    qe /= np.linalg.norm(qe, axis=1, keepdims=True)
    keep = np.arange(n) % 10 != 3
    write_tum(d / "est.txt", t[keep] + 0.003, est[keep], qe[keep])
    return str(d / "gt.txt"), str(d / "est.txt")


def cli(bench_exe, gt, est, *flags):
    out = subprocess.run([bench_exe, "eval", "--gt", gt, "--est", est, "--json", *flags], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def same(a, b, where=""):
    """Every leaf equal: numbers to 1e-12 (relative), the rest exactly."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), "%s: keys %s vs %s" % (where, sorted(a), sorted(b))
        for k in a:
            same(a[k], b[k], where + "/" + k)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, "%s[%d]" % (where, i))
    elif isinstance(a, float) or isinstance(b, float):
        assert b is not None and math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12), "%s: %r vs %r" % (where, a, b)
    else:
        assert a == b, "%s: %r vs %r" % (where, a, b)


@pytest.mark.parametrize("kwargs,flags", [
    ({}, []),
    ({"alignment": "se3"}, ["--align", "se3"]),
    ({"align": "none"}, ["--align", "none"]),
    ({"n_to_align": 50, "max_diff": 0.01}, ["--n-to-align", "50", "--max-diff", "0.01"]),
    ({"rpe_delta": 1.0, "rpe_unit": "m", "association": "tum"}, ["--delta", "1", "--delta-unit", "m", "--association", "tum"]),
    ({"expected_frames": 300}, ["--expected-frames", "300"]),
])
def test_evaluate_equals_bench_eval(bench_exe, pair, kwargs, flags):
    gt, est = pair
    py = sb.evaluate(gt, est, **kwargs)
    same(py, cli(bench_exe, gt, est, *flags))
    assert py["ape"]["translation_m"]["rmse"] > 0.005  # an estimate with noise: a real figure, not 0


def test_evaluate_errors_name_the_option_or_the_file(pair, tmp_path):
    gt, est = pair
    with pytest.raises(TypeError, match="no option 'alignmnet'.*alignment"):
        sb.evaluate(gt, est, alignmnet="se3")
    with pytest.raises(ValueError, match="alignment"):
        sb.evaluate(gt, est, alignment="affine")
    bad = tmp_path / "bad.txt"
    bad.write_text("0.0 1 2 3 0 0 0 1\n0.1 1 2 x 0 0 0 1\n")
    with pytest.raises(ValueError, match="bad.txt:2"):
        sb.evaluate(gt, str(bad))


def test_evaluate_warns_of_repeated_stamps(pair, tmp_path):
    gt, _ = pair
    lines = open(gt).read().splitlines()
    dup = tmp_path / "dup.txt"
    dup.write_text("\n".join(lines[:3] + [lines[2]] + lines[3:]) + "\n")
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        sb.evaluate(gt, str(dup))
    assert any("1 repeated timestamps" in str(x.message) for x in w)


def test_metric_keys_name_the_summary_figures():
    keys = {k["key"]: k for k in sb.metric_keys()}
    assert keys["ate_rmse"]["pointer"] == "/eval/ape/translation_m/rmse"
    assert keys["registered"]["gate"] == "completeness" and keys["registered"]["higher_is_better"]


@pytest.fixture(scope="module")
def results(bench_exe, tmp_path_factory):
    """Two nights of a real `bench run`: a tiny generated corridor, a perfect pipeline and one
    that fails; the second night three repeats."""
    d = tmp_path_factory.mktemp("results")
    data = d / "corridor"
    subprocess.run([bench_exe, "synth", str(data), "--frames", "12", "--width", "160", "--height", "120"], check=True, capture_output=True)
    for night, repeats in (("night-1", 1), ("night-2", 3)):
        cfg = d / (night + ".yaml")
        cfg.write_text("name: %s\noutput: %s\nrepeats: %d\ntimeout: 600\ndatasets:\n  - {name: tiny, type: tum, path: %s}\n"
                       "pipelines:\n  - name: perfect\n    type: external\n    params: {command: 'cp %s/groundtruth.txt $BENCH_TRAJECTORY'}\n"
                       "  - name: broken\n    type: external\n    params: {command: 'echo lost >&2; exit 3'}\n"
                       % (night, d / "results", repeats, data, data))
        r = subprocess.run([bench_exe, "run", "--quiet", str(cfg)], capture_output=True, text=True)
        assert r.returncode == 1, r.stderr  # a failed cell: exit 1, every run recorded
        assert "database: %s (%d runs recorded)" % (d / "results" / "bench.db", 2 * repeats) in r.stderr, r.stderr
    return d / "results"


def test_runs_and_cells_of_a_real_database(results):
    db = results / "bench.db"
    r = sb.runs(db)
    assert len(r) == 8
    ok = r[r.pipeline == "perfect"]
    assert (ok.status == "ok").all() and (ok.ate_rmse < 1e-6).all()
    broken = r[r.pipeline == "broken"]
    assert (broken.status == "failed").all()
    assert broken.ate_rmse.isna().all(), "a failed run has no ATE (NaN), never a 0"
    assert broken.reason.str.contains("exited with code 3").all()
    assert set(sb.runs(db, pipeline="broken").pipeline) == {"broken"}
    c = sb.cells(db)
    perfect = c[c.pipeline == "perfect"]
    assert list(perfect.repeats) == [1, 3] and list(perfect.n) == [1, 3]
    assert list(c[c.pipeline == "broken"].ok) == [0, 0]
    assert len(sb.sessions(db)) == 2
    f = sb.figures(db, pipeline="perfect")
    assert (f[f.key == "ate_rmse"].pointer == "/eval/ape/translation_m/rmse").all()
    with pytest.raises(KeyError, match="ate_rmse"):
        sb.cells(db, key="ate_rsme")


def test_load_folder(results):
    f = sb.load_folder(results / "night-2")
    assert len(f) == 6
    assert sorted(f.pipeline.unique()) == ["broken", "perfect"]
    perfect = f[f.pipeline == "perfect"]
    assert (perfect["/eval/ape/translation_m/rmse"] == perfect["ate_rmse"]).all()
    assert f[f.pipeline == "broken"].ate_rmse.isna().all()


def test_not_a_results_database(tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"not a database at all" * 100)
    with pytest.raises(ValueError, match="junk.db: not a results database"):
        sb.runs(junk)
    with pytest.raises(FileNotFoundError, match="no results database"):
        sb.runs(tmp_path / "none.db")
    assert junk.read_bytes() == b"not a database at all" * 100  # never changed
