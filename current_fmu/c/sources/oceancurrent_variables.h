/* Variables of OceanCurrentC, value reference = index: written by
 * auv_fmi.packaging.c_model from current_fmu.slave_oceancurrent:OceanCurrent
 * (python -m auv_fmi.packaging.c_model); do not edit. */
#ifndef OCEANCURRENTC_VARIABLES_H
#define OCEANCURRENTC_VARIABLES_H

#define MODEL_NAME "OceanCurrentC"
#define MODEL_GUID "{abed7d1f-f2bc-5eb0-85a6-cb407409dc01}"

enum {
    V_speed_mean,
    V_speed_sigma,
    V_speed_mu,
    V_speed_min,
    V_speed_max,
    V_direction_mean,
    V_direction_sigma,
    V_direction_mu,
    V_vertical,
    V_seed,
    V_current_x,
    V_current_y,
    V_current_z,
    V_speed,
    V_direction,
    N_VARIABLES
};
#define FIRST_OUTPUT V_current_x

static const char *const NAMES[N_VARIABLES] = {
    "speed_mean",
    "speed_sigma",
    "speed_mu",
    "speed_min",
    "speed_max",
    "direction_mean",
    "direction_sigma",
    "direction_mu",
    "vertical",
    "seed",
    "current_x",
    "current_y",
    "current_z",
    "speed",
    "direction",
};

/* start values (Booleans: 1 true, 0 false) */
static const double STARTS[N_VARIABLES] = {
    0.1, /* speed_mean */
    0.02, /* speed_sigma */
    0.01, /* speed_mu */
    0.0, /* speed_min */
    0.2, /* speed_max */
    0.5235987755982988, /* direction_mean */
    0.1745, /* direction_sigma */
    0.01, /* direction_mu */
    0.0, /* vertical */
    1.0, /* seed */
    0.08660254037844388, /* current_x */
    0.049999999999999996, /* current_y */
    0.0, /* current_z */
    0.1, /* speed */
    0.5235987755982988, /* direction */
};

static const unsigned char IS_BOOLEAN[N_VARIABLES] = {
    0, /* speed_mean */
    0, /* speed_sigma */
    0, /* speed_mu */
    0, /* speed_min */
    0, /* speed_max */
    0, /* direction_mean */
    0, /* direction_sigma */
    0, /* direction_mu */
    0, /* vertical */
    0, /* seed */
    0, /* current_x */
    0, /* current_y */
    0, /* current_z */
    0, /* speed */
    0, /* direction */
};

#define MODEL_HAS_INTEGERS
static const unsigned char IS_INTEGER[N_VARIABLES] = {
    0, /* speed_mean */
    0, /* speed_sigma */
    0, /* speed_mu */
    0, /* speed_min */
    0, /* speed_max */
    0, /* direction_mean */
    0, /* direction_sigma */
    0, /* direction_mu */
    0, /* vertical */
    1, /* seed */
    0, /* current_x */
    0, /* current_y */
    0, /* current_z */
    0, /* speed */
    0, /* direction */
};

/* parameter checks of the Python core (fmu_common/validate.py), in its order,
 * which is that of the value references: CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),
 * CHECK_POSITIVE (> 0), CHECK_NONE (Boolean, Integer) */
enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };
static const unsigned char CHECK[N_VARIABLES] = {
    CHECK_NONNEGATIVE, /* speed_mean */
    CHECK_NONNEGATIVE, /* speed_sigma */
    CHECK_NONNEGATIVE, /* speed_mu */
    CHECK_NONNEGATIVE, /* speed_min */
    CHECK_NONNEGATIVE, /* speed_max */
    CHECK_FINITE, /* direction_mean */
    CHECK_NONNEGATIVE, /* direction_sigma */
    CHECK_NONNEGATIVE, /* direction_mu */
    CHECK_FINITE, /* vertical */
    CHECK_NONE, /* seed */
    CHECK_NONE, /* current_x */
    CHECK_NONE, /* current_y */
    CHECK_NONE, /* current_z */
    CHECK_NONE, /* speed */
    CHECK_NONE, /* direction */
};

#endif
