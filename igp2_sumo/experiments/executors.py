"""Where a sweep's runs execute: a local pool of worker processes, or a Dask cluster.

Both executors hand each RunSpec to `execute_run`, which runs it in a worker process
(`python -m igp2_sumo.experiments.executors --worker PARENT FD`) that stays up between runs:
it keeps its imports and the road maps it loaded, and runs one simulation at a time (libsumo
allows one per process at a time; each run closes SUMO before the next starts). A run that
crashes, hangs or is killed costs only its worker, which is replaced. The worker writes each
result as JSON; `execute_run` turns it into a results.csv row, records a timeout or a crash as
outcome "error", and retries once, in a fresh worker, a run whose process was SIGKILLed (an
OOM kill or a lost worker), which the sweep would otherwise count as lost.
"""

from __future__ import annotations

import atexit
import json
import os
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Iterable, Iterator

#: What a run may write besides its results row, summary, steps.csv and goals.csv: the
#: explanations (explanations.jsonl/.md) and SUMO's own outputs (fcd.xml, tripinfo.xml).
RUN_OUTPUTS = ("explanations", "sumo")
#: Wall-clock limit [s] of one run unless the experiment or --timeout says otherwise.
DEFAULT_TIMEOUT = 600.0
#: How often a run whose process was SIGKILLed is started again.
KILL_RETRIES = 1
#: Runs a worker process makes before it is replaced (a bound on any slow growth of its memory).
RUNS_PER_WORKER = 100
_MODULE = "igp2_sumo.experiments.executors"


class ExecutorError(Exception):
    """The executor cannot start (Dask not installed, scheduler unreachable); one line."""


@dataclass(frozen=True)
class RunSpec:
    """One run of a sweep: what to run, where its outputs go, and its results.csv identity."""

    experiment: str
    config: str                 # the config as the experiment names it (relative to the TOML's folder)
    config_path: str            # absolute path of the .sumocfg
    scenario: str
    planner: str
    instance: int
    seed: int
    param_hash: str
    overrides: tuple[tuple[str, str], ...] = ()   # `--set` pairs
    max_time: float | None = None                # [s] simulated time limit; None: the config's end
    timeout: float = DEFAULT_TIMEOUT             # [s] wall-clock limit of the run process
    artifacts: str | None = None                 # folder for the run's files; None: a temp folder, removed
    agent_factory: str | None = None             # 'module:function' or 'file.py:function' (tests)
    outputs: tuple[str, ...] = RUN_OUTPUTS       # of RUN_OUTPUTS, what the run computes and writes

    @property
    def key(self) -> tuple[str, str, str, str, str]:
        """The resume key (config, planner, instance, seed, param_hash) as text."""
        return (self.config, self.planner, str(self.instance), str(self.seed), self.param_hash)

    def label(self) -> str:
        """A short human name of the run."""
        return f"{self.scenario} {self.planner} i{self.instance} s{self.seed}"

    def to_json(self) -> str:
        return json.dumps(asdict(self))

    @classmethod
    def from_json(cls, text: str) -> "RunSpec":
        data = json.loads(text)
        data["overrides"] = tuple(tuple(pair) for pair in data.get("overrides", ()))
        data["outputs"] = tuple(data.get("outputs", RUN_OUTPUTS))
        return cls(**data)


