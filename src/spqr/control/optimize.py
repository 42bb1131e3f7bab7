"""Gait optimisation in MuJoCo: CMA-ES over walk parameters, for speed subject to stability.

Kohl & Stone (2004) learned an ERS-210 walk by policy gradient on the real robots; here the
robots are MuJoCo models, so each candidate gait is scored by walking it (at two carpet
frictions, for robustness) and the search runs over a local process pool or a Ray cluster.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from spqr.control.errors import ControlError
from spqr.control.gait import GaitParameters
from spqr.control.mujoco.harness import WalkMetrics, walk_trial
from spqr.control.mujoco.model import Carpet
from spqr.control.walk import WalkRequest

# Search box (units as in GaitParameters); the pose keys of the goalkeeper stay fixed.
BOUNDS: dict[str, tuple[float, float]] = {
    "step_frequency": (1.4, 3.0),
    "duty": (0.45, 0.62),
    "lift_fraction": (0.15, 0.45),
    "height_front": (80.0, 115.0),
    "height_hind": (95.0, 135.0),
    "step_height_front": (5.0, 25.0),
    "step_height_hind": (5.0, 25.0),
    "front_forward": (-10.0, 50.0),
    "front_side": (0.0, 40.0),
    "hind_forward": (-40.0, 20.0),
    "hind_side": (0.0, 30.0),
    "stride_gain": (0.8, 1.4),
}
POSE_KEYS = ("height_front", "front_side")
FRICTIONS = (1.0, 0.8)
FALL_PENALTY = 1000.0


@dataclass(frozen=True, slots=True)
class Objective:
    """Score = forward speed (mm/s) - stability weight x (roll std + pitch std, deg)
    - camera weight x camera height std (mm), a fall costs FALL_PENALTY; higher is better."""

    request: float = 400.0  # mm/s asked for while scoring
    seconds: float = 6.0
    stability_weight: float = 10.0
    camera_weight: float = 2.0

    def score(self, trials: Sequence[WalkMetrics]) -> float:
        total = 0.0
        for m in trials:
            if m.falls:
                total += -FALL_PENALTY * (1.0 - m.seconds / self.seconds / 2)
                continue
            total += (m.forward - self.stability_weight * (m.roll_std + m.pitch_std)
                      - self.camera_weight * m.camera_height_std)
        return total / len(trials)


@dataclass(slots=True)
class SearchSpace:
    """Maps the unit cube of CMA-ES onto gait parameters around a starting gait."""

    base: GaitParameters
    keys: tuple[str, ...]

    @classmethod
    def for_gait(cls, base: GaitParameters, keep_pose: bool) -> SearchSpace:
        keys = tuple(k for k in BOUNDS if not (keep_pose and k in POSE_KEYS))
        return cls(base, keys)

    def encode(self, gait: GaitParameters) -> np.ndarray:
        return np.array([(getattr(gait, k) - BOUNDS[k][0]) / (BOUNDS[k][1] - BOUNDS[k][0])
                         for k in self.keys]).clip(0.0, 1.0)

    def decode(self, x: np.ndarray, request: float) -> GaitParameters:
        values = {k: BOUNDS[k][0] + float(np.clip(v, 0, 1)) * (BOUNDS[k][1] - BOUNDS[k][0])
                  for k, v in zip(self.keys, x, strict=True)}
        return self.base.replace(**values, max_forward=max(self.base.max_forward, request))


def evaluate(gait: GaitParameters, objective: Objective) -> tuple[float, list[WalkMetrics]]:
    """Walk `gait` at the objective's request on each carpet friction; (score, metrics)."""
    trials = [walk_trial(gait, WalkRequest(objective.request, 0.0, 0.0), objective.seconds,
                         warmup=2.0, carpet=Carpet(friction=mu)) for mu in FRICTIONS]
    return objective.score(trials), trials


