"""Petri Net Plans: plans as Petri nets, read from PNML, built in Python or from a small
plan language, verified, executed tick by tick and logged. Standalone: no soccer in here.

    net = load("plan.pnml")
    registry = Registry()
    registry.action("kick", Kick)
    Executor(net, registry, conditions={"ball_seen": True}).run()
"""

from .action import Action, Instant, Scripted, StepFunction
from .compiled import CompiledPlan, compile_plan
from .errors import (
                     GuardSyntaxError,
                     LabelError,
                     LogError,
                     PlanError,
                     PlanLanguageError,
                     PNMLError,
                     PNPError,
)
from .executor import Executor, Status
from .guard import And, Atom, Guard, Not, Or, parse_guard
from .label import ActionName, parse_place_label, parse_transition_label
from .log import ExecutionLog, read_log
from .net import Arc, PetriNet, Place, Transition
from .pnml import dump, dumps, load, loads
from .registry import Registry

__all__ = [
    "Action", "ActionName", "And", "Arc", "Atom", "CompiledPlan", "ExecutionLog", "Executor",
    "Guard", "GuardSyntaxError", "Instant", "LabelError", "LogError", "Not", "Or", "PNMLError",
    "PNPError", "PetriNet", "Place", "PlanError", "PlanLanguageError", "Registry", "Scripted",
    "Status", "StepFunction", "Transition", "compile_plan", "dump", "dumps", "load", "loads",
    "parse_guard", "parse_place_label", "parse_transition_label", "read_log",
]
