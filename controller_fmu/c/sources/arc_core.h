/*
 * The ARC + backstepping controller of the paper's Section III with the corrections of
 * ERRATA.md, in C99: the production twin of the Python core (controller_fmu/core.py,
 * which stays the reference and the readable one), FMI-free. Each function mirrors the
 * Python function of the same name, with its operations in the same order, so the two
 * agree to round-off (tests/test_native_controller.py runs them back to back).
 *
 * Parameters are read from p[], indexed by value reference (arccontroller_variables.h);
 * arc_derive fills the ones left at 0 from the vehicle (controller_fmu/design.py).
 */
#ifndef ARC_CORE_H
#define ARC_CORE_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "arccontroller_variables.h"
#include "pyrepr.h"

#define N_THETA 9
#define N_LINEAR 13
#define N_HELD 3
#define N_STATE_INPUTS 8
#define N_REFERENCE_INPUTS 12
#define TWO_PI (2.0 * 3.14159265358979323846)
#define PI 3.14159265358979323846

/* theta = [m_u, m_v, m_r, m_w, W, sigma_u, sigma_v, sigma_r, sigma_w], eq (26) */
enum { TH_M_U, TH_M_V, TH_M_R, TH_M_W, TH_W, TH_S_U, TH_S_V, TH_S_R, TH_S_W };
static const int HAT0[N_THETA] = {V_m_u_hat0, V_m_v_hat0, V_m_r_hat0, V_m_w_hat0, V_W_hat0,
                                  V_sigma_u_hat0, V_sigma_v_hat0, V_sigma_r_hat0,
                                  V_sigma_w_hat0};
static const int LOW[N_THETA] = {V_m_u_min, V_m_v_min, V_m_r_min, V_m_w_min, V_W_min,
                                 V_sigma_u_min, V_sigma_v_min, V_sigma_r_min, V_sigma_w_min};
static const int HIGH[N_THETA] = {V_m_u_max, V_m_v_max, V_m_r_max, V_m_w_max, V_W_max,
                                  V_sigma_u_max, V_sigma_v_max, V_sigma_r_max, V_sigma_w_max};
static const int GAMMA0[N_THETA] = {V_Gamma0_m_u, V_Gamma0_m_v, V_Gamma0_m_r, V_Gamma0_m_w,
                                    V_Gamma0_W, V_Gamma0_sigma_u, V_Gamma0_sigma_v,
                                    V_Gamma0_sigma_r, V_Gamma0_sigma_w};
static const char *const THETA_NAMES[N_THETA] = {"m_u", "m_v", "m_r", "m_w", "W", "sigma_u",
                                                 "sigma_v", "sigma_r", "sigma_w"};

/* -------------------------------------------------------------- guidance.py */
static double wrap(double angle)
{
    double wrapped = fmod(angle + PI, TWO_PI);
    if (wrapped <= 0.0) wrapped += TWO_PI;
    return wrapped - PI;
}

static double clamp(double value, double low, double high)
{
    return value < low ? low : value > high ? high : value;
}

/* Python's min(a, b) and max(a, b): the first unless the second is smaller / larger */
static double py_min(double a, double b) { return b < a ? b : a; }
static double py_max(double a, double b) { return b > a ? b : a; }

/* regularised sideslip atan2(v, u) of (6), (9) */
static double sideslip(double u, double v, double speed_scale)
{
    double speed2, weight, inv_speed;
    if (u <= 0.0) return 0.0;
    speed2 = u * u + v * v;
    weight = u * u / (u * u + speed_scale * speed_scale);
    inv_speed = 1.0 / sqrt(speed2);
    return atan2(weight * v * inv_speed, weight * u * inv_speed + (1.0 - weight));
}

/* the rate of the regularised sideslip for the accelerations udot, vdot: its exact
 * derivative (chain rule through the blend of the unit vector of (u, v) with the body x
 * axis), no difference quotient */
static double sideslip_rate(double u, double v, double udot, double vdot, double speed_scale)
{
    double u2, n2, n, s2, weight, dweight, cu, cv, dcu, dcv, X, Y, dX, dY;
    if (u <= 0.0) return 0.0;
    u2 = u * u;
    s2 = speed_scale * speed_scale;
    n2 = u2 + v * v;
    n = sqrt(n2);
    weight = u2 / (u2 + s2);
    dweight = 2.0 * u * s2 / ((u2 + s2) * (u2 + s2)) * udot;
    cu = u / n;
    cv = v / n;
    dcu = (v * v * udot - u * v * vdot) / (n2 * n);
    dcv = (u2 * vdot - u * v * udot) / (n2 * n);
    X = weight * cu + (1.0 - weight);
    Y = weight * cv;
    dX = dweight * (cu - 1.0) + weight * dcu;
    dY = dweight * cv + weight * dcv;
    return (X * dY - Y * dX) / (X * X + Y * Y);
}

static double soft_switch(double distance, double switch_distance)
{
    double ratio = distance / switch_distance;
    return tanh(ratio * ratio);
}

static double blend_angles(double weight, double a, double b)
{
    return atan2(weight * sin(a) + (1.0 - weight) * sin(b),
                 weight * cos(a) + (1.0 - weight) * cos(b));
}

static double safe_inverse(double value, double scale)
{
    return value / (value * value + scale * scale);
}

/* course of the path atan2(ydot_d, xdot_d) of (9) and its rate, (20) */
static double path_course(double dx_d, double dy_d, double ddx_d, double ddy_d,
                          double speed_scale, double *rate)
{
    *rate = (ddy_d * dx_d - ddx_d * dy_d)
            / py_max(dx_d * dx_d + dy_d * dy_d, pow(speed_scale, 2.0));
    return atan2(dy_d, dx_d);
}

/* -------------------------------------------------------------- crab.py */
static double steady_sway(double force, double k_v, double k_vv, double v_max)
{
    double magnitude = fabs(force), speed;
    if (k_vv > 0.0)
        speed = 2.0 * magnitude / (k_v + sqrt(k_v * k_v + 4.0 * k_vv * magnitude));
    else if (k_v > 0.0)
        speed = magnitude / k_v;
    else
        speed = v_max;
    return copysign(py_min(speed, v_max), force);
}

