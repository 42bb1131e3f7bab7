"""Coordination: greedy vs optimal (Hungarian) assignment, role consistency over a lossy team
network in seeded matches, message encode/decode, and dynamic vs fixed roles in matches.
Run: python -m benchmarks coordination.

Matches: oracle percepts, the `coordinated` team (red) against the baseline (blue), one half
of MATCH_SECONDS per seed, the red team's messages over the in-process channel at each loss
and latency (jitter 20 % of the latency). Halfway through, the red striker crashes (stands,
sends nothing) for CRASH_SECONDS, then comes back. Per frame of PLAYING, the active red
robots (not penalized, not crashed, not fallen: a robot that cannot play bids 0 and must
hold no role) must hold distinct roles covering the expected ones.

Transients are counted apart: the crash (until the others hold the expected roles) and the
return (until the returned robot has a role again), and every other change of who can play,
a robot falling, getting up, penalized or back from a penalty (until the roles are right
again: the consensus delay plus the latency, by design).

A bounded run: SPQR_BENCH_SEEDS (e.g. "1,2,3"), SPQR_BENCH_LOSSES, SPQR_BENCH_LATENCIES
(comma-separated), SPQR_BENCH_LEVEL_MATCHES (0: no match-level comparison).
"""

from __future__ import annotations

import json
import os
import statistics
import time
from dataclasses import dataclass, field

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from benchmarks.common import Figure, measure, report  # noqa: E402
from spqr.coordination import (  # noqa: E402
    Bid,
    Channel,
    ChannelParams,
    CoordinationParams,
    Role,
    TeamMessage,
    TeamNetwork,
    TeamReceiver,
    encode,
    greedy,
    optimal,
    total_utility,
)
from spqr.coordination.match_wiring import NetworkedAgent, NetworkedTeams  # noqa: E402
from spqr.coordination.roles import DEFAULT_ORDER, ROLES  # noqa: E402
from spqr.experiments.match import Match, MatchConfig  # noqa: E402
from spqr.representations.coordination import RoleAssignment  # noqa: E402
from spqr.representations.motion import MotionInfo, MotionRequest, Posture  # noqa: E402


def numbers(name: str, default: tuple, kind: type = float) -> tuple:
    """A comma-separated environment override of a benchmark size."""
    text = os.environ.get(name)
    return tuple(kind(v) for v in text.split(",")) if text else default


SEED = 2005
LOSSES = numbers("SPQR_BENCH_LOSSES", (0.0, 0.1, 0.3, 0.5))
LATENCIES = numbers("SPQR_BENCH_LATENCIES", (0.0, 0.1, 0.3))
SEEDS = numbers("SPQR_BENCH_SEEDS", (1, 2, 3, 4, 5, 6), int)
MATCH_SECONDS = 90.0
CRASH_AT, CRASH_SECONDS = 30.0, 15.0
LEVEL_MATCHES = int(os.environ.get("SPQR_BENCH_LEVEL_MATCHES", 20))
LEVEL_SECONDS = 120.0
FIELD_ROLES = [r for r in ROLES if r is not Role.GOALKEEPER]


def radio(match: Match, params: ChannelParams, seed: int) -> NetworkedTeams:
    """The match's team network (the match wires one for coordinated teams) on this channel."""
    match.network.network = TeamNetwork(Channel(params, seed=seed))
    return match.network


class Crashable:
    """A robot whose process can die: while `crashed` it stands and sends nothing."""

    def __init__(self, agent: NetworkedAgent) -> None:
        self.agent, self.crashed = agent, False

    def __getattr__(self, name: str):
        return getattr(self.agent, name)

    def think(self, inputs):
        if self.crashed:
            return MotionRequest()
        return self.agent.think(inputs)


@dataclass
class Tally:
    """Role bookkeeping of the red team over one match."""

    playing: int = 0
    bad: int = 0
    bad_steady: int = 0  # outside the crash and return transients
    bad_settled: int = 0  # outside every transient (crash, return, changes of who can play)
    able: set[int] | None = None
    change_open: bool = False
    change_frames: int = 0
    settle: list[float] = field(default_factory=list)  # s to right roles after each change
    changes: int = 0
    previous: dict[int, Role] = field(default_factory=dict)
    crash_time: float | None = None
    return_time: float | None = None
    returned: int | None = None
    crash_frames: int = 0
    return_frames: int = 0
    reassign: float | None = None
    reenter: float | None = None
    utilities: list[list[Bid]] = field(default_factory=list)


