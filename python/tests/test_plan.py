# SPDX-License-Identifier: BSD-3-Clause
"""Solving, simplifying, validating, plan files and the HTML replay, on real problems."""
import json

import numpy as np
import pytest

import sast
from conftest import assert_valid, data, run_sast, swap2_dict


def test_solve_gives_a_valid_plan_and_its_statistics(swap2, swap2_solved):
    result = swap2_solved
    assert result.reason == ""
    plan = result.plan
    assert plan.problem == "swap2" and plan.seed == 1
    assert len(plan.steps) >= 3  # a swap needs a third place
    assert len(plan.arrangements) == len(plan.steps) + 1
    assert plan.joint_names == [f"panda_joint{i}" for i in range(1, 8)]
    assert plan.stats.length == len(plan.steps) == plan.stats.raw_length
    assert plan.stats.nodes > 2 and plan.stats.motion_plans > 0
    assert plan.stats.stability_checks > 0
    assert result.profile.edges > 0 and result.profile.moves >= result.profile.edges
    assert str(result.profile).startswith("time (s): ")
    step = plan.steps[0]
    assert step.object in (0, 1)
    for path in step.transit, step.transfer:  # waypoints: one row each
        assert isinstance(path, np.ndarray) and path.dtype == np.float64
        assert path.ndim == 2 and path.shape[0] >= 2 and path.shape[1] == 7
    assert set(step.grasp) == {"xyz", "quat"}


def test_the_same_seed_repeats_the_search(swap2, swap2_solved):
    again = sast.Sast(swap2, sast.SastParams(seed=1, time_limit=120)).solve()
    first = json.loads(swap2_solved.plan.to_json(swap2))
    second = json.loads(again.plan.to_json(swap2))
    for timed in first, second:
        del timed["stats"]["solve_time"]
    assert second == first


def test_simplify_keeps_the_plan_valid(swap2_solved):
    # reverse3 takes detours that simplification removes; swap2's 3 moves are already minimal.
    problem = sast.Problem.load(data("planner/reverse3.yaml"))
    params = sast.SastParams(seed=2, time_limit=300)
    result = sast.Sast(problem, params).solve()
    assert result.status == sast.SastStatus.Solved, result.reason
    assert_valid(problem, result.plan)
    simplifier = sast.PlanSimplifier(problem, motion=params.motion)
    shorter, report = simplifier.simplify(result.plan, seed=params.seed)
    assert_valid(problem, shorter)
    assert len(shorter.steps) >= 6  # the fewest moves that reverse three cubes
    assert len(shorter.steps) <= len(result.plan.steps)
    assert shorter.stats.length == len(shorter.steps)
    assert shorter.stats.raw_length == len(result.plan.steps)
    assert report.tried >= report.kept >= 0 and not report.stopped
    assert str(report).startswith("simplify time (s): ")


def test_plan_files_round_trip_and_sast_validate_accepts_them(swap2, swap2_solved, tmp_path):
    plan = swap2_solved.plan
    path = str(tmp_path / "plan.json")
    plan.save(path, swap2)
    with open(path) as f:
        assert f.read() == plan.to_json(swap2)
    loaded = sast.Plan.load(path, swap2)
    for a, b in zip(loaded.steps, plan.steps, strict=True):
        np.testing.assert_array_equal(a.transit, b.transit)
        np.testing.assert_array_equal(a.transfer, b.transfer)
    assert [s.object for s in loaded.steps] == [s.object for s in plan.steps]
    assert loaded.joint_names == plan.joint_names and loaded.seed == plan.seed
    assert len(loaded.arrangements) == len(plan.arrangements)
    parsed = sast.Plan.from_json(plan.to_json(swap2), swap2)
    np.testing.assert_array_equal(parsed.steps[0].transit, plan.steps[0].transit)
    assert_valid(swap2, loaded)
    status, out, _ = run_sast("validate", data("planner/swap2.yaml"), path)
    assert (status, out) == (0, f"valid: {len(plan.steps)} steps\n")

    with pytest.raises(sast.InputError, match=r"^<string>: "):
        sast.Plan.from_json("{}", swap2)
    with pytest.raises(sast.InputError) as raised:
        sast.Plan.load(str(tmp_path / "none.json"), swap2)
    status, _, err = run_sast("validate", data("planner/swap2.yaml"), str(tmp_path / "none.json"))
    assert (status, err) == (2, "error: " + str(raised.value) + "\n")


