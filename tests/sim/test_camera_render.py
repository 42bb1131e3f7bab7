"""The camera renderer: objects appear where projection puts them, with the right labels."""

import math

import numpy as np
import pytest

from spqr.field import FIELD, ROBOT, Color, Pose2D
from spqr.field.camera import (
    CameraIntrinsics,
    camera_pose,
    global_to_pixel,
    pixel_to_ground,
)
from spqr.representations.camera import COLOR_CODE
from spqr.sim import state as S
from spqr.sim.camera import CameraRenderer, noise_frame
from spqr.sim.lighting import Lighting
from spqr.sim.render_reference import render_reference
from spqr.sim.render_scene import OBJ_BALL, OBJ_BEACON, OBJ_GOAL, OBJ_LINE, OBJ_ROBOT, robot_boxes

INTR = CameraIntrinsics.of(ROBOT)
NO_ROBOTS = np.zeros((0, 3))


@pytest.fixture(scope="module")
def renderer() -> CameraRenderer:
    return CameraRenderer(Lighting())


def look(renderer, body, head, others=NO_ROBOTS, teams=(), ball=(9000.0, 9000.0), time=0.0):
    """Render from the robot at `body` (observer index 0) with `others` on the field."""
    bodies = np.vstack([np.asarray(body, float), np.asarray(others, float).reshape(-1, 3)])
    heads = np.zeros((len(bodies), 3))
    heads[0] = head
    img, truth = renderer.render(bodies, np.array([0, *teams]), heads, ball, 0, time)
    return img, truth, camera_pose(Pose2D(*body), head)


def pixel_of(point, cam):
    u, v, front = global_to_pixel(np.asarray(point, float), cam, INTR)
    assert front and 0 <= u < 208 and 0 <= v < 160, "the test point must be in view"
    return int(v), int(u)


def test_image_and_truth_have_the_ers7_layout(renderer):
    img, truth, _ = look(renderer, (0.0, 0.0, 0.0), (-0.3, 0.0, 0.0))
    assert img.yuv.shape == (160, 208, 3) and img.yuv.dtype == np.uint8
    assert truth.labels.shape == (160, 208) and truth.objects.shape == (160, 208)
    assert truth.fraction(Color.GREEN) > 0.5


def test_ball_appears_where_projection_puts_it(renderer):
    ball = (600.0, 150.0)
    img, truth, cam = look(renderer, (0.0, 0.0, 0.0), (-0.1, 0.2, 0.0), ball=ball)
    j, i = pixel_of((*ball, FIELD.ball_radius), cam)
    assert truth.labels[j, i] == COLOR_CODE[Color.ORANGE]
    assert truth.objects[j, i] == OBJ_BALL
    mask = truth.objects == OBJ_BALL
    vs, us = np.nonzero(mask)
    assert abs(us.mean() + 0.5 - i) < 1.5 and abs(vs.mean() + 0.5 - j) < 1.5
    distance = np.linalg.norm(np.array([*ball, FIELD.ball_radius]) - cam[:3, 3])
    radius_px = INTR.fu * FIELD.ball_radius / distance
    assert mask.sum() == pytest.approx(math.pi * radius_px ** 2, rel=0.15)
    assert np.all(truth.labels[mask] == COLOR_CODE[Color.ORANGE])


def test_ball_is_orange_in_the_image_and_shaded(renderer):
    img, truth, _ = look(renderer, (0.0, 0.0, 0.0), (-0.1, 0.0, 0.0), ball=(500.0, 0.0))
    yuv = img.yuv[truth.objects == OBJ_BALL].astype(int)
    assert np.median(yuv[:, 2]) > 170  # V well above grey: red-orange
    assert np.median(yuv[:, 1]) < 110  # U below grey: little blue
    assert yuv[:, 0].max() - yuv[:, 0].min() > 30  # shaded sphere, not a flat disc


@pytest.mark.parametrize("k", range(4))
def test_beacon_bands_appear_where_projection_puts_them(renderer, k):
    beacon = FIELD.beacons[k]
    body = (beacon.x * 0.2, beacon.y * 0.4, math.atan2(beacon.y * 0.6, beacon.x * 0.8))
    img, truth, cam = look(renderer, body, (0.0, 0.0, 0.15))
    # the beacon's near side, where the line of sight meets it, at each band's middle height
    toward = np.array([body[0] - beacon.x, body[1] - beacon.y])
    near = np.array([beacon.x, beacon.y]) + beacon.radius * 0.5 * toward / np.linalg.norm(toward)
    for z, color in ((100.0, Color.WHITE), (250.0, beacon.bottom), (350.0, beacon.top)):
        j, i = pixel_of((*near, z), cam)
        assert truth.labels[j, i] == COLOR_CODE[color], (z, color)
        assert truth.objects[j, i] == OBJ_BEACON + k


