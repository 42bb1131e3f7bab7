"""The 2005 four-legged field as one typed object (every number from shared/FIELD.md).

Global frame: origin at the centre spot, +x towards the skyblue goal, +y to the left when
looking from the yellow goal towards the skyblue goal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from functools import cached_property

from spqr.field.geometry import Pose2D, Rect, Segment


class Color(str, Enum):
    """Colour classes of the four-legged league (the segmentation's output alphabet too)."""

    GREEN = "green"
    WHITE = "white"
    ORANGE = "orange"
    YELLOW = "yellow"
    SKYBLUE = "skyblue"
    PINK = "pink"
    RED = "red"
    BLUE = "blue"
    UNKNOWN = "unknown"


@dataclass(frozen=True, slots=True)
class Beacon:
    """A landmark cylinder outside the side line: white base, two coloured bands."""

    name: str
    x: float
    y: float
    top: Color
    bottom: Color
    radius: float = 50.0
    band_bottom: float = 200.0
    band_top: float = 400.0


@dataclass(frozen=True, slots=True)
class Goal:
    """A goal: interior coloured `color`; posts at (line_x, +-width/2); depth behind the line."""

    color: Color
    line_x: float
    width: float
    depth: float
    height: float
    post_radius: float = 25.0

    @property
    def sign(self) -> int:
        """+1 for the goal at +x, -1 for the goal at -x."""
        return 1 if self.line_x > 0 else -1

    @property
    def posts(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """(left, right) post centres as seen from the field, in the global frame."""
        half = self.width / 2.0
        # Seen from the field centre looking at the goal, "left" is +y for the +x goal.
        return ((self.line_x, self.sign * half), (self.line_x, -self.sign * half))

    @property
    def center(self) -> tuple[float, float]:
        return (self.line_x, 0.0)

    @property
    def interior(self) -> Rect:
        back = self.line_x + self.sign * self.depth
        return Rect(min(self.line_x, back), max(self.line_x, back), -self.width / 2, self.width / 2)


@dataclass(frozen=True, slots=True)
class FieldLine:
    """A white field line drawn as a segment of the given width."""

    name: str
    segment: Segment
    width: float


@dataclass(frozen=True)
class Field:
    """Dimensions of the 2005 field in mm (nominal rule values, FIELD.md)."""

    length: float = 5400.0
    width: float = 3600.0
    carpet_length: float = 6000.0
    carpet_width: float = 4000.0
    line_width: float = 25.0
    goal_width: float = 800.0
    goal_depth: float = 300.0
    goal_height: float = 300.0
    penalty_area_width: float = 1300.0
    penalty_area_depth: float = 650.0
    center_circle_radius: float = 180.0
    beacon_x: float = 1350.0
    beacon_y: float = 1950.0
    dropin_from_goal_line: float = 400.0
    dropin_from_side_line: float = 1000.0
    ball_radius: float = 42.0

    @property
    def half_length(self) -> float:
        return self.length / 2.0

    @property
    def half_width(self) -> float:
        return self.width / 2.0

    @cached_property
    def playing_area(self) -> Rect:
        """Inside the goal lines and side lines."""
        return Rect(-self.half_length, self.half_length, -self.half_width, self.half_width)

    @cached_property
    def carpet(self) -> Rect:
        return Rect(
            -self.carpet_length / 2, self.carpet_length / 2,
            -self.carpet_width / 2, self.carpet_width / 2,
        )

    @cached_property
    def goals(self) -> dict[Color, Goal]:
        """The yellow goal at -x, the skyblue goal at +x."""
        return {
            Color.YELLOW: Goal(Color.YELLOW, -self.half_length, self.goal_width,
                               self.goal_depth, self.goal_height),
            Color.SKYBLUE: Goal(Color.SKYBLUE, self.half_length, self.goal_width,
                                self.goal_depth, self.goal_height),
        }

    @cached_property
    def beacons(self) -> tuple[Beacon, ...]:
        """Left-side beacons carry the nearer goal's colour on top, right-side ones pink."""
        bx, by = self.beacon_x, self.beacon_y
        return (
            Beacon("skyblue-pink", bx, by, Color.SKYBLUE, Color.PINK),
            Beacon("pink-skyblue", bx, -by, Color.PINK, Color.SKYBLUE),
            Beacon("yellow-pink", -bx, by, Color.YELLOW, Color.PINK),
            Beacon("pink-yellow", -bx, -by, Color.PINK, Color.YELLOW),
        )

    def penalty_area(self, goal: Color) -> Rect:
        """The goal box in front of the given goal."""
        g = self.goals[goal]
        inner = g.line_x - g.sign * self.penalty_area_depth
        half = self.penalty_area_width / 2
        return Rect(min(g.line_x, inner), max(g.line_x, inner), -half, half)

    @cached_property
    def lines(self) -> tuple[FieldLine, ...]:
        """Straight field lines (the centre circle is in `center_circle_radius`)."""
        hl, hw, w = self.half_length, self.half_width, self.line_width
        segs = [
            ("side-left", Segment(-hl, hw, hl, hw)),
            ("side-right", Segment(-hl, -hw, hl, -hw)),
            ("goal-line-yellow", Segment(-hl, -hw, -hl, hw)),
            ("goal-line-skyblue", Segment(hl, -hw, hl, hw)),
            ("halfway", Segment(0.0, -hw, 0.0, hw)),
        ]
        for color, name in ((Color.YELLOW, "yellow"), (Color.SKYBLUE, "skyblue")):
            box = self.penalty_area(color)
            front = box.x_max if self.goals[color].sign < 0 else box.x_min
            line_x = self.goals[color].line_x
            segs += [
                (f"penalty-front-{name}", Segment(front, box.y_min, front, box.y_max)),
                (f"penalty-left-{name}", Segment(line_x, box.y_max, front, box.y_max)),
                (f"penalty-right-{name}", Segment(line_x, box.y_min, front, box.y_min)),
            ]
        return tuple(FieldLine(name, seg, w) for name, seg in segs)

    @cached_property
    def throw_in_points(self) -> tuple[tuple[float, float], ...]:
        """The four drop-in points, 400 mm from a goal line and 1000 mm from a side line."""
        x = self.half_length - self.dropin_from_goal_line
        y = self.half_width - self.dropin_from_side_line
        return tuple((sx * x, sy * y) for sx in (-1, 1) for sy in (-1, 1))

    # --- helpers the rest of the stack needs -------------------------------------------

    def inside_field(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Inside the lines (margin > 0 also accepts points just outside)."""
        return self.playing_area.contains(x, y, margin)

    def on_carpet(self, x: float, y: float, margin: float = 0.0) -> bool:
        return self.carpet.contains(x, y, margin)

    def nearest_line(self, x: float, y: float) -> tuple[FieldLine | None, float]:
        """The nearest straight line and its distance; the centre circle counts as None."""
        best, dist = min(((ln, ln.segment.distance_to(x, y)) for ln in self.lines),
                         key=lambda item: item[1])
        circle = abs(math.hypot(x, y) - self.center_circle_radius)
        return (None, circle) if circle < dist else (best, dist)

    def landmarks_in_view(self, pose: Pose2D, fov: float, max_range: float = 6000.0
                          ) -> list[tuple[str, float, float]]:
        """Beacons and goal posts whose bearing lies within +-fov/2 of the pose's heading.

        Returns (name, distance mm, bearing rad) — the expected observations from a pose
        (no occlusion; the oracle adds that).
        """
        points = [(b.name, b.x, b.y) for b in self.beacons]
        for goal in self.goals.values():
            left, right = goal.posts
            points += [(f"{goal.color.value}-post-left", *left),
                       (f"{goal.color.value}-post-right", *right)]
        seen = []
        for name, px, py in points:
            lx, ly = pose.to_local(px, py)
            dist, bearing = math.hypot(lx, ly), math.atan2(ly, lx)
            if abs(bearing) <= fov / 2 and dist <= max_range:
                seen.append((name, dist, bearing))
        return seen


FIELD = Field()
