"""The coordination stage on the recorded inputs of a match, and the bit-for-bit check of a
speed-up of the coordination code (issue 18 item 3).

A spqr v spqr match on oracle percepts (SEED, one half of SECONDS, replay written) records
every `role_assignment` update's inputs (pose, ball, game state, identity, frame, motion,
the packets heard, and the play tokens queued in the plan module's `PlanSync`) and every
`TeamNetwork.deliver` of the team radio (the frame's outgoing packets); fresh modules and a
fresh radio of the same seed then replay them in the match's order, all robots of a frame
before the next (so the per-packet caches hit as in the match): the least thread CPU per
update and per radio frame over PASSES passes, beside the same-run baseline, the recorded
match's CPU per robot-frame (every stage). Garbage collection is off while a pass is timed.

Two digests go to the JSON: of every output of the updates (`RoleAssignment`, the packet
sent, `TeamBall`, the tokens handed to the plan) and of every delivery. A change meant to keep
results bit for bit must leave both as they were (docs/speed.md, session 14).
`python -m benchmarks coordination_speed [SECONDS]`: ~1 min of CPU at the default 10 s.
"""

from __future__ import annotations

import dataclasses
import gc
import hashlib
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one-core figures

from benchmarks.common import Figure, report  # noqa: E402
from spqr.coordination.channel import Channel, ChannelParams  # noqa: E402
from spqr.coordination.modules import RoleAssignmentProvider  # noqa: E402
from spqr.coordination.network import TeamNetwork  # noqa: E402
from spqr.coordination.plan_tokens import PlanTokens  # noqa: E402
from spqr.experiments.match import Match, MatchConfig  # noqa: E402
from spqr.representations.coordination import (  # noqa: E402
    OutgoingTeamMessage,
    PlanSync,
    RoleAssignment,
    TeamBall,
)

SEED = 150239  # benchmark range (session 14's block), never used for tuning
SECONDS = 10.0
PASSES = 3

Update = tuple[int, Any, tuple[Any, ...], tuple[str, dict[str, int], tuple, list] | None]
"""One recorded update: the module's id, its params, its inputs, the plan's token queues."""


@dataclasses.dataclass(slots=True)
class Recording:
    updates: list[Update]
    radio: tuple[ChannelParams, int]      # the match's channel: params and seed
    deliveries: list[tuple[float, dict, float | None]]
    match_us: float                       # the match's CPU per robot-frame


def record(seconds: float) -> Recording:
    """Every role_assignment update and radio frame of one match."""
    updates: list[Update] = []
    deliveries: list[tuple[float, dict, float | None]] = []
    update = RoleAssignmentProvider.update

    def recorded(module: RoleAssignmentProvider, bb: Any) -> None:
        sync = bb.get(PlanSync)
        plan = sync.transport if sync is not None else None
        queues = None if plan is None else (plan.robot, dict(plan.numbers), tuple(plan.outbox),
                                            list(plan.inbox))
        updates.append((id(module), module.params, tuple(bb[k] for k in module.requires), queues))
        update(module, bb)

    with tempfile.TemporaryDirectory() as tmp:
        config = MatchConfig(seed=SEED, half_duration=seconds, halves=1, teams=("spqr", "spqr"),
                             perception="oracle", out=Path(tmp) / "match.gz")
        Match(dataclasses.replace(config, half_duration=1.0)).run()  # warm-up
        match = Match(config)
        network = match.network.network
        deliver = network.deliver

        def delivered(now: float, outgoing: dict, sent_at: float | None = None) -> dict:
            deliveries.append((now, dict(outgoing), sent_at))
            return deliver(now, outgoing, sent_at)

        network.deliver = delivered
        RoleAssignmentProvider.update = recorded
        try:
            start = time.thread_time()
            match.run()
            spent = time.thread_time() - start
        finally:
            RoleAssignmentProvider.update = update
    channel = network.channel
    return Recording(updates, (channel.params, channel.seed), deliveries,
                     spent / len(updates) * 1e6 if updates else float("nan"))


