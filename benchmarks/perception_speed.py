"""Perception speed: ms per 208 x 160 frame for segment + blobs beside OpenCV on the same
classes in the same run, and what the objects and lines cost on top.

Ours: (1) the colour table lookup + `find_blobs` (numba); (2) the whole dynamic pipeline with
its table rebuilt from every full-resolution frame (statistics, clustering, classification)
+ `find_blobs`; (3) object perception (`spqr.perception.objects.perceive`: ball, beacons,
goals, robots, field lines) on those classes and blobs, each detector also alone; (4) the
whole frame as a robot runs it: dynamic segmentation, blobs, camera matrix from the joint
angles, objects. Baseline: the same table applied with numpy (index arithmetic and a take,
`cv2.LUT` cannot index a 3-D table) + `cv2.connectedComponentsWithStats` (4-connected) per
colour class, on 20 rendered frames of the `osaka` light (seed 2026; random views, so the
ball is in few of them: a match's views, where it is in most, cost more), one thread. Each
is timed as wall time (median of 7) and as CPU time of this process (least of 21): on a
shared, oversubscribed machine the CPU time is the steadier figure.
"""

from __future__ import annotations

import os
from collections.abc import Callable

import cv2
import numpy as np

from benchmarks.common import Figure, least_cpu, measure, report
from spqr.field import ROBOT
from spqr.field.camera import CameraIntrinsics
from spqr.field.robot import camera_transform
from spqr.perception.ball import detect_ball
from spqr.perception.beacons import detect_beacons
from spqr.perception.blobs import find_blobs
from spqr.perception.color_table import ColorTable
from spqr.perception.dynamic import DynamicSegmenter
from spqr.perception.goals import GOAL_COLORS, detect_goal
from spqr.perception.lines import detect_lines
from spqr.perception.modules import DEFAULT_TABLE
from spqr.perception.objects import perceive
from spqr.perception.projection import Projection
from spqr.perception.robots import detect_robots
from spqr.representations.camera import COLOR_CLASSES
from spqr.sim.camera import CameraRenderer
from spqr.sim.dataset import random_views
from spqr.sim.lighting import load_lighting

SEED = 2026
FRAMES = 20
CLASSES = range(len(COLOR_CLASSES) - 1)  # every class but unknown, as find_blobs


def frames() -> list[tuple[np.ndarray, tuple[float, float, float]]]:
    """(YUV image, observer's head joint angles) of each view."""
    renderer = CameraRenderer(load_lighting("osaka", seed=SEED), workers=1)
    return [(renderer.render(v.bodies, v.teams, v.heads, v.ball, v.observer, v.time)[0].yuv,
             tuple(float(a) for a in v.heads[v.observer]))
            for v in random_views(np.random.default_rng(SEED), FRAMES, 10.0)]


def opencv_baseline(images: list[np.ndarray], cells: np.ndarray) -> None:
    flat = cells.ravel()
    for yuv in images:
        q = (yuv >> 1).astype(np.int32)
        classes = flat.take((q[..., 0] << 14) | (q[..., 1] << 7) | q[..., 2])
        for code in CLASSES:
            cv2.connectedComponentsWithStats((classes == code).view(np.uint8), connectivity=4)



def main() -> None:
    cv2.setNumThreads(1)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    views = frames()
    images = [yuv for yuv, _ in views]
    table = ColorTable.load(DEFAULT_TABLE)
    dynamic = DynamicSegmenter()
    stance = (ROBOT.standing_body_height, ROBOT.standing_body_pitch)
    intrinsics = CameraIntrinsics.of(ROBOT)
    seen = []  # classes, blobs, projection of each frame, for the object stages alone
    for yuv, head in views:
        classes = DynamicSegmenter().segment(yuv)
        seen.append((classes, find_blobs(classes), Projection.from_joints(*head, ROBOT, *stance)))

    def ours_table() -> None:
        for yuv in images:
            find_blobs(table.classify(yuv))

    def ours_dynamic() -> None:
        for yuv in images:
            find_blobs(dynamic.segment(yuv))

    def segment_only() -> None:
        for yuv in images:
            dynamic.segment(yuv)

    def whole_frame() -> None:
        for yuv, head in views:
            classes = dynamic.segment(yuv)
            perceive(classes, find_blobs(classes),
                     Projection(camera_transform(*head, ROBOT, *stance), intrinsics))

    detectors: dict[str, Callable[[np.ndarray, object, Projection], object]] = {
        "objects (perceive: all below, masks, percepts)": lambda c, b, p: perceive(c, b, p),
        "ball": lambda c, b, p: detect_ball(c, b, p),
        "beacons": lambda c, b, p: detect_beacons(b, p),
        "goals (both colours)": lambda c, b, p: [detect_goal(c, b, p, g) for g in GOAL_COLORS],
        "robots": lambda c, b, p: detect_robots(c, b, p),
        "field lines (no mask)": lambda c, b, p: detect_lines(c, p),
    }

    def stage(fn: Callable[[np.ndarray, object, Projection], object]) -> Callable[[], None]:
        return lambda: [fn(*frame) for frame in seen]

    n = len(images)
    base = measure(lambda: opencv_baseline(images, table.cells), repeats=7, warmup=2)
    t_table = measure(ours_table, repeats=7, warmup=2)
    t_dyn = measure(ours_dynamic, repeats=7, warmup=2)
    t_seg = measure(segment_only, repeats=7, warmup=2)
    ms = 1000.0 / n

    def spread(t):
        return {"min": t.min * ms, "median": t.median * ms, "max": t.max * ms}

    base_name = "numpy table + cv2.connectedComponentsWithStats per class"
    cpu_base = least_cpu(lambda: opencv_baseline(images, table.cells)) * ms
    cpu = {name: least_cpu(fn) * ms for name, fn in
           (("table", ours_table), ("dynamic", ours_dynamic), ("frame", whole_frame))}
    per_detector = {name: least_cpu(stage(fn)) * ms for name, fn in detectors.items()}
    figures = [
        Figure("CPU: colour table + blobs", cpu["table"], "ms/frame", base_name, cpu_base,
               {}, "<= 0.2x"),
        Figure("CPU: dynamic (rebuilt every frame) + blobs", cpu["dynamic"], "ms/frame",
               base_name, cpu_base, {}, "<= 0.5 ms"),
        Figure("CPU: objects and lines (perceive)",
               per_detector["objects (perceive: all below, masks, percepts)"], "ms/frame",
               base_name, cpu_base, {}, ""),
        Figure("CPU: whole frame (dynamic segmentation, blobs, camera matrix, objects)",
               cpu["frame"], "ms/frame", base_name, cpu_base, {}, ""),
        Figure("wall: colour table + blobs", t_table.median * ms, "ms/frame", base_name,
               base.median * ms, spread(t_table), "<= 0.2x"),
        Figure("wall: dynamic (rebuilt every frame) + blobs", t_dyn.median * ms, "ms/frame", base_name,
               base.median * ms, spread(t_dyn), "<= 0.5 ms"),
        Figure("wall: dynamic segmentation alone", t_seg.median * ms, "ms/frame", base_name,
               base.median * ms, spread(t_seg), ""),
    ]
    report("perception_speed", figures, SEED, {"frames": n, "lighting": "osaka",
                                               "baseline_spread": spread(base),
                                               "cpu_ms_per_detector": per_detector,
                                               "load_average": os.getloadavg()})


if __name__ == "__main__":
    main()
