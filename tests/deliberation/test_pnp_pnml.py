"""PNML I/O: both dialects, lossless round trips, clear located errors on bad files."""

from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spqr.deliberation.pnp import PetriNet, PNMLError, PNPError, dumps, load, loads


def test_jarp_plan_reads_labels_markings_and_graphics(data):
    net = load(data / "sequence.pnml")
    assert net.name == "sequence" and net.dialect == "jarp" and net.title == "P/T net"
    assert net.initial_marking == {"p1": 1}          # written as "Default,1"
    assert net.actions() == ["gotoball", "kick", "say_goal"]
    assert net.goal_marking == {"p7": 1}
    p1 = net.places["p1"]
    assert p1.position == (130, 60) and p1.size == (32, 32) and p1.label_offset == (30, 34)
    assert p1.extra and "FillColor" in p1.extra[0]


def test_plan_name_comment_overrides_the_file_name(data):
    assert load(data / "approach_ball.pnml").name == "approach"


def test_iso_2009_plan_reads_pages_text_and_bend_points(data):
    net = load(data / "iso_sequence.pnml")
    assert net.dialect == "iso" and net.title == "ISO PNML 2009 sequence"
    assert list(net.places) == ["start", "walking", "done"]
    assert net.arcs["e3"].points == ((190, 80),)
    assert net.places["start"].label_offset == (0, -20)


def test_arc_weights_are_read(data):
    net = load(data / "weighted.pnml")
    assert net.arcs["a1"].weight == 2 and net.initial_marking == {"p1": 2}
    assert net.goal_marking == {"p3": 2}


@pytest.mark.parametrize("name", ["sequence", "sensing", "fork_join", "interrupt", "attack",
                                  "approach_ball", "multirobot", "weighted", "iso_sequence"])
def test_file_model_file_round_trip_is_lossless(data, name):
    net = load(data / f"{name}.pnml")
    again = loads(dumps(net), str(data / f"{name}.pnml"))
    assert again == net
    assert dumps(again) == dumps(net)


def test_dialects_convert_both_ways_without_loss(data):
    net = load(data / "approach_ball.pnml")          # has a PLAN NAME comment
    iso = loads(dumps(net, "iso"), "x.pnml")
    back = loads(dumps(iso, "jarp"), "x.pnml")
    assert iso.dialect == "iso" and iso.name == "approach" and b"<comment" not in dumps(iso)
    assert replace(back, source=None) == replace(net, source=None)


def test_iso_page_id_is_kept(data):
    net = load(data / "iso_sequence.pnml")
    assert net.page == "page1" and b'<page id="page1">' in dumps(net)


@pytest.mark.parametrize("file,match", [
    ("not_xml", r"not_xml.pnml line 5: not well-formed XML"),
    ("wrong_root", r"wrong_root.pnml line 2: root element is <petrinet>"),
    ("place_to_place", r"place_to_place.pnml line 6: arc a1: joins two places"),
    ("unknown_function",
     r"unknown_function.pnml line 6: transition t1: .*unknown label function 'begin'"),
    ("dangling", r"dangling.pnml line 7: arc a2: refers to unknown node 'p9'"),
    ("bad_guard", r"bad_guard.pnml line 6: transition t1: guard \[and ball_seen\]"),
])
def test_bad_files_give_one_located_error(data, file, match):
    with pytest.raises(PNPError, match=match):
        load(data / "bad" / f"{file}.pnml")


def test_missing_file_is_a_pnml_error(tmp_path):
    with pytest.raises(PNMLError, match="cannot read"):
        load(tmp_path / "nope.pnml")


def test_duplicate_ids_are_rejected():
    text = ('<pnml><net id="n"><place id="x"/><transition id="x"/></net></pnml>')
    with pytest.raises(PNMLError, match="duplicate node id 'x'"):
        loads(text, "dup.pnml")


# ---- property: random well-formed nets survive model -> PNML -> model -----------------------

place_labels = st.sampled_from(["", "P1", "init", "goal", "goal(2)", "fail", "kick.exec",
                                "ex.walk", "robot_1#home.ex", "gotopose_6_2_0.exec", "a <&> b"])
transition_labels = st.sampled_from(["", "T1", "kick.start", "kick.end [ball_seen]",
                                     "[not (and a b)] walk.interrupt", "start", "end", "fork"])
coords = st.one_of(st.none(), st.tuples(st.integers(-500, 2000), st.integers(-500, 2000)))


@st.composite
def nets(draw):
    net = PetriNet("random", name_comment=draw(st.sampled_from([None, "c1"])),
                   title=draw(st.sampled_from(["", "P/T net"])))
    n_places, n_transitions = draw(st.integers(1, 6)), draw(st.integers(1, 6))
    for i in range(n_places):
        net.add_place(f"p{i}", draw(place_labels), draw(st.integers(0, 3)),
                      position=draw(coords), label_offset=draw(coords))
    for i in range(n_transitions):
        net.add_transition(f"t{i}", draw(transition_labels), position=draw(coords))
    pairs = draw(st.lists(st.tuples(st.integers(0, n_places - 1), st.integers(0, n_transitions - 1),
                                    st.booleans(), st.integers(1, 3)), max_size=12))
    for k, (p, t, forward, w) in enumerate(pairs):
        source, target = (f"p{p}", f"t{t}") if forward else (f"t{t}", f"p{p}")
        net.add_arc(source, target, w, id=f"a{k}",
                    points=tuple(draw(st.lists(st.tuples(st.integers(0, 99), st.integers(0, 99)),
                                               max_size=2))))
    return net


@settings(max_examples=60, deadline=None, derandomize=True)
@given(nets(), st.sampled_from(["jarp", "iso"]))
def test_random_nets_round_trip_losslessly(net, dialect):
    net.dialect = dialect
    again = loads(dumps(net), "random.pnml")
    assert replace(again, source=None) == net
