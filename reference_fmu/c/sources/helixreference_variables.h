/* Variables of HelixReferenceC, value reference = index: written by
 * auv_fmi.packaging.c_model from reference_fmu.slave_helixreference:HelixReference
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef HELIXREFERENCEC_VARIABLES_H
#define HELIXREFERENCEC_VARIABLES_H

#define MODEL_NAME "HelixReferenceC"
#define MODEL_GUID "{2a98e63d-fb5d-5f24-b58c-5e306ac31268}"

enum {
    V_radius,
    V_omega,
    V_x_center,
    V_y_center,
    V_z_start,
    V_z_rate,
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
    N_VARIABLES
};
#define FIRST_OUTPUT V_x_d

static const char *const NAMES[N_VARIABLES] = {
    "radius",
    "omega",
    "x_center",
    "y_center",
    "z_start",
    "z_rate",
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
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    10.0, /* radius */
    0.05, /* omega */
    5.0, /* x_center */
    5.0, /* y_center */
    2.0, /* z_start */
    0.1, /* z_rate */
    5.0, /* x_d */
    15.0, /* y_d */
    2.0, /* z_d */
    0.5, /* dx_d */
    -0.0, /* dy_d */
    0.1, /* dz_d */
    -0.0, /* ddx_d */
    -0.025, /* ddy_d */
    0.0, /* ddz_d */
    -0.0012500000000000002, /* dddx_d */
    0.0, /* dddy_d */
    0.0, /* dddz_d */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* radius */
    0, /* omega */
    0, /* x_center */
    0, /* y_center */
    0, /* z_start */
    0, /* z_rate */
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
};

#endif
