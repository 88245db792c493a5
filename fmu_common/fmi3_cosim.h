/*
 * The FMI 3.0 co-simulation interface of the project's C FMUs, for their FMI 3.0 editions
 * (AUVPlantC3, ARCControllerC3, ...; written by auv_fmi.packaging.fmi3_edition): the twin of
 * fmi2_cosim.h over the same model code, with the same instances, checks, messages and
 * FMU state (a copy of Data, serialised as its bytes).
 *
 * A model's C file includes this file instead of fmi2_cosim.h when FMI3_EDITION is
 * defined; the edition's own C file defines MODEL3_NAME and MODEL3_TOKEN (its
 * instantiation token) before including the model's. Everything the model defines for
 * fmi2_cosim.h is used as it is there (Data, model_reset, model_initialize, model_step,
 * NAMES, FIRST_OUTPUT, IS_BOOLEAN, IS_INTEGER). Value references are the FMI 2.0 ones
 * plus one: 0 is time, FMI 3.0's independent variable. Real variables are Float64,
 * Integer ones Int32, Boolean ones Boolean. No event mode, no early return.
 */
#ifndef AUV_FMI_FMI3_COSIM_H
#define AUV_FMI_FMI3_COSIM_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "pyrepr.h"

#define WHY_SIZE 400

typedef struct {
    Data data;
    double time;
    fmi3LogMessageCallback log;
    fmi3InstanceEnvironment environment;
    char *instance_name;
} Instance;

static void log_message(Instance *in, fmi3Status status, const char *format, ...)
{
    char message[WHY_SIZE + 200];
    va_list args;
    if (in->log == NULL) return;
    va_start(args, format);
    vsnprintf(message, sizeof(message), format, args);
    va_end(args);
    in->log(in->environment, status, status >= fmi3Error ? "logStatusError" : "logAll",
            message);
}

/* An error of the model: logged as the FMI 2.0 edition logs it, the instance in the error
 * state. */
static fmi3Status model_error(Instance *in, const char *what, const char *why)
{
    in->data.failed = 1;
    log_message(in, fmi3Error, "%s '%s': %s failed: %s", MODEL3_NAME, in->instance_name,
                what, why);
    return fmi3Error;
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate)
{
    Instance *in;
    (void)resourcePath; (void)visible; (void)loggingOn; (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables; (void)nRequiredIntermediateVariables;
    (void)intermediateUpdate;
    if (instanceName == NULL) return NULL;
    if (instantiationToken == NULL || strcmp(instantiationToken, MODEL3_TOKEN) != 0
        || eventModeUsed) {
        if (logMessage)
            logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                       MODEL3_NAME ": wrong instantiation token, or event mode asked for");
        return NULL;
    }
    in = (Instance *)calloc(1, sizeof(Instance));
    if (in == NULL) return NULL;
    in->log = logMessage;
    in->environment = instanceEnvironment;
    in->instance_name = (char *)malloc(strlen(instanceName) + 1);
    if (in->instance_name == NULL) { free(in); return NULL; }
    strcpy(in->instance_name, instanceName);
    model_reset(&in->data);
    return in;
}

void fmi3FreeInstance(fmi3Instance instance)
{
    Instance *in = (Instance *)instance;
    if (in == NULL) return;
    free(in->instance_name);
    free(in);
}

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t n,
                               const fmi3String categories[])
{ (void)instance; (void)loggingOn; (void)n; (void)categories; return fmi3OK; }

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime)
{
    Instance *in = (Instance *)instance;
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    in->data.start_time = in->time = startTime;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance)
{
    Instance *in = (Instance *)instance;
    char why[WHY_SIZE];
    if (model_initialize(&in->data, why, sizeof(why)) != 0)
        return model_error(in, "initialisation", why);
    return fmi3OK;
}

fmi3Status fmi3EnterStepMode(fmi3Instance instance) { (void)instance; return fmi3OK; }
fmi3Status fmi3Terminate(fmi3Instance instance) { (void)instance; return fmi3OK; }

