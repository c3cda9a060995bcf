"""Kinematic bicycle model of a car, referenced at the vehicle centre (paper, Section IV-A)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from igp2_sumo.map.geometry import wrap_angle_from_minus_pi


@dataclass(frozen=True)
class BicycleParams:
    """Limits of the kinematic bicycle: steering [rad], acceleration and braking [m/s^2]."""

    max_steer: float = 0.6          # [rad] ~34 degrees
    max_acceleration: float = 3.0   # [m/s^2]
    max_deceleration: float = 7.0   # [m/s^2] emergency braking
    max_speed: float = 30.0         # [m/s]

    RANGES = {"max_steer": "(0, 1.5707963267948966)", "max_acceleration": "> 0", "max_deceleration": "> 0",
              "max_speed": "> 0"}


def bicycle_step(x: float, y: float, heading: float, speed: float, acceleration: float,
                 steer: float, dt: float, wheelbase: float,
                 params: BicycleParams = BicycleParams()) -> tuple[float, float, float, float, float]:
    """One step of the centre-referenced kinematic bicycle; returns (x, y, heading, speed, acc).

    The slip angle beta = atan(tan(steer)/2) assumes the centre halfway between the axles.
    Speed never goes negative (cars do not reverse here).
    """
    # clamps written out (as max(lo, min(hi, value)) picks): this runs once per rollout step
    hi = params.max_steer
    steer = steer if steer < hi else hi
    steer = steer if steer > -hi else -hi
    hi = params.max_acceleration
    acc = acceleration if acceleration < hi else hi
    lo = -params.max_deceleration
    acc = acc if acc > lo else lo
    new_speed = speed + acc * dt
    if new_speed < 0.0:
        new_speed = 0.0
        acc = -speed / dt if dt > 0 else 0.0
    elif new_speed > params.max_speed:
        new_speed = params.max_speed
        acc = (new_speed - speed) / dt if dt > 0 else 0.0
    v = 0.5 * (speed + new_speed)
    beta = math.atan(0.5 * math.tan(steer))
    sin_beta = math.sin(beta)
    heading_mid = heading + 0.5 * dt * v * 2.0 * sin_beta / wheelbase
    direction = heading_mid + beta
    x += v * math.cos(direction) * dt
    y += v * math.sin(direction) * dt
    heading += v * 2.0 * sin_beta / wheelbase * dt
    heading = wrap_angle_from_minus_pi(heading)
    return x, y, heading, new_speed, acc
