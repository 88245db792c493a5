/* Every FMI 2.0 type as parameter, input and output, for the master's tests:
 *   r_out = r_param * r_in, r_state += r_in * h (from its start value), r_calc = 2 r_param,
 *   i_out = i_param + i_in, e_out = e_in, b_out = b_param xor b_in,
 *   s_out = s_param ":" s_in.
 * The outputs are computed when initialisation ends and after every step. Setting a
 * variable that FMI 2.0 does not let a master set (a calculated output, a constant, a
 * calculated parameter) returns fmi2Error, as a strict FMU would. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

enum { R_PARAM, R_IN, R_OUT, R_STATE, R_CALC, R_CONST, N_REAL };
enum { I_PARAM = 10, I_IN, I_OUT, E_PARAM = 20, E_IN, E_OUT };
enum { B_PARAM = 30, B_IN, B_OUT };
enum { S_PARAM = 40, S_IN, S_OUT };

typedef struct {
    double r[N_REAL];
    int i[3], e[3], b[3];
    char *s[3];
    const fmi2CallbackFunctions *cb;
    char name[128];
} Model;

static void say(Model *m, fmi2Status status, const char *message, unsigned vr)
{
    if (m->cb && m->cb->logger)
        m->cb->logger(m->cb->componentEnvironment, m->name, status, "logStatusError",
                      "%s (value reference %u)", message, vr);
}

static char *copy(const char *text)
{
    char *c = (char *)malloc(strlen(text ? text : "") + 1);
    if (c) strcpy(c, text ? text : "");
    return c;
}

static void defaults(Model *m)
{
    int k;
    for (k = 0; k < 3; k++) free(m->s[k]);
    memset(m->r, 0, sizeof(m->r));
    m->r[R_PARAM] = 1.5;
    m->r[R_CONST] = 42.0;
    m->i[0] = 3; m->i[1] = 0; m->i[2] = 0;
    m->e[0] = 2; m->e[1] = 1; m->e[2] = 1;
    m->b[0] = 0; m->b[1] = 0; m->b[2] = 0;
    m->s[0] = copy("p"); m->s[1] = copy(""); m->s[2] = copy("");
}

static void outputs(Model *m)
{
    size_t n = strlen(m->s[0]) + strlen(m->s[1]) + 2;
    m->r[R_OUT] = m->r[R_PARAM] * m->r[R_IN];
    m->r[R_CALC] = 2.0 * m->r[R_PARAM];
    m->i[2] = m->i[0] + m->i[1];
    m->e[2] = m->e[1];
    m->b[2] = m->b[0] != m->b[1];
    free(m->s[2]);
    m->s[2] = (char *)malloc(n);
    if (m->s[2]) snprintf(m->s[2], n, "%s:%s", m->s[0], m->s[1]);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String n, fmi2Type t, fmi2String g, fmi2String r,
                              const fmi2CallbackFunctions *f, fmi2Boolean v, fmi2Boolean l)
{
    Model *m = (Model *)calloc(1, sizeof(Model));
    (void)t; (void)g; (void)r; (void)v; (void)l;
    if (!m) return NULL;
    m->cb = f;
    snprintf(m->name, sizeof(m->name), "%s", n ? n : "");
    defaults(m);
    return m;
}

void fmi2FreeInstance(fmi2Component c)
{
    Model *m = (Model *)c;
    int k;
    if (!m) return;
    for (k = 0; k < 3; k++) free(m->s[k]);
    free(m);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean o, size_t n, const fmi2String s[])
{ (void)c; (void)o; (void)n; (void)s; return fmi2OK; }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0, fmi2Boolean d, fmi2Real e)
{ (void)c; (void)a; (void)b; (void)t0; (void)d; (void)e; return fmi2OK; }
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { outputs((Model *)c); return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { defaults((Model *)c); return fmi2OK; }

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean p)
{
    Model *m = (Model *)c;
    (void)t; (void)p;
    m->r[R_STATE] += m->r[R_IN] * h;
    outputs(m);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] >= N_REAL) { say((Model *)c, fmi2Error, "no Real variable", vr[k]); return fmi2Error; }
        v[k] = ((Model *)c)->r[vr[k]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] != R_PARAM && vr[k] != R_IN && vr[k] != R_STATE) {
            say((Model *)c, fmi2Error, "this Real variable cannot be set", vr[k]);
            return fmi2Error;
        }
        ((Model *)c)->r[vr[k]] = v[k];
    }
    return fmi2OK;
}

/* Integer value references cover the Integer and the Enumeration variables. */
static int *integer(Model *m, fmi2ValueReference vr)
{
    if (vr >= I_PARAM && vr <= I_OUT) return &m->i[vr - I_PARAM];
    if (vr >= E_PARAM && vr <= E_OUT) return &m->e[vr - E_PARAM];
    return NULL;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        int *p = integer((Model *)c, vr[k]);
        if (!p) { say((Model *)c, fmi2Error, "no Integer variable", vr[k]); return fmi2Error; }
        v[k] = *p;
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        int *p = integer((Model *)c, vr[k]);
        if (!p || vr[k] == I_OUT || vr[k] == E_OUT) {
            say((Model *)c, fmi2Error, "this Integer variable cannot be set", vr[k]);
            return fmi2Error;
        }
        *p = v[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] < B_PARAM || vr[k] > B_OUT) { say((Model *)c, fmi2Error, "no Boolean variable", vr[k]); return fmi2Error; }
        v[k] = ((Model *)c)->b[vr[k] - B_PARAM];
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] != B_PARAM && vr[k] != B_IN) { say((Model *)c, fmi2Error, "this Boolean variable cannot be set", vr[k]); return fmi2Error; }
        ((Model *)c)->b[vr[k] - B_PARAM] = v[k] != fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[])
{
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] < S_PARAM || vr[k] > S_OUT) { say((Model *)c, fmi2Error, "no String variable", vr[k]); return fmi2Error; }
        v[k] = ((Model *)c)->s[vr[k] - S_PARAM];
    }
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[])
{
    Model *m = (Model *)c;
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] != S_PARAM && vr[k] != S_IN) { say(m, fmi2Error, "this String variable cannot be set", vr[k]); return fmi2Error; }
        free(m->s[vr[k] - S_PARAM]);
        m->s[vr[k] - S_PARAM] = copy(v[k]);
    }
    return fmi2OK;
}

#define FMI2_HAS_GetInteger
#define FMI2_HAS_SetInteger
#define FMI2_HAS_GetBoolean
#define FMI2_HAS_SetBoolean
#define FMI2_HAS_GetString
#define FMI2_HAS_SetString
#include "fmi2_unsupported.h"
