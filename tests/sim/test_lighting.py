"""The lighting model: scenarios change brightness and hue as specified, deterministically."""

import dataclasses

import numpy as np
import pytest

from spqr.core.errors import ConfigError
from spqr.field import Color
from spqr.representations.camera import COLOR_CODE
from spqr.sim.camera import CameraRenderer
from spqr.sim.lighting import (
    LIGHTING_CONFIG,
    CameraResponse,
    Illuminant,
    Lighting,
    Scenario,
    Spot,
    blackbody_rgb,
    load_lighting,
    scenario_names,
)
from spqr.sim.render_scene import OBJ_BEACON, OBJ_LINE

BODY, HEAD = np.array([[-600.0, 900.0, 2.19]]), np.array([[0.0, 0.0, 0.1]])
"""A view of the left side line and the yellow-pink beacon (white base, bands)."""


def frame(lighting: Lighting, t: float, body=BODY, head=HEAD):
    img, truth = CameraRenderer(lighting).render(body, np.zeros(1), head, (9e3, 9e3), 0, t)
    return img.yuv.astype(float), truth


def mean_y(lighting: Lighting, t: float, color: Color = Color.GREEN, **kw) -> float:
    yuv, truth = frame(lighting, t, **kw)
    return float(yuv[truth.labels == COLOR_CODE[color], 0].mean())


def test_every_configured_scenario_loads():
    names = scenario_names()
    assert {"constant", "slow_dimming", "sudden_drop", "flicker", "one_side_dark",
            "temperature_shift"} <= set(names)
    for name in names:
        assert load_lighting(name).scenario.name == name


def test_unknown_keys_and_kinds_are_reported_with_the_file(tmp_path):
    bad = tmp_path / "lighting.toml"
    bad.write_text('[scenario.x]\nkind = "constant"\nbrightness = 3.0\n')
    with pytest.raises(ConfigError, match="scenario.x: unknown key 'brightness'"):
        load_lighting("x", bad)
    bad.write_text('[scenario.x]\nkind = "strobe"\n')
    with pytest.raises(ConfigError, match="kind: 'strobe' is not one of"):
        load_lighting("x", bad)
    bad.write_text('[scenario.x]\nkind = "constant"\nspots = [[0.0, 0.0, 0.0, 100.0]]\n')
    with pytest.raises(ConfigError, match="radius > 0"):
        load_lighting("x", bad)
    with pytest.raises(ConfigError, match="no scenario 'nope'"):
        load_lighting("nope", LIGHTING_CONFIG)


def test_brightness_follows_the_illuminance():
    lighting = load_lighting("constant")
    bright = dataclasses.replace(lighting, scenario=dataclasses.replace(
        lighting.scenario, intensity=600.0))
    assert mean_y(bright, 0.0) < mean_y(lighting, 0.0) - 15.0


def test_slow_dimming_darkens_steadily_to_the_end_level():
    lighting = load_lighting("slow_dimming")
    ys = [mean_y(lighting, t) for t in (0.0, 20.0, 40.0, 60.0, 90.0)]
    assert all(a > b for a, b in zip(ys[:4], ys[1:4], strict=False))
    assert ys[4] == pytest.approx(ys[3], abs=1.0)  # holds after the ramp
    assert lighting.scenario.illuminant(60.0).intensity == pytest.approx(300.0)


def test_sudden_drop_falls_at_once_and_recovers():
    lighting = load_lighting("sudden_drop")  # 5 s .. 15 s at 40 %
    before, during, after = (mean_y(lighting, t) for t in (4.9, 5.1, 15.1))
    assert during < before - 30.0
    assert after == pytest.approx(before, abs=1.0)


def test_flicker_is_periodic():
    lighting = load_lighting("flicker")  # 2 Hz
    peak, trough, next_peak = (mean_y(lighting, t) for t in (0.125, 0.375, 0.625))
    assert peak > trough + 15.0
    assert next_peak == pytest.approx(peak, abs=1.5)


def test_one_side_dark_darkens_the_left_half_only():
    dark, even = load_lighting("one_side_dark"), Lighting()
    ill = dark.scenario.illuminant(0.0)
    assert ill.at(0.0, 1800.0) == pytest.approx(300.0, rel=0.02)
    assert ill.at(0.0, -1800.0) == pytest.approx(1000.0, rel=0.02)
    right = dict(body=np.array([[-600.0, -900.0, -2.19]]))
    assert mean_y(dark, 0.0) < mean_y(even, 0.0) - 20.0
    assert mean_y(dark, 0.0, **right) == pytest.approx(mean_y(even, 0.0, **right), abs=2.0)


