# Two-command set-up: `make run` (main job on the built-in default) and `make test`.
# Both create .venv and install the package into it when it is missing or stale.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed.stamp
NETWORKS_NETC := $(wildcard networks/*/*.netccfg)

.PHONY: run test networks gui bench bench-networks sweep clean venv

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,bench]'
	touch $(STAMP)

venv: $(STAMP)

# The main job: the S2 scenario driven by IGP2, headless; prints the run's summary line.
run: $(STAMP)
	$(BIN)/igp2-sumo run experiments/s2.sumocfg --planner igp2 --out runs/s2-igp2

test: $(STAMP)
	$(BIN)/python -m pytest -q -n 2 --dist loadfile

networks: $(STAMP)
	$(BIN)/python networks/build_networks.py

gui: $(STAMP)
	$(BIN)/igp2-sumo gui networks/s2/s2.net.xml

bench: $(STAMP)
	$(BIN)/python benchmarks/run_all.py

# IGP2 on the foreign-network corpus (experiments/foreign), 3 routes each; about an hour.
bench-networks: $(STAMP)
	$(BIN)/python benchmarks/bench_networks.py --planners igp2 --routes 3 --max-time 90 --out results/foreign_igp2.csv

sweep: $(STAMP)
	$(BIN)/igp2-sumo sweep experiments/smoke.toml --out results/smoke.csv --artifacts results/smoke

clean:
	rm -rf $(VENV) runs .pytest_cache .hypothesis build *.egg-info
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
