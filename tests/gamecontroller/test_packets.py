"""GameController packets: lossless round trips, clear rejections, real UDP on 127.0.0.1."""

import struct

import pytest
from hypothesis import given
from hypothesis import strategies as st

from spqr.gamecontroller import (
    SIZE,
    GameControlReceiver,
    GameControlSender,
    PacketError,
    decode,
    encode,
)
from spqr.gamecontroller.data import PENALTIES
from spqr.representations.game import GamePhase, GameState, PlayerInfo, TeamColor, TeamInfo

players = st.lists(st.builds(PlayerInfo, st.sampled_from(list(PENALTIES)),
                             st.integers(0, 30).map(float)), min_size=4, max_size=4)
states = st.builds(
    GameState, st.sampled_from(list(GamePhase)), st.booleans(), st.integers(0, 600).map(float),
    st.sampled_from(list(TeamColor)),
    st.tuples(players, players, st.integers(0, 20), st.integers(0, 20), st.booleans()).map(
        lambda t: [TeamInfo(TeamColor.RED, t[2], t[4], t[0]),
                   TeamInfo(TeamColor.BLUE, t[3], not t[4], t[1])]),
    drop_in_team=st.sampled_from(list(TeamColor)),
    secs_since_drop_in=st.integers(0, 900).map(float),
)


@given(states)
def test_round_trip_is_lossless(state):
    packet = encode(state, (7, 12))
    assert len(packet) == SIZE
    again, numbers = decode(packet)
    assert numbers == (7, 12)
    assert again == state  # every field the packet carries (last_event is ours alone)


def test_before_the_first_drop_in():
    state = GameState(teams=[TeamInfo(TeamColor.RED, players=[PlayerInfo()] * 4),
                             TeamInfo(TeamColor.BLUE, players=[PlayerInfo()] * 4)])
    again, _ = decode(encode(state))
    assert again.drop_in_team is None and again.secs_since_drop_in == -1.0


@given(st.binary(max_size=2 * SIZE))
def test_any_bytes_decode_or_raise_packet_error(data):
    try:
        decode(data)
    except PacketError:
        pass


@pytest.mark.parametrize("mutate, reason", [
    (lambda p: p[:-1], "59 bytes, expected 60"),
    (lambda p: b"XXXX" + p[4:], "header b'XXXX'"),
    (lambda p: p[:4] + struct.pack("<I", 99) + p[8:], "version 99"),
    (lambda p: p[:9] + bytes([9]) + p[10:], "state 9"),
])
def test_bad_packets_are_named(mutate, reason):
    good = encode(GameState(teams=[TeamInfo(TeamColor.RED), TeamInfo(TeamColor.BLUE)]))
    with pytest.raises(PacketError, match=reason):
        decode(mutate(good))


def test_state_travels_over_real_udp_and_garbage_is_counted():
    receiver = GameControlReceiver(port=0)  # an ephemeral port on 127.0.0.1
    sender = GameControlSender(port=receiver.port)
    try:
        state = GameState(GamePhase.PLAYING, False, 321.0, TeamColor.BLUE,
                          [TeamInfo(TeamColor.RED, 2, True, [PlayerInfo()] * 4),
                           TeamInfo(TeamColor.BLUE, 3, False, [PlayerInfo()] * 4)])
        sender.socket.sendto(b"not a packet", sender.address)
        sender.send(state)
        got = receiver.receive(timeout=2.0)
        assert got is not None and got.phase is GamePhase.PLAYING
        assert got.secs_remaining == 321.0 and [t.score for t in got.teams] == [2, 3]
        assert len(receiver.rejected) == 1 and "12 bytes" in receiver.rejected[0]
    finally:
        sender.close()
        receiver.close()


def test_a_match_publishes_its_game_state_as_packets():
    from spqr.experiments.match import Match, MatchConfig

    receiver = GameControlReceiver(port=0)
    try:
        match = Match(MatchConfig(seed=1, half_duration=3.0, halves=1,
                                  gamecontroller_port=receiver.port))
        match.run()
        seen = []
        while (state := receiver.receive(timeout=0.2)) is not None:
            seen.append(state.phase)
        assert GamePhase.READY in seen and GamePhase.PLAYING in seen
        assert seen[-1] in (GamePhase.PLAYING, GamePhase.FINISHED)
        assert receiver.rejected == []
    finally:
        receiver.close()
