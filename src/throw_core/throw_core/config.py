"""Finding and validating the YAML configuration (ROS-free).

The workspace keeps its configuration in ``config/``, installed as ``share/throw_core/config``
(found through the ament index); ``THROW_CONFIG_DIR`` overrides it (configuration only, never
the shipped models: ``shipped_models_dir()``).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path

import yaml

CONFIG_FILES = ("robot.yaml", "scene.yaml", "throw.yaml", "objects.yaml")
SHAPE_TYPES = ("box", "cylinder", "sphere", "capsule")


class ConfigError(ValueError):
    """A configuration file is missing, malformed or out of range."""


def _installed_share(package: str) -> Path | None:
    """``share/<package>`` of an installed package (ament index), or None when not installed."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError:  # no ROS Python at all: only the source checkout can be used
        return None
    try:
        return Path(get_package_share_directory(package))
    except (PackageNotFoundError, ValueError):  # ValueError: no AMENT_PREFIX_PATH
        return None


def _source_tree_folder(name: str, marker: str) -> Path | None:
    """``<workspace>/<name>`` of a source checkout this file lies in, when it holds ``marker``."""
    for parent in Path(__file__).resolve().parents:
        if (parent / name / marker).is_file():
            return parent / name
    return None


def config_dir() -> Path:
    """The configuration folder: ``THROW_CONFIG_DIR`` if set, else ``share/throw_core/config`` of
    the install (ament index), else the source checkout's ``config/``."""
    env = os.environ.get("THROW_CONFIG_DIR")
    if env:
        return Path(env)
    share = _installed_share("throw_core")
    if share is not None and (share / "config" / "scene.yaml").is_file():
        return share / "config"
    source = _source_tree_folder("config", "scene.yaml")
    if source is not None:
        return source
    raise ConfigError(
        "no configuration found: build the workspace (share/throw_core/config) or set "
        "THROW_CONFIG_DIR to a config folder"
    )


def source_workspace() -> Path:
    """The source checkout (results/, docs/, models/ as files to write): ``THROW_WS`` (set by
    env.sh) or the checkout this file lies in."""
    env = os.environ.get("THROW_WS")
    if env:
        return Path(env)
    source = _source_tree_folder("config", "scene.yaml")
    if source is None:
        raise ConfigError("not in a source checkout: set THROW_WS to the workspace folder")
    return source.parent


def shipped_models_dir() -> Path:
    """The trained models shipped with the workspace: ``share/throw_policy/models`` of the install,
    else the source checkout's ``models/``. Never moved by ``THROW_CONFIG_DIR``."""
    share = _installed_share("throw_policy")
    if share is not None and (share / "models").is_dir():
        return share / "models"
    source = _source_tree_folder("models", "sac_task1/card.json")
    if source is not None:
        return source
    raise ConfigError("no trained models found: build the workspace (share/throw_policy/models)")


def load_yaml(path: str | os.PathLike) -> dict:
    """The mapping a YAML file holds; ConfigError if it is missing, not YAML or not a mapping."""
    path = Path(path)
    try:
        with path.open() as handle:
            data = yaml.safe_load(handle)
    except FileNotFoundError as exc:
        raise ConfigError(f"{path}: no such file") from exc
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level")
    return data


def load_config(
    directory: str | os.PathLike | None = None, objects: str | os.PathLike | None = None
) -> dict:
    """All configuration as one dict: robot, scene, throw, the object catalog and the basket
    motion models (config/basket_motion.yaml)."""
    directory = Path(directory) if directory else config_dir()
    cfg = {
        "robot": load_yaml(directory / "robot.yaml"),
        "scene": load_yaml(directory / "scene.yaml"),
        "throw": load_yaml(directory / "throw.yaml"),
    }
    cfg["objects"] = load_objects(objects or directory / "objects.yaml")
    # How moving baskets move (throw_core.basket_motion); not in config_hash: the models trained
    # on the straight basket keep their cards' hash.
    if (directory / "basket_motion.yaml").is_file():
        cfg["basket_motion"] = load_yaml(directory / "basket_motion.yaml")
    # When to throw at a moving basket (throw_core.basket_wait); not in config_hash either.
    if (directory / "basket_wait.yaml").is_file():
        cfg["basket_wait"] = load_yaml(directory / "basket_wait.yaml")
    return cfg


