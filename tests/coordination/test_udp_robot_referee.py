"""Four `udp_robot` processes that hear a GameController over real UDP on 127.0.0.1: a
penalty the referee publishes takes the robot out of the assignment, as in-process; packets
of another team are refused. Bounded waits only; no timing is asserted."""

import json
import socket
import subprocess
import sys
import time

import pytest
from team_helpers import SPOTS
from test_team_processes import PLAYERS, free_team_port

from spqr.gamecontroller.udp import SEND_PERIOD, GameControlSender
from spqr.representations.game import (
    GamePhase,
    GameState,
    Penalty,
    PlayerInfo,
    TeamColor,
    TeamInfo,
)

TEAM, OTHER = 5, 9  # team numbers in the packets


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def playing(red_penalized: tuple[int, ...] = ()) -> GameState:
    red = [PlayerInfo(Penalty.BALL_HOLDING if n in red_penalized else Penalty.NONE,
                      20.0 if n in red_penalized else 0.0) for n in PLAYERS]
    return GameState(GamePhase.PLAYING, True, 500.0, TeamColor.RED,
                     [TeamInfo(TeamColor.RED, 0, False, red),
                      TeamInfo(TeamColor.BLUE, 0, True, [PlayerInfo()] * 4)])


@pytest.fixture
def team_hearing_the_gamecontroller():
    port, gc_port, epoch = free_team_port(), free_udp_port(), time.time()
    procs = {p: subprocess.Popen(
        [sys.executable, "-m", "spqr.coordination.udp_robot", "--player", str(p),
         "--team-port", str(port), "--at", *map(str, SPOTS[p]), "--seconds", "60",
         "--epoch", str(epoch), "--gc-port", str(gc_port), "--team-number", str(TEAM),
         "--color", "red"], stdout=subprocess.PIPE, text=True) for p in PLAYERS}
    try:
        for proc in procs.values():
            assert proc.stdout.readline().strip() == "ready"
        yield procs, gc_port
    finally:
        for proc in procs.values():
            proc.kill()
            proc.wait(timeout=10)
            proc.stdout.close()


def broadcast(sender: GameControlSender, state: GameState, seconds: float,
              foreign: GameControlSender | None = None) -> None:
    """The GameController's 2 Hz beat for `seconds` (and another team's packets beside)."""
    end = time.time() + seconds
    while time.time() < end:
        sender.send(state)
        if foreign is not None:
            foreign.send(playing(red_penalized=(3,)))
        time.sleep(SEND_PERIOD)


def test_a_penalty_the_gamecontroller_publishes_takes_the_robot_out(
        team_hearing_the_gamecontroller):
    procs, gc_port = team_hearing_the_gamecontroller
    ours = GameControlSender(port=gc_port, version=18, numbers=(TEAM, OTHER + 1))
    theirs = GameControlSender(port=gc_port, version=18, numbers=(OTHER, OTHER + 1))
    try:
        broadcast(ours, playing(), 2.5)
        broadcast(ours, playing(red_penalized=(2,)), 2.5, foreign=theirs)
    finally:
        ours.close()
        theirs.close()
    for proc in procs.values():
        proc.terminate()
    final = {p: json.loads(proc.stdout.readline()) for p, proc in procs.items()}
    heard = {p: r["gamecontroller"] for p, r in final.items()}
    assert all(h["phase"] == "playing" and h["accepted"] >= 5 and h["refused"] >= 1
               for h in heard.values())
    assert heard[2]["penalized"] and not any(heard[p]["penalized"] for p in (1, 3, 4))
    assert all(heard[p]["teammates_penalized"] == [2] for p in (1, 3, 4))
    roles = {p: final[p]["role"] for p in (1, 3, 4)}
    assert roles[1] == "goalkeeper" and sorted(roles.values()) == ["defender", "goalkeeper", "striker"]
    assert final[2]["role"] == "none"  # it was the striker, nearest the ball (SPOTS)
    assert all(final[p]["team_roles"] == final[2]["team_roles"] for p in (1, 3, 4))
