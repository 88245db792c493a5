/* Every FMI 3.0 scalar type as parameter, input and output, for the master's tests.
 * For each numeric type T (Float32 ... UInt64): T_out = T_param + T_in; Boolean:
 * b_out = b_param xor b_in; String: s_out = s_param ":" s_in; Binary: bin_out = bin_param
 * followed by bin_in; Enumeration: e_out = e_in. Value references: 10 k + 1 (parameter),
 * 10 k + 2 (input), 10 k + 3 (output) for the k-th type of TYPES below. The outputs are
 * computed when initialisation ends and after every step. The step that reaches stop_at
 * (value reference 141) stops there and asks to terminate the simulation; the one that
 * reaches fail_at (142) returns fmi3Error, event_at (143) asks for event handling, and
 * from nan_at (144) on float64_out is NaN. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

/* name, C type, index k */
#define NUMERIC(X) \
    X(Float32, fmi3Float32, 0) X(Float64, fmi3Float64, 1) X(Int8, fmi3Int8, 2) \
    X(UInt8, fmi3UInt8, 3) X(Int16, fmi3Int16, 4) X(UInt16, fmi3UInt16, 5) \
    X(Int32, fmi3Int32, 6) X(UInt32, fmi3UInt32, 7) X(Int64, fmi3Int64, 8) \
    X(UInt64, fmi3UInt64, 9)
enum { K_BOOLEAN = 10, K_STRING = 11, K_BINARY = 12, K_ENUMERATION = 13 };
#define MAX_BINARY 64

typedef struct {
#define FIELD(name, type, k) type name[3];
    NUMERIC(FIELD)
    fmi3Boolean Boolean[3];
    char *String[3];
    fmi3Byte Binary[3][MAX_BINARY];
    size_t BinarySize[3];
    fmi3Int64 Enumeration[3];
    fmi3Float64 at[4]; /* stop_at, fail_at, event_at, nan_at: value references 141 ... 144 */
    fmi3LogMessageCallback log;
    fmi3InstanceEnvironment environment;
} Model;

static char *copy(const char *text)
{
    char *c = (char *)malloc(strlen(text ? text : "") + 1);
    if (c) strcpy(c, text ? text : "");
    return c;
}

static void defaults(Model *m)
{
    int j;
    for (j = 0; j < 3; j++) free(m->String[j]);
#define DEFAULT(name, type, k) m->name[0] = (type)(k + 1); m->name[1] = 0; m->name[2] = 0;
    NUMERIC(DEFAULT)
    m->Boolean[0] = m->Boolean[1] = m->Boolean[2] = fmi3False;
    m->String[0] = copy("p"); m->String[1] = copy(""); m->String[2] = copy("");
    m->Binary[0][0] = 0xab; m->BinarySize[0] = 1; m->BinarySize[1] = m->BinarySize[2] = 0;
    m->Enumeration[0] = 2; m->Enumeration[1] = 1; m->Enumeration[2] = 1;
    m->at[0] = m->at[1] = m->at[2] = m->at[3] = 1e300;
}

static void outputs(Model *m)
{
    size_t n = strlen(m->String[0]) + strlen(m->String[1]) + 2;
#define OUTPUT(name, type, k) m->name[2] = (type)(m->name[0] + m->name[1]);
    NUMERIC(OUTPUT)
    m->Boolean[2] = m->Boolean[0] != m->Boolean[1];
    free(m->String[2]);
    m->String[2] = (char *)malloc(n);
    if (m->String[2]) snprintf(m->String[2], n, "%s:%s", m->String[0], m->String[1]);
    m->BinarySize[2] = m->BinarySize[0] + m->BinarySize[1];
    if (m->BinarySize[2] > MAX_BINARY) m->BinarySize[2] = MAX_BINARY;
    memcpy(m->Binary[2], m->Binary[0], m->BinarySize[0]);
    memcpy(m->Binary[2] + m->BinarySize[0], m->Binary[1], m->BinarySize[2] - m->BinarySize[0]);
    m->Enumeration[2] = m->Enumeration[1];
}

