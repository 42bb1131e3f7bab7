"""`plan_behavior`: the robot's decisions as Petri Net Plans.

Outside PLAYING the module walks to the kick-off position or stands, as the rules require; in
PLAYING it runs the plan the library selects for the robot's role. A plan ends after one
attempt at the ball (goal marking) and the library selects the next, so a role change takes
effect at the latest when the current attempt ends; a role whose plan differs from the
running one stops it at once. Every tick goes to the robot's plan log when the match asks
for one (`PlanLogDirectory`), and the marking to the `ActivePlan` for the replay.

Two-robot plays (`team_play`): when the library selects the pass for the striker
(`pass_open`), the striker runs its replica and its first firing tells the supporter, whose
module listens for it (`PlanSync`, carried by the role assignment) whenever it plays
supporter; on hearing it the supporter leaves its plan and runs its replica. A side ends
when its part is over (`TeamPlay.done`), and either leaves the play when its role changes,
when the other robot is lost while it still waits for it, or after PLAY_LIMIT seconds.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from spqr.coordination.plan_tokens import PlanTokens
from spqr.coordination.roles import BASELINE_NUMBER, NUMBER_ROLE
from spqr.core import Blackboard, Module, register
from spqr.deliberation.pnp import ExecutionLog, Executor, Registry, Status
from spqr.deliberation.soccer.actions import register_actions
from spqr.deliberation.soccer.conditions import pass_open, pass_spot, register_conditions
from spqr.deliberation.soccer.guards import guard
from spqr.deliberation.soccer.library import PLANS_DIR, ROLE_PLANS, soccer_library
from spqr.deliberation.soccer.team_play import TeamPlay
from spqr.deliberation.soccer.world import SoccerWorld
from spqr.field import Pose2D
from spqr.representations.coordination import PlanSync, Role, RoleAssignment, TeamBall
from spqr.representations.deliberation import ActivePlan, PlanLogDirectory
from spqr.representations.game import GamePhase, GameState
from spqr.representations.modeling import BallModel, FrameInfo, PlayerIdentity, RobotPose
from spqr.representations.motion import MotionInfo, MotionRequest, MotionType
from spqr.representations.percepts import LandmarkPercept, RobotPercept
from spqr.skills import SkillParams
from spqr.skills.head import LandmarkClock, glance, with_head
from spqr.skills.set_play import set_play

PLAY_LIMIT = 20.0   # s: a play not over by then is left
PLAY_ROLES = {"striker": Role.STRIKER, "supporter": Role.SUPPORTER}


@dataclass(frozen=True, slots=True)
class PlanBehaviorParams(SkillParams):
    """The skills' tuning, the folder of the PNML plans, whether two-robot plays run."""

    plans: str = str(PLANS_DIR)
    plays: bool = True  # false: one-robot plans only, no pass
    rule_guards: bool = True  # false: the actions' commands as they are (spqr.deliberation.soccer.guards)


