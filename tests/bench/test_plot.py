# SPDX-License-Identifier: BSD-3-Clause
"""bench/plot on the log of a real (tiny) `sast bench` run: both pictures, and its errors."""
import os
import subprocess
import sys

SAST = os.environ["SAST_EXECUTABLE"]
PLOT = os.environ["SAST_PLOT"]
PNG = b"\x89PNG\r\n\x1a\n"


def test_draws_solve_times_and_the_scaling_of_stacks(tmp_path):
    log = tmp_path / "bench.log"
    subprocess.run([SAST, "-q", "bench", "stacks", "--objects", "2,3", "--trials", "1",
                    "--timeout", "60", "--no-simplify", "--log", str(log), "--summary",
                    str(tmp_path / "bench.md")], check=True)
    table = tmp_path / "table.md"
    done = subprocess.run([sys.executable, PLOT, str(log), "-o", str(tmp_path), "--table",
                           str(table)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert f"wrote {table}" in done.stderr
    rows = {line.split(" | ")[0]: line.split(" | ") for line in table.read_text().splitlines()}
    # Each row: planner, solved, solve time, nodes, found length, simplify time, simplified
    # length, minimum (2N for stacks-N), share at the minimum, feasible, valid.
    for n in (2, 3):
        row = rows[f"| SAST stacks-{n}"]
        assert row[1] == "1/1", row
        assert row[7] == str(2 * n), row
        assert row[9] == "1/1", row
    assert "| 3 | " in table.read_text()  # the per-move profile of stacks-3
    for name in ("solve_times.png", "scaling.png"):
        data = (tmp_path / name).read_bytes()
        assert data.startswith(PNG), name
        assert len(data) > 10000, name  # a drawn figure, not an empty canvas
        assert f"wrote {tmp_path / name}" in done.stderr


def test_a_missing_log_or_directory_is_an_error(tmp_path):
    done = subprocess.run([sys.executable, PLOT, str(tmp_path / "none.log")],
                          capture_output=True, text=True)
    assert done.returncode != 0
    assert "none.log: no such file" in done.stderr
    log = tmp_path / "x.log"
    log.write_text("not a log\n")
    done = subprocess.run([sys.executable, PLOT, str(log), "-o", str(tmp_path / "nodir")],
                          capture_output=True, text=True)
    assert done.returncode != 0
    assert "--output" in done.stderr
    assert not list(tmp_path.glob("*.png"))


def test_variants_of_one_planner_are_told_apart():
    """Logs of two variants (here --uniform-orientations) name their planners alike: the boxes
    are per configuration, labelled with the settings that differ."""
    import importlib.machinery
    import importlib.util
    loader = importlib.machinery.SourceFileLoader("sast_plot", PLOT)
    spec = importlib.util.spec_from_loader("sast_plot", loader)
    plot = importlib.util.module_from_spec(spec)
    loader.exec_module(plot)

    def run(pid, name, uniform):
        return {"plannerid": pid, "planner": name,
                "settings": f"threads = 1\n;uniform_orientations = {uniform}\n;"}
    groups = plot.by_configuration([run(1, "SAST reverse", 0), run(2, "SAST reverse", 1),
                                    run(2, "SAST reverse", 1), run(3, "SAST rotate", 0)])
    assert sorted(groups) == ["SAST reverse\nuniform_orientations = 0",
                              "SAST reverse\nuniform_orientations = 1", "SAST rotate"]
    assert len(groups["SAST reverse\nuniform_orientations = 1"]) == 2
