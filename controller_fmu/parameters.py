"""Parameters of the ARC controller, their defaults and their checks.

The controller takes the vehicle's nominal model (m_u ... W, k_u ... k_ww, the default
vehicle's by default) and thrust limits; every gain, bound, initial estimate and Gamma0
entry left at 0 is derived from them (controller_fmu.design, docs/controller.md).

theta = [m_u, m_v, m_r, m_w, W, sigma_u, sigma_v, sigma_r, sigma_w], eq (26). Each entry
has an initial estimate ``<name>_hat0``, bounds ``<name>_min``/``<name>_max`` for the
projection (32), and an initial covariance ``Gamma0_<name>`` (diagonal).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace

from controller_fmu.design import DERIVED, THETA_NAMES, derived_values, pending
from fmu_common.validate import ParameterError, finite, nonnegative, positive

BOOLEAN_NAMES = ("adaptation", "robust", "cross_track", "crab_compensation",
                 "acceleration_inputs", "force_inputs")
# Parameters that may have any sign, or be zero; every other number must be > 0, or 0 where
# it is derived from the vehicle (controller_fmu.design.DERIVED).
_SIGNED = {f"{name}{suffix}" for name in THETA_NAMES[4:] for suffix in ("_hat0", "_min", "_max")}
_SIGNED |= {"W"}
_ZERO_ALLOWED = {"mu", "kappa", "alpha_u_min", "k_u", "k_uu", "k_v", "k_vv", "k_r", "k_rr",
                 "k_w", "k_ww", "x_eb_scale", "speed_scale", "los_distance_min",
                 "alos_gain", "crab_filter_share", "munk_share", "thrust_lag", "input_delay",
                 "position_noise", "depth_noise", "heading_noise", "yaw_rate_noise",
                 "velocity_noise", "sideslip_rate_share", "current_max", *DERIVED}


def value_check(name: str):
    """The check a number parameter ``name`` gets: finite (any sign), nonnegative (0 is
    derived or allowed) or positive (fmu_common.validate). ARCControllerC makes the same
    (auv_fmi.packaging.c_model writes this classification into its header)."""
    if name in _SIGNED:
        return finite
    return nonnegative if name in _ZERO_ALLOWED else positive


def _theta_fields(cls):
    """Add the 4 x 9 theta parameters to ``cls`` as dataclass fields, all 0: derived from
    the vehicle (sigma_*_hat0: 0 is also their derived value)."""
    for name in THETA_NAMES:
        for field_name in (f"{name}_hat0", f"{name}_min", f"{name}_max", f"Gamma0_{name}"):
            cls.__annotations__[field_name] = float
            setattr(cls, field_name, 0.0)
    return cls


@dataclass(frozen=True)
@_theta_fields
class ARCParameters:
    """Every gain and setting of the controller. Units: SI, angles in rad."""

    # -- position-loop gains, eqs (13)-(20) --
    k_rho: float = 1.5  # 1/s
    k_gamma: float = 2.0  # 1/s
    k_z: float = 5.0  # 1/s
    # -- speed loops (39)-(46): linear feedback k_is1, backstepping k_ib --
    # 0: derived from the vehicle (controller_fmu.design): 632, 571, 508, 1265, 286, 20340
    # for the default vehicle
    k_us1: float = 0.0  # N s/m
    k_rs1: float = 0.0  # N m s/rad
    k_ws1: float = 0.0  # N s/m
    k_ub: float = 0.0  # N/m
    k_rb: float = 0.0  # N m/rad
    k_wb: float = 0.0  # N/m
    # -- robust term (42)-(43); 0: derived (12.6, 1429, 1.02; 10 N, 0.5 N m, 5 N) --
    eps_u: float = 0.0  # W (N m/s)
    eps_r: float = 0.0
    eps_w: float = 0.0
    delta_bound_u: float = 0.0  # N, bound on |Delta_u| in h_u
    delta_bound_r: float = 0.0  # N m
    delta_bound_w: float = 0.0  # N
    slope_cap_u: float = 0.5  # robust slope <= cap * m_min / h (sampling limit)
    slope_cap_r: float = 0.5
    slope_cap_w: float = 1.0
    # -- objectives and their regularisations --
    switch_distance: float = 2.0  # m, d0 in sigma = tanh((d / d0)^2)
    lookahead: float = 1.0  # m, Delta of the cross-track term
    speed_scale: float = 0.05  # m/s, sideslip regularisation at rest
    x_eb_scale: float = 0.5  # m, 1/x_eb -> x_eb / (x_eb^2 + x_eb_scale^2) in (13)
    los_distance_min: float = 0.05  # m, floor of the distance in the LOS rate (14)
    alpha_u_min: float = 0.0  # m/s: never track backwards
    alpha_u_max: float = 1.5  # m/s
    alpha_r_max: float = 1.5  # rad/s
    alpha_w_max: float = 1.0  # m/s
    # -- command filter for alphadot --
    filter_omega: float = 60.0  # rad/s
    filter_zeta: float = 1.0
    # -- adaptation (24)-(32) --
    tau_f: float = 0.2  # s, H_f(s) = 1 / (tau_f s + 1)
    mu: float = 0.0  # forgetting factor
    kappa: float = 0.1  # normalisation
    lambda_M: float = 1000.0  # covariance frozen above this eigenvalue
    # -- course strategy (controller_fmu.crab) --
    course_authority: float = 0.15  # kappa: least direct gain of r on the steered angle
    alos_gain: float = 0.02  # 1/(m s), gamma of the ALOS crab-angle integral
    crab_max: float = 1.0  # rad, bound of the crab angle and of its ALOS integral
    crab_filter_share: float = 0.3  # sideslip low-pass bandwidth / course zero z
    crab_filter_max: float = 0.5  # rad/s, its bandwidth where there is no zero
    crab_zero_damping: float = 0.5  # least damping of the zeros of r -> steered angle
    # -- approach stage: the Munk moment (m_u - m_v) u v at most this share of tau_r_max
    munk_share: float = 0.5  # 0: no bound
    # -- the loop it runs in (controller_fmu.bandwidth); the defaults are the paper's --
    thrust_lag: float = 0.0  # s, time constant of the thrusters' first-order lag
    input_delay: float = 0.0  # s, delay of the measurements (latency; a period in Jacobi)
    phase_budget: float = 0.349  # rad (20 deg), phase sampling, delay and lag may take
    # noise (1 sigma) of the measurements it receives, as the sensors' names; 0: exact
    position_noise: float = 0.0  # m
    depth_noise: float = 0.0  # m
    heading_noise: float = 0.0  # rad
    yaw_rate_noise: float = 0.0  # rad/s
    velocity_noise: float = 0.0  # m/s
    # estimates it receives besides the state (a navigation filter's): false, ignored
    acceleration_inputs: bool = False  # udot, vdot, rdot, wdot
    force_inputs: bool = False  # f_u, f_v, f_r, f_w
    # with the acceleration inputs (docs/controller.md, "The controller behind a filter"):
    sideslip_rate_share: float = 0.5  # share of the sideslip rate fed forward in alpha_r
    force_filter: float = 0.5  # rad/s, low-pass of the sway force for the crab angle
    # -- the vehicle's nominal model (same names as the plant) --
    m_u: float = 215.0  # kg
    m_v: float = 265.0  # kg
    m_r: float = 80.0  # kg m2
    m_w: float = 265.0  # kg
    W: float = -5.0  # N
    # -- known damping (same names as the plant) --
    k_u: float = 70.0
    k_uu: float = 100.0
    k_v: float = 100.0
    k_vv: float = 200.0
    k_r: float = 100.0
    k_rr: float = 100.0
    k_w: float = 100.0
    k_ww: float = 200.0
    # -- actuator limits --
    tau_u_max: float = 500.0  # N
    tau_r_max: float = 200.0  # N m
    tau_w_max: float = 500.0  # N
    # -- the ocean current it must hold (controller_fmu.design.current_drag); 0: none --
    current_max: float = 0.0  # m/s
    # -- switches --
    adaptation: bool = True
    robust: bool = True
    cross_track: bool = True
    crab_compensation: bool = True

    def __post_init__(self) -> None:
        values = asdict(self)
        for name in BOOLEAN_NAMES:
            if not isinstance(values[name], bool):
                raise ParameterError(f"parameter {name} = {values[name]!r} is not a Boolean")
        for f in fields(self):
            if f.name in BOOLEAN_NAMES:
                continue
            value_check(f.name)(f.name, values[f.name])
        if self.alpha_u_min >= self.alpha_u_max:
            raise ParameterError(f"parameter alpha_u_min = {self.alpha_u_min} must be below "
                                 f"alpha_u_max = {self.alpha_u_max}")
        if self.course_authority > 1.0:
            raise ParameterError(f"parameter course_authority = {self.course_authority} must "
                                 "be at most 1 (1: steer the heading alone)")
        if self.crab_filter_share >= 1.0:
            raise ParameterError(f"parameter crab_filter_share = {self.crab_filter_share} "
                                 "must be below 1 (at 1 the filter reaches the course zero)")
        if self.sideslip_rate_share > 1.0:
            raise ParameterError(f"parameter sideslip_rate_share = {self.sideslip_rate_share} "
                                 "must be at most 1 (1: the paper's law)")
        if self.crab_max >= 1.5:
            raise ParameterError(f"parameter crab_max = {self.crab_max} must be below 1.5 rad")
        if pending(self):  # checked once derived (derive)
            return
        for name in THETA_NAMES:
            low, high = values[f"{name}_min"], values[f"{name}_max"]
            start = values[f"{name}_hat0"]
            if low > high:
                raise ParameterError(f"parameter {name}_min = {low} is above "
                                     f"{name}_max = {high}")
            if not low <= start <= high:
                raise ParameterError(f"parameter {name}_hat0 = {start} is outside "
                                     f"[{name}_min, {name}_max] = [{low}, {high}]")
        for name in DERIVED:
            if name not in _SIGNED and values[name] <= 0.0:
                raise ParameterError(f"parameter {name} = {values[name]} must be > 0")
        if max(values[f"Gamma0_{n}"] for n in THETA_NAMES) > self.lambda_M:
            raise ParameterError("parameter lambda_M = "
                                 f"{self.lambda_M} is below the largest Gamma0 entry")

    def vector(self, suffix: str) -> tuple[float, ...]:
        """theta-ordered tuple of ``<name><suffix>`` (suffix "_hat0", "_min", "_max") or of
        ``Gamma0_<name>`` (suffix "Gamma0")."""
        if suffix == "Gamma0":
            return tuple(getattr(self, f"Gamma0_{n}") for n in THETA_NAMES)
        return tuple(getattr(self, f"{n}{suffix}") for n in THETA_NAMES)

    def damping(self, u: float, v: float, r: float, w: float) -> tuple[float, ...]:
        """The known damping d_i = k_i + k_|i|i |i| of eq (3)."""
        return (self.k_u + self.k_uu * abs(u), self.k_v + self.k_vv * abs(v),
                self.k_r + self.k_rr * abs(r), self.k_w + self.k_ww * abs(w))


DESCRIPTIONS = {
    "k_rho": "position-loop gain of rho_e, eqs (13), (19) [1/s]",
    "k_gamma": "course-loop gain of gamma_e, eqs (14), (20) [1/s]",
    "k_z": "depth-loop gain of z_e, eq (15) [1/s]",
    "k_us1": "surge linear feedback k_us1, eq (41) [N s/m]",
    "k_rs1": "yaw linear feedback k_rs1, eq (41) [N m s/rad]",
    "k_ws1": "heave linear feedback k_ws1, eq (41) [N s/m]",
    "k_ub": "surge backstepping gain on x_eb, eq (44) [N/m]",
    "k_rb": "yaw backstepping gain on gamma_e, eq (45) [N m/rad]",
    "k_wb": "heave backstepping gain on z_e, eq (46) [N/m]",
    "eps_u": "robust-term accuracy eps_u, eqs (42)-(43) [W]",
    "eps_r": "robust-term accuracy eps_r, eqs (42)-(43) [W]",
    "eps_w": "robust-term accuracy eps_w, eqs (42)-(43) [W]",
    "delta_bound_u": "bound on |Delta_u| in h_u, eq (43) [N]",
    "delta_bound_r": "bound on |Delta_r| in h_r, eq (43) [N m]",
    "delta_bound_w": "bound on |Delta_w| in h_w, eq (43) [N]",
    "slope_cap_u": "robust slope limit, fraction of m_u_min / h (sampling limit) [1]",
    "slope_cap_r": "robust slope limit, fraction of m_r_min / h (sampling limit) [1]",
    "slope_cap_w": "robust slope limit, fraction of m_w_min / h (sampling limit) [1]",
    "switch_distance": "distance scale d0 of the soft switch tanh((d/d0)^2) [m]",
    "lookahead": "look-ahead distance of the cross-track term atan(e_c / Delta) [m]",
    "speed_scale": "speed scale of the sideslip and path-rate regularisation [m/s]",
    "x_eb_scale": "regularisation of 1/x_eb in eq (13) [m]",
    "los_distance_min": "distance floor of the line-of-sight rate, eq (14) [m]",
    "alpha_u_min": "lower bound of the surge virtual control [m/s]",
    "alpha_u_max": "upper bound of the surge virtual control [m/s]",
    "alpha_r_max": "bound of the yaw-rate virtual control [rad/s]",
    "alpha_w_max": "bound of the heave virtual control [m/s]",
    "filter_omega": "natural frequency of the command filters giving alphadot [rad/s]",
    "filter_zeta": "damping ratio of the command filters [1]",
    "tau_f": "time constant of H_f(s) = 1/(tau_f s + 1), eq (24) [s]",
    "mu": "RLS forgetting factor, eq (30) [1/s]",
    "kappa": "RLS normalisation, eqs (29)-(30) [1]",
    "lambda_M": "covariance frozen when lambda_max(Gamma) exceeds this, eq (30) [1]",
    "k_u": "known linear surge damping [N s/m]",
    "k_uu": "known quadratic surge damping [N s2/m2]",
    "k_v": "known linear sway damping [N s/m]",
    "k_vv": "known quadratic sway damping [N s2/m2]",
    "k_r": "known linear yaw damping [N m s/rad]",
    "k_rr": "known quadratic yaw damping [N m s2/rad2]",
    "k_w": "known linear heave damping [N s/m]",
    "k_ww": "known quadratic heave damping [N s2/m2]",
    "course_authority": "least direct gain of the yaw rate on the steered angle [1]",
    "alos_gain": "gain of the ALOS crab-angle integral [1/m/s]",
    "crab_max": "bound of the crab angle and of its ALOS integral [rad]",
    "crab_filter_share": "bandwidth of the sideslip low-pass as a share of the course "
                         "zero a / (m_u / m_v - 1) [1]",
    "crab_filter_max": "bandwidth of the sideslip low-pass without such a zero [rad/s]",
    "crab_zero_damping": "least damping ratio of the linearised zeros from the yaw rate to "
                         "the steered angle; bounds the sideslip low-pass [1]",
    "munk_share": "share of tau_r_max that the Munk moment (m_u - m_v) u v may take in the "
                  "approach stage, which bounds its speed; 0: no bound [1]",
    "thrust_lag": "time constant of the thrusters' first-order lag; 0: instant thrust [s]",
    "input_delay": "delay of the measurements: sensor latency, one period under Jacobi [s]",
    "phase_budget": "phase that sampling, delay and thrust lag may take from each loop at "
                    "its bandwidth; sets the bandwidth limit [rad]",
    "position_noise": "noise (1 sigma) of the x, y inputs; 0: exact [m]",
    "depth_noise": "noise (1 sigma) of the z input; 0: exact [m]",
    "heading_noise": "noise (1 sigma) of the psi input; 0: exact [rad]",
    "yaw_rate_noise": "noise (1 sigma) of the r input; 0: exact [rad/s]",
    "velocity_noise": "noise (1 sigma) of the u, v, w inputs; 0: exact [m/s]",
    "acceleration_inputs": "the inputs udot, vdot, rdot, wdot are connected (a navigation "
                           "filter's estimates or the plant's accelerations): the sideslip "
                           "rate and the velocities' conditioning use them; false: ignored",
    "force_inputs": "the inputs f_u, f_v, f_r, f_w are connected (a navigation filter's "
                    "unmodelled forces): the crab angle's sway force is f_v, and the forces "
                    "beyond the adapted constant ones are fed forward in surge and heave; "
                    "false: ignored",
    "sideslip_rate_share": "share of the sideslip rate fed forward in the yaw-rate virtual "
                           "control when acceleration_inputs (1: eqs (14), (20)) [1]",
    "force_filter": "bandwidth of the low-pass on the sway force of the crab angle when "
                    "acceleration_inputs [rad/s]",
    "m_u": "nominal surge mass, with added mass [kg]",
    "m_v": "nominal sway mass, with added mass [kg]",
    "m_r": "nominal yaw inertia, with added inertia [kg m2]",
    "m_w": "nominal heave mass, with added mass [kg]",
    "W": "nominal net weight, z down [N]",
    "tau_u_max": "surge thrust limit [N]",
    "tau_r_max": "yaw moment limit [N m]",
    "tau_w_max": "heave thrust limit [N]",
    "current_max": "the largest ocean current it must hold: widens the derived bounds of "
                   "sigma_u, sigma_v by its drag; 0: none [m/s]",
    "adaptation": "run the RLS adaptation (false freezes theta_hat)",
    "robust": "use the robust term tau_is2",
    "cross_track": "add the line-of-sight cross-track term (false: the paper as printed)",
    "crab_compensation": "steer the heading with the crab angle compensated (false: the "
                         "paper's course law through r)",
}
THETA_UNITS = {"m_u": "kg", "m_v": "kg", "m_r": "kg m2", "m_w": "kg", "W": "N",
               "sigma_u": "N", "sigma_v": "N", "sigma_r": "N m", "sigma_w": "N"}


def description(name: str) -> str:
    """Description (with unit) of parameter ``name``; a derivable one says so."""
    text = _description(name)
    return f"{text}; 0: derived from the vehicle" if name in DERIVED else text


def _description(name: str) -> str:
    if name in DESCRIPTIONS:
        return DESCRIPTIONS[name]
    if name.startswith("Gamma0_"):
        return f"initial RLS covariance entry for {name[7:]} [1]"
    for suffix, text in (("_hat0", "initial estimate of"), ("_min", "lower bound of"),
                         ("_max", "upper bound of")):
        if name.endswith(suffix):
            theta = name[: -len(suffix)]
            return f"{text} {theta} [{THETA_UNITS[theta]}]"
    raise KeyError(name)


def derive(params: ARCParameters) -> ARCParameters:
    """``params`` with every pending parameter replaced by its formula value
    (controller_fmu.design)."""
    names = pending(params)
    if not names:
        return params
    values = derived_values(params)
    try:
        return replace(params, **{name: values[name] for name in names})
    except ParameterError as error:
        raise ParameterError(f"{error} (parameters left at 0 are derived from the vehicle "
                             "model, docs/controller.md)") from None