# What a trained policy depends on: the world's physics and the env's kernel, tasks and rewards.
# Not the camera, the sim node's pick area or the analytic baseline's settings.
SCENE_KEYS_OF_THE_ENV = ("physics", "table", "basket", "obstacle", "settle")
# object_features: only the object-aware env reads it (its models' cards hash it apart);
# swing_correction: the env plays it only when evaluated so (ThrowEnv swing_correction), no model
# trained with it
THROW_KEYS_NOT_OF_THE_ENV = (
    "analytic",
    "sim",
    "stack",
    "trajectory_limits",
    "object_features",
    "swing_correction",
)


def _short_hash(value: object) -> str:
    return hashlib.sha256(json.dumps(value, sort_keys=True, default=str).encode()).hexdigest()[:16]


def config_hash(cfg: dict) -> str:
    """A short stable hash of the configuration the env runs on (for model cards)."""
    return _short_hash(
        {
            "robot": cfg["robot"],
            "objects": cfg["objects"],
            "scene": {k: cfg["scene"][k] for k in SCENE_KEYS_OF_THE_ENV},
            "throw": {k: v for k, v in cfg["throw"].items() if k not in THROW_KEYS_NOT_OF_THE_ENV},
        }
    )


def analytic_config_hash(cfg: dict) -> str:
    """Hash of the analytic baseline's settings (the residual learner's prior depends on them)."""
    return _short_hash(cfg["throw"]["analytic"])


def _number_list(value: object, length: int, where: str) -> list[float]:
    if not isinstance(value, (list, tuple)) or len(value) != length:
        raise ConfigError(f"{where}: expected a list of {length} numbers, got {value!r}")
    out = []
    for item in value:
        if isinstance(item, bool) or not isinstance(item, (int, float)) or not math.isfinite(item):
            raise ConfigError(f"{where}: {item!r} is not a finite number")
        out.append(float(item))
    return out


def _positive(value: object, where: str) -> float:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or not math.isfinite(value)
        or value <= 0
    ):
        raise ConfigError(f"{where}: expected a positive number, got {value!r}")
    return float(value)


def _validate_shape(shape: object, where: str) -> dict:
    if not isinstance(shape, dict):
        raise ConfigError(f"{where}: a shape must be a mapping")
    kind = shape.get("type")
    if kind not in SHAPE_TYPES:
        raise ConfigError(f"{where}: type must be one of {SHAPE_TYPES}, got {kind!r}")
    out = {
        "type": kind,
        "position": _number_list(shape.get("position", [0, 0, 0]), 3, f"{where}.position"),
        "rpy": _number_list(shape.get("rpy", [0, 0, 0]), 3, f"{where}.rpy"),
    }
    if kind == "box":
        out["size"] = [
            _positive(v, f"{where}.size")
            for v in _number_list(shape.get("size"), 3, f"{where}.size")
        ]
    else:
        out["radius"] = _positive(shape.get("radius"), f"{where}.radius")
        if kind in ("cylinder", "capsule"):
            out["length"] = _positive(shape.get("length"), f"{where}.length")
    unknown = set(shape) - {"type", "size", "radius", "length", "position", "rpy"}
    if unknown:
        raise ConfigError(f"{where}: unknown keys {sorted(unknown)}")
    return out


def load_objects(path: str | os.PathLike) -> dict[str, dict]:
    """Load and validate an object catalog (the schema is documented in config/objects.yaml)."""
    data = load_yaml(path)
    objects = data.get("objects")
    if not isinstance(objects, dict) or not objects:
        raise ConfigError(f"{path}: expected a non-empty 'objects' mapping")
    return {str(name): validated_entry(name, spec, path) for name, spec in objects.items()}


