"""The `igp2-sumo` command line: check, run, sweep, report, explain, gui."""

from __future__ import annotations

import argparse
import sys

from igp2_sumo.map import MapLoadError, RoadMap
from igp2_sumo.map.sumo_config import network_path


class UserError(Exception):
    """A problem with the user's input, reported as one line without a traceback."""


def _cmd_check(args) -> int:
    for target in args.paths:
        road_map = RoadMap.from_sumo(network_path(target))
        s = road_map.summary()
        junctions = ", ".join(f"{k} {v}" for k, v in s["junctions"].items()) or "none"
        x0, y0, x1, y1 = s["bounding_box"]
        print(f"{target}: {s['edges']} edges, {s['drivable_lanes']} drivable lanes, "
              f"{s['internal_lanes']} internal lanes; junctions: {junctions}; "
              f"{s['traffic_lights']} traffic lights, {s['roundabouts']} roundabouts, "
              f"{s['connected_components']} connected components, {s['dead_end_lanes']} dead-end lanes; "
              f"bounding box ({x0:.1f}, {y0:.1f}) .. ({x1:.1f}, {y1:.1f}) m")
    return 0


def _cmd_run(args) -> int:
    # Imported here: `check` must not pay for the bridge (and SUMO) imports.
    from igp2_sumo.experiments.parameters import ParameterError, parse_assignments
    from igp2_sumo.experiments.run import RunInputError, load_agent_factory, run_episode

    try:
        if (args.config is None) == (args.net is None):
            raise UserError("give either a .sumocfg or --net NET.net.xml")
        for option, value in (("--seed", args.seed), ("--instance", args.instance), ("--route-seed", args.route_seed)):
            if value is not None and value < 0:
                raise UserError(f"{option} must be >= 0, got {value}")
        if args.net is not None:
            args.config, args.out = _random_route_instance(args.net, args.route_seed, args.out, args.planner,
                                                           args.seed)
        overrides = parse_assignments(args.set or [])
        factory = load_agent_factory(args.agent_factory) if args.agent_factory else None
        gui = bool(args.gui or args.screenshots)
        hooks = []
        if gui:
            from igp2_sumo.sumo.gui_overlays import GuiOverlays

            hooks.append(GuiOverlays(screenshots=args.screenshots))
        if sys.stderr.isatty():     # a progress line on a terminal only: logs and pipes stay clean
            from igp2_sumo.experiments.progress_line import ProgressLine

            hooks.append(ProgressLine(sys.stderr))
        summary = run_episode(args.config, planner=args.planner, seed=args.seed, instance=args.instance,
                              out_dir=args.out, max_time=args.max_time, overrides=overrides,
                              agent_factory=factory, gui=gui, hooks=hooks,
                              explanations=not args.no_explanations)
    except (RunInputError, ParameterError) as exc:
        raise UserError(str(exc)) from None
    print(summary.line())
    return 0 if summary.outcome == "reached" else 1


def _random_route_instance(net: str, route_seed: int, out: str | None, planner: str, seed: int):
    """Write a random-route instance of a network into the run folder: (config path, out dir)."""
    from pathlib import Path

    import numpy as np

    from igp2_sumo.experiments.outputs import default_out_dir
    from igp2_sumo.experiments.town_routes import random_ego_route, write_town_instance
    from igp2_sumo.planning.predictors import planner_label

    net_path = Path(net)
    road_map = RoadMap.from_sumo(net_path)
    edges = random_ego_route(road_map, np.random.default_rng(route_seed))
    if edges is None:
        raise UserError(f"{net_path}: no route of at least 300 m through 3 junctions found for the ego; "
                        f"try another --route-seed or a larger network")
    name = net_path.name.removesuffix(".gz").removesuffix(".xml").removesuffix(".net")
    label = planner_label(planner)
    out_dir = Path(out) if out else default_out_dir(Path(f"{name}-route{route_seed}.sumocfg"), label, seed, None)
    out_dir.mkdir(parents=True, exist_ok=True)
    config = out_dir / f"{name}-route{route_seed}.sumocfg"
    write_town_instance(road_map, net_path, out_dir / f"{name}-route{route_seed}.rou.xml", config, edges,
                        note=f"random route of {net_path.name}, route seed {route_seed}")
    return str(config), str(out_dir)


def _cmd_sweep(args) -> int:
    from igp2_sumo.experiments.executors import ExecutorError
    from igp2_sumo.experiments.results import ResultsError
    from igp2_sumo.experiments.sweep import ExperimentError, describe_result, run_sweep

    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers must be at least 1, got {args.workers}")
    if args.timeout is not None and not args.timeout > 0:
        raise UserError(f"--timeout must be > 0 s, got {args.timeout:g}")
    try:
        result = run_sweep(args.experiment, out=args.out, artifacts=args.artifacts, workers=args.workers,
                           scheduler=args.scheduler, timeout=args.timeout, retry_errors=args.retry_errors,
                           agent_factory=args.agent_factory, dry_run=args.dry_run)
    except (ExperimentError, ExecutorError, ResultsError) as exc:
        raise UserError(str(exc)) from None
    print(describe_result(result))
    return 1 if result.errors else 0


def _cmd_report(args) -> int:
    from igp2_sumo.experiments.report import ReportError, write_report

    try:
        written = write_report(args.results, out_dir=args.out, artifacts=args.artifacts)
    except ReportError as exc:
        raise UserError(str(exc)) from None
    print(f"report: {len(written)} files -> {args.out}")
    return 0


