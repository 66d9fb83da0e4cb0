"""One RGB-D frame in, detections out: basket, obstacle and objects on the table (ROS-free).

Pipeline per frame (``Perception.process``):
 1. Back-project the depth through the camera intrinsics and the camera-to-base transform; keep the
    points above the table plane (z = 0), inside the table's footprint and within range.
 2. Remove the arm: points near its links (forward kinematics of the measured joint positions).
 3. Classify each point's colour: the basket's blue, the obstacle's red, or other (HSV, from the
    colours in scene.yaml); connected components per class in the image, split at depth jumps.
 4. A blob of the basket's (obstacle's) colour with a footprint of that box is the basket
    (obstacle): its pose is fitted with the box's known size to the edges that are really seen.
    Every other blob is an object: top height, footprint and colour, labelled against the catalog;
    when the label is certain its catalog footprint corrects the centre for the hidden far side.
 5. A top-down grasp over the footprint's centre, as deep as a 2F-140 reaches (throw_sim's rule).

Nothing here reads the simulator: only the images, the intrinsics, the camera pose from scene.yaml
and (optionally) the arm's joint positions.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import cv2
import numpy as np

from .camera import Intrinsics, RayCache, scene_camera
from .geometry import (
    axes,
    footprint,
    grasp_height,
    top_down_grasp_quaternion,
    wrap_half_turn,
    yaw_quaternion,
)
from .labelling import Labeller
from .robot_mask import RobotModel

BASKET, OBSTACLE, OBJECT = "basket", "obstacle", "object"
_CLASS_BASKET, _CLASS_OBSTACLE, _CLASS_OTHER = 1, 2, 3
# The fewest pixels of a blob at any resolution (segmentation.min_pixels scales with the image):
# below it a blob is a few noisy depth pixels, not an object to pick.
MIN_BLOB_PIXELS = 4
_PROBE = 0.015  # m beyond a seen edge where we look for what ended it (border, occluder)
_OCCLUDER = 0.02  # m nearer than the probe point: something in front hides the edge


@dataclass
class Detection:
    """One segment of one frame, in the base frame (metres, radians; quaternions xyzw).

    ``size`` holds the extents along the object's own x, y, z axes; ``yaw`` turns x about the base
    z (objects: x = the footprint's long side; basket and obstacle: x = the first side in
    scene.yaml). ``grasp_*`` are None for the basket and the obstacle."""

    kind: str  # basket | obstacle | object
    label: str  # "basket", "obstacle", a catalog name or "unknown"
    label_confidence: float
    position: np.ndarray  # centre of the object's bounding box
    size: np.ndarray
    yaw: float
    orientation: np.ndarray
    grasp_position: np.ndarray | None
    grasp_orientation: np.ndarray | None
    grasp_width: float | None  # the short side the fingers close across
    graspable: bool
    position_std: np.ndarray  # per axis, for the tracker's measurement noise
    pixels: int
    bbox: tuple[int, int, int, int]  # u, v, width, height in the image
    colour: np.ndarray  # median RGB 0..255
    truncated: bool = False  # an edge cut by the image border or an occluder
    label_scores: dict[str, float] = field(default_factory=dict)
    stamp: float = 0.0  # of the frame it was seen in (s)


def _config_hsv(colour) -> np.ndarray:
    rgb = (
        np.clip(np.asarray(colour[:3], dtype=float) * 255.0, 0, 255)
        .astype(np.uint8)
        .reshape(1, 1, 3)
    )
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV).reshape(3).astype(float)


def _check_image(name: str, array, dtype, ndim: int) -> np.ndarray:
    if not isinstance(array, np.ndarray):
        raise ValueError(f"{name} must be a numpy array, got {type(array).__name__}")
    if array.size == 0:
        raise ValueError(f"{name} is empty (shape {array.shape})")
    if array.dtype != dtype:
        hint = (
            " (metres; convert 16UC1 millimetres with .astype(np.float32) / 1000)"
            if name == "depth"
            else ""
        )
        raise ValueError(f"{name} must have dtype {np.dtype(dtype).name}{hint}, got {array.dtype}")
    if array.ndim != ndim or (ndim == 3 and array.shape[2] != 3):
        want = "(H, W, 3)" if ndim == 3 else "(H, W)"
        raise ValueError(f"{name} must have shape {want}, got {array.shape}")
    return array


class Perception:
    """Segmentation, pose, size, label and grasp of everything on the table, per RGB-D frame."""

    def __init__(
        self,
        cfg: dict,
        perception_cfg: dict,
        catalog: dict[str, dict] | None = None,
        camera_to_base: np.ndarray | None = None,
    ):
        """``cfg``: throw_sim's ``load_config()`` (scene, robot, objects); ``perception_cfg``:
        ``load_perception_config()``; ``catalog`` overrides ``cfg["objects"]``; ``camera_to_base``
        overrides the camera pose of scene.yaml (4x4, optical frame)."""
        self.cfg = cfg
        self.pcfg = perception_cfg
        scene = cfg["scene"]
        self.set_camera_to_base(
            scene_camera(scene)[1] if camera_to_base is None else camera_to_base
        )
        self.labeller = Labeller(
            cfg["objects"] if catalog is None else catalog, perception_cfg["labelling"]
        )
        self.robot = RobotModel(cfg["robot"], perception_cfg["robot"]["margin"])
        self.gripper_cfg = cfg["robot"]["gripper"]
        seg = perception_cfg["segmentation"]
        table = scene["table"]
        margin = seg["table_margin"]
        half = np.asarray(table["size"][:2], dtype=float) / 2
        centre = np.asarray(table["centre_xy"], dtype=float)
        self.table_low = (centre - half - margin).astype(np.float32)
        self.table_high = (centre + half + margin).astype(np.float32)
        col = perception_cfg["colour"]
        self.class_colours = {
            _CLASS_BASKET: _config_hsv(scene["basket"]["colour"]),
            _CLASS_OBSTACLE: _config_hsv(scene["obstacle"]["colour"]),
        }
        self.known = {
            BASKET: np.asarray(scene["basket"]["size"], dtype=float),
            OBSTACLE: np.asarray(scene["obstacle"]["size"], dtype=float),
        }
        self.known_chroma = {
            BASKET: np.asarray(scene["basket"]["colour"][:3]),
            OBSTACLE: np.asarray(scene["obstacle"]["colour"][:3]),
        }
        self.hue_tolerance = col["hue_tolerance"]
        self._rays: RayCache | None = None
        self.last_timings: dict[str, float] = {}  # CPU seconds per stage of the latest process()

    @classmethod
    def from_config(cls, config_dir=None, objects_file=None, perception_file=None) -> "Perception":
        """A Perception from the configuration files (the installed ones where None)."""
        from throw_core.config import load_config

        from .config import load_perception_config

        return cls(load_config(config_dir, objects_file), load_perception_config(perception_file))

    def set_camera_to_base(self, camera_to_base) -> None:
        """Use this camera(optical frame)-to-base 4x4 transform from now on (e.g. from tf)."""
        t = np.asarray(camera_to_base, dtype=float)
        if (
            t.shape != (4, 4)
            or not np.all(np.isfinite(t))
            or not np.allclose(t[3], [0, 0, 0, 1])
            or not np.allclose(t[:3, :3] @ t[:3, :3].T, np.eye(3), atol=1e-6)
            or np.linalg.det(t[:3, :3]) < 0
        ):
            raise ValueError(
                "camera_to_base must be a finite 4x4 rigid transform (rotation + translation)"
            )
        self.camera_to_base = t

    # --- inputs -------------------------------------------------------------------------------
    def _validate(self, rgb, depth, intrinsics, stamp, joint_positions):
        _check_image("rgb", rgb, np.uint8, 3)
        _check_image("depth", depth, np.float32, 2)
        if rgb.shape[:2] != depth.shape:
            raise ValueError(
                f"rgb {rgb.shape[:2]} and depth {depth.shape} differ in size: "
                "register depth to colour"
            )
        k = Intrinsics.parse(intrinsics)
        if (k.height, k.width) != depth.shape:
            raise ValueError(
                f"intrinsics are for {k.width}x{k.height}, the images are "
                f"{depth.shape[1]}x{depth.shape[0]}"
            )
        if (
            isinstance(stamp, bool)
            or not isinstance(stamp, (int, float, np.floating, np.integer))
            or not math.isfinite(float(stamp))
        ):
            raise ValueError(f"stamp must be finite seconds, got {stamp!r}")
        q = None
        if joint_positions is not None:
            try:
                q = np.asarray(joint_positions, dtype=float).reshape(-1)
            except (TypeError, ValueError):
                q = np.full(1, np.nan)
            if q.shape != (6,) or not np.all(np.isfinite(q)):
                raise ValueError(
                    "joint_positions must be 6 finite arm joint angles (rad), "
                    f"got {joint_positions!r}"
                )
        return k, q

    def rays(self, k: Intrinsics) -> RayCache:
        """The pixel rays for these intrinsics and the current camera pose (rebuilt on change)."""
        if self._rays is None or not self._rays.matches(k, self.camera_to_base):
            self._rays = RayCache(k, self.camera_to_base)
        return self._rays

    # --- the pipeline -------------------------------------------------------------------------
    def process(
        self, rgb: np.ndarray, depth: np.ndarray, intrinsics, stamp: float, joint_positions=None
    ) -> list[Detection]:
        """Detections of one registered RGB-D frame (rgb (H, W, 3) uint8, depth (H, W)
        float32 z-depth in metres, NaN or 0 where unknown). ValueError on unusable input."""
        clock = [time.thread_time()]  # CPU time: a busy machine's waiting is not counted
        timings = self.last_timings = {}

        def lap(stage: str):
            now = time.thread_time()
            timings[stage] = now - clock[0]
            clock[0] = now

        k, q = self._validate(rgb, depth, intrinsics, stamp, joint_positions)
        rays = self.rays(k)
        lap("validate")
        seg = self.pcfg["segmentation"]
        height, width = depth.shape
        flat_depth = depth.reshape(-1)

        # 1. points above the table, in range: a per-pixel depth interval (NaN falls outside)
        lo, hi = rays.height_band(seg["min_height"], seg["max_height"], seg["max_range"])
        nonzero = cv2.findNonZero(cv2.inRange(depth, lo, hi))  # u, v pairs in row order
        if nonzero is None:
            idx = np.zeros(0, np.int64)
        else:
            uv = nonzero.reshape(-1, 2)
            idx = uv[:, 1].astype(np.int64) * width + uv[:, 0]
        if not len(idx):
            if not np.isfinite(depth).any():
                raise ValueError("depth has no finite value: no depth image (all NaN or inf)")
            return []
        pts = rays.points(idx, flat_depth[idx])
        keep = (pts[:, 0] >= self.table_low[0]) & (pts[:, 0] <= self.table_high[0])
        keep &= (pts[:, 1] >= self.table_low[1]) & (pts[:, 1] <= self.table_high[1])
        lap("points")
        # 2. the arm
        if q is not None:
            keep &= ~self.robot.mask(pts, q)
        idx = idx[keep]
        lap("robot")
        if not len(idx):
            return []
        # 3. colour classes, blobs
        colours = rgb.reshape(-1, 3)[idx]
        hsv = cv2.cvtColor(colours.reshape(-1, 1, 3), cv2.COLOR_RGB2HSV).reshape(-1, 3)
        classes = self._colour_classes(hsv)
        class_image = np.zeros(height * width, dtype=np.uint8)
        class_image[idx] = classes
        class_image = class_image.reshape(height, width)
        rows, cols = idx // width, idx % width
        v0, v1, u0, u1 = int(rows.min()), int(rows.max()) + 1, int(cols.min()), int(cols.max()) + 1
        crop = class_image[v0:v1, u0:u1]
        depth_crop = depth[v0:v1, u0:u1]
        frame = _Frame(rgb, depth, k, rays)
        min_pixels = self.min_pixels(width, height)
        blobs = {c: [] for c in (_CLASS_BASKET, _CLASS_OBSTACLE, _CLASS_OTHER)}
        for c in blobs:
            blobs[c] = [
                _Blob(pixels, frame)
                for pixels in self._components(
                    crop == c,
                    depth_crop,
                    (u0, v0),
                    split=c != _CLASS_BASKET,
                    width=width,
                    min_pixels=min_pixels,
                )
            ]
        lap("segment")

        detections = []
        for kind, c in ((BASKET, _CLASS_BASKET), (OBSTACLE, _CLASS_OBSTACLE)):
            group, rest = self._known_group(blobs[c], kind, frame)
            if group is not None:
                det = self._known_detection(group, kind, frame)
                if det is not None:
                    detections.append(det)
            blobs[_CLASS_OTHER].extend(rest)
        lap("boxes")
        for blob in sorted(blobs[_CLASS_OTHER], key=lambda b: -len(b)):
            # An object cut by the image border cannot be measured (nor a box's sliver labelled).
            if frame.touches_border(blob.pixels) or (
                q is None and self._looks_like_robot(blob, frame)
            ):
                continue
            detections.append(self._object_detection(blob, frame))
        lap("objects")
        for det in detections:
            det.stamp = float(stamp)
        return detections

    def _colour_classes(self, hsv: np.ndarray) -> np.ndarray:
        col = self.pcfg["colour"]
        h, s, v = (
            hsv[:, 0].astype(np.int16),
            hsv[:, 1].astype(np.int16),
            hsv[:, 2].astype(np.int16),
        )
        out = np.full(len(hsv), _CLASS_OTHER, dtype=np.uint8)
        bright = v >= col["min_value"]
        for c, ref in self.class_colours.items():
            dh = np.abs(h - int(round(ref[0])))
            dh = np.minimum(dh, 180 - dh)
            out[
                bright & (dh <= self.hue_tolerance) & (s >= col["min_saturation_ratio"] * ref[1])
            ] = c
        return out

    def min_pixels(self, width: int, height: int) -> int:
        """The fewest pixels a blob keeps in an image of this size: segmentation.min_pixels is for
        the camera's full resolution (scene.yaml camera), scaled by the pixel count (an object
        covers a quarter of the pixels at half the resolution), at least MIN_BLOB_PIXELS."""
        cam = self.cfg["scene"]["camera"]
        share = (width * height) / float(cam["width"] * cam["height"])
        return max(MIN_BLOB_PIXELS, round(self.pcfg["segmentation"]["min_pixels"] * share))

    def _components(
        self,
        mask: np.ndarray,
        depth: np.ndarray,
        offset,
        split: bool,
        width: int,
        min_pixels: int,
    ) -> list[np.ndarray]:
        """Flat pixel indices of each connected blob of ``mask`` (a crop at ``offset``) with enough
        pixels (``min_pixels``); with ``split`` a blob is cut where neighbouring depths jump (one
        object in front of another: the farther side of the jump is dropped)."""
        seg = self.pcfg["segmentation"]
        if not mask.any():
            return []
        mask8 = mask.view(np.uint8)
        n, labels, stats, _ = cv2.connectedComponentsWithStats(mask8, connectivity=8)
        out = []
        for label in range(1, n):
            x, y, w, h, area = stats[label]
            if area < min_pixels:
                continue
            sub = labels[y : y + h, x : x + w] == label
            pieces = [sub]
            if split and w > 1 and h > 1:
                pieces = self._split_at_depth_jumps(
                    sub, depth[y : y + h, x : x + w], seg["depth_split"]
                )
            for piece in pieces:
                ys, xs = np.nonzero(piece)
                if len(ys) >= min_pixels:
                    out.append((ys + y + offset[1]) * width + (xs + x + offset[0]))
        return out

    @staticmethod
    def _split_at_depth_jumps(sub: np.ndarray, depth: np.ndarray, jump: float) -> list[np.ndarray]:
        d = np.where(sub, depth, np.nan)
        cut = np.zeros_like(sub)
        with np.errstate(invalid="ignore"):
            dx = d[:, 1:] - d[:, :-1]  # > 0: the right pixel is farther
            cut[:, 1:] |= dx > jump
            cut[:, :-1] |= dx < -jump
            dy = d[1:, :] - d[:-1, :]
            cut[1:, :] |= dy > jump
            cut[:-1, :] |= dy < -jump
            # diagonal neighbours too: 8-connectivity would join across a diagonal jump
            dd = d[1:, 1:] - d[:-1, :-1]
            cut[1:, 1:] |= dd > jump
            cut[:-1, :-1] |= dd < -jump
            da = d[1:, :-1] - d[:-1, 1:]
            cut[1:, :-1] |= da > jump
            cut[:-1, 1:] |= da < -jump
        if not cut.any():
            return [sub]
        rest = (sub & ~cut).view(np.uint8)
        n, labels = cv2.connectedComponents(rest, connectivity=8)
        return [labels == i for i in range(1, n)]

    # --- basket and obstacle --------------------------------------------------------------------
    def _known_group(self, blobs: list["_Blob"], kind: str, frame: "_Frame"):
        """The largest blob of the box's colour plus the fragments (the box seen around an
        occluder) that fit in the box's footprint with it; (group or None, the blobs left over)."""
        if not blobs:
            return None, []
        kb = self.pcfg["known_boxes"]
        size = self.known[kind]
        long_k, short_k = max(size[:2]), min(size[:2])
        blobs = sorted(blobs, key=lambda b: -len(b))
        group, rest = blobs[0], []
        for blob in blobs[1:]:
            merged = group.merged(blob)
            _, long_m, short_m, _ = footprint(merged.hull)
            if (
                long_m <= long_k + kb["size_tolerance"]
                and short_m <= short_k + kb["size_tolerance"]
            ):
                group = merged
            else:
                rest.append(blob)
        _, long_m, short_m, _ = footprint(group.hull)
        fits = (
            long_m >= kb["min_fraction"] * long_k
            and long_m <= long_k + kb["size_tolerance"]
            and short_m <= short_k + kb["size_tolerance"]
        )
        # The top is seen even when a side is hidden: it must be the box's (a red can is no
        # obstacle).
        top = group.top()
        fits = fits and abs(top - size[2]) <= kb["size_tolerance"]
        if not fits:
            return None, blobs
        return group, rest

    def _fit_sides(self, xy: np.ndarray, known_sides, probe_z: float, frame: "_Frame"):
        """Centre and sides of a footprint of known side lengths (long, short) from the points
        seen: a side seen whole is centred; a side seen short keeps the end that is really an edge
        (the other is cut by the image border or an occluder, or -- when neither is -- hidden
        behind the object: the end nearer the camera is the edge). Returns the centre, the sides
        (long, short), the yaw of the long side, whether an end was cut, and the extents seen
        (long, short)."""
        tol = self.pcfg["known_boxes"]["full_extent_tolerance"]
        centre, long_m, short_m, yaw = footprint(xy)
        ax = axes(yaw)
        rel = (xy - centre) @ ax.T
        lo, hi = rel.min(axis=0), rel.max(axis=0)
        sides = [long_m, short_m]
        shift = np.zeros(2)
        truncated = False
        camera_xy = frame.rays.origin[:2].astype(float)
        for a, known in enumerate(known_sides):
            seen = hi[a] - lo[a]
            if seen >= known - tol:
                shift[a] = (lo[a] + hi[a]) / 2
                continue
            ends = [centre + ax[a] * lo[a], centre + ax[a] * hi[a]]
            cut_lo = frame.edge_cut(ends[0] - ax[a] * _PROBE, probe_z)
            cut_hi = frame.edge_cut(ends[1] + ax[a] * _PROBE, probe_z)
            truncated |= cut_lo or cut_hi
            if cut_lo and not cut_hi:
                shift[a] = hi[a] - known / 2
            elif cut_hi and not cut_lo:
                shift[a] = lo[a] + known / 2
            elif cut_lo and cut_hi:
                shift[a] = (lo[a] + hi[a]) / 2
            else:
                near_lo = np.linalg.norm(ends[0] - camera_xy) < np.linalg.norm(ends[1] - camera_xy)
                shift[a] = lo[a] + known / 2 if near_lo else hi[a] - known / 2
            sides[a] = known
        return centre + shift @ ax, sides, yaw, truncated, hi - lo

    @staticmethod
    def _fit_round(xy: np.ndarray, diameter: float, frame: "_Frame"):
        """Centre of a round footprint of known diameter: across the view the silhouette is whole,
        along it the far side is hidden -- the nearest point seen is the near edge."""
        centroid = xy.mean(axis=0)
        along = centroid - frame.rays.origin[:2].astype(float)
        along /= max(float(np.linalg.norm(along)), 1e-9)
        across = np.array([-along[1], along[0]])
        a, c = xy @ along, xy @ across
        centre = (a.min() + diameter / 2) * along + (c.min() + c.max()) / 2 * across
        return centre, [diameter, diameter]

    def _known_detection(self, blob: "_Blob", kind: str, frame: "_Frame") -> Detection | None:
        size = self.known[kind]
        top = blob.top()
        long_k, short_k = max(size[:2]), min(size[:2])
        centre, _, yaw, truncated, seen = self._fit_sides(blob.hull, (long_k, short_k), top, frame)
        # A box cut by the border or an occluder is fitted from fewer edges: trust it less
        # (std over the seen share squared), and not at all when little of its footprint is left
        # (its yaw then follows the cut, not the box: 3 cm off with a third of the basket seen).
        visible = float(np.clip(seen[0] / long_k, 0, 1) * np.clip(seen[1] / short_k, 0, 1))
        kb = self.pcfg["known_boxes"]
        if truncated and visible < kb["min_visible"]:
            return None
        if size[0] < size[1]:  # report the yaw of the box's own x side (scene.yaml order)
            yaw = wrap_half_turn(yaw + math.pi / 2)
        # It qualified with its top at the box's height: it stands on the table. (Taking the bottom
        # from the top would lift it by the depth noise the top's high percentile rides on.)
        bottom = 0.0
        colour = frame.median_colour(blob.pixels)
        chroma_d = np.linalg.norm(_chroma(colour) - _chroma(self.known_chroma[kind]))
        confidence = float(
            math.exp(-0.5 * (chroma_d / self.pcfg["labelling"]["chroma_sigma"]) ** 2)
        )
        std = self.pcfg["tracking"]["measurement_std"][kind] / (visible**2 if truncated else 1.0)
        return Detection(
            kind=kind,
            label=kind,
            label_confidence=confidence,
            position=np.array([centre[0], centre[1], bottom + size[2] / 2]),
            size=size.copy(),
            yaw=yaw,
            orientation=yaw_quaternion(yaw),
            grasp_position=None,
            grasp_orientation=None,
            grasp_width=None,
            graspable=False,
            position_std=np.full(3, std),
            pixels=len(blob),
            bbox=frame.bbox(blob.pixels),
            colour=colour,
            truncated=truncated,
            label_scores={kind: confidence},
        )

    # --- objects --------------------------------------------------------------------------------
    def _looks_like_robot(self, blob: "_Blob", frame: "_Frame") -> bool:
        """Without joint positions: a grey blob that reaches the robot's base, or floats above
        anything it could rest on (the basket's and obstacle's tops), is the arm."""
        rc = self.pcfg["robot"]
        colours = frame.rgb.reshape(-1, 3)[blob.pixels]
        hsv = cv2.cvtColor(colours.reshape(-1, 1, 3), cv2.COLOR_RGB2HSV).reshape(-1, 3)
        if np.median(hsv[:, 1]) > rc["fallback_max_saturation"]:
            return False
        pts = blob.pts
        floating = (
            float(np.percentile(pts[:, 2], 0.5))
            > max(self.known[BASKET][2], self.known[OBSTACLE][2]) + 0.05
        )
        return floating or bool(
            np.any(np.hypot(pts[:, 0], pts[:, 1]) < rc["fallback_base_radius"])
        )

    def _object_detection(self, blob: "_Blob", frame: "_Frame") -> Detection:
        lab = self.pcfg["labelling"]
        pts = blob.pts
        top = blob.top()
        low_seen = float(np.percentile(pts[:, 2], 0.5))
        # Resting on the table, the lowest visible points are just above the height threshold.
        bottom = 0.0 if low_seen < 2.5 * self.pcfg["segmentation"]["min_height"] else low_seen
        centre, long_m, short_m, yaw = footprint(blob.hull)
        colour = frame.median_colour(blob.pixels)
        label, confidence, scores = self.labeller.classify(colour, (top - bottom, long_m, short_m))
        sides = [long_m, short_m]
        entry = self.labeller.entry(label) if confidence >= lab["certain"] else None
        if entry is not None:
            extent = entry.high - entry.low
            # Boxes and cylinders show their whole top: the footprint is whole. A sphere hides its
            # far side (8 mm of centre error along the view, uncorrected); the banana's low rounded
            # ends hide about evenly (no shift: 7 mm worst along the view).
            if entry.round_footprint:
                centre, sides = self._fit_round(pts[:, :2], float(max(extent[:2])), frame)
            com_z = bottom + (entry.com[2] - entry.low[2])
        else:
            com_z = (top + bottom) / 2
        grasp_z = grasp_height(
            com_z, top, self.gripper_cfg, floor=0.0
        )  # standing on the table top
        stroke = float(self.gripper_cfg["stroke"])
        std = self.pcfg["tracking"]["measurement_std"][OBJECT]
        return Detection(
            kind=OBJECT,
            label=label,
            label_confidence=confidence,
            position=np.array([centre[0], centre[1], (top + bottom) / 2]),
            size=np.array([sides[0], sides[1], top - bottom]),
            yaw=yaw,
            orientation=yaw_quaternion(yaw),
            grasp_position=np.array([centre[0], centre[1], grasp_z]),
            grasp_orientation=top_down_grasp_quaternion(yaw),
            grasp_width=float(sides[1]),
            graspable=bool(sides[1] < stroke),
            position_std=np.full(3, std),
            pixels=len(blob),
            bbox=frame.bbox(blob.pixels),
            colour=colour,
            truncated=False,
            label_scores=scores,
        )  # border-cut objects were dropped


