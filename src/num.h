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

/* num_fixed through snprintf: the reference, and the slow path. */
size_t num_fixed_printf(char *buf, double x, int decimals);

/* num_fixed's fast path, inline so that a call with constant `decimals`
 * is specialised by the compiler (the per-step CSV's hot loop).  Exact:
 * when |x|*10^d < 8e12 the product's error is below 2^-10, so the
 * rounding of x*10^d is certain unless its fraction is within 2^-9 of a
 * half; those cases, d > 9 and non-finite x go to num_fixed_printf. */
static inline size_t num_fixed_inline(char *buf, double x, int d)
{
    static const double p10d[10] = {1e0, 1e1, 1e2, 1e3, 1e4,
                                    1e5, 1e6, 1e7, 1e8, 1e9};
    static const unsigned long long p10[10] = {
        1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000,
        1000000000};
    static const char pairs[] =
        "00010203040506070809101112131415161718192021222324"
        "25262728293031323334353637383940414243444546474849"
        "50515253545556575859606162636465666768697071727374"
        "75767778798081828384858687888990919293949596979899";
    double a = x < 0 ? -x : x, scaled, frac;
    unsigned long long r, ip, t;
    unsigned fp;
    size_t len;
    char *p;
    int k, neg;
    if (d < 0 || d > 9 || !(a < 8e12 / p10d[d])) /* also catches NaN */
        return num_fixed_printf(buf, x, d);
    scaled = a * p10d[d];
    r = (unsigned long long)scaled; /* floor: scaled >= 0 */
    frac = scaled - (double)r;
    if (frac > 0.5 - 1.0 / 512 && frac < 0.5 + 1.0 / 512)
        return num_fixed_printf(buf, x, d);
    r += frac > 0.5;
    neg = x < 0 && r > 0;
    ip = r / p10[d];
    fp = (unsigned)(r - ip * p10[d]);
    for (len = 1, t = ip; t >= 10; t /= 10) /* digits of the integer part */
        len++;
    len += (size_t)neg + (d > 0 ? (size_t)d + 1 : 0);
    p = buf + len; /* written backwards from the end */
    for (k = d; k >= 2; k -= 2) {
        unsigned q = fp % 100;
        fp /= 100;
        p -= 2;
        p[0] = pairs[2 * q];
        p[1] = pairs[2 * q + 1];
    }
    if (k == 1)
        *--p = (char)('0' + fp);
    if (d > 0)
        *--p = '.';
    while (ip >= 10) {
        unsigned q = (unsigned)(ip % 100);
        if (ip < 100) {
            p -= 2;
            p[0] = pairs[2 * q];
            p[1] = pairs[2 * q + 1];
            ip = 0;
            break;
        }
        ip /= 100;
        p -= 2;
        p[0] = pairs[2 * q];
        p[1] = pairs[2 * q + 1];
    }
    if (p > buf + neg)
        *--p = (char)('0' + ip);
    if (neg)
        *--p = '-';
    return len;
}

#endif