def test_the_verdict_names_the_failing_check_as_sast_validate_does(swap2, swap2_solved, tmp_path):
    plan = swap2_solved.plan
    steps = plan.steps
    transfer = steps[1].transfer
    transfer[2] = [q + 3.0 for q in transfer[2]]  # far outside the joint limits
    steps[1].transfer = transfer
    plan.steps = steps  # lists are copies: assign them back
    verdict = sast.validate(swap2, plan, execute=False)
    assert not verdict and not verdict.valid
    assert verdict.check == sast.Check.JointLimits
    assert verdict.check_name == "joint limits"
    assert (verdict.step, verdict.phase, verdict.waypoint) == (1, sast.Phase.Transfer, 2)
    assert verdict.arrangement == -1
    path = str(tmp_path / "bad.json")
    plan.save(path, swap2)
    status, out, _ = run_sast("validate", data("planner/swap2.yaml"), path, "--no-execute")
    assert (status, out) == (1, "invalid: " + verdict.message + "\n")


def test_the_search_reports_an_invalid_start():
    d = swap2_dict()
    d["start"]["c1"] = {"xyz": [0.52, -0.1, 0.025]}  # into c0
    result = sast.Sast(sast.Problem.from_dict(d), seed=1, time_limit=60).solve()
    assert result.status == sast.SastStatus.InvalidStart
    assert "c0" in result.reason and "c1" in result.reason
    assert not result.plan.solved and result.plan.steps == []


def test_progress_is_reported_and_an_exception_in_it_stops_the_search(swap2):
    seen = []
    result = sast.Sast(swap2, seed=1, time_limit=120).solve(progress=seen.append)
    assert result.status == sast.SastStatus.Solved
    assert seen and seen[-1].start_tree + seen[-1].goal_tree >= 2
    assert all(p.elapsed >= 0 for p in seen)

    class Enough(Exception):
        pass

    def stop(progress):
        raise Enough(progress.elapsed)

    with pytest.raises(Enough):
        sast.Sast(swap2, seed=1, time_limit=120).solve(progress=stop)


def test_html_view(swap2, swap2_solved, tmp_path):
    path = tmp_path / "plan.html"
    if not sast.html_view_available():
        with pytest.raises(sast.InputError, match="SAST_WITH_VIEWER"):
            sast.save_html_view(str(path), swap2, swap2_solved.plan)
        assert not path.exists()
        return
    page = sast.html_view(swap2, swap2_solved.plan)
    assert page.startswith("<!DOCTYPE html>")
    sast.save_html_view(str(path), swap2, swap2_solved.plan)
    assert path.read_text() == page
    assert sast.html_view(swap2) != page  # start and goal only
    scene = json.loads(sast.scene_json(swap2, swap2_solved.plan, {"max_joint_step": 0.1}))
    assert scene["format"] == "sast-view/1"
    assert len(scene["plan"]["steps"]) == len(swap2_solved.plan.steps)


def test_a_plan_of_another_problem_raises_input_error(swap2_solved):
    # Raised in the worker thread of a long call, raised again in the caller's.
    reverse3 = sast.Problem.load(data("planner/reverse3.yaml"))
    with pytest.raises(sast.InputError, match=r"2 poses for 3 objects"):
        sast.validate(reverse3, swap2_solved.plan)
    with pytest.raises(sast.InputError):
        sast.PlanSimplifier(reverse3).simplify(swap2_solved.plan)
