/* num.h -- strict number parsing and exact number formatting (internal). */
#ifndef FCSIM_NUM_H
#define FCSIM_NUM_H

#include <stddef.h>

typedef enum num_result {
    NUM_OK = 0,
    NUM_EMPTY,    /* nothing but blanks                          */
    NUM_SYNTAX,   /* not a decimal number (letters, two dots...) */
    NUM_NONFINITE /* overflows to infinity, or nan/inf spelled   */
} num_result;

/* Parse s[0..len) as a decimal number: optional sign, digits with an
 * optional '.', optional exponent; the whole text must be consumed and the
 * value finite.  Hex, "inf", "nan" and thousands separators are refused. */
num_result num_parse(const char *s, size_t len, double *out);

/* What to tell the user about a failed parse ("is not a number", ...). */
const char *num_result_text(num_result r);

/* Shortest "%.*g" form of x that reads back to the same double; "null"
 * for NaN/Inf; -0 is written as 0.  snprintf return convention. */
size_t num_shortest(char *buf, size_t size, double x);

/* x with `decimals` digits after the point, rounded like printf("%.*f"),
 * never "-0.000" (negative zero and values that round to zero print
 * unsigned).  Writes no NUL; returns the number of bytes written, which
 * is at most NUM_FIXED_MAX.  buf must have room for NUM_FIXED_MAX bytes.
 * Non-finite x is written as "nan". */
#define NUM_FIXED_MAX 48
size_t num_fixed(char *buf, double x, int decimals);

#endif
