/*
 * NavigationFilterC: the navigation filter of navigation_fmu/core.py (an extended Kalman
 * filter of the vehicle model, eqs (1)-(4), with the gyro bias and unmodelled forces as
 * integrated random walks; 17 states; sequential scalar updates at each channel's rate;
 * late measurements against a 4 s history) as an FMI 2.0 co-simulation FMU in C: the same
 * ports, parameters, checks, messages and timing as NavigationFilter, for hosts without
 * Python. The FMI functions are fmi2_cosim.h's.
 *
 * The matrix products skip Phi's and F's zeros (the same sums as the dense ones, in
 * another order than numpy's BLAS: results equal to round-off). The history holds at most
 * HISTORY_CAP steps (4 s down to steps of 4 ms; with shorter ones the oldest go first).
 */
#include "fmi2Functions.h"
#include "navigationfilter_variables.h"
#include "checks.h"
#include "thrusters_model.h"

#define MODEL_HAS_BOOLEANS

enum { N = 17, I_PSI = 3, I_R = 6, I_B = 8, I_F = 9, I_G = 13, N_CHANNELS = 6,
       HISTORY_CAP = 1024 };
static const double HISTORY = 4.0; /* s of past estimates kept for late measurements */
static const double PI = 3.141592653589793;

/* per channel (navigation_fmu.core.CHANNELS): its state indices (-1: none) and inputs */
static const int CH_COUNT[N_CHANNELS] = {2, 1, 1, 1, 3, 3};
static const int CH_INDEX[N_CHANNELS][3] = {{0, 1, -1}, {2, -1, -1}, {3, -1, -1},
                                            {6, -1, -1}, {4, 5, 7}, {-1, -1, -1}};
static const int CH_INPUT[N_CHANNELS][3] = {{V_x_m, V_y_m, 0}, {V_z_m, 0, 0},
                                            {V_psi_m, 0, 0}, {V_r_m, 0, 0},
                                            {V_u_m, V_v_m, V_w_m},
                                            {V_a_x_m, V_a_y_m, V_a_z_m}};
static const int CH_NOISE[N_CHANNELS] = {V_position_noise, V_depth_noise, V_heading_noise,
                                         V_yaw_rate_noise, V_velocity_noise,
                                         V_acceleration_noise};
enum { YAW_RATE = 3, HEADING = 2, ACCELERATION = 5 };

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    int started;                  /* X is set (NavigationFilter.X is not None) */
    double X[N], P[N][N], P0[N][N], Q[N];
    double time;
    double fused[N_CHANNELS];     /* per channel: the time of validity fused last */
    int head, size;               /* the history, oldest at head */
    double history_t[HISTORY_CAP], history_X[HISTORY_CAP][N];
    double thrust[3];             /* delivered thrust (lag state) at time */
    double applied[3];            /* mean thrust over the last step */
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

/* ------------------------------------------------------------------ the model */
/* f(X, tau): eqs (1)-(4) with the force states; b_r and the rates' walks constant */
static void derivatives(const double *p, const double *X, const double *tau, double *f)
{
    double psi = X[3], u = X[4], v = X[5], r = X[6], w = X[7];
    double c = cos(psi), s = sin(psi);
    double d_u = p[V_k_u] + p[V_k_uu] * fabs(u), d_v = p[V_k_v] + p[V_k_vv] * fabs(v);
    double d_r = p[V_k_r] + p[V_k_rr] * fabs(r), d_w = p[V_k_w] + p[V_k_ww] * fabs(w);
    int i;
    f[0] = u * c - v * s;
    f[1] = u * s + v * c;
    f[2] = w;
    f[3] = r;
    f[4] = (p[V_m_v] * v * r - d_u * u + tau[0] + X[9]) / p[V_m_u];
    f[5] = (-p[V_m_u] * u * r - d_v * v + X[10]) / p[V_m_v];
    f[6] = ((p[V_m_u] - p[V_m_v]) * u * v - d_r * r + tau[1] + X[11]) / p[V_m_r];
    f[7] = (-d_w * w + p[V_W] + tau[2] + X[12]) / p[V_m_w];
    f[8] = 0.0;
    for (i = 0; i < 4; i++) { f[I_F + i] = X[I_G + i]; f[I_G + i] = 0.0; }
}

