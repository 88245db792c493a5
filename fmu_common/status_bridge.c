/*
 * Status bridge: the FMU's binary, in front of pythonfmu's own library.
 *
 * pythonfmu 0.7 can only report a Python-side failure as fmi2Fatal (an exception, after
 * which the instance is gone) or as fmi2Discard (do_step returned False). An FMI host
 * expects fmi2Error for an invalid parameter or input. This library forwards every FMI 2.0
 * call to pythonfmu's library, which `auv-fmi build` ships beside it as
 * "pythonfmu-export.so", and after fmi2ExitInitializationMode and fmi2SetFMUstate, and
 * after a discarded fmi2DoStep, it reads the slave's own status through a hidden Integer
 * value reference (fmu_common.slave.STATUS_VR) and returns it when it is worse than the
 * call's. No other call is touched, so the fast path costs nothing.
 *
 * It also makes the FMU work in a native host (no Python in the process):
 *
 * - Before pythonfmu's library is loaded, python_host.c starts the Python recorded at
 *   build time (resources/python_host.cfg), unless the host already runs one.
 * - Exit. pythonfmu's library keeps its interpreter state in a static
 *   std::shared_ptr, which the C++ exit handlers destroy, and its library destructor
 *   (run later, from _dl_fini) assigns nullptr to that destroyed object again: a read of
 *   freed memory and a second release, which aborts some hosts at exit. After loading
 *   it, this library registers an exit handler of its own, which runs before those
 *   (exit handlers run in reverse order of registration) and releases the state through
 *   pythonfmu's exported finalizePythonInterpreter(); both later releases then see an
 *   empty pointer and do nothing.
 * - This library, pythonfmu's and libpython are never unloaded (RTLD_NODELETE; the
 *   handles are kept): the interpreter they share cannot be unloaded or restarted, and
 *   the exit handler must stay valid until exit. A host that unloads and loads the FMU
 *   again gets the same, still running, libraries.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "python_host.h"

#define STATUS_VR ((fmi2ValueReference)2147483647u)
#define INNER_NAME "pythonfmu-export.so"

static void *inner = NULL;
static pthread_mutex_t load_lock = PTHREAD_MUTEX_INITIALIZER;

#define FMI_FUNCTIONS(X) \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance) \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate) \
    X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger) \
    X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate) \
    X(SerializedFMUstateSize) X(SerializeFMUstate) X(DeSerializeFMUstate) \
    X(GetDirectionalDerivative) X(SetRealInputDerivatives) X(GetRealOutputDerivatives) \
    X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus) X(GetIntegerStatus) \
    X(GetBooleanStatus) X(GetStringStatus)

#define DECLARE(name) static fmi2##name##TYPE *p_##name = NULL;
FMI_FUNCTIONS(DECLARE)

static void report(const fmi2CallbackFunctions *functions, fmi2String instanceName,
                   fmi2Status status, const char *category, const char *message)
{
    if (functions != NULL && functions->logger != NULL)
        functions->logger(functions->componentEnvironment, instanceName, status, category,
                          "%s", message);
}

/* Start Python if needed, then load pythonfmu's library from the folder this library
 * was loaded from (python_host_load_inner); 0 after logging why not. Called with
 * load_lock held. */
static int load_inner_locked(const fmi2CallbackFunctions *functions, fmi2String instanceName,
                             fmi2Boolean loggingOn)
{
    char message[16384];
    if (inner != NULL) return 1;
    inner = python_host_load_inner((void *)&load_inner_locked, INNER_NAME, loggingOn,
                                   message, sizeof(message));
    if (inner == NULL) {
        report(functions, instanceName, fmi2Error, "logStatusError", message);
        return 0;
    }
    if (message[0] != '\0') report(functions, instanceName, fmi2OK, "logStatusOK", message);
#define RESOLVE(name) p_##name = (fmi2##name##TYPE *)dlsym(inner, "fmi2" #name);
    FMI_FUNCTIONS(RESOLVE)
    return p_Instantiate != NULL && p_DoStep != NULL && p_GetInteger != NULL;
}

