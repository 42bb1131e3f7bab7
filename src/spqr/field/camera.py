"""Camera geometry of the ERS-7: pinhole intrinsics, and image point <-> ray <-> ground point.

Shared by the renderer (`spqr.sim.camera`) and perception, so it lives beside the field model
and imports nothing of the simulator. Conventions (DESIGN.md §4): the camera looks along its
+x, +y left, +z up; image u right, v down, origin at the top-left corner of the image, pixel
(i, j) covering [i, i+1) x [j, j+1), so its centre is at (i + 0.5, j + 0.5). Lengths in mm.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from spqr.field.geometry import Pose2D
from spqr.field.robot import ERS7, ROBOT, camera_transform


@dataclass(frozen=True, slots=True)
class CameraIntrinsics:
    """Pinhole model: focal lengths fu, fv and principal point cu, cv in pixels."""

    width: int
    height: int
    fu: float
    fv: float
    cu: float
    cv: float

    @classmethod
    def of(cls, robot: ERS7 = ROBOT) -> CameraIntrinsics:
        """From the image size and the field of view (FIELD.md: 208 x 160, 56.9 x 45.2 deg)."""
        cu, cv = robot.camera_width / 2.0, robot.camera_height / 2.0
        return cls(robot.camera_width, robot.camera_height,
                   cu / math.tan(robot.fov_horizontal / 2), cv / math.tan(robot.fov_vertical / 2),
                   cu, cv)

    def pixel_centers(self) -> tuple[np.ndarray, np.ndarray]:
        """(u, v) of every pixel centre, each H x W."""
        u = np.arange(self.width) + 0.5
        v = np.arange(self.height) + 0.5
        return np.meshgrid(u, v)


def camera_pose(pose: Pose2D, head: tuple[float, float, float], robot: ERS7 = ROBOT,
                body_height: float | None = None, body_pitch: float | None = None) -> np.ndarray:
    """4x4 camera -> global frame for a body at `pose` with head (tilt, pan, nod) in rad."""
    c, s = math.cos(pose.theta), math.sin(pose.theta)
    body = np.array([[c, -s, 0.0, pose.x], [s, c, 0.0, pose.y], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])
    return body @ camera_transform(*head, robot, body_height, body_pitch)


def pixel_to_ray(u: np.ndarray | float, v: np.ndarray | float, intrinsics: CameraIntrinsics
                 ) -> np.ndarray:
    """Camera-frame ray directions (..., 3) through image points, scaled to unit depth (x = 1)."""
    u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    ones = np.ones(np.broadcast(u, v).shape)
    return np.stack([ones, -(u - intrinsics.cu) / intrinsics.fu,
                     -(v - intrinsics.cv) / intrinsics.fv], axis=-1)


def camera_to_pixel(points: np.ndarray, intrinsics: CameraIntrinsics
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(u, v, in_front) of camera-frame points (..., 3); in_front false behind the camera."""
    p = np.asarray(points, dtype=float)
    depth = p[..., 0]
    safe = np.where(depth > 1e-9, depth, np.nan)
    return (intrinsics.cu - intrinsics.fu * p[..., 1] / safe,
            intrinsics.cv - intrinsics.fv * p[..., 2] / safe, depth > 1e-9)


def global_to_pixel(points: np.ndarray, camera: np.ndarray, intrinsics: CameraIntrinsics
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(u, v, in_front) of global points (..., 3) seen by the camera at 4x4 pose `camera`."""
    rel = np.asarray(points, dtype=float) - camera[:3, 3]
    return camera_to_pixel(rel @ camera[:3, :3], intrinsics)


def ray_to_ground(rays: np.ndarray, camera: np.ndarray, height: float = 0.0
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Global (x, y) (..., 2) where camera-frame rays meet the plane z = height, and whether
    they do (rays pointing at or above the horizon never meet it)."""
    d = np.asarray(rays, dtype=float) @ camera[:3, :3].T
    origin = camera[:3, 3]
    hits = d[..., 2] < -1e-9
    t = np.where(hits, (height - origin[2]) / np.where(hits, d[..., 2], -1.0), np.nan)
    return origin[:2] + t[..., None] * d[..., :2], hits


def pixel_to_ground(u: np.ndarray | float, v: np.ndarray | float, camera: np.ndarray,
                    intrinsics: CameraIntrinsics, height: float = 0.0
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Global ground point (..., 2) seen at image point (u, v), and whether there is one."""
    return ray_to_ground(pixel_to_ray(u, v, intrinsics), camera, height)


def ground_to_pixel(xy: np.ndarray, camera: np.ndarray, intrinsics: CameraIntrinsics,
                    height: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(u, v, in_front) of global ground points (..., 2) at z = height."""
    xy = np.asarray(xy, dtype=float)
    z = np.full(xy.shape[:-1] + (1,), height)
    return global_to_pixel(np.concatenate([xy, z], axis=-1), camera, intrinsics)


def horizon_v(u: np.ndarray | float, camera: np.ndarray, intrinsics: CameraIntrinsics
              ) -> np.ndarray:
    """Image row of the horizon at column u: rays above it never reach the ground."""
    r = camera[:3, :3]
    u = np.asarray(u, dtype=float)
    # ray (1, a, b) in camera frame is horizontal when r[2] . (1, a, b) = 0
    a = -(u - intrinsics.cu) / intrinsics.fu
    b = -(r[2, 0] + r[2, 1] * a) / r[2, 2] if abs(r[2, 2]) > 1e-12 else np.full_like(a, np.inf)
    return intrinsics.cv - intrinsics.fv * b
