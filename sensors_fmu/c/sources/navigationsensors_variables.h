/* Variables of NavigationSensorsC, value reference = index: written by
 * auv_fmi.packaging.c_model from sensors_fmu.slave_navigationsensors:NavigationSensors
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef NAVIGATIONSENSORSC_VARIABLES_H
#define NAVIGATIONSENSORSC_VARIABLES_H

#define MODEL_NAME "NavigationSensorsC"
#define MODEL_GUID "{a0eadaae-96ea-5376-bdeb-d3dc9516e9cc}"

enum {
    V_position_noise,
    V_position_bias,
    V_position_bias_walk,
    V_position_rate,
    V_position_latency,
    V_depth_noise,
    V_depth_bias,
    V_depth_bias_walk,
    V_depth_rate,
    V_depth_latency,
    V_heading_noise,
    V_heading_bias,
    V_heading_bias_walk,
    V_heading_rate,
    V_heading_latency,
    V_yaw_rate_noise,
    V_yaw_rate_bias,
    V_yaw_rate_bias_walk,
    V_yaw_rate_rate,
    V_yaw_rate_latency,
    V_velocity_noise,
    V_velocity_bias,
    V_velocity_bias_walk,
    V_velocity_rate,
    V_velocity_latency,
    V_acceleration_noise,
    V_acceleration_bias,
    V_acceleration_bias_walk,
    V_acceleration_rate,
    V_acceleration_latency,
    V_fix_dropout_start,
    V_fix_dropout_duration,
    V_fix_dropout_period,
    V_seed,
    V_x_true,
    V_y_true,
    V_z_true,
    V_psi_true,
    V_u_true,
    V_v_true,
    V_r_true,
    V_w_true,
    V_udot_true,
    V_vdot_true,
    V_wdot_true,
    V_x,
    V_y,
    V_z,
    V_psi,
    V_u,
    V_v,
    V_r,
    V_w,
    V_a_x,
    V_a_y,
    V_a_z,
    V_position_time,
    V_depth_time,
    V_heading_time,
    V_yaw_rate_time,
    V_velocity_time,
    V_acceleration_time,
    N_VARIABLES
};
#define FIRST_INPUT V_x_true
#define FIRST_OUTPUT V_x

static const char *const NAMES[N_VARIABLES] = {
    "position_noise",
    "position_bias",
    "position_bias_walk",
    "position_rate",
    "position_latency",
    "depth_noise",
    "depth_bias",
    "depth_bias_walk",
    "depth_rate",
    "depth_latency",
    "heading_noise",
    "heading_bias",
    "heading_bias_walk",
    "heading_rate",
    "heading_latency",
    "yaw_rate_noise",
    "yaw_rate_bias",
    "yaw_rate_bias_walk",
    "yaw_rate_rate",
    "yaw_rate_latency",
    "velocity_noise",
    "velocity_bias",
    "velocity_bias_walk",
    "velocity_rate",
    "velocity_latency",
    "acceleration_noise",
    "acceleration_bias",
    "acceleration_bias_walk",
    "acceleration_rate",
    "acceleration_latency",
    "fix_dropout_start",
    "fix_dropout_duration",
    "fix_dropout_period",
    "seed",
    "x_true",
    "y_true",
    "z_true",
    "psi_true",
    "u_true",
    "v_true",
    "r_true",
    "w_true",
    "udot_true",
    "vdot_true",
    "wdot_true",
    "x",
    "y",
    "z",
    "psi",
    "u",
    "v",
    "r",
    "w",
    "a_x",
    "a_y",
    "a_z",
    "position_time",
    "depth_time",
    "heading_time",
    "yaw_rate_time",
    "velocity_time",
    "acceleration_time",
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    0.05, /* position_noise */
    0.0, /* position_bias */
    0.0, /* position_bias_walk */
    5.0, /* position_rate */
    0.0, /* position_latency */
    0.02, /* depth_noise */
    0.0, /* depth_bias */
    0.0, /* depth_bias_walk */
    10.0, /* depth_rate */
    0.0, /* depth_latency */
    0.017453292519943295, /* heading_noise */
    0.0, /* heading_bias */
    0.0, /* heading_bias_walk */
    50.0, /* heading_rate */
    0.0, /* heading_latency */
    0.0012217304763960308, /* yaw_rate_noise */
    0.008726646259971648, /* yaw_rate_bias */
    4.848136811095361e-06, /* yaw_rate_bias_walk */
    100.0, /* yaw_rate_rate */
    0.0, /* yaw_rate_latency */
    0.01, /* velocity_noise */
    0.0, /* velocity_bias */
    0.0, /* velocity_bias_walk */
    5.0, /* velocity_rate */
    0.0, /* velocity_latency */
    0.011767979999999999, /* acceleration_noise */
    0.0, /* acceleration_bias */
    0.0, /* acceleration_bias_walk */
    100.0, /* acceleration_rate */
    0.0, /* acceleration_latency */
    0.0, /* fix_dropout_start */
    0.0, /* fix_dropout_duration */
    0.0, /* fix_dropout_period */
    1.0, /* seed */
    0.0, /* x_true */
    0.0, /* y_true */
    0.0, /* z_true */
    0.0, /* psi_true */
    0.0, /* u_true */
    0.0, /* v_true */
    0.0, /* r_true */
    0.0, /* w_true */
    0.0, /* udot_true */
    0.0, /* vdot_true */
    0.0, /* wdot_true */
    0.0, /* x */
    0.0, /* y */
    0.0, /* z */
    0.0, /* psi */
    0.0, /* u */
    0.0, /* v */
    0.0, /* r */
    0.0, /* w */
    0.0, /* a_x */
    0.0, /* a_y */
    0.0, /* a_z */
    0.0, /* position_time */
    0.0, /* depth_time */
    0.0, /* heading_time */
    0.0, /* yaw_rate_time */
    0.0, /* velocity_time */
    0.0, /* acceleration_time */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* position_noise */
    0, /* position_bias */
    0, /* position_bias_walk */
    0, /* position_rate */
    0, /* position_latency */
    0, /* depth_noise */
    0, /* depth_bias */
    0, /* depth_bias_walk */
    0, /* depth_rate */
    0, /* depth_latency */
    0, /* heading_noise */
    0, /* heading_bias */
    0, /* heading_bias_walk */
    0, /* heading_rate */
    0, /* heading_latency */
    0, /* yaw_rate_noise */
    0, /* yaw_rate_bias */
    0, /* yaw_rate_bias_walk */
    0, /* yaw_rate_rate */
    0, /* yaw_rate_latency */
    0, /* velocity_noise */
    0, /* velocity_bias */
    0, /* velocity_bias_walk */
    0, /* velocity_rate */
    0, /* velocity_latency */
    0, /* acceleration_noise */
    0, /* acceleration_bias */
    0, /* acceleration_bias_walk */
    0, /* acceleration_rate */
    0, /* acceleration_latency */
    0, /* fix_dropout_start */
    0, /* fix_dropout_duration */
    0, /* fix_dropout_period */
    0, /* seed */
    0, /* x_true */
    0, /* y_true */
    0, /* z_true */
    0, /* psi_true */
    0, /* u_true */
    0, /* v_true */
    0, /* r_true */
    0, /* w_true */
    0, /* udot_true */
    0, /* vdot_true */
    0, /* wdot_true */
    0, /* x */
    0, /* y */
    0, /* z */
    0, /* psi */
    0, /* u */
    0, /* v */
    0, /* r */
    0, /* w */
    0, /* a_x */
    0, /* a_y */
    0, /* a_z */
    0, /* position_time */
    0, /* depth_time */
    0, /* heading_time */
    0, /* yaw_rate_time */
    0, /* velocity_time */
    0, /* acceleration_time */
};

