# SPDX-License-Identifier: BSD-3-Clause
"""Problems from files, YAML text, dicts and the generators; parameters; errors."""
import numpy as np
import pytest

import sast
from conftest import data, run_sast, swap2_dict


def test_load_gives_the_problem_file(swap2):
    assert swap2.name == "swap2"
    assert swap2.object_names == ["c0", "c1"]
    assert swap2.obstacle_names == ["table"]
    assert swap2.object_index("c1") == 1
    assert swap2.object_index("nope") == -1
    start = swap2.start[0]
    assert set(start) == {"xyz", "quat"}
    assert all(isinstance(v, np.ndarray) and v.dtype == np.float64 for v in start.values())
    np.testing.assert_array_equal(start["xyz"], [0.5, -0.1, 0.025])
    np.testing.assert_array_equal(start["quat"], [0.0, 0.0, 0.0, 1.0])
    np.testing.assert_array_equal(swap2.goal[0]["xyz"], [0.5, 0.1, 0.025])
    q = swap2.robot_start
    assert isinstance(q, np.ndarray) and q.dtype == np.float64 and q.shape == (7,)
    np.testing.assert_array_equal(q, [0, -0.785, 0, -2.356, 0, 1.571, 0.785])


def test_poses_in_are_dicts_of_sequences_or_4x4_matrices(swap2):
    place = [0.5, 0.1, 0.025]
    as_lists = [{"xyz": place}, {"xyz": [0.5, -0.1, 0.025], "rpy": [0, 0, 0]}]
    as_arrays = [{"xyz": np.array(place), "quat": np.array([0.0, 0, 0, 1])},
                 np.eye(4) + np.pad(np.array([[0.5], [-0.1], [0.025]]), ((0, 1), (3, 0)))]
    for arrangement in as_lists, as_arrays:
        verdict = sast.check_arrangement(swap2, arrangement)
        assert verdict, verdict.message
    with pytest.raises(TypeError):
        sast.check_arrangement(swap2, [{"xyz": [0.5, 0.1]}, {"xyz": place}])  # 2 values


def test_yaml_dict_and_file_give_the_same_problem(swap2, tmp_path):
    text = swap2.to_yaml()
    assert sast.Problem.from_yaml(text).to_yaml() == text
    assert sast.Problem.from_dict(swap2_dict()).to_yaml() == text
    path = tmp_path / "copy.yaml"
    swap2.save(str(path))
    assert path.read_text() == text
    assert sast.Problem.load(str(path)).to_yaml() == text


def test_generate_is_sast_generate(tmp_path):
    assert sast.problem_families()[:3] == ["reverse", "transform", "rotate"]  # the paper's
    status, out, _ = run_sast("generate", "transform", "--seed", "4")
    assert status == 0
    problem = sast.generate("transform", seed=4)
    assert problem.name == "transform-seed4"
    assert problem.to_yaml() == out
    assert sast.generate("reverse").name == "reverse-seed1"


def test_bad_input_raises_input_error_with_the_cli_message(tmp_path):
    missing = str(tmp_path / "missing.yaml")
    status, _, err = run_sast("check", missing)
    assert status == 2
    with pytest.raises(sast.InputError) as raised:
        sast.Problem.load(missing)
    assert isinstance(raised.value, ValueError)
    assert err == "error: " + str(raised.value) + "\n"

    bad = tmp_path / "bad.yaml"
    with open(data("planner/swap2.yaml")) as f:
        bad.write_text(f.read().replace("size: [0.05, 0.05, 0.05]", "size: [0.05, -0.05, 0.05]", 1))
    status, _, err = run_sast("check", str(bad))
    assert status == 2
    with pytest.raises(sast.InputError) as raised:
        sast.Problem.load(str(bad))
    assert err == "error: " + str(raised.value) + "\n"
    assert "objects[0].size" in str(raised.value)

    d = swap2_dict()
    d["objects"][1]["size"] = [0.05, -0.05, 0.05]
    with pytest.raises(sast.InputError, match=r"^<dict>: objects\[1\]\.size"):
        sast.Problem.from_dict(d)
    with pytest.raises(sast.InputError, match="nope"):
        sast.generate("nope")


def test_parameters_are_the_structs_fields():
    params = sast.SastParams(seed=7, time_limit=20, sampler={"threads": 2},
                             motion=sast.MotionParams(transit_timeout=2.5))
    assert params.seed == 7
    assert params.time_limit == 20
    assert params.sampler.threads == 2
    assert params.sampler.orientation == sast.SampleOrientation.Resting
    assert params.motion.transit_timeout == 2.5
    assert params.motion.transfer_timeout == 1.0  # the library's default
    assert params.motion.collision_model == sast.CollisionModel.Capsules
    params.sampler.threads = 3  # nested structs are changed in place
    params.motion = {"shortcut": False}
    assert params.sampler.threads == 3 and not params.motion.shortcut
    d = params.to_dict()
    assert d["sampler"]["threads"] == 3 and d["motion"]["shortcut"] is False
    assert sast.SastParams(d).to_dict() == d
    assert repr(sast.HtmlViewParams()) == "HtmlViewParams(max_joint_step=0.05)"
    assert sast.ValidateParams(execute=False).pose_tolerance == 1e-4
    with pytest.raises(TypeError, match="unexpected keyword argument 'timeout'"):
        sast.SastParams(timeout=3)
    # As `sast plan --seed -1` and --timeout 0 are refused: a ValueError in the range check's
    # words (the library's constructors check the same ranges: core/params.h).
    with pytest.raises(ValueError, match=r"^SastParams.seed: -1 is outside the valid range"):
        sast.SastParams(seed=-1)
    with pytest.raises(ValueError, match="^SastParams.seed: 18446744073709551616 does not fit"):
        sast.SastParams(seed=2**64)
    with pytest.raises(TypeError):
        sast.SastParams(seed="1")
    with pytest.raises(sast.InputError, match="time_limit.*outside the valid range"):
        sast.Sast(sast.Problem.load(data("planner/swap2.yaml")), time_limit=0)
    status, _, err = run_sast("plan", data("planner/swap2.yaml"), "--timeout", "0")
    assert status != 0 and "outside the valid range" in err
    with pytest.raises(TypeError, match="SimplifyParams.*'seed'"):
        sast.SimplifyParams(seed=1)
