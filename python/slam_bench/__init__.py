"""slam_bench: the benchmark harness's results in pandas, and its evaluator in Python.

    import slam_bench as sb
    runs = sb.runs("results/bench.db")           # one row per recorded run, a column per figure
    cells = sb.cells("results/bench.db")         # mean, std and count per cell and session
    folder = sb.load_folder("results/nightly")   # the run folders of one results folder
    sb.evaluate("gt.txt", "est.txt", alignment="se3")   # the dict of `bench eval --json`

The loaders are pure Python over sqlite3 and the run folders' metrics.json; evaluate() and
metric_keys() come from the compiled module the project's build puts beside this file
(build/python/slam_bench/_bench*.so: PYTHONPATH=build/python). See docs/python.md.
"""
from .results import cells, figures, load_folder, runs, sessions

try:
    from ._bench import evaluate, metric_keys  # noqa: F401  (built by the project's CMake)
except ImportError as _e:  # the pure-Python part works without it
    _why = str(_e)

    def evaluate(*args, **kwargs):
        raise ImportError("slam_bench.evaluate needs the compiled module _bench (build the project: scripts/build.sh; "
                          "then PYTHONPATH=build/python): " + _why)

    def metric_keys():
        raise ImportError("slam_bench.metric_keys needs the compiled module _bench: " + _why)

__all__ = ["cells", "evaluate", "figures", "load_folder", "metric_keys", "runs", "sessions"]
