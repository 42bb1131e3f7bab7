"""Pictures of a gait: a MuJoCo offscreen render strip, or a plot of the paw paths."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from spqr.control.gait import GaitParameters
from spqr.control.joint import FRAME, RateLimiter
from spqr.control.robot import LEGS
from spqr.control.walk import WalkEngine, WalkRequest, stance

WIDTH, HEIGHT = 320, 240


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def render_strip(gait: GaitParameters, speed: float, frames: int, path: Path,
                 settle: float = 2.0) -> Path:
    """`frames` side-view snapshots over one step cycle, after `settle` s of walking."""
    import mujoco

    from spqr.control.mujoco.sim import Sim

    sim = Sim(ball=False)
    pose = stance(gait)
    sim.reset(pose, gait.body_pitch)
    engine, limiter = WalkEngine(gait), RateLimiter(pose)
    renderer = mujoco.Renderer(sim.model, HEIGHT, WIDTH)
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_TRACKING
    camera.trackbodyid = sim._trunk
    camera.distance, camera.azimuth, camera.elevation = 0.55, 90.0, -12.0
    request = WalkRequest(speed, 0.0, 0.0)
    for _ in range(round(settle / FRAME)):
        sim.frame(limiter(engine.step(request)))
    every = max(1, round(1.0 / gait.step_frequency / frames / FRAME))
    images = []
    for _ in range(frames):
        for _ in range(every):
            sim.frame(limiter(engine.step(request)))
        renderer.update_scene(sim.data, camera)
        images.append(renderer.render().copy())
    renderer.close()
    strip = np.concatenate(images, axis=1)
    plt = _pyplot()
    path.parent.mkdir(parents=True, exist_ok=True)
    plt.imsave(path, strip)
    return path


def foot_plot(gait: GaitParameters, speed: float, path: Path) -> Path:
    """Side view (x-z) and top view (x-y) of each paw's commanded path over two cycles."""
    engine = WalkEngine(gait)
    request = WalkRequest(speed, 0.0, 0.0)
    for _ in range(round(1.5 / FRAME)):
        engine.step(request)
    track = {leg: [] for leg in LEGS}
    for _ in range(round(2.0 / gait.step_frequency / FRAME)):
        engine.step(request)
        for leg, paw in engine.paw_targets().items():
            track[leg].append(paw)
    plt = _pyplot()
    fig, (side, top) = plt.subplots(1, 2, figsize=(10, 3.8))
    for leg, points in track.items():
        p = np.array(points)
        side.plot(p[:, 0], p[:, 2], label=leg)
        top.plot(p[:, 0], p[:, 1], label=leg)
    side.set(xlabel="x (mm, robot frame)", ylabel="paw height (mm)",
             title=f"{gait.name}: paw paths at {speed:.0f} mm/s (side)")
    top.set(xlabel="x (mm)", ylabel="y (mm)", title="top view")
    top.set_aspect("equal")
    side.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
