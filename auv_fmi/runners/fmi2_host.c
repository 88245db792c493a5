/*
 * A minimal native FMI 2.0 co-simulation host: no Python in the process, as in the FMU
 * Compliance Checker, OMSimulator or ecos. auv_fmi.runners.native compiles and runs it
 * (`auv-fmi check-native`, tests/test_native_host.py).
 *
 *   fmi2_host [--steps N] [--step H] [--instances K] [--cycles C] [--no-free] [--print]
 *             --fmu DIR IDENTIFIER GUID [--in VR=VALUE,...] [--out VR,...]
 *             [--fmu ...]
 *
 * Built for Linux (dlopen of binaries/linux64/IDENTIFIER.so) or, with mingw-w64, for
 * win64 (LoadLibrary of binaries/win64/IDENTIFIER.dll; run under wine64 or on Windows).
 * --print writes each FMU's outputs of its first instance after the last step (%.17g).
 *
 * DIR is an unzipped FMU. Each cycle loads every FMU's binaries/linux64/IDENTIFIER.so
 * with dlopen, instantiates K instances of each, sets up, initialises (inputs set in
 * initialisation mode), then N times sets the inputs, calls fmi2DoStep and reads the
 * outputs (each must be finite), then terminates, frees and closes the library. With
 * --no-free the host returns from main after the last cycle's steps with every instance
 * alive and every library loaded. Exit code 0 when every call returned fmi2OK or
 * fmi2Warning, 1 otherwise (the call, the FMU and the status are printed), 2 on bad
 * arguments.
 */
#define _GNU_SOURCE
#include "host_platform.h" /* PLATFORM2, SUFFIX, host_open, host_symbol, host_close */
#ifdef _WIN32 /* the same host for win64 (mingw-w64), run under wine or on Windows */
#define strtok_r strtok_s
#endif
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define MAX_FMUS 16
#define MAX_VARS 64
#define MAX_INSTANCES 4

typedef struct {
    const char *dir, *identifier, *guid;
    fmi2ValueReference in[MAX_VARS], out[MAX_VARS];
    fmi2Real in_values[MAX_VARS], last[MAX_VARS];
    size_t n_in, n_out;
    void *library;
    fmi2Component instances[MAX_INSTANCES];
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2SetRealTYPE *SetReal;
    fmi2GetRealTYPE *GetReal;
    fmi2DoStepTYPE *DoStep;
} fmu_t;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    va_list args;
    (void)env;
    fprintf(stderr, "[%s] %s (status %d): ", category ? category : "", name ? name : "",
            (int)status);
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static int check(fmi2Status status, const char *call, const fmu_t *fmu, int instance)
{
    if (status <= fmi2Warning) return 1;
    fprintf(stderr, "fmi2_host: %s of %s instance %d returned status %d\n", call,
            fmu->identifier, instance, (int)status);
    return 0;
}

static int parse_list(char *text, fmi2ValueReference *vrs, fmi2Real *values, size_t *n)
{
    char *item, *rest = NULL;
    for (item = strtok_r(text, ",", &rest); item; item = strtok_r(NULL, ",", &rest)) {
        char *equals = strchr(item, '=');
        if (*n >= MAX_VARS || (values != NULL) != (equals != NULL)) return 0;
        vrs[*n] = (fmi2ValueReference)strtoul(item, NULL, 10);
        if (values != NULL) values[*n] = strtod(equals + 1, NULL);
        (*n)++;
    }
    return 1;
}

