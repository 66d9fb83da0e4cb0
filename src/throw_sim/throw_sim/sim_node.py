"""sim_node: the PyBullet throwing world as a ROS 2 node (a thin adapter over SimRunner).

Publishes /clock (sim time), the camera's colour (rgb8) and depth (32FC1, metres, REP 118)
images with CameraInfo, /joint_states, and each throw's ground-truth outcome on
/sim/throw_outcome (for evaluation only). Follows trajectory_msgs/JointTrajectory on
/arm/joint_trajectory (refusing, with a logged error and no motion, anything beyond the UR5e's
limits), takes the fingers' commands on /gripper/command (stamped: the sim profile's executor
and the gripper controller's process, throw_sim/gripper_controller.py), and starts episodes on
/sim/start_episode.
Counts what it took and refused since it started on /diagnostics (diagnostic_msgs, once a sim
second). It also presents itself as a real cell does (throw_sim/ur_driver.py, always on): the
scaled_joint_trajectory_controller's FollowJointTrajectory action and controller state, speed
scaling, the flange F/T sensor's wrench, and /tf,
/tf_static and /robot_description from the committed URDF (docs/interfaces.md).
The camera renders in a worker process of its own (throw_sim/render_worker.py, ``camera_worker``):
at each camera moment the node hands it a snapshot of the scene and steps on, and publishes the
frame when it is back, stamped with its capture time, as a real camera delivers a frame some ms
after its exposure; a frame whose moment comes while the worker still renders the last one is
dropped and counted (/diagnostics, "sim_node: camera"). In sim_node's own thread a render held the
physics and every callback (a gripper command, the UR driver's goals) for ~15-35 ms: pybullet
holds the GIL through it. At real_time_factor 0 the node waits for the worker instead of dropping.
Parameters: SPECS below says what each is; their defaults are config/sim_node.yaml, read also
when the node starts without --params-file.
"""

from __future__ import annotations

import array
import collections
import json
import math
import sys
import time
from collections.abc import Callable

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rclpy.qos import (
    QoSDurabilityPolicy,
    QoSProfile,
    QoSReliabilityPolicy,
    qos_profile_sensor_data,
)
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory

from throw_interfaces.msg import GripperCommand, ThrowOutcome
from throw_interfaces.srv import StartEpisode

from throw_core.node_main import run_node
from throw_core.config import ConfigError, load_config, load_randomization, resolve_object_set
from throw_core.parameters import Spec, declare_all
from throw_core.ros_time import to_time as stamp
from .render_worker import CameraWorker, WorkerGone, add_image_noise, no_return, snapshot
from .sim_runner import SIM_BASKET_MOTIONS, CommandError, SimRunner
from .ur_driver import URDriver

OPTICAL_FRAME = "camera_color_optical_frame"  # depth is registered to colour: one frame
# wall s the last step may lag the pace line and the sim still count as keeping pace: a chunk,
# a camera render and a late timer tick
PACE_SLACK = 0.1


BASKET_MOTIONS = SIM_BASKET_MOTIONS

