"""Camera robot-frames on recorded match frames: what each robot's image and sight cost, CPU
ms per robot-frame on one thread, beside the oracle's percepts of the same frames (what
camera mode replaces). Run: python -m benchmarks sight_speed [SECONDS].

A spqr v spqr camera match (seed 150100, one half of SECONDS, default 2: with the READY and
SET phases ~36 s simulated, constant light, one thread) is played once, recording its last
`FRAMES` frames: the renderer's inputs and the images and joint angles of robots 1 and 5 (a
red and a blue field player). On those frames, each timed alone as the least CPU time of a
few passes: `render_team` (every robot's image); each robot's sight as `Agent.see` runs it
(dynamic segmentation, blobs, camera matrix, objects and lines), and its stages one by one;
the baseline, the oracle's `perceive_team` of the same frames. The JSON's `extra` holds a
digest of the recorded frames' images and of the percepts sight makes of them: a speed-up
that keeps both digests kept every image and percept bit for bit.
"""

from __future__ import annotations

import hashlib
import os
import sys
from collections import deque
from collections.abc import Callable, Iterable
from pathlib import Path
from tempfile import TemporaryDirectory
from typing import Any

os.environ["SPQR_RENDER_THREADS"] = "1"  # one-core figures; read by the renderer
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from benchmarks.common import Figure, least_cpu, report  # noqa: E402
from spqr.experiments.match import Match, MatchConfig  # noqa: E402
from spqr.field import ROBOT  # noqa: E402
from spqr.field.camera import CameraIntrinsics  # noqa: E402
from spqr.field.robot import camera_transform  # noqa: E402
from spqr.perception.ball import detect_ball  # noqa: E402
from spqr.perception.beacons import detect_beacons  # noqa: E402
from spqr.perception.blobs import find_blobs  # noqa: E402
from spqr.perception.dynamic import DynamicSegmenter  # noqa: E402
from spqr.perception.exclusion import rising_white  # noqa: E402
from spqr.perception.goals import GOAL_COLORS, detect_goal  # noqa: E402
from spqr.perception.lines import detect_lines  # noqa: E402
from spqr.perception.objects import perceive  # noqa: E402
from spqr.perception.projection import Projection  # noqa: E402
from spqr.perception.robots import detect_robots  # noqa: E402
from spqr.representations.camera import CameraImage  # noqa: E402
from spqr.representations.game import TeamColor  # noqa: E402
from spqr.representations.modeling import PlayerIdentity  # noqa: E402
from spqr.representations.motion import JointAngles  # noqa: E402
from spqr.representations.percepts import (  # noqa: E402
    BallPercept,
    LandmarkPercept,
    LinePercept,
    RobotPercept,
)
from spqr.robot.agent import Agent  # noqa: E402
from spqr.sim.camera import CameraRenderer  # noqa: E402
from spqr.sim.lighting_schedule import match_lighting  # noqa: E402
from spqr.sim.oracle import Oracle  # noqa: E402

SEED = 150100
FRAMES = 300
WATCHED = (1, 5)  # robots whose sight is timed
PASSES = 5

Frame = tuple[Any, ...]  # render_team's arguments of one frame
Sight = tuple[CameraImage, JointAngles]


class Recording:
    """The last `FRAMES` frames of a camera match: render inputs, watched robots' sight."""

    def __init__(self, match: Match) -> None:
        self.match = match
        self.frames: deque[Frame] = deque(maxlen=FRAMES)
        self.sights: dict[int, deque[Sight]] = {i: deque(maxlen=FRAMES) for i in WATCHED}
        render, sensed = match.camera.render_team, match.sensed

        def render_team(bodies, teams, heads, ball, now, indices=None, head_rates=None,
                        sway=None):
            self.frames.append(tuple(np.array(a, copy=True) if a is not None else None
                                     for a in (bodies, teams, heads, ball, indices, sway))
                               + (now,))
            return render(bodies, teams, heads, ball, now, indices=indices,
                          head_rates=head_rates, sway=sway)

        def seen(i, images, percepts_of):
            out = sensed(i, images, percepts_of)
            if i in self.sights and i in images:
                self.sights[i].append((out[0], out[1]))
            return out

        match.camera.render_team, match.sensed = render_team, seen


def record(seconds: float, folder: Path) -> Recording:
    match = Match(MatchConfig(seed=SEED, half_duration=seconds, halves=1,
                              teams=("spqr", "spqr"), perception="camera",
                              out=folder / "sight_speed.gz"))
    recording = Recording(match)
    match.run()
    return recording



def render_all(renderer: CameraRenderer, frames: list[Frame], digest: Any = None) -> None:
    for bodies, teams, heads, ball, indices, sway, now in frames:
        for image, truth in renderer.render_team(bodies, teams, heads, ball, now,
                                                 indices=indices, sway=sway):
            if digest is not None:
                digest.update(image.yuv.tobytes())
                digest.update(truth.labels.tobytes())


