"""The plan-driven team in real matches (`spqr_pass`: the `spqr` team with the two-robot pass):
it plays (walks, kicks), writes a plan log per robot that the debugger reads against the
package's plans, puts its active plan and its team messages into the replay, and plays both
sides of the pass."""

import math

import pytest

from spqr.deliberation.pnp import load, read_log
from spqr.deliberation.pnp.multirobot import split
from spqr.deliberation.soccer.actions import Kick
from spqr.deliberation.soccer.conditions import kickable
from spqr.deliberation.soccer.library import PLANS_DIR
from spqr.deliberation.soccer.module import PLAY_LIMIT
from spqr.deliberation.soccer.world import SoccerWorld
from spqr.experiments.match import Match, MatchConfig
from spqr.field import Pose2D
from spqr.replay import read_replay
from spqr.representations.coordination import Role
from spqr.representations.modeling import BallModel
from spqr.representations.motion import MotionInfo, MotionType
from spqr.skills.kick import kick_line
from spqr.viewer.plan import plan_debug


@pytest.fixture(scope="module")
def played(tmp_path_factory):
    folder = tmp_path_factory.mktemp("spqr-team")
    out, logs = folder / "match.jsonl.gz", folder / "plans"
    match = Match(MatchConfig(seed=3, half_duration=90.0, halves=1,
                              teams=("spqr_pass", "baseline"), out=out, plan_logs=logs))
    result = match.run()
    return result, read_replay(out), logs


def test_the_plan_team_walks_and_kicks(played):
    result, _, _ = played
    red = [r for r in result.stats.rows() if r["robot"].startswith("red")]
    # honest simulator, measured oracle, 90 s spqr_pass v baseline, main at 21905ad: red
    # touched the ball 10 / 8 / 8 / 8 / 10 times (a kick is a touch too) and kicked 6 / 5 /
    # 6 / 0 / 6 times on seeds 3-7 (seed 3 is this match; seed 6 would fail the kick bound:
    # one trajectory, the play varies a lot from seed to seed, docs/plans.md); earlier the
    # field players walked 15.4-15.8 m and the keeper 3.7 m on seed 3.
    assert sum(r["touches"] for r in red) >= 7 and sum(r["kicks"] for r in red) >= 1
    assert red[0]["distance_m"] > 1.8 and all(r["distance_m"] > 7.5 for r in red[1:])


def test_every_red_robot_logs_its_plans_and_the_debugger_reads_them(played):
    _, _, logs = played
    names = sorted(p.name for p in logs.glob("*.pnp.jsonl"))
    assert names == [f"red{n}.pnp.jsonl" for n in (1, 2, 3, 4)]    # the baseline plays no plan
    for log in logs.glob("*.pnp.jsonl"):
        records = read_log(log)
        assert sum(r["type"] == "tick" for r in records) > 500
        shown = plan_debug(log, sorted(PLANS_DIR.glob("*.pnml")))
        assert shown["plans"] and not shown["without_pnml"]
    keeper = {r["plan"] for r in read_log(logs / "red1.pnp.jsonl") if r["type"] == "header"}
    assert keeper == {"goalkeeper"}


def test_the_library_chooses_the_pass_and_both_robots_play_their_sides(played):
    _, _, logs = played
    sides = {}
    for log in logs.glob("*.pnp.jsonl"):
        for r in read_log(log):
            if r["type"] == "header" and r["plan"].startswith("pass@"):
                sides.setdefault(r["plan"], []).append((r["time"], log.name))
    assert set(sides) == {"pass@striker", "pass@supporter"}, sides
    # every supporter side joined a striker's side that was still running: a robot joins
    # when it is supporter and hears the striker's FIRE, which can be seconds after the
    # striker started (seed 3: 3.7 s)
    for time, robot in sides["pass@supporter"]:
        started = [t for t, r in sides["pass@striker"] if r != robot and t <= time]
        assert started and time - max(started) < PLAY_LIMIT


