"""The PetriNetPlans label grammar for places and transitions."""

import pytest

from spqr.deliberation.pnp import ActionName, LabelError, parse_place_label, parse_transition_label
from spqr.deliberation.pnp.guard import Atom, Not


@pytest.mark.parametrize("label,action", [
    ("kick.exec", "kick"), ("kick.ex", "kick"), ("ex.kick", "kick"), ("P1", None), (" ", None),
    ("robot_0#pathLeft.exec", "robot_0#pathLeft"), ("gotopose_6_2_0.exec", "gotopose_6_2_0")])
def test_exec_place_forms(label, action):
    assert parse_place_label(label).action == action


def test_goal_and_fail_markings_with_counts():
    assert parse_place_label("goal").goal == 1
    assert parse_place_label("goal(3)").goal == 3
    assert parse_place_label("fail(2)").fail == 2
    assert parse_place_label("ex.kick.goal").goal == 1


def test_place_with_unknown_function_is_an_error():
    with pytest.raises(LabelError, match="unknown label function 'exe'"):
        parse_place_label("kick.exe")


def test_transition_calls_and_guard_in_either_position():
    before = parse_transition_label("[cond1] action1.end")
    after = parse_transition_label("action1.end [cond1]")
    assert before == after
    assert before.calls == (("action1", "end"),) and before.guard == Atom("cond1")


def test_short_and_bare_function_names_normalise():
    t = parse_transition_label("gotopose.interr [not obstacle]")
    assert t.calls == (("gotopose", "interrupt"),) and t.guard == Not(Atom("obstacle"))
    assert parse_transition_label("start").bare == ("start",)
    assert parse_transition_label("a.res").calls == (("a", "resume"),)


def test_free_names_are_ignored():
    assert parse_transition_label("Fork") == parse_transition_label("")


def test_unknown_transition_function_and_double_guard_are_errors():
    with pytest.raises(LabelError, match="unknown label function 'begin'"):
        parse_transition_label("kick.begin")
    with pytest.raises(LabelError, match="more than one guard"):
        parse_transition_label("[a] kick.end [b]")


def test_action_names_split_robot_and_parameters():
    name = ActionName.parse("robot_0#gotopose_6_2_0")
    assert (name.robot, name.name, name.base, name.params) == (
        "robot_0", "gotopose_6_2_0", "gotopose", ("6", "2", "0"))
    assert str(name) == "robot_0#gotopose_6_2_0"
