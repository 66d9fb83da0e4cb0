"""The world model: detections tracked over time, one filter per track (ROS-free).

State (x, y, z, vx, vy, vz) in the base frame; the measurement is a detection's centre with its
``position_std``. Each kind's filter (perception.yaml ``tracking.filter``) is either ``cv``, a
constant-velocity Kalman filter with a white-noise acceleration process model (``CvMotion``), or
``imm``, an interacting multiple model estimator (filterpy's ``IMMEstimator``, ``ImmMotion``) of
three such filters: constant velocity with little process noise, manoeuvring (the same model
with a large one) and stationary (the velocity held at zero), switching as a continuous-time
Markov chain of configured mean sojourn times. ``WorldModel.predict(t)`` gives a track's state
predicted to a time (the landing, for the decision) with its covariance: for the IMM the
moment-matched mixture of its models' predictions. Association is greedy nearest
neighbour on the Mahalanobis distance of the innovation, gated by a chi-square bound and a
distance cap, between detections and tracks of the same kind (basket, obstacle, object). A track
not matched in a frame is predicted and reported ``tracked = False``; after ``timeout`` seconds
unseen it is dropped. Labels are smoothed over frames; size and yaw follow the latest detection
(yaw unwrapped over the shape's symmetry).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from filterpy.common import Q_discrete_white_noise
from filterpy.kalman import IMMEstimator, KalmanFilter

from .config import IMM_MODELS
from .geometry import yaw_quaternion
from .perception import BASKET, Detection

_H = np.hstack([np.eye(3), np.zeros((3, 3))])


@dataclass
class Track:
    """One tracked thing as the world model reports it (base frame; quaternions xyzw)."""

    id: int
    kind: str  # basket | obstacle | object
    label: str
    label_confidence: float
    position: np.ndarray  # (3,)
    velocity: np.ndarray  # (3,)
    size: np.ndarray  # extents along the object's x, y, z
    orientation: np.ndarray  # (4,) yaw about z
    grasp_position: np.ndarray | None
    grasp_orientation: np.ndarray | None
    grasp_width: float | None
    graspable: bool
    covariance: np.ndarray  # (6, 6) over position and velocity
    tracked: bool  # matched to a detection in the latest frame (and not stale)
    last_seen: float  # stamp of the last matching detection
    first_seen: float
    measured: np.ndarray  # (3,) the last matching detection's centre (at last_seen), unfiltered
    hits: int  # frames it was matched in
    basket: bool = False
    label_scores: dict[str, float] = field(default_factory=dict)


class CvMotion:
    """The constant-velocity Kalman filter: white-noise acceleration of ``accel_std``."""

    def __init__(self, position, position_std, speed_std: float, accel_std: float):
        self.accel_std = float(accel_std)
        self.kf = _kalman(position, position_std, speed_std)

    @property
    def x(self) -> np.ndarray:
        """The state (6, 1)."""
        return self.kf.x

    @property
    def P(self) -> np.ndarray:  # noqa: N802 (the filter's own name)
        """Its covariance (6, 6)."""
        return self.kf.P

    def predicted(self, dt: float, switching: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """State and covariance ``dt`` s on, without changing the filter (``switching``: for the
        IMM's sake, changes nothing here)."""
        if dt <= 0:
            return self.kf.x.copy(), self.kf.P.copy()
        f, q = transition(dt, self.accel_std)
        return f @ self.kf.x, f @ self.kf.P @ f.T + q

    def predict(self, dt: float):
        """Move the filter ``dt`` s on."""
        f, q = transition(dt, self.accel_std)
        self.kf.predict(F=f, Q=q)

    def update(self, z: np.ndarray, r: np.ndarray):
        """Fold in a measured position ``z`` (3,) of covariance ``r``."""
        self.kf.update(z.reshape(3, 1), R=r)

    def distance2(self, z: np.ndarray, r: np.ndarray) -> float:
        """Squared Mahalanobis distance of a measured position from the prediction."""
        return _distance2(self.kf.x, self.kf.P, z, r)


class ImmMotion:
    """An interacting multiple model estimator (filterpy's IMMEstimator) over IMM_MODELS: constant
    velocity (``imm_cv_accel_std``), manoeuvring (``imm_manoeuvre_accel_std``) and stationary
    (the velocity reset to zero each step; the position drifts by ``imm_stationary_drift_std``
    m/sqrt(s), the velocity's spread is ``imm_stationary_speed_std``). The mode switches as a
    continuous-time Markov chain: each model is left at the rate 1 / its ``imm_sojourn`` (s),
    to either other model alike, so that the transition matrix of a step of dt s is expm(L dt)
    whatever the frame rate.

    filterpy's estimator is driven so: before each predict its transition matrix is set for the
    step and its mixing probabilities recomputed; after it the mode probabilities become the
    predicted ones (and the matrix the identity), so that an update weighs the likelihoods by
    them and a second predict without an update goes on from them."""

    def __init__(self, position, position_std, speed_std: float, cfg: dict):
        self.cfg = cfg
        filters = [_kalman(position, position_std, speed_std) for _ in IMM_MODELS]
        initial = np.array([float(cfg["imm_initial"][m]) for m in IMM_MODELS])
        self.imm = IMMEstimator(filters, initial / initial.sum(), np.eye(len(IMM_MODELS)))
        rates = np.array([1.0 / float(cfg["imm_sojourn"][m]) for m in IMM_MODELS])
        n = len(IMM_MODELS)
        self.generator = (np.ones((n, n)) - n * np.eye(n)) * (rates[:, None] / (n - 1))

    @property
    def x(self) -> np.ndarray:
        """The combined state (6, 1)."""
        return self.imm.x

    @property
    def P(self) -> np.ndarray:  # noqa: N802 (the filter's own name)
        """Its covariance (6, 6), the spread between the models included."""
        return self.imm.P

    @property
    def probabilities(self) -> dict[str, float]:
        """Each model's probability now."""
        return {m: float(p) for m, p in zip(IMM_MODELS, self.imm.mu)}

    def transition_matrix(self, dt: float) -> np.ndarray:
        """M[i, j]: the probability of model j dt s after model i (filterpy's layout)."""
        return _expm(self.generator * dt)

    def _models(self, dt: float) -> list[tuple[np.ndarray, np.ndarray]]:
        cfg = self.cfg
        cv = transition(dt, float(cfg["imm_cv_accel_std"]))
        manoeuvre = transition(dt, float(cfg["imm_manoeuvre_accel_std"]))
        still = np.eye(6)
        still[3:, 3:] = 0.0
        q = np.diag(
            np.r_[
                np.full(3, float(cfg["imm_stationary_drift_std"]) ** 2 * dt),
                np.full(3, float(cfg["imm_stationary_speed_std"]) ** 2),
            ]
        )
        return [cv, manoeuvre, (still, q)]

    def predicted(self, dt: float, switching: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """The IMM's prediction ``dt`` s on, without changing it: the models mixed for the step,
        each predicted, and their moment-matched mixture under the predicted mode probabilities.
        ``switching`` False holds the models as they are (no switch over the step: each model
        predicted from its own state, weighed by its probability now)."""
        if dt <= 0:
            return self.imm.x.copy(), self.imm.P.copy()
        mu = self.imm.mu
        m = self.transition_matrix(dt) if switching else np.eye(len(IMM_MODELS))
        cbar = mu @ m
        omega = (m * mu[:, None]) / cbar[None, :]  # omega[i, j]: i's share in j's start
        xs = [f.x for f in self.imm.filters]
        ps = [f.P for f in self.imm.filters]
        means, covs = [], []
        for j, (f, q) in enumerate(self._models(dt)):
            x0 = sum(omega[i, j] * xs[i] for i in range(len(xs)))
            p0 = sum(omega[i, j] * (ps[i] + (xs[i] - x0) @ (xs[i] - x0).T) for i in range(len(xs)))
            means.append(f @ x0)
            covs.append(f @ p0 @ f.T + q)
        return _mixture(cbar, means, covs)

    def predict(self, dt: float):
        """Move the IMM ``dt`` s on (see the class text)."""
        imm = self.imm
        imm.M = self.transition_matrix(dt)
        imm._compute_mixing_probabilities()
        for kf, (f, q) in zip(imm.filters, self._models(dt)):
            kf.F, kf.Q = f, q
        imm.predict()
        imm.mu = imm.cbar.copy()
        imm.M = np.eye(len(IMM_MODELS))
        imm._compute_mixing_probabilities()
        imm._compute_state_estimate()

    def distance2(self, z: np.ndarray, r: np.ndarray) -> float:
        """Squared Mahalanobis distance of a measured position from the prediction of the model
        it fits best: a detection any one model explains is the track's (the gate of the
        combined estimate, narrowed by the steady models, would refuse the first frames of a
        manoeuvre)."""
        return min(_distance2(kf.x, kf.P, z, r) for kf in self.imm.filters)

    def update(self, z: np.ndarray, r: np.ndarray):
        """Fold in a measured position ``z`` (3,) of covariance ``r``."""
        for kf in self.imm.filters:
            kf.R = r
        self.imm.update(z.reshape(3, 1))


def _kalman(position, position_std, speed_std: float) -> KalmanFilter:
    kf = KalmanFilter(dim_x=6, dim_z=3)
    kf.x = np.r_[np.asarray(position, dtype=float), np.zeros(3)].reshape(6, 1)
    kf.H = _H.copy()
    kf.P = np.diag(np.r_[np.square(position_std), np.full(3, float(speed_std) ** 2)])
    return kf


def _distance2(x: np.ndarray, p: np.ndarray, z: np.ndarray, r: np.ndarray) -> float:
    innovation = z - x[:3, 0]
    return float(innovation @ np.linalg.solve(p[:3, :3] + r, innovation))


def _expm(a: np.ndarray) -> np.ndarray:
    """exp(a) of a small matrix: Taylor to the 6th power after scaling, then squaring (the error
    is below 1e-12 for these 3 x 3 rate matrices; scipy's expm took 10 ms a call here)."""
    norm = float(np.abs(a).sum(axis=1).max())
    squarings = max(0, math.ceil(math.log2(norm)) + 4) if norm > 0 else 0
    a = a / 2.0**squarings
    out, term = np.eye(len(a)), np.eye(len(a))
    for k in range(1, 7):
        term = term @ a / k
        out = out + term
    for _ in range(squarings):
        out = out @ out
    return out


def _mixture(weights, means, covs) -> tuple[np.ndarray, np.ndarray]:
    """Mean and covariance of a Gaussian mixture (moment matched)."""
    mean = sum(w * m for w, m in zip(weights, means))
    cov = sum(w * (c + (m - mean) @ (m - mean).T) for w, m, c in zip(weights, means, covs))
    return mean, cov


def make_motion(kind: str, position, position_std, cfg: dict):
    """The filter ``cfg["filter"]`` gives a track of this kind (``cfg``: perception.yaml
    ``tracking``)."""
    if cfg["filter"][kind] == "imm":
        return ImmMotion(position, position_std, cfg["initial_speed_std"], cfg)
    return CvMotion(position, position_std, cfg["initial_speed_std"], cfg["process_accel_std"])


class _Filter:
    """A track's filter and the latest detection's attributes."""

    def __init__(self, track_id: int, det: Detection, stamp: float, cfg: dict):
        self.id = track_id
        self.kind = det.kind
        self.motion = make_motion(det.kind, det.position, det.position_std, cfg)
        self.stamp = stamp  # time the filter state refers to
        self.first_seen = stamp
        self.last_seen = stamp
        self.matched = True
        self.hits = 1
        self.scores = (
            dict(det.label_scores) if det.label_scores else {det.label: det.label_confidence}
        )
        self.det = det
        self.yaw = det.yaw

    def predicted(self, stamp: float, switching: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """State and covariance at ``stamp`` without changing the filter."""
        return self.motion.predicted(stamp - self.stamp, switching)

    def predict_to(self, stamp: float):
        dt = stamp - self.stamp
        if dt > 0:
            self.motion.predict(dt)
            self.stamp = stamp

    def correct(self, det: Detection, stamp: float, smoothing: float):
        self.motion.update(
            np.asarray(det.position, dtype=float), np.diag(np.square(det.position_std))
        )
        self.last_seen = stamp
        self.matched = True
        self.hits += 1
        new = dict(det.label_scores) if det.label_scores else {det.label: det.label_confidence}
        for name in set(self.scores) | set(new):
            self.scores[name] = (1 - smoothing) * self.scores.get(name, 0.0) + smoothing * new.get(
                name, 0.0
            )
        self.yaw = _closest_equivalent(
            det.yaw, self.yaw, math.pi / 2 if det.kind == BASKET else math.pi
        )
        self.det = det


def named_basket(tracks: list[Track]) -> Track | None:
    """The track perception_node names the basket (WorldModel.msg ``basket_id``): the one seen
    now, else the one seen last (an old track lingers until its timeout), else the one seen
    most. Not WorldModel.basket (the one seen most often): after the cv filter loses a basket at
    a sharp turn, that is the lost old track."""
    baskets = [t for t in tracks if t.basket]
    return max(baskets, key=lambda t: (t.tracked, t.last_seen, t.hits)) if baskets else None


def transition(dt: float, accel_std: float) -> tuple[np.ndarray, np.ndarray]:
    """Constant-velocity F and the discrete white-noise-acceleration Q over ``dt``."""
    f = np.eye(6)
    f[:3, 3:] = dt * np.eye(3)
    q = Q_discrete_white_noise(dim=2, dt=dt, var=accel_std**2, block_size=3, order_by_dim=False)
    return f, q


def _closest_equivalent(angle: float, reference: float, period: float) -> float:
    """``angle`` plus a multiple of ``period`` nearest to ``reference`` (a symmetric shape's
    yaw)."""
    return angle + period * round((reference - angle) / period)


class WorldModel:
    """Tracks of the basket, the obstacle and the objects; ``update`` per frame, ``snapshot`` on
    demand."""

    def __init__(self, tracking_cfg: dict):
        self.cfg = tracking_cfg
        self._tracks: list[_Filter] = []
        self._next_id = 1
        self.stamp: float | None = None  # latest update

    def reset(self):
        """Forget every track and the latest update's stamp."""
        self._tracks.clear()
        self.stamp = None

    def update(self, detections: list[Detection], stamp: float) -> list[Track]:
        """Fold one frame's detections in; returns the snapshot at ``stamp``."""
        if (
            isinstance(stamp, bool)
            or not isinstance(stamp, (int, float, np.floating, np.integer))
            or not math.isfinite(float(stamp))
        ):
            raise ValueError(f"stamp must be finite seconds, got {stamp!r}")
        stamp = float(stamp)
        if self.stamp is not None and stamp < self.stamp:
            raise ValueError(
                f"stamp {stamp:.6f} s is older than the last update ({self.stamp:.6f} s)"
            )
        for det in detections:
            if not isinstance(det, Detection):
                raise ValueError(f"detections must be Detection objects, got {type(det).__name__}")
        cfg = self.cfg
        for track in self._tracks:
            track.predict_to(stamp)
            track.matched = False
        # greedy nearest neighbour over gated pairs, closest (Mahalanobis) first
        pairs = []
        for ti, track in enumerate(self._tracks):
            x = track.motion.x
            for di, det in enumerate(detections):
                if det.kind != track.kind:
                    continue
                z = np.asarray(det.position, dtype=float)
                if float(np.linalg.norm(z - x[:3, 0])) > cfg["gate_distance"]:
                    continue
                d2 = track.motion.distance2(z, np.diag(np.square(det.position_std)))
                if d2 <= cfg["gate_chi2"]:
                    pairs.append((d2, ti, di))
        used_tracks, used_dets = set(), set()
        for _, ti, di in sorted(pairs):
            if ti in used_tracks or di in used_dets:
                continue
            used_tracks.add(ti)
            used_dets.add(di)
            self._tracks[ti].correct(detections[di], stamp, cfg["label_smoothing"])
        for di, det in enumerate(detections):
            if di not in used_dets:
                self._tracks.append(_Filter(self._next_id, det, stamp, cfg))
                self._next_id += 1
        self._tracks = [t for t in self._tracks if stamp - t.last_seen <= cfg["timeout"]]
        self.stamp = stamp
        return self.snapshot(stamp)

    def snapshot(self, stamp: float | None = None) -> list[Track]:
        """Every live track predicted to ``stamp`` (default: the latest update), without changing
        the filters. Tracks unseen for longer than the timeout at ``stamp`` are left out."""
        if stamp is None:
            stamp = self.stamp if self.stamp is not None else 0.0
        if (
            isinstance(stamp, bool)
            or not isinstance(stamp, (int, float, np.floating, np.integer))
            or not math.isfinite(float(stamp))
        ):
            raise ValueError(f"stamp must be finite seconds, got {stamp!r}")
        stamp = float(stamp)
        cfg = self.cfg
        out = []
        for t in self._tracks:
            if stamp - t.last_seen > cfg["timeout"]:
                continue
            x, p = t.predicted(stamp)
            label, confidence = max(t.scores.items(), key=lambda kv: kv[1])
            det = t.det
            shift = x[:3, 0] - det.position  # move the grasp with the track
            grasp = None if det.grasp_position is None else det.grasp_position + shift
            out.append(
                Track(
                    id=t.id,
                    kind=t.kind,
                    label=label,
                    label_confidence=float(confidence),
                    position=x[:3, 0].copy(),
                    velocity=x[3:, 0].copy(),
                    size=det.size.copy(),
                    orientation=yaw_quaternion(t.yaw),
                    grasp_position=grasp,
                    grasp_orientation=None
                    if det.grasp_orientation is None
                    else det.grasp_orientation.copy(),
                    grasp_width=det.grasp_width,
                    graspable=det.graspable,
                    covariance=p.copy(),
                    tracked=bool(t.matched and stamp - t.last_seen <= cfg["stale_after"]),
                    last_seen=t.last_seen,
                    first_seen=t.first_seen,
                    measured=np.asarray(det.position, dtype=float).copy(),
                    hits=t.hits,
                    basket=t.kind == BASKET,
                    label_scores=dict(t.scores),
                )
            )
        return out

    def basket(self, stamp: float | None = None) -> Track | None:
        """The basket track seen most often, if any."""
        baskets = [t for t in self.snapshot(stamp) if t.basket]
        return max(baskets, key=lambda t: t.hits) if baskets else None

    def _find(self, track_id: int) -> _Filter:
        if track_id:
            track = next((f for f in self._tracks if f.id == track_id), None)
        else:
            baskets = [f for f in self._tracks if f.kind == BASKET]
            track = max(baskets, key=lambda f: f.hits) if baskets else None
        if track is None:
            raise KeyError(f"no track {track_id}" if track_id else "no basket track")
        return track

    def predict(
        self, t: float, track_id: int = 0, switching: bool = True
    ) -> tuple[np.ndarray, np.ndarray]:
        """Mean (6,) and covariance (6, 6) of track ``track_id``'s state (x, y, z, vx, vy, vz)
        predicted to time ``t`` (default: the basket seen most often), without changing the
        filters: for the decision, the basket at the landing and how sure that is. An IMM track
        predicts with its models' switching over the horizon (their mixture), or ``switching``
        False with them held as they are now. KeyError when there is no such track."""
        x, p = self._find(track_id).predicted(float(t), switching)
        return x[:, 0].copy(), p.copy()

    def model_probabilities(self, track_id: int = 0) -> dict[str, float] | None:
        """An IMM track's model probabilities now (default the basket); None for a cv track.
        KeyError when there is no such track."""
        motion = self._find(track_id).motion
        return motion.probabilities if isinstance(motion, ImmMotion) else None


__all__ = ["CvMotion", "IMM_MODELS", "ImmMotion", "Track", "WorldModel", "transition"]
