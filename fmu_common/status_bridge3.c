/*
 * Status bridge for FMI 3.0: the binary of a pythonfmu3 FMU, in front of pythonfmu3's own
 * library, as status_bridge.c is for pythonfmu's FMI 2.0 one (read it first: the Python
 * launcher, the exit handler and never unloading are the same, python_host.c).
 *
 * pythonfmu3 0.3.4 reports a failed fmi3DoStep itself: the guard
 * (fmu_common/guard3.py) returns a step result with status error and pythonfmu3 returns
 * fmi3Error. fmi3ExitInitializationMode, fmi3SetFMUState and fmi3DeserializeFMUState have
 * no such way (an exception there is fmi3Fatal and drops the Python object), so after
 * each of them this library reads the slave's own status through the hidden Int32 value
 * reference STATUS_VR (fmu_common.guard.STATUS_VR) and returns it when it is worse than
 * the call's. Every other function is forwarded unchanged.
 *
 * A host may resolve every function of FMI 3.0 (fmpy does): all are defined here, and a
 * function pythonfmu3's library lacks returns fmi3Error.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <pthread.h>
#include <stddef.h>
#include <string.h>

#include "fmi3Functions.h"
#include "python_host.h"

#define STATUS_VR ((fmi3ValueReference)2147483647u)
#define INNER_NAME "pythonfmu-export.so"

static void *inner = NULL;
static pthread_mutex_t load_lock = PTHREAD_MUTEX_INITIALIZER;

#define FMI3_FUNCTIONS(X) \
    X(GetVersion) X(SetDebugLogging) X(InstantiateModelExchange) \
    X(InstantiateCoSimulation) X(InstantiateScheduledExecution) X(FreeInstance) \
    X(EnterInitializationMode) X(ExitInitializationMode) X(EnterEventMode) X(Terminate) \
    X(Reset) X(GetFloat32) X(GetFloat64) X(GetInt8) X(GetUInt8) X(GetInt16) X(GetUInt16) \
    X(GetInt32) X(GetUInt32) X(GetInt64) X(GetUInt64) X(GetBoolean) X(GetString) \
    X(GetBinary) X(GetClock) X(SetFloat32) X(SetFloat64) X(SetInt8) X(SetUInt8) \
    X(SetInt16) X(SetUInt16) X(SetInt32) X(SetUInt32) X(SetInt64) X(SetUInt64) \
    X(SetBoolean) X(SetString) X(SetBinary) X(SetClock) \
    X(GetNumberOfVariableDependencies) X(GetVariableDependencies) X(GetFMUState) \
    X(SetFMUState) X(FreeFMUState) X(SerializedFMUStateSize) X(SerializeFMUState) \
    X(DeserializeFMUState) X(GetDirectionalDerivative) X(GetAdjointDerivative) \
    X(EnterConfigurationMode) X(ExitConfigurationMode) X(GetIntervalDecimal) \
    X(GetIntervalFraction) X(GetShiftDecimal) X(GetShiftFraction) X(SetIntervalDecimal) \
    X(SetIntervalFraction) X(SetShiftDecimal) X(SetShiftFraction) \
    X(EvaluateDiscreteStates) X(UpdateDiscreteStates) X(EnterContinuousTimeMode) \
    X(CompletedIntegratorStep) X(SetTime) X(SetContinuousStates) \
    X(GetContinuousStateDerivatives) X(GetEventIndicators) X(GetContinuousStates) \
    X(GetNominalsOfContinuousStates) X(GetNumberOfEventIndicators) \
    X(GetNumberOfContinuousStates) X(EnterStepMode) X(GetOutputDerivatives) X(DoStep) \
    X(ActivateModelPartition)

#define DECLARE(name) static fmi3##name##TYPE *p_##name = NULL;
FMI3_FUNCTIONS(DECLARE)

/* Start Python if needed, then load pythonfmu3's library beside this one; 0 after
 * logging why not (through the host's logger, which FMI 3.0 passes to each instance). */