# What each parameter is; its default is in config/sim_node.yaml (throw_core.parameters).
SPECS = {
    "real_time_factor": Spec("sim seconds per wall second; 0 = as fast as possible", 0.0, 100.0),
    "camera_rate": Spec("camera frames per second of sim time", 0.1, 120.0),
    "image_width": Spec("image width (px)", 16, 4096, read_only=True, integer=True),
    "image_height": Spec("image height (px)", 16, 4096, read_only=True, integer=True),
    "clock_rate": Spec(
        "/clock messages per second of sim time (at most one per physics step)", 1.0, 240.0
    ),
    "camera_drop": Spec(
        "share of camera frames not published, at random (fault injection)", 0.0, 1.0
    ),
    "camera_worker": Spec(
        "render the camera in a worker process of its own (a mirror of the scene; the frame is "
        "published when it is back, stamped with its capture time); false: in the node's "
        "thread, which holds the physics and every callback for the render",
        read_only=True,
    ),
    "max_wall_per_tick": Spec(
        "wall s of physics stepping per timer callback before the node serves its other "
        "callbacks (a gripper or trajectory goal waits up to this long)",
        0.001,
        1.0,
    ),
    "joint_state_rate": Spec("joint state messages per second of sim time", 1.0, 240.0),
    "gripper_latency": Spec("s from a gripper command to the fingers acting on it", 0.0, 1.0),
    "object_set": Spec(
        "objects an episode draws from (from the next episode on): seen, unseen, all, "
        "procedural, procedural_test, names, or a path to an objects file; /sim/start_episode's "
        "object names resolve in it (a file's: its own objects)"
    ),
    "start_task": Spec(
        "start an episode of this task at launch (0 = none)", 0, 3, read_only=True, integer=True
    ),
    "start_seed": Spec("seed of that first episode", read_only=True),
    "randomization": Spec(
        "domain randomisation profile of config/randomization.yaml, drawn per "
        "episode (object physics, gripper latency, basket speed, image noise); "
        "none = off"
    ),
    "basket_motion": Spec(
        "a moving basket (Task 2): back_and_forth or hand (pushed by a person: stops, turns, "
        "speed changes; config/basket_motion.yaml) from the episode's start; straight on at "
        "constant speed from the episode's start (straight) or from /sim/move_basket "
        "(on_trigger)"
    ),
    "basket_lead_in": Spec(
        "s (straight, on_trigger): the basket reaches its sampled start this long after it "
        "sets off",
        0.0,
        10.0,
    ),
    "basket_late_start": Spec(
        "straight, on_trigger: a basket whose waiting spot was pulled in (heading away from "
        "the robot) sets off that much later, passing its start basket_lead_in after the "
        "trigger; false: it sets off at once and passes its start sooner"
    ),
    # The UR driver's interfaces (throw_sim/ur_driver.py)
    "speed_scaling": Spec(
        "the speed slider: the trajectory clock runs at this share of sim time "
        "(published x 100 on /speed_scaling_state_broadcaster/speed_scaling)",
        0.0,
        1.0,
    ),
    "controller_state_rate": Spec(
        "Hz of sim time: controller_state and speed_scaling", 1.0, 240.0
    ),
    "action_monitor_rate": Spec("Hz of sim time: action feedback", 1.0, 240.0),
    "goal_position_tolerance": Spec(
        "rad, default goal tolerance per joint (0 = unchecked)", 0.0, 10.0
    ),
    "path_position_tolerance": Spec(
        "rad, default path tolerance per joint (0 = unchecked)", 0.0, 10.0
    ),
    "stopped_velocity_tolerance": Spec(
        "rad/s: at the goal the joints move slower than this (0 = unchecked)", 0.0, 10.0
    ),
    "interpolate_from_desired_state": Spec(
        "true: a trajectory replacing the playing one is joined from the last commanded state "
        "(joint_trajectory_controller's parameter of this name), false: from the measured one"
    ),
    "goal_time_tolerance": Spec(
        "s after the trajectory's end to reach the goal tolerances (0 = wait as long as it takes)",
        0.0,
        60.0,
    ),
    "force_noise_std": Spec("N, standard deviation of the F/T sensor's force noise", 0.0, 50.0),
    "torque_noise_std": Spec("N m, standard deviation of its torque noise", 0.0, 10.0),
    "held_object_log": Spec(
        "evaluation only: a file each release appends one JSON line to (the held object's "
        "pose in the TCP frame from the grasp to the release, the arm's joint states before "
        "it, the release velocities: sim_runner.HeldRecord); empty = off",
        read_only=True,
    ),
}


