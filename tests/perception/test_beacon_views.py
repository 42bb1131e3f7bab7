"""Beacons where views are hard: a camera rolled by a pan with the neck pitched (the beacon
slants in the image) and a beacon cut by the image border, both within 2 deg and 15 %."""

import math

from object_views import Scene, angle_error, polar_of, see

from spqr.field import FIELD
from spqr.perception.beacons import detect_beacons

BEARING = math.radians(2.0)
DISTANCE = 0.15
BEACON = FIELD.beacons[0]


def _one(scene: Scene, name: str):
    _, blobs, projection = see(scene)
    seen = [s for s in detect_beacons(blobs, projection) if s.percept.name == name]
    assert len(seen) == 1
    return seen[0]


def _placed(scene: Scene, percept, beacon) -> None:
    distance, bearing = polar_of(scene, beacon.x, beacon.y)
    assert abs(percept.distance / distance - 1.0) <= DISTANCE, (percept.distance, distance)
    assert angle_error(percept.bearing, bearing) <= BEARING


def test_beacon_seen_through_a_rolled_camera_at_its_distance():
    """Tilt -0.79, pan -1.13, nod 0.36 rad roll the image: the bands' bounding boxes
    overlap in rows, and a column through them once put this beacon 65 % too far."""
    beacon = next(b for b in FIELD.beacons if b.name == "pink-yellow")
    scene = Scene((576.0, -253.3, -1.3), (-0.785, -1.133, 0.355))
    sighting = _one(scene, beacon.name)
    assert not any(sighting.cut)
    _placed(scene, sighting.percept, beacon)


def test_beacon_cut_by_the_image_border_is_named_and_placed():
    x, y = 0.45 * BEACON.x, 0.1 * BEACON.y
    scene = Scene((x, y, math.atan2(BEACON.y - y, BEACON.x - x) - 0.45))
    sighting = _one(scene, BEACON.name)
    assert sighting.cut[2]  # the side border cuts it
    _placed(scene, sighting.percept, BEACON)
