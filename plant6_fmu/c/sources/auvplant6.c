/*
 * AUVPlant6C: the 6-DOF vehicle of plant6_fmu/core.py (Fossen's vectorial model,
 * M nu_r' + C(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau, an irrotational NED current
 * through nu_r) as an FMI 2.0 co-simulation FMU in C: the same ports, parameters, checks,
 * messages and integrator (RK4, sub-steps <= h_max, inputs held) as AUVPlant6, for hosts
 * without Python and for speed. The equations are the core's, term by term (the core
 * cites Fossen's numbers); rounding differs from numpy's in the last bits only
 * (tests/test_plant6_native.py). The FMI functions are fmi2_cosim.h's.
 */
#include "fmi2Functions.h"
#include "auvplant6_variables.h"
#include "checks.h"
#include "linalg.h"

enum { N_STATE = 12 };
/* the state's variables (plant6_fmu.core.STATE_NAMES), their initial values */
static const int STATE[N_STATE] = {V_x, V_y, V_z, V_phi, V_theta, V_psi,
                                   V_u, V_v, V_w, V_p, V_q, V_r};
static const int INITIAL[N_STATE] = {V_x0, V_y0, V_z0, V_phi0, V_theta0, V_psi0,
                                     V_u0, V_v0, V_w0, V_p0, V_q0, V_r0};
static const int TAU[6] = {V_tau_u, V_tau_v, V_tau_w, V_tau_p, V_tau_q, V_tau_r};

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    double state[N_STATE];  /* x y z phi theta psi u v w p q r */
    double M_inv[6][6];     /* (M_RB + M_A)^-1 */
    double r_g[3], r_b[3], I_b[3][3], A1[3], A2[3], linear[6], quadratic[6];
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

/* Vehicle6Parameters.__post_init__ and Plant6Model's checks, in their order */
static int plant6_check(const double *p, char *why, size_t size)
{
    /* the hydrodynamic derivatives, X_udot .. N_rr: Fossen's sign */
    int i;
    if (check_parameters(p, why, size)) return 1;
    for (i = V_X_udot; i <= V_N_rr; i++)
        if (p[i] > 0.0)
            return parameter_message(why, size, NAMES[i], p[i], "must be <= 0 (Fossen's "
                                     "sign: added mass and damping oppose)");
    if (p[V_h_max] <= 0.0 || !isfinite(p[V_h_max]))
        return parameter_message(why, size, NAMES[V_h_max], p[V_h_max],
                                 isfinite(p[V_h_max]) ? "must be > 0" : "is not finite");
    for (i = 0; i < N_STATE; i++)
        if (!isfinite(p[INITIAL[i]]))
            return parameter_message(why, size, NAMES[INITIAL[i]], p[INITIAL[i]],
                                     "is not finite");
    return 0;
}

