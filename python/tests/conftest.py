"""Where the tests find the build (SHELLFRAG_BUILD_DIR, set by ctest; default build/) and the
repository's bundled data. The package is imported from the build's python/ folder."""

import os
import pathlib
import subprocess
import sys

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
BUILD_DIR = pathlib.Path(os.environ.get("SHELLFRAG_BUILD_DIR", SOURCE_DIR / "build"))
sys.path.insert(0, str(BUILD_DIR / "python"))


@pytest.fixture(scope="session")
def source_dir() -> pathlib.Path:
    return SOURCE_DIR


@pytest.fixture(scope="session")
def python_env():
    """The environment for a Python subprocess that imports the package under test."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(BUILD_DIR / "python"), env.get("PYTHONPATH")]))
    return env


@pytest.fixture(scope="session")
def cli():
    """Runs the command `shellfrag ARGS...`; returns its stdout (fails the test on exit != 0)."""
    exe = BUILD_DIR / "shellfrag"

    def run(*args, cwd=None):
        done = subprocess.run([str(exe), *map(str, args)], cwd=cwd, capture_output=True, text=True)
        assert done.returncode == 0, f"shellfrag {' '.join(map(str, args))}: {done.stderr}"
        return done.stdout

    return run
