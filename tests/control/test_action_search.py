"""Kick search space: encode/decode keeps a kick, TOML output loads back as the same kick."""

import numpy as np
from typer.testing import CliRunner

from spqr.control.action_search import KickObjective, KickSpace, action_to_toml
from spqr.control.actions import load_actions
from spqr.control.cli import app
from spqr.control.joint import within_limits
from spqr.control.mujoco.trials import KickEffect

FORWARD = load_actions()["kick", "forward"]


def test_decode_of_encode_reproduces_the_kick():
    space = KickSpace(FORWARD)
    back = space.decode(space.encode())
    for a, b in zip(FORWARD.motion.frames, back.motion.frames, strict=True):
        assert a.duration == b.duration or abs(a.duration - b.duration) < 1e-9
        assert np.allclose([a.joints[n] for n in a.joints], [b.joints[n] for n in a.joints])
    assert back.window == FORWARD.window


def test_any_point_of_the_search_space_is_a_kick_within_the_joint_ranges():
    space = KickSpace(FORWARD)
    rng = np.random.default_rng(3)
    for _ in range(20):
        kick = space.decode(rng.random(space.size))
        assert within_limits(np.array(kick.motion.postures(np.zeros(20) + 0.1)))


def test_toml_of_a_kick_loads_back(tmp_path):
    path = tmp_path / "k.toml"
    path.write_text(action_to_toml(FORWARD))
    again = load_actions(path)["kick", "forward"]
    assert again.window == FORWARD.window
    assert len(again.motion.frames) == len(FORWARD.motion.frames)


def test_tilting_past_the_limit_costs_score():
    calm = KickEffect("k", 500, 10, 0, 5, 300, 0.3, 1.0, 0, 20.0, 1.0, 9)
    wild = KickEffect("k", 500, 10, 0, 5, 300, 0.3, 1.0, 0, 45.0, 1.0, 9)
    assert KickObjective().score(calm) > KickObjective().score(wild)


def test_unknown_kick_is_one_line_error_with_exit_2():
    result = CliRunner().invoke(app, ["optimize-kick", "--kick", "scissor"])
    assert result.exit_code == 2 and "scissor" in result.output


def test_block_search_space_round_trips_the_block_posture():
    from spqr.control.action_search import BlockSpace

    block = load_actions()["block", "left"]
    back = BlockSpace(block).decode(BlockSpace(block).encode())
    first, again = block.motion.frames[0].joints, back.motion.frames[0].joints
    assert all(abs(first[n] - again[n]) < 1e-9 for n in first)


def test_block_score_rewards_its_own_side_and_punishes_falls():
    from spqr.control.action_search import BlockObjective
    from spqr.control.mujoco.trials import Coverage

    left, right = Coverage(300, -100, 0.2), Coverage(100, -300, 0.2)
    assert BlockObjective("left").score(left) > BlockObjective("left").score(right)
    assert BlockObjective("left").score(Coverage(300, -100, 0.2, fell=True)) < 0


def test_optimize_block_command_writes_a_block(tmp_path):
    out = tmp_path / "b.toml"
    result = CliRunner().invoke(app, ["optimize-block", "--generations", "1", "--population",
                                      "2", "--out", str(out), "--plot",
                                      str(tmp_path / "c.png")])
    assert result.exit_code == 0, result.output
    assert "[block.left]" in out.read_text()
