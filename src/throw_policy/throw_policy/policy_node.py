"""policy_node: serves /plan_throw — world model in, the trained actor's throw parameters out.

A thin adapter over ``throw_policy.planner.ThrowPlanner``: on each request it takes the latest
world model perception published (/world_model/latest) and asks the /world_model service only
when none came or it is too old; it builds the paper's 19-D state with the training env's own
function (basket predicted to the kernel's start), runs the actor (torch, no gradient) and
answers j_i, j_f, tau, t_r, pan, aim and the state it used — or refuses with the reason code
(model not loaded, stale world model, basket not tracked, target outside the throwing envelope,
basket too uncertain at the landing: predictable_sigma_max, off by default).
An object-aware model (sac_objects) gets the 24-D state: the 19 plus the held object's features
from the measurements in the request (object_size, grasp_width, held_mass: what the executor
measured; never the simulator's truth); a request lacking one is refused (no_object_features).
A 19-D model ignores them.
The age limit is config/throw.yaml stack.world_model_max_age (shared with the executor), measured
on this node's clock (sim time, config/policy_node.yaml use_sim_time).
"""

from __future__ import annotations

import numpy as np
import torch
from rcl_interfaces.msg import SetParametersResult
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.clock import Clock as RosClock
from rclpy.clock import ClockType
from rclpy.node import Node

from throw_interfaces.msg import WorldModel
from throw_interfaces.srv import GetWorldModel, PlanThrow
from throw_core.node_main import run_node
from throw_core.basket_wait import load_wait_settings
from throw_core.config import load_config
from throw_core.kernel import ThrowKernel
from throw_core.parameters import Spec, declare_all, declare_builtins
from throw_core.ros_time import to_seconds as seconds

from .agents import ALGOS, load_controller
from .planner import ObjectMeasurement, Refusal, ThrowPlanner, TrackView, WorldView


def _measured(point) -> np.ndarray | None:
    """A track's last detection's centre; None for the message's default (0, 0, 0), which is the
    robot's base, where nothing is detected: a perception that does not send it."""
    m = np.array([point.x, point.y, point.z])
    return None if np.all(m == 0.0) else m


def world_view(response) -> WorldView:
    """GetWorldModel's answer as the planner's plain view of it."""
    tracks = [
        TrackView(
            id=o.id,
            label=o.label,
            tracked=o.tracked,
            stamp=seconds(o.header.stamp),
            position=np.array([o.pose.position.x, o.pose.position.y, o.pose.position.z]),
            velocity=np.array([o.velocity.x, o.velocity.y, o.velocity.z]),
            covariance=np.array(o.covariance, dtype=float).reshape(6, 6),
            measured=_measured(o.measured_position),
        )
        for o in response.objects
    ]
    return WorldView(
        stamp=seconds(response.header.stamp),
        tracks=tracks,
        basket_id=response.basket_id,
        basket_tracked=response.basket_tracked,
    )


def measurement(request) -> ObjectMeasurement:
    """PlanThrow's request's measured object, "not measured" (a size of all zeros, a negative
    width or mass) as None. A NaN is passed on: the planner refuses it as bad_input."""
    size = np.array([request.object_size.x, request.object_size.y, request.object_size.z])
    return ObjectMeasurement(
        size=None if np.all(size == 0.0) else size,
        grasp_width=None if request.grasp_width < 0 else float(request.grasp_width),
        held_mass=None if request.held_mass < 0 else float(request.held_mass),
    )


# What each parameter is; its default is in config/policy_node.yaml (throw_core.parameters).
SPECS = {
    # algo, task and model_dir may be set while running: the new model is loaded in the set call,
    # and a model that does not load refuses the set with the reason (the old one stays).
    "algo": Spec(f"one of {', '.join(ALGOS)}"),
    "task": Spec("task of the model to load (models/<algo>_task<task>)", 1, 3, integer=True),
    "model_dir": Spec("model folder (overrides algo/task)"),
    "world_model_timeout": Spec(
        "s of wall time a /world_model call may take before the plan is refused", 0.01, 10.0
    ),
    "envelope_margin": Spec("m beyond the training region a basket may be", 0.0, 1.0),
    "predictable_sigma_max": Spec(
        "m: the largest uncertainty of the basket's predicted position at the landing thrown "
        "at (planner.landing_sigma; above: refused unpredictable_basket); 0 = not checked",
        0.0,
        1.0,
    ),
    "start_shift_tolerance": Spec(
        "m the basket may move if the kernel starts sooner than planned (start_slack: the "
        "whole lead time for a basket at rest); 0 = never sooner",
        0.0,
        0.1,
    ),
    "rest_speed": Spec(
        "m/s: a basket tracked slower than this is taken as at rest (velocity zero in the "
        "prediction, the state, the aim and start_slack), unless basket_wait is on; 0 = never",
        0.0,
        0.05,
    ),
    "basket_wait": Spec(
        "wait, bounded, for a predictable moment to throw at a moving basket and aim a basket "
        "seen going to and fro along its path (config/basket_wait.yaml; the env's --wait)"
    ),
}