def _evaluate_packed(args: tuple[GaitParameters, Objective]) -> tuple[float, list[WalkMetrics]]:
    return evaluate(*args)


@dataclass(slots=True)
class Result:
    """Best gait found, its score and trials, and the learning curve (best/median per gen)."""

    best: GaitParameters
    best_score: float
    start_score: float
    best_trials: list[WalkMetrics]
    start_trials: list[WalkMetrics] = field(default_factory=list)
    curve: list[dict[str, float]] = field(default_factory=list)

    def as_dict(self) -> dict:
        return {
            "best": self.best.to_dict() | {"name": self.best.name},
            "best_score": self.best_score, "start_score": self.start_score,
            "best_trials": [t.as_dict() for t in self.best_trials],
            "start_trials": [t.as_dict() for t in self.start_trials], "curve": self.curve,
        }


Mapper = Callable[[Callable, list], list]


def local_mapper(workers: int) -> tuple[Mapper, Callable[[], None]]:
    """A process-pool map (or plain map for one worker) and its shutdown."""
    if workers <= 1:
        return (lambda fn, items: list(map(fn, items))), (lambda: None)
    pool = ProcessPoolExecutor(max_workers=workers)
    return (lambda fn, items: list(pool.map(fn, items))), (lambda: pool.shutdown())


def ray_mapper(address: str) -> tuple[Mapper, Callable[[], None]]:
    """Map over a Ray cluster at `address`; Ray is the optional extra spqr[ray]."""
    try:
        import ray
    except ImportError:
        raise ControlError("--ray needs Ray: pip install 'spqr[ray]'") from None
    ray.init(address=address, ignore_reinit_error=True)
    remote = ray.remote(_evaluate_packed)

    def mapper(fn: Callable, items: list) -> list:
        return ray.get([remote.remote(item) for item in items])

    return mapper, ray.shutdown


def optimize(base: GaitParameters, generations: int = 20, population: int = 10,
             sigma: float = 0.15, seed: int = 1, objective: Objective = Objective(),
             keep_pose: bool = False, mapper: Mapper | None = None,
             progress: Callable[[int, float], None] | None = None) -> Result:
    """Run CMA-ES from `base`; `progress(generation, best_score)` is called every generation."""
    import cma

    space = SearchSpace.for_gait(base, keep_pose)
    run = mapper or (lambda fn, items: list(map(fn, items)))
    start_score, start_trials = evaluate(space.decode(space.encode(base), objective.request),
                                         objective)
    es = cma.CMAEvolutionStrategy(space.encode(base), sigma, {
        "bounds": [0.0, 1.0], "popsize": population, "seed": seed, "verbose": -9})
    best = (start_score, space.decode(space.encode(base), objective.request), start_trials)
    curve: list[dict[str, float]] = []
    for generation in range(generations):
        xs = es.ask()
        gaits = [space.decode(x, objective.request) for x in xs]
        results = run(_evaluate_packed, [(g, objective) for g in gaits])
        scores = [s for s, _ in results]
        es.tell(xs, [-s for s in scores])
        i = int(np.argmax(scores))
        if scores[i] > best[0]:
            best = (scores[i], gaits[i], results[i][1])
        curve.append({"generation": generation + 1, "best": best[0],
                      "generation_best": float(scores[i]), "median": float(np.median(scores))})
        if progress:
            progress(generation + 1, best[0])
    name = f"{base.name}_optimized"
    return Result(dataclasses.replace(best[1], name=name), best[0], start_score, best[2],
                  start_trials, curve)


def to_toml(gait: GaitParameters) -> str:
    """A `[gait.<name>]` table for configs/motion_optimized.toml."""
    lines = [f"[gait.{gait.name}]"]
    for key, value in gait.to_dict().items():
        lines.append(f'{key} = "{value}"' if isinstance(value, str) else
                     f"{key} = {round(value, 4) if math.isfinite(value) else value}")
    return "\n".join(lines) + "\n"
