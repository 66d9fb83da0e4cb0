"""The executor's sequence (sequence.ThrowSequence) on a fake robot and a fake clock: no ROS, no
DDS, no simulator. The fake plays every trajectory to its end on time, moves the fingers at a
fixed speed a fixed latency after a command's stamp, and answers the world model and the policy
from a script; the tests assert what the sequence sent and the codes it ended with."""

from __future__ import annotations

import asyncio
import copy
import math

import numpy as np
import pytest

from throw_core.config import load_config
from throw_core.kernel import KernelParams, SwingCorrection, ThrowKernel
from throw_core.kinematics import forward_kinematics, tool_pose
from throw_core.state import held_mass, pre_throw_state
from throw_core.parameters import node_defaults
from throw_core.reasons import REASONS, Failure
from throw_executor.executor_node import SPECS
from throw_executor.sequence import (
    CYCLE,
    ArmState,
    Decision,
    Goal,
    ObjectMeasurement,
    ThrowSequence,
    Track,
    World,
)
from throw_executor.wrench import WrenchRecord

CFG = load_config()
# One decision per throw (refine_lead 0), no swing correction and no seat compensation: the
# tests of each below turn it on.
DEFAULTS = dict(
    node_defaults("executor_node", SPECS),
    refine_lead=0.0,
    swing_correction=False,
    seat_compensation=False,
)
# the refining tests' lead: the YAML's, or 0.4 s where the YAML turns refining off
REFINE = node_defaults("executor_node", SPECS)["refine_lead"] or 0.4
KERNEL = ThrowKernel(CFG["robot"], CFG["throw"])
LEAD = CFG["throw"]["stack"]["wind_up_time"]
TRAINED = CFG["throw"]["gripper"]["open_latency"]
BASKET = (1.2, 0.1)
DT = 0.01  # s, the fake's clock tick and joint-state period
FINGER_SPEED = 0.3  # m/s of opening change
CAN_WIDTH = 0.066  # m: the pads stop at this when closing on the can
GRAVITY = -float(CFG["scene"]["physics"]["gravity"])  # m/s^2, > 0
TCP_OFFSET = KERNEL.tcp_offset
FORCE_NOISE = float(CFG["throw"]["object_features"]["force_noise_std"])  # N, as sim_node's
# the move to the ready pose: blended with the lift (blend_lift), or alone (an object kept)
TO_READY = ("lift+to_ready", "to_ready")


def track(
    id_, label, xy=(0.45, -0.35), size=(0.066, 0.066, 0.12), tracked=True, grasp=True
) -> Track:
    """A track standing on the table at xy, grasped top-down at its top."""
    top_down = np.array([1.0, 0.0, 0.0, 0.0]) if grasp else np.zeros(4)
    return Track(
        id_,
        label,
        tracked,
        np.array([xy[0], xy[1], size[2] / 2]),
        np.array([0.0, 0.0, 0.0, 1.0]),
        np.array(size),
        np.zeros(3),
        np.array([xy[0], xy[1], size[2] - 0.03]),
        top_down,
    )


def decision(**overrides) -> Decision:
    """A throw the planner accepts, aimed at the basket."""
    fields = dict(
        success=True,
        j_i=math.radians(-150.0),
        j_f=math.radians(-60.0),
        tau=1.2,
        t_r=0.55,
        pan=KERNEL.pan_for_aim(BASKET),
    )
    fields.update(overrides)
    return Decision(**fields)


def refusal(reason: str) -> Decision:
    return Decision(False, reason, f"refused: {REASONS[reason][0]}")


class FakeRobot:
    """sequence.Robot on a fake clock. Every wait steps the clock by DT until its condition."""

    replaces_trajectories = True  # a stamp in the past: its clock runs from the stamp

    def __init__(self, gripper_latency: float = 0.045):
        self.t, self.wall = 100.0, 0.0
        self.q = KERNEL.joint_positions(
            KERNEL.pan_for_aim((1.0, 0.0)),
            math.radians(CFG["throw"]["kernel"]["ready_shoulder_deg"]),
        )
        self.qd = np.zeros(6)  # rad/s, recorded with each joint state (the weighing's holes)
        self.motion = None  # (end time, end posture, name)
        self.stalled: set[str] = set()  # trajectory names the arm never finishes
        self.latency = gripper_latency
        self.fingers = (-math.inf, 0.14, 0.14)  # (onset, opening at onset, target)
        self.pending: list[tuple[float, float]] = []  # (acts at, target opening)
        self.object_under_fingers = True  # what the close meets at the grasp
        self.listener = None
        self.trajectories: list[tuple[float, float | None, object]] = []  # (sent at, stamp, traj)
        self.gripper: list[tuple[float, float, float | None]] = []  # (sent at, opening, at)
        self.world = World(
            self.t,
            [track(1, "coke_can"), track(2, "basket", BASKET, (0.4, 0.4, 0.3))],
            basket_id=2,
            basket_tracked=True,
        )
        self.world_age = 0.05
        self.decisions: list[Decision] = []
        self.decision_time = 0.02  # sim s the policy takes to answer
        self.plan_requests: list[float] = []
        self.plan_leads: list[float] = []  # each request's lead_time (0: the whole lead)
        self.plan_starts: list = []  # each request's start (shoulder, reach), None: any
        self.plan_measured: list[ObjectMeasurement] = []  # what each plan request carried
        self.recording: WrenchRecord | None = None
        self.events: list = []  # (condition(robot), action(robot)), each run once
        self.broken = None  # raise this from send_trajectory (a bug's stand-in)
        self.arrival_error = np.zeros(6)  # rad: where the arm stands after a move, off its end
        self.result_lag = 0.0  # s after a trajectory's end before its result says it finished
        self.arrival_lag = 0.0  # s after a trajectory's end before the arm is there (lag)
        self.settle_time = 0.0  # s the arm still moves (0.2 rad/s) once there
        self.settles_at = -math.inf
        # False: commands stamped, acted on as the sim does; True: sent at their moment, as the
        # ur profile does, which asks send_gripper's ``withhold`` then
        self.times_commands = False
        self.withhold, self.withheld = None, None
        self.playing = None  # (start, trajectory) of the newest trajectory sent

    # --- sequence.Robot -----------------------------------------------------------------------
    def now(self) -> float:
        return self.t

    def joint_state(self) -> ArmState:
        qd = np.full(6, 0.2) if self.t < self.settles_at else np.zeros(6)
        return ArmState(self.t, self.q.copy(), qd, self.opening())

    def send_trajectory(self, traj, start=None, replacing=False) -> None:
        if self.broken is not None and traj.name != "hold":
            raise self.broken
        self.trajectories.append((self.t, start, traj))
        # a stamp ahead: starts then; one past (a replacement): its clock runs from the stamp
        begin = self.t if start is None else start
        self.motion = (begin + traj.duration, traj.end.copy(), traj.name)
        self.playing = (begin, traj)

    def send_gripper(self, opening, effort, at=None, movable=False, withhold=None) -> None:
        self.gripper.append((self.t, opening, at))
        # a new command calls off one stamped for later (sequence.Robot's rule)
        self.pending = [(a, o) for a, o in self.pending if a - self.latency <= self.t]
        self.pending.append(((self.t if at is None else at) + self.latency, opening))
        self.withheld = None
        # a robot that times its commands itself asks ``withhold`` at the moment (times_commands)
        self.withhold = withhold if self.times_commands and at is not None else None

    def release_withheld(self):
        return self.withheld

    def gripper_sent_at(self):
        # a stamped command, as the sim's: it takes effect from its stamp
        return None if not self.gripper else self.gripper[-1][2] or self.gripper[-1][0]

    def trajectory_finished(self) -> bool:
        # the controller's result comes result_lag after the newest trajectory's planned end
        return self.motion is None or self.t >= self.motion[0] + self.result_lag

    def trajectory_failure(self):
        return None

    def check_throw(self, strict) -> None:
        pass

    def watch_fingers(self, listener) -> None:
        self.listener = listener

    def start_wrench_record(self) -> None:
        self.recording = WrenchRecord()

    def stop_wrench_record(self) -> WrenchRecord:
        record, self.recording = self.recording, None
        return record or WrenchRecord()

    async def wait(self, done, sim_deadline, wall_timeout) -> bool:
        wall_end = self.wall + wall_timeout
        while not done():
            if self.t > sim_deadline or self.wall > wall_end:
                return False
            self.step()
        return True

    async def world_model(self, wall_timeout) -> World:
        self.world.stamp = self.t - self.world_age
        return self.world

    async def plan_throw(
        self, object_id, target_id, measured, wall_timeout, lead_time=0.0, start=None
    ):
        self.plan_requests.append(self.t)
        self.plan_leads.append(lead_time)
        self.plan_starts.append(start)
        self.plan_measured.append(copy.deepcopy(measured))
        for _ in range(round(self.decision_time / DT)):
            self.step()
        return self.decisions.pop(0) if len(self.decisions) > 1 else self.decisions[0]

    # --- the fake world -----------------------------------------------------------------------
    def opening(self) -> float:
        onset, start, target = self.fingers
        if self.t <= onset:
            return start
        step = FINGER_SPEED * (self.t - onset)
        return max(target, start - step) if target < start else min(target, start + step)

    def step(self) -> None:
        self.t = round(self.t + DT, 9)
        self.wall += DT
        self.move_arm()
        for acts, target in sorted(self.pending):
            if acts - self.latency <= self.t and self.withhold is not None:
                self.withheld, self.withhold = self.withhold(), None
                if self.withheld is not None:  # never sent
                    self.pending.remove((acts, target))
                    continue
            if acts <= self.t:
                self.pending.remove((acts, target))
                if target < 0.01 and self.object_under_fingers:
                    target = CAN_WIDTH
                self.fingers = (acts, self.opening(), target)
        if self.listener is not None:
            self.listener(self.t, self.opening())
        if self.recording is not None:
            self.record_sample()
        for event in list(self.events):
            if event[0](self):
                self.events.remove(event)
                event[1](self)

    def move_arm(self) -> None:
        """The arm jumps to a trajectory's end (off it by ``arrival_error``) at its end; a robot
        that times its commands (``times_commands``) goes along it point by point meanwhile."""
        if self.times_commands and self.motion is not None:
            begin, traj = self.playing
            passed = int(np.searchsorted(traj.times, self.t - begin, side="right"))
            if passed > 0:
                self.q = traj.positions[passed - 1].copy()
        if (
            self.motion is not None
            and self.t >= self.motion[0] + self.arrival_lag
            and self.motion[2] not in self.stalled
        ):
            self.q, self.motion = self.motion[1] + self.arrival_error, None
            self.settles_at = self.t + self.settle_time

    def record_sample(self) -> None:
        """The joint state of this step (this fake has no F/T sensor: no force samples)."""
        self.recording.joints.append((self.t, self.q.copy(), self.qd.copy()))

    def sent(self) -> list[str]:
        return [traj.name for _, _, traj in self.trajectories]