class SimNode(Node):
    """The simulated world, its camera and its robot's controller, paced to the wall clock."""

    def __init__(self, **kwargs):
        super().__init__("sim_node", **kwargs)
        declare_all(self, SPECS)
        # The YAML's values pass through the same checks as a value set while running.
        for name in ("basket_motion", "randomization"):
            why = self._refusal(name, self._param(name))
            if why is not None:
                raise ConfigError(f"sim_node parameter {why}")
        self.add_on_set_parameters_callback(self._on_set_parameters)

        cfg = load_config()
        try:
            objects = resolve_object_set(cfg["objects"], self._param("object_set"))
        except ConfigError as exc:
            raise ConfigError(f"sim_node parameter object_set: {exc}") from None
        self.runner = SimRunner(
            cfg,
            gripper_latency=self._param("gripper_latency"),
            object_set=self._param("object_set"),
            randomization=self._param("randomization"),
            resolved_objects=objects,
        )
        self.held_log = self._param("held_object_log")
        self.runner.record_held = bool(self.held_log)
        self.width, self.height = self._param("image_width"), self._param("image_height")
        self.intrinsics = self.runner.world.camera_intrinsics(self.width, self.height)
        self.far = float(self.runner.cfg["scene"]["camera"]["far"])
        # the camera's own counts and, since the last diagnostics, its frames' render times and
        # delays (wall s from the snapshot to the frame back)
        self.camera_counts = collections.Counter(
            {k: 0 for k in ("frames_published", "frames_dropped_busy", "frames_dropped_fault")}
        )
        self.frame_times: list[tuple[float, float]] = []
        self.camera = None
        if self._param("camera_worker"):
            try:
                self.camera = CameraWorker(
                    self.runner.cfg,
                    self.width,
                    self.height,
                    seed=[int(self._param("start_seed")), 0xCA],
                )
            except (WorkerGone, OSError) as exc:  # the sim runs on, rendering in its thread
                self.get_logger().error(f"camera: {exc}; rendering in the node's thread")
                self.camera_counts["worker_failures"] += 1
        latched = QoSProfile(
            depth=100,
            reliability=QoSReliabilityPolicy.RELIABLE,
            durability=QoSDurabilityPolicy.TRANSIENT_LOCAL,
        )
        self.clock_pub = self.create_publisher(Clock, "/clock", 10)
        self.rgb_pub = self.create_publisher(
            Image, "/camera/color/image_raw", qos_profile_sensor_data
        )
        self.depth_pub = self.create_publisher(
            Image, "/camera/depth/image_raw", qos_profile_sensor_data
        )
        self.info_pub = self.create_publisher(
            CameraInfo, "/camera/color/camera_info", qos_profile_sensor_data
        )
        self.depth_info_pub = self.create_publisher(
            CameraInfo, "/camera/depth/camera_info", qos_profile_sensor_data
        )
        self.joint_pub = self.create_publisher(JointState, "/joint_states", 10)
        self.outcome_pub = self.create_publisher(ThrowOutcome, "/sim/throw_outcome", latched)
        self.diagnostics_pub = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        # since this start: a soak reads the controller's refusals here instead of grepping logs
        self.counts = collections.Counter(
            {
                k: 0
                for k in (
                    "trajectories_played",
                    "trajectories_refused",
                    "gripper_commands",
                    "gripper_commands_refused",
                    "gripper_commands_late",
                    "episodes",
                    "episodes_refused",
                    "outcomes",
                    "trajectory_goals",
                    "trajectory_goals_rejected",
                )
            }
        )
        self.next_diagnostics = 0.0
        self.create_subscription(JointTrajectory, "/arm/joint_trajectory", self._on_trajectory, 10)
        self.create_subscription(GripperCommand, "/gripper/command", self._on_gripper, 10)
        self.create_service(StartEpisode, "/sim/start_episode", self._on_start_episode)
        self.create_service(Trigger, "/sim/stop_arm", self._on_stop_arm)
        # evaluation: the basket sets off
        self.create_service(Trigger, "/sim/move_basket", self._on_move_basket)
        self.next_camera = 0.0
        self.next_clock = 0.0
        self.noise_rng = np.random.default_rng(self._param("start_seed"))
        self.next_joint_state = 0.0
        self.episode = 0
        self.object_name = ""
        self.wall_origin, self.sim_origin = time.monotonic(), self.runner.time
        self.last_step_wall = self.wall_origin
        self.last_frame_stamp: float | None = None  # sim s of the last frame published
        # A test harness's pace: while this returns True the clock stands (no step, no /clock)
        # and the pacing restarts from where it stood. None in every launched node.
        self.hold_clock: Callable[[], bool] | None = None
        # ur_robot_driver's interfaces, always on
        self.ur = URDriver(self, self.runner, self._param, self.counts, self.arrival_time)
        self.ur.set_speed_scaling(self._param("speed_scaling"))
        if self._param("start_task"):
            info = self.runner.start_episode(
                self._param("start_task"), seed=self._param("start_seed")
            )
            self.episode, self.object_name = info["episode"], info["object_name"]
        self.timer = self.create_timer(0.005, self._tick)
        self.get_logger().info(
            f"sim_node up: {self.width}x{self.height} camera at {self._param('camera_rate')} Hz, "
            f"real-time factor {self._param('real_time_factor')}"
        )

    # --- parameters -----------------------------------------------------------------------------
    def _param(self, name):
        return self.get_parameter(name).value

    @staticmethod
    def _refusal(name: str, value) -> str | None:
        """Why ``value`` is not acceptable for parameter ``name`` (None: it is)."""
        if name in SPECS:
            why = SPECS[name].check(name, value)
            if why is not None:
                return why
        if name == "basket_motion" and value not in BASKET_MOTIONS:
            return f"basket_motion must be one of {', '.join(BASKET_MOTIONS)}, got {value!r}"
        if name == "randomization":
            try:
                load_randomization(value)
            except ConfigError as exc:
                return str(exc)
        return None

    def _on_set_parameters(self, params) -> SetParametersResult:
        object_sets = {}  # a new object set, loaded and checked here, taken below
        for p in params:
            why = self._refusal(p.name, p.value)
            if why is None and p.name == "object_set" and hasattr(self, "runner"):
                try:
                    object_sets[p.value] = resolve_object_set(self.runner.catalog, p.value)
                except ConfigError as exc:
                    why = f"object_set: {exc}"
            if why is not None:
                return SetParametersResult(successful=False, reason=why)
        for p in params:
            if p.name == "object_set" and p.value in object_sets:  # from the next episode on
                self.runner.use_object_set(p.value, object_sets[p.value])
            if p.name == "randomization" and hasattr(self, "runner"):  # from the next episode on
                self.runner.randomization = load_randomization(p.value)
            if p.name == "gripper_latency" and hasattr(self, "runner"):
                self.runner.gripper_latency = self.runner.nominal_gripper_latency = float(p.value)
            if p.name == "speed_scaling" and hasattr(self, "ur"):
                self.ur.set_speed_scaling(float(p.value))
            if p.name == "real_time_factor":  # restart the pacing from here
                self.wall_origin = time.monotonic()
                self.sim_origin = self.runner.time if hasattr(self, "runner") else 0.0
        return SetParametersResult(successful=True)

    # --- commands -------------------------------------------------------------------------------
    def _on_trajectory(self, msg: JointTrajectory):
        points = [
            (
                p.time_from_start.sec + p.time_from_start.nanosec * 1e-9,
                list(p.positions),
                list(p.velocities) or None,
            )
            for p in msg.points
        ]
        start = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        if self.runner.record_held and points:  # evaluation only: what arrived, and when
            self.runner.held_records.append(
                {
                    "received": "trajectory",
                    "time": self.runner.time,
                    "episode": self.runner.episode_count,
                    "stamp": start,
                    "points": len(points),
                    "duration": points[-1][0],
                    "end": [round(v, 5) for v in points[-1][1]],
                    "q": [round(float(v), 5) for v in self.runner.arm_positions()],
                }
            )
        try:
            self.runner.command_trajectory(
                list(msg.joint_names), points, start_time=start if start > 0 else None
            )
        except CommandError as exc:
            self.counts["trajectories_refused"] += 1
            self.get_logger().error(f"trajectory refused, the arm does not move: {exc}")
            return
        self.counts["trajectories_played"] += 1

    def _on_gripper(self, msg: GripperCommand):
        try:
            at = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
            self.runner.command_gripper(msg.position, msg.max_effort, at=at if at > 0 else None)
        except CommandError as exc:
            self.counts["gripper_commands_refused"] += 1
            self.get_logger().error(f"gripper command refused: {exc}")
            return
        self.counts["gripper_commands"] += 1
        late = self.runner.time - (at + self.runner.gripper_latency)
        if at > 0 and late > 0:  # taken in after it was due: the fingers act that much late
            self.counts["gripper_commands_late"] += 1
            self.get_logger().warning(
                f"gripper command stamped {at:.4f} s taken in at {self.runner.time:.4f} s, "
                f"{1000 * late:.1f} ms after its latency ({1000 * self.runner.gripper_latency:.0f}"
                " ms) was up: the fingers act late by that"
            )

    def _on_start_episode(self, request, response):
        try:
            custom = request.custom_basket
            info = self.runner.start_episode(
                int(request.task),
                request.object_name,
                request.object_set or None,
                int(request.seed),
                basket_position=(request.basket_position.x, request.basket_position.y)
                if custom
                else None,
                basket_velocity=(request.basket_velocity.x, request.basket_velocity.y)
                if custom
                else None,
                basket_motion=self._param("basket_motion"),
                basket_lead_in=self._param("basket_lead_in"),
                basket_late_start=self._param("basket_late_start"),
            )
        except (CommandError, ConfigError, ValueError) as exc:
            response.success, response.message = False, str(exc)
            self.counts["episodes_refused"] += 1
            self.get_logger().error(f"start_episode refused: {exc}")
            return response
        self.counts["episodes"] += 1
        self.episode, self.object_name = info["episode"], info["object_name"]
        response.success, response.episode, response.object_name = (
            True,
            info["episode"],
            info["object_name"],
        )
        spec = info["spec"]
        response.truth = json.dumps(
            {
                "randomization": info["randomization"],
                "basket": {
                    "xy": list(spec.basket_xy),
                    "velocity": list(spec.basket_velocity),
                    "half_length": spec.basket_path_half_length,
                    "start_time": self.runner.clock_offset,
                    "motion": spec.basket_motion,
                    "hand_seed": spec.hand_seed,
                },
            },
            sort_keys=True,
        )
        response.message = f"episode {info['episode']}: task {request.task}, {info['object_name']}"
        self.get_logger().info(response.message)
        return response

    def _on_move_basket(self, request, response):
        response.success = self.runner.move_basket()
        response.message = "basket moving" if response.success else "no basket waiting to move"
        return response

    def _on_stop_arm(self, request, response):
        self.runner.stop_arm()
        response.success, response.message = True, "arm holding where it is"
        return response

    # --- the clock ------------------------------------------------------------------------------
    def arrival_time(self) -> float:
        """The sim time of now, for a command arriving now.

        The physics runs in chunks (a timer tick, a camera render), so the last step lies up to a
        chunk behind now; a command that arrives between chunks belongs at now, as on a robot.
        While the sim keeps its real-time factor (the last step within ``PACE_SLACK`` of the pace
        line: it catches up at the next tick), now is the pace line, where the wall clock says
        the sim is and where the /clock ticks' least delayed ones put it for their listeners. A
        sim that cannot keep pace lags the line by up to 0.5 s before re-basing, and its ticks
        tell their listeners that lag: now is then the last step moved on by the wall time since
        it was computed. At real_time_factor 0 (as fast as it can) there is no wall clock to
        follow: the last step."""
        rtf = self._param("real_time_factor")
        if rtf == 0:
            return self.runner.time
        now = time.monotonic()
        paced = self.sim_origin + (now - self.wall_origin) * rtf
        if paced - self.runner.time <= PACE_SLACK * rtf:
            return max(self.runner.time, paced)
        return self.runner.time + (now - self.last_step_wall) * rtf

    def _tick(self):
        rtf = self._param("real_time_factor")
        self._collect_frame()
        if self.hold_clock is not None and self.hold_clock():
            self.wall_origin, self.sim_origin = time.monotonic(), self.runner.time
            return
        deadline = time.monotonic() + self._param("max_wall_per_tick")
        target = (
            math.inf if rtf == 0 else self.sim_origin + (time.monotonic() - self.wall_origin) * rtf
        )
        dt = self.runner.world.dt
        stepped = False
        while self.runner.time + dt <= target and time.monotonic() < deadline:
            self.runner.step()
            stepped = True
            now = self.runner.time
            self.ur.on_step(now)
            if now + 1e-9 >= self.next_clock:
                self.clock_pub.publish(Clock(clock=stamp(now)))
                self.next_clock += 1.0 / self._param("clock_rate")
            if now + 1e-9 >= self.next_joint_state:
                self._publish_joint_state(now)
                self.next_joint_state += 1.0 / self._param("joint_state_rate")
            self._collect_frame()
            if now + 1e-9 >= self.next_camera:
                self._camera_moment(now, rtf)
                self.next_camera += 1.0 / self._param("camera_rate")
            outcome = self.runner.poll_outcome()
            if outcome is not None:
                self._publish_outcome(outcome, now)
            while self.runner.held_records:
                with open(self.held_log, "a") as f:
                    f.write(json.dumps(self.runner.held_records.popleft()) + "\n")
            if now + 1e-9 >= self.next_diagnostics:
                self._publish_diagnostics(now)
                self.next_diagnostics += 1.0
        if stepped:
            self.last_step_wall = time.monotonic()
        if rtf > 0 and target - self.runner.time > 0.5:
            # Rendering cannot keep up: do not race to catch up, let sim time run slower.
            self.wall_origin, self.sim_origin = time.monotonic(), self.runner.time

    def _publish_joint_state(self, now: float):
        names, positions, velocities, efforts = self.runner.joint_state()
        msg = JointState(name=names, position=positions, velocity=velocities, effort=efforts)
        msg.header.stamp = stamp(now)
        msg.header.frame_id = "base_link"
        self.joint_pub.publish(msg)
        self.ur.publish_with_joint_states(now, names, positions)

    def _camera_info(self, now: float) -> CameraInfo:
        k = self.intrinsics
        info = CameraInfo(
            width=self.width, height=self.height, distortion_model="plumb_bob", d=[0.0] * 5
        )
        info.k = [k["fx"], 0.0, k["cx"], 0.0, k["fy"], k["cy"], 0.0, 0.0, 1.0]
        info.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        info.p = [k["fx"], 0.0, k["cx"], 0.0, 0.0, k["fy"], k["cy"], 0.0, 0.0, 0.0, 1.0, 0.0]
        info.header.stamp = stamp(now)
        info.header.frame_id = OPTICAL_FRAME
        return info

    # --- the camera -----------------------------------------------------------------------------
    def _camera_moment(self, now: float, rtf: float):
        """A camera moment at sim time ``now``: a frame rendered in the worker (its snapshot taken
        now), or here when there is no worker; dropped at random (``camera_drop``) or while the
        worker still renders the last one (at real_time_factor 0: waited for)."""
        if self._param("camera_drop") > 0 and self.noise_rng.random() < self._param("camera_drop"):
            self.camera_counts["frames_dropped_fault"] += 1
            return  # a lost frame (not even rendered)
        if self.camera is None:
            self._render_here(now)
            return
        if self.camera.busy and rtf == 0:
            self._collect_frame(wait=30.0)  # as fast as possible: as fast as the camera goes
        if self.camera is None:  # it died meanwhile
            self._render_here(now)
            return
        try:
            if not self.camera.submit(snapshot(self.runner.world, self._noise_std()), now):
                self.camera_counts["frames_dropped_busy"] += 1
        except WorkerGone as exc:
            self._worker_gone(exc)
            self._render_here(now)

    def _collect_frame(self, wait: float = 0.0):
        """Publish the worker's frame if it is back (waiting up to ``wait`` wall s for it)."""
        if self.camera is None or not self.camera.busy:
            return
        try:
            frame = self.camera.poll(wait)
        except WorkerGone as exc:
            self._worker_gone(exc)
            return
        if frame is not None:
            self.frame_times.append((frame.render_seconds, frame.delay_seconds))
            self._publish_frame(frame.stamp, frame.rgb, frame.depth)

    def _worker_gone(self, exc: Exception):
        self.get_logger().error(f"camera: {exc}; rendering in the node's thread from now on")
        self.camera_counts["worker_failures"] += 1
        self.camera.close()
        self.camera = None

    def _render_here(self, now: float):
        """Render in this thread (no worker), add the episode's noise and publish."""
        rgb, depth = self.runner.world.render(self.width, self.height)
        rgb, depth = self._noisy(rgb, depth)
        colour = array.array("B", np.ascontiguousarray(rgb).tobytes())
        depth = array.array("B", no_return(depth, self.far).tobytes())
        self._publish_frame(now, colour, depth)

    def _publish_frame(self, captured: float, colour: array.array, depth: array.array):
        """Colour (rgb8), depth (32FC1 m, NaN: no return) and camera info, stamped ``captured``.
        ``colour`` and ``depth``: the pixels' bytes (array('B') goes into the message as it is;
        a bytes or list value is checked element by element)."""
        header_stamp = stamp(captured)
        colour_msg = Image(
            height=self.height,
            width=self.width,
            encoding="rgb8",
            is_bigendian=0,
            step=3 * self.width,
            data=colour,
        )
        depth_msg = Image(
            height=self.height,
            width=self.width,
            encoding="32FC1",
            is_bigendian=0,
            step=4 * self.width,
            data=depth,
        )
        for msg in (colour_msg, depth_msg):
            msg.header.stamp = header_stamp
            msg.header.frame_id = OPTICAL_FRAME
        info = self._camera_info(captured)
        self.rgb_pub.publish(colour_msg)
        self.depth_pub.publish(depth_msg)
        self.info_pub.publish(info)
        self.depth_info_pub.publish(info)
        self.camera_counts["frames_published"] += 1
        self.last_frame_stamp = captured

    def _noise_std(self) -> tuple[float, float]:
        """The episode's drawn image noise (randomisation): rgb levels, depth m, per pixel."""
        draws = self.runner.draws
        return draws.get("rgb_noise_std", 0.0), draws.get("depth_noise_std", 0.0)

    def _noisy(self, rgb, depth):
        """``rgb`` and ``depth`` with the episode's drawn image noise."""
        return add_image_noise(rgb, depth, *self._noise_std(), self.noise_rng)

    def _camera_status(self) -> DiagnosticStatus:
        """The camera's counts since the start, and its frames' render times and delays since
        the last diagnostics (ms, median and max)."""
        values = [KeyValue(key=k, value=str(v)) for k, v in sorted(self.camera_counts.items())]
        values.append(KeyValue(key="worker", value="on" if self.camera is not None else "off"))
        if self.frame_times:
            render, delay = (1e3 * np.asarray(v) for v in zip(*self.frame_times))
            for name, v in (("render_ms", render), ("delay_ms", delay)):
                values.append(KeyValue(key=f"{name}_median", value=f"{np.median(v):.1f}"))
                values.append(KeyValue(key=f"{name}_max", value=f"{np.max(v):.1f}"))
        self.frame_times = []
        dropped = self.camera_counts["frames_dropped_busy"]
        return DiagnosticStatus(
            level=DiagnosticStatus.OK,
            name="sim_node: camera",
            hardware_id="camera_sim",
            message=f"{dropped} frames dropped (render worker busy) since start"
            if dropped
            else "ok",
            values=values,
        )

    def _publish_diagnostics(self, now: float):
        refused = sum(
            self.counts[k]
            for k in (
                "trajectories_refused",
                "gripper_commands_refused",
                "trajectory_goals_rejected",
            )
        )
        status = DiagnosticStatus(
            level=DiagnosticStatus.WARN if refused else DiagnosticStatus.OK,
            name="sim_node: controller",
            hardware_id="ur5e_sim",
            message=f"{refused} commands refused since start" if refused else "ok",
            values=[KeyValue(key=k, value=str(v)) for k, v in sorted(self.counts.items())],
        )
        msg = DiagnosticArray(status=[status, self._camera_status()])
        msg.header.stamp = stamp(now)
        self.diagnostics_pub.publish(msg)

    def _publish_outcome(self, outcome, now: float):
        msg = ThrowOutcome(
            episode=self.episode,
            object_name=self.object_name,
            success=outcome.success,
            obstacle_contact=outcome.obstacle_contact,
            category=outcome.category,
        )
        msg.header.stamp = stamp(now)
        msg.header.frame_id = "base_link"
        for field, value in (
            ("final_position", outcome.final_position),
            ("landing_point", outcome.landing_point),
            ("goal_position", outcome.goal_position),
        ):
            point = getattr(msg, field)
            if value is not None:
                point.x, point.y, point.z = (float(v) for v in value[:3])
        msg.flight_time = float(outcome.flight_time if outcome.flight_time is not None else -1.0)
        msg.release_time = float(
            outcome.release_time if outcome.release_time is not None else -1.0
        )
        if outcome.release_velocity is not None:
            msg.release_velocity.x, msg.release_velocity.y, msg.release_velocity.z = map(
                float, outcome.release_velocity
            )
        self.outcome_pub.publish(msg)
        self.counts["outcomes"] += 1
        self.get_logger().info(f"throw outcome: {outcome.category}")

    def destroy_node(self):
        """Take the UR driver's action servers down (if they were made), end the camera's render
        worker, close the simulation, then destroy the node."""
        if hasattr(self, "ur"):
            self.ur.destroy()
        if getattr(self, "camera", None) is not None:
            self.camera.close()
            self.camera = None
        self.runner.close()
        super().destroy_node()


def main(args=None):
    """Run the node until Ctrl-C or an external shutdown; always destroy it and shut down
    (throw_core.node_main: a bad configuration ends it with its message and exit code 1)."""
    return run_node(SimNode, "sim_node", args)


if __name__ == "__main__":
    sys.exit(main())
