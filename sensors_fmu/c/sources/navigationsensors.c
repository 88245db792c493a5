/*
 * NavigationSensorsC: the navigation sensors of sensors_fmu/core.py (per channel white
 * noise, a turn-on bias with a random walk, a sample rate with sample and hold, a latency;
 * position-fix dropouts) as an FMI 2.0 co-simulation FMU in C: the same ports,
 * parameters, checks, messages, timing and random numbers (noise.h: the generator of
 * fmu_common/noise.py, stream 2 i for the noise and 2 i + 1 for the bias of measured
 * variable i) as NavigationSensors, for hosts without Python. The FMI functions are
 * fmi2_cosim.h's.
 *
 * One difference, documented in docs/native.md: a channel holds at most QUEUE samples
 * taken and not yet reported (latency x rate, or latency / step at rate 0); more is an
 * error naming the channel, where the Python core's queue grows without bound.
 */
#include "fmi2Functions.h"
#include "navigationsensors_variables.h"
#include "checks.h"
#include "noise.h"

enum { N_MEASURED = 11, N_CHANNELS = 6, QUEUE = 256 };
/* per channel (sensors_fmu.core.CHANNELS): name, first measured variable, count, and
 * the first of its five settings (noise, bias, bias_walk, rate, latency) */
static const char *const CHANNEL[N_CHANNELS] = {"position", "depth", "heading", "yaw_rate",
                                                "velocity", "acceleration"};
static const int FIRST[N_CHANNELS] = {0, 2, 3, 6, 4, 8};
static const int COUNT[N_CHANNELS] = {2, 1, 1, 1, 3, 3};
static const int SETTINGS[N_CHANNELS] = {V_position_noise, V_depth_noise, V_heading_noise,
                                         V_yaw_rate_noise, V_velocity_noise,
                                         V_acceleration_noise};
enum { POSITION = 0 };

typedef struct {
    long long count;               /* samples due so far: next due at start + count / rate */
    uint64_t noise_streams[3], bias_streams[3];
    double biases[3];
    int has_last;
    double last_sample;            /* time of the last sample */
    int head, size;                /* the samples not yet reported, oldest at head */
    double queue_t[QUEUE], queue_v[QUEUE][3];
    double reported_t, reported_v[3];
} Channel;

typedef struct {
    double r[N_VARIABLES]; /* every variable by value reference */
    double start_time;
    int failed;
    int started;
    Channel channels[N_CHANNELS];
} Data;

static void model_reset(Data *d)
{
    memset(d, 0, sizeof(Data));
    memcpy(d->r, STARTS, sizeof(STARTS));
}

/* the index of measured variable j of channel c in MEASURED (velocity: u, v, then w) */
static int measured_index(int c, int j)
{
    return c == 4 && j == 2 ? 7 : FIRST[c] + j;
}

/* SensorParameters.__post_init__: the field checks, then the dropout's */
static int sensors_check(const double *p, char *why, size_t size)
{
    char period[40], duration[40];
    if (check_parameters(p, why, size)) return 1;
    if (0.0 < p[V_fix_dropout_period] && p[V_fix_dropout_period] < p[V_fix_dropout_duration]) {
        snprintf(why, size, "parameter fix_dropout_period = %s is shorter than "
                 "fix_dropout_duration = %s: the fix would never return",
                 py_repr(p[V_fix_dropout_period], period, sizeof(period)),
                 py_repr(p[V_fix_dropout_duration], duration, sizeof(duration)));
        return 1;
    }
    return 0;
}

/* the true values of MEASURED from the inputs: the state, then the specific force */
static void truth(const double *p, double *out)
{
    int i;
    double u = p[V_u_true], v = p[V_v_true], r = p[V_r_true];
    for (i = 0; i < 8; i++) out[i] = p[V_x_true + i];
    out[8] = p[V_udot_true] - v * r;
    out[9] = p[V_vdot_true] + u * r;
    out[10] = p[V_wdot_true];
}

