/* Variables of AUVPlant6C, value reference = index: written by
 * auv_fmi.packaging.c_model from plant6_fmu.slave_auvplant6:AUVPlant6
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef AUVPLANT6C_VARIABLES_H
#define AUVPLANT6C_VARIABLES_H

#define MODEL_NAME "AUVPlant6C"
#define MODEL_GUID "{11969114-4f6f-55b0-8578-64166543bea9}"

enum {
    V_m,
    V_volume,
    V_rho,
    V_g,
    V_x_g,
    V_y_g,
    V_z_g,
    V_x_b,
    V_y_b,
    V_z_b,
    V_I_x,
    V_I_y,
    V_I_z,
    V_X_udot,
    V_Y_vdot,
    V_Z_wdot,
    V_K_pdot,
    V_M_qdot,
    V_N_rdot,
    V_X_u,
    V_Y_v,
    V_Z_w,
    V_K_p,
    V_M_q,
    V_N_r,
    V_X_uu,
    V_Y_vv,
    V_Z_ww,
    V_K_pp,
    V_M_qq,
    V_N_rr,
    V_x0,
    V_y0,
    V_z0,
    V_phi0,
    V_theta0,
    V_psi0,
    V_u0,
    V_v0,
    V_w0,
    V_p0,
    V_q0,
    V_r0,
    V_h_max,
    V_tau_u,
    V_tau_v,
    V_tau_w,
    V_tau_p,
    V_tau_q,
    V_tau_r,
    V_current_x,
    V_current_y,
    V_current_z,
    V_x,
    V_y,
    V_z,
    V_psi,
    V_u,
    V_v,
    V_r,
    V_w,
    V_udot,
    V_vdot,
    V_rdot,
    V_wdot,
    V_phi,
    V_theta,
    V_p,
    V_q,
    N_VARIABLES
};
#define FIRST_INPUT V_tau_u
#define FIRST_OUTPUT V_x

static const char *const NAMES[N_VARIABLES] = {
    "m",
    "volume",
    "rho",
    "g",
    "x_g",
    "y_g",
    "z_g",
    "x_b",
    "y_b",
    "z_b",
    "I_x",
    "I_y",
    "I_z",
    "X_udot",
    "Y_vdot",
    "Z_wdot",
    "K_pdot",
    "M_qdot",
    "N_rdot",
    "X_u",
    "Y_v",
    "Z_w",
    "K_p",
    "M_q",
    "N_r",
    "X_uu",
    "Y_vv",
    "Z_ww",
    "K_pp",
    "M_qq",
    "N_rr",
    "x0",
    "y0",
    "z0",
    "phi0",
    "theta0",
    "psi0",
    "u0",
    "v0",
    "w0",
    "p0",
    "q0",
    "r0",
    "h_max",
    "tau_u",
    "tau_v",
    "tau_w",
    "tau_p",
    "tau_q",
    "tau_r",
    "current_x",
    "current_y",
    "current_z",
    "x",
    "y",
    "z",
    "psi",
    "u",
    "v",
    "r",
    "w",
    "udot",
    "vdot",
    "rdot",
    "wdot",
    "phi",
    "theta",
    "p",
    "q",
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    13.5, /* m */
    0.0134, /* volume */
    1000.0, /* rho */
    9.82, /* g */
    0.0, /* x_g */
    0.0, /* y_g */
    0.0, /* z_g */
    0.0, /* x_b */
    0.0, /* y_b */
    -0.01, /* z_b */
    0.26, /* I_x */
    0.23, /* I_y */
    0.37, /* I_z */
    -6.36, /* X_udot */
    -7.12, /* Y_vdot */
    -18.68, /* Z_wdot */
    -0.189, /* K_pdot */
    -0.135, /* M_qdot */
    -0.222, /* N_rdot */
    -13.7, /* X_u */
    0.0, /* Y_v */
    -33.0, /* Z_w */
    0.0, /* K_p */
    -0.8, /* M_q */
    0.0, /* N_r */
    -141.0, /* X_uu */
    -217.0, /* Y_vv */
    -190.0, /* Z_ww */
    -1.19, /* K_pp */
    -0.47, /* M_qq */
    -1.5, /* N_rr */
    0.0, /* x0 */
    0.0, /* y0 */
    0.0, /* z0 */
    0.0, /* phi0 */
    0.0, /* theta0 */
    0.0, /* psi0 */
    0.0, /* u0 */
    0.0, /* v0 */
    0.0, /* w0 */
    0.0, /* p0 */
    0.0, /* q0 */
    0.0, /* r0 */
    0.001, /* h_max */
    0.0, /* tau_u */
    0.0, /* tau_v */
    0.0, /* tau_w */
    0.0, /* tau_p */
    0.0, /* tau_q */
    0.0, /* tau_r */
    0.0, /* current_x */
    0.0, /* current_y */
    0.0, /* current_z */
    0.0, /* x */
    0.0, /* y */
    0.0, /* z */
    0.0, /* psi */
    0.0, /* u */
    0.0, /* v */
    0.0, /* r */
    0.0, /* w */
    0.0, /* udot */
    0.0, /* vdot */
    0.0, /* rdot */
    0.0, /* wdot */
    0.0, /* phi */
    0.0, /* theta */
    0.0, /* p */
    0.0, /* q */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* m */
    0, /* volume */
    0, /* rho */
    0, /* g */
    0, /* x_g */
    0, /* y_g */
    0, /* z_g */
    0, /* x_b */
    0, /* y_b */
    0, /* z_b */
    0, /* I_x */
    0, /* I_y */
    0, /* I_z */
    0, /* X_udot */
    0, /* Y_vdot */
    0, /* Z_wdot */
    0, /* K_pdot */
    0, /* M_qdot */
    0, /* N_rdot */
    0, /* X_u */
    0, /* Y_v */
    0, /* Z_w */
    0, /* K_p */
    0, /* M_q */
    0, /* N_r */
    0, /* X_uu */
    0, /* Y_vv */
    0, /* Z_ww */
    0, /* K_pp */
    0, /* M_qq */
    0, /* N_rr */
    0, /* x0 */
    0, /* y0 */
    0, /* z0 */
    0, /* phi0 */
    0, /* theta0 */
    0, /* psi0 */
    0, /* u0 */
    0, /* v0 */
    0, /* w0 */
    0, /* p0 */
    0, /* q0 */
    0, /* r0 */
    0, /* h_max */
    0, /* tau_u */
    0, /* tau_v */
    0, /* tau_w */
    0, /* tau_p */
    0, /* tau_q */
    0, /* tau_r */
    0, /* current_x */
    0, /* current_y */
    0, /* current_z */
    0, /* x */
    0, /* y */
    0, /* z */
    0, /* psi */
    0, /* u */
    0, /* v */
    0, /* r */
    0, /* w */
    0, /* udot */
    0, /* vdot */
    0, /* rdot */
    0, /* wdot */
    0, /* phi */
    0, /* theta */
    0, /* p */
    0, /* q */
};