/* F = df/dX at X */
static void jacobian(const double *p, const double *X, double F[N][N])
{
    double psi = X[3], u = X[4], v = X[5], r = X[6], w = X[7];
    double c = cos(psi), s = sin(psi);
    double m_u = p[V_m_u], m_v = p[V_m_v], m_r = p[V_m_r], m_w = p[V_m_w];
    int i;
    memset(F, 0, sizeof(double) * N * N);
    F[0][3] = -u * s - v * c; F[0][4] = c; F[0][5] = -s;
    F[1][3] = u * c - v * s; F[1][4] = s; F[1][5] = c;
    F[2][7] = 1.0;
    F[3][6] = 1.0;
    F[4][4] = -(p[V_k_u] + 2.0 * p[V_k_uu] * fabs(u)) / m_u;
    F[4][5] = m_v * r / m_u; F[4][6] = m_v * v / m_u; F[4][9] = 1.0 / m_u;
    F[5][4] = -m_u * r / m_v; F[5][6] = -m_u * u / m_v;
    F[5][5] = -(p[V_k_v] + 2.0 * p[V_k_vv] * fabs(v)) / m_v; F[5][10] = 1.0 / m_v;
    F[6][4] = (m_u - m_v) * v / m_r; F[6][5] = (m_u - m_v) * u / m_r;
    F[6][6] = -(p[V_k_r] + 2.0 * p[V_k_rr] * fabs(r)) / m_r; F[6][11] = 1.0 / m_r;
    F[7][7] = -(p[V_k_w] + 2.0 * p[V_k_ww] * fabs(w)) / m_w; F[7][12] = 1.0 / m_w;
    for (i = 0; i < 4; i++) F[I_F + i][I_G + i] = 1.0;
}

static void symmetrise(double P[N][N])
{
    int i, j;
    for (i = 0; i < N; i++)
        for (j = i + 1; j < N; j++) P[i][j] = P[j][i] = 0.5 * (P[i][j] + P[j][i]);
    for (i = 0; i < N; i++) P[i][i] = 0.5 * (P[i][i] + P[i][i]);
}

/* NavigationFilter.predict: from time to time + dt with the thrust held over it */
static void predict(Data *d, double dt)
{
    const double *p = d->r;
    static const int COMMAND[3] = {V_tau_u, V_tau_r, V_tau_w};
    double k1[N], k2[N], k3[N], k4[N], Y[N], F[N][N], FF[N][N], Phi[N][N], A[N][N];
    double lag = p[V_thrust_lag];
    int i, j, k, nonzeros[N], column[N][N];
    for (i = 0; i < 3; i++) /* the mean thrust over the interval: the inputs, or lagged */
        d->applied[i] = lag == 0.0 ? p[COMMAND[i]]
            : thrust_lag_step(&d->thrust[i], p[COMMAND[i]], lag, 0.0, dt);
    derivatives(p, d->X, d->applied, k1);
    for (i = 0; i < N; i++) Y[i] = d->X[i] + 0.5 * dt * k1[i];
    derivatives(p, Y, d->applied, k2);
    for (i = 0; i < N; i++) Y[i] = d->X[i] + 0.5 * dt * k2[i];
    derivatives(p, Y, d->applied, k3);
    for (i = 0; i < N; i++) Y[i] = d->X[i] + dt * k3[i];
    derivatives(p, Y, d->applied, k4);
    jacobian(p, d->X, F);
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) F[i][j] *= dt;
    memset(FF, 0, sizeof(FF)); /* F F, over F's nonzeros */
    for (i = 0; i < N; i++)
        for (k = 0; k < N; k++)
            if (F[i][k] != 0.0)
                for (j = 0; j < N; j++) FF[i][j] += F[i][k] * F[k][j];
    for (i = 0; i < N; i++) /* Phi = I + F + (F h)^2 / 2 */
        for (j = 0; j < N; j++) Phi[i][j] = ((i == j ? 1.0 : 0.0) + F[i][j]) + 0.5 * FF[i][j];
    for (i = 0; i < N; i++)
        d->X[i] = d->X[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    for (i = 0; i < N; i++) { /* Phi's nonzeros, row by row */
        nonzeros[i] = 0;
        for (k = 0; k < N; k++)
            if (Phi[i][k] != 0.0) column[i][nonzeros[i]++] = k;
    }
    for (i = 0; i < N; i++) /* A = Phi P */
        for (j = 0; j < N; j++) {
            double sum = 0.0;
            for (k = 0; k < nonzeros[i]; k++) sum += Phi[i][column[i][k]] * d->P[column[i][k]][j];
            A[i][j] = sum;
        }
    for (i = 0; i < N; i++) /* P = A Phi^T + Q dt */
        for (j = 0; j < N; j++) {
            double sum = 0.0;
            for (k = 0; k < nonzeros[j]; k++) sum += A[i][column[j][k]] * Phi[j][column[j][k]];
            d->P[i][j] = sum + (i == j ? d->Q[i] * dt : 0.0);
        }
    symmetrise(d->P);
}

