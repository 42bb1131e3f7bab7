"""The executor on real PNML plans: sequence, sensing, fork/join, interrupt, failure,
sub-plans, timeouts, conflict order, cleanup at goal, plan selection."""

import itertools

import pytest

from spqr.deliberation.pnp import (
    Action,
    Executor,
    Instant,
    PlanError,
    Registry,
    Scripted,
    Status,
    load,
)
from spqr.deliberation.pnp.library import PlanLibrary


class Recorder:
    """Registry whose actions take `ticks` steps and record every lifecycle call."""

    def __init__(self, ticks: dict[str, int] | None = None, fail: set[str] = frozenset()):
        self.calls: list[tuple[str, str]] = []
        self.registry = Registry(default=self.make)
        self.ticks, self.fail = ticks or {}, fail

    def make(self, *params):
        return None  # replaced per name below

    def bind(self, names):
        recorder = self
        for name in names:
            class Recorded(Action):
                label = name

                def start(self):
                    self.n = 0
                    recorder.calls.append((self.label, "start"))

                def step(self):
                    self.n += 1
                    recorder.calls.append((self.label, "step"))
                    if self.n >= recorder.ticks.get(self.label, 1):
                        if self.label in recorder.fail:
                            self.failed = True
                        else:
                            self.finished = True

                def end(self):
                    recorder.calls.append((self.label, "end"))

                def interrupt(self):
                    recorder.calls.append((self.label, "interrupt"))

                def fail(self):
                    recorder.calls.append((self.label, "fail"))

            self.registry.action(name, Recorded)
        return self


def run(data, plan, conditions=None, **kw):
    net = load(data / f"{plan}.pnml")
    rec = Recorder(**kw).bind({n.split("#")[-1] for n in net.actions()})
    ex = Executor(net, rec.registry, conditions=conditions)
    return ex, ex.run(50), rec.calls


def lifecycle(calls):
    return [c for c in calls if c[1] != "step"]


def test_sequence_runs_each_action_start_step_end_in_order(data):
    ex, status, calls = run(data, "sequence")
    assert status is Status.GOAL
    assert calls == [(a, f) for a in ("gotoball", "kick", "say_goal")
                     for f in ("start", "step", "end")]


def test_a_new_action_gets_its_first_step_on_the_tick_after_its_start(data):
    ex, status, calls = run(data, "sequence", ticks={"kick": 3})
    # a start tick, then one step per tick
    assert status is Status.GOAL and ex.ticks == 2 + (1 + 3) + 2
    assert calls.count(("kick", "step")) == 3


@pytest.mark.parametrize("seen,branch", [(True, "kick"), (False, "search")])
def test_sensing_takes_the_branch_of_the_sampled_condition(data, seen, branch):
    ex, status, calls = run(data, "sensing", {"ball_seen": seen})
    assert status is Status.GOAL
    assert lifecycle(calls) == [("look", "start"), ("look", "end"),
                                (branch, "start"), (branch, "end")]


def test_fork_join_runs_branches_concurrently_and_joins_after_both(data):
    ex, status, calls = run(data, "fork_join", ticks={"gotopose_6_2_0": 4, "trackball": 2})
    assert status is Status.GOAL
    life = lifecycle(calls)
    assert life[:2] == [("gotopose_6_2_0", "start"), ("trackball", "start")]   # same tick
    assert life.index(("trackball", "end")) < life.index(("gotopose_6_2_0", "end"))
    assert ex.marked() == {"p8": 1}


def test_bare_start_and_end_resolve_from_the_neighbouring_exec_place(data):
    ex = Executor(load(data / "fork_join.pnml"), Registry(default=Instant))
    t4 = ex.plan.transition("t4")
    assert t4.calls == (("trackball", "start"),)
    assert [str(g) for g in (ex.plan.transition("t5").guard,)] == ["trackball.finished"]


def test_interrupt_takes_the_token_away_and_recovery_retries(data):
    obstacle = iter([False, True] + [False] * 20)
    state = {"now": False}

    def conditions(name):
        return state["now"] if name == "obstacle" else False

    net = load(data / "interrupt.pnml")
    rec = Recorder(ticks={"gotopose": 3}).bind(["gotopose", "avoid"])
    ex = Executor(net, rec.registry, conditions=conditions)
    for value in itertools.islice(obstacle, 30):
        state["now"] = value
        if ex.tick() is not Status.RUNNING:
            break
    assert ex.status is Status.GOAL
    assert lifecycle(rec.calls) == [("gotopose", "start"), ("gotopose", "interrupt"),
                                    ("avoid", "start"), ("avoid", "end"),
                                    ("gotopose", "start"), ("gotopose", "end")]


def test_interrupt_wins_over_end_when_both_hold_in_one_tick(data):
    ex, status, calls = run(data, "interrupt", {"obstacle": True})
    assert lifecycle(calls)[1] == ("gotopose_6_2_0", "interrupt")


def test_action_failure_reaches_the_fail_marking(data):
    ex, status, calls = run(data, "failing", fail={"grab"})
    assert status is Status.FAIL and lifecycle(calls) == [("grab", "start"), ("grab", "fail")]


def test_explicit_guard_replaces_the_implicit_finished_guard(data):
    net = load(data / "sensing.pnml")
    ex = Executor(net, Registry(default=Instant))
    assert str(ex.plan.transition("t2").guard) == "ball_seen"
    assert str(ex.plan.transition("t5").guard) == "kick.finished"


