/* Variables of ARCControllerC, value reference = index: written by
 * auv_fmi.packaging.c_model from controller_fmu.slave_arccontroller:ARCController
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef ARCCONTROLLERC_VARIABLES_H
#define ARCCONTROLLERC_VARIABLES_H

#define MODEL_NAME "ARCControllerC"
#define MODEL_GUID "{be619b1e-b1bb-5eec-bbd1-ff3b67c406e3}"

enum {
    V_k_rho,
    V_k_gamma,
    V_k_z,
    V_k_us1,
    V_k_rs1,
    V_k_ws1,
    V_k_ub,
    V_k_rb,
    V_k_wb,
    V_eps_u,
    V_eps_r,
    V_eps_w,
    V_delta_bound_u,
    V_delta_bound_r,
    V_delta_bound_w,
    V_slope_cap_u,
    V_slope_cap_r,
    V_slope_cap_w,
    V_switch_distance,
    V_lookahead,
    V_speed_scale,
    V_x_eb_scale,
    V_los_distance_min,
    V_alpha_u_min,
    V_alpha_u_max,
    V_alpha_r_max,
    V_alpha_w_max,
    V_filter_omega,
    V_filter_zeta,
    V_tau_f,
    V_mu,
    V_kappa,
    V_lambda_M,
    V_course_authority,
    V_alos_gain,
    V_crab_max,
    V_crab_filter_share,
    V_crab_filter_max,
    V_crab_zero_damping,
    V_munk_share,
    V_thrust_lag,
    V_input_delay,
    V_phase_budget,
    V_position_noise,
    V_depth_noise,
    V_heading_noise,
    V_yaw_rate_noise,
    V_velocity_noise,
    V_acceleration_inputs,
    V_force_inputs,
    V_sideslip_rate_share,
    V_force_filter,
    V_m_u,
    V_m_v,
    V_m_r,
    V_m_w,
    V_W,
    V_k_u,
    V_k_uu,
    V_k_v,
    V_k_vv,
    V_k_r,
    V_k_rr,
    V_k_w,
    V_k_ww,
    V_tau_u_max,
    V_tau_r_max,
    V_tau_w_max,
    V_current_max,
    V_adaptation,
    V_robust,
    V_cross_track,
    V_crab_compensation,
    V_m_u_hat0,
    V_m_u_min,
    V_m_u_max,
    V_Gamma0_m_u,
    V_m_v_hat0,
    V_m_v_min,
    V_m_v_max,
    V_Gamma0_m_v,
    V_m_r_hat0,
    V_m_r_min,
    V_m_r_max,
    V_Gamma0_m_r,
    V_m_w_hat0,
    V_m_w_min,
    V_m_w_max,
    V_Gamma0_m_w,
    V_W_hat0,
    V_W_min,
    V_W_max,
    V_Gamma0_W,
    V_sigma_u_hat0,
    V_sigma_u_min,
    V_sigma_u_max,
    V_Gamma0_sigma_u,
    V_sigma_v_hat0,
    V_sigma_v_min,
    V_sigma_v_max,
    V_Gamma0_sigma_v,
    V_sigma_r_hat0,
    V_sigma_r_min,
    V_sigma_r_max,
    V_Gamma0_sigma_r,
    V_sigma_w_hat0,
    V_sigma_w_min,
    V_sigma_w_max,
    V_Gamma0_sigma_w,
    V_x,
    V_y,
    V_z,
    V_psi,
    V_u,
    V_v,
    V_r,
    V_w,
    V_x_d,
    V_y_d,
    V_z_d,
    V_dx_d,
    V_dy_d,
    V_dz_d,
    V_ddx_d,
    V_ddy_d,
    V_ddz_d,
    V_dddx_d,
    V_dddy_d,
    V_dddz_d,
    V_udot,
    V_vdot,
    V_rdot,
    V_wdot,
    V_f_u,
    V_f_v,
    V_f_r,
    V_f_w,
    V_tau_u,
    V_tau_r,
    V_tau_w,
    V_m_u_hat,
    V_m_v_hat,
    V_m_r_hat,
    V_m_w_hat,
    V_W_hat,
    V_sigma_u_hat,
    V_sigma_v_hat,
    V_sigma_r_hat,
    V_sigma_w_hat,
    V_stage,
    V_rho_e,
    V_gamma_e,
    V_z_e,
    V_e_u,
    V_e_r,
    V_e_w,
    N_VARIABLES
};
#define FIRST_INPUT V_x
#define FIRST_OUTPUT V_tau_u

static const char *const NAMES[N_VARIABLES] = {
    "k_rho",
    "k_gamma",
    "k_z",
    "k_us1",
    "k_rs1",
    "k_ws1",
    "k_ub",
    "k_rb",
    "k_wb",
    "eps_u",
    "eps_r",
    "eps_w",
    "delta_bound_u",
    "delta_bound_r",
    "delta_bound_w",
    "slope_cap_u",
    "slope_cap_r",
    "slope_cap_w",
    "switch_distance",
    "lookahead",
    "speed_scale",
    "x_eb_scale",
    "los_distance_min",
    "alpha_u_min",
    "alpha_u_max",
    "alpha_r_max",
    "alpha_w_max",
    "filter_omega",
    "filter_zeta",
    "tau_f",
    "mu",
    "kappa",
    "lambda_M",
    "course_authority",
    "alos_gain",
    "crab_max",
    "crab_filter_share",
    "crab_filter_max",
    "crab_zero_damping",
    "munk_share",
    "thrust_lag",
    "input_delay",
    "phase_budget",
    "position_noise",
    "depth_noise",
    "heading_noise",
    "yaw_rate_noise",
    "velocity_noise",
    "acceleration_inputs",
    "force_inputs",
    "sideslip_rate_share",
    "force_filter",
    "m_u",
    "m_v",
    "m_r",
    "m_w",
    "W",
    "k_u",
    "k_uu",
    "k_v",
    "k_vv",
    "k_r",
    "k_rr",
    "k_w",
    "k_ww",
    "tau_u_max",
    "tau_r_max",
    "tau_w_max",
    "current_max",
    "adaptation",
    "robust",
    "cross_track",
    "crab_compensation",
    "m_u_hat0",
    "m_u_min",
    "m_u_max",
    "Gamma0_m_u",
    "m_v_hat0",
    "m_v_min",
    "m_v_max",
    "Gamma0_m_v",
    "m_r_hat0",
    "m_r_min",
    "m_r_max",
    "Gamma0_m_r",
    "m_w_hat0",
    "m_w_min",
    "m_w_max",
    "Gamma0_m_w",
    "W_hat0",
    "W_min",
    "W_max",
    "Gamma0_W",
    "sigma_u_hat0",
    "sigma_u_min",
    "sigma_u_max",
    "Gamma0_sigma_u",
    "sigma_v_hat0",
    "sigma_v_min",
    "sigma_v_max",
    "Gamma0_sigma_v",
    "sigma_r_hat0",
    "sigma_r_min",
    "sigma_r_max",
    "Gamma0_sigma_r",
    "sigma_w_hat0",
    "sigma_w_min",
    "sigma_w_max",
    "Gamma0_sigma_w",
    "x",
    "y",
    "z",
    "psi",
    "u",
    "v",
    "r",
    "w",
    "x_d",
    "y_d",
    "z_d",
    "dx_d",
    "dy_d",
    "dz_d",
    "ddx_d",
    "ddy_d",
    "ddz_d",
    "dddx_d",
    "dddy_d",
    "dddz_d",
    "udot",
    "vdot",
    "rdot",
    "wdot",
    "f_u",
    "f_v",
    "f_r",
    "f_w",
    "tau_u",
    "tau_r",
    "tau_w",
    "m_u_hat",
    "m_v_hat",
    "m_r_hat",
    "m_w_hat",
    "W_hat",
    "sigma_u_hat",
    "sigma_v_hat",
    "sigma_r_hat",
    "sigma_w_hat",
    "stage",
    "rho_e",
    "gamma_e",
    "z_e",
    "e_u",
    "e_r",
    "e_w",
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    1.5, /* k_rho */
    2.0, /* k_gamma */
    5.0, /* k_z */
    0.0, /* k_us1 */
    0.0, /* k_rs1 */
    0.0, /* k_ws1 */
    0.0, /* k_ub */
    0.0, /* k_rb */
    0.0, /* k_wb */
    0.0, /* eps_u */
    0.0, /* eps_r */
    0.0, /* eps_w */
    0.0, /* delta_bound_u */
    0.0, /* delta_bound_r */
    0.0, /* delta_bound_w */
    0.5, /* slope_cap_u */
    0.5, /* slope_cap_r */
    1.0, /* slope_cap_w */
    2.0, /* switch_distance */
    1.0, /* lookahead */
    0.05, /* speed_scale */
    0.5, /* x_eb_scale */
    0.05, /* los_distance_min */
    0.0, /* alpha_u_min */
    1.5, /* alpha_u_max */
    1.5, /* alpha_r_max */
    1.0, /* alpha_w_max */
    60.0, /* filter_omega */
    1.0, /* filter_zeta */
    0.2, /* tau_f */
    0.0, /* mu */
    0.1, /* kappa */
    1000.0, /* lambda_M */
    0.15, /* course_authority */
    0.02, /* alos_gain */
    1.0, /* crab_max */
    0.3, /* crab_filter_share */
    0.5, /* crab_filter_max */
    0.5, /* crab_zero_damping */
    0.5, /* munk_share */
    0.0, /* thrust_lag */
    0.0, /* input_delay */
    0.349, /* phase_budget */
    0.0, /* position_noise */
    0.0, /* depth_noise */
    0.0, /* heading_noise */
    0.0, /* yaw_rate_noise */
    0.0, /* velocity_noise */
    0.0, /* acceleration_inputs */
    0.0, /* force_inputs */
    0.5, /* sideslip_rate_share */
    0.5, /* force_filter */
    215.0, /* m_u */
    265.0, /* m_v */
    80.0, /* m_r */
    265.0, /* m_w */
    -5.0, /* W */
    70.0, /* k_u */
    100.0, /* k_uu */
    100.0, /* k_v */
    200.0, /* k_vv */
    100.0, /* k_r */
    100.0, /* k_rr */
    100.0, /* k_w */
    200.0, /* k_ww */
    500.0, /* tau_u_max */
    200.0, /* tau_r_max */
    500.0, /* tau_w_max */
    0.0, /* current_max */
    1.0, /* adaptation */
    1.0, /* robust */
    1.0, /* cross_track */
    1.0, /* crab_compensation */
    0.0, /* m_u_hat0 */
    0.0, /* m_u_min */
    0.0, /* m_u_max */
    0.0, /* Gamma0_m_u */
    0.0, /* m_v_hat0 */
    0.0, /* m_v_min */
    0.0, /* m_v_max */
    0.0, /* Gamma0_m_v */
    0.0, /* m_r_hat0 */
    0.0, /* m_r_min */
    0.0, /* m_r_max */
    0.0, /* Gamma0_m_r */
    0.0, /* m_w_hat0 */
    0.0, /* m_w_min */
    0.0, /* m_w_max */
    0.0, /* Gamma0_m_w */
    0.0, /* W_hat0 */
    0.0, /* W_min */
    0.0, /* W_max */
    0.0, /* Gamma0_W */
    0.0, /* sigma_u_hat0 */
    0.0, /* sigma_u_min */
    0.0, /* sigma_u_max */
    0.0, /* Gamma0_sigma_u */
    0.0, /* sigma_v_hat0 */
    0.0, /* sigma_v_min */
    0.0, /* sigma_v_max */
    0.0, /* Gamma0_sigma_v */
    0.0, /* sigma_r_hat0 */
    0.0, /* sigma_r_min */
    0.0, /* sigma_r_max */
    0.0, /* Gamma0_sigma_r */
    0.0, /* sigma_w_hat0 */
    0.0, /* sigma_w_min */
    0.0, /* sigma_w_max */
    0.0, /* Gamma0_sigma_w */
    0.0, /* x */
    0.0, /* y */
    0.0, /* z */
    0.0, /* psi */
    0.0, /* u */
    0.0, /* v */
    0.0, /* r */
    0.0, /* w */
    0.0, /* x_d */
    0.0, /* y_d */
    0.0, /* z_d */
    0.0, /* dx_d */
    0.0, /* dy_d */
    0.0, /* dz_d */
    0.0, /* ddx_d */
    0.0, /* ddy_d */
    0.0, /* ddz_d */
    0.0, /* dddx_d */
    0.0, /* dddy_d */
    0.0, /* dddz_d */
    0.0, /* udot */
    0.0, /* vdot */
    0.0, /* rdot */
    0.0, /* wdot */
    0.0, /* f_u */
    0.0, /* f_v */
    0.0, /* f_r */
    0.0, /* f_w */
    0.0, /* tau_u */
    0.0, /* tau_r */
    0.0, /* tau_w */
    150.5, /* m_u_hat */
    185.5, /* m_v_hat */
    56.0, /* m_r_hat */
    185.5, /* m_w_hat */
    -5.0, /* W_hat */
    0.0, /* sigma_u_hat */
    0.0, /* sigma_v_hat */
    0.0, /* sigma_r_hat */
    0.0, /* sigma_w_hat */
    1.0, /* stage */
    0.0, /* rho_e */
    0.0, /* gamma_e */
    0.0, /* z_e */
    0.0, /* e_u */
    0.0, /* e_r */
    0.0, /* e_w */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* k_rho */
    0, /* k_gamma */
    0, /* k_z */
    0, /* k_us1 */
    0, /* k_rs1 */
    0, /* k_ws1 */
    0, /* k_ub */
    0, /* k_rb */
    0, /* k_wb */
    0, /* eps_u */
    0, /* eps_r */
    0, /* eps_w */
    0, /* delta_bound_u */
    0, /* delta_bound_r */
    0, /* delta_bound_w */
    0, /* slope_cap_u */
    0, /* slope_cap_r */
    0, /* slope_cap_w */
    0, /* switch_distance */
    0, /* lookahead */
    0, /* speed_scale */
    0, /* x_eb_scale */
    0, /* los_distance_min */
    0, /* alpha_u_min */
    0, /* alpha_u_max */
    0, /* alpha_r_max */
    0, /* alpha_w_max */
    0, /* filter_omega */
    0, /* filter_zeta */
    0, /* tau_f */
    0, /* mu */
    0, /* kappa */
    0, /* lambda_M */
    0, /* course_authority */
    0, /* alos_gain */
    0, /* crab_max */
    0, /* crab_filter_share */
    0, /* crab_filter_max */
    0, /* crab_zero_damping */
    0, /* munk_share */
    0, /* thrust_lag */
    0, /* input_delay */
    0, /* phase_budget */
    0, /* position_noise */
    0, /* depth_noise */
    0, /* heading_noise */
    0, /* yaw_rate_noise */
    0, /* velocity_noise */
    1, /* acceleration_inputs */
    1, /* force_inputs */
    0, /* sideslip_rate_share */
    0, /* force_filter */
    0, /* m_u */
    0, /* m_v */
    0, /* m_r */
    0, /* m_w */
    0, /* W */
    0, /* k_u */
    0, /* k_uu */
    0, /* k_v */
    0, /* k_vv */
    0, /* k_r */
    0, /* k_rr */
    0, /* k_w */
    0, /* k_ww */
    0, /* tau_u_max */
    0, /* tau_r_max */
    0, /* tau_w_max */
    0, /* current_max */
    1, /* adaptation */
    1, /* robust */
    1, /* cross_track */
    1, /* crab_compensation */
    0, /* m_u_hat0 */
    0, /* m_u_min */
    0, /* m_u_max */
    0, /* Gamma0_m_u */
    0, /* m_v_hat0 */
    0, /* m_v_min */
    0, /* m_v_max */
    0, /* Gamma0_m_v */
    0, /* m_r_hat0 */
    0, /* m_r_min */
    0, /* m_r_max */
    0, /* Gamma0_m_r */
    0, /* m_w_hat0 */
    0, /* m_w_min */
    0, /* m_w_max */
    0, /* Gamma0_m_w */
    0, /* W_hat0 */
    0, /* W_min */
    0, /* W_max */
    0, /* Gamma0_W */
    0, /* sigma_u_hat0 */
    0, /* sigma_u_min */
    0, /* sigma_u_max */
    0, /* Gamma0_sigma_u */
    0, /* sigma_v_hat0 */
    0, /* sigma_v_min */
    0, /* sigma_v_max */
    0, /* Gamma0_sigma_v */
    0, /* sigma_r_hat0 */
    0, /* sigma_r_min */
    0, /* sigma_r_max */
    0, /* Gamma0_sigma_r */
    0, /* sigma_w_hat0 */
    0, /* sigma_w_min */
    0, /* sigma_w_max */
    0, /* Gamma0_sigma_w */
    0, /* x */
    0, /* y */
    0, /* z */
    0, /* psi */
    0, /* u */
    0, /* v */
    0, /* r */
    0, /* w */
    0, /* x_d */
    0, /* y_d */
    0, /* z_d */
    0, /* dx_d */
    0, /* dy_d */
    0, /* dz_d */
    0, /* ddx_d */
    0, /* ddy_d */
    0, /* ddz_d */
    0, /* dddx_d */
    0, /* dddy_d */
    0, /* dddz_d */
    0, /* udot */
    0, /* vdot */
    0, /* rdot */
    0, /* wdot */
    0, /* f_u */
    0, /* f_v */
    0, /* f_r */
    0, /* f_w */
    0, /* tau_u */
    0, /* tau_r */
    0, /* tau_w */
    0, /* m_u_hat */
    0, /* m_v_hat */
    0, /* m_r_hat */
    0, /* m_w_hat */
    0, /* W_hat */
    0, /* sigma_u_hat */
    0, /* sigma_v_hat */
    0, /* sigma_r_hat */
    0, /* sigma_w_hat */
    0, /* stage */
    0, /* rho_e */
    0, /* gamma_e */
    0, /* z_e */
    0, /* e_u */
    0, /* e_r */
    0, /* e_w */
};

