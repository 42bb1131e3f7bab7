"""Debian's Chromium as the tests and the benchmark drive it through Playwright
(`playwright install` cannot download browsers here; scripts/system-deps installs this one)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

# SPQR_CHROMIUM names another build (e.g. /usr/bin/chromium-browser on Ubuntu)
CHROMIUM = Path(os.environ.get("SPQR_CHROMIUM", "/usr/bin/chromium"))
# headless, no sandbox (containers), and nothing that would reach the network
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def launch(playwright: Any) -> Any:
    """A Chromium browser from a started `sync_playwright()`."""
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
