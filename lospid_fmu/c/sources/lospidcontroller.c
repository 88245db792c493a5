/*
 * LOSPIDControllerC: the LOS guidance + PID autopilots of lospid_fmu/core.py (the baseline
 * ARCController is compared with) as an FMI 2.0 co-simulation FMU in C: the same ports,
 * parameters, checks and messages as LOSPIDController (the pythonfmu FMU), for hosts
 * without Python and for fast sweeps of the realistic loop. Each step mirrors
 * LOSPIDController.step, operation by operation, so the two agree to round-off
 * (tests/test_native_lospid.py). Sampling as ARCController's: doStep(t, h) takes the inputs
 * present at t and outputs the thrust for [t, t + h]. The FMI functions are fmi2_cosim.h's.
 */
#include "fmi2Functions.h"
#include "lospidcontroller_variables.h"
#include "checks.h"

static const double PI = 3.141592653589793;

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    double integral[3]; /* surge speed, heading, depth */
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

/* -------------------------------------------------- controller_fmu/guidance.py */
static double wrap(double angle)
{
    double wrapped = fmod(angle + PI, 2.0 * PI);
    if (wrapped <= 0.0) wrapped += 2.0 * PI;
    return wrapped - PI;
}

static double clamp(double value, double low, double high)
{
    return value < low ? low : value > high ? high : value;
}

/* Python's min(a, b) and max(a, b) */
static double py_min(double a, double b) { return b < a ? b : a; }
static double py_max(double a, double b) { return b > a ? b : a; }

/* -------------------------------------------------- lospid_fmu/core.py */
/* LOSPIDParameters.__post_init__ beyond the per-parameter checks */
static int model_initialize(Data *d, char *why, size_t size)
{
    const double *p = d->r;
    if (check_parameters(p, why, size)) return 1;
    if (p[V_kp_u] == 0.0 || p[V_kp_psi] == 0.0 || p[V_kp_z] == 0.0) {
        snprintf(why, size, "parameters kp_u, kp_psi, kp_z must be > 0");
        return 1;
    }
    memset(d->integral, 0, sizeof(d->integral));
    d->r[V_tau_u] = d->r[V_tau_r] = d->r[V_tau_w] = 0.0;
    return 0;
}

/* LOSPIDController.step: the thrust for [t, t + h] from the inputs at t */
static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    double *v = d->r;
    const double *p = d->r;
    double x = v[V_x], y = v[V_y], z = v[V_z], psi = v[V_psi], u = v[V_u], sv = v[V_v];
    double r = v[V_r], w = v[V_w];
    double x_d = v[V_x_d], y_d = v[V_y_d], z_d = v[V_z_d], dx_d = v[V_dx_d];
    double dy_d = v[V_dy_d], dz_d = v[V_dz_d];
    double x_e, y_e, distance, sigma, path, speed, c, s, e_along, e_cross, course_path;
    double course_point, course, u_d, crab, e_psi, errors[3], limits[3], tau_u, tau_r, tau_w;
    int i;
    if (check_inputs(v, FIRST_INPUT, FIRST_OUTPUT, t, why, size)) return 1;
    x_e = x - x_d;
    y_e = y - y_d;
    distance = hypot(x_e, y_e);
    sigma = tanh(pow(distance / p[V_switch_distance], 2.0));
    path = atan2(dy_d, dx_d);
    speed = hypot(dx_d, dy_d);
    c = cos(path);
    s = sin(path);
    e_along = c * x_e + s * y_e;
    e_cross = -s * x_e + c * y_e;
    course_path = path - atan(e_cross / p[V_lookahead]);
    course_point = distance > 0.0 ? atan2(-y_e, -x_e) : psi;
    course = atan2(sigma * sin(course_point) + (1.0 - sigma) * sin(course_path),
                   sigma * cos(course_point) + (1.0 - sigma) * cos(course_path));
    u_d = py_min(p[V_u_max], py_max(0.0, sigma * p[V_u_max]
                                          + (1.0 - sigma) * (speed - p[V_k_at] * e_along)));
    crab = u > 0.05 ? atan2(sv, u) : 0.0;
    e_psi = wrap(course - crab - psi);
    errors[0] = u_d - u;
    errors[1] = e_psi;
    errors[2] = z_d - z;
    limits[0] = p[V_integral_limit_u] / py_max(p[V_ki_u], 1e-12);
    limits[1] = p[V_integral_limit_psi] / py_max(p[V_ki_psi], 1e-12);
    limits[2] = p[V_integral_limit_z] / py_max(p[V_ki_z], 1e-12);
    for (i = 0; i < 3; i++)
        d->integral[i] = clamp(d->integral[i] + errors[i] * h, -limits[i], limits[i]);
    tau_u = p[V_kp_u] * errors[0] + p[V_ki_u] * d->integral[0];
    tau_r = p[V_kp_psi] * e_psi + p[V_ki_psi] * d->integral[1] - p[V_kd_psi] * r;
    tau_w = p[V_kp_z] * errors[2] + p[V_ki_z] * d->integral[2] + p[V_kd_z] * (dz_d - w);
    v[V_tau_u] = clamp(tau_u, -p[V_tau_u_max], p[V_tau_u_max]);
    v[V_tau_r] = clamp(tau_r, -p[V_tau_r_max], p[V_tau_r_max]);
    v[V_tau_w] = clamp(tau_w, -p[V_tau_w_max], p[V_tau_w_max]);
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
