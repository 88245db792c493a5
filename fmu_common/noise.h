/*
 * The random numbers of the project's stochastic C FMUs (NavigationSensorsC,
 * OceanCurrentC): the C twin of fmu_common/noise.py, which documents the generator.
 * SplitMix64 (Steele, Lea, Flood, OOPSLA 2014) counters, one per stream, started at
 * mix(mix(seed) ^ (stream + 1) * GOLDEN); uniforms from the upper 53 bits; one
 * Box-Muller normal from two uniforms. The same numbers as the Python streams, bit for
 * bit (libm's sqrt, log and cos, as Python's math module calls them).
 */
#ifndef AUV_FMI_NOISE_H
#define AUV_FMI_NOISE_H

#include <math.h>
#include <stdint.h>

#define NOISE_GOLDEN UINT64_C(0x9E3779B97F4A7C15)
#define NOISE_TWO_PI 6.283185307179586 /* 2 pi, the double nearest to it */

/* SplitMix64's output function */
static uint64_t noise_mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

/* the initial counter of stream number `stream` of `seed` (seed taken modulo 2^64) */
static uint64_t noise_stream_start(int64_t seed, uint64_t stream)
{
    return noise_mix(noise_mix((uint64_t)seed) ^ ((stream + 1) * NOISE_GOLDEN));
}

/* the next uniform number in [0, 1) of the stream whose counter is *state */
static double noise_uniform(uint64_t *state)
{
    *state += NOISE_GOLDEN;
    return (double)(noise_mix(*state) >> 11) * 0x1p-53;
}

/* the next standard normal number (Box-Muller, two uniforms) */
static double noise_normal(uint64_t *state)
{
    double u1 = noise_uniform(state);
    double u2 = noise_uniform(state);
    return sqrt(-2.0 * log(1.0 - u1)) * cos(NOISE_TWO_PI * u2);
}

#endif
