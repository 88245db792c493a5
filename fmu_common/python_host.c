/*
 * Python for a pythonfmu FMU in a native host (a process without Python: the FMU
 * Compliance Checker, OMSimulator, ecos, a C program).
 *
 * pythonfmu 0.7's library is built for any Python 3: it does not link libpython, so it
 * cannot even be loaded unless the host has libpython in its global symbol scope, and if
 * Python is not running it calls Py_Initialize with the program name "./PythonFMU",
 * which finds the standard library only through a `python` on PATH. This file runs
 * first, from the status bridge's fmi2Instantiate, and makes the FMU self-contained on
 * the machine it was built on:
 *
 *   1. A Python already initialised in the process (fmpy, libcosimpy, any Python host)
 *      is used as it is: nothing is loaded or changed.
 *   2. Otherwise libpython is loaded with RTLD_GLOBAL (so that pythonfmu's library and
 *      numpy's extension modules resolve against it) from, in this order:
 *      $AUV_FMI_LIBPYTHON; the `libpython` path recorded at build time; the library's
 *      soname on the system search path. A libpython that is loaded but not initialised
 *      (the old LD_PRELOAD recipe) is used as it is.
 *   3. The interpreter is started with home $AUV_FMI_PYTHONHOME or the recorded `home`
 *      (checked first: its lib/pythonX.Y/os.py must exist), without signal handlers
 *      (the host owns SIGINT) and without the base installation's site-packages; then
 *      each folder of $AUV_FMI_SITE_PACKAGES (':'-separated) or the recorded
 *      `sitepackages` is added with site.addsitedir, which gives the sys.path of the
 *      virtual environment the FMU was built in. The standard PYTHONPATH and
 *      PYTHONMALLOC variables keep their usual meaning; PYTHONHOME is not used.
 *   4. Every module in the recorded `requires` list (e.g. numpy) is imported once, so
 *      that a missing one is reported here, with the search path, instead of as a
 *      pythonfmu fatal error.
 *   5. The GIL is released; pythonfmu takes it with PyGILState_Ensure from any thread.
 *      This interpreter is never finalised: Python cannot be restarted in a process once
 *      numpy was imported, and the operating system reclaims it at exit.
 *
 * The layout of PyConfig differs between Python versions, so this file is compiled
 * against the headers of the Python the FMU is built with, and a libpython of another
 * major.minor version is refused with a message. No Python symbol is linked: every
 * function is looked up with dlsym once libpython is loaded.
 *
 * resources/python_host.cfg holds `key=value` lines: version (major.minor), libpython,
 * home, sitepackages (':'-separated), requires (','-separated), executable (the build
 * interpreter, for information only). Lines starting with '#' are comments.
 */
#define _GNU_SOURCE
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "python_host.h"

#define STR_(x) #x
#define STR(x) STR_(x)
#define BUILT_VERSION STR(PY_MAJOR_VERSION) "." STR(PY_MINOR_VERSION)
#define SONAME "libpython" BUILT_VERSION ".so.1.0"
#define VALUE_SIZE 8192

typedef struct {
    char version[32], libpython[VALUE_SIZE], home[VALUE_SIZE], sitepackages[VALUE_SIZE];
    char requires[VALUE_SIZE], source[PATH_MAX + 64];
} host_config;

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static int outcome = -1; /* -1: not tried yet, 0: failed, 1: ready */
static char outcome_message[16384];

/* Append printf-style text to `buffer` (of `size` bytes), truncating if needed. */
static void append(char *buffer, size_t size, const char *format, ...)
{
    size_t used = strlen(buffer);
    va_list args;
    if (used + 1 >= size) return;
    va_start(args, format);
    vsnprintf(buffer + used, size - used, format, args);
    va_end(args);
}

static void copy(char *target, size_t size, const char *source)
{
    snprintf(target, size, "%s", source ? source : "");
}

/* Read resources/python_host.cfg; a missing file leaves every value empty. */
static void read_config(const char *resources, host_config *config)
{
    char line[VALUE_SIZE + 64];
    FILE *file;
    memset(config, 0, sizeof(*config));
    snprintf(config->source, sizeof(config->source), "%s/%s", resources, PYTHON_HOST_CONFIG);
    file = fopen(config->source, "r");
    if (file == NULL) return;
    while (fgets(line, sizeof(line), file) != NULL) {
        char *value = strchr(line, '=');
        size_t n;
        if (line[0] == '#' || value == NULL) continue;
        *value++ = '\0';
        n = strlen(value);
        while (n > 0 && (value[n - 1] == '\n' || value[n - 1] == '\r')) value[--n] = '\0';
        if (strcmp(line, "version") == 0) copy(config->version, sizeof(config->version), value);
        else if (strcmp(line, "libpython") == 0) copy(config->libpython, VALUE_SIZE, value);
        else if (strcmp(line, "home") == 0) copy(config->home, VALUE_SIZE, value);
        else if (strcmp(line, "sitepackages") == 0) copy(config->sitepackages, VALUE_SIZE, value);
        else if (strcmp(line, "requires") == 0) copy(config->requires, VALUE_SIZE, value);
    }
    fclose(file);
}

