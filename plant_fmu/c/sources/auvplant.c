/*
 * AUVPlantC: the 4-DOF underactuated AUV of the paper, eqs (1)-(4) with the corrections of
 * ERRATA.md, written in C against the FMI 2.0 co-simulation headers. Same model, ports,
 * parameters and integrator (fixed-step RK4, sub-steps <= h_max, inputs held over the
 * communication step) as the Python plant (plant_fmu/core.py), so that either can be used;
 * this one needs no Python in the host.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define GUID "{6b1f0c8e-3d5a-4f7e-9c2b-a1d4e5f60718}"

/* value references, as in modelDescription.xml */
enum {
    M_U, M_V, M_R, M_W, K_U, K_UU, K_V, K_VV, K_R, K_RR, K_W, K_WW, W_NET,
    SIGMA_U, SIGMA_V, SIGMA_R, SIGMA_W, DELTA_U, DELTA_V, DELTA_R, DELTA_W, DELTA_OMEGA,
    X0, Y0, Z0, PSI0, U0, V0, R0, W0, H_MAX,
    TAU_U, TAU_R, TAU_W, EXT_U, EXT_V, EXT_R, EXT_W,
    X, Y, Z, PSI, U, V, R, W, UDOT, VDOT, RDOT, WDOT,
    N_VARIABLES
};
#define FIRST_INPUT TAU_U
#define FIRST_OUTPUT X

static const char *NAMES[N_VARIABLES] = {
    "m_u", "m_v", "m_r", "m_w", "k_u", "k_uu", "k_v", "k_vv", "k_r", "k_rr", "k_w", "k_ww", "W",
    "sigma_u", "sigma_v", "sigma_r", "sigma_w", "delta_u", "delta_v", "delta_r", "delta_w",
    "delta_omega", "x0", "y0", "z0", "psi0", "u0", "v0", "r0", "w0", "h_max",
    "tau_u", "tau_r", "tau_w", "ext_u", "ext_v", "ext_r", "ext_w",
    "x", "y", "z", "psi", "u", "v", "r", "w", "udot", "vdot", "rdot", "wdot"};

static const double DEFAULTS[FIRST_INPUT] = {
    215.0, 265.0, 80.0, 265.0, 70.0, 100.0, 100.0, 200.0, 100.0, 100.0, 100.0, 200.0, -5.0,
    10.0, 10.0, 0.0, 5.0, 10.0, 10.0, 0.0, 5.0, 0.5,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.001};

typedef struct {
    double r[N_VARIABLES]; /* every variable; the state is r[X..W] */
    double start_time;
    int failed;
} Data;

typedef struct {
    Data data;
    fmi2CallbackFunctions callbacks;
    char *instance_name;
} Instance;

static void logf_(Instance *in, fmi2Status status, const char *format, ...)
{
    char message[512];
    va_list args;
    if (in->callbacks.logger == NULL) return;
    va_start(args, format);
    vsnprintf(message, sizeof(message), format, args);
    va_end(args);
    in->callbacks.logger(in->callbacks.componentEnvironment, in->instance_name, status,
                         status >= fmi2Error ? "logStatusError" : "logAll", "%s", message);
}

static fmi2Status bad_parameter(Instance *in, int vr, const char *what)
{
    in->data.failed = 1;
    logf_(in, fmi2Error, "AUVPlantC '%s': initialisation failed: parameter %s = %g %s",
          in->instance_name, NAMES[vr], in->data.r[vr], what);
    return fmi2Error;
}

static fmi2Status bad_input(Instance *in, int vr, double t)
{
    in->data.failed = 1;
    logf_(in, fmi2Error, "AUVPlantC '%s': doStep failed: input %s = %g at t = %.6g s is not finite",
          in->instance_name, NAMES[vr], in->data.r[vr], t);
    return fmi2Error;
}

