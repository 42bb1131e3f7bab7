"""The textual plan language: PNPgen forms, extensions, rules, errors with lines."""

import pytest

from spqr.deliberation.pnp import Executor, Instant, PlanLanguageError, Registry, Status
from spqr.deliberation.pnp.builder import Choose, Do, Interrupt, Loop, Parallel, Sense
from spqr.deliberation.pnp.language import compile_text, parse_text
from spqr.deliberation.pnp.verify import verify


def test_pnpgen_linear_plan_with_timeouts():
    tree = parse_text("goto_printer|30; say_hello; goto_home|15")
    first, second, third = tree.steps
    assert isinstance(first, Interrupt) and str(first.condition) == "goto_printer.timeout_30"
    assert second == Do("say_hello")


def test_pnpgen_conditional_plan():
    tree = parse_text("a1; a2; < q ? b1; b3 : (not q) ? b2; b4 >; a3; a4")
    choose = tree.steps[2]
    assert isinstance(choose, Choose) and [str(g) for g, _ in choose.branches] == ["q", "not q"]
    assert [s.name for s in choose.branches[0][1].steps] == ["b1", "b3"]


def test_execution_rules_wrap_every_matching_action(data):
    tree = parse_text((data / "plans" / "pnpgen_linear.plan").read_text())
    goto_printer = tree.steps[0]
    # the timeout is innermost, then the two rules, in file order
    assert isinstance(goto_printer, Interrupt) and goto_printer.then == "restart_action"
    assert [s.name for s in goto_printer.recovery.steps] == ["say_MoveAway", "waitfor_freespace"]
    assert goto_printer.action.then == "skip_action"
    assert isinstance(tree.steps[2], Interrupt)       # goto_home matches "goto" as well


def test_extensions_sense_while_parallel_labels():
    tree = parse_text("label top\nsense look < seen ? kick : (not seen) ? goto top >\n"
                      "while (not near) { approach }\nparallel { walk || track\n head_scan }")
    assert isinstance(tree.steps[1], Sense) and isinstance(tree.steps[2], Loop)
    par = tree.steps[3]
    assert isinstance(par, Parallel) and [len(b.steps) for b in par.branches] == [1, 2]


def test_newlines_inside_a_conditional_are_just_spaces():
    tree = parse_text("< q ? a :\n  (not q) ? b >")
    assert len(tree.steps) == 1 and isinstance(tree.steps[0], Choose)


@pytest.mark.parametrize("name", ["striker.plan", "pnpgen_linear.plan"])
def test_example_plans_compile_to_verified_nets(data, name):
    path = data / "plans" / name
    net = compile_text(path.read_text(), path.stem, str(path))
    report = verify(net)
    assert report.ok, [str(f) for f in report.findings]
    assert all(p.position is not None for p in net.places.values())


def test_striker_runs_to_goal_when_the_ball_is_seen(data):
    net = compile_text((data / "plans" / "striker.plan").read_text(), "striker")
    ex = Executor(net, Registry(default=Instant), {"ball_seen": True})
    assert ex.run(50) is Status.GOAL


@pytest.mark.parametrize("text,match", [
    ("a; < q ? b", r"line 1: expected ':' \(next branch\) or '>'"),
    ("a\nwhile q { b", r"line 2: expected '}'"),
    ("parallel { a }", r"parallel needs two branches"),
    ("a; b|x", r"expected seconds after '\|'"),
    ("a\n\nif (and q) during a do b", r"line 3: guard \[\(and q\)\]"),
    ("a; goto nowhere", r"no such label"),
])
def test_mistakes_are_reported_with_file_and_line(text, match):
    with pytest.raises(PlanLanguageError, match=match):
        compile_text(text, "bad", "bad.plan")


def test_pnpgen_timeout_rule_interrupts_the_action_after_its_seconds():
    # PNPnaoqi's test3: "*if* timeout_B_3 *during* B *do* C; skip_action"
    net = compile_text("A_10|5;\nB\n*if* timeout_B_3 *during* B *do* C; skip_action", "t3")
    slow = type("Slow", (Instant,), {"step": lambda self: None})    # never finishes
    registry = Registry(default=Instant)
    registry.action("B", slow)
    now = iter(range(1000))
    ex = Executor(net, registry, clock=lambda: float(next(now)))
    assert ex.run(60) is Status.GOAL
    assert ex.instances["C"].finished and not ex.instances["B"].finished


def test_a_tree_written_as_text_compiles_to_the_same_net():
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from spqr.deliberation.pnp import dumps
    from spqr.deliberation.pnp.builder import action, build, if_, parallel, sense, seq, timed, while_
    from spqr.deliberation.pnp.language import to_text

    names = st.sampled_from(["a", "kick", "gotopose_1_2", "robot_1#walk"]).map(action)
    conds = st.sampled_from(["c", "not c", "and c d", "or c (not d)"])
    leaves = st.one_of(names, names.map(lambda a: timed(a, 3)))

    def extend(sub):
        return st.one_of(
            st.lists(sub, min_size=1, max_size=3).map(lambda xs: seq(*xs)),
            st.tuples(sub, sub).map(lambda ab: sense("s", {"c": ab[0], "not c": ab[1]})),
            st.tuples(conds, sub, sub).map(lambda x: if_(*x)),
            st.tuples(conds, sub).map(lambda x: while_(*x)),
            st.lists(sub, min_size=2, max_size=3).map(lambda xs: parallel(*xs)))

    @settings(max_examples=60, deadline=None, derandomize=True)
    @given(st.recursive(leaves, extend, max_leaves=8))
    def check(tree):
        text = to_text(tree)
        assert dumps(compile_text(text, "t")) == dumps(build("t", tree)), text

    check()
