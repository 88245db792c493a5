/* Variables of LOSPIDControllerC, value reference = index: written by
 * auv_fmi.packaging.c_model from lospid_fmu.slave_lospidcontroller:LOSPIDController
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef LOSPIDCONTROLLERC_VARIABLES_H
#define LOSPIDCONTROLLERC_VARIABLES_H

#define MODEL_NAME "LOSPIDControllerC"
#define MODEL_GUID "{6c769625-16ba-5df8-900d-4e4acc875fe8}"

enum {
    V_switch_distance,
    V_lookahead,
    V_k_at,
    V_u_max,
    V_kp_u,
    V_ki_u,
    V_kp_psi,
    V_ki_psi,
    V_kd_psi,
    V_kp_z,
    V_ki_z,
    V_kd_z,
    V_integral_limit_u,
    V_integral_limit_psi,
    V_integral_limit_z,
    V_tau_u_max,
    V_tau_r_max,
    V_tau_w_max,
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
    N_VARIABLES
};
#define FIRST_INPUT V_x
#define FIRST_OUTPUT V_tau_u

static const char *const NAMES[N_VARIABLES] = {
    "switch_distance",
    "lookahead",
    "k_at",
    "u_max",
    "kp_u",
    "ki_u",
    "kp_psi",
    "ki_psi",
    "kd_psi",
    "kp_z",
    "ki_z",
    "kd_z",
    "integral_limit_u",
    "integral_limit_psi",
    "integral_limit_z",
    "tau_u_max",
    "tau_r_max",
    "tau_w_max",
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
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    2.0, /* switch_distance */
    1.0, /* lookahead */
    1.0, /* k_at */
    1.5, /* u_max */
    1500.0, /* kp_u */
    200.0, /* ki_u */
    1600.0, /* kp_psi */
    20.0, /* ki_psi */
    600.0, /* kd_psi */
    1500.0, /* kp_z */
    100.0, /* ki_z */
    1500.0, /* kd_z */
    300.0, /* integral_limit_u */
    50.0, /* integral_limit_psi */
    100.0, /* integral_limit_z */
    500.0, /* tau_u_max */
    200.0, /* tau_r_max */
    500.0, /* tau_w_max */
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
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* switch_distance */
    0, /* lookahead */
    0, /* k_at */
    0, /* u_max */
    0, /* kp_u */
    0, /* ki_u */
    0, /* kp_psi */
    0, /* ki_psi */
    0, /* kd_psi */
    0, /* kp_z */
    0, /* ki_z */
    0, /* kd_z */
    0, /* integral_limit_u */
    0, /* integral_limit_psi */
    0, /* integral_limit_z */
    0, /* tau_u_max */
    0, /* tau_r_max */
    0, /* tau_w_max */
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
};

/* parameter checks of the Python core (fmu_common/validate.py), in its order,
 * which is that of the value references: CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),
 * CHECK_POSITIVE (> 0), CHECK_NONE (Boolean, Integer) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_POSITIVE, /* switch_distance */
    CHECK_POSITIVE, /* lookahead */
    CHECK_NONNEGATIVE, /* k_at */
    CHECK_POSITIVE, /* u_max */
    CHECK_NONNEGATIVE, /* kp_u */
    CHECK_NONNEGATIVE, /* ki_u */
    CHECK_NONNEGATIVE, /* kp_psi */
    CHECK_NONNEGATIVE, /* ki_psi */
    CHECK_NONNEGATIVE, /* kd_psi */
    CHECK_NONNEGATIVE, /* kp_z */
    CHECK_NONNEGATIVE, /* ki_z */
    CHECK_NONNEGATIVE, /* kd_z */
    CHECK_POSITIVE, /* integral_limit_u */
    CHECK_POSITIVE, /* integral_limit_psi */
    CHECK_POSITIVE, /* integral_limit_z */
    CHECK_POSITIVE, /* tau_u_max */
    CHECK_POSITIVE, /* tau_r_max */
    CHECK_POSITIVE, /* tau_w_max */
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
};

#endif