/* The value of environment variable `name` if set and not empty, else `recorded`; `from`
 * says which of the two was taken, for the messages. */
static const char *choose(const char *name, const char *recorded, const char **from)
{
    const char *value = getenv(name);
    if (value != NULL && value[0] != '\0') {
        *from = name;
        return value;
    }
    *from = "recorded at build time";
    return recorded;
}

/* The Python C API functions used here, resolved from the loaded libpython. */
static struct {
    int (*IsInitialized)(void);
    const char *(*GetVersion)(void);
    void (*ConfigInit)(PyConfig *);
    PyStatus (*ConfigSetBytesString)(PyConfig *, wchar_t **, const char *);
    PyStatus (*InitializeFromConfig)(const PyConfig *);
    int (*StatusException)(PyStatus);
    void (*ConfigClear)(PyConfig *);
    PyObject *(*ImportModule)(const char *);
    PyObject *(*CallMethod)(PyObject *, const char *, const char *, ...);
    void (*ErrFetch)(PyObject **, PyObject **, PyObject **);
    PyObject *(*ObjectStr)(PyObject *);
    PyObject *(*ObjectRepr)(PyObject *);
    PyObject *(*GetAttrString)(PyObject *, const char *);
    const char *(*AsUTF8)(PyObject *);
    PyObject *(*SysGetObject)(const char *);
    void (*DecRef)(PyObject *);
    PyThreadState *(*SaveThread)(void);
} api;

static int resolve_api(void *scope, char *message, size_t size)
{
#define LOOKUP(field, symbol) \
    if ((*(void **)&api.field = dlsym(scope, symbol)) == NULL) { \
        append(message, size, "libpython lacks %s", symbol); \
        return 0; \
    }
    LOOKUP(IsInitialized, "Py_IsInitialized")
    LOOKUP(GetVersion, "Py_GetVersion")
    LOOKUP(ConfigInit, "PyConfig_InitPythonConfig")
    LOOKUP(ConfigSetBytesString, "PyConfig_SetBytesString")
    LOOKUP(InitializeFromConfig, "Py_InitializeFromConfig")
    LOOKUP(StatusException, "PyStatus_Exception")
    LOOKUP(ConfigClear, "PyConfig_Clear")
    LOOKUP(ImportModule, "PyImport_ImportModule")
    LOOKUP(CallMethod, "PyObject_CallMethod")
    LOOKUP(ErrFetch, "PyErr_Fetch")
    LOOKUP(ObjectStr, "PyObject_Str")
    LOOKUP(ObjectRepr, "PyObject_Repr")
    LOOKUP(GetAttrString, "PyObject_GetAttrString")
    LOOKUP(AsUTF8, "PyUnicode_AsUTF8")
    LOOKUP(SysGetObject, "PySys_GetObject")
    LOOKUP(DecRef, "Py_DecRef")
    LOOKUP(SaveThread, "PyEval_SaveThread")
#undef LOOKUP
    return 1;
}

/* Append "Type: text" of the pending Python exception (which is cleared). */
static void append_exception(char *message, size_t size)
{
    PyObject *type = NULL, *value = NULL, *traceback = NULL, *name = NULL, *text = NULL;
    api.ErrFetch(&type, &value, &traceback);
    if (type != NULL) name = api.GetAttrString(type, "__name__");
    if (value != NULL) text = api.ObjectStr(value);
    append(message, size, "%s: %s", name ? api.AsUTF8(name) : "exception",
           text ? api.AsUTF8(text) : "(no message)");
    if (name) api.DecRef(name);
    if (text) api.DecRef(text);
    if (type) api.DecRef(type);
    if (value) api.DecRef(value);
    if (traceback) api.DecRef(traceback);
}