class PolicyNode(Node):
    """The /plan_throw service over a loaded policy (or the analytic controller)."""

    def __init__(self, **kwargs):
        super().__init__("policy_node", **kwargs)
        declare_builtins(self)  # use_sim_time: world model ages in the sim's time
        declare_all(self, SPECS)
        # One small MLP per decision: torch's thread pool only adds wake-up jitter (p95 of a
        # predict 8.6 ms with 2 threads, 2.5 ms with 1, on the loaded 2-core machine).
        torch.set_num_threads(1)
        cfg = self.cfg = load_config()
        kernel = self.kernel = ThrowKernel(cfg["robot"], cfg["throw"])
        algo, task = self.get_parameter("algo").value, self.get_parameter("task").value
        controller = None
        try:
            controller = load_controller(
                algo, cfg, kernel, self.get_parameter("model_dir").value or None, task
            )
            kind = "object-aware, 24-D state" if controller.object_aware else "19-D state"
            self.get_logger().info(f"policy_node up: {algo} for task {task} ({kind})")
        except (FileNotFoundError, ValueError, KeyError) as exc:
            self.get_logger().error(f"no policy loaded, every request will be refused: {exc}")
        stack = cfg["throw"]["stack"]
        self.planner = ThrowPlanner(
            cfg,
            kernel,
            controller,
            float(stack["world_model_max_age"]),
            stack["wind_up_time"],
            self.get_parameter("envelope_margin").value,
            self.get_parameter("predictable_sigma_max").value,
            load_wait_settings(cfg) if self.get_parameter("basket_wait").value else None,
            self.get_parameter("start_shift_tolerance").value,
            self.get_parameter("rest_speed").value,
        )
        self.add_on_set_parameters_callback(self._on_set_parameters)
        group = ReentrantCallbackGroup()
        self.world_client = self.create_client(GetWorldModel, "/world_model", callback_group=group)
        # perception_node's world model after each frame; /world_model is asked only without one.
        self.latest: WorldModel | None = None
        self.create_subscription(
            WorldModel, "/world_model/latest", self._on_latest, 1, callback_group=group
        )
        self.create_service(
            PlanThrow, "plan_throw", self._on_plan, callback_group=group
        )  # /plan_throw at the root

    def _on_set_parameters(self, params) -> SetParametersResult:
        for p in params:
            why = SPECS[p.name].check(p.name, p.value) if p.name in SPECS else None
            if why is not None:
                return SetParametersResult(successful=False, reason=why)
        model = {name: self.get_parameter(name).value for name in ("algo", "task", "model_dir")}
        changed = {p.name: p.value for p in params if p.name in model}
        if changed and any(changed[k] != model[k] for k in changed):
            model.update(changed)
            try:
                controller = load_controller(
                    model["algo"],
                    self.cfg,
                    self.kernel,
                    model["model_dir"] or None,
                    int(model["task"]),
                )
            except (
                Exception
            ) as exc:  # a missing, corrupt or wrong-shaped model: refuse, keep serving
                return SetParametersResult(
                    successful=False,
                    reason=f"model not loaded, the current one stays: {type(exc).__name__}: {exc}",
                )
            self.planner.controller = controller
            kind = "object-aware, 24-D state" if controller.object_aware else "19-D state"
            self.get_logger().info(f"loaded {model['algo']} for task {model['task']} ({kind})")
        for p in params:
            if p.name == "envelope_margin":
                self.planner.envelope_margin = float(p.value)
            if p.name == "predictable_sigma_max":
                self.planner.sigma_max = float(p.value)
            if p.name == "start_shift_tolerance":
                self.planner.shift_tolerance = float(p.value)
            if p.name == "rest_speed":
                self.planner.rest_speed = float(p.value)
            if p.name == "basket_wait":
                self.planner.set_wait(load_wait_settings(self.cfg) if p.value else None)
        return SetParametersResult(successful=True)

    def _on_latest(self, msg: WorldModel):
        self.latest = msg
        if self.planner.watch is not None:
            self.planner.observe(world_view(msg))

    async def _on_plan(self, request, response):
        if self.planner.controller is None:
            response.success, response.reason = False, PlanThrow.Response.REASON_MODEL_NOT_LOADED
            response.message = "no policy model is loaded"
            return response
        measured = measurement(request)
        try:
            # before the world model: a missing measurement is refused as that, not as stale
            self.planner.features(measured)
        except Refusal as exc:
            return self._refuse(response, exc)
        world = self.latest
        now = self.get_clock().now().nanoseconds * 1e-9
        if world is None or now - seconds(world.header.stamp) > self.planner.max_age:
            # None yet, or this node has not taken the newest one in time: ask perception itself.
            world = await self._ask_world_model() or world
            if world is None:
                response.success, response.reason = (
                    False,
                    PlanThrow.Response.REASON_STALE_WORLD_MODEL,
                )
                response.message = "no world model from perception"
                return response
            now = self.get_clock().now().nanoseconds * 1e-9
        try:
            # a request's lead of 0 is the default, the whole lead (PlanThrow.srv)
            lead = float(request.lead_time)
            # a refining decision's start (PlanThrow start_shoulder, start_reach; the planner
            # takes a reach <= 0 for any start and refuses one that is not a number)
            start = (float(request.start_shoulder), float(request.start_reach))
            plan = self.planner.plan(
                world_view(world),
                now,
                int(request.target_id),
                measured,
                None if lead == 0.0 else lead,
                start,
            )
        except Refusal as exc:
            return self._refuse(response, exc)
        p = plan.params
        response.success = True
        response.message = (
            f"kernel start at {plan.kernel_start:.3f} s; the basket tracked at "
            f"{plan.tracked_speed:.4f} m/s"
            + (" (taken as at rest)" if self.planner.at_rest(plan.tracked_speed) else "")
            + (" (tau lengthened)" if p.tau_lengthened else "")
            # which of the wait's rules let it throw (throw_core.basket_wait.decide's codes)
            + (f"; basket_wait: {plan.wait}" if plan.wait else "")
            # how many candidates a refining start's reach left to choose from (0: none, the
            # best of all given)
            + ("" if plan.near_start is None else f"; {plan.near_start} candidates near the start")
        )
        # one line per throw at a moving basket: what a run's misses are read by
        self.get_logger().info(f"plan given: {response.message}")
        response.j_i, response.j_f, response.tau, response.t_r, response.pan = (
            p.j_i,
            p.j_f,
            p.tau,
            p.t_r,
            plan.pan,
        )
        response.aim.x, response.aim.y, response.aim.z = (float(v) for v in plan.aim)
        response.state = [float(v) for v in plan.state]
        response.start_slack = float(plan.start_slack)
        response.aimed_along_path = bool(plan.aimed_along_path)
        return response

    def _refuse(self, response, exc: Refusal):
        response.success, response.reason, response.message = False, exc.reason, str(exc)
        self.get_logger().warning(f"plan refused ({exc.reason}): {exc}")
        return response

    async def _ask_world_model(self):
        """/world_model's answer, or None when the service is absent or does not answer in time."""
        if not self.world_client.service_is_ready():
            return None
        future = self.world_client.call_async(GetWorldModel.Request())
        # A perception node that went away mid-call never answers: give up after a while (the
        # caller asks again) instead of holding this request forever.
        timer = self.create_timer(
            self.get_parameter("world_model_timeout").value,
            future.cancel,
            clock=RosClock(clock_type=ClockType.STEADY_TIME),
        )
        try:
            world = await future
        finally:
            timer.cancel()
            self.destroy_timer(timer)
        if world is None or future.cancelled():
            self.world_client.remove_pending_request(future)
            return None
        return world


def main(args=None):
    """Run the node until Ctrl-C or an external shutdown; always destroy it and shut down
    (throw_core.node_main: a bad configuration ends it with its message and exit code 1)."""
    # its one coroutine callback may await /world_model: one thread (rclpy.spin) is enough
    return run_node(PolicyNode, "policy_node", args)


if __name__ == "__main__":
    main()