@pytest.mark.parametrize("color", [Color.YELLOW, Color.SKYBLUE])
def test_goal_appears_where_projection_puts_it(renderer, color):
    goal = FIELD.goals[color]
    body = (goal.line_x - goal.sign * 1500.0, 200.0, 0.0 if goal.sign > 0 else math.pi)
    img, truth, cam = look(renderer, body, (0.0, 0.0, 0.1))
    back = goal.line_x + goal.sign * goal.depth
    for point in ((back, 0.0, 150.0), (goal.line_x, goal.posts[0][1], 200.0)):
        j, i = pixel_of(point, cam)
        assert truth.labels[j, i] == COLOR_CODE[color]
        assert truth.objects[j, i] == OBJ_GOAL[color]


@pytest.mark.parametrize("team, color", [(0, Color.RED), (1, Color.BLUE)])
def test_robots_wear_their_team_colour(renderer, team, color):
    other = (700.0, 0.0, math.pi / 2)  # side on, jersey facing the observer
    img, truth, cam = look(renderer, (0.0, 0.0, 0.0), (0.0, 0.0, 0.1), others=[other],
                           teams=[team])
    j, i = pixel_of((700.0, -67.2, 130.0), cam)  # the jersey's middle, on the near side
    assert truth.labels[j, i] == COLOR_CODE[color]
    assert truth.objects[j, i] == OBJ_ROBOT + 1
    assert truth.fraction(color) > 0.005


def test_the_observer_does_not_see_itself(renderer):
    img, truth, _ = look(renderer, (0.0, 0.0, 0.0), (-1.2, 0.0, -0.2))
    assert not np.any(truth.objects == OBJ_ROBOT)


def test_labels_agree_with_the_ground_geometry(renderer):
    body, head = (-1700.0, -600.0, 0.5), (-0.5, 0.3, 0.0)
    img, truth, cam = look(renderer, body, head)
    u, v = INTR.pixel_centers()
    ground, hits = pixel_to_ground(u, v, cam, INTR)
    on_carpet = hits & (np.abs(ground[..., 0]) < 2950) & (np.abs(ground[..., 1]) < 1950)
    green = truth.labels == COLOR_CODE[Color.GREEN]
    white = truth.objects == OBJ_LINE
    assert np.all(green <= on_carpet)  # no green off the carpet
    dist = np.array([[FIELD.nearest_line(x, y)[1] for x, y in row] for row in ground[::4, ::4]])
    assert np.all(dist[white[::4, ::4]] < 60.0)  # white ground pixels lie on a line
    assert np.all(dist[green[::4, ::4]] > 12.0)  # green ones off the lines


def test_far_lines_stay_continuous(renderer):
    # the halfway line 1.5 m ahead is thinner than a pixel row: it must still cross the image
    img, truth, cam = look(renderer, (-1500.0, 0.0, 0.0), (0.0, 0.0, -0.05))
    columns = (truth.objects == OBJ_LINE).any(axis=0)
    assert columns.mean() > 0.95


def test_same_seed_same_image_other_seed_other_noise_same_labels():
    scene = dict(body=(0.0, 0.0, 0.3), head=(-0.3, 0.0, 0.0), ball=(500.0, 100.0))
    a = look(CameraRenderer(Lighting(seed=1)), **scene)
    b = look(CameraRenderer(Lighting(seed=1)), **scene)
    c = look(CameraRenderer(Lighting(seed=2)), **scene)
    assert np.array_equal(a[0].yuv, b[0].yuv)
    assert not np.array_equal(a[0].yuv, c[0].yuv)
    assert np.array_equal(a[1].labels, c[1].labels)
    assert np.abs(a[0].yuv.astype(int) - c[0].yuv).mean() < 4.0  # noise, not a new picture


def test_kernel_draws_exactly_what_the_numpy_reference_draws(renderer):
    rng = np.random.default_rng(5)
    for frame in range(3):
        bodies = np.column_stack([rng.uniform(-2700, 2700, 8), rng.uniform(-1800, 1800, 8),
                                  rng.uniform(-math.pi, math.pi, 8)])
        teams = np.arange(8) // 4
        heads = np.column_stack([rng.uniform(-1.3, 0, 8), rng.uniform(-1.5, 1.5, 8),
                                 rng.uniform(-0.26, 0.78, 8)])
        ball = rng.uniform(-2000, 2000, 2)
        img, truth = renderer.render(bodies, teams, heads, ball, 0, float(frame))
        light, spots = renderer.lighting.light_array(float(frame), noise_frame(frame, 0))
        yuv, labels, objects = render_reference(
            renderer.camera(bodies[0], heads[0])[:3], renderer.au, renderer.bv, renderer.lens,
            renderer.scene, robot_boxes(bodies, teams, 0), ball, light, spots,
            renderer.vignette, renderer.table)
        assert np.array_equal(labels, truth.labels)
        assert np.array_equal(objects, truth.objects)
        assert np.abs(yuv.astype(int) - img.yuv).max() <= 1


