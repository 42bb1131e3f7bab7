"""The match view in Chromium on a real replay: what is drawn where the geometry says, and
play, pause, seek, step, speed and robot selection driven by clicks and keys."""

import math

import pytest
from canvas_probe import close, pixel

from spqr.viewer import ReplayFrames

ORANGE, RED, BLUE = (255, 140, 0), (214, 40, 40), (29, 78, 216)
YELLOW, SKYBLUE, CARPET = (242, 210, 27), (94, 200, 240), (47, 143, 63)
SHOWN = {"goal", "penalty", "return", "half_time", "phase", "ball_out"}


@pytest.fixture(scope="module")
def frames(replay_path):
    return ReplayFrames(replay_path)


@pytest.fixture
def page(open_page, replay_server):
    page = open_page(replay_server.url)
    wait_frame(page, 0)
    return page


def wait_frame(page, index: int) -> None:
    page.wait_for_function(f"document.body.dataset.frame === '{index}'")


def frame_now(page) -> int:
    return int(page.evaluate("document.body.dataset.frame"))


def behind(robot: list, mm: float = 80.0) -> tuple[float, float]:
    """A point on the robot's body behind its centre (off the number written on it)."""
    x, y, theta = robot[:3]
    return x - mm * math.cos(theta), y - mm * math.sin(theta)


def test_the_field_goals_ball_and_robots_are_drawn_where_the_geometry_says(page, frames):
    field = frames.header["field"]
    goal_x = field["length"] / 2 + field["goal_depth"] / 2
    assert close(pixel(page, -goal_x, 0), YELLOW) and close(pixel(page, goal_x, 0), SKYBLUE)
    assert close(pixel(page, -2000, -1000), CARPET)
    first = frames.frame(0)
    assert close(pixel(page, *first["truth"]["ball"][:2]), ORANGE)
    for robot, who in zip(first["truth"]["robots"], frames.header["robots"], strict=True):
        assert close(pixel(page, *behind(robot)), RED if who["team"] == "red" else BLUE), who


def test_clicking_the_timeline_seeks_there_and_draws_that_frame(page, frames):
    box = page.locator("#timeline").bounding_box()
    page.locator("#timeline").click(position={"x": box["width"] * 0.6, "y": box["height"] / 2})
    expected = round(0.6 * (frames.count() - 1))
    page.wait_for_function(f"Math.abs(Number(document.body.dataset.frame) - {expected}) <= 1")
    index = frame_now(page)
    truth = frames.frame(index)
    assert close(pixel(page, *truth["truth"]["ball"][:2]), ORANGE)
    assert page.locator("#phase").text_content() == truth["game"]["phase"]
    assert page.locator("#frame").text_content().startswith(f"frame {index + 1} / {frames.count()}")


def test_play_advances_frames_and_pause_stops_them(page):
    page.locator("#play").click()
    page.wait_for_function("Number(document.body.dataset.frame) > 20")
    page.locator("#play").click()
    assert page.locator("#play").text_content() == "play"
    stopped = frame_now(page)
    page.wait_for_timeout(300)
    assert frame_now(page) == stopped


def test_space_after_clicking_play_pauses_once(page):
    page.locator("#play").click()                # the button now has the focus
    page.wait_for_function("document.body.dataset.playing === 'true'")
    page.keyboard.press(" ")
    page.wait_for_function("document.body.dataset.playing === 'false'")
    page.wait_for_timeout(200)                   # a second toggle by the button would show now
    assert page.evaluate("document.body.dataset.playing") == "false"


def test_speed_changes_by_keys_and_playing_follows_it(page):
    page.keyboard.press("+")
    page.keyboard.press("+")
    assert page.locator("#speed").input_value() == "4"
    page.keyboard.press("-")
    assert page.locator("#speed").input_value() == "2"
    page.keyboard.press(" ")
    page.wait_for_function("Number(document.body.dataset.frame) > 30")
    page.keyboard.press(" ")
    assert page.evaluate("document.body.dataset.playing") == "false"


def test_frame_steps_by_buttons_and_keys(page, frames):
    page.locator("#step").click()
    wait_frame(page, 1)
    page.keyboard.press("Shift+ArrowRight")
    wait_frame(page, 31)
    page.keyboard.press("ArrowLeft")
    wait_frame(page, 30)
    page.locator("#back").click()
    wait_frame(page, 29)
    page.keyboard.press("End")
    wait_frame(page, frames.count() - 1)
    page.keyboard.press("Home")
    wait_frame(page, 0)