# -- worker processes ------------------------------------------------------------------------
class _Worker:
    """A run process that stays up: it reads one run request (a JSON line) at a time on stdin and
    answers each on its own pipe once the result file is written (SUMO writes to stdout, so
    stdout and stderr go to a log file, emptied before each run)."""

    def __init__(self):
        self.scratch = Path(tempfile.mkdtemp(prefix="igp2-worker-"))
        self.log_path = self.scratch / "output.txt"
        read_end, write_end = os.pipe()
        try:
            with open(self.log_path, "ab") as log:   # O_APPEND: the truncated log is written from its start
                self.proc = subprocess.Popen(
                    [sys.executable, "-m", _MODULE, "--worker", str(os.getpid()), str(write_end)],
                    stdin=subprocess.PIPE, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                    pass_fds=(write_end,))
        except BaseException:
            os.close(read_end)
            raise
        finally:
            os.close(write_end)
        self.answers = read_end
        self.runs = 0

    def alive(self) -> bool:
        return self.proc.poll() is None

    def request(self, payload: str, timeout: float) -> tuple[str, int | None]:
        """Run one request: ("done", None), ("timeout", None) or ("died", returncode)."""
        self.runs += 1
        try:
            os.truncate(self.log_path, 0)
        except OSError:
            pass
        try:
            self.proc.stdin.write(payload.encode() + b"\n")
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            return "died", self.proc.wait()
        deadline = time.monotonic() + timeout
        answer = b""
        while not answer.endswith(b"\n"):
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return "timeout", None
            ready, _, _ = select.select([self.answers], [], [], remaining)
            if not ready:
                continue
            chunk = os.read(self.answers, 64)
            if not chunk:                            # the worker's end closed: it died
                return "died", self.proc.wait()
            answer += chunk
        return "done", None

    def kill(self) -> None:
        _kill_group(self.proc)
        self.proc.wait()
        for close in (self.proc.stdin.close, lambda: os.close(self.answers)):
            try:
                close()
            except OSError:
                pass
        shutil.rmtree(self.scratch, ignore_errors=True)


class _Children:
    """The worker processes an executor has started: idle ones wait for the next run, and all of
    them are killed on shutdown."""

    def __init__(self):
        self._lock = threading.Lock()
        self._live: set[_Worker] = set()
        self._idle: list[_Worker] = []
        self.stopping = False
        self.started = 0            # workers started so far

    def take(self) -> _Worker:
        """An idle live worker, else a new one."""
        with self._lock:
            while self._idle:
                worker = self._idle.pop()
                if worker.alive():
                    return worker
                self._live.discard(worker)
                worker.kill()
        worker = _Worker()
        with self._lock:
            self._live.add(worker)
            self.started += 1
            if self.stopping:
                _kill_group(worker.proc)
        return worker

    def give_back(self, worker: _Worker) -> None:
        """A worker whose run ended normally: kept for the next run unless it has made enough."""
        with self._lock:
            if not self.stopping and worker.alive() and worker.runs < RUNS_PER_WORKER:
                self._idle.append(worker)
                return
        self.retire(worker)

    def retire(self, worker: _Worker) -> None:
        """Kill a worker (its run timed out or it died) so that a new one takes its place."""
        with self._lock:
            self._live.discard(worker)
            if worker in self._idle:
                self._idle.remove(worker)
        worker.kill()

    def pids(self) -> list[int]:
        with self._lock:
            return [w.proc.pid for w in self._live]

    def kill_all(self) -> None:
        with self._lock:
            self.stopping = True
            workers = list(self._live)
            self._live.clear()
            self._idle.clear()
        for worker in workers:
            worker.kill()


#: The workers of runs executed without an executor's own pool (Dask tasks): kept for the
#: lifetime of the process (the Dask worker), so its later tasks reuse them.
_shared_children: _Children | None = None
_shared_lock = threading.Lock()


def _process_children() -> _Children:
    global _shared_children
    with _shared_lock:
        if _shared_children is None:
            _shared_children = _Children()
            atexit.register(_shared_children.kill_all)   # a Dask worker that ends removes its workers' files
        return _shared_children