static int model_initialize(Data *d, char *why, size_t size)
{
    const double *p = d->r;
    int64_t seed = (int64_t)p[V_seed];
    double values[N_MEASURED];
    int c, j;
    if (sensors_check(p, why, size)) return 1;
    for (c = 0; c < N_CHANNELS; c++) { /* _Channel.__init__ */
        Channel *ch = &d->channels[c];
        double turn_on = p[SETTINGS[c] + 1];
        memset(ch, 0, sizeof(Channel));
        for (j = 0; j < COUNT[c]; j++) {
            int i = measured_index(c, j);
            ch->noise_streams[j] = noise_stream_start(seed, 2 * (uint64_t)i);
            ch->bias_streams[j] = noise_stream_start(seed, 2 * (uint64_t)i + 1);
            ch->biases[j] = turn_on != 0.0 ? turn_on * noise_normal(&ch->bias_streams[j]) : 0.0;
        }
    }
    d->started = 0;
    if (check_inputs(p, FIRST_INPUT, FIRST_OUTPUT, d->start_time, why, size)) return 1;
    truth(p, values); /* preview: the truth as it is, valid at the start */
    for (j = 0; j < N_MEASURED; j++) d->r[V_x + j] = values[j];
    for (c = 0; c < N_CHANNELS; c++) d->r[V_position_time + c] = d->start_time;
    return 0;
}

/* _Channel.due: a sample is due at the step at t (and counted) */
static int due(Channel *ch, double rate, double start, double t)
{
    if (rate == 0.0) return 1;
    if (t < start + (double)ch->count / rate - 1e-9) return 0;
    ch->count = (long long)floor((t - start) * rate + 1e-9) + 1;
    return 1;
}

/* _Channel.sample: measure the true values at t into the queue */
static int sample(Data *d, int c, double t, const double *state, char *why, size_t size)
{
    Channel *ch = &d->channels[c];
    const double *s = &d->r[SETTINGS[c]];
    double noise = s[0], turn_on = s[1], walk = s[2];
    int j, slot;
    if (walk != 0.0 && ch->has_last && t > ch->last_sample) {
        double root = sqrt(t - ch->last_sample);
        for (j = 0; j < COUNT[c]; j++)
            ch->biases[j] = ch->biases[j] + walk * root * noise_normal(&ch->bias_streams[j]);
    }
    ch->has_last = 1;
    ch->last_sample = t;
    if (ch->size == QUEUE) {
        snprintf(why, size, "the %s channel holds %d samples not yet reported (latency x "
                 "rate too large for the C FMU)", CHANNEL[c], QUEUE);
        return 1;
    }
    slot = (ch->head + ch->size) % QUEUE;
    ch->queue_t[slot] = t;
    for (j = 0; j < COUNT[c]; j++) {
        double value = state[measured_index(c, j)];
        if (turn_on != 0.0 || walk != 0.0) value += ch->biases[j];
        if (noise != 0.0) value += noise * noise_normal(&ch->noise_streams[j]);
        ch->queue_v[slot][j] = value;
    }
    ch->size++;
    return 0;
}

/* _Channel.report: the newest sample taken at or before t - latency (at the start, the
 * first one at once) */
static void report(Channel *ch, double latency, double t, int first)
{
    int j;
    while (ch->size > 0 && (first || ch->queue_t[ch->head] + latency <= t + 1e-9)) {
        ch->reported_t = ch->queue_t[ch->head];
        for (j = 0; j < 3; j++) ch->reported_v[j] = ch->queue_v[ch->head][j];
        ch->head = (ch->head + 1) % QUEUE;
        ch->size--;
    }
}

/* NavigationSensors.in_dropout */
static int in_dropout(const double *p, double t)
{
    double since;
    if (p[V_fix_dropout_duration] <= 0.0 || t < p[V_fix_dropout_start] - 1e-9) return 0;
    since = t - p[V_fix_dropout_start];
    if (p[V_fix_dropout_period] > 0.0) since = fmod(since, p[V_fix_dropout_period]);
    return since < p[V_fix_dropout_duration] - 1e-9;
}

/* NavigationSensors.step: the report at t for the inputs present at t */
static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    double state[N_MEASURED];
    int first = !d->started, c, j;
    (void)h;
    if (check_inputs(d->r, FIRST_INPUT, FIRST_OUTPUT, t, why, size)) return 1;
    truth(d->r, state);
    for (c = 0; c < N_CHANNELS; c++) {
        Channel *ch = &d->channels[c];
        double rate = d->r[SETTINGS[c] + 3], latency = d->r[SETTINGS[c] + 4];
        if (first || due(ch, rate, d->start_time, t)) {
            if (first) ch->count = rate != 0.0 ? 1 : 0;
            if (!(c == POSITION && !first && in_dropout(d->r, t))
                && sample(d, c, t, state, why, size))
                return 1;
        }
        report(ch, latency, t, first);
        d->r[V_position_time + c] = ch->reported_t;
        for (j = 0; j < COUNT[c]; j++) d->r[V_x + measured_index(c, j)] = ch->reported_v[j];
    }
    d->started = 1;
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