def test_colour_temperature_shift_turns_white_yellow_red():
    lighting = load_lighting("temperature_shift")  # 5500 K -> 3000 K
    start, end = frame(lighting, 0.0)[0], frame(lighting, 30.0)
    white = end[1].labels == COLOR_CODE[Color.WHITE]
    assert white.sum() > 100
    assert end[0][white, 2].mean() > start[white, 2].mean() + 10.0  # V: redder
    assert end[0][white, 1].mean() < start[white, 1].mean() - 10.0  # U: less blue
    assert np.array_equal(end[1].labels, frame(lighting, 0.0)[1].labels)


def test_white_is_neutral_at_the_white_balance_temperature():
    assert np.allclose(blackbody_rgb(4300.0) / blackbody_rgb(4300.0), 1.0)
    yuv, truth = frame(Lighting(), 0.0)
    base = (truth.objects >= OBJ_BEACON) & (truth.labels == COLOR_CODE[Color.WHITE])
    lines = truth.objects == OBJ_LINE
    for mask in (base, lines):
        assert mask.sum() > 20
        assert abs(yuv[mask, 1].mean() - 128) < 8 and abs(yuv[mask, 2].mean() - 128) < 8


def test_vignetting_darkens_and_tints_the_corners():
    even = Lighting(Scenario(), CameraResponse(noise_y=0.0, noise_uv=0.0))
    look_down = dict(body=np.array([[0.0, 900.0, 0.0]]), head=np.array([[-1.0, 0.0, 0.0]]))
    yuv, truth = frame(even, 0.0, **look_down)
    green = truth.labels == COLOR_CODE[Color.GREEN]
    assert green.all()
    centre, corner = yuv[70:90, 94:114], yuv[:12, :12]
    assert corner[..., 0].mean() < centre[..., 0].mean() - 10.0
    assert corner[..., 1].mean() > centre[..., 1].mean() + 1.0  # bluer corners


def test_spots_add_light_around_them():
    ill = Illuminant(spots=(Spot(1000.0, 0.0, 500.0, 400.0),))
    assert ill.at(1000.0, 0.0) == pytest.approx(1400.0)
    assert ill.at(1000.0, 600.0) == pytest.approx(1000.0)


def test_noise_is_deterministic_per_seed_and_time():
    a, b = frame(Lighting(seed=3), 1.0)[0], frame(Lighting(seed=3), 1.0)[0]
    assert np.array_equal(a, b)
    assert not np.array_equal(a, frame(Lighting(seed=3), 1.1)[0])
    noisy = Lighting(camera=CameraResponse(noise_y=6.0))
    quiet = Lighting(camera=CameraResponse(noise_y=0.0, noise_uv=0.0))
    diff = frame(noisy, 0.0)[0][..., 0] - frame(quiet, 0.0)[0][..., 0]
    assert diff.std() == pytest.approx(6.0, rel=0.15)


def test_motion_blur_smears_along_the_pan():
    sharp = Lighting(camera=CameraResponse(noise_y=0.0, noise_uv=0.0))
    blurred = Lighting(camera=CameraResponse(noise_y=0.0, noise_uv=0.0, exposure=0.02))
    renderer = CameraRenderer(blurred)
    assert renderer.blur((0.0, 3.0, 0.0)) == pytest.approx((0.02 * 3.0 * renderer.intrinsics.fu, 0))
    args = (BODY, np.zeros(1), HEAD, (9e3, 9e3), 0, 0.0)
    a = CameraRenderer(sharp).render(*args)[0].yuv.astype(float)
    b, truth = renderer.render(*args, head_rates=(0.0, 3.0, 0.0))
    step = lambda y: np.abs(np.diff(y[..., 0], axis=1)).max()  # noqa: E731 (sharpest edge)
    assert step(b.yuv.astype(float)) < 0.3 * step(a)  # ~12 px of smear
    assert np.array_equal(truth.labels, CameraRenderer(sharp).render(*args)[1].labels)


def test_kernel_illuminance_is_the_documented_formula():
    from spqr.sim.lighting import E_REF, L_DARK, L_GX, L_GY, L_INTENSITY, L_INV_SOFT, L_NX, L_NY
    from spqr.sim.render_develop import illuminance as kernel_illuminance

    scenario = Scenario(kind="side_dark", intensity=1200.0, gradient_x=0.05, gradient_y=-0.03,
                        dark_side="skyblue", dark_factor=0.5,
                        spots=[[500.0, 300.0, 900.0, 250.0], [-1500.0, 0.0, 600.0, 100.0]])
    light, spots = Lighting(scenario).light_array(0.0, 0)
    ill = scenario.illuminant(0.0)
    rng = np.random.default_rng(4)
    for x, y in rng.uniform([-3000, -2000], [3000, 2000], (200, 2)):
        e = kernel_illuminance(x, y, light[L_INTENSITY], light[L_GX], light[L_GY],
                               light[L_DARK], light[L_NX], light[L_NY], light[L_INV_SOFT], spots)
        assert e * E_REF == pytest.approx(ill.at(x, y), rel=1e-9)
