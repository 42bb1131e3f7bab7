"""What one robot believes, plans and says in a cognition frame: its record in the replay.

Everything is turned into the simulator's global frame (+x towards the skyblue goal) so
that viewers draw beliefs and truth on one field. The record's keys are documented in
docs/replay.md.
"""

from __future__ import annotations

import math
import struct
from functools import lru_cache
from typing import Any

import numpy as np

from spqr.coordination.message import SEEN_PACKETS, TAG_BYTES, TEAM_BYTE, parse
from spqr.core import Blackboard
from spqr.field import normalize_angle, normalized_angles
from spqr.replay.rounding import round_value, rounded
from spqr.representations.coordination import (
    OutgoingTeamMessage,
    Role,
    RoleAssignment,
    TeamMessages,
)
from spqr.representations.deliberation import ActivePlan
from spqr.representations.modeling import (
    BALL_MEMORY,
    BallModel,
    ParticleCloud,
    PlayerIdentity,
    RobotPose,
)
from spqr.representations.motion import MotionRequest, MotionType

ROLE_NAME = {role: role.value for role in Role}  # an Enum's `value` is a Python property
MOTION_NAME = {motion: motion.value for motion in MotionType}


def robot_view(bb: Blackboard, flip: bool, request: MotionRequest, penalized: bool,
               now: float, particles: bool = True) -> dict[str, Any]:
    """The replay record of one robot (`flip`: its team frame is the global one turned);
    the particle cloud only when `particles` (matches record it every few frames)."""
    pose, ball = bb.get(RobotPose), bb.get(BallModel)
    sign = -1.0 if flip else 1.0
    out: dict[str, Any] = {"motion": MOTION_NAME[request.motion],
                           "walk": [int(request.vx), int(request.vy), round_value(request.omega, 2)],
                           "penalized": penalized}
    if pose is not None:
        theta = normalize_angle(pose.theta + math.pi) if flip else pose.theta
        out["pose"] = [int(sign * pose.x), int(sign * pose.y), round_value(theta, 3), int(pose.deviation)]
    if ball is not None and ball.known:
        out["ball"] = [int(sign * ball.x), int(sign * ball.y), round_value(ball.age, 2)]
    cloud = bb.get(ParticleCloud)
    if particles and cloud is not None and len(cloud.particles):
        out.update(cloud_view(cloud, flip))
    roles = bb.get(RoleAssignment)
    if roles is not None:
        out["role"] = ROLE_NAME[roles.role]
    plan = bb.get(ActivePlan)
    if plan is not None and plan.name:
        out["plan"] = {"name": plan.name, "tick": plan.tick, "marking": plan.marking,
                       "actions": plan.actions, "fired": plan.fired}
    messages = message_view(bb, now, sign)
    if messages:
        out["messages"] = messages
    return out


def cloud_view(cloud: ParticleCloud, flip: bool) -> dict[str, Any]:
    """The particle subsample `[[x, y, theta], ...]` and the position covariance
    `[xx, xy, yy]` (mm^2; turning the frame by pi leaves it as it is)."""
    sign, turn = (-1.0, math.pi) if flip else (1.0, 0.0)
    p = cloud.particles
    # int() truncates towards zero as the cast does; the angles are wrapped as normalize_angle
    # wraps them (fmod, the same float operations) and rounded as Python's round rounds them
    xs, ys = (sign * p[:, 0]).astype(np.int64).tolist(), (sign * p[:, 1]).astype(np.int64).tolist()
    particles = [[x, y, theta]
                 for x, y, theta in zip(xs, ys, rounded(normalized_angles(p[:, 2] + turn), 2),
                                        strict=True)]
    c = cloud.covariance
    return {"particles": particles,
            "covariance": [round(float(c[0, 0])), round(float(c[0, 1])), round(float(c[1, 1]))]}


def message_view(bb: Blackboard, now: float, sign: float) -> dict[str, Any]:
    """The team packets sent and received (from teammates) this frame, decoded: `sent` and `heard` entries
    are {player, seq, role, ball: [x, y] (global, or null when unknown), age: ms since sent};
    a packet that does not decode is counted in `bad` (the coordination refused it too)."""
    out: dict[str, Any] = {}
    sent = bb.get(OutgoingTeamMessage)
    if sent is None:
        return out                  # this robot takes no part in team talk
    if sent.data is not None:
        entry = _entry(bytes(sent.data), now, sign)
        if entry is not None:
            out["sent"] = entry[1]
    received = bb.get(TeamMessages)
    if received is not None and received.packets:
        team = bb[PlayerIdentity].team.code
        heard, bad = [], 0
        for packet in map(bytes, received.packets):
            # the team byte first: the other team's half of the medium is only checked
            if len(packet) > TEAM_BYTE and packet[TEAM_BYTE] == team:
                entry = _entry(packet, now, sign)
                if entry is None:
                    bad += 1
                else:
                    heard.append(entry[1])
            elif not _decodes(packet):
                bad += 1
        if heard:
            out["heard"] = heard
        if bad:
            out["bad"] = bad
    return out


@lru_cache(maxsize=SEEN_PACKETS)
def _decodes(data: bytes) -> bool:
    try:
        parse(data[:-TAG_BYTES])
    except (ValueError, struct.error):
        return False
    return True


@lru_cache(maxsize=SEEN_PACKETS)
def _entry(data: bytes, now: float, sign: float) -> tuple[int, dict[str, Any]] | None:
    """A packet's sender team and its record at `now` in a frame turned by `sign`, or None
    when it does not decode; kept per packet and frame: a broadcast reaches every robot of
    the medium in the same frame, and its record is the same in each teammate's view (the
    replay holds one dict in several places; records are never changed once built)."""
    try:
        m = parse(data[:-TAG_BYTES])
    except (ValueError, struct.error):
        return None
    ball = [int(sign * m.ball_x), int(sign * m.ball_y)] if m.ball_age < BALL_MEMORY else None
    return m.team, {"player": m.player, "seq": m.seq, "role": ROLE_NAME[m.role], "ball": ball,
                    "age": max(0, round((now - m.time) * 1000.0))}
