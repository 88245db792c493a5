/*
 * ThrustAllocationC: the allocation of allocation_fmu/core.py (the controller's tau_u,
 * tau_r, tau_w and the roll and pitch hold's moments as the wrench demand, its weighted
 * pseudo-inverse onto the eight T200 thrusters, scaled as a whole to within F_MAX, eq.
 * (18) inverted) as an FMI 2.0 co-simulation FMU in C: the same ports, parameters, checks
 * and messages as ThrustAllocation, for hosts without Python. The FMI functions are
 * fmi2_cosim.h's.
 */
#include "fmi2Functions.h"
#include "thrustallocation_variables.h"
#include "checks.h"
#include "t200_model.h"

static const int COMMAND[N_THRUSTERS] = {V_V_1, V_V_2, V_V_3, V_V_4,
                                         V_V_5, V_V_6, V_V_7, V_V_8};

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    double B_plus[N_THRUSTERS][6]; /* W^-1 B^T (B W^-1 B^T)^-1 (Fossen 2021, eq. 11.15) */
    double gains[4];               /* k_phi, d_phi, k_theta, d_theta */
    double peak, f_max;            /* V_PEAK, F_MAX */
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

/* Allocation.wrench, .allocate and commands_for on the inputs */
static void publish(Data *d)
{
    double *p = d->r, demand[6], f[N_THRUSTERS], largest = 0.0, share = 1.0;
    int i, j;
    demand[0] = p[V_tau_u];
    demand[1] = 0.0;
    demand[2] = p[V_tau_w];
    demand[3] = -d->gains[0] * p[V_phi] - d->gains[1] * p[V_p];
    demand[4] = -d->gains[2] * p[V_theta] - d->gains[3] * p[V_q];
    demand[5] = p[V_tau_r];
    for (i = 0; i < N_THRUSTERS; i++) {
        double sum = 0.0;
        for (j = 0; j < 6; j++) sum += d->B_plus[i][j] * demand[j];
        f[i] = sum;
        largest = fabs(sum) > largest ? fabs(sum) : largest;
    }
    if (largest > d->f_max) share = d->f_max / largest;
    for (i = 0; i < N_THRUSTERS; i++)
        p[COMMAND[i]] = t200_command_for(share < 1.0 ? f[i] * share : f[i], d->peak, d->f_max);
    p[V_tau_p] = demand[3];
    p[V_tau_q] = demand[4];
    p[V_share] = share;
}

/* AllocationParameters.__post_init__: the field checks, then the added inertias' sign */
static int allocation_check(const double *p, char *why, size_t size)
{
    static const int ADDED[2] = {V_K_pdot, V_M_qdot};
    int i;
    if (check_parameters(p, why, size)) return 1;
    for (i = 0; i < 2; i++)
        if (p[ADDED[i]] > 0.0)
            return parameter_message(why, size, NAMES[ADDED[i]], p[ADDED[i]], "must be <= 0 "
                                     "(Fossen's sign: added mass and damping oppose)");
    return 0;
}

static int model_initialize(Data *d, char *why, size_t size)
{
    const double *p = d->r;
    double B[6][N_THRUSTERS], w_inv[N_THRUSTERS], S[6][6], S_inv[6][6];
    double J_phi = p[V_I_x] - p[V_K_pdot], J_theta = p[V_I_y] - p[V_M_qdot];
    double w = p[V_omega], z = p[V_zeta];
    int i, j, k;
    if (allocation_check(p, why, size)) return 1;
    d->gains[0] = J_phi * w * w;
    d->gains[1] = 2 * z * w * J_phi;
    d->gains[2] = J_theta * w * w;
    d->gains[3] = 2 * z * w * J_theta;
    d->peak = t200_peak();
    d->f_max = t200_thrust(d->peak);
    t200_configuration(B);
    for (k = 0; k < N_THRUSTERS; k++) w_inv[k] = 1.0 / p[V_weight_1 + k];
    for (i = 0; i < 6; i++)
        for (j = 0; j < 6; j++) {
            double sum = 0.0;
            for (k = 0; k < N_THRUSTERS; k++) sum += B[i][k] * w_inv[k] * B[j][k];
            S[i][j] = sum;
        }
    invert6(S, S_inv);
    for (k = 0; k < N_THRUSTERS; k++)
        for (j = 0; j < 6; j++) {
            double sum = 0.0;
            for (i = 0; i < 6; i++) sum += B[i][k] * S_inv[i][j];
            d->B_plus[k][j] = w_inv[k] * sum;
        }
    publish(d);
    return 0;
}

/* ThrustAllocation.step: the commands for the inputs at t, held over [t, t + h] */
static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    (void)h;
    if (check_inputs(d->r, FIRST_INPUT, FIRST_OUTPUT, t, why, size)) return 1;
    publish(d);
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