static int load(fmu_t *fmu)
{
    char path[4096], why[512];
    snprintf(path, sizeof(path), "%s/binaries/" PLATFORM2 "/%s" SUFFIX, fmu->dir,
             fmu->identifier);
    fmu->library = host_open(path, why, sizeof(why));
    if (fmu->library == NULL) {
        fprintf(stderr, "fmi2_host: cannot load %s: %s\n", path, why);
        return 0;
    }
#define GET(name) \
    if ((*(void **)&fmu->name = host_symbol(fmu->library, "fmi2" #name)) == NULL) { \
        fprintf(stderr, "fmi2_host: %s has no fmi2" #name "\n", path); \
        return 0; \
    }
    GET(Instantiate) GET(FreeInstance) GET(SetupExperiment) GET(EnterInitializationMode)
    GET(ExitInitializationMode) GET(Terminate) GET(SetReal) GET(GetReal) GET(DoStep)
#undef GET
    return 1;
}

static int start(fmu_t *fmu, int instances)
{
    char resources[4200], name[256];
    int k;
    snprintf(resources, sizeof(resources), "file://%s/resources", fmu->dir);
    for (k = 0; k < instances; k++) {
        snprintf(name, sizeof(name), "%s_%d", fmu->identifier, k);
        fmu->instances[k] = fmu->Instantiate(name, fmi2CoSimulation, fmu->guid, resources,
                                             &callbacks, fmi2False, fmi2False);
        if (fmu->instances[k] == NULL) {
            fprintf(stderr, "fmi2_host: fmi2Instantiate of %s returned NULL\n", name);
            return 0;
        }
    }
    for (k = 0; k < instances; k++) {
        fmi2Component c = fmu->instances[k];
        if (!check(fmu->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                   "fmi2SetupExperiment", fmu, k) ||
            !check(fmu->EnterInitializationMode(c), "fmi2EnterInitializationMode", fmu, k) ||
            !check(fmu->SetReal(c, fmu->in, fmu->n_in, fmu->in_values), "fmi2SetReal", fmu, k) ||
            !check(fmu->ExitInitializationMode(c), "fmi2ExitInitializationMode", fmu, k))
            return 0;
    }
    return 1;
}

/* the outputs of each FMU's first instance after its last step (--print) */
static void print_outputs(const fmu_t *fmu)
{
    size_t i;
    printf("fmi2_host: %s outputs:", fmu->identifier);
    for (i = 0; i < fmu->n_out; i++)
        printf(" %u=%.17g", (unsigned)fmu->out[i], fmu->last[i]);
    printf("\n");
}

static int step(fmu_t *fmu, int instances, double t, double h)
{
    fmi2Real values[MAX_VARS];
    size_t i;
    int k;
    for (k = 0; k < instances; k++) {
        fmi2Component c = fmu->instances[k];
        if (!check(fmu->SetReal(c, fmu->in, fmu->n_in, fmu->in_values), "fmi2SetReal", fmu, k) ||
            !check(fmu->DoStep(c, t, h, fmi2True), "fmi2DoStep", fmu, k) ||
            !check(fmu->GetReal(c, fmu->out, fmu->n_out, values), "fmi2GetReal", fmu, k))
            return 0;
        if (k == 0) memcpy(fmu->last, values, fmu->n_out * sizeof(fmi2Real));
        for (i = 0; i < fmu->n_out; i++) {
            if (!isfinite(values[i])) {
                fprintf(stderr, "fmi2_host: %s instance %d: output vr %u = %g at t = %g\n",
                        fmu->identifier, k, (unsigned)fmu->out[i], values[i], t + h);
                return 0;
            }
        }
    }
    return 1;
}

static int stop(fmu_t *fmu, int instances)
{
    int k, ok = 1;
    char why[512];
    for (k = 0; k < instances; k++) {
        ok = check(fmu->Terminate(fmu->instances[k]), "fmi2Terminate", fmu, k) && ok;
        fmu->FreeInstance(fmu->instances[k]);
    }
    if (!host_close(fmu->library, why, sizeof(why))) {
        fprintf(stderr, "fmi2_host: " HOST_CLOSE " of %s failed: %s\n", fmu->identifier, why);
        ok = 0;
    }
    return ok;
}

int main(int argc, char **argv)
{
    static fmu_t fmus[MAX_FMUS];
    size_t n_fmus = 0, f;
    long steps = 1000, s;
    double h = 0.01;
    int instances = 2, cycles = 1, no_free = 0, print = 0, cycle, i;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc) steps = strtol(argv[++i], NULL, 10);
        else if (strcmp(argv[i], "--step") == 0 && i + 1 < argc) h = strtod(argv[++i], NULL);
        else if (strcmp(argv[i], "--instances") == 0 && i + 1 < argc) instances = atoi(argv[++i]);
        else if (strcmp(argv[i], "--cycles") == 0 && i + 1 < argc) cycles = atoi(argv[++i]);
        else if (strcmp(argv[i], "--no-free") == 0) no_free = 1;
        else if (strcmp(argv[i], "--print") == 0) print = 1;
        else if (strcmp(argv[i], "--fmu") == 0 && i + 3 < argc) {
            if (n_fmus == MAX_FMUS) {
                fprintf(stderr, "fmi2_host: at most %d FMUs\n", MAX_FMUS);
                return 2;
            }
            fmus[n_fmus].dir = argv[i + 1];
            fmus[n_fmus].identifier = argv[i + 2];
            fmus[n_fmus].guid = argv[i + 3];
            n_fmus++;
            i += 3;
        } else if (strcmp(argv[i], "--in") == 0 && i + 1 < argc && n_fmus > 0) {
            fmu_t *fmu = &fmus[n_fmus - 1];
            if (!parse_list(argv[++i], fmu->in, fmu->in_values, &fmu->n_in)) goto usage;
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc && n_fmus > 0) {
            fmu_t *fmu = &fmus[n_fmus - 1];
            if (!parse_list(argv[++i], fmu->out, NULL, &fmu->n_out)) goto usage;
        } else goto usage;
    }
    if (n_fmus == 0 || instances < 1 || instances > MAX_INSTANCES || cycles < 1) goto usage;

    for (cycle = 0; cycle < cycles; cycle++) {
        for (f = 0; f < n_fmus; f++)
            if (!load(&fmus[f]) || !start(&fmus[f], instances)) return 1;
        for (s = 0; s < steps; s++)
            for (f = 0; f < n_fmus; f++)
                if (!step(&fmus[f], instances, s * h, h)) return 1;
        if (print && cycle == cycles - 1)
            for (f = 0; f < n_fmus; f++) print_outputs(&fmus[f]);
        if (no_free && cycle == cycles - 1) break;
        for (f = 0; f < n_fmus; f++)
            if (!stop(&fmus[f], instances)) return 1;
    }
    printf("fmi2_host: %zu FMU(s), %d instance(s) each, %ld steps, %d cycle(s)%s: ok\n",
           n_fmus, instances, steps, cycles, no_free ? ", exit without freeing" : "");
    return 0;

usage:
    fprintf(stderr, "usage: fmi2_host [--steps N] [--step H] [--instances K] [--cycles C] "
            "[--no-free] [--print] --fmu DIR IDENTIFIER GUID [--in VR=VALUE,...] "
            "[--out VR,...] ...\n");
    return 2;
}
