"""Controllers that drive a vehicle along a reference path (paper, Section IV-A).

Lateral: a proportional controller steering towards a look-ahead point on the path.
Longitudinal: the Intelligent Driver Model (Treiber et al. 2000) as adaptive cruise
control, with the maneuver's target speed as the desired speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from igp2_sumo.map.geometry import wrap_angle_from_minus_pi


@dataclass(frozen=True)
class SteeringParams:
    """Proportional look-ahead steering."""

    gain: float = 1.2               # steering [rad] per rad of heading error to the look-ahead point
    lookahead_time: float = 0.8     # [s] look-ahead distance = max(min, time x speed)
    min_lookahead: float = 4.0      # [m]

    RANGES = {"gain": "> 0", "lookahead_time": ">= 0", "min_lookahead": "> 0"}


@dataclass(frozen=True)
class IDMParams:
    """Intelligent Driver Model constants."""

    max_acceleration: float = 2.5   # a [m/s^2]
    comfortable_deceleration: float = 3.0  # b [m/s^2]
    time_headway: float = 1.0       # T [s]
    min_gap: float = 2.0            # s0 [m] bumper-to-bumper at standstill
    delta: float = 4.0              # acceleration exponent
    max_deceleration: float = 7.0   # clip of the command [m/s^2]

    RANGES = {"max_acceleration": "> 0", "comfortable_deceleration": "> 0", "time_headway": ">= 0", "min_gap": ">= 0",
              "delta": "> 0", "max_deceleration": "> 0"}


def steering_command(x: float, y: float, heading: float, target_x: float, target_y: float,
                     params: SteeringParams = SteeringParams()) -> float:
    """Steering angle [rad] towards a look-ahead target point [m]."""
    desired = math.atan2(target_y - y, target_x - x)
    error = wrap_angle_from_minus_pi(desired - heading)
    return params.gain * error


def lookahead_distance(speed: float, params: SteeringParams = SteeringParams()) -> float:
    """Look-ahead distance [m] at a speed [m/s]."""
    return max(params.min_lookahead, params.lookahead_time * speed)


def idm_acceleration(speed: float, desired_speed: float, gap: float | None = None,
                     leader_speed: float = 0.0, params: IDMParams = IDMParams()) -> float:
    """IDM acceleration [m/s^2] for our speed, desired speed and optional leader gap [m] / speed [m/s]."""
    # clamps written out as max/min would pick (this runs once per rollout step)
    a = params.max_acceleration
    if desired_speed <= 0.05:
        free = 1.0 - (speed / 0.05) ** params.delta if speed > 0.05 else 0.0
        lo = -params.max_deceleration / a
        free = lo if lo > free else free
    else:
        free = 1.0 - (speed / desired_speed) ** params.delta
    interaction = 0.0
    if gap is not None:
        dynamic = speed * params.time_headway + speed * (speed - leader_speed) / (
            2.0 * math.sqrt(a * params.comfortable_deceleration))
        s_star = params.min_gap + (dynamic if dynamic > 0.0 else 0.0)
        interaction = (s_star / (0.1 if 0.1 > gap else gap)) ** 2
    acc = a * (free - interaction)
    acc = acc if acc < a else a
    lo = -params.max_deceleration
    return acc if acc > lo else lo


def anticipated_speed(speed_now_target: float, upcoming: list[tuple[float, float]],
                      deceleration: float) -> float:
    """Desired speed [m/s] now, so that every upcoming (distance [m], target speed [m/s]) can be met
    braking at `deceleration` [m/s^2]: min over v_k^2 + 2 b d_k, square-rooted."""
    best = speed_now_target
    for distance, target in upcoming:
        v = math.sqrt(max(target, 0.0) ** 2 + 2.0 * deceleration * max(distance, 0.0))
        if v < best:
            best = v
    return best