/* parameter checks of the Python core, in its order:
 * CHECK_FINITE any sign, CHECK_NONNEGATIVE >= 0 (0: derived or allowed),
 * CHECK_POSITIVE > 0, CHECK_NONE (Booleans) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_POSITIVE, /* k_rho */
    CHECK_POSITIVE, /* k_gamma */
    CHECK_POSITIVE, /* k_z */
    CHECK_NONNEGATIVE, /* k_us1 */
    CHECK_NONNEGATIVE, /* k_rs1 */
    CHECK_NONNEGATIVE, /* k_ws1 */
    CHECK_NONNEGATIVE, /* k_ub */
    CHECK_NONNEGATIVE, /* k_rb */
    CHECK_NONNEGATIVE, /* k_wb */
    CHECK_NONNEGATIVE, /* eps_u */
    CHECK_NONNEGATIVE, /* eps_r */
    CHECK_NONNEGATIVE, /* eps_w */
    CHECK_NONNEGATIVE, /* delta_bound_u */
    CHECK_NONNEGATIVE, /* delta_bound_r */
    CHECK_NONNEGATIVE, /* delta_bound_w */
    CHECK_POSITIVE, /* slope_cap_u */
    CHECK_POSITIVE, /* slope_cap_r */
    CHECK_POSITIVE, /* slope_cap_w */
    CHECK_POSITIVE, /* switch_distance */
    CHECK_POSITIVE, /* lookahead */
    CHECK_NONNEGATIVE, /* speed_scale */
    CHECK_NONNEGATIVE, /* x_eb_scale */
    CHECK_NONNEGATIVE, /* los_distance_min */
    CHECK_NONNEGATIVE, /* alpha_u_min */
    CHECK_POSITIVE, /* alpha_u_max */
    CHECK_POSITIVE, /* alpha_r_max */
    CHECK_POSITIVE, /* alpha_w_max */
    CHECK_POSITIVE, /* filter_omega */
    CHECK_POSITIVE, /* filter_zeta */
    CHECK_POSITIVE, /* tau_f */
    CHECK_NONNEGATIVE, /* mu */
    CHECK_NONNEGATIVE, /* kappa */
    CHECK_POSITIVE, /* lambda_M */
    CHECK_POSITIVE, /* course_authority */
    CHECK_NONNEGATIVE, /* alos_gain */
    CHECK_POSITIVE, /* crab_max */
    CHECK_NONNEGATIVE, /* crab_filter_share */
    CHECK_POSITIVE, /* crab_filter_max */
    CHECK_POSITIVE, /* crab_zero_damping */
    CHECK_NONNEGATIVE, /* munk_share */
    CHECK_NONNEGATIVE, /* thrust_lag */
    CHECK_NONNEGATIVE, /* input_delay */
    CHECK_POSITIVE, /* phase_budget */
    CHECK_NONNEGATIVE, /* position_noise */
    CHECK_NONNEGATIVE, /* depth_noise */
    CHECK_NONNEGATIVE, /* heading_noise */
    CHECK_NONNEGATIVE, /* yaw_rate_noise */
    CHECK_NONNEGATIVE, /* velocity_noise */
    CHECK_NONE, /* acceleration_inputs */
    CHECK_NONE, /* force_inputs */
    CHECK_NONNEGATIVE, /* sideslip_rate_share */
    CHECK_POSITIVE, /* force_filter */
    CHECK_POSITIVE, /* m_u */
    CHECK_POSITIVE, /* m_v */
    CHECK_POSITIVE, /* m_r */
    CHECK_POSITIVE, /* m_w */
    CHECK_FINITE, /* W */
    CHECK_NONNEGATIVE, /* k_u */
    CHECK_NONNEGATIVE, /* k_uu */
    CHECK_NONNEGATIVE, /* k_v */
    CHECK_NONNEGATIVE, /* k_vv */
    CHECK_NONNEGATIVE, /* k_r */
    CHECK_NONNEGATIVE, /* k_rr */
    CHECK_NONNEGATIVE, /* k_w */
    CHECK_NONNEGATIVE, /* k_ww */
    CHECK_POSITIVE, /* tau_u_max */
    CHECK_POSITIVE, /* tau_r_max */
    CHECK_POSITIVE, /* tau_w_max */
    CHECK_NONNEGATIVE, /* current_max */
    CHECK_NONE, /* adaptation */
    CHECK_NONE, /* robust */
    CHECK_NONE, /* cross_track */
    CHECK_NONE, /* crab_compensation */
    CHECK_NONNEGATIVE, /* m_u_hat0 */
    CHECK_NONNEGATIVE, /* m_u_min */
    CHECK_NONNEGATIVE, /* m_u_max */
    CHECK_NONNEGATIVE, /* Gamma0_m_u */
    CHECK_NONNEGATIVE, /* m_v_hat0 */
    CHECK_NONNEGATIVE, /* m_v_min */
    CHECK_NONNEGATIVE, /* m_v_max */
    CHECK_NONNEGATIVE, /* Gamma0_m_v */
    CHECK_NONNEGATIVE, /* m_r_hat0 */
    CHECK_NONNEGATIVE, /* m_r_min */
    CHECK_NONNEGATIVE, /* m_r_max */
    CHECK_NONNEGATIVE, /* Gamma0_m_r */
    CHECK_NONNEGATIVE, /* m_w_hat0 */
    CHECK_NONNEGATIVE, /* m_w_min */
    CHECK_NONNEGATIVE, /* m_w_max */
    CHECK_NONNEGATIVE, /* Gamma0_m_w */
    CHECK_FINITE, /* W_hat0 */
    CHECK_FINITE, /* W_min */
    CHECK_FINITE, /* W_max */
    CHECK_NONNEGATIVE, /* Gamma0_W */
    CHECK_FINITE, /* sigma_u_hat0 */
    CHECK_FINITE, /* sigma_u_min */
    CHECK_FINITE, /* sigma_u_max */
    CHECK_NONNEGATIVE, /* Gamma0_sigma_u */
    CHECK_FINITE, /* sigma_v_hat0 */
    CHECK_FINITE, /* sigma_v_min */
    CHECK_FINITE, /* sigma_v_max */
    CHECK_NONNEGATIVE, /* Gamma0_sigma_v */
    CHECK_FINITE, /* sigma_r_hat0 */
    CHECK_FINITE, /* sigma_r_min */
    CHECK_FINITE, /* sigma_r_max */
    CHECK_NONNEGATIVE, /* Gamma0_sigma_r */
    CHECK_FINITE, /* sigma_w_hat0 */
    CHECK_FINITE, /* sigma_w_min */
    CHECK_FINITE, /* sigma_w_max */
    CHECK_NONNEGATIVE, /* Gamma0_sigma_w */
    CHECK_NONE, /* x */
    CHECK_NONE, /* y */
    CHECK_NONE, /* z */
    CHECK_NONE, /* psi */
    CHECK_NONE, /* u */
    CHECK_NONE, /* v */
    CHECK_NONE, /* r */
    CHECK_NONE, /* w */
    CHECK_NONE, /* x_d */
    CHECK_NONE, /* y_d */
    CHECK_NONE, /* z_d */
    CHECK_NONE, /* dx_d */
    CHECK_NONE, /* dy_d */
    CHECK_NONE, /* dz_d */
    CHECK_NONE, /* ddx_d */
    CHECK_NONE, /* ddy_d */
    CHECK_NONE, /* ddz_d */
    CHECK_NONE, /* dddx_d */
    CHECK_NONE, /* dddy_d */
    CHECK_NONE, /* dddz_d */
    CHECK_NONE, /* udot */
    CHECK_NONE, /* vdot */
    CHECK_NONE, /* rdot */
    CHECK_NONE, /* wdot */
    CHECK_NONE, /* f_u */
    CHECK_NONE, /* f_v */
    CHECK_NONE, /* f_r */
    CHECK_NONE, /* f_w */
    CHECK_NONE, /* tau_u */
    CHECK_NONE, /* tau_r */
    CHECK_NONE, /* tau_w */
    CHECK_NONE, /* m_u_hat */
    CHECK_NONE, /* m_v_hat */
    CHECK_NONE, /* m_r_hat */
    CHECK_NONE, /* m_w_hat */
    CHECK_NONE, /* W_hat */
    CHECK_NONE, /* sigma_u_hat */
    CHECK_NONE, /* sigma_v_hat */
    CHECK_NONE, /* sigma_r_hat */
    CHECK_NONE, /* sigma_w_hat */
    CHECK_NONE, /* stage */
    CHECK_NONE, /* rho_e */
    CHECK_NONE, /* gamma_e */
    CHECK_NONE, /* z_e */
    CHECK_NONE, /* e_u */
    CHECK_NONE, /* e_r */
    CHECK_NONE, /* e_w */
};

