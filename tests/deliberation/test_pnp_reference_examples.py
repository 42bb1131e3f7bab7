"""The example plans of PetriNetPlans itself (GPL: read from a checkout, never copied here).

Set PNP_REFERENCE to a checkout of iocchi/PetriNetPlans to run these; they are skipped
otherwise. Each test states what the plan's authors meant it to do.
"""

import os
from pathlib import Path

import pytest

from spqr.deliberation.pnp import Executor, Instant, Registry, Status, load
from spqr.deliberation.pnp.library import PlanLibrary
from spqr.deliberation.pnp.verify import verify

ROOT = Path(os.environ.get("PNP_REFERENCE", "/nonexistent"))
pytestmark = pytest.mark.skipif(not (ROOT / "PNP" / "plantests").is_dir(),
                                reason="set PNP_REFERENCE to a PetriNetPlans checkout")
TESTS, ROS = ROOT / "PNP" / "plantests", ROOT / "PNPros" / "ROS_bridge" / "pnp_ros" / "plans"


def run(path, conditions=None, library=None, ticks=40):
    ex = Executor(load(path), Registry(default=Instant), conditions, library=library)
    return ex, ex.run(ticks)


def test_simple_reaches_goal_through_cond1_and_gets_stuck_without_it():
    assert run(TESTS / "simple.pnml", {"cond1": True})[1] is Status.GOAL
    ex, status = run(TESTS / "simple.pnml", {"cond1": False})
    assert status is Status.RUNNING and ex.marked() == {"p5": 1}
    assert "deadlock" in verify(load(TESTS / "simple.pnml")).kinds()


def test_parallel_runs_both_branches_and_two_tokens_reach_goal():
    ex, status = run(TESTS / "parallel.pnml")
    assert status is Status.GOAL and ex.marked() == {"p6": 2}
    # the plan is over at its first goal token, so check has nothing to say
    assert verify(load(TESTS / "parallel.pnml")).ok


def test_superplan_runs_subplan_as_an_action():
    library = PlanLibrary([load(TESTS / "subplan.pnml")])
    ex, status = run(TESTS / "superplan.pnml", library=library)
    assert ex.marked() == {"p5": 1}            # subplan.ex ended: its end led to P5
    assert ex.instances["subplan"].finished


def test_ros_ending_plan_goes_home_to_goal_without_obstacle():
    assert run(ROS / "ending_plan.pnml", {"obstacle": False})[1] is Status.GOAL


@pytest.mark.parametrize("name", ["sequence_loop", "sensing", "interrupt", "fork_join"])
def test_ros_demo_plans_loop_forever_and_check_says_so(name):
    ex, status = run(ROS / f"{name}.pnml", {"obstacle": True})
    assert status is Status.RUNNING
    assert "goal-unreachable" in verify(load(ROS / f"{name}.pnml")).kinds()


def test_ros_multirobot_plan_splits_and_each_robot_plan_loads():
    from spqr.deliberation.pnp.multirobot import split
    plans = split(load(ROS / "MultiRobot.pnml"))
    assert sorted(plans) == ["robot_0", "robot_1"]