@register("plan_behavior")
class PlanBehavior(Module):
    """Play the role's Petri Net Plan. Parameters: `plans` (a folder of PNML plans, default
    the package's), `plays` (false: one-robot plans only, no pass), and the skills' tuning
    (`spqr.skills.SkillParams`: kick windows, distances)."""

    requires = (GameState, PlayerIdentity, RobotPose, BallModel, FrameInfo, MotionInfo,
                RoleAssignment, TeamBall, PlanLogDirectory, RobotPercept, LandmarkPercept)
    provides = (MotionRequest, ActivePlan, PlanSync)

    Params = PlanBehaviorParams

    def __init__(self, params: PlanBehaviorParams | None = None) -> None:
        super().__init__(params)
        self.world = SoccerWorld(self.params)
        self.library = soccer_library(self.params.plans)
        self.plays_enabled = self.params.plays
        self.registry = Registry()
        register_actions(self.registry, self.world)
        register_conditions(self.registry, self.world)
        self.executor: Executor | None = None
        self.log: ExecutionLog | None = None
        self.started = 0
        self.play: TeamPlay | None = None
        self.play_started = 0.0
        self.listener: PlanTokens | None = None     # the supporter's, waiting for a pass
        self.names: dict[str, int] = {}
        self.plays = 0                               # two-robot plays joined so far
        self.landmarks = LandmarkClock()             # how long no landmark was seen: glance
        self.goals: int | None = None                # goals of both teams, last frame

    def update(self, bb: Blackboard) -> None:
        game, me, pose, frame = bb[GameState], bb[PlayerIdentity], bb[RobotPose], bb[FrameInfo]
        roles = bb[RoleAssignment]
        role = roles.role
        if role is Role.NONE:
            role = NUMBER_ROLE.get(me.number, Role.SUPPORTER)
        w = self.world
        w.number, w.team = me.number, me.team
        goals = sum(t.score for t in game.teams)
        if self.goals is not None and goals > self.goals:
            w.ball_placed(frame.time)
        self.goals = goals
        w.new_frame(Pose2D(pose.x, pose.y, pose.theta), bb[BallModel], bb[MotionInfo],
                    frame.time, role, bb.get(TeamBall))
        w.teammates, w.keeper = roles.teammates, roles.holder(Role.GOALKEEPER)
        self.names = {name: n for name, r in PLAY_ROLES.items()
                      if (n := roles.holder(r)) is not None}
        w.supporter = self.names.get("supporter") if len(self.names) == 2 else None
        penalized = game.penalized(me.team, me.number)
        blind = self.landmarks.update(bb[LandmarkPercept], frame.time)
        if game.phase is not GamePhase.PLAYING or penalized:
            self.stop()
            self.leave_play()
            bb[MotionRequest] = (MotionRequest(MotionType.STAND) if penalized else glance(with_head(
                set_play(BASELINE_NUMBER[role], game.phase, game.kickoff_team == me.team, w.pose),
                w.pose, w.ball, frame.time), pose, w.ball, frame.time, self.params, blind))
        else:
            w.see_robots(bb[RobotPercept].robots)
            self.listen()
            if self.play is None or not self.tick_play():
                self.tick(bb.get(PlanLogDirectory))
            request = glance(w.command(), pose, w.ball, frame.time, self.params, blind)
            if role is Role.STRIKER:
                request = w.opponent_keeper.glance(request, w.pose, w.ball, w.time)
            bb[MotionRequest] = (guard(request, w, bb[RobotPercept].robots)
                                 if self.params.rule_guards else request)
        bb[ActivePlan] = self.active()
        bb[PlanSync] = PlanSync(self.play.tokens if self.play is not None else self.listener)

    # -- two-robot plays ---------------------------------------------------------------------
    def listen(self) -> None:
        """As supporter, wait for a striker's pass play: join it at its first FIRE."""
        if self.play is not None:
            return
        if (not self.plays_enabled or self.world.role is not Role.SUPPORTER
                or len(self.names) < 2):
            self.listener = None
            return
        if self.listener is None or self.listener.numbers != self.names:
            self.listener = PlanTokens("supporter", self.names)
        if any(m["type"] == "fire" for m in self.listener.inbox):
            self.join_play("supporter", self.listener)

    def join_play(self, role: str, tokens: PlanTokens | None = None) -> None:
        self.stop()
        w = self.world
        w.pass_target = pass_spot(w.ball.x, w.ball.y)
        self.play = TeamPlay(role, self.library["pass"].net, self.names, self.registry,
                             log=self.log, tokens=tokens, clock=lambda: self.world.time)
        self.play_started = w.time
        self.listener = None
        self.plays += 1

    def tick_play(self) -> bool:
        """One tick of the running play; False when the robot has left it (this frame's
        command then comes from the role's plan)."""
        play, w = self.play, self.world
        if (PLAY_ROLES[play.role] is not w.role or w.time - self.play_started > PLAY_LIMIT
                or (play.agent.lost and play.waiting_for_peer)):
            self.leave_play()
            return False
        play.tick()
        if play.done:
            self.leave_play()
            return False
        return True

    def leave_play(self) -> None:
        if self.play is not None:
            self.play.executor.stop()
            self.play = None
        self.world.pass_target = None
        self.world.legs_busy = False

    def tick(self, logs: PlanLogDirectory | None) -> None:
        """One plan tick; a plan that ended (or no longer suits the role) is replaced and the
        new one ticked at once, so no frame goes without a command."""
        if self.log is None and logs is not None and logs.path:
            self.log = ExecutionLog.open(Path(logs.path))
        wanted = ROLE_PLANS[self.world.role.value]
        if self.executor is not None and self.executor.plan.name != wanted:
            self.stop()
        for _ in range(2):
            if self.executor is None:
                self.start(wanted)
                if self.play is not None:
                    self.tick_play()
                    return
            if self.executor.tick() is Status.RUNNING:
                return
            self.executor = None

    def start(self, goal: str) -> None:
        """The library's plan for the goal; the pass play when it fits (the striker)."""
        self.world.legs_busy = False
        plan = self.library.select(goal, {"pass_open": self.plays_enabled
                                          and pass_open(self.world)})
        if plan.name == "pass":
            self.world.last_pass = self.world.time
            self.join_play("striker")
            return
        self.executor = Executor(plan, self.registry, clock=lambda: self.world.time,
                                 log=self.log)
        self.started += 1

    def stop(self) -> None:
        if self.executor is not None:
            self.executor.stop()
            self.executor = None
        self.world.legs_busy = False

    def active(self) -> ActivePlan:
        ex = self.play.executor if self.play is not None else self.executor
        if ex is None:
            return ActivePlan(started=self.started)
        places = ex.plan.net.places
        transitions = ex.plan.net.transitions
        return ActivePlan(ex.plan.name, ex.ticks,
                          {places[p].label or p: n for p, n in ex.marked().items()},
                          ex.active_actions, [transitions[t].label or t for t in ex.last_fired],
                          self.started)