static int load_inner(fmi3String instanceName, fmi3Boolean loggingOn,
                      fmi3InstanceEnvironment environment, fmi3LogMessageCallback logMessage)
{
    char message[16384];
    int loaded = 1;
    (void)instanceName;
    pthread_mutex_lock(&load_lock);
    if (inner == NULL) {
        inner = python_host_load_inner((void *)&load_inner, INNER_NAME, loggingOn, message,
                                       sizeof(message));
        if (inner == NULL) {
            if (logMessage != NULL) logMessage(environment, fmi3Error, "logStatusError", message);
            loaded = 0;
        } else {
            if (message[0] != '\0' && logMessage != NULL)
                logMessage(environment, fmi3OK, "logStatusOK", message);
#define RESOLVE(name) p_##name = (fmi3##name##TYPE *)dlsym(inner, "fmi3" #name);
            FMI3_FUNCTIONS(RESOLVE)
            loaded = p_InstantiateCoSimulation != NULL && p_DoStep != NULL &&
                     p_GetInt32 != NULL;
        }
    }
    pthread_mutex_unlock(&load_lock);
    return loaded;
}

/* The slave's own status, or fmi3OK if it cannot be read. */
static fmi3Status slave_status(fmi3Instance c)
{
    fmi3ValueReference vr = STATUS_VR;
    fmi3Int32 value = fmi3OK;
    if (p_GetInt32(c, &vr, 1, &value, 1) != fmi3OK) return fmi3OK;
    return (value > fmi3OK && value <= fmi3Fatal) ? (fmi3Status)value : fmi3OK;
}

/* `status`, or the slave's own when the call itself said OK and the slave is worse */
static fmi3Status checked(fmi3Instance c, fmi3Status status)
{
    fmi3Status own;
    if (status != fmi3OK) return status;
    own = slave_status(c);
    return own > status ? own : status;
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate)
{
    if (!load_inner(instanceName, loggingOn, instanceEnvironment, logMessage)) return NULL;
    return p_InstantiateCoSimulation(instanceName, instantiationToken, resourcePath, visible,
                                     loggingOn, eventModeUsed, earlyReturnAllowed,
                                     requiredIntermediateVariables,
                                     nRequiredIntermediateVariables, instanceEnvironment,
                                     logMessage, intermediateUpdate);
}

fmi3Instance fmi3InstantiateModelExchange(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage)
{
    if (!load_inner(instanceName, loggingOn, instanceEnvironment, logMessage) ||
        p_InstantiateModelExchange == NULL) return NULL;
    return p_InstantiateModelExchange(instanceName, instantiationToken, resourcePath, visible,
                                      loggingOn, instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
    fmi3LockPreemptionCallback lockPreemption, fmi3UnlockPreemptionCallback unlockPreemption)
{
    if (!load_inner(instanceName, loggingOn, instanceEnvironment, logMessage) ||
        p_InstantiateScheduledExecution == NULL) return NULL;
    return p_InstantiateScheduledExecution(instanceName, instantiationToken, resourcePath,
                                           visible, loggingOn, instanceEnvironment, logMessage,
                                           clockUpdate, lockPreemption, unlockPreemption);
}

void fmi3FreeInstance(fmi3Instance c) { if (p_FreeInstance) p_FreeInstance(c); }

fmi3Status fmi3ExitInitializationMode(fmi3Instance c)
{
    return p_ExitInitializationMode ? checked(c, p_ExitInitializationMode(c)) : fmi3Error;
}

fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState s)
{
    return p_SetFMUState ? checked(c, p_SetFMUState(c, s)) : fmi3Error;
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte b[], size_t n,
                                   fmi3FMUState *s)
{
    return p_DeserializeFMUState ? checked(c, p_DeserializeFMUState(c, b, n, s)) : fmi3Error;
}

/* Every other function is forwarded unchanged. */
#define FORWARD(name, params, args) \
    fmi3Status fmi3##name params { return p_##name ? p_##name args : fmi3Error; }
