"""The selected robot's plan, team messages and role changes in Chromium, on a real match
of the plan-driven `spqr` team (red) against the baseline (blue)."""

import math
from pathlib import Path

import pytest
from canvas_probe import close, pixel

from spqr.experiments.match import Match, MatchConfig
from spqr.viewer import ReplayFrames, ViewerServer

RADIO = (127, 255, 212)
RED_STRIKER_SLOT = 1          # red 2 in the replay's robot order


@pytest.fixture(scope="module")
def team_replay(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("team-replay") / "spqr.jsonl.gz"
    Match(MatchConfig(seed=3, half_duration=45.0, halves=1, teams=("spqr", "baseline"),
                      out=out)).run()
    return out


@pytest.fixture(scope="module")
def frames(team_replay):
    return ReplayFrames(team_replay)


@pytest.fixture(scope="module")
def server(team_replay):
    s = ViewerServer(match=ReplayFrames(team_replay))
    s.start()
    yield s
    s.stop()


@pytest.fixture
def page(open_page, server):
    page = open_page(server.url)
    page.wait_for_function("document.body.dataset.frame === '0'")
    return page


def seek(page, index: int) -> None:
    page.evaluate(f"viewer.seek({index})")
    page.wait_for_function(f"document.body.dataset.frame === '{index}'")


def talking_frame(frames: ReplayFrames) -> int:
    """A frame in PLAYING where red 2 runs a plan and heard a teammate at least 400 mm away
    (so that the radio line is long enough to find on the canvas)."""
    robots = frames.header["robots"]
    for i in range(frames.count()):
        f = frames.frame(i)
        mine = f["robots"][RED_STRIKER_SLOT]
        heard = mine.get("messages", {}).get("heard", [])
        if f["game"]["phase"] != "playing" or "plan" not in mine or not heard:
            continue
        me = f["truth"]["robots"][RED_STRIKER_SLOT]
        for m in heard:
            k = next(j for j, r in enumerate(robots) if r["team"] == "red" and r["number"] == m["player"])
            if math.dist(me[:2], f["truth"]["robots"][k][:2]) > 400:
                return i
    raise AssertionError("red 2 never heard a distant teammate")


def test_the_selected_robots_plan_is_shown_as_in_the_replay(page, frames):
    index = talking_frame(frames)
    seek(page, index)
    page.keyboard.press(str(RED_STRIKER_SLOT + 1))
    page.wait_for_function("!document.getElementById('plan-info').hidden")
    plan = frames.frame(index)["robots"][RED_STRIKER_SLOT]["plan"]
    box = page.locator("#plan-info")
    assert box.get_attribute("data-plan") == plan["name"]
    assert box.locator("h3").text_content() == f"plan {plan['name']} · tick {plan['tick']}"
    assert box.locator("tr[data-key='actions'] td").nth(1).text_content() == (
        ", ".join(plan["actions"]) or "none")
    marked = box.locator("tr[data-key='marking'] td").nth(1).text_content()
    assert set(marked.split(", ")) == set(plan["marking"])


def test_the_messages_heard_are_listed_and_drawn_from_their_senders(page, frames):
    index = talking_frame(frames)
    seek(page, index)
    before = pixel_line(page, frames, index)
    page.keyboard.press(str(RED_STRIKER_SLOT + 1))
    page.wait_for_function("!document.getElementById('messages-info').hidden")
    heard = frames.frame(index)["robots"][RED_STRIKER_SLOT]["messages"]["heard"]
    box = page.locator("#messages-info")
    assert box.locator("tr[data-key='heard']").count() == len(heard)
    first = box.locator("tr[data-key='heard'] td").nth(1).text_content()
    assert first.startswith(f"#{heard[0]['player']} {heard[0]['role']} seq {heard[0]['seq']}")
    after = pixel_line(page, frames, index)
    assert RADIO not in before and any(close(c, RADIO, 30) for c in after)


def pixel_line(page, frames, index):
    """Canvas colours along the line from red 2 to each teammate it heard."""
    f = frames.frame(index)
    robots = frames.header["robots"]
    me = f["truth"]["robots"][RED_STRIKER_SLOT]
    colours = []
    for m in f["robots"][RED_STRIKER_SLOT]["messages"]["heard"]:
        k = next(j for j, r in enumerate(robots) if r["team"] == "red" and r["number"] == m["player"])
        other = f["truth"]["robots"][k]
        for s in (0.3, 0.4, 0.5, 0.6, 0.7):
            colours.append(pixel(page, me[0] + s * (other[0] - me[0]), me[1] + s * (other[1] - me[1])))
    return colours


def test_role_changes_are_events_on_the_list_and_the_timeline(page, frames):
    changes = [e for e in frames.events if e["kind"] == "role"]
    assert changes and all(e["team"] == "red" and " → " in e["detail"] for e in changes)
    assert page.locator("#events li.role").count() == len(changes)
    marks = page.evaluate("viewer.meta().events.filter((e) => e.kind === 'role').length")
    assert marks == len(changes)
    page.locator("#events li.role").first.click()
    page.wait_for_function(f"document.body.dataset.frame === '{changes[0]['frame']}'")


def test_panels_are_hidden_without_a_plan_robot(page, frames):
    seek(page, talking_frame(frames))
    page.keyboard.press("5")                       # blue 1: the baseline plays no plan
    page.wait_for_function("document.body.dataset.selected === '4'")
    assert page.locator("#plan-info").is_hidden() and page.locator("#messages-info").is_hidden()


PARTICLE = (192, 64, 255)


def test_the_selected_robots_particle_cloud_is_drawn_where_the_replay_says(page, frames):
    index = talking_frame(frames)
    seek(page, index)
    every = frames.header["particles_every"]
    recorded = next(frames.frame(j)["robots"][RED_STRIKER_SLOT] for j in range(index, index - every, -1)
                    if "particles" in frames.frame(j)["robots"][RED_STRIKER_SLOT])
    particles = recorded["particles"]
    before = [pixel(page, p[0], p[1]) for p in particles]
    page.keyboard.press(str(RED_STRIKER_SLOT + 1))
    page.wait_for_function("document.body.dataset.selected === '1'")
    row = page.locator("#robot-info tr[data-key='particles'] td").nth(1).text_content()
    assert row.startswith(f"{len(particles)} shown") and 0 < len(particles) <= 50
    after = [pixel(page, p[0], p[1]) for p in particles]
    assert not any(close(c, PARTICLE, 30) for c in before)
    # the believed pose's dashed outline, its line to the truth and its deviation circle are
    # drawn over the particles near the pose (about half of them in a tight cloud)
    assert sum(close(c, PARTICLE, 30) for c in after) >= 0.4 * len(particles)
