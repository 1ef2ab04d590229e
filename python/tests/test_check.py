# SPDX-License-Identifier: BSD-3-Clause
"""check(): `sast check` from Python, the verdicts' details, and the GIL released meanwhile."""
import json
import threading
import time

import pytest
import sast
from conftest import data, run_sast, swap2_dict


def bad_swap2():
    """swap2 with c1 pushed into c0 at the start and c0 in the air in the goal."""
    d = swap2_dict()
    d["start"]["c1"] = {"xyz": [0.52, -0.1, 0.025]}  # into c0
    d["goal"]["c0"] = {"xyz": [0.5, 0.1, 0.15]}  # in the air: it falls
    return sast.Problem.from_dict(d)


def test_a_valid_problem_is_valid_as_sast_check_says(swap2):
    verdict = sast.check(swap2)
    assert verdict and verdict.valid
    for v in verdict.start, verdict.goal:
        assert v and v.collision_free and v.stable and v.message == "valid"
        assert v.moved.displacement < v.tolerance == 0.005  # physics: the default
    lines = [f"{o.name}: {o.message}" for o in verdict.objects]
    assert lines == ["c0: ok: grasped from above at start and goal",
                     "c1: ok: grasped from above at start and goal"]
    status, out, _ = run_sast("check", data("planner/swap2.yaml"))
    assert (status, out) == (0, "start: valid\ngoal: valid\n" + "".join(l + "\n" for l in lines))


def test_objects_are_judged_graspable_and_inside_the_workspace_as_sast_check_json_says(
        tmp_path):
    d = swap2_dict()
    d["goal"]["c1"] = {"xyz": [1.3, 0.0, 0.025]}  # beyond reach, outside the workspace
    d["objects"][0]["mass"] = 100.0  # grams typed as kilograms
    problem = sast.Problem.from_dict(d)
    verdict = sast.check(problem)
    assert not verdict
    c0, c1 = verdict.objects
    assert c0 and c0.moves and c0.grasps > 0 and c0.start.approach == "from above"
    assert set(c0.start.grasp) == {"xyz", "quat"}
    assert c0.warnings == ["mass 100 kg: grams? (0.1 kg)"]
    assert not c1 and c1.start.graspable and not c1.goal.graspable and c1.goal.why
    assert not c1.goal.inside_workspace and "x 1.3 m beyond" in c1.goal.outside
    path = tmp_path / "far.yaml"
    problem.save(str(path))
    status, out, err = run_sast("check", "--json", str(path))
    assert status == 1 and "warning: c0: mass 100 kg: grams?" in err
    objects = json.loads(out)["objects"]
    assert [o["message"] for o in objects] == [c0.message, c1.message]
    assert objects[1]["goal"]["why"] == c1.goal.why


def test_the_details_are_those_of_sast_check_json(tmp_path):
    problem = bad_swap2()
    path = str(tmp_path / "bad.yaml")
    problem.save(path)
    verdict = sast.check(problem)
    assert not verdict and not verdict.start and not verdict.goal

    start = verdict.start
    assert not start.collision_free and start.stable  # stability is judged when collision-free
    assert {start.collision.a, start.collision.b} == {"c0", "c1"}
    assert start.collision.depth > 0.01
    goal = verdict.goal
    assert goal.collision_free and not goal.stable
    assert problem.object_names[goal.moved.object] == "c0"
    assert goal.moved.displacement > 0.1 and goal.tolerance == 0.005

    status, out, _ = run_sast("check", path, "--json")
    assert status == 1
    cli = json.loads(out)
    assert cli["valid"] is False
    assert cli["start"]["message"] == start.message
    assert cli["start"]["collision"] == {"a": start.collision.a, "b": start.collision.b,
                                         "depth": start.collision.depth}
    assert cli["goal"]["message"] == goal.message
    assert cli["goal"]["moved"] == {"object": "c0", "displacement": goal.moved.displacement,
                                    "tolerance": goal.tolerance}
    # Any arrangement: the goal's with c0 put back on the table is valid.
    fixed = problem.goal
    fixed[0] = {"xyz": [0.5, 0.1, 0.025]}
    assert sast.check_arrangement(problem, fixed).message == "valid"


def test_fresh_processes_agree(tmp_path):
    # `sast check` judges start and goal on two threads, each with its own simulator. ODE (as
    # Debian builds it) keeps one cache of geom poses for all threads; until geoms were created
    # and destroyed under a lock, about one fresh process in 20 aborted inside ODE (bad boxes in
    # its hash space). The race showed in fresh processes only, so this runs many.
    path = str(tmp_path / "bad.yaml")
    bad_swap2().save(path)
    runs = [run_sast("check", path, "--json") for _ in range(100)]
    statuses = [status for status, _, _ in runs]
    assert statuses == [1] * len(runs), [(s, err) for s, _, err in runs if s != 1][:2]
    assert all(out == runs[0][1] for _, out, _ in runs)


def test_the_simulation_runs_without_the_gil():
    # Two simulated seconds at the finest time step (2 s of CPU on this VM): long enough for
    # another thread to run.
    d = swap2_dict()
    d["physics"] = {"time_step": 0.0001, "settle_time": 2}
    problem = sast.Problem.from_dict(d)
    ticks = []
    checking = threading.Event()

    def tick():  # Python code that runs only while check() has released the GIL
        checking.wait()
        while checking.is_set():
            ticks.append(1)
            time.sleep(0.005)

    ticker = threading.Thread(target=tick)
    ticker.start()
    checking.set()
    try:
        verdict = sast.check(problem)
    finally:
        checking.clear()
        ticker.join()
    assert verdict.valid, verdict
    assert len(ticks) >= 10


def test_an_arrangement_out_of_range_raises_instead_of_aborting(swap2):
    """Issue 33: a coordinate of 1e300 aborted the interpreter in ODE."""
    far = [dict(pose) for pose in swap2.start]
    far[0]["xyz"] = [1e300, 0.0, 0.0]
    with pytest.raises(sast.InputError, match="arrangement"):
        sast.check_arrangement(swap2, far)
    with pytest.raises(sast.InputError, match="poses for"):
        sast.check_arrangement(swap2, swap2.start[:1])
    assert sast.check_arrangement(swap2, swap2.start).valid
