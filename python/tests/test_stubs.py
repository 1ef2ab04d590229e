# SPDX-License-Identifier: BSD-3-Clause
"""The type stubs (sast/__init__.pyi, written by python/stubgen.py after each build of the
module) match the module: mypy's stubtest finds no name, signature or type missing from either
side. Its one kind of complaint left, "metaclass differs" (pybind11's classes have a metaclass of
their own that no stub can name), is ignored. And the package is typed (py.typed, PEP 561)."""
import os
import subprocess
import sys

import pytest

import sast


def test_the_package_is_typed_and_has_stubs():
    here = os.path.dirname(sast.__file__)
    assert os.path.exists(os.path.join(here, "py.typed"))
    with open(os.path.join(here, "__init__.pyi")) as f:
        stubs = f.read()
    for name in sast.__all__:
        assert f"\nclass {name}" in stubs or f"\ndef {name}(" in stubs, name
    assert sast.Problem.__module__ == "sast" and sast.validate.__module__ == "sast"


def test_stubtest_finds_the_stubs_and_the_module_agree(tmp_path):
    pytest.importorskip("mypy", reason="mypy (Debian: python3-mypy; scripts/deps)")
    package_parent = os.path.dirname(os.path.dirname(sast.__file__))
    env = dict(os.environ, MYPYPATH=package_parent, PYTHONPATH=package_parent)
    done = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "--concise", "--cache-dir",
         str(tmp_path / "mypy-cache"), "sast"],
        cwd=tmp_path, env=env, capture_output=True, text=True, check=False)
    errors = [line for line in done.stdout.splitlines()
              if line.strip() and "metaclass differs" not in line]
    assert not errors, "\n".join(errors) + done.stderr


def test_docstrings_name_units():
    assert "s" in sast.SastParams.time_limit.__doc__
    assert "rad" in sast.TrajectoryPoint.position.__doc__
    assert "m" in sast.StabilityReport.displacement.__doc__
