/*
 * The FMI 2.0 co-simulation interface of the project's C FMUs (AUVPlantC, ARCControllerC,
 * HelixReferenceC and the realistic loop's NavigationSensorsC, NavigationFilterC,
 * ThrustersC, OceanCurrentC), written once: instances, variable access by value
 * reference, status and error messages as the Python FMUs give them (fmu_common/slave.py),
 * and the complete FMU state (a copy of the model's Data, serialised as its bytes).
 *
 * Before including this file after fmi2Functions.h, a model defines
 *   MODEL_NAME, MODEL_GUID, N_VARIABLES, FIRST_OUTPUT (value references from it on are
 *   outputs, not settable) and NAMES[N_VARIABLES];
 *   IS_BOOLEAN[N_VARIABLES] and MODEL_HAS_BOOLEANS if it has Boolean variables (stored
 *   in r[] as 1 / 0), IS_INTEGER[N_VARIABLES] and MODEL_HAS_INTEGERS if it has Integer
 *   ones (stored in r[] exactly, as every 32-bit integer is a double);
 *   a type Data holding at least: double r[N_VARIABLES] (every variable by value
 *   reference), double start_time, int failed; Data must hold no pointer (it is copied);
 *   static void model_reset(Data *d): every variable at its start value;
 *   static int model_initialize(Data *d, char *why, size_t size) and
 *   static int model_step(Data *d, double t, double h, char *why, size_t size): 0 when
 *   done, otherwise nonzero with the reason written to why ("parameter m_u = -1.0 must
 *   be > 0").
 */
#ifndef AUV_FMI_FMI2_COSIM_H
#define AUV_FMI_FMI2_COSIM_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pyrepr.h"

#define WHY_SIZE 400

typedef struct {
    Data data;
    fmi2CallbackFunctions callbacks;
    char *instance_name;
} Instance;

static void log_message(Instance *in, fmi2Status status, const char *format, ...)
{
    char message[WHY_SIZE + 200];
    va_list args;
    if (in->callbacks.logger == NULL) return;
    va_start(args, format);
    vsnprintf(message, sizeof(message), format, args);
    va_end(args);
    in->callbacks.logger(in->callbacks.componentEnvironment, in->instance_name, status,
                         status >= fmi2Error ? "logStatusError" : "logAll", "%s", message);
}

