"""The plan debugger in Chromium on a real plan log: the net drawn from its PNML, the marking
of each tick, fired transitions, guard values, stepping and jumps."""

import pytest

from spqr.viewer import ViewerServer
from spqr.viewer.plan import plan_debug


@pytest.fixture(scope="module")
def data(interrupt_log, pnp_data):
    return plan_debug(interrupt_log, [pnp_data / "interrupt.pnml"])


@pytest.fixture(scope="module")
def server(data):
    server = ViewerServer(plan=data)
    server.start()
    yield server
    server.stop()


@pytest.fixture
def page(open_page, server):
    assert server.url.endswith("/plan.html")
    page = open_page(server.url)
    wait_index(page, 0)
    return page


def wait_index(page, index: int) -> None:
    page.wait_for_function(f"document.body.dataset.index === '{index}'")


def marked(page) -> set[str]:
    return set(page.eval_on_selector_all("#net .place.marked", "els => els.map(e => e.dataset.id)"))


def test_every_place_and_transition_is_drawn_at_its_pnml_position(page, data):
    net = data["plans"][0]["net"]
    assert page.locator("#net .place").count() == len(net["places"])
    assert page.locator("#net .transition").count() == len(net["transitions"])
    assert page.locator("#net .arc").count() == len(net["arcs"])
    for p in net["places"]:
        circle = page.locator(f"#node-{p['id']} circle").first
        assert [float(circle.get_attribute("cx")), float(circle.get_attribute("cy"))] == p["at"]


def test_the_initial_marking_is_shown_with_its_token(page):
    assert marked(page) == {"p1"}
    assert page.locator("#node-p1 .token").count() == 1
    assert page.locator("#tick").text_content() == "tick 0"


def test_stepping_moves_the_token_and_highlights_the_fired_transition(page, data):
    frames = data["plans"][0]["frames"]
    page.keyboard.press("ArrowRight")
    wait_index(page, 1)
    assert marked(page) == set(frames[1]["marking"])
    assert "fired" in page.locator("#node-t1").get_attribute("class")
    assert page.locator("#fired li").first.text_content() == "t1: gotopose_6_2_0.start"
    page.locator("#step").click()
    wait_index(page, 2)
    assert page.locator("#net .transition.fired").count() == 0
    page.locator("#back").click()
    wait_index(page, 1)


def test_the_interrupt_shows_the_guard_that_decided_it(page):
    page.locator("#next-interrupt").click()
    wait_index(page, 4)
    assert "fired" in page.locator("#node-t3").get_attribute("class")
    assert marked(page) == {"p3"}
    assert page.locator("#enabled li[data-id='t3'] span.true").text_content() == "obstacle"
    waiting = page.locator("#enabled li[data-id='t2'] span.false")
    assert waiting.text_content() == "gotopose_6_2_0.finished"
    assert page.locator("#calls li").first.text_content() == "gotopose_6_2_0.interrupt"


def test_jumps_to_loops_firings_and_the_end_by_keys(page, data):
    frames = data["plans"][0]["frames"]
    page.keyboard.press("l")
    wait_index(page, 6)
    page.keyboard.press("l")
    wait_index(page, 7)
    page.keyboard.press("f")
    wait_index(page, next(f["index"] for f in frames[8:] if f["fired"]))
    page.keyboard.press("End")
    wait_index(page, len(frames) - 1)
    assert page.locator("#status").text_content() == "goal"
    assert marked(page) == {"p5"}
    page.keyboard.press("Shift+I")
    wait_index(page, 4)


def test_play_runs_to_the_goal(page, data):
    page.locator("#play").click()
    wait_index(page, len(data["plans"][0]["frames"]) - 1)
    page.wait_for_function("document.getElementById('play').textContent === 'play'")


def test_a_sub_plan_is_chosen_from_the_plan_paths_of_the_log(open_page, subplan_log):
    log, plans = subplan_log
    server = ViewerServer(plan=plan_debug(log, plans))
    server.start()
    try:
        page = open_page(server.url)
        wait_index(page, 0)
        assert page.locator("#plan option").all_text_contents() == [
            "striker (striker.plan)", "striker/fetch (fetch.plan)"]
        page.locator("#plan").select_option("striker/fetch")
        page.wait_for_function("debug.state.plan.plan === 'striker/fetch'")
        labels = page.locator("#net .place text").all_text_contents()
        assert "gotoball" in labels and "grab" in labels and "kick" not in labels
        page.keyboard.press("End")
        page.wait_for_function("document.getElementById('status').textContent === 'goal'")
    finally:
        server.stop()