#define INSTANCE_ONLY(name) FORWARD(name, (fmi3Instance c), (c))
/* the getters and setters of one type: (instance, vr[], nvr, values[], nValues) */
#define GET_SET(type) \
    FORWARD(Get##type, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, \
                        fmi3##type v[], size_t n), (c, vr, nvr, v, n)) \
    FORWARD(Set##type, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, \
                        const fmi3##type v[], size_t n), (c, vr, nvr, v, n))

FORWARD(SetDebugLogging, (fmi3Instance c, fmi3Boolean on, size_t n, const fmi3String cat[]),
        (c, on, n, cat))
FORWARD(EnterInitializationMode, (fmi3Instance c, fmi3Boolean td, fmi3Float64 tol,
                                  fmi3Float64 t0, fmi3Boolean sd, fmi3Float64 t1),
        (c, td, tol, t0, sd, t1))
INSTANCE_ONLY(EnterEventMode)
INSTANCE_ONLY(Terminate)
INSTANCE_ONLY(Reset)
GET_SET(Float32) GET_SET(Float64) GET_SET(Int8) GET_SET(UInt8) GET_SET(Int16)
GET_SET(UInt16) GET_SET(Int32) GET_SET(UInt32) GET_SET(Int64) GET_SET(UInt64)
GET_SET(Boolean) GET_SET(String)
FORWARD(GetBinary, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, size_t sizes[],
                    fmi3Binary v[], size_t n), (c, vr, nvr, sizes, v, n))
FORWARD(SetBinary, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                    const size_t sizes[], const fmi3Binary v[], size_t n),
        (c, vr, nvr, sizes, v, n))
FORWARD(GetClock, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Clock v[]),
        (c, vr, nvr, v))
FORWARD(SetClock, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                   const fmi3Clock v[]), (c, vr, nvr, v))
FORWARD(GetNumberOfVariableDependencies, (fmi3Instance c, fmi3ValueReference vr, size_t *n),
        (c, vr, n))
FORWARD(GetVariableDependencies, (fmi3Instance c, fmi3ValueReference dependent,
                                  size_t elementsOfDependent[], fmi3ValueReference independents[],
                                  size_t elementsOfIndependents[], fmi3DependencyKind kinds[],
                                  size_t n),
        (c, dependent, elementsOfDependent, independents, elementsOfIndependents, kinds, n))
FORWARD(GetFMUState, (fmi3Instance c, fmi3FMUState *s), (c, s))
FORWARD(FreeFMUState, (fmi3Instance c, fmi3FMUState *s), (c, s))
FORWARD(SerializedFMUStateSize, (fmi3Instance c, fmi3FMUState s, size_t *n), (c, s, n))
FORWARD(SerializeFMUState, (fmi3Instance c, fmi3FMUState s, fmi3Byte b[], size_t n),
        (c, s, b, n))
FORWARD(GetDirectionalDerivative, (fmi3Instance c, const fmi3ValueReference unknowns[],
                                   size_t nu, const fmi3ValueReference knowns[], size_t nk,
                                   const fmi3Float64 seed[], size_t ns,
                                   fmi3Float64 sensitivity[], size_t nsens),
        (c, unknowns, nu, knowns, nk, seed, ns, sensitivity, nsens))
FORWARD(GetAdjointDerivative, (fmi3Instance c, const fmi3ValueReference unknowns[],
                               size_t nu, const fmi3ValueReference knowns[], size_t nk,
                               const fmi3Float64 seed[], size_t ns,
                               fmi3Float64 sensitivity[], size_t nsens),
        (c, unknowns, nu, knowns, nk, seed, ns, sensitivity, nsens))
INSTANCE_ONLY(EnterConfigurationMode)
INSTANCE_ONLY(ExitConfigurationMode)
FORWARD(GetIntervalDecimal, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                             fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[]),
        (c, vr, nvr, intervals, qualifiers))
FORWARD(GetIntervalFraction, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                              fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                              fmi3IntervalQualifier qualifiers[]),
        (c, vr, nvr, counters, resolutions, qualifiers))
