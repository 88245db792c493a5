/*
 * The platform of the native hosts (fmi2_host.c, loop_host.c), chosen when they are
 * compiled: the folders of the FMUs' binaries they load from (auv_fmi.packaging.build.CROSS_TARGETS
 * and LINUX64 name the same ones) and loading a library, on Windows x86_64 (mingw-w64,
 * run under wine64 or on Windows), Linux aarch64 and Linux x86_64.
 */
#ifndef AUV_FMI_HOST_PLATFORM_H
#define AUV_FMI_HOST_PLATFORM_H

#include <stdio.h>

#ifdef _WIN32
#include <windows.h>
#define PLATFORM2 "win64"
#define PLATFORM3 "x86_64-windows"
#define SUFFIX ".dll"
#define HOST_CLOSE "FreeLibrary"
#else
#include <dlfcn.h>
#ifdef __aarch64__ /* FMI 2.0.4, section 2.3: FMI 3.0's platform tuples for ARM */
#define PLATFORM2 "aarch64-linux"
#define PLATFORM3 "aarch64-linux"
#else
#define PLATFORM2 "linux64"
#define PLATFORM3 "x86_64-linux"
#endif
#define SUFFIX ".so"
#define HOST_CLOSE "dlclose"
#endif

/* The library at path, or NULL with the reason in why. */
static inline void *host_open(const char *path, char *why, size_t size)
{
#ifdef _WIN32
    void *library = (void *)LoadLibraryA(path);
    if (library == NULL) snprintf(why, size, "error %lu", GetLastError());
#else
    void *library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (library == NULL) snprintf(why, size, "%s", dlerror());
#endif
    return library;
}

/* The function name of library, or NULL. */
static inline void *host_symbol(void *library, const char *name)
{
#ifdef _WIN32
    return (void *)GetProcAddress((HMODULE)library, name);
#else
    return dlsym(library, name);
#endif
}

/* 1 when library is closed, else 0 with the reason in why; HOST_CLOSE names the call. */
static inline int host_close(void *library, char *why, size_t size)
{
#ifdef _WIN32
    if (FreeLibrary((HMODULE)library)) return 1;
    snprintf(why, size, "error %lu", GetLastError());
#else
    if (dlclose(library) == 0) return 1;
    snprintf(why, size, "%s", dlerror());
#endif
    return 0;
}

#endif
