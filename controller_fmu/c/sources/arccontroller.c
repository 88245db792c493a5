/*
 * ARCControllerC: the ARC + backstepping trajectory-tracking controller (arc_core.h) as an
 * FMI 2.0 co-simulation FMU in C99, for hosts without Python. Same ports, parameters,
 * units, derived gains, checks and error messages as ARCController (the pythonfmu FMU of
 * controller_fmu/core.py); its variables are written from that FMU's slave
 * (arccontroller_variables.h). The FMI functions are fmi2_cosim.h's.
 *
 * Sampling (as controller_fmu/slave_arccontroller.py): doStep(t, h) takes the inputs
 * present at t and outputs the thrust for [t, t + h].
 */
#include "fmi2Functions.h"
#include "arc_core.h"

#define MODEL_HAS_BOOLEANS

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    ARCCore core;
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

/* ------------------------------------------------ controller_fmu/design.py: derive */
enum { N_SIGMA_SHARE = 5 };
/* the bounds of SIGMA_SHARE (W, sigma_*), derived as pairs */
static const int SIGMA_LOW[N_SIGMA_SHARE] = {V_sigma_u_min, V_sigma_v_min, V_sigma_r_min,
                                             V_sigma_w_min, V_W_min};
static const int SIGMA_HIGH[N_SIGMA_SHARE] = {V_sigma_u_max, V_sigma_v_max, V_sigma_r_max,
                                              V_sigma_w_max, V_W_max};

/* the derivable parameters still at 0 (bounds of SIGMA_SHARE: only a pair at 0, 0) */
static int pending(const double *p, unsigned char *names)
{
    int i, count = 0;
    for (i = 0; i < FIRST_INPUT; i++) names[i] = DERIVABLE[i] && p[i] == 0.0;
    for (i = 0; i < N_SIGMA_SHARE; i++)
        if (names[SIGMA_LOW[i]] != names[SIGMA_HIGH[i]])
            names[SIGMA_LOW[i]] = names[SIGMA_HIGH[i]] = 0;
    for (i = 0; i < FIRST_INPUT; i++) count += names[i];
    return count;
}

/* every derivable parameter's formula value (design.derived_values) */
static void derived_values(const double *p, double *v)
{
    static const int MASSES[4] = {V_m_u, V_m_v, V_m_r, V_m_w};
    const double c = p[V_current_max];
    const double surge = p[V_k_u] * c + 3.0 * p[V_k_uu] * c * c;
    const double sway = p[V_k_v] * c + 3.0 * p[V_k_vv] * c * c;
    const double drag = surge > sway ? surge : sway; /* Python's max(surge, sway) */
    int i;
    /* PER_MASS: speed-loop gains per unit of the loop's mass */
    v[V_k_us1] = (632.0 / 215.0) * p[V_m_u];
    v[V_k_rs1] = (571.0 / 80.0) * p[V_m_r];
    v[V_k_ws1] = (508.0 / 265.0) * p[V_m_w];
    v[V_k_ub] = (1265.0 / 215.0) * p[V_m_u];
    v[V_k_rb] = (286.0 / 80.0) * p[V_m_r];
    v[V_k_wb] = (20340.0 / 265.0) * p[V_m_w];
    v[V_eps_u] = (12.6 / 215.0) * p[V_m_u];
    v[V_eps_r] = (1429.0 / 80.0) * p[V_m_r];
    v[V_eps_w] = (1.02 / 265.0) * p[V_m_w];
    /* DELTA_SHARE */
    v[V_delta_bound_u] = 0.02 * p[V_tau_u_max];
    v[V_delta_bound_r] = 0.0025 * p[V_tau_r_max];
    v[V_delta_bound_w] = 0.01 * p[V_tau_w_max];
    /* masses start at 0.7, within 0.5 to 1.5 of the nominal */
    for (i = 0; i < 4; i++) {
        v[HAT0[i]] = 0.7 * p[MASSES[i]];
        v[LOW[i]] = 0.5 * p[MASSES[i]];
        v[HIGH[i]] = 1.5 * p[MASSES[i]];
    }
    /* SIGMA_SHARE */
    /* design.current_drag widens sigma_u, sigma_v (CURRENT_BOUNDS) */
    v[V_sigma_u_min] = 0.0 - (0.04 * p[V_tau_u_max] + drag);
    v[V_sigma_u_max] = 0.0 + (0.04 * p[V_tau_u_max] + drag);
    v[V_sigma_v_min] = 0.0 - (0.04 * p[V_tau_u_max] + drag);
    v[V_sigma_v_max] = 0.0 + (0.04 * p[V_tau_u_max] + drag);
    v[V_sigma_r_min] = 0.0 - 0.025 * p[V_tau_r_max];
    v[V_sigma_r_max] = 0.0 + 0.025 * p[V_tau_r_max];
    v[V_sigma_w_min] = 0.0 - 0.02 * p[V_tau_w_max];
    v[V_sigma_w_max] = 0.0 + 0.02 * p[V_tau_w_max];
    v[V_W_min] = p[V_W] - 0.02 * p[V_tau_w_max];
    v[V_W_max] = p[V_W] + 0.02 * p[V_tau_w_max];
    v[V_W_hat0] = p[V_W];
    /* GAMMA0 */
    for (i = 0; i < N_THETA; i++) v[GAMMA0[i]] = 50.0;
    v[V_Gamma0_sigma_r] = 5.0;
    v[V_Gamma0_m_r] = (0.5 * 215.0 / 80.0) * p[V_m_r] / p[V_m_u];
}

