/*
 * T200ThrustersC: the BlueROV2 Heavy's eight T200 thrusters of t200_fmu/core.py (the
 * thrust curve eq. (18) of each held command through the motor and propeller dynamics
 * K(s), RK4 in sub-steps <= h_max, the mean thrust over the step by the trapezoidal rule,
 * and their body wrench B f) as an FMI 2.0 co-simulation FMU in C: the same ports,
 * parameters, checks and messages as T200Thrusters, for hosts without Python. The FMI
 * functions are fmi2_cosim.h's.
 */
#include "fmi2Functions.h"
#include "t200thrusters_variables.h"
#include "checks.h"
#include "t200_model.h"

/* K(s) = (b1 s + b0) / (s^3 + a1 s^2 + a2 s + a3) in controllable canonical form */
static const double A1 = 89.0, A2 = 9258.0, A3 = 108700.0, B1 = 6136.0, B0 = 108700.0;
static const int COMMAND[N_THRUSTERS] = {V_V_1, V_V_2, V_V_3, V_V_4,
                                         V_V_5, V_V_6, V_V_7, V_V_8};
static const int THRUST[N_THRUSTERS] = {V_thrust_1, V_thrust_2, V_thrust_3, V_thrust_4,
                                        V_thrust_5, V_thrust_6, V_thrust_7, V_thrust_8};
static const int WRENCH[6] = {V_tau_u, V_tau_v, V_tau_w, V_tau_p, V_tau_q, V_tau_r};

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    double x[N_THRUSTERS][3]; /* K(s)'s states per thruster */
    double B[6][N_THRUSTERS];
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

static int model_initialize(Data *d, char *why, size_t size)
{
    if (check_parameters(d->r, why, size)) return 1;
    memset(d->x, 0, sizeof(d->x)); /* at rest: no thrust */
    t200_configuration(d->B);
    return 0;
}

/* x' = A x + e3 u */
static void motor_rates(const double *x, double u, double *out)
{
    out[0] = x[1];
    out[1] = x[2];
    out[2] = -A3 * x[0] - A2 * x[1] - A1 * x[2] + u;
}

/* Motors.step: the mean thrust of each thruster over [t, t + h], then the wrench */
static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    double *p = d->r, ratio = ceil(h / p[V_h_max] - 1e-9), dt, mean[N_THRUSTERS];
    long n = ratio > 1.0 ? (long)ratio : 1, k;
    int i, j;
    if (check_inputs(p, FIRST_INPUT, FIRST_OUTPUT, t, why, size)) return 1;
    dt = h / (double)n;
    for (i = 0; i < N_THRUSTERS; i++) {
        double u = t200_thrust(p[COMMAND[i]]), *x = d->x[i], total = 0.0;
        double y = B0 * x[0] + B1 * x[1];
        for (k = 0; k < n; k++) {
            double k1[3], k2[3], k3[3], k4[3], z[3], y_next;
            motor_rates(x, u, k1);
            for (j = 0; j < 3; j++) z[j] = x[j] + 0.5 * dt * k1[j];
            motor_rates(z, u, k2);
            for (j = 0; j < 3; j++) z[j] = x[j] + 0.5 * dt * k2[j];
            motor_rates(z, u, k3);
            for (j = 0; j < 3; j++) z[j] = x[j] + dt * k3[j];
            motor_rates(z, u, k4);
            for (j = 0; j < 3; j++)
                x[j] = x[j] + (dt / 6.0) * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            y_next = B0 * x[0] + B1 * x[1];
            total += 0.5 * (y + y_next);
            y = y_next;
        }
        mean[i] = total / (double)n;
        p[THRUST[i]] = mean[i];
    }
    for (j = 0; j < 6; j++) {
        double sum = 0.0;
        for (i = 0; i < N_THRUSTERS; i++) sum += d->B[j][i] * mean[i];
        p[WRENCH[j]] = sum;
    }
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
