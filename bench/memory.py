#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Peak memory of solving stacks of N cubes, one fresh process per problem.

    bench/memory.py run BUILD/sast 6,9,12,15,18 SEEDS OUT.jsonl
    bench/memory.py stats OUT.jsonl

`sast bench` logs OMPL's `memory REAL`: the resident memory a run adds to its process. In one
long benchmark process the heap is reused from run to run, so that is mostly 0 and says
nothing about how memory grows with N. `run` measures instead, for each N and each seed
1..SEEDS, the peak resident set (the kernel's maxrss of the child) of
  - `sast check` of the problem: loading it, the robot and the simulators, judging the start
    and the goal, no search (the fixed cost), and
  - `sast plan --json` of the problem with that seed: the search and the simplification,
and writes one JSON line per problem. `stats` prints a Markdown table: per N the median peak of
both, their difference (what the search and the simplification hold at their peak), nodes and
plan lengths.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile


def peak(cmd):
    """Run cmd; its stdout and its peak resident set in MB (Linux reports maxrss in KiB)."""
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL) as p:
        out = p.stdout.read()
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
    return out, usage.ru_maxrss / 1024.0


def run(sast, sizes, seeds, out):
    with open(out, "w", encoding="utf-8") as f, tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            for seed in range(1, seeds + 1):
                problem = os.path.join(tmp, f"stacks-{n}-seed{seed}.yaml")
                subprocess.run([sast, "generate", "stacks", "--objects", str(n), "--seed",
                                str(seed), "-o", problem], check=True)
                _, check_mb = peak([sast, "check", problem])
                text, plan_mb = peak([sast, "plan", problem, "--seed", str(seed), "--json"])
                result = json.loads(text)
                row = {"objects": n, "seed": seed, "status": result["status"],
                       "check_peak_mb": round(check_mb, 1), "plan_peak_mb": round(plan_mb, 1),
                       "nodes": result["nodes"], "raw_length": result["raw_length"],
                       "length": result["length"], "solve_time": result["solve_time"],
                       "simplify_time": result["simplify_time"]}
                f.write(json.dumps(row) + "\n")
                f.flush()


def stats(path):
    with open(path, encoding="utf-8") as f:
        rows = [json.loads(line) for line in f]
    print("| cubes | solved | peak, check (MB) | peak, plan (MB) | plan - check (MB) | nodes | "
          "raw / simplified length |")
    print("|---|---|---|---|---|---|---|")
    for n in dict.fromkeys(r["objects"] for r in rows):
        rs = [r for r in rows if r["objects"] == n]
        solved = [r for r in rs if r["status"] == "solved"]

        def med(key, runs=rs):
            return statistics.median(r[key] for r in runs) if runs else float("nan")

        print(f"| {n} | {len(solved)}/{len(rs)} | {med('check_peak_mb'):.0f} | "
              f"{med('plan_peak_mb'):.0f} | "
              f"{statistics.median(r['plan_peak_mb'] - r['check_peak_mb'] for r in rs):.0f} | "
              f"{med('nodes', solved):.0f} | {med('raw_length', solved):.0f} / "
              f"{med('length', solved):.0f} |")


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "run":
        run(sys.argv[2], [int(n) for n in sys.argv[3].split(",")], int(sys.argv[4]), sys.argv[5])
    elif len(sys.argv) == 3 and sys.argv[1] == "stats":
        stats(sys.argv[2])
    else:
        sys.exit(__doc__)
