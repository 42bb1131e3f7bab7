"""Active localization: the head turns to landmarks while the pose is invalid or uncertain
or no landmark was seen for a while, never while a near ball is in play."""

import math

from spqr.field import FIELD, Color
from spqr.representations.modeling import BallModel, RobotPose
from spqr.representations.motion import MotionRequest, MotionType
from spqr.representations.percepts import BeaconPercept, GoalPercept, LandmarkPercept
from spqr.skills import SkillParams
from spqr.skills.head import LandmarkClock, glance, landmark_pan

P = SkillParams()
BALL_PAN = 0.3  # what the plan asked for: look at the ball
LOST = BallModel()  # never seen


def head(pose: RobotPose, time: float, ball: BallModel = LOST,
         blind: float = 0.0) -> tuple[float, float, float]:
    request = MotionRequest(MotionType.WALK, head_tilt=-0.5, head_pan=BALL_PAN, head_nod=0.0)
    out = glance(request, pose, ball, time, P, blind)
    return out.head_tilt, out.head_pan, out.head_nod


def test_a_certain_pose_leaves_the_head_to_the_plan():
    assert head(RobotPose(0.0, 0.0, 0.0, 50.0, True), 0.1) == (-0.5, BALL_PAN, 0.0)


def test_an_uncertain_pose_glances_at_each_landmark_in_front_in_turn():
    pose = RobotPose(0.0, 0.0, 0.0, 300.0, True)  # facing the skyblue goal from the centre
    pans = {round(head(pose, k * P.glance_period + 0.1)[1], 6) for k in range(6)}
    front = [(b.x, b.y) for b in FIELD.beacons if b.x > 0] + [(FIELD.half_length, 0.0)]
    assert pans == {round(landmark_pan(x, y), 6) for x, y in front}
    between = head(pose, P.glance_time + 0.1)  # the rest of the period: the plan's head
    assert between == (-0.5, BALL_PAN, 0.0)


def test_an_invalid_pose_sweeps_the_horizon_most_of_the_time():
    pose = RobotPose(0.0, 0.0, 0.0, 900.0, False)
    times = [k / 30 for k in range(int(30 * P.glance_period) * 4)]
    swept = [t for t in times if head(pose, t)[1] != BALL_PAN]
    assert abs(len(swept) / len(times) - P.lost_share) < 0.05
    assert max(abs(head(pose, t)[1]) for t in swept) > 1.2


def test_a_near_ball_keeps_the_head_on_it_whatever_the_pose():
    near = BallModel(300.0, 0.0, age=0.0)
    for pose in (RobotPose(0.0, 0.0, 0.0, 900.0, False), RobotPose(0.0, 0.0, 0.0, 300.0, True)):
        assert all(head(pose, t, near)[1] == BALL_PAN for t in (0.1, 0.3, 2.6))
    far = BallModel(2000.0, 0.0, age=0.0)
    assert head(RobotPose(0.0, 0.0, 0.0, 300.0, True), 0.1, far)[1] != BALL_PAN
    assert math.isfinite(head(RobotPose(0.0, 0.0, math.pi, 300.0, True), 0.1)[1])


def test_no_landmark_for_a_while_sweeps_even_a_certain_pose():
    pose = RobotPose(0.0, 0.0, 0.0, 50.0, True)  # tight, and maybe metres off
    times = [k / 30 for k in range(int(30 * P.glance_period) * 4)]
    swept = [t for t in times if head(pose, t, blind=P.glance_blind + 0.1)[1] != BALL_PAN]
    assert abs(len(swept) / len(times) - P.lost_share) < 0.05
    assert all(head(pose, t, blind=P.glance_blind - 0.1)[1] == BALL_PAN for t in times)


def test_the_landmark_clock_counts_from_the_last_landmark_in_view():
    clock = LandmarkClock()
    beacon = LandmarkPercept([BeaconPercept("pink-yellow", Color.PINK, Color.YELLOW, 2000.0, 0.1)])
    assert clock.update(LandmarkPercept(), 1.0) == 0.0  # the first frame starts the clock
    assert clock.update(LandmarkPercept(), 3.5) == 2.5
    assert clock.update(beacon, 4.0) == 0.0
    goal = LandmarkPercept(goals=[GoalPercept(Color.YELLOW, 3000.0, 0.0, 0.1, -0.1, True)])
    assert clock.update(goal, 5.0) == 0.0
    assert clock.update(LandmarkPercept(), 9.0) == 4.0
