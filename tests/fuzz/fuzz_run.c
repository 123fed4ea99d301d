/* fuzz_run.c -- a whole run from in-memory files.
 *
 * Input: five parts separated by lines that are exactly "%%":
 *   vehicle.ini %% converter.csv %% full_load.csv %% fuel_map.csv %% cycle
 * The first four become a memfs (the ini names the tables by those names),
 * the vehicle is loaded with fcsim_vehicle_load_memfs, the cycle with
 * fcsim_cycle_load_buffer, and fcsim_run walks it with a step callback
 * that checks and formats every step; the summary is checked and
 * formatted in all three formats (fuzz_common.c says what is checked). */
#include <string.h>

#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char *const names[4] = {"vehicle.ini", "converter.csv",
                                         "full_load.csv", "fuel_map.csv"};
    const char *part[5];
    size_t len[5], i;
    fcsim_memfile files[4];
    fcsim_memfs fs;
    fcsim_vehicle *v = NULL, *clone;
    fcsim_cycle *c = NULL;
    fcsim_error err;
    fcsim_status st;
    fuzz_split((const char *)data, size, part, len, 5);
    for (i = 0; i < 4; i++) {
        files[i].path = names[i];
        files[i].data = part[i];
        files[i].len = len[i];
    }
    fs.files = files;
    fs.count = 4;
    memset(&err, 0, sizeof err);
    st = fcsim_vehicle_load_memfs("vehicle.ini", &fs, &v, &err);
    if (st != FCSIM_OK) {
        FUZZ_CHECK(st == FCSIM_EINPUT || st == FCSIM_EIO ||
                   st == FCSIM_ENOMEM);
        fuzz_check_error(&err, st);
        FUZZ_CHECK(v == NULL);
        return 0;
    }
    for (i = 0; fcsim_vehicle_file(v, i); i++)
        FUZZ_CHECK(i < 64);
    memset(&err, 0, sizeof err);
    st = fcsim_cycle_load_buffer(part[4], len[4], "cycle.csv", &c, &err);
    if (st != FCSIM_OK) {
        fuzz_check_error(&err, st);
        fcsim_vehicle_free(v);
        return 0;
    }
    memset(&err, 0, sizeof err);
    st = fcsim_vehicle_check(v, &err);
    if (st != FCSIM_OK)
        fuzz_check_error(&err, st);
    fuzz_run_checked(v, c, 1);
    clone = fcsim_vehicle_clone(v);
    FUZZ_CHECK(clone != NULL);
    fcsim_vehicle_free(v);
    if (st == FCSIM_OK && size % 4 == 0) /* sometimes: run the clone too */
        fuzz_run_checked(clone, c, 0);
    fcsim_vehicle_free(clone);
    fcsim_cycle_free(c);
    return 0;
}