/* the state's derivatives (Plant6Model.derivatives) for the wrench tau, current c */
static void derivatives(const Data *d, const double *s, const double *tau, const double *c,
                        double *out)
{
    const double *p = d->r;
    const double m = p[V_m], W = p[V_m] * p[V_g], B = p[V_rho] * p[V_g] * p[V_volume];
    double sf = sin(s[3]), cf = cos(s[3]), st = sin(s[4]), ct = cos(s[4]);
    double sp = sin(s[5]), cp = cos(s[5]), tt = st / ct;
    double R[3][3] = {{cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st},
                      {sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf},
                      {-st, ct * sf, ct * cf}};
    const double *nu = s + 6, *omega = s + 9;
    double nu_c[3], nu_r[6], v1[3], v2[3], force[6], rhs[6], t1[3], t2[3], t3[3], a1[3];
    double a2[3], Iv[3], gW, gB, xg, yg, zg, xb, yb, zb;
    int i, j;
    for (i = 0; i < 3; i++) nu_c[i] = R[0][i] * c[0] + R[1][i] * c[1] + R[2][i] * c[2];
    for (i = 0; i < 6; i++) nu_r[i] = nu[i] - (i < 3 ? nu_c[i] : 0.0);
    for (i = 0; i < 3; i++) { v1[i] = nu_r[i]; v2[i] = nu_r[3 + i]; }
    /* C_RB(nu_r) nu_r (3.57): m v2 x v1 - m v2 x (r_g x v2);
     *                        m r_g x (v2 x v1) - (I_b v2) x v2 */
    cross3(v2, v1, t1);
    cross3(d->r_g, v2, t2);
    cross3(v2, t2, t3);
    for (i = 0; i < 3; i++) force[i] = m * t1[i] - m * t3[i];
    cross3(d->r_g, t1, t2);
    for (i = 0; i < 3; i++)
        Iv[i] = d->I_b[i][0] * v2[0] + d->I_b[i][1] * v2[1] + d->I_b[i][2] * v2[2];
    cross3(Iv, v2, t3);
    for (i = 0; i < 3; i++) force[3 + i] = m * t2[i] - t3[i];
    /* C_A(nu_r) nu_r (6.43): -a1 x v2; -a1 x v1 - a2 x v2, a1 = A11 v1, a2 = A22 v2 */
    for (i = 0; i < 3; i++) { a1[i] = d->A1[i] * v1[i]; a2[i] = d->A2[i] * v2[i]; }
    cross3(a1, v2, t1);
    for (i = 0; i < 3; i++) force[i] -= t1[i];
    cross3(a1, v1, t1);
    cross3(a2, v2, t2);
    for (i = 0; i < 3; i++) force[3 + i] -= t1[i] + t2[i];
    /* D(nu_r) nu_r: linear and quadratic */
    for (i = 0; i < 6; i++)
        force[i] += (d->linear[i] + d->quadratic[i] * fabs(nu_r[i])) * nu_r[i];
    /* g(eta) (4.6) */
    xg = d->r_g[0]; yg = d->r_g[1]; zg = d->r_g[2];
    xb = d->r_b[0]; yb = d->r_b[1]; zb = d->r_b[2];
    gW = W; gB = B;
    force[0] += (gW - gB) * st;
    force[1] += -(gW - gB) * ct * sf;
    force[2] += -(gW - gB) * ct * cf;
    force[3] += -(yg * gW - yb * gB) * ct * cf + (zg * gW - zb * gB) * ct * sf;
    force[4] += (zg * gW - zb * gB) * st + (xg * gW - xb * gB) * ct * cf;
    force[5] += -(xg * gW - xb * gB) * ct * sf - (yg * gW - yb * gB) * st;
    for (i = 0; i < 6; i++) rhs[i] = tau[i] - force[i];
    for (i = 0; i < 6; i++) {
        double acc = 0.0;
        for (j = 0; j < 6; j++) acc += d->M_inv[i][j] * rhs[j];
        out[6 + i] = acc;
    }
    /* nu' = nu_r' - (omega x R^T v_c, 0) */
    cross3(omega, nu_c, t1);
    for (i = 0; i < 3; i++) out[6 + i] -= t1[i];
    /* eta' = J(eta) nu (2.40) */
    for (i = 0; i < 3; i++) out[i] = R[i][0] * nu[0] + R[i][1] * nu[1] + R[i][2] * nu[2];
    out[3] = omega[0] + sf * tt * omega[1] + cf * tt * omega[2];
    out[4] = cf * omega[1] - sf * omega[2];
    out[5] = (sf / ct) * omega[1] + (cf / ct) * omega[2];
}

/* AUVPlant6._publish: the outputs at the state, the accelerations for the held inputs */
static void publish(Data *d)
{
    double *p = d->r, rates[N_STATE];
    const double current[3] = {p[V_current_x], p[V_current_y], p[V_current_z]};
    double tau[6];
    int i;
    for (i = 0; i < 6; i++) tau[i] = p[TAU[i]];
    derivatives(d, d->state, tau, current, rates);
    for (i = 0; i < N_STATE; i++) p[STATE[i]] = d->state[i];
    p[V_udot] = rates[6]; p[V_vdot] = rates[7]; p[V_wdot] = rates[8]; p[V_rdot] = rates[11];
}