/* Load libpython globally; 0 with every path tried and its error in `message`. */
static int load_libpython(const host_config *config, char *message, size_t size)
{
    const char *from;
    const char *chosen = choose("AUV_FMI_LIBPYTHON", config->libpython, &from);
    const char *candidates[2] = {chosen, NULL};
    const char *origins[2] = {from, "the system library search path"};
    char tried[8192] = "";
    int i;
    if (strcmp(from, "AUV_FMI_LIBPYTHON") != 0) candidates[1] = SONAME;
    for (i = 0; i < 2; i++) {
        if (candidates[i] == NULL || candidates[i][0] == '\0') continue;
        if (dlopen(candidates[i], RTLD_NOW | RTLD_GLOBAL) != NULL) return 1;
        append(tried, sizeof(tried), "\n  %s (%s): %s", candidates[i], origins[i], dlerror());
    }
    append(message, size, "cannot load libpython %s for this FMU; tried:%s%s\n"
           "Set AUV_FMI_LIBPYTHON to the path of libpython%s.so.1.0 (python%s -c \"import "
           "sysconfig as s; print(s.get_config_var('LIBDIR') + '/' + "
           "s.get_config_var('INSTSONAME'))\" prints it).", BUILT_VERSION, tried,
           config->libpython[0] || getenv("AUV_FMI_LIBPYTHON") ? "" :
           "\n  (no libpython recorded: " PYTHON_HOST_CONFIG " is missing or empty)",
           BUILT_VERSION, BUILT_VERSION);
    return 0;
}

/* The interpreter's home, checked for its standard library; 0 with the reason. */
static int check_home(const host_config *config, const char **home, char *message, size_t size)
{
    const char *from;
    char landmark[VALUE_SIZE + 64];
    *home = choose("AUV_FMI_PYTHONHOME", config->home, &from);
    snprintf(landmark, sizeof(landmark), "%s/lib/python%s/os.py", *home, BUILT_VERSION);
    if ((*home)[0] != '\0' && access(landmark, R_OK) == 0) return 1;
    append(message, size, "the Python %s standard library was not found: looked for %s "
           "(home '%s', %s).\nSet AUV_FMI_PYTHONHOME to the prefix of a Python %s "
           "installation (python%s -c \"import sys; print(sys.base_prefix)\" prints it).",
           BUILT_VERSION, (*home)[0] ? landmark : "lib/python" BUILT_VERSION "/os.py",
           *home, from, BUILT_VERSION, BUILT_VERSION);
    return 0;
}

/* Start the interpreter with `home`; 0 with Python's own reason. */
static int start_interpreter(const char *home, char *message, size_t size)
{
    PyConfig config;
    PyStatus status;
    api.ConfigInit(&config);
    config.install_signal_handlers = 0; /* the host owns SIGINT */
    config.site_import = 0;             /* no base site-packages: only those given below */
    config.parse_argv = 0;
    status = api.ConfigSetBytesString(&config, &config.home, home);
    if (!api.StatusException(status)) status = api.InitializeFromConfig(&config);
    api.ConfigClear(&config);
    if (!api.StatusException(status)) return 1;
    append(message, size, "Python %s (home %s) failed to start: %s%s%s", BUILT_VERSION, home,
           status.func ? status.func : "", status.func ? ": " : "",
           status.err_msg ? status.err_msg : "exit requested");
    return 0;
}

/* site.addsitedir for each ':'-separated folder; `listing` gets every folder, the
 * missing ones marked (for the message if a required module is then not found). */
static int add_site_dirs(const char *folders, char *listing, size_t listing_size,
                         char *message, size_t size)
{
    char list[VALUE_SIZE];
    char *folder, *rest = NULL;
    PyObject *site = api.ImportModule("site");
    if (site == NULL) {
        append(message, size, "cannot import site: ");
        append_exception(message, size);
        return 0;
    }
    copy(list, sizeof(list), folders);
    for (folder = strtok_r(list, ":", &rest); folder; folder = strtok_r(NULL, ":", &rest)) {
        PyObject *done;
        int exists = access(folder, R_OK) == 0;
        append(listing, listing_size, "%s%s%s", listing[0] ? ", " : "", folder,
               exists ? "" : " (missing)");
        if (!exists) continue;
        done = api.CallMethod(site, "addsitedir", "s", folder);
        if (done == NULL) {
            append(message, size, "site.addsitedir('%s') failed: ", folder);
            append_exception(message, size);
            api.DecRef(site);
            return 0;
        }
        api.DecRef(done);
    }
    api.DecRef(site);
    return 1;
}

/* Import every ','-separated module of `requires`; 0 with the first failure. */
static int import_required(const char *requires, const char *listing, const char *from,
                           char *message, size_t size)
{
    char list[VALUE_SIZE];
    char *name, *rest = NULL;
    copy(list, sizeof(list), requires);
    for (name = strtok_r(list, ",", &rest); name; name = strtok_r(NULL, ",", &rest)) {
        PyObject *module = api.ImportModule(name);
        PyObject *path, *shown;
        if (module != NULL) {
            api.DecRef(module);
            continue;
        }
        append(message, size, "this FMU needs the Python module %s, which cannot be imported "
               "(", name);
        append_exception(message, size);
        path = api.SysGetObject("path"); /* borrowed */
        shown = path ? api.ObjectRepr(path) : NULL;
        append(message, size, ").\nsite-packages folders (%s): %s\nsys.path: %s\n"
               "Set AUV_FMI_SITE_PACKAGES to the site-packages folder of a Python %s "
               "environment that has %s (python -c \"import site; "
               "print(':'.join(site.getsitepackages()))\" prints it).",
               from, listing[0] ? listing : "none", shown ? api.AsUTF8(shown) : "?", BUILT_VERSION, name);
        if (shown) api.DecRef(shown);
        return 0;
    }
    return 1;
}

