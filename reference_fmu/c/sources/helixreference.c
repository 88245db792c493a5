/*
 * HelixReferenceC: the paper's reference X_d(t) = [R sin(omega t) + x_c, R cos(omega t) +
 * y_c, z_0 + c t] (Section IV) and its first three derivatives, in closed form, as an FMI
 * 2.0 co-simulation FMU in C: the same outputs, parameters and messages as HelixReference
 * (reference_fmu/core.py), for hosts without Python. Outputs at the end of every step (and
 * at the start time after initialisation). The FMI functions are fmi2_cosim.h's.
 */
#include "fmi2Functions.h"
#include "helixreference_variables.h"
#include "pyrepr.h"

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

/* Helix.evaluate: position and derivatives at t, in the order x_d ... dddz_d */
static void helix_publish(Data *d, double t)
{
    double *v = d->r, R = v[V_radius], w = v[V_omega];
    double s = sin(w * t), c = cos(w * t);
    v[V_x_d] = R * s + v[V_x_center];
    v[V_y_d] = R * c + v[V_y_center];
    v[V_z_d] = v[V_z_start] + v[V_z_rate] * t;
    v[V_dx_d] = R * w * c;
    v[V_dy_d] = -R * w * s;
    v[V_dz_d] = v[V_z_rate];
    v[V_ddx_d] = -R * w * w * s;
    v[V_ddy_d] = -R * w * w * c;
    v[V_ddz_d] = 0.0;
    v[V_dddx_d] = -R * pow(w, 3.0) * c;
    v[V_dddy_d] = R * pow(w, 3.0) * s;
    v[V_dddz_d] = 0.0;
}

static int model_initialize(Data *d, char *why, size_t size)
{
    int i;
    for (i = 0; i < FIRST_OUTPUT; i++)
        if (!isfinite(d->r[i])) return parameter_message(why, size, NAMES[i], d->r[i],
                                                         "is not finite");
    helix_publish(d, d->start_time);
    return 0;
}

static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    (void)why; (void)size;
    helix_publish(d, t + h);
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
