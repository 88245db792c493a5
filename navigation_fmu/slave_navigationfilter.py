"""pythonfmu slave ``NavigationFilter``: maps FMI ports and parameters onto
navigation_fmu.core.NavigationFilter.

Inputs: the sensors' reports as ``<name>_m`` with each channel's time of validity
(``<channel>_time``, the sensors' output names) and the thrust; outputs: the estimate
under the plant's own names (x ... w), so that it drops in between sensors and
controller, its standard deviations ``sd_<name>``, the gyro bias, the unmodelled
forces and the accelerations udot ... wdot (the plant's names), with their standard
deviations. Timing as the controller's: do_step(t, h) predicts to t, fuses what is new and
holds the estimate at t over [t, t + h]; the first step starts the filter from the
measurements then present; after initialisation the outputs are the measurements.
"""

from dataclasses import fields

from fmu_common.slave import PAPER_EXPERIMENT
from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from fmu_common.validate import check_inputs
from navigation_fmu.core import (
    ACCELERATION_NAMES,
    CHANNELS,
    EXTRA_NAMES,
    FORCE_NAMES,
    STATE_NAMES,
)
from navigation_fmu.core import NavigationFilter as FilterCore
from navigation_fmu.core import NavigationParameters as Parameters

UNIT = {"x": "m", "y": "m", "z": "m", "psi": "rad", "u": "m/s", "v": "m/s", "r": "rad/s",
        "w": "m/s", "a_x": "m/s2", "a_y": "m/s2", "a_z": "m/s2"}
QUANTITY = {"x": "world x position", "y": "world y position", "z": "depth, down",
            "psi": "heading, not wrapped", "u": "surge velocity over ground",
            "v": "sway velocity over ground", "r": "yaw rate", "w": "heave velocity",
            "a_x": "specific force, body x", "a_y": "specific force, body y",
            "a_z": "specific force, z"}
MASS = {"m_u": "surge mass [kg]", "m_v": "sway mass [kg]", "m_r": "yaw inertia [kg m2]",
        "m_w": "heave mass [kg]", "W": "net weight, z down [N]"}
DAMPING = {"k_u": "N s/m", "k_uu": "N s2/m2", "k_v": "N s/m", "k_vv": "N s2/m2",
           "k_r": "N m s/rad", "k_rr": "N m s2/rad2", "k_w": "N s/m", "k_ww": "N s2/m2"}
PARAMETERS = {
    **{name: f"nominal {text}" for name, text in MASS.items()},
    **{name: f"nominal damping {name} [{unit}]" for name, unit in DAMPING.items()},
    "position_noise": "position fix noise, 1 sigma: R of x, y [m]",
    "depth_noise": "depth noise, 1 sigma: R of z [m]",
    "heading_noise": "heading noise, 1 sigma: R of psi [rad]",
    "yaw_rate_noise": "gyro noise, 1 sigma per sample: R of r [rad/s]",
    "yaw_rate_bias": "gyro turn-on bias, 1 sigma: initial sigma of b_r [rad/s]",
    "yaw_rate_bias_walk": "gyro bias random walk, rad/s per square root of a second",
    "velocity_noise": "DVL noise, 1 sigma: R of u, v, w [m/s]",
    "acceleration_noise": "accelerometer noise, 1 sigma per sample: R of a_x, a_y, a_z "
                          "[m/s2]",
    "tau_u_max": "surge thrust limit, scales the force process noise [N]",
    "tau_r_max": "yaw moment limit, scales the force process noise [N m]",
    "tau_w_max": "heave thrust limit, scales the force process noise [N]",
    "force_share": "random walk of the unmodelled forces' rates per square root of a "
                   "second, as a share of the thrust limit [1]",
    "force_share0": "initial sigma of the unmodelled forces, share of the limit [1]",
    "thrust_lag": "lag applied to the thrust inputs; 0: they are the delivered thrust [s]",
}
ACCELERATIONS = ("a_x", "a_y", "a_z")
MEASURED = tuple(f"{name}_m" for name in (*STATE_NAMES, *ACCELERATIONS))
TIMES = tuple(f"{channel}_time" for channel in CHANNELS)
THRUST = {"tau_u": ("surge thrust", "N"), "tau_r": ("yaw moment", "N m"),
          "tau_w": ("heave thrust", "N")}
