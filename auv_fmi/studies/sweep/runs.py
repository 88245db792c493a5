"""Monte Carlo sweeps: many co-simulations of one or more systems on dask.distributed.

The client checks every system and draws the parameter sets (:mod:`auv_fmi.studies.sweep.sampling`),
packs each system with its FMUs into one ``.ssp`` archive and sends it to the workers
once, so that a remote cluster needs no shared file system, only this package installed.
Each worker keeps one :class:`master.Runner` per system (and thread): the FMUs are
unpacked and loaded once per worker and their instances reset between runs. A run that
fails is a row with its error; it does not stop the sweep.
"""

from __future__ import annotations

import functools
import hashlib
import logging
import math
import shutil
import tempfile
import threading
import time
import uuid
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from distributed import Client, LocalCluster, WorkerPlugin, as_completed, get_worker

from auv_fmi.packaging.pack import pack
from auv_fmi.running.metrics import check_window
from auv_fmi.running.report import run_metrics
from auv_fmi.studies.sweep.sampling import Variation, parameter_sets
from master import Results, Runner
from master.errors import MasterError
from master.isolation import FmuCrashError
from master.simulation import effective_parameters

PLUGIN = "auv-fmi-runners"


@dataclass(frozen=True)
class RunSettings:
    """What every run of a sweep shares besides the system (None: the system's default)."""

    stop_time: float | None = None
    step: float | None = None
    algorithm: str | None = None  # None: the system's
    strict: bool = False  # refuse FMUs that break a rule of the standard
    #: each run's FMU calls in a child process (master.isolation), with these time-outs
    isolate: bool = True
    timeout: float | None = None
    call_timeout: float | None = None

    def runner(self) -> dict:
        """The keyword arguments of master.Runner."""
        return {"stop_time": self.stop_time, "step": self.step, "algorithm": self.algorithm,
                "strict": self.strict}

    def run(self) -> dict:
        """The keyword arguments of master.Runner.run."""
        if not self.isolate:
            return {}
        return {"isolate": True, "timeout": self.timeout, "call_timeout": self.call_timeout}


# ------------------------------------------------------------------ on the workers
class RunnerCache(WorkerPlugin):
    """Per worker: the system archives it received and a Runner per (archive, settings,
    thread), created on first use and closed (instances freed) when the worker closes."""

    name = PLUGIN

    def setup(self, worker=None) -> None:
        # an FMU's messages end up in the row of its run (the error); not in worker logs
        logging.getLogger("master.fmu").setLevel(logging.CRITICAL + 1)
        self.folder = Path(tempfile.mkdtemp(prefix="auv_fmi_sweep_"))
        self.runners: dict[tuple, Runner] = {}
        self.lock = threading.Lock()

    def runner(self, digest: str, archive: bytes, settings: RunSettings) -> Runner:
        key = (digest, settings, threading.get_ident())
        with self.lock:
            if key not in self.runners:
                path = self.folder / f"{digest}.ssp"
                if not path.is_file():
                    path.write_bytes(archive)
                self.runners[key] = Runner(path, **settings.runner())
            return self.runners[key]

    def teardown(self, worker=None) -> None:
        for runner in self.runners.values():
            runner.close()
        self.runners.clear()
        shutil.rmtree(self.folder, ignore_errors=True)


Metrics = Callable[[Results, Mapping[str, object]], dict[str, float]]


def run_on_worker(digest: str, archive: bytes, settings: RunSettings,
                  parameters: dict[str, float], metrics: Metrics) -> dict:
    """One run (a dask task): ``status`` ok with ``metrics(results, parameter values)``, or
    ``status`` failed with the ``error``; also which worker ran it and how many times that
    worker has loaded the system's FMUs so far (``fmu_loads``)."""
    worker = get_worker()
    cache: RunnerCache = worker.plugins[PLUGIN]
    began = time.monotonic()
    row: dict = {"status": "failed", "worker": worker.name}
    runner = None
    try:
        runner = cache.runner(digest, archive, settings)
        results = runner.run(parameters, **settings.run())
        row |= {"status": "ok", "error": "", **metrics(results, results.info["parameters"])}
    except FmuCrashError as error:  # the child died or hung: this run's failure only
        row |= {"status": "crashed", "error": error.cause}
    except MasterError as error:
        row["error"] = str(error.args[0])
    except Exception as error:  # a bug must not stop the sweep either; the row tells it
        row["error"] = f"{type(error).__name__}: {error}"
    row["fmu_loads"] = runner.loads if runner is not None else 0
    row["wall_time"] = time.monotonic() - began
    return row