class WeighingRobot(FakeRobot):
    """A FakeRobot whose arm moves through every trajectory's samples (linear between them, at the
    fake's tick) instead of jumping to its end, with a wrist F/T sensor: m (g - a) of the held
    object (its centre at the TCP, ``a`` the change of the TCP's velocity over the tick, the
    velocity from the joint state's positions and velocities, as the sim's held object moves
    with the joints), in tool0, plus Gaussian noise per sample and axis -- sim_node's model
    (docs/interfaces.md "F/T sensor"). Nothing held: noise."""

    def __init__(self, mass: float, noise: float = FORCE_NOISE, seed: int = 0, **kwargs):
        super().__init__(**kwargs)
        self.mass, self.noise = mass, noise
        self.rng = np.random.default_rng(seed)
        self.playing = None  # (start, trajectory, q at its start)
        self.tcp_velocity: list[np.ndarray] = []  # the TCP's last two velocities, one a tick
        self.wrench_on = True  # the sensor publishes
        self.silent = (math.inf, math.inf)  # sim s from, to: the samples lost in transport

    def send_trajectory(self, traj, start=None, replacing=False) -> None:
        q0 = self.q.copy()
        super().send_trajectory(traj, start, replacing)
        self.playing = (self.t if start is None else start, traj, q0, self.t)

    def move_arm(self) -> None:
        before = self.q.copy()
        super().move_arm()
        if self.playing is not None:
            begin, traj, q0, sent = self.playing
            into = self.t - begin
            if 0.0 <= into < traj.duration:  # from where the arm was when it was sent
                times = np.concatenate([[max(0.0, sent - begin)], traj.times])
                path = np.vstack([q0, traj.positions])
                self.q = np.array([np.interp(into, times, path[:, j]) for j in range(6)])
        self.qd = (self.q - before) / DT  # over the last tick
        tcp = tool_pose(KERNEL.dh, self.q, TCP_OFFSET)[:3, 3]
        ahead = tool_pose(KERNEL.dh, self.q + 1e-6 * self.qd, TCP_OFFSET)[:3, 3]
        self.tcp_velocity = (self.tcp_velocity + [(ahead - tcp) / 1e-6])[-2:]

    def holds(self) -> bool:
        return self.object_under_fingers and abs(self.opening() - CAN_WIDTH) < 1e-9

    def record_sample(self) -> None:
        super().record_sample()
        if not self.wrench_on or self.silent[0] <= self.t < self.silent[1]:
            return
        force = np.zeros(3)
        if self.holds() and len(self.tcp_velocity) == 2:
            acceleration = (self.tcp_velocity[1] - self.tcp_velocity[0]) / DT
            force = self.mass * (np.array([0.0, 0.0, -GRAVITY]) - acceleration)
        tool0 = forward_kinematics(KERNEL.dh, self.q)[-1][:3, :3]
        measured = tool0.T @ force + self.rng.normal(0.0, self.noise, 3)  # in tool0
        self.recording.forces.append((self.t, measured))


def run(robot: FakeRobot, goal: Goal = Goal(), cancel=lambda: False, **params):
    """One goal on a new sequence; returns (outcome, sequence, feedback phases)."""
    values = dict(DEFAULTS, **params)
    phases: list[str] = []
    seq = ThrowSequence(
        robot,
        CFG,
        values.__getitem__,
        wall_clock=lambda: robot.wall,
        feedback=lambda phase, progress: phases.append(phase),
    )
    return asyncio.run(seq.run(goal, cancel)), seq, phases


def cancelled_on_the_way_to_ready(robot: FakeRobot):
    """A sequence on ``robot`` (the defaults) and the outcome of its goal, cancelled as the move
    to the ready pose starts: the object kept in the hand. Returns (sequence, outcome)."""
    cancelled = []
    robot.events.append(
        (
            lambda r: r.motion is not None and r.motion[2] in TO_READY,
            lambda r: cancelled.append(True),
        )
    )
    seq = ThrowSequence(robot, CFG, dict(DEFAULTS).__getitem__, wall_clock=lambda: robot.wall)
    return seq, asyncio.run(seq.run(Goal(), lambda: bool(cancelled)))


def distinct(phases):
    return [p for i, p in enumerate(phases) if i == 0 or p != phases[i - 1]]


# --- a whole throw -------------------------------------------------------------------------------
def test_a_throw_picks_aims_throws_with_a_stamped_release_and_goes_home():
    robot = FakeRobot(gripper_latency=0.045)
    robot.decisions = [decision()]
    outcome, seq, phases = run(robot)
    assert outcome.success and outcome.reason == "", outcome.message
    assert distinct(phases) == [
        "planning",
        "grasping",
        "lifting",
        "aiming",
        "throwing",
        "returning",
    ]
    # the lift and the move to the ready pose are one trajectory (blend_lift)
    assert robot.sent() == ["approach", "descend", "lift+to_ready", "wind-up+kernel", "home"]
    # only the throw is stamped: start_margin after the answer, the kernel at request + lead time
    stamps = [(sent, stamp) for sent, stamp, _ in robot.trajectories]
    assert [s is None for _, s in stamps] == [True] * 3 + [False, True]
    t_request = robot.plan_requests[0]
    t_answer = t_request + robot.decision_time
    assert stamps[3] == (
        pytest.approx(t_answer),
        pytest.approx(t_answer + DEFAULTS["start_margin"]),
    )
    assert seq.timing["kernel_start"] == pytest.approx(t_request + LEAD)
    assert robot.trajectories[3][2].kernel_start == pytest.approx(
        LEAD - robot.decision_time - DEFAULTS["start_margin"]
    )
    assert outcome.decision_latency == pytest.approx(robot.decision_time)
    assert outcome.decision_latency_wall == pytest.approx(robot.decision_time)
    # the close goes out with the descent, stamped to act at its planned end (at least
    # gripper_command_lead ahead); the latency measured from the finger motion
    sent_at, _, descend = robot.trajectories[1]
    close = [g for g in robot.gripper if g[1] == 0.0]
    assert len(close) == 1 and close[0][0] == pytest.approx(sent_at)
    assert close[0][2] == pytest.approx(
        sent_at + max(descend.duration, DEFAULTS["gripper_command_lead"])
    )
    assert outcome.gripper_latency_measured == pytest.approx(0.045, abs=1e-6)
    # the open goes out with the throw, stamped planned - measured
    planned = t_request + LEAD + 0.55 + TRAINED
    assert outcome.release_planned == pytest.approx(planned)
    assert outcome.release_commanded == pytest.approx(planned - 0.045, abs=1e-6)
    opens = [g for g in robot.gripper if g[2] is not None and g[1] > 0.1]
    assert len(opens) == 1 and opens[0][0] == pytest.approx(t_answer)
    assert opens[0][2] == pytest.approx(outcome.release_commanded)
    assert not seq.holding


def test_without_close_during_descent_the_close_is_stamped_once_the_descent_arrived():
    """close_during_descent false (a switch to the slow cycle's grasp): the close goes out after
    the descent has arrived, stamped gripper_command_lead ahead of the newest sim time, and the
    throw goes on as before."""
    robot = FakeRobot(gripper_latency=0.045)
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot, close_during_descent=False)
    assert outcome.success, outcome.message
    sent_at, _, descend = robot.trajectories[1]
    assert descend.name == "descend"
    (close,) = [g for g in robot.gripper if g[1] == 0.0]
    assert close[0] >= sent_at + descend.duration - 1e-9  # sent after the descent's end
    assert close[2] == pytest.approx(close[0] + DEFAULTS["gripper_command_lead"], abs=DT)
    assert outcome.gripper_latency_measured == pytest.approx(0.045, abs=1e-6)


