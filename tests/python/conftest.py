"""Shared fixtures of the Python suites (run by ctest -L python, see CMakeLists.txt).

ctest passes SWATH_PROGRAM (the swath executable), SWATH_SHARED_DIR (../shared, whose tests skip
without it), SWATH_TEST_SCENE (a scene `swath synth` made) and SWATH_TEST_TMP (a scratch folder).
"""

import csv
import os
import pathlib
import subprocess
import uuid

import pytest


def _env_path(name: str) -> pathlib.Path:
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set: run these tests through ctest -L python")
    return pathlib.Path(value)


@pytest.fixture(scope="session")
def swath_program() -> pathlib.Path:
    return _env_path("SWATH_PROGRAM")


@pytest.fixture(scope="session")
def shared_dir() -> pathlib.Path:
    shared = pathlib.Path(os.environ.get("SWATH_SHARED_DIR", ""))
    if not (shared / "reference" / "README.md").exists():
        pytest.skip(f"reference data not found at {shared} (set SWATH_SHARED_DIR); skipped")
    return shared


@pytest.fixture(scope="session")
def scene() -> pathlib.Path:
    return _env_path("SWATH_TEST_SCENE")


@pytest.fixture()
def scratch(request) -> pathlib.Path:
    """A fresh folder under the build's test area, one a test."""
    folder = _env_path("SWATH_TEST_TMP") / f"{request.node.name[:60]}-{uuid.uuid4().hex[:8]}"
    folder.mkdir(parents=True)
    return folder


def run_swath(program: pathlib.Path, *args: object) -> subprocess.CompletedProcess:
    """Runs the swath CLI; fails the test with its stderr when it does not exit 0."""
    done = subprocess.run([str(program), *map(str, args)], capture_output=True, text=True)
    if done.returncode != 0:
        pytest.fail(f"swath {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
    return done


def read_csv(path: pathlib.Path) -> dict:
    """A CSV the CLI wrote, as columns: floats, and the status words as strings."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    columns = {}
    for key in rows[0].keys():
        values = [r[key] for r in rows]
        columns[key] = values if key == "status" else [float(v) for v in values]
    return columns
