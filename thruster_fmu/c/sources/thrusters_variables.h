/* Variables of ThrustersC, value reference = index: written by
 * auv_fmi.packaging.c_model from thruster_fmu.slave_thrusters:Thrusters
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef THRUSTERSC_VARIABLES_H
#define THRUSTERSC_VARIABLES_H

#define MODEL_NAME "ThrustersC"
#define MODEL_GUID "{46631ade-4da6-56a8-92e1-c79593655459}"

enum {
    V_lag_u,
    V_lag_r,
    V_lag_w,
    V_tau_u_max,
    V_tau_r_max,
    V_tau_w_max,
    V_rate_u_max,
    V_rate_r_max,
    V_rate_w_max,
    V_dead_zone_u,
    V_dead_zone_r,
    V_dead_zone_w,
    V_h_max,
    V_tau_u_cmd,
    V_tau_r_cmd,
    V_tau_w_cmd,
    V_tau_u,
    V_tau_r,
    V_tau_w,
    N_VARIABLES
};
#define FIRST_INPUT V_tau_u_cmd
#define FIRST_OUTPUT V_tau_u

static const char *const NAMES[N_VARIABLES] = {
    "lag_u",
    "lag_r",
    "lag_w",
    "tau_u_max",
    "tau_r_max",
    "tau_w_max",
    "rate_u_max",
    "rate_r_max",
    "rate_w_max",
    "dead_zone_u",
    "dead_zone_r",
    "dead_zone_w",
    "h_max",
    "tau_u_cmd",
    "tau_r_cmd",
    "tau_w_cmd",
    "tau_u",
    "tau_r",
    "tau_w",
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    0.2, /* lag_u */
    0.2, /* lag_r */
    0.2, /* lag_w */
    500.0, /* tau_u_max */
    200.0, /* tau_r_max */
    500.0, /* tau_w_max */
    2000.0, /* rate_u_max */
    800.0, /* rate_r_max */
    2000.0, /* rate_w_max */
    0.0, /* dead_zone_u */
    0.0, /* dead_zone_r */
    0.0, /* dead_zone_w */
    0.001, /* h_max */
    0.0, /* tau_u_cmd */
    0.0, /* tau_r_cmd */
    0.0, /* tau_w_cmd */
    0.0, /* tau_u */
    0.0, /* tau_r */
    0.0, /* tau_w */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* lag_u */
    0, /* lag_r */
    0, /* lag_w */
    0, /* tau_u_max */
    0, /* tau_r_max */
    0, /* tau_w_max */
    0, /* rate_u_max */
    0, /* rate_r_max */
    0, /* rate_w_max */
    0, /* dead_zone_u */
    0, /* dead_zone_r */
    0, /* dead_zone_w */
    0, /* h_max */
    0, /* tau_u_cmd */
    0, /* tau_r_cmd */
    0, /* tau_w_cmd */
    0, /* tau_u */
    0, /* tau_r */
    0, /* tau_w */
};

/* parameter checks of the Python core (fmu_common/validate.py), in its order,
 * which is that of the value references: CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),
 * CHECK_POSITIVE (> 0), CHECK_NONE (Boolean, Integer) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_NONNEGATIVE, /* lag_u */
    CHECK_NONNEGATIVE, /* lag_r */
    CHECK_NONNEGATIVE, /* lag_w */
    CHECK_NONNEGATIVE, /* tau_u_max */
    CHECK_NONNEGATIVE, /* tau_r_max */
    CHECK_NONNEGATIVE, /* tau_w_max */
    CHECK_NONNEGATIVE, /* rate_u_max */
    CHECK_NONNEGATIVE, /* rate_r_max */
    CHECK_NONNEGATIVE, /* rate_w_max */
    CHECK_NONNEGATIVE, /* dead_zone_u */
    CHECK_NONNEGATIVE, /* dead_zone_r */
    CHECK_NONNEGATIVE, /* dead_zone_w */
    CHECK_POSITIVE, /* h_max */
    CHECK_NONE, /* tau_u_cmd */
    CHECK_NONE, /* tau_r_cmd */
    CHECK_NONE, /* tau_w_cmd */
    CHECK_NONE, /* tau_u */
    CHECK_NONE, /* tau_r */
    CHECK_NONE, /* tau_w */
};

#endif
