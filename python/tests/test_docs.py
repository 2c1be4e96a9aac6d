"""docs/python.md's example runs as written, on a database and folder a real bench run wrote."""
import pathlib
import re
import subprocess

import pytest

from test_slam_bench import pair, results  # noqa: F401  (the fixtures)

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python.md"


def test_the_example_runs(bench_exe, results, pair, tmp_path, capsys):  # noqa: F811
    block = re.search(r"```python\n(.*?)```", DOC.read_text(), re.S).group(1)
    folder = results / "quickstart"
    if not folder.exists():
        folder = results / "night-2"
    gt, est = pair
    code = (block.replace('"results/bench.db"', repr(str(results / "bench.db")))
                 .replace('"results/quickstart"', repr(str(folder)))
                 .replace('"gt.txt"', repr(gt)).replace('"est.txt"', repr(est)))
    for original in ('"results/bench.db"', '"results/quickstart"', '"gt.txt"', '"est.txt"'):
        assert original in block, "the example no longer uses %s: update this test" % original
    exec(compile(code, str(DOC), "exec"), {})
    out = capsys.readouterr().out
    assert "cells with a failed repeat: ['broken']" in out
    assert "perfect" in out