#define MODEL_HAS_INTEGERS
static const unsigned char IS_INTEGER[N_VARIABLES] = {
    0, /* position_noise */
    0, /* position_bias */
    0, /* position_bias_walk */
    0, /* position_rate */
    0, /* position_latency */
    0, /* depth_noise */
    0, /* depth_bias */
    0, /* depth_bias_walk */
    0, /* depth_rate */
    0, /* depth_latency */
    0, /* heading_noise */
    0, /* heading_bias */
    0, /* heading_bias_walk */
    0, /* heading_rate */
    0, /* heading_latency */
    0, /* yaw_rate_noise */
    0, /* yaw_rate_bias */
    0, /* yaw_rate_bias_walk */
    0, /* yaw_rate_rate */
    0, /* yaw_rate_latency */
    0, /* velocity_noise */
    0, /* velocity_bias */
    0, /* velocity_bias_walk */
    0, /* velocity_rate */
    0, /* velocity_latency */
    0, /* acceleration_noise */
    0, /* acceleration_bias */
    0, /* acceleration_bias_walk */
    0, /* acceleration_rate */
    0, /* acceleration_latency */
    0, /* fix_dropout_start */
    0, /* fix_dropout_duration */
    0, /* fix_dropout_period */
    1, /* seed */
    0, /* x_true */
    0, /* y_true */
    0, /* z_true */
    0, /* psi_true */
    0, /* u_true */
    0, /* v_true */
    0, /* r_true */
    0, /* w_true */
    0, /* udot_true */
    0, /* vdot_true */
    0, /* wdot_true */
    0, /* x */
    0, /* y */
    0, /* z */
    0, /* psi */
    0, /* u */
    0, /* v */
    0, /* r */
    0, /* w */
    0, /* a_x */
    0, /* a_y */
    0, /* a_z */
    0, /* position_time */
    0, /* depth_time */
    0, /* heading_time */
    0, /* yaw_rate_time */
    0, /* velocity_time */
    0, /* acceleration_time */
};

