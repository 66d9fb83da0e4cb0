"""The PyBullet throwing world: UR5e + gripper on a table, basket, obstacle, objects (ROS-free).

One ``ThrowWorld`` owns one physics client (DIRECT by default). ``setup`` lays out an episode,
``throw`` plays the kernel, lets go when the fingers open and watches the object until it comes
to rest, and returns an ``Outcome``. Everything the world knows is ground truth: only the env's
reward, the sim node and evaluation read it.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import sys
from dataclasses import asdict, dataclass, field

import numpy as np

from throw_core.basket_motion import HandMotion, basket_travel  # noqa: F401 (its old home)
from throw_core.kernel import PAN, SHOULDER, KernelParams, ThrowKernel, quintic_scalar
from throw_core.objects import (  # noqa: F401 (old home of object_extent)
    DEFAULT_ROLLING_FRICTION,
    DEFAULT_SPINNING_FRICTION,
    grasp_point,
    grasp_width,
    object_extent,
)
from .robot_model import camera_optical_pose, urdf_path


@contextlib.contextmanager
def _c_banners_silenced():
    """pybullet's C code prints banners ("pybullet build time" on fd 2, "argv[0]=" on fd 1)."""
    saved = []
    try:
        for stream, fd in ((sys.stdout, 1), (sys.stderr, 2)):
            stream.flush()
            saved.append((fd, os.dup(fd)))
    except (OSError, ValueError):  # no real file descriptors (some runners): nothing to silence
        for _, copy in saved:
            os.close(copy)
        yield
        return
    with open(os.devnull, "w") as devnull:
        for fd, _ in saved:
            os.dup2(devnull.fileno(), fd)
        try:
            yield
        finally:
            for fd, copy in saved:
                os.dup2(copy, fd)
                os.close(copy)


with _c_banners_silenced():
    import pybullet as pb
    from pybullet_utils import bullet_client

PARK_POSITION = (0.0, 0.0, -10.0)  # where an unused obstacle waits, far below the table
GRASP_MAX_FORCE = 5000.0  # N, the fixed constraint that holds a grasped object
IDENTITY_FRAME = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))


@dataclass
class EpisodeSpec:
    """Everything that defines one throw's scene, in the base frame."""

    object_name: str
    basket_xy: tuple[float, float]  # basket centre at t = 0
    basket_velocity: tuple[float, float] = (0.0, 0.0)
    obstacle_xy: tuple[float, float] | None = None
    obstacle_yaw: float = 0.0
    grasp_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)  # grasp error in the object frame
    # None: the basket moves on a straight line (the env: one throw). A length: it goes back and
    # forth this far either side of basket_xy (the sim node: a basket pushed to and fro).
    basket_path_half_length: float | None = None
    # World time at which the basket starts moving (before it, it stands at basket_xy); inf: not
    # yet (the sim node's basket_motion on_trigger waits for /sim/move_basket). Negative: it began
    # that long before the world's clock (the env meets a back-and-forth or hand basket midway).
    basket_motion_start: float = 0.0
    # A seed: the basket is pushed by hand (throw_core.basket_motion.HandMotion, drawn from this
    # seed) from basket_xy at basket_velocity; basket_path_half_length is then unused.
    hand_seed: int | None = None

    @property
    def basket_motion(self) -> str:
        """The motion model: straight, back_and_forth or hand."""
        if self.hand_seed is not None:
            return "hand"
        return "straight" if self.basket_path_half_length is None else "back_and_forth"


@dataclass
class Outcome:
    """How one throw ended, judged from the world's ground truth."""

    success: bool
    obstacle_contact: bool
    category: str  # success | obstacle | in_corner | short | long | lateral | bounced_out
    final_position: list[float]
    goal_position: list[float]  # basket centre when the outcome was judged
    miss_vector: list[float]  # final - goal, horizontal
    distance_to_goal: float  # 3-D, object to basket centre
    landing_point: list[float] | None
    flight_time: float | None  # release to first contact
    release_time: float | None  # sim time the fingers let go (kernel start = 0)
    release_position: list[float] | None
    release_velocity: list[float] | None
    max_joint_speed: float  # rad/s, measured on the arm's joints during the throw
    sim_time: float
    settled: bool
    trajectory: list[list[float]] = field(default_factory=list)

    def as_dict(self) -> dict:
        """The outcome as a plain dict."""
        return asdict(self)


