"""The head-camera renderer: each robot's 208 x 160 YUV image and its pixel ground truth.

`CameraRenderer(lighting).render(bodies, teams, heads, ball, robot_index, time)` draws what
robot `robot_index` sees from its true camera pose, under the lighting scenario at `time`,
and returns the `CameraImage` with its `PixelTruth` (colour class and object of each pixel).
A renderer reuses its buffers and copies the outputs it returns.

`render_team` draws every robot's image of a frame on `workers` threads (default: two where
the machine has two cores, `SPQR_RENDER_THREADS` overrides): the frame kernel releases the
GIL, each thread draws into its own buffers, and every image is the one `render` draws.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from spqr.core.threads import ThreadCrew
from spqr.field import ERS7, FIELD, ROBOT, Field, Pose2D
from spqr.field.camera import CameraIntrinsics, camera_pose
from spqr.representations.camera import CameraImage, PixelTruth
from spqr.sim import render_kernel as K
from spqr.sim import state as S
from spqr.sim.errors import SimError
from spqr.sim.lighting import CameraResponse, Lighting, frame_light, gamma_table, vignette_map
from spqr.sim.render_scene import (
    MATERIAL_LABEL,
    REFLECTANCE,
    ROBOT_PARTS,
    robot_boxes,
    static_scene,
)
from spqr.sim.visibility import camera_in_world, chain_array, swayed_chains

if TYPE_CHECKING:
    from spqr.sim.lighting_schedule import ScheduledLighting
    from spqr.sim.world import World


@dataclass(slots=True)
class FrameBuffers:
    """Per-pixel work arrays of one frame (H x W)."""

    depth: np.ndarray
    material: np.ndarray
    objects: np.ndarray
    shade: np.ndarray
    hitx: np.ndarray
    hity: np.ndarray
    linear: np.ndarray
    blurred: np.ndarray
    yuv: np.ndarray
    labels: np.ndarray

    @classmethod
    def of(cls, height: int, width: int) -> FrameBuffers:
        def plane(dtype: type) -> np.ndarray:
            return np.zeros((height, width), dtype=dtype)

        def image(dtype: type) -> np.ndarray:
            return np.zeros((height, width, 3), dtype=dtype)

        return cls(plane(np.float64), plane(np.int64), plane(np.int16), plane(np.float64),
                   plane(np.float64), plane(np.float64), image(np.float64), image(np.float64),
                   image(np.uint8), plane(np.uint8))


@dataclass(frozen=True, slots=True)
class TeamFrame:
    """What every robot's image of one frame shares: all robots' blocks (`owner`: whose
    each block is, as a row of the frame), the light array (before each robot's noise key
    and motion blur) and spots, and each body's head chain (its sway applied)."""

    boxes: np.ndarray
    owner: np.ndarray
    light: np.ndarray
    spots: np.ndarray
    chains: np.ndarray


def default_workers() -> int:
    """Threads `render_team` uses: `SPQR_RENDER_THREADS`, else two where there are two cores."""
    given = os.environ.get("SPQR_RENDER_THREADS", "")
    if given:
        if not given.isdigit() or int(given) < 1:
            raise SimError(f"SPQR_RENDER_THREADS={given!r}: expected a whole number >= 1")
        return int(given)
    return max(1, min(2, os.cpu_count() or 1))


def noise_frame(time: float, robot: int) -> int:
    """The key of a frame's noise pattern: each robot and millisecond its own."""
    return int(round(time * 1000.0)) * 64 + (robot % 64)