/* ------------------------------------------------------------------ measurements */
/* the estimate at `time` (the newest kept at or before it; now if none) into out */
static void past(const Data *d, double time, double *out)
{
    int k;
    for (k = d->size - 1; k >= 0; k--) {
        int slot = (d->head + k) % HISTORY_CAP;
        if (d->history_t[slot] <= time + 1e-9) {
            memcpy(out, d->history_X[slot], sizeof(double) * N);
            return;
        }
    }
    memcpy(out, d->X, sizeof(double) * N);
}

/* one scalar measurement: innovation, its noise variance, H = row (a few nonzeros) */
static void update(Data *d, const double *row, double innovation, double variance)
{
    double PH[N], gain[N], HPH = 0.0;
    int i, j, n = 0, at[N];
    for (j = 0; j < N; j++)
        if (row[j] != 0.0) at[n++] = j;
    for (i = 0; i < N; i++) {
        double sum = 0.0;
        for (j = 0; j < n; j++) sum += d->P[i][at[j]] * row[at[j]];
        PH[i] = sum;
    }
    for (j = 0; j < n; j++) HPH += row[at[j]] * PH[at[j]];
    for (i = 0; i < N; i++) gain[i] = PH[i] / (HPH + variance);
    for (i = 0; i < N; i++) d->X[i] = d->X[i] + gain[i] * innovation;
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) d->P[i][j] = d->P[i][j] - gain[i] * PH[j];
    symmetrise(d->P);
}

/* the specific force (a_x, a_y, a_z) the model (3)-(4) predicts at X with the thrust of
 * the last step, each with its row of dh/dX */
static void acceleration(const Data *d, const double *X, double *a, double rows[3][N])
{
    const double *p = d->r, *tau = d->applied;
    double u = X[4], v = X[5], r = X[6], w = X[7];
    double m_u = p[V_m_u], m_v = p[V_m_v], m_w = p[V_m_w];
    double d_u = p[V_k_u] + p[V_k_uu] * fabs(u), d_v = p[V_k_v] + p[V_k_vv] * fabs(v);
    double d_w = p[V_k_w] + p[V_k_ww] * fabs(w);
    memset(rows, 0, sizeof(double) * 3 * N);
    a[0] = (m_v * v * r - d_u * u + tau[0] + X[9]) / m_u - v * r;
    rows[0][4] = -(p[V_k_u] + 2.0 * p[V_k_uu] * fabs(u)) / m_u;
    rows[0][5] = m_v * r / m_u - r; rows[0][6] = m_v * v / m_u - v;
    rows[0][9] = 1.0 / m_u;
    a[1] = (-m_u * u * r - d_v * v + X[10]) / m_v + u * r;
    rows[1][4] = -m_u * r / m_v + r; rows[1][6] = -m_u * u / m_v + u;
    rows[1][5] = -(p[V_k_v] + 2.0 * p[V_k_vv] * fabs(v)) / m_v;
    rows[1][10] = 1.0 / m_v;
    a[2] = (-d_w * w + p[V_W] + tau[2] + X[12]) / m_w;
    rows[2][7] = -(p[V_k_w] + 2.0 * p[V_k_ww] * fabs(w)) / m_w;
    rows[2][12] = 1.0 / m_w;
}