/* 1: derived from the vehicle when 0 (controller_fmu.design.DERIVED) */
static const unsigned char DERIVABLE[N_VARIABLES] = {
    0, /* k_rho */
    0, /* k_gamma */
    0, /* k_z */
    1, /* k_us1 */
    1, /* k_rs1 */
    1, /* k_ws1 */
    1, /* k_ub */
    1, /* k_rb */
    1, /* k_wb */
    1, /* eps_u */
    1, /* eps_r */
    1, /* eps_w */
    1, /* delta_bound_u */
    1, /* delta_bound_r */
    1, /* delta_bound_w */
    0, /* slope_cap_u */
    0, /* slope_cap_r */
    0, /* slope_cap_w */
    0, /* switch_distance */
    0, /* lookahead */
    0, /* speed_scale */
    0, /* x_eb_scale */
    0, /* los_distance_min */
    0, /* alpha_u_min */
    0, /* alpha_u_max */
    0, /* alpha_r_max */
    0, /* alpha_w_max */
    0, /* filter_omega */
    0, /* filter_zeta */
    0, /* tau_f */
    0, /* mu */
    0, /* kappa */
    0, /* lambda_M */
    0, /* course_authority */
    0, /* alos_gain */
    0, /* crab_max */
    0, /* crab_filter_share */
    0, /* crab_filter_max */
    0, /* crab_zero_damping */
    0, /* munk_share */
    0, /* thrust_lag */
    0, /* input_delay */
    0, /* phase_budget */
    0, /* position_noise */
    0, /* depth_noise */
    0, /* heading_noise */
    0, /* yaw_rate_noise */
    0, /* velocity_noise */
    0, /* acceleration_inputs */
    0, /* force_inputs */
    0, /* sideslip_rate_share */
    0, /* force_filter */
    0, /* m_u */
    0, /* m_v */
    0, /* m_r */
    0, /* m_w */
    0, /* W */
    0, /* k_u */
    0, /* k_uu */
    0, /* k_v */
    0, /* k_vv */
    0, /* k_r */
    0, /* k_rr */
    0, /* k_w */
    0, /* k_ww */
    0, /* tau_u_max */
    0, /* tau_r_max */
    0, /* tau_w_max */
    0, /* current_max */
    0, /* adaptation */
    0, /* robust */
    0, /* cross_track */
    0, /* crab_compensation */
    1, /* m_u_hat0 */
    1, /* m_u_min */
    1, /* m_u_max */
    1, /* Gamma0_m_u */
    1, /* m_v_hat0 */
    1, /* m_v_min */
    1, /* m_v_max */
    1, /* Gamma0_m_v */
    1, /* m_r_hat0 */
    1, /* m_r_min */
    1, /* m_r_max */
    1, /* Gamma0_m_r */
    1, /* m_w_hat0 */
    1, /* m_w_min */
    1, /* m_w_max */
    1, /* Gamma0_m_w */
    1, /* W_hat0 */
    1, /* W_min */
    1, /* W_max */
    1, /* Gamma0_W */
    0, /* sigma_u_hat0 */
    1, /* sigma_u_min */
    1, /* sigma_u_max */
    1, /* Gamma0_sigma_u */
    0, /* sigma_v_hat0 */
    1, /* sigma_v_min */
    1, /* sigma_v_max */
    1, /* Gamma0_sigma_v */
    0, /* sigma_r_hat0 */
    1, /* sigma_r_min */
    1, /* sigma_r_max */
    1, /* Gamma0_sigma_r */
    0, /* sigma_w_hat0 */
    1, /* sigma_w_min */
    1, /* sigma_w_max */
    1, /* Gamma0_sigma_w */
    0, /* x */
    0, /* y */
    0, /* z */
    0, /* psi */
    0, /* u */
    0, /* v */
    0, /* r */
    0, /* w */
    0, /* x_d */
    0, /* y_d */
    0, /* z_d */
    0, /* dx_d */
    0, /* dy_d */
    0, /* dz_d */
    0, /* ddx_d */
    0, /* ddy_d */
    0, /* ddz_d */
    0, /* dddx_d */
    0, /* dddy_d */
    0, /* dddz_d */
    0, /* udot */
    0, /* vdot */
    0, /* rdot */
    0, /* wdot */
    0, /* f_u */
    0, /* f_v */
    0, /* f_r */
    0, /* f_w */
    0, /* tau_u */
    0, /* tau_r */
    0, /* tau_w */
    0, /* m_u_hat */
    0, /* m_v_hat */
    0, /* m_r_hat */
    0, /* m_w_hat */
    0, /* W_hat */
    0, /* sigma_u_hat */
    0, /* sigma_v_hat */
    0, /* sigma_r_hat */
    0, /* sigma_w_hat */
    0, /* stage */
    0, /* rho_e */
    0, /* gamma_e */
    0, /* z_e */
    0, /* e_u */
    0, /* e_r */
    0, /* e_w */
};

#endif