static double sway_force(double m_u, double m_v, double v, double v_f, double ur_f,
                         double dvv_f, double tau_f)
{
    return m_v * (v - v_f) / tau_f + m_u * ur_f + dvv_f;
}

static double crab_angle(double speed, double turn_rate, double m_u, double f_v, double k_v,
                         double k_vv, double beta_max)
{
    double v;
    if (speed <= 0.0) return 0.0;
    v = steady_sway(-m_u * speed * turn_rate + f_v, k_v, k_vv, speed * tan(beta_max));
    return atan2(v, speed);
}

static double alos_rate(double e_c, double lookahead, double gain)
{
    return gain * lookahead * e_c / sqrt(lookahead * lookahead + e_c * e_c);
}

static double sideslip_filter_bandwidth(double m_u, double m_v, double k_v, double share,
                                        double limit, double weight, double damping)
{
    double mu = m_u / m_v, a = k_v / m_v, omega, lead, b, x;
    omega = m_u <= m_v ? limit : py_min(limit, share * a / (mu - 1.0));
    /* the largest such omega with the zeros lead s^2 + (a + omega (1 - mu)) s + a omega
     * damped at least `damping` */
    lead = (1.0 - weight * mu) * a;
    if (a + (1.0 - mu) * omega >= 2.0 * damping * sqrt(lead * omega)) return omega;
    b = 2.0 * damping * sqrt(lead);
    x = 2.0 * a / (b + sqrt(b * b - 4.0 * (1.0 - mu) * a));
    return py_min(omega, x * x);
}

/* the look-ahead with the measured sideslip fed back (course_lookahead) */
#define LOOKAHEAD_LOW 0.5
#define LOOKAHEAD_HIGH 1.5
#define LOOKAHEAD_SLOPE 2.5
#define LOOKAHEAD_RATIO 0.8
static double course_lookahead(double lookahead, double m_u, double m_v)
{
    double scale = LOOKAHEAD_LOW + LOOKAHEAD_SLOPE * (m_u / m_v - LOOKAHEAD_RATIO);
    return lookahead * py_min(py_max(scale, LOOKAHEAD_LOW), LOOKAHEAD_HIGH);
}

static double sideslip_weight(double m_u, double m_v, double authority)
{
    return py_min(1.0, (1.0 - authority) * m_v / m_u);
}

/* -------------------------------------------------------------- filters.py */
typedef struct {
    double value, rate, alpha; /* filtered alpha, its rate, input at the previous sample */
    int started;
    double cached_h, phi[4]; /* exp(A h) for the last h */
} CommandFilter;

/* exp(A h) for A = [[0, 1], [-omega^2, -2 zeta omega]] (Cayley-Hamilton) */
static void second_order_transition(double omega, double zeta, double h, double *phi)
{
    double c0, c1, w2 = omega * omega, disc = zeta * zeta - 1.0;
    double l1 = omega * (-zeta), root = sqrt(fabs(disc));
    if (fabs(omega * root * 2.0) < 1e-9 * omega) { /* repeated eigenvalue */
        double e = exp(l1 * h);
        c1 = h * e;
        c0 = (1.0 - l1 * h) * e;
    } else if (disc > 0.0) { /* two real eigenvalues */
        double a1 = omega * (-zeta + root), a2 = omega * (-zeta - root);
        double e1 = exp(a1 * h), e2 = exp(a2 * h);
        c1 = (e1 - e2) / (a1 - a2);
        c0 = (a1 * e2 - a2 * e1) / (a1 - a2);
    } else { /* complex pair -zeta omega +- i omega_d */
        double wd = omega * root, e = exp(l1 * h);
        c1 = e * sin(wd * h) / wd;
        c0 = e * (cos(wd * h) - l1 * sin(wd * h) / wd);
    }
    phi[0] = c0;
    phi[1] = c1;
    phi[2] = -w2 * c1;
    phi[3] = c0 - 2.0 * zeta * omega * c1;
}

/* advance over h with alpha linear since the previous sample; returns alphadot_f */
static double command_filter_update(CommandFilter *f, double alpha, double omega,
                                    double zeta, double h)
{
    double slope, lag, e0, e1;
    if (!f->started || h <= 0.0) {
        if (!f->started) { f->value = alpha; f->rate = 0.0; f->started = 1; }
        f->alpha = alpha;
        return f->rate;
    }
    if (h != f->cached_h) {
        second_order_transition(omega, zeta, h, f->phi);
        f->cached_h = h;
    }
    slope = (alpha - f->alpha) / h;
    lag = 2.0 * zeta * slope / omega;
    e0 = f->value - (f->alpha - lag);
    e1 = f->rate - slope;
    f->value = alpha - lag + f->phi[0] * e0 + f->phi[1] * e1;
    f->rate = slope + f->phi[2] * e0 + f->phi[3] * e1;
    f->alpha = alpha;
    return f->rate;
}

/* H_f(s) = 1 / (tau_f s + 1) of (24): continuous signals first-order hold, thrust held */
static void regression_filter_update(double *linear, double *held, const double *previous,
                                     const double *current, const double *held_in,
                                     double tau_f, double h)
{
    double a = exp(-h / tau_f), b = 1.0 - a, c = 1.0 - tau_f / h * (1.0 - a);
    int i;
    for (i = 0; i < N_LINEAR; i++)
        linear[i] = a * linear[i] + b * previous[i] + c * (current[i] - previous[i]);
    for (i = 0; i < N_HELD; i++) held[i] = a * held[i] + b * held_in[i];
}

