"""The `spqr` command: matches, the module graph, and the sub-commands of each package."""

from __future__ import annotations

import json
import shlex
import shutil
import sys
from datetime import datetime
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from spqr.core.cli_errors import user_errors
from spqr.core.errors import ConfigError

app = typer.Typer(help="spqr: cognitive soccer robots (RoboCup 2005 four-legged) in simulation.",
                  no_args_is_help=True, pretty_exceptions_enable=False)
console = Console()
err_console = Console(stderr=True)


def spqr_command() -> str:
    """How to call spqr again from here: `spqr` if it is on PATH, else the path it ran from
    (`make match` runs .venv/bin/spqr, which a fresh shell does not find)."""
    if shutil.which("spqr"):
        return "spqr"
    script = Path(sys.argv[0])
    return str(script) if script.name == "spqr" else "python -m spqr.cli"


def plan_log_folder(replay: Path) -> Path:
    """`replays/match-x.jsonl.gz` -> `replays/match-x.plans`."""
    name = replay.name.removesuffix(".gz").removesuffix(".jsonl")
    return replay.with_name(f"{name}.plans")


def default_replay_path(seed: int) -> Path:
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("replays") / f"match-{stamp}-seed{seed}.jsonl.gz"


@app.command()
@user_errors
def match(
    seed: Annotated[int, typer.Option(help="Random seed: a match is reproducible from it.")] = 1,
    duration: Annotated[float, typer.Option(help="Length of each half, in seconds of play.")] = 600.0,
    halves: Annotated[int, typer.Option(help="Number of halves.")] = 2,
    teams: Annotated[tuple[str, str], typer.Option(
        help="Team configs for red and blue (a name in spqr/robot/teams or a .toml path).")
    ] = ("baseline", "baseline"),
    perception: Annotated[str, typer.Option(
        help="oracle (percepts from the truth, with noise), or camera: render every "
             "robot's image and let its own perception modules see (the team's [camera] "
             "table).")] = "oracle",
    players: Annotated[tuple[int, int], typer.Option(
        help="Players of red and blue on the field, numbered 1..N (the keeper is 1): fewer "
             "robots make a cheaper match, e.g. a short camera match.")] = (4, 4),
    lighting: Annotated[str, typer.Option(
        help="The light for --perception camera: a scenario or a schedule of "
             "configs/lighting.toml (e.g. constant, slow_dimming, combined).")] = "constant",
    radio: Annotated[Path | None, typer.Option(
        help="Team network for coordinated teams: a TOML with a [channel] table "
             "(loss, delay, jitter, reorder, duplicate), e.g. configs/coordination_lossy.toml.")
    ] = None,
    record_camera: Annotated[int | None, typer.Option(
        help="Store this robot's camera frames in the replay (robot index 0..7 in the replay's "
             "order; implies --perception camera).")] = None,
    camera_every: Annotated[int, typer.Option(
        help="With --record-camera: store every k-th frame.")] = 1,
    out: Annotated[Path | None, typer.Option(help="Replay path (.jsonl.gz).")] = None,
    plan_logs: Annotated[Path | None, typer.Option(
        help="Folder for the plan logs of robots that play Petri Net Plans "
             "(default: beside the replay, <replay>.plans/).")] = None,
    sim_params: Annotated[Path | None, typer.Option(
        help="TOML overriding the simulator's motion, kick and ball model.")] = None,
    oracle: Annotated[Path | None, typer.Option(
        help="Percept model of the oracle: a TOML with an [oracle] table (noise, bursts, "
             "persistence, confusions), e.g. configs/oracle_ideal.toml.")] = None,
    fidelity: Annotated[str, typer.Option(
        help="Simulator preset of configs/fidelity.toml: honest (default, as a real field) "
             "or ideal (the kind simulator, for comparison).")] = "honest",
    gamecontroller: Annotated[int | None, typer.Option(
        help="Also broadcast GameController packets to this UDP port (the GameController's "
             "is 3838); see docs/gamecontroller.md.")] = None,
    gc_version: Annotated[int, typer.Option(
        help="GameController packet version: 4 (2005 four-legged) or 18 (SPL, with return "
             "packets from every robot to port 3939).")] = 4,
    gc_address: Annotated[str, typer.Option(
        help="Where the packets go: 127.255.255.255 reaches every listener on this machine; "
             "255.255.255.255 or a subnet broadcast address a field network.")] = "127.255.255.255",
    team_numbers: Annotated[tuple[int, int], typer.Option(
        help="GameController team numbers of red and blue.")] = (1, 2),
    processes: Annotated[bool, typer.Option(
        "--processes", help="Run each robot's stack as its own process (`spqr robot`), hearing "
                            "the game state from GameController packets, teammates over UDP.")
    ] = False,
    replay_process: Annotated[bool, typer.Option(
        "--replay-process", help="Encode and write the replay in a second process (the "
                                 "same bytes; pays when a second core is free, docs/speed.md).")
    ] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print machine-readable results.")] = False,
    view: Annotated[bool, typer.Option("--view", help="Watch it live in the browser viewer.")] = False,
    port: Annotated[int, typer.Option(help="Viewer port with --view (0: any free one).")] = 8765,
    profile: Annotated[bool, typer.Option(
        "--profile", help="Time every stage (render, perception, localization, ball, "
                          "coordination, plans, logging, sim) and print the budget per robot "
                          "and cognition frame (docs/speed.md).")] = False,
) -> None:
    """Play one match (4 v 4 unless --players says otherwise) and write its replay."""
    from spqr.experiments.match import Match, MatchConfig

    out = out or default_replay_path(seed)
    config = MatchConfig(seed=seed, half_duration=duration, halves=halves, teams=teams,
                         perception="camera" if record_camera is not None else perception,
                         numbers=roster_numbers(players), players_per_team=max(players),
                         out=out, plan_logs=plan_logs or plan_log_folder(out),
                         sim_params=sim_params, oracle=oracle,
                         gamecontroller=gamecontroller_link(
                             0 if processes and gamecontroller is None else gamecontroller,
                             gc_version, gc_address, team_numbers),
                         lighting=lighting, radio=radio, record_camera=record_camera,
                         camera_every=camera_every, fidelity=fidelity,
                         replay_process=replay_process)
    if processes and profile:
        from spqr.experiments.errors import MatchError

        raise MatchError("--profile times the robot stacks in this process: not with --processes")
    if processes:
        from spqr.experiments.processes import ProcessMatch

        game = ProcessMatch(config)
    else:
        game = Match(config)
    budget = None
    if profile:
        from spqr.experiments.budget import FrameBudget

        budget = FrameBudget().attach(game)
    total = duration * halves
    if view:
        from spqr.viewer.app import hold, live_match

        # the viewer's lines go to stderr: stdout stays the summary (or the JSON)
        result, server = live_match(game, port, False, err_console.print,
                                    lambda on_frame: game.run(on_frame=on_frame))
    elif as_json:
        result = game.run()
    else:
        with Progress(TextColumn("[bold]match[/bold] {task.description}"), BarColumn(),
                      TextColumn("{task.fields[score]}"), TimeElapsedColumn(),
                      console=console, transient=False) as bar:
            task = bar.add_task(f"seed {seed}", total=total, score="")

            def update(_sim_time: float, state: Any) -> None:
                played = (0 if state.first_half else duration) + (duration - state.secs_remaining)
                score = " : ".join(f"{t.color.value} {t.score}" for t in state.teams)
                bar.update(task, completed=min(total, played),
                           score=f"{score}  {state.phase.value}")

            result = game.run(update)
            bar.update(task, completed=total)
    summary = {
        "score": result.score, "replay": str(result.replay), "frames": result.frames,
        "sim_seconds": round(result.sim_seconds, 1), "wall_seconds": round(result.wall_seconds, 2),
        "real_time_factor": round(result.real_time_factor, 2), "robots": result.stats.rows(),
        "plan_logs": sorted(str(p) for p in config.plan_logs.glob("*.pnp.jsonl"))
        if config.plan_logs.is_dir() else [],
    }
    if budget is not None:
        summary["budget"] = budget.to_dict(result.frames, result.wall_seconds)
    if as_json:
        print(json.dumps(summary))
    else:
        print_summary(summary)
    if view:
        hold(server, err_console.print)


