/* num.h -- strict number parsing and exact number formatting (internal). */
#ifndef FCSIM_NUM_H
#define FCSIM_NUM_H

#include <stddef.h>
#include <string.h>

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

/* Exact powers of ten, 10^0 .. 10^22 (the largest exactly representable). */
extern const double num_pow10_exact[23];

/* Parse the decimal number at s[0..) that ends before `end` or at the
 * first character that cannot continue it; *stop is where it ended.
 * Returns 1 with *out when it is a short decimal that the fast path reads
 * exactly (the same double as num_parse), 0 otherwise (not a number, or
 * one that needs num_parse's slow path).  Clinger's fast path: when the
 * digits fit in 2^53 and there are at most 22 decimals, m / 10^k is one
 * correctly rounded operation on exact operands -- the same double as
 * strtod.  Inline: the cycle reader calls it for every value.  (Reading
 * eight digits at a time was tried: the cycle's runs of 1 to 7 digits
 * made it slower than this loop.) */
static inline int num_scan_fast(const char *s, const char *end, double *out,
                                const char **stop)
{
    const unsigned char *p = (const unsigned char *)s, *first;
    const unsigned char *e = (const unsigned char *)end;
    unsigned long long m = 0;
    unsigned dig;
    long nint, nfrac = 0;
    int neg = 0;
    if (p < e && (*p == '+' || *p == '-'))
        neg = *p++ == '-';
    for (first = p; p < e && (dig = (unsigned)*p - '0') <= 9; p++)
        m = m * 10 + dig;
    nint = p - first;
    if (p < e && *p == '.') {
        for (first = ++p; p < e && (dig = (unsigned)*p - '0') <= 9; p++)
            m = m * 10 + dig;
        nfrac = p - first;
    }
    *stop = (const char *)p;
    /* no digits, long digit strings, exponents: the general path */
    if (nint + nfrac == 0 || nint + nfrac > 19 || m > (1ULL << 53) ||
        nfrac > 22 || (p < e && (*p | 0x20) == 'e'))
        return 0;
    *out = (double)m / num_pow10_exact[nfrac];
    if (neg)
        *out = -*out;
    return 1;
}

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
    unsigned long long r, ip;
    unsigned fp;
    size_t len;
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
    {   /* written backwards into a scratch buffer, then copied whole */
        char tmp[32], *q = tmp + 32;
        for (k = d; k >= 2; k -= 2) {
            unsigned v = fp % 100;
            fp /= 100;
            q -= 2;
            q[0] = pairs[2 * v];
            q[1] = pairs[2 * v + 1];
        }
        if (k == 1)
            *--q = (char)('0' + fp);
        if (d > 0)
            *--q = '.';
        while (ip >= 100) {
            unsigned v = (unsigned)(ip % 100);
            ip /= 100;
            q -= 2;
            q[0] = pairs[2 * v];
            q[1] = pairs[2 * v + 1];
        }
        if (ip >= 10) {
            q -= 2;
            q[0] = pairs[2 * ip];
            q[1] = pairs[2 * ip + 1];
        } else {
            *--q = (char)('0' + ip);
        }
        if (neg)
            *--q = '-';
        len = (size_t)(tmp + 32 - q);
        memcpy(buf, q, len);
    }
    return len;
}

#endif