FORWARD(GetShiftDecimal, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float64 shifts[]), (c, vr, nvr, shifts))
FORWARD(GetShiftFraction, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                           fmi3UInt64 counters[], fmi3UInt64 resolutions[]),
        (c, vr, nvr, counters, resolutions))
FORWARD(SetIntervalDecimal, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                             const fmi3Float64 intervals[]), (c, vr, nvr, intervals))
FORWARD(SetIntervalFraction, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                              const fmi3UInt64 counters[], const fmi3UInt64 resolutions[]),
        (c, vr, nvr, counters, resolutions))
FORWARD(SetShiftDecimal, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 shifts[]), (c, vr, nvr, shifts))
FORWARD(SetShiftFraction, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                           const fmi3UInt64 counters[], const fmi3UInt64 resolutions[]),
        (c, vr, nvr, counters, resolutions))
INSTANCE_ONLY(EvaluateDiscreteStates)
FORWARD(UpdateDiscreteStates, (fmi3Instance c, fmi3Boolean *update, fmi3Boolean *terminate,
                               fmi3Boolean *nominalsChanged, fmi3Boolean *valuesChanged,
                               fmi3Boolean *nextDefined, fmi3Float64 *next),
        (c, update, terminate, nominalsChanged, valuesChanged, nextDefined, next))
INSTANCE_ONLY(EnterContinuousTimeMode)
FORWARD(CompletedIntegratorStep, (fmi3Instance c, fmi3Boolean noSetPrior,
                                  fmi3Boolean *enterEventMode, fmi3Boolean *terminate),
        (c, noSetPrior, enterEventMode, terminate))
FORWARD(SetTime, (fmi3Instance c, fmi3Float64 t), (c, t))
FORWARD(SetContinuousStates, (fmi3Instance c, const fmi3Float64 x[], size_t n), (c, x, n))
FORWARD(GetContinuousStateDerivatives, (fmi3Instance c, fmi3Float64 dx[], size_t n),
        (c, dx, n))
FORWARD(GetEventIndicators, (fmi3Instance c, fmi3Float64 z[], size_t n), (c, z, n))
FORWARD(GetContinuousStates, (fmi3Instance c, fmi3Float64 x[], size_t n), (c, x, n))
FORWARD(GetNominalsOfContinuousStates, (fmi3Instance c, fmi3Float64 nominals[], size_t n),
        (c, nominals, n))
FORWARD(GetNumberOfEventIndicators, (fmi3Instance c, size_t *n), (c, n))
FORWARD(GetNumberOfContinuousStates, (fmi3Instance c, size_t *n), (c, n))
INSTANCE_ONLY(EnterStepMode)
FORWARD(GetOutputDerivatives, (fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                               const fmi3Int32 orders[], fmi3Float64 v[], size_t n),
        (c, vr, nvr, orders, v, n))

/* fmi3DoStep's four outputs are the FMU's to set (FMI 3.0, section 4.2.1). pythonfmu3 0.3.4
 * sets only terminateSimulation, and only when do_step returns a result with it: a host
 * would read the other three (and that one after a plain True) from its own
 * uninitialised memory, as valgrind showed in the plain C loop. They are set here first:
 * no event, no termination, no early return, the step done to t + h. */
fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noSetPrior,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminate,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    if (p_DoStep == NULL) return fmi3Error;
    if (eventHandlingNeeded != NULL) *eventHandlingNeeded = fmi3False;
    if (terminate != NULL) *terminate = fmi3False;
    if (earlyReturn != NULL) *earlyReturn = fmi3False;
    if (lastSuccessfulTime != NULL) *lastSuccessfulTime = t + h;
    return p_DoStep(c, t, h, noSetPrior, eventHandlingNeeded, terminate, earlyReturn,
                    lastSuccessfulTime);
}
FORWARD(ActivateModelPartition, (fmi3Instance c, fmi3ValueReference clock, fmi3Float64 t),
        (c, clock, t))