def _kill_group(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def _signal_name(number: int) -> str:
    try:
        return signal.Signals(number).name
    except ValueError:
        return f"signal {number}"


def _last_line(path: Path) -> str:
    try:
        lines = [ln.strip() for ln in path.read_text(errors="replace").splitlines() if ln.strip()]
    except OSError:
        return ""
    return lines[-1][:300] if lines else ""


def _attempt(spec: RunSpec, children: _Children) -> tuple[dict | None, str, int | None]:
    """Run the spec once in a worker: (result or None, error message, returncode of a dead worker)."""
    scratch = Path(tempfile.mkdtemp(prefix="igp2-sweep-"))
    try:
        if spec.artifacts:
            out_dir = Path(spec.artifacts)
            if out_dir.exists():
                shutil.rmtree(out_dir)   # stale files of an attempt that was cut short
            out_dir.mkdir(parents=True)
        else:
            out_dir = scratch / "run"
        result_path = scratch / "result.json"
        payload = json.dumps({"spec": json.loads(spec.to_json()), "out_dir": str(out_dir),
                              "result": str(result_path)})
        worker = children.take()
        status, code = worker.request(payload, spec.timeout)
        if status == "timeout":
            children.retire(worker)
            return None, f"timed out after {spec.timeout:g} s (wall clock); the run was killed", None
        detail = _last_line(worker.log_path) if status == "died" else ""
        if status == "died":
            children.retire(worker)
        else:
            children.give_back(worker)
        if result_path.exists():
            try:
                return json.loads(result_path.read_text()), "", code
            except (OSError, ValueError) as exc:
                return None, f"unreadable run result ({exc})", code
        if code is not None and code < 0:
            return None, (f"the run process was killed by {_signal_name(-code)}"
                          + (f" ({detail})" if detail else "")), code
        return None, f"the run process exited with code {code} without a result: {detail or 'no output'}", code
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def execute_run(spec: RunSpec, children: _Children | None = None) -> dict:
    """Run `spec` in a worker process of `children` (else of this process's own pool) and return
    its results.csv row (every column)."""
    if children is None:
        children = _process_children()
    started = time.perf_counter()
    retries = 0
    while True:
        result, message, code = _attempt(spec, children)
        killed = result is None and code == -signal.SIGKILL
        if killed and retries < KILL_RETRIES and not children.stopping:
            retries += 1
            print(f"igp2-sumo sweep: {spec.label()}: {message}; starting it again", file=sys.stderr, flush=True)
            continue
        break
    row = {"experiment": spec.experiment, "config": spec.config, "scenario": spec.scenario,
           "planner": spec.planner, "instance": spec.instance, "seed": spec.seed, "param_hash": spec.param_hash,
           "wall_time_s": f"{time.perf_counter() - started:.3f}", "host": socket.gethostname()}
    if result is None:
        row.update(outcome="error", driving_time_s="", collision=False, error=message, steps="",
                   planning_time_mean_s="", planning_time_max_s="")
    else:
        row.update(result)
    return row


# -- the child process -----------------------------------------------------------------------
class TimedAgent:
    """Wraps an agent to collect the planning time [s] of every planning step it reports."""

    def __init__(self, agent, times: list[float]):
        self._agent = agent
        self._times = times

    def step(self, frame, dt):
        cmd = self._agent.step(frame, dt)
        report = getattr(cmd, "report", None)
        if report is not None:
            self._times.append(float(getattr(report, "planning_time", 0.0)))
        return cmd

    def __getattr__(self, name):
        return getattr(self._agent, name)

    @property
    def wrapped(self):
        """The agent this one times."""
        return self._agent


def _watch_parent(parent: int) -> None:
    """End this process when its parent `parent` (pid) dies: a SIGKILLed sweep or Dask worker leaves
    no orphan. The pid comes from the parent itself, so a parent that died while this process was
    still importing (and was already reparented) is noticed too."""

    def watch():
        while True:
            if os.getppid() != parent:
                os._exit(137)
            time.sleep(0.5)

    threading.Thread(target=watch, name="parent-watch", daemon=True).start()


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _child_result(spec: RunSpec, out_dir: Path) -> dict:
    from igp2_sumo.experiments.parameters import ParameterError
    from igp2_sumo.experiments.run import RunInputError, default_agent_factory, load_agent_factory, run_episode

    times: list[float] = []
    summary = None
    message = ""
    try:
        inner = load_agent_factory(spec.agent_factory) if spec.agent_factory else default_agent_factory()

        def factory(*args, **kwargs):
            return TimedAgent(inner(*args, **kwargs), times)

        summary = run_episode(spec.config_path, planner=spec.planner, seed=spec.seed, instance=spec.instance,
                              out_dir=out_dir, max_time=spec.max_time, overrides=dict(spec.overrides),
                              agent_factory=factory, explanations="explanations" in spec.outputs,
                              sumo_outputs="sumo" in spec.outputs).to_json()
    except (RunInputError, ParameterError) as exc:
        message = str(exc)
    except Exception as exc:  # a bug outside the episode loop: still a row, never a lost run
        message = _one_line(exc)
    if summary is None and (out_dir / "summary.json").exists():
        try:
            summary = json.loads((out_dir / "summary.json").read_text())
        except ValueError:
            summary = None
    if summary is None:
        return {"outcome": "error", "driving_time_s": "", "collision": False, "error": message or "no summary",
                "steps": "", "planning_time_mean_s": "", "planning_time_max_s": ""}
    outcome = summary.get("outcome", "error")
    reason = summary.get("failure_reason") or ""
    if outcome == "error" and message:
        reason = message
    planning = summary.get("planning_time_s") or {}
    return {"outcome": outcome, "driving_time_s": f"{float(summary.get('driving_time_s', 0.0)):.3f}",
            "collision": bool(summary.get("collision")), "error": reason if outcome != "reached" else "",
            "steps": int(summary.get("steps", 0)),
            "planning_time_mean_s": f"{sum(times) / len(times):.6f}" if times else "",
            "planning_time_max_s": (f"{max(times):.6f}" if times else
                                    (f"{float(planning['max']):.6f}" if planning.get("max") else ""))}


def _worker_main(parent: int, answer_fd: int) -> int:
    """`python -m igp2_sumo.experiments.executors --worker PARENT FD`: runs requests from stdin one
    after another until stdin closes; each result JSON is written atomically, then "done" on FD."""
    from igp2_sumo.experiments import run

    _watch_parent(parent)
    run.keep_road_maps()
    answers = os.fdopen(answer_fd, "wb", buffering=0)
    while True:
        line = sys.stdin.readline()
        if not line:                 # the parent closed stdin or died
            return 0
        request = json.loads(line)
        spec = RunSpec.from_json(json.dumps(request["spec"]))
        result = _child_result(spec, Path(request["out_dir"]))
        result_path = Path(request["result"])
        tmp = result_path.with_name(result_path.name + ".tmp")
        tmp.write_text(json.dumps(result))
        tmp.replace(result_path)
        answers.write(b"done\n")


# -- executors -------------------------------------------------------------------------------
class Executor:
    """Runs RunSpecs and yields (spec, row) as each run ends, in completion order."""

    #: How many runs can be in flight at once.
    slots: int = 1

    def describe(self) -> str:
        raise NotImplementedError

    def run(self, specs: Iterable[RunSpec]) -> Iterator[tuple[RunSpec, dict]]:
        raise NotImplementedError

    def close(self) -> None:
        """Stop: runs still in flight are killed (local) or cancelled (Dask)."""

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _cores() -> int:
    """The cores this process may run on (its CPU affinity), else os.cpu_count()."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except (AttributeError, OSError):
        return os.cpu_count() or 1


class LocalExecutor(Executor):
    """A pool of `workers` run processes on this machine (default: the number of cores)."""

    def __init__(self, workers: int | None = None):
        self.slots = max(1, int(workers or _cores()))
        self.children = _Children()

    def describe(self) -> str:
        return f"{self.slots} local worker{'s' if self.slots != 1 else ''}"

    def run(self, specs: Iterable[RunSpec]) -> Iterator[tuple[RunSpec, dict]]:
        pool = ThreadPoolExecutor(max_workers=self.slots, thread_name_prefix="igp2-run")
        try:
            futures = {pool.submit(execute_run, spec, self.children): spec for spec in specs}
            for future in as_completed(futures):
                yield futures[future], future.result()
        finally:
            self.children.kill_all()
            pool.shutdown(wait=True, cancel_futures=True)

    def close(self) -> None:
        self.children.kill_all()


class DaskExecutor(Executor):
    """Runs on an existing Dask distributed cluster; each task starts its run in a subprocess."""

    def __init__(self, address: str, connect_timeout: float = 10.0):
        try:
            from distributed import Client
        except ImportError:
            raise ExecutorError("--scheduler needs Dask: pip install 'igp2-sumo[dask]'") from None
        self.address = address
        check_scheduler_address(address)
        try:
            self.client = Client(address, timeout=f"{connect_timeout:g}s", set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise ExecutorError(f"cannot connect to the Dask scheduler at {address}: {_one_line(exc)}") from None
        except ValueError as exc:
            raise ExecutorError(f"bad Dask scheduler address {address!r}: {exc}") from None
        self.slots = max(1, sum(self.client.nthreads().values()))
        self._futures: list = []

    def describe(self) -> str:
        workers = len(self.client.nthreads())
        return f"Dask cluster {self.address} ({workers} worker{'s' if workers != 1 else ''}, {self.slots} threads)"

    def run(self, specs: Iterable[RunSpec]) -> Iterator[tuple[RunSpec, dict]]:
        from distributed import as_completed as dask_completed

        specs = list(specs)
        if not specs:
            return
        futures = {}
        for spec in specs:
            future = self.client.submit(execute_run, spec, pure=False, key=f"igp2-run-{_task_name(spec)}")
            futures[future] = spec
        self._futures = list(futures)
        try:
            for future in dask_completed(list(futures), loop=self.client.loop):
                spec = futures[future]
                try:
                    row = future.result()
                except Exception as exc:  # KilledWorker, a worker that cannot import the package, ...
                    row = execute_error_row(spec, f"dask: {_one_line(exc)}")
                future.release()
                yield spec, row
        finally:
            self.client.cancel(self._futures, force=True)
            self._futures = []

    def close(self) -> None:
        if self._futures:
            self.client.cancel(self._futures, force=True)
        self.client.close()


def check_scheduler_address(address: str) -> None:
    """Refuse a malformed scheduler address before a Client exists: a Client that fails to parse
    it would print a traceback from its __del__ after a 20 s close timeout."""
    try:
        from distributed.comm.addressing import parse_address, parse_host_port
    except ImportError:
        raise ExecutorError("--scheduler needs Dask: pip install 'igp2-sumo[dask]'") from None

    try:
        scheme, location = parse_address(address)
        if scheme in ("tcp", "tls"):
            parse_host_port(location)
    except ValueError as exc:
        raise ExecutorError(f"bad Dask scheduler address {address!r} ({exc}); "
                            f"give tcp://HOST:PORT, e.g. tcp://127.0.0.1:8786") from None


def _task_name(spec: RunSpec) -> str:
    safe = "".join(ch if ch.isalnum() or ch in "-_." else "-" for ch in spec.scenario)
    return f"{safe}-{spec.planner}-i{spec.instance}-s{spec.seed}-{spec.param_hash}-{os.urandom(3).hex()}"


def execute_error_row(spec: RunSpec, message: str) -> dict:
    """The row of a run that could not be executed at all."""
    return {"experiment": spec.experiment, "config": spec.config, "scenario": spec.scenario,
            "planner": spec.planner, "instance": spec.instance, "seed": spec.seed, "param_hash": spec.param_hash,
            "outcome": "error", "driving_time_s": "", "collision": False, "error": message, "steps": "",
            "wall_time_s": "", "planning_time_mean_s": "", "planning_time_max_s": "", "host": ""}


if __name__ == "__main__":
    if sys.argv[1:2] != ["--worker"] or len(sys.argv) != 4:
        sys.exit("usage: python -m igp2_sumo.experiments.executors --worker PARENT_PID ANSWER_FD (sweeps start it)")
    sys.exit(_worker_main(int(sys.argv[2]), int(sys.argv[3])))
