/*
 * ThrustersC: the thruster dynamics of thruster_fmu/core.py (amplitude limit, dead zone,
 * first-order lag, rate limit per axis u, r, w) as an FMI 2.0 co-simulation FMU in C: the
 * same ports, parameters, checks and messages as Thrusters (the pythonfmu FMU), for hosts
 * without Python. doStep(t, h) takes the command held over [t, t + h] and outputs the mean
 * delivered thrust over it. The FMI functions are fmi2_cosim.h's.
 */
#include "fmi2Functions.h"
#include "thrusters_variables.h"
#include "checks.h"
#include "thrusters_model.h"

enum { N_AXES = 3 };
/* per axis u, r, w: lag, amplitude limit, rate limit, dead zone (ThrusterParameters.axis) */
static const int AXIS[N_AXES][4] = {{V_lag_u, V_tau_u_max, V_rate_u_max, V_dead_zone_u},
                                    {V_lag_r, V_tau_r_max, V_rate_r_max, V_dead_zone_r},
                                    {V_lag_w, V_tau_w_max, V_rate_w_max, V_dead_zone_w}};
static const int COMMAND[N_AXES] = {V_tau_u_cmd, V_tau_r_cmd, V_tau_w_cmd};
static const int DELIVERED[N_AXES] = {V_tau_u, V_tau_r, V_tau_w};

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    double delivered[N_AXES]; /* the thrust at the end of the last step */
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

static int model_initialize(Data *d, char *why, size_t size)
{
    int i;
    if (check_parameters(d->r, why, size)) return 1;
    /* an instant axis passes its initial command on, a lagged one starts at rest */
    for (i = 0; i < N_AXES; i++) {
        const double *p = d->r;
        const int *a = AXIS[i];
        d->delivered[i] = 0.0;
        if (p[a[0]] == 0.0 && p[a[2]] == 0.0)
            d->delivered[i] = thrust_limited(p[COMMAND[i]], p[a[1]], p[a[3]]);
        d->r[DELIVERED[i]] = d->delivered[i];
    }
    return 0;
}

/* Thrusters.step: the mean delivered thrust over [t, t + h] */
static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    double *p = d->r;
    double ratio = ceil(h / p[V_h_max] - 1e-9);
    long n = ratio > 1.0 ? (long)ratio : 1, k;
    double dt = h / (double)n;
    int i;
    if (check_inputs(p, FIRST_INPUT, FIRST_OUTPUT, t, why, size)) return 1; /* the commands */
    for (i = 0; i < N_AXES; i++) {
        double lag = p[AXIS[i][0]], rate = p[AXIS[i][2]];
        double target = thrust_limited(p[COMMAND[i]], p[AXIS[i][1]], p[AXIS[i][3]]);
        double x = d->delivered[i], mean;
        if (lag == 0.0 && rate == 0.0) { /* instant: the (limited) command itself */
            d->delivered[i] = p[DELIVERED[i]] = target;
            continue;
        }
        if (rate == 0.0 || (lag > 0.0 && fabs(target - x) <= rate * lag)) {
            /* the lag's rate only falls: the limit cannot bind, no sub-steps needed */
            mean = thrust_lag_step(&x, target, lag, 0.0, h);
        } else {
            double total = 0.0;
            for (k = 0; k < n; k++) total += thrust_lag_step(&x, target, lag, rate, dt);
            mean = total / (double)n;
        }
        d->delivered[i] = x;
        p[DELIVERED[i]] = mean;
    }
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
