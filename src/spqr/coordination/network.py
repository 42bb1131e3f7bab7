"""The team network a match loop calls once per cognition frame: outgoing packets in,
each robot's incoming packets out.

    network = TeamNetwork(Channel(ChannelParams(loss=0.3, delay=0.1), seed=7))
    incoming = network.deliver(now, {robot: packet_or_None, ...})

`deliver` sends every packet of this frame first (at `sent_at`, the time the robots made them;
`now` unless said), then collects what is due for every robot by `now`, so the result does not
depend on the order of the robots; the match feeds `incoming[robot]`
to that robot's next frame as `TeamMessages`. Both teams share one medium, as they share the
radio: each robot's receiver rejects the other team's packets (counted as foreign).
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping

from spqr.coordination.channel import Channel
from spqr.coordination.loss import TeamBudget, team_of
from spqr.coordination.udp import UdpEndpoint


class TeamNetwork:
    """The in-process channel behind a per-frame `deliver`."""

    def __init__(self, channel: Channel | None = None) -> None:
        self.channel = channel or Channel()

    def deliver(self, now: float, outgoing: Mapping[Hashable, bytes | None],
                sent_at: float | None = None) -> dict[Hashable, list[bytes]]:
        self.channel.send_all(outgoing.items(), now if sent_at is None else sent_at)
        return {robot: self.channel.receive(robot, now) for robot in outgoing}


class UdpTeamNetwork:
    """The same `deliver` over one real UDP socket per robot, all in this process; the
    endpoints' radios (losses; loopback adds no latency) and one team `budget` impair it as
    the channel's do."""

    def __init__(self, endpoints: Mapping[Hashable, UdpEndpoint],
                 budget: TeamBudget | None = None) -> None:
        self.endpoints = dict(endpoints)
        self.down: set[Hashable] = set()
        self.budget = budget or TeamBudget()

    def deliver(self, now: float, outgoing: Mapping[Hashable, bytes | None],
                sent_at: float | None = None) -> dict[Hashable, list[bytes]]:
        at = now if sent_at is None else sent_at
        for robot, data in outgoing.items():
            if (data is not None and robot not in self.down
                    and self.budget.allow(team_of(robot), at)):
                self.endpoints[robot].send(data, at)
        incoming = {robot: self.endpoints[robot].receive() for robot in outgoing}
        return {robot: ([] if robot in self.down else packets) for robot, packets in incoming.items()}

    def close(self) -> None:
        for endpoint in self.endpoints.values():
            endpoint.close()
