/* fuzz_common.h -- shared checks of the fuzz harnesses (tests/fuzz/).
 *
 * Every harness defines LLVMFuzzerTestOneInput.  Built with
 * -fsanitize=fuzzer it is a libFuzzer target; tests/fuzz/replay.c links
 * all of them (renamed with -DLLVMFuzzerTestOneInput=fuzz_entry_NAME) to
 * a plain main that replays the committed corpora and crashers.
 *
 * FUZZ_CHECK(c) aborts with a message when c is false: a broken invariant
 * of the library (a NaN in a result, an error without a message, ...) is
 * a crash for the fuzzer. */
#ifndef FCSIM_FUZZ_COMMON_H
#define FCSIM_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>

#include "fcsim.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#if defined(__GNUC__)
__attribute__((noreturn))
#endif
void fuzz_fail(const char *what, const char *file, int line);

#define FUZZ_CHECK(c) ((c) ? (void)0 : fuzz_fail(#c, __FILE__, __LINE__))

/* A copy of s[0..n) with a NUL; aborts when out of memory. */
char *fuzz_strndup(const char *s, size_t n);

/* Make *fs a memfs of one file, `path` holding data[0..size). */
void fuzz_one_file(fcsim_memfs *fs, fcsim_memfile *f, const char *path,
                   const uint8_t *data, size_t size);

/* Check an error record after a call returned `st` (!= FCSIM_OK): same
 * status, a message, NUL-terminated strings, a sane location. */
void fuzz_check_error(const fcsim_error *e, fcsim_status st);

/* Split data into at most `max` parts at lines that are exactly "%%"
 * (the separator line itself belongs to no part).  Returns the number of
 * parts found (at least 1); missing parts are set to ("", 0). */
size_t fuzz_split(const char *data, size_t size, const char **part,
                  size_t *len, size_t max);

/* Run `cycle` on `vehicle` with a checking step callback (every number
 * finite, times increasing, documented mode/gear relations, each step
 * formatted and read back), then check and format the summary (finite
 * numbers except fuel_l_per_100km and first_infeasible_s, counters,
 * energy balances, all three formats, CSV read back exactly).  A run
 * that fails must fail with FCSIM_EINPUT and a proper error.  With deep
 * == 0 the (slow) formatting checks are skipped; the values are always
 * checked. */
void fuzz_run_checked(const fcsim_vehicle *vehicle, const fcsim_cycle *cycle,
                      int deep);

/* The formatting checks alone (also used by the format target on
 * arbitrary structs). */
void fuzz_check_step_format(const fcsim_step *s);
void fuzz_check_summary_format(const fcsim_summary *s);

/* Value checks of a step / summary produced by a run. */
void fuzz_check_summary_values(const fcsim_summary *s);

#endif
