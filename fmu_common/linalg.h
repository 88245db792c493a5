/*
 * Small dense linear algebra for the C twins whose Python cores use numpy: the cross
 * product and the inverse of a 6 x 6 matrix (the 6-DOF plant's mass matrix, the
 * allocation's B W^-1 B^T). Rounding differs from numpy's (LAPACK, BLAS) in the last bits.
 */
#ifndef AUV_FMI_LINALG_H
#define AUV_FMI_LINALG_H

#include <math.h>

/* out = a x b (out may alias neither) */
static inline void cross3(const double *a, const double *b, double *out)
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* inv = a^-1 by Gauss-Jordan elimination with partial pivoting; a is overwritten. The
 * matrices inverted here are positive definite, so no pivot is 0. */
static inline void invert6(double a[6][6], double inv[6][6])
{
    int i, j, k;
    for (i = 0; i < 6; i++)
        for (j = 0; j < 6; j++) inv[i][j] = i == j ? 1.0 : 0.0;
    for (k = 0; k < 6; k++) {
        int pivot = k;
        double scale;
        for (i = k + 1; i < 6; i++)
            if (fabs(a[i][k]) > fabs(a[pivot][k])) pivot = i;
        for (j = 0; j < 6; j++) {
            double t = a[k][j];
            a[k][j] = a[pivot][j];
            a[pivot][j] = t;
            t = inv[k][j];
            inv[k][j] = inv[pivot][j];
            inv[pivot][j] = t;
        }
        scale = 1.0 / a[k][k];
        for (j = 0; j < 6; j++) {
            a[k][j] *= scale;
            inv[k][j] *= scale;
        }
        for (i = 0; i < 6; i++) {
            double f = a[i][k];
            if (i == k || f == 0.0) continue;
            for (j = 0; j < 6; j++) {
                a[i][j] -= f * a[k][j];
                inv[i][j] -= f * inv[k][j];
            }
        }
    }
}

#endif
