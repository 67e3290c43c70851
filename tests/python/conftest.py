"""Shared fixtures of the sinew Python tests (run by ctest as python_pytest).

The package comes from PYTHONPATH (ctest sets it to <build>/python); data from
SINEW_DATA_DIR or the source tree; SINEW_CLI names the `sinew` executable the
CLI comparisons run (they are skipped without it).
"""
import os
import pathlib

import pytest

import sinew

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("SINEW_DATA_DIR", SOURCE_DIR / "data"))


@pytest.fixture(scope="session")
def data():
    return DATA


@pytest.fixture(scope="session")
def arm26_path():
    return str(DATA / "arm26" / "arm26.osim")


@pytest.fixture(scope="session")
def arm26_motion():
    return str(DATA / "arm26" / "arm26_InverseKinematics.mot")


@pytest.fixture(scope="session")
def arm26(arm26_path):
    return sinew.Model(arm26_path)


@pytest.fixture(scope="session")
def cli():
    exe = os.environ.get("SINEW_CLI")
    if not exe or not os.path.exists(exe):
        pytest.skip("SINEW_CLI (the sinew executable) not set")
    return exe



@pytest.fixture(scope="session")
def arm26_tutorial_model():
    """arm26 with min_control 0, as OpenSim ran its stored tutorial SO (docs/arm26_model.md §10;
    the same copy tests/tools/run_tool_test.cpp uses)."""
    return str(DATA / "arm26" / "versions" / "core_Tests_shared_v20303.osim")