def expected(active: list[int]) -> set[Role]:
    keeper = {Role.GOALKEEPER} if 1 in active else set()
    return keeper | set(FIELD_ROLES[:len([p for p in active if p != 1])])


def observe(record: dict, match: Match, robots: list[Crashable], tally: Tally, now: float) -> None:
    if record["game"]["phase"] != "playing":
        return
    tally.playing += 1
    able = {i + 1 for i in range(4)
            if not record["robots"][i]["penalized"]
            and match.agents[i].blackboard[MotionInfo].posture is not Posture.FALLEN}
    active = sorted(p for p in able if not robots[p - 1].crashed)
    roles = {p: match.agents[p - 1].blackboard[RoleAssignment].role for p in active}
    ok = len(set(roles.values())) == len(roles) and set(roles.values()) == expected(active)
    tally.bad += not ok
    crash_open = tally.crash_time is not None and tally.reassign is None
    return_open = tally.return_time is not None and tally.reenter is None
    tally.bad_steady += not ok and not crash_open and not return_open
    if tally.able is not None and able != tally.able:
        tally.change_open, tally.change_frames = True, 0
    tally.able = able
    if tally.change_open:
        tally.change_frames += 1
        if ok:
            tally.change_open = False
            tally.settle.append(tally.change_frames / 30)
    tally.bad_settled += not ok and not crash_open and not return_open and not tally.change_open
    tally.changes += sum(1 for p, r in roles.items() if tally.previous.get(p, r) is not r)
    tally.previous = roles
    # transients in PLAYING time: a goal's kick-off pause does not count
    if tally.crash_time is not None and tally.reassign is None:
        tally.crash_frames += 1
        if ok:
            tally.reassign = tally.crash_frames / 30
    back = tally.returned is None or tally.returned not in roles or roles[tally.returned] is not Role.NONE
    if tally.return_time is not None and tally.reenter is None:
        tally.return_frames += 1
        if ok and back:
            tally.reenter = tally.return_frames / 30
    if tally.playing % 30 == 0:
        tally.utilities.append([Bid(p, tuple(round(u * 10_000) for u in
                                             match.agents[p - 1].blackboard[RoleAssignment].utilities))
                                for p in active])


def play(seed: int, loss: float, latency: float, seconds: float = MATCH_SECONDS) -> dict:
    match = Match(MatchConfig(seed=seed, half_duration=seconds, halves=1,
                              teams=("coordinated", "baseline")))
    hub = radio(match, ChannelParams(loss=loss, delay=latency, jitter=0.2 * latency), seed)
    robots = [Crashable(a) for a in match.agents]
    match.agents = robots
    tally, crashed = Tally(), None
    playing_time = 0.0

    def on_frame(record: dict) -> None:
        nonlocal crashed, playing_time
        now = record["time"]
        if record["game"]["phase"] == "playing":
            playing_time += 1 / 30
        if crashed is None and playing_time >= CRASH_AT:
            striker = match.agents[0].blackboard[RoleAssignment].holder(Role.STRIKER)
            if striker and striker != 1 and not record["robots"][striker - 1]["penalized"]:
                crashed = robots[striker - 1]
                crashed.crashed, tally.crash_time = True, now
        elif crashed is not None and crashed.crashed and now - tally.crash_time >= CRASH_SECONDS:
            crashed.crashed, tally.return_time = False, now
            tally.returned = robots.index(crashed) + 1
        observe(record, match, robots, tally, now)

    start = time.perf_counter()
    result = match.run(on_frame=on_frame)
    sim = result.sim_seconds
    red = [k for k in hub.packets_sent if k[0] == "red"]
    return {
        "seed": seed, "loss": loss, "latency": latency, "score": result.score,
        "bad_share": tally.bad / max(tally.playing, 1),
        "bad_share_steady": tally.bad_steady / max(tally.playing, 1),
        "bad_share_settled": tally.bad_settled / max(tally.playing, 1),
        "ability_changes_per_minute": len(tally.settle) / max(tally.playing / 30 / 60, 1e-9),
        "settle_s": tally.settle,
        "changes_per_minute": tally.changes / max(tally.playing / 30 / 60, 1e-9),
        "reassign_s": tally.reassign, "reenter_s": tally.reenter,
        "messages_per_s": statistics.mean(hub.packets_sent[k] for k in red) / sim,
        "bytes_per_s": statistics.mean(hub.bytes_sent[k] for k in red) / sim,
        "wall_s": time.perf_counter() - start, "bids": tally.utilities,
    }


