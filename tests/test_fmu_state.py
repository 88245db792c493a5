"""FMU state: save at 40 s (approach done, tracking begun), run to 60 s, restore, run
again: bit-identical, also through serialisation. Covers every hidden state (integrator,
filters, covariance)."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest
from numpy.lib.recfunctions import structured_to_unstructured

from master.recorder import Recorder
from master.simulation import Simulation, default_record, load_slaves, make_settings
from master.ssp import read_system
from master.validation import check_system

SAVE, STOP, STEPS = 40.0, 60.0, 100  # s, s, steps per second


#: the pythonfmu FMUs (FMI 2.0), their FMI 3.0 editions (pythonfmu3), the C FMUs
SYSTEMS = ["paper.ssd", "paper_fmi3_python.ssd", "paper_native.ssd"]


def serialize(fmu, state) -> bytes:
    """fmpy's FMI 2.0 or FMI 3.0 call."""
    return (fmu.serializeFMUState if hasattr(fmu, "serializeFMUState")
            else fmu.serializeFMUstate)(state)


def deserialize(fmu, data: bytes):
    if hasattr(fmu, "deserializeFMUState"):
        from fmpy.fmi3 import fmi3FMUState

        state = fmi3FMUState()
        fmu.deserializeFMUState(data, state)
        return state
    return fmu.deSerializeFMUstate(data)


@pytest.fixture(params=SYSTEMS)
def paper_simulation(paper_ssd, request):
    """The paper system, with the pythonfmu FMUs, their FMI 3.0 editions and the C ones."""
    with tempfile.TemporaryDirectory() as folder:
        system = read_system(paper_ssd.with_name(request.param), Path(folder))
        checked = check_system(system)
        settings = make_settings(system, None, STOP, None, "gauss-seidel", None)
        endpoints = default_record(checked)
        simulation = Simulation(checked, settings, ["controller", "reference", "plant"],
                                endpoints, load_slaves(checked, Path(folder)))
        try:
            yield simulation, len(endpoints)
        finally:
            simulation.close()


def run_to_stop(simulation, columns) -> np.ndarray:
    recorder = Recorder([str(i) for i in range(columns)], int((STOP - SAVE) * STEPS) + 1)
    simulation.advance(recorder, int(SAVE * STEPS), int(STOP * STEPS))
    return structured_to_unstructured(recorder.results().table)  # every column is Real


@pytest.mark.parametrize("system", SYSTEMS)
def test_every_fmu_advertises_state_handling(paper_ssd, system):
    with tempfile.TemporaryDirectory() as folder:
        checked = check_system(read_system(paper_ssd.with_name(system), Path(folder)))
    for description in checked.descriptions.values():
        assert description.coSimulation.canGetAndSetFMUstate
        assert description.coSimulation.canSerializeFMUstate


def test_restored_state_replays_bit_for_bit(paper_simulation):
    simulation, columns = paper_simulation
    simulation.initialize(Recorder([str(i) for i in range(columns)], 1))
    simulation.advance(None, 0, int(SAVE * STEPS))
    saved = simulation.save_states()
    serialized = {name: serialize(simulation.slaves[name].fmu, state)
                  for name, state in saved.items()}
    first = run_to_stop(simulation, columns)
    simulation.restore_states(saved, SAVE)
    second = run_to_stop(simulation, columns)
    assert np.array_equal(first, second)  # bit-identical, every output at every step
    deserialized = {name: deserialize(simulation.slaves[name].fmu, data)
                    for name, data in serialized.items()}
    simulation.restore_states(deserialized, SAVE)
    third = run_to_stop(simulation, columns)
    assert np.array_equal(first, third)
    assert first[-1, 0] == STOP and np.ptp(first[:, 1:], axis=0).max() > 0.0
