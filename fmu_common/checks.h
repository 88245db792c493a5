/*
 * The parameter checks of fmu_common/validate.py (finite, nonnegative, positive) for a C
 * FMU whose variables header lists them (CHECK[N_VARIABLES], written by auv_fmi.packaging.c_model
 * from the Python core's parameter class): run in value-reference order, which is the
 * order the Python core checks them in, with the same messages; and validate.check_inputs.
 * Include after the variables header.
 */
#ifndef AUV_FMI_CHECKS_H
#define AUV_FMI_CHECKS_H

#include <math.h>

#include "pyrepr.h"

/* 0 if every checked parameter in r[] is valid, else 1 with the message of the first
 * that is not in why ("parameter h_max = 0.0 must be > 0") */
static int check_parameters(const double *r, char *why, size_t size)
{
    int i;
    for (i = 0; i < N_VARIABLES; i++) {
        if (CHECK[i] == CHECK_NONE) continue;
        if (!isfinite(r[i])) return parameter_message(why, size, NAMES[i], r[i], "is not finite");
        if (CHECK[i] == CHECK_NONNEGATIVE && r[i] < 0.0)
            return parameter_message(why, size, NAMES[i], r[i], "must be >= 0");
        if (CHECK[i] == CHECK_POSITIVE && r[i] <= 0.0)
            return parameter_message(why, size, NAMES[i], r[i], "must be > 0");
    }
    return 0;
}

/* validate.check_inputs over r[first] .. r[last - 1]: 0 if every one is finite, else 1
 * with the message of the first that is not ("input x_m = nan at t = 0.01 s is not
 * finite") in why */
static int check_inputs(const double *r, int first, int last, double t, char *why,
                        size_t size)
{
    int i;
    for (i = first; i < last; i++)
        if (!isfinite(r[i])) return input_message(why, size, NAMES[i], r[i], t);
    return 0;
}

#endif
