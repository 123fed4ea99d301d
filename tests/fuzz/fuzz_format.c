/* fuzz_format.c -- the output formatters on arbitrary values.
 *
 * The input's bytes are copied over an fcsim_step and an fcsim_summary
 * (zero-filled when short), so every double may be NaN, infinite,
 * subnormal or huge.  The gear is mapped to F/R/N (the formatter writes
 * it as given).  Checked: snprintf semantics (needed length, truncation),
 * the per-step CSV read back within its rounding, the summary's JSON and
 * CSV read back exactly, fcsim_format_double read back exactly. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"

static void check_double(double x)
{
    char buf[64], *end;
    size_t n = fcsim_format_double(NULL, 0, x), m;
    FUZZ_CHECK(n > 0 && n < sizeof buf);
    m = fcsim_format_double(buf, sizeof buf, x);
    FUZZ_CHECK(m == n && strlen(buf) == n);
    if (!isfinite(x)) {
        FUZZ_CHECK(strcmp(buf, "null") == 0);
        return;
    }
    FUZZ_CHECK(strtod(buf, &end) == x && *end == '\0');
    FUZZ_CHECK(buf[0] != '-' || x < 0);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fcsim_step s;
    fcsim_summary sum;
    size_t a = size < sizeof s ? size : sizeof s, b, i;
    memset(&s, 0, sizeof s);
    memset(&sum, 0, sizeof sum);
    memcpy(&s, data, a);
    b = size - a < sizeof sum ? size - a : sizeof sum;
    memcpy(&sum, data + a, b);
    s.gear = "FRN"[(unsigned char)s.gear % 3];
    fuzz_check_step_format(&s);
    fuzz_check_summary_format(&sum);
    for (i = 0; i + sizeof(double) <= size; i += sizeof(double)) {
        double x;
        memcpy(&x, data + i, sizeof x);
        check_double(x);
    }
    return 0;
}