def test_subplan_is_ticked_from_the_parent_exec_place(data):
    library = PlanLibrary([load(data / "approach_ball.pnml")])
    rec = Recorder().bind(["turn", "walk", "kick"])
    ex = Executor(load(data / "attack.pnml"), rec.registry, library=library)
    assert ex.run(50) is Status.GOAL
    assert lifecycle(rec.calls) == [("turn", "start"), ("turn", "end"), ("walk", "start"),
                                    ("walk", "end"), ("kick", "start"), ("kick", "end")]


def test_interrupting_a_subplan_interrupts_its_running_action(data):
    library = PlanLibrary([load(data / "approach_ball.pnml")])
    rec = Recorder(ticks={"turn": 99}).bind(["turn", "walk", "kick"])
    ex = Executor(load(data / "attack.pnml"), rec.registry, library=library)
    for _ in range(3):
        ex.tick()
    ex.stop()
    assert lifecycle(rec.calls)[-1] == ("turn", "interrupt")


def test_cleanup_at_goal_interrupts_actions_still_running(data):
    # patrol_loop has no way into goal; build the case from fork_join: goal once gotopose ends
    net = load(data / "fork_join.pnml")
    net.relabel("p6", "goal")       # join1 is now the goal: trackball may still be running
    net.relabel("p8", "end_place")
    rec = Recorder(ticks={"gotopose": 1, "trackball": 10}).bind(["gotopose", "trackball"])
    ex = Executor(net, rec.registry)
    assert ex.run(20) is Status.GOAL
    assert lifecycle(rec.calls)[-1] == ("trackball", "interrupt")
    assert ex.active_actions == []


def test_timeout_guard_interrupts_a_slow_action(data):
    net = load(data / "interrupt.pnml")
    net.relabel("t3", "gotopose_6_2_0.interrupt [gotopose_6_2_0.timeout_2]")
    clock = itertools.count()
    rec = Recorder(ticks={"gotopose": 100}).bind(["gotopose", "avoid"])
    ex = Executor(net, rec.registry, clock=lambda: next(clock))
    for _ in range(8):
        ex.tick()
    assert ("gotopose", "interrupt") in rec.calls


def test_weighted_arcs_need_enough_tokens(data):
    ex = Executor(load(data / "weighted.pnml"), Registry())
    assert ex.tick() is Status.RUNNING and ex.marked() == {"p2": 1}
    assert ex.tick() is Status.GOAL and ex.marked() == {"p3": 2}


def test_plans_without_goal_run_until_stopped(data):
    ex, status, calls = run(data, "patrol_loop")
    assert status is Status.RUNNING and ex.ticks == 50


def test_unknown_action_is_a_plan_error_naming_it(data):
    with pytest.raises(PlanError, match="no action registered for 'gotoball'"):
        Executor(load(data / "sequence.pnml"), Registry()).run(5)


def test_scripted_actions_take_their_ticks(data):
    slow = type("Slow", (Scripted,), {"ticks": 4})
    registry = Registry(default=Instant)
    registry.action("kick", slow)
    ex = Executor(load(data / "sequence.pnml"), registry)
    assert ex.run(50) is Status.GOAL and ex.ticks == 2 + 5 + 2


def test_step_function_actions_and_registered_conditions(data):
    registry = Registry(default=Instant)
    registry.condition("ball_seen", lambda: True)
    steps = []

    @registry.step_function("kick")
    def kick(action, *params):
        steps.append(params)
        return len(steps) >= 2

    assert Executor(load(data / "sensing.pnml"), registry).run(20) is Status.GOAL
    assert steps == [(), ()]


def test_parameters_come_from_the_action_name(data):
    seen = []

    class GoToPose(Instant):
        def start(self):
            seen.append(self.params)

    registry = Registry(default=Instant)
    registry.action("gotopose", GoToPose)
    Executor(load(data / "fork_join.pnml"), registry).run(10)
    assert seen == [("6", "2", "0")]


def test_library_selects_the_first_applicable_plan_for_a_goal(data):
    library = PlanLibrary()
    library.add(load(data / "sensing.pnml"), goals=["score"], precondition="ball_near")
    library.add(load(data / "attack.pnml"), goals=["score"])
    assert library.select("score", {"ball_near": True}).name == "sensing"
    assert library.select("score", {}).name == "attack"
    with pytest.raises(PlanError, match="no applicable plan for goal 'defend'"):
        library.select("defend")


def test_interrupt_then_resume_keeps_the_action_state(data):
    progress = []

    class Walk(Action):
        def start(self):
            self.done = 0

        def step(self):
            self.done += 1
            progress.append(self.done)
            self.finished = self.done >= 4

        def interrupt(self):
            progress.append("paused")

        def resume(self):
            progress.append("resumed")

    registry = Registry()
    registry.action("walk", Walk)
    hidden = iter([False, False, True, True, False] + [False] * 20)
    ex = Executor(load(data / "resume.pnml"), registry,
                  lambda name: next(hidden) if name == "ball_hidden" else False)
    assert ex.run(30) is Status.GOAL
    assert progress == [1, 2, 3, "paused", "resumed", 4]   # the count goes on from 3


def test_a_plan_that_starts_in_its_goal_marking_is_done_at_once(data):
    net = load(data / "sequence.pnml")
    net.relabel("p1", "init goal")
    net.relabel("p7", "done")                    # the only goal place is the initial one
    ex = Executor(net, Registry(default=Instant))
    assert ex.status is Status.GOAL and ex.tick() is Status.GOAL and ex.ticks == 0