def _quat_from_matrix(rot: np.ndarray) -> list[float]:
    """xyzw quaternion of a rotation matrix."""
    m = rot
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        return [
            (m[2, 1] - m[1, 2]) / s,
            (m[0, 2] - m[2, 0]) / s,
            (m[1, 0] - m[0, 1]) / s,
            0.25 * s,
        ]
    i = int(np.argmax([m[0, 0], m[1, 1], m[2, 2]]))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2.0 * math.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
    q = [0.0, 0.0, 0.0, 0.0]
    q[i] = 0.25 * s
    q[j] = (m[j, i] + m[i, j]) / s
    q[k] = (m[k, i] + m[i, k]) / s
    q[3] = (m[k, j] - m[j, k]) / s
    return q


# An object hangs in a top-down grasp: its z axis opposes the tool's approach axis.
GRASP_ROTATION = np.diag([1.0, -1.0, -1.0])


class ThrowWorld:
    """The scene of one PyBullet client: the UR5e and gripper on a table, the basket, the
    obstacle and the object to throw."""

    def __init__(self, cfg: dict, gui: bool = False):
        self.cfg = cfg
        self.kernel = ThrowKernel(cfg["robot"], cfg["throw"])
        with _c_banners_silenced():
            self.pb = bullet_client.BulletClient(connection_mode=pb.GUI if gui else pb.DIRECT)
        # The per-step calls go straight to pybullet with the client id: BulletClient wraps
        # every attribute access in a new functools.partial, which costs more than the call.
        self.cid = self.pb._client
        phys = cfg["scene"]["physics"]
        self.dt = float(phys["timestep"])
        self.pb.setTimeStep(self.dt)
        self.pb.setGravity(0, 0, float(phys["gravity"]))
        self.pb.setPhysicsEngineParameter(
            numSolverIterations=int(phys["solver_iterations"]), deterministicOverlappingPairs=1
        )
        self._build_table()
        self._build_robot()
        self._build_basket()
        self._build_obstacle()
        # collision and visual shapes per geometry (an entry's shapes), not per name: two entries
        # of one name and another geometry (a user's file, a modelled object) get their own
        self._shape_cache: dict[str, tuple[int, int]] = {}
        self.object_id: int | None = None
        self.object_spec: dict | None = None
        self.grasp_constraint: int | None = None
        self.episode: EpisodeSpec | None = None
        self._hand: tuple[tuple, HandMotion] | None = None  # the episode's hand motion, by key
        self.time = 0.0
        self._max_joint_speed = (
            0.0  # rad/s, the largest arm joint speed seen since the last reset of it
        )

    # --- construction -----------------------------------------------------------------------
    def _build_table(self):
        t = self.cfg["scene"]["table"]
        half = [t["size"][0] / 2, t["size"][1] / 2, t["size"][2] / 2]
        col = self.pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half)
        vis = self.pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=t["colour"])
        self.table_id = self.pb.createMultiBody(
            0, col, vis, [t["centre_xy"][0], t["centre_xy"][1], -half[2]]
        )
        self.pb.changeDynamics(
            self.table_id, -1, lateralFriction=t["friction"], restitution=t["restitution"]
        )
        self.table_half = half

    def _build_robot(self):
        # The committed description (urdf/ur5e_2f140.urdf, the one sim_node publishes), which
        # a test keeps equal to what robot_model generates from config/robot.yaml.
        self.urdf_path = urdf_path()
        self.robot_id = self.pb.loadURDF(
            str(self.urdf_path), [0, 0, 0], useFixedBase=True, flags=pb.URDF_USE_INERTIA_FROM_FILE
        )
        by_name = {}
        for j in range(self.pb.getNumJoints(self.robot_id)):
            info = self.pb.getJointInfo(self.robot_id, j)
            by_name[info[1].decode()] = j
            by_name["link:" + info[12].decode()] = j
        arm = self.cfg["robot"]["ur5e"]
        self.arm_joints = [by_name[n] for n in arm["joint_names"]]
        self.finger_joints = [by_name["left_finger_joint"], by_name["right_finger_joint"]]
        self.tcp_link = by_name["link:tcp"]
        self.tool0_link = by_name["link:tool0"]
        self.robot_links = [-1] + list(range(self.pb.getNumJoints(self.robot_id)))
        self.effort = list(map(float, arm["effort_limit"]))
        self.velocity_limit = list(map(float, arm["velocity_limit"]))
        grip = self.cfg["robot"]["gripper"]
        self.finger_open = grip["stroke"] / 2
        self.finger_effort = float(grip["finger_effort"])
        self.finger_speed = float(grip["finger_speed"])
        for j in self.arm_joints + self.finger_joints:
            self.pb.changeDynamics(
                self.robot_id, j, linearDamping=0, angularDamping=0, jointDamping=0
            )

    def _build_basket(self):
        b = self.cfg["scene"]["basket"]
        w, d, h = b["size"]  # width (x), depth (y), height (z)
        t = b["wall_thickness"]
        boxes = [
            ([w / 2, d / 2, t / 2], [0, 0, t / 2]),  # floor
            ([t / 2, d / 2, h / 2], [w / 2 - t / 2, 0, h / 2]),  # walls
            ([t / 2, d / 2, h / 2], [-w / 2 + t / 2, 0, h / 2]),
            ([w / 2, t / 2, h / 2], [0, d / 2 - t / 2, h / 2]),
            ([w / 2, t / 2, h / 2], [0, -d / 2 + t / 2, h / 2]),
        ]
        halves = [bx[0] for bx in boxes]
        frames = [bx[1] for bx in boxes]
        col = self.pb.createCollisionShapeArray(
            [pb.GEOM_BOX] * 5, halfExtents=halves, collisionFramePositions=frames
        )
        vis = self.pb.createVisualShapeArray(
            [pb.GEOM_BOX] * 5, halfExtents=halves, visualFramePositions=frames
        )
        self.basket_id = self.pb.createMultiBody(
            b["mass"], col, vis, [5.0, 0, 0], baseInertialFramePosition=[0, 0, h / 2]
        )
        self.pb.changeVisualShape(self.basket_id, -1, rgbaColor=b["colour"])
        self.pb.changeDynamics(
            self.basket_id, -1, lateralFriction=b["friction"], restitution=b["restitution"]
        )
        self.pb.setCollisionFilterPair(self.basket_id, self.table_id, -1, -1, 0)
        self.basket_height = h
        self.basket_half_outer = (w / 2, d / 2)
        # The cylinder fitted inside the basket: success radius.
        self.success_radius = min(w, d) / 2 - t
        self.basket_hold = self.pb.createConstraint(
            self.basket_id, -1, -1, -1, pb.JOINT_FIXED, [0, 0, 0], [0, 0, 0], [5.0, 0, h / 2]
        )
        self.pb.changeConstraint(self.basket_hold, maxForce=float(b["max_hold_force"]))

    def _build_obstacle(self):
        o = self.cfg["scene"]["obstacle"]
        half = [s / 2 for s in o["size"]]
        col = self.pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half)
        vis = self.pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=o["colour"])
        self.obstacle_id = self.pb.createMultiBody(0, col, vis, PARK_POSITION)
        self.pb.changeDynamics(
            self.obstacle_id, -1, lateralFriction=o["friction"], restitution=o["restitution"]
        )
        self.obstacle_half = half
        # Above this height an object's centre cannot be touching the table, basket or obstacle
        # (the obstacle's top plus the longest object diagonal, with room to spare).
        self.contact_ceiling = 2 * half[2] + 0.3

    def _object_shapes(self, spec: dict) -> tuple[int, int]:
        key = json.dumps(spec["shapes"], sort_keys=True)
        if key in self._shape_cache:
            return self._shape_cache[key]
        types = {
            "box": pb.GEOM_BOX,
            "cylinder": pb.GEOM_CYLINDER,
            "sphere": pb.GEOM_SPHERE,
            "capsule": pb.GEOM_CAPSULE,
        }
        kinds, radii, halves, lengths, positions, orientations = [], [], [], [], [], []
        for s in spec["shapes"]:
            kinds.append(types[s["type"]])
            radii.append(s.get("radius", 0.0))
            halves.append([v / 2 for v in s["size"]] if s["type"] == "box" else [0, 0, 0])
            lengths.append(s.get("length", 0.0))
            positions.append(s["position"])
            orientations.append(pb.getQuaternionFromEuler(s["rpy"]))
        col = self.pb.createCollisionShapeArray(
            kinds,
            radii=radii,
            halfExtents=halves,
            lengths=lengths,
            collisionFramePositions=positions,
            collisionFrameOrientations=orientations,
        )
        vis = self.pb.createVisualShapeArray(
            kinds,
            radii=radii,
            halfExtents=halves,
            lengths=lengths,
            visualFramePositions=positions,
            visualFrameOrientations=orientations,
        )
        self._shape_cache[key] = (col, vis)
        return col, vis

    def spawn_object(self, spec: dict, position, orientation=(0, 0, 0, 1)) -> int:
        """Create an object (its frame at ``position``); returns the body id."""
        col, vis = self._object_shapes(spec)
        body = self.pb.createMultiBody(
            spec["mass"],
            col,
            vis,
            position,
            orientation,
            baseInertialFramePosition=spec["com_offset"],
        )
        self.pb.changeVisualShape(body, -1, rgbaColor=spec["colour"])
        self.pb.changeDynamics(
            body,
            -1,
            lateralFriction=spec["friction"],
            restitution=spec["restitution"],
            rollingFriction=spec.get("rolling_friction", DEFAULT_ROLLING_FRICTION),
            spinningFriction=spec.get("spinning_friction", DEFAULT_SPINNING_FRICTION),
            linearDamping=0.0,
            angularDamping=0.0,
        )  # no air drag: ballistic flight
        return body

    # --- episode ----------------------------------------------------------------------------
    def _basket_travel(self, t: float) -> tuple[float, float]:
        ep = self.episode
        return basket_travel(math.hypot(*ep.basket_velocity), ep.basket_path_half_length, t)

    def hand_motion(self) -> HandMotion:
        """The episode's hand motion (drawn once per episode from its seed, start and
        velocity)."""
        ep = self.episode
        key = (id(ep), ep.hand_seed, tuple(ep.basket_xy), tuple(ep.basket_velocity))
        if self._hand is None or self._hand[0] != key:
            motion = HandMotion.from_config(
                ep.basket_xy, ep.basket_velocity, ep.hand_seed, self.cfg
            )
            self._hand = (key, motion)
        return self._hand[1]

    def basket_centre(self, t: float | None = None) -> np.ndarray:
        """Commanded basket centre (the goal) at sim time t."""
        ep = self.episode
        t = max(0.0, (self.time if t is None else t) - ep.basket_motion_start)
        if ep.hand_seed is not None:
            xy, _ = self.hand_motion().state(t)
            return np.array([xy[0], xy[1], self.basket_height / 2])
        if ep.basket_path_half_length is None:
            return np.array(
                [
                    ep.basket_xy[0] + ep.basket_velocity[0] * t,
                    ep.basket_xy[1] + ep.basket_velocity[1] * t,
                    self.basket_height / 2,
                ]
            )
        speed = math.hypot(*ep.basket_velocity)
        travel, _ = self._basket_travel(t)
        direction = (np.asarray(ep.basket_velocity) / speed) if speed > 0 else np.zeros(2)
        return np.array(
            [
                ep.basket_xy[0] + direction[0] * travel,
                ep.basket_xy[1] + direction[1] * travel,
                self.basket_height / 2,
            ]
        )

    def basket_velocity(self, t: float | None = None) -> np.ndarray:
        """Basket velocity at sim time t: zero before it starts moving, reversed on the way back of
        a back-and-forth path."""
        t = (self.time if t is None else t) - self.episode.basket_motion_start
        if t < 0:
            return np.zeros(3)
        if self.episode.hand_seed is not None:
            _, v = self.hand_motion().state(t)
            return np.array([v[0], v[1], 0.0])
        _, sign = self._basket_travel(t)
        return np.array(
            [sign * self.episode.basket_velocity[0], sign * self.episode.basket_velocity[1], 0.0]
        )

    def obstacle_centre(self) -> np.ndarray | None:
        """Centre of the episode's obstacle, or None when it has none."""
        ep = self.episode
        if ep.obstacle_xy is None:
            return None
        return np.array([ep.obstacle_xy[0], ep.obstacle_xy[1], self.obstacle_half[2]])

    def setup(self, episode: EpisodeSpec, objects: dict[str, dict]):
        """Lay out the basket, obstacle and the object for one throw; sim time restarts at 0."""
        if episode.object_name not in objects:
            raise KeyError(f"unknown object {episode.object_name!r}")
        self.clear_object()
        self.episode = episode
        self.time = 0.0
        self.object_spec = objects[episode.object_name]
        centre = self.basket_centre(0.0)
        self.pb.resetBasePositionAndOrientation(self.basket_id, centre.tolist(), [0, 0, 0, 1])
        self.pb.resetBaseVelocity(self.basket_id, self.basket_velocity().tolist(), [0, 0, 0])
        self.pb.changeConstraint(
            self.basket_hold,
            centre.tolist(),
            maxForce=float(self.cfg["scene"]["basket"]["max_hold_force"]),
        )
        obstacle = self.obstacle_centre()
        if obstacle is None:
            self.pb.resetBasePositionAndOrientation(self.obstacle_id, PARK_POSITION, [0, 0, 0, 1])
        else:
            self.pb.resetBasePositionAndOrientation(
                self.obstacle_id,
                obstacle.tolist(),
                pb.getQuaternionFromEuler([0, 0, episode.obstacle_yaw]),
            )

    def clear_object(self):
        """Remove the grasp constraint and the object from the world, if there are any."""
        if self.grasp_constraint is not None:
            self.pb.removeConstraint(self.grasp_constraint)
            self.grasp_constraint = None
        if self.object_id is not None:
            self.pb.removeBody(self.object_id)
            self.object_id = None

    def _set_arm(self, q, qd=None):
        for j, joint in enumerate(self.arm_joints):
            self.pb.resetJointState(
                self.robot_id, joint, float(q[j]), 0.0 if qd is None else float(qd[j])
            )

    def _command_joint(self, j: int, q: float, qd: float):
        """Position control within the joint's effort and speed limits (the simulated
        controller)."""
        pb.setJointMotorControl2(
            self.robot_id,
            self.arm_joints[j],
            pb.POSITION_CONTROL,
            targetPosition=float(q),
            targetVelocity=float(qd),
            force=self.effort[j],
            maxVelocity=self.velocity_limit[j],
            positionGain=0.3,
            velocityGain=1.0,
            physicsClientId=self.cid,
        )

    def turn_pan(self, q: float, qd: float):
        """Command the pan joint alone (the swing correction turns it during a throw)."""
        self._command_joint(PAN, q, qd)

    def _command_arm(self, q, qd):
        for j in range(len(self.arm_joints)):
            self._command_joint(j, q[j], qd[j])

    def _command_fingers(self, opening: float):
        for joint in self.finger_joints:
            self.pb.setJointMotorControl2(
                self.robot_id,
                joint,
                pb.POSITION_CONTROL,
                targetPosition=opening,
                force=self.finger_effort,
                maxVelocity=self.finger_speed,
            )

    def grasp_opening(self) -> float:
        """Pad opening (m) the finger joints read once closed on the episode's object: what
        ``grasp_in_hand`` closes them to."""
        return 2.0 * min(self.finger_open, grasp_width(self.object_spec) / 2)

    def object_mass(self) -> float:
        """The episode's object's mass (kg) as simulated (randomised, if it was)."""
        return float(self.object_spec["mass"])

    def grasp_in_hand(self, q) -> None:
        """Put the arm at q and the episode's object in the fingers, held by a fixed constraint."""
        spec = self.object_spec
        self._set_arm(q)
        grasp = grasp_point(spec, self.cfg["robot"]) + np.asarray(
            self.episode.grasp_offset, dtype=float
        )
        closed = self.grasp_opening() / 2
        for joint in self.finger_joints:
            self.pb.resetJointState(self.robot_id, joint, closed, 0.0)
        self._command_fingers(closed)
        tcp_pos, tcp_orn = self.pb.getLinkState(
            self.robot_id, self.tcp_link, computeForwardKinematics=1
        )[4:6]
        r_tcp = np.asarray(self.pb.getMatrixFromQuaternion(tcp_orn)).reshape(3, 3)
        r_obj = r_tcp @ GRASP_ROTATION
        com_local = np.asarray(spec["com_offset"], dtype=float)
        com_world = np.asarray(tcp_pos) + r_obj @ (com_local - grasp)
        self.object_id = self.spawn_object(spec, [0, 0, -5])
        self.pb.resetBasePositionAndOrientation(
            self.object_id, com_world.tolist(), _quat_from_matrix(r_obj)
        )
        self.pb.resetBaseVelocity(self.object_id, [0, 0, 0], [0, 0, 0])
        self.hold_object(
            child_frame=((grasp - com_local).tolist(), _quat_from_matrix(GRASP_ROTATION.T))
        )

    def hold_object(self, parent_frame=IDENTITY_FRAME, child_frame=IDENTITY_FRAME) -> None:
        """Hold the episode's object in the fingers where it is: a fixed constraint between the
        TCP and the object (its centre of mass frame), whose frame is ``parent_frame`` (position,
        xyzw) in the TCP's frame and ``child_frame`` in the object's. The held object does not
        collide with the hand that holds or has just thrown it. The env's grasp (``grasp_in_hand``:
        the constraint at the TCP) and the sim runner's (``hold_object_as_it_lies``: at the
        object's centre of mass) both hold with this; the constraint's place changes nothing but
        the solver's rounding, and each keeps its own so that their throws stay as they were."""
        for link in self.robot_links:
            self.pb.setCollisionFilterPair(self.robot_id, self.object_id, link, -1, 0)
        self.grasp_constraint = self.pb.createConstraint(
            self.robot_id,
            self.tcp_link,
            self.object_id,
            -1,
            pb.JOINT_FIXED,
            [0, 0, 0],
            list(parent_frame[0]),
            list(child_frame[0]),
            list(parent_frame[1]),
            list(child_frame[1]),
        )
        self.pb.changeConstraint(self.grasp_constraint, maxForce=GRASP_MAX_FORCE)

    def hold_object_as_it_lies(self) -> None:
        """``hold_object`` with the object where it is now relative to the TCP (the fingers have
        closed on it)."""
        tcp_pos, tcp_orn = self.pb.getLinkState(
            self.robot_id, self.tcp_link, computeForwardKinematics=1
        )[4:6]
        obj_pos, obj_orn = self.pb.getBasePositionAndOrientation(self.object_id)
        inv_pos, inv_orn = self.pb.invertTransform(tcp_pos, tcp_orn)
        relative = self.pb.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
        self.hold_object(parent_frame=relative)

    def let_go(self) -> None:
        """Release the held object (the constraint goes; the fingers are commanded apart)."""
        self.pb.removeConstraint(self.grasp_constraint)
        self.grasp_constraint = None

    def basket_moves(self) -> bool:
        """Whether the episode's basket moves (straight, to and fro or by hand) at all."""
        ep = self.episode
        return ep is not None and (ep.basket_velocity != (0.0, 0.0) or ep.hand_seed is not None)

    def _step(self):
        self.time += self.dt
        if self.basket_moves():
            self.pb.changeConstraint(
                self.basket_hold,
                self.basket_centre(self.time).tolist(),
                maxForce=float(self.cfg["scene"]["basket"]["max_hold_force"]),
            )
        pb.stepSimulation(physicsClientId=self.cid)

    def object_pose(self):
        """The object's position and xyzw orientation."""
        pos, orn = self.pb.getBasePositionAndOrientation(self.object_id)
        return np.asarray(pos), np.asarray(orn)

    def throw(
        self,
        params: KernelParams,
        pan: float,
        open_latency: float,
        record_every: int = 0,
        after_step=None,
        release=None,
    ) -> Outcome:
        """Play the kernel from rest at j_i, open at t_r (+ latency) and judge where the object
        ends.

        ``after_step(world)``, if given, is called after every physics step (cameras, logging,
        the swing correction); ``release()``, if given, is the moment (s after the kernel's
        start) to open at instead, read at every step: the swing correction moves it."""
        times, positions, velocities = self.kernel.trajectory(params, pan, self.dt)
        if not self.kernel.within_limits(positions, velocities):
            raise ValueError(
                "kernel trajectory exceeds the UR5e position or velocity limits; not executed"
            )
        q0, qd0 = self.kernel.sample(params, pan, 0.0)
        self.grasp_in_hand(q0)
        self._command_arm(q0, qd0)
        release_at = params.t_r + open_latency
        kernel_end = self.kernel.duration(params)
        self._max_joint_speed = 0.0

        def drive_arm():
            if after_step is not None and self.time > 0:
                after_step(self)
            # Only the shoulder moves in the kernel: the other joints keep their first command.
            q, qd = quintic_scalar(
                params.j_i, params.j_f, params.tau, min(self.time + self.dt, kernel_end)
            )
            self._command_joint(SHOULDER, q, qd)

        watch = FlightWatch(self, record_every)
        while self.time < (release_at if release is None else release()) - 1e-9:
            drive_arm()
            self._step()
            self._track_joint_speed()
            watch.observe(released=False)
        self.let_go()
        self._command_fingers(self.finger_open)
        return self.watch_flight(watch, drive_arm)

    def launch(
        self,
        object_name: str,
        objects: dict[str, dict],
        position,
        velocity,
        angular_velocity=(0.0, 0.0, 0.0),
        record_every: int = 0,
    ) -> Outcome:
        """Release an object at a given position and velocity (no arm) and judge it like a
        throw."""
        self.clear_object()
        self.object_spec = objects[object_name]
        self.object_id = self.spawn_object(self.object_spec, [0, 0, -5])
        self.pb.resetBasePositionAndOrientation(self.object_id, list(position), [0, 0, 0, 1])
        self.pb.resetBaseVelocity(self.object_id, list(velocity), list(angular_velocity))
        self._max_joint_speed = 0.0
        return self.watch_flight(FlightWatch(self, record_every), lambda: None)

    def _track_joint_speed(self):
        for state in pb.getJointStates(self.robot_id, self.arm_joints, physicsClientId=self.cid):
            if abs(state[1]) > self._max_joint_speed:
                self._max_joint_speed = abs(state[1])

    def watch_flight(self, watch: "FlightWatch", each_step) -> Outcome:
        """From the moment the object is free: step until it rests, falls off or times out."""
        watch.release(self.time, *self.object_pose_velocity())
        while not watch.finished:
            each_step()
            self._step()
            self._track_joint_speed()
            watch.observe(released=True)
        return self._judge(watch, watch.settled)

    def object_pose_velocity(self):
        """The object's position and linear velocity, as lists."""
        pos, _ = self.pb.getBasePositionAndOrientation(self.object_id)
        lin, _ = self.pb.getBaseVelocity(self.object_id)
        return list(pos), list(lin)

    def inside_walls(self, position) -> bool:
        """Within the basket's inner walls and below its rim (the corners included)."""
        goal = self.basket_centre()
        inner = self.success_radius  # the inner half-width: the cylinder touches the walls
        return (
            abs(position[0] - goal[0]) < inner
            and abs(position[1] - goal[1]) < inner
            and -0.02 < position[2] < self.basket_height
        )

    def inside_basket(self, position) -> bool:
        """Inside the cylinder fitted in the basket and below its rim: the paper's success."""
        goal = self.basket_centre()
        horizontal = math.hypot(position[0] - goal[0], position[1] - goal[1])
        return horizontal < self.success_radius and -0.02 < position[2] < self.basket_height

    def _judge(self, watch: "FlightWatch", settled: bool) -> Outcome:
        final, _ = self.object_pose()
        goal = self.basket_centre()
        success = bool(self.inside_basket(final))
        miss = [float(final[0] - goal[0]), float(final[1] - goal[1])]
        if watch.obstacle_contact:
            category = "obstacle"
        elif success:
            category = "success"
        elif self.inside_walls(final):
            category = "in_corner"  # at rest inside the basket, but outside its inscribed cylinder
        else:
            landed = watch.landing is not None
            category = self._miss_category(
                watch.landing if landed else final.tolist(),
                watch.goal_at_landing if landed else goal,
            )
        return Outcome(
            success=success,
            obstacle_contact=watch.obstacle_contact,
            category=category,
            final_position=final.tolist(),
            goal_position=goal.tolist(),
            miss_vector=miss,
            distance_to_goal=float(np.linalg.norm(final - goal)),
            landing_point=watch.landing,
            flight_time=watch.flight_time,
            release_time=watch.release_time,
            release_position=watch.release_position,
            release_velocity=watch.release_velocity,
            max_joint_speed=self._max_joint_speed,
            sim_time=self.time,
            settled=settled,
            trajectory=watch.trajectory,
        )

    def _miss_category(self, landing, goal) -> str:
        dx, dy = landing[0] - goal[0], landing[1] - goal[1]
        hx, hy = self.basket_half_outer
        # First touch within the basket's footprint but ended outside: it bounced out.
        if abs(dx) <= hx + 0.01 and abs(dy) <= hy + 0.01:
            return "bounced_out"
        radial_dir = np.array([goal[0], goal[1]]) / max(1e-9, math.hypot(goal[0], goal[1]))
        radial = dx * radial_dir[0] + dy * radial_dir[1]
        lateral = -dx * radial_dir[1] + dy * radial_dir[0]
        if abs(lateral) > abs(radial):
            return "lateral"
        return "short" if radial < 0 else "long"

    # --- sensing (for pictures and the sim node) --------------------------------------------
    def camera_matrices(self, width: int | None = None, height: int | None = None):
        """Width, height and PyBullet view and projection matrices of the scene camera (its
        configured size unless given)."""
        cam = self.cfg["scene"]["camera"]
        width = width or cam["width"]
        height = height or cam["height"]
        aspect = width / height
        vfov = 2 * math.degrees(
            math.atan(math.tan(math.radians(cam["horizontal_fov_deg"]) / 2) / aspect)
        )
        view = self.pb.computeViewMatrix(cam["position"], cam["target"], cam["up"])
        proj = self.pb.computeProjectionMatrixFOV(vfov, aspect, cam["near"], cam["far"])
        return width, height, view, proj

    def camera_intrinsics(self, width: int | None = None, height: int | None = None) -> dict:
        """Pinhole intrinsics of the rendered images, as CameraInfo's K holds them. TinyRenderer
        samples each pixel at a corner of its bottom-up raster, so the principal point sits at
        (W/2, H/2 - 1), half a pixel off the geometric centre (measured by throw_perception: with
        it the table back-projects to z = 0 within 0.1 mm)."""
        width, height, _, _ = self.camera_matrices(width, height)
        cam = self.cfg["scene"]["camera"]
        fx = width / (2 * math.tan(math.radians(cam["horizontal_fov_deg"]) / 2))
        return {
            "width": width,
            "height": height,
            "fx": fx,
            "fy": fx,
            "cx": width / 2,
            "cy": height / 2 - 1,
        }

    def camera_pose(self) -> np.ndarray:
        """4x4 pose of the camera's optical frame (z forward, x right, y down) in the base
        frame."""
        return camera_optical_pose(self.cfg["scene"]["camera"])

    def render(self, width: int | None = None, height: int | None = None):
        """RGB (H, W, 3) uint8 and depth (H, W) float32 metres from the scene camera."""
        cam = self.cfg["scene"]["camera"]
        width, height, view, proj = self.camera_matrices(width, height)
        _, _, rgba, depth_buffer, _ = self.pb.getCameraImage(
            width, height, view, proj, renderer=pb.ER_TINY_RENDERER
        )
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
        buf = np.asarray(depth_buffer, dtype=np.float32).reshape(height, width)
        near, far = cam["near"], cam["far"]
        depth = far * near / (far - (far - near) * buf)
        return rgb, depth.astype(np.float32)

    def project(self, points, width: int | None = None, height: int | None = None) -> np.ndarray:
        """Pixel coordinates (N, 2) of world points in the scene camera's image."""
        width, height, view, proj = self.camera_matrices(width, height)
        v = np.asarray(view).reshape(4, 4).T
        p = np.asarray(proj).reshape(4, 4).T
        pts = np.c_[np.asarray(points, dtype=float), np.ones(len(points))]
        clip = (p @ v @ pts.T).T
        ndc = clip[:, :3] / clip[:, 3:4]
        return np.c_[(ndc[:, 0] + 1) / 2 * width, (1 - ndc[:, 1]) / 2 * height]

    def close(self):
        """Disconnect the physics client (nothing if it is already gone)."""
        try:
            self.pb.disconnect()
        except pb.error:
            pass


