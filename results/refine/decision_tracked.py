"""The decision through perception's tracker: how much does it cost a moving basket? (issue 13)

A what-if in the training env. The env decides with the basket's true position and velocity and
gives the wait's watch the true positions with 3 mm of noise; the policy node decides with its
world model's basket track (perception's filter, 30 Hz detections) and feeds the watch that
track (throw_policy.planner ``observe``). Here the env does as the node does:

- ``--decision tracked``: detections of the true basket centre, ``--noise`` m per axis at
  ``--fps``, go to a fresh perception WorldModel (perception.yaml ``tracking``, its basket filter
  ``--filter``) from ``--history`` s before the motion; the watch gets the track at each frame,
  and the decision the track as it stands at the decision (the newest frame up to one frame old).
- ``--decision cruise``: as ``tracked``, but a basket steady for the wait's ``min_age`` or more
  is decided by the watch's line fitted since its cruise began (its position at the decision and
  its velocity) instead of the filter's state.
- ``--swing-look tracked``: the swing correction's look through the tracker as well
  (results/refine/swing_tracked.py); ``truth`` the env's.

Task 2, unseen objects, evaluate's seeds (20 per object); the swing correction on, as the stack's.

    python results/refine/decision_tracked.py --decision {truth,tracked,cruise} \
        --swing-look {truth,tracked} --basket-motion hand --wait --json OUT.json
"""

from __future__ import annotations

import argparse
import copy

import numpy as np

from throw_core.config import load_config, select_objects
from throw_perception.bench_tracking import detection
from throw_perception.config import load_perception_config
from throw_perception.tracking import WorldModel, named_basket
from throw_sim.env import ThrowEnv

from swing_tracked import add_env_arguments, env_settings, throw_all, tracked_look


class TrackedDecisionEnv(ThrowEnv):
    """ThrowEnv whose wait watches, and whose decision reads, perception's basket track."""

    def __init__(
        self, tracking: dict, how: str, fps: float, noise: float, watch_tracked: bool, **kwargs
    ):
        super().__init__(**kwargs)
        self.watch_tracked = watch_tracked
        self.tracking, self.how, self.fps, self.noise = tracking, how, fps, noise
        self.std = float(tracking["measurement_std"]["basket"])
        self.noise_rng = np.random.default_rng(1)
        self.model = None
        self.seen = None  # (t, track) of the newest frame the watch was given

    def wait_for_moment(self, episode):
        """The base class's wait, with a fresh world model for the scene."""
        self.model, self.seen = WorldModel(self.tracking), None
        waited, decision, path, confined = super().wait_for_moment(episode)
        self.waited_at = waited
        return waited, decision, path, confined

    def watched_basket(self, t, rng, std):
        """The track (``--watch tracked``) or the base class's noisy truth, the model fed."""
        if not self.watch_tracked:
            truth = super().watched_basket(t, rng, std)
            self._feed(t)
            return truth
        rng.normal(0.0, std, 2)  # the base class's draw, so that its stream stays the same
        return self._feed(t)

    def _feed(self, t):
        """A frame into the model when one is due; the track predicted to t (x, y)."""
        if self.seen is not None and t - self.seen[0] < 1.0 / self.fps - 1e-9:
            track = self.seen[1]  # no new frame yet: the track predicted to t
        else:
            seen = self.world.basket_centre(t) + self.noise_rng.normal(0.0, self.noise, 3)
            tracks = self.model.update([detection(seen, std=self.std)], float(t))
            track = named_basket(tracks)
            if track is None:
                return seen[:2]
            self.seen = (float(t), track)
        dt = t - self.seen[0]
        return (np.asarray(track.position) + np.asarray(track.velocity) * dt)[:2]

    def decision_basket(self, lead):
        """The track at the decision (``tracked``), or the watch's cruise line (``cruise``)."""
        truth = super().decision_basket(lead)
        if self.how == "truth" or not self.moving or self.seen is None:
            return truth
        z = truth[0][2]
        t_seen, track = self.seen
        dt = self.waited_at - t_seen  # the decision at the wait's clock's ``waited``
        velocity = np.array([track.velocity[0], track.velocity[1], 0.0])
        position = np.asarray(track.position, dtype=float) + velocity * dt
        if self.how == "cruise":
            cruise = self.wait_watch.cruise()
            line = self.wait_watch.line()
            min_age = float(self.wait_settings["rule"]["min_age"])
            if cruise is not None and line is not None and cruise.age >= min_age:
                xy = line.at(self.waited_at)
                position = np.array([xy[0], xy[1], z])
                velocity = np.array([line.velocity[0], line.velocity[1], 0.0])
        position[2] = z
        return position, velocity


def main(argv=None) -> int:
    """Run, print and write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--decision", choices=("truth", "tracked", "cruise"), required=True)
    parser.add_argument("--watch", choices=("truth", "tracked"), default="tracked")
    parser.add_argument("--swing-look", choices=("truth", "tracked"), default="tracked")
    parser.add_argument("--filter", choices=("cv", "imm"), default="cv")
    add_env_arguments(parser)
    parser.add_argument("--json", required=True)
    args = parser.parse_args(argv)
    cfg = load_config()
    chosen = select_objects(cfg["objects"], "unseen")
    tracking = copy.deepcopy(load_perception_config()["tracking"])
    tracking["filter"] = dict(tracking["filter"], basket=args.filter)
    look = None
    if args.swing_look == "tracked":
        look = tracked_look(tracking, args.filter, args.fps, args.noise, 0.04, 4.0)
    env = TrackedDecisionEnv(
        tracking,
        args.decision,
        args.fps,
        args.noise,
        args.watch == "tracked",
        **env_settings(args, cfg, chosen, look),
    )
    throw_all(env, args, cfg, chosen, lambda i, _: {k: i.get(k) for k in ("wait", "waited")})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