/* ------------------------------------------------ controller_fmu/parameters.py: checks */
#define R(k, x) py_repr((x), text[k], 40) /* text of a value, in buffer k */

/* ARCParameters.__post_init__: 0 if valid, else the reason in why */
static int check(const double *p, char *why, size_t size)
{
    char text[3][40];
    int i;
    unsigned char names[FIRST_INPUT];
    double largest;
    for (i = 0; i < FIRST_INPUT; i++) {
        const char *what = NULL;
        if (CHECK[i] == CHECK_NONE) continue;
        if (!isfinite(p[i])) what = "is not finite";
        else if (CHECK[i] == CHECK_NONNEGATIVE && p[i] < 0.0) what = "must be >= 0";
        else if (CHECK[i] == CHECK_POSITIVE && p[i] <= 0.0) what = "must be > 0";
        if (what) return parameter_message(why, size, NAMES[i], p[i], what);
    }
    if (p[V_alpha_u_min] >= p[V_alpha_u_max]) {
        snprintf(why, size, "parameter alpha_u_min = %s must be below alpha_u_max = %s",
                 R(0, p[V_alpha_u_min]), R(1, p[V_alpha_u_max]));
        return 1;
    }
    if (p[V_course_authority] > 1.0) {
        snprintf(why, size, "parameter course_authority = %s must be at most 1 (1: steer "
                 "the heading alone)", R(0, p[V_course_authority]));
        return 1;
    }
    if (p[V_crab_filter_share] >= 1.0) {
        snprintf(why, size, "parameter crab_filter_share = %s must be below 1 (at 1 the "
                 "filter reaches the course zero)", R(0, p[V_crab_filter_share]));
        return 1;
    }
    if (p[V_sideslip_rate_share] > 1.0) {
        snprintf(why, size, "parameter sideslip_rate_share = %s must be at most 1 (1: the "
                 "paper's law)", R(0, p[V_sideslip_rate_share]));
        return 1;
    }
    if (p[V_crab_max] >= 1.5) {
        snprintf(why, size, "parameter crab_max = %s must be below 1.5 rad", R(0, p[V_crab_max]));
        return 1;
    }
    if (pending(p, names)) return 0; /* checked once derived */
    for (i = 0; i < N_THETA; i++) {
        double low = p[LOW[i]], high = p[HIGH[i]], start = p[HAT0[i]];
        const char *name = THETA_NAMES[i];
        if (low > high) {
            snprintf(why, size, "parameter %s_min = %s is above %s_max = %s", name, R(0, low),
                     name, R(1, high));
            return 1;
        }
        if (!(low <= start && start <= high)) {
            snprintf(why, size, "parameter %s_hat0 = %s is outside [%s_min, %s_max] = "
                     "[%s, %s]", name, R(0, start), name, name, R(1, low), R(2, high));
            return 1;
        }
    }
    for (i = 0; i < FIRST_INPUT; i++)
        if (DERIVABLE[i] && CHECK[i] != CHECK_FINITE && p[i] <= 0.0)
            return parameter_message(why, size, NAMES[i], p[i], "must be > 0");
    largest = p[GAMMA0[0]];
    for (i = 1; i < N_THETA; i++) largest = py_max(largest, p[GAMMA0[i]]);
    if (largest > p[V_lambda_M]) {
        snprintf(why, size, "parameter lambda_M = %s is below the largest Gamma0 entry",
                 R(0, p[V_lambda_M]));
        return 1;
    }
    return 0;
}

/* design.derive: the parameters with every pending one replaced by its formula value */
static int derive(double *p, char *why, size_t size)
{
    unsigned char names[FIRST_INPUT];
    double values[FIRST_INPUT];
    size_t used;
    int i;
    if (check(p, why, size)) return 1;
    if (!pending(p, names)) return 0;
    derived_values(p, values);
    for (i = 0; i < FIRST_INPUT; i++)
        if (names[i]) p[i] = values[i];
    if (!check(p, why, size)) return 0;
    used = strlen(why);
    snprintf(why + used, size - used, " (parameters left at 0 are derived from the vehicle "
             "model, docs/controller.md)");
    return 1;
}

/* ------------------------------------------------ slave_arccontroller.py */
static int model_initialize(Data *d, char *why, size_t size)
{
    double p[FIRST_INPUT];
    memcpy(p, d->r, sizeof(p));
    if (derive(p, why, size)) return 1;
    arc_init(&d->core, p, &d->r[FIRST_OUTPUT]);
    return 0;
}

static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    int i;
    for (i = FIRST_INPUT; i < FIRST_OUTPUT; i++)
        if (!isfinite(d->r[i])) return input_message(why, size, NAMES[i], d->r[i], t);
    if (d->core.has_time && !(t > d->core.time)) {
        snprintf(why, size, "the sample at t = %.6g s is not after the previous one at "
                 "t = %.6g s", t, d->core.time);
        return 1;
    }
    arc_step(&d->core, t, h, &d->r[FIRST_INPUT], &d->r[FIRST_INPUT + N_STATE_INPUTS],
             &d->r[V_udot], &d->r[FIRST_OUTPUT]);
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
