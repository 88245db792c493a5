/*
 * The master's macro steps in C, for systems of native FMI 2.0 and 3.0 FMUs
 * (master.hotloop).
 *
 * One call advances a chunk of macro steps exactly as master.simulation.Simulation.advance
 * does (Gauss-Seidel in the plan's order or Jacobi, multi-rate): per component its
 * connected inputs are set (each the source's value times factor plus offset for Real,
 * copied for Integer and Boolean, further terms added), fmi2DoStep, its outputs read
 * (each Real must be finite); then the recorded values of the row. The value arrays are
 * the Python ValueBuffers' own ctypes arrays, so after a call Python sees what C saw.
 *
 * Any status above fmi2Warning, and a non-finite output, ends the call at once with
 * what it was (hot_failure); Python then raises the error its own loop would have raised.
 * So does an FMI 3.0 step that sets terminateSimulation, eventHandlingNeeded or
 * earlyReturn (in the instance's own flags, which Python reads as after its own call).
 * Before each FMI call the component's code and the time go into the crumb (master.crumb)
 * when there is one, as Slave.call does.
 */
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <time.h>

typedef unsigned int fmi2ValueReference;
typedef int (*get_real_t)(void *, const fmi2ValueReference *, size_t, double *);
typedef int (*get_int_t)(void *, const fmi2ValueReference *, size_t, int *);
typedef int (*set_real_t)(void *, const fmi2ValueReference *, size_t, const double *);
typedef int (*set_int_t)(void *, const fmi2ValueReference *, size_t, const int *);
typedef int (*do_step_t)(void *, double, double, int);
/* FMI 3.0: fmi3GetFloat64 ... with the number of values after the array, fmi3DoStep */
typedef int (*get3_t)(void *, const fmi2ValueReference *, size_t, void *, size_t);
typedef int (*set3_t)(void *, const fmi2ValueReference *, size_t, const void *, size_t);
typedef int (*do_step3_t)(void *, double, double, bool, bool *, bool *, bool *, double *);

enum { FMI2_WARNING = 1 };
enum { WHAT_STEP = 0, WHAT_READ = 1, WHAT_WRITE = 2, WHAT_NONFINITE = 3, WHAT_FLAGS = 4 };

/* one value buffer: one fmi2Get... or fmi2Set... call on one instance */
typedef struct {
    void *function;  /* fmi2GetReal, fmi2SetInteger, ... */
    void *instance;
    const fmi2ValueReference *refs;
    size_t n;
    void *values;    /* double * when real, else int * (fmi2Integer, fmi3Int32) */
    int real;
    int code;        /* of the call in the crumb */
    int fmi3;        /* an FMI 3.0 function (the number of values after the array) */
} hot_buffer;

/* one term of an input: target[j] (=|+=) source[index] * factor + offset */
typedef struct {
    int j;
    int add;
    const void *source;
    int source_real;
    int index;
    double factor, offset;
} hot_term;

typedef struct {
    int write;       /* a hot_buffer index */
    int first, n;    /* its terms */
} hot_write;

typedef struct {
    void *do_step, *instance;
    int step_code;
    int first_write, n_writes;  /* hot_write indexes */
    int first_read, n_reads;    /* hot_buffer indexes */
    int every;                  /* steps at t_k for k a multiple of every, over [t_k, t_k+every] */
    double fixed;               /* > 0: the step it always gets (it cannot vary its step) */
    int fmi3;                   /* an FMI 3.0 instance: fmi3DoStep, with these flags */
    bool *event, *terminate, *early;
    double *last_successful;
} hot_component;

typedef struct {
    const void *value;
    int real;
} hot_recorded;

typedef struct {
    int n_components;
    const hot_component *components;  /* in the order of the steps */
    const hot_write *writes;
    const hot_term *terms;
    const hot_buffer *buffers;
    int jacobi;
    int output_every;
    int n_recorded;
    const hot_recorded *recorded;
    double *crumb;                    /* code, time; NULL when no parent watches */
    /* with a watching parent: the shared ring the rows go to as they are made (so that
       a crash keeps every row before it), ring_rows rows; rows written and consumed are
       the crumb's slots 2 and 3 (master.crumb) */
    double *ring;
    long ring_rows;
} hot_plan;

typedef struct {
    long step;       /* k of the macro step it happened in */
    int component;   /* index in components */
    int what;        /* WHAT_... */
    int buffer;      /* the buffer of a read or write */
    int status;      /* the FMI status (WHAT_NONFINITE: the value's index in the buffer) */
    double time;
    double h;        /* of a failed step */
} hot_failure;

static void mark(const hot_plan *p, int code, double time)
{
    if (p->crumb) {
        p->crumb[0] = code;
        p->crumb[1] = time;
    }
}

static int write_inputs(const hot_plan *p, const hot_component *c, double t, int *buffer)
{
    for (int w = c->first_write; w < c->first_write + c->n_writes; w++) {
        const hot_write *write = &p->writes[w];
        const hot_buffer *b = &p->buffers[write->write];
        for (int i = write->first; i < write->first + write->n; i++) {
            const hot_term *term = &p->terms[i];
            if (b->real) {
                double *target = (double *)b->values;
                double value = term->source_real ? ((const double *)term->source)[term->index]
                                                 : ((const int *)term->source)[term->index];
                value = value * term->factor + term->offset;
                target[term->j] = term->add ? target[term->j] + value : value;
            } else {
                ((int *)b->values)[term->j] = ((const int *)term->source)[term->index];
            }
        }
        mark(p, b->code, t);
        int status = b->fmi3 ? ((set3_t)b->function)(b->instance, b->refs, b->n, b->values, b->n)
                     : b->real ? ((set_real_t)b->function)(b->instance, b->refs, b->n, b->values)
                               : ((set_int_t)b->function)(b->instance, b->refs, b->n, b->values);
        if (status > FMI2_WARNING) {
            *buffer = write->write;
            return status;
        }
    }
    return 0;
}