# ------------------------------------------------------------------ on the client
@dataclass
class SweepPlan:
    """Checked systems and the parameter sets of every run."""

    systems: list[str]
    variations: list[Variation]
    samples: int
    seed: int
    fixed: dict[str, object]
    settings: RunSettings
    #: per system: its parameter sets, one per sample (fixed values included)
    parameter_sets: dict[str, list[dict[str, object]]] = field(default_factory=dict)
    #: per system: the variables each run records (component.variable)
    recorded: dict[str, list[str]] = field(default_factory=dict)
    #: the metric window (start, end or None for the end of the run); None: the default
    window: tuple[float, float | None] | None = None


def plan(systems: list[str | Path], variations: list[Variation], samples: int, seed: int,
         fixed: dict[str, object] | None = None, settings: RunSettings = RunSettings(),
         window: tuple[float, float | None] | None = None) -> SweepPlan:
    """Check the systems, the varied and fixed parameters, the settings and the metric
    window, and draw the parameter sets (the same unit draws for every system), before
    any worker starts."""
    result = SweepPlan([str(s) for s in systems], variations, samples, seed, dict(fixed or {}),
                       settings, window=window)
    if not systems:
        raise ValueError("give at least one system")
    if len(set(result.systems)) != len(result.systems):
        raise ValueError("a system is given twice")
    for system in result.systems:
        with Runner(system, **settings.runner()) as runner:
            nominals = effective_parameters(runner.checked, runner.bind(result.fixed))
            sets = [result.fixed | values for values in
                    parameter_sets(variations, nominals, samples, seed)]
            runner.bind(sets[0])  # types and causalities, as each run will check them
            result.recorded[system] = [str(e) for e in runner.record]
            check_window(window, runner.settings.start_time, runner.settings.stop_time)
        result.parameter_sets[system] = sets
    return result


def archive_of(system: str | Path, folder: Path) -> bytes:
    """The system as the bytes of one ``.ssp`` archive with its FMUs."""
    system = Path(system)
    if system.suffix == ".ssp":
        return system.read_bytes()
    return pack(system, folder / f"{system.stem}.ssp").read_bytes()


@contextmanager
def cluster(workers: int | None, scheduler: str | None) -> Iterator[Client]:
    """A client of the cluster at ``scheduler``, or of a new local cluster of ``workers``
    single-threaded worker processes (pythonfmu FMUs share the worker's interpreter, so
    threads would serialise on its GIL); a local cluster is shut down afterwards. Its
    scheduler has no dashboard and binds its HTTP routes (health, metrics) to a free
    port: on dask's 8787 a second sweep, or a user's own cluster, would warn that the
    port is taken."""
    if scheduler:
        with Client(scheduler) as client:
            yield client
        return
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=None, scheduler_kwargs={"dashboard_address": ":0"},
                      silence_logs=logging.ERROR) as local, \
            Client(local) as client:
        yield client


def execute(sweep: SweepPlan, client: Client, metrics: Metrics | None = None
            ) -> Iterator[dict]:
    """Run every (system, sample) on the cluster; yield one row per run as it completes
    (``system``, ``run``, the parameter values, ``status``, ``error``, the ``metrics``,
    default those of ``auv-fmi report`` over the plan's window). Runs not yet done when
    the caller stops iterating are cancelled."""
    if metrics is None:
        metrics = functools.partial(run_metrics, window=sweep.window)
    client.register_plugin(RunnerCache(), name=PLUGIN)
    futures = {}
    token = uuid.uuid4().hex[:8]  # task keys unique to this sweep on a shared cluster
    with tempfile.TemporaryDirectory(prefix="auv_fmi_sweep_") as folder:
        for s, system in enumerate(sweep.systems):
            archive = archive_of(system, Path(folder))
            digest = hashlib.sha256(archive).hexdigest()[:16]
            shared = client.scatter(archive, broadcast=True)
            for i, parameters in enumerate(sweep.parameter_sets[system]):
                future = client.submit(run_on_worker, digest, shared, sweep.settings,
                                       parameters, metrics, key=f"auv-fmi-run-{token}-{s}-{i}",
                                       pure=False)
                futures[future] = (system, i)
    try:
        for future in as_completed(futures):
            system, i = futures[future]
            try:
                outcome = future.result()
            except Exception as error:  # the worker died (a crash in an FMU), or was lost
                outcome = {"status": "failed", "wall_time": math.nan,
                           "error": f"the worker running it failed: {type(error).__name__}: "
                                    f"{error}"}
            yield {"system": system, "run": i, **sweep.parameter_sets[system][i], **outcome}
    finally:
        client.cancel(list(futures))


def ordered(sweep: SweepPlan, rows: list[dict]) -> list[dict]:
    """Rows in system order (as given), then sample order."""
    rank = {system: s for s, system in enumerate(sweep.systems)}
    return sorted(rows, key=lambda r: (rank[r["system"]], r["run"]))
