"""A navigation filter: an extended Kalman filter that fuses the sensor channels at their
own rates with the vehicle model (the paper's eqs (1)-(4)) driven by the thrust. FMI-free.

State (17): x, y, z, psi, u, v, r, w (the plant's), the yaw-rate gyro's bias b_r, the
unmodelled body-frame forces f_u, f_v, f_r, f_w (the disturbances sigma and Delta of
eq (3), a current's drag, model errors) and their rates f_rate, integrated random walks
(the paper's Delta is a sinusoid, which a plain random walk follows only with a noisy
estimate):

    X' = J(psi) nu (1)-(2);  M nu' = -C(nu) nu - D(nu) nu - g + tau + f   (3)-(4)
    b_r' = w_b;  f' = f_rate;  f_rate' = w_f

with the nominal masses, damping and W of the parameters (the plant's names). The state
is predicted over each step with RK4 and the thrust held; the covariance with
Phi = I + F h + (F h)^2 / 2, F the model's Jacobian, and Q h.

Measurements (sensors_fmu), each fused when its time of validity (``<channel>_time``)
advances, one scalar at a time: position fix (x, y), depth z, heading psi (innovation
wrapped to (-pi, pi]), gyro r + b_r, DVL (u, v, w) over ground, and the accelerometers'
specific force a_x = udot - v r, a_y = vdot + u r, a_z = wdot, predicted by the model
(3)-(4) with the thrust of the last step: a measurement of the unmodelled forces at the
accelerometers' rate, which is what keeps the velocity estimate smooth between DVL
fixes (an aided INS propagates its velocity with the same sensors). A measurement that is
older than the filter's time (latency) is compared with the estimate of its time of
validity, kept in a short history; the correction is applied to the current state with
the current covariance (exact for a state that does not change within the latency, the
usual approximation for small latencies).

Tuning (docs/realism.md, "Navigation filter"): the measurement noise R of a channel is the
square of its noise figure (parameters named as the sensors': ``position_noise`` ...);
the gyro-bias state starts with the sensor's turn-on bias figure and walks with its bias
walk; the forces' rates walk by ``force_share`` of the axis's thrust limit per sqrt(s)
(0.02: 10 N/s per sqrt(s) for 500 N); forces and rates start with ``force_share0`` of it
(1 sigma).
Every figure can be set explicitly.

Thrust: the inputs tau_u, tau_r, tau_w are taken as delivered when ``thrust_lag`` = 0,
else as commanded, and passed through the same first-order lag as the thrusters'
(thruster_fmu.core.lag_step).

Timing, as the controller's: ``step(t, measurements, thrust)`` predicts from the previous
step to t with the thrust held over that interval, fuses what is new, and returns the
estimate at t, held by the caller over [t, t + h]. The first step starts the filter from
the measurements; before it, :meth:`NavigationFilter.preview` passes them on. With
``enabled`` false the outputs are the measurements bit for bit (the accelerations: the
accelerometers' specific force plus the measured velocities' Coriolis terms, rdot 0).

Outputs: the estimate under the plant's names with its standard deviations ``sd_*``, the
gyro bias, the unmodelled forces f_u ... f_w, and the accelerations udot, vdot, rdot, wdot
(the plant's output names) that the model (3)-(4) gives at the estimate with the thrust
delivered at t, each with its standard deviation from the covariance (G P G^T, G the
model's Jacobian rows). They are what a controller needs instead of differentiating the
estimate (docs/realism.md): the accelerometers make them smooth at their 100 Hz.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from fmu_common.validate import ParameterError, nonnegative, positive
from plant_fmu.core import VehicleParameters
from thruster_fmu.core import lag_step

STATE_NAMES = ("x", "y", "z", "psi", "u", "v", "r", "w")
EXTRA_NAMES = ("b_r", "f_u", "f_v", "f_r", "f_w")
#: the estimated accelerations, under the plant's output names (eqs (3)-(4) at the estimate
#: with the thrust at t), and the standard deviations published beside them
ACCELERATION_NAMES = ("udot", "vdot", "rdot", "wdot")
FORCE_NAMES = EXTRA_NAMES[1:]
SD_NAMES = (*STATE_NAMES, *ACCELERATION_NAMES, *FORCE_NAMES)
N = 17
I_PSI, I_R, I_B, I_F, I_G = 3, 6, 8, 9, 13
#: channel -> (its state indices, its measured variables)
CHANNELS = {"position": ((0, 1), ("x", "y")), "depth": ((2,), ("z",)),
            "heading": ((3,), ("psi",)), "yaw_rate": ((6,), ("r",)),
            "velocity": ((4, 5, 7), ("u", "v", "w")),
            "acceleration": ((), ("a_x", "a_y", "a_z"))}
_DEG = math.pi / 180.0


def wrap(angle: float) -> float:
    """An angle wrapped to (-pi, pi]."""
    wrapped = math.fmod(angle + math.pi, 2.0 * math.pi)
    if wrapped <= 0.0:
        wrapped += 2.0 * math.pi
    return wrapped - math.pi


@dataclass(frozen=True)
class NavigationParameters(VehicleParameters):
    """The vehicle's nominal model (the plant's parameters and checks; defaults: the
    default vehicle), the sensors' noise figures (defaults: sensors_fmu's default suite)
    and the process noise."""

    position_noise: float = 0.05  # m
    depth_noise: float = 0.02  # m
    heading_noise: float = 1.0 * _DEG  # rad
    yaw_rate_noise: float = 0.007 * math.sqrt(100.0) * _DEG  # rad/s
    yaw_rate_bias: float = 0.5 * _DEG  # rad/s, initial sigma of b_r
    yaw_rate_bias_walk: float = 10.0 / 3600.0 * _DEG / math.sqrt(100.0)  # rad/s/sqrt(s)
    velocity_noise: float = 0.01  # m/s
    acceleration_noise: float = 120e-6 * 9.80665 * math.sqrt(100.0)  # m/s2
    tau_u_max: float = 500.0  # N: the thrust limits scale the force process noise
    tau_r_max: float = 200.0  # N m
    tau_w_max: float = 500.0  # N
    force_share: float = 0.02  # force-rate random walk per sqrt(s), share of the limit
    force_share0: float = 0.05  # initial sigma of forces and rates, share of the limit
    thrust_lag: float = 0.0  # s; 0: the thrust inputs are the delivered thrust
    enabled: bool = True

    def __post_init__(self) -> None:
        super().__post_init__()
        vehicle = {f.name for f in fields(VehicleParameters)}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name in vehicle:
                continue
            if f.name == "enabled":
                if not isinstance(value, bool):
                    raise ParameterError(f"parameter enabled = {value!r} is not a Boolean")
            elif f.name.endswith("_noise"):
                positive(f.name, value)
            else:
                nonnegative(f.name, value)

    def limits(self) -> tuple[float, float, float, float]:
        """The thrust limit of each force state's axis (u, v: tau_u_max; r; w)."""
        return (self.tau_u_max, self.tau_u_max, self.tau_r_max, self.tau_w_max)


