"""pythonfmu slave ``HelixReference``: publishes reference_fmu.core.Helix at the end of
every step (and at the start time after initialisation)."""

from fmu_common.slave import PAPER_EXPERIMENT
from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from reference_fmu.core import OUTPUT_NAMES, Helix

PARAMETERS = {
    "radius": "helix radius R [m]",
    "omega": "angular rate of the reference around the helix axis [rad/s]",
    "x_center": "x of the helix axis [m]",
    "y_center": "y of the helix axis [m]",
    "z_start": "z_d at t = 0 [m]",
    "z_rate": "climb rate dz_d/dt [m/s]",
}
ORDER = {"": ("", "m"), "d": ("first derivative of ", "m/s"),
         "dd": ("second derivative of ", "m/s2"), "ddd": ("third derivative of ", "m/s3")}


class HelixReference(Fmi2Slave):
    """Reference trajectory X_d(t) of the paper's Section IV, with derivatives up to third."""

    default_experiment = PAPER_EXPERIMENT

    author = "auv-fmi"
    description = "Helical reference trajectory and its first three derivatives"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        default = Helix()
        for name, text in PARAMETERS.items():
            self.add_parameter(name, getattr(default, name), text)
        for name, value in zip(OUTPUT_NAMES, default.evaluate(0.0)):
            text, unit = ORDER[name[:-3]]
            self.add_output(name, value, f"{text}reference {name[-3]} [{unit}]")
        self.helix = default
        self._start_time = 0.0

    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        self._start_time = start_time

    def initialize(self) -> None:
        self.helix = self.values_of(Helix)
        self._publish(self._start_time)

    def save_core(self) -> dict:
        return {"start_time": self._start_time}

    def restore_core(self, state: dict) -> None:
        self._start_time = state["start_time"]
        self.helix = self.values_of(Helix)

    def step(self, t: float, h: float) -> None:
        self._publish(t + h)

    def _publish(self, t: float) -> None:
        for name, value in zip(OUTPUT_NAMES, self.helix.evaluate(t)):
            setattr(self, name, value)