def assignment_figures(samples: list[list[Bid]]) -> list[Figure]:
    """Greedy vs Hungarian on the bids of real match frames (same bids, same run)."""
    cases = [s for s in samples if len(s) >= 2]
    ratios = []
    for bids in cases:
        best = total_utility(bids, optimal(bids, DEFAULT_ORDER))
        ratios.append(total_utility(bids, greedy(bids, DEFAULT_ORDER)) / best if best else 1.0)
    g = measure(lambda: [greedy(b, DEFAULT_ORDER) for b in cases], repeats=7)
    h = measure(lambda: [optimal(b, DEFAULT_ORDER) for b in cases], repeats=7)
    n = len(cases)
    return [
        Figure("greedy assignment, 4 robots", g.median / n * 1e6, "us",
               "scipy linear_sum_assignment (+ matrix)", h.median / n * 1e6,
               spread={"min": g.min / n * 1e6, "max": g.max / n * 1e6}),
        Figure("greedy total utility / optimum (match frames)", statistics.mean(ratios), "",
               "Hungarian optimum", 1.0,
               spread={"min": min(ratios), "p05": float(np.percentile(ratios, 5)),
                       "share_optimal": sum(r >= 1 - 1e-9 for r in ratios) / n},
               target=">= 0.95"),
    ]


def codec_figures() -> list[Figure]:
    message = TeamMessage(0, 2, 41, 12.5, -812.0, 340.0, 1.2, 80.0, 120.0, -45.0, 300.0, -20.0,
                          0.25, (1, 9000, 4500, 300), Role.STRIKER)
    key = b"spqr-2005"
    data = encode(message, key)
    as_json = {f: getattr(message, f) for f in message.__dataclass_fields__ if f != "tokens"}
    as_json["role"] = message.role.value
    receiver = TeamReceiver(0, key, player=1)
    seqs = iter(range(1, 10**9))
    packets = [encode(TeamMessage(0, 2, next(seqs), 12.5, utilities=message.utilities), key)
               for _ in range(20_000)]
    stream = iter(packets)
    enc = measure(lambda: encode(message, key), repeats=7, number=2000)
    dec = measure(lambda: receiver.accept(next(stream), 12.5), repeats=7, number=2000)
    js = measure(lambda: json.dumps(as_json).encode(), repeats=7, number=2000)
    jd = measure(lambda: json.loads(json.dumps(as_json)), repeats=7, number=2000)
    return [
        Figure("encode + sign", enc.median * 1e6, "us", "json.dumps (PNP transport style)",
               js.median * 1e6),
        Figure("check + decode (accept)", dec.median * 1e6, "us", "json.loads, no checks",
               max(jd.median - js.median, 1e-9) * 1e6),
        Figure("message size", len(data), "B", "JSON of the same fields",
               len(json.dumps(as_json).encode()), target="<= 128"),
    ]


