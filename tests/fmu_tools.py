"""A small wrapper over fmpy's FMU2Slave for the tests: names instead of value references,
status codes instead of exceptions, and the FMU's log messages."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path
from xml.sax.saxutils import quoteattr

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from master.fmi_logging import FmuLog


class Instance:
    """One co-simulation instance of an FMU, driven call by call."""

    def __init__(self, fmu: Path, instance_name: str = "instance"):
        self.description = read_model_description(str(fmu))
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.unzipped = extract(str(fmu))
        self.log = FmuLog(instance_name)
        self.slave = FMU2Slave(guid=self.description.guid, unzipDirectory=self.unzipped,
                               modelIdentifier=self.description.coSimulation.modelIdentifier,
                               instanceName=instance_name)
        self.slave.instantiate(callbacks=self.log.callbacks, loggingOn=True)
        self.alive = True
        self.time = 0.0

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def set(self, **values: float) -> None:
        for name, value in values.items():
            if self.variables[name].type == "Boolean":
                self.slave.setBoolean([self.vr(name)], [bool(value)])
            elif self.variables[name].type == "Integer":
                self.slave.setInteger([self.vr(name)], [int(value)])
            else:
                self.slave.setReal([self.vr(name)], [float(value)])

    def get(self, *names: str) -> list[float]:
        return self.slave.getReal([self.vr(n) for n in names])

    def initialize(self, start_time: float = 0.0) -> int:
        """Set up, enter and exit initialisation; return the fmi2Status of the exit call."""
        self.time = start_time
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()
        return self._call(self.slave.exitInitializationMode)

    def step(self, h: float) -> int:
        """One fmi2DoStep from the current time; return its fmi2Status."""
        status = self._call(self.slave.doStep, self.time, h)
        if status == 0:
            self.time += h
        return status

    def _call(self, function, *args) -> int:
        try:
            function(*args)
        except FMICallException as error:
            if error.status >= 4:
                self.alive = False  # never call a dead pythonfmu instance again
            return error.status
        return 0

    def close(self) -> None:
        if self.alive:
            self.slave.terminate()
            self.slave.freeInstance()
            self.alive = False
        self.log.close()
        shutil.rmtree(self.unzipped, ignore_errors=True)


def interface(fmu: Path) -> tuple[list[tuple], tuple]:
    """What a twin must share with its FMU: every variable's name, value reference, type,
    causality, variability, initial, start, unit and description, and the default
    experiment."""
    description = read_model_description(str(fmu))
    variables = [(v.name, v.valueReference, v.type, v.causality, v.variability, v.initial,
                  v.start, v.unit, v.description) for v in description.modelVariables]
    experiment = description.defaultExperiment
    return variables, (experiment.startTime, experiment.stopTime, experiment.stepSize)


def model_errors(instance: Instance) -> list[str]:
    """The instance's error messages with its model name as MODEL (a twin's name differs
    from its FMU's, its words must not)."""
    name = instance.description.modelName
    return [text.replace(f"{name} '", "MODEL '") for text in instance.log.errors()]


HEAD = '''<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="case"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="case">
    <ssd:Elements>
'''
TAIL = '''
    <ssd:Annotations>
      <ssc:Annotation type="org.auv-fmi.master">
        <master:CoSimulation xmlns:master="urn:auv-fmi:master" stepSize="0.01"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop}"/>
</ssd:SystemStructureDescription>
'''


def component(name: str, fmu: str, values: dict[str, tuple[str, str]] | None = None,
              connectors: str = "") -> str:
    """An ssd:Component; ``values``: {variable: (ssv type, value)} as inline bindings."""
    body = ""
    if connectors:
        body += f"<ssd:Connectors>{connectors}</ssd:Connectors>"
    if values:
        parameters = "".join(f'<ssv:Parameter name="{n}"><ssv:{k} value={quoteattr(v)}/>'
                             "</ssv:Parameter>" for n, (k, v) in values.items())
        body += ("<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>"
                 f'<ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>{parameters}'
                 "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues>"
                 "</ssd:ParameterBinding></ssd:ParameterBindings>")
    return f'      <ssd:Component name="{name}" source="{fmu}">{body}</ssd:Component>\n'


