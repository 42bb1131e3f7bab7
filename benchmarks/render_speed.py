"""Camera renderer: ms per 208 x 160 frame, numba kernels vs the pure-numpy reference of the
same renderer (`spqr.sim.render_reference`, same scenes, bit-identical output), and what the
camera costs a 4 v 4 match per simulated second. Run: python -m benchmarks render_speed.

Scenes: 8 robots (4 per team) uniformly on the field, random head angles within the ERS-7
limits, the ball anywhere on the field, the `osaka` scenario (gradient and four spots); each
scene rendered from robot 0's camera, as one robot's cognition frame of the match loop.
"""

from __future__ import annotations

import math
import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from benchmarks.common import Figure, measure, report  # noqa: E402
from benchmarks.oracle import cpu_seconds  # noqa: E402
from spqr.sim.camera import CameraRenderer, noise_frame  # noqa: E402
from spqr.sim.lighting import load_lighting  # noqa: E402
from spqr.sim.render_reference import render_reference  # noqa: E402
from spqr.sim.render_scene import robot_boxes  # noqa: E402

SEED = 2005
SCENES = 20
ROBOTS = 8
FRAMES_PER_SECOND = ROBOTS * 30  # 8 robots, one camera frame each at 30 Hz


def scenes(rng: np.random.Generator) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    out = []
    for _ in range(SCENES):
        bodies = np.column_stack([rng.uniform(-2700, 2700, ROBOTS),
                                  rng.uniform(-1800, 1800, ROBOTS),
                                  rng.uniform(-math.pi, math.pi, ROBOTS)])
        heads = np.column_stack([rng.uniform(-1.3, 0.0, ROBOTS), rng.uniform(-1.5, 1.5, ROBOTS),
                                 rng.uniform(-0.26, 0.78, ROBOTS)])
        out.append((bodies, heads, rng.uniform([-2700, -1800], [2700, 1800])))
    return out


def kernel_runner(renderer: CameraRenderer, frames: list):
    teams = np.arange(ROBOTS) // 4

    def run() -> None:
        for k, (bodies, heads, ball) in enumerate(frames):
            renderer.render(bodies, teams, heads, ball, 0, k / 30)
    return run


def reference_runner(renderer: CameraRenderer, frames: list):
    teams = np.arange(ROBOTS) // 4

    def run() -> None:
        for k, (bodies, heads, ball) in enumerate(frames):
            light, spots = renderer.lighting.light_array(k / 30, noise_frame(k / 30, 0))
            render_reference(renderer.camera(bodies[0], heads[0])[:3], renderer.au, renderer.bv,
                             renderer.lens, renderer.scene, robot_boxes(bodies, teams, 0), ball,
                             light, spots, renderer.vignette, renderer.table)
    return run


def main() -> None:
    frames = scenes(np.random.default_rng(SEED))
    renderer = CameraRenderer(load_lighting("osaka", seed=SEED))
    fast = measure(kernel_runner(renderer, frames), repeats=9, warmup=2)
    slow = measure(reference_runner(renderer, frames), repeats=3, warmup=1)
    fast_ms, slow_ms = fast.median / SCENES * 1e3, slow.median / SCENES * 1e3
    cpu_ms = cpu_seconds(kernel_runner(renderer, frames)) / SCENES * 1e3
    cpu_ref_ms = cpu_seconds(reference_runner(renderer, frames), repeats=2) / SCENES * 1e3
    figures = [
        Figure("render 208x160 frame (numba, one core)", fast_ms, "ms",
               "pure-numpy reference (same renderer)", slow_ms,
               spread={"min": fast.min / SCENES * 1e3, "max": fast.max / SCENES * 1e3},
               target="<= 1 ms"),
        Figure("render, CPU time per frame (least of 5; robust on a shared machine)", cpu_ms,
               "ms", "pure-numpy reference, CPU time (least of 2)", cpu_ref_ms,
               target="<= 1 ms"),
        Figure("camera per simulated second (8 robots x 30 Hz)", fast_ms * FRAMES_PER_SECOND,
               "ms", "real time", 1000.0, target="< 0.25"),
    ]
    report("render_speed", figures, seed=SEED,
           extra={"scenes": SCENES, "robots": ROBOTS, "scenario": "osaka",
                  "render_cpu_ms_min": cpu_ms})


if __name__ == "__main__":
    main()
