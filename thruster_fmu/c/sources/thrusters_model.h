/*
 * The thruster model of thruster_fmu/core.py in C: the amplitude limit and dead zone
 * (limited) and one sub-step of the first-order lag with its rate limit (lag_step),
 * shared by ThrustersC and NavigationFilterC (whose thrust_lag is the same lag), as the
 * Python cores share them.
 */
#ifndef AUV_FMI_THRUSTERS_MODEL_H
#define AUV_FMI_THRUSTERS_MODEL_H

#include <math.h>

/* the command after the amplitude limit (0: none) and the dead zone */
static double thrust_limited(double command, double limit, double dead_zone)
{
    if (limit > 0.0) command = command < -limit ? -limit : command > limit ? limit : command;
    if (dead_zone > 0.0 && fabs(command) < dead_zone) return 0.0;
    return command;
}

/* One sub-step of length dt of the lag (time constant lag, 0: none) with the rate limit
 * rate (0: none) toward target from *x: *x becomes the new value, the mean over the
 * sub-step is returned. */
static double thrust_lag_step(double *x, double target, double lag, double rate, double dt)
{
    double free, mean;
    if (lag > 0.0) {
        double a = exp(-dt / lag);
        free = target + (*x - target) * a;
        mean = target + (*x - target) * (lag / dt) * (1.0 - a);
    } else {
        free = mean = target;
    }
    if (rate > 0.0 && fabs(free - *x) > rate * dt) {
        double next = *x + copysign(rate * dt, free - *x);
        mean = 0.5 * (*x + next);
        *x = next;
        return mean;
    }
    *x = free;
    return mean;
}

#endif
