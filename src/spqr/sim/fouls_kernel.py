"""The numba kernel behind `FoulWatch`: one pass over the robots per cognition frame.

With 8 robots numpy's per-call overhead dominates, so the foul geometry and clocks are one
compiled loop (the referee runs 18000 times per half).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.sim.state import BX, BY, POSTURE, POSTURE_FALLEN, POSTURE_PENALIZED, TEAM, TH, X, Y

# foul codes, in the order they are judged when a robot commits several at once
NO_FOUL, LEAVING, FALLEN, KEEPER_PUSHING, PLAYER_PUSHING, HOLDING, ILLEGAL_DEFENDER = range(7)

# geometry and limits passed to the kernel as one array (lengths mm, limits in ticks)
(G_HALF_LENGTH, G_HALF_WIDTH, G_AREA_DEPTH, G_AREA_HALF_WIDTH, G_LEAVE_MARGIN, G_CHIN_X_MIN,
 G_CHIN_X_MAX, G_CHIN_HALF_WIDTH, G_PAW_X, G_PAW_Y, L_HOLD, L_HOLD_RELEASE, L_KEEPER_PUSH,
 L_PLAYER_PUSH, L_PUSH_RELEASE, L_FALLEN, L_MAX_IN_AREA) = range(17)
GEOMETRY_COUNT = 17


@njit(cache=True)
def _paws_outside(robots: np.ndarray, i: int, g: np.ndarray) -> bool:
    """All four paws beyond one side or goal line by more than the margin."""
    c, s = math.cos(robots[i, TH]), math.sin(robots[i, TH])
    hl, hw = g[G_HALF_LENGTH] + g[G_LEAVE_MARGIN], g[G_HALF_WIDTH] + g[G_LEAVE_MARGIN]
    x_lo, x_hi, y_lo, y_hi = 1e18, -1e18, 1e18, -1e18
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            px, py = sx * g[G_PAW_X], sy * g[G_PAW_Y]
            gx = robots[i, X] + c * px - s * py
            gy = robots[i, Y] + s * px + c * py
            x_lo, x_hi = min(x_lo, gx), max(x_hi, gx)
            y_lo, y_hi = min(y_lo, gy), max(y_hi, gy)
    return y_lo > hw or y_hi < -hw or x_lo > hl or x_hi < -hl


@njit(cache=True)
def _ball_at_chin(robots: np.ndarray, i: int, ball: np.ndarray, g: np.ndarray) -> bool:
    c, s = math.cos(robots[i, TH]), math.sin(robots[i, TH])
    dx, dy = ball[BX] - robots[i, X], ball[BY] - robots[i, Y]
    lx, ly = c * dx + s * dy, c * dy - s * dx
    return g[G_CHIN_X_MIN] <= lx <= g[G_CHIN_X_MAX] and abs(ly) <= g[G_CHIN_HALF_WIDTH]


@njit(cache=True)
def _in_own_area(robots: np.ndarray, i: int, defends: float, g: np.ndarray) -> bool:
    """Body centre in the own penalty area (or behind it, in the own goal)."""
    return (defends * robots[i, X] >= g[G_HALF_LENGTH] - g[G_AREA_DEPTH]
            and abs(robots[i, Y]) <= g[G_AREA_HALF_WIDTH])


@njit(cache=True)
def _clock_pushing(push: np.ndarray, last_push: np.ndarray, push_time: np.ndarray,
                   push_gap: np.ndarray, robots: np.ndarray, ticks: int, g: np.ndarray) -> None:
    """Push episodes per (pusher, pushed) opponent pair, with gaps up to the release time."""
    n = robots.shape[0]
    for i in range(n):
        for j in range(n):
            if robots[i, TEAM] == robots[j, TEAM]:
                continue
            if push[i, j] > last_push[i, j]:
                push_time[i, j] += ticks
                push_gap[i, j] = 0
            else:
                push_gap[i, j] += ticks
                if push_gap[i, j] > g[L_PUSH_RELEASE]:
                    push_time[i, j] = 0
            last_push[i, j] = push[i, j]


@njit(cache=True)
def _mark_illegal_defenders(robots: np.ndarray, in_area: np.ndarray, keeper: np.ndarray,
                            area_since: np.ndarray, fouls: np.ndarray, g: np.ndarray) -> None:
    """Beyond the allowed count per team, the field players who came in last are illegal."""
    n = robots.shape[0]
    for team in (0.0, 1.0):
        count = 0
        for i in range(n):
            if in_area[i] and robots[i, TEAM] == team:
                count += 1
        for _ in range(count - int(g[L_MAX_IN_AREA])):
            latest = -1
            for i in range(n):
                if (in_area[i] and robots[i, TEAM] == team and not keeper[i]
                        and fouls[i] != ILLEGAL_DEFENDER
                        and (latest < 0 or area_since[i] >= area_since[latest])):
                    latest = i
            if latest < 0:
                break
            if fouls[latest] == NO_FOUL:
                fouls[latest] = ILLEGAL_DEFENDER
            else:  # already penalised for something else: still leaves the area
                in_area[latest] = False


@njit(cache=True)
def judge_fouls(robots: np.ndarray, ball: np.ndarray, defends: np.ndarray, keeper: np.ndarray,
                g: np.ndarray, now: int, ticks: int, push: np.ndarray, last_push: np.ndarray,
                push_time: np.ndarray, push_gap: np.ndarray, hold: np.ndarray,
                hold_gap: np.ndarray, fallen: np.ndarray, area_since: np.ndarray,
                fouls: np.ndarray) -> None:
    """Advance every clock by `ticks` and write each robot's foul code (or NO_FOUL) to `fouls`."""
    n = robots.shape[0]
    in_area = np.zeros(n, np.bool_)
    _clock_pushing(push, last_push, push_time, push_gap, robots, ticks, g)
    for i in range(n):
        fouls[i] = NO_FOUL
        if robots[i, POSTURE] == POSTURE_PENALIZED:
            area_since[i] = -1
            continue
        in_area[i] = _in_own_area(robots, i, defends[i], g)
        area_since[i] = (now if area_since[i] < 0 else area_since[i]) if in_area[i] else -1
        if _ball_at_chin(robots, i, ball, g):
            hold[i] += ticks
            hold_gap[i] = 0
        else:
            hold_gap[i] += ticks
            if hold_gap[i] > g[L_HOLD_RELEASE]:
                hold[i] = 0
        fallen[i] = fallen[i] + ticks if robots[i, POSTURE] == POSTURE_FALLEN else 0
    for i in range(n):
        if robots[i, POSTURE] == POSTURE_PENALIZED:
            continue
        keeper_push, player_push = False, False
        for j in range(n):
            if push_time[i, j] > g[L_PLAYER_PUSH]:
                player_push = True
            if keeper[j] and in_area[j] and push_time[i, j] > g[L_KEEPER_PUSH]:
                keeper_push = True
        if _paws_outside(robots, i, g):
            fouls[i] = LEAVING
        elif fallen[i] > g[L_FALLEN]:
            fouls[i] = FALLEN
        elif keeper_push:
            fouls[i] = KEEPER_PUSHING
        elif player_push:
            fouls[i] = PLAYER_PUSHING
        elif hold[i] > g[L_HOLD]:
            fouls[i] = HOLDING
    _mark_illegal_defenders(robots, in_area, keeper, area_since, fouls, g)
