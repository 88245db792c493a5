/*
 * AUVPlantC: the 4-DOF underactuated AUV of the paper (auvplant_model.h: eqs (1)-(4) with
 * the corrections of ERRATA.md) as an FMI 2.0 co-simulation FMU. Same model, ports,
 * parameters and integrator as the Python plant (plant_fmu/core.py), so that either can be
 * used; this one needs no Python in the host. AUVPlantC3 is the same model in FMI 3.0.
 * The FMI functions are fmi2_cosim.h's.
 */
#include "fmi2Functions.h"
#include "auvplant_model.h"
#include "pyrepr.h"

#define MODEL_NAME "AUVPlantC"
#define MODEL_GUID "{32c57e69-1436-4a09-bef6-c8ece0605d9e}"

static void model_reset(Data *d) { plant_reset(d); }

static int model_initialize(Data *d, char *why, size_t size)
{
    const char *what = "";
    int bad = plant_check_parameters(d, &what);
    if (bad >= 0) return parameter_message(why, size, NAMES[bad], d->r[bad], what);
    plant_initialize(d);
    return 0;
}

static int model_step(Data *d, double t, double h, char *why, size_t size)
{
    int bad = plant_check_inputs(d);
    if (bad >= 0) return input_message(why, size, NAMES[bad], d->r[bad], t);
    plant_step(d, t, h);
    return 0;
}

#ifdef FMI3_EDITION /* its FMI 3.0 edition (auv_fmi.packaging.fmi3_edition) */
#include "fmi3_cosim.h"
#else
#include "fmi2_cosim.h"
#endif