def test_the_replay_holds_each_plan_robots_marking_and_team_messages(played):
    _, replay, _ = played
    labels = {}
    for name in ("goalkeeper", "striker", "supporter"):
        net = load(PLANS_DIR / f"{name}.pnml")
        labels[name] = {p.label or p.id for p in net.places.values()}
    for replica in split(load(PLANS_DIR / "pass.pnml")).values():   # the pass play's sides
        labels[replica.name] = {p.label or p.id for p in replica.places.values()}
    # robots think before the referee moves the game on: skip each first frame of PLAYING
    playing = [f for f, before in zip(replay.frames[1:], replay.frames, strict=False)
               if f["game"]["phase"] == before["game"]["phase"] == "playing"]
    red = [i for i, r in enumerate(replay.header["robots"]) if r["team"] == "red"]
    heard = 0
    for frame in playing[::30]:
        for i in red:
            view = frame["robots"][i]
            if view["penalized"]:
                assert "plan" not in view
                continue
            plan = view["plan"]
            assert plan["marking"] and set(plan["marking"]) <= labels[plan["name"]]
            heard += len(view.get("messages", {}).get("heard", []))
            for m in view.get("messages", {}).get("heard", []):
                assert m["player"] != replay.header["robots"][i]["number"] and m["age"] >= 0
        for view in (frame["robots"][i] for i, r in enumerate(replay.header["robots"])
                     if r["team"] == "blue"):
            assert "plan" not in view and "messages" not in view
    assert heard > 0


def world_with_ball(ahead: float, beside: float) -> SoccerWorld:
    """A striker at the centre facing the opponent goal, the ball seen just now."""
    w = SoccerWorld()
    w.new_frame(Pose2D(0.0, 0.0, 0.0), BallModel(ahead, beside, 0.0, 0.0, 0.0), MotionInfo(),
                0.0, Role.STRIKER)
    return w


def test_kickable_only_inside_the_kick_window_and_lined_up():
    p = SoccerWorld().params
    line = kick_line(1.0, p, near_goal=False)  # the left paw's
    middle = (line.x_min + line.x_max) / 2
    assert kickable(world_with_ball(middle, line.y))
    assert not kickable(world_with_ball(line.x_max + 20.0, line.y))
    assert not kickable(world_with_ball(middle, line.y + line.lateral + 10.0))
    turned = world_with_ball(middle, line.y)
    turned.pose = Pose2D(0.0, 0.0, p.kick_alignment + 0.1)
    lx, ly = turned.ball_local()
    assert not kickable(turned) or math.hypot(lx, ly) > line.x_max


def test_a_kick_is_asked_once_and_lasts_while_the_motion_runs():
    w = world_with_ball(150.0, 0.0)
    kick = Kick(w)
    kick.start()
    kick.step()
    assert w.legs.motion is MotionType.KICK and w.legs_busy
    for busy in (True, True):
        w.new_frame(w.pose, w.ball, MotionInfo(busy=busy), 0.1, Role.STRIKER)
        kick.step()
        assert w.legs.motion is MotionType.STAND and not kick.finished
    w.new_frame(w.pose, w.ball, MotionInfo(busy=False), 0.2, Role.STRIKER)
    kick.step()
    assert kick.finished
    kick.end()
    assert not w.legs_busy


def test_the_summary_counts_localization_error_roles_and_plans_for_the_plan_team(played):
    result, _, _ = played
    rows = {r["robot"]: r for r in result.stats.rows()}
    for n in (1, 2, 3, 4):
        red, blue = rows[f"red {n}"], rows[f"blue {n}"]
        # mean error measured 11-185 mm (seed 4: 25-200 mm), before the measured oracle 359-549
        assert 0 < red["loc_error_mm"] < 400 and red["plans"] >= 1 and red["role"]
        assert blue["loc_error_mm"] is None and blue["plans"] == 0 and blue["role"] == ""
    role, share = rows["red 1"]["role"].split()
    # the keeper is fixed; over the default (bursty) radio red 1 is 100 % goalkeeper (seeds 3
    # and 4). It held no role while its pose was not valid: at b8dacde..fba6fa4 the hand-set
    # oracle counted the sway twice, the keeper's pose blinked invalid for 1-3 frames (1.3 %
    # of them), each blink cost the 0.4 s consensus delay without a role: 93 % at 3a0bc7a
    assert role == "goalkeeper" and int(share.rstrip("%")) >= 95


