"""The paper's 19-D state, built by one function for the training env and the policy node.

Layout (all in the robot base frame, REP 103; metres, m/s, radians, seconds):
  0-1   proprio   (j_i, j_f): the kernel's shoulder values. Before a throw both hold the
                  shoulder's current angle (the arm waits in the ready pose).
  2-4   obstacle  (x, y, z) of the obstacle's centre; zeros when there is none.
  5-10  goal      (x, y, z, vx, vy, vz) of the basket centre.
  11-13 goal dist (|d|, dx, dy), d = goal - object (3-D norm; x and y components).
  14-16 obst dist (|d|, dx, dy), d = obstacle - object; zeros when there is no obstacle.
        Before a throw "object" is the object in the hand; after it, where the object lies.
  17-18 time      (t_r, tau); zeros before a throw.

The object-aware state (``OBJECT_AWARE_STATE_SIZE``, 24-D) appends what a robot measures of the
object it holds when it decides (``object_features``):
  19-21 size      (long, short, height): the perceived box's footprint sides, the longer first,
                  and its height (m; perception's TrackedObject.size before the pick)
  22    grasp     pad opening after the close (m; the finger joint)
  23    mass      held mass (kg; the wrist F/T sensor's force while holding: ``held_mass``)
ROS-free.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

if TYPE_CHECKING:
    from .kernel import ThrowKernel

STATE_SIZE = 19
OBJECT_FEATURE_NAMES = ("obj_long", "obj_short", "obj_height", "grasp_width", "held_mass")
OBJECT_AWARE_STATE_SIZE = STATE_SIZE + len(OBJECT_FEATURE_NAMES)
STATE_NAMES = (
    "j_i",
    "j_f",
    "obs_x",
    "obs_y",
    "obs_z",
    "goal_x",
    "goal_y",
    "goal_z",
    "goal_vx",
    "goal_vy",
    "goal_vz",
    "goal_d",
    "goal_dx",
    "goal_dy",
    "obs_d",
    "obs_dx",
    "obs_dy",
    "t_r",
    "tau",
)


# where the basket is in the state (``build_state``'s layout above)
GOAL_POSITION, GOAL_VELOCITY = slice(5, 8), slice(8, 11)


def state_goal(state: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The basket's position and velocity in a state (19-D or 24-D): the goal a decision aimed
    at. Raises ValueError on a state too short to hold them."""
    s = np.asarray(state, dtype=float).reshape(-1)
    if len(s) < STATE_SIZE:
        raise ValueError(f"state: {len(s)} entries, a state has at least {STATE_SIZE}")
    return s[GOAL_POSITION].copy(), s[GOAL_VELOCITY].copy()


def object_features(
    perceived_size: npt.ArrayLike, grasp_width: float, held_mass: float
) -> np.ndarray:
    """The held object's features (``OBJECT_FEATURE_NAMES``): the perceived box size (x, y, z,
    full lengths, any footprint orientation), the pad opening after the close and the held mass.
    Raises ValueError on non-finite, negative or mis-shaped inputs."""
    size = np.asarray(perceived_size, dtype=float).reshape(-1)
    if size.shape != (3,) or not np.all(np.isfinite(size)) or np.any(size < 0):
        raise ValueError(f"object features: size must be 3 lengths >= 0, got {perceived_size!r}")
    for name, value in (("grasp_width", grasp_width), ("held_mass", held_mass)):
        if not np.isfinite(value) or value < 0:
            raise ValueError(f"object features: {name} must be finite and >= 0, got {value!r}")
    long_side, short_side = max(size[0], size[1]), min(size[0], size[1])
    return np.array(
        [long_side, short_side, size[2], float(grasp_width), float(held_mass)], dtype=float
    )


def held_mass(forces: npt.ArrayLike, gravity: float) -> float:
    """Mass (kg) of the held object from wrist force samples (N, n x 3) expressed in the base
    frame over a move that starts and ends at rest: their mean is m (g - mean a) and the mean
    acceleration of a rest-to-rest move is zero, so |mean force| / g is the mass whatever the
    move did in between (the sensor zeroed with the empty gripper, as a UR's is). Noise falls
    with the square root of the samples."""
    f = np.asarray(forces, dtype=float).reshape(-1, 3)
    if len(f) == 0 or not np.all(np.isfinite(f)):
        raise ValueError("held mass: needs finite force samples")
    if not gravity > 0:
        raise ValueError(f"held mass: gravity must be > 0, got {gravity!r}")
    return float(np.linalg.norm(f.mean(axis=0)) / gravity)


def _distance_features(target: npt.ArrayLike, obj: npt.ArrayLike) -> list[float]:
    d = np.asarray(target, dtype=float) - np.asarray(obj, dtype=float)
    return [float(np.linalg.norm(d)), float(d[0]), float(d[1])]


def build_state(
    proprio: npt.ArrayLike,
    goal_pos: npt.ArrayLike,
    goal_vel: npt.ArrayLike,
    object_pos: npt.ArrayLike,
    obstacle_pos: npt.ArrayLike | None = None,
    timing: npt.ArrayLike = (0.0, 0.0),
    features: npt.ArrayLike | None = None,
) -> np.ndarray:
    """Assemble the 19-D state, or with ``features`` (``object_features``) the 24-D object-aware
    one; raises ValueError on non-finite or mis-shaped inputs."""
    parts = {
        "proprio": (proprio, 2),
        "goal_pos": (goal_pos, 3),
        "goal_vel": (goal_vel, 3),
        "object_pos": (object_pos, 3),
        "timing": (timing, 2),
    }
    if obstacle_pos is not None:
        parts["obstacle_pos"] = (obstacle_pos, 3)
    if features is not None:
        parts["features"] = (features, len(OBJECT_FEATURE_NAMES))
    for name, (value, size) in parts.items():
        arr = np.asarray(value, dtype=float).reshape(-1)
        if arr.shape != (size,) or not np.all(np.isfinite(arr)):
            raise ValueError(f"state: {name} must be {size} finite numbers, got {value!r}")
    if obstacle_pos is None:
        obstacle, obstacle_dist = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    else:
        obstacle = [float(v) for v in obstacle_pos]
        obstacle_dist = _distance_features(obstacle_pos, object_pos)
    state = np.concatenate(
        [
            np.asarray(proprio, dtype=float),
            obstacle,
            np.asarray(goal_pos, dtype=float),
            np.asarray(goal_vel, dtype=float),
            _distance_features(goal_pos, object_pos),
            obstacle_dist,
            np.asarray(timing, dtype=float),
            [] if features is None else np.asarray(features, dtype=float).reshape(-1),
        ]
    )
    return state.astype(np.float32)


def pre_throw_state(
    kernel: ThrowKernel,
    ready_shoulder: float,
    goal_pos: npt.ArrayLike,
    goal_vel: npt.ArrayLike,
    obstacle_pos: npt.ArrayLike | None = None,
    features: npt.ArrayLike | None = None,
) -> np.ndarray:
    """The state at the decision: the arm waits in the ready pose (throwing posture, arm at
    ``ready_shoulder``, aimed at the goal) with the object in the hand. The training env and the
    policy node both call this, so a policy sees the same numbers in either. With ``features``
    (``object_features``) the object-aware state."""
    pan = kernel.pan_for_aim(np.asarray(goal_pos, dtype=float)[:2])
    hand = kernel.tcp_position(kernel.joint_positions(pan, ready_shoulder))
    return build_state(
        (ready_shoulder, ready_shoulder),
        goal_pos,
        goal_vel,
        hand,
        obstacle_pos,
        (0.0, 0.0),
        features,
    )
