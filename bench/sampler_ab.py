#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Paired comparison of the sampler's thread settings: the same problems, the same seeds.

    PYTHONPATH=build/python bench/sampler_ab.py run reverse,transform,rotate 20 OUT.jsonl
    bench/sampler_ab.py stats OUT.jsonl

`run` solves each family's problems of seeds 1..N (no simplification) with 1 and 2 sampler
threads, each with and without `search_samples`, the four variants of a problem one after the
other in a rotating order, and writes one JSON line per run. `stats` prints per family whether
the four searches were the same (nodes, raw length) and each variant's median and mean solve
time, mean wait for samples, and the median of its per-problem ratio to 1 thread without help.
"""
import json
import statistics
import sys

VARIANTS = [(1, False), (1, True), (2, False), (2, True)]


def run(families, n, out):
    import sast  # only here: `stats` needs no build

    with open(out, "w", encoding="utf-8") as f:
        for family in families:
            for seed in range(1, n + 1):
                problem = sast.generate(family, seed)
                order = VARIANTS[seed % 4:] + VARIANTS[:seed % 4]
                for threads, help_ in order:
                    params = sast.SastParams(seed=seed, time_limit=120, sampler={
                        "threads": threads, "search_samples": help_})
                    r = sast.Sast(problem, params).solve()
                    row = {"family": family, "seed": seed, "threads": threads, "help": help_,
                           "status": str(r.status), "solve_time": r.plan.stats.solve_time,
                           "nodes": r.plan.stats.nodes, "raw_length": r.plan.stats.raw_length,
                           "sample_wait": r.profile.sample_wait,
                           "rounds": r.profile.sample_rounds,
                           "search_rounds": r.profile.search_rounds}
                    f.write(json.dumps(row) + "\n")
                    f.flush()


def stats(path):
    with open(path, encoding="utf-8") as f:
        rows = [json.loads(line) for line in f]
    runs = {}
    for r in rows:
        runs.setdefault((r["family"], r["seed"]), {})[(r["threads"], r["help"])] = r
    for family in dict.fromkeys(r["family"] for r in rows):
        problems = [v for (fam, _), v in runs.items() if fam == family and len(v) == 4]
        same = sum(len({(v[k]["nodes"], v[k]["raw_length"]) for k in VARIANTS}) == 1
                   for v in problems)
        print(f"{family}: {len(problems)} problems, the same search in all four variants: {same}")
        for k in VARIANTS:
            t = [v[k]["solve_time"] for v in problems]
            ratio = [v[k]["solve_time"] / v[(1, False)]["solve_time"] for v in problems]
            print(f"  {k[0]} thread(s), search_samples {str(k[1]).lower():5}: "
                  f"median {statistics.median(t):.3f} s, mean {statistics.mean(t):.3f} s, "
                  f"wait {statistics.mean(v[k]['sample_wait'] for v in problems):.3f} s, "
                  f"ratio {statistics.median(ratio):.3f}, search rounds "
                  f"{statistics.mean(v[k]['search_rounds'] for v in problems):.1f} of "
                  f"{statistics.mean(v[k]['rounds'] for v in problems):.1f}")


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "run":
        run(sys.argv[2].split(","), int(sys.argv[3]), sys.argv[4])
    elif len(sys.argv) == 3 and sys.argv[1] == "stats":
        stats(sys.argv[2])
    else:
        sys.exit(__doc__)