def validated_entry(name: object, spec: object, path: object) -> dict:
    """One catalog entry, checked and with its defaults; ConfigError names the file (or the
    caller, ``path``) and key."""
    where = f"{path}: objects.{name}"
    if not isinstance(spec, dict):
        raise ConfigError(f"{where}: expected a mapping")
    shapes = spec.get("shapes")
    if not isinstance(shapes, list) or not shapes:
        raise ConfigError(f"{where}.shapes: expected a non-empty list")
    restitution = spec.get("restitution", 0.1)
    if (
        isinstance(restitution, bool)
        or not isinstance(restitution, (int, float))
        or not 0 <= restitution <= 1
    ):
        raise ConfigError(f"{where}.restitution: expected a number in [0, 1], got {restitution!r}")
    # optional keys stay out of the entry when not given: the catalog (and so the env's
    # configuration hash on the model cards) is the same as before they existed
    optional = {}
    for key in ("rolling_friction", "spinning_friction"):
        if key in spec:
            value = spec[key]
            if (
                isinstance(value, bool)
                or not isinstance(value, (int, float))
                or not 0 <= value < 0.1
            ):
                raise ConfigError(f"{where}.{key}: expected a length in [0, 0.1) m, got {value!r}")
            optional[key] = float(value)
    if "shape_class" in spec:
        optional["shape_class"] = str(spec["shape_class"])
    entry = {
        "name": str(name),
        "set": spec.get("set", "seen"),
        **optional,
        "mass": _positive(spec.get("mass"), f"{where}.mass"),
        "com_offset": _number_list(spec.get("com_offset", [0, 0, 0]), 3, f"{where}.com_offset"),
        "friction": _positive(spec.get("friction", 0.5), f"{where}.friction"),
        "restitution": float(restitution),
        "colour": _number_list(spec.get("colour", [0.5, 0.5, 0.5, 1.0]), 4, f"{where}.colour"),
        "shapes": [_validate_shape(s, f"{where}.shapes[{i}]") for i, s in enumerate(shapes)],
    }
    if entry["set"] not in ("seen", "unseen"):
        raise ConfigError(f"{where}.set: expected 'seen' or 'unseen', got {entry['set']!r}")
    return entry


def procedural_settings() -> dict:
    """config/procedural.yaml: the training pool's seed, size and mix, the test set's file."""
    return load_yaml(config_dir() / "procedural.yaml")


def _procedural_objects(which: str = "procedural") -> dict[str, dict]:
    """The procedural training pool (``procedural``: generated from config/procedural.yaml's
    ``train`` seed) or the held-out test set (``procedural_test``: the committed file its
    ``test`` entry names, never trained on)."""
    from .procedural import generate_set  # numpy only; kept out of the config's import

    settings = procedural_settings()
    if which == "procedural_test":
        return load_objects(config_dir() / settings["test"]["file"])
    train = settings["train"]
    catalog = generate_set(int(train["seed"]), int(train["count"]), "seen")
    # through the validator, as a file would be
    return {name: validated_entry(name, spec, "procedural") for name, spec in catalog.items()}


def is_objects_file(which: str) -> bool:
    """Whether an object selection names a file of the objects schema (it ends in .yaml or .yml)
    rather than a set or a list of names."""
    return Path(which).suffix in (".yaml", ".yml")


def objects_file(which: str | os.PathLike) -> Path:
    """The file an object selection names, as an absolute path: an absolute path as it is; a
    relative one from the current folder, or, when it is not there, from the workspace (the folder
    that holds config/: ``config/objects_ur.yaml`` names the same file from any folder, in the
    source checkout and in the install). ConfigError when it is in neither."""
    path = Path(which).expanduser()
    if path.is_absolute():
        return path
    here = Path.cwd() / path
    if here.is_file():
        return here
    workspace = config_dir().parent
    if (workspace / path).is_file():
        return workspace / path
    raise ConfigError(f"{which}: no such file (looked in {Path.cwd()} and in {workspace})")


def object_set_argument(which: str) -> str:
    """An object selection as another process gets it (a node started elsewhere, a service
    request): a file as its absolute path, anything else unchanged. ConfigError when the file
    is not found."""
    return str(objects_file(which)) if is_objects_file(which) else which


def _names(catalog: dict) -> str:
    """The catalog's names for a message: all of a short catalog, the first few of a long one."""
    names = sorted(catalog)
    if len(names) <= 12:
        return str(names)
    return f"[{', '.join(repr(n) for n in names[:12])}, ...] ({len(names)} in all)"


