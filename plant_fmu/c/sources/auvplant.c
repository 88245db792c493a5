/*
 * AUVPlantC: the 4-DOF underactuated AUV of the paper (auvplant_model.h: eqs (1)-(4) with
 * the corrections of ERRATA.md) as an FMI 2.0 co-simulation FMU. Same model, ports,
 * parameters and integrator as the Python plant (plant_fmu/core.py), so that either can be
 * used; this one needs no Python in the host. AUVPlantC3 is the same model in FMI 3.0.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "auvplant_model.h"

#define GUID "{6b1f0c8e-3d5a-4f7e-9c2b-a1d4e5f60718}"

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
    plant_reset(&in->data);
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
    const char *what = "";
    int bad = plant_check_parameters(&in->data, &what);
    if (bad >= 0) return bad_parameter(in, bad, what);
    plant_initialize(&in->data);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2Reset(fmi2Component c)
{
    plant_reset(&((Instance *)c)->data);
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noPrior)
{
    Instance *in = (Instance *)c;
    int bad;
    (void)noPrior;
    if (in->data.failed) {
        logf_(in, fmi2Error, "AUVPlantC '%s': doStep refused: the instance is in the error state",
              in->instance_name);
        return fmi2Error;
    }
    bad = plant_check_inputs(&in->data);
    if (bad >= 0) return bad_input(in, bad, t);
    plant_step(&in->data, t, h);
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

#define FMI2_HAS_GetInteger
#define FMI2_HAS_SetInteger
#define FMI2_HAS_GetBoolean
#define FMI2_HAS_SetBoolean
#define FMI2_HAS_GetString
#define FMI2_HAS_SetString
#define FMI2_HAS_FMUstate
#include "fmi2_unsupported.h"
