"""The browser tests never pass silently without a browser: skipped outside CI, failed in CI."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

TEST = Path(__file__).with_name("test_plan_page.py")


def run_without_chromium(ci: bool) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env["SPQR_CHROMIUM"] = "/nonexistent/chromium"
    if ci:
        env["CI"] = "1"
    return subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q", "-rs",
                           "-x", f"{TEST}::test_the_initial_marking_is_shown_with_its_token"],
                          capture_output=True, text=True, env=env, timeout=120)


@pytest.mark.parametrize("ci", [False, True])
def test_a_missing_chromium_skips_outside_ci_and_fails_in_ci(ci):
    result = run_without_chromium(ci)
    if ci:
        assert result.returncode == 1, result.stdout
        assert "CI: Chromium (/nonexistent/chromium) is missing" in result.stdout
    else:
        assert result.returncode == 0, result.stdout
        assert "1 skipped" in result.stdout and "Chromium (/nonexistent/chromium)" in result.stdout
