/* Variables of T200ThrustersC, value reference = index: written by
 * auv_fmi.packaging.c_model from t200_fmu.slave_t200thrusters:T200Thrusters
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef T200THRUSTERSC_VARIABLES_H
#define T200THRUSTERSC_VARIABLES_H

#define MODEL_NAME "T200ThrustersC"
#define MODEL_GUID "{9ac2a585-f7aa-5dc2-944a-8ee56b525f4b}"

enum {
    V_h_max,
    V_V_1,
    V_V_2,
    V_V_3,
    V_V_4,
    V_V_5,
    V_V_6,
    V_V_7,
    V_V_8,
    V_thrust_1,
    V_thrust_2,
    V_thrust_3,
    V_thrust_4,
    V_thrust_5,
    V_thrust_6,
    V_thrust_7,
    V_thrust_8,
    V_tau_u,
    V_tau_v,
    V_tau_w,
    V_tau_p,
    V_tau_q,
    V_tau_r,
    N_VARIABLES
};
#define FIRST_INPUT V_V_1
#define FIRST_OUTPUT V_thrust_1

static const char *const NAMES[N_VARIABLES] = {
    "h_max",
    "V_1",
    "V_2",
    "V_3",
    "V_4",
    "V_5",
    "V_6",
    "V_7",
    "V_8",
    "thrust_1",
    "thrust_2",
    "thrust_3",
    "thrust_4",
    "thrust_5",
    "thrust_6",
    "thrust_7",
    "thrust_8",
    "tau_u",
    "tau_v",
    "tau_w",
    "tau_p",
    "tau_q",
    "tau_r",
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    0.001, /* h_max */
    0.0, /* V_1 */
    0.0, /* V_2 */
    0.0, /* V_3 */
    0.0, /* V_4 */
    0.0, /* V_5 */
    0.0, /* V_6 */
    0.0, /* V_7 */
    0.0, /* V_8 */
    0.0, /* thrust_1 */
    0.0, /* thrust_2 */
    0.0, /* thrust_3 */
    0.0, /* thrust_4 */
    0.0, /* thrust_5 */
    0.0, /* thrust_6 */
    0.0, /* thrust_7 */
    0.0, /* thrust_8 */
    0.0, /* tau_u */
    0.0, /* tau_v */
    0.0, /* tau_w */
    0.0, /* tau_p */
    0.0, /* tau_q */
    0.0, /* tau_r */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* h_max */
    0, /* V_1 */
    0, /* V_2 */
    0, /* V_3 */
    0, /* V_4 */
    0, /* V_5 */
    0, /* V_6 */
    0, /* V_7 */
    0, /* V_8 */
    0, /* thrust_1 */
    0, /* thrust_2 */
    0, /* thrust_3 */
    0, /* thrust_4 */
    0, /* thrust_5 */
    0, /* thrust_6 */
    0, /* thrust_7 */
    0, /* thrust_8 */
    0, /* tau_u */
    0, /* tau_v */
    0, /* tau_w */
    0, /* tau_p */
    0, /* tau_q */
    0, /* tau_r */
};

/* parameter checks of the Python core (fmu_common/validate.py), in its order,
 * which is that of the value references: CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),
 * CHECK_POSITIVE (> 0), CHECK_NONE (Boolean, Integer) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_POSITIVE, /* h_max */
    CHECK_NONE, /* V_1 */
    CHECK_NONE, /* V_2 */
    CHECK_NONE, /* V_3 */
    CHECK_NONE, /* V_4 */
    CHECK_NONE, /* V_5 */
    CHECK_NONE, /* V_6 */
    CHECK_NONE, /* V_7 */
    CHECK_NONE, /* V_8 */
    CHECK_NONE, /* thrust_1 */
    CHECK_NONE, /* thrust_2 */
    CHECK_NONE, /* thrust_3 */
    CHECK_NONE, /* thrust_4 */
    CHECK_NONE, /* thrust_5 */
    CHECK_NONE, /* thrust_6 */
    CHECK_NONE, /* thrust_7 */
    CHECK_NONE, /* thrust_8 */
    CHECK_NONE, /* tau_u */
    CHECK_NONE, /* tau_v */
    CHECK_NONE, /* tau_w */
    CHECK_NONE, /* tau_p */
    CHECK_NONE, /* tau_q */
    CHECK_NONE, /* tau_r */
};

#endif
