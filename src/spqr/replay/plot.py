"""A picture of a stretch of a replay: the field, every robot's path and the ball's trail."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

from spqr.field import FIELD, Color, Field  # noqa: E402
from spqr.replay.reader import Replay  # noqa: E402

TEAM_COLORS = {"red": "#d62728", "blue": "#1f4fd6"}
GOAL_COLORS = {Color.YELLOW: "#f2d100", Color.SKYBLUE: "#6ec6f0"}


def draw_field(ax: plt.Axes, field: Field = FIELD) -> None:
    """Carpet, lines, goals and beacons to scale (mm)."""
    c = field.carpet
    ax.add_patch(Rectangle((c.x_min, c.y_min), c.x_max - c.x_min, c.y_max - c.y_min,
                           color="#2e8b3a", zorder=0))
    for line in field.lines:
        s = line.segment
        ax.plot([s.x1, s.x2], [s.y1, s.y2], color="white", lw=1.2, zorder=1)
    ax.add_patch(Circle((0, 0), field.center_circle_radius, fill=False, color="white", lw=1.2))
    for color, goal in field.goals.items():
        box = goal.interior
        ax.add_patch(Rectangle((box.x_min, box.y_min), box.x_max - box.x_min,
                               box.y_max - box.y_min, color=GOAL_COLORS[color], zorder=1))
    for beacon in field.beacons:
        for offset, band in ((-1, beacon.bottom), (1, beacon.top)):
            fill = GOAL_COLORS.get(band, "#ff69b4")
            ax.add_patch(Circle((beacon.x + offset * 12, beacon.y), beacon.radius * 0.8,
                                color=fill, zorder=2))


def plot_replay(replay: Replay, out: Path, start: float = 0.0, seconds: float = 60.0) -> Path:
    """Paths of every robot and the ball between `start` and `start + seconds` (s)."""
    frames = [f for f in replay.frames if start <= f["time"] < start + seconds]
    if not frames:
        raise ValueError(f"no frames between {start} s and {start + seconds} s")
    fig, ax = plt.subplots(figsize=(9, 6.2), dpi=100)
    draw_field(ax)
    robots = replay.header["robots"]
    for i, robot in enumerate(robots):
        xs = [f["truth"]["robots"][i][0] for f in frames if f["truth"]["robots"][i][3] != "penalized"]
        ys = [f["truth"]["robots"][i][1] for f in frames if f["truth"]["robots"][i][3] != "penalized"]
        if xs:
            ax.plot(xs, ys, color=TEAM_COLORS[robot["team"]], lw=1.0, alpha=0.8, zorder=3)
            ax.annotate(str(robot["number"]), (xs[-1], ys[-1]), color="white", zorder=5,
                        ha="center", va="center", fontsize=8,
                        bbox={"boxstyle": "circle", "fc": TEAM_COLORS[robot["team"]]})
    ax.plot([f["truth"]["ball"][0] for f in frames], [f["truth"]["ball"][1] for f in frames],
            color="#ff8c00", lw=1.6, zorder=4)
    last = frames[-1]
    score = "  ".join(f"{t['color']} {t['score']}" for t in last["game"]["teams"])
    ax.set_title(f"{replay.path.name}: {start:.0f}-{last['time']:.0f} s, {score}")
    ax.set_xlim(FIELD.carpet.x_min, FIELD.carpet.x_max)
    ax.set_ylim(FIELD.carpet.y_min, FIELD.carpet.y_max)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm, towards the skyblue goal)")
    ax.set_ylabel("y (mm)")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out