static int slot(fmi3ValueReference vr, int k, int setting)
{
    int j = (int)vr - 10 * k - 1;
    if (vr / 10 != (fmi3ValueReference)k || j < 0 || j > 2) return -1;
    return setting && j == 2 ? -1 : j; /* outputs cannot be set */
}

static fmi3Status refuse(Model *m, fmi3ValueReference vr, const char *what)
{
    char text[128];
    snprintf(text, sizeof(text), "%s of value reference %u is not possible", what, (unsigned)vr);
    if (m->log) m->log(m->environment, fmi3Error, "logStatusError", text);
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
    Model *m = (Model *)calloc(1, sizeof(Model));
    (void)instanceName; (void)instantiationToken; (void)resourcePath; (void)visible;
    (void)loggingOn; (void)eventModeUsed; (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables; (void)nRequiredIntermediateVariables;
    (void)intermediateUpdate;
    if (!m) return NULL;
    m->log = logMessage;
    m->environment = instanceEnvironment;
    defaults(m);
    return m;
}

void fmi3FreeInstance(fmi3Instance instance)
{
    Model *m = (Model *)instance;
    int j;
    if (!m) return;
    for (j = 0; j < 3; j++) free(m->String[j]);
    free(m);
}

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t n,
                               const fmi3String categories[])
{ (void)instance; (void)loggingOn; (void)n; (void)categories; return fmi3OK; }
fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime)
{ (void)instance; (void)toleranceDefined; (void)tolerance; (void)startTime; (void)stopTimeDefined; (void)stopTime; return fmi3OK; }
fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) { outputs((Model *)instance); return fmi3OK; }
fmi3Status fmi3EnterStepMode(fmi3Instance instance) { (void)instance; return fmi3OK; }
fmi3Status fmi3Terminate(fmi3Instance instance) { (void)instance; return fmi3OK; }
fmi3Status fmi3Reset(fmi3Instance instance) { defaults((Model *)instance); return fmi3OK; }

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noPrior,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    Model *m = (Model *)instance;
    (void)noPrior;
    outputs(m);
    if (t + h >= m->at[3] - 1e-12) m->Float64[2] = NAN;
    *earlyReturn = fmi3False;
    *eventHandlingNeeded = t + h >= m->at[2] - 1e-12;
    *terminateSimulation = t + h >= m->at[0] - 1e-12;
    *lastSuccessfulTime = *terminateSimulation ? m->at[0] : t + h;
    if (t + h >= m->at[1] - 1e-12) {
        if (m->log) m->log(m->environment, fmi3Error, "logStatusError", "failing as told");
        return fmi3Error;
    }
    return fmi3OK;
}

#define ACCESS(name, type, k)                                                                 \
    fmi3Status fmi3Get##name(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,   \
                             type values[], size_t nValues)                                    \
    {                                                                                          \
        Model *m = (Model *)instance;                                                          \
        size_t i;                                                                              \
        (void)nValues;                                                                         \
        for (i = 0; i < n; i++) {                                                              \
            int j = slot(vr[i], k, 0), e = k == 8 ? slot(vr[i], K_ENUMERATION, 0) : -1;        \
            if (e >= 0) { values[i] = (type)m->Enumeration[e]; continue; }                     \
            if (k == 1 && vr[i] >= 141 && vr[i] <= 144) { values[i] = (type)m->at[vr[i] - 141]; \
                continue; }                                                                    \
            if (j < 0) return refuse(m, vr[i], "fmi3Get" #name);                               \
            values[i] = m->name[j];                                                            \
        }                                                                                      \
        return fmi3OK;                                                                         \
    }                                                                                          \
    fmi3Status fmi3Set##name(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,   \
                             const type values[], size_t nValues)                              \
    {                                                                                          \
        Model *m = (Model *)instance;                                                          \
        size_t i;                                                                              \
        (void)nValues;                                                                         \
        for (i = 0; i < n; i++) {                                                              \
            int j = slot(vr[i], k, 1), e = k == 8 ? slot(vr[i], K_ENUMERATION, 1) : -1;        \
            if (e >= 0) { m->Enumeration[e] = (fmi3Int64)values[i]; continue; }                \
            if (k == 1 && vr[i] >= 141 && vr[i] <= 144) {                                     \
                m->at[vr[i] - 141] = (fmi3Float64)values[i];                                   \
                continue; }                                                                    \
            if (j < 0) return refuse(m, vr[i], "fmi3Set" #name);                               \
            m->name[j] = values[i];                                                            \
        }                                                                                      \
        return fmi3OK;                                                                         \
    }
NUMERIC(ACCESS)

#undef ACCESS  /* fmi3Get/SetInt64 also serve the Enumerations (value references 131 ... 133) */

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                          fmi3Boolean values[], size_t nValues)
{
    Model *m = (Model *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        int j = slot(vr[i], K_BOOLEAN, 0);
        if (j < 0) return refuse(m, vr[i], "fmi3GetBoolean");
        values[i] = m->Boolean[j];
    }
    return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                          const fmi3Boolean values[], size_t nValues)
{
    Model *m = (Model *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        int j = slot(vr[i], K_BOOLEAN, 1);
        if (j < 0) return refuse(m, vr[i], "fmi3SetBoolean");
        m->Boolean[j] = values[i];
    }
    return fmi3OK;
}

