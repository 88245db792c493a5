/* level' = gain * drive, drive held over the step: a minimal FMI 2.0 co-simulation FMU
   for the master's tests, with port names unlike any of the project's. */
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

typedef struct { double r[4]; } Data;
enum { GAIN, LEVEL0, DRIVE, LEVEL };

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Component fmi2Instantiate(fmi2String n, fmi2Type t, fmi2String g, fmi2String r,
                              const fmi2CallbackFunctions *f, fmi2Boolean v, fmi2Boolean l)
{
    Data *d = (Data *)calloc(1, sizeof(Data));
    (void)n; (void)t; (void)g; (void)r; (void)f; (void)v; (void)l;
    if (d) d->r[GAIN] = 1.0;
    return d;
}
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean o, size_t n, const fmi2String s[])
{ (void)c; (void)o; (void)n; (void)s; return fmi2OK; }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0, fmi2Boolean d, fmi2Real e)
{ (void)c; (void)a; (void)b; (void)t0; (void)d; (void)e; return fmi2OK; }
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { Data *d = (Data *)c; d->r[LEVEL] = d->r[LEVEL0]; return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { memset(c, 0, sizeof(Data)); ((Data *)c)->r[GAIN] = 1.0; return fmi2OK; }
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean p)
{ Data *d = (Data *)c; (void)t; (void)p; d->r[LEVEL] += d->r[GAIN] * d->r[DRIVE] * h; return fmi2OK; }
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{ size_t i; for (i = 0; i < n; i++) { if (vr[i] > 3) return fmi2Error; v[i] = ((Data *)c)->r[vr[i]]; } return fmi2OK; }
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{ size_t i; for (i = 0; i < n; i++) { if (vr[i] > 2) return fmi2Error; ((Data *)c)->r[vr[i]] = v[i]; } return fmi2OK; }
#include "fmi2_unsupported.h"
