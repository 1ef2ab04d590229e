# SPDX-License-Identifier: BSD-3-Clause
"""Timed plans: time_plan() on a real plan, the validator's verdict on it and on a corrupted
timing, the exports as `sast trajectory` writes them."""
import json

import numpy as np
import pytest

import sast
from conftest import assert_valid, data, run_sast


@pytest.fixture(scope="module")
def timed(swap2, swap2_solved):
    plan = swap2_solved.plan
    plan.timing = sast.time_plan(swap2, plan)
    return plan


def test_time_plan_gives_one_timing_per_step_within_the_limits(swap2, timed):
    assert len(timed.timing) == len(timed.steps)
    assert timed.duration == timed.timing[-1].open.end > 0
    first = timed.timing[0]
    assert first.transit[0].time == 0 and not first.transit[0].velocity.any()
    assert first.transit[0].position.shape == (7,)
    assert first.close.start == first.transit[-1].time
    assert first.close.end - first.close.start == sast.TimingParams().gripper_time
    assert first.transfer[0].time == first.close.end
    assert first.close.width == pytest.approx(0.05)  # the cube between the fingers
    assert sast.validate(swap2, timed, execute=False)
    slower = sast.time_plan(swap2, timed, velocity_scale=0.5, gripper_time=1.0)
    assert slower[-1].open.end > timed.duration
    with pytest.raises(sast.InputError, match="velocity_scale"):
        sast.time_plan(swap2, timed, velocity_scale=2)


def test_the_plan_file_keeps_the_timing_and_the_version(swap2, timed, tmp_path):
    path = str(tmp_path / "timed.json")
    timed.save(path, swap2)
    loaded = sast.Plan.load(path, swap2)
    assert loaded.sast_version == sast.__version__
    assert loaded.duration == timed.duration
    assert json.load(open(path))["format"] == "sast-plan/1.1"
    assert run_sast("validate", data("planner/swap2.yaml"), path, "--no-execute")[0] == 0


def test_corrupted_timing_is_invalid(swap2, timed):
    plan = sast.Plan.from_json(timed.to_json(swap2), swap2)
    timing = plan.timing
    points = timing[0].transfer
    points[len(points) // 2].velocity = [9.0] * 7
    timing[0].transfer = points
    plan.timing = timing
    verdict = sast.validate(swap2, plan, execute=False)
    assert not verdict and verdict.check == sast.Check.Timing
    assert "beyond its limit" in verdict.message


@pytest.mark.parametrize("fmt", ["ros-yaml", "ros-json", "csv"])
def test_exports_are_what_sast_trajectory_writes(swap2, timed, tmp_path, fmt):
    path = str(tmp_path / "timed.json")
    timed.save(path, swap2)
    status, out, err = run_sast("trajectory", data("planner/swap2.yaml"), path, "--format", fmt,
                                "--period", "0.1")
    assert status == 0, err
    params = sast.TrajectoryExportParams(period=0.1)
    if fmt == "csv":
        assert sast.trajectory_to_csv(timed, params) == out
    else:
        assert sast.trajectory_to_ros(timed, json=fmt == "ros-json", period=0.1) == out
    if fmt == "ros-json":
        message = json.loads(out)
        assert message["joint_names"] == timed.joint_names
        last = message["points"][-1]["time_from_start"]
        assert last["sec"] + last["nanosec"] * 1e-9 == pytest.approx(timed.duration, abs=1e-9)
    # Keywords change a copy of the parameters, not the default argument's object: a later call
    # without them has the defaults again.
    assert sast.TrajectoryExportParams().period != 0.1
    assert sast.trajectory_to_csv(timed) == sast.trajectory_to_csv(timed,
                                                                   sast.TrajectoryExportParams())


def flat(params, prefix=""):
    """A parameter struct's to_dict() by dotted key as the plan file records it: nested structs
    flattened, enumerations by name in lower case."""
    out = {}
    for key, value in params.items():
        if isinstance(value, dict):
            out.update(flat(value, prefix + key + "."))
        else:
            out[prefix + key] = value.name.lower() if hasattr(value, "name") else value
    return out


def test_the_plan_file_records_every_parameter_of_the_run(swap2, tmp_path):
    params = sast.SastParams(seed=1, time_limit=120, sampler={"queue_size": 3})
    result = sast.Sast(swap2, params).solve()
    assert result.status == sast.SastStatus.Solved, result.reason
    searched = dict(result.plan.parameters)
    assert searched["sampler.queue_size"] == 3 and "simplify.attempts" not in searched
    simplify = sast.SimplifyParams(attempts=3, time_limit=60, motion=params.motion)
    plan, _ = sast.PlanSimplifier(swap2, simplify).simplify(result.plan, seed=params.seed)
    timing = sast.TimingParams(velocity_scale=0.5, gripper_time=0.25)
    plan.timing = sast.time_plan(swap2, plan, timing)
    plan.record_parameters(sast.run_parameters(timing))
    assert_valid(swap2, plan)
    path = str(tmp_path / "plan.json")
    plan.save(path, swap2)

    loaded = sast.Plan.load(path, swap2)
    expected = flat(params.to_dict())
    del expected["seed"]  # the plan's own `seed`
    expected.update(flat(simplify.to_dict(), "simplify."))
    expected.update(flat(timing.to_dict(), "timing."))
    # Every field of the structs, in their order, with the values passed (the non-default
    # ones included) and their types: integers stay integers.
    assert loaded.parameters == list(expected.items())
    assert [type(v) for _, v in loaded.parameters] == [type(v) for v in expected.values()]
    assert loaded.sast_version == sast.__version__
    written = json.load(open(path))["parameters"]
    assert written["sampler.queue_size"] == 3 and written["simplify.attempts"] == 3
    assert written["timing.velocity_scale"] == 0.5 and written["motion.collision_model"] == "capsules"
    assert sast.run_parameters(params) == result.plan.parameters
    # Recording again replaces in place.
    plan.record_parameters(sast.run_parameters(sast.TimingParams()))
    assert dict(plan.parameters)["timing.velocity_scale"] == 1.0
    assert len(plan.parameters) == len(expected)


def test_an_untimed_plan_is_timed_for_export_as_sast_trajectory_does(swap2, swap2_solved,
                                                                     tmp_path):
    untimed = sast.Plan.from_json(swap2_solved.plan.to_json(swap2), swap2)
    untimed.timing = []
    path = str(tmp_path / "untimed.json")
    untimed.save(path, swap2)
    untimed = sast.Plan.load(path, swap2)  # what `sast trajectory` reads, to the last bit
    for fmt, export in ("ros-yaml", sast.trajectory_to_ros), ("csv", sast.trajectory_to_csv):
        status, out, err = run_sast("trajectory", data("planner/swap2.yaml"), path, "--format",
                                    fmt, "--velocity-scale", "0.5")
        assert status == 0, err
        assert export(untimed, problem=swap2, timing=sast.TimingParams(velocity_scale=0.5)) == out
        with pytest.raises(sast.InputError, match="untimed: pass problem="):
            export(untimed)
