"""The team over real UDP sockets on 127.0.0.1, one endpoint per robot.

Loopback delivery is fast but not instantaneous on a loaded machine, so every check polls
for a bounded number of frames instead of asserting a timing.
"""

import socket

import pytest
from team_helpers import TeamRun

from spqr.coordination import (
    CoordinationError,
    Rejection,
    Role,
    UdpEndpoint,
    UdpTeamNetwork,
    encode,
    team_ports,
)
from spqr.coordination.message import TeamMessage

PLAYERS = (1, 2, 3, 4)


@pytest.fixture
def udp_team():
    endpoints = {(0, p): UdpEndpoint(p) for p in PLAYERS}
    addresses = {p: endpoints[(0, p)].address for p in PLAYERS}
    for endpoint in endpoints.values():
        endpoint.connect(addresses)
    network = UdpTeamNetwork(endpoints)
    yield TeamRun(network), network
    network.close()


def test_endpoints_bind_to_loopback_on_their_own_ports(udp_team):
    _, network = udp_team
    addresses = [e.address for e in network.endpoints.values()]
    assert all(host == "127.0.0.1" for host, _ in addresses)
    assert len({port for _, port in addresses}) == len(PLAYERS)


def test_a_port_already_taken_is_a_clear_error(udp_team):
    _, network = udp_team
    taken = network.endpoints[(0, 1)].address[1]
    with pytest.raises(CoordinationError, match=f"cannot bind UDP 127.0.0.1:{taken}"):
        UdpEndpoint(1, taken)


def test_configured_ports_are_the_team_port_plus_the_number():
    assert team_ports(10100, [1, 2, 3, 4]) == {1: 10101, 2: 10102, 3: 10103, 4: 10104}
    assert team_ports(0, [1, 2]) == {1: 0, 2: 0}


def test_every_role_is_filled_once_over_udp(udp_team):
    run, _ = udp_team
    assert run.run_until(run.agree, seconds=5.0) is not None
    held = 0
    for _ in range(30):
        run.step()
        held += run.agree()
    assert held >= 25
    assert sorted(a.role.value for a in run.last.values()) == sorted(
        r.value for r in (Role.GOALKEEPER, Role.STRIKER, Role.DEFENDER, Role.SUPPORTER))


def test_a_killed_robot_is_dropped_and_a_restarted_one_re_enters_over_udp(udp_team):
    run, network = udp_team
    assert run.run_until(run.agree, seconds=5.0) is not None
    run.dead.add(2)
    network.down.add((0, 2))
    assert run.run_until(lambda: run.agree() and 2 not in dict(run.last[3].team_roles), 5.0)
    network.down.discard((0, 2))
    run.restart(2)
    assert run.run_until(lambda: run.agree() and len(run.last[3].team_roles) == 4, 5.0)


def test_a_penalized_robot_gives_its_role_up_over_udp(udp_team):
    run, _ = udp_team
    assert run.run_until(run.agree, seconds=5.0) is not None
    striker = run.last[3].holder(Role.STRIKER)
    run.penalized.add(striker)
    assert run.run_until(lambda: run.agree() and run.last[striker].role is Role.NONE, 5.0)
    assert run.last[3].holder(Role.STRIKER) not in (None, striker)


def test_injected_packets_are_rejected_and_counted_over_udp(udp_team):
    run, network = udp_team
    assert run.run_until(run.agree, seconds=5.0) is not None
    target = network.endpoints[(0, 3)].address
    replay = None
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as spy:  # an eavesdropper on the radio
        spy.bind(("127.0.0.1", 0))
        spy.setblocking(False)
        network.endpoints[(0, 2)].peers[99] = spy.getsockname()   # robot 2's packets reach it too
        for _ in range(300):
            run.step()
            try:
                replay = spy.recv(2048)
                break
            except BlockingIOError:
                continue
        assert replay is not None
        del network.endpoints[(0, 2)].peers[99]
        run.run(0.2)
        genuine = TeamMessage(0, 2, 10**6, run.now, utilities=(1, 10_000, 10_000, 10_000))
        attacks = [replay, replay[:30], bytes([*replay[:34], replay[34] ^ 1, *replay[35:]]),
                   encode(TeamMessage(1, 2, 5, run.now), b"their-key"), encode(genuine, b"guess")]
        for packet in attacks:
            spy.sendto(packet, target)
    receiver = run.coordinators[3].receiver
    expected = {Rejection.REPLAYED, Rejection.TOO_SHORT, Rejection.BAD_TAG, Rejection.FOREIGN_TEAM}
    assert run.run_until(lambda: expected <= set(receiver.rejected), seconds=5.0) is not None
    assert receiver.rejected[Rejection.BAD_TAG] >= 2
    run.run(0.5)
    assert run.agree()