static int load_inner(const fmi2CallbackFunctions *functions, fmi2String instanceName,
                      fmi2Boolean loggingOn)
{
    int loaded;
    pthread_mutex_lock(&load_lock);
    loaded = load_inner_locked(functions, instanceName, loggingOn);
    pthread_mutex_unlock(&load_lock);
    return loaded;
}

/* The slave's own status, or fmi2OK if it cannot be read. */
static fmi2Status slave_status(fmi2Component c)
{
    fmi2ValueReference vr = STATUS_VR;
    fmi2Integer value = fmi2OK;
    if (p_GetInteger(c, &vr, 1, &value) != fmi2OK) return fmi2OK;
    return (value > fmi2OK && value <= fmi2Fatal) ? (fmi2Status)value : fmi2OK;
}

static fmi2Status worse(fmi2Status a, fmi2Status b) { return a > b ? a : b; }

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    if (!load_inner(functions, instanceName, loggingOn)) return NULL;
    return p_Instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible, loggingOn);
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmi2Status status = p_ExitInitializationMode(c);
    return status == fmi2OK ? worse(status, slave_status(c)) : status;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    fmi2Status status = p_DoStep(c, t, h, noSetFMUStatePriorToCurrentPoint);
    return status == fmi2Discard ? worse(status, slave_status(c)) : status;
}

/* Every other function is forwarded unchanged. */
#define FORWARD(name, params, args) \
    fmi2Status fmi2##name params { return p_##name ? p_##name args : fmi2Error; }

void fmi2FreeInstance(fmi2Component c) { if (p_FreeInstance) p_FreeInstance(c); }
FORWARD(SetDebugLogging, (fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]), (c, on, n, cat))
FORWARD(SetupExperiment, (fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real t0, fmi2Boolean sd, fmi2Real t1),
        (c, td, tol, t0, sd, t1))
FORWARD(EnterInitializationMode, (fmi2Component c), (c))
FORWARD(Terminate, (fmi2Component c), (c))
FORWARD(Reset, (fmi2Component c), (c))
FORWARD(GetReal, (fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]), (c, vr, n, v))
FORWARD(GetInteger, (fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]), (c, vr, n, v))
FORWARD(GetBoolean, (fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]), (c, vr, n, v))
FORWARD(GetString, (fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]), (c, vr, n, v))
FORWARD(SetReal, (fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]), (c, vr, n, v))
FORWARD(SetInteger, (fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]), (c, vr, n, v))
FORWARD(SetBoolean, (fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]), (c, vr, n, v))
FORWARD(SetString, (fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]), (c, vr, n, v))
FORWARD(GetFMUstate, (fmi2Component c, fmi2FMUstate *s), (c, s))
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s)
{
    fmi2Status status = p_SetFMUstate ? p_SetFMUstate(c, s) : fmi2Error;
    return status == fmi2OK ? worse(status, slave_status(c)) : status;
}
FORWARD(FreeFMUstate, (fmi2Component c, fmi2FMUstate *s), (c, s))
FORWARD(SerializedFMUstateSize, (fmi2Component c, fmi2FMUstate s, size_t *n), (c, s, n))
FORWARD(SerializeFMUstate, (fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n), (c, s, b, n))
FORWARD(DeSerializeFMUstate, (fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s), (c, b, n, s))
FORWARD(GetDirectionalDerivative,
        (fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz,
         const fmi2Real dv[], fmi2Real dz[]), (c, u, nu, z, nz, dv, dz))
FORWARD(SetRealInputDerivatives,
        (fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], const fmi2Real v[]),
        (c, vr, n, o, v))
FORWARD(GetRealOutputDerivatives,
        (fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], fmi2Real v[]),
        (c, vr, n, o, v))
FORWARD(CancelStep, (fmi2Component c), (c))
FORWARD(GetStatus, (fmi2Component c, const fmi2StatusKind k, fmi2Status *v), (c, k, v))
FORWARD(GetRealStatus, (fmi2Component c, const fmi2StatusKind k, fmi2Real *v), (c, k, v))
FORWARD(GetIntegerStatus, (fmi2Component c, const fmi2StatusKind k, fmi2Integer *v), (c, k, v))
FORWARD(GetBooleanStatus, (fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v), (c, k, v))
FORWARD(GetStringStatus, (fmi2Component c, const fmi2StatusKind k, fmi2String *v), (c, k, v))
