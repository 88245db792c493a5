/*
 * Python for a pythonfmu FMU in any host process: see python_host.c.
 */
#ifndef AUV_FMI_PYTHON_HOST_H
#define AUV_FMI_PYTHON_HOST_H

#include <stddef.h>

/* File in the FMU's resources folder in which `auv-fmi build` records the Python the FMU
 * was built with (fmu_common/python_host.c documents its keys). */
#define PYTHON_HOST_CONFIG "python_host.cfg"

/*
 * Make sure a Python interpreter runs in this process before pythonfmu's library is
 * loaded: the host's own if it has one, else the one recorded in
 * `resources/python_host.cfg` (or named by the AUV_FMI_* environment variables), loaded
 * and started here. Returns 1 when Python is ready; 0 when it is not, with the reason
 * (what was looked for, where, and which variable to set) in `message`. On success
 * `message` says which Python is used. Thread-safe; the outcome of the first call is
 * kept for the life of the process.
 */
int python_host_prepare(const char *resources, char *message, size_t size);

/*
 * Load pythonfmu's library `inner_name` from the folder of the library that contains
 * `anchor` (the FMU's binary, the status bridge), once Python is ready
 * (python_host_prepare with the FMU's resources folder, <binary's folder>/../../resources).
 * The bridge and the library are never unloaded, and an exit handler releases
 * pythonfmu's interpreter state first (status_bridge.c says why). Returns the handle, or
 * NULL with the reason in `message`; on success `message` says which Python is used if
 * `logging`, else it is empty. Call it with a lock held: it is not thread-safe.
 */
void *python_host_load_inner(void *anchor, const char *inner_name, int logging,
                             char *message, size_t size);

#endif
