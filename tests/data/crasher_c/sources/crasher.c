/* level' = gain: a minimal FMI 2.0 co-simulation FMU that kills or hangs the process
   that calls it, for the master's crash-isolation tests (master.isolation). Once
   gain > 1.5 and level > threshold, fmi2DoStep fails the way ``mode`` says: 1 writes
   through a null pointer (SIGSEGV), 2 calls abort() (SIGABRT), 3 calls exit(3), 4 never
   returns, 5 recurses until the stack overflows (SIGSEGV); and as an FMU may fail
   without harm to the process, 6 returns fmi2Error, 7 makes level NaN.

   fmi2Instantiate hangs when the environment variable CRASHER_HANG_FILE names a file
   whose number (0 if empty) is odd; it writes the number plus one back first, so that
   of the runs sharing that file every second one hangs, whichever process makes it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "fmi2Functions.h"

typedef struct { double r[3]; int mode; } Data;
enum { GAIN, THRESHOLD, LEVEL };

static void hang(void) { for (;;) pause(); }

static int deep(int n)
{
    volatile char frame[4096];
    frame[0] = (char)n;
    return deep(n + 1) + frame[0];
}

static void fail(int mode)
{
    switch (mode) {
    case 1: { volatile int *nowhere = NULL; *nowhere = 1; break; }
    case 2: abort();
    case 3: exit(3);
    case 4: hang(); break;
    case 5: (void)deep(0); break;
    default: break;
    }
}

static void maybe_hang_in_instantiate(void)
{
    const char *path = getenv("CRASHER_HANG_FILE");
    FILE *f;
    long n = 0;
    if (!path || !*path) return;
    f = fopen(path, "r");
    if (f) { if (fscanf(f, "%ld", &n) != 1) n = 0; fclose(f); }
    f = fopen(path, "w");
    if (f) { fprintf(f, "%ld\n", n + 1); fclose(f); }
    if (n % 2 == 1) hang();
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Component fmi2Instantiate(fmi2String n, fmi2Type t, fmi2String g, fmi2String r,
                              const fmi2CallbackFunctions *f, fmi2Boolean v, fmi2Boolean l)
{
    Data *d;
    (void)n; (void)t; (void)g; (void)r; (void)f; (void)v; (void)l;
    maybe_hang_in_instantiate();
    d = (Data *)calloc(1, sizeof(Data));
    if (d) { d->r[GAIN] = 1.0; d->r[THRESHOLD] = 0.49; d->mode = 1; }
    return d;
}
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean o, size_t n, const fmi2String s[])
{ (void)c; (void)o; (void)n; (void)s; return fmi2OK; }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0, fmi2Boolean d, fmi2Real e)
{ (void)c; (void)a; (void)b; (void)t0; (void)d; (void)e; return fmi2OK; }
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c)
{ Data *d = (Data *)c; memset(d, 0, sizeof(Data)); d->r[GAIN] = 1.0; d->r[THRESHOLD] = 0.49; d->mode = 1; return fmi2OK; }
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean p)
{
    Data *d = (Data *)c;
    (void)t; (void)p;
    if (d->r[GAIN] > 1.5 && d->r[LEVEL] > d->r[THRESHOLD]) {
        if (d->mode == 6) return fmi2Error;
        if (d->mode == 7) { d->r[LEVEL] = NAN; return fmi2OK; }
        fail(d->mode);
    }
    d->r[LEVEL] += d->r[GAIN] * h;
    return fmi2OK;
}
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{ size_t i; for (i = 0; i < n; i++) { if (vr[i] > 2) return fmi2Error; v[i] = ((Data *)c)->r[vr[i]]; } return fmi2OK; }
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{ size_t i; for (i = 0; i < n; i++) { if (vr[i] > 1) return fmi2Error; ((Data *)c)->r[vr[i]] = v[i]; } return fmi2OK; }
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[])
{ size_t i; for (i = 0; i < n; i++) { if (vr[i] != 0) return fmi2Error; v[i] = ((Data *)c)->mode; } return fmi2OK; }
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[])
{ size_t i; for (i = 0; i < n; i++) { if (vr[i] != 0) return fmi2Error; ((Data *)c)->mode = v[i]; } return fmi2OK; }
#define FMI2_HAS_GetInteger
#define FMI2_HAS_SetInteger
#include "fmi2_unsupported.h"
