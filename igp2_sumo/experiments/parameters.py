"""Run parameters as nested frozen dataclasses, and `--set section.key=value` overrides.

`RunParameters` groups one dataclass per section: `bridge` (this module), `truth` (the
bridge's true-maneuver reader) and `planner` (contributed by `igp2_sumo.planning`, whose own
dataclass has sections of its own). `apply_overrides` replaces any leaf by a dotted key,
casting the string to the field's declared type; unknown keys fail with close matches.

Each parameter dataclass declares the valid values of its fields beside them, as a class
attribute `RANGES = {field: spec}` (not a dataclass field): a spec is a bound ("> 0", ">= 1",
"<= 0") or an interval ("[0, 1]", "(0, 1]") for numbers (each element of a tuple; None
always passes where the type allows it), or a tuple of the accepted strings. A value outside
its range fails like an unknown key, with one line.
"""

from __future__ import annotations

import dataclasses
import difflib
import enum
import math
import re
import types
import typing
from dataclasses import dataclass, field
from typing import Any, Mapping

from igp2_sumo.sumo.maneuver_truth import ManeuverTruthParams


class ParameterError(ValueError):
    """An override that names no parameter or whose value does not fit the field (one line)."""


@dataclass(frozen=True)
class BridgeParams:
    """What the bridge between SUMO and the ego agent does, with the paper's values."""

    observation_radius: float = 50.0         # [m] ego's sensing radius (paper, towns)
    off_road_margin: float = 1.0             # [m] tolerance beyond the lane edges
    off_road_time: float = 1.0               # [s] off the road this long -> outcome off_route
    stuck_time: float = 30.0                 # [s] standing still this long -> outcome stuck
    stuck_speed: float = 0.1                 # [m/s] below this the ego counts as standing
    lane_change_duration: float | None = None   # [s] SUMO --lanechange.duration; None: config's, else 2 s
    step_length: float | None = None         # [s] None: the config's step-length, else 0.1 s
    instance_offset: float = 10.0            # [m] random instances: departPos offset in [-x, +x]
    instance_speed: tuple[float, float] = (5.0, 10.0)   # [m/s] random instances: departSpeed range
    rolling_goal: bool = False               # towns: goal = farthest route point in view; off the route fails
    sumo_vtype: str = ""                     # --planner sumo: the ego's vType for SUMO's driver ("": its own)
    occlusion: str = "none"                  # "line_of_sight": buildings and vehicles hide vehicles from the ego
    occluders: tuple[str, ...] = ("building",)   # line of sight: SUMO polygon types that block the view
    visible_fraction: float = 0.25           # line of sight: share of a vehicle's outline in sight to observe it

    RANGES = {"observation_radius": "> 0", "off_road_margin": ">= 0", "off_road_time": ">= 0", "stuck_time": "> 0",
              "stuck_speed": ">= 0", "lane_change_duration": ">= 0", "step_length": "> 0", "instance_offset": ">= 0",
              "instance_speed": ">= 0", "occlusion": ("none", "line_of_sight"), "visible_fraction": "(0, 1]"}


@dataclass(frozen=True)
class RunParameters:
    """Every parameter of one run; sections are dataclasses, `planner` comes from the planner."""

    bridge: BridgeParams = field(default_factory=BridgeParams)
    truth: ManeuverTruthParams = field(default_factory=ManeuverTruthParams)
    planner: Any = None


def default_run_parameters() -> RunParameters:
    """RunParameters with the planner's defaults when `igp2_sumo.planning` provides them.

    The planner package contributes its parameters by defining `default_planner_params()`
    or a `PlannerParams` dataclass whose defaults are the paper's (its fields are sections).
    A planner package that cannot be imported leaves `planner` None; creating the agent
    then reports the import error.
    """
    planner = None
    try:
        import igp2_sumo.planning as planning
    except Exception:
        planning = None
    factory = getattr(planning, "default_planner_params", None) or getattr(planning, "PlannerParams", None)
    if callable(factory):
        planner = factory()
    return RunParameters(planner=planner)