def roster_numbers(players: tuple[int, int]) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The player numbers of red and blue for `--players RED BLUE` (1..N each)."""
    if not all(1 <= n <= 4 for n in players):
        raise ConfigError(f"--players {players[0]} {players[1]}: expected 1..4 players per team")
    red, blue = (tuple(range(1, n + 1)) for n in players)
    return red, blue


def gamecontroller_link(port: int | None, version: int, address: str,
                        numbers: tuple[int, int]) -> Any:
    """The match's GameController settings (None without --gamecontroller)."""
    if port is None:
        return None
    from spqr.experiments.gamecontroller_link import LinkConfig
    from spqr.gamecontroller.codec import check_version

    return LinkConfig(port, check_version(version), address, numbers)


def times_real_time(factor: float) -> str:
    """A real-time factor as the summary prints it: two decimals below 1x, one below 10x
    (rounded to a whole number, 0.77x read "1x" and 0.4x "0x"), whole above."""
    if factor < 0.995:
        return f"{factor:.2f}x"
    return f"{factor:.1f}x" if factor < 9.95 else f"{factor:.0f}x"


def print_summary(summary: dict[str, Any]) -> None:
    score = "  ".join(f"{team} {goals}" for team, goals in summary["score"].items())
    console.print(f"[bold]final score[/bold]  {score}")
    table = Table(title="per robot (m walked, s penalized, pose error mm, ball recall, false "
                        "balls/min)", box=None)  # no separators: fits 80 columns
    for col in ("robot", "walked", "touch", "kicks", "pen.", "error", "recall", "false",
                "main role", "plans"):
        table.add_column(col, justify="right", no_wrap=True)
    for row in summary["robots"]:
        error = "truth" if row["loc_error_mm"] is None else str(row["loc_error_mm"])
        recall, false = row.get("ball_recall"), row.get("false_balls_per_min")
        table.add_row(row["robot"], f"{row['distance_m']:.1f}", str(row["touches"]),
                      str(row["kicks"]), f"{row['penalized_s']:.0f}", error,
                      "-" if recall is None else f"{100 * recall:.0f}%",
                      "-" if false is None else f"{false:.1f}", row["role"] or "-",
                      str(row["plans"] or "-"))
    console.print(table)
    console.print(f"{summary['sim_seconds']:.0f} s simulated in {summary['wall_seconds']:.1f} s "
                  f"({times_real_time(summary['real_time_factor'])} real time)")
    if "budget" in summary:
        print_budget(summary["budget"])
    for line in sight_lines(summary["robots"]):
        console.print(line, markup=False, highlight=False)
    print_command("replay:", summary["replay"])
    print_command("watch it:", f"{spqr_command()} view {shlex.quote(summary['replay'])} --open")
    if summary["plan_logs"]:
        print_command("plan logs:", f"{Path(summary['plan_logs'][0]).parent}/")
        print_command("debug one:", f"{spqr_command()} view "
                                    f"{shlex.quote(summary['plan_logs'][0])} --open")
    print_command("read it back:", f"python -c \"from spqr.replay import read_replay; "
                                   f"r = read_replay({summary['replay']!r}); "
                                   "print(len(r.frames), 'frames')\"")


