"""`spqr plan show --out plan.svg` lays the net out with Graphviz (installed by make test)."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from spqr.deliberation.pnp import load

DATA = Path(__file__).parents[1] / "data" / "pnp"

if shutil.which("dot") is None:
    if os.environ.get("CI"):
        pytest.fail("Graphviz `dot` is missing: scripts/system-deps should have installed it",
                    pytrace=False)
    pytest.skip("Graphviz not installed (make test installs it)", allow_module_level=True)


def test_show_writes_an_svg_with_every_place_and_transition(tmp_path):
    out = tmp_path / "fork.svg"
    run = subprocess.run([sys.executable, "-m", "spqr.cli", "plan", "show",
                          str(DATA / "fork_join.pnml"), "--out", str(out)],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    svg = out.read_text()
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg
    net = load(DATA / "fork_join.pnml")
    assert svg.count('class="node"') == len(net.places) + len(net.transitions)
