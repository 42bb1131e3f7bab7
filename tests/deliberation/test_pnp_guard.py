"""Guards in prefix form: parsing, canonical text, evaluation; a property-based round trip."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spqr.deliberation.pnp import GuardSyntaxError, parse_guard
from spqr.deliberation.pnp.guard import TRUE, And, Atom, Not, Or, format_guard


def test_atom_not_and_or_parse_to_their_trees():
    assert parse_guard("ball_seen") == Atom("ball_seen")
    assert parse_guard("not obstacle") == Not(Atom("obstacle"))
    assert parse_guard("and a (not b)") == And((Atom("a"), Not(Atom("b"))))
    assert parse_guard("OR a b c") == Or((Atom("a"), Atom("b"), Atom("c")))


def test_empty_guard_is_always_true():
    assert parse_guard("") is TRUE and parse_guard("  ").evaluate(lambda a: False)


def test_nested_guard_as_in_pnpgen_execution_rules():
    g = parse_guard("and personhere (not closetotarget)")
    assert g.evaluate({"personhere": True, "closetotarget": False}.get)
    assert not g.evaluate({"personhere": True, "closetotarget": True}.get)


def test_internal_condition_atoms_keep_dots_robot_prefix_and_parameters():
    assert parse_guard("robot_0#gotopose_6_2_0.finished") == Atom("robot_0#gotopose_6_2_0.finished")


@pytest.mark.parametrize("text", ["and a", "not", "a b", "(a", "a)", "and a (b", "$x", "or"])
def test_malformed_guards_are_rejected_with_the_guard_text(text):
    with pytest.raises(GuardSyntaxError, match=r"guard \["):
        parse_guard(text)


atoms = st.sampled_from(["a", "b", "ball_seen", "kick.finished", "robot_1#x_2.failed"]).map(Atom)
guards = st.recursive(atoms, lambda sub: st.one_of(
    sub.map(Not), st.lists(sub, min_size=2, max_size=3).map(tuple).map(And),
    st.lists(sub, min_size=2, max_size=3).map(tuple).map(Or)), max_leaves=8)


@settings(derandomize=True)
@given(guards)
def test_canonical_text_parses_back_to_the_same_guard(g):
    assert parse_guard(format_guard(g)) == g


@settings(derandomize=True)
@given(guards, st.dictionaries(st.sampled_from(["a", "b", "ball_seen"]), st.booleans()))
def test_compiled_guard_agrees_with_evaluation(g, values):
    sample = lambda atom: values.get(atom, False)  # noqa: E731
    assert g.compile()(sample) == g.evaluate(sample)
