"""Shared fixtures of the Python package's tests (run by ctest, label python,
with PYTHONPATH at the build tree's package; see python/tests/CMakeLists.txt)."""

import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cxx_cases():
    """The C++ reference results (python/tests/cxx_reference.cpp)."""
    exe = os.environ.get("HOROPTER_PY_REFERENCE")
    if not exe:
        pytest.fail("HOROPTER_PY_REFERENCE is not set (run the tests through ctest)")
    out = subprocess.run([exe], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["cases"]


@pytest.fixture(scope="session")
def data_dir():
    d = os.environ.get("HOROPTER_TEST_DATA_DIR")
    if not d:
        pytest.fail("HOROPTER_TEST_DATA_DIR is not set (run the tests through ctest)")
    return d
