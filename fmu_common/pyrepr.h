/*
 * repr() of a Python float, in C: the shortest decimal that reads back as the same
 * double, fixed notation for decimal exponents -4 to 15 (with ".0" for an integer),
 * otherwise "1e-05" / "1.5e+16"; "nan", "inf", "-inf". So that the C FMUs word their
 * errors exactly as the Python cores do ("parameter tau_f = -0.2 must be > 0"), with the
 * two messages of fmu_common/validate.py below.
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

/* validate.finite / positive / nonnegative: "parameter m_u = -1.0 must be > 0" in why;
 * returns 1 (failed) */
static int parameter_message(char *why, size_t size, const char *name, double value,
                             const char *what)
{
    char text[40];
    snprintf(why, size, "parameter %s = %s %s", name, py_repr(value, text, sizeof(text)), what);
    return 1;
}

/* validate.check_inputs: "input x = nan at t = 0.01 s is not finite" in why; returns 1 */
static int input_message(char *why, size_t size, const char *name, double value, double t)
{
    char text[40];
    snprintf(why, size, "input %s = %s at t = %.6g s is not finite", name,
             py_repr(value, text, sizeof(text)), t);
    return 1;
}

#endif