def select_objects(catalog: dict[str, dict], which: str) -> dict[str, dict]:
    """``seen``, ``unseen``, ``all``, ``procedural`` (the generated training pool),
    ``procedural_test`` (the held-out set), a comma-separated list of names, or a path to
    another catalog (``objects_file``: absolute, or relative to the current folder or the
    workspace). ConfigError names what is wrong: an unknown name, or a bad file's path, key and
    reason."""
    if which in ("procedural", "procedural_test"):
        return _procedural_objects(which)
    if which in ("seen", "unseen"):
        chosen = {k: v for k, v in catalog.items() if v["set"] == which}
    elif which == "all":
        chosen = dict(catalog)
    elif is_objects_file(which):
        chosen = load_objects(objects_file(which))
    else:
        names = [n.strip() for n in which.split(",") if n.strip()]
        missing = [n for n in names if n not in catalog]
        if missing:
            raise ConfigError(f"unknown objects {missing}; the catalog has {_names(catalog)}")
        chosen = {n: catalog[n] for n in names}
    if not chosen:
        raise ConfigError(f"object selection {which!r} is empty")
    return chosen


def select_object_mix(catalog: dict[str, dict], which: str) -> list[tuple[float, dict]]:
    """The groups a throw's object is drawn from, with their shares (summing to 1): one group
    for a selection (``select_objects``), or for a mix of selections joined by ``+``
    (``procedural+seen``) one per selection, its share from config/procedural.yaml ``train.mix``
    (each throw draws a group by its share, then an object in it). ConfigError names a part
    without a share."""
    if "+" not in which:
        return [(1.0, select_objects(catalog, which))]
    mix = procedural_settings()["train"]["mix"]
    parts = which.split("+")
    missing = [p for p in parts if p not in mix]
    if missing:
        raise ConfigError(f"objects {which!r}: no share for {missing} in train.mix")
    total = sum(float(mix[p]) for p in parts)
    return [(float(mix[p]) / total, select_objects(catalog, p)) for p in parts]


def resolve_object_set(catalog: dict[str, dict], which: str) -> tuple[dict, dict]:
    """(the catalog an object set's names resolve in, the objects it draws from). A file or a
    procedural set is a catalog of its own: its objects are the only names it knows. ``seen``,
    ``unseen``, ``all`` and lists of names draw from ``catalog`` (config/objects.yaml) and know
    all of its names (an unseen object by name in a ``seen`` set, as before)."""
    chosen = select_objects(catalog, which)
    own = which in ("procedural", "procedural_test") or is_objects_file(which)
    return (chosen if own else catalog), chosen


def unknown_object_message(name: str, which: str, catalog: dict) -> str:
    """Why ``name`` cannot be had from object set ``which`` (whose names are ``catalog``)."""
    return f"unknown object {name!r}; object set {which!r} has {_names(catalog)}"


# mass_scale, friction_scale, restitution_add: the object's physics; open_latency: s from the open
# command to the fingers acting; basket_speed_scale: times the task's drawn basket speed;
# depth_noise_std (m) and rgb_noise_std (0..255): per-pixel Gaussian noise of the camera images
# (the sim node only: the env has no camera).
RANDOMIZATION_KEYS = (
    "mass_scale",
    "friction_scale",
    "restitution_add",
    "open_latency",
    "basket_speed_scale",
    "depth_noise_std",
    "rgb_noise_std",
)


def load_randomization(
    profile: str | dict | None, directory: str | os.PathLike | None = None
) -> dict:
    """A randomisation profile by name (config/randomization.yaml) or as a dict:
    {key: [low, high]}."""
    if profile is None or profile == "none":
        return {}
    if isinstance(profile, str):
        profiles = load_yaml(Path(directory or config_dir()) / "randomization.yaml").get(
            "profiles", {}
        )
        if profile not in profiles:
            raise ConfigError(
                f"unknown randomisation profile {profile!r}; "
                f"randomization.yaml has {sorted(profiles)}"
            )
        profile = profiles[profile] or {}
    out = {}
    for key, bounds in profile.items():
        if key not in RANDOMIZATION_KEYS:
            raise ConfigError(f"randomisation: unknown key {key!r}; known: {RANDOMIZATION_KEYS}")
        low, high = _number_list(bounds, 2, f"randomisation.{key}")
        if low > high:
            raise ConfigError(f"randomisation.{key}: low {low} above high {high}")
        out[key] = (low, high)
    return out


def randomized_object(spec: dict, draws: dict) -> dict:
    """A catalog entry with the drawn mass, friction and restitution (shapes unchanged)."""
    out = dict(spec)
    out["mass"] = spec["mass"] * draws.get("mass_scale", 1.0)
    out["friction"] = spec["friction"] * draws.get("friction_scale", 1.0)
    out["restitution"] = float(
        min(1.0, max(0.0, spec["restitution"] + draws.get("restitution_add", 0.0)))
    )
    return out
