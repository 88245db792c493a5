/*
 * A plain C loop over the native FMUs of a system: the same program for Linux x86_64,
 * Windows x86_64 (mingw-w64, run under wine64 or on Windows) and Linux aarch64 (run under
 * qemu-user or on the board), so that each platform's binaries of the C FMUs are stepped
 * through the same closed loop and their results compared (auv_fmi.runners.platforms);
 * make bench times its stepping loop as the floor for the master (benchmarks/bench.py).
 *
 *   loop_host --steps N --step H
 *             --fmu2 DIR IDENTIFIER GUID EVERY | --fmu3 DIR IDENTIFIER TOKEN EVERY ...
 *             --real I VR VALUE | --int I VR VALUE | --bool I VR 0|1 ...
 *             --link SRC VR DST VR ... --out I VR ...
 *
 * FMUs are numbered in the order given, the Gauss-Seidel order; each loads
 * DIR/binaries/<this platform's folder>/IDENTIFIER.<so|dll> (FMI 2.0: linux64, win64,
 * aarch64-linux; FMI 3.0: x86_64-linux, x86_64-windows, aarch64-linux). --real, --int
 * and --bool set start values right after instantiation (parameters, as the master sets
 * them); a --link passes a Real (Float64) output to a Real input. Set-up as the master
 * does it: set up, enter initialisation, every connection passed, exit initialisation,
 * every connection passed again. Then per macro step k, t_k = k H on the nanosecond
 * grid, for each FMU whose EVERY divides k: its inputs set from the values its sources
 * gave last, one step over [t_k, t_{k+EVERY}], its outputs read (multi-rate as the
 * master's Gauss-Seidel). Prints the time per macro step of the stepping loop alone, then
 * each --out value with 17 significant digits. Exit code 0; 1 when an FMI call fails
 * (the call and its status printed); 2 on bad arguments or a library that cannot load.
 */
#define _GNU_SOURCE
#include "host_platform.h" /* PLATFORM2, PLATFORM3, SUFFIX, host_open, host_symbol */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2Functions.h"
#include "fmi3Functions.h"

#define MAX 64

typedef struct {
    int fmi3, every;
    void *c;
    /* FMI 2.0 */
    fmi2SetRealTYPE *SetReal;
    fmi2GetRealTYPE *GetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2DoStepTYPE *DoStep;
    fmi2EnterInitializationModeTYPE *EnterInit;
    fmi2ExitInitializationModeTYPE *ExitInit;
    /* FMI 3.0 */
    fmi3SetFloat64TYPE *SetFloat64;
    fmi3GetFloat64TYPE *GetFloat64;
    fmi3SetInt32TYPE *SetInt32;
    fmi3SetBooleanTYPE *SetBoolean3;
    fmi3DoStepTYPE *DoStep3;
    fmi3EnterInitializationModeTYPE *EnterInit3;
    fmi3ExitInitializationModeTYPE *ExitInit3;
} fmu_t;

typedef struct { int src; unsigned src_vr; int dst; unsigned dst_vr; double value; } link_t;