/* -------------------------------------------------------------- adaptation.py */
/* phi_f (9 x 4, row-major) and v_f of (24)-(27) */
static void regression(const double *lin_f, const double *lin, const double *held_f,
                       double tau_f, double phi[N_THETA][4], double v_f[4])
{
    double udot = (lin[0] - lin_f[0]) / tau_f, vdot = (lin[1] - lin_f[1]) / tau_f;
    double rdot = (lin[2] - lin_f[2]) / tau_f, wdot = (lin[3] - lin_f[3]) / tau_f;
    double vr = lin_f[4], ur = lin_f[5], uv = lin_f[6], c = lin_f[7], s = lin_f[8];
    const double column[4][N_THETA] = { /* eq (27): surge, sway, yaw, heave */
        {udot, -vr, 0.0, 0.0, 0.0, -c, -s, 0.0, 0.0},
        {ur, vdot, 0.0, 0.0, 0.0, s, -c, 0.0, 0.0},
        {-uv, uv, rdot, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0},
        {0.0, 0.0, 0.0, wdot, -1.0, 0.0, 0.0, 0.0, -1.0}};
    int i, j;
    for (i = 0; i < N_THETA; i++)
        for (j = 0; j < 4; j++) phi[i][j] = column[j][i];
    v_f[0] = -lin_f[9] + held_f[0]; /* eq (25) */
    v_f[1] = -lin_f[10];
    v_f[2] = -lin_f[11] + held_f[1];
    v_f[3] = -lin_f[12] + held_f[2];
}

/* largest eigenvalue of the symmetric G (cyclic Jacobi) */
static double lambda_max(double G[N_THETA][N_THETA])
{
    double a[N_THETA][N_THETA], best;
    int i, j, k, sweep;
    memcpy(a, G, sizeof(a));
    for (sweep = 0; sweep < 50; sweep++) {
        double off = 0.0;
        for (i = 0; i < N_THETA; i++)
            for (j = i + 1; j < N_THETA; j++) off += a[i][j] * a[i][j];
        if (off < 1e-30) break;
        for (i = 0; i < N_THETA; i++)
            for (j = i + 1; j < N_THETA; j++) {
                double theta, t, c, s;
                if (a[i][j] == 0.0) continue;
                theta = (a[j][j] - a[i][i]) / (2.0 * a[i][j]);
                t = copysign(1.0, theta) / (fabs(theta) + sqrt(theta * theta + 1.0));
                c = 1.0 / sqrt(t * t + 1.0);
                s = t * c;
                for (k = 0; k < N_THETA; k++) { /* columns i, j */
                    double aki = a[k][i], akj = a[k][j];
                    a[k][i] = c * aki - s * akj;
                    a[k][j] = s * aki + c * akj;
                }
                for (k = 0; k < N_THETA; k++) { /* rows i, j */
                    double aik = a[i][k], ajk = a[j][k];
                    a[i][k] = c * aik - s * ajk;
                    a[j][k] = s * aik + c * ajk;
                }
            }
    }
    best = a[0][0];
    for (i = 1; i < N_THETA; i++) best = py_max(best, a[i][i]);
    return best;
}

/* solve A X = B for X (4 x 4 A, 4 x 9 B, in place), Gaussian elimination, partial pivoting */
static void solve4(double A[4][4], double B[4][N_THETA])
{
    int i, j, k, pivot;
    for (k = 0; k < 4; k++) {
        pivot = k;
        for (i = k + 1; i < 4; i++)
            if (fabs(A[i][k]) > fabs(A[pivot][k])) pivot = i;
        if (pivot != k) {
            double tmp;
            for (j = 0; j < 4; j++) { tmp = A[k][j]; A[k][j] = A[pivot][j]; A[pivot][j] = tmp; }
            for (j = 0; j < N_THETA; j++) { tmp = B[k][j]; B[k][j] = B[pivot][j]; B[pivot][j] = tmp; }
        }
        for (i = k + 1; i < 4; i++) {
            double factor = A[i][k] / A[k][k];
            for (j = k; j < 4; j++) A[i][j] -= factor * A[k][j];
            for (j = 0; j < N_THETA; j++) B[i][j] -= factor * B[k][j];
        }
    }
    for (k = 3; k >= 0; k--) {
        for (j = 0; j < N_THETA; j++) {
            double sum = B[k][j];
            for (i = k + 1; i < 4; i++) sum -= A[k][i] * B[i][j];
            B[k][j] = sum / A[k][k];
        }
    }
}

typedef struct {
    double theta[N_THETA], low[N_THETA], high[N_THETA];
    double Gamma[N_THETA][N_THETA];
    int frozen;
} RLSEstimator;

/* one sample of (28)-(32): exact discrete covariance update, projection, clip (P1, 33) */
static void rls_update(RLSEstimator *e, double phi[N_THETA][4], const double v_f[4],
                       double h, double mu, double kappa, double lambda_M)
{
    double G_phi[N_THETA][4], info[4][4], sigma_p[4], zeta[N_THETA], trace_G = 0.0, n;
    int i, j, k;
    for (i = 0; i < N_THETA; i++)
        for (j = 0; j < 4; j++) {
            double sum = 0.0;
            for (k = 0; k < N_THETA; k++) sum += e->Gamma[i][k] * phi[k][j];
            G_phi[i][j] = sum;
        }
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            double sum = 0.0;
            for (k = 0; k < N_THETA; k++) sum += phi[k][i] * G_phi[k][j];
            info[i][j] = sum;
        }
    n = 1.0 + kappa * (info[0][0] + info[1][1] + info[2][2] + info[3][3]);
    for (j = 0; j < 4; j++) { /* prediction error (28) */
        double sum = 0.0;
        for (k = 0; k < N_THETA; k++) sum += phi[k][j] * e->theta[k];
        sigma_p[j] = sum - v_f[j];
    }
    for (i = 0; i < N_THETA; i++) { /* (29) */
        double sum = 0.0;
        for (j = 0; j < 4; j++) sum += phi[i][j] * sigma_p[j];
        zeta[i] = -sum / n;
    }
    for (i = 0; i < N_THETA; i++) trace_G += e->Gamma[i][i];
    e->frozen = !(trace_G <= lambda_M || lambda_max(e->Gamma) <= lambda_M);
    if (!e->frozen) { /* (30) */
        double A[4][4], gain[4][N_THETA], G[N_THETA][N_THETA];
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++) A[i][j] = (i == j ? n / h : 0.0) + info[i][j];
        for (i = 0; i < 4; i++)
            for (j = 0; j < N_THETA; j++) gain[i][j] = G_phi[j][i];
        solve4(A, gain);
        for (i = 0; i < N_THETA; i++)
            for (j = 0; j < N_THETA; j++) {
                double sum = 0.0;
                for (k = 0; k < 4; k++) sum += G_phi[i][k] * gain[k][j];
                G[i][j] = e->Gamma[i][j] - sum + (h * mu) * e->Gamma[i][j];
            }
        for (i = 0; i < N_THETA; i++)
            for (j = 0; j < N_THETA; j++) e->Gamma[i][j] = 0.5 * (G[i][j] + G[j][i]);
    }
    for (i = 0; i < N_THETA; i++) { /* (31)-(32): theta + Proj(h Gamma zeta), clipped */
        double step = 0.0, value;
        for (k = 0; k < N_THETA; k++) step += e->Gamma[i][k] * zeta[k];
        step *= h;
        if ((e->theta[i] >= e->high[i] && step > 0.0) || (e->theta[i] <= e->low[i] && step < 0.0))
            step = 0.0;
        value = e->theta[i] + step;
        e->theta[i] = py_min(py_max(value, e->low[i]), e->high[i]);
    }
}

