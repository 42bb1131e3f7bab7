"""The Python builder: each PNP operator yields the expected behaviour, and any plan built from
the operators is proved 1-safe and goal-reachable by the verifier."""

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spqr.deliberation.pnp import Action, Executor, Registry, Status, dumps, loads
from spqr.deliberation.pnp.builder import (
    action,
    build,
    call,
    fail,
    goal,
    goto,
    if_,
    interrupt,
    label,
    parallel,
    resources,
    sense,
    seq,
    timed,
    while_,
)
from spqr.deliberation.pnp.library import PlanLibrary
from spqr.deliberation.pnp.verify import verify


def trace_of(net, conditions=None, ticks=None, library=None, max_ticks=60, clock=None, extra=()):
    """Run with actions that take `ticks[name]` steps; return lifecycle calls and status."""
    calls = []

    def factory(name):
        class Recorded(Action):
            def start(self):
                self.n = 0
                calls.append((name, "start"))

            def step(self):
                self.n += 1
                if self.n >= (ticks or {}).get(name, 1):
                    self.finished = True

            def end(self):
                calls.append((name, "end"))

            def interrupt(self):
                calls.append((name, "interrupt"))
        return Recorded

    registry = Registry()
    for a in [*net.actions(), *extra]:
        registry.action(a, factory(a))
    ex = Executor(net, registry, conditions, library=library,
                  **({"clock": clock} if clock else {}))
    return calls, ex.run(max_ticks)


def starts(calls):
    return [a for a, fn in calls if fn == "start"]


def test_sequence_runs_in_order_and_reaches_goal():
    net = build("s", seq(action("a"), action("b"), action("c")))
    calls, status = trace_of(net)
    assert status is Status.GOAL and starts(calls) == ["a", "b", "c"]


@pytest.mark.parametrize("seen,expected", [(True, ["look", "kick"]), (False, ["look", "search"])])
def test_sensing_outcomes(seen, expected):
    net = build("s", sense("look", {"ball_seen": action("kick"),
                                    "not ball_seen": action("search")}))
    assert starts(trace_of(net, {"ball_seen": seen})[0]) == expected


def test_if_else_without_action():
    net = build("s", if_("happy", action("dance"), action("sulk")))
    assert starts(trace_of(net, {"happy": False})[0]) == ["sulk"]


def test_while_loops_until_its_condition_fails():
    count = itertools.count()
    net = build("s", while_("more", action("step")))
    calls, status = trace_of(net, lambda name: next(count) < 3 if name == "more" else False)
    assert status is Status.GOAL and starts(calls) == ["step"] * 3


def test_parallel_forks_and_joins():
    net = build("s", seq(parallel(action("walk"), action("track")), action("kick")))
    calls, status = trace_of(net, ticks={"walk": 3})
    assert starts(calls)[:2] == ["walk", "track"]
    assert calls[-2:] == [("kick", "start"), ("kick", "end")]


@pytest.mark.parametrize("then,expected_status,expected_starts", [
    ("skip_action", Status.GOAL, ["go", "avoid", "kick"]),
    ("restart_action", Status.GOAL, ["go", "avoid", "go", "kick"]),
    ("fail_plan", Status.FAIL, ["go", "avoid"]),
    ("goal", Status.GOAL, ["go", "avoid"]),
])
def test_interrupt_recovery_then_continuations(then, expected_status, expected_starts):
    net = build("s", seq(interrupt(action("go"), "obstacle", action("avoid"), then),
                         action("kick")))
    obstacle = iter([False, True] + [False] * 50)
    calls, status = trace_of(net, lambda n: next(obstacle) if n == "obstacle" else False,
                             ticks={"go": 3})
    assert status is expected_status and starts(calls) == expected_starts


def test_restart_plan_goes_back_to_init():
    net = build("s", seq(action("a"), interrupt(action("b"), "bad", None, "restart_plan")))
    bad = iter([False, False, False, True] + [False] * 50)
    calls, status = trace_of(net, lambda n: next(bad) if n == "bad" else False, ticks={"b": 5})
    assert status is Status.GOAL and starts(calls) == ["a", "b", "a", "b"]