EXTRA = {"b_r": "estimated gyro bias [rad/s]", "f_u": "estimated unmodelled surge force [N]",
         "f_v": "estimated unmodelled sway force [N]",
         "f_r": "estimated unmodelled yaw moment [N m]",
         "f_w": "estimated unmodelled heave force [N]"}
ACCELERATION = {"udot": ("surge acceleration", "m/s2"), "vdot": ("sway acceleration", "m/s2"),
                "rdot": ("yaw acceleration", "rad/s2"), "wdot": ("heave acceleration", "m/s2")}
FORCE_UNIT = {"f_u": "N", "f_v": "N", "f_r": "N m", "f_w": "N"}


class NavigationFilter(Fmi2Slave):
    """Extended Kalman filter of the vehicle model, gyro bias and unmodelled forces
    (navigation_fmu.core)."""

    default_experiment = PAPER_EXPERIMENT

    author = "auv-fmi"
    description = ("Navigation filter: EKF fusing position fix, depth, heading, gyro and DVL "
                   "with the vehicle model")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        default = Parameters()
        for f in fields(Parameters):
            if f.name == "enabled":
                self.add_boolean_parameter("enabled", True,
                                           "run the filter (false: pass the measurements on)")
            else:
                self.add_parameter(f.name, getattr(default, f.name), PARAMETERS[f.name])
        for name, state in zip(MEASURED, (*STATE_NAMES, *ACCELERATIONS)):
            self.add_input(name, 0.0, f"measured {QUANTITY[state]} [{UNIT[state]}]")
        for name in TIMES:
            channel = name[:-5].replace("_", "-")
            self.add_input(name, 0.0, f"time of validity of the {channel} report [s]")
        for name, (text, unit) in THRUST.items():
            self.add_input(name, 0.0, f"{text}, commanded or delivered (thrust_lag) [{unit}]")
        for name in STATE_NAMES:
            self.add_output(name, 0.0, f"estimated {QUANTITY[name]} [{UNIT[name]}]")
        for name in STATE_NAMES:
            self.add_output(f"sd_{name}", 0.0,
                            f"standard deviation of the {name} estimate [{UNIT[name]}]")
        for name in EXTRA_NAMES:
            self.add_output(name, 0.0, EXTRA[name])
        for name in ACCELERATION_NAMES:
            text, unit = ACCELERATION[name]
            self.add_output(name, 0.0, f"estimated {text}, eqs (3)-(4) at the estimate "
                            f"[{unit}]")
        for name in ACCELERATION_NAMES:
            self.add_output(f"sd_{name}", 0.0,
                            f"standard deviation of the {name} estimate [{ACCELERATION[name][1]}]")
        for name in FORCE_NAMES:
            self.add_output(f"sd_{name}", 0.0, f"standard deviation of the {name} estimate "
                            f"[{FORCE_UNIT[name]}]")
        self.core: FilterCore | None = None
        self._start_time = 0.0

    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        self._start_time = start_time

    def _measured(self, t: float) -> dict[str, float]:
        values = [getattr(self, name) for name in MEASURED + TIMES]
        check_inputs(MEASURED + TIMES, values, t)
        measured = dict(zip((*STATE_NAMES, *ACCELERATIONS), values[:11]))
        measured |= {name: getattr(self, name) for name in TIMES}
        return measured

    def initialize(self) -> None:
        self.core = FilterCore(self.values_of(Parameters))
        self._publish(self.core.preview(self._measured(self._start_time)))

    def save_core(self) -> dict:
        return {"start_time": self._start_time,
                "core": None if self.core is None else self.core.save()}

    def restore_core(self, state: dict) -> None:
        self._start_time = state["start_time"]
        self.core = FilterCore(self.values_of(Parameters))
        if state["core"] is not None:
            self.core.restore(state["core"])

    def step(self, t: float, h: float) -> None:
        measured = self._measured(t)
        command = [self.tau_u, self.tau_r, self.tau_w]
        check_inputs(THRUST, command, t)
        self._publish(self.core.step(t, measured, command))

    def _publish(self, outputs: dict) -> None:
        for name, value in outputs.items():
            setattr(self, name, value)