/* -------------------------------------------------------------- bandwidth.py */
#define NYQUIST_SHARE 0.6
#define AUTHORITY_MARGIN 2.0

typedef struct {
    double period, omega_max, omega_n[3], lam[3], filter_omega, course_authority;
    int heading_law;
    double crab_filter_max;
} LoopDesign;

static double natural_frequency(double k_pos, double k_s1, double k_b, double mass)
{
    return sqrt((k_pos * k_s1 + k_b) / mass);
}

/* the gain crossover of the loop's open loop omega_n^2 / (s (s + 2 zeta omega_n)) */
static double crossover(double k_pos, double k_s1, double k_b, double mass)
{
    double omega_n = natural_frequency(k_pos, k_s1, k_b, mass);
    double zeta = (k_pos + k_s1 / mass) / (2.0 * omega_n), z2 = zeta * zeta;
    return omega_n * sqrt(sqrt(1.0 + 4.0 * z2 * z2) - 2.0 * z2);
}

static double loop_phase(double omega, double period, double delay, double lag)
{
    return omega * (0.5 * period + delay) + atan(omega * lag);
}

/* the omega where omega (period / 2 + delay) + atan(omega lag) = budget, by bisection */
static double phase_bandwidth(double period, double delay, double lag, double budget)
{
    double low = 0.0, high = 1.0, middle;
    int i;
    while (loop_phase(high, period, delay, lag) < budget) high *= 2.0;
    for (i = 0; i < 60; i++) {
        middle = 0.5 * (low + high);
        if (loop_phase(middle, period, delay, lag) < budget) low = middle;
        else high = middle;
    }
    return low;
}

/* the loop settings for the derived parameters p sampled at period (design) */
static LoopDesign loop_design(const double *p, double period)
{
    LoopDesign d;
    double omega_c[3], a;
    int i;
    d.period = period;
    d.omega_max = phase_bandwidth(period, p[V_input_delay], p[V_thrust_lag], p[V_phase_budget]);
    d.omega_n[0] = natural_frequency(p[V_k_rho], p[V_k_us1], p[V_k_ub], p[V_m_u]);
    d.omega_n[1] = natural_frequency(p[V_k_gamma], p[V_k_rs1], p[V_k_rb], p[V_m_r]);
    d.omega_n[2] = natural_frequency(p[V_k_z], p[V_k_ws1], p[V_k_wb], p[V_m_w]);
    omega_c[0] = crossover(p[V_k_rho], p[V_k_us1], p[V_k_ub], p[V_m_u]);
    omega_c[1] = crossover(p[V_k_gamma], p[V_k_rs1], p[V_k_rb], p[V_m_r]);
    omega_c[2] = crossover(p[V_k_z], p[V_k_ws1], p[V_k_wb], p[V_m_w]);
    for (i = 0; i < 3; i++) d.lam[i] = py_min(1.0, d.omega_max / omega_c[i]);
    d.filter_omega = py_min(p[V_filter_omega], NYQUIST_SHARE * PI / period);
    a = p[V_k_v] / p[V_m_v]; /* the sway pole at v = 0 */
    d.course_authority = py_min(1.0, py_max(p[V_course_authority],
                                            AUTHORITY_MARGIN * a / d.omega_max));
    d.heading_law = p[V_velocity_noise] > 0.0 && p[V_acceleration_inputs] == 0.0;
    d.crab_filter_max = p[V_crab_filter_max];
    if (d.heading_law)
        d.crab_filter_max = py_max(d.crab_filter_max, 2.0 * d.lam[1] * d.omega_n[1]);
    return d;
}

/* the parameters with each axis's loop gains scaled by its lambda (scaled) */
static void loop_scaled(double *p, const LoopDesign *d)
{
    static const int GAINS[3][3] = {{V_k_rho, V_k_us1, V_k_ub}, {V_k_gamma, V_k_rs1, V_k_rb},
                                    {V_k_z, V_k_ws1, V_k_wb}};
    int i;
    for (i = 0; i < 3; i++) {
        double lam = d->lam[i];
        if (lam < 1.0) {
            p[GAINS[i][0]] = lam * p[GAINS[i][0]];
            p[GAINS[i][1]] = lam * p[GAINS[i][1]];
            p[GAINS[i][2]] = lam * lam * p[GAINS[i][2]];
        }
    }
}

/* -------------------------------------------------------------- conditioning.py */
typedef struct {
    double k_pos, k_depth, k_psi, k_nu[3];
    int active, started;
    double state[N_STATE_INPUTS];
} Conditioning;

static double steady_gain(double process, double noise)
{
    double q2, r2, predicted;
    if (noise <= 0.0) return 1.0;
    q2 = process * process;
    r2 = noise * noise;
    predicted = 0.5 * (q2 + sqrt(q2 * q2 + 4.0 * q2 * r2));
    return predicted / (predicted + r2);
}