def consistency_figures(runs: list[dict]) -> tuple[list[Figure], dict]:
    figures, table = [], {}
    for loss in LOSSES:
        for latency in LATENCIES:
            cell = [r for r in runs if r["loss"] == loss and r["latency"] == latency]
            bad = [r["bad_share"] for r in cell]
            reassign = [r["reassign_s"] for r in cell if r["reassign_s"] is not None]
            steady = [r["bad_share_steady"] for r in cell]
            settled = [r["bad_share_settled"] for r in cell]
            settle = [s for r in cell for s in r["settle_s"]]
            table[f"loss {loss:.0%} latency {latency * 1000:.0f} ms"] = {
                "bad_share_mean": statistics.mean(bad), "bad_share_max": max(bad),
                "bad_share_steady_mean": statistics.mean(steady), "bad_share_steady_max": max(steady),
                "bad_share_settled_mean": statistics.mean(settled),
                "bad_share_settled_max": max(settled),
                "ability_changes_per_minute": statistics.mean(r["ability_changes_per_minute"]
                                                              for r in cell),
                "settle_s_mean": statistics.mean(settle) if settle else None,
                "settle_s_max": max(settle) if settle else None,
                "changes_per_minute": statistics.mean(r["changes_per_minute"] for r in cell),
                "reassign_s_mean": statistics.mean(reassign) if reassign else None,
                "reassign_s_max": max(reassign) if reassign else None,
                "reenter_s": [r["reenter_s"] for r in cell],
                "messages_per_s": statistics.mean(r["messages_per_s"] for r in cell),
                "bytes_per_s": statistics.mean(r["bytes_per_s"] for r in cell)}
    base = table["loss 0% latency 0 ms"]
    for name, row in table.items():
        if name.startswith("loss 0% latency 0 ms"):
            continue
        figures.append(Figure(f"duplicated/missing role, {name}", 100 * row["bad_share_mean"], "%",
                              "loss 0 %, latency 0", 100 * base["bad_share_mean"],
                              spread={"max": 100 * row["bad_share_max"]},
                              target="< 1 % at 30 % loss" if "30%" in name else ""))
    lossy = [name for name in table if name.startswith("loss 30%")]
    for name in lossy:
        row = table[name]
        figures.append(Figure(f"duplicated/missing role outside crash transients, {name}",
                              100 * row["bad_share_steady_mean"], "%", "loss 0 %, latency 0",
                              100 * base["bad_share_steady_mean"],
                              spread={"max": 100 * row["bad_share_steady_max"]}, target="< 1 %"))
        figures.append(Figure(f"duplicated/missing role outside every transient, {name}",
                              100 * row["bad_share_settled_mean"], "%", "loss 0 %, latency 0",
                              100 * base["bad_share_settled_mean"],
                              spread={"max": 100 * row["bad_share_settled_max"]}))
        figures.append(Figure(f"reassignment after a crash, {name}", row["reassign_s_mean"] or float("nan"),
                              "s", "drop timeout (config)", CoordinationParams().timeout,
                              spread={"max": row["reassign_s_max"] or float("nan")},
                              target="< drop timeout"))
        figures.append(Figure(f"role changes per minute (team), {name}", row["changes_per_minute"], "/min",
                              "loss 0 %, latency 0", base["changes_per_minute"]))
    figures.append(Figure("messages per second per robot", base["messages_per_s"], "/s",
                          "cognition frames per second", 30.0))
    figures.append(Figure("bytes per second per robot", base["bytes_per_s"], "B/s",
                          "128 B at 30 Hz", 128 * 30.0))
    return figures, table


def match_level(matches: int = LEVEL_MATCHES, seconds: float = LEVEL_SECONDS) -> tuple[list[Figure], dict]:
    """Dynamic roles (coordinated, 10 % loss, 100 ms) and fixed roles (baseline), each against
    the baseline over the same seeds."""
    out = {}
    for team in ("coordinated", "baseline"):
        goals_for = goals_against = 0
        differences = []
        for seed in range(1, matches + 1):
            match = Match(MatchConfig(seed=seed, half_duration=seconds, halves=1, teams=(team, "baseline")))
            if match.network is not None:
                radio(match, ChannelParams(loss=0.1, delay=0.1, jitter=0.02), seed)
            score = match.run().score
            goals_for += score["red"]
            goals_against += score["blue"]
            differences.append(score["red"] - score["blue"])
        out[team] = {"for": goals_for, "against": goals_against, "differences": differences,
                     "stdev": statistics.stdev(differences)}
    d, f = out["coordinated"], out["baseline"]
    return [Figure(f"goal difference per match, dynamic roles ({matches} x {seconds:.0f} s)",
                   (d["for"] - d["against"]) / matches, "goals", "fixed roles (baseline v baseline)",
                   (f["for"] - f["against"]) / matches,
                   spread={"stdev": d["stdev"], "baseline_stdev": f["stdev"],
                           "standard_error": d["stdev"] / matches ** 0.5})], out


def main() -> None:
    runs = [play(seed, loss, latency) for loss in LOSSES for latency in LATENCIES for seed in SEEDS]
    bids = [b for r in runs for b in r["bids"]]
    figures, table = consistency_figures(runs)
    level, level_table = match_level() if LEVEL_MATCHES else ([], {})
    figures = assignment_figures(bids) + codec_figures() + figures + level
    for r in runs:
        del r["bids"]
    report("coordination", figures, seed=SEED,
           extra={"consistency": table, "runs": runs, "match_level": level_table,
                  "match_seconds": MATCH_SECONDS, "seeds": list(SEEDS)})


if __name__ == "__main__":
    main()