/* eq (1)-(4): time derivative of s = (x, y, z, psi, u, v, r, w) */
static void derivatives(const double *p, double t, const double *s, double *ds)
{
    double psi = s[3], u = s[4], v = s[5], r = s[6], w = s[7];
    double c = cos(psi), sn = sin(psi), wave = cos(p[DELTA_OMEGA] * t);
    double d_u = p[K_U] + p[K_UU] * fabs(u), d_v = p[K_V] + p[K_VV] * fabs(v);
    double d_r = p[K_R] + p[K_RR] * fabs(r), d_w = p[K_W] + p[K_WW] * fabs(w);
    ds[4] = (p[M_V] * v * r - d_u * u + p[TAU_U] + p[SIGMA_U] * c + p[SIGMA_V] * sn
             + p[DELTA_U] * wave + p[EXT_U]) / p[M_U];
    ds[5] = (-p[M_U] * u * r - d_v * v - p[SIGMA_U] * sn + p[SIGMA_V] * c
             + p[DELTA_V] * wave + p[EXT_V]) / p[M_V];
    ds[6] = ((p[M_U] - p[M_V]) * u * v - d_r * r + p[TAU_R] + p[SIGMA_R]
             + p[DELTA_R] * wave + p[EXT_R]) / p[M_R];
    ds[7] = (-d_w * w + p[W_NET] + p[TAU_W] + p[SIGMA_W] + p[DELTA_W] * wave + p[EXT_W]) / p[M_W];
    ds[0] = u * c - v * sn;
    ds[1] = u * sn + v * c;
    ds[2] = w;
    ds[3] = r;
}

static void publish_rates(Data *d, double t)
{
    double ds[8];
    derivatives(d->r, t, &d->r[X], ds);
    d->r[UDOT] = ds[4]; d->r[VDOT] = ds[5]; d->r[RDOT] = ds[6]; d->r[WDOT] = ds[7];
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *callbacks, fmi2Boolean visible,
                              fmi2Boolean loggingOn)
{
    Instance *in;
    (void)resources; (void)visible; (void)loggingOn;
    if (callbacks == NULL || name == NULL) return NULL;
    if (type != fmi2CoSimulation || guid == NULL || strcmp(guid, GUID) != 0) {
        if (callbacks->logger)
            callbacks->logger(callbacks->componentEnvironment, name, fmi2Error, "logStatusError",
                              "AUVPlantC: wrong FMU type or GUID");
        return NULL;
    }
    in = (Instance *)calloc(1, sizeof(Instance));
    if (in == NULL) return NULL;
    in->callbacks = *callbacks;
    in->instance_name = (char *)malloc(strlen(name) + 1);
    if (in->instance_name == NULL) { free(in); return NULL; }
    strcpy(in->instance_name, name);
    memcpy(in->data.r, DEFAULTS, sizeof(DEFAULTS));
    return in;
}