/* An error of the model: logged as the Python FMUs log it, the instance in the error state. */
static fmi2Status model_error(Instance *in, const char *what, const char *why)
{
    in->data.failed = 1;
    log_message(in, fmi2Error, "%s '%s': %s failed: %s", MODEL_NAME, in->instance_name, what,
                why);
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
    if (type != fmi2CoSimulation || guid == NULL || strcmp(guid, MODEL_GUID) != 0) {
        if (callbacks->logger)
            callbacks->logger(callbacks->componentEnvironment, name, fmi2Error, "logStatusError",
                              "%s: wrong FMU type or GUID", MODEL_NAME);
        return NULL;
    }
    in = (Instance *)calloc(1, sizeof(Instance));
    if (in == NULL) return NULL;
    in->callbacks = *callbacks;
    in->instance_name = (char *)malloc(strlen(name) + 1);
    if (in->instance_name == NULL) { free(in); return NULL; }
    strcpy(in->instance_name, name);
    model_reset(&in->data);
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
    char why[WHY_SIZE];
    if (model_initialize(&in->data, why, sizeof(why)) != 0)
        return model_error(in, "initialisation", why);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2Reset(fmi2Component c)
{
    model_reset(&((Instance *)c)->data); /* as right after fmi2Instantiate */
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noPrior)
{
    Instance *in = (Instance *)c;
    char why[WHY_SIZE];
    (void)noPrior;
    if (in->data.failed) {
        log_message(in, fmi2Error, "doStep at t = %.6g s refused: the instance is in the "
                    "error state after an earlier error", t);
        return fmi2Error;
    }
    if (model_step(&in->data, t, h, why, sizeof(why)) != 0)
        return model_error(in, "doStep", why);
    return fmi2OK;
}

#ifdef MODEL_HAS_BOOLEANS
#define IS_BOOLEAN_VR(vr) (IS_BOOLEAN[vr])
#else
#define IS_BOOLEAN_VR(vr) 0
#endif
#ifdef MODEL_HAS_INTEGERS
#define IS_INTEGER_VR(vr) (IS_INTEGER[vr])
#else
#define IS_INTEGER_VR(vr) 0
#endif

enum { TYPE_REAL, TYPE_BOOLEAN, TYPE_INTEGER };

/* 0 if value reference vr exists with this type (TYPE_*), else logged as an error;
 * settable: also refuse the outputs. */
static int bad_reference(Instance *in, fmi2ValueReference vr, int type, int settable)
{
    static const char *const TYPES[] = {"Real", "Boolean", "Integer"};
    if (vr >= N_VARIABLES || IS_BOOLEAN_VR(vr) != (type == TYPE_BOOLEAN)
        || IS_INTEGER_VR(vr) != (type == TYPE_INTEGER)) {
        log_message(in, fmi2Error, "%s '%s': no %s variable has value reference %u",
                    MODEL_NAME, in->instance_name, TYPES[type], vr);
        return 1;
    }
    if (settable && vr >= FIRST_OUTPUT) {
        log_message(in, fmi2Error, "%s '%s': variable %s (value reference %u) is an output, "
                    "not settable", MODEL_NAME, in->instance_name, NAMES[vr], vr);
        return 1;
    }
    return 0;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{
    Instance *in = (Instance *)c;
    size_t i;
    for (i = 0; i < n; i++) {
        if (bad_reference(in, vr[i], TYPE_REAL, 0)) return fmi2Error;
        v[i] = in->data.r[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{
    Instance *in = (Instance *)c;
    size_t i;
    for (i = 0; i < n; i++) {
        if (bad_reference(in, vr[i], TYPE_REAL, 1)) return fmi2Error;
        in->data.r[vr[i]] = v[i];
    }
    return fmi2OK;
}

#ifdef MODEL_HAS_BOOLEANS
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[])
{
    Instance *in = (Instance *)c;
    size_t i;
    for (i = 0; i < n; i++) {
        if (bad_reference(in, vr[i], TYPE_BOOLEAN, 0)) return fmi2Error;
        v[i] = in->data.r[vr[i]] != 0.0 ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[])
{
    Instance *in = (Instance *)c;
    size_t i;
    for (i = 0; i < n; i++) {
        if (bad_reference(in, vr[i], TYPE_BOOLEAN, 1)) return fmi2Error;
        in->data.r[vr[i]] = v[i] ? 1.0 : 0.0;
    }
    return fmi2OK;
}
#define FMI2_HAS_GetBoolean
#define FMI2_HAS_SetBoolean
#endif

#ifdef MODEL_HAS_INTEGERS
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[])
{
    Instance *in = (Instance *)c;
    size_t i;
    for (i = 0; i < n; i++) {
        if (bad_reference(in, vr[i], TYPE_INTEGER, 0)) return fmi2Error;
        v[i] = (fmi2Integer)in->data.r[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[])
{
    Instance *in = (Instance *)c;
    size_t i;
    for (i = 0; i < n; i++) {
        if (bad_reference(in, vr[i], TYPE_INTEGER, 1)) return fmi2Error;
        in->data.r[vr[i]] = (double)v[i];
    }
    return fmi2OK;
}
#define FMI2_HAS_GetInteger
#define FMI2_HAS_SetInteger
#endif

/* FMU state: a copy of Data (which holds no pointer) */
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
    Instance *in = (Instance *)c;
    Data *copy;
    if (size != sizeof(Data)) {
        log_message(in, fmi2Error, "%s '%s': a serialised state of %zu bytes is not one of "
                    "this FMU (%zu bytes)", MODEL_NAME, in->instance_name, size, sizeof(Data));
        return fmi2Error;
    }
    copy = (Data *)malloc(sizeof(Data));
    if (copy == NULL) return fmi2Error;
    memcpy(copy, bytes, sizeof(Data));
    *s = copy;
    return fmi2OK;
}

#define FMI2_HAS_FMUstate
#include "fmi2_unsupported.h"

#endif
