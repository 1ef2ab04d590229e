# SPDX-License-Identifier: BSD-3-Clause
"""The Python package's build (pyproject.toml names setuptools): CMake configures and builds the
target sast_python in a build directory of its own, and the package it makes
(build/python/sast/: _sast*.so, __init__.py, py.typed, __init__.pyi) is copied, stripped, into
the wheel. Environment:
  SAST_BUILD_DIR    the CMake build directory (default: build-pip beside this file; one at the
                    depth of build/ shares ccache's entries with it, docs/python.md)
  SAST_CMAKE_ARGS   more configure arguments (default: -DCMAKE_BUILD_TYPE=Release)
  CMAKE_BUILD_PARALLEL_LEVEL  compile jobs (default: the number of CPUs)
"""
import glob
import os
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        return re.search(r"project\(sast\s+VERSION\s+([0-9.]+)", f.read()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("SAST_BUILD_DIR") or os.path.join(ROOT, "build-pip")
        args = shlex.split(os.environ.get("SAST_CMAKE_ARGS", "-DCMAKE_BUILD_TYPE=Release"))
        viewer = os.path.isdir(os.path.join(ROOT, "web", "node_modules"))
        subprocess.check_call(
            ["cmake", "-S", ROOT, "-B", build, "-DSAST_WITH_PYTHON=ON", "-DBUILD_TESTING=OFF",
             "-DSAST_BUILD_BENCHMARKS=OFF", f"-DSAST_WITH_VIEWER={'ON' if viewer else 'OFF'}",
             # The interpreter building the wheel (a venv's base), for the module's ABI.
             f"-DPython3_EXECUTABLE={getattr(sys, '_base_executable', sys.executable)}",
             *args])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.check_call(["cmake", "--build", build, "--target", "sast_python", "-j", jobs])
        package = os.path.join(self.build_lib, "sast")
        os.makedirs(package, exist_ok=True)
        for path in glob.glob(os.path.join(build, "python", "sast", "*")):
            if os.path.isfile(path):
                shutil.copy2(path, package)
        built = glob.glob(os.path.join(package, "_sast*.so"))
        if len(built) != 1:
            raise RuntimeError(f"setup.py: expected one _sast*.so in {package}, found {built}")
        subprocess.check_call(["strip", "--strip-unneeded", built[0]])


setup(
    version=version(),
    # setuptools' own build folder, away from CMake's build/.
    options={"build": {"build_base": os.path.join("build-pip", "setuptools")}},
    ext_modules=[Extension("sast._sast", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)