# -- overrides ------------------------------------------------------------------------------
def parse_assignments(items: list[str] | tuple[str, ...]) -> dict[str, str]:
    """`["a.b=1", ...]` -> `{"a.b": "1"}`; an item without '=' is an error."""
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ParameterError(f"--set expects section.key=value, got {item!r}")
        out[key.strip()] = value.strip()
    return out


def _fields(params: Any, prefix: str = ""):
    """(dotted name, value, is a section) of every field under `params`, depth first."""
    if not dataclasses.is_dataclass(params):
        return
    for f in dataclasses.fields(params):
        value = getattr(params, f.name)
        name = f"{prefix}{f.name}"
        section = dataclasses.is_dataclass(value) and not isinstance(value, type)
        yield name, value, section
        if section:
            yield from _fields(value, name + ".")


def leaf_keys(params: Any, prefix: str = "") -> list[str]:
    """Dotted names of every settable (non-dataclass) field under `params`."""
    return [name for name, _, section in _fields(params, prefix) if not section]


def section_names(params: Any, prefix: str = "") -> list[str]:
    """Dotted names of every nested dataclass section under `params`."""
    return [name for name, _, section in _fields(params, prefix) if section]


def _resolve_path(params: Any, key: str) -> list[str]:
    """The field path for a dotted key; `mcts.k` is also accepted for `planner.mcts.k`."""
    parts = key.split(".")
    if dataclasses.is_dataclass(params):
        names = {f.name for f in dataclasses.fields(params)}
        planner = getattr(params, "planner", None)
        if parts[0] not in names and dataclasses.is_dataclass(planner):
            if parts[0] in {f.name for f in dataclasses.fields(planner)}:
                return ["planner", *parts]
    return parts


def _unknown(params: Any, key: str) -> ParameterError:
    valid = leaf_keys(params)
    close = difflib.get_close_matches(key, valid, n=3, cutoff=0.75)
    if not close:   # the same last name in another section ('recognition.view_radius')
        close = [k for k in valid if k.rsplit(".", 1)[-1] == key.rsplit(".", 1)[-1]][:3]
    sections = section_names(params)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    return ParameterError(f"unknown parameter {key!r}{hint} (sections: {', '.join(sections) or 'none'})")


def _field_type(obj: Any, name: str) -> Any:
    hints = typing.get_type_hints(type(obj))
    return hints.get(name, type(getattr(obj, name)))


_TRUE = {"true", "1", "yes", "on"}
_FALSE = {"false", "0", "no", "off"}


def cast_value(text: str, kind: Any, key: str = "") -> Any:
    """Convert an override string to `kind` (bool, int, float, str, enum, tuple[...], X | None)."""
    origin = typing.get_origin(kind)
    if origin in (typing.Union, types.UnionType):
        args = typing.get_args(kind)
        if type(None) in args and text.strip().lower() in ("none", "null", ""):
            return None
        errors = []
        for arg in args:
            if arg is type(None):
                continue
            try:
                return cast_value(text, arg, key)
            except ParameterError as exc:
                errors.append(str(exc))
        raise ParameterError(errors[0] if errors else f"{key}: cannot parse {text!r}")
    if origin is tuple or kind is tuple:
        args = typing.get_args(kind)
        items = [t.strip() for t in text.strip().strip("()[]").split(",") if t.strip()]
        if not args:
            return tuple(items)
        if len(args) == 2 and args[1] is Ellipsis:
            if typing.get_origin(args[0]) is tuple:   # pairs: "name,1;other,2"
                return tuple(cast_value(t, args[0], key) for t in text.strip().split(";") if t.strip())
            return tuple(cast_value(t, args[0], key) for t in items)
        if len(items) != len(args):
            raise ParameterError(f"{key}: expected {len(args)} comma-separated values, got {text!r}")
        return tuple(cast_value(t, a, key) for t, a in zip(items, args))
    if kind is bool:
        low = text.strip().lower()
        if low in _TRUE:
            return True
        if low in _FALSE:
            return False
        raise ParameterError(f"{key}: expected true or false, got {text!r}")
    if kind is int:
        try:
            return int(text.strip())
        except ValueError:
            raise ParameterError(f"{key}: expected an integer, got {text!r}") from None
    if kind is float:
        try:
            return float(text.strip())
        except ValueError:
            raise ParameterError(f"{key}: expected a number, got {text!r}") from None
    if kind is str or kind is Any:
        return text
    if kind is object:   # a free value (IPOPT options): a number when it reads as one
        for number in (int, float):
            try:
                return number(text.strip())
            except ValueError:
                pass
        return text.strip()
    if isinstance(kind, type) and issubclass(kind, enum.Enum):
        for member in kind:
            if text.strip() in (member.name, str(member.value)) or text.strip().upper() == member.name:
                return member
        raise ParameterError(f"{key}: expected one of {', '.join(m.name for m in kind)}, got {text!r}")
    raise ParameterError(f"{key}: parameters of type {kind!r} cannot be set from the command line")