def _chroma(rgb) -> np.ndarray:
    rgb = np.asarray(rgb, dtype=float)
    return rgb[:2] / max(float(rgb.sum()), 1e-9)


class _Blob:
    """One segment: its pixels, base-frame points and the convex hull of their footprint (what the
    minimum-area rectangle and the extreme points depend on)."""

    __slots__ = ("pixels", "pts", "_hull", "_top")

    def __init__(self, pixels: np.ndarray, frame: "_Frame | None", pts: np.ndarray | None = None):
        self.pixels = pixels
        self.pts = frame.points(pixels) if pts is None else pts
        self._hull = None
        self._top = None

    def __len__(self) -> int:
        return int(len(self.pixels))

    @property
    def hull(self) -> np.ndarray:
        if self._hull is None:
            xy = np.ascontiguousarray(self.pts[:, :2], dtype=np.float32)
            self._hull = cv2.convexHull(xy).reshape(-1, 2) if len(xy) >= 3 else xy
        return self._hull

    def top(self) -> float:
        """Height of the top (a high percentile: robust to a stray pixel)."""
        if self._top is None:
            self._top = float(np.percentile(self.pts[:, 2], 99.5))
        return self._top

    def merged(self, other: "_Blob") -> "_Blob":
        blob = _Blob(
            np.concatenate([self.pixels, other.pixels]), None, np.vstack([self.pts, other.pts])
        )
        both = np.vstack([self.hull, other.hull])
        blob._hull = cv2.convexHull(both).reshape(-1, 2) if len(both) >= 3 else both
        return blob