def see_all(agents: dict[int, Agent], sights: dict[int, list[Sight]], digest: Any = None
            ) -> None:
    """Each watched robot's sight modules on its frames, in order."""
    for robot, frames in sights.items():
        agent = agents[robot]
        for image, joints in frames:
            agent.see([image, joints])
            if digest is not None:
                bb = agent.blackboard
                digest.update(repr((bb[BallPercept], bb[LandmarkPercept], bb[LinePercept],
                                    bb[RobotPercept])).encode())


def stacks(robots: Iterable[int]) -> dict[int, Agent]:
    """A fresh spqr robot stack for each robot (world index: red 0-3, blue 4-7)."""
    return {i: Agent("spqr", PlayerIdentity(TeamColor.RED if i < 4 else TeamColor.BLUE,
                                            i % 4 + 1, SEED), "camera") for i in robots}


def stages(sights: dict[int, list[Sight]]) -> dict[str, Callable[[], object]]:
    """Each stage of sight alone over every watched frame (the segmenter's classes made once,
    in order, for the stages after it)."""
    intrinsics = CameraIntrinsics.of(ROBOT)

    def projection(j: JointAngles) -> Projection:
        return Projection(camera_transform(j.head_tilt, j.head_pan, j.head_nod, ROBOT,
                                           j.body_height, j.body_pitch), intrinsics)

    seen = []
    for frames in sights.values():
        segmenter = DynamicSegmenter()
        for image, joints in frames:
            classes = segmenter.segment(image.yuv)
            seen.append((classes, find_blobs(classes), projection(joints)))

    def segment() -> None:
        for frames in sights.values():
            segmenter = DynamicSegmenter()
            for image, _ in frames:
                segmenter.segment(image.yuv)

    joints = [j for frames in sights.values() for _, j in frames]
    return {
        "dynamic segmentation": segment,
        "blobs": lambda: [find_blobs(c) for c, _, _ in seen],
        "camera matrix": lambda: [projection(j) for j in joints],
        "objects and lines (perceive)": lambda: [perceive(c, b, p) for c, b, p in seen],
        "  ball": lambda: [detect_ball(c, b, p) for c, b, p in seen],
        "  beacons": lambda: [detect_beacons(b, p) for _, b, p in seen],
        "  goals": lambda: [[detect_goal(c, b, p, g) for g in GOAL_COLORS] for c, b, p in seen],
        "  robots": lambda: [detect_robots(c, b, p) for c, b, p in seen],
        "  rising white (line mask)": lambda: [rising_white(b, p) for _, b, p in seen],
        "  field lines (no mask)": lambda: [detect_lines(c, p) for c, _, p in seen],
    }


def oracle_all(oracle: Oracle, frames: list[Frame]) -> None:
    rng = np.random.default_rng(SEED)
    for bodies, teams, heads, ball, indices, sway, now in frames:
        oracle.perceive_team(bodies, heads, ball, teams, rng, ids=indices, time=now, sway=sway)


def main(seconds: float = 2.0) -> None:
    with TemporaryDirectory() as folder:
        recording = record(seconds, Path(folder))
    frames = list(recording.frames)
    sights = {i: list(s) for i, s in recording.sights.items()}
    images = sum(len(f[0]) for f in frames)
    robot_frames = sum(map(len, sights.values()))
    renderer = CameraRenderer(match_lighting(recording.match.config.lighting, seed=SEED))
    oracle = Oracle()
    per_image = 1e3 / images
    oracle_ms = least_cpu(lambda: oracle_all(oracle, frames), PASSES) * per_image
    render_ms = least_cpu(lambda: render_all(renderer, frames), repeats=3) * per_image
    agents = stacks(sights)  # built once: a stack costs ~20 ms to build
    sight_ms = least_cpu(lambda: see_all(agents, sights), PASSES) * 1e3 / robot_frames
    baseline = "oracle percepts of the same frames"
    figures = [
        Figure("render + sight, CPU per robot-frame", render_ms + sight_ms, "ms", baseline,
               oracle_ms, target="<= 1 ms (4x real time, 8 robots, one core)"),
        Figure("render (render_team), CPU per image", render_ms, "ms", baseline, oracle_ms),
        Figure("sight (Agent.see), CPU per robot-frame", sight_ms, "ms", baseline, oracle_ms),
    ]
    figures += [Figure(f"sight stage: {name}", least_cpu(fn, PASSES) * 1e3 / robot_frames, "ms",
                       baseline, oracle_ms) for name, fn in stages(sights).items()]
    image_digest, percept_digest = hashlib.sha256(), hashlib.sha256()
    render_all(renderer, frames, image_digest)
    see_all(stacks(sights), sights, percept_digest)  # fresh stacks: the digest of a first pass
    path = report("sight_speed", figures, seed=SEED, extra={
        "half_seconds": seconds, "frames": len(frames), "images": images,
        "robot_frames": robot_frames, "watched_robots": list(WATCHED),
        "image_digest": image_digest.hexdigest(), "percept_digest": percept_digest.hexdigest(),
        "load_average": os.getloadavg()[0]})
    print(f"wrote {path}")


if __name__ == "__main__":
    main(*(float(a) for a in sys.argv[1:2]))