/* parameter checks of the Python core (fmu_common/validate.py), in its order,
 * which is that of the value references: CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),
 * CHECK_POSITIVE (> 0), CHECK_NONE (Boolean, Integer) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_NONNEGATIVE, /* position_noise */
    CHECK_NONNEGATIVE, /* position_bias */
    CHECK_NONNEGATIVE, /* position_bias_walk */
    CHECK_NONNEGATIVE, /* position_rate */
    CHECK_NONNEGATIVE, /* position_latency */
    CHECK_NONNEGATIVE, /* depth_noise */
    CHECK_NONNEGATIVE, /* depth_bias */
    CHECK_NONNEGATIVE, /* depth_bias_walk */
    CHECK_NONNEGATIVE, /* depth_rate */
    CHECK_NONNEGATIVE, /* depth_latency */
    CHECK_NONNEGATIVE, /* heading_noise */
    CHECK_NONNEGATIVE, /* heading_bias */
    CHECK_NONNEGATIVE, /* heading_bias_walk */
    CHECK_NONNEGATIVE, /* heading_rate */
    CHECK_NONNEGATIVE, /* heading_latency */
    CHECK_NONNEGATIVE, /* yaw_rate_noise */
    CHECK_NONNEGATIVE, /* yaw_rate_bias */
    CHECK_NONNEGATIVE, /* yaw_rate_bias_walk */
    CHECK_NONNEGATIVE, /* yaw_rate_rate */
    CHECK_NONNEGATIVE, /* yaw_rate_latency */
    CHECK_NONNEGATIVE, /* velocity_noise */
    CHECK_NONNEGATIVE, /* velocity_bias */
    CHECK_NONNEGATIVE, /* velocity_bias_walk */
    CHECK_NONNEGATIVE, /* velocity_rate */
    CHECK_NONNEGATIVE, /* velocity_latency */
    CHECK_NONNEGATIVE, /* acceleration_noise */
    CHECK_NONNEGATIVE, /* acceleration_bias */
    CHECK_NONNEGATIVE, /* acceleration_bias_walk */
    CHECK_NONNEGATIVE, /* acceleration_rate */
    CHECK_NONNEGATIVE, /* acceleration_latency */
    CHECK_NONNEGATIVE, /* fix_dropout_start */
    CHECK_NONNEGATIVE, /* fix_dropout_duration */
    CHECK_NONNEGATIVE, /* fix_dropout_period */
    CHECK_NONE, /* seed */
    CHECK_NONE, /* x_true */
    CHECK_NONE, /* y_true */
    CHECK_NONE, /* z_true */
    CHECK_NONE, /* psi_true */
    CHECK_NONE, /* u_true */
    CHECK_NONE, /* v_true */
    CHECK_NONE, /* r_true */
    CHECK_NONE, /* w_true */
    CHECK_NONE, /* udot_true */
    CHECK_NONE, /* vdot_true */
    CHECK_NONE, /* wdot_true */
    CHECK_NONE, /* x */
    CHECK_NONE, /* y */
    CHECK_NONE, /* z */
    CHECK_NONE, /* psi */
    CHECK_NONE, /* u */
    CHECK_NONE, /* v */
    CHECK_NONE, /* r */
    CHECK_NONE, /* w */
    CHECK_NONE, /* a_x */
    CHECK_NONE, /* a_y */
    CHECK_NONE, /* a_z */
    CHECK_NONE, /* position_time */
    CHECK_NONE, /* depth_time */
    CHECK_NONE, /* heading_time */
    CHECK_NONE, /* yaw_rate_time */
    CHECK_NONE, /* velocity_time */
    CHECK_NONE, /* acceleration_time */
};

#endif
