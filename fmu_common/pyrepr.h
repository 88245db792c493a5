/*
 * repr() of a Python float, in C: the shortest decimal that reads back as the same
 * double, fixed notation for decimal exponents -4 to 15 (with ".0" for an integer),
 * otherwise "1e-05" / "1.5e+16"; "nan", "inf", "-inf". So that the C FMUs word their
 * errors exactly as the Python cores do ("parameter tau_f = -0.2 must be > 0").
 */
#ifndef AUV_FMI_PYREPR_H
#define AUV_FMI_PYREPR_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *py_repr(double x, char *out, size_t size)
{
    char digits[40];
    const char *e;
    int precision, exponent, decimals;
    if (isnan(x)) { snprintf(out, size, "nan"); return out; }
    if (isinf(x)) { snprintf(out, size, x > 0 ? "inf" : "-inf"); return out; }
    for (precision = 1; precision < 17; precision++) {
        snprintf(digits, sizeof(digits), "%.*e", precision - 1, x);
        if (strtod(digits, NULL) == x) break;
    }
    snprintf(digits, sizeof(digits), "%.*e", precision - 1, x);
    e = strchr(digits, 'e');
    exponent = atoi(e + 1);
    if (exponent < -4 || exponent >= 16) {
        snprintf(out, size, "%s", digits);
        return out;
    }
    decimals = precision - 1 - exponent;
    snprintf(out, size, "%.*f", decimals > 0 ? decimals : 0, x);
    if (strchr(out, '.') == NULL && strlen(out) + 3 <= size) strcat(out, ".0");
    return out;
}

#endif