static void conditioning_init(Conditioning *c, const double *p, double period)
{
    double accel[3], T = period;
    int i;
    accel[0] = p[V_delta_bound_u] / p[V_m_u];
    accel[1] = p[V_delta_bound_u] / p[V_m_v];
    accel[2] = p[V_delta_bound_w] / p[V_m_w];
    memset(c, 0, sizeof(*c));
    c->k_pos = steady_gain(p[V_velocity_noise] * T, p[V_position_noise]);
    c->k_depth = steady_gain(p[V_velocity_noise] * T, p[V_depth_noise]);
    c->k_psi = steady_gain(p[V_yaw_rate_noise] * T, p[V_heading_noise]);
    for (i = 0; i < 3; i++) c->k_nu[i] = steady_gain(accel[i] * T, p[V_velocity_noise]);
    c->active = p[V_position_noise] > 0.0 || p[V_depth_noise] > 0.0
                || p[V_heading_noise] > 0.0 || p[V_velocity_noise] > 0.0;
}

static double correct(double predicted, double measured, double gain)
{
    return gain == 1.0 ? measured : predicted + gain * (measured - predicted);
}

/* the conditioned state for the guidance (s measured, dt since the last sample; acc: the
 * accelerations udot, vdot, wdot that predict the velocities, or NULL) */
static void conditioning_update(Conditioning *c, const double *s, const double *acc, double dt,
                                double *out)
{
    double x = s[0], y = s[1], z = s[2], psi = s[3], u = s[4], v = s[5], r = s[6], w = s[7];
    double cx, cy, cz, cpsi, cu, cv, cw, co, sn, px, py, pz, ppsi, psi_c;
    int i;
    if (!c->active) { memcpy(out, s, N_STATE_INPUTS * sizeof(double)); return; }
    if (!c->started || dt <= 0.0) {
        memcpy(c->state, s, sizeof(c->state));
        c->started = 1;
        memcpy(out, c->state, sizeof(c->state));
        return;
    }
    cx = c->state[0]; cy = c->state[1]; cz = c->state[2]; cpsi = c->state[3];
    cu = c->state[4]; cv = c->state[5]; cw = c->state[7];
    co = cos(psi);
    sn = sin(psi);
    px = cx + dt * (u * co - v * sn);
    py = cy + dt * (u * sn + v * co);
    pz = cz + dt * w;
    ppsi = cpsi + dt * r;
    psi_c = c->k_psi == 1.0 ? psi : ppsi + c->k_psi * remainder(psi - ppsi, TWO_PI);
    c->state[0] = correct(px, x, c->k_pos);
    c->state[1] = correct(py, y, c->k_pos);
    c->state[2] = correct(pz, z, c->k_depth);
    c->state[3] = psi_c;
    if (acc) { /* the velocities predicted with the accelerations: no lag */
        cu = cu + dt * acc[0];
        cv = cv + dt * acc[1];
        cw = cw + dt * acc[2];
    }
    c->state[4] = correct(cu, u, c->k_nu[0]);
    c->state[5] = correct(cv, v, c->k_nu[1]);
    c->state[6] = r;
    c->state[7] = correct(cw, w, c->k_nu[2]);
    for (i = 0; i < N_STATE_INPUTS; i++) out[i] = c->state[i];
}

/* -------------------------------------------------------------- core.py */
typedef struct {
    double base[FIRST_INPUT]; /* the derived parameters */
    double p[FIRST_INPUT]; /* those in use: scaled for the loop from the first sample on */
    int configured;
    LoopDesign loop;
    Conditioning conditioning;
    RLSEstimator rls;
    double span[N_THETA];
    CommandFilter filters[3];
    double reg_linear[N_LINEAR], reg_held[N_HELD]; /* filtered signals */
    double signals[N_LINEAR]; /* regression signals at the previous sample */
    int has_signals, has_time;
    double time, beta; /* time and sideslip of the previous sample */
    double weight, beta_ff, beta_lp, beta_i, beta_i_rate; /* crab angle, controller_fmu.crab */
    double f_v_lp; /* the low-passed sway force (acceleration inputs) */
    double applied[3]; /* thrust held since the previous sample */
} ARCCore;

typedef struct {
    double stage, rho_e, gamma_e, z_e, x_eb, alpha_u, alpha_r, alpha_w, beta, e_c;
} Objectives;

/* the controller's outputs, in the order of the variables tau_u ... e_w */
enum { O_TAU_U, O_TAU_R, O_TAU_W, O_THETA, O_STAGE = O_THETA + N_THETA, O_RHO_E, O_GAMMA_E,
       O_Z_E, O_E_U, O_E_R, O_E_W, N_OUTPUTS };
/* the optional inputs udot, vdot, rdot, wdot, f_u, f_v, f_r, f_w (ESTIMATE_INPUTS) */
enum { E_UDOT, E_VDOT, E_RDOT, E_WDOT, E_F_U, E_F_V, E_F_R, E_F_W };

static void arc_init(ARCCore *core, const double *p, double *out)
{
    int i;
    memset(core, 0, sizeof(*core));
    memcpy(core->base, p, sizeof(core->base));
    memcpy(core->p, p, sizeof(core->p));
    for (i = 0; i < N_THETA; i++) {
        core->rls.theta[i] = p[HAT0[i]];
        core->rls.low[i] = p[LOW[i]];
        core->rls.high[i] = p[HIGH[i]];
        core->rls.Gamma[i][i] = p[GAMMA0[i]];
        core->span[i] = p[HIGH[i]] - p[LOW[i]];
    }
    core->weight = 1.0;
    for (i = 0; i < 3; i++) core->filters[i].cached_h = -1.0;
    for (i = 0; i < N_OUTPUTS; i++) out[i] = 0.0;
    for (i = 0; i < N_THETA; i++) out[O_THETA + i] = core->rls.theta[i];
    out[O_STAGE] = 1.0;
}

/* the loop settings for the design period (_configure) */
static void arc_configure(ARCCore *core, double period)
{
    int i;
    core->loop = loop_design(core->base, period);
    memcpy(core->p, core->base, sizeof(core->p));
    loop_scaled(core->p, &core->loop);
    for (i = 0; i < 3; i++) core->filters[i].cached_h = -1.0;
    conditioning_init(&core->conditioning, core->p, period);
    core->configured = 1;
}

/* the look-ahead in use with the acceleration inputs (lookahead) */
static double lookahead_now(const ARCCore *core)
{
    return course_lookahead(core->p[V_lookahead], core->rls.theta[TH_M_U],
                            core->rls.theta[TH_M_V]);
}