static int read_outputs(const hot_plan *p, const hot_component *c, double t, int *buffer,
                        int *nonfinite)
{
    for (int r = c->first_read; r < c->first_read + c->n_reads; r++) {
        const hot_buffer *b = &p->buffers[r];
        mark(p, b->code, t);
        int status = b->fmi3 ? ((get3_t)b->function)(b->instance, b->refs, b->n, b->values, b->n)
                     : b->real ? ((get_real_t)b->function)(b->instance, b->refs, b->n, b->values)
                               : ((get_int_t)b->function)(b->instance, b->refs, b->n, b->values);
        *buffer = r;
        if (status > FMI2_WARNING)
            return status;
        if (b->real) {
            const double *values = (const double *)b->values;
            for (size_t i = 0; i < b->n; i++)
                if (!isfinite(values[i])) {
                    *nonfinite = (int)i;
                    return -1;
                }
        }
    }
    return 0;
}

static int fail(hot_failure *f, long k, int component, int what, int buffer, int status,
                double time, double h)
{
    f->h = h;
    f->step = k;
    f->component = component;
    f->what = what;
    f->buffer = buffer;
    f->status = status;
    f->time = time;
    return 1;
}

/* Read, then fail on a status or a non-finite value. */
#define READ(i, when)                                                               \
    do {                                                                            \
        int buffer_ = -1, index_ = 0;                                               \
        int status_ = read_outputs(p, &p->components[i], when, &buffer_, &index_);  \
        if (status_ < 0)                                                            \
            return fail(failure, k, i, WHAT_NONFINITE, buffer_, index_, when, 0.0);      \
        if (status_)                                                                \
            return fail(failure, k, i, WHAT_READ, buffer_, status_, when, 0.0);          \
    } while (0)

#define WRITE(i, when)                                                              \
    do {                                                                            \
        int buffer_ = -1;                                                           \
        int status_ = write_inputs(p, &p->components[i], when, &buffer_);           \
        if (status_)                                                                \
            return fail(failure, k, i, WHAT_WRITE, buffer_, status_, when, 0.0);         \
    } while (0)

/* Where the next row goes: in rows, or in the shared ring once the parent has room. */
static double *next_row(const hot_plan *p, double *rows, long n_rows)
{
    const int width = p->n_recorded + 1;
    if (!p->ring)
        return rows + n_rows * width;
    volatile double *head = p->crumb;
    const long k = (long)head[2];
    while (k - (long)head[3] >= p->ring_rows) {
        struct timespec wait = {0, 500000};
        nanosleep(&wait, NULL);
    }
    return p->ring + (k % p->ring_rows) * width;
}

static void row_done(const hot_plan *p)
{
    if (p->ring) {
        __atomic_thread_fence(__ATOMIC_RELEASE);  /* the row before the count */
        ((volatile double *)p->crumb)[2] += 1.0;
    }
}

/*
 * Macro steps first .. last - 1; times[k - first] is t_k (times has last - first + 1 +
 * the largest `every` values). Rows (t, recorded values ...) go to rows (or to the
 * ring); *n_rows says how many, *last_time the time of the last. Returns 0, or 1 with
 * *failure filled in (the rows recorded before it are in rows, or in the ring).
 *
 * As Simulation._multi_rate (and, every component stepping every step, as advance):
 * a component due at k gets its inputs just before its step; Gauss-Seidel reads its
 * outputs right after it, Jacobi when the run reaches the end of its step.
 */
int hot_advance(const hot_plan *p, long first, long last, const double *times,
                double *rows, long *n_rows, double *last_time, hot_failure *failure)
{
    const int n = p->n_components;
    *n_rows = 0;
    for (long k = first; k < last; k++) {
        const double *at = times + (k - first);
        const double t = at[0], t_next = at[1];
        if (p->jacobi)
            for (int i = 0; i < n; i++)
                if (k % p->components[i].every == 0)
                    WRITE(i, t);
        for (int i = 0; i < n; i++) {
            const hot_component *c = &p->components[i];
            if (k % c->every)
                continue;
            if (!p->jacobi)
                WRITE(i, t);
            const double h = c->fixed > 0 ? c->fixed : at[c->every] - t;
            mark(p, c->step_code, t);
            int status = c->fmi3 ? ((do_step3_t)c->do_step)(c->instance, t, h, true, c->event,
                                                             c->terminate, c->early,
                                                             c->last_successful)
                                 : ((do_step_t)c->do_step)(c->instance, t, h, 1);
            if (status > FMI2_WARNING)
                return fail(failure, k, i, WHAT_STEP, -1, status, t, h);
            if (c->fmi3 && (*c->event || *c->terminate || *c->early))
                return fail(failure, k, i, WHAT_FLAGS, -1, status, t, h);
            if (!p->jacobi)
                READ(i, at[c->every]);
        }
        if (p->jacobi)
            for (int i = 0; i < n; i++)
                if ((k + 1) % p->components[i].every == 0)
                    READ(i, t_next);
        if ((k + 1) % p->output_every == 0) {
            double *row = next_row(p, rows, *n_rows);
            row[0] = t_next;
            for (int j = 0; j < p->n_recorded; j++) {
                const hot_recorded *r = &p->recorded[j];
                row[j + 1] = r->real ? *(const double *)r->value : *(const int *)r->value;
            }
            row_done(p);
            ++*n_rows;
            *last_time = t_next;
        }
    }
    return 0;
}
