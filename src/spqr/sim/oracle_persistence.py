"""Errors that persist and misses that come in bursts: the oracle's memory across frames.

A real vision's error on an object does not start afresh each frame: the body's sway, the
camera's pose error and the colour table's bias on that object last a few hundred ms, so a
filter cannot average them away. And objects are lost for several frames at a time (motion
blur, a head sweep, a shadow). Per observer and object this keeps
- an AR(1) process for each of the kernel's normal draws (distance and bearing errors):
  e' = a e + sqrt(1 - a^2) g, a = exp(-dt / correlation_time), so each draw stays N(0, 1);
- a two-state Markov process (good / bad) for each detection draw, continuous in time:
  bad a share f of the time in bursts of mean length L s; in the bad state the object is
  missed (its uniform draw is set to 1, which never passes the kernel's detection test).
The kernel (`oracle_kernel`) is unchanged: this only transforms its draws.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.sim import oracle_kernel as K
from spqr.sim.oracle_config import KINDS, OracleConfig

GHOST_SLOTS = range(K.U_GHOST, K.U_BEACON)  # uniform draws of the ghost ball: no detection


def slot_kinds(n_lines: int, n_robots: int) -> tuple[np.ndarray, np.ndarray]:
    """The kind (row of KINDS) of each uniform and each normal draw, -1 for the ghost's."""
    n_uniform, n_normal = K.draw_counts(n_lines, n_robots)
    u = np.empty(n_uniform, np.int64)
    u[K.U_BALL], u[K.U_BEACON:K.U_POST] = K.K_BALL, K.K_BEACON
    u[list(GHOST_SLOTS)] = -1
    u[K.U_POST:K.U_LINE], u[K.U_LINE:K.U_LINE + n_lines] = K.K_GOAL, K.K_LINE
    u[K.U_LINE + n_lines:] = K.K_ROBOT
    g = np.empty(n_normal, np.int64)
    g[K.G_BALL:K.G_BEACON], g[K.G_BEACON:K.G_POST] = K.K_BALL, K.K_BEACON
    g[K.G_POST:K.G_LINE], g[K.G_LINE:K.G_LINE + 4 * n_lines] = K.K_GOAL, K.K_LINE
    g[K.G_LINE + 4 * n_lines:] = K.K_ROBOT
    return u, g


@njit(cache=True)
def advance(u, g, v, observers, time, period, times, bad, err, cols_u, cols_g, tau_g, f_u,
            rate_u) -> None:
    """One frame of several observers: g[m] becomes observer m's AR(1) errors, u[m] is set
    to 1 where its burst process for that object is (now) bad; v[m]: fresh uniforms for the
    transitions. observers[m]: its id (row id + 1 of the state times / bad / err); time: s
    of this frame (nan: one `period` after each observer's last, 0 for its first); an
    observer with no past draws from the stationary distribution (dt = inf). cols_*: each
    draw's state column; per draw, tau_g the AR(1) time constant, f_u the bad share and
    rate_u its exit + entry rate (1 / (burst_length (1 - f)))."""
    memory_g, keep_u = np.empty(g.shape[1]), np.empty(u.shape[1])
    last_dt = np.nan
    for m in range(observers.shape[0]):
        o = observers[m] + 1
        last = times[o]
        if math.isnan(last):
            now, dt = (0.0 if math.isnan(time) else time), math.inf
        else:
            now = last + period if math.isnan(time) else time
            dt = now - last
        times[o] = now
        if not dt == last_dt:  # observers of one frame share dt: their exps once a frame
            _memories(dt, tau_g, f_u, rate_u, memory_g, keep_u)
            last_dt = dt
        for j in range(g.shape[1]):
            a = memory_g[j]
            c = cols_g[j]
            e = a * err[o, c] + math.sqrt(1.0 - a * a) * g[m, j]
            err[o, c] = e
            g[m, j] = e
        for j in range(u.shape[1]):
            f = f_u[j]
            if f <= 0.0:
                continue
            c = cols_u[j]
            keep = keep_u[j]  # the chain's memory of its last state
            p = f + (1.0 - f) * keep if bad[o, c] else f * (1.0 - keep)
            bad[o, c] = v[m, j] < p
            if bad[o, c]:
                u[m, j] = 1.0