class CameraRenderer:
    """Renders ERS-7 camera images of the 2005 field under a `Lighting`."""

    def __init__(self, lighting: Lighting | ScheduledLighting | None = None, field: Field = FIELD,
                 robot: ERS7 = ROBOT, body_height: float | None = None,
                 body_pitch: float | None = None, workers: int | None = None) -> None:
        self.lighting = lighting or Lighting()
        self.field, self.robot = field, robot
        self.body_height, self.body_pitch = body_height, body_pitch
        self.intrinsics = intr = CameraIntrinsics.of(robot)
        w, h = intr.width, intr.height
        self.au = -(np.arange(w) + 0.5 - intr.cu) / intr.fu  # ray y per unit depth, by column
        self.bv = -(np.arange(h) + 0.5 - intr.cv) / intr.fv  # ray z per unit depth, by row
        self.lens = np.array([intr.fu, intr.fv, intr.cu, intr.cv])
        self.scene = static_scene(field)
        self._chain = chain_array(robot, body_height, body_pitch)
        self.response = self.lighting.camera
        self.vignette = vignette_map(w, h, self.response)
        self.table = gamma_table(self.response.gamma)
        self.buffers = FrameBuffers.of(h, w)
        self.workers = default_workers() if workers is None else max(1, int(workers))
        self.crew = ThreadCrew(self.workers, "render")
        self._buffers = [self.buffers] + [FrameBuffers.of(h, w) for _ in range(self.workers - 1)]

    def respond(self, time: float) -> None:
        """Follow the camera response at `time` (a lighting schedule may change it): the
        vignette map and gamma table are rebuilt only when their parameters change."""
        response: CameraResponse = self.lighting.camera_at(time)
        if response == self.response:
            return
        old, self.response = self.response, response
        w, h = self.intrinsics.width, self.intrinsics.height
        if (old.vignetting, old.corner_tint) != (response.vignetting, response.corner_tint):
            self.vignette = vignette_map(w, h, response)
        if old.gamma != response.gamma:
            self.table = gamma_table(response.gamma)

    @property
    def stance(self) -> tuple[float, float]:
        """(body height mm, nose-down pitch rad) of the stance the robots' legs hold here."""
        return (self.robot.standing_body_height if self.body_height is None else self.body_height,
                self.robot.standing_body_pitch if self.body_pitch is None else self.body_pitch)

    def camera(self, body: tuple[float, float, float], head: tuple[float, float, float]
               ) -> np.ndarray:
        """4x4 camera -> global frame of a body (x, y, theta) with head (tilt, pan, nod)."""
        return camera_pose(Pose2D(*map(float, body)), tuple(map(float, head)), self.robot,
                           self.body_height, self.body_pitch)

    def blur(self, head_rates: tuple[float, float, float], turn_rate: float = 0.0
             ) -> tuple[float, float]:
        """Image motion (px) during the exposure from head (tilt, pan, nod) and body turn
        rates (rad/s): small-angle approximation, pan/turn sweep u, tilt/nod sweep v."""
        exposure = self.response.exposure
        tilt, pan, nod = head_rates
        return (self.intrinsics.fu * (pan + turn_rate) * exposure,
                self.intrinsics.fv * (tilt + nod) * exposure)

    def render(self, bodies: np.ndarray, teams: np.ndarray, heads: np.ndarray,
               ball: tuple[float, float], robot_index: int, time: float,
               head_rates: tuple[float, float, float] | None = None,
               indices: np.ndarray | None = None, sway: np.ndarray | None = None,
               buffers: FrameBuffers | None = None) -> tuple[CameraImage, PixelTruth]:
        """Robot `robot_index`'s image at `time` s.

        bodies: (n, 3) global x, y, theta of the robots on the field; teams: (n,) 0 red 1 blue;
        heads: (n, 3) tilt, pan, nod (rad); ball: global (x, y); `indices` the robots' world
        indices (object ids; `robot_index` is one of them), default 0..n-1; sway: (n, 3)
        body (pitch, roll, height) offsets from the stance (`spqr.sim.sway`), default none;
        `buffers` to draw into (default the renderer's own).
        """
        idx = np.arange(len(bodies)) if indices is None else np.asarray(indices)
        rows = np.flatnonzero(idx == robot_index)
        if len(rows) != 1 or len(idx) != len(bodies) or len(heads) != len(bodies):
            raise SimError(f"render: robot {robot_index} must be one of the {len(bodies)} "
                           f"rows of bodies and heads (indices {idx.tolist()})")
        frame = self.team_frame(bodies, teams, idx, time, sway)
        return self.draw_robot(frame, bodies, heads, ball, int(rows[0]), robot_index, time,
                               head_rates, buffers)

    def render_team(self, bodies: np.ndarray, teams: np.ndarray, heads: np.ndarray,
                    ball: tuple[float, float], time: float, indices: np.ndarray | None = None,
                    head_rates: np.ndarray | None = None, sway: np.ndarray | None = None
                    ) -> list[tuple[CameraImage, PixelTruth]]:
        """Every robot's image this frame, in row order (the arrays as for `render`: the
        match loop's `bodies, teams, heads` of the robots on the field, `indices` = on_field;
        `head_rates` (n, 3) rad/s for motion blur, `sway` (n, 3) as for `render`)."""
        idx = np.arange(len(bodies)) if indices is None else np.asarray(indices)
        frame = self.team_frame(bodies, teams, idx, time, sway)  # before the threads

        def draw(slot: int, row: int) -> tuple[CameraImage, PixelTruth]:
            return self.draw_robot(frame, bodies, heads, ball, row, int(idx[row]), time,
                                   None if head_rates is None else tuple(head_rates[row]),
                                   self._buffers[slot])

        return self.crew.map(draw, range(len(idx)))

    def team_frame(self, bodies: np.ndarray, teams: np.ndarray, indices: np.ndarray,
                   time: float, sway: np.ndarray | None) -> TeamFrame:
        """What every robot's image at `time` shares (made once a frame, not once a robot)."""
        self.respond(time)
        boxes = robot_boxes(np.asarray(bodies, float), np.asarray(teams), -1, indices)
        light, spots = self.lighting.light_array(time, 0)
        chains = (np.repeat(self._chain[None, :], len(bodies), axis=0) if sway is None
                  else swayed_chains(self._chain, np.asarray(sway, float)))
        return TeamFrame(boxes, np.repeat(np.arange(len(bodies)), len(ROBOT_PARTS)), light,
                         spots, chains)

    def draw_robot(self, frame: TeamFrame, bodies: np.ndarray, heads: np.ndarray,
                   ball: tuple[float, float], row: int, robot_index: int, time: float,
                   head_rates: tuple[float, float, float] | None = None,
                   buffers: FrameBuffers | None = None) -> tuple[CameraImage, PixelTruth]:
        """Row `row`'s image of a `team_frame` (robot `robot_index`: its own block is not
        drawn, its noise pattern is its own)."""
        b = self.buffers if buffers is None else buffers
        x, y, theta = (float(c) for c in bodies[row])
        cam = camera_in_world(x, y, theta, *(float(h) for h in heads[row]), frame.chains[row])
        blur = self.blur(head_rates) if head_rates is not None else (0.0, 0.0)
        light = frame_light(frame.light, noise_frame(time, robot_index), blur)
        self.draw(cam, frame.boxes[frame.owner != row], np.asarray(ball, float), light,
                  frame.spots, b)
        return (CameraImage(b.yuv.copy(), time, robot_index),
                PixelTruth(b.labels.copy(), b.objects.copy()))

    def render_world(self, world: World, robot_index: int, time: float
                     ) -> tuple[CameraImage, PixelTruth]:
        """Robot `robot_index`'s image in a `spqr.sim.world.World` (penalized robots are off
        the field and not drawn)."""
        on = np.flatnonzero(world.robots[:, S.POSTURE] != S.POSTURE_PENALIZED)
        bodies = world.robots[on][:, [S.X, S.Y, S.TH]]
        heads = np.array([world.slots[i].head for i in on]).reshape(-1, 3)
        if robot_index not in on:
            heads = np.vstack([heads, world.slots[robot_index].head])
            bodies = np.vstack([bodies, world.robots[robot_index, [S.X, S.Y, S.TH]]])
            on = np.append(on, robot_index)
        return self.render(bodies, world.robots[on, S.TEAM], heads, world.ball_position,
                           robot_index, time, indices=on)

    def draw(self, cam: np.ndarray, boxes: np.ndarray, ball: np.ndarray, light: np.ndarray,
             spots: np.ndarray, buffers: FrameBuffers | None = None) -> None:
        """The kernels, in one call, into `buffers` (default `self.buffers`; cam is 3x4
        camera -> global)."""
        b, sc = self.buffers if buffers is None else buffers, self.scene
        boxes = boxes if len(boxes) else np.zeros((0, sc.boxes.shape[1]))
        K.draw_frame(cam, self.au, self.bv, self.lens, sc.ground, sc.line_cells, sc.hall,
                     sc.boxes, sc.cylinders, boxes, ball, REFLECTANCE, light, spots,
                     self.vignette, self.table, MATERIAL_LABEL, b.depth, b.material,
                     b.objects, b.shade, b.hitx, b.hity, b.linear, b.blurred, b.yuv, b.labels)
