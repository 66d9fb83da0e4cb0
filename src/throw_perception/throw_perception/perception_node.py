"""perception_node: RGB-D in, world model out (a thin adapter over Perception and WorldModel).

Subscribes to the colour and depth images and CameraInfo (sensor-data QoS) and /joint_states
(to mask the arm at each frame's stamp); serves /world_model (throw_interfaces/srv/GetWorldModel)
and publishes /world_model/markers (visualization_msgs/MarkerArray) for RViz. It never reads the
simulator's state. Unusable input is logged and skipped; the node keeps running.
Parameters: SPECS below says what each is; their defaults are config/perception_node.yaml, read
also when the node starts without --params-file.
"""

from __future__ import annotations

import bisect
from collections import deque

import numpy as np
from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from throw_interfaces.msg import TrackedObject
from throw_interfaces.msg import WorldModel as WorldModelMsg
from throw_interfaces.srv import GetWorldModel
from throw_core.node_main import run_node
from throw_core.parameters import Spec, declare_all, declare_builtins
from throw_core.ros_time import to_duration, to_seconds
from throw_core.ros_time import to_time as to_stamp

from .perception import Perception
from .tracking import WorldModel, named_basket

BASE_FRAME = "base_link"
ENCODINGS = {"rgb8": (np.uint8, 3), "32FC1": (np.float32, 1), "16UC1": (np.uint16, 1)}


def image_array(msg: Image, expected: tuple[str, ...]) -> np.ndarray:
    """The image as an array; ValueError on an unexpected encoding or a size mismatch."""
    if msg.encoding not in expected:
        raise ValueError(f"encoding {msg.encoding!r}, expected one of {expected}")
    dtype, channels = ENCODINGS[msg.encoding]
    itemsize = np.dtype(dtype).itemsize
    if msg.width == 0 or msg.height == 0:
        raise ValueError("empty image (0 pixels)")
    if msg.step < msg.width * channels * itemsize or len(msg.data) != msg.step * msg.height:
        raise ValueError(
            f"{len(msg.data)} bytes do not make a {msg.width}x{msg.height} {msg.encoding} image "
            f"with step {msg.step}"
        )
    if msg.is_bigendian:
        raise ValueError("big-endian images are not supported")
    rows = np.frombuffer(bytes(msg.data), dtype=np.uint8).reshape(msg.height, msg.step)
    pixels = rows[:, : msg.width * channels * itemsize].copy().view(dtype)
    array = (
        pixels.reshape(msg.height, msg.width, channels)
        if channels > 1
        else pixels.reshape(msg.height, msg.width)
    )
    if msg.encoding == "16UC1":  # millimetres (REP 118 allows both)
        array = np.where(array == 0, np.nan, array.astype(np.float32) / 1000.0).astype(np.float32)
    return array


# What each parameter is; its default is in config/perception_node.yaml (throw_core.parameters).
SPECS = {
    "objects_file": Spec(
        "object catalog to label against; empty = config/objects.yaml", read_only=True
    ),
    "joint_state_buffer": Spec(
        "seconds of joint states kept to mask the arm at a frame's stamp", 0.1, 30.0
    ),
    "marker_lifetime": Spec("seconds an RViz marker stays without a refresh", 0.0, 60.0),
    "basket_filter": Spec(
        "the basket track's filter: cv (constant velocity) or imm (constant velocity, "
        "manoeuvring and stationary; perception.yaml tracking); empty = perception.yaml's",
        read_only=True,
        choices=("", "cv", "imm"),
    ),
}