/* parameter checks of the Python core (fmu_common/validate.py), in its order,
 * which is that of the value references: CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),
 * CHECK_POSITIVE (> 0), CHECK_NONE (Boolean, Integer) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_POSITIVE, /* m */
    CHECK_POSITIVE, /* volume */
    CHECK_POSITIVE, /* rho */
    CHECK_POSITIVE, /* g */
    CHECK_FINITE, /* x_g */
    CHECK_FINITE, /* y_g */
    CHECK_FINITE, /* z_g */
    CHECK_FINITE, /* x_b */
    CHECK_FINITE, /* y_b */
    CHECK_FINITE, /* z_b */
    CHECK_POSITIVE, /* I_x */
    CHECK_POSITIVE, /* I_y */
    CHECK_POSITIVE, /* I_z */
    CHECK_FINITE, /* X_udot */
    CHECK_FINITE, /* Y_vdot */
    CHECK_FINITE, /* Z_wdot */
    CHECK_FINITE, /* K_pdot */
    CHECK_FINITE, /* M_qdot */
    CHECK_FINITE, /* N_rdot */
    CHECK_FINITE, /* X_u */
    CHECK_FINITE, /* Y_v */
    CHECK_FINITE, /* Z_w */
    CHECK_FINITE, /* K_p */
    CHECK_FINITE, /* M_q */
    CHECK_FINITE, /* N_r */
    CHECK_FINITE, /* X_uu */
    CHECK_FINITE, /* Y_vv */
    CHECK_FINITE, /* Z_ww */
    CHECK_FINITE, /* K_pp */
    CHECK_FINITE, /* M_qq */
    CHECK_FINITE, /* N_rr */
    CHECK_NONE, /* x0 */
    CHECK_NONE, /* y0 */
    CHECK_NONE, /* z0 */
    CHECK_NONE, /* phi0 */
    CHECK_NONE, /* theta0 */
    CHECK_NONE, /* psi0 */
    CHECK_NONE, /* u0 */
    CHECK_NONE, /* v0 */
    CHECK_NONE, /* w0 */
    CHECK_NONE, /* p0 */
    CHECK_NONE, /* q0 */
    CHECK_NONE, /* r0 */
    CHECK_NONE, /* h_max */
    CHECK_NONE, /* tau_u */
    CHECK_NONE, /* tau_v */
    CHECK_NONE, /* tau_w */
    CHECK_NONE, /* tau_p */
    CHECK_NONE, /* tau_q */
    CHECK_NONE, /* tau_r */
    CHECK_NONE, /* current_x */
    CHECK_NONE, /* current_y */
    CHECK_NONE, /* current_z */
    CHECK_NONE, /* x */
    CHECK_NONE, /* y */
    CHECK_NONE, /* z */
    CHECK_NONE, /* psi */
    CHECK_NONE, /* u */
    CHECK_NONE, /* v */
    CHECK_NONE, /* r */
    CHECK_NONE, /* w */
    CHECK_NONE, /* udot */
    CHECK_NONE, /* vdot */
    CHECK_NONE, /* rdot */
    CHECK_NONE, /* wdot */
    CHECK_NONE, /* phi */
    CHECK_NONE, /* theta */
    CHECK_NONE, /* p */
    CHECK_NONE, /* q */
};

#endif
