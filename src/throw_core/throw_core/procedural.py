"""Procedural objects: a seeded generator of what the gripper takes, in the objects schema.

    python -m throw_core.procedural --seed 1000 --count 200 \
        --out config/objects_procedural_test.yaml

Classes (``shape_class`` in each entry; ``CLASSES`` gives their shares):
  sphere    a ball that rolls (1-7 cm radius)
  box       cartons and bars, from cubes to light flat things (1.5-20 cm tall)
  cylinder  cans and tubes standing upright
  long      a cylinder or capsule lying along x, 8-25 cm long: it rolls about its axis
  compound  two primitives: a bottle (body and neck) or a mallet (handle and a head at one end,
            the mass far off centre)
Every object lies within what a top-down grasp of the 2F-140 takes: 2-25 cm long (x), at most
``MAX_ACROSS_GRASP`` across the fingers (y), 10-800 g (density times volume, clipped), friction
0.2-1.0, restitution 0-0.8 (most objects dull, a fifth of them bouncy: ``BOUNCY_SHARE``), the
centre of mass moved off the shapes' centroid by up to a fifth of the extent (settled contents).

Rolling friction (Bullet's ``rollingFriction``: a length, the resisting torque per newton of normal
force, i.e. the rolling-resistance coefficient c_rr times the radius) is drawn for round objects as
c_rr in 0.01-0.05 times their radius: c_rr of a hard ball on a hard floor is about 0.001-0.01 and
of a soft ball or a fruit on cardboard or plastic about 0.01-0.05 (rolling-resistance tables, e.g.
the "Rolling resistance" article's table of coefficients). Flat-faced objects keep the catalog's
default (``DEFAULT_ROLLING_FRICTION``), which does not act while they slide.

ROS-free: numpy and PyYAML.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import yaml

from .objects import DEFAULT_ROLLING_FRICTION, DEFAULT_SPINNING_FRICTION, object_extent

MAX_ACROSS_GRASP = 0.13  # m across the fingers: the 0.14 m stroke less room to close over it
MIN_ACROSS_GRASP = 0.02  # m: what the pads hold without slipping past it
LENGTH_RANGE = (0.02, 0.25)  # m along x
MASS_RANGE = (0.01, 0.8)  # kg
DENSITY_RANGE = (60.0, 1500.0)  # kg/m^3, log-uniform: foam and cartons to full bottles
FRICTION_RANGE = (0.2, 1.0)
DULL_RESTITUTION = (0.0, 0.3)
BOUNCY_RESTITUTION = (0.3, 0.8)
BOUNCY_SHARE = 0.2
ROLLING_CRR = (0.01, 0.05)
COM_SHIFT_SHARE = 0.2  # of the extent, at most, per axis
CLASSES = {"sphere": 0.2, "box": 0.3, "cylinder": 0.2, "long": 0.15, "compound": 0.15}
HALF_PI = math.pi / 2


def _sphere(rng: np.random.Generator) -> tuple[list[dict], float, float]:
    radius = rng.uniform(0.01, min(0.07, MAX_ACROSS_GRASP / 2))
    volume = 4.0 / 3.0 * math.pi * radius**3
    return [{"type": "sphere", "radius": radius}], volume, radius


def _box(rng: np.random.Generator) -> tuple[list[dict], float, float]:
    length = rng.uniform(0.03, LENGTH_RANGE[1])
    width = rng.uniform(MIN_ACROSS_GRASP, min(MAX_ACROSS_GRASP, length))
    flat = rng.random() < 0.35  # light flat things: a bar of soap, a phone, a book
    height = rng.uniform(0.015, 0.04) if flat else rng.uniform(0.04, 0.20)
    return [{"type": "box", "size": [length, width, height]}], length * width * height, 0.0


def _cylinder(rng: np.random.Generator) -> tuple[list[dict], float, float]:
    radius = rng.uniform(MIN_ACROSS_GRASP / 2, 0.06)
    length = rng.uniform(0.03, 0.22)
    shape = {"type": "cylinder", "radius": radius, "length": length}
    return [shape], math.pi * radius**2 * length, 0.0


def _long(rng: np.random.Generator) -> tuple[list[dict], float, float]:
    total = rng.uniform(0.08, LENGTH_RANGE[1])
    radius = rng.uniform(MIN_ACROSS_GRASP / 2, min(0.04, total / 3))
    kind = "capsule" if rng.random() < 0.5 else "cylinder"
    length = total - 2 * radius if kind == "capsule" else total  # capsule: caps included
    shape = {"type": kind, "radius": radius, "length": length, "rpy": [0.0, HALF_PI, 0.0]}
    volume = math.pi * radius**2 * length + (
        4.0 / 3.0 * math.pi * radius**3 if kind == "capsule" else 0.0
    )
    return [shape], volume, radius


def _compound(rng: np.random.Generator) -> tuple[list[dict], float, float]:
    if rng.random() < 0.5:  # a bottle: body and a neck on top
        radius = rng.uniform(0.02, 0.05)
        body = rng.uniform(0.08, 0.20)
        neck_r = rng.uniform(0.3, 0.6) * radius
        neck = rng.uniform(0.02, 0.06)
        shapes = [
            {"type": "cylinder", "radius": radius, "length": body},
            {
                "type": "cylinder",
                "radius": neck_r,
                "length": neck,
                "position": [0.0, 0.0, (body + neck) / 2],
            },
        ]
        return shapes, math.pi * (radius**2 * body + neck_r**2 * neck), 0.0
    # a mallet: a handle along x and a heavier head at one end
    total = rng.uniform(0.12, LENGTH_RANGE[1])
    handle_w = rng.uniform(MIN_ACROSS_GRASP, 0.035)
    head = rng.uniform(0.03, 0.06)
    head_w = rng.uniform(max(handle_w, 0.03), 0.08)
    handle_len = total - head
    shapes = [
        {
            "type": "box",
            "size": [handle_len, handle_w, handle_w],
            "position": [-head / 2, 0.0, 0.0],
        },
        {
            "type": "box",
            "size": [head, head_w, head_w],
            "position": [handle_len / 2, 0.0, 0.0],
        },
    ]
    return shapes, handle_len * handle_w**2 + head * head_w**2, 0.0


_MAKERS = {
    "sphere": _sphere,
    "box": _box,
    "cylinder": _cylinder,
    "long": _long,
    "compound": _compound,
}


def _rounded(value: object) -> object:
    """Floats to 4 decimals (0.1 mm, 0.1 g): a readable file that loads back exactly."""
    if isinstance(value, float):
        return round(value, 4)
    if isinstance(value, list):
        return [_rounded(v) for v in value]
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    return value


def generate_object(rng: np.random.Generator, shape_class: str | None = None) -> dict:
    """One object entry of the objects schema (without its name), drawn from ``rng``."""
    classes = list(CLASSES)
    if shape_class is None:
        shares = np.array([CLASSES[c] for c in classes])
        shape_class = classes[int(rng.choice(len(classes), p=shares / shares.sum()))]
    if shape_class not in _MAKERS:
        raise ValueError(f"shape_class must be one of {classes}, got {shape_class!r}")
    shapes, volume, rolling_radius = _MAKERS[shape_class](rng)
    low, high = object_extent({"shapes": shapes})
    extent = high - low
    # the shapes' volume centroid (a compound's weighted by its parts) then settled contents
    centroid = (low + high) / 2
    if shape_class == "compound":
        centres = np.array([s.get("position", [0.0, 0.0, 0.0]) for s in shapes], dtype=float)
        vols = np.array([_volume(s) for s in shapes])
        centroid = (centres * vols[:, None]).sum(axis=0) / vols.sum()
        if len(shapes) == 2 and shapes[1]["type"] == "box":  # the mallet's head is denser
            centroid = centroid + 0.5 * (centres[1] - centroid)
    shift = rng.uniform(-1.0, 1.0, 3) * COM_SHIFT_SHARE * extent / 2
    if shape_class in ("sphere", "long"):
        shift[:] = 0.0 if shape_class == "sphere" else [shift[0], 0.0, 0.0]  # round: on its axis
    com = np.clip(centroid + shift, low + 0.1 * extent, high - 0.1 * extent)
    density = math.exp(rng.uniform(math.log(DENSITY_RANGE[0]), math.log(DENSITY_RANGE[1])))
    mass = float(np.clip(density * volume, *MASS_RANGE))
    restitution = rng.uniform(
        *(BOUNCY_RESTITUTION if rng.random() < BOUNCY_SHARE else DULL_RESTITUTION)
    )
    rolling = DEFAULT_ROLLING_FRICTION
    if rolling_radius > 0.0:
        rolling = rng.uniform(*ROLLING_CRR) * rolling_radius
    entry = {
        "set": "unseen",
        "shape_class": shape_class,
        "mass": mass,
        "com_offset": [float(v) for v in com],
        "friction": rng.uniform(*FRICTION_RANGE),
        "restitution": restitution,
        "rolling_friction": rolling,
        "spinning_friction": DEFAULT_SPINNING_FRICTION,
        "colour": [*(float(v) for v in rng.uniform(0.1, 0.95, 3)), 1.0],
        "shapes": shapes,
    }
    return _rounded(entry)


def draw_hidden_physics(spec: dict, rng: np.random.Generator) -> dict:
    """``spec`` with what no sensor measures before a throw drawn anew from this generator's
    ranges: friction, restitution (a fifth bouncy) and, for a round object (``shape_class``
    sphere or long), its rolling friction (c_rr times its radius). The oracle's blind search
    and the decision-time rollouts draw their copies of an object so."""
    drawn = dict(spec)
    drawn["friction"] = float(rng.uniform(*FRICTION_RANGE))
    bouncy = rng.random() < BOUNCY_SHARE
    drawn["restitution"] = float(
        rng.uniform(*(BOUNCY_RESTITUTION if bouncy else DULL_RESTITUTION))
    )
    if spec.get("shape_class") in ("sphere", "long"):
        radius = float(spec["shapes"][0]["radius"])
        drawn["rolling_friction"] = float(rng.uniform(*ROLLING_CRR) * radius)
    return drawn


def _volume(shape: dict) -> float:
    if shape["type"] == "box":
        return float(np.prod(shape["size"]))
    if shape["type"] == "sphere":
        return 4.0 / 3.0 * math.pi * shape["radius"] ** 3
    caps = 4.0 / 3.0 * math.pi * shape["radius"] ** 3 if shape["type"] == "capsule" else 0.0
    return math.pi * shape["radius"] ** 2 * shape["length"] + caps


def generate_set(seed: int, count: int, set_name: str = "unseen", prefix: str = "proc") -> dict:
    """``count`` objects from ``seed``, named ``<prefix><seed>_<i>_<class>``, as a catalog
    mapping in the objects schema (``set`` = ``set_name``)."""
    if count < 1:
        raise ValueError(f"count must be at least 1, got {count}")
    rng = np.random.default_rng([int(seed), 0x0B1EC7])
    catalog = {}
    for i in range(count):
        entry = generate_object(rng)
        entry["set"] = set_name
        catalog[f"{prefix}{seed}_{i:04d}_{entry['shape_class']}"] = entry
    return catalog


def write_catalog(catalog: dict, path: str | Path, header: str = "") -> None:
    """Write ``catalog`` as an objects file (``config/objects.yaml``'s schema)."""
    text = yaml.safe_dump({"objects": catalog}, sort_keys=False, default_flow_style=None, width=99)
    lines = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines())
    Path(path).write_text(lines + text)


def main(argv: list[str] | None = None) -> int:
    """Write a generated set as an objects file."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--count", type=int, default=200)
    parser.add_argument("--set", default="unseen", choices=("seen", "unseen"), dest="set_name")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    catalog = generate_set(args.seed, args.count, args.set_name)
    write_catalog(
        catalog,
        args.out,
        f"Procedural objects: python -m throw_core.procedural --seed {args.seed} "
        f"--count {args.count} --set {args.set_name}\n(generated; do not edit: "
        "a test regenerates it and compares).",
    )
    print(f"{len(catalog)} objects -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
