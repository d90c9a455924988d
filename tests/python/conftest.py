# Shared fixtures of the Python tests. CTest runs them from the source tree with
# PYTHONPATH=<build>/python and MVDC_CLI, MVDC_EXAMPLE_PLUGIN, MVDC_TEST_PLUGIN_DIR set
# (tests/python/CMakeLists.txt).
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def _env_path(name):
    value = os.environ.get(name)
    if not value:
        pytest.skip(f"{name} is not set (run through ctest)")
    return pathlib.Path(value)


@pytest.fixture(autouse=True)
def in_source_tree(monkeypatch):
    """Relative paths (and so the file names in messages) as the CLI tests use them."""
    monkeypatch.chdir(SOURCE)


@pytest.fixture
def cli():
    """Runs the mvdc command: cli("run", ...) -> CompletedProcess (text)."""
    exe = _env_path("MVDC_CLI")

    def call(*args, cwd=SOURCE):
        return subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, cwd=cwd)

    return call


@pytest.fixture
def example_plugin():
    return _env_path("MVDC_EXAMPLE_PLUGIN")


@pytest.fixture
def test_plugin_dir():
    return _env_path("MVDC_TEST_PLUGIN_DIR")