void fmi2FreeInstance(fmi2Component c)
{
    Instance *in = (Instance *)c;
    if (in == NULL) return;
    free(in->instance_name);
    free(in);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[])
{
    (void)c; (void)on; (void)n; (void)cat;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real t0,
                               fmi2Boolean sd, fmi2Real t1)
{
    (void)td; (void)tol; (void)sd; (void)t1;
    ((Instance *)c)->data.start_time = t0;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    Instance *in = (Instance *)c;
    double *p = in->data.r;
    int i;
    for (i = 0; i < FIRST_INPUT; i++)
        if (!isfinite(p[i])) return bad_parameter(in, i, "is not finite");
    for (i = M_U; i <= M_W; i++)
        if (p[i] <= 0.0) return bad_parameter(in, i, "must be > 0");
    for (i = K_U; i <= K_WW; i++)
        if (p[i] < 0.0) return bad_parameter(in, i, "must be >= 0");
    if (p[H_MAX] <= 0.0) return bad_parameter(in, H_MAX, "must be > 0");
    for (i = 0; i < 8; i++) p[X + i] = p[X0 + i];
    publish_rates(&in->data, in->data.start_time);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2Reset(fmi2Component c)
{
    Instance *in = (Instance *)c;
    memset(&in->data, 0, sizeof(Data));
    memcpy(in->data.r, DEFAULTS, sizeof(DEFAULTS));
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noPrior)
{
    Instance *in = (Instance *)c;
    double *p = in->data.r, *y = &in->data.r[X];
    double k1[8], k2[8], k3[8], k4[8], tmp[8], dt, ti;
    int n, i, j;
    (void)noPrior;
    if (in->data.failed) {
        logf_(in, fmi2Error, "AUVPlantC '%s': doStep refused: the instance is in the error state",
              in->instance_name);
        return fmi2Error;
    }
    for (i = FIRST_INPUT; i < FIRST_OUTPUT; i++)
        if (!isfinite(p[i])) return bad_input(in, i, t);
    n = (int)ceil(h / p[H_MAX] - 1e-9);
    if (n < 1) n = 1;
    dt = h / n;
    for (i = 0; i < n; i++) { /* RK4 with the inputs held */
        ti = t + i * dt;
        derivatives(p, ti, y, k1);
        for (j = 0; j < 8; j++) tmp[j] = y[j] + 0.5 * dt * k1[j];
        derivatives(p, ti + 0.5 * dt, tmp, k2);
        for (j = 0; j < 8; j++) tmp[j] = y[j] + 0.5 * dt * k2[j];
        derivatives(p, ti + 0.5 * dt, tmp, k3);
        for (j = 0; j < 8; j++) tmp[j] = y[j] + dt * k3[j];
        derivatives(p, ti + dt, tmp, k4);
        for (j = 0; j < 8; j++) y[j] = y[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    publish_rates(&in->data, t + h);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{
    Instance *in = (Instance *)c;
    size_t i;
    for (i = 0; i < n; i++) {
        if (vr[i] >= N_VARIABLES) { logf_(in, fmi2Error, "no Real variable %u", vr[i]); return fmi2Error; }
        v[i] = in->data.r[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{
    Instance *in = (Instance *)c;
    size_t i;
    for (i = 0; i < n; i++) {
        if (vr[i] >= FIRST_OUTPUT) {
            logf_(in, fmi2Error, "variable %u is not settable", vr[i]);
            return fmi2Error;
        }
        in->data.r[vr[i]] = v[i];
    }
    return fmi2OK;
}

#define NO_VARIABLES(kind, type)                                                              \
    fmi2Status fmi2Get##kind(fmi2Component c, const fmi2ValueReference vr[], size_t n, type v[]) \
    { (void)vr; (void)v; if (n) logf_((Instance *)c, fmi2Error, "no " #kind " variables"); return n ? fmi2Error : fmi2OK; } \
    fmi2Status fmi2Set##kind(fmi2Component c, const fmi2ValueReference vr[], size_t n, const type v[]) \
    { (void)vr; (void)v; if (n) logf_((Instance *)c, fmi2Error, "no " #kind " variables"); return n ? fmi2Error : fmi2OK; }
NO_VARIABLES(Integer, fmi2Integer)
NO_VARIABLES(Boolean, fmi2Boolean)
NO_VARIABLES(String, fmi2String)

/* FMU state: a copy of Data */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    Data *copy = *state ? (Data *)*state : (Data *)malloc(sizeof(Data));
    if (copy == NULL) return fmi2Error;
    *copy = ((Instance *)c)->data;
    *state = copy;
    return fmi2OK;
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    if (state == NULL) return fmi2Error;
    ((Instance *)c)->data = *(Data *)state;
    return fmi2OK;
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)c;
    free(*state);
    *state = NULL;
    return fmi2OK;
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *size)
{
    (void)c; (void)s;
    *size = sizeof(Data);
    return fmi2OK;
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size)
{
    (void)c;
    if (size != sizeof(Data)) return fmi2Error;
    memcpy(bytes, s, sizeof(Data));
    return fmi2OK;
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *s)
{
    Data *copy;
    (void)c;
    if (size != sizeof(Data)) return fmi2Error;
    copy = (Data *)malloc(sizeof(Data));
    if (copy == NULL) return fmi2Error;
    memcpy(copy, bytes, sizeof(Data));
    *s = copy;
    return fmi2OK;
}

/* not supported */
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[],
                                        fmi2Real dz[])
{ (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz; return fmi2Error; }
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer o[], const fmi2Real v[])
{ (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error; }
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer o[], fmi2Real v[])
{ (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error; }
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) { (void)c; (void)k; (void)v; return fmi2Discard; }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) { (void)c; (void)k; (void)v; return fmi2Discard; }
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v) { (void)c; (void)k; (void)v; return fmi2Discard; }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) { (void)c; (void)k; (void)v; return fmi2Discard; }
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v) { (void)c; (void)k; (void)v; return fmi2Discard; }