def test_a_pick_planned_for_long_waits_for_a_fresh_clock_before_its_approach(monkeypatch):
    """A plan_pick that takes seconds of wall time (the clock stood meanwhile): the approach goes
    out after a clock tick from after the planning, not at the time the planning began; a quick
    one goes out at once."""
    from throw_executor import planning

    def run_with(plan_wall: float):
        robot = FakeRobot()
        robot.decisions = [decision()]
        original = planning.MotionPlanner.plan_pick
        before = []

        def slow_plan(self, *args, **kwargs):
            before.append(robot.t)
            robot.wall += plan_wall  # the wall clock runs, this node's sim clock does not
            return original(self, *args, **kwargs)

        monkeypatch.setattr(planning.MotionPlanner, "plan_pick", slow_plan)
        outcome, _, _ = run(robot)
        monkeypatch.setattr(planning.MotionPlanner, "plan_pick", original)
        assert outcome.success, outcome.message
        (sent_at, _, approach) = robot.trajectories[0]
        assert approach.name == "approach"
        return sent_at - before[0]

    assert run_with(3.0) > 0.0  # a tick later
    assert run_with(0.0) == 0.0  # at once


def test_the_cycle_is_recorded_phase_by_phase_in_order_and_the_phases_tile_it():
    robot = FakeRobot()
    robot.decision_time = 0.05
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.success, outcome.message
    timing = seq.timing
    boundaries = [timing["accepted"]] + [timing[key] for _, key in CYCLE]
    assert boundaries == sorted(boundaries)  # every boundary recorded, in order
    assert [name for name, _ in outcome.phases] == [name for name, _ in CYCLE]
    assert sum(s for _, s in outcome.phases) == pytest.approx(timing["home"] - timing["accepted"])
    phases = dict(outcome.phases)
    assert all(phases[name] >= 0.0 for name in phases)
    # each move's phase is its trajectory, to the tick the joint state said it arrived; the
    # blended lift ends where its move to the ready pose begins
    played = {traj.name: traj for _, _, traj in robot.trajectories}
    approach, blend = played["approach"].duration, played["lift+to_ready"]
    assert approach - 1e-9 <= phases["approach"] <= approach + 2 * DT
    assert phases["lift"] == pytest.approx(blend.blend_start)
    to_ready = blend.duration - blend.blend_start
    assert to_ready - 1e-9 <= phases["to_ready"] <= to_ready + 2 * DT
    assert phases["return"] == pytest.approx(played["home"].duration, abs=2 * DT)
    # the grasp: the close acts at the descent's planned end; then the fingers' latency, their
    # travel onto the can and grasp_still_time standing still (not the whole grasp_settle)
    descend = played["descend"].duration
    travel = (DEFAULTS["gripper_open"] - CAN_WIDTH) / FINGER_SPEED
    grasp = (
        max(descend, DEFAULTS["gripper_command_lead"])
        + robot.latency
        + travel
        + DEFAULTS["grasp_still_time"]
    )
    assert phases["grasp"] == pytest.approx(grasp, abs=3 * DT)
    assert phases["grasp"] < descend + DEFAULTS["grasp_settle"]
    # the decision and the start margin, then the rest of the lead time (the wind-up)
    assert phases["decide"] == pytest.approx(robot.decision_time + DEFAULTS["start_margin"])
    assert phases["decide"] + phases["wind_up"] == pytest.approx(
        LEAD + (timing["decision"] - timing["ready"])
    )
    throw = robot.trajectories[3][2]
    assert phases["wind_up"] + phases["kernel"] == pytest.approx(throw.duration, abs=2 * DT)


def early_throw(**params):
    """A throw whose move to the ready pose is longer than min_weighing_time (0.5 s here), so
    the decision can be asked decide_before_ready before its end; returns (robot, outcome, seq,
    the move to the ready pose's (sent at, planned end))."""
    robot = FakeRobot()
    robot.decision_time = 0.05
    robot.decisions = [params.pop("answer", decision())]
    outcome, seq, _ = run(robot, min_weighing_time=0.5, **params)
    sent, _, move = next(t for t in robot.trajectories if t[2].name in TO_READY)
    return robot, outcome, seq, (sent, sent + move.duration)


def test_the_decision_is_asked_on_the_way_to_the_ready_pose_and_the_cycle_is_that_much_shorter():
    ahead = DEFAULTS["decide_before_ready"]
    assert ahead > 0
    robot, outcome, seq, (_, end) = early_throw()
    assert outcome.success, outcome.message
    (t_request,) = robot.plan_requests
    assert t_request == pytest.approx(end - ahead, abs=DT + 1e-9)  # before the arrival
    assert t_request < seq.timing["ready"]
    # the lead time runs from the request: the kernel starts then, the wind-up gets what is left
    assert seq.timing["kernel_start"] == pytest.approx(t_request + LEAD)
    sent, stamp, throw = robot.trajectories[3]
    assert throw.name == "wind-up+kernel" and sent == pytest.approx(seq.timing["ready"])
    assert stamp == pytest.approx(seq.timing["ready"] + DEFAULTS["start_margin"])
    assert throw.kernel_start == pytest.approx(seq.timing["kernel_start"] - stamp)
    planned = t_request + LEAD + 0.55 + TRAINED
    assert outcome.release_planned == pytest.approx(planned)
    # the same scene decided at the ready pose: later by what the early request saved
    late, outcome0, seq0, (_, end0) = early_throw(decide_before_ready=0.0)
    assert outcome0.success and late.plan_requests[0] >= seq0.timing["ready"] - 1e-9
    cycle = seq.timing["home"] - seq.timing["accepted"]
    cycle0 = seq0.timing["home"] - seq0.timing["accepted"]
    assert cycle0 - cycle == pytest.approx(seq0.timing["ready"] - end + ahead, abs=2 * DT)
    assert cycle0 - cycle >= ahead - 2 * DT  # a tick of the fake clock at each end


def test_no_early_decision_before_min_weighing_time_of_the_window_or_at_0():
    # the fake's move to the ready pose lasts min_weighing_time (1.0 s): no time is left
    robot = FakeRobot()
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.success and robot.plan_requests[0] >= seq.timing["ready"] - 1e-9
    robot, outcome, seq, _ = early_throw(decide_before_ready=0.0)
    assert outcome.success and robot.plan_requests[0] >= seq.timing["ready"] - 1e-9


def test_an_early_decision_whose_wind_up_does_not_fit_is_asked_again_at_the_ready_pose():
    """The widest wind-up (85 deg of shoulder) needs most of the lead time: what the early
    request left is too short, so the policy is asked again at the ready pose, with the whole
    lead time, and that answer is thrown."""
    wide = decision(j_i=math.radians(-175.0), j_f=math.radians(-90.0), tau=1.5)
    robot, outcome, seq, (_, end) = early_throw(answer=wide)
    assert outcome.success, outcome.message
    first, second = robot.plan_requests
    assert first < seq.timing["ready"] <= second + 1e-9
    assert seq.timing["early_decision_redone"] is True
    assert seq.timing["kernel_start"] == pytest.approx(second + LEAD)


@pytest.mark.parametrize("slack", [LEAD, 0.3, 0.0, -1.0, float("nan")])
def test_a_basket_at_rest_lets_the_kernel_start_as_soon_as_its_shortest_wind_up_allows(slack):
    """The policy's start_slack: with a basket at rest (the whole lead time) the kernel starts
    the shortest wind-up after the throw's stamp, not the lead time after the request; a small
    slack brings it that much sooner at most; none, a negative or a NaN one: at the lead time."""
    from throw_executor.planning import MotionPlanner, settings_from

    robot = FakeRobot()
    robot.decisions = [decision(start_slack=slack)]
    outcome, seq, _ = run(robot)
    assert outcome.success, outcome.message
    (t_request,) = robot.plan_requests
    planned = t_request + LEAD
    _, stamp, throw = robot.trajectories[3]
    kernel_start = seq.timing["kernel_start"]
    assert throw.kernel_start == pytest.approx(kernel_start - stamp)
    planner = MotionPlanner(CFG, settings_from(DEFAULTS.__getitem__, seq.home_aim), KERNEL)
    d = decision()
    ready = robot.trajectories[2][2].end
    soonest = stamp + planner.shortest_windup(
        ready,
        seq.kernel.params_from_action([0, 0, 0, 0]).__class__(d.j_i, d.j_f, d.tau, d.t_r),
        d.pan,
    )
    taken = slack if math.isfinite(slack) and slack > 0 else 0.0
    assert kernel_start == pytest.approx(max(planned - taken, soonest))
    assert seq.timing["kernel_advance"] == pytest.approx(planned - kernel_start)
    # the release follows the kernel: planned t_r + the trained latency after its start
    assert outcome.release_planned == pytest.approx(kernel_start + 0.55 + TRAINED)
    if slack == LEAD:
        assert kernel_start < planned - 0.15  # the -150 deg wind-up needs well under the lead


def test_a_failed_goal_tiles_its_phases_to_where_it_ended():
    robot = FakeRobot()
    robot.object_under_fingers = False
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.reason == "grasp_failed"
    assert [name for name, _ in outcome.phases] == ["perceive_plan", "approach", "grasp"]
    total = seq.timing["finished"] - seq.timing["accepted"]
    assert sum(s for _, s in outcome.phases) == pytest.approx(total)


def test_an_object_kept_in_the_hand_has_no_pick_phases():
    robot = FakeRobot()
    robot.decisions = [decision()]
    seq, _ = cancelled_on_the_way_to_ready(robot)
    outcome = asyncio.run(seq.run(Goal()))
    assert outcome.success, outcome.message
    phases = dict(outcome.phases)
    assert list(phases) == [name for name, _ in CYCLE]
    assert phases["approach"] == phases["grasp"] == phases["lift"] == 0.0
    assert sum(phases.values()) == pytest.approx(seq.timing["home"] - seq.timing["accepted"])