fmi3Status fmi3Reset(fmi3Instance instance)
{
    Instance *in = (Instance *)instance;
    model_reset(&in->data); /* as right after instantiation */
    in->time = 0.0;
    return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noPrior,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    Instance *in = (Instance *)instance;
    char why[WHY_SIZE];
    (void)noPrior;
    *eventHandlingNeeded = *terminateSimulation = *earlyReturn = fmi3False;
    *lastSuccessfulTime = t;
    if (in->data.failed) {
        log_message(in, fmi3Error, "doStep at t = %.6g s refused: the instance is in the "
                    "error state after an earlier error", t);
        return fmi3Error;
    }
    if (model_step(&in->data, t, h, why, sizeof(why)) != 0)
        return model_error(in, "doStep", why);
    in->time = *lastSuccessfulTime = t + h;
    return fmi3OK;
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

enum { TYPE_FLOAT64, TYPE_BOOLEAN, TYPE_INT32 };

/* The model's index of FMI 3.0 value reference vr3 (vr3 - 1) if it exists with this type
 * (TYPE_*), else -1, logged as an error; settable: also refuse the outputs. */
static long model_index(Instance *in, fmi3ValueReference vr3, int type, int settable)
{
    static const char *const TYPES[] = {"Float64", "Boolean", "Int32"};
    const fmi3ValueReference vr = vr3 - 1;
    if (vr3 < 1 || vr >= N_VARIABLES || IS_BOOLEAN_VR(vr) != (type == TYPE_BOOLEAN)
        || IS_INTEGER_VR(vr) != (type == TYPE_INT32)) {
        log_message(in, fmi3Error, "%s '%s': no %s variable has value reference %u",
                    MODEL3_NAME, in->instance_name, TYPES[type], (unsigned)vr3);
        return -1;
    }
    if (settable && vr >= FIRST_OUTPUT) {
        log_message(in, fmi3Error, "%s '%s': variable %s (value reference %u) is an output, "
                    "not settable", MODEL3_NAME, in->instance_name, NAMES[vr], (unsigned)vr3);
        return -1;
    }
    return (long)vr;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                          fmi3Float64 values[], size_t nValues)
{
    Instance *in = (Instance *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        long j;
        if (vr[i] == 0) { values[i] = in->time; continue; }
        if ((j = model_index(in, vr[i], TYPE_FLOAT64, 0)) < 0) return fmi3Error;
        values[i] = in->data.r[j];
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                          const fmi3Float64 values[], size_t nValues)
{
    Instance *in = (Instance *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        long j = model_index(in, vr[i], TYPE_FLOAT64, 1);
        if (j < 0) return fmi3Error;
        in->data.r[j] = values[i];
    }
    return fmi3OK;
}

#ifdef MODEL_HAS_BOOLEANS
fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                          fmi3Boolean values[], size_t nValues)
{
    Instance *in = (Instance *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        long j = model_index(in, vr[i], TYPE_BOOLEAN, 0);
        if (j < 0) return fmi3Error;
        values[i] = in->data.r[j] != 0.0 ? fmi3True : fmi3False;
    }
    return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                          const fmi3Boolean values[], size_t nValues)
{
    Instance *in = (Instance *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        long j = model_index(in, vr[i], TYPE_BOOLEAN, 1);
        if (j < 0) return fmi3Error;
        in->data.r[j] = values[i] ? 1.0 : 0.0;
    }
    return fmi3OK;
}
#define FMI3_HAS_GetBoolean
#define FMI3_HAS_SetBoolean
#endif

#ifdef MODEL_HAS_INTEGERS
fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                        fmi3Int32 values[], size_t nValues)
{
    Instance *in = (Instance *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        long j = model_index(in, vr[i], TYPE_INT32, 0);
        if (j < 0) return fmi3Error;
        values[i] = (fmi3Int32)in->data.r[j];
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                        const fmi3Int32 values[], size_t nValues)
{
    Instance *in = (Instance *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        long j = model_index(in, vr[i], TYPE_INT32, 1);
        if (j < 0) return fmi3Error;
        in->data.r[j] = (double)values[i];
    }
    return fmi3OK;
}
#define FMI3_HAS_GetInt32
#define FMI3_HAS_SetInt32
#endif

/* FMU state: a copy of Data (which holds no pointer) */
fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    Data *copy = *state ? (Data *)*state : (Data *)malloc(sizeof(Data));
    if (copy == NULL) return fmi3Error;
    *copy = ((Instance *)instance)->data;
    *state = copy;
    return fmi3OK;
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state)
{
    if (state == NULL) return fmi3Error;
    ((Instance *)instance)->data = *(Data *)state;
    return fmi3OK;
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    (void)instance;
    free(*state);
    *state = NULL;
    return fmi3OK;
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState state, size_t *size)
{
    (void)instance; (void)state;
    *size = sizeof(Data);
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state,
                                 fmi3Byte serialized[], size_t size)
{
    (void)instance;
    if (size != sizeof(Data)) return fmi3Error;
    memcpy(serialized, state, sizeof(Data));
    return fmi3OK;
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serialized[],
                                   size_t size, fmi3FMUState *state)
{
    Instance *in = (Instance *)instance;
    Data *copy;
    if (size != sizeof(Data)) {
        log_message(in, fmi3Error, "%s '%s': a serialised state of %zu bytes is not one of "
                    "this FMU (%zu bytes)", MODEL3_NAME, in->instance_name, size, sizeof(Data));
        return fmi3Error;
    }
    copy = (Data *)malloc(sizeof(Data));
    if (copy == NULL) return fmi3Error;
    memcpy(copy, serialized, sizeof(Data));
    *state = copy;
    return fmi3OK;
}

#define FMI3_HAS_SetDebugLogging
#define FMI3_HAS_InstantiateCoSimulation
#define FMI3_HAS_FreeInstance
#define FMI3_HAS_EnterInitializationMode
#define FMI3_HAS_ExitInitializationMode
#define FMI3_HAS_EnterStepMode
#define FMI3_HAS_Terminate
#define FMI3_HAS_Reset
#define FMI3_HAS_DoStep
#define FMI3_HAS_GetFloat64
#define FMI3_HAS_SetFloat64
#define FMI3_HAS_GetFMUState
#define FMI3_HAS_SetFMUState
#define FMI3_HAS_FreeFMUState
#define FMI3_HAS_SerializedFMUStateSize
#define FMI3_HAS_SerializeFMUState
#define FMI3_HAS_DeserializeFMUState
#include "fmi3_unsupported.h"

#endif
