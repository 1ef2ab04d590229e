# SPDX-License-Identifier: BSD-3-Clause
"""The Python package as a user installs it: `pip install --no-build-isolation --no-index .` into
a fresh virtual environment (with Debian's numpy and pytest: --system-site-packages), and the
wheel of `python3 -m build --wheel --no-isolation`; from either, sast solves and validates
tests/data/planner/swap2.yaml. Nothing is downloaded. CTest sets SAST_SOURCE_DIR and the
package build's SAST_BUILD_DIR and SAST_CMAKE_ARGS (the build's own type and -Werror, so that
ccache's entries of build/ serve it: python/CMakeLists.txt)."""
import os
import subprocess
import sys
import zipfile

import pytest

SOURCE = os.environ["SAST_SOURCE_DIR"]
DATA = os.environ["SAST_TEST_DATA"]

SOLVE = """
import os, sys
import numpy as np
import sast
here = os.path.dirname(sast.__file__)
assert here.startswith(sys.prefix), (here, sys.prefix)
assert {"py.typed", "__init__.pyi"} <= set(os.listdir(here)), os.listdir(here)
problem = sast.Problem.load(sys.argv[1])
result = sast.Sast(problem, seed=1, time_limit=120).solve()
assert result.status == sast.SastStatus.Solved, result.reason
assert isinstance(result.plan.steps[0].transit, np.ndarray)
verdict = sast.validate(problem, result.plan)
assert verdict.valid, verdict.message
print("solved", len(result.plan.steps), "steps")
"""


def environment():
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # not the build tree's
    env["PIP_NO_INDEX"] = "1"  # PyPI is never asked, whatever pip.conf says
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    return env


def run(*args, cwd=None):
    done = subprocess.run(args, cwd=cwd, env=environment(), capture_output=True, text=True,
                          check=False)
    assert done.returncode == 0, f"{' '.join(args)}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done.stdout


@pytest.fixture
def venv(tmp_path):
    path = tmp_path / "venv"
    run(sys.executable, "-m", "venv", "--system-site-packages", str(path))
    return path / "bin" / "python"


def test_pip_install_builds_a_package_that_solves(venv, tmp_path):
    run(str(venv), "-m", "pip", "install", "--no-build-isolation", "--no-index", SOURCE)
    assert run(str(venv), "-c", SOLVE, os.path.join(DATA, "planner", "swap2.yaml"),
               cwd=tmp_path).startswith("solved ")
    run(str(venv), "-m", "pip", "uninstall", "-y", "sast")


def test_the_wheel_has_the_module_stubs_and_license_and_installs(venv, tmp_path):
    out = tmp_path / "dist"
    run(sys.executable, "-m", "build", "--wheel", "--no-isolation", "--outdir", str(out), SOURCE)
    wheels = list(out.glob("sast-*.whl"))
    assert len(wheels) == 1, wheels
    assert "-cp3" in wheels[0].name and "linux" in wheels[0].name  # a platform wheel
    names = zipfile.ZipFile(wheels[0]).namelist()
    assert {"sast/__init__.py", "sast/__init__.pyi", "sast/py.typed"} <= set(names)
    assert any(n.startswith("sast/_sast") and n.endswith(".so") for n in names)
    assert any(n.endswith(".dist-info/LICENSE") for n in names)
    run(str(venv), "-m", "pip", "install", "--no-index", str(wheels[0]))
    assert run(str(venv), "-c", SOLVE, os.path.join(DATA, "planner", "swap2.yaml"),
               cwd=tmp_path).startswith("solved ")
