"""Coordination: distributed dynamic role assignment over the team network (Iocchi, Nardi,
Piaggio, Sgorbissa 2003). Roles ordered by importance, one utility function per role, every
robot broadcasting its utilities and running the same greedy assignment on what it heard.

Import `spqr.coordination.modules` to register the stack modules (the agent does).
"""

from spqr.coordination.assignment import Bid, greedy, optimal, total_utility
from spqr.coordination.channel import Channel, ChannelParams
from spqr.coordination.config import CoordinationParams, coordination_params, load_channel, load_params
from spqr.coordination.coordinator import Coordinator
from spqr.coordination.errors import CoordinationConfigError, CoordinationError
from spqr.coordination.message import PlanToken, TeamMessage, TokenKind, encode
from spqr.coordination.network import TeamNetwork, UdpTeamNetwork
from spqr.coordination.plan_tokens import PlanTokens
from spqr.coordination.receiver import Rejection, TeamReceiver
from spqr.coordination.roles import ROLES
from spqr.coordination.udp import UdpEndpoint, team_ports
from spqr.coordination.utility import Situation
from spqr.representations.coordination import Role, RoleAssignment

__all__ = [
    "ROLES", "Bid", "Channel", "ChannelParams", "CoordinationConfigError", "CoordinationError",
    "CoordinationParams", "Coordinator", "Situation", "PlanToken", "PlanTokens", "Rejection",
    "Role", "RoleAssignment", "TeamMessage", "TeamNetwork", "TeamReceiver", "TokenKind",
    "UdpEndpoint", "UdpTeamNetwork", "coordination_params", "encode", "greedy", "load_channel",
    "load_params",
    "optimal", "team_ports", "total_utility",
]
