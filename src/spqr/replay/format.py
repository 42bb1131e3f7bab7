"""The replay format (DESIGN.md §6): gzip JSON Lines, a header line then one line per frame.

Header: {"type": "header", "format": FORMAT_VERSION, "spqr": version, "seed", "config",
"field", "teams"}. Frame: {"type": "frame", "frame", "tick", "time", "game", "truth":
{"robots": [...], "ball": {...}}, "robots": [per-robot view], "events": [...]}. A final
{"type": "summary", ...} line is written when a match ends normally.
"""

FORMAT_VERSION = 1
HEADER, FRAME, SUMMARY = "header", "frame", "summary"
