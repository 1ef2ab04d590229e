# SPDX-License-Identifier: BSD-3-Clause
"""The Python examples of README.md and docs/python.md run as written, and so do the README's
`build/sast` commands, block after block in one fresh folder."""
import os
import re
import shlex
import subprocess

import pytest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def examples(doc):
    with open(os.path.join(ROOT, doc)) as f:
        return re.findall(r"```python\n(.*?)```", f.read(), re.S)


@pytest.mark.parametrize("doc", ["README.md", "docs/python.md"])
def test_the_python_examples_run(doc, tmp_path, monkeypatch):
    blocks = examples(doc)
    assert blocks
    os.symlink(os.path.join(ROOT, "tests"), tmp_path / "tests")  # their relative paths
    monkeypatch.chdir(tmp_path)
    for code in blocks:
        exec(compile(code, doc, "exec"), {})
    assert (tmp_path / "plan.json").exists()  # each example writes its plan


def commands(doc):
    """The `build/sast ...` lines of the doc's sh blocks, in order, as argument lists."""
    with open(os.path.join(ROOT, doc)) as f:
        blocks = re.findall(r"```sh\n(.*?)```", f.read(), re.S)
    return [shlex.split(line, comments=True) for block in blocks for line in block.splitlines()
            if line.startswith("build/sast ")]


def test_the_readme_commands_run_in_order(tmp_path):
    """From a folder holding nothing but tests/ (the data the commands name): each command
    exits 0, so that none uses a file that no command before it wrote. `sast bench` runs the
    paper's protocol (minutes): its line is run with --trials 1 in its place."""
    os.symlink(os.path.join(ROOT, "tests"), tmp_path / "tests")
    ran = []
    for args in commands("README.md"):
        args = [os.environ["SAST_EXECUTABLE"], *args[1:]]
        if args[1] == "bench":
            args[args.index("--trials") + 1] = "1"
        done = subprocess.run(args, cwd=tmp_path, capture_output=True, text=True, check=False)
        assert done.returncode == 0, f"{shlex.join(args)}:\n{done.stderr}"
        ran.append(args[1])
    assert ran[:4] == ["generate", "view", "plan", "view"], ran
    assert (tmp_path / "plan.html").exists() and (tmp_path / "plan_trajectory.yaml").exists()