@njit(cache=True)
def _memories(dt, tau_g, f_u, rate_u, memory_g, keep_u) -> None:
    """Per draw over dt s: the AR(1) coefficient of each normal and the burst chain's
    memory of its state for each uniform (0 where the draw has no burst process)."""
    for j in range(tau_g.shape[0]):
        memory_g[j] = math.exp(-dt / tau_g[j]) if tau_g[j] > 0.0 else 0.0
    for j in range(f_u.shape[0]):
        keep_u[j] = math.exp(-dt * rate_u[j]) if f_u[j] > 0.0 else 0.0


class PerceptMemory:
    """The state of `advance`, one row per observer id (its world index; -1 for a caller
    that names none) and one column per object: robots are keyed by their id too, so a robot
    leaving the field (penalty) does not hand its errors to another."""

    def __init__(self, config: OracleConfig, n_lines: int) -> None:
        self.n_lines = n_lines
        self._kinds = np.array([[getattr(config, k).correlation_time,
                                 getattr(config, k).burst_fraction,
                                 getattr(config, k).burst_length] for k in KINDS])
        self._fixed_u, self._fixed_g = K.draw_counts(n_lines, 0)
        self._bad = np.zeros((0, self._fixed_u), np.bool_)
        self._err = np.zeros((0, self._fixed_g))
        self._time = np.zeros(0)
        self._layouts: dict[tuple[int, ...], tuple[np.ndarray, ...]] = {}

    def _layout(self, ids: tuple[int, ...]) -> tuple[np.ndarray, ...]:
        """Per draw: its state column and its kind's parameters, for robot rows `ids`."""
        if ids not in self._layouts:
            kinds_u, kinds_g = slot_kinds(self.n_lines, len(ids))
            robots = np.array(ids, np.int64)
            cols_u = np.concatenate([np.arange(self._fixed_u), self._fixed_u + robots])
            cols_g = np.concatenate([np.arange(self._fixed_g), self._fixed_g + np.column_stack(
                [2 * robots, 2 * robots + 1]).ravel()]).astype(np.int64)
            tau, fraction, length = self._kinds.T
            f_u = np.where(kinds_u >= 0, fraction[np.maximum(kinds_u, 0)], 0.0)
            length_u = length[np.maximum(kinds_u, 0)]
            rate_u = np.where(f_u > 0, 1.0 / np.maximum(length_u * (1.0 - f_u), 1e-9), 0.0)
            self._layouts[ids] = (cols_u, cols_g, tau[kinds_g].copy(), f_u, rate_u)
        return self._layouts[ids]

    def _grow(self, rows: int, robots: int) -> None:
        """Room for observer rows 0..rows-1 and robot ids 0..robots-1 (new rows: no past)."""
        need_u, need_g = self._fixed_u + robots, self._fixed_g + 2 * robots
        old_rows, old_u = self._bad.shape
        if rows <= old_rows and need_u <= old_u:
            return
        rows, need_u = max(rows, old_rows), max(need_u, old_u)
        need_g = max(need_g, self._err.shape[1])
        bad, err = np.zeros((rows, need_u), np.bool_), np.zeros((rows, need_g))
        bad[:old_rows, :old_u], err[:old_rows, :self._err.shape[1]] = self._bad, self._err
        time = np.full(rows, np.nan)
        time[:old_rows] = self._time
        self._bad, self._err, self._time = bad, err, time

    def apply(self, u: np.ndarray, g: np.ndarray, v: np.ndarray, observers: np.ndarray,
              ids: np.ndarray, time: float | None, period: float) -> None:
        """Transform each observer's draws u[m], g[m] in place (v[m]: fresh uniforms).
        observers: the ids of the observing rows; ids: the id of every robot row."""
        key = tuple(ids.tolist()) if isinstance(ids, np.ndarray) else tuple(ids)
        cols_u, cols_g, tau_g, f_u, rate_u = self._layout(key)
        observers = np.asarray(observers, np.int64)
        self._grow(max(observers.tolist()) + 2, max(key) + 1 if key else 0)  # id -1 -> row 0
        advance(u, g, v, observers, np.nan if time is None else float(time), period,
                self._time, self._bad, self._err, cols_u, cols_g, tau_g, f_u, rate_u)
