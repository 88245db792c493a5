/* An FMU that ends the simulation itself, as the Modelica Reference FMU Stair does: the
 * step that reaches stop_at stops there, returns fmi2Discard, and then
 * fmi2GetBooleanStatus(fmi2Terminated) is true and fmi2GetRealStatus(fmi2LastSuccessfulTime)
 * is stop_at. With discard_only, it returns fmi2Discard there without asking to
 * terminate (a failed step). Any step after that returns fmi2Error. */
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

typedef struct { double stop_at, t; int steps, discard_only, terminated, discarded; } Model;

static void defaults(Model *m) { memset(m, 0, sizeof(*m)); m->stop_at = 0.5; }

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Component fmi2Instantiate(fmi2String n, fmi2Type t, fmi2String g, fmi2String r,
                              const fmi2CallbackFunctions *f, fmi2Boolean v, fmi2Boolean l)
{
    Model *m = (Model *)calloc(1, sizeof(Model));
    (void)n; (void)t; (void)g; (void)r; (void)f; (void)v; (void)l;
    if (m) defaults(m);
    return m;
}
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean o, size_t n, const fmi2String s[])
{ (void)c; (void)o; (void)n; (void)s; return fmi2OK; }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0, fmi2Boolean d, fmi2Real e)
{ (void)a; (void)b; (void)d; (void)e; ((Model *)c)->t = t0; return fmi2OK; }
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { defaults((Model *)c); return fmi2OK; }

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean p)
{
    Model *m = (Model *)c;
    (void)p;
    if (m->discarded) return fmi2Error;
    m->steps++;
    if (t + h >= m->stop_at - 1e-12) {
        m->t = m->stop_at;
        m->discarded = 1;
        m->terminated = !m->discard_only;
        return fmi2Discard;
    }
    m->t = t + h;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] == 0) v[k] = ((Model *)c)->stop_at;
        else if (vr[k] == 1) v[k] = ((Model *)c)->t;
        else return fmi2Error;
    }
    return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] == 0) ((Model *)c)->stop_at = v[k];
        else if (vr[k] == 1) ((Model *)c)->t = v[k];
        else return fmi2Error;
    }
    return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[])
{ size_t k; for (k = 0; k < n; k++) { if (vr[k] != 10) return fmi2Error; v[k] = ((Model *)c)->steps; } return fmi2OK; }
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[])
{ size_t k; for (k = 0; k < n; k++) { if (vr[k] != 10) return fmi2Error; ((Model *)c)->steps = v[k]; } return fmi2OK; }
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[])
{ size_t k; for (k = 0; k < n; k++) { if (vr[k] != 30) return fmi2Error; v[k] = ((Model *)c)->discard_only; } return fmi2OK; }
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[])
{ size_t k; for (k = 0; k < n; k++) { if (vr[k] != 30) return fmi2Error; ((Model *)c)->discard_only = v[k] != fmi2False; } return fmi2OK; }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v)
{
    if (k != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = ((Model *)c)->t;
    return fmi2OK;
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v)
{
    if (k != fmi2Terminated) return fmi2Discard;
    *v = ((Model *)c)->terminated ? fmi2True : fmi2False;
    return fmi2OK;
}

#define FMI2_HAS_GetInteger
#define FMI2_HAS_SetInteger
#define FMI2_HAS_GetBoolean
#define FMI2_HAS_SetBoolean
#define FMI2_HAS_GetRealStatus
#define FMI2_HAS_GetBooleanStatus
#include "fmi2_unsupported.h"