def test_a_ball_lost_but_reported_by_a_teammate_is_walked_to_by_the_striker_and_looked_at():
    from spqr.deliberation.soccer.actions import TrackBall, TurnSearch
    from spqr.representations.coordination import TeamBall

    w = SoccerWorld()
    w.number = 2
    lost = BallModel(0.0, 0.0, 0.0, 0.0, 10.0)
    reported = TeamBall(1500.0, 1000.0, 0.5, player=3)
    w.new_frame(Pose2D(0.0, 0.0, 0.0), lost, MotionInfo(), 1.0, Role.STRIKER, reported)
    assert w.teammates_ball() is reported
    search, head = TurnSearch(w), TrackBall(w)
    search.start()
    search.step()
    head.step()
    assert w.legs.motion is MotionType.WALK and w.legs.vx > 0 and w.legs.omega > 0  # ahead left
    assert w.head[1] > 0.3                                     # head panned left, towards it
    w.new_frame(Pose2D(0.0, 0.0, 0.0), lost, MotionInfo(), 1.0, Role.DEFENDER, reported)
    search.step()
    assert w.legs.vx == 0.0 and w.legs.omega > 0               # the others only turn to it
    own = TeamBall(1500.0, 1000.0, 0.5, player=2)               # its own old sighting
    w.new_frame(Pose2D(0.0, 0.0, 0.0), lost, MotionInfo(), 1.0, Role.STRIKER, own)
    assert w.teammates_ball() is None


def test_a_ball_lost_at_the_feet_or_reported_there_makes_the_search_step_back():
    from spqr.deliberation.soccer.actions import TurnSearch
    from spqr.representations.coordination import TeamBall

    w = SoccerWorld()
    w.number = 2
    at_feet = BallModel(120.0, 0.0, 0.0, 0.0, 5.0)          # lost under the chin
    w.new_frame(Pose2D(0.0, 0.0, 0.0), at_feet, MotionInfo(), 1.0, Role.STRIKER)
    search = TurnSearch(w)
    search.start()
    search.step()
    assert w.legs.motion is MotionType.WALK and w.legs.vx < 0
    lost = BallModel(0.0, 0.0, 0.0, 0.0, 10.0)
    w.new_frame(Pose2D(0.0, 0.0, 0.0), lost, MotionInfo(), 1.0, Role.STRIKER,
                TeamBall(130.0, 20.0, 0.3, player=3))      # a teammate sees it at our feet
    search.step()
    assert w.legs.vx < 0


def test_the_keeper_walks_in_the_configured_gait_on_the_same_path():
    from spqr.deliberation.soccer.actions import ClearBall, GuardGoal
    from spqr.skills import SkillParams

    def keeper_requests(gait: str) -> list:
        w = SoccerWorld(SkillParams(keeper_gait=gait))
        w.number = 1
        requests = []
        for action, ball in ((ClearBall, BallModel(-2200.0, 400.0, age=0.0)),
                             (GuardGoal, BallModel(0.0, 500.0, age=0.0))):
            w.new_frame(Pose2D(-2550.0, 0.0, 0.0), ball, MotionInfo(), 1.0, Role.GOALKEEPER)
            step = action(w)
            step.start()
            step.step()
            requests.append(w.legs)
        return requests

    seed_pose, normal = keeper_requests("goalkeeper"), keeper_requests("normal")
    assert [r.gait for r in seed_pose] == ["goalkeeper"] * 2
    assert [r.gait for r in normal] == ["normal"] * 2
    assert [(r.vx, r.vy, r.omega) for r in seed_pose] == [(r.vx, r.vy, r.omega) for r in normal]
    assert all(r.motion is MotionType.WALK and (r.vx, r.vy) != (0.0, 0.0) for r in normal)