def print_budget(budget: dict[str, Any]) -> None:
    """The frame budget of `--profile`: microseconds per robot and cognition frame."""
    total = budget["total_us_per_robot_frame"]
    console.print(f"budget per robot and cognition frame: {total:.0f} us "
                  f"({budget['robots']} robots, {budget['frames']} frames)")
    table = Table(box=None)
    for col in ("stage", "us", "share"):
        table.add_column(col, justify="left" if col == "stage" else "right", no_wrap=True)
    for stage, us in budget["us_per_robot_frame"].items():
        table.add_row(stage, f"{us:.0f}", f"{100 * us / total:.0f} %" if total else "-")
    console.print(table)


def print_command(label: str, text: str) -> None:
    """One line, whole: never wrapped at the terminal width (a copied command must run) and
    never read as rich markup (a path may hold brackets)."""
    console.print(f"{label} {text}", soft_wrap=True, markup=False, highlight=False)


def sight_lines(rows: list[dict[str, Any]]) -> list[str]:
    """How each team saw, one line per team: `red: camera percepts, dynamic segmentation`
    (robots of a team that saw differently are named)."""
    teams: dict[str, dict[str, list[str]]] = {}
    for row in rows:
        team, number = row["robot"].rsplit(" ", 1)
        how = (f"{row['percepts']} percepts" if row.get("percepts") else "percepts ?") + (
            f", {row['segmenter']} segmentation" if row.get("segmenter") else "")
        teams.setdefault(team, {}).setdefault(how, []).append(number)
    return [f"{team}: " + "; ".join(how if len(ways) == 1 else f"{how} ({', '.join(numbers)})"
                                    for how, numbers in ways.items())
            for team, ways in teams.items()]


