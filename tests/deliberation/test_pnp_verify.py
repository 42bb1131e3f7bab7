"""Verification finds each defect class seeded into otherwise correct plans, with a
counterexample firing sequence that really leads to the defect."""

import pytest

from spqr.deliberation.pnp import Executor, Instant, PetriNet, Registry, compile_plan, load
from spqr.deliberation.pnp.verify import verify

CORRECT = ["sequence", "sensing", "fork_join", "interrupt", "failing", "attack", "approach_ball",
           "multirobot", "iso_sequence", "resume"]


@pytest.mark.parametrize("name", CORRECT)
def test_correct_plans_have_no_findings(data, name):
    report = verify(load(data / f"{name}.pnml"))
    assert report.ok, [str(f) for f in report.findings]
    assert report.complete


def toggles(n):
    """n independent two-place cycles: 2^n reachable markings, no goal."""
    net = PetriNet("toggles")
    for i in range(n):
        net.add_place(f"a{i}", initial=1)
        net.add_place(f"b{i}")
        net.add_transition(f"t{i}")
        net.add_transition(f"u{i}")
        for source, target in ((f"a{i}", f"t{i}"), (f"t{i}", f"b{i}"), (f"b{i}", f"u{i}"),
                               (f"u{i}", f"a{i}")):
            net.add_arc(source, target)
    return net


def replay(net, trace):
    """Fire the counterexample's transitions one by one; each must be enabled."""
    plan = compile_plan(net)
    m = list(plan.initial)
    for tid in trace:
        t = plan.transition(tid)
        assert all(m[p] >= w for p, w in t.pre), f"{tid} not enabled"
        for p, w in t.pre:
            m[p] -= w
        for p, w in t.post:
            m[p] += w
    return {plan.place_ids[p]: n for p, n in enumerate(m) if n}


def only(report, kind):
    found = [f for f in report.findings if f.kind == kind]
    assert found, f"no {kind} in {[str(f) for f in report.findings]}"
    return found[0]


def test_seeded_double_token_is_reported_unsafe(data):
    net = load(data / "fork_join.pnml")
    net.add_arc("t1", "p6")                     # fork also puts a token in join1
    f = only(verify(net), "unsafe")
    assert replay(net, f.trace) == dict(f.marking) and max(f.marking.values()) == 2


def test_seeded_token_generator_is_reported_unbounded(data):
    net = load(data / "patrol_loop.pnml")
    net.add_arc("t4", "p3")                     # home.end feeds the loop twice
    f = only(verify(net, bound=8), "unbounded")
    assert max(replay(net, f.trace).values()) > 8


def test_seeded_dead_end_is_a_deadlock_with_its_path(data):
    net = load(data / "sequence.pnml")
    del net.arcs["a5"]                          # P3 no longer feeds kick.start
    report = verify(net)
    f = only(report, "deadlock")
    assert f.trace == ("t1", "t2") and replay(net, f.trace) == {"p3": 1}
    assert "goal-unreachable" in report.kinds() and "dead-transition" in report.kinds()


def test_seeded_loop_without_exit_makes_goal_unreachable(data):
    net = load(data / "sensing.pnml")
    net.arcs["a10"] = net.arcs["a10"].__class__("a10", "t5", "p1")   # kick.end loops back
    del net.arcs["a14"]
    net.add_arc("t7", "p1")                     # search.end loops back too
    f = only(verify(net), "goal-unreachable")
    assert f.trace == () and "deadlock" not in verify(net).kinds()


def test_seeded_unreachable_branch_is_a_dead_transition(data):
    net = load(data / "sequence.pnml")
    net.add_place("orphan", "spare")
    net.add_transition("tx", "dance.start")
    net.add_place("dance", "dance.exec")
    net.add_arc("orphan", "tx")
    net.add_arc("tx", "dance")
    report = verify(net)
    f = only(report, "dead-transition")
    assert f.element == "transition tx"


def test_seeded_exec_place_without_start_is_ill_formed(data):
    net = load(data / "sequence.pnml")
    net.relabel("t3", "T3")                     # kick.start becomes a plain transition
    f = only(verify(net), "ill-formed")
    assert f.element == "place p4" and replay(net, f.trace) == dict(f.marking)


def test_seeded_exec_place_without_way_out_is_ill_formed(data):
    net = load(data / "sequence.pnml")
    net.relabel("t4", "T4")
    assert "has no kick.end" in only(verify(net), "ill-formed").message


def test_seeded_missing_sensing_outcome_is_uncovered(data):
    net = load(data / "sensing.pnml")
    for arc in ("a5", "a6"):
        del net.arcs[arc]
    del net.transitions["t3"]                   # drop the [not ball_seen] branch
    f = only(verify(net), "uncovered-sensing")
    assert "'ball_seen': False" in f.message and f.trace == ("t1",)


def test_seeded_resource_clash_is_a_conflict(data):
    net = load(data / "fork_join.pnml")
    assert verify(net, {"gotopose": {"legs"}, "trackball": {"head"}}).ok
    report = verify(net, {"gotopose": {"legs"}, "trackball": {"head", "legs"}})
    f = only(report, "resource-conflict")
    assert "legs" in f.message and {"p4", "p5"} <= set(replay(net, f.trace))


def test_resources_of_different_robots_do_not_conflict(data):
    assert verify(load(data / "multirobot.pnml"), {"pathLeft": {"legs"}, "pathRight": {"legs"}}).ok


def test_plan_without_goal_is_reported(data):
    net = load(data / "patrol_loop.pnml")
    net.relabel("p5", "P5")
    assert "no-goal" in verify(net).kinds()


def test_unresolvable_bare_start_is_an_ill_formed_finding(data):
    net = load(data / "fork_join.pnml")
    net.relabel("p5", "tracking")               # bare start/end now have no exec place
    f = only(verify(net), "ill-formed")
    assert "bare 'start'" in f.message


def test_counts_encoding_agrees_with_the_executor_on_weighted_nets(data):
    net = load(data / "weighted.pnml")
    report = verify(net)
    assert report.kinds() == {"unsafe"} and report.markings == 3
    ex = Executor(net, Registry(default=Instant))
    ex.run(5)
    assert ex.marked() == {"p3": 2}


def test_state_space_of_parallel_toggles_is_counted_exactly(data):
    net = toggles(10)
    report = verify(net)
    assert report.markings == 2 ** 10 and report.kinds() == {"no-goal"}


@pytest.mark.parametrize("limit", [5, 100, 1023])
def test_a_state_limit_makes_the_report_incomplete_not_wrong(limit):
    net = toggles(10)
    report = verify(net, max_states=limit)
    assert not report.complete and report.markings == limit
    assert report.kinds() == {"no-goal", "incomplete"}     # no deadlock invented