class _Frame:
    """The images of the frame being processed, with per-pixel lookups."""

    def __init__(self, rgb: np.ndarray, depth: np.ndarray, k: Intrinsics, rays: RayCache):
        self.rgb, self.depth, self.k, self.rays = rgb, depth, k, rays
        self.flat_depth = depth.reshape(-1)

    def points(self, pixels: np.ndarray) -> np.ndarray:
        return self.rays.points(pixels, self.flat_depth[pixels]).astype(np.float64)

    def median_colour(self, pixels: np.ndarray) -> np.ndarray:
        step = max(1, len(pixels) // 400)  # a few hundred pixels pin the median down
        return np.median(self.rgb.reshape(-1, 3)[pixels[::step]], axis=0).astype(float)

    def bbox(self, pixels: np.ndarray) -> tuple[int, int, int, int]:
        rows, cols = pixels // self.k.width, pixels % self.k.width
        return (
            int(cols.min()),
            int(rows.min()),
            int(cols.max() - cols.min() + 1),
            int(rows.max() - rows.min() + 1),
        )

    def touches_border(self, pixels: np.ndarray) -> bool:
        u, v, w, h = self.bbox(pixels)
        return u == 0 or v == 0 or u + w == self.k.width or v + h == self.k.height

    def edge_cut(self, xy, z: float) -> bool:
        """Is a seen edge's end cut: the probe point just beyond it outside the image, or hidden by
        something nearer than itself?"""
        uv, cam_z = self.rays.project([[xy[0], xy[1], z]])
        u, v = uv[0]
        if not (cam_z[0] > 0 and math.isfinite(u) and math.isfinite(v)):
            return True
        ui, vi = int(round(u)), int(round(v))
        if ui < 1 or vi < 1 or ui >= self.k.width - 1 or vi >= self.k.height - 1:
            return True
        window = self.depth[vi - 1 : vi + 2, ui - 1 : ui + 2]
        with np.errstate(invalid="ignore"):
            return bool(
                np.nanmin(np.where(np.isfinite(window), window, np.inf)) < cam_z[0] - _OCCLUDER
            )