@app.command()
@user_errors
def robot(
    team: Annotated[str, typer.Option(help="Team config (a name in spqr/robot/teams or a .toml).")],
    color: Annotated[str, typer.Option(help="red or blue.")],
    player: Annotated[int, typer.Option(help="Player number 1..4.")],
    sim: Annotated[str, typer.Option(help="The simulator's body-link socket (a path).")],
    gc_port: Annotated[int, typer.Option(help="UDP port of the GameController packets.")] = 3838,
    gc_version: Annotated[int, typer.Option(help="GameController version: 4 or 18.")] = 4,
    team_number: Annotated[int, typer.Option(help="This robot's GameController team number.")] = 1,
    gc_return_port: Annotated[int, typer.Option(help="Where return packets go (v18).")] = 3939,
    plan_log: Annotated[str | None, typer.Option(help="Plan log file of this robot.")] = None,
    radio: Annotated[str | None, typer.Option(
        help="The match's radio (a coordination TOML's [channel]); none: a perfect one.")] = None,
    radio_seed: Annotated[int, typer.Option(help="The seed of the match's radio.")] = 0,
    seed: Annotated[int, typer.Option(help="The match's seed (the robot's random streams).")] = 0,
) -> None:
    """One robot's whole stack as a process, driven by a simulator (`spqr match --processes`)."""
    from spqr.gamecontroller.codec import check_version
    from spqr.representations.game import TeamColor
    from spqr.robot.process import RobotSettings, main

    if color not in ("red", "blue"):
        raise typer.BadParameter(f"--color {color!r}: expected red or blue")
    main(RobotSettings(team, TeamColor(color), player, sim, gc_port, check_version(gc_version),
                       team_number, gc_return_port, plan_log, radio=radio, radio_seed=radio_seed,
                       seed=seed))


@app.command()
@user_errors
def modules(
    team: Annotated[str, typer.Option(help="Team config whose module graph to print.")] = "baseline",
    graph: Annotated[bool, typer.Option("--graph", help="Print the graph as Graphviz dot.")] = False,
    params: Annotated[bool, typer.Option(
        "--params", help="Print every module's parameters as TOML (values the team sets are "
                         "marked with their default).")] = False,
) -> None:
    """Print a team's module graph: text (default), Graphviz dot (--graph) or parameters."""
    from spqr.core.params_text import params_text
    from spqr.robot.agent import build_manager

    manager = build_manager(team)
    if params:
        print(params_text(manager.order))
    else:
        print(manager.to_dot() if graph else manager.to_text())


@app.command()
@user_errors
def replay(
    path: Annotated[Path, typer.Argument(help="A replay file (.jsonl.gz).")],
    plot: Annotated[Path | None, typer.Option(help="Write a PNG of the robots' and ball's paths.")]
    = None,
    start: Annotated[float, typer.Option(help="Plot from this time (s).")] = 0.0,
    seconds: Annotated[float, typer.Option(help="Plot this many seconds.")] = 60.0,
) -> None:
    """Summarise a replay: frames, score, truncation; optionally plot a stretch of it."""
    from spqr.replay import ReplayError, read_replay

    r = read_replay(path)
    last = r.frames[-1] if r.frames else None
    console.print(f"{path}: {len(r.frames)} frames, seed {r.header.get('seed')}")
    if last:
        score = "  ".join(f"{t['color']} {t['score']}" for t in last["game"]["teams"])
        console.print(f"last frame t={last['time']:.1f} s, score {score}")
    if r.truncated:
        console.print(f"[yellow]truncated:[/yellow] {r.problem}")
    if plot:
        from spqr.replay.plot import plot_replay

        try:
            console.print(f"wrote {plot_replay(r, plot, start, seconds)}")
        except ValueError as err:
            raise ReplayError(f"{path}: {err}") from None


@app.command("view")
@user_errors
def view_command(
    path: Annotated[Path, typer.Argument(help="A replay (.jsonl.gz), or a plan log with --plan.")],
    plan: Annotated[list[Path] | None, typer.Option(
        help="Net of the logged plan, .pnml or .plan (repeat for sub-plans): the plan debugger.")
    ] = None,
    port: Annotated[int, typer.Option(help="Port on 127.0.0.1 (0: any free one).")] = 8765,
    open_browser: Annotated[bool, typer.Option("--open", help="Open it in the web browser.")] = False,
) -> None:
    """Watch a replay, or debug a plan log on its net, in the browser."""
    from spqr.viewer.app import open_viewer, serve

    server = open_viewer(path, plan or [], port, err_console.print)
    serve(server, open_browser, console.print)


