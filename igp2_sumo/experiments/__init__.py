"""Experiments: runs, sweeps, their outputs and the paper's tables and figures.

Modules:
- parameters: run parameters as nested frozen dataclasses and `--set` overrides
- run: one episode, the ego agent driving in SUMO until it ends
- run_inputs: checks of a run's inputs before SUMO starts (seeds, routes, departure times)
- progress_line: the progress line `igp2-sumo run` redraws on a terminal
- run_hooks: objects that watch an episode (explanations, GUI overlays, screenshots)
- outputs: the files one run writes (summary.json, steps.csv, goals.csv)
- explanations: explanations of every prediction and decision, per planning step
- rolling_goal: the ego's rolling goal along a town route
- town_routes: random ego routes through a town and the files of a town instance
- sweep: `igp2-sumo sweep`, the grid of an experiment file
- executors: where a sweep's runs execute (local worker pool or Dask)
- results: a sweep's results.csv, appended atomically and read back for resuming
- report: `igp2-sumo report`, the paper's tables and figures from results.csv
"""
