"""RoboCupGameControlData: the referee's state as the four-legged league's GameController
sent it, packed and unpacked with `struct`.

Layout (little endian, no padding), as we read the GameController of the mid-2000s four-legged
league (struct version 6, four players per team):

    char   header[4]      "RGme"
    uint32 version        6
    uint8  playersPerTeam, state, firstHalf, kickOffTeam, secondaryState, dropInTeam
    uint16 dropInTime     seconds since the last drop in, 0xffff before the first
    uint32 secsRemaining
    TeamInfo teams[2]:    uint8 teamNumber, teamColour, goalColour, score,
                          RobotInfo players[4]: uint16 penalty, uint16 secsTillUnpenalised

The mapping to and from `GameState` is lossless for everything the packet carries.
"""

from __future__ import annotations

import struct

from spqr.gamecontroller.errors import PacketError
from spqr.representations.game import (
    GamePhase,
    GameState,
    Penalty,
    PlayerInfo,
    TeamColor,
    TeamInfo,
)

HEADER = b"RGme"
VERSION = 6
PORT = 3838
RETURN_PORT = 3939
PLAYERS = 4

STATES = (GamePhase.INITIAL, GamePhase.READY, GamePhase.SET, GamePhase.PLAYING,
          GamePhase.FINISHED)
TEAM_COLOURS = (TeamColor.BLUE, TeamColor.RED)  # TEAM_BLUE 0, TEAM_RED 1
GOAL_BLUE, GOAL_YELLOW = 0, 1  # the goal colour a team defends
NO_DROP_IN = 0xFFFF
PENALTIES = {
    Penalty.NONE: 0, Penalty.BALL_HOLDING: 1, Penalty.GOALKEEPER_PUSHING: 2,
    Penalty.PLAYER_PUSHING: 3, Penalty.ILLEGAL_DEFENDER: 4, Penalty.FALLEN: 7,
    Penalty.LEAVING_THE_FIELD: 8,
}  # 7 is the league's "request for pick-up", what a fallen robot that cannot rise gets
PENALTY_OF = {code: penalty for penalty, code in PENALTIES.items()}

_GAME = struct.Struct("<4sI6BHI")
_TEAM = struct.Struct("<4B")
_ROBOT = struct.Struct("<2H")
SIZE = _GAME.size + 2 * (_TEAM.size + PLAYERS * _ROBOT.size)


def encode(state: GameState, team_numbers: tuple[int, int] = (1, 2)) -> bytes:
    """One packet of the game state; teams in the state's order, numbered `team_numbers`."""
    drop_in_team = TEAM_COLOURS.index(state.drop_in_team) if state.drop_in_team else 0
    drop_in = NO_DROP_IN if state.secs_since_drop_in < 0 else min(int(state.secs_since_drop_in), 0xFFFE)
    parts = [_GAME.pack(HEADER, VERSION, PLAYERS, STATES.index(state.phase), int(state.first_half),
                        TEAM_COLOURS.index(state.kickoff_team), 0, drop_in_team, drop_in,
                        max(0, int(round(state.secs_remaining))))]
    for number, team in zip(team_numbers, state.teams, strict=True):
        goal = GOAL_BLUE if team.defends_positive_x else GOAL_YELLOW  # skyblue goal at +x
        parts.append(_TEAM.pack(number, TEAM_COLOURS.index(team.color), goal, team.score))
        players = list(team.players[:PLAYERS]) + [PlayerInfo()] * (PLAYERS - len(team.players))
        parts += [_ROBOT.pack(PENALTIES[p.penalty], int(round(p.secs_till_unpenalized)))
                  for p in players]
    return b"".join(parts)


def decode(packet: bytes) -> tuple[GameState, tuple[int, int]]:
    """The game state and the team numbers of a packet; a clear error for anything else."""
    if len(packet) != SIZE:
        raise PacketError(f"GameController packet of {len(packet)} bytes, expected {SIZE}")
    header, version, players, state, first_half, kickoff, _, drop_team, drop_in, secs = \
        _GAME.unpack_from(packet)
    if header != HEADER:
        raise PacketError(f"GameController packet header {header!r}, expected {HEADER!r}")
    if version != VERSION or players != PLAYERS:
        raise PacketError(f"GameController packet version {version} with {players} players, "
                          f"expected version {VERSION} with {PLAYERS}")
    if state >= len(STATES) or kickoff > 1 or drop_team > 1:
        raise PacketError(f"GameController packet: state {state}, kick-off team {kickoff} or "
                          f"drop-in team {drop_team} out of range")
    teams, numbers, offset = [], [], _GAME.size
    for _ in range(2):
        number, colour, goal, score = _TEAM.unpack_from(packet, offset)
        offset += _TEAM.size
        if colour > 1 or goal > 1:
            raise PacketError(f"GameController packet: team {number} colour {colour} or goal {goal}")
        infos = []
        for _ in range(PLAYERS):
            code, secs_left = _ROBOT.unpack_from(packet, offset)
            offset += _ROBOT.size
            if code not in PENALTY_OF:
                raise PacketError(f"GameController packet: team {number} has penalty code {code}")
            infos.append(PlayerInfo(PENALTY_OF[code], float(secs_left)))
        teams.append(TeamInfo(TEAM_COLOURS[colour], score, goal == GOAL_BLUE, infos))
        numbers.append(number)
    game = GameState(STATES[state], bool(first_half), float(secs), TEAM_COLOURS[kickoff], teams,
                     drop_in_team=TEAM_COLOURS[drop_team] if drop_in != NO_DROP_IN else None,
                     secs_since_drop_in=-1.0 if drop_in == NO_DROP_IN else float(drop_in))
    return game, (numbers[0], numbers[1])