def test_timed_action_is_interrupted_after_its_time():
    clock = itertools.count()
    net = build("s", timed(action("wait"), 3, action("give_up"), "fail_plan"))
    calls, status = trace_of(net, ticks={"wait": 99}, clock=lambda: next(clock))
    assert status is Status.FAIL and ("wait", "interrupt") in calls


def test_labels_and_goto_make_loops():
    retry = seq(action("turn"), goto("top"))
    net = build("s", seq(label("top"), sense("look", {"ball_seen": action("kick"),
                                                      "not ball_seen": retry})))
    seen = iter([False, True])
    calls, status = trace_of(net, lambda n: next(seen) if n == "ball_seen" else False)
    assert status is Status.GOAL and starts(calls) == ["look", "turn", "look", "kick"]


def test_explicit_goal_and_fail_steps():
    assert trace_of(build("s", seq(action("a"), fail())))[1] is Status.FAIL
    net = build("s", if_("done", goal(), action("work")))
    assert trace_of(net, {"done": True})[1] is Status.GOAL


def test_call_runs_a_subplan_from_the_library():
    library = PlanLibrary([build("fetch", seq(action("walk"), action("grab")))])
    net = build("main", seq(call("fetch"), action("give")))
    calls, status = trace_of(net, library=library, extra=["walk", "grab"])
    assert status is Status.GOAL and starts(calls) == ["walk", "grab", "give"]


def test_built_plans_are_real_pnml():
    net = build("s", sense("look", {"ball_seen": action("kick"),
                                    "not ball_seen": action("search")}))
    again = loads(dumps(net), "s.pnml")
    assert again.name == "s" and again.places.keys() == net.places.keys()
    assert all(p.position is not None for p in again.places.values())


def test_declared_resources_feed_the_verifier():
    plan = parallel(action("walk", {"legs"}), action("dribble", {"legs"}))
    report = verify(build("s", plan), resources(plan))
    assert report.kinds() == {"resource-conflict"}


# ---- property: everything the operators build is 1-safe and goal-reachable ---------------------

names = st.sampled_from(["a", "b", "kick", "gotopose_1_2", "robot_1#walk"]).map(action)
conds = st.sampled_from(["c", "not c", "and c d", "or c (not d)"])


def trees(depth):
    if depth == 0:
        return names
    sub = trees(depth - 1)
    return st.one_of(
        names,
        st.lists(sub, min_size=1, max_size=2).map(lambda xs: seq(*xs)),
        st.tuples(sub, sub).map(lambda ab: sense("s", {"c": ab[0], "not c": ab[1]})),
        st.tuples(conds, sub, sub).map(lambda x: if_(*x)),
        st.tuples(conds, sub).map(lambda x: while_(*x)),
        st.lists(sub, min_size=2, max_size=2).map(lambda xs: parallel(*xs)),
        st.tuples(names, conds, sub, st.sampled_from(["skip_action", "restart_action",
                                                      "restart_plan", "fail_plan", "goal"]))
        .map(lambda x: interrupt(*x)),
    )


def test_jumping_out_of_a_parallel_branch_is_refused():
    with pytest.raises(ValueError, match="restart_plan leaves a parallel branch"):
        build("s", parallel(interrupt(action("a"), "c", None, "restart_plan"), action("b")))
    with pytest.raises(ValueError, match="goto 'top' leaves a parallel branch"):
        branch = sense("a", {"c": goto("top"), "not c": action("d")})
        build("s", seq(label("top"), parallel(branch, action("b"))))


@settings(max_examples=50, deadline=None, derandomize=True)
@given(trees(3))
def test_operator_built_plans_are_proved_safe_and_goal_reachable(tree):
    try:
        net = build("random", tree)
    except ValueError:
        return              # refused constructs (jumps out of parallel branches)
    report = verify(net)
    assert report.ok, [str(f) for f in report.findings]
    assert report.complete


def test_layout_gives_every_node_its_own_position():
    tree = seq(action("a"), parallel(action("b"), seq(action("c"), action("d"))),
               sense("e", {"x": action("f"), "not x": action("g")}))
    net = build("s", tree)
    positions = [n.position for n in [*net.places.values(), *net.transitions.values()]]
    assert None not in positions and len(set(positions)) == len(positions)
    init = net.places["p1"].position
    goal = next(p for p in net.places.values() if p.label == "goal").position
    assert goal[0] > init[0]                 # the plan reads left to right
