"""The adaptive robust controller (ARC) with backstepping of the paper's Section III,
with the corrections of ERRATA.md. FMI-free: usable in-process.

Sampling convention: the controller is a discrete-time system. ``step(t, h, state, ref)``
takes the measurements and the reference sampled at the same instant t, first updates the
regression filters and the estimates with the data of the interval that ended at t (the
thrust applied over it was the one held since the previous sample), then computes the
thrust for t, which the caller holds over [t, t + h] (zero-order hold).

The loop it runs in: at its first sample the controller sets its loop bandwidths, command
filters and course law for its sample period (that step), the thrusters' lag, the
measurements' delay and their noise (controller_fmu.bandwidth), and from then on gives the
guidance conditioned copies of noisy measurements (controller_fmu.conditioning). For the
paper's loop (0.01 s, exact measurements, instant thrust) both change nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controller_fmu import bandwidth
from controller_fmu.adaptation import RLSEstimator, regression
from controller_fmu.conditioning import Conditioning
from controller_fmu.crab import (
    alos_rate,
    course_lookahead,
    crab_angle,
    sideslip_filter_bandwidth,
    sideslip_weight,
    sway_force,
)
from controller_fmu.filters import CommandFilter, RegressionFilter
from controller_fmu.guidance import (
    blend_angles,
    clamp,
    path_course,
    safe_inverse,
    sideslip,
    sideslip_rate,
    soft_switch,
    wrap,
)
from controller_fmu.parameters import THETA_NAMES, ARCParameters, derive
from fmu_common.validate import InputError

STATE_INPUTS = ("x", "y", "z", "psi", "u", "v", "r", "w")
REFERENCE_INPUTS = ("x_d", "y_d", "z_d", "dx_d", "dy_d", "dz_d", "ddx_d", "ddy_d", "ddz_d",
                    "dddx_d", "dddy_d", "dddz_d")
#: optional inputs, used only where ``acceleration_inputs`` / ``force_inputs`` say they are
#: connected: a navigation filter's estimates of the accelerations (the plant's output
#: names) and of the unmodelled forces (the filter's names)
ACCELERATION_INPUTS = ("udot", "vdot", "rdot", "wdot")
FORCE_INPUTS = ("f_u", "f_v", "f_r", "f_w")
ESTIMATE_INPUTS = ACCELERATION_INPUTS + FORCE_INPUTS
#: units of the controller's inputs, for their descriptions (and so modelDescription.xml)
INPUT_UNITS = {"x": "m", "y": "m", "z": "m", "psi": "rad", "u": "m/s", "v": "m/s",
               "r": "rad/s", "w": "m/s"}
INPUT_UNITS |= {name: {"": "m", "d": "m/s", "dd": "m/s2", "ddd": "m/s3"}[name[:-3]]
                for name in REFERENCE_INPUTS}
INPUT_UNITS |= {"udot": "m/s2", "vdot": "m/s2", "rdot": "rad/s2", "wdot": "m/s2", "f_u": "N",
                "f_v": "N", "f_r": "N m", "f_w": "N"}
ESTIMATE_OUTPUTS = tuple(f"{name}_hat" for name in THETA_NAMES)
OUTPUTS = ("tau_u", "tau_r", "tau_w", *ESTIMATE_OUTPUTS, "stage", "rho_e", "gamma_e", "z_e",
           "e_u", "e_r", "e_w")


@dataclass(frozen=True)
class Objectives:
    """Errors and bounded virtual controls at one sample."""

    stage: float  # soft-switch weight sigma: 1 approaching, 0 tracking
    rho_e: float
    gamma_e: float
    z_e: float
    x_eb: float
    alpha_u: float
    alpha_r: float
    alpha_w: float
    beta: float
    e_c: float  # cross-track error, for the ALOS integral


class ARCController:
    """ARC + backstepping trajectory-tracking controller for the 4-DOF AUV."""

    def __init__(self, params: ARCParameters | None = None):
        #: the derived parameters; :attr:`p` are those in use, for the loop the controller
        #: runs in, from its first sample on (controller_fmu.bandwidth)
        self.base = self.p = p = derive(params or ARCParameters())
        self.loop: bandwidth.LoopDesign | None = None
        self.conditioning: Conditioning | None = None
        self.rls = RLSEstimator(p.vector("_hat0"), p.vector("_min"), p.vector("_max"),
                                p.vector("Gamma0"), p.mu, p.kappa, p.lambda_M)
        self.span = tuple(hi - lo for lo, hi in zip(p.vector("_min"), p.vector("_max")))
        self.filters = tuple(CommandFilter(p.filter_omega, p.filter_zeta) for _ in range(3))
        self.regression_filter = RegressionFilter(p.tau_f, n_linear=13, n_held=3)
        self.time: float | None = None  # time of the previous sample
        self.beta = 0.0  # sideslip at the previous sample
        # crab angle (controller_fmu.crab): w of the steered angle; at the previous
        # sample the feed-forward, the low-passed sideslip deviation, the ALOS integral
        # and its rate
        self.weight = 1.0  # recomputed at every sample from the estimated masses
        self.beta_ff = 0.0
        self.beta_i = 0.0
        self.beta_lp = 0.0
        self.beta_i_rate = 0.0
        self.f_v_lp = 0.0  # the low-passed sway force (acceleration inputs)
        self.signals: np.ndarray | None = None  # regression signals at the previous sample
        self.applied = (0.0, 0.0, 0.0)  # thrust held since the previous sample
        self.outputs = dict.fromkeys(OUTPUTS, 0.0)
        self.outputs |= dict(zip(ESTIMATE_OUTPUTS, self.rls.theta.tolist()))
        self.outputs["stage"] = 1.0

    # ------------------------------------------------------------------ state
    def save(self) -> dict:
        """The complete dynamic state, JSON-able (lists and floats), no aliasing."""
        f = self.regression_filter
        return {
            "theta": self.rls.theta.tolist(), "Gamma": self.rls.Gamma.tolist(),
            "frozen": self.rls.frozen,
            "command_filters": [cf.state() for cf in self.filters],
            "regression_linear": None if f.linear is None else f.linear.tolist(),
            "regression_held": None if f.held is None else f.held.tolist(),
            "period": None if self.loop is None else self.loop.period,
            "conditioning": None if self.conditioning is None else self.conditioning.save(),
            "time": self.time, "beta": self.beta,
            "crab": [self.weight, self.beta_ff, self.beta_lp, self.beta_i, self.beta_i_rate,
                     self.f_v_lp],
            "signals": None if self.signals is None else self.signals.tolist(),
            "applied": list(self.applied), "outputs": dict(self.outputs),
        }

    def restore(self, state: dict) -> None:
        """Restore what :meth:`save` returned (the parameters must be the same)."""
        if state["period"] is not None:
            self._configure(state["period"])
            self.conditioning.restore(state["conditioning"])
        self.rls.theta = np.array(state["theta"], float)
        self.rls.Gamma = np.array(state["Gamma"], float)
        self.rls.frozen = state["frozen"]
        for cf, saved in zip(self.filters, state["command_filters"]):
            cf.set_state(saved)
        f = self.regression_filter
        f.linear = None if state["regression_linear"] is None else np.array(
            state["regression_linear"], float)
        f.held = None if state["regression_held"] is None else np.array(
            state["regression_held"], float)
        self.time, self.beta = state["time"], state["beta"]
        (self.weight, self.beta_ff, self.beta_lp, self.beta_i, self.beta_i_rate,
         self.f_v_lp) = state["crab"]
        self.signals = None if state["signals"] is None else np.array(state["signals"], float)
        self.applied = tuple(state["applied"])
        self.outputs = dict(state["outputs"])

    def _configure(self, period: float) -> None:
        """The loop settings for the design period (controller_fmu.bandwidth): scaled
        gains, command filters, course authority, the heading law under velocity noise,
        and the conditioning of the guidance's inputs."""
        self.loop = loop = bandwidth.design(self.base, period)
        self.p = bandwidth.scaled(self.base, loop)
        for f in self.filters:
            f.omega = loop.filter_omega
            f._phi.clear()
        self.conditioning = Conditioning(self.p, period)

    # ------------------------------------------------------------------ objectives
    def objectives(self, state, ref, betadot: float, crab: tuple[float, float] = (0.0, 0.0),
                   weight: float = 1.0, trim: tuple[float, float] | None = None
                   ) -> Objectives:
        """Errors (5)-(9) and virtual controls (13)-(15), (19)-(20), blended.

        The steered angle is psi + w beta + (1 - w) beta_hat, with ``crab`` = (beta_hat,
        its rate) and ``weight`` = w: w = 1 is the paper's course psi + beta (6), (9);
        w < 1 steers the heading with the crab angle compensated (controller_fmu.crab).
        With the acceleration inputs (``trim`` = the ALOS integral and its rate, given
        apart from beta_hat) the sideslip rate is fed forward at ``sideslip_rate_share``,
        the integral trims the steered angle at any w, and the look-ahead follows
        controller_fmu.crab.course_lookahead."""
        p = self.p
        lookahead = p.lookahead if trim is None else self.lookahead()
        x, y, z, psi, u, v, r, _ = state
        x_d, y_d, z_d, dx_d, dy_d, dz_d, ddx_d, ddy_d = ref[:8]
        c, s = math.cos(psi), math.sin(psi)
        x_ew, y_ew = x - x_d, y - y_d
        x_eb, y_eb = x_ew * c + y_ew * s, -x_ew * s + y_ew * c  # body-frame errors
        distance2 = x_ew * x_ew + y_ew * y_ew
        distance = math.sqrt(distance2)
        beta = sideslip(u, v, p.speed_scale)
        course = psi + beta  # psi + atan2(v, u) of (6), (9)
        xdot_ew = u * c - v * s - dx_d  # eq (1)
        ydot_ew = u * s + v * c - dy_d

        # approaching stage: (5), (6), (13), (14); LOS angle lambda = atan2(-y_ew, -x_ew)
        rho_a = -distance
        los = math.atan2(-y_ew, -x_ew) if distance > 0.0 else course
        los_rate = (x_ew * ydot_ew - y_ew * xdot_ew) / max(distance2, p.los_distance_min**2)
        alpha_u_a = safe_inverse(x_eb, p.x_eb_scale) * (
            -v * y_eb + x_ew * dx_d + y_ew * dy_d - p.k_rho * distance2)

        # tracking stage: (8), (9), (19), (20), plus the cross-track term of ERRATA.md
        path, path_rate = path_course(dx_d, dy_d, ddx_d, ddy_d, p.speed_scale)
        course_t, course_t_rate = path, path_rate
        cp, sp = math.cos(path), math.sin(path)
        e_c = -sp * x_ew + cp * y_ew
        if p.cross_track:  # chi_T = chi_path - atan(e_c / Delta)
            e_c_rate = -path_rate * (cp * x_ew + sp * y_ew) - sp * xdot_ew + cp * ydot_ew
            ratio = e_c / lookahead
            course_t = path - math.atan(ratio)
            course_t_rate = path_rate - e_c_rate / lookahead / (1.0 + ratio * ratio)
        alpha_u_t = -r * y_eb + dx_d * c + dy_d * s - p.k_rho * x_eb

        # soft switch: blend the objectives (angles as unit vectors)
        sigma = soft_switch(distance, p.switch_distance)
        course_d = blend_angles(sigma, los, course_t)
        course_d_rate = sigma * los_rate + (1.0 - sigma) * course_t_rate
        beta_hat, beta_hat_rate = crab
        if trim is None:
            gamma_e = wrap(psi + weight * beta + (1.0 - weight) * beta_hat - course_d)
            alpha_r = -weight * betadot - (1.0 - weight) * beta_hat_rate + course_d_rate \
                - p.k_gamma * gamma_e
        else:  # the real-loop form (docs/controller.md, "The controller behind a filter")
            gamma_e = wrap(psi + weight * beta + (1.0 - weight) * beta_hat + trim[0]
                           - course_d)
            alpha_r = -weight * p.sideslip_rate_share * betadot \
                - (1.0 - weight) * beta_hat_rate - trim[1] + course_d_rate \
                - p.k_gamma * gamma_e
        z_e = z - z_d  # (7)
        return Objectives(
            stage=sigma,
            rho_e=sigma * rho_a + (1.0 - sigma) * x_eb,
            gamma_e=gamma_e,
            z_e=z_e,
            x_eb=x_eb,
            alpha_u=clamp(sigma * alpha_u_a + (1.0 - sigma) * alpha_u_t, p.alpha_u_min,
                          self.approach_speed_limit(v, sigma)),
            alpha_r=clamp(alpha_r, -p.alpha_r_max, p.alpha_r_max),
            alpha_w=clamp(dz_d - p.k_z * z_e, -p.alpha_w_max, p.alpha_w_max),  # (15)
            beta=beta,
            e_c=e_c,
        )

    def lookahead(self) -> float:
        """The look-ahead Delta in use with the acceleration inputs: ``lookahead`` scaled
        with the estimated masses (controller_fmu.crab.course_lookahead)."""
        th = self.rls.theta
        return course_lookahead(self.p.lookahead, th[0], th[1])

    def approach_speed_limit(self, v: float, sigma: float) -> float:
        """The upper bound of alpha_u: alpha_u_max, and in the approach stage (weight
        sigma) the speed at which the Munk moment |m_u - m_v| u |v| of the estimated masses
        and the sway v takes ``munk_share`` of tau_r_max, so that the yaw moment keeps
        authority while the vehicle turns onto the reference (docs/controller.md, "A
        bounded approach")."""
        p, th = self.p, self.rls.theta
        moment = p.munk_share * p.tau_r_max
        arm = abs(th[0] - th[1]) * abs(v)
        if moment <= 0.0 or sigma <= 0.0 or arm * p.alpha_u_max <= moment:
            return p.alpha_u_max
        return sigma * (moment / arm) + (1.0 - sigma) * p.alpha_u_max

    def _sway_force(self, state, estimates) -> float:
        """The disturbances' sway force f_v for the crab angle: the navigation filter's
        (``force_inputs``); else the sway equation (3) at the acceleration inputs,
        m_v vdot + m_u u r + d_v v with the estimated masses (``acceleration_inputs``);
        else a disturbance observer of the filtered regression signals of (24)-(27), which
        differentiates v (H_f s v) and so is left out under the heading law."""
        p, th = self.p, self.rls.theta
        if p.force_inputs:
            return estimates[5]
        v = state[5]
        if p.acceleration_inputs:
            return th[1] * estimates[1] + th[0] * state[4] * state[6] \
                + (p.k_v + p.k_vv * abs(v)) * v
        if self.loop.heading_law:
            return 0.0
        lin_f = self.regression_filter.linear
        return sway_force(th[0], th[1], v, lin_f[1], lin_f[5], lin_f[10], p.tau_f)

    def _crab(self, state, ref, estimates, beta: float, dt: float, first: bool
              ) -> tuple[float, float]:
        """beta_hat and its rate (controller_fmu.crab): the steady crab angle of the sway
        equation (3) along the reference for the disturbances' sway force
        (:meth:`_sway_force`), plus the low-passed deviation of the measured sideslip
        ``beta`` from it, plus the ALOS integral."""
        if not self.p.crab_compensation:
            return 0.0, 0.0
        p, th = self.p, self.rls.theta
        _, turn_rate = path_course(ref[3], ref[4], ref[6], ref[7], p.speed_scale)
        f_v = self._sway_force(state, estimates)
        if p.acceleration_inputs:  # low-passed: the estimate's noise would steer the bow
            if first:
                self.f_v_lp = f_v
            elif dt > 0.0:
                self.f_v_lp += (1.0 - math.exp(-p.force_filter * dt)) * (f_v - self.f_v_lp)
            f_v = self.f_v_lp
        beta_ff = crab_angle(math.hypot(ref[3], ref[4]), turn_rate, th[0], f_v, p.k_v,
                             p.k_vv, p.crab_max)
        rate = 0.0 if first or dt <= 0.0 else (beta_ff - self.beta_ff) / dt
        if p.acceleration_inputs:  # its difference quotient is not fed forward
            rate = 0.0
        self.beta_ff = beta_ff
        # the measured sideslip's deviation from it, low-passed below the course zero
        omega = sideslip_filter_bandwidth(th[0], th[1], p.k_v, p.crab_filter_share,
                                          self.loop.crab_filter_max, self.weight,
                                          p.crab_zero_damping)
        deviation = beta - beta_ff
        if not first:
            self.beta_lp += (1.0 - math.exp(-omega * dt)) * (deviation - self.beta_lp)
        beta_ff += self.beta_lp
        rate += omega * (deviation - self.beta_lp)
        if not first:
            self.beta_i = clamp(self.beta_i + dt * self.beta_i_rate, -p.crab_max, p.crab_max)
        if p.acceleration_inputs:  # the ALOS integral trims the steered angle at any w
            return beta_ff, rate
        return beta_ff + self.beta_i, rate + self.beta_i_rate

    # ------------------------------------------------------------------ adaptation
    def _signals(self, state, damping) -> np.ndarray:
        """The continuous signals that the regression (24)-(27) filters."""
        _, _, _, psi, u, v, r, w = state
        d_u, d_v, d_r, d_w = damping
        return np.array((u, v, r, w, v * r, u * r, u * v, math.cos(psi), math.sin(psi),
                         d_u * u, d_v * v, d_r * r, d_w * w))

    def _adapt(self, signals: np.ndarray, dt: float) -> None:
        held = np.array(self.applied)
        if self.signals is None:
            self.regression_filter.initialize(signals, held)
            return
        f = self.regression_filter
        f.update(self.signals, signals, held, dt)
        if self.p.adaptation:
            phi, v_f = regression(f.linear, signals, f.held, self.p.tau_f)
            self.rls.update(phi, v_f, dt)

    # ------------------------------------------------------------------ control law
    def _robust_slope(self, bound: float, eps: float, cap: float, mass_min: float,
                      h: float) -> float:
        """Slope of tau_is2 = -slope e_i, (43): h_i^2 / (4 eps_i), limited by the sampling
        limit cap * m_min / h (beyond about m / h the sampled loop is unstable)."""
        if not self.p.robust:
            return 0.0
        return min(bound * bound / (4.0 * eps), cap * mass_min / h)

    def step(self, t: float, h: float, state, ref, estimates=None) -> dict[str, float]:
        """Process the sample at time t; return the outputs, thrust held over [t, t + h].
        ``estimates``: the optional inputs ESTIMATE_INPUTS (udot ... wdot, f_u ... f_w),
        used where ``acceleration_inputs`` / ``force_inputs`` say so (None: none given)."""
        p = self.p
        if self.time is not None and not t > self.time:
            raise InputError(f"the sample at t = {t:.6g} s is not after the previous one at "
                             f"t = {self.time:.6g} s")
        if self.loop is None:
            self._configure(h)
            p = self.p
        loop = self.loop
        dt = t - self.time if self.time is not None else 0.0
        _, _, _, psi, u, v, r, w = state
        damping = p.damping(u, v, r, w)
        signals = self._signals(state, damping)
        self._adapt(signals, dt)
        if estimates is None:
            estimates = (0.0,) * len(ESTIMATE_INPUTS)
        accelerations = ((estimates[0], estimates[1], estimates[3])
                         if p.acceleration_inputs else None)
        guide = self.conditioning.update(state, dt, accelerations)  # the guidance's inputs

        first = self.time is None
        beta_now = sideslip(guide[4], guide[5], p.speed_scale)
        if p.acceleration_inputs:  # the rate of the sideslip from the accelerations
            betadot = sideslip_rate(guide[4], guide[5], estimates[0], estimates[1],
                                    p.speed_scale)
        else:  # its difference quotient
            betadot = 0.0 if first or dt <= 0.0 else wrap(beta_now - self.beta) / dt
        accelerations_in = p.acceleration_inputs
        if p.crab_compensation:  # w from the current mass estimates; with the acceleration
            # inputs the paper's authority, the loop's being on the sideslip rate's share
            authority = p.course_authority if accelerations_in else loop.course_authority
            self.weight = 0.0 if loop.heading_law else sideslip_weight(
                self.rls.theta[0], self.rls.theta[1], authority)
        crab = self._crab(guide, ref, estimates, beta_now, dt, first)
        trim = (self.beta_i, self.beta_i_rate) if accelerations_in else None
        obj = self.objectives(guide, ref, betadot, crab, self.weight, trim)
        if p.crab_compensation:  # ALOS: integrate in the tracking stage only
            lookahead = self.lookahead() if accelerations_in else p.lookahead
            self.beta_i_rate = (1.0 - obj.stage) * alos_rate(obj.e_c, lookahead, p.alos_gain)
        alpha_r_in = obj.alpha_r
        if accelerations_in:  # the command filter differentiates alpha_r without the part
            # of the sideslip rate that the yaw rate drives: its yaw acceleration, fed back
            # through the filter's lag, would undamp the yaw loop
            th = self.rls.theta
            u_g, v_g, r_g = guide[4], guide[5], guide[6]
            alpha_r_in = obj.alpha_r + self.weight * p.sideslip_rate_share * sideslip_rate(
                u_g, v_g, th[1] * v_g * r_g / th[0], -th[0] * u_g * r_g / th[1],
                p.speed_scale)
        alphas = (obj.alpha_u, alpha_r_in, obj.alpha_w)
        rates = [f.update(a, dt)[1] for f, a in zip(self.filters, alphas)]
        ad_u, ad_r, ad_w = rates
        e_u, e_r, e_w = u - obj.alpha_u, r - obj.alpha_r, w - obj.alpha_w  # (10)-(12)

        th = self.rls.theta
        m_u, m_v, m_r, m_w, W, s_u, s_v, s_r, s_w = th.tolist()
        span = self.span
        lo = self.rls.low
        c, s = math.cos(psi), math.sin(psi)
        d_u, _, d_r, d_w = damping
        # Psi_i^T theta_hat, (36)-(38)
        psi_u = -ad_u * m_u + v * r * m_v + c * s_u + s * s_v
        psi_r = u * v * (m_u - m_v) - ad_r * m_r + s_r
        psi_w = -ad_w * m_w + W + s_w
        # bounds h_i >= |Psi_i^T theta_tilde| + |Delta_i|, (43), element-wise
        h_u = abs(ad_u) * span[0] + abs(v * r) * span[1] + abs(c) * span[5] \
            + abs(s) * span[6] + p.delta_bound_u
        h_r = abs(u * v) * (span[0] + span[1]) + abs(ad_r) * span[2] + span[7] \
            + p.delta_bound_r
        h_w = abs(ad_w) * span[3] + span[4] + span[8] + p.delta_bound_w
        lam_u, lam_r, lam_w = loop.lam  # the robust slope scales like k_is1
        k_u2 = self._robust_slope(h_u, p.eps_u, p.slope_cap_u, lo[0], h) * lam_u
        k_r2 = self._robust_slope(h_r, p.eps_r, p.slope_cap_r, lo[2], h) * lam_r
        k_w2 = self._robust_slope(h_w, p.eps_w, p.slope_cap_w, lo[3], h) * lam_w
        # (39)-(46): model compensation + linear + robust + backstepping position feedback
        tau_u = -psi_u + d_u * u - (p.k_us1 + k_u2) * e_u - p.k_ub * obj.x_eb
        tau_r = -psi_r + d_r * r - (p.k_rs1 + k_r2) * e_r - p.k_rb * obj.gamma_e
        tau_w = -psi_w + d_w * w - (p.k_ws1 + k_w2) * e_w - p.k_wb * obj.z_e
        if p.force_inputs:  # the filter's forces beyond the adapted constant ones
            tau_u -= estimates[4] - (c * s_u + s * s_v)
            tau_w -= estimates[7] - (W + s_w - p.W)
        tau = (clamp(tau_u, -p.tau_u_max, p.tau_u_max), clamp(tau_r, -p.tau_r_max, p.tau_r_max),
               clamp(tau_w, -p.tau_w_max, p.tau_w_max))

        self.time, self.beta, self.signals, self.applied = t, beta_now, signals, tau
        out = self.outputs
        out["tau_u"], out["tau_r"], out["tau_w"] = tau
        out.update(zip(ESTIMATE_OUTPUTS, th.tolist()))
        out["stage"], out["rho_e"], out["gamma_e"], out["z_e"] = (
            obj.stage, obj.rho_e, obj.gamma_e, obj.z_e)
        out["e_u"], out["e_r"], out["e_w"] = e_u, e_r, e_w
        return out