def output_digest(digest: Any, bb: dict, plan: PlanTokens | None) -> None:
    roles, ball, sent = bb[RoleAssignment], bb[TeamBall], bb[OutgoingTeamMessage]
    digest.update(repr((roles.role, roles.team_roles, roles.utilities, roles.live,
                        roles.teammates, sent.data, ball.x, ball.y, ball.age, ball.player,
                        ball.deviation, None if plan is None else
                        (plan.inbox, tuple(plan.outbox)))).encode())


def boards(updates: list[Update]) -> list[tuple[int, Any, dict, PlanTokens | None]]:
    """Each update's blackboard, with the plan's token queues as they were."""
    out = []
    for key, params, inputs, queues in updates:
        bb: dict = dict(zip(RoleAssignmentProvider.requires, inputs, strict=True))
        plan = None
        if queues is not None:
            robot, numbers, outbox, inbox = queues
            plan = PlanTokens(robot, numbers)
            plan.outbox.extend(outbox)
            plan.inbox = list(inbox)
            bb[PlanSync] = PlanSync(plan)
        out.append((key, params, bb, plan))
    return out


def replay_updates(updates: list[Update]) -> tuple[float, str]:
    """Least thread CPU µs per update over PASSES passes, and the digest of the outputs."""
    best, digest = float("inf"), None
    for _ in range(PASSES):
        prepared = boards(updates)
        modules: dict[int, RoleAssignmentProvider] = {}
        for key, params, _, _ in prepared:
            if key not in modules:
                modules[key] = RoleAssignmentProvider(params)
        gc.disable()
        start = time.thread_time_ns()
        for key, _, bb, _ in prepared:
            modules[key].update(bb)
        spent = time.thread_time_ns() - start
        gc.enable()
        outputs = hashlib.sha256()
        for _, _, bb, plan in prepared:
            output_digest(outputs, bb, plan)
        if digest not in (None, outputs.hexdigest()):
            raise SystemExit("coordination_speed: two passes over one recording differ")
        digest = outputs.hexdigest()
        best = min(best, spent / 1e3 / len(prepared))
    return best, digest or ""


def replay_radio(recording: Recording) -> tuple[float, str]:
    """Least thread CPU µs per radio frame over PASSES passes, and the deliveries' digest."""
    params, seed = recording.radio
    best, digest = float("inf"), None
    for _ in range(PASSES):
        network = TeamNetwork(Channel(params, seed=seed))
        received = []
        gc.disable()
        start = time.thread_time_ns()
        for now, outgoing, sent_at in recording.deliveries:
            received.append(network.deliver(now, outgoing, sent_at))
        spent = time.thread_time_ns() - start
        gc.enable()
        text = hashlib.sha256(repr([sorted(r.items()) for r in received]).encode()).hexdigest()
        if digest not in (None, text):
            raise SystemExit("coordination_speed: two radio passes differ")
        digest = text
        best = min(best, spent / 1e3 / len(recording.deliveries))
    return best, digest or ""


def main(seconds: float = SECONDS) -> None:
    recording = record(seconds)
    gc.collect()
    gc.freeze()
    update_us, outputs = replay_updates(recording.updates)
    radio_us, deliveries = replay_radio(recording)
    robots = len(recording.updates) / max(len(recording.deliveries), 1)
    report("coordination_speed", [
        Figure(f"role_assignment update, recorded inputs ({len(recording.updates)} updates)",
               update_us, "us", "the recorded match: all stages per robot-frame",
               recording.match_us),
        Figure(f"team radio per robot-frame ({len(recording.deliveries)} frames)",
               radio_us / robots, "us", "the recorded match: all stages per robot-frame",
               recording.match_us)],
        seed=SEED, extra={"seconds": seconds, "passes": PASSES,
                          "updates": len(recording.updates),
                          "radio_frames": len(recording.deliveries),
                          "output_digest": outputs, "delivery_digest": deliveries})
    print(f"digests: outputs {outputs[:16]}, deliveries {deliveries[:16]}")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else SECONDS)