def _cmd_explain(args) -> int:
    from igp2_sumo.experiments.explanations import ExplanationError, load_explanations, nearest_record, render_text

    try:
        records = load_explanations(args.run_dir)
    except ExplanationError as exc:
        raise UserError(str(exc)) from None
    chosen = [nearest_record(records, args.time)] if args.time is not None else records
    print("\n\n".join(render_text(r) for r in chosen))
    return 0


def _cmd_gui(args) -> int:
    from igp2_sumo.sumo.replay import GuiError, open_gui

    try:
        return open_gui(args.target, delay=args.delay, screenshots=args.screenshots, quit_on_end=args.quit_on_end)
    except GuiError as exc:
        raise UserError(str(exc)) from None


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="igp2-sumo", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    check = sub.add_parser("check", help="load SUMO networks (or the networks of .sumocfg files) and summarise them")
    check.add_argument("paths", nargs="+", help=".net.xml, .net.xml.gz or .sumocfg")
    check.set_defaults(func=_cmd_check)
    run = sub.add_parser("run", help="run one episode of a planner on a SUMO scenario (.sumocfg), "
                                     "or on a random route of any network (--net)")
    run.add_argument("config", nargs="?", default=None, help="the scenario's .sumocfg")
    run.add_argument("--net", default=None, metavar="NET.net.xml",
                     help="instead of a config: a random ego route of a few hundred metres on this network, "
                          "with ego-ring traffic and a rolling goal, run like a town instance")
    run.add_argument("--route-seed", type=int, default=0, help="with --net: seed of the random route (default 0)")
    run.add_argument("--planner", default="igp2",
                     help="igp2 (default), igp2-map, cvel, cvel-avg, cons, sh-cvel, sumo (SUMO's own driver), "
                          "or your own: 'package.module:factory' or 'path/file.py:factory'")
    run.add_argument("--seed", type=int, default=0, help="random seed of SUMO and the planner (default 0)")
    run.add_argument("--instance", type=int, default=None,
                     help="random scenario instance K: departure offsets of +-10 m and speeds in [5, 10] m/s "
                          "drawn from (seed, K); 0 or absent runs the routes as written")
    run.add_argument("--out", default=None, help="output folder (default runs/<config>-<planner>-s<seed>-i<K>-<time>)")
    run.add_argument("--max-time", type=float, default=None,
                     help="time limit [s] of simulated time (default: the config's end, else 120)")
    run.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                     help="override a parameter, e.g. --set bridge.observation_radius=60 (repeatable)")
    run.add_argument("--gui", action="store_true",
                     help="watch the run in sumo-gui, with goals, predictions and the ego's plan drawn "
                          "each planning step")
    run.add_argument("--screenshots", default=None, metavar="DIR",
                     help="save a PNG of the sumo-gui view per planning step into DIR (implies --gui; "
                          "headless under xvfb-run)")
    run.add_argument("--no-explanations", action="store_true",
                     help="do not write explanations.jsonl / explanations.md")
    run.add_argument("--agent-factory", default=None, help=argparse.SUPPRESS)  # 'module:func' or 'file.py:func'
    run.set_defaults(func=_cmd_run)
    sweep = sub.add_parser("sweep", help="run an experiment's grid of runs (TOML), appending to a results CSV")
    sweep.add_argument("experiment", help="experiment file (.toml): configs, planners, instances, seeds, overrides")
    where = sweep.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None,
                       help="local worker processes, one run each at a time (default: the number of cores)")
    where.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                       help="run on this Dask cluster instead (needs igp2-sumo[dask])")
    sweep.add_argument("--out", default=None, help="results CSV (default results/<experiment name>.csv); "
                                                   "runs already in it are skipped")
    sweep.add_argument("--artifacts", default=None, metavar="DIR",
                       help="keep each run's files under DIR/<run> (default: temporary, removed)")
    sweep.add_argument("--timeout", type=float, default=None,
                       help="wall-clock limit [s] per run (default: the experiment's timeout, else 600)")
    sweep.add_argument("--retry-errors", action="store_true",
                       help="run again the runs whose row says outcome error (their rows are replaced)")
    sweep.add_argument("--dry-run", action="store_true", help="list the runs still to do and exit")
    sweep.add_argument("--agent-factory", default=None, help=argparse.SUPPRESS)  # as for run
    sweep.set_defaults(func=_cmd_sweep)
    report = sub.add_parser("report", help="tables (summary.md) and figures from a sweep's results CSV")
    report.add_argument("results", help="results CSV written by sweep")
    report.add_argument("--artifacts", default=None, metavar="DIR",
                        help="the sweep's --artifacts folder (for the goal-probability figure)")
    report.add_argument("--out", default="report", help="output folder (default report/)")
    report.set_defaults(func=_cmd_report)
    explain = sub.add_parser("explain", help="print a run's explanations of predictions and decisions")
    explain.add_argument("run_dir", help="a run folder (holds explanations.jsonl)")
    explain.add_argument("--time", type=float, default=None, help="only the planning step nearest this time [s]")
    explain.set_defaults(func=_cmd_explain)
    gui = sub.add_parser("gui", help="open sumo-gui on a network or config, or replay a finished run folder")
    gui.add_argument("target", help=".net.xml, .sumocfg, or a run folder (replays its fcd.xml)")
    gui.add_argument("--delay", type=float, default=None, help="sumo-gui delay per step [ms] (replay default 100)")
    gui.add_argument("--screenshots", default=None, metavar="DIR",
                     help="replay only: save a PNG per recorded planning step into DIR (then quit)")
    gui.add_argument("--quit-on-end", action="store_true", help="close sumo-gui when the simulation/replay ends")
    gui.set_defaults(func=_cmd_gui)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (MapLoadError, UserError) as exc:
        print(f"igp2-sumo: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("igp2-sumo: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