def test_without_calibration_or_above_its_limit_the_release_uses_the_trained_latency():
    for params, latency in (({"gripper_latency_calibration": False}, 0.045), ({}, 0.25)):
        robot = FakeRobot(gripper_latency=latency)
        robot.decisions = [decision()]
        outcome, _, _ = run(robot, **params)
        assert outcome.success, outcome.message
        # measured all the same (and reported), but not used
        assert outcome.gripper_latency_measured == pytest.approx(latency, abs=1e-6)
        assert outcome.release_commanded == pytest.approx(outcome.release_planned - TRAINED)


# --- refusals before the arm moves ---------------------------------------------------------------
@pytest.mark.parametrize(
    "tracks, goal, reason",
    [
        ([track(2, "basket", BASKET)], Goal(), "no_graspable_object"),
        (
            [track(1, "box", size=(0.2, 0.2, 0.1)), track(2, "basket", BASKET)],
            Goal(),
            "no_graspable_object",
        ),
        (
            [track(1, "box", size=(0.2, 0.2, 0.1)), track(2, "basket", BASKET)],
            Goal(1, 0),
            "not_graspable",
        ),
        (
            [track(1, "apple", grasp=False), track(2, "basket", BASKET)],
            Goal(1, 0),
            "not_graspable",
        ),
        ([track(1, "apple", (0.9, 0.0)), track(2, "basket", BASKET)], Goal(1, 0), "not_graspable"),
        ([track(1, "apple"), track(2, "basket", BASKET)], Goal(9999, 0), "not_graspable"),
        ([track(1, "apple"), track(2, "basket", BASKET)], Goal(0, 8888), "no_such_target"),
    ],
)
def test_a_goal_that_cannot_be_picked_is_refused_with_its_code_and_nothing_moves(
    tracks, goal, reason
):
    robot = FakeRobot()
    robot.world.objects = tracks
    robot.decisions = [decision()]
    outcome, _, _ = run(robot, goal)
    assert not outcome.success and outcome.reason == reason, outcome.message
    assert "not moved" in outcome.message
    assert robot.trajectories == [] and robot.gripper == []


def test_a_stale_world_model_is_refused_after_transient_wait():
    robot = FakeRobot()
    robot.world_age = CFG["throw"]["stack"]["world_model_max_age"] + 0.1
    start = robot.t
    outcome, _, _ = run(robot)
    assert outcome.reason == "stale_world_model" and robot.trajectories == []
    # asked again until transient_wait had passed, not longer
    assert DEFAULTS["transient_wait"] <= robot.t - start < DEFAULTS["transient_wait"] + 0.5


def test_a_world_model_that_becomes_fresh_within_transient_wait_is_used():
    robot = FakeRobot()
    robot.decisions = [decision()]
    robot.world_age = CFG["throw"]["stack"]["world_model_max_age"] + 0.1
    # perception catches up 0.5 s into the goal
    start = robot.t
    robot.events.append((lambda r: r.t >= start + 0.5, lambda r: setattr(r, "world_age", 0.05)))
    outcome, _, _ = run(robot)
    assert outcome.reason == "", outcome.message
    assert robot.trajectories and robot.trajectories[0][0] >= start + 0.5  # nothing moved before


def test_a_grasp_on_nothing_opens_the_gripper_and_fails_with_grasp_failed():
    robot = FakeRobot()
    robot.object_under_fingers = False
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.reason == "grasp_failed", outcome.message
    assert robot.sent() == ["approach", "descend", "hold"] and not seq.holding
    assert robot.gripper[-1][1] == DEFAULTS["gripper_open"] and robot.plan_requests == []


def test_a_policy_refusal_passes_its_code_through():
    robot = FakeRobot()
    robot.decisions = [refusal("no_solution")]
    outcome, seq, _ = run(robot)
    assert outcome.reason == "no_solution" and len(robot.plan_requests) == 1
    # the arm waits in the ready pose with the object: held, nothing thrown
    assert robot.sent()[-1] == "hold" and "wind-up+kernel" not in robot.sent() and seq.holding
    assert "object kept in the hand" in outcome.message


def test_a_planner_refusal_of_the_throw_ends_with_its_code():
    robot = FakeRobot()
    robot.decisions = [decision(tau=0.5, t_r=0.3)]  # faster than the shoulder's speed limit allows
    outcome, _, _ = run(robot)
    assert outcome.reason == "limits" and "wind-up+kernel" not in robot.sent(), outcome.message


def test_an_obstacle_in_the_way_of_the_pick_is_refused_as_obstacle():
    robot = FakeRobot()
    # a tall box over the object: every way down to the grasp passes through it
    robot.world.objects.append(track(3, "obstacle", (0.45, -0.35), (0.3, 0.3, 0.6)))
    robot.decisions = [decision()]
    outcome, _, _ = run(robot)
    assert outcome.reason == "obstacle" and robot.trajectories == [], outcome.message


def test_a_pick_beside_the_obstacle_goes_straight_up_and_down_from_where_the_arm_stands():
    """An obstacle beside the can blocks the direct moves: the pick passes over the transit
    pose, straight down to the pre-grasp and straight up from it, each leg planned from where
    the arm stands -- here 4 mrad off every move's end, as a real arm stops (every transit pick
    of a stack run was refused while a straight move had to start exactly on the plan)."""
    robot = FakeRobot()
    robot.arrival_error = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.004])
    robot.world.objects.append(track(3, "obstacle", (0.55, -0.185), (0.15, 0.15, 0.3)))
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.success, outcome.message
    sent = {traj.name: traj for _, _, traj in robot.trajectories}
    assert {"approach (down)", "to_ready (up)"} <= set(sent)
    for name in ("approach (down)", "to_ready (up)"):
        xy = np.array([seq.planner().tcp_at(q)[:2, 3] for q in sent[name].positions])
        assert sent[name].straight and np.ptp(xy, axis=0).max() < 0.002, name


# --- retries -------------------------------------------------------------------------------------
def test_a_transient_refusal_is_asked_again_until_it_is_lifted():
    robot = FakeRobot()
    robot.decisions = [refusal("basket_not_tracked"), refusal("stale_world_model"), decision()]
    outcome, _, _ = run(robot)
    assert outcome.success and len(robot.plan_requests) == 3, outcome.message
    gaps = np.diff(robot.plan_requests)
    assert np.all(gaps >= DEFAULTS["decision_retry_wait"] + robot.decision_time - 1e-9)


def test_outside_the_envelope_is_asked_about_until_envelope_wait_runs_out():
    robot = FakeRobot()
    robot.decisions = [refusal("outside_envelope")]
    outcome, _, _ = run(robot, envelope_wait=1.0)
    assert outcome.reason == "outside_envelope", outcome.message
    asked = robot.plan_requests
    assert asked[-1] - asked[0] == pytest.approx(1.0, abs=DEFAULTS["decision_retry_wait"] + 0.05)
    assert len(asked) > 3 and "wind-up+kernel" not in robot.sent()


def test_an_unpredictable_basket_is_waited_for_up_to_predictable_wait():
    # a basket that stops manoeuvring within the bound: thrown at
    robot = FakeRobot()
    robot.decisions = [refusal("unpredictable_basket")] * 4 + [decision()]
    outcome, _, _ = run(robot, predictable_wait=2.0)
    assert outcome.success and len(robot.plan_requests) == 5, outcome.message
    # one that goes on manoeuvring: asked again for predictable_wait s, then refused with why
    robot = FakeRobot()
    robot.decisions = [refusal("unpredictable_basket")]
    outcome, _, _ = run(robot, predictable_wait=1.0)
    assert outcome.reason == "unpredictable_basket", outcome.message
    assert "too uncertain" in outcome.message
    asked = robot.plan_requests
    assert asked[-1] - asked[0] == pytest.approx(1.0, abs=DEFAULTS["decision_retry_wait"] + 0.05)
    assert "wind-up+kernel" not in robot.sent()
    # the bound 0: refused at the first answer
    robot = FakeRobot()
    robot.decisions = [refusal("unpredictable_basket")]
    outcome, _, _ = run(robot, predictable_wait=0.0)
    assert outcome.reason == "unpredictable_basket" and len(robot.plan_requests) == 1


def test_each_refusal_gets_its_own_wait_from_its_first_answer():
    # seconds of waiting for a predictable basket, then a stale world model (the camera late by a
    # frame): the stale refusal is asked again for its own transient_wait, not refused at once
    # (the demo lost 2 of 10 Task 2 throws so)
    robot = FakeRobot()
    robot.decisions = (
        [refusal("unpredictable_basket")] * 12 + [refusal("stale_world_model")] * 2 + [decision()]
    )
    outcome, _, _ = run(robot, predictable_wait=7.0, transient_wait=0.5)
    assert outcome.success and len(robot.plan_requests) == 15, outcome.message
    assert robot.plan_requests[12] - robot.plan_requests[0] > 0.5  # past transient_wait by then
    # and a refusal that goes on is still bounded by its own wait
    robot = FakeRobot()
    robot.decisions = [refusal("unpredictable_basket")] * 12 + [refusal("stale_world_model")]
    outcome, _, _ = run(robot, predictable_wait=7.0, transient_wait=0.5)
    assert outcome.reason == "stale_world_model", outcome.message
    stale = robot.plan_requests[12:]
    assert 0.5 - 0.2 < stale[-1] - stale[0] < 0.5 + 0.2