/* the upper bound of alpha_u: alpha_u_max, and in the approach stage (weight sigma) the
 * speed at which the Munk moment |m_u - m_v| u |v| of the estimated masses and the sway v
 * takes munk_share of tau_r_max (approach_speed_limit) */
static double approach_speed_limit(const ARCCore *core, double v, double sigma)
{
    const double *p = core->p;
    double moment = p[V_munk_share] * p[V_tau_r_max];
    double arm = fabs(core->rls.theta[TH_M_U] - core->rls.theta[TH_M_V]) * fabs(v);
    if (moment <= 0.0 || sigma <= 0.0 || arm * p[V_alpha_u_max] <= moment)
        return p[V_alpha_u_max];
    return sigma * (moment / arm) + (1.0 - sigma) * p[V_alpha_u_max];
}

/* errors (5)-(9) and virtual controls (13)-(15), (19)-(20), blended by the soft switch;
 * steered angle psi + w beta + (1 - w) beta_hat (controller_fmu.crab); trim (the ALOS
 * integral and its rate apart from beta_hat) with the acceleration inputs, else NULL */
static Objectives objectives(const ARCCore *core, const double *s, const double *ref,
                             double betadot, double beta_hat, double beta_hat_rate,
                             double weight, const double *trim)
{
    const double *p = core->p;
    Objectives o;
    double x = s[0], y = s[1], z = s[2], psi = s[3], u = s[4], v = s[5], r = s[6];
    double x_d = ref[0], y_d = ref[1], z_d = ref[2], dx_d = ref[3], dy_d = ref[4];
    double dz_d = ref[5], ddx_d = ref[6], ddy_d = ref[7];
    double c = cos(psi), sn = sin(psi);
    double x_ew = x - x_d, y_ew = y - y_d;
    double x_eb = x_ew * c + y_ew * sn, y_eb = -x_ew * sn + y_ew * c; /* body frame */
    double distance2 = x_ew * x_ew + y_ew * y_ew, distance = sqrt(distance2);
    double beta = sideslip(u, v, p[V_speed_scale]);
    double course = psi + beta; /* (6), (9) */
    double xdot_ew = u * c - v * sn - dx_d, ydot_ew = u * sn + v * c - dy_d; /* eq (1) */
    double lookahead = trim ? lookahead_now(core) : p[V_lookahead];
    double rho_a, los, los_rate, alpha_u_a, path, path_rate, course_t, course_t_rate;
    double cp, sp, e_c, alpha_u_t, sigma, course_d, course_d_rate, gamma_e, z_e, alpha_r;

    /* approaching stage: (5), (6), (13), (14) */
    rho_a = -distance;
    los = distance > 0.0 ? atan2(-y_ew, -x_ew) : course;
    los_rate = (x_ew * ydot_ew - y_ew * xdot_ew)
               / py_max(distance2, pow(p[V_los_distance_min], 2.0));
    alpha_u_a = safe_inverse(x_eb, p[V_x_eb_scale])
                * (-v * y_eb + x_ew * dx_d + y_ew * dy_d - p[V_k_rho] * distance2);

    /* tracking stage: (8), (9), (19), (20), plus the cross-track term of ERRATA.md */
    path = path_course(dx_d, dy_d, ddx_d, ddy_d, p[V_speed_scale], &path_rate);
    course_t = path;
    course_t_rate = path_rate;
    cp = cos(path);
    sp = sin(path);
    e_c = -sp * x_ew + cp * y_ew;
    if (p[V_cross_track] != 0.0) { /* chi_T = chi_path - atan(e_c / Delta) */
        double e_c_rate = -path_rate * (cp * x_ew + sp * y_ew) - sp * xdot_ew + cp * ydot_ew;
        double ratio = e_c / lookahead;
        course_t = path - atan(ratio);
        course_t_rate = path_rate - e_c_rate / lookahead / (1.0 + ratio * ratio);
    }
    alpha_u_t = -r * y_eb + dx_d * c + dy_d * sn - p[V_k_rho] * x_eb;

    /* soft switch */
    sigma = soft_switch(distance, p[V_switch_distance]);
    course_d = blend_angles(sigma, los, course_t);
    course_d_rate = sigma * los_rate + (1.0 - sigma) * course_t_rate;
    if (!trim) {
        gamma_e = wrap(psi + weight * beta + (1.0 - weight) * beta_hat - course_d);
        alpha_r = -weight * betadot - (1.0 - weight) * beta_hat_rate + course_d_rate
                  - p[V_k_gamma] * gamma_e;
    } else { /* the real-loop form (docs/controller.md, "The controller behind a filter") */
        gamma_e = wrap(psi + weight * beta + (1.0 - weight) * beta_hat + trim[0] - course_d);
        alpha_r = -weight * p[V_sideslip_rate_share] * betadot
                  - (1.0 - weight) * beta_hat_rate - trim[1] + course_d_rate
                  - p[V_k_gamma] * gamma_e;
    }
    z_e = z - z_d; /* (7) */
    o.stage = sigma;
    o.rho_e = sigma * rho_a + (1.0 - sigma) * x_eb;
    o.gamma_e = gamma_e;
    o.z_e = z_e;
    o.x_eb = x_eb;
    o.alpha_u = clamp(sigma * alpha_u_a + (1.0 - sigma) * alpha_u_t, p[V_alpha_u_min],
                      approach_speed_limit(core, v, sigma));
    o.alpha_r = clamp(alpha_r, -p[V_alpha_r_max], p[V_alpha_r_max]);
    o.alpha_w = clamp(dz_d - p[V_k_z] * z_e, -p[V_alpha_w_max], p[V_alpha_w_max]); /* (15) */
    o.beta = beta;
    o.e_c = e_c;
    return o;
}

