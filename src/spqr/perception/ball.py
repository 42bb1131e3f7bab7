"""The ball: the orange blob's outline fitted by a circle, placed by its size and by the ground.

Edge points are the blob's outer contour less the pixels on the image border (a ball cut by
the border keeps its visible arc; `ball_outline`, numba); nearby orange blobs join it (a
ball split by a leg in front of it). The range along the centre ray comes two ways: from the
apparent radius (R / sin of the angular radius: good far away, where the ground is grazed)
and from where the ray meets the plane z = R (good near, where a pixel is little ground);
they are combined by inverse variance, with the pixel error of the fit and the angular
error of the camera matrix.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from spqr.field import FIELD
from spqr.field.model import Color
from spqr.perception.ball_outline import ball_points
from spqr.perception.circle_fit import Circle, fit_circle
from spqr.perception.projection import Projection, polar
from spqr.perception.ranging import Estimate, by_ground, fuse
from spqr.representations.camera import COLOR_CODE
from spqr.representations.perception import Blobs
from spqr.representations.percepts import BallPercept


@dataclass(frozen=True, slots=True)
class BallParams:
    radius: float = FIELD.ball_radius  # mm
    min_area: int = 5  # px: smaller orange specks are noise
    join: float = 0.6  # orange blobs this many ball diameters apart are one ball
    small: float = 3.0  # px: below this radius the blob's area gives the circle
    pixel_sigma: float = 0.5  # px, radius error besides the fit's residual
    angle_sigma: float = 0.03  # rad, error of the camera matrix's pitch (gait sway)
    max_height: float = 250.0  # mm: a ball centre higher than this is no ball
    inside_samples: int = 200  # blob and field pixels the circle fit checks
    edge_samples: int = 160  # edge points the circle fit scores on
    occluder_weight: float = 0.25  # weight of edge points not against the field
    max_carpet: float = 0.25  # share of carpet in the circle (in the image) that refuses it


@dataclass(slots=True)
class BallSighting:
    """The percept and the fitted circle (px) it comes from."""

    percept: BallPercept
    circle: Circle | None


def _ball_regions(blobs: Blobs, params: BallParams
                  ) -> tuple[np.ndarray, tuple[int, int, int, int]] | None:
    """The largest orange blob and those near it, and the crop (u0, v0, u1, v1) of their
    bounding box widened by its size (clipped to the image)."""
    orange = blobs.of_color(Color.ORANGE)
    orange = orange[blobs.regions["area"][orange] >= params.min_area]
    if not len(orange):
        return None
    regions = blobs.regions
    main = regions[orange[0]]
    size = max(int(main["u_max"] - main["u_min"]), int(main["v_max"] - main["v_min"])) + 1
    reach = params.join * 2 * size + 2
    near = ((regions["u_min"][orange] <= main["u_max"] + reach)
            & (regions["u_max"][orange] >= main["u_min"] - reach)
            & (regions["v_min"][orange] <= main["v_max"] + reach)
            & (regions["v_max"][orange] >= main["v_min"] - reach))
    sel = regions[orange[near]]
    u0, v0 = max(0, int(sel["u_min"].min()) - size), max(0, int(sel["v_min"].min()) - size)
    u1 = min(blobs.width, int(sel["u_max"].max()) + size + 1)
    v1 = min(blobs.height, int(sel["v_max"].max()) + size + 1)
    return sel, (u0, v0, u1, v1)


def fit_ball(classes: np.ndarray, blobs: Blobs, params: BallParams = BallParams()
             ) -> Circle | None:
    """The ball's circle in the image (px), or None when there is no orange blob or its
    circle takes in much carpet (`carpet_share`: no ball rather than one far off).

    Edge points against the field (green, white) are surely the ball's outline and count
    fully; the others may be an occluder's outline and count `occluder_weight`. The circle
    may not take in field pixels (it would be bigger than the ball), but it may reach into
    whatever stands in front of the ball."""
    found = _ball_regions(blobs, params)
    if found is None:
        return None
    sel, crop = found
    runs = blobs.runs
    edges, weights, inside, outside, field_pixels, area, mean_u, mean_v = ball_points(
        classes, runs["v"], runs["u_start"], runs["u_end"], sel["first_run"],
        sel["run_count"], *crop, params.inside_samples, params.edge_samples,
        params.occluder_weight)
    circle = fit_circle(edges, weights, inside, outside, field_pixels / max(len(outside), 1))
    if circle is not None and circle.radius >= params.small:
        return circle if carpet_share(classes, circle) <= params.max_carpet else None
    return Circle(float(mean_u), float(mean_v), math.sqrt(area / math.pi), 0.5, 1.0)


EDGE_BLUR = 1.5  # px


def carpet_share(classes: np.ndarray, circle: Circle) -> float:
    """Share of the circle's pixels in the image that are carpet (green): the fit checks
    only its crop, and a ball partly behind a robot's legs can win a circle many times its
    size that reaches out over the carpet (a ball 1 m away seen 4 m off)."""
    h, w = classes.shape
    u0, u1 = max(0, int(circle.u - circle.radius)), min(w, int(circle.u + circle.radius) + 1)
    v0, v1 = max(0, int(circle.v - circle.radius)), min(h, int(circle.v + circle.radius) + 1)
    if u0 >= u1 or v0 >= v1:
        return 0.0
    vv, uu = np.mgrid[v0:v1, u0:u1]
    core = max(circle.radius - EDGE_BLUR, 0.0)  # the rim's pixels are partly carpet anyway
    disc = (uu + 0.5 - circle.u) ** 2 + (vv + 0.5 - circle.v) ** 2 <= core ** 2
    inside = classes[v0:v1, u0:u1][disc]
    return float(np.mean(inside == COLOR_CODE[Color.GREEN])) if inside.size else 0.0


def angular_radius(circle: Circle, projection: Projection, samples: int = 8) -> float:
    """Half the angle (rad) the circle spans seen from the camera: the mean angle between
    the centre ray and rays through points around it (off the optical axis an image circle
    of a given size spans less, by up to 10 % in the image corners)."""
    cx, cy, cz = projection.ray(circle.u, circle.v)
    total = 0.0
    for k in range(samples):
        a = k * (2 * math.pi / samples)
        x, y, z = projection.ray(circle.u + circle.radius * math.cos(a),
                                 circle.v + circle.radius * math.sin(a))
        total += math.acos(min(1.0, max(-1.0, x * cx + y * cy + z * cz)))
    return total / samples


def ball_range(circle: Circle, projection: Projection, params: BallParams) -> Estimate:
    """Horizontal distance (mm) from the camera to the ball centre: by its apparent size,
    and by the ground when the centre ray goes down to z = R, fused."""
    ray = projection.ray(circle.u, circle.v)
    flat = math.hypot(ray[0], ray[1])
    by_size = params.radius / math.sin(angular_radius(circle, projection)) * flat
    sigma_px = params.pixel_sigma + circle.residual
    size = Estimate(by_size, by_size * sigma_px / max(circle.radius, 1e-6))
    fused = fuse([size, by_ground(projection, circle.u, circle.v, params.radius,
                                  params.angle_sigma)])
    return fused if fused is not None else size


def detect_ball(classes: np.ndarray, blobs: Blobs, projection: Projection,
                params: BallParams = BallParams()) -> BallSighting:
    """This frame's ball percept (robot frame) from the orange blobs."""
    circle = fit_ball(classes, blobs, params)
    if circle is None:
        return BallSighting(BallPercept(), None)
    reach = ball_range(circle, projection, params)
    ray = projection.ray(circle.u, circle.v)
    rise = ray[2] / max(math.hypot(ray[0], ray[1]), 1e-9)
    if projection.height + reach.distance * rise > params.max_height:
        return BallSighting(BallPercept(), circle)
    x, y = projection.along_ray(circle.u, circle.v, reach.distance)
    distance, bearing = polar(x, y)
    confidence = (circle.support * min(1.0, circle.radius / params.small)
                  / (1.0 + reach.sigma / reach.distance))
    return BallSighting(BallPercept(True, distance, bearing, x, y, circle.u, circle.v,
                                    circle.radius, float(confidence)), circle)