_BOUND = re.compile(r"^(>=|>|<=|<)\s*(\S+)$")
_INTERVAL = re.compile(r"^([\[(])\s*([^,\s]+)\s*,\s*([^\]\)\s]+)\s*([\])])$")


def _within(number: float, spec: str) -> bool:
    """Whether a number lies in a range spec ("> 0", ">= 1", "[0, 1]", "(0, 1]", ...)."""
    if math.isnan(number):
        return False
    spec = spec.strip()
    bound = _BOUND.match(spec)
    if bound:
        op, limit = bound.group(1), float(bound.group(2))
        return {">": number > limit, ">=": number >= limit, "<": number < limit, "<=": number <= limit}[op]
    interval = _INTERVAL.match(spec)
    if interval:
        left, low, high, right = interval.group(1), float(interval.group(2)), float(interval.group(3)), interval.group(4)
        return (number >= low if left == "[" else number > low) and (number <= high if right == "]" else number < high)
    raise ValueError(f"not a range: {spec!r}")


def range_of(obj: Any, name: str):
    """The declared valid values of field `name` of a parameter dataclass (None: any of its type)."""
    return (getattr(type(obj), "RANGES", None) or {}).get(name)


def range_problem(value: Any, spec) -> str | None:
    """Why `value` is outside `spec` (see module doc), or None when it is inside."""
    if spec is None or value is None:
        return None
    if isinstance(spec, tuple):
        return None if value in spec else f"must be one of {', '.join(map(str, spec))}"
    if isinstance(value, tuple):
        return f"each value must be {spec}" if any(range_problem(v, spec) for v in value) else None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return None if _within(float(value), spec) else f"must be {spec}"


def _set(obj: Any, path: list[str], text: str, key: str, root: Any) -> Any:
    if not dataclasses.is_dataclass(obj):
        raise _unknown(root, key)
    names = {f.name for f in dataclasses.fields(obj)}
    head = path[0]
    if head not in names:
        raise _unknown(root, key)
    current = getattr(obj, head)
    if len(path) == 1:
        if dataclasses.is_dataclass(current) and not isinstance(current, type):
            raise ParameterError(f"{key!r} is a section; set one of its keys: "
                                 f"{', '.join(leaf_keys(current, key + '.'))}")
        value = cast_value(text, _field_type(obj, head), key)
        problem = range_problem(value, range_of(obj, head))
        if problem is not None:
            raise ParameterError(f"{key}: {problem}, got {text!r}")
        return dataclasses.replace(obj, **{head: value})
    return dataclasses.replace(obj, **{head: _set(current, path[1:], text, key, root)})


def apply_overrides(params: Any, overrides: Mapping[str, str] | None) -> Any:
    """A copy of `params` with each `section.key` replaced by its value cast to the field's type."""
    for key, text in (overrides or {}).items():
        path = _resolve_path(params, key)
        params = _set(params, path, str(text), key, params)
    return params


def as_dict(params: Any) -> Any:
    """A JSON-ready view of nested dataclasses (enums by value, tuples as lists)."""
    if dataclasses.is_dataclass(params) and not isinstance(params, type):
        return {f.name: as_dict(getattr(params, f.name)) for f in dataclasses.fields(params)}
    if isinstance(params, enum.Enum):
        return params.value
    if isinstance(params, (tuple, list)):
        return [as_dict(v) for v in params]
    if isinstance(params, dict):
        return {str(k): as_dict(v) for k, v in params.items()}
    if params is None or isinstance(params, (bool, int, float, str)):
        return params
    return repr(params)