class NavigationFilter:
    """The EKF of :class:`NavigationParameters`."""

    HISTORY = 4.0  # s of past estimates kept for late measurements

    def __init__(self, params: NavigationParameters | None = None):
        self.p = p = params or NavigationParameters()
        self.noise = {"position": p.position_noise, "depth": p.depth_noise,
                      "heading": p.heading_noise, "yaw_rate": p.yaw_rate_noise,
                      "velocity": p.velocity_noise, "acceleration": p.acceleration_noise}
        walk = [p.force_share * limit for limit in p.limits()]
        self.Q = np.diag([0.0] * I_B + [p.yaw_rate_bias_walk**2] + [0.0] * 4
                         + [w * w for w in walk])
        self.P0 = np.diag([p.position_noise**2] * 2 + [p.depth_noise**2, p.heading_noise**2]
                          + [p.velocity_noise**2] * 2 + [p.yaw_rate_noise**2,
                                                         p.velocity_noise**2]
                          + [p.yaw_rate_bias**2]
                          + [(p.force_share0 * limit) ** 2 for limit in p.limits()]
                          + [(p.force_share0 * limit) ** 2 for limit in p.limits()])
        self.X: np.ndarray | None = None
        self.P = self.P0.copy()
        self.time: float | None = None
        self.fused: dict[str, float] = {}  # per channel: the time of validity fused last
        self.history: list[tuple[float, list[float]]] = []
        self.thrust = [0.0, 0.0, 0.0]  # delivered thrust (lag state) at self.time
        self.applied = [0.0, 0.0, 0.0]  # mean thrust over the last step
        self.outputs = dict.fromkeys(STATE_NAMES, 0.0)
        self.outputs |= {f"sd_{n}": 0.0 for n in STATE_NAMES}
        self.outputs |= dict.fromkeys(EXTRA_NAMES, 0.0)
        self.outputs |= dict.fromkeys(ACCELERATION_NAMES, 0.0)
        self.outputs |= {f"sd_{n}": 0.0 for n in (*ACCELERATION_NAMES, *FORCE_NAMES)}

    # ------------------------------------------------------------------ model
    def derivatives(self, X, tau) -> list[float]:
        """f(X, tau): eqs (1)-(4) with the force states; b_r and f constant."""
        p = self.p
        _, _, _, psi, u, v, r, w, _, f_u, f_v, f_r, f_w, g_u, g_v, g_r, g_w = X
        c, s = math.cos(psi), math.sin(psi)
        d_u = p.k_u + p.k_uu * abs(u)
        d_v = p.k_v + p.k_vv * abs(v)
        d_r = p.k_r + p.k_rr * abs(r)
        d_w = p.k_w + p.k_ww * abs(w)
        return [u * c - v * s, u * s + v * c, w, r,
                (p.m_v * v * r - d_u * u + tau[0] + f_u) / p.m_u,
                (-p.m_u * u * r - d_v * v + f_v) / p.m_v,
                ((p.m_u - p.m_v) * u * v - d_r * r + tau[1] + f_r) / p.m_r,
                (-d_w * w + p.W + tau[2] + f_w) / p.m_w,
                0.0, g_u, g_v, g_r, g_w, 0.0, 0.0, 0.0, 0.0]

    def jacobian(self, X) -> np.ndarray:
        """F = df/dX at X."""
        p = self.p
        psi, u, v, r, w = X[3], X[4], X[5], X[6], X[7]
        c, s = math.cos(psi), math.sin(psi)
        F = np.zeros((N, N))
        F[0, 3], F[0, 4], F[0, 5] = -u * s - v * c, c, -s
        F[1, 3], F[1, 4], F[1, 5] = u * c - v * s, s, c
        F[2, 7] = 1.0
        F[3, 6] = 1.0
        F[4, 4] = -(p.k_u + 2.0 * p.k_uu * abs(u)) / p.m_u
        F[4, 5], F[4, 6], F[4, 9] = p.m_v * r / p.m_u, p.m_v * v / p.m_u, 1.0 / p.m_u
        F[5, 4], F[5, 6] = -p.m_u * r / p.m_v, -p.m_u * u / p.m_v
        F[5, 5], F[5, 10] = -(p.k_v + 2.0 * p.k_vv * abs(v)) / p.m_v, 1.0 / p.m_v
        F[6, 4], F[6, 5] = (p.m_u - p.m_v) * v / p.m_r, (p.m_u - p.m_v) * u / p.m_r
        F[6, 6], F[6, 11] = -(p.k_r + 2.0 * p.k_rr * abs(r)) / p.m_r, 1.0 / p.m_r
        F[7, 7], F[7, 12] = -(p.k_w + 2.0 * p.k_ww * abs(w)) / p.m_w, 1.0 / p.m_w
        for i in range(4):
            F[I_F + i, I_G + i] = 1.0
        return F

    def _applied(self, command, dt: float) -> list[float]:
        """The mean thrust over the last interval: the inputs, or lagged (thrust_lag)."""
        lag = self.p.thrust_lag
        if lag == 0.0:
            return list(command)
        means = []
        for i, c in enumerate(command):
            self.thrust[i], mean = lag_step(self.thrust[i], c, lag, 0.0, dt)
            means.append(mean)
        return means

    def predict(self, dt: float, command) -> None:
        """From self.time to self.time + dt with the thrust held over it."""
        tau = self.applied = self._applied(command, dt)
        X = self.X.tolist()
        f = self.derivatives
        k1 = f(X, tau)
        k2 = f([a + 0.5 * dt * b for a, b in zip(X, k1)], tau)
        k3 = f([a + 0.5 * dt * b for a, b in zip(X, k2)], tau)
        k4 = f([a + dt * b for a, b in zip(X, k3)], tau)
        F = self.jacobian(X) * dt
        Phi = np.eye(N) + F + 0.5 * (F @ F)
        self.X = np.array([a + dt / 6.0 * (b + 2.0 * c + 2.0 * d + e)
                           for a, b, c, d, e in zip(X, k1, k2, k3, k4)])
        P = Phi @ self.P @ Phi.T + self.Q * dt
        self.P = 0.5 * (P + P.T)

    # ------------------------------------------------------------------ measurements
    def _past(self, time: float) -> np.ndarray:
        """The estimate at ``time`` (the newest kept at or before it; now if none)."""
        for t, X in reversed(self.history):
            if t <= time + 1e-9:
                return np.array(X)
        return self.X

    def _update(self, row: np.ndarray, innovation: float, variance: float) -> None:
        """One scalar measurement: innovation, its noise variance, H = row."""
        PH = self.P @ row
        gain = PH / (row @ PH + variance)
        self.X = self.X + gain * innovation
        P = self.P - np.outer(gain, PH)
        self.P = 0.5 * (P + P.T)

    def acceleration(self, X) -> list[tuple[float, np.ndarray]]:
        """The specific force (a_x, a_y, a_z) the model (3)-(4) predicts at X with the
        thrust of the last step, each with its row of dh/dX."""
        p, tau = self.p, self.applied
        u, v, r, w = X[4], X[5], X[6], X[7]
        rows = [np.zeros(N) for _ in range(3)]
        d_u, d_v = p.k_u + p.k_uu * abs(u), p.k_v + p.k_vv * abs(v)
        d_w = p.k_w + p.k_ww * abs(w)
        a_x = (p.m_v * v * r - d_u * u + tau[0] + X[9]) / p.m_u - v * r
        rows[0][4] = -(p.k_u + 2.0 * p.k_uu * abs(u)) / p.m_u
        rows[0][5], rows[0][6] = p.m_v * r / p.m_u - r, p.m_v * v / p.m_u - v
        rows[0][9] = 1.0 / p.m_u
        a_y = (-p.m_u * u * r - d_v * v + X[10]) / p.m_v + u * r
        rows[1][4], rows[1][6] = -p.m_u * r / p.m_v + r, -p.m_u * u / p.m_v + u
        rows[1][5] = -(p.k_v + 2.0 * p.k_vv * abs(v)) / p.m_v
        rows[1][10] = 1.0 / p.m_v
        a_z = (-d_w * w + p.W + tau[2] + X[12]) / p.m_w
        rows[2][7] = -(p.k_w + 2.0 * p.k_ww * abs(w)) / p.m_w
        rows[2][12] = 1.0 / p.m_w
        return list(zip((a_x, a_y, a_z), rows))

    def fuse(self, channel: str, valid: float, values) -> None:
        """Channel ``channel``'s measurement ``values``, valid at ``valid``."""
        indices, _ = CHANNELS[channel]
        past = self._past(valid) if valid < self.time - 1e-9 else self.X
        variance = self.noise[channel] ** 2
        if channel == "acceleration":  # linearised once, at the estimate before the update
            for (predicted, row), value in zip(self.acceleration(past), values):
                self._update(row, value - predicted, variance)
            return
        for index, value in zip(indices, values):
            row = np.zeros(N)
            row[index] = 1.0
            predicted = past[index]
            if channel == "yaw_rate":  # the gyro measures r + b_r
                row[I_B] = 1.0
                predicted = predicted + past[I_B]
            innovation = value - predicted
            if channel == "heading":
                innovation = wrap(innovation)
            self._update(row, innovation, variance)

    # ------------------------------------------------------------------ the step
    def preview(self, measured: dict[str, float]) -> dict[str, float]:
        """The outputs before the first step: the measurements as they are."""
        for name in STATE_NAMES:
            self.outputs[name] = measured[name]
        return self.outputs

    def start(self, t: float, measured: dict[str, float]) -> dict[str, float]:
        """Initialise from the first measurements (gyro bias 0, forces 0) at t."""
        self.X = np.array([measured[n] for n in STATE_NAMES] + [0.0] * (N - 8))
        self.P = self.P0.copy()
        self.time = t
        self.fused = {name: measured[f"{name}_time"] for name in CHANNELS}
        self.history = [(t, self.X.tolist())]
        return self._publish(measured)

    def step(self, t: float, measured: dict[str, float], command) -> dict[str, float]:
        """Predict to t, fuse the new measurements, return the estimate at t.
        ``measured``: the sensors' outputs (x ... w and <channel>_time); ``command``:
        (tau_u, tau_r, tau_w) held since the previous step."""
        if self.X is None:
            return self.start(t, measured)
        if not self.p.enabled:
            self.time = t
            return self._publish(measured)
        dt = t - self.time
        if dt > 0.0:
            self.predict(dt, command)
            self.time = t
        for channel, (_, names) in CHANNELS.items():
            valid = measured[f"{channel}_time"]
            if valid > self.fused[channel]:
                self.fuse(channel, valid, [measured[n] for n in names])
                self.fused[channel] = valid
        self.history.append((t, self.X.tolist()))
        while self.history and self.history[0][0] < t - self.HISTORY:
            self.history.pop(0)
        return self._publish(measured)

    def thrust_now(self) -> list[float]:
        """The delivered thrust at the filter's time: the lag's state, or without a lag
        the thrust input held over the step that ended then."""
        return list(self.applied) if self.p.thrust_lag == 0.0 else list(self.thrust)

    def _publish(self, measured: dict[str, float]) -> dict[str, float]:
        out = self.outputs
        if not self.p.enabled:
            for name in STATE_NAMES:
                out[name] = measured[name]
            # the accelerometers' specific force with the measured velocities' Coriolis
            # terms (a_x = udot - v r, a_y = vdot + u r, a_z = wdot); r is not measured
            u, v, r = measured["u"], measured["v"], measured["r"]
            out["udot"] = measured["a_x"] + v * r
            out["vdot"] = measured["a_y"] - u * r
            out["rdot"] = 0.0
            out["wdot"] = measured["a_z"]
            return out
        X, P = self.X, self.P
        for i, name in enumerate(STATE_NAMES):
            out[name] = float(X[i])
            out[f"sd_{name}"] = math.sqrt(max(float(P[i, i]), 0.0))
        for i, name in enumerate(EXTRA_NAMES):
            out[name] = float(X[I_B + i])
        # the accelerations of eqs (3)-(4) at the estimate, and their standard deviations
        # from the covariance (g(X) linearised: G P G^T, G the Jacobian's rows)
        rates = self.derivatives(X.tolist(), self.thrust_now())
        G = self.jacobian(X)[4:8]
        spread = np.einsum("ij,jk,ik->i", G, P, G)
        for i, name in enumerate(ACCELERATION_NAMES):
            out[name] = rates[4 + i]
            out[f"sd_{name}"] = math.sqrt(max(float(spread[i]), 0.0))
        for i, name in enumerate(FORCE_NAMES):
            out[f"sd_{name}"] = math.sqrt(max(float(P[I_F + i, I_F + i]), 0.0))
        return out

    # ------------------------------------------------------------------ state
    def save(self) -> dict:
        return {"X": None if self.X is None else self.X.tolist(), "P": self.P.tolist(),
                "time": self.time, "fused": dict(self.fused),
                "history": [[t, list(X)] for t, X in self.history],
                "thrust": list(self.thrust), "applied": list(self.applied),
                "outputs": dict(self.outputs)}

    def restore(self, state: dict) -> None:
        self.X = None if state["X"] is None else np.array(state["X"], float)
        self.P = np.array(state["P"], float)
        self.time = state["time"]
        self.fused = dict(state["fused"])
        self.history = [(t, list(X)) for t, X in state["history"]]
        self.thrust = list(state["thrust"])
        self.applied = list(state["applied"])
        self.outputs = dict(state["outputs"])
