"""igp2-sumo: the IGP2 planner (Albrecht et al., ICRA 2021) driving an ego vehicle in SUMO.

The Python API (README, "Python API"), imported on first use so that the command line stays quick:
- `run`, `sweep`, `load_results`, `read_run`, `RunResult`, `SweepOutcome`, `RunInputError`,
  `RunError` (igp2_sumo.api): episodes and sweeps in their own processes, results as DataFrames
- `GoalRecogniser` (igp2_sumo.recognition) and `make_ego_agent` (igp2_sumo.planning), for
  embedding goal recognition or the planner elsewhere
- `Frame`, `ObservedAgent`, `AgentState`, `EgoCommand`, `PlanningReport`, `GoalBelief`: what a
  planner of your own receives and returns (`--planner file.py:factory`)
"""

import importlib
import os

__version__ = "0.1.0"


def _ensure_sumo_home() -> None:
    """Point SUMO_HOME at the pip-installed `eclipse-sumo` when the user has not set it."""
    if os.environ.get("SUMO_HOME"):
        return
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError:
        return
    home = getattr(sumo, "SUMO_HOME", None) or os.path.dirname(sumo.__file__)
    os.environ["SUMO_HOME"] = home


_ensure_sumo_home()


#: Public name -> the module that defines it.
_EXPORTS = {
    **{name: "igp2_sumo.api" for name in ("run", "sweep", "load_results", "read_run", "RunResult", "SweepOutcome",
                                          "RunInputError", "RunError")},
    "GoalRecogniser": "igp2_sumo.recognition",
    "make_ego_agent": "igp2_sumo.planning",
    "Frame": "igp2_sumo.core.observation",
    "ObservedAgent": "igp2_sumo.core.observation",
    "AgentState": "igp2_sumo.core.state",
    "EgoCommand": "igp2_sumo.core.ego",
    "PlanningReport": "igp2_sumo.core.ego",
    "GoalBelief": "igp2_sumo.core.ego",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'igp2_sumo' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted({*globals(), *_EXPORTS})
