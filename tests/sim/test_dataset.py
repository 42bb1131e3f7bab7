"""`spqr dataset render|show`: frames on disk with their truth, reproducible from the seed."""

import json

import cv2
import numpy as np
from typer.testing import CliRunner

from spqr.replay.writer import ReplayWriter
from spqr.sim.dataset import load_frame
from spqr.sim.dataset_cli import app


def run(*args: str):
    result = CliRunner().invoke(app, list(args))
    assert result.exit_code == 0, result.output
    return result


def test_render_writes_png_and_npz_with_labels(tmp_path):
    run("render", "--out", str(tmp_path), "--frames", "3", "--scenario", "slow_dimming")
    meta = json.loads((tmp_path / "dataset.json").read_text())
    assert meta["frames"] == 3 and meta["scenario"] == "slow_dimming"
    assert abs(sum(meta["label_share"].values()) - 1.0) < 1e-3
    for k in range(3):
        image, truth, camera = load_frame(tmp_path / f"frame_{k:05d}.npz")
        assert image.yuv.shape == (160, 208, 3) and truth.labels.shape == (160, 208)
        assert camera.shape == (4, 4)
        png = cv2.imread(str(tmp_path / f"frame_{k:05d}.png"))
        assert png.shape == (160, 208, 3)
    assert load_frame(tmp_path / "frame_00002.npz")[0].time == 40.0  # k * 60 s / 3


def test_same_seed_same_dataset(tmp_path):
    for name in ("a", "b"):
        run("render", "--out", str(tmp_path / name), "--frames", "2", "--seed", "7")
    for k in range(2):
        a = np.load(tmp_path / "a" / f"frame_{k:05d}.npz")
        b = np.load(tmp_path / "b" / f"frame_{k:05d}.npz")
        assert np.array_equal(a["yuv"], b["yuv"]) and np.array_equal(a["labels"], b["labels"])


def test_show_writes_image_and_labels_side_by_side(tmp_path):
    run("render", "--out", str(tmp_path), "--frames", "1")
    out = tmp_path / "pair.png"
    run("show", str(tmp_path / "frame_00000.npz"), "--out", str(out), "--scale", "1")
    assert cv2.imread(str(out)).shape == (160, 2 * 208 + 4, 3)


def test_views_can_come_from_a_match_replay(tmp_path):
    replay = tmp_path / "m.jsonl.gz"
    robots = [{"team": "red", "number": 1}, {"team": "blue", "number": 1}]
    with ReplayWriter(replay, {"seed": 1, "robots": robots}) as writer:
        for t in range(3):
            writer.frame({"frame": t, "time": t / 30, "truth": {
                "robots": [[-500.0, 0.0, 0.0, "walking", [-0.2, 0.0, 0.1]],
                           [500.0, 0.0, 3.1, "standing", [-0.2, 0.0, 0.1]]],
                "ball": [0.0, 0.0, 0.0, 0.0]}})
        writer.summary({"score": {}})
    run("render", "--out", str(tmp_path / "ds"), "--frames", "2", "--replay", str(replay))
    meta = json.loads((tmp_path / "ds" / "dataset.json").read_text())
    assert meta["frames"] == 2 and meta["source"] == str(replay)
    assert meta["label_share"]["orange"] > 0.0  # the ball at the centre spot is in view


def test_a_missing_scenario_is_a_one_line_error(tmp_path):
    result = CliRunner().invoke(app, ["render", "--out", str(tmp_path), "--scenario", "disco"])
    assert result.exit_code == 2
    assert "no scenario 'disco'" in result.output


def test_scenarios_sheet_shows_each_scenario_at_each_time(tmp_path):
    config = tmp_path / "lighting.toml"
    config.write_text('[scenario.a]\nkind = "constant"\n[scenario.b]\nkind = "flicker"\n')
    out = tmp_path / "sheet.png"
    run("scenarios", "--out", str(out), "--config", str(config), "--times", "0,0.25")
    assert cv2.imread(str(out)).shape == (2 * 160, 3 * 208, 3)  # 4 tiles, 3 a row
