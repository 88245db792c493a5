/* Reports the communication steps the master gave it (h_min, h_max), how often it
 * stepped, the input it saw at its last step and the time it reached: for the master's
 * multi-rate tests. It declares that it cannot handle variable communication steps. */
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

typedef struct { double r[6]; } Data;
enum { U, H_MIN, H_MAX, U_SEEN, STEPS, T_END };

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Component fmi2Instantiate(fmi2String n, fmi2Type t, fmi2String g, fmi2String r,
                              const fmi2CallbackFunctions *f, fmi2Boolean v, fmi2Boolean l)
{ (void)n; (void)t; (void)g; (void)r; (void)f; (void)v; (void)l; return calloc(1, sizeof(Data)); }
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean o, size_t n, const fmi2String s[])
{ (void)c; (void)o; (void)n; (void)s; return fmi2OK; }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0, fmi2Boolean d, fmi2Real e)
{ (void)a; (void)b; (void)d; (void)e; ((Data *)c)->r[T_END] = t0; return fmi2OK; }
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { memset(c, 0, sizeof(Data)); return fmi2OK; }
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean p)
{
    Data *d = (Data *)c;
    (void)p;
    if (d->r[STEPS] == 0 || h < d->r[H_MIN]) d->r[H_MIN] = h;
    if (d->r[STEPS] == 0 || h > d->r[H_MAX]) d->r[H_MAX] = h;
    d->r[U_SEEN] = d->r[U];
    d->r[STEPS] += 1;
    d->r[T_END] = t + h;
    return fmi2OK;
}
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{ size_t i; for (i = 0; i < n; i++) { if (vr[i] > 5) return fmi2Error; v[i] = ((Data *)c)->r[vr[i]]; } return fmi2OK; }
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{ size_t i; for (i = 0; i < n; i++) { if (vr[i] > 5) return fmi2Error; ((Data *)c)->r[vr[i]] = v[i]; } return fmi2OK; }
#include "fmi2_unsupported.h"