class FlightWatch:
    """What is seen of the object during one throw: obstacle contact, landing, trajectory, and
    when the throw is over (at rest, off the table, or timed out). Fed one step at a time, so the
    env's blocking throw and the sim node's free-running clock share it."""

    def __init__(self, world: ThrowWorld, record_every: int):
        self.world = world
        self.record_every = record_every
        self.settle = world.cfg["scene"]["settle"]
        self.steps = 0
        self.obstacle_present = world.episode is not None and world.episode.obstacle_xy is not None
        self.basket_moves = world.basket_moves()  # at rest in it is then relative to it
        self.obstacle_contact = False
        self.landing = None
        self.flight_time = None
        self.release_time = None
        self.release_position = None
        self.release_velocity = None
        self.trajectory = []
        self.goal_at_landing = None  # a moving basket's centre when the object first touched down
        self.still_for = 0.0
        self.finished = False
        self.settled = False

    def release(self, t: float, position, velocity):
        """Record when, where and how fast the object was let go."""
        self.release_time, self.release_position, self.release_velocity = t, position, velocity

    def observe(self, released: bool):
        """Look at the object after one physics step: obstacle contact, trajectory, landing, and
        whether the throw is over."""
        w, cid = self.world, self.world.cid
        self.steps += 1
        if self.obstacle_present and not self.obstacle_contact:
            self.obstacle_contact = bool(
                pb.getContactPoints(w.object_id, w.obstacle_id, physicsClientId=cid)
            )
        if not released and not self.record_every:
            return
        pos, _ = pb.getBasePositionAndOrientation(w.object_id, physicsClientId=cid)
        if self.record_every and self.steps % self.record_every == 0:
            self.trajectory.append(list(pos))
        if not released:
            return
        # Nothing but the robot (which the object does not collide with) reaches this high: no
        # contact query is needed while the object flies above it.
        if self.landing is None and pos[2] < w.contact_ceiling:
            contacts = pb.getContactPoints(bodyA=w.object_id, physicsClientId=cid)
            if contacts:
                self.landing = list(contacts[0][5])
                self.flight_time = w.time - self.release_time
                self.goal_at_landing = w.basket_centre()
        lin, ang = pb.getBaseVelocity(w.object_id, physicsClientId=cid)
        settle = self.settle
        if pos[2] < settle["fell_off_z"]:
            self.finished = True
            return
        if self.landing is not None and self.basket_moves and w.inside_walls(pos):
            # at rest in a moving basket is at rest relative to it: an object riding in it never
            # slows below settle.speed on the table's frame, and was judged at the timeout, after
            # the to-and-fro basket's instant reversals had shaken it into a corner
            lin = np.asarray(lin) - w.basket_velocity()
        if (
            self.landing is not None
            and math.hypot(*lin) < settle["speed"]
            and math.hypot(*ang) < settle["angular_speed"]
        ):
            self.still_for += w.dt
            if self.still_for >= settle["duration"]:
                self.finished = self.settled = True
                return
        else:
            self.still_for = 0.0
        if w.time - self.release_time > settle["timeout_after_release"]:
            self.finished = True