def test_a_transient_refusal_gets_its_whole_wait_again_after_other_refusals():
    # a frame late, seconds of waiting for a predictable basket, then a frame late again: the
    # second stale refusal is asked again for a transient_wait of its own, not refused at once
    robot = FakeRobot()
    robot.decisions = (
        [refusal("stale_world_model")]
        + [refusal("unpredictable_basket")] * 12
        + [refusal("stale_world_model")] * 2
        + [decision()]
    )
    outcome, _, _ = run(robot, predictable_wait=7.0, transient_wait=0.5)
    assert outcome.success and len(robot.plan_requests) == 16, outcome.message
    assert robot.plan_requests[13] - robot.plan_requests[0] > 0.5  # past transient_wait by then
    # consecutive transient refusals share one wait, whichever of the two codes
    robot = FakeRobot()
    robot.decisions = [refusal("stale_world_model"), refusal("basket_not_tracked")] * 50
    outcome, _, _ = run(robot, transient_wait=0.5)
    assert outcome.reason in ("stale_world_model", "basket_not_tracked"), outcome.message
    assert robot.plan_requests[-1] - robot.plan_requests[0] < 0.5 + 0.2


def test_a_transient_refusal_beyond_transient_wait_fails_with_its_code():
    robot = FakeRobot()
    robot.decisions = [refusal("basket_not_tracked")]
    outcome, _, _ = run(robot, transient_wait=0.5)
    assert outcome.reason == "basket_not_tracked"
    assert robot.plan_requests[-1] - robot.plan_requests[0] < 0.5 + 0.2


def test_an_answer_too_late_for_the_wind_up_is_decided_again_up_to_decision_retries():
    robot = FakeRobot()
    robot.decisions = [decision()]
    robot.decision_time = LEAD  # nothing left of the lead time for the wind-up
    outcome, _, _ = run(robot, decision_retries=2)
    assert outcome.reason == "too_fast" and len(robot.plan_requests) == 3, outcome.message
    # a late answer, then a fast one: thrown on the second decision
    robot = FakeRobot()
    robot.decisions = [decision()]
    robot.decision_time = LEAD
    robot.events.append(
        (
            lambda r: len(r.plan_requests) == 1 and r.t > r.plan_requests[0] + 0.5,
            lambda r: setattr(r, "decision_time", 0.02),
        )
    )
    outcome, _, _ = run(robot, decision_retries=2)
    assert outcome.success and len(robot.plan_requests) == 2, outcome.message


# --- cancel, stop, timeouts, bugs ----------------------------------------------------------------
def test_a_cancel_holds_the_arm_keeps_the_object_and_the_next_goal_throws_it_without_a_pick():
    robot = FakeRobot()
    robot.decisions = [decision()]
    seq, outcome = cancelled_on_the_way_to_ready(robot)
    assert outcome.reason == "cancelled" and "object kept in the hand" in outcome.message
    assert robot.sent()[-1] == "hold" and seq.holding
    assert robot.gripper[-1][1] == 0.0  # no open was sent: the fingers stay on the object
    robot.trajectories.clear()
    outcome = asyncio.run(seq.run(Goal()))
    assert outcome.success, outcome.message
    assert robot.sent() == ["to_ready", "wind-up+kernel", "home"]


def test_the_next_goal_picks_anew_when_the_kept_object_is_gone():
    robot = FakeRobot()
    robot.decisions = [decision()]
    seq, _ = cancelled_on_the_way_to_ready(robot)
    assert seq.holding
    robot.fingers = (robot.t, 0.0, 0.0)  # the object left the hand: pads shut on nothing
    robot.trajectories.clear()
    outcome = asyncio.run(seq.run(Goal()))
    assert outcome.success and robot.sent()[0] == "approach", outcome.message


def test_a_protective_stop_ends_the_goal_holds_the_arm_and_keeps_the_object():
    robot = FakeRobot()
    robot.decisions = [decision()]
    seq = ThrowSequence(robot, CFG, dict(DEFAULTS).__getitem__, wall_clock=lambda: robot.wall)
    robot.events.append(
        (
            lambda r: r.motion is not None and r.motion[2] in TO_READY,
            lambda r: seq.protective_stop(),
        )
    )
    outcome = asyncio.run(seq.run(Goal()))
    assert outcome.reason == "protective_stop" and "kept in the hand" in outcome.message
    assert robot.sent()[-1] == "hold" and seq.holding and not seq.running
    # with no goal running: the arm is held at once
    assert seq.protective_stop() == (False, True) and robot.sent()[-1] == "hold"


def test_a_protective_stop_during_the_throw_calls_the_scheduled_open_off():
    robot = FakeRobot()
    robot.decisions = [decision()]
    seq = ThrowSequence(robot, CFG, dict(DEFAULTS).__getitem__, wall_clock=lambda: robot.wall)
    robot.events.append(
        (
            lambda r: r.motion is not None and r.motion[2] == "wind-up+kernel",
            lambda r: seq.protective_stop(),
        )
    )
    outcome = asyncio.run(seq.run(Goal()))
    assert outcome.reason == "protective_stop"
    assert robot.gripper[-1][1:] == (0.0, None)  # a close now, after the stamped open
    assert robot.gripper[-2][2] is not None and robot.sent()[-1] == "hold"


def test_a_move_that_does_not_arrive_fails_with_motion_failed():
    robot = FakeRobot()
    robot.stalled = {"descend"}
    robot.decisions = [decision()]
    outcome, _, _ = run(robot)
    assert outcome.reason == "motion_failed" and "descend did not arrive" in outcome.message
    descend_sent = robot.trajectories[1][0]
    duration = robot.trajectories[1][2].duration
    assert robot.t == pytest.approx(
        descend_sent + duration + DEFAULTS["motion_timeout"], abs=2 * DT
    )
    assert robot.sent()[-1] == "hold"


class RejectingRobot(FakeRobot):
    """The controller rejects the first ``rejections`` throw goals, answering ``answer_after`` s
    after each was sent (the arm does not move); ``abort_at_kernel``: the throw is accepted and
    aborted once the arm has moved (at the wind-up's end)."""

    def __init__(self, rejections: int = 1, answer_after: float = 0.02, abort_at_kernel=False):
        super().__init__()
        self.rejections, self.answer_after = rejections, answer_after
        self.abort_at_kernel = abort_at_kernel
        self.failure_at: float | None = None  # when the newest goal's failure is known

    def send_trajectory(self, traj, start=None, replacing=False) -> None:
        super().send_trajectory(traj, start, replacing)
        self.failure_at = None
        if traj.name != "wind-up+kernel":
            return
        if self.abort_at_kernel:
            self.failure_at = start + traj.kernel_start
            self.motion = (self.failure_at, traj.positions[-1].copy(), traj.name)
        elif self.rejections > 0:
            self.rejections -= 1
            self.motion, self.failure_at = None, self.t + self.answer_after

    def trajectory_failure(self):
        if self.failure_at is None or self.t < self.failure_at:
            return None
        if self.abort_at_kernel:
            return Failure("motion_failed", "wind-up+kernel: the controller aborted the goal")
        return Failure("trajectory_rejected", "the controller rejected the wind-up+kernel goal")


def test_a_throw_rejected_before_the_arm_moved_is_thrown_again_with_a_fresh_decision():
    robot = RejectingRobot()
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.success and "thrown again after the controller rejected 1" in outcome.message
    assert robot.sent() == [
        "approach", "descend", "lift+to_ready", "wind-up+kernel", "hold", "to_ready",
        "wind-up+kernel", "home",
    ]  # fmt: skip
    assert len(robot.plan_requests) == 2  # decided again: the basket may have moved meanwhile
    # the first throw's stamped open was called off by a close, then the second's went out
    opens = [i for i, g in enumerate(robot.gripper) if g[2] is not None and g[1] > 0.1]
    assert len(opens) == 2 and robot.gripper[opens[0] + 1][1:] == (0.0, None)
    # the pick's phases are the one pick's; the phases still tile the cycle
    assert seq.timing["throw_rejected"] == 1
    phases = dict(outcome.phases)
    assert phases["approach"] > 0 and phases["grasp"] > 0
    assert sum(phases.values()) == pytest.approx(seq.timing["home"] - seq.timing["accepted"])


@pytest.mark.parametrize("times_commands", [False, True])
def test_a_rejection_known_after_the_release_drops_the_object_unless_the_open_is_withheld(
    times_commands,
):
    """The rejection answered after the release's moment (rclpy has delivered one 1.2 s late): a
    stamped open has acted and the object fell, so the throw again picks anew; a robot that sends
    the open itself withholds it (the arm stands at the throw's start), and the object thrown
    again is the one in the hand."""
    robot = RejectingRobot(answer_after=2.0)
    robot.times_commands = times_commands
    robot.decisions = [decision()]
    outcome, _, _ = run(robot)
    assert outcome.success, outcome.message
    again = robot.sent()[robot.sent().index("hold") + 1]
    assert again == ("to_ready" if times_commands else "approach")


def test_the_open_is_withheld_only_with_the_arm_at_rest_where_the_throw_started():
    """The kernel swings back up through the ready pose and may release there (a peach 4.3 mrad
    from it): moving, the open goes out; at rest there, it is withheld; at rest elsewhere too
    (the throw has played), it goes out."""
    robot = FakeRobot()
    robot.times_commands = True
    seq = ThrowSequence(robot, CFG, dict(DEFAULTS).__getitem__, wall_clock=lambda: robot.wall)
    seq.throw_from = robot.q.copy()
    seq._release(robot.t + 1.0)
    ask = robot.withhold
    assert "0.0000 rad from the throw's start" in ask()  # at rest at the start
    robot.settles_at = math.inf  # moving through it (the fake: 0.2 rad/s)
    assert ask() is None
    robot.settles_at, robot.q = -math.inf, robot.q + 0.01  # at rest, elsewhere
    assert ask() is None


