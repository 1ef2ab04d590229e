# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures of the Python module's tests: real problems, real planning, fixed seeds.

Run by CTest (label python), which sets PYTHONPATH to the built module, SAST_TEST_DATA and
SAST_EXECUTABLE (the `sast` command, to compare the module with it)."""
import os
import subprocess

import pytest

import sast

DATA = os.environ["SAST_TEST_DATA"]
SAST = os.environ["SAST_EXECUTABLE"]


def data(name):
    return os.path.join(DATA, name)


def run_sast(*args):
    """The `sast` command's exit status, stdout and stderr."""
    done = subprocess.run([SAST, *args], capture_output=True, text=True, check=False)
    return done.returncode, done.stdout, done.stderr


def swap2_dict():
    """tests/data/planner/swap2.yaml as a dict: two cubes trade places on a table."""
    return {
        "name": "swap2",
        "robot": {"model": "panda", "base": {"xyz": [0, 0, 0]},
                  "start": [0, -0.785, 0, -2.356, 0, 1.571, 0.785]},
        "workspace": {"min": [0.35, -0.25, 0.00], "max": [0.65, 0.25, 0.20]},
        "obstacles": [{"name": "table", "shape": "box", "size": [0.8, 1.0, 0.1],
                       "pose": {"xyz": [0.6, 0, -0.05]}}],
        "objects": [{"name": "c0", "shape": "box", "size": [0.05, 0.05, 0.05], "mass": 0.1},
                    {"name": "c1", "shape": "box", "size": [0.05, 0.05, 0.05], "mass": 0.1}],
        "start": {"c0": {"xyz": [0.5, -0.1, 0.025]}, "c1": {"xyz": [0.5, 0.1, 0.025]}},
        "goal": {"c0": {"xyz": [0.5, 0.1, 0.025]}, "c1": {"xyz": [0.5, -0.1, 0.025]}},
    }


def unreachable_dict():
    """swap2 with c1's goal on a longer table beyond the Panda's reach: never solved, so a
    search on it runs until its time limit or an interrupt."""
    d = swap2_dict()
    d["obstacles"][0]["size"] = [1.6, 1.0, 0.1]
    d["obstacles"][0]["pose"] = {"xyz": [1.0, 0, -0.05]}
    d["goal"]["c1"] = {"xyz": [1.3, 0.0, 0.025]}
    return d


def assert_valid(problem, plan):
    """Every plan a test produces: the validator's verdict, replay in physics included."""
    assert plan.solved
    verdict = sast.validate(problem, plan)
    assert verdict.valid, verdict.message
    assert verdict.check == sast.Check.None_


@pytest.fixture(scope="session")
def swap2():
    return sast.Problem.load(data("planner/swap2.yaml"))


@pytest.fixture(scope="session")
def swap2_solved(swap2):
    """The search's plan of swap2 with seed 1, one sampler thread."""
    result = sast.Sast(swap2, seed=1, time_limit=120).solve()
    assert result.status == sast.SastStatus.Solved, result.reason
    assert_valid(swap2, result.plan)
    return result
