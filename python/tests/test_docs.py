# SPDX-License-Identifier: BSD-3-Clause
"""The Python examples of README.md and docs/python.md run as written."""
import os
import re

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