def test_a_throw_rejected_again_past_its_retries_fails_with_trajectory_rejected():
    for retries in (0, 1):
        robot = RejectingRobot(rejections=retries + 1)
        robot.decisions = [decision()]
        outcome, seq, _ = run(robot, throw_rejected_retries=retries)
        assert outcome.reason == "trajectory_rejected", outcome.message
        assert "object kept in the hand" in outcome.message and seq.holding
        assert robot.sent().count("wind-up+kernel") == retries + 1
        assert robot.gripper[-1][1:] == (0.0, None)  # the last stamped open called off


def test_a_throw_that_failed_after_the_arm_moved_is_not_thrown_again():
    robot = RejectingRobot(abort_at_kernel=True)
    robot.decisions = [decision()]
    outcome, _, _ = run(robot)
    assert outcome.reason == "motion_failed", outcome.message
    assert robot.sent().count("wind-up+kernel") == 1 and robot.sent()[-1] == "hold"


def test_an_internal_error_stops_the_arm_and_reports_internal_error():
    robot = FakeRobot()
    robot.decisions = [decision()]
    robot.broken = ZeroDivisionError("a bug")
    outcome, seq, _ = run(robot)
    assert outcome.reason == "internal_error" and "ZeroDivisionError" in outcome.message
    assert robot.sent() == ["hold"] and not seq.running
    # an unknown refusal code from the policy is a bug too, not a pass-through
    robot = FakeRobot()
    robot.decisions = [Decision(False, "no_such_code", "?")]
    outcome, _, _ = run(robot)
    assert outcome.reason == "internal_error" and robot.sent()[-1] == "hold"


# --- the held object's measurements --------------------------------------------------------------
def _mass_sigma(samples: int) -> float:
    """kg: the standard deviation of the mass estimate from ``samples`` noisy force samples."""
    return FORCE_NOISE / GRAVITY / math.sqrt(samples)


@pytest.mark.parametrize("mass, seed", [(0.35, 0), (0.9, 1), (0.12, 2)])
def test_the_held_mass_is_weighed_over_the_lift_to_the_ready_pose_in_base_link(mass, seed):
    robot = WeighingRobot(mass, seed=seed)
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.success, outcome.message
    (measured,) = robot.plan_measured
    samples = seq.timing["wrench_samples"]
    # every tick from the lift's start to the arrival at the ready pose, not the pick before it
    lift = next(sent for sent, _, traj in robot.trajectories if traj.name == "lift+to_ready")
    assert samples == pytest.approx((robot.plan_requests[0] - lift) / DT, abs=2)
    assert samples >= DEFAULTS["min_wrench_samples"]
    assert measured.held_mass == pytest.approx(mass, abs=4 * _mass_sigma(samples))
    # the perceived size is the picked track's, the grasp width the pads' opening after the close
    assert np.array_equal(measured.size, robot.world.objects[0].size)
    assert measured.grasp_width == pytest.approx(CAN_WIDTH)


def test_the_mass_needs_the_forces_turned_into_base_link():
    """The tool turns from pointing down (the grasp) to the throwing posture on the way: forces
    averaged in tool0 would not add up to the weight. (What makes the test above able to fail.)"""
    robot = WeighingRobot(0.6, noise=0.0)
    robot.decisions = [decision()]
    kept = []
    stop = robot.stop_wrench_record
    robot.stop_wrench_record = lambda: kept.append(stop()) or kept[-1]
    outcome, seq, _ = run(robot)
    # noise-free: exact but for the integration over the fake's ticks
    assert outcome.success and robot.plan_measured[0].held_mass == pytest.approx(0.6, rel=1e-3)
    record = kept[-1]
    in_tool0 = held_mass([f for _, f in record.forces], GRAVITY)
    assert abs(in_tool0 - 0.6) > 10 * 0.002  # without the rotation it would be far off


def test_without_a_wrench_the_held_mass_is_sent_as_not_measured():
    robot = FakeRobot()  # no F/T sensor: joint states, no force samples
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot)
    assert outcome.success, outcome.message
    (measured,) = robot.plan_measured
    assert measured.held_mass is None  # not measured, not 0 kg and not a default
    assert measured.grasp_width == pytest.approx(CAN_WIDTH) and measured.size is not None
    # too few samples for the setting: not measured
    robot = WeighingRobot(0.35)
    robot.decisions = [decision()]
    outcome, _, _ = run(robot, min_wrench_samples=100000)
    assert outcome.success and robot.plan_measured[0].held_mass is None


@pytest.mark.parametrize("rest", [1.0, 0.0])
def test_a_move_whose_samples_were_too_few_is_weighed_again_at_rest(rest):
    """3 of 100 throws of a loaded full-stack run lost so many samples that the mass went
    unmeasured and the object-aware policy refused: the object is weighed again standing."""
    mass = 0.35
    robot = WeighingRobot(mass, seed=3)
    robot.decisions = [decision()]
    # the sensor silent for the first 0.7 s of the move to the ready pose
    robot.events.append(
        (
            lambda r: r.motion is not None and r.motion[2] in TO_READY,
            lambda r: setattr(r, "silent", (r.t, r.t + 0.7)),
        )
    )
    outcome, seq, _ = run(robot, min_wrench_samples=60, rest_weighing_time=rest)
    assert outcome.success, outcome.message
    (measured,) = robot.plan_measured
    if rest == 0.0:  # not weighed again: sent as not measured, as before
        assert measured.held_mass is None and "rest_weighing" not in seq.timing
        return
    assert seq.timing["rest_weighing"] == pytest.approx(rest, abs=2 * DT)
    samples = seq.timing["wrench_samples"]
    assert samples == pytest.approx(rest / DT, abs=2)  # the rest's, not the move's
    assert measured.held_mass == pytest.approx(mass, abs=4 * _mass_sigma(samples))
    # the decision waited for it: asked for after the rest at the ready pose
    assert robot.plan_requests[0] - seq.timing["ready"] >= -1e-9
    assert seq.timing["ready"] - seq.timing["grasped"] >= rest


@pytest.mark.parametrize("silent_after", [0.05, 0.4])
def test_wrench_samples_lost_while_the_arm_accelerates_cost_samples_not_accuracy(silent_after):
    """A busy subscriber loses samples (CI saw 0.35 s): the holes are bridged with the tool's
    velocity change from the joint states, so the mass stays right. Without the bridge (the mean
    of what arrived) the same samples are biased by the acceleration the holes hid."""
    mass = 0.6
    robot = WeighingRobot(mass, noise=0.0)
    robot.decisions = [decision()]
    kept = []
    stop = robot.stop_wrench_record
    robot.stop_wrench_record = lambda: kept.append(stop()) or kept[-1]
    # the sensor goes silent for 0.4 s from ``silent_after`` into the move to the ready pose
    # (the lift with it), while the arm speeds up or slows down
    robot.events.append(
        (
            lambda r: r.motion is not None and r.motion[2] in TO_READY,
            lambda r: setattr(r, "silent", (r.t + silent_after, r.t + silent_after + 0.4)),
        )
    )
    # (the count this fake's 100 Hz leaves is below the setting, which is about noise)
    outcome, seq, _ = run(robot, min_wrench_samples=20)
    assert outcome.success, outcome.message
    # the hole, the ticks either side of it and the window's start before the first sample
    assert seq.timing.get("wrench_uncovered", -1.0) == pytest.approx(0.4, abs=4 * DT)
    assert robot.plan_measured[0].held_mass == pytest.approx(mass, rel=0.005)
    record = kept[-1]
    in_base = [
        forward_kinematics(KERNEL.dh, q)[-1][:3, :3] @ f
        for (_, f), (_, q, _) in zip(record.forces, _nearest(record))
    ]
    measured = robot.plan_measured[0].held_mass
    # what the bridge is for: the mean of what arrived is further off
    assert abs(held_mass(in_base, GRAVITY) - mass) > 3 * abs(measured - mass)


def _nearest(record):
    """The joint state recorded at each force sample's stamp."""
    joints = {round(t, 6): joint for joint in record.joints for t in [joint[0]]}
    return [joints[round(t, 6)] for t, _ in record.forces]


def test_a_perception_without_a_size_sends_the_size_as_not_measured():
    robot = WeighingRobot(0.35)
    robot.world.objects[0].size = np.zeros(3)
    robot.world.objects[0].grasp_position[2] = 0.09
    robot.decisions = [decision()]
    outcome, _, _ = run(robot)
    assert outcome.success, outcome.message
    (measured,) = robot.plan_measured
    assert measured.size is None and measured.held_mass is not None


def test_an_object_kept_in_the_hand_keeps_its_measurements():
    # refused at the decision: the object stays in the hand, weighed; the next goal reuses it all
    robot = WeighingRobot(0.5, seed=3)
    robot.decisions = [refusal("no_solution")]
    seq = ThrowSequence(robot, CFG, dict(DEFAULTS).__getitem__, wall_clock=lambda: robot.wall)
    outcome = asyncio.run(seq.run(Goal()))
    assert outcome.reason == "no_solution" and seq.holding
    first = robot.plan_measured[-1]
    assert first.held_mass == pytest.approx(0.5, abs=0.05)
    robot.decisions = [decision()]
    robot.trajectories.clear()
    outcome = asyncio.run(seq.run(Goal()))
    assert outcome.success and robot.sent()[0] == "to_ready", outcome.message
    again = robot.plan_measured[-1]
    assert again.held_mass == first.held_mass and again.grasp_width == first.grasp_width
    assert np.array_equal(again.size, first.size)
    # cancelled on the way to the ready pose: the mass is not measured then (the window ended
    # before the ready pose); the next goal weighs it on its own move to the ready pose
    robot = WeighingRobot(0.5, seed=4)
    robot.decisions = [decision()]
    seq, outcome = cancelled_on_the_way_to_ready(robot)
    assert outcome.reason == "cancelled" and robot.plan_measured == [] and seq.holding
    assert robot.recording is None  # the goal's end stopped the recording
    for _ in range(50):  # the hold, played out
        robot.step()
    outcome = asyncio.run(seq.run(Goal()))
    assert outcome.success, outcome.message
    (measured,) = robot.plan_measured
    samples = seq.timing["wrench_samples"]
    assert measured.held_mass == pytest.approx(0.5, abs=4 * _mass_sigma(samples))
    assert measured.grasp_width == pytest.approx(CAN_WIDTH)