class PerceptionNode(Node):
    """Camera frames and joint states in; the tracked world model out (service and topic)."""

    def __init__(self, **kwargs):
        super().__init__("perception_node", **kwargs)
        declare_builtins(self)  # use_sim_time: stamps and ages in the sim's time
        declare_all(self, SPECS)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        objects_file = self.get_parameter("objects_file").value or None
        self.perception = Perception.from_config(objects_file=objects_file)
        basket_filter = self.get_parameter("basket_filter").value
        if basket_filter:
            tracking = self.perception.pcfg["tracking"]
            tracking["filter"] = dict(tracking["filter"], basket=basket_filter)
        self.world = WorldModel(self.perception.pcfg["tracking"])
        self.joint_names = self.perception.cfg["robot"]["ur5e"]["joint_names"]
        self.joint_times: deque[float] = deque()
        self.joint_values: deque[np.ndarray] = deque()
        self.info: CameraInfo | None = None
        self.pending: dict[str, Image] = {}
        self.last_update: float | None = None
        self.frames = self.errors = 0
        self.create_subscription(
            Image,
            "/camera/color/image_raw",
            lambda m: self._on_image("rgb", m),
            qos_profile_sensor_data,
        )
        self.create_subscription(
            Image,
            "/camera/depth/image_raw",
            lambda m: self._on_image("depth", m),
            qos_profile_sensor_data,
        )
        self.create_subscription(
            CameraInfo, "/camera/color/camera_info", self._on_info, qos_profile_sensor_data
        )
        self.create_subscription(JointState, "/joint_states", self._on_joints, 20)
        self.marker_pub = self.create_publisher(MarkerArray, "/world_model/markers", 10)
        # The world model after each frame: a consumer that needs it often (the policy node, at
        # each decision) reads the latest instead of asking the service (one DDS round trip less).
        self.latest_pub = self.create_publisher(WorldModelMsg, "/world_model/latest", 1)
        self.create_service(GetWorldModel, "/world_model", self._on_world_model)
        self.get_logger().info("perception_node up: serving /world_model")

    # --- parameters -----------------------------------------------------------------------------
    @staticmethod
    def _on_set_parameters(params) -> SetParametersResult:
        for p in params:
            why = SPECS[p.name].check(p.name, p.value) if p.name in SPECS else None
            if why is not None:
                return SetParametersResult(successful=False, reason=why)
        return SetParametersResult(successful=True)

    # --- inputs ---------------------------------------------------------------------------------
    def _on_info(self, msg: CameraInfo):
        self.info = msg

    def _on_joints(self, msg: JointState):
        try:
            q = np.array([msg.position[msg.name.index(n)] for n in self.joint_names], dtype=float)
        except (ValueError, IndexError):
            return  # a joint state without the arm's joints (e.g. only the fingers)
        t = to_seconds(msg.header.stamp)
        if self.joint_times and t < self.joint_times[-1]:
            self.joint_times.clear()  # the clock went back (sim restarted): start afresh
            self.joint_values.clear()
        self.joint_times.append(t)
        self.joint_values.append(q)
        keep = self.get_parameter("joint_state_buffer").value
        while self.joint_times and self.joint_times[0] < t - keep:
            self.joint_times.popleft()
            self.joint_values.popleft()

    def _joints_at(self, t: float):
        if not self.joint_times:
            return None
        i = bisect.bisect_left(self.joint_times, t)
        candidates = [j for j in (i - 1, i) if 0 <= j < len(self.joint_times)]
        best = min(candidates, key=lambda j: abs(self.joint_times[j] - t))
        return self.joint_values[best] if abs(self.joint_times[best] - t) < 0.1 else None

    def _on_image(self, kind: str, msg: Image):
        self.pending[kind] = msg
        rgb, depth = self.pending.get("rgb"), self.pending.get("depth")
        if rgb is None or depth is None or rgb.header.stamp != depth.header.stamp:
            return
        self.pending.clear()
        self._process(rgb, depth)

    def _process(self, rgb_msg: Image, depth_msg: Image):
        if self.info is None:
            self._error("no CameraInfo received yet on /camera/color/camera_info: frame skipped")
            return
        t = to_seconds(rgb_msg.header.stamp)
        try:
            rgb = image_array(rgb_msg, ("rgb8",))
            depth = image_array(depth_msg, ("32FC1", "16UC1"))
            k = self.info.k
            intrinsics = (k[0], k[4], k[2], k[5], self.info.width, self.info.height)
            if t < (self.last_update or -np.inf):
                self.world = WorldModel(
                    self.perception.pcfg["tracking"]
                )  # sim restarted: time went back
            detections = self.perception.process(rgb, depth, intrinsics, t, self._joints_at(t))
            self.world.update(detections, t)
        except ValueError as exc:
            self._error(f"frame at {t:.3f} s skipped: {exc}")
            return
        self.last_update = t
        self.frames += 1
        self.latest_pub.publish(self._fill_world_model(WorldModelMsg()))
        self.marker_pub.publish(self._markers(self.world.snapshot(t), t))

    def _error(self, text: str):
        self.errors += 1
        self.get_logger().error(text, throttle_duration_sec=2.0)

    # --- outputs --------------------------------------------------------------------------------
    def _on_world_model(self, request, response):
        return self._fill_world_model(response)

    def _fill_world_model(self, out):
        """GetWorldModel's answer or a WorldModel message (the same fields)."""
        stamp = self.last_update if self.last_update is not None else 0.0
        # Every pose and velocity predicted to the latest frame, the stamp: a consumer
        # extrapolates from it (predicting to "now" here as well counted the time since twice).
        tracks = self.world.snapshot(stamp) if self.last_update is not None else []
        out.header.stamp = to_stamp(stamp)  # when the world model was last measured
        out.header.frame_id = BASE_FRAME
        out.objects = [self._tracked_object(t) for t in tracks]
        basket = named_basket(tracks)
        out.basket_tracked = bool(basket is not None and basket.tracked)
        out.basket_id = int(basket.id) if basket is not None else 0
        return out

    @staticmethod
    def _pose(position, orientation) -> Pose:
        return Pose(
            position=Point(x=float(position[0]), y=float(position[1]), z=float(position[2])),
            orientation=Quaternion(
                x=float(orientation[0]),
                y=float(orientation[1]),
                z=float(orientation[2]),
                w=float(orientation[3]),
            ),
        )

    def _tracked_object(self, track) -> TrackedObject:
        msg = TrackedObject(
            id=int(track.id),
            label=track.label,
            label_confidence=float(track.label_confidence),
            tracked=bool(track.tracked),
        )
        msg.header.stamp = to_stamp(track.last_seen)
        msg.header.frame_id = BASE_FRAME
        msg.pose = self._pose(track.position, track.orientation)
        m = track.measured
        msg.measured_position = Point(x=float(m[0]), y=float(m[1]), z=float(m[2]))
        msg.velocity = Vector3(
            x=float(track.velocity[0]), y=float(track.velocity[1]), z=float(track.velocity[2])
        )
        msg.size = Vector3(x=float(track.size[0]), y=float(track.size[1]), z=float(track.size[2]))
        if track.grasp_position is not None:
            msg.grasp_pose = self._pose(track.grasp_position, track.grasp_orientation)
        msg.covariance = [float(v) for v in np.asarray(track.covariance, dtype=float).reshape(36)]
        return msg

    def _markers(self, tracks, t: float) -> MarkerArray:
        life = self.get_parameter("marker_lifetime").value
        lifetime = to_duration(life)
        out = MarkerArray()
        for track in tracks:
            colour = {"basket": (0.2, 0.4, 1.0), "obstacle": (1.0, 0.2, 0.2)}.get(
                track.kind, (0.2, 0.9, 0.3)
            )
            box = Marker(
                ns="tracks",
                id=int(track.id),
                type=Marker.CUBE,
                action=Marker.ADD,
                lifetime=lifetime,
                pose=self._pose(track.position, track.orientation),
                scale=Vector3(
                    x=float(max(track.size[0], 0.01)),
                    y=float(max(track.size[1], 0.01)),
                    z=float(max(track.size[2], 0.01)),
                ),
                color=ColorRGBA(
                    r=colour[0], g=colour[1], b=colour[2], a=0.5 if track.tracked else 0.2
                ),
            )
            text = Marker(
                ns="labels",
                id=int(track.id),
                type=Marker.TEXT_VIEW_FACING,
                action=Marker.ADD,
                lifetime=lifetime,
                text=f"{track.label} ({track.label_confidence:.2f})",
                scale=Vector3(z=0.05),
                color=ColorRGBA(r=1.0, g=0.1, b=0.1, a=1.0),
                pose=self._pose(
                    track.position + np.array([0, 0, track.size[2] / 2 + 0.05]), (0, 0, 0, 1)
                ),
            )
            for m in (box, text):
                m.header.stamp = to_stamp(t)
                m.header.frame_id = BASE_FRAME
                out.markers.append(m)
        return out


def main(args=None):
    """Run the node until Ctrl-C or an external shutdown; always destroy it and shut down
    (throw_core.node_main: a bad configuration ends it with its message and exit code 1)."""
    return run_node(PerceptionNode, "perception_node", args)


if __name__ == "__main__":
    main()
