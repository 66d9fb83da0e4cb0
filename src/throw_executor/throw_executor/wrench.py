"""The held object's mass from the wrist F/T sensor (ROS-free).

The sensor (``/force_torque_sensor_broadcaster/wrench``, frame tool0 = the DH flange frame, zeroed
with the empty gripper as a UR's is) reads m (g - a) of what the gripper holds, in tool0. The
sequence records every force sample and every joint state over the moves from the grasp to the
arrival at the ready pose; ``estimate_held_mass`` turns each force into base_link with tool0's
orientation from the forward kinematics of the joint state nearest in time
(``throw_core.kinematics.forward_kinematics``: its last frame is tool0) and integrates it over
the steps between samples: each step's acceleration integrates to the TCP's velocity change over
it, so the force's integral is m (g T - dv), dv the velocity change from the first sample to the
last (from the joint states' positions and velocities: zero for a rest-to-rest move). Samples a
busy subscriber lost (a reliable publisher's history is 10 deep, as a UR driver's broadcaster's
is) leave holes, which the same velocity change bridges: holes cost samples, not accuracy, and
the arm need not stand still at either end. With evenly spaced samples over a rest-to-rest move
this is ``throw_core.state.held_mass`` (the mean), which the training env's object-aware state
models (config/throw.yaml ``object_features``). Without samples or joint states the mass is not
measured: None, and why -- never a guess.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from throw_core.kinematics import DHTable, forward_kinematics

# s: a force sample further than this from every joint state is not used (its tool orientation
# is not known well enough: at the moves' speeds the tool turns ~0.04 rad in this time). The sim
# stamps the wrench with its joint state's stamp; a real UR publishes both at 500 Hz.
MAX_JOINT_GAP = 0.025
# s: a step between two used samples up to this long is integrated with the later sample's force;
# a longer one is a hole, bridged with the TCP's velocity change across it. The sensor publishes
# at 120 Hz (sim) or 500 Hz (UR), 8 ms or 2 ms apart.
MAX_SAMPLE_GAP = 0.05


@dataclass
class WrenchRecord:
    """What a robot kept between the start and the stop of a recording: the wrist force samples
    (stamp in sim s, force (3,) N in tool0) and the joint states (stamp, arm positions (6,) rad,
    arm velocities (6,) rad/s)."""

    forces: list[tuple[float, np.ndarray]] = field(default_factory=list)
    joints: list[tuple[float, np.ndarray, np.ndarray]] = field(default_factory=list)


@dataclass
class MassEstimate:
    """The held mass (kg; None = not measured, ``why`` says why), the samples it used and the
    seconds of the window its holes left without samples (bridged by the tool's velocity)."""

    mass: float | None
    samples: int
    why: str = ""
    uncovered: float = 0.0


def _tcp_velocity(frames: list[np.ndarray], qd: np.ndarray, tcp_offset: float) -> np.ndarray:
    """Linear velocity (m/s, base_link) of the TCP (where the held object is) at joint speeds
    ``qd``, from the arm's DH frames at that posture (``forward_kinematics``)."""
    tcp = frames[-1][:3, 3] + tcp_offset * frames[-1][:3, 2]
    # joint j turns about z of frame j: the TCP moves at z_j x (p - o_j) per rad/s
    columns = [np.cross(f[:3, 2], tcp - f[:3, 3]) for f in frames[:6]]
    return np.column_stack(columns) @ qd


def estimate_held_mass(
    record: WrenchRecord,
    dh: DHTable,
    gravity: float,
    start: float,
    end: float,
    min_samples: int,
    tcp_offset: float = 0.0,
) -> MassEstimate:
    """The mass held over the window [start, end] (sim s) from ``record``, the object at
    ``tcp_offset`` along tool0's z."""
    forces = [
        (float(t), np.asarray(f, dtype=float))
        for t, f in record.forces
        if start <= t <= end and np.all(np.isfinite(f))
    ]
    if not forces:
        return MassEstimate(
            None,
            0,
            f"no wrench samples between {start:.3f} and {end:.3f} s (of {len(record.forces)} "
            f"received): is the F/T sensor published?",
        )
    joints = sorted(
        (
            (float(t), np.asarray(q, dtype=float), np.asarray(qd, dtype=float))
            for t, q, qd in record.joints
            if len(q) == 6 and len(qd) == 6 and np.all(np.isfinite(q)) and np.all(np.isfinite(qd))
        ),
        key=lambda joint: joint[0],
    )
    if not joints:
        return MassEstimate(None, 0, "no joint states to turn the wrench into base_link")
    joint_times = np.array([t for t, _, _ in joints])
    force_times = np.array([t for t, _ in forces])
    after = np.clip(np.searchsorted(joint_times, force_times), 0, len(joints) - 1)
    before = np.clip(after - 1, 0, len(joints) - 1)
    nearest = np.where(
        np.abs(joint_times[before] - force_times) <= np.abs(joint_times[after] - force_times),
        before,
        after,
    )
    keep = np.abs(joint_times[nearest] - force_times) <= MAX_JOINT_GAP
    used = int(np.sum(keep))
    if used < min_samples:
        return MassEstimate(
            None,
            used,
            f"{used} wrench samples with a joint state within {MAX_JOINT_GAP} s (of "
            f"{len(forces)} in the window), fewer than {min_samples}",
        )
    order = np.argsort(force_times[keep], kind="stable")
    times = force_times[keep][order]
    force_index = np.flatnonzero(keep)[order]
    joint_index = nearest[keep][order]
    frames = [forward_kinematics(dh, joints[j][1]) for j in joint_index]  # once per sample
    # tool0 in base_link is the last DH frame; R maps tool0 vectors into base_link
    base = np.array([f[-1][:3, :3] @ forces[i][1] for f, i in zip(frames, force_index)])
    # Integrate the force over the window: each sample over the step before it (a sensor's
    # sample is m (g - a) with a the velocity change over that step, as the sim's is: their sum
    # telescopes to the velocity change exactly). A hole's step is not integrated: its velocity
    # change, from the joint states, is added to what the integral is expected to be.
    gravity_vector = np.array([0.0, 0.0, -gravity])
    steps = np.diff(times)
    close = steps <= MAX_SAMPLE_GAP
    integral = np.sum(steps[close][:, None] * base[1:][close], axis=0)
    covered = float(np.sum(steps[close]))
    holes = np.flatnonzero(~close)

    def velocity(k: int) -> np.ndarray:
        return _tcp_velocity(frames[k], joints[joint_index[k]][2], tcp_offset)

    # the velocity change the covered steps did not see: the covered steps' accelerations add up
    # to v_last - v_first less the holes' changes (whatever the arm does at the window's ends)
    bridged = velocity(0) - velocity(len(times) - 1)
    for k in holes:
        bridged = bridged + velocity(k + 1) - velocity(k)
    # the covered integral is m (g T_covered + the velocity the holes gained)
    expected = gravity_vector * covered + bridged
    if covered <= 0.0 or not np.dot(expected, expected) > 0.0:
        return MassEstimate(
            None, used, f"the {used} wrench samples cover no time of the window (all holes)"
        )
    # the norms' ratio, as the env's held_mass (|mean force| / g): never negative, so that a light
    # object's noisy estimate is a small mass as in training, not a sign of "not measured"
    mass = float(np.linalg.norm(integral) / np.linalg.norm(expected))
    return MassEstimate(mass, used, uncovered=float(end - start - covered))
