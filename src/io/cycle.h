/* cycle.h -- drive-cycle reader: streaming rows or a whole cycle
 * (internal). */
#ifndef FCSIM_CYCLE_H
#define FCSIM_CYCLE_H

#include "io/csv.h"

/* One validated cycle row. */
typedef struct cycle_row {
    double t;       /* s */
    double v;       /* m/s, >= 0 */
    double cos_a;   /* of the grade angle */
    double sin_a;
    double lift;    /* fork speed, m/s, + up */
    double steer;   /* 0..1 */
    double hyd_kw;  /* measured hydraulic power; NaN without the column */
    double meas[5]; /* measured channels, CC_MEAS_* order; NaN if absent */
    long line;      /* source line */
    int lift_col;   /* source column of lift_mps (0 without it) */
    char gear;      /* 'F', 'R', 'N', or 0 = default (F moving, N still) */
} cycle_row;

/* The cycle's columns, defined once: CYCLE_COL(id, name, unit, required,
 * lo, hi, hint, help).  [lo, hi] is the valid range of a numeric column
 * (the gear's is unused), hint ends the out-of-range message, help is the
 * one-line description printed by `fcsim --help` (fcsim_cycle_column). */
#define CYCLE_COLUMNS(X)                                                    \
    X(CC_TIME, "time_s", "s", 1, -1e10, 1e10, " s",                         \
      "end of the interval; strictly increasing, rows >= 1 us apart")       \
    X(CC_SPEED, "speed_kmh", "km/h", 1, 0, 1000,                            \
      "; speeds are magnitudes (use gear R for reverse)",                   \
      "vehicle speed, a magnitude (gear R for reverse)")                    \
    X(CC_GRADE, "grade_pct", "%", 0, -100, 100,                             \
      " (percent, uphill positive)", "road grade, uphill positive (0)")     \
    X(CC_GEAR, "gear", "F/R/N", 0, 0, 0, "",                                \
      "forward, reverse, neutral (F while moving, N at standstill)")        \
    X(CC_HYD, "hyd_kw", "kW", 0, 0, 1e5, " (kW at the pump outlet)",        \
      "measured pump-outlet power; replaces the hydraulic model")          \
    X(CC_LIFT, "lift_mps", "m/s", 0, -10, 10, " (m/s, + up)",               \
      "fork speed, + up (0)")                                               \
    X(CC_STEER, "steer", "0..1", 0, 0, 1, " (fraction of steer_kw)",        \
      "steering demand, a fraction of [auxiliaries] steer_kw (0)")          \
    X(CC_MEAS_RPM, "meas_engine_rpm", "rpm", 0, 0, 1e5, " (rpm)",            \
      "measured engine speed; passed through, never drives the model")     \
    X(CC_MEAS_FUEL_GH, "meas_fuel_g_per_h", "g/h", 0, 0, 1e7, " (g/h)",      \
      "measured fuel rate; passed through (or meas_fuel_l_per_h)")         \
    X(CC_MEAS_FUEL_LH, "meas_fuel_l_per_h", "L/h", 0, 0, 1e4, " (L/h)",      \
      "measured fuel rate by volume; passed through")                      \
    X(CC_MEAS_PUMP, "meas_pump_bar", "bar", 0, 0, 2000, " (bar)",            \
      "measured pump pressure; passed through")                            \
    X(CC_MEAS_SPEED, "meas_speed_kmh", "km/h", 0, 0, 1000, " (km/h)",        \
      "measured vehicle speed; passed through")

/* The measured columns are CC_MEAS_FIRST .. CC_N - 1, in this order. */
#define CC_MEAS_FIRST CC_MEAS_RPM
#define CC_MEAS_N 5

#define CYCLE_COL_ID(id, name, unit, req, lo, hi, hint, help) id,
enum { CYCLE_COLUMNS(CYCLE_COL_ID) CC_N };
#undef CYCLE_COL_ID
_Static_assert(CC_N - CC_MEAS_FIRST == CC_MEAS_N,
               "the measured columns end the cycle's column list");

typedef struct cycle_reader {
    csv_reader csv;
    int col[CC_N];  /* field index of each column, -1 = absent */
    signed char fieldcol[FCSIM_MAX_FIELDS]; /* column of each field, -1 */
    double absent[CC_N]; /* a row's values before its fields are read: 0,
                            NaN for an absent hyd_kw or meas_* column */
    size_t width;
    int have_prev;
    double prev_t;
    long prev_line;
    double grade;   /* last grade and its cos/sin (cache) */
    double cos_a, sin_a;
    long in_place;  /* rows read in place (lineio_peek), for the tests */
} cycle_reader;

/* Open and read the header.  FCSIM_OK or an error status. */
fcsim_status cycle_reader_open(cycle_reader *r, const char *path,
                               fcsim_error *err);
fcsim_status cycle_reader_open_buffer(cycle_reader *r, const char *data,
                                      size_t len, const char *name,
                                      fcsim_error *err);
/* Next row: 1, 0 at end, -1 on error (err filled). */
int cycle_reader_next(cycle_reader *r, cycle_row *row, fcsim_error *err);
void cycle_reader_close(cycle_reader *r);

/* Bytes in the reader's source, or -1 when not known in advance (a pipe
 * or a terminal: its rows arrive as they are written). */
long long cycle_reader_size(const cycle_reader *r);

struct fcsim_cycle {
    cycle_row *rows;
    size_t n;
    int has_hyd;
    unsigned meas_mask; /* bit i: column CC_MEAS_FIRST + i is present */
    char *name;
};

#endif