static int model_initialize(Data *d, char *why, size_t size)
{
    const double *p = d->r;
    double M[6][6], S[3][3];
    const double m = p[V_m];
    int i, j, k;
    if (plant6_check(p, why, size)) return 1;
    for (i = 0; i < N_STATE; i++) d->state[i] = p[INITIAL[i]];
    d->r_g[0] = p[V_x_g]; d->r_g[1] = p[V_y_g]; d->r_g[2] = p[V_z_g];
    d->r_b[0] = p[V_x_b]; d->r_b[1] = p[V_y_b]; d->r_b[2] = p[V_z_b];
    /* S(r_g); I_b = I_g - m S(r_g)^2 (3.37); M = M_RB + M_A (3.44) */
    S[0][0] = S[1][1] = S[2][2] = 0.0;
    S[0][1] = -d->r_g[2]; S[0][2] = d->r_g[1]; S[1][0] = d->r_g[2];
    S[1][2] = -d->r_g[0]; S[2][0] = -d->r_g[1]; S[2][1] = d->r_g[0];
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            double ss = 0.0;
            for (k = 0; k < 3; k++) ss += S[i][k] * S[k][j];
            d->I_b[i][j] = (i == j ? p[V_I_x + i] : 0.0) - m * ss;
        }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            M[i][j] = i == j ? m : 0.0;
            M[i][3 + j] = -m * S[i][j];
            M[3 + i][j] = m * S[i][j];
            M[3 + i][3 + j] = d->I_b[i][j];
        }
    for (i = 0; i < 3; i++) {
        d->A1[i] = -p[V_X_udot + i];
        d->A2[i] = -p[V_K_pdot + i];
        M[i][i] += d->A1[i];
        M[3 + i][3 + i] += d->A2[i];
    }
    invert6(M, d->M_inv);
    for (i = 0; i < 6; i++) {
        d->linear[i] = -p[V_X_u + i];
        d->quadratic[i] = -p[V_X_uu + i];
    }
    publish(d);
    return 0;
}

/* Plant6Model.step: RK4 over [t, t + h] in sub-steps <= h_max, the inputs held */
static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    double *p = d->r, tau[6], current[3], k1[N_STATE], k2[N_STATE], k3[N_STATE];
    double k4[N_STATE], x[N_STATE], y[N_STATE], ratio = ceil(h / p[V_h_max] - 1e-9), dt;
    long n = ratio > 1.0 ? (long)ratio : 1, step;
    int i;
    if (check_inputs(p, FIRST_INPUT, FIRST_OUTPUT, t, why, size)) return 1;
    for (i = 0; i < 6; i++) tau[i] = p[TAU[i]];
    current[0] = p[V_current_x]; current[1] = p[V_current_y]; current[2] = p[V_current_z];
    dt = h / (double)n;
    memcpy(x, d->state, sizeof(x));
    for (step = 0; step < n; step++) {
        derivatives(d, x, tau, current, k1);
        for (i = 0; i < N_STATE; i++) y[i] = x[i] + 0.5 * dt * k1[i];
        derivatives(d, y, tau, current, k2);
        for (i = 0; i < N_STATE; i++) y[i] = x[i] + 0.5 * dt * k2[i];
        derivatives(d, y, tau, current, k3);
        for (i = 0; i < N_STATE; i++) y[i] = x[i] + dt * k3[i];
        derivatives(d, y, tau, current, k4);
        for (i = 0; i < N_STATE; i++)
            x[i] = x[i] + (dt / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    memcpy(d->state, x, sizeof(x));
    publish(d);
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