/* the disturbances' sway force for the crab angle (_sway_force) */
static double sway_force_for_crab(const ARCCore *core, const double *s, const double *est)
{
    const double *p = core->p, *th = core->rls.theta, *lin_f = core->reg_linear;
    double v = s[5];
    if (p[V_force_inputs] != 0.0) return est[E_F_V];
    if (p[V_acceleration_inputs] != 0.0)
        return th[1] * est[E_VDOT] + th[0] * s[4] * s[6] + (p[V_k_v] + p[V_k_vv] * fabs(v)) * v;
    if (core->loop.heading_law) return 0.0;
    return sway_force(th[0], th[1], v, lin_f[1], lin_f[5], lin_f[10], p[V_tau_f]);
}

/* beta_hat and its rate (controller_fmu.crab): steady crab angle of the sway equation (3)
 * for the disturbances' sway force, + low-passed deviation of the measured sideslip, + the
 * ALOS integral (with the acceleration inputs apart: objectives' trim) */
static void crab(ARCCore *core, const double *s, const double *ref, const double *est,
                 double beta, double dt, int first, double *beta_hat, double *beta_hat_rate)
{
    const double *p = core->p, *th = core->rls.theta;
    double turn_rate, f_v, beta_ff, rate, omega, deviation;
    int accelerations_in = p[V_acceleration_inputs] != 0.0;
    if (p[V_crab_compensation] == 0.0) { *beta_hat = 0.0; *beta_hat_rate = 0.0; return; }
    path_course(ref[3], ref[4], ref[6], ref[7], p[V_speed_scale], &turn_rate);
    f_v = sway_force_for_crab(core, s, est);
    if (accelerations_in) { /* low-passed: the estimate's noise would steer the bow */
        if (first) core->f_v_lp = f_v;
        else if (dt > 0.0)
            core->f_v_lp += (1.0 - exp(-p[V_force_filter] * dt)) * (f_v - core->f_v_lp);
        f_v = core->f_v_lp;
    }
    beta_ff = crab_angle(hypot(ref[3], ref[4]), turn_rate, th[0], f_v, p[V_k_v], p[V_k_vv],
                         p[V_crab_max]);
    rate = (first || dt <= 0.0) ? 0.0 : (beta_ff - core->beta_ff) / dt;
    if (accelerations_in) rate = 0.0; /* its difference quotient is not fed forward */
    core->beta_ff = beta_ff;
    omega = sideslip_filter_bandwidth(th[0], th[1], p[V_k_v], p[V_crab_filter_share],
                                      core->loop.crab_filter_max, core->weight,
                                      p[V_crab_zero_damping]);
    deviation = beta - beta_ff;
    if (!first) core->beta_lp += (1.0 - exp(-omega * dt)) * (deviation - core->beta_lp);
    beta_ff += core->beta_lp;
    rate += omega * (deviation - core->beta_lp);
    if (!first)
        core->beta_i = clamp(core->beta_i + dt * core->beta_i_rate, -p[V_crab_max],
                             p[V_crab_max]);
    if (accelerations_in) { /* the ALOS integral trims the steered angle at any w */
        *beta_hat = beta_ff;
        *beta_hat_rate = rate;
        return;
    }
    *beta_hat = beta_ff + core->beta_i;
    *beta_hat_rate = rate + core->beta_i_rate;
}

/* robust slope h_i^2 / (4 eps_i) of (43), limited by cap * m_min / h */
static double robust_slope(const ARCCore *core, double bound, double eps, double cap,
                           double mass_min, double h)
{
    if (core->p[V_robust] == 0.0) return 0.0;
    return py_min(bound * bound / (4.0 * eps), cap * mass_min / h);
}

/* the sample at time t: adapt on the interval that ended at t, then the thrust for
 * [t, t + h]; s = (x, y, z, psi, u, v, r, w), ref = (x_d ... dddz_d), est = (udot ... f_w),
 * the optional inputs */
