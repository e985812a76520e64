# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""pytest configuration of the Python suite: the module under test and the C++ reference program.

The suite runs against every module that is importable: the standalone pybind11 package
`resection` and OpenCV's generated `cv2.resection`; the other is skipped with the reason.
Environment:
  RESECTION_PYTEST_REQUIRE   comma-separated modules that must be importable (e.g. "resection"):
                             a missing one fails instead of skipping (scripts/test.sh sets it).
  RESECTION_PYTEST_MODULE_PREFIX  the standalone `resection` must be imported from under this
                             directory (e.g. a virtual environment), not from a source tree.
  RESECTION_CPP_REFERENCE    path of the resection_cpp_reference program (default: looked up in
                             build/, build-pyt/, build-py/); RESECTION_PYTEST_REQUIRE may name
                             "cpp_reference" to fail instead of skip when it is missing.
"""

import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import support  # noqa: E402


def _required():
    return {s.strip() for s in os.environ.get("RESECTION_PYTEST_REQUIRE", "").split(",") if s.strip()}


def pytest_report_header(config):
    lines = []
    for name in support.MODULE_NAMES:
        mod, why = support.import_module(name)
        lines.append(f"{name}: {getattr(mod, '__file__', 'built into cv2') if mod else why}")
    ref = support.find_cpp_reference()
    lines.append(f"cpp reference: {ref or 'not found'}")
    return lines


@pytest.fixture(scope="session", params=support.MODULE_NAMES)
def rs(request):
    """The module under test, wrapped in support.Api (name lookup only)."""
    mod, why = support.import_module(request.param)
    if mod is None:
        if request.param in _required():
            pytest.fail(f"required module missing: {why}")
        pytest.skip(why)
    prefix = os.environ.get("RESECTION_PYTEST_MODULE_PREFIX")
    if prefix and request.param == "resection":
        where = Path(mod.__file__).resolve()
        assert str(where).startswith(str(Path(prefix).resolve())), f"resection imported from {where}"
    return support.Api(request.param, mod)


@pytest.fixture(scope="session")
def api_decl():
    """(functions, structs, enums) parsed from the public headers."""
    return support.parse_headers()


@pytest.fixture(scope="session")
def cpp_reference():
    path = support.find_cpp_reference()
    if path is None:
        why = ("resection_cpp_reference not built (set RESECTION_CPP_REFERENCE or build "
               "the test target into build/)")
        if "cpp_reference" in _required():
            pytest.fail(why)
        pytest.skip(why)
    return path