/* Steps 2 to 5 of the file comment, with the lock held. */
static int start_python(const char *resources, char *message, size_t size)
{
    host_config config;
    const char *home, *folders, *from;
    char version[16] = "", listing[VALUE_SIZE] = "";
    int ok;

    read_config(resources, &config);
    if (dlsym(RTLD_DEFAULT, "Py_IsInitialized") == NULL && !load_libpython(&config, message, size))
        return 0;
    if (!resolve_api(RTLD_DEFAULT, message, size)) return 0;
    if (api.IsInitialized()) {
        append(message, size, "using the Python %.*s already running in this process",
               (int)strcspn(api.GetVersion(), " "), api.GetVersion());
        return 1;
    }
    snprintf(version, sizeof(version), "%.*s", (int)strcspn(api.GetVersion(), " "),
             api.GetVersion());
    if (strncmp(version, BUILT_VERSION ".", strlen(BUILT_VERSION) + 1) != 0) {
        append(message, size, "the libpython in this process is Python %s, but this FMU was "
               "built for Python %s (its compiled modules, such as numpy, are version "
               "specific). Set AUV_FMI_LIBPYTHON to a libpython%s.so.1.0 and start the host "
               "without another libpython preloaded.", version, BUILT_VERSION, BUILT_VERSION);
        return 0;
    }
    if (!check_home(&config, &home, message, size)) return 0;
    if (!start_interpreter(home, message, size)) return 0;
    folders = choose("AUV_FMI_SITE_PACKAGES", config.sitepackages, &from);
    ok = add_site_dirs(folders, listing, sizeof(listing), message, size) &&
         import_required(config.requires, listing, from, message, size);
    api.SaveThread(); /* release the GIL for pythonfmu, even after a failure */
    if (ok) append(message, size, "started Python %s (home %s; site-packages %s)", version,
                   home, folders[0] ? folders : "none");
    return ok;
}

int python_host_prepare(const char *resources, char *message, size_t size)
{
    pthread_mutex_lock(&lock);
    if (outcome < 0) {
        outcome_message[0] = '\0';
        outcome = start_python(resources, outcome_message, sizeof(outcome_message));
    }
    copy(message, size, outcome_message);
    pthread_mutex_unlock(&lock);
    return outcome;
}

/* pythonfmu's (or pythonfmu3's) exported release of its static interpreter state, called
 * at exit before the C++ exit handlers run (status_bridge.c explains why). */
static void (*release_python_state)(void) = NULL;

static void release_at_exit(void)
{
    if (release_python_state != NULL) release_python_state();
}

void *python_host_load_inner(void *anchor, const char *inner_name, int logging,
                             char *message, size_t size)
{
    Dl_info info;
    char path[PATH_MAX], resources[PATH_MAX];
    char *slash;
    void *inner;
    message[0] = '\0';
    if (dladdr(anchor, &info) == 0 || info.dli_fname == NULL ||
        strlen(info.dli_fname) + strlen(inner_name) + 16 >= sizeof(path)) {
        snprintf(message, size, "status bridge: cannot find the folder of this FMU's binary");
        return NULL;
    }
    strcpy(path, info.dli_fname);
    slash = strrchr(path, '/');
    if (slash == NULL) {
        snprintf(message, size, "status bridge: %s is not a path", path);
        return NULL;
    }
    /* <fmu>/binaries/<platform>/X.so -> <fmu>/resources (FMI 2.0 and 3.0 alike) */
    snprintf(resources, sizeof(resources), "%.*s/../../resources", (int)(slash - path), path);
    if (!python_host_prepare(resources, message, size)) return NULL;
    if (!logging) message[0] = '\0';
    dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE); /* pin the bridge */
    strcpy(slash + 1, inner_name);
    inner = dlopen(path, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (inner == NULL) {
        snprintf(message, size, "status bridge: cannot load %s: %s", path, dlerror());
        return NULL;
    }
    *(void **)&release_python_state = dlsym(inner, "finalizePythonInterpreter");
    if (release_python_state != NULL) atexit(release_at_exit);
    return inner;
}
