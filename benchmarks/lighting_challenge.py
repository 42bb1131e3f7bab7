"""The Variable Lighting Challenge: goals in 3 minutes per schedule, dynamic segmentation vs
the colour table calibrated under constant light vs the oracle (upper bound), and detection
recall of ball and goal over time beside the light level (PNG).

    python -m benchmarks.lighting_challenge --seeds 100000..100019 --schedules constant,dimming
    python -m benchmarks.lighting_challenge --budget 2700     # stop starting runs after 45 min

Every run is appended to benchmarks/results/lighting_challenge_runs.jsonl as it ends (a run
already there is not played again), so a bounded benchmark can be continued later. Seeds are
held out (docs/experiments.md) unless told otherwise. Figures: dynamic's mean goals over the
oracle's (target >= 0.8 on every schedule) and over the table's (clearly > 1 where the light
changes, >= 0.9 under constant light).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path

import numpy as np

from benchmarks.common import RESULTS_DIR, Figure, report

SCHEDULES = ("constant", "dimming", "half_off", "combined", "random", "flicker", "warm", "cold")
SEGMENTERS = ("dynamic", "color_table", "oracle")
RUNS = RESULTS_DIR / "lighting_challenge_runs.jsonl"
BIN = 10.0  # s: recall is averaged over bins of this length


def run_one(seed: int, schedule: str, segmenter: str, duration: float) -> dict:
    from spqr.experiments.lighting_challenge import ChallengeConfig, LightingChallenge

    result = LightingChallenge(ChallengeConfig(seed=seed, segmenter=segmenter,
                                               schedule=schedule, duration=duration)).run()
    row = {"seed": seed, "schedule": schedule, "segmenter": segmenter, "duration": duration}
    row |= result.to_dict()
    row["timeline"] = binned(result.detections, duration)
    return row


def binned(detections: np.ndarray, duration: float) -> list[list[float | None]]:
    """Per BIN s: [mean light, ball present, ball seen, goal present, goal seen] counts."""
    rows = []
    for start in np.arange(0.0, duration, BIN):
        d = detections[(detections[:, 0] >= start) & (detections[:, 0] < start + BIN)]
        light = round(float(d[:, 1].mean()), 3) if len(d) else None
        rows.append([light, *(int(d[:, k].sum()) for k in range(2, 6))])
    return rows


def done_runs() -> dict[tuple, dict]:
    if not RUNS.exists():
        return {}
    rows = [json.loads(line) for line in RUNS.read_text().splitlines() if line.strip()]
    return {(r["seed"], r["schedule"], r["segmenter"], r["duration"]): r for r in rows}


def figures(rows: list[dict], schedules: list[str]) -> tuple[list[Figure], dict]:
    figs, table = [], {}
    for schedule in schedules:
        by_seed = {s: {r["seed"]: r["goals"] for r in rows
                       if r["schedule"] == schedule and r["segmenter"] == s} for s in SEGMENTERS}
        paired = sorted(set.intersection(*(set(g) for g in by_seed.values())))
        seeds = len(paired)
        if seeds == 0:
            continue
        goals = {s: [g[seed] for seed in paired] for s, g in by_seed.items()}
        mean = {s: statistics.fmean(g) for s, g in goals.items()}
        table[schedule] = {"seeds": seeds, "seed_list": paired, "mean_goals": mean,
                           "goals": goals}
        figs.append(Figure(f"{schedule}: dynamic goals / 3 min", mean["dynamic"], "goals",
                           "oracle (upper bound)", mean["oracle"],
                           {"seeds": seeds, "table": mean["color_table"]}, ">= 0.8"))
        figs.append(Figure(f"{schedule}: dynamic vs calibrated table", mean["dynamic"], "goals",
                           "color_table (constant light)", mean["color_table"], {"seeds": seeds},
                           ">= 0.9" if schedule == "constant" else "clearly > 1"))
    return figs, table


def plot(rows: list[dict], schedules: list[str], path: Path) -> Path | None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    shown = [s for s in schedules if any(r["schedule"] == s for r in rows)]
    if not shown:
        return None
    fig, axes = plt.subplots(len(shown), 1, figsize=(8, 2.4 * len(shown)), squeeze=False)
    for ax, schedule in zip(axes[:, 0], shown, strict=True):
        light_ax = ax.twinx()
        runs = [r for r in rows if r["schedule"] == schedule]
        for segmenter, style in (("dynamic", "-"), ("color_table", "--")):
            mine = [r for r in runs if r["segmenter"] == segmenter]
            if not mine:
                continue
            counts = sum(np.array([b[1:] for b in r["timeline"]], float) for r in mine)
            t = np.arange(len(counts)) * BIN + BIN / 2
            with np.errstate(invalid="ignore", divide="ignore"):
                ax.plot(t, counts[:, 1] / counts[:, 0], "C0" + style, label=f"ball, {segmenter}")
                ax.plot(t, counts[:, 3] / counts[:, 2], "C1" + style, label=f"goal, {segmenter}")
        columns = zip(*[[b[0] for b in r["timeline"]] for r in runs], strict=True)
        light = [statistics.fmean(v) if (v := [x for x in col if x is not None]) else np.nan
                 for col in columns]
        t = np.arange(len(light)) * BIN + BIN / 2
        light_ax.plot(t, light, "k:", label="light")
        light_ax.set_ylim(0, 1.5)
        light_ax.set_ylabel("light (1 = nominal)")
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("recall")
        seeds = len({r["seed"] for r in runs})
        ax.set_title(f"{schedule} ({seeds} seed{'s' if seeds > 1 else ''})", fontsize=9)
        ax.legend(fontsize=6, loc="lower left", ncol=2)
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def parse_seeds(text: str) -> list[int]:
    first, _, last = text.partition("..")
    return list(range(int(first), int(last or first) + 1))


def main(argv: list[str] | None = None) -> None:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", default="100000..100019", help="A..B, held-out by default")
    parser.add_argument("--schedules", default=",".join(SCHEDULES))
    parser.add_argument("--duration", type=float, default=180.0)
    parser.add_argument("--budget", type=float, default=float("inf"),
                        help="wall seconds after which no new run starts")
    args = parser.parse_args(argv)
    schedules = args.schedules.split(",")
    seeds = parse_seeds(args.seeds)
    done = done_runs()
    start = time.perf_counter()
    RESULTS_DIR.mkdir(parents=True, exist_ok=True)
    for seed in seeds:  # seed by seed: a bounded run covers every schedule alike
        for schedule in schedules:
            for segmenter in SEGMENTERS:
                key = (seed, schedule, segmenter, args.duration)
                if key in done:
                    continue
                if time.perf_counter() - start > args.budget:
                    break
                row = run_one(seed, schedule, segmenter, args.duration)
                done[key] = row
                with RUNS.open("a") as f:
                    f.write(json.dumps(row) + "\n")
                print(f"seed {seed} {schedule:>9} {segmenter:>11}: {row['goals']} goals, "
                      f"{row['own_goals']} own, {row['penalties']} penalties, "
                      f"{row['cpu_seconds']:.0f} s CPU", flush=True)
    rows = [r for r in done.values() if r["seed"] in seeds and r["duration"] == args.duration]
    figs, table = figures(rows, schedules)
    png = plot(rows, schedules, RESULTS_DIR / "lighting_challenge_recall.png")
    cpu = {s: statistics.fmean([r["cpu_seconds"] for r in rows if r["segmenter"] == s])
           for s in SEGMENTERS if any(r["segmenter"] == s for r in rows)}
    report("lighting_challenge", figs, seed=seeds[0], extra={
        "seeds_asked": [seeds[0], seeds[-1]], "duration_s": args.duration, "schedules": table,
        "cpu_seconds_per_run": cpu, "recall_plot": None if png is None else png.name,
        "runs_file": RUNS.name})


if __name__ == "__main__":
    main()