def test_world_robots_are_drawn_unless_penalized():
    from spqr.representations.game import TeamColor
    from spqr.sim.world import World

    world = World([(TeamColor.RED, 1), (TeamColor.BLUE, 1)], np.random.default_rng(0))
    world.place_robot(0, 0.0, 0.0, 0.0)
    world.place_robot(1, 600.0, 0.0, math.pi / 2)
    world.place_ball(9000.0, 9000.0)
    world.slots[0].head[:] = (0.0, 0.0, 0.1)
    renderer = CameraRenderer(Lighting())
    truth = renderer.render_world(world, 0, 0.0)[1]
    assert truth.fraction(Color.BLUE) > 0.005 and np.any(truth.objects == OBJ_ROBOT + 1)
    world.set_penalized(1, True)
    assert not np.any(renderer.render_world(world, 0, 0.0)[1].objects == OBJ_ROBOT + 1)
    team = renderer.render_team(world.robots[:, :3], world.robots[:, S.TEAM], np.zeros((2, 3)),
                                world.ball_position, 0.0)
    assert [img.robot for img, _ in team] == [0, 1]


def test_an_observer_not_in_the_rows_is_a_clear_error(renderer):
    from spqr.sim.errors import SimError

    with pytest.raises(SimError, match="robot 5 must be one of the 1 rows"):
        renderer.render(np.zeros((1, 3)), np.zeros(1), np.zeros((1, 3)), (0.0, 0.0), 5, 0.0)


def test_robots_cast_soft_shadows_that_keep_the_carpet_green(renderer):
    other = (600.0, 0.0, math.pi / 2)
    scene = dict(body=(0.0, 0.0, 0.0), head=(-0.1, 0.0, 0.0))
    img, truth, cam = look(renderer, **scene, others=[other], teams=[1])
    bare = look(renderer, **scene)[0]
    near = pixel_of((525.0, 0.0, 0.0), cam)  # at the body's near side, inside the shadow
    far = pixel_of((525.0, -185.0, 0.0), cam)  # outside it
    assert truth.labels[near] == truth.labels[far] == COLOR_CODE[Color.GREEN]
    assert int(img.yuv[near][0]) < int(bare.yuv[near][0]) - 3
    assert img.yuv[far][0] == bare.yuv[far][0]


def test_a_team_drawn_on_two_threads_is_the_team_drawn_one_by_one():
    rng = np.random.default_rng(7)
    bodies = np.column_stack([rng.uniform(-2500, 2500, 8), rng.uniform(-1700, 1700, 8),
                              rng.uniform(-math.pi, math.pi, 8)])
    heads = np.column_stack([rng.uniform(-0.8, 0.0, 8), rng.uniform(-1.2, 1.2, 8),
                             rng.uniform(0.0, 0.5, 8)])
    teams, ball = np.arange(8) // 4, (300.0, -200.0)
    threaded = CameraRenderer(Lighting(seed=3), workers=2)
    for t in (0.0, 1.0 / 30):  # twice: the second frame reuses the threads and buffers
        team = threaded.render_team(bodies, teams, heads, ball, t)
        alone = CameraRenderer(Lighting(seed=3), workers=1)
        for i, (image, truth) in enumerate(team):
            want, want_truth = alone.render(bodies, teams, heads, ball, i, t)
            assert image.robot == i and np.array_equal(image.yuv, want.yuv)
            assert np.array_equal(truth.labels, want_truth.labels)


def test_a_forked_child_draws_its_team_on_threads_of_its_own():
    import multiprocessing

    renderer = CameraRenderer(Lighting(seed=3), workers=2)
    bodies = np.array([[0.0, 0.0, 0.0], [800.0, 0.0, math.pi]])
    heads = np.zeros((2, 3))

    def team() -> list[np.ndarray]:
        return [img.yuv for img, _ in renderer.render_team(bodies, np.arange(2), heads,
                                                           (400.0, 0.0), 0.0)]

    want = team()  # the parent's render thread exists from here on; a forked child has none
    context = multiprocessing.get_context("fork")
    receive, send = context.Pipe(duplex=False)
    child = context.Process(target=lambda: send.send(team()))
    child.start()
    try:
        assert receive.poll(60), "the forked child's render_team did not finish"
        got = receive.recv()
    finally:
        child.kill()
        child.join(10)
    assert all(np.array_equal(a, b) for a, b in zip(want, got, strict=True))
