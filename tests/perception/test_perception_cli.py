"""`spqr perception calibrate | show | eval` on a small rendered dataset."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from spqr.cli import app
from spqr.perception.calibrate import cell_votes, majority
from spqr.perception.color_table import ColorTable
from spqr.sim.camera import CameraRenderer
from spqr.sim.dataset import random_views, render_dataset
from spqr.sim.lighting import load_lighting

runner = CliRunner()


def dataset(path, scenario="constant", frames=3, seed=7):
    render_dataset(CameraRenderer(load_lighting(scenario, seed=seed)),
                   random_views(np.random.default_rng(seed), frames, 6.0), path, {})
    return path


@pytest.fixture(scope="module")
def calibrated(tmp_path_factory):
    """(dataset, table file) of `spqr perception calibrate` on three rendered frames."""
    tmp_path = tmp_path_factory.mktemp("calibrate")
    data = dataset(tmp_path / "d")
    out = runner.invoke(app, ["perception", "calibrate", str(data), "--out", str(tmp_path / "t.npz")])
    assert out.exit_code == 0, out.output
    return data, tmp_path / "t.npz"


def test_calibrate_then_eval_scores_the_table_on_its_frames(calibrated):
    data, table = calibrated
    assert ColorTable.load(table).cells.shape == (128, 128, 128)
    out = runner.invoke(app, ["perception", "eval", str(data), "--segmenter", "color_table",
                              "--table", str(table), "--json"])
    assert out.exit_code == 0, out.output
    result = json.loads(out.output)
    assert result["frames"] == 3 and result["field_accuracy"] > 0.99
    assert result["classes"]["green"]["iou"] > 0.99 and result["objects"]["frames"] == 3


def test_show_writes_the_four_panel_figure(tmp_path):
    data = dataset(tmp_path / "d", frames=2)
    out = runner.invoke(app, ["perception", "show", str(data), "--frame", "1",
                              "--out", str(tmp_path / "f.png")])
    assert out.exit_code == 0, out.output
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"


def test_eval_of_a_folder_without_frames_is_one_clear_line(tmp_path):
    out = runner.invoke(app, ["perception", "eval", str(tmp_path)])
    assert out.exit_code == 2 and "no frame_*.npz" in out.output


def test_eval_scores_a_dataset_rendered_under_a_lighting_config_never_seen(tmp_path):
    config = tmp_path / "gym.toml"  # a warm, dim hall no scenario of the project describes
    config.write_text('[scenario.gym]\nkind = "constant"\nintensity = 450.0\n'
                      'temperature = 3300.0\ngradient_y = 0.2\n')
    out = runner.invoke(app, ["dataset", "render", "--out", str(tmp_path / "gym"), "--frames",
                              "2", "--seed", "7", "--scenario", "gym", "--config", str(config)])
    assert out.exit_code == 0, out.output
    out = runner.invoke(app, ["perception", "eval", str(tmp_path / "gym"), "--segmenter",
                              "dynamic", "--json"])
    assert out.exit_code == 0, out.output
    result = json.loads(out.output)
    assert result["frames"] == 2 and result["field_accuracy"] > 0.95
    assert result["objects"]["frames"] == 2


def test_calibrated_cells_no_pixel_fell_in_take_the_nearest_labelled_cells_class(calibrated):
    data, path = calibrated
    table = ColorTable.load(path)
    cells, codes = majority(*cell_votes([data])[:2])
    labelled = np.column_stack(np.unravel_index(cells, (128,) * 3))
    probes = np.random.default_rng(7).integers(0, 128, (200, 3))
    d2 = ((probes[:, None, :] - labelled[None, :, :]) ** 2).sum(-1)
    nearest = np.sort(d2, axis=1)
    probes = probes[(nearest[:, 0] > 0) & (nearest[:, 0] < nearest[:, 1])]  # unlabelled, no tie
    assert len(probes) > 100
    want = codes[np.argmin(((probes[:, None, :] - labelled[None]) ** 2).sum(-1), axis=1)]
    np.testing.assert_array_equal(table.cells[tuple(probes.T)], want)