# --- the refining decision (refine_lead) ---------------------------------------------------------
def refined_throw(*decisions, **params):
    """A throw with refine_lead on (the YAML's, or ``params``) and the policy's answers in
    order; returns (robot, outcome, sequence)."""
    robot = FakeRobot()
    robot.decisions = list(decisions)
    params.setdefault("refine_lead", REFINE)
    outcome, seq, _ = run(robot, **params)
    return robot, outcome, seq


def test_a_moving_basket_is_decided_again_at_the_throws_start_with_the_short_lead():
    """The first request asks the whole lead (0: the policy's own); its answer (a moving
    basket: start_slack 0) sets the throw's start pose; the arm goes there, the policy is asked
    again with refine_lead refine_ask_ahead before it arrives, and the throw plays that second
    answer, its kernel refine_lead after the second request."""
    first = decision()
    pan = first.pan + math.radians(3.0)
    second = decision(j_i=math.radians(-147.0), j_f=math.radians(-62.0), pan=pan)
    robot, outcome, seq = refined_throw(first, second)
    assert outcome.success, outcome.message
    lead = REFINE
    assert robot.plan_leads == [0.0, pytest.approx(lead)]
    assert robot.sent()[-3:] == ["to_throw_start", "wind-up+kernel", "home"]
    sent, _, to_start = robot.trajectories[-3]
    # the move ends at the first answer's kernel start posture (pan, j_i)
    pose, _ = KERNEL.sample(KernelParams(first.j_i, first.j_f, first.tau, first.t_r), first.pan, 0)
    assert to_start.end == pytest.approx(pose)
    second_request = robot.plan_requests[1]
    ahead = DEFAULTS["refine_ask_ahead"]
    assert second_request >= sent + to_start.duration - ahead - 1e-9
    assert seq.timing["kernel_start"] == pytest.approx(second_request + lead)
    assert seq.timing["decision"] == pytest.approx(second_request)
    # the second answer is the one thrown, from where the first left the arm
    assert (outcome.j_i, outcome.j_f, outcome.pan) == pytest.approx(
        (second.j_i, second.j_f, second.pan)
    )
    throw = robot.trajectories[-2][2]
    assert throw.positions[0] == pytest.approx(pose, abs=DEFAULTS["position_tolerance"])
    assert seq.timing["refine_attempts"] == 1


def test_the_refined_correction_is_planned_from_the_moves_end_as_it_comes():
    """The second request says where the arm will be (the first answer's j_i) and how far the
    correction's wind-up reaches in refine_lead - refine_ask_ahead - start_margin; the throw is
    planned from the move's end posture once the joint states put the arm there and settled,
    stamped start_margin later, not after the controller's result (here 0.1 s late)."""
    from throw_executor.planning import MotionPlanner, settings_from

    robot = FakeRobot()
    robot.result_lag = 0.1
    robot.arrival_lag = 0.03  # a controller behind its stamps: the arm there 0.03 s late ...
    robot.settle_time = 0.02  # ... and still moving for 0.02 s
    first = decision()
    second = decision(j_i=first.j_i + math.radians(4.0), pan=first.pan + math.radians(1.0))
    robot.decisions = [first, second]
    outcome, seq, _ = run(robot, refine_lead=REFINE)
    assert outcome.success, outcome.message
    (sent, _, to_start), (_, stamp, throw) = robot.trajectories[-3:-1]
    assert (to_start.name, throw.name) == ("to_throw_start", "wind-up+kernel")
    ahead, margin = DEFAULTS["refine_ask_ahead"], DEFAULTS["start_margin"]
    end = sent + to_start.duration
    # planned once the arm is there and settled (not before: a goal sent while it still moves
    # starts with a jump), not when the controller's result comes
    there = end + robot.arrival_lag + robot.settle_time
    assert stamp == pytest.approx(there + margin, abs=DT + 1e-9)
    assert throw.kernel_start == pytest.approx(
        REFINE - ahead - margin - (there - end), abs=DT + 1e-9
    )
    planner = MotionPlanner(CFG, settings_from(DEFAULTS.__getitem__))
    # the wind-up from the move's end posture to the second answer's start
    params = KernelParams(second.j_i, second.j_f, second.tau, second.t_r)
    wind = planner.windup(
        to_start.end, KERNEL.sample(params, second.pan, 0.0)[0], throw.kernel_start
    )
    assert throw.positions[: len(wind.positions)] == pytest.approx(wind.positions)
    reach = planner.windup_reach(1, REFINE - ahead - margin)
    assert robot.plan_starts == [None, (pytest.approx(first.j_i), pytest.approx(reach))]
    assert reach > math.radians(4.0)  # the correction asked fits, and was thrown
    assert seq.timing["refine_attempts"] == 1


def test_a_basket_at_rest_is_decided_once_whatever_refine_lead():
    """start_slack of all the lead: a target at rest is where it was at any start, nothing to
    refine: one request (the whole lead), the throw straight from the ready pose, its kernel as
    soon as the shortest wind-up allows within the whole lead (as without refining). A slack
    short of the whole lead is a moving target: decided again."""
    from throw_executor.planning import MotionPlanner, settings_from

    robot, outcome, seq = refined_throw(decision(start_slack=LEAD))
    assert outcome.success, outcome.message
    assert robot.plan_leads == [0.0]
    assert robot.sent()[-2:] == ["wind-up+kernel", "home"]
    (t_request,) = robot.plan_requests
    planner = MotionPlanner(CFG, settings_from(DEFAULTS.__getitem__))
    first = decision()
    start = robot.trajectories[-2][1]
    q_ready = robot.trajectories[-2][2].positions[0]
    shortest = planner.shortest_windup(
        q_ready, KernelParams(first.j_i, first.j_f, first.tau, first.t_r), first.pan
    )
    assert seq.timing["kernel_start"] == pytest.approx(max(start + shortest, t_request), abs=0.02)
    assert seq.timing["kernel_start"] < t_request + LEAD
    # a slack of only the short lead: the target moves in the whole lead, decided again
    robot, outcome, _ = refined_throw(decision(start_slack=REFINE), decision())
    assert outcome.success, outcome.message
    assert robot.plan_leads == [0.0, pytest.approx(REFINE)]


def test_a_refined_correction_over_a_speed_limit_moves_there_and_asks_again(monkeypatch):
    """A correction wind-up refused on a joint's speed limit (a stack run lost a throw so: the
    curve took shoulder_lift to 3.99 rad/s in the 0.4 s) is a correction that does not fit the
    short lead, as one too fast: the arm goes to that answer's start and asks again."""
    from throw_executor.planning import MotionPlanner, PlanError

    windup_and_kernel = MotionPlanner.windup_and_kernel
    refused = []

    def over_the_speed_limit_once(self, *args, **kwargs):
        if not refused:
            refused.append(True)
            raise PlanError("limits", "wind-up+kernel: point 0: over the speed limit")
        return windup_and_kernel(self, *args, **kwargs)

    monkeypatch.setattr(MotionPlanner, "windup_and_kernel", over_the_speed_limit_once)
    first = decision()
    robot, outcome, seq = refined_throw(first, decision(), decision())
    assert outcome.success, outcome.message
    assert refused and robot.plan_leads == [0.0] + [pytest.approx(REFINE)] * 2
    assert robot.sent()[-4:] == ["to_throw_start", "to_throw_start", "wind-up+kernel", "home"]
    assert seq.timing["refine_attempts"] == 2


def test_a_refined_answer_whose_kernel_is_over_a_limit_ends_the_goal_with_its_code():
    """Not a correction to move for: the answer's kernel itself over a joint's limit is refused
    with the planner's code, the object kept, the throw not sent."""
    first = decision()
    over = decision(tau=0.3, t_r=0.2)  # 90 deg of shoulder in 0.3 s: over its speed limit
    robot, outcome, _ = refined_throw(first, over, over)
    assert outcome.reason == "limits" and "speed limit" in outcome.message, outcome.message
    assert "wind-up+kernel" not in robot.sent()
    assert robot.sent().count("to_throw_start") == 1  # not moved for: refused at once


def test_a_refined_correction_too_wide_for_the_lead_moves_there_and_asks_again():
    """A second answer whose start is too far for refine_lead (the basket turned: 30 deg more
    wind-up) is not thrown: the arm goes to that answer's start and asks again; the third,
    near it, is thrown. With refine_attempts 2 and every answer far, the throw is decided once
    more with the whole lead, from where the arm is, and thrown."""
    first = decision()
    far = decision(j_i=math.radians(-120.0), j_f=math.radians(-40.0))
    robot, outcome, seq = refined_throw(first, far, far)
    assert outcome.success, outcome.message
    assert robot.plan_leads == [0.0] + [pytest.approx(REFINE)] * 2
    assert robot.sent()[-4:] == ["to_throw_start", "to_throw_start", "wind-up+kernel", "home"]
    assert seq.timing["refine_attempts"] == 2
    # every answer far from where the last one left the arm
    farther = decision(j_i=math.radians(-175.0), j_f=math.radians(-90.0), tau=1.5)
    assert seq.timing["refine_fell_back"] is False
    robot, outcome, seq = refined_throw(first, far, farther, farther, refine_attempts=2)
    assert outcome.success, outcome.message
    assert robot.plan_leads == [0.0] + [pytest.approx(REFINE)] * 2 + [0.0]
    assert robot.sent()[-4:] == ["to_throw_start", "to_throw_start", "wind-up+kernel", "home"]
    assert seq.timing["refine_fell_back"] is True
    assert seq.timing["kernel_start"] == pytest.approx(robot.plan_requests[-1] + LEAD)
    assert outcome.j_i == pytest.approx(farther.j_i)


