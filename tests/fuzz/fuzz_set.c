/* fuzz_set.c -- fcsim_vehicle_set with arbitrary assignments on a clone
 * of the reference truck, then runs on short cycles.
 *
 * Input: lines "SECTION.KEY=VALUE" (at most 32 are applied).  A failed
 * assignment must leave every numeric key unchanged (fcsim_vehicle_get
 * before and after); table keys may name the in-memory tables of
 * fuzz_ref.c.  Then the vehicle is checked and run on every reference
 * cycle with the checks of fuzz_run_checked (the formatting checks on one
 * of them, chosen by the input size). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "fuzz_ref.h"

#define MAX_KEYS 128

/* Every numeric key's value (NaN when unset). */
static size_t snapshot(const fcsim_vehicle *v, double *out)
{
    size_t i, n = 0;
    for (i = 0; i < fcsim_param_count() && n < MAX_KEYS; i++) {
        const fcsim_param_info *p = fcsim_param(i);
        char name[160];
        fcsim_error err;
        if (p->kind == FCSIM_PARAM_TABLE)
            continue;
        snprintf(name, sizeof name, "%s.%s", p->section, p->key);
        FUZZ_CHECK(fcsim_vehicle_get(v, name, &out[n], &err) == FCSIM_OK);
        n++;
    }
    return n;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *p = (const char *)data, *end = p + size;
    fcsim_vehicle *v = fcsim_vehicle_clone(fuzz_ref_vehicle());
    fcsim_error err;
    int lines = 0, i;
    FUZZ_CHECK(v != NULL);
    while (p < end && lines < 32) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t len = nl ? (size_t)(nl - p) : (size_t)(end - p);
        char *line = fuzz_strndup(p, len);
        double before[MAX_KEYS], after[MAX_KEYS];
        size_t nb = snapshot(v, before), na;
        fcsim_status st;
        memset(&err, 0, sizeof err);
        st = fcsim_vehicle_set(v, line, "fuzz", &err);
        if (st != FCSIM_OK) {
            size_t k;
            FUZZ_CHECK(st == FCSIM_EINPUT || st == FCSIM_EIO ||
                       st == FCSIM_ENOMEM);
            fuzz_check_error(&err, st);
            na = snapshot(v, after);
            FUZZ_CHECK(na == nb);
            for (k = 0; k < na; k++)
                FUZZ_CHECK(memcmp(&before[k], &after[k], sizeof after[k]) ==
                               0 ||
                           (isnan(before[k]) && isnan(after[k])));
        }
        free(line);
        lines++;
        p += len + (nl != NULL);
    }
    memset(&err, 0, sizeof err);
    {
        fcsim_status st = fcsim_vehicle_check(v, &err);
        if (st != FCSIM_OK)
            fuzz_check_error(&err, st);
    }
    for (i = 0; i < FUZZ_REF_CYCLES; i++)
        fuzz_run_checked(v, fuzz_ref_cycle(i), i == (int)(size % FUZZ_REF_CYCLES));
    fcsim_vehicle_free(v);
    return 0;
}
