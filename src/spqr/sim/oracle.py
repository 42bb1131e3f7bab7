"""Oracle percepts: what a robot would perceive this frame, taken from the true world.

The fast substitute for camera + perception (DESIGN.md §5): objects are perceived when they
project into the ERS-7 image from the true camera pose, are not hidden behind another robot,
and survive a distance- and visibility-dependent miss; what is perceived carries relative
distance noise and bearing noise (`OracleConfig`). By default the errors persist over
frames and misses come in bursts (`oracle_persistence`), and objects are confused as a
colour-table vision confuses them (`oracle_confusion`). All percepts are in the robot frame.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import astuple

import numpy as np

from spqr.field import ERS7, FIELD, ROBOT, Color, Field, Pose2D
from spqr.representations.game import TEAM_COLORS
from spqr.representations.percepts import (
    BallPercept,
    BeaconPercept,
    GoalPercept,
    GoalPostPercept,
    LandmarkPercept,
    LinePercept,
    LineSegmentPercept,
    Percepts,
    PostSide,
    RobotPercept,
    SeenRobot,
)
from spqr.sim import oracle_confusion as confusion
from spqr.sim import oracle_kernel as kernel
from spqr.sim.oracle_config import KINDS, OracleConfig
from spqr.sim.oracle_persistence import PerceptMemory, slot_kinds
from spqr.sim.visibility import chain_array, lens_array

SIDES = {0: PostSide.LEFT, 1: PostSide.RIGHT, -1: PostSide.UNKNOWN}
POST_PROBE = 100.0  # mm inside a post: goal colour there in the image tells which post it is
ROBOT_BODY_BOTTOM = 95.0  # mm: lower edge of the ERS-7's white body (render_scene.ROBOT_PARTS)

Rows = list[list[float]]
"""The perceived objects of one frame, one row each (layout of `oracle_kernel.observe`)."""
NO_LANDMARKS, NO_LINES, NO_ROBOTS = LandmarkPercept(), LinePercept(), RobotPercept()
"""What an observer that reads only its ball gets of the rest (`perceive_team`'s ball_only)."""


class Oracle:
    """Percepts from the truth for any robot on the field; cheap to build, one per match.

    `perceive` takes the observer's true global pose and head angles, the ball and every
    robot (rows x, y, theta, ... in the global frame) and returns this frame's `Percepts`;
    `perceive_team` does the same for several robots in one call. An oracle reuses its
    output buffers and remembers each observer's persisting errors: one oracle per match
    and thread, called once per observer and frame.
    """

    def __init__(self, config: OracleConfig | None = None, field: Field = FIELD,
                 robot: ERS7 = ROBOT, body_height: float | None = None,
                 body_pitch: float | None = None) -> None:
        self.config = config or OracleConfig()
        self.field = field
        self.robot = robot
        cfg = self.config
        self._chain = chain_array(robot, body_height, body_pitch)
        self._lens = lens_array(robot, cfg.near_clip)
        # one row per kind, columns in PerceptNoise field order (oracle_kernel.N_*)
        self._noise = np.array([astuple(getattr(cfg, kind)) for kind in KINDS])
        goals = list(field.goals.values())
        misc = np.zeros(kernel.MISC_COUNT)
        misc[kernel.M_PARTIAL] = cfg.partial_power
        misc[kernel.M_GHOST] = cfg.ball_false_positive_rate
        misc[kernel.M_MIN_LINE] = cfg.min_line_length
        misc[kernel.M_BALL_R] = field.ball_radius
        misc[kernel.M_GOAL_HEIGHT] = field.goal_height
        misc[kernel.M_GOAL_HALF] = field.goal_width / 2
        misc[kernel.M_POST_PROBE] = POST_PROBE
        misc[kernel.M_BEACON_R] = field.beacons[0].radius
        self._misc = misc
        self._box = np.array([cfg.robot_length, cfg.robot_width, cfg.robot_height])
        self._beacons = np.array([(b.x, b.y) for b in field.beacons])
        self._posts = np.array([post for goal in goals for post in goal.posts])
        self._goal_x = np.array([goal.line_x for goal in goals])
        self._lines = np.array([(ln.segment.x1, ln.segment.y1, ln.segment.x2, ln.segment.y2)
                                for ln in field.lines])
        self._beacon_ids = [(b.name, b.top, b.bottom) for b in field.beacons]
        self._goal_colors: list[Color] = [goal.color for goal in goals]
        self._post_goals = [goal.color for goal in goals for _ in goal.posts]
        self._tables: dict[int, np.ndarray] = {}  # reused output buffer per robot count
        self._team_tables: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}
        self._layout = kernel.table_rows(len(self._beacons), len(self._posts),
                                         len(self._goal_x), len(self._lines), 0)
        self._layout_array = np.array(self._layout, np.int64)
        self._memory = PerceptMemory(cfg, len(self._lines)) if cfg.persistent else None
        self._tail_slots: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self._confused = cfg.confused
        self._outliers = cfg.outliers
        self._rates = self._confusion_rates(field)
        self._beacon_post = self._beacon_posts(field, goals)

    def _confusion_rates(self, field: Field) -> np.ndarray:
        cfg = self.config
        rates = np.zeros(confusion.RATE_COUNT)
        rates[confusion.R_RED_BALL], rates[confusion.R_ROBOT_LINE] = (cfg.red_as_ball,
                                                                      cfg.robot_as_line)
        rates[confusion.R_BEACON_GOAL] = cfg.beacon_as_goal
        rates[confusion.R_LINE_RANGE] = cfg.line.max_range
        rates[confusion.R_BALL_RANGE] = cfg.ball.max_range
        rates[confusion.R_BODY_BOTTOM] = ROBOT_BODY_BOTTOM
        rates[confusion.R_BODY_LENGTH] = cfg.robot_length
        rates[confusion.R_BALL_RADIUS] = field.ball_radius
        return rates

    def _beacon_posts(self, field: Field, goals: list) -> np.ndarray:
        """Per beacon, the first post row of the goal of its non-pink colour."""
        colors = [goal.color for goal in goals]
        return np.array([self._layout[2] + 2 * colors.index(b.top if b.top != Color.PINK
                                                              else b.bottom)
                         for b in field.beacons], float)

    def perceive(self, pose: Pose2D | Sequence[float], head: Sequence[float],
                 ball: Sequence[float], robots: np.ndarray, teams: np.ndarray,
                 rng: np.random.Generator, observer: int = -1, time: float | None = None
                 ) -> Percepts:
        """This frame's percepts of the robot at `pose` with head angles (tilt, pan, nod).

        ball: (x, y) or (x, y, z) of its centre, global mm. robots: (N, >=3) global poses of
        the robots on the field (extra columns ignored), teams: (N,) codes of TEAM_COLORS;
        the row `observer` (the perceiving robot itself, if listed) is skipped and keys its
        persisting errors; time: s (default: one `frame_period` after its last call).
        """
        if isinstance(pose, Pose2D):
            x, y, theta = pose.x, pose.y, pose.theta
        else:
            x, y, theta = float(pose[0]), float(pose[1]), float(pose[2])
        robots = _robot_table(robots)
        u, g, v, w, o = self._draws(rng, 1, len(robots))
        if self._memory is not None:
            self._memory.apply(u, g, v, np.array([int(observer)]), np.arange(len(robots)),
                               time, self.config.frame_period)
        self._tails(g, o, len(robots))
        head3 = (float(head[0]), float(head[1]), float(head[2]))
        rows = self._observe((x, y, theta), head3, self._ball_centre(ball), robots,
                             int(observer), u[0], g[0])
        if self._confused:
            table = np.zeros((len(rows) + len(robots) + 1, kernel.ROW_WIDTH))
            if rows:
                table[:len(rows)] = rows
            n = self._confuse(table, len(rows), (x, y, theta), head3, teams, w[0])
            rows = table[:n].tolist()
        return self._assemble(rows, teams)

    def _draws(self, rng: np.random.Generator, m: int, n_robots: int
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray | None,
                          np.ndarray | None]:
        """Each observer's draws, in blocks: the kernel's uniforms u and normals g, then the
        burst transitions' uniforms v, the confusions' w and the tails' o when the config
        uses them (v, w and o in one call: the generator's stream is the same as three)."""
        n_uniform, n_normal = kernel.draw_counts(len(self._lines), n_robots)
        u, g = rng.random((m, n_uniform)), rng.standard_normal((m, n_normal))
        widths = (n_uniform if self._memory is not None else 0,
                  confusion.draw_count(len(self._beacons), n_robots) if self._confused else 0,
                  n_normal if self._outliers else 0)
        rest = rng.random(m * sum(widths))
        blocks, start = [], 0
        for width in widths:
            blocks.append(rest[start:start + m * width].reshape(m, width) if width else None)
            start += m * width
        v, w, o = blocks
        return u, g, v, w, o

    def _tails(self, g: np.ndarray, o: np.ndarray | None, n_robots: int) -> None:
        """Turn the normal draws with o below their kind's outlier share into tail draws:
        scaled by the tail sigma over the core sigma (`PerceptNoise.outlier_*`)."""
        if o is None:
            return
        if n_robots not in self._tail_slots:
            kinds = slot_kinds(len(self._lines), n_robots)[1]
            cfg = [getattr(self.config, k) for k in KINDS]
            share = np.array([cfg[k].outlier_share for k in kinds])
            distance = np.arange(len(kinds)) % 2 == 0  # draws come in (distance, bearing)
            scale = np.array([(c.outlier_distance_ratio / c.distance_ratio if d
                               else c.outlier_bearing_sigma / c.bearing_sigma)
                              if (c.distance_ratio if d else c.bearing_sigma) > 0 else 0.0
                              for c, d in zip((cfg[k] for k in kinds), distance, strict=True)])
            self._tail_slots[n_robots] = (share, scale)
        kernel.tail_draws(g, o, *self._tail_slots[n_robots])

    def _confuse(self, table: np.ndarray, n: int, pose: tuple[float, float, float],
                 head: tuple[float, float, float], teams: np.ndarray, w: np.ndarray) -> int:
        return confusion.confuse(table, n, self._layout_array, np.array(pose),
                                 np.array(head), self._chain, self._lens,
                                 np.asarray(teams, np.int64), self._beacon_post, self._rates, w)

    def perceive_team(self, robots: np.ndarray, heads: np.ndarray, ball: Sequence[float],
                      teams: np.ndarray, rng: np.random.Generator,
                      observers: Sequence[int] | None = None,
                      ids: Sequence[int] | None = None, time: float | None = None,
                      sway: np.ndarray | None = None, believed: np.ndarray | None = None,
                      ball_only: Sequence[bool] | None = None) -> list[Percepts]:
        """This frame's percepts of several robots at once, in one compiled call.

        robots and teams as for `perceive`; observers: the rows that perceive (default all),
        each from its own pose in `robots`, with heads[m] = (tilt, pan, nod) of observers[m];
        ids: each row's robot id (world index, default the row), which keys the persisting
        errors; time: s, as for `perceive`. Reproducible per seed; for one observer it draws
        exactly what `perceive` draws, for several the draws come in blocks (u for all, then
        g for all, ...). sway[m]: observer m's body (pitch, roll, height) offsets from its
        stance (`spqr.sim.sway`), which move its true camera; believed[m]: the part of them
        it knows (its camera matrix's stance, `BodySway.believed`; default none: it believes
        in its standing stance). ball_only[m]: observer m reads no percept but its ball (the
        baseline team), so only its ball is made (the kernel skips the landmarks and lines)
        and the rest is left empty: the same draws, persistence and confusions, the same
        ball.
        """
        robots = _robot_table(robots)
        rows_of = np.arange(len(robots)) if observers is None else np.asarray(observers)
        rows_of = rows_of.astype(np.int64, copy=False)
        m = len(rows_of)
        u, g, v, w, o = self._draws(rng, m, len(robots))
        row_ids = np.arange(len(robots)) if ids is None else np.asarray(ids, np.int64)
        if self._memory is not None:
            self._memory.apply(u, g, v, row_ids[rows_of], row_ids, time,
                               self.config.frame_period)
        self._tails(g, o, len(robots))
        key = (m, len(robots))
        if key not in self._team_tables:  # room for the confusions' extra rows
            self._team_tables[key] = (np.zeros((m, self._layout[-1] + 2 * len(robots) + 1,
                                                kernel.ROW_WIDTH)), np.zeros(m, np.int64))
        table, seen = self._team_tables[key]
        heads = np.ascontiguousarray(np.asarray(heads, dtype=np.float64).reshape(m, 3))
        sway, believed = (np.zeros((m, 3)) if a is None
                          else np.ascontiguousarray(np.asarray(a, dtype=np.float64).reshape(m, 3))
                          for a in (sway, believed))
        only = np.zeros(m, np.bool_) if ball_only is None else np.asarray(ball_only, np.bool_)
        kernel.observe_team(rows_of, heads,
                            *self._ball_centre(ball), robots, sway, believed, self._chain,
                            self._lens,
                            self._beacons, self._posts, self._goal_x, self._lines, self._box,
                            self._noise, self._misc, u, g, table, seen, only)
        if self._confused:
            confusion.confuse_team(table, seen, self._layout_array, robots, rows_of, heads,
                                   self._chain, self._lens, np.asarray(teams, np.int64),
                                   self._beacon_post, self._rates, w)
        return [self._ball_percepts(table[i], n) if ball
                else self._assemble(table[i, :n].tolist(), teams)
                for i, (n, ball) in enumerate(zip(seen.tolist(), only.tolist(), strict=True))]

    @staticmethod
    def _ball_percepts(table: np.ndarray, n: int) -> Percepts:
        """`_assemble`'s ball of the first n rows of `table` (at most one row is the ball's,
        tagged 0: the kernel's, or a confusion's when the kernel saw none), nothing else."""
        tags = table[:n, 0].tolist()
        ball = (BallPercept(True, *table[tags.index(0.0), 1:].tolist()) if 0.0 in tags
                else BallPercept())
        return Percepts(ball, NO_LANDMARKS, NO_LINES, NO_ROBOTS)

    def _ball_centre(self, ball: Sequence[float]) -> tuple[float, float, float]:
        z = float(ball[2]) if len(ball) > 2 else self.field.ball_radius
        return float(ball[0]), float(ball[1]), z

    def _observe(self, pose: tuple[float, float, float], head: tuple[float, float, float],
                 ball: tuple[float, float, float], robots: np.ndarray, observer: int,
                 u: np.ndarray, g: np.ndarray) -> Rows:
        n = len(robots)
        table = self._tables.get(n)
        if table is None:
            table = self._tables[n] = np.zeros((self._layout[-1] + n, kernel.ROW_WIDTH))
        seen = kernel.observe(*pose, *head, *ball, robots, observer, self._chain, self._chain,
                              self._lens,
                              self._beacons, self._posts, self._goal_x, self._lines,
                              self._box, self._noise, self._misc, u, g, table)
        return table[:seen].tolist()

    def _assemble(self, rows: Rows, teams: np.ndarray) -> Percepts:
        """Percept records from the perceived rows, each tagged with its object's row."""
        _, b0, p0, g0, l0, r0, _ = self._layout
        ball, beacons, posts, goals, lines, robots = BallPercept(), [], [], [], [], []
        for row in rows:
            i = int(row[0])
            if i == 0:
                ball = BallPercept(True, *row[1:])
            elif i < p0:
                name, top, bottom = self._beacon_ids[i - b0]
                beacons.append(BeaconPercept(name, top, bottom, row[1], row[2]))
            elif i < g0:
                posts.append(GoalPostPercept(self._post_goals[i - p0], SIDES[int(row[1])],
                                             row[2], row[3]))
            elif i < l0:
                goals.append(GoalPercept(self._goal_colors[i - g0], row[1], row[2], row[3],
                                         row[4], row[5] > 0.0))
            elif i < r0:
                lines.append(LineSegmentPercept(*row[1:7]))
            else:
                robots.append(SeenRobot(TEAM_COLORS[int(teams[i - r0])], *row[1:5]))
        return Percepts(ball, LandmarkPercept(beacons, posts, goals), LinePercept(lines),
                        RobotPercept(robots))


def _robot_table(robots: np.ndarray) -> np.ndarray:
    """The robots as a C-contiguous float64 (N, >=3) table (no copy when it already is)."""
    table = np.asarray(robots, dtype=np.float64)
    if table.ndim != 2:
        table = table.reshape(-1, 3)
    return table if table.flags.c_contiguous else np.ascontiguousarray(table)
