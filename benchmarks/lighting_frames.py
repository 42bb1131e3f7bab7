"""The lighting challenge's own camera frames through the calibrated table and the dynamic
segmentation: per schedule, pixel accuracy per class and ball / beacon / goal recall.

A `dynamic` challenger plays each schedule of `configs/lighting.toml` (`spqr challenge
lighting`); every frame it renders also goes through the table calibrated under constant
light and a dynamic segmenter of its own (run on every frame, so it keeps its state as the
robot's does), then through the object detectors, scored against the renderer's labels as
`spqr perception eval` scores (`spqr.perception.object_metrics`). Both segmenters see the
same frames, so the schedules differ by what the light does to each of them.
`python -m benchmarks.lighting_frames [SEED] [DURATION]`: development seed 1 and 180 s by
default (docs/lighting_challenge.md, session 14).
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

from benchmarks.common import Figure, report
from spqr.experiments.lighting_challenge import ChallengeConfig, LightingChallenge
from spqr.perception.blobs import find_blobs
from spqr.perception.evaluate import N, confusion_of, scores
from spqr.perception.object_metrics import ObjectScores
from spqr.perception.segmenters import make_segmenter
from spqr.representations.perception import SegmentedImage
from spqr.sim.dataset import View

SCHEDULES = ("constant", "dimming", "half_off", "flicker", "warm", "cold", "combined")
SEGMENTERS = {"table": "color_table", "dynamic": "dynamic"}
KINDS = ("ball", "beacon", "goal")


def play(seed: int, schedule: str, duration: float) -> dict[str, dict]:
    """One challenge run; the confusion and object scores of each segmenter on its frames."""
    challenge = LightingChallenge(ChallengeConfig(seed=seed, segmenter="dynamic",
                                                  schedule=schedule, duration=duration))
    camera, segments = challenge.camera, {k: make_segmenter(v)[0] for k, v in SEGMENTERS.items()}
    counts = {k: np.zeros((N, N), np.int64) for k in SEGMENTERS}
    objects = {k: ObjectScores() for k in SEGMENTERS}
    render = camera.render

    def scored(bodies, teams, heads, ball, robot, now, indices=None, **options):
        image, truth = render(bodies, teams, heads, ball, robot, now, indices=indices, **options)
        row = int(np.flatnonzero(np.asarray(indices) == robot)[0])
        view = View(bodies, teams, heads, tuple(ball), row, now)
        pose = camera.camera(bodies[row], heads[row])
        for name, segment in segments.items():
            classes = segment(image.yuv)
            counts[name] += confusion_of(classes, truth.labels)
            objects[name].add(image, truth, pose, SegmentedImage(classes, name, now),
                              find_blobs(classes, time=now), view)
        return image, truth

    camera.render = scored  # the challenger's own renders, scored as they are made
    while not challenge.referee.finished:
        challenge.step(False)
    return {name: {"pixels": scores(counts[name]), "objects": objects[name].result()}
            for name in SEGMENTERS}


def main() -> None:
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    duration = float(sys.argv[2]) if len(sys.argv) > 2 else 180.0
    started, figures, results = time.process_time(), [], {}
    for schedule in SCHEDULES:
        run = play(seed, schedule, duration)
        results[schedule] = {name: {
            "per_class_accuracy": {c: v["accuracy"] for c, v in r["pixels"]["classes"].items()},
            "recall": {k: r["objects"][k]["recall"] for k in KINDS},
            "precision": {k: r["objects"][k]["precision"] for k in KINDS}}
            for name, r in run.items()}
        for kind in KINDS:  # (none when no such object was in view)
            table, dynamic = (run[n]["objects"][kind]["recall"] for n in ("table", "dynamic"))
            if table is not None:
                figures.append(Figure(f"{schedule}: {kind} recall, dynamic", 100 * dynamic, "%",
                                      "calibrated table", 100 * table))
    report("lighting_frames", figures, seed, {"duration": duration, "schedules": results,
                                              "cpu_seconds": round(time.process_time() - started, 1)})


if __name__ == "__main__":
    main()