fmi3Status fmi3GetString(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                         fmi3String values[], size_t nValues)
{
    Model *m = (Model *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        int j = slot(vr[i], K_STRING, 0);
        if (j < 0) return refuse(m, vr[i], "fmi3GetString");
        values[i] = m->String[j];
    }
    return fmi3OK;
}

fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                         const fmi3String values[], size_t nValues)
{
    Model *m = (Model *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        int j = slot(vr[i], K_STRING, 1);
        if (j < 0) return refuse(m, vr[i], "fmi3SetString");
        free(m->String[j]);
        m->String[j] = copy(values[i]);
    }
    return fmi3OK;
}

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                         size_t sizes[], fmi3Binary values[], size_t nValues)
{
    Model *m = (Model *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        int j = slot(vr[i], K_BINARY, 0);
        if (j < 0) return refuse(m, vr[i], "fmi3GetBinary");
        values[i] = m->Binary[j];
        sizes[i] = m->BinarySize[j];
    }
    return fmi3OK;
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                         const size_t sizes[], const fmi3Binary values[], size_t nValues)
{
    Model *m = (Model *)instance;
    size_t i;
    (void)nValues;
    for (i = 0; i < n; i++) {
        int j = slot(vr[i], K_BINARY, 1);
        if (j < 0 || sizes[i] > MAX_BINARY) return refuse(m, vr[i], "fmi3SetBinary");
        memcpy(m->Binary[j], values[i], sizes[i]);
        m->BinarySize[j] = sizes[i];
    }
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
#define FMI3_HAS_GetFloat32
#define FMI3_HAS_SetFloat32
#define FMI3_HAS_GetFloat64
#define FMI3_HAS_SetFloat64
#define FMI3_HAS_GetInt8
#define FMI3_HAS_SetInt8
#define FMI3_HAS_GetUInt8
#define FMI3_HAS_SetUInt8
#define FMI3_HAS_GetInt16
#define FMI3_HAS_SetInt16
#define FMI3_HAS_GetUInt16
#define FMI3_HAS_SetUInt16
#define FMI3_HAS_GetInt32
#define FMI3_HAS_SetInt32
#define FMI3_HAS_GetUInt32
#define FMI3_HAS_SetUInt32
#define FMI3_HAS_GetInt64
#define FMI3_HAS_SetInt64
#define FMI3_HAS_GetUInt64
#define FMI3_HAS_SetUInt64
#define FMI3_HAS_GetBoolean
#define FMI3_HAS_SetBoolean
#define FMI3_HAS_GetString
#define FMI3_HAS_SetString
#define FMI3_HAS_GetBinary
#define FMI3_HAS_SetBinary
#include "fmi3_unsupported.h"
