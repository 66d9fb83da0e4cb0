"""The throwing envelope: where a basket can be thrown at (ROS-free).

One region of the table, ``goal_region`` in config/throw.yaml: a ring sector about the robot base,
``radius`` [low, high] m and ``azimuth_deg`` [low, high]. The env samples its baskets in it, the
sim node keeps a basket's back-and-forth path in it, and the policy refuses (``outside_envelope``)
a basket predicted outside it by more than its margin.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Envelope:
    """A ring sector about the base: radii (m) and azimuths (deg, from +x toward +y)."""

    radius: tuple[float, float]
    azimuth_deg: tuple[float, float]
    reference_time: float  # s after the decision when the region must hold the basket

    @classmethod
    def from_config(cls, throw_cfg: dict) -> "Envelope":
        """The ``goal_region`` of throw.yaml (``throw_cfg`` is that file's dict)."""
        region = throw_cfg["goal_region"]
        low, high = (float(v) for v in region["radius"])
        az_low, az_high = (float(v) for v in region["azimuth_deg"])
        if not 0.0 <= low <= high or not az_low <= az_high:
            raise ValueError(
                f"goal_region: radius {region['radius']} or azimuth "
                f"{region['azimuth_deg']} is not an interval"
            )
        return cls((low, high), (az_low, az_high), float(region["reference_time"]))

    def distance_from_base(self, xy: Sequence[float]) -> float:
        """Horizontal distance (m) of a point from the base axis."""
        return float(np.linalg.norm(np.asarray(xy, dtype=float)[:2]))

    def within_radius(self, xy: Sequence[float], margin: float = 0.0) -> bool:
        """The point's distance from the base lies in the radius interval (widened by margin)."""
        r = self.distance_from_base(xy)
        return self.radius[0] - margin <= r <= self.radius[1] + margin

    def contains(self, xy: Sequence[float], margin: float = 0.0) -> bool:
        """Inside the sector, widened by ``margin`` metres: radially, and sideways along the arc at
        the point's own radius (so the margin is the same distance in both directions)."""
        if not self.within_radius(xy, margin):
            return False
        r = self.distance_from_base(xy)
        azimuth = math.degrees(math.atan2(xy[1], xy[0]))
        slack = math.degrees(margin / max(r, 1e-6))
        return self.azimuth_deg[0] - slack <= azimuth <= self.azimuth_deg[1] + slack

    def holds_moving(
        self, xy: Sequence[float], velocity: Sequence[float], margin: float = 0.0
    ) -> bool:
        """A basket at ``xy`` moving at ``velocity`` (m/s) as the env's episodes hold one (its
        sample_episode): within the radii now and inside the sector ``reference_time`` later
        (each widened by ``margin``). Its azimuth now is not checked: a moving basket may be a
        little to the side of the sector as it comes in, and the policies were trained so."""
        ahead = np.asarray(xy, dtype=float)[:2] + np.asarray(velocity, dtype=float)[:2] * (
            self.reference_time
        )
        return self.within_radius(xy, margin) and self.contains(ahead, margin)

    def sample(self, rng: np.random.Generator) -> np.ndarray:
        """A point (2,) uniform in radius, then uniform in azimuth (two draws of ``rng``, in
        this order: the env's episodes depend on it)."""
        radius = rng.uniform(*self.radius)
        azimuth = math.radians(rng.uniform(*self.azimuth_deg))
        return np.array([radius * math.cos(azimuth), radius * math.sin(azimuth)])

    def describe(self, margin: float | None = None) -> str:
        """The envelope in words, for refusals."""
        text = f"radius {list(self.radius)} m, azimuth {list(self.azimuth_deg)} deg"
        return text if margin is None else f"{text}, margin {margin} m"