def write_system(folder: Path, name: str, components: str,
                 connections: list[tuple[str, str, str, str]] = (), stop: float = 0.05) -> Path:
    """Write ``folder/name.ssd``: these ssd:Component elements (:func:`component`), the
    connections (start component, connector, end component, connector), a 0.01 s step
    and a default experiment from 0 to ``stop``."""
    links = "".join(f'<ssd:Connection startElement="{a}" startConnector="{b}" '
                    f'endElement="{c}" endConnector="{d}"/>' for a, b, c, d in connections)
    text = HEAD + components + "    </ssd:Elements>\n"
    if links:
        text += f"    <ssd:Connections>{links}</ssd:Connections>\n"
    path = folder / f"{name}.ssd"
    path.write_text(text + TAIL.format(stop=stop))
    return path


def system(folder: Path, name: str, components: dict[str, str],
           connections: list[tuple[str, str, str, str]] = ()) -> Path:
    """Write ``folder/name.ssd`` with these components (name: FMU file) and connections,
    1 s long."""
    return write_system(folder, name, "".join(component(n, s) for n, s in components.items()),
                        connections, stop=1.0)


def final_values(results, parameters) -> dict[str, float]:
    """Sweep metrics for test systems: every recorded variable's last value."""
    return {f"final_{name}": float(results[name][-1]) for name in results.names}


AUV_FMI = str(Path(sys.executable).with_name("auv-fmi"))
CRASHES = (134, 139, -6, -11)  # SIGABRT, SIGSEGV, as exit code or as signal


def auv_fmi(*args: str, cwd: Path, timeout: float = 600) -> subprocess.CompletedProcess:
    """Run the ``auv-fmi`` console script of this environment; it must never crash."""
    done = subprocess.run([AUV_FMI, *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout)
    assert done.returncode not in CRASHES, done.stderr
    return done


VALGRIND = shutil.which("valgrind")
#: glibc's loader's known false positive (an $ORIGIN rpath, numpy's), nothing else
SUPPRESSIONS = Path(__file__).parent / "data" / "valgrind.supp"


def run_host(host: Path, args: list[str], env: dict[str, str], valgrind: bool = False,
             timeout: float = 600) -> subprocess.CompletedProcess:
    """Run a native host (``valgrind=True``: under memcheck, the known false positive
    suppressed, its exit status the host's); it must never crash."""
    prefix = [VALGRIND, "--error-exitcode=0", f"--suppressions={SUPPRESSIONS}"]
    if valgrind:
        env = {**env, "PYTHONMALLOC": "malloc"}  # valgrind cannot follow Python's allocator
    done = subprocess.run([*(prefix if valgrind else []), str(host), *args], env=env,
                          capture_output=True, text=True, timeout=timeout)
    assert done.returncode not in CRASHES, done.stderr[-4000:]
    return done


def memcheck(host: Path, args: list[str], env: dict[str, str], suppressed: bool = True
             ) -> tuple[subprocess.CompletedProcess, str]:
    """Run a native host under memcheck with the full leak check, any error or definite
    leak making exit status 9 (``suppressed``: the known false positive left out): the
    run and its ERROR SUMMARY line."""
    options = ["--error-exitcode=9", "--leak-check=full", "--errors-for-leak-kinds=definite",
               *([f"--suppressions={SUPPRESSIONS}"] if suppressed else [])]
    done = subprocess.run([VALGRIND, *options, str(host), *args], capture_output=True,
                          text=True, timeout=900, env=env)
    return done, summary_line(done.stderr)


def invalid_accesses(valgrind_output: str) -> list[str]:
    """valgrind's invalid reads, writes and frees, and mismatched frees."""
    return re.findall(r"^==\d+== (Invalid (?:read|write|free)[^\n]*|Mismatched free[^\n]*)",
                      valgrind_output, re.MULTILINE)


def summary_line(valgrind_output: str) -> str:
    return re.search(r"ERROR SUMMARY: [^\n]*", valgrind_output).group(0)


def once_per_session(tmp_path_factory, name: str, compute):
    """``compute()``'s JSON-serialisable result, computed once per test session also when
    pytest-xdist runs several worker processes (a module-scoped fixture would run once
    per worker that gets one of its tests): the first worker computes it under a lock in
    the session's shared temporary folder, the others wait and read it."""
    import fcntl
    import json

    if not os.environ.get("PYTEST_XDIST_WORKER"):
        return compute()
    shared = tmp_path_factory.getbasetemp().parent
    result = shared / f"{name}.json"
    with (shared / f"{name}.lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not result.exists():
            result.write_text(json.dumps(compute()))
    return json.loads(result.read_text())