challenge_app = typer.Typer(no_args_is_help=True, pretty_exceptions_enable=False)


@challenge_app.command("lighting")
@user_errors
def challenge_lighting(
    segmenter: Annotated[str, typer.Option(
        help="How the challenger sees: dynamic (the seed's dynamic colour segmentation), "
             "color_table (the table calibrated under constant light), oracle (percepts "
             "from the truth through the honest percept model), or exact (the visible truth: "
             "the upper bound).")] = "dynamic",
    schedule: Annotated[str, typer.Option(
        help="Lighting schedule: a name in configs/lighting.toml (constant, dimming, half_off, "
             "flicker, warm, cold, combined), FILE.toml:NAME, or random (drawn from --seed; "
             "random:N from N).")] = "combined",
    seed: Annotated[int, typer.Option(help="Seed: obstacles, noise, random lighting.")] = 1,
    duration: Annotated[float | None, typer.Option(
        help="Seconds of play (default: the rules' 3 minutes).")] = None,
    rules: Annotated[Path | None, typer.Option(
        help="TOML with a [rules] table: the challenge's keys (duration, goal, points...) and "
             "the league's for the fouls (penalty_time...).")] = None,
    team: Annotated[str | None, typer.Option(
        help="The challenger's team config (default: spqr, or spqr_color_table for "
             "--segmenter color_table).")] = None,
    out: Annotated[Path | None, typer.Option(help="Replay path (.jsonl.gz).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print machine-readable results.")] = False,
    view: Annotated[bool, typer.Option("--view", help="Watch it live in the browser viewer.")] = False,
    port: Annotated[int, typer.Option(help="Viewer port with --view (0: any free one).")] = 8765,
) -> None:
    """One robot scores into one goal for 3 minutes past two motionless opponents while the
    light changes; prints goals, own goals, penalties and when each goal fell."""
    from spqr.experiments.challenge_cli import default_out, print_summary, progress_bar, summary_of
    from spqr.experiments.lighting_challenge import ChallengeConfig, LightingChallenge

    config = ChallengeConfig(seed=seed, segmenter=segmenter, schedule=schedule,
                             duration=duration, rules=rules, team=team,
                             out=out or default_out(seed))
    run = LightingChallenge(config)
    if view:
        from spqr.viewer.app import hold, live_match

        result, server = live_match(run, port, False, err_console.print,
                                    lambda on_frame: run.run(on_frame=on_frame))
    else:
        result = run.run() if as_json else progress_bar(run)
    summary = summary_of(run, result)
    if as_json:
        print(json.dumps(summary))
    else:
        print_summary(summary)
    if view:
        hold(server, err_console.print)


def _mount_packages() -> None:
    """Each package's own commands: `spqr plan ...` (Petri Net Plans), `spqr gait ...` (walk)."""
    from spqr.control.cli import app as gait_app
    from spqr.deliberation.pnp.cli import app as plan_app

    app.add_typer(plan_app, name="plan", help="Petri Net Plans: check, show, run, debug.")
    app.add_typer(gait_app, name="gait", help="The walk in MuJoCo: validate, optimize, show.")
    from spqr.sim.dataset_cli import app as dataset_app
    app.add_typer(dataset_app, name="dataset", help="Camera datasets: render, show.")
    from spqr.gamecontroller.cli import app as gamecontroller_app
    app.add_typer(gamecontroller_app, name="gamecontroller",
                  help="GameController packets: listen, send a scripted game.")
    from spqr.perception.cli import app as perception_app
    app.add_typer(perception_app, name="perception",
                  help="Perception: calibrate a colour table, show and score a segmentation.")
    app.add_typer(challenge_app, name="challenge",
                  help="RoboCup 2005 challenges: lighting (the Variable Lighting Challenge).")
    from spqr.experiments.oracle_cli import app as oracle_app
    app.add_typer(oracle_app, name="oracle",
                  help="The oracle percept model: calibrate its rates from camera perception.")
    from spqr.experiments import cli as experiments

    app.command()(experiments.tournament)
    app.command()(experiments.ablate)


_mount_packages()


def main() -> None:
    app()


if __name__ == "__main__":
    sys.exit(main())
