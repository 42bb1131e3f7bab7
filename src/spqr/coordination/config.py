"""Coordination parameters, from a team config's `[params.role_assignment]` table (with an
optional `[params.role_assignment.utility]` sub-table) or from `configs/coordination.toml`,
whose `[channel]` is also a match's default radio (`DEFAULT_RADIO`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from spqr.coordination.channel import ChannelParams
from spqr.coordination.errors import CoordinationConfigError
from spqr.coordination.roles import DEFAULT_ORDER, parse_order
from spqr.coordination.utility import UtilityParams
from spqr.core import bind, load_toml
from spqr.representations.coordination import Role

DEFAULT_RADIO = Path(__file__).resolve().parents[3] / "configs" / "coordination.toml"


@dataclass(slots=True)
class CoordinationParams:
    """Times in s, rates in messages/s, hysteresis in utility quanta (1e-4)."""

    team_key: str = "spqr-2005"        # the HMAC key every robot of the team shares
    team_number: int = -1              # on the wire; -1: 0 for the red team, 1 for blue
    team_port: int = 10100             # UDP: robot n listens on team_port + n (0: ephemeral)
    send_rate: float = 30.0            # every 30 Hz frame: ~1.5 kB/s per robot
    burst: float = 2.0
    timeout: float = 0.6               # newest message this old: dropped from the assignment
    consensus_delay: float = 0.4      # assign from the bids announced this long ago (> latency)
    utility_smoothing: float = 0.3    # s, time constant of the utilities' low-pass filter
    hysteresis: int = 2000             # 0.2 of utility for the role a robot already plays
    keeper_fixed: bool = True          # player 1 is the goalkeeper, the others share the rest
    dynamic_roles: bool = True         # False: each robot plays its number's role (ablation)
    team_ball: bool = True             # False: utilities and TeamBall from the own ball only
    max_skew: float = 1.0
    restart_after: float = 2.0
    order: list[str] = field(default_factory=lambda: [r.value for r in DEFAULT_ORDER])
    utility: UtilityParams = field(default_factory=UtilityParams)

    @property
    def roles(self) -> tuple[Role, ...]:
        return parse_order(self.order)

    @property
    def key(self) -> bytes:
        return self.team_key.encode()


def coordination_params(table: dict[str, Any], where: str = "[params.role_assignment]"
                        ) -> CoordinationParams:
    """Bind a TOML table; unknown keys and out-of-range values are errors naming the key."""
    table = dict(table)
    utility = bind(UtilityParams, table.pop("utility", {}), f"{where}.utility")
    params = bind(CoordinationParams, table, where)
    params.utility = utility
    parse_order(params.order, f"{where}.order")
    for name in ("send_rate", "timeout", "max_skew", "restart_after"):
        if getattr(params, name) <= 0:
            raise CoordinationConfigError(f"{where}.{name}: must be > 0, got {getattr(params, name)}")
    if params.hysteresis < 0 or params.burst < 1:
        raise CoordinationConfigError(f"{where}: hysteresis must be >= 0 and burst >= 1")
    return params


def load_params(path: str | Path) -> CoordinationParams:
    """`configs/coordination*.toml`: a `[coordination]` table."""
    data = load_toml(path)
    return coordination_params(data.get("coordination", {}), f"{path} [coordination]")


def load_channel(path: str | Path) -> ChannelParams:
    """The simulated radio of `configs/coordination*.toml`: a `[channel]` table."""
    params = bind(ChannelParams, load_toml(path).get("channel", {}), f"{path} [channel]")
    for name in ("loss", "reorder", "duplicate", "burst_loss"):
        if not 0.0 <= getattr(params, name) <= 1.0:
            raise CoordinationConfigError(f"{path} [channel].{name}: a probability in [0, 1], "
                                          f"got {getattr(params, name)}")
    if not 0.0 <= params.burst_fraction < 1.0:
        raise CoordinationConfigError(f"{path} [channel].burst_fraction: a share in [0, 1), "
                                      f"got {params.burst_fraction}")
    for name in ("burst_length", "budget_period"):
        if not getattr(params, name) > 0.0:
            raise CoordinationConfigError(f"{path} [channel].{name}: must be > 0 s, "
                                          f"got {getattr(params, name)}")
    if params.team_budget < 0:
        raise CoordinationConfigError(f"{path} [channel].team_budget: must be >= 0 "
                                      f"(0: no budget), got {params.team_budget}")
    return params
