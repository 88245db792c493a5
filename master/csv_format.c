/*
 * Rows of doubles as CSV text, each value exactly as Python's repr() writes it: the same
 * function repr() calls (PyOS_double_to_string, format 'r', David Gay's shortest
 * round-trip digits). Loaded with ctypes.PyDLL by the results writer (master.csv_stream),
 * which holds the GIL, in a Python process, where these symbols are defined.
 */
#include <stddef.h>
#include <string.h>

extern char *PyOS_double_to_string(double value, char format, int precision, int flags,
                                   int *type);
extern void PyMem_Free(void *p);
#define Py_DTSF_ADD_DOT_0 0x02

/* Write n values (rows of `columns`) to out, which holds at least 32 * n bytes; returns
   the bytes written, or 0 when the formatter failed (out of memory). */
size_t csv_rows(const double *values, size_t n, size_t columns, char *out)
{
    char *p = out;
    for (size_t i = 0; i < n; i++) {
        char *text = PyOS_double_to_string(values[i], 'r', 0, Py_DTSF_ADD_DOT_0, NULL);
        if (!text)
            return 0;
        size_t length = strlen(text);
        memcpy(p, text, length);
        PyMem_Free(text);
        p += length;
        *p++ = (i + 1) % columns ? ',' : '\n';
    }
    return (size_t)(p - out);
}