# --- the seat compensation (seat_compensation) ------------------------------------------------
def flat_bar_throw(**params):
    """A 3 cm bar picked from the table as perception grasps it (its fingertips kept above the
    table: the TCP 1 cm above its top), thrown with decision()'s t_r 0.55 s. Returns (robot,
    outcome, sequence)."""
    from throw_core.objects import grasp_height

    robot = FakeRobot()
    bar = track(1, "unknown", size=(0.09, 0.055, 0.03))
    bar.grasp_position[2] = grasp_height(0.015, 0.03, CFG["robot"]["gripper"], floor=0.0)
    robot.world.objects[0] = bar
    robot.decisions = [decision()]
    outcome, seq, _ = run(robot, **params)
    return robot, outcome, seq


def test_a_flat_object_held_farther_out_than_in_training_is_released_to_land_the_same():
    """The bar sits 25 mm farther out along the arm than the training world would hold it: the
    release moves (the open command with it) to where the ballistic landing of its centre is the
    decision's with the training seat; switched off, it is thrown as decided."""
    from throw_core.ballistic import BallisticRelease

    robot, outcome, seq = flat_bar_throw(seat_compensation=True)
    assert outcome.success, outcome.message
    ballistic = BallisticRelease(KERNEL, CFG)
    d = decision()
    expected = ballistic.seat_release(d.params, d.pan, 0.0, 0.025, TRAINED)
    assert expected < d.t_r - 0.002  # sooner: a faster release would land long
    assert outcome.t_r == pytest.approx(expected)
    assert seq.timing["seat_shift"] == pytest.approx(expected - d.t_r)
    assert f"release moved {expected - d.t_r:+.3f} s for the seat" in outcome.message
    planned = seq.timing["kernel_start"] + expected + TRAINED
    assert outcome.release_planned == pytest.approx(planned)
    (open_,) = [g for g in robot.gripper if g[2] is not None and g[1] > 0.1]
    assert open_[2] == pytest.approx(planned - robot.latency, abs=1e-6)

    robot, outcome, seq = flat_bar_throw(seat_compensation=False)
    assert outcome.success and outcome.t_r == pytest.approx(d.t_r)
    assert "seat_shift" not in seq.timing and "for the seat" not in outcome.message


# --- the swing correction (swing_correction) ----------------------------------------------------
def swinging_throw(velocity, aimed_along_path=False, **params):
    """A throw at a basket tracked moving at ``velocity`` (the decision's start_slack 0: a moving
    target) on a WeighingRobot, whose arm plays the trajectories' samples. Returns (robot,
    outcome, sequence)."""
    robot = WeighingRobot(mass=0.35)
    robot.world.objects[1].velocity = np.asarray(velocity, dtype=float)
    robot.decisions = [decision(t_r=0.7, aimed_along_path=aimed_along_path)]
    params.setdefault("swing_correction", True)
    outcome, seq, _ = run(robot, **params)
    return robot, outcome, seq


def test_a_moving_basket_seen_late_turns_the_pan_during_the_swing_by_a_replacement():
    """Seen moving sideways when the turn is due, the basket is aimed at again: the throw is
    replaced, stamped as it was (joined while it plays), by one whose pan turns onto the aim
    rule for the basket seen then, from swing_correction's window to the release; before the
    window and in the shoulder it is the throw as decided."""
    robot, outcome, seq = swinging_throw((0.0, 0.25, 0.0))
    assert outcome.success, outcome.message
    assert robot.sent()[-3:] == ["wind-up+kernel", "swing correction", "home"]
    (_, stamp, throw), (sent_at, restamp, turned) = robot.trajectories[-3:-1]
    assert restamp == stamp and seq.timing["swing"] == "turned"
    assert f"swing correction {seq.timing['swing_turn']:+.4f} rad" in outcome.message
    swing = SwingCorrection.from_config(CFG)
    kernel_start = stamp + throw.kernel_start
    window = swing.window(0.7 + TRAINED)
    asked = kernel_start + window[0] - DEFAULTS["swing_look_ahead"]
    assert sent_at == pytest.approx(asked, abs=2 * DT)
    seen = robot.world.stamp - kernel_start  # the world model's stamp when it was asked
    pan = decision().pan
    target = swing.target_pan(KERNEL, 0.7, pan, robot.world.objects[1].position,
                              robot.world.objects[1].velocity, seen)  # fmt: skip
    assert abs(target - pan) > 0.01 and seq.timing["swing_turn"] == pytest.approx(target - pan)
    assert turned.times[0] > sent_at - stamp  # only samples still ahead
    same = np.isin(throw.times, turned.times)
    k = turned.times - throw.kernel_start
    release = np.argmin(np.abs(k - window[1]))
    assert turned.positions[release, 0] == pytest.approx(target, abs=1e-3)
    assert turned.velocities[release, 0] == pytest.approx(0.0, abs=0.05)
    before = k < window[0]
    assert np.allclose(turned.positions[before], throw.positions[same][before])
    assert np.allclose(turned.positions[:, 1:], throw.positions[same][:, 1:])  # the swing kept
    assert robot.q[0] != pytest.approx(pan, abs=0.01)  # the arm went on to the turned end


def test_a_basket_seen_farther_along_the_throw_moves_the_release_and_its_open_command():
    """The decision aimed at the basket at rest (its state says where); when the turn is due the
    basket is seen moving away along the throw: the release moves (throw_core SwingCorrection's
    range), the open command is sent again for the moved moment, the pan's turn ends at rest
    there, and the outcome reports the moved release."""
    robot = WeighingRobot(mass=0.35)
    heading = np.asarray(BASKET) / np.linalg.norm(BASKET)
    robot.world.objects[1].velocity = np.array([*(0.1 * heading), 0.0])
    goal = np.array([*BASKET, CFG["throw"]["analytic"]["target_height"]])
    ready = math.radians(CFG["throw"]["kernel"]["ready_shoulder_deg"])
    state = pre_throw_state(KERNEL, ready, goal, np.zeros(3))
    robot.decisions = [decision(t_r=0.7, state=state)]
    outcome, seq, _ = run(robot, swing_correction=True)
    assert outcome.success, outcome.message
    shift = seq.timing["release_shift"]
    assert shift != 0.0 and abs(shift) <= SwingCorrection.from_config(CFG).max_release_shift
    assert f"release moved {shift:+.3f} s" in outcome.message
    opens = [(sent_at, at) for sent_at, opening, at in robot.gripper if at is not None]
    (_, first), (moved_at, moved) = opens[-2:]
    assert moved == pytest.approx(first + shift) and moved_at < first  # sent before either
    assert outcome.release_commanded == pytest.approx(moved)
    kernel_start = seq.timing["kernel_start"]
    assert outcome.release_planned == pytest.approx(kernel_start + 0.7 + shift + TRAINED)
    if "swing correction" in robot.sent():  # the pan turned too: it ends at rest at the release
        turned = robot.trajectories[-2][2]
        k = turned.times - turned.kernel_start
        at = np.argmin(np.abs(k - (0.7 + shift + TRAINED)))
        assert turned.velocities[at, 0] == pytest.approx(0.0, abs=0.05)
    # without the decision's state the range is not known: the pan alone turns
    robot = WeighingRobot(mass=0.35)
    robot.world.objects[1].velocity = np.array([*(0.1 * heading), 0.0])
    robot.decisions = [decision(t_r=0.7)]
    outcome, seq, _ = run(robot, swing_correction=True)
    assert outcome.success and "release_shift" not in seq.timing


def test_no_swing_correction_for_a_basket_where_the_decision_aimed_or_when_switched_off():
    for velocity, params, why, along_path in (
        ((0.0, 0.0, 0.0), {}, "no turn", False),  # at rest where it was aimed at
        ((0.0, 0.25, 0.0), {"swing_correction": False}, "off", False),
        # aimed along a to-and-fro path: a constant-velocity look would undo its reversal
        ((0.0, 0.25, 0.0), {}, "off: the aim followed the basket's path", True),
    ):
        robot, outcome, seq = swinging_throw(velocity, along_path, **params)
        assert outcome.success, outcome.message
        assert "swing correction" not in robot.sent() and seq.timing["swing"].startswith(why)
        # the result says why a moving basket's throw was left alone
        assert ("no swing correction (" + why in outcome.message) == (why != "off")


def test_a_basket_lost_when_the_turn_is_due_leaves_the_throw_as_decided():
    robot = WeighingRobot(mass=0.35)
    robot.world.objects[1].velocity = np.array([0.0, 0.25, 0.0])
    robot.decisions = [decision(t_r=0.7)]
    robot.events.append(
        (
            lambda r: r.motion is not None and r.motion[2] == "wind-up+kernel",
            lambda r: setattr(r.world, "basket_tracked", False),
        )
    )
    outcome, seq, _ = run(robot, swing_correction=True)
    assert outcome.success and "swing correction" not in robot.sent()
    assert seq.timing["swing"].startswith("not corrected")
