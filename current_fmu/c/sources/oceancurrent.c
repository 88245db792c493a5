/*
 * OceanCurrentC: the ocean current of current_fmu/core.py (speed and direction as
 * bounded first-order Gauss-Markov processes, Fossen 2011, discretised exactly per step)
 * as an FMI 2.0 co-simulation FMU in C: the same ports, parameters, checks, messages and
 * random numbers (noise.h, fmu_common/noise.py's generator: stream 0 the speed, 1 the
 * direction) as OceanCurrent, for hosts without Python. Outputs after doStep(t, h): the
 * current at t + h; after initialisation: the mean current. The FMI functions are
 * fmi2_cosim.h's.
 */
#include "fmi2Functions.h"
#include "oceancurrent_variables.h"
#include "checks.h"
#include "noise.h"

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    double speed, direction; /* the processes' values */
    uint64_t streams[2];    /* speed, direction */
} Data;

/* Python's min(max(x, low), high): the first argument unless the other is strictly
 * beyond it */
static double clamp(double x, double low, double high)
{
    x = low > x ? low : x;
    return high < x ? high : x;
}

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

/* OceanCurrent._publish */
static void current_publish(Data *d)
{
    double *p = d->r;
    p[V_speed] = d->speed;
    p[V_direction] = d->direction;
    if (d->speed == 0.0) { /* exactly 0, whatever the direction */
        p[V_current_x] = p[V_current_y] = 0.0;
    } else {
        p[V_current_x] = d->speed * cos(d->direction);
        p[V_current_y] = d->speed * sin(d->direction);
    }
    p[V_current_z] = p[V_vertical];
}

/* CurrentParameters.__post_init__: the field checks, then the cross checks */
static int current_check(const double *p, char *why, size_t size)
{
    static const int SIGMA[2] = {V_speed_sigma, V_direction_sigma};
    static const int MU[2] = {V_speed_mu, V_direction_mu};
    static const char *const NAME[2] = {"speed", "direction"};
    char low[40], high[40];
    int i;
    if (check_parameters(p, why, size)) return 1;
    if (p[V_speed_min] > p[V_speed_max]) {
        snprintf(why, size, "parameter speed_min = %s is above speed_max = %s",
                 py_repr(p[V_speed_min], low, sizeof(low)),
                 py_repr(p[V_speed_max], high, sizeof(high)));
        return 1;
    }
    for (i = 0; i < 2; i++)
        if (p[SIGMA[i]] > 0.0 && p[MU[i]] == 0.0) {
            snprintf(why, size, "parameter %s_mu = 0.0 must be > 0 when %s_sigma > 0 (a "
                     "Gauss-Markov process needs a finite correlation time)", NAME[i], NAME[i]);
            return 1;
        }
    return 0;
}

static int model_initialize(Data *d, char *why, size_t size)
{
    const double *p = d->r;
    int64_t seed = (int64_t)p[V_seed];
    if (current_check(p, why, size)) return 1;
    d->streams[0] = noise_stream_start(seed, 0);
    d->streams[1] = noise_stream_start(seed, 1);
    d->speed = clamp(p[V_speed_mean], p[V_speed_min], p[V_speed_max]);
    d->direction = p[V_direction_mean];
    current_publish(d);
    return 0;
}

/* gauss_markov: one exact step of length h of x' = -mu (x - mean) + w, stationary std sigma */
static double gauss_markov(double value, double mean, double sigma, double mu, double h,
                           uint64_t *stream)
{
    double a = exp(-mu * h);
    value = mean + a * (value - mean);
    if (sigma > 0.0) value += sigma * sqrt(1.0 - a * a) * noise_normal(stream);
    return value;
}

static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    const double *p = d->r;
    double speed;
    (void)t; (void)why; (void)size;
    speed = gauss_markov(d->speed, p[V_speed_mean], p[V_speed_sigma], p[V_speed_mu], h,
                         &d->streams[0]);
    d->speed = clamp(speed, p[V_speed_min], p[V_speed_max]);
    d->direction = gauss_markov(d->direction, p[V_direction_mean], p[V_direction_sigma],
                                p[V_direction_mu], h, &d->streams[1]);
    current_publish(d);
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
