"""The bench binary and its Python package for the tests: BENCH_EXE (the test command sets it, as
ctest does), else build/bench beside this checkout."""
import os
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("BENCH_BUILD_DIR", ROOT / "build"))
sys.path.insert(0, str(BUILD / "python"))


@pytest.fixture(scope="session")
def bench_exe():
    exe = pathlib.Path(os.environ.get("BENCH_EXE", BUILD / "bench"))
    if not exe.is_file():
        pytest.fail("no bench binary at %s: build the project first (scripts/build.sh)" % exe)
    return str(exe)