def test_clicking_a_robot_selects_it_and_shows_its_belief_and_field_of_view(page, frames):
    first = frames.frame(0)
    robot = first["truth"]["robots"][1]
    heading = robot[2] + robot[4][1]           # body heading plus head pan
    ahead = robot[0] + 900 * math.cos(heading), robot[1] + 900 * math.sin(heading)
    before = pixel(page, *ahead)
    u, v = page.evaluate("([x, y]) => viewer.toPixel(x, y)", robot[:2])
    page.locator("#field").click(position={"x": u, "y": v})
    page.wait_for_function("document.body.dataset.selected === '1'")
    assert "selected" in page.locator(".robot[data-index='1']").get_attribute("class")
    after = pixel(page, *ahead)
    assert sum(after) > sum(before) + 30          # the field of view lightens the carpet
    believed = first["robots"][1]["pose"]
    row = page.locator("#robot-info tr[data-key='believed pose'] td").nth(1).text_content()
    assert row.startswith(f"({believed[0]}, {believed[1]})")
    page.keyboard.press("5")
    page.wait_for_function("document.body.dataset.selected === '4'")
    assert page.locator("#robot-info tr[data-key='robot'] td").nth(1).text_content() == "blue 1"
    page.keyboard.press("Escape")
    page.wait_for_function("document.body.dataset.selected === ''")


def test_events_are_listed_marked_and_clicking_one_seeks_to_it(page, frames):
    shown = [e for e in frames.events if e["kind"] in SHOWN]
    assert page.locator("#events li").count() == len(shown)
    playing = next(e for e in shown if e["kind"] == "phase" and e["detail"] == "playing")
    page.locator(f"#events li[data-frame='{playing['frame']}']").first.click()
    wait_frame(page, playing["frame"])
    assert page.locator("#phase").text_content() == "playing"
    page.keyboard.press("Home")
    wait_frame(page, 0)
    page.keyboard.press("n")                     # the next event is the first one shown
    wait_frame(page, next(e["frame"] for e in shown if e["kind"] != "ball_out"))


def test_the_header_shows_score_and_clock_of_the_frame(page, frames):
    last = frames.count() - 1
    page.keyboard.press("End")
    wait_frame(page, last)
    game = frames.frame(last)["game"]
    score = " : ".join(f"{t['color']} {t['score']}" for t in game["teams"])
    assert page.locator("#score").text_content() == score
    assert page.locator("#clock").text_content().startswith("1st half")


def test_a_goal_is_marked_on_the_timeline_and_changes_the_score(page, frames):
    goal = next(e for e in frames.events if e["kind"] == "goal")
    u = page.evaluate(f"viewer.timelineX({goal['frame']})")
    color = page.evaluate("""(u) => Array.from(document.getElementById('timeline').getContext('2d')
        .getImageData(Math.floor(u), 4, 1, 1).data.slice(0, 3))""", u)
    assert close(color, (255, 209, 102))            # the goal mark's colour, above the track
    assert page.locator("#events li.goal").count() == sum(e["kind"] == "goal" for e in frames.events)
    page.locator("#events li.goal").first.click()
    wait_frame(page, goal["frame"])
    teams = frames.frame(goal["frame"])["game"]["teams"]
    assert sum(t["score"] for t in teams) == 1
    assert page.locator("#score").text_content() == " : ".join(f"{t['color']} {t['score']}" for t in teams)


def test_a_penalized_robot_is_drawn_grey_off_the_field(page, frames):
    penalty = next(e for e in frames.events if e["kind"] == "penalty")
    index = penalty["frame"] + 5
    page.evaluate(f"viewer.seek({index})")
    wait_frame(page, index)
    slot = next(i for i, r in enumerate(frames.header["robots"])
                if (r["team"], r["number"]) == (penalty["team"], penalty["player"]))
    robot = frames.frame(index)["truth"]["robots"][slot]
    assert robot[3] == "penalized" and abs(robot[1]) > frames.header["field"]["carpet_width"] / 2
    assert close(pixel(page, *behind(robot)), (138, 138, 138))


def test_the_ball_leaves_a_trail_of_its_last_two_seconds(page, frames):
    index, past = trail_point(frames)
    page.evaluate(f"viewer.seek({index})")
    wait_frame(page, index)
    page.wait_for_function(f"viewer.trailLength() === {min(index, 60) + 1}")
    page.evaluate("viewer.redraw()")
    r, g, b = pixel(page, *past)
    assert r > g and r - b > 100      # orange over the carpet (green) or a line (white)


def trail_point(frames) -> tuple[int, tuple[float, float]]:
    """A frame whose ball was elsewhere 20 frames before, at a spot no robot covers now."""
    for index in range(600, frames.count(), 10):
        now = frames.frame(index)["truth"]
        past = frames.frame(index - 20)["truth"]["ball"][:2]
        clear = all(math.dist(past, r[:2]) > 300 for r in now["robots"])
        if clear and math.dist(past, now["ball"][:2]) > 250:
            return index, tuple(past)
    raise AssertionError("no moving ball in the replay")
