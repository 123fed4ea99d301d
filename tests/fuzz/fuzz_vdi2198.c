/* fuzz_vdi2198.c -- the VDI 2198 cycle generator with arbitrary options.
 *
 * Input: lines "OPTION=VALUE" (command-line names, e.g. "track-m=30"; at
 * most 32).  fcsim_vdi2198_set must accept or refuse each with a proper
 * error; the written cycle (capped at 64 KiB: larger ones are stopped via
 * the emit callback) must load back with fcsim_cycle_load_buffer, and a
 * cycle of at most 2000 rows is run on the reference truck with the
 * checks of fuzz_run_checked. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "fuzz_ref.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *p = (const char *)data, *end = p + size;
    fcsim_vdi2198 *gen;
    fcsim_error err;
    fcsim_status st;
    fuzz_text out;
    int lines = 0;
    (void)fuzz_ref_vehicle();
    FUZZ_CHECK(fcsim_vdi2198_new(&gen) == FCSIM_OK);
    while (p < end && lines < 32) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t len = nl ? (size_t)(nl - p) : (size_t)(end - p);
        char *line = fuzz_strndup(p, len);
        char *eq = strchr(line, '=');
        if (eq) {
            *eq = '\0';
            memset(&err, 0, sizeof err);
            st = fcsim_vdi2198_set(gen, line, eq + 1, &err);
            if (st != FCSIM_OK) {
                FUZZ_CHECK(st == FCSIM_EINPUT);
                fuzz_check_error(&err, st);
            }
        }
        free(line);
        lines++;
        p += len + (nl != NULL);
    }
    memset(&out, 0, sizeof out);
    out.cap = 64u << 10;
    memset(&err, 0, sizeof err);
    st = fcsim_vdi2198_write(gen, fuzz_text_emit, &out, &err);
    fcsim_vdi2198_free(gen);
    if (st == FCSIM_OK) {
        fcsim_cycle *c = NULL;
        memset(&err, 0, sizeof err);
        st = fcsim_cycle_load_buffer(out.buf, out.len, "vdi2198.csv", &c,
                                     &err);
        if (st != FCSIM_OK)
            fprintf(stderr, "generated cycle does not load: %s\n", err.text);
        FUZZ_CHECK(st == FCSIM_OK);
        if (fcsim_cycle_rows(c) <= 2000)
            fuzz_run_checked(fuzz_ref_vehicle(), c, 0);
        fcsim_cycle_free(c);
    } else {
        FUZZ_CHECK(st == FCSIM_EINPUT || st == FCSIM_ESTOPPED);
        fuzz_check_error(&err, st);
    }
    free(out.buf);
    return 0;
}
