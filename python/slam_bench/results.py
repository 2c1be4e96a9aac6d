"""The results database (bench.db, docs/history.md) and results folders as pandas DataFrames.

The database is opened read only; a file that is not a results database, or one of a newer
schema than this package reads, is an error naming the file. A failed run has no figures: its
figure columns are NaN and its `status` and `reason` say why (never a 0).
"""
import json
import os
import pathlib
import sqlite3

import pandas as pd

SCHEMA_READ = 2  # the schema versions this package reads: 2 (docs/history.md)


def _open(path):
    p = pathlib.Path(path)
    if p.is_dir():
        p = p / "bench.db"
    if not p.is_file():
        raise FileNotFoundError("%s: no results database (bench run writes RESULTS/bench.db; bench db import adds folders)" % p)
    con = sqlite3.connect("file:%s?mode=ro" % p.resolve(), uri=True)
    try:
        version = con.execute("PRAGMA user_version").fetchone()[0]
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    except sqlite3.DatabaseError as e:
        con.close()
        raise ValueError("%s: not a results database (%s)" % (p, e)) from None
    if not {"sessions", "runs", "figures"} <= tables or version < 1:
        con.close()
        raise ValueError("%s: not a results database (tables %s)" % (p, ", ".join(sorted(tables)) or "none"))
    if version > SCHEMA_READ:
        con.close()
        raise ValueError("%s: schema version %d is newer than this package reads (%d): use the slam_bench of the bench that wrote it"
                         % (p, version, SCHEMA_READ))
    if version < SCHEMA_READ:
        con.close()
        raise ValueError("%s: schema version %d is older than %d: any bench db command migrates it" % (p, version, SCHEMA_READ))
    return con


def sessions(db):
    """One row per session (a results folder at one start): id, results_folder, name, started_utc, revision, machine."""
    with _open(db) as con:
        return pd.read_sql_query(
            "SELECT id AS session, results_folder, name, started_utc, revision, machine, config_hash FROM sessions ORDER BY started_utc, id", con)


_RUN_COLUMNS = """r.id AS run_id, s.id AS session, s.started_utc, s.name, r.results_folder, r.run_dir, r.dataset, r.pipeline,
                  r.dataset_type, r.pipeline_type, r.repeat, r.seed, r.revision, s.machine, r.status, r.reason, r.diverged, r.partial,
                  r.wall_s, r.cpu_s, r.peak_rss_mb, r.finished_utc, r.identity, r.cell_identity"""


def _where(dataset, pipeline):
    clauses, args = [], []
    if dataset is not None:
        clauses.append("r.dataset = ?")
        args.append(dataset)
    if pipeline is not None:
        clauses.append("r.pipeline = ?")
        args.append(pipeline)
    return (" WHERE " + " AND ".join(clauses)) if clauses else "", args


def runs(db, dataset=None, pipeline=None):
    """One row per recorded run, oldest first, with a column per figure key of the summary
    (ate_rmse, registered, wall_time, ...; NaN where the run has no such figure)."""
    where, args = _where(dataset, pipeline)
    with _open(db) as con:
        base = pd.read_sql_query("SELECT %s FROM runs r JOIN sessions s ON s.id = r.session_id%s ORDER BY s.started_utc, r.dataset, r.pipeline, r.repeat"
                                 % (_RUN_COLUMNS, where), con, params=args)
        keys = [r[0] for r in con.execute("SELECT key FROM metric_keys ORDER BY key")]
        long = pd.read_sql_query("SELECT f.run_id, k.key, f.value FROM figures f JOIN metric_keys k ON k.pointer = f.pointer "
                                 "JOIN runs r ON r.id = f.run_id%s" % where, con, params=args)
    wide = long.pivot(index="run_id", columns="key", values="value") if len(long) else pd.DataFrame(index=pd.Index([], name="run_id"))
    wide = wide.reindex(columns=keys)
    out = base.merge(wide, how="left", left_on="run_id", right_index=True)
    return out.reset_index(drop=True)


def figures(db, dataset=None, pipeline=None):
    """Every number of every recorded metrics.json, one row per run and JSON pointer (with its
    summary key where it has one)."""
    where, args = _where(dataset, pipeline)
    with _open(db) as con:
        return pd.read_sql_query(
            "SELECT r.id AS run_id, s.started_utc, r.dataset, r.pipeline, r.repeat, r.status, f.pointer, k.key, f.value "
            "FROM runs r JOIN sessions s ON s.id = r.session_id JOIN figures f ON f.run_id = r.id "
            "LEFT JOIN metric_keys k ON k.pointer = f.pointer%s ORDER BY s.started_utc, r.dataset, r.pipeline, r.repeat, f.pointer" % where,
            con, params=args)


def cells(db, key="ate_rmse"):
    """Per cell and session: repeats, how many succeeded, and the mean, std and count of a figure
    over the successful repeats (the history `bench history` shows)."""
    r = runs(db)
    if key not in r.columns:
        raise KeyError("no figure %r (%s)" % (key, ", ".join(c for c in r.columns if c not in _base_columns())))
    g = r.groupby(["dataset", "pipeline", "session", "started_utc", "revision"], sort=False)
    out = g.agg(repeats=("run_id", "size"), ok=("status", lambda s: int((s == "ok").sum())),
                mean=(key, "mean"), std=(key, "std"), n=(key, "count")).reset_index()
    return out.sort_values(["dataset", "pipeline", "started_utc"]).reset_index(drop=True)


def _base_columns():
    return {c.strip().split(" AS ")[-1].split(".")[-1] for c in _RUN_COLUMNS.replace("\n", " ").split(",")}


def _leaves(obj, prefix, out):
    if isinstance(obj, dict):
        for k, v in obj.items():
            _leaves(v, prefix + "/" + str(k).replace("~", "~0").replace("/", "~1"), out)
    elif isinstance(obj, bool):
        return
    elif isinstance(obj, (int, float)):
        out[prefix] = float(obj)


def load_folder(folder):
    """The run folders of one results folder (RESULTS/NAME/runs/D/P/rep-K/metrics.json), one row
    per run: dataset, pipeline, repeat, status, reason and every number of its metrics.json by
    JSON pointer ('/eval/ape/translation_m/rmse'), plus the summary's keys (ate_rmse, ...) when
    the compiled module is there to name them. Runs without metrics.json (still running, or
    killed) are rows with status 'unfinished'."""
    root = pathlib.Path(folder)
    if not (root / "runs").is_dir():
        raise FileNotFoundError("%s: not a results folder (no runs/)" % root)
    rows = []
    for m in sorted(root.glob("runs/*/*/rep-*")):
        if not m.is_dir() or "." in m.name:
            continue  # rep-0.partial-...: a run in progress or killed mid-write
        row = {"dataset": m.parent.parent.name, "pipeline": m.parent.name, "repeat": int(m.name[4:]), "run_dir": str(m.relative_to(root))}
        f = m / "metrics.json"
        if not f.is_file():
            row.update(status="unfinished", reason="no metrics.json")
        else:
            try:
                j = json.loads(f.read_text(encoding="utf-8"))
            except ValueError as e:
                raise ValueError("%s: unreadable metrics.json: %s" % (f, e)) from None
            row.update(status=j.get("status", "?"), reason=j.get("error", ""))
            leaves = {}
            _leaves(j, "", leaves)
            row.update(leaves)
        rows.append(row)
    out = pd.DataFrame(rows)
    try:
        from ._bench import metric_keys
        for k in metric_keys():
            if k["pointer"] in out.columns:
                out[k["key"]] = out[k["pointer"]]
    except ImportError:
        pass
    return out
