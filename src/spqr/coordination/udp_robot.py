"""One robot's coordination as its own process over UDP: the multi-process mode.

    python -m spqr.coordination.udp_robot --player 2 --team-port 10100 --at -300 100 \
        --radio configs/coordination.toml

Robot n binds 127.0.0.1:(team_port + n) and sends to the ports of players 1-4. It stands at
`--at` with the ball at `--ball` (no simulator: this is the network and the assignment
alone), steps at 30 Hz until `--seconds` have passed or SIGTERM, prints "ready" once its
socket is bound and, at the end, one JSON line with its role, its view of the team and its
receiver's counts. Robots share a time base: seconds since `--epoch` (Unix time), as robots
on a field share the GameController's clock. `--radio` impairs the sends with a channel
config's bursty loss and gives the robot its share of the team's message budget (one process
cannot count its teammates' messages). With `--gc-port` it also listens to the GameController
there (packets of `--gc-version` naming `--team-number`, as `spqr robot` does) and plays by
the referee's state it hears, as the in-process robots do: penalized itself, it bids
nothing; a teammate the state lists as penalized leaves the assignment at once.
"""

from __future__ import annotations

import argparse
import json
import signal
import time

from spqr.coordination.channel import ChannelParams
from spqr.coordination.config import CoordinationParams, load_channel
from spqr.coordination.coordinator import Coordinator
from spqr.coordination.loss import TeamBudget
from spqr.coordination.modules import referee_penalized
from spqr.coordination.udp import HOST, UdpEndpoint, team_ports
from spqr.coordination.utility import Situation
from spqr.gamecontroller.udp import GameControlReceiver
from spqr.representations.game import GameState, TeamColor
from spqr.representations.modeling import PlayerIdentity

FRAME = 1.0 / 30.0


class RefereeEar:
    """The referee's state as this robot last heard it from the GameController (none heard
    yet: nobody is penalized)."""

    def __init__(self, receiver: GameControlReceiver | None, me: PlayerIdentity) -> None:
        self.receiver, self.me = receiver, me
        self.state: GameState | None = None

    def listen(self) -> None:
        heard = self.receiver.drain() if self.receiver is not None else []
        if heard:
            self.state = heard[-1].state

    @property
    def penalized(self) -> bool:
        return self.state is not None and self.state.penalized(self.me.team, self.me.number)

    @property
    def teammates_penalized(self) -> frozenset[int]:
        return referee_penalized(self.state, self.me) if self.state is not None else frozenset()

    def report(self) -> dict:
        """What the robot heard: the last phase, the packets kept and refused."""
        counts = self.receiver.counts if self.receiver is not None else {}
        return {"phase": self.state.phase.value if self.state is not None else None,
                "penalized": self.penalized, "teammates_penalized": sorted(self.teammates_penalized),
                "accepted": counts.get("accepted", 0),
                "refused": sum(n for k, n in counts.items() if k != "accepted")}


def run(player: int, team_port: int, at: tuple[float, float], ball: tuple[float, float],
        seconds: float, epoch: float, players: list[int],
        radio: ChannelParams | None = None, referee: RefereeEar | None = None) -> dict:
    stop = False

    def on_term(*_: object) -> None:
        nonlocal stop
        stop = True

    signal.signal(signal.SIGTERM, on_term)
    ports = team_ports(team_port, players)
    coordinator = Coordinator(0, player, CoordinationParams(team_port=team_port))
    radio = radio or ChannelParams()
    referee = referee or RefereeEar(None, PlayerIdentity(number=player))
    budget = TeamBudget(radio.team_budget // len(players), radio.budget_period)
    with UdpEndpoint(player, ports[player], radio=radio.radio(int(epoch))) as endpoint:
        endpoint.connect({p: (HOST, port) for p, port in ports.items()})
        print("ready", flush=True)
        end = time.time() + seconds
        assignment = None
        while not stop and time.time() < end:
            now = time.time() - epoch
            referee.listen()
            seen = Situation(at[0], at[1], 0.0, 50.0, ball[0], ball[1],
                             penalized=referee.penalized)
            assignment, packet = coordinator.step(now, seen, endpoint.receive(),
                                                  referee.teammates_penalized)
            if packet is not None and budget.allow(player, now):
                endpoint.send(packet, now)
            time.sleep(FRAME)
    return {"player": player, "role": assignment.role.value if assignment else "none",
            "team_roles": [[p, r.value] for p, r in assignment.team_roles] if assignment else [],
            "accepted": coordinator.receiver.accepted, "dropped": endpoint.dropped,
            "over_budget": budget.over_budget,
            "rejected": {k.name: v for k, v in coordinator.receiver.rejected.items()},
            "gamecontroller": referee.report()}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--player", type=int, required=True)
    parser.add_argument("--team-port", type=int, default=CoordinationParams().team_port)
    parser.add_argument("--at", type=float, nargs=2, default=(0.0, 0.0))
    parser.add_argument("--ball", type=float, nargs=2, default=(0.0, 0.0))
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--epoch", type=float, default=None)
    parser.add_argument("--players", type=int, nargs="+", default=[1, 2, 3, 4])
    parser.add_argument("--radio", default=None,
                        help="a coordination TOML whose [channel] loss and budget apply")
    parser.add_argument("--gc-port", type=int, default=None,
                        help="listen to the GameController on this UDP port (default: no referee)")
    parser.add_argument("--gc-version", type=int, default=18, help="packet version, 4 or 18")
    parser.add_argument("--team-number", type=int, default=1,
                        help="the team number the robot's GameController packets name")
    parser.add_argument("--color", choices=[c.value for c in TeamColor], default="red")
    args = parser.parse_args(argv)
    epoch = args.epoch if args.epoch is not None else time.time()
    radio = load_channel(args.radio) if args.radio else None
    me = PlayerIdentity(TeamColor(args.color), args.player)
    receiver = (GameControlReceiver(args.gc_port, version=args.gc_version,
                                    team_number=args.team_number)
                if args.gc_port is not None else None)
    try:
        print(json.dumps(run(args.player, args.team_port, tuple(args.at), tuple(args.ball),
                             args.seconds, epoch, args.players, radio, RefereeEar(receiver, me))),
              flush=True)
    finally:
        if receiver is not None:
            receiver.close()


if __name__ == "__main__":
    main()
