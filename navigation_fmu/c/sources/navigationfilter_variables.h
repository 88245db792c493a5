/* Variables of NavigationFilterC, value reference = index: written by
 * auv_fmi.packaging.c_model from navigation_fmu.slave_navigationfilter:NavigationFilter
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef NAVIGATIONFILTERC_VARIABLES_H
#define NAVIGATIONFILTERC_VARIABLES_H

#define MODEL_NAME "NavigationFilterC"
#define MODEL_GUID "{b295cb89-3636-54b2-8710-39b4a5a811d7}"

enum {
    V_m_u,
    V_m_v,
    V_m_r,
    V_m_w,
    V_k_u,
    V_k_uu,
    V_k_v,
    V_k_vv,
    V_k_r,
    V_k_rr,
    V_k_w,
    V_k_ww,
    V_W,
    V_position_noise,
    V_depth_noise,
    V_heading_noise,
    V_yaw_rate_noise,
    V_yaw_rate_bias,
    V_yaw_rate_bias_walk,
    V_velocity_noise,
    V_acceleration_noise,
    V_tau_u_max,
    V_tau_r_max,
    V_tau_w_max,
    V_force_share,
    V_force_share0,
    V_thrust_lag,
    V_enabled,
    V_x_m,
    V_y_m,
    V_z_m,
    V_psi_m,
    V_u_m,
    V_v_m,
    V_r_m,
    V_w_m,
    V_a_x_m,
    V_a_y_m,
    V_a_z_m,
    V_position_time,
    V_depth_time,
    V_heading_time,
    V_yaw_rate_time,
    V_velocity_time,
    V_acceleration_time,
    V_tau_u,
    V_tau_r,
    V_tau_w,
    V_x,
    V_y,
    V_z,
    V_psi,
    V_u,
    V_v,
    V_r,
    V_w,
    V_sd_x,
    V_sd_y,
    V_sd_z,
    V_sd_psi,
    V_sd_u,
    V_sd_v,
    V_sd_r,
    V_sd_w,
    V_b_r,
    V_f_u,
    V_f_v,
    V_f_r,
    V_f_w,
    V_udot,
    V_vdot,
    V_rdot,
    V_wdot,
    V_sd_udot,
    V_sd_vdot,
    V_sd_rdot,
    V_sd_wdot,
    V_sd_f_u,
    V_sd_f_v,
    V_sd_f_r,
    V_sd_f_w,
    N_VARIABLES
};
#define FIRST_INPUT V_x_m
#define FIRST_OUTPUT V_x

static const char *const NAMES[N_VARIABLES] = {
    "m_u",
    "m_v",
    "m_r",
    "m_w",
    "k_u",
    "k_uu",
    "k_v",
    "k_vv",
    "k_r",
    "k_rr",
    "k_w",
    "k_ww",
    "W",
    "position_noise",
    "depth_noise",
    "heading_noise",
    "yaw_rate_noise",
    "yaw_rate_bias",
    "yaw_rate_bias_walk",
    "velocity_noise",
    "acceleration_noise",
    "tau_u_max",
    "tau_r_max",
    "tau_w_max",
    "force_share",
    "force_share0",
    "thrust_lag",
    "enabled",
    "x_m",
    "y_m",
    "z_m",
    "psi_m",
    "u_m",
    "v_m",
    "r_m",
    "w_m",
    "a_x_m",
    "a_y_m",
    "a_z_m",
    "position_time",
    "depth_time",
    "heading_time",
    "yaw_rate_time",
    "velocity_time",
    "acceleration_time",
    "tau_u",
    "tau_r",
    "tau_w",
    "x",
    "y",
    "z",
    "psi",
    "u",
    "v",
    "r",
    "w",
    "sd_x",
    "sd_y",
    "sd_z",
    "sd_psi",
    "sd_u",
    "sd_v",
    "sd_r",
    "sd_w",
    "b_r",
    "f_u",
    "f_v",
    "f_r",
    "f_w",
    "udot",
    "vdot",
    "rdot",
    "wdot",
    "sd_udot",
    "sd_vdot",
    "sd_rdot",
    "sd_wdot",
    "sd_f_u",
    "sd_f_v",
    "sd_f_r",
    "sd_f_w",
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    215.0, /* m_u */
    265.0, /* m_v */
    80.0, /* m_r */
    265.0, /* m_w */
    70.0, /* k_u */
    100.0, /* k_uu */
    100.0, /* k_v */
    200.0, /* k_vv */
    100.0, /* k_r */
    100.0, /* k_rr */
    100.0, /* k_w */
    200.0, /* k_ww */
    -5.0, /* W */
    0.05, /* position_noise */
    0.02, /* depth_noise */
    0.017453292519943295, /* heading_noise */
    0.0012217304763960308, /* yaw_rate_noise */
    0.008726646259971648, /* yaw_rate_bias */
    4.848136811095361e-06, /* yaw_rate_bias_walk */
    0.01, /* velocity_noise */
    0.011767979999999999, /* acceleration_noise */
    500.0, /* tau_u_max */
    200.0, /* tau_r_max */
    500.0, /* tau_w_max */
    0.02, /* force_share */
    0.05, /* force_share0 */
    0.0, /* thrust_lag */
    1.0, /* enabled */
    0.0, /* x_m */
    0.0, /* y_m */
    0.0, /* z_m */
    0.0, /* psi_m */
    0.0, /* u_m */
    0.0, /* v_m */
    0.0, /* r_m */
    0.0, /* w_m */
    0.0, /* a_x_m */
    0.0, /* a_y_m */
    0.0, /* a_z_m */
    0.0, /* position_time */
    0.0, /* depth_time */
    0.0, /* heading_time */
    0.0, /* yaw_rate_time */
    0.0, /* velocity_time */
    0.0, /* acceleration_time */
    0.0, /* tau_u */
    0.0, /* tau_r */
    0.0, /* tau_w */
    0.0, /* x */
    0.0, /* y */
    0.0, /* z */
    0.0, /* psi */
    0.0, /* u */
    0.0, /* v */
    0.0, /* r */
    0.0, /* w */
    0.0, /* sd_x */
    0.0, /* sd_y */
    0.0, /* sd_z */
    0.0, /* sd_psi */
    0.0, /* sd_u */
    0.0, /* sd_v */
    0.0, /* sd_r */
    0.0, /* sd_w */
    0.0, /* b_r */
    0.0, /* f_u */
    0.0, /* f_v */
    0.0, /* f_r */
    0.0, /* f_w */
    0.0, /* udot */
    0.0, /* vdot */
    0.0, /* rdot */
    0.0, /* wdot */
    0.0, /* sd_udot */
    0.0, /* sd_vdot */
    0.0, /* sd_rdot */
    0.0, /* sd_wdot */
    0.0, /* sd_f_u */
    0.0, /* sd_f_v */
    0.0, /* sd_f_r */
    0.0, /* sd_f_w */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* m_u */
    0, /* m_v */
    0, /* m_r */
    0, /* m_w */
    0, /* k_u */
    0, /* k_uu */
    0, /* k_v */
    0, /* k_vv */
    0, /* k_r */
    0, /* k_rr */
    0, /* k_w */
    0, /* k_ww */
    0, /* W */
    0, /* position_noise */
    0, /* depth_noise */
    0, /* heading_noise */
    0, /* yaw_rate_noise */
    0, /* yaw_rate_bias */
    0, /* yaw_rate_bias_walk */
    0, /* velocity_noise */
    0, /* acceleration_noise */
    0, /* tau_u_max */
    0, /* tau_r_max */
    0, /* tau_w_max */
    0, /* force_share */
    0, /* force_share0 */
    0, /* thrust_lag */
    1, /* enabled */
    0, /* x_m */
    0, /* y_m */
    0, /* z_m */
    0, /* psi_m */
    0, /* u_m */
    0, /* v_m */
    0, /* r_m */
    0, /* w_m */
    0, /* a_x_m */
    0, /* a_y_m */
    0, /* a_z_m */
    0, /* position_time */
    0, /* depth_time */
    0, /* heading_time */
    0, /* yaw_rate_time */
    0, /* velocity_time */
    0, /* acceleration_time */
    0, /* tau_u */
    0, /* tau_r */
    0, /* tau_w */
    0, /* x */
    0, /* y */
    0, /* z */
    0, /* psi */
    0, /* u */
    0, /* v */
    0, /* r */
    0, /* w */
    0, /* sd_x */
    0, /* sd_y */
    0, /* sd_z */
    0, /* sd_psi */
    0, /* sd_u */
    0, /* sd_v */
    0, /* sd_r */
    0, /* sd_w */
    0, /* b_r */
    0, /* f_u */
    0, /* f_v */
    0, /* f_r */
    0, /* f_w */
    0, /* udot */
    0, /* vdot */
    0, /* rdot */
    0, /* wdot */
    0, /* sd_udot */
    0, /* sd_vdot */
    0, /* sd_rdot */
    0, /* sd_wdot */
    0, /* sd_f_u */
    0, /* sd_f_v */
    0, /* sd_f_r */
    0, /* sd_f_w */
};

