/*
 * The floor for make bench: the FMUs of a system stepped by a plain C loop, no master.
 * benchmarks/bench.py compiles it and passes the system's FMUs, order and connections.
 *
 *   plain_loop --steps N --step H --fmu DIR IDENTIFIER GUID [--fmu ...]
 *              --link SRC VR DST VR [--link ...] --out FMU VR [--out ...]
 *
 * FMUs are numbered in the order given, which is the Gauss-Seidel order. Set-up as our
 * master does it: instantiate, set up, enter initialisation, pass every connection,
 * exit initialisation, pass every connection again. Then per step and per FMU: one
 * fmi2SetReal per connection into it (the value its source gave last), fmi2DoStep, one
 * fmi2GetReal per connection out of it; t_k = k * H on the nanosecond grid as the master.
 * Prints the time per step of the stepping loop alone and the --out values at the end.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2Functions.h"

#define MAX 64

typedef struct {
    fmi2Component c;
    fmi2DoStepTYPE *DoStep;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
} fmu_t;

typedef struct { int src; fmi2ValueReference src_vr; int dst; fmi2ValueReference dst_vr;
                 double value; } link_t;

static void logger(fmi2ComponentEnvironment e, fmi2String n, fmi2Status s, fmi2String c,
                   fmi2String m, ...)
{
    (void)e; (void)n; (void)s; (void)c; (void)m;
}

static void *need(void *library, const char *name)
{
    void *f = dlsym(library, name);
    if (!f) { fprintf(stderr, "plain_loop: no %s\n", name); exit(2); }
    return f;
}

static void check(int status, const char *what)
{
    if (status > fmi2Warning) { fprintf(stderr, "plain_loop: %s: status %d\n", what, status);
                                exit(1); }
}

static void pass(fmu_t *f, link_t *links, int n, int only_into)
{
    for (int i = 0; i < n; i++) {
        link_t *l = &links[i];
        if (only_into >= 0 && l->dst != only_into) continue;
        check(f[l->dst].SetReal(f[l->dst].c, &l->dst_vr, 1, &l->value), "fmi2SetReal");
    }
}

static void fetch(fmu_t *f, link_t *links, int n, int only_from)
{
    for (int i = 0; i < n; i++) {
        link_t *l = &links[i];
        if (only_from >= 0 && l->src != only_from) continue;
        check(f[l->src].GetReal(f[l->src].c, &l->src_vr, 1, &l->value), "fmi2GetReal");
    }
}

int main(int argc, char **argv)
{
    static fmu_t fmus[MAX];
    static link_t links[4 * MAX];
    int outs[MAX][2], n_fmus = 0, n_links = 0, n_outs = 0;
    long steps = 0;
    double step = 0.01;
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--steps") && i + 1 < argc) steps = atol(argv[++i]);
        else if (!strcmp(argv[i], "--step") && i + 1 < argc) step = atof(argv[++i]);
        else if (!strcmp(argv[i], "--fmu") && i + 3 < argc && n_fmus < MAX) {
            char path[4096], uri[4200];
            snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", argv[i + 1], argv[i + 2]);
            snprintf(uri, sizeof uri, "file://%s/resources", argv[i + 1]);
            void *library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
            if (!library) { fprintf(stderr, "plain_loop: %s\n", dlerror()); return 2; }
            fmi2InstantiateTYPE *instantiate = need(library, "fmi2Instantiate");
            fmu_t *f = &fmus[n_fmus++];
            f->DoStep = need(library, "fmi2DoStep");
            f->GetReal = need(library, "fmi2GetReal");
            f->SetReal = need(library, "fmi2SetReal");
            f->c = instantiate(argv[i + 2], fmi2CoSimulation, argv[i + 3], uri, &callbacks,
                               fmi2False, fmi2False);
            if (!f->c) { fprintf(stderr, "plain_loop: %s did not instantiate\n", path);
                         return 1; }
            check(((fmi2SetupExperimentTYPE *)need(library, "fmi2SetupExperiment"))(
                f->c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
            check(((fmi2EnterInitializationModeTYPE *)need(
                library, "fmi2EnterInitializationMode"))(f->c), "fmi2EnterInitializationMode");
            i += 3;
        } else if (!strcmp(argv[i], "--link") && i + 4 < argc && n_links < 4 * MAX) {
            links[n_links++] = (link_t){atoi(argv[i + 1]), (fmi2ValueReference)atol(argv[i + 2]),
                                        atoi(argv[i + 3]), (fmi2ValueReference)atol(argv[i + 4]),
                                        0.0};
            i += 4;
        } else if (!strcmp(argv[i], "--out") && i + 2 < argc && n_outs < MAX) {
            outs[n_outs][0] = atoi(argv[i + 1]);
            outs[n_outs++][1] = atoi(argv[i + 2]);
            i += 2;
        } else { fprintf(stderr, "plain_loop: bad argument %s\n", argv[i]); return 2; }
    }
    fetch(fmus, links, n_links, -1);
    pass(fmus, links, n_links, -1);
    /* fmi2ExitInitializationMode of each: looked up through its fmi2DoStep's library */
    for (int i = 0; i < n_fmus; i++) {
        Dl_info info;
        if (!dladdr((void *)fmus[i].DoStep, &info)) return 2;
        void *library = dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD);
        check(((fmi2ExitInitializationModeTYPE *)need(library, "fmi2ExitInitializationMode"))(
            fmus[i].c), "fmi2ExitInitializationMode");
    }
    fetch(fmus, links, n_links, -1);
    pass(fmus, links, n_links, -1);
    const long step_ns = lround(step * 1e9);
    struct timespec began, ended;
    clock_gettime(CLOCK_MONOTONIC, &began);
    for (long k = 0; k < steps; k++) {
        const double t = (double)(k * step_ns) / 1e9, h = (double)((k + 1) * step_ns) / 1e9 - t;
        for (int i = 0; i < n_fmus; i++) {
            pass(fmus, links, n_links, i);
            check(fmus[i].DoStep(fmus[i].c, t, h, fmi2True), "fmi2DoStep");
            fetch(fmus, links, n_links, i);
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &ended);
    const double seconds = (ended.tv_sec - began.tv_sec) + 1e-9 * (ended.tv_nsec - began.tv_nsec);
    printf("us_per_step %.3f\n", 1e6 * seconds / (steps ? steps : 1));
    for (int j = 0; j < n_outs; j++) {
        double value;
        fmi2ValueReference vr = (fmi2ValueReference)outs[j][1];
        check(fmus[outs[j][0]].GetReal(fmus[outs[j][0]].c, &vr, 1, &value), "fmi2GetReal");
        printf("out %d %u %.12f\n", outs[j][0], vr, value);
    }
    return 0;
}