/* an angle wrapped to (-pi, pi] */
static double wrap(double angle)
{
    double wrapped = fmod(angle + PI, 2.0 * PI);
    if (wrapped <= 0.0) wrapped += 2.0 * PI;
    return wrapped - PI;
}

/* NavigationFilter.fuse: channel c's measurement, valid at `valid` */
static void fuse(Data *d, int c, double valid)
{
    double before[N], row[N], variance = d->r[CH_NOISE[c]] * d->r[CH_NOISE[c]];
    int j;
    if (valid < d->time - 1e-9) past(d, valid, before);
    else memcpy(before, d->X, sizeof(before)); /* the estimate before this channel */
    if (c == ACCELERATION) { /* linearised once, at the estimate before the update */
        double a[3], rows[3][N];
        acceleration(d, before, a, rows);
        for (j = 0; j < 3; j++) update(d, rows[j], d->r[CH_INPUT[c][j]] - a[j], variance);
        return;
    }
    for (j = 0; j < CH_COUNT[c]; j++) {
        int index = CH_INDEX[c][j];
        double predicted = before[index], innovation;
        memset(row, 0, sizeof(row));
        row[index] = 1.0;
        if (c == YAW_RATE) { /* the gyro measures r + b_r */
            row[I_B] = 1.0;
            predicted = predicted + before[I_B];
        }
        innovation = d->r[CH_INPUT[c][j]] - predicted;
        if (c == HEADING) innovation = wrap(innovation);
        update(d, row, innovation, variance);
    }
}

/* ------------------------------------------------------------------ the step */
static double root(double variance) { return sqrt(variance > 0.0 ? variance : 0.0); }

static void publish(Data *d)
{
    double rates[N], F[N][N], tau[3];
    int i, j, k;
    if (d->r[V_enabled] == 0.0) {
        double *p = d->r;
        for (i = 0; i < 8; i++) p[V_x + i] = p[V_x_m + i];
        /* the accelerometers' specific force with the measured velocities' Coriolis terms */
        p[V_udot] = p[V_a_x_m] + p[V_v_m] * p[V_r_m];
        p[V_vdot] = p[V_a_y_m] - p[V_u_m] * p[V_r_m];
        p[V_rdot] = 0.0;
        p[V_wdot] = p[V_a_z_m];
        return;
    }
    for (i = 0; i < 8; i++) {
        d->r[V_x + i] = d->X[i];
        d->r[V_sd_x + i] = root(d->P[i][i]);
    }
    for (i = 0; i < 5; i++) d->r[V_b_r + i] = d->X[I_B + i];
    /* the accelerations of eqs (3)-(4) at the estimate with the thrust delivered now (the
     * lag's state; without a lag the input held over the last step), their standard
     * deviations G P G^T, G the Jacobian's rows */
    for (i = 0; i < 3; i++) tau[i] = d->r[V_thrust_lag] == 0.0 ? d->applied[i] : d->thrust[i];
    derivatives(d->r, d->X, tau, rates);
    jacobian(d->r, d->X, F);
    for (i = 0; i < 4; i++) {
        const double *g = F[4 + i];
        double spread = 0.0;
        for (j = 0; j < N; j++)
            if (g[j] != 0.0)
                for (k = 0; k < N; k++) spread += g[j] * d->P[j][k] * g[k];
        d->r[V_udot + i] = rates[4 + i];
        d->r[V_sd_udot + i] = root(spread);
    }
    for (i = 0; i < 4; i++) d->r[V_sd_f_u + i] = root(d->P[I_F + i][I_F + i]);
}