static void logger2(fmi2ComponentEnvironment e, fmi2String name, fmi2Status status,
                    fmi2String category, fmi2String message, ...)
{
    va_list args;
    (void)e; (void)category;
    if (status <= fmi2Warning) return;
    fprintf(stderr, "loop_host: %s: ", name);
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static void logger3(fmi3InstanceEnvironment e, fmi3Status status, fmi3String category,
                    fmi3String message)
{
    (void)e; (void)category;
    if (status > fmi3Warning) fprintf(stderr, "loop_host: %s\n", message);
}

/* seconds on a monotonic clock */
static double now(void)
{
#ifdef _WIN32
    LARGE_INTEGER count, frequency;
    QueryPerformanceCounter(&count);
    QueryPerformanceFrequency(&frequency);
    return (double)count.QuadPart / (double)frequency.QuadPart;
#else
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
#endif
}

static void *need(void *library, const char *path, const char *name)
{
    void *f = host_symbol(library, name);
    if (!f) { fprintf(stderr, "loop_host: %s has no %s\n", path, name); exit(2); }
    return f;
}

static void check(int status, const char *what, int fmu)
{
    if (status > 1) { /* above fmi2Warning / fmi3Warning */
        fprintf(stderr, "loop_host: %s of FMU %d: status %d\n", what, fmu, status);
        exit(1);
    }
}

static void set_real(fmu_t *f, int i, unsigned vr, double value)
{
    if (f->fmi3) check(f->SetFloat64(f->c, &vr, 1, &value, 1), "fmi3SetFloat64", i);
    else check(f->SetReal(f->c, &vr, 1, &value), "fmi2SetReal", i);
}

static double get_real(fmu_t *f, int i, unsigned vr)
{
    double value;
    if (f->fmi3) check(f->GetFloat64(f->c, &vr, 1, &value, 1), "fmi3GetFloat64", i);
    else check(f->GetReal(f->c, &vr, 1, &value), "fmi2GetReal", i);
    return value;
}

/* every link into FMU only_into (all when < 0): its last value set */
static void pass(fmu_t *fmus, link_t *links, int n, int only_into)
{
    for (int j = 0; j < n; j++)
        if (only_into < 0 || links[j].dst == only_into)
            set_real(&fmus[links[j].dst], links[j].dst, links[j].dst_vr, links[j].value);
}

/* every link out of FMU only_from (all when < 0): its value read */
static void fetch(fmu_t *fmus, link_t *links, int n, int only_from)
{
    for (int j = 0; j < n; j++)
        if (only_from < 0 || links[j].src == only_from)
            links[j].value = get_real(&fmus[links[j].src], links[j].src, links[j].src_vr);
}

static void load(fmu_t *f, int index, int fmi3, char **arg, double start)
{
    char path[4096], resources[4200];
    const char *dir = arg[0], *identifier = arg[1], *guid = arg[2];
    snprintf(path, sizeof(path), "%s/binaries/%s/%s" SUFFIX, dir, fmi3 ? PLATFORM3 : PLATFORM2,
             identifier);
    char why[512];
    void *library = host_open(path, why, sizeof(why));
    if (!library) { fprintf(stderr, "loop_host: cannot load %s (%s)\n", path, why); exit(2); }
    f->fmi3 = fmi3;
    f->every = atoi(arg[3]);
    if (f->every < 1) { fprintf(stderr, "loop_host: EVERY of %s must be >= 1\n", path); exit(2); }
    if (fmi3) {
        snprintf(resources, sizeof(resources), "%s/resources/", dir);
        fmi3InstantiateCoSimulationTYPE *instantiate =
            need(library, path, "fmi3InstantiateCoSimulation");
        f->SetFloat64 = need(library, path, "fmi3SetFloat64");
        f->GetFloat64 = need(library, path, "fmi3GetFloat64");
        f->SetInt32 = need(library, path, "fmi3SetInt32");
        f->SetBoolean3 = need(library, path, "fmi3SetBoolean");
        f->DoStep3 = need(library, path, "fmi3DoStep");
        f->EnterInit3 = need(library, path, "fmi3EnterInitializationMode");
        f->ExitInit3 = need(library, path, "fmi3ExitInitializationMode");
        f->c = instantiate(identifier, guid, resources, fmi3False, fmi3False, fmi3False,
                           fmi3False, NULL, 0, NULL, logger3, NULL);
        if (!f->c) { fprintf(stderr, "loop_host: %s did not instantiate\n", path); exit(1); }
    } else {
        static fmi2CallbackFunctions callbacks = {logger2, calloc, free, NULL, NULL};
        snprintf(resources, sizeof(resources), "file:///%s/resources",
                 dir[0] == '/' ? dir + 1 : dir);
        fmi2InstantiateTYPE *instantiate = need(library, path, "fmi2Instantiate");
        f->SetReal = need(library, path, "fmi2SetReal");
        f->GetReal = need(library, path, "fmi2GetReal");
        f->SetInteger = need(library, path, "fmi2SetInteger");
        f->SetBoolean = need(library, path, "fmi2SetBoolean");
        f->DoStep = need(library, path, "fmi2DoStep");
        f->EnterInit = need(library, path, "fmi2EnterInitializationMode");
        f->ExitInit = need(library, path, "fmi2ExitInitializationMode");
        f->c = instantiate(identifier, fmi2CoSimulation, guid, resources, &callbacks,
                           fmi2False, fmi2False);
        if (!f->c) { fprintf(stderr, "loop_host: %s did not instantiate\n", path); exit(1); }
        check(((fmi2SetupExperimentTYPE *)need(library, path, "fmi2SetupExperiment"))(
            f->c, fmi2False, 0.0, start, fmi2False, 0.0), "fmi2SetupExperiment", index);
    }
}

int main(int argc, char **argv)
{
    static fmu_t fmus[MAX];
    static link_t links[16 * MAX];
    static unsigned outs[16 * MAX][2];
    int n_fmus = 0, n_links = 0, n_outs = 0;
    long long steps = 0; /* 64 bits on Windows too (its long has 32) */
    double step = 0.01;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--steps") && i + 1 < argc) steps = atoll(argv[++i]);
        else if (!strcmp(a, "--step") && i + 1 < argc) step = atof(argv[++i]);
        else if ((!strcmp(a, "--fmu2") || !strcmp(a, "--fmu3")) && i + 4 < argc && n_fmus < MAX) {
            load(&fmus[n_fmus], n_fmus, a[5] == '3', &argv[i + 1], 0.0);
            n_fmus++;
            i += 4;
        } else if ((!strcmp(a, "--real") || !strcmp(a, "--int") || !strcmp(a, "--bool"))
                   && i + 3 < argc) {
            int k = atoi(argv[i + 1]);
            unsigned vr = (unsigned)strtoul(argv[i + 2], NULL, 10);
            if (k < 0 || k >= n_fmus) { fprintf(stderr, "loop_host: no FMU %d\n", k); return 2; }
            fmu_t *f = &fmus[k];
            if (a[2] == 'r') set_real(f, k, vr, strtod(argv[i + 3], NULL));
            else if (a[2] == 'i') {
                int v = atoi(argv[i + 3]);
                if (f->fmi3) check(f->SetInt32(f->c, &vr, 1, &v, 1), "fmi3SetInt32", k);
                else check(f->SetInteger(f->c, &vr, 1, &v), "fmi2SetInteger", k);
            } else {
                int v = atoi(argv[i + 3]) != 0;
                if (f->fmi3) {
                    fmi3Boolean b = v;
                    check(f->SetBoolean3(f->c, &vr, 1, &b, 1), "fmi3SetBoolean", k);
                } else {
                    fmi2Boolean b = v;
                    check(f->SetBoolean(f->c, &vr, 1, &b), "fmi2SetBoolean", k);
                }
            }
            i += 3;
        } else if (!strcmp(a, "--link") && i + 4 < argc && n_links < 16 * MAX) {
            link_t *l = &links[n_links++];
            l->src = atoi(argv[i + 1]);
            l->src_vr = (unsigned)strtoul(argv[i + 2], NULL, 10);
            l->dst = atoi(argv[i + 3]);
            l->dst_vr = (unsigned)strtoul(argv[i + 4], NULL, 10);
            l->value = 0.0;
            if (l->src < 0 || l->src >= n_fmus || l->dst < 0 || l->dst >= n_fmus) {
                fprintf(stderr, "loop_host: --link before its FMUs\n");
                return 2;
            }
            i += 4;
        } else if (!strcmp(a, "--out") && i + 2 < argc && n_outs < 16 * MAX) {
            outs[n_outs][0] = (unsigned)atoi(argv[i + 1]);
            outs[n_outs++][1] = (unsigned)strtoul(argv[i + 2], NULL, 10);
            if (outs[n_outs - 1][0] >= (unsigned)n_fmus) {
                fprintf(stderr, "loop_host: --out before its FMU\n");
                return 2;
            }
            i += 2;
        } else {
            fprintf(stderr, "loop_host: bad argument %s\n", a);
            return 2;
        }
    }
    /* initialisation, after the start values */
    for (int i = 0; i < n_fmus; i++) {
        if (fmus[i].fmi3)
            check(fmus[i].EnterInit3(fmus[i].c, fmi3False, 0.0, 0.0, fmi3False, 0.0),
                  "fmi3EnterInitializationMode", i);
        else check(fmus[i].EnterInit(fmus[i].c), "fmi2EnterInitializationMode", i);
    }
    fetch(fmus, links, n_links, -1);
    pass(fmus, links, n_links, -1);
    for (int i = 0; i < n_fmus; i++) {
        if (fmus[i].fmi3) check(fmus[i].ExitInit3(fmus[i].c), "fmi3ExitInitializationMode", i);
        else check(fmus[i].ExitInit(fmus[i].c), "fmi2ExitInitializationMode", i);
    }
    fetch(fmus, links, n_links, -1);
    pass(fmus, links, n_links, -1);
    const long long step_ns = llround(step * 1e9);
    const double began = now();
    for (long long k = 0; k < steps; k++) {
        const double t = (double)(k * step_ns) / 1e9;
        for (int i = 0; i < n_fmus; i++) {
            fmu_t *f = &fmus[i];
            if (k % f->every) continue;
            const double h = (double)((k + f->every) * step_ns) / 1e9 - t;
            pass(fmus, links, n_links, i);
            if (f->fmi3) {
                /* the FMU's to set; not every FMU does (pythonfmu3 0.3.4 sets one) */
                fmi3Boolean event = fmi3False, terminate = fmi3False, early = fmi3False;
                fmi3Float64 reached = t + h;
                check(f->DoStep3(f->c, t, h, fmi3True, &event, &terminate, &early, &reached),
                      "fmi3DoStep", i);
                if (terminate || early) {
                    fprintf(stderr, "loop_host: FMU %d ended the run at t = %.17g s\n", i,
                            reached);
                    return 1;
                }
            } else check(f->DoStep(f->c, t, h, fmi2True), "fmi2DoStep", i);
            fetch(fmus, links, n_links, i);
        }
    }
    const double seconds = now() - began;
    printf("us_per_step %.3f\n", 1e6 * seconds / (double)(steps ? steps : 1));
    for (int j = 0; j < n_outs; j++)
        printf("out %u %u %.17g\n", outs[j][0], outs[j][1],
               get_real(&fmus[outs[j][0]], (int)outs[j][0], outs[j][1]));
    return 0;
}
