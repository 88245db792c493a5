/*
 * The T200 thruster of t200_fmu/core.py in C, shared by T200ThrustersC and
 * ThrustAllocationC as the Python cores share it: von Benzon et al. (2022)'s thrust curve
 * eq. (18), its peak and inverse (the same operations, so the same bits), and the
 * BlueROV2 Heavy's thruster geometry, B = [d_i; r_i x d_i] (Fossen 2021, eq. 11.2).
 */
#ifndef AUV_FMI_T200_MODEL_H
#define AUV_FMI_T200_MODEL_H

#include <math.h>

#include "linalg.h"

enum { N_THRUSTERS = 8 };
/* eq. (18): the coefficients of V^9, V^7, V^5, V^3, V */
static const double CURVE[5] = {-140.3, 389.9, -404.1, 176.0, 8.9};

/* core.thrust: the steady thrust of command V, clipped to [-1, 1] [N] */
static inline double t200_thrust(double V)
{
    double V2;
    V = -1.0 > V ? -1.0 : V; /* Python's max(-1.0, V), then min(1.0, .) */
    V = V < 1.0 ? V : 1.0;
    V2 = V * V;
    return V * (CURVE[4] + V2 * (CURVE[3] + V2 * (CURVE[2] + V2 * (CURVE[1] + V2 * CURVE[0]))));
}

/* core._peak: the root of F'(V) in [0.5, 1] by bisection to the last bit */
static inline double t200_peak(void)
{
    const double a9 = CURVE[0], a7 = CURVE[1], a5 = CURVE[2], a3 = CURVE[3], a1 = CURVE[4];
    double low = 0.5, high = 1.0;
    for (;;) {
        double middle = 0.5 * (low + high), x = middle * middle;
        if (middle == low || middle == high) return low;
        if (a1 + x * (3 * a3 + x * (5 * a5 + x * (7 * a7 + x * 9 * a9))) > 0.0)
            low = middle;
        else
            high = middle;
    }
}

/* core.command_for: the command in [-V_PEAK, V_PEAK] whose steady thrust is force */
static inline double t200_command_for(double force, double peak, double f_max)
{
    double low = -peak, high = peak;
    int i;
    if (force >= f_max) return peak;
    if (force <= -f_max) return -peak;
    for (i = 0; i < 200; i++) {
        double middle = 0.5 * (low + high);
        if (middle == low || middle == high) break;
        if (t200_thrust(middle) < force)
            low = middle;
        else
            high = middle;
    }
    return fabs(t200_thrust(high) - force) < fabs(t200_thrust(low) - force) ? high : low;
}

/* core.configuration: B (6 x 8), the body wrench (X, Y, Z, K, M, N) of unit thrusts */
static inline void t200_configuration(double B[6][N_THRUSTERS])
{
    static const double HORIZONTAL[3] = {0.156, 0.111, 0.085}, VERTICAL[3] = {0.12, 0.218, 0.0};
    const double pi = 3.141592653589793;
    const double position_angle[N_THRUSTERS] = {0.0, 5.05, 1.91, pi, 0.0, 4.15, 1.01, pi};
    const double direction_angle[4] = {0.0, pi / 2, 3 * pi / 2, pi};
    const double slant[3] = {1.0 / sqrt(2.0), -1.0 / sqrt(2.0), 0.0};
    int i, j;
    for (i = 0; i < N_THRUSTERS; i++) {
        const double *at = i < 4 ? HORIZONTAL : VERTICAL;
        double c = cos(position_angle[i]), s = sin(position_angle[i]), r[3], d[3], m[3];
        r[0] = c * at[0] - s * at[1];
        r[1] = s * at[0] + c * at[1];
        r[2] = at[2];
        if (i < 4) {
            double cd = cos(direction_angle[i]), sd = sin(direction_angle[i]);
            d[0] = cd * slant[0] - sd * slant[1];
            d[1] = sd * slant[0] + cd * slant[1];
            d[2] = slant[2];
        } else {
            d[0] = d[1] = 0.0;
            d[2] = -1.0;
        }
        cross3(r, d, m);
        for (j = 0; j < 3; j++) {
            B[j][i] = d[j];
            B[3 + j][i] = m[j];
        }
    }
}

#endif