/* parameter checks of the Python core (fmu_common/validate.py), in its order,
 * which is that of the value references: CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),
 * CHECK_POSITIVE (> 0), CHECK_NONE (Boolean, Integer) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_POSITIVE, /* m_u */
    CHECK_POSITIVE, /* m_v */
    CHECK_POSITIVE, /* m_r */
    CHECK_POSITIVE, /* m_w */
    CHECK_NONNEGATIVE, /* k_u */
    CHECK_NONNEGATIVE, /* k_uu */
    CHECK_NONNEGATIVE, /* k_v */
    CHECK_NONNEGATIVE, /* k_vv */
    CHECK_NONNEGATIVE, /* k_r */
    CHECK_NONNEGATIVE, /* k_rr */
    CHECK_NONNEGATIVE, /* k_w */
    CHECK_NONNEGATIVE, /* k_ww */
    CHECK_FINITE, /* W */
    CHECK_POSITIVE, /* position_noise */
    CHECK_POSITIVE, /* depth_noise */
    CHECK_POSITIVE, /* heading_noise */
    CHECK_POSITIVE, /* yaw_rate_noise */
    CHECK_NONNEGATIVE, /* yaw_rate_bias */
    CHECK_NONNEGATIVE, /* yaw_rate_bias_walk */
    CHECK_POSITIVE, /* velocity_noise */
    CHECK_POSITIVE, /* acceleration_noise */
    CHECK_NONNEGATIVE, /* tau_u_max */
    CHECK_NONNEGATIVE, /* tau_r_max */
    CHECK_NONNEGATIVE, /* tau_w_max */
    CHECK_NONNEGATIVE, /* force_share */
    CHECK_NONNEGATIVE, /* force_share0 */
    CHECK_NONNEGATIVE, /* thrust_lag */
    CHECK_NONE, /* enabled */
    CHECK_NONE, /* x_m */
    CHECK_NONE, /* y_m */
    CHECK_NONE, /* z_m */
    CHECK_NONE, /* psi_m */
    CHECK_NONE, /* u_m */
    CHECK_NONE, /* v_m */
    CHECK_NONE, /* r_m */
    CHECK_NONE, /* w_m */
    CHECK_NONE, /* a_x_m */
    CHECK_NONE, /* a_y_m */
    CHECK_NONE, /* a_z_m */
    CHECK_NONE, /* position_time */
    CHECK_NONE, /* depth_time */
    CHECK_NONE, /* heading_time */
    CHECK_NONE, /* yaw_rate_time */
    CHECK_NONE, /* velocity_time */
    CHECK_NONE, /* acceleration_time */
    CHECK_NONE, /* tau_u */
    CHECK_NONE, /* tau_r */
    CHECK_NONE, /* tau_w */
    CHECK_NONE, /* x */
    CHECK_NONE, /* y */
    CHECK_NONE, /* z */
    CHECK_NONE, /* psi */
    CHECK_NONE, /* u */
    CHECK_NONE, /* v */
    CHECK_NONE, /* r */
    CHECK_NONE, /* w */
    CHECK_NONE, /* sd_x */
    CHECK_NONE, /* sd_y */
    CHECK_NONE, /* sd_z */
    CHECK_NONE, /* sd_psi */
    CHECK_NONE, /* sd_u */
    CHECK_NONE, /* sd_v */
    CHECK_NONE, /* sd_r */
    CHECK_NONE, /* sd_w */
    CHECK_NONE, /* b_r */
    CHECK_NONE, /* f_u */
    CHECK_NONE, /* f_v */
    CHECK_NONE, /* f_r */
    CHECK_NONE, /* f_w */
    CHECK_NONE, /* udot */
    CHECK_NONE, /* vdot */
    CHECK_NONE, /* rdot */
    CHECK_NONE, /* wdot */
    CHECK_NONE, /* sd_udot */
    CHECK_NONE, /* sd_vdot */
    CHECK_NONE, /* sd_rdot */
    CHECK_NONE, /* sd_wdot */
    CHECK_NONE, /* sd_f_u */
    CHECK_NONE, /* sd_f_v */
    CHECK_NONE, /* sd_f_r */
    CHECK_NONE, /* sd_f_w */
};

#endif