static void remember(Data *d, double t)
{
    int slot;
    if (d->size == HISTORY_CAP) { d->head = (d->head + 1) % HISTORY_CAP; d->size--; }
    slot = (d->head + d->size) % HISTORY_CAP;
    d->history_t[slot] = t;
    memcpy(d->history_X[slot], d->X, sizeof(d->X));
    d->size++;
}

/* NavigationFilter.start: from the first measurements (gyro bias 0, forces 0) at t */
static void start(Data *d, double t)
{
    int i, c;
    for (i = 0; i < N; i++) d->X[i] = i < 8 ? d->r[V_x_m + i] : 0.0;
    memcpy(d->P, d->P0, sizeof(d->P));
    d->time = t;
    for (c = 0; c < N_CHANNELS; c++) d->fused[c] = d->r[V_position_time + c];
    d->head = d->size = 0;
    remember(d, t);
    d->started = 1;
}

static int model_initialize(Data *d, char *why, size_t size)
{
    const double *p = d->r;
    double limits[4], diag[N];
    int i;
    if (check_parameters(p, why, size)) return 1;
    /* NavigationFilter.__init__: Q and P0 */
    limits[0] = limits[1] = p[V_tau_u_max];
    limits[2] = p[V_tau_r_max];
    limits[3] = p[V_tau_w_max];
    memset(d->Q, 0, sizeof(d->Q));
    d->Q[I_B] = p[V_yaw_rate_bias_walk] * p[V_yaw_rate_bias_walk];
    for (i = 0; i < 4; i++) {
        double walk = p[V_force_share] * limits[i], share0 = p[V_force_share0] * limits[i];
        d->Q[I_G + i] = walk * walk;
        diag[I_F + i] = diag[I_G + i] = share0 * share0;
    }
    diag[0] = diag[1] = p[V_position_noise] * p[V_position_noise];
    diag[2] = p[V_depth_noise] * p[V_depth_noise];
    diag[3] = p[V_heading_noise] * p[V_heading_noise];
    diag[4] = diag[5] = diag[7] = p[V_velocity_noise] * p[V_velocity_noise];
    diag[6] = p[V_yaw_rate_noise] * p[V_yaw_rate_noise];
    diag[8] = p[V_yaw_rate_bias] * p[V_yaw_rate_bias];
    memset(d->P0, 0, sizeof(d->P0));
    for (i = 0; i < N; i++) d->P0[i][i] = diag[i];
    memcpy(d->P, d->P0, sizeof(d->P));
    d->started = 0;
    memset(d->thrust, 0, sizeof(d->thrust));
    memset(d->applied, 0, sizeof(d->applied));
    if (check_inputs(p, FIRST_INPUT, V_tau_u, d->start_time, why, size)) return 1;
    for (i = 0; i < 8; i++) d->r[V_x + i] = p[V_x_m + i]; /* preview: the measurements */
    return 0;
}

/* NavigationFilter.step: predict to t, fuse the new measurements, the estimate at t */
static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    double dt;
    int c;
    (void)h;
    if (check_inputs(d->r, FIRST_INPUT, FIRST_OUTPUT, t, why, size)) return 1;
    if (!d->started) {
        start(d, t);
        publish(d);
        return 0;
    }
    if (d->r[V_enabled] == 0.0) {
        d->time = t;
        publish(d);
        return 0;
    }
    dt = t - d->time;
    if (dt > 0.0) {
        predict(d, dt);
        d->time = t;
    }
    for (c = 0; c < N_CHANNELS; c++) {
        double valid = d->r[V_position_time + c];
        if (valid > d->fused[c]) {
            fuse(d, c, valid);
            d->fused[c] = valid;
        }
    }
    remember(d, t);
    while (d->size > 0 && d->history_t[d->head] < t - HISTORY) {
        d->head = (d->head + 1) % HISTORY_CAP;
        d->size--;
    }
    publish(d);
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
