"""The lighting benchmark compares segmenters on the same seeds: two benchmark processes append
their runs interleaved, so a segmenter's runs must be matched by seed, not by file order."""

from benchmarks.lighting_challenge import figures


def run(seed: int, segmenter: str, goals: int, schedule: str = "dimming") -> dict:
    return {"seed": seed, "schedule": schedule, "segmenter": segmenter, "goals": goals}


def test_only_seeds_every_segmenter_played_count_and_they_pair_by_seed() -> None:
    rows = [run(7, "dynamic", 3), run(9, "dynamic", 1), run(9, "color_table", 0),
            run(9, "oracle", 2), run(7, "oracle", 4), run(8, "color_table", 5)]
    _, table = figures(rows, ["dimming", "constant"])
    assert list(table) == ["dimming"]  # no run of "constant" at all
    row = table["dimming"]
    assert row["seeds"] == 1 and row["seed_list"] == [9]
    assert row["goals"] == {"dynamic": [1], "color_table": [0], "oracle": [2]}
    assert row["mean_goals"]["oracle"] == 2.0