static void arc_step(ARCCore *core, double t, double h, const double *s, const double *ref,
                     const double *est, double *out)
{
    const double *p = core->p;
    double dt = core->has_time ? t - core->time : 0.0;
    double guide[N_STATE_INPUTS], omega_f;
    double psi = s[3], u = s[4], v = s[5], r = s[6], w = s[7];
    double d_u = p[V_k_u] + p[V_k_uu] * fabs(u), d_v = p[V_k_v] + p[V_k_vv] * fabs(v);
    double d_r = p[V_k_r] + p[V_k_rr] * fabs(r), d_w = p[V_k_w] + p[V_k_ww] * fabs(w);
    double signals[N_LINEAR] = {u, v, r, w, v * r, u * r, u * v, cos(psi), sin(psi),
                                d_u * u, d_v * v, d_r * r, d_w * w};
    double beta_now, betadot, beta_hat, beta_hat_rate, ad_u, ad_r, ad_w, e_u, e_r, e_w;
    double m_u, m_v, m_r, m_w, W, s_u, s_v, s_r, s_w, c, sn, psi_u, psi_r, psi_w;
    double h_u, h_r, h_w, k_u2, k_r2, k_w2, tau_u, tau_r, tau_w, alpha_r_in, trim[2];
    const double *span = core->span, *lo = core->rls.low, *th;
    int first, i, accelerations_in = p[V_acceleration_inputs] != 0.0;
    Objectives obj;

    if (!core->configured) arc_configure(core, h);
    omega_f = core->loop.filter_omega;
    /* adaptation (24)-(32) on the interval that ended at t */
    if (!core->has_signals) {
        memcpy(core->reg_linear, signals, sizeof(signals));
        memcpy(core->reg_held, core->applied, sizeof(core->applied));
    } else {
        regression_filter_update(core->reg_linear, core->reg_held, core->signals, signals,
                                 core->applied, p[V_tau_f], dt);
        if (p[V_adaptation] != 0.0) {
            double phi[N_THETA][4], v_f[4];
            regression(core->reg_linear, signals, core->reg_held, p[V_tau_f], phi, v_f);
            rls_update(&core->rls, phi, v_f, dt, p[V_mu], p[V_kappa], p[V_lambda_M]);
        }
    }

    if (accelerations_in) { /* the guidance's inputs, velocities predicted with udot ... */
        double accelerations[3];
        accelerations[0] = est[E_UDOT];
        accelerations[1] = est[E_VDOT];
        accelerations[2] = est[E_WDOT];
        conditioning_update(&core->conditioning, s, accelerations, dt, guide);
    } else
        conditioning_update(&core->conditioning, s, NULL, dt, guide);

    first = !core->has_time;
    beta_now = sideslip(guide[4], guide[5], p[V_speed_scale]);
    if (accelerations_in) /* the rate of the sideslip from the accelerations */
        betadot = sideslip_rate(guide[4], guide[5], est[E_UDOT], est[E_VDOT],
                                p[V_speed_scale]);
    else /* its difference quotient */
        betadot = (first || dt <= 0.0) ? 0.0 : wrap(beta_now - core->beta) / dt;
    if (p[V_crab_compensation] != 0.0) { /* w from the current mass estimates */
        double authority = accelerations_in ? p[V_course_authority]
                                            : core->loop.course_authority;
        core->weight = core->loop.heading_law ? 0.0
                       : sideslip_weight(core->rls.theta[0], core->rls.theta[1], authority);
    }
    crab(core, guide, ref, est, beta_now, dt, first, &beta_hat, &beta_hat_rate);
    trim[0] = core->beta_i;
    trim[1] = core->beta_i_rate;
    obj = objectives(core, guide, ref, betadot, beta_hat, beta_hat_rate, core->weight,
                     accelerations_in ? trim : NULL);
    if (p[V_crab_compensation] != 0.0) { /* ALOS: integrate in the tracking stage only */
        double lookahead = accelerations_in ? lookahead_now(core) : p[V_lookahead];
        core->beta_i_rate = (1.0 - obj.stage) * alos_rate(obj.e_c, lookahead, p[V_alos_gain]);
    }
    alpha_r_in = obj.alpha_r;
    if (accelerations_in) { /* alpha_r differentiated without the yaw rate's sideslip part */
        const double *tt = core->rls.theta;
        double u_g = guide[4], v_g = guide[5], r_g = guide[6];
        alpha_r_in = obj.alpha_r + core->weight * p[V_sideslip_rate_share]
                     * sideslip_rate(u_g, v_g, tt[1] * v_g * r_g / tt[0],
                                     -tt[0] * u_g * r_g / tt[1], p[V_speed_scale]);
    }
    ad_u = command_filter_update(&core->filters[0], obj.alpha_u, omega_f, p[V_filter_zeta], dt);
    ad_r = command_filter_update(&core->filters[1], alpha_r_in, omega_f, p[V_filter_zeta], dt);
    ad_w = command_filter_update(&core->filters[2], obj.alpha_w, omega_f, p[V_filter_zeta], dt);
    e_u = u - obj.alpha_u; /* (10)-(12) */
    e_r = r - obj.alpha_r;
    e_w = w - obj.alpha_w;

    th = core->rls.theta;
    m_u = th[0]; m_v = th[1]; m_r = th[2]; m_w = th[3]; W = th[4];
    s_u = th[5]; s_v = th[6]; s_r = th[7]; s_w = th[8];
    c = cos(psi);
    sn = sin(psi);
    /* Psi_i^T theta_hat, (36)-(38) */
    psi_u = -ad_u * m_u + v * r * m_v + c * s_u + sn * s_v;
    psi_r = u * v * (m_u - m_v) - ad_r * m_r + s_r;
    psi_w = -ad_w * m_w + W + s_w;
    /* bounds h_i >= |Psi_i^T theta_tilde| + |Delta_i|, (43) */
    h_u = fabs(ad_u) * span[0] + fabs(v * r) * span[1] + fabs(c) * span[5]
          + fabs(sn) * span[6] + p[V_delta_bound_u];
    h_r = fabs(u * v) * (span[0] + span[1]) + fabs(ad_r) * span[2] + span[7]
          + p[V_delta_bound_r];
    h_w = fabs(ad_w) * span[3] + span[4] + span[8] + p[V_delta_bound_w];
    /* the robust slope scales like k_is1 */
    k_u2 = robust_slope(core, h_u, p[V_eps_u], p[V_slope_cap_u], lo[0], h) * core->loop.lam[0];
    k_r2 = robust_slope(core, h_r, p[V_eps_r], p[V_slope_cap_r], lo[2], h) * core->loop.lam[1];
    k_w2 = robust_slope(core, h_w, p[V_eps_w], p[V_slope_cap_w], lo[3], h) * core->loop.lam[2];
    /* (39)-(46): model compensation + linear + robust + backstepping position feedback */
    tau_u = -psi_u + d_u * u - (p[V_k_us1] + k_u2) * e_u - p[V_k_ub] * obj.x_eb;
    tau_r = -psi_r + d_r * r - (p[V_k_rs1] + k_r2) * e_r - p[V_k_rb] * obj.gamma_e;
    tau_w = -psi_w + d_w * w - (p[V_k_ws1] + k_w2) * e_w - p[V_k_wb] * obj.z_e;
    if (p[V_force_inputs] != 0.0) { /* the filter's forces beyond the adapted constant ones */
        tau_u -= est[E_F_U] - (c * s_u + sn * s_v);
        tau_w -= est[E_F_W] - (W + s_w - p[V_W]);
    }
    tau_u = clamp(tau_u, -p[V_tau_u_max], p[V_tau_u_max]);
    tau_r = clamp(tau_r, -p[V_tau_r_max], p[V_tau_r_max]);
    tau_w = clamp(tau_w, -p[V_tau_w_max], p[V_tau_w_max]);

    core->time = t;
    core->has_time = 1;
    core->beta = beta_now;
    memcpy(core->signals, signals, sizeof(signals));
    core->has_signals = 1;
    core->applied[0] = tau_u;
    core->applied[1] = tau_r;
    core->applied[2] = tau_w;
    out[O_TAU_U] = tau_u;
    out[O_TAU_R] = tau_r;
    out[O_TAU_W] = tau_w;
    for (i = 0; i < N_THETA; i++) out[O_THETA + i] = th[i];
    out[O_STAGE] = obj.stage;
    out[O_RHO_E] = obj.rho_e;
    out[O_GAMMA_E] = obj.gamma_e;
    out[O_Z_E] = obj.z_e;
    out[O_E_U] = e_u;
    out[O_E_R] = e_r;
    out[O_E_W] = e_w;
}

#endif
