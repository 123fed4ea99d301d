/* simtest.h -- switches of the interval loop for the unit tests only
 * (internal; not in libfcsim.a's exported symbols).  0 in use: the
 * tests set them around a run, on one thread, to compare the loop's
 * shortcuts with the computations they replace. */
#ifndef FCSIM_SIMTEST_H
#define FCSIM_SIMTEST_H

enum {
    SIMTEST_BRACKETED = 1, /* the engine-speed solve by the bracketed
                              search alone (no cells; from the bare
                              bracket, not the previous version's
                              closed-form first guess) */
    SIMTEST_NO_REPEAT = 2  /* no standing interval takes the last one's
                              engine side (step_standing_repeat) or
                              books its audit (step_standing_quick) */
};

extern int simtest_flags;

#endif
