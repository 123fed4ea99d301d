/* check.h -- a minimal unit-test harness.
 *
 * TEST(name) { ... CHECK(cond); CHECK_REL(got, want, rel); ... }
 * A test passes when it makes at least one check and none fails.  main()
 * in main.c runs every test listed in tests.def (make checks that it lists
 * each TEST once) and ends with "N passed, M failed". */
#ifndef FCSIM_CHECK_H
#define FCSIM_CHECK_H

#include <math.h>
#include <stdio.h>

#include "fcsim.h"

extern int check_failures; /* failures in the running test */
extern int check_count;    /* checks the running test made; 0 fails it */

/* The steps a step callback is handed, in order: unit_keep_step appends
 * to a unit_steps (zeroed first; free(.s) after); it returns 1, which
 * stops the run, when out of memory. */
typedef struct unit_steps {
    fcsim_step *s;
    size_t n, cap;
} unit_steps;

int unit_keep_step(void *user, const fcsim_step *s);

#define TEST(name) void test_##name(void)

#define CHECK(cond)                                                         \
    do {                                                                    \
        check_count++;                                                      \
        if (!(cond)) {                                                      \
            check_failures++;                                               \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__,          \
                    __LINE__, #cond);                                       \
        }                                                                   \
    } while (0)

/* |got - want| <= rel * max(|want|, floor) -- floor guards want == 0. */
#define CHECK_REL_FLOOR(got, want, rel, floor_)                             \
    do {                                                                    \
        check_count++;                                                      \
        double g_ = (got), w_ = (want);                                     \
        double s_ = fabs(w_) > (floor_) ? fabs(w_) : (floor_);              \
        if (!(fabs(g_ - w_) <= (rel) * s_)) {                               \
            check_failures++;                                               \
            fprintf(stderr,                                                 \
                    "%s:%d: %s = %.17g, want %.17g (rel. tol. %g)\n",       \
                    __FILE__, __LINE__, #got, g_, w_, (double)(rel));       \
        }                                                                   \
    } while (0)

#define CHECK_REL(got, want, rel) CHECK_REL_FLOOR(got, want, rel, 1e-300)

#define CHECK_STR(got, want)                                                \
    do {                                                                    \
        check_count++;                                                      \
        const char *g_ = (got), *w_ = (want);                               \
        if (!g_ || strcmp(g_, w_) != 0) {                                   \
            check_failures++;                                               \
            fprintf(stderr, "%s:%d: %s = \"%s\", want \"%s\"\n", __FILE__,  \
                    __LINE__, #got, g_ ? g_ : "(null)", w_);                \
        }                                                                   \
    } while (0)

/* Substring check. */
#define CHECK_HAS(hay, needle)                                              \
    do {                                                                    \
        check_count++;                                                      \
        const char *h_ = (hay), *n_ = (needle);                             \
        if (!h_ || !strstr(h_, n_)) {                                       \
            check_failures++;                                               \
            fprintf(stderr, "%s:%d: \"%s\" does not contain \"%s\"\n",      \
                    __FILE__, __LINE__, h_ ? h_ : "(null)", n_);            \
        }                                                                   \
    } while (0)

#endif
