/* Variables of ThrustAllocationC, value reference = index: written by
 * auv_fmi.packaging.c_model from allocation_fmu.slave_thrustallocation:ThrustAllocation
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef THRUSTALLOCATIONC_VARIABLES_H
#define THRUSTALLOCATIONC_VARIABLES_H

#define MODEL_NAME "ThrustAllocationC"
#define MODEL_GUID "{5dcf77f2-739b-59b7-9b63-1c5c00c2b970}"

enum {
    V_omega,
    V_zeta,
    V_I_x,
    V_I_y,
    V_K_pdot,
    V_M_qdot,
    V_weight_1,
    V_weight_2,
    V_weight_3,
    V_weight_4,
    V_weight_5,
    V_weight_6,
    V_weight_7,
    V_weight_8,
    V_tau_u,
    V_tau_r,
    V_tau_w,
    V_phi,
    V_theta,
    V_p,
    V_q,
    V_V_1,
    V_V_2,
    V_V_3,
    V_V_4,
    V_V_5,
    V_V_6,
    V_V_7,
    V_V_8,
    V_tau_p,
    V_tau_q,
    V_share,
    N_VARIABLES
};
#define FIRST_INPUT V_tau_u
#define FIRST_OUTPUT V_V_1

static const char *const NAMES[N_VARIABLES] = {
    "omega",
    "zeta",
    "I_x",
    "I_y",
    "K_pdot",
    "M_qdot",
    "weight_1",
    "weight_2",
    "weight_3",
    "weight_4",
    "weight_5",
    "weight_6",
    "weight_7",
    "weight_8",
    "tau_u",
    "tau_r",
    "tau_w",
    "phi",
    "theta",
    "p",
    "q",
    "V_1",
    "V_2",
    "V_3",
    "V_4",
    "V_5",
    "V_6",
    "V_7",
    "V_8",
    "tau_p",
    "tau_q",
    "share",
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    8.0, /* omega */
    1.0, /* zeta */
    0.26, /* I_x */
    0.23, /* I_y */
    -0.189, /* K_pdot */
    -0.135, /* M_qdot */
    1.0, /* weight_1 */
    1.0, /* weight_2 */
    1.0, /* weight_3 */
    1.0, /* weight_4 */
    1.0, /* weight_5 */
    1.0, /* weight_6 */
    1.0, /* weight_7 */
    1.0, /* weight_8 */
    0.0, /* tau_u */
    0.0, /* tau_r */
    0.0, /* tau_w */
    0.0, /* phi */
    0.0, /* theta */
    0.0, /* p */
    0.0, /* q */
    0.0, /* V_1 */
    0.0, /* V_2 */
    0.0, /* V_3 */
    0.0, /* V_4 */
    0.0, /* V_5 */
    0.0, /* V_6 */
    0.0, /* V_7 */
    0.0, /* V_8 */
    0.0, /* tau_p */
    0.0, /* tau_q */
    1.0, /* share */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* omega */
    0, /* zeta */
    0, /* I_x */
    0, /* I_y */
    0, /* K_pdot */
    0, /* M_qdot */
    0, /* weight_1 */
    0, /* weight_2 */
    0, /* weight_3 */
    0, /* weight_4 */
    0, /* weight_5 */
    0, /* weight_6 */
    0, /* weight_7 */
    0, /* weight_8 */
    0, /* tau_u */
    0, /* tau_r */
    0, /* tau_w */
    0, /* phi */
    0, /* theta */
    0, /* p */
    0, /* q */
    0, /* V_1 */
    0, /* V_2 */
    0, /* V_3 */
    0, /* V_4 */
    0, /* V_5 */
    0, /* V_6 */
    0, /* V_7 */
    0, /* V_8 */
    0, /* tau_p */
    0, /* tau_q */
    0, /* share */
};

/* parameter checks of the Python core (fmu_common/validate.py), in its order,
 * which is that of the value references: CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),
 * CHECK_POSITIVE (> 0), CHECK_NONE (Boolean, Integer) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_POSITIVE, /* omega */
    CHECK_NONNEGATIVE, /* zeta */
    CHECK_POSITIVE, /* I_x */
    CHECK_POSITIVE, /* I_y */
    CHECK_FINITE, /* K_pdot */
    CHECK_FINITE, /* M_qdot */
    CHECK_POSITIVE, /* weight_1 */
    CHECK_POSITIVE, /* weight_2 */
    CHECK_POSITIVE, /* weight_3 */
    CHECK_POSITIVE, /* weight_4 */
    CHECK_POSITIVE, /* weight_5 */
    CHECK_POSITIVE, /* weight_6 */
    CHECK_POSITIVE, /* weight_7 */
    CHECK_POSITIVE, /* weight_8 */
    CHECK_NONE, /* tau_u */
    CHECK_NONE, /* tau_r */
    CHECK_NONE, /* tau_w */
    CHECK_NONE, /* phi */
    CHECK_NONE, /* theta */
    CHECK_NONE, /* p */
    CHECK_NONE, /* q */
    CHECK_NONE, /* V_1 */
    CHECK_NONE, /* V_2 */
    CHECK_NONE, /* V_3 */
    CHECK_NONE, /* V_4 */
    CHECK_NONE, /* V_5 */
    CHECK_NONE, /* V_6 */
    CHECK_NONE, /* V_7 */
    CHECK_NONE, /* V_8 */
    CHECK_NONE, /* tau_p */
    CHECK_NONE, /* tau_q */
    CHECK_NONE, /* share */
};

#endif
