/*
 * fcsim.h -- backward-facing drive-cycle fuel-consumption simulator.
 *
 * This header is the manual of the library.  Everything a caller can use
 * is declared here; everything else is internal.
 *
 * Building against it: libfcsim.a is a static library that needs the
 * math library and POSIX threads, so link with
 *     cc -std=c11 prog.c -I$PREFIX/include $PREFIX/lib/libfcsim.a -lm -lpthread
 * or use pkg-config:  cc prog.c $(pkg-config --cflags --libs fcsim)
 * The archive defines no global name other than the fcsim_ functions
 * below, so the caller's own names never clash with the library's.
 * examples/embed.c is a complete program.
 *
 * Model in one paragraph: a drive cycle (time, speed, optional grade, gear,
 * fork lift speed, steering, measured hydraulic power) is walked interval
 * by interval, backwards from the wheels: road load -> driveline -> torque
 * converter (closed-form solution per table segment) -> engine speed and
 * torque (plus work hydraulics, auxiliaries and engine inertia) -> fuel
 * from a bilinear engine map.  docs/model.md gives every equation.
 *
 * Conventions
 *  - Every function that can fail returns an fcsim_status.  FCSIM_OK is 0.
 *  - Functions that take an `fcsim_error *err` fill it on failure (err may
 *    be NULL if the caller does not want the details).  The error carries
 *    the file name (or the text at fault), line, column and a message that
 *    says what is wrong and how to fix it, and the same as one line in
 *    err->text:
 *        PATH:LINE:COL: message     (or PATH:LINE: / PATH: when unknown)
 *    Messages never name a command-line option: a program that took the
 *    value from an option adds the option's name when it prints.  Input
 *    echoed in message and text (a column name, a key, a value, a path)
 *    has every control character and every byte that is not well-formed
 *    UTF-8 written as \xNN, so that printing them cannot drive a
 *    terminal; err->path keeps the bytes as given.
 *  - FCSIM_EINPUT is bad user input (a file, a value, a spec); FCSIM_EARG
 *    only a programming error (NULL, an impossible argument), so that a
 *    caller can choose its reaction from the status alone.
 *  - Handles are opaque.  Whoever receives a handle through an `out`
 *    argument owns it and frees it with the matching _free function.
 *    _free functions accept NULL.
 *  - On failure no handle is returned (*out is set to NULL) and nothing
 *    leaks.
 *  - The library never prints, never exits and never aborts.  It allocates
 *    with malloc/free only.  It never writes files: output is formatted
 *    into caller-supplied buffers.
 *  - Threads.  The library has no global mutable state: calls on
 *    different objects may run on different threads at the same time.
 *    For one object, functions taking a `const` handle only read it, so
 *    any number of threads may call them on it at once (fcsim_run and
 *    fcsim_run_file on one vehicle and one cycle, fcsim_vehicle_clone,
 *    fcsim_vehicle_get, fcsim_sweep_vehicle, fcsim_engine_map_new, ...).
 *    A function taking a non-const handle (fcsim_vehicle_set,
 *    fcsim_sweep_vary, fcsim_vdi2198_set, fcsim_plot_step, the _free
 *    functions) needs that object to itself: no other thread may use it
 *    during the call.  Clones and sweep variants share their loaded tables
 *    and names with the vehicle they came from through atomic reference
 *    counts, and shared parts are never written (fcsim_vehicle_set on a
 *    clone replaces its own references), so a vehicle and its clones are
 *    separate objects under these rules: each may be modified or freed on
 *    its own thread while the others run.  The strings a handle returns
 *    (fcsim_vehicle_file, fcsim_sweep_value, ...) stay valid until that
 *    handle is modified or freed (fcsim_sweep_value's text of a range
 *    value: see there).  fcsim_run_batch runs its vehicles on
 *    its own threads; they must not be modified or freed until it
 *    returns.  Callbacks run on the thread that called the function.  An
 *    fcsim_error is written by the call it is given to: one per thread.
 *  - Numbers: SI-like units named in every key (kg, m, rpm, Nm, kW, g/h).
 *
 * Edge policy of all tables (converter, full-load curve, fuel map): linear
 * (1-D) or bilinear (2-D) interpolation inside, clamped to the edge value
 * outside.  Tables are validated when they are loaded (strictly increasing
 * axes, full rectilinear grid, finite values), so evaluation cannot fail.
 */
#ifndef FCSIM_H
#define FCSIM_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FCSIM_VERSION "1.0.0"

/* The version the library was built as (its FCSIM_VERSION), for a program
 * to compare with the header it was compiled with.  Never NULL; a static
 * string. */
const char *fcsim_version(void);

/* ------------------------------------------------------------------ */
/* Status codes and errors                                             */
/* ------------------------------------------------------------------ */

typedef enum fcsim_status {
    FCSIM_OK = 0,
    FCSIM_EINPUT = 1,   /* bad user input: an input file, a value, a spec
                         * or a key the caller passed on from its user  */
    FCSIM_EIO = 2,      /* a file could not be opened or read            */
    FCSIM_ENOMEM = 3,   /* out of memory                                  */
    FCSIM_EARG = 4,     /* programming error: NULL or invalid argument
                         * (never caused by the content of user input)  */
    FCSIM_ESTOPPED = 5  /* a step or progress callback returned non-zero */
} fcsim_status;

#define FCSIM_PATH_MAX 1024
#define FCSIM_MESSAGE_MAX 640
#define FCSIM_TEXT_MAX (FCSIM_PATH_MAX + FCSIM_MESSAGE_MAX + 48)

typedef struct fcsim_error {
    fcsim_status status;
    char path[FCSIM_PATH_MAX];       /* file, or the text at fault (e.g.
                                        "vehicle.mass_kg=abc"); may be "" */
    long line;                       /* 1-based line, 0 = not applicable   */
    long col;                        /* 1-based column, 0 = not applicable */
    char message[FCSIM_MESSAGE_MAX]; /* what is wrong and how to fix it    */
    char text[FCSIM_TEXT_MAX];       /* "path:line:col: message"           */
} fcsim_error;

/* Name of a status code, e.g. "input error".  Never NULL. */
const char *fcsim_status_name(fcsim_status status);

/* Parse `text` as every number of the input files is read: decimal
 * digits with an optional sign, point and exponent (1e-3), blanks around
 * it ignored; no hex, no "inf"/"nan", no units or separators, at most 400
 * characters, finite.  For a program that takes numbers from its user
 * (command-line options) by the same rule.  FCSIM_OK and *value;
 * FCSIM_EINPUT (err->message says why, err->path is ""); FCSIM_EARG for
 * NULL text or value. */
fcsim_status fcsim_parse_number(const char *text, double *value,
                                fcsim_error *err);

/* ------------------------------------------------------------------ */
/* Limits (enforced by the readers; beyond them: FCSIM_EINPUT)         */
/* ------------------------------------------------------------------ */

#define FCSIM_MAX_LINE 65536   /* bytes per line, excluding the newline  */
#define FCSIM_MAX_FIELDS 256   /* fields per CSV record                  */
#define FCSIM_MAX_TABLE_ROWS 100000 /* rows of a converter/engine table */
#define FCSIM_MAX_INCLUDE_DEPTH 8   /* nested vehicle.ini includes       */

/* ------------------------------------------------------------------ */
/* In-memory files (tests, fuzzing, embedding)                          */
/* ------------------------------------------------------------------ */

/* A set of named byte buffers that replaces the file system.  Paths are
 * resolved exactly as for real files (relative to the ini's folder) and
 * then looked up by exact string comparison.  The caller owns the
 * buffers; they must outlive every call that uses the set.  files may be
 * NULL only with count 0, a data only with len 0 (a function given
 * such a set returns FCSIM_EARG); a NULL path never matches. */
typedef struct fcsim_memfile {
    const char *path;
    const char *data;
    size_t len;
} fcsim_memfile;

typedef struct fcsim_memfs {
    const fcsim_memfile *files;
    size_t count;
} fcsim_memfs;

/* ------------------------------------------------------------------ */
/* Vehicle                                                              */
/* ------------------------------------------------------------------ */

typedef struct fcsim_vehicle fcsim_vehicle;

/* Load a vehicle.ini and the tables it names (paths relative to the ini's
 * folder).  Tables are opened once the whole file and its includes have
 * been read, each at its final value only: a table an included file
 * names and the including file replaces is never opened.
 * Keys are checked one by one as they are read (type, range,
 * unknown names get the nearest valid name as a hint); relations between
 * keys (idle < rated <= max speed, ...) are checked when a run starts, so
 * that fcsim_vehicle_set can change several keys first.
 * Returns FCSIM_OK, FCSIM_EINPUT (bad content, including a table or
 * include that cannot be read: the error names the line that gives its
 * path), FCSIM_EIO (ini_path itself cannot be read), FCSIM_ENOMEM,
 * FCSIM_EARG (NULL path or out).
 * On success *out owns a vehicle to be freed with fcsim_vehicle_free. */
fcsim_status fcsim_vehicle_load(const char *ini_path, fcsim_vehicle **out,
                                fcsim_error *err);

/* The same, reading every file from `fs` instead of the file system;
 * FCSIM_EARG also for fs NULL or not a valid set (fcsim_memfs). */
fcsim_status fcsim_vehicle_load_memfs(const char *ini_path,
                                      const fcsim_memfs *fs,
                                      fcsim_vehicle **out, fcsim_error *err);

/* Apply one override "SECTION.KEY=VALUE", validated exactly like the same
 * line in the file.  Table keys take a path, resolved relative to the
 * current directory (as a shell argument is) or looked up in the memfs
 * the vehicle was loaded from.  Errors name "ORIGIN ASSIGNMENT" as their
 * path (e.g. origin "--set"), or the assignment alone when origin is NULL
 * or "".  On failure the vehicle is unchanged.  Returns FCSIM_OK,
 * FCSIM_EINPUT (bad name or value, or a table with bad content: err at
 * the table's PATH:LINE:COL), FCSIM_EIO (a table that cannot be opened
 * or read), FCSIM_ENOMEM, FCSIM_EARG. */
fcsim_status fcsim_vehicle_set(fcsim_vehicle *vehicle, const char *assignment,
                               const char *origin, fcsim_error *err);

/* Load as fcsim_vehicle_load (from `fs`, or the file system when fs is
 * NULL), then apply sets[0..nsets) in order as fcsim_vehicle_set would,
 * with `origin` naming them in errors; the tables are opened after the
 * last override, at their final paths only, so a table the file names and
 * an override replaces is never opened.  Returns what fcsim_vehicle_load
 * and fcsim_vehicle_set return (FCSIM_EARG also for a NULL sets[i], or
 * sets NULL with nsets > 0).  On success *out owns the vehicle. */
fcsim_status fcsim_vehicle_load_with(const char *ini_path,
                                     const fcsim_memfs *fs,
                                     const char *const *sets, size_t nsets,
                                     const char *origin, fcsim_vehicle **out,
                                     fcsim_error *err);

/* Check the relations between keys (what a run would check first) and
 * the first law on the fuel map (docs/model.md v2.5): at every speed of
 * the run's g/h map (a bsfc map converted), a pair of adjacent torque
 * nodes 0 <= T1 < T2 whose marginal brake efficiency
 * (T2 - T1) w / ((F2 - F1) LHV / 3600) exceeds 1 is an input error
 * naming the largest such cell at the CSV line of its T2 node:
 *   PATH:LINE: fuel map: at N rpm, T1 -> T2 Nm the marginal brake
 *   efficiency is X > 1 (...): the map is physically impossible; ...
 * Lesser findings are warnings, which fcsim_vehicle_report returns.
 * Returns FCSIM_OK, FCSIM_EINPUT, FCSIM_ENOMEM or FCSIM_EARG (NULL
 * vehicle). */
fcsim_status fcsim_vehicle_check(const fcsim_vehicle *vehicle,
                                 fcsim_error *err);

/* Read a numeric key "SECTION.KEY" into *value (NaN if an optional key is
 * unset).  Returns FCSIM_OK, FCSIM_EINPUT if there is no such numeric
 * key (err says which names are valid), or FCSIM_EARG (vehicle, name or
 * value NULL). */
fcsim_status fcsim_vehicle_get(const fcsim_vehicle *vehicle, const char *name,
                               double *value, fcsim_error *err);

/* A new vehicle with the same values, origins and tables: the key values
 * are copied, the loaded tables and file names are shared (read-only,
 * reference-counted: see Threads), so it is cheap and a later
 * fcsim_vehicle_set on either changes only that one.  NULL when out of
 * memory or for a NULL vehicle.  The copy is freed with
 * fcsim_vehicle_free. */
fcsim_vehicle *fcsim_vehicle_clone(const fcsim_vehicle *vehicle);

/* Files the vehicle was built from (ini files and tables), for callers
 * that must not overwrite their inputs.  Returns the i-th path, or NULL
 * past the end.  The strings belong to the vehicle. */
const char *fcsim_vehicle_file(const fcsim_vehicle *vehicle, size_t i);

void fcsim_vehicle_free(fcsim_vehicle *vehicle);

/* The schema of vehicle.ini, generated from the same table that defines
 * the keys, defaults and validation. */
typedef enum fcsim_param_kind {
    FCSIM_PARAM_REQUIRED = 0, /* number that must be given                 */
    FCSIM_PARAM_DEFAULT = 1,  /* number with a default value               */
    FCSIM_PARAM_OPTIONAL = 2, /* number that may stay unset (see help)     */
    FCSIM_PARAM_TABLE = 3     /* path of a CSV table                       */
} fcsim_param_kind;

typedef struct fcsim_param_info {
    const char *section;
    const char *key;
    fcsim_param_kind kind;
    double default_value; /* FCSIM_PARAM_DEFAULT only */
    double lo, hi;        /* valid range of numbers                         */
    int lo_open, hi_open; /* non-zero: the bound itself is not allowed      */
    const char *unit;
    const char *help;
} fcsim_param_info;

size_t fcsim_param_count(void);
/* The i-th key (schema order), or NULL past the end. */
const fcsim_param_info *fcsim_param(size_t i);
/* The key named "SECTION.KEY", or NULL. */
const fcsim_param_info *fcsim_param_find(const char *name);

/* ------------------------------------------------------------------ */
/* Cycle                                                                */
/* ------------------------------------------------------------------ */

typedef struct fcsim_cycle fcsim_cycle;

/* Load a whole cycle CSV into memory (for repeated runs).  A single run
 * can stream instead: fcsim_run_file.  Returns FCSIM_OK, FCSIM_EINPUT,
 * FCSIM_EIO, FCSIM_ENOMEM, FCSIM_EARG.  *out is freed with
 * fcsim_cycle_free.  The path "-" reads standard input (here, in
 * fcsim_run_file and in fcsim_steps_read; messages then name "-"). */
fcsim_status fcsim_cycle_load(const char *path, fcsim_cycle **out,
                              fcsim_error *err);

/* The same from a buffer of len bytes (data may be NULL only with len
 * 0: an empty cycle, an input error); `name` is the path in error
 * messages (NULL: they name "cycle").  FCSIM_EARG for a NULL out, or
 * data NULL with len > 0. */
fcsim_status fcsim_cycle_load_buffer(const char *data, size_t len,
                                     const char *name, fcsim_cycle **out,
                                     fcsim_error *err);

/* Number of rows (intervals + 1). */
size_t fcsim_cycle_rows(const fcsim_cycle *cycle);

/* The columns of a cycle CSV, in their canonical order, for help texts
 * and tools: the i-th column, or NULL past the end (static data, never
 * freed).  Column names are matched case-insensitively; a column whose
 * name starts with '_' is a comment. */
typedef struct fcsim_column_info {
    const char *name;     /* header name, e.g. "speed_kmh"                */
    const char *unit;     /* e.g. "km/h"; "F/R/N" for the gear            */
    int required;         /* non-zero: every cycle needs it               */
    double lo, hi;        /* valid range of a numeric column (gear: 0, 0) */
    const char *help;     /* one line; "(x)": the value when absent       */
} fcsim_column_info;

const fcsim_column_info *fcsim_cycle_column(size_t i);

/* The columns of the per-step CSV (fcsim_format_step's output), in
 * order: the i-th, or NULL past the end.  `required` says which ones
 * fcsim_steps_read needs; lo, hi are 0 and help is "". */
const fcsim_column_info *fcsim_step_column(size_t i);

void fcsim_cycle_free(fcsim_cycle *cycle);

/* ------------------------------------------------------------------ */
/* Results                                                              */
/* ------------------------------------------------------------------ */

/* Flags of an interval (bit set): each marks an infeasible interval,
 * counted in the summary. */
#define FCSIM_FLAG_OVERLOAD 1u  /* engine torque above the full-load curve */
#define FCSIM_FLAG_OVERSPEED 2u /* engine speed above max_rpm             */
#define FCSIM_FLAG_NEUTRAL 4u   /* traction demanded with gear N          */
#define FCSIM_FLAG_LIFT 8u      /* the pump cannot deliver the lift flow
                                 * at the engine speed (max_rpm, or the
                                 * engine's run-up at full load)        */
#define FCSIM_FLAG_RELIEF 16u   /* the lift needs more pressure than the
                                 * relief valve allows                  */
#define FCSIM_FLAG_MAP_EXTRAPOLATED 32u /* the fuel map was read outside its
                                 * speed or torque range (clamped); a
                                 * notice, not an infeasible interval    */
#define FCSIM_FLAG_PLUGGING 64u /* direction reversal, or overrun (the
                                 * turbine absorbing work): the converter
                                 * brakes the truck harder than the cycle
                                 * slows it, or while the cycle asks for
                                 * traction (the difference is unmet
                                 * traction) */
/* The flags that make an interval infeasible (--strict fails on them). */
#define FCSIM_FLAGS_INFEASIBLE                                              \
    (FCSIM_FLAG_OVERLOAD | FCSIM_FLAG_OVERSPEED | FCSIM_FLAG_NEUTRAL |      \
     FCSIM_FLAG_LIFT | FCSIM_FLAG_RELIEF | FCSIM_FLAG_PLUGGING)

/* What the converter does in an interval. */
typedef enum fcsim_mode {
    FCSIM_MODE_STOP = 0,     /* standstill, gear N                          */
    FCSIM_MODE_STALL = 1,    /* standstill in gear: converter stalled       */
    FCSIM_MODE_DRIVE = 2,    /* traction, engine speed set by the converter */
    FCSIM_MODE_CREEP = 3,    /* traction, engine held at its speed floor    */
    FCSIM_MODE_BRAKE = 4,    /* moving without traction demand              */
    FCSIM_MODE_NEUTRAL = 5,  /* moving in gear N                            */
    FCSIM_MODE_REVERSE = 6   /* moving against the selected gear (shuttle):
                                turbine against the pump, speed ratio < 0 */
} fcsim_mode;

/* One interval (t[k-1], t[k]], stamped with its end time.  Speeds and
 * forces are interval means.  Each member is the per-step CSV column of
 * the same name (src/io/stepcols.def lists them, with their decimals). */
typedef struct fcsim_step {
    double time_s;
    double speed_kmh;        /* mean speed of the interval              */
    double accel_mps2;
    double distance_m;       /* cumulative at the end of the interval   */
    char gear;               /* 'F', 'R' or 'N' (after defaults)         */
    fcsim_mode mode;
    double wheel_force_n;    /* road-load demand at the wheels          */
    double wheel_kw;
    double turbine_rpm;      /* >= 0, as the wheels turn the turbine     */
    double turbine_torque_nm; /* delivered by the turbine (negative:
                                the turbine absorbs, e.g. in reversal) */
    double speed_ratio;      /* turbine / pump speed (0 in N, stall;
                                < 0 in reversal)                       */
    double engine_rpm;
    double pump_torque_nm;   /* converter impeller torque at the engine */
    double hydraulic_kw;     /* hydraulic power at the pump outlet      */
    double aux_kw;           /* auxiliaries at the crank                */
    double engine_torque_nm;
    double engine_kw;
    double fuel_g_per_h;
    double fuel_g;           /* cumulative                              */
    unsigned flags;          /* FCSIM_FLAG_*                            */
    /* Measured channels passed through from the cycle's meas_* columns
     * (the row at the interval's end); NaN when the cycle lacks one. */
    double meas_engine_rpm;
    double meas_fuel_g_per_h;
    double meas_fuel_l_per_h;
    double meas_pump_bar;
    double meas_speed_kmh;
} fcsim_step;

/* Energy audit of a run, kJ, signed sums over all intervals.
 * engine_work = wheel_traction + creep_brake + driveline_loss
 *             + converter_loss + hydraulic + auxiliaries + engine_inertia
 * wheel_traction + unmet_traction - brake
 *             = rolling + aero + grade + towing + kinetic
 * Both hold to rounding (1e-9 relative is tested).  In a direction
 * reversal (mode reverse, docs/model.md section 4b) the converter's
 * braking at the wheels is booked as negative creep_brake, its driveline
 * loss in driveline_loss, and its heat in converter_loss (and reversal). */
typedef struct fcsim_energy {
    double wheel_traction;  /* traction delivered at the wheels           */
    double unmet_traction;  /* traction demanded but not delivered (N)    */
    double brake;           /* energy the service brakes must absorb      */
    double rolling;
    double aero;
    double grade;
    double towing;
    double kinetic;         /* 0.5*phi*m*(v_end^2 - v_start^2)             */
    double creep_brake;     /* turbine surplus sent to the brakes (signed) */
    double driveline_loss;
    double converter_loss;
    double hydraulic;       /* pump shaft (hydraulic / hydromech. eff.)    */
    double auxiliaries;
    double engine_inertia;
    double engine_work;
    double fuel;            /* fuel_g * lower heating value                */
    /* Independent of the two identities (docs/model.md section 9): */
    double engine_losses;   /* fuel - engine_work: positive on every
                               fuelled interval                          */
    double friction_brakes; /* brake + creep_brake: what the service
                               brakes dissipate, from the wheels and from
                               the converter's turbine                  */
    double reversal;        /* converter heat in direction reversals (mode
                               reverse): the engine's pump work and the
                               truck's energy at the turbine; part of
                               converter_loss                            */
} fcsim_energy;

typedef struct fcsim_summary {
    double duration_s;
    double distance_km;
    double fuel_g;
    double fuel_l;
    double fuel_l_per_h;
    double fuel_l_per_100km;    /* NaN when the distance is zero          */
    double mean_engine_kw;      /* engine_work / duration                 */
    unsigned long intervals;
    unsigned long overload_steps;
    unsigned long overspeed_steps;
    unsigned long neutral_traction_steps;
    unsigned long lift_limited_steps;
    unsigned long relief_limited_steps; /* lift pressure above the relief */
    unsigned long infeasible_steps; /* intervals with an infeasible flag (an
                                       interval can count in several kinds
                                       above) */
    unsigned long map_extrapolated_steps; /* fuel map read outside its
                                             range (a notice)         */
    unsigned long plugging_steps; /* reversal braking harder than the
                                     cycle's deceleration             */
    double first_infeasible_s;  /* end time of the first flagged interval,
                                   NaN when there is none               */
    double peak_engine_rpm;     /* the highest engine speed of any
                                   interval, rpm                         */
    fcsim_energy energy_kj;
} fcsim_summary;

/* ------------------------------------------------------------------ */
/* Running                                                              */
/* ------------------------------------------------------------------ */

/* Called once per interval, in time order, on the thread that called the
 * run.  Return 0 to go on, non-zero to stop the run (the run then returns
 * FCSIM_ESTOPPED; no later step is reported).  The run simulates up to 8
 * intervals ahead of the callback: the steps are handed over in batches
 * so that the intervals are computed back to back.  (A cycle read from a
 * pipe is run, and reported, one row at a time, as its rows arrive.) */
typedef int (*fcsim_step_fn)(void *user, const fcsim_step *step);

/* Run a loaded cycle.  on_step may be NULL: the summary is the same bytes
 * either way, and without a callback the run skips what only the steps
 * need.  The vehicle's key relations are checked first.  Returns
 * FCSIM_OK, FCSIM_EINPUT (vehicle relations,
 * or a cycle that needs a key the vehicle lacks, e.g. lifting without
 * [hydraulics] lift_area_cm2), FCSIM_ENOMEM, FCSIM_ESTOPPED, FCSIM_EARG.
 * *summary is written only on FCSIM_OK. */
fcsim_status fcsim_run(const fcsim_vehicle *vehicle, const fcsim_cycle *cycle,
                       fcsim_step_fn on_step, void *user,
                       fcsim_summary *summary, fcsim_error *err);

/* Run a cycle file while reading it (memory does not grow with its
 * length).  A bad row stops the run with FCSIM_EINPUT after the steps
 * before it were reported, so callers that write per-step output must
 * discard it on failure.  A regular file of 8 MiB or more is read and
 * checked on a second thread, started and joined within the call;
 * the results, the steps and the errors are the same as on one thread.
 * cycle_path "-" is standard input.  Returns as fcsim_run, plus FCSIM_EIO. */
fcsim_status fcsim_run_file(const fcsim_vehicle *vehicle,
                            const char *cycle_path, fcsim_step_fn on_step,
                            void *user, fcsim_summary *summary,
                            fcsim_error *err);

/* ------------------------------------------------------------------ */
/* Design variants                                                      */
/* ------------------------------------------------------------------ */

/* A sweep is a base vehicle and one or more varied keys.  Variants are the
 * full factorial of the value lists -- the first key varies slowest, the
 * last fastest, like nested loops in the order the keys were added -- or,
 * zipped, the i-th value of every list.  Variants are built on demand, so
 * memory does not grow with their number; a range START:STOP:STEP is
 * kept as its three numbers (its values are made when a variant or a
 * text asks for them), a list as one copy of its text.  Values are
 * checked when their key is added (every item of a list, a range's first
 * and last value: the rest lie between), and every table file is loaded
 * once then. */
typedef struct fcsim_sweep fcsim_sweep;

/* A sweep over a copy of `base` (later changes to base do not affect it).
 * FCSIM_OK, FCSIM_ENOMEM, FCSIM_EARG.  Free with fcsim_sweep_free. */
fcsim_status fcsim_sweep_new(const fcsim_vehicle *base, int zip,
                             fcsim_sweep **out, fcsim_error *err);

/* Add a varied key: "SECTION.KEY=V1,V2,..." or, for numeric keys,
 * "SECTION.KEY=START:STOP:STEP" (STOP included when reached; values are
 * rounded to 12 significant digits, and the text shown is the text used).
 * Table keys take a list of paths (relative to the current folder).
 * A key takes at most 1,000,000 values, and the factorial of all keys at
 * most SIZE_MAX - 1 variants: both are checked, from the counts alone,
 * before anything is allocated.
 * Returns FCSIM_OK; FCSIM_EINPUT for bad user input: a malformed spec,
 * too many values or variants (the message names the counts and their
 * product), zipped lists of different lengths, a key varied twice, an unknown key,
 * an invalid value or a table with bad content; FCSIM_EIO for a table
 * that cannot be opened or read; FCSIM_ENOMEM; FCSIM_EARG (NULL).
 * err->path names the spec, or the one "SECTION.KEY=VALUE" at fault (a
 * table's content errors: the table's PATH:LINE:COL).  The vehicles of
 * the variants name "SECTION.KEY=VALUE" as the origin of a varied value
 * (in fcsim_vehicle_check's errors, say). */
fcsim_status fcsim_sweep_vary(fcsim_sweep *sweep, const char *spec,
                              fcsim_error *err);

size_t fcsim_sweep_dims(const fcsim_sweep *sweep);
/* "SECTION.KEY" of a varied key, or NULL. */
const char *fcsim_sweep_name(const fcsim_sweep *sweep, size_t dim);
/* Number of variants (0 without varied keys; (size_t)-1 if it overflows). */
size_t fcsim_sweep_count(const fcsim_sweep *sweep);
/* Text of the value of key `dim` in `variant`, or NULL.  Owned by the
 * sweep.  A list item's text stays valid until the sweep is freed; a
 * range value's text is formatted on demand into the sweep's buffer for
 * that key, valid until the next fcsim_sweep_value call for the same key
 * (or fcsim_sweep_vary, fcsim_sweep_free).  So, unlike the other const
 * functions, calls for one key of one sweep must not run on two threads
 * at once. */
const char *fcsim_sweep_value(const fcsim_sweep *sweep, size_t variant,
                              size_t dim);
/* A new vehicle for `variant` (free with fcsim_vehicle_free).  FCSIM_OK,
 * FCSIM_ENOMEM, FCSIM_EARG (NULL sweep or out, variant out of range).
 * Variants may be created and freed on several threads at once (they
 * share the sweep's tables through atomic reference counts). */
fcsim_status fcsim_sweep_vehicle(const fcsim_sweep *sweep, size_t variant,
                                 fcsim_vehicle **out, fcsim_error *err);
void fcsim_sweep_free(fcsim_sweep *sweep);

/* Run vehicles[0..n) on one cycle with up to `jobs` threads (POSIX
 * threads; jobs <= 1 runs on the calling thread).  Run i's result is
 * summaries[i], statuses[i] and, on failure, errors[i]; the results do not
 * depend on `jobs`.  Returns FCSIM_OK once every run has ended (look at
 * statuses), or FCSIM_EARG. */
fcsim_status fcsim_run_batch(fcsim_vehicle *const *vehicles, size_t n,
                             const fcsim_cycle *cycle, unsigned jobs,
                             fcsim_summary *summaries, fcsim_status *statuses,
                             fcsim_error *errors);

/* ------------------------------------------------------------------ */
/* Progress of the long-running calls                                   */
/* ------------------------------------------------------------------ */

/* The progress of fcsim_uncertainty_run, fcsim_sensitivity and
 * fcsim_calibrate (each takes one; NULL for none).  Called on the thread
 * that made the call (never on a worker thread), after each batch of
 * finished runs, with 0 < done <= total, done never decreasing, total the
 * same on every call of one call; the last call, made when the work is
 * complete, has done == total (no call when there is nothing to do).
 * How often: fcsim_calibrate after each run; fcsim_uncertainty_run after
 * each chunk of 16 jobs samples (at most 256); fcsim_sensitivity after
 * each chunk of jobs k runs, k = runs / (8 jobs) clamped to 1..8 (jobs 0
 * counts as 1), so a study of few runs reports after every `jobs` runs
 * and one of m >= 8 jobs runs about 8 times or more.
 * What done counts: runs (uncertainty: the
 * samples of lo..hi; sensitivity: the base run and two per perturbed
 * key); for calibrate, runs against the most it can make (the two ends of
 * the bracket plus FCSIM_CALIBRATE_MAX_ITER iterations), so done jumps
 * to total when it converges early.  Return 0 to go on, non-zero to stop:
 * the call then returns FCSIM_ESTOPPED (err says so) without a result.
 * The callback never changes the results: with it or without it, they
 * are the same to the last bit. */
typedef int (*fcsim_progress_fn)(void *ctx, uint64_t done, uint64_t total);

/* The most iterations fcsim_calibrate makes after the bracket's ends. */
#define FCSIM_CALIBRATE_MAX_ITER 200

/* ------------------------------------------------------------------ */
/* Uncertainty: a prediction band from ranges of the uncertain inputs    */
/* ------------------------------------------------------------------ */

/* How a range's values are drawn (docs/batch.md): uniform on [lo, hi];
 * triangular with its mode at the middle; normal with mean (lo + hi)/2
 * and standard deviation (hi - lo)/4 (lo and hi are the 2.3 % and
 * 97.7 % points), truncated to the key's valid range. */
typedef enum fcsim_dist {
    FCSIM_DIST_UNIFORM = 0,
    FCSIM_DIST_TRIANGULAR = 1,
    FCSIM_DIST_NORMAL = 2
} fcsim_dist;

typedef struct fcsim_range {
    const char *key;   /* "SECTION.KEY" (owned by the ranges)            */
    double lo, hi;     /* inside the key's valid range, lo < hi          */
    fcsim_dist dist;
    long line;         /* the line of the ranges file that gives it      */
} fcsim_range;

typedef struct fcsim_ranges fcsim_ranges;

/* Load a ranges file: one "SECTION.KEY = LOW HIGH [uniform|triangular|
 * normal]" per line (default uniform); blank lines and comments (';' or
 * '#') allowed; each key once, numeric, its range inside the key's valid
 * range.  FCSIM_OK (*out owns the ranges: fcsim_ranges_free), FCSIM_EIO,
 * FCSIM_EINPUT (PATH:LINE:COL names the fault), FCSIM_ENOMEM, FCSIM_EARG;
 * on failure *out is NULL. */
fcsim_status fcsim_ranges_load(const char *path, fcsim_ranges **out,
                               fcsim_error *err);
size_t fcsim_ranges_count(const fcsim_ranges *ranges);
/* Range i, or NULL past the end. */
const fcsim_range *fcsim_ranges_get(const fcsim_ranges *ranges, size_t i);
void fcsim_ranges_free(fcsim_ranges *ranges);

/* The Latin-hypercube design of n samples: x[k*d + j] is input j of
 * sample k (d = fcsim_ranges_count).  Each input's range is cut into n
 * strata of equal probability, each stratum used once, in an order and
 * at a point inside it drawn from `seed` (splitmix64); the same n and
 * seed give the same design, so sample k is the same whichever shard
 * runs it.  x is the caller's, n*d doubles.  FCSIM_OK, FCSIM_ENOMEM,
 * FCSIM_EARG (NULL ranges or x, n = 0, or n*d overflows size_t). */
fcsim_status fcsim_uncertainty_design(const fcsim_ranges *ranges, size_t n,
                                      unsigned long long seed, double *x,
                                      fcsim_error *err);

/* Run samples lo..hi-1 of design x (as fcsim_uncertainty_design wrote
 * it) with up to `jobs` threads: out[k - lo] is sample k's summary;
 * progress (may be NULL) as fcsim_progress_fn, total hi - lo (lo == hi:
 * nothing to run, FCSIM_OK).  FCSIM_OK, FCSIM_ESTOPPED, FCSIM_ENOMEM,
 * FCSIM_EARG (NULL vehicle, cycle, ranges, x or out; lo > hi; hi*d
 * overflows size_t), or the first failing sample's status with err. */
fcsim_status fcsim_uncertainty_run(const fcsim_vehicle *vehicle,
                                   const fcsim_cycle *cycle,
                                   const fcsim_ranges *ranges,
                                   const double *x, size_t lo, size_t hi,
                                   unsigned jobs, fcsim_progress_fn progress,
                                   void *ctx, fcsim_summary *out,
                                   fcsim_error *err);

#define FCSIM_MAX_PERCENTILES 16

/* Whether the variance shares (src, share, r2) are defined, and why not.
 * The regression fits d slopes and a mean, d + 1 numbers: n <= d + 1
 * samples fit it exactly whatever the fuel rate does (or leave it
 * undetermined), so the shares mean nothing there. */
typedef enum fcsim_shares {
    FCSIM_SHARES_OK = 0,
    FCSIM_SHARES_FEW_SAMPLES = 1, /* n <= d + 1: give more than d + 1     */
    FCSIM_SHARES_CONSTANT = 2,    /* an input or the fuel rate is constant
                                     over the samples                     */
    FCSIM_SHARES_COLLINEAR = 3    /* the inputs' columns are linearly
                                     dependent over the samples           */
} fcsim_shares;

/* The band: percentiles of the fuel rate over all samples (Hyndman and
 * Fan's type 7: linear between order statistics), mean and standard
 * deviation, the samples with infeasible intervals, and each input's
 * standardized regression coefficient (SRC: the least-squares slope of
 * the standardized fuel rate on the standardized inputs).  For inputs
 * drawn independently, src[j]^2 is input j's share of the variance that
 * a linear model explains, and r2 the share the linear model explains
 * (r2 near 1: the shares add up to the whole variance). */
typedef struct fcsim_uncertainty_summary {
    size_t samples, infeasible_samples, inputs, npercentiles;
    double percentile[FCSIM_MAX_PERCENTILES];   /* asked for, 0..100     */
    double fuel_l_per_h[FCSIM_MAX_PERCENTILES]; /* their values           */
    double mean, sd;
    double src[FCSIM_MAX_FIELDS];   /* NaN unless shares is _OK        */
    double share[FCSIM_MAX_FIELDS]; /* src^2 / sum of src^2: the shares of
                                       the explained variance, adding up
                                       to 1 (NaN unless shares is _OK)  */
    double r2;          /* NaN unless shares is FCSIM_SHARES_OK          */
    fcsim_shares shares; /* whether src, share and r2 are defined         */
} fcsim_uncertainty_summary;

/* Statistics of n >= 2 samples: x as the design (d inputs), lph[k] and
 * infeasible[k] (may be NULL) sample k's fuel rate and infeasible
 * intervals, pct[0..np) the percentiles wanted (np <=
 * FCSIM_MAX_PERCENTILES, each finite in [0, 100]; lph[k] finite).  The percentiles depend only on the set of
 * samples; the sums behind mean, sd and SRC on their order too (to the
 * last bits), so give merged shards in sample order, as `fcsim
 * uncertainty --merge` does, for the same bytes as one run.  The shares
 * need n > d + 1 (out->shares, fcsim_shares).  FCSIM_OK, FCSIM_ENOMEM,
 * FCSIM_EARG (NULL x, lph or out; n < 2; pct NULL with np > 0; np >
 * FCSIM_MAX_PERCENTILES; d > FCSIM_MAX_FIELDS; a percentile NaN or
 * outside [0, 100]; an lph NaN or infinite: *out is then untouched). */
fcsim_status fcsim_uncertainty_stats(const double *x, size_t d,
                                     const double *lph,
                                     const unsigned long *infeasible,
                                     size_t n, const double *pct, size_t np,
                                     fcsim_uncertainty_summary *out,
                                     fcsim_error *err);

/* ------------------------------------------------------------------ */
/* Sensitivity and calibration                                          */
/* ------------------------------------------------------------------ */

/* How a key's derivative was taken: both sides of the base value, or one
 * side where the other step would leave the key's valid range. */
typedef enum fcsim_difference {
    FCSIM_DIFF_CENTRAL = 0,  /* x0 (1 - h) and x0 (1 + h)                  */
    FCSIM_DIFF_FORWARD = 1,  /* x0 and x0 (1 + h): x0 (1 - h) out of range */
    FCSIM_DIFF_BACKWARD = 2  /* x0 (1 - h) and x0: x0 (1 + h) out of range */
} fcsim_difference;

/* One key of a sensitivity study. */
typedef struct fcsim_sensitivity_item {
    const char *key;          /* "SECTION.KEY" (owned by the result)      */
    int perturbed;            /* 0: left out -- not a numeric key, unset,
                                 zero, or the step does not change it;
                                 the fields below are then NaN / 0       */
    double value;             /* base value x0                            */
    double lo, hi;            /* the two values run (one may be x0)       */
    double lph_lo, lph_hi;    /* fuel L/h there                           */
    double elasticity;        /* (dL/L) / (dx/x) = ((lph_hi - lph_lo) / L)
                                 / ((hi - lo) / x0), L the base L/h       */
    fcsim_difference difference;
    unsigned long infeasible_steps; /* of the two runs together: read the
                                       elasticity with care when > 0     */
} fcsim_sensitivity_item;

typedef struct fcsim_sensitivity_result {
    double fuel_l_per_h;      /* the base run                             */
    double step;              /* the relative step h                      */
    size_t count;             /* items, as many as keys were given        */
    size_t perturbed;         /* items[0..perturbed) are the perturbed
                                 keys by decreasing |elasticity| (equal
                                 ones, to 40 significant bits, by key);
                                 the left-out keys follow in the order
                                 they were given                        */
    fcsim_sensitivity_item *items;
} fcsim_sensitivity_result;

/* Elasticity of the fuel rate (L/h) of `cycle` to each of keys[0..n) by
 * differences with the relative step h (0 < h < 0.5): the base run and
 * two runs per key, on up to `jobs` threads as fcsim_run_batch (the
 * results do not depend on jobs).  A key that cannot be perturbed is not
 * an error: it comes back with perturbed = 0, so that a caller decides
 * whether to skip it or refuse it.  The vehicle is not changed; the
 * perturbed vehicles name "sensitivity SECTION.KEY=VALUE" as the origin
 * of the value in errors.  Returns FCSIM_OK; FCSIM_EINPUT (a run failed:
 * err is that run's error; or the base fuel rate is 0, so elasticities
 * are undefined); FCSIM_ENOMEM; FCSIM_EARG (vehicle, cycle or out NULL, keys NULL with
 * n > 0, a keys[i] NULL, or h out of range); FCSIM_ESTOPPED (progress,
 * as fcsim_progress_fn, returned non-zero).  On FCSIM_OK *out owns the
 * result, freed with fcsim_sensitivity_free; on failure *out is NULL.
 * The vehicle and the cycle are only read (clones of the vehicle are
 * run), so, as for every const handle, any number of threads may call
 * it, fcsim_run or fcsim_vehicle_clone on them at once. */
fcsim_status fcsim_sensitivity(const fcsim_vehicle *vehicle,
                               const fcsim_cycle *cycle,
                               const char *const *keys, size_t n, double h,
                               unsigned jobs, fcsim_progress_fn progress,
                               void *ctx, fcsim_sensitivity_result **out,
                               fcsim_error *err);
void fcsim_sensitivity_free(fcsim_sensitivity_result *result);

/* The outcome of a calibration. */
typedef struct fcsim_calibration {
    double lo, hi;            /* the bracket searched                     */
    double lph_lo, lph_hi;    /* fuel L/h at its ends                     */
    int bracketed;            /* the target lies between lph_lo and lph_hi */
    double value;             /* the key's value found (NaN if not
                                 bracketed)                               */
    double fuel_l_per_h;      /* fuel L/h at value                        */
    double residual;          /* fuel_l_per_h - target                    */
    int iterations;           /* 0 when an end of the bracket hits it    */
    int converged;            /* |residual| <= 1e-10 target, or the
                                 bracket shrank to 1e-13 relative; else
                                 FCSIM_CALIBRATE_MAX_ITER ended it       */
    unsigned long infeasible_steps; /* of the run at value               */
} fcsim_calibration;

/* Find the value of the numeric key that makes the fuel rate of `cycle`
 * equal target_lph (> 0), by bracketed regula falsi with the Illinois
 * modification (the retained end's residual is halved when the same end
 * is kept twice), in [lo, hi].  lo and hi both NaN: half to twice the
 * key's current value, clipped to its valid range.  Runs one at a time
 * on the calling thread; the vehicle is not changed (the trial vehicles
 * name "calibrate SECTION.KEY=VALUE" as the origin in errors).  Returns
 * FCSIM_OK (*out filled; see converged); FCSIM_EINPUT: not a numeric key,
 * no positive current value to start from, [lo, hi] outside the key's
 * valid range, a run failed (err is its error), or the target is not
 * bracketed -- then *out still holds the bracket and its fuel rates with
 * bracketed = 0; FCSIM_ENOMEM; FCSIM_EARG (NULL, target <= 0 or not
 * finite, lo >= hi); FCSIM_ESTOPPED (progress, as fcsim_progress_fn,
 * returned non-zero; *out holds the search so far). */
fcsim_status fcsim_calibrate(const fcsim_vehicle *vehicle,
                             const fcsim_cycle *cycle, const char *key,
                             double target_lph, double lo, double hi,
                             fcsim_progress_fn progress, void *ctx,
                             fcsim_calibration *out, fcsim_error *err);

/* ------------------------------------------------------------------ */
/* Measured traces: compare and fit (docs/traces.md)                    */
/* ------------------------------------------------------------------ */

/* The channels a cycle's meas_* columns measure.  Fuel is compared in
 * g/h (meas_fuel_g_per_h) or, when the cycle has only meas_fuel_l_per_h,
 * in L/h (the simulated g/h over [fuel] density_kg_per_l).  pump_bar has
 * no simulated counterpart in the per-step record: it is never compared
 * (simulated = 0). */
typedef enum fcsim_channel {
    FCSIM_CH_ENGINE_RPM = 0,
    FCSIM_CH_FUEL = 1,
    FCSIM_CH_SPEED = 2,
    FCSIM_CH_PUMP = 3
} fcsim_channel;
#define FCSIM_N_CHANNELS 4

/* The phases of the per-phase metrics, by interval: lift when the
 * cycle's lift_mps at the interval's end is not 0; else brake in mode
 * brake; idle at standstill (modes stop, stall); drive for the other
 * moving modes (drive, creep, neutral, reverse).  FCSIM_PHASE_ALL is the
 * whole cycle. */
typedef enum fcsim_phase {
    FCSIM_PHASE_ALL = 0,
    FCSIM_PHASE_DRIVE = 1,
    FCSIM_PHASE_LIFT = 2,
    FCSIM_PHASE_IDLE = 3,
    FCSIM_PHASE_BRAKE = 4
} fcsim_phase;
#define FCSIM_N_PHASES 5

/* Metrics of n samples (one per interval, unweighted) of error
 * e = simulated - measured: bias = mean e, rmse = sqrt(mean e^2),
 * mae = mean |e|, r2 = 1 - sum e^2 / sum (meas - mean meas)^2 (NaN when
 * the measured values do not vary, or n = 0; the others NaN for n = 0). */
typedef struct fcsim_metrics {
    unsigned long n;
    double bias, rmse, mae, r2;
} fcsim_metrics;

typedef struct fcsim_channel_compare {
    const char *name;    /* "engine_rpm", "fuel_g_per_h", "fuel_l_per_h",
                            "speed_kmh", "pump_bar" (static)            */
    const char *unit;    /* "rpm", "g/h", "L/h", "km/h", "bar" (static)  */
    int measured;        /* the cycle has the channel's column           */
    int compared;        /* measured and simulated: the figures below    */
    fcsim_metrics phase[FCSIM_N_PHASES];
    /* Time integrals over the compared intervals (value x interval / 3600
     * s: g or L for fuel, unit x h otherwise) and 100 (sim - meas) / meas
     * (NaN for meas = 0); the largest |cumulative sim - cumulative meas|
     * and the end time of its interval. */
    double meas_integral, sim_integral, integral_err_pct;
    double max_drift, max_drift_s;
} fcsim_channel_compare;

typedef struct fcsim_comparison {
    long lag_steps;          /* sample i of the run is compared with
                                measured sample i + lag_steps          */
    double mean_step_s;      /* the cycle's mean interval, s            */
    unsigned long intervals; /* of the run                              */
    fcsim_channel_compare ch[FCSIM_N_CHANNELS];
} fcsim_comparison;

/* Run `cycle` and compare it with the cycle's meas_* columns, shifted by
 * lag_steps whole samples (0: as logged; |lag_steps| < intervals).
 * Returns FCSIM_OK, the run's errors, FCSIM_EINPUT (the cycle has no
 * meas_* column other than meas_pump_bar), FCSIM_ENOMEM, FCSIM_EARG. */
fcsim_status fcsim_compare(const fcsim_vehicle *vehicle,
                           const fcsim_cycle *cycle, long lag_steps,
                           fcsim_comparison *out, fcsim_error *err);

/* The shift in [-max_steps, max_steps] whole samples that maximises the
 * Pearson correlation of the simulated and the measured `channel` over
 * their overlap (the smallest |shift| on a tie, then the negative one):
 * *lag (as fcsim_compare's lag_steps) and *corr.  FCSIM_OK, the run's
 * errors, FCSIM_EINPUT (channel not measured, or max_steps >= intervals /
 * 2), FCSIM_ENOMEM, FCSIM_EARG (a NULL argument, max_steps < 0, a
 * channel outside fcsim_channel, or FCSIM_CH_PUMP: never simulated, as
 * in fcsim_fit). */
fcsim_status fcsim_find_lag(const fcsim_vehicle *vehicle,
                            const fcsim_cycle *cycle, fcsim_channel channel,
                            long max_steps, long *lag, double *corr,
                            fcsim_error *err);

/* Bounded least squares of several inputs to the measured channels
 * (fcsim_fit). */
#define FCSIM_FIT_MAX_PARAMS 8

typedef struct fcsim_fit_param {
    const char *key;  /* "SECTION.KEY", numeric                           */
    double lo, hi;    /* bounds, lo < hi, within the key's valid range     */
    /* results */
    double start;     /* the vehicle's value, clamped into [lo, hi]        */
    double value;     /* fitted                                            */
    double std_error; /* from the residual and (J^T J)^-1, NaN when the
                         parameter is not identifiable                    */
    int at_bound;     /* -1 at lo, 1 at hi (within 1e-6 of the span), 0   */
    int identifiable; /* 0: the channels cannot determine it             */
} fcsim_fit_param;

typedef struct fcsim_fit_channel {
    fcsim_channel channel;
    double weight;    /* > 0 */
} fcsim_fit_channel;

typedef struct fcsim_fit_result {
    double cost_start, cost;  /* 0.5 sum r^2 at the start and at the end  */
    double rms;               /* sqrt(2 cost / residuals)                  */
    unsigned long residuals;  /* samples x channels                        */
    int iterations;           /* Jacobians evaluated                       */
    int runs;                 /* simulations of the search (the at_fit
                                 run not counted)                          */
    int converged;            /* a tolerance met before the cap            */
    double corr[FCSIM_FIT_MAX_PARAMS][FCSIM_FIT_MAX_PARAMS]; /* NaN where
                                 a parameter is not identifiable          */
    double sv_ratio[FCSIM_FIT_MAX_PARAMS]; /* each parameter's dominant
                                 singular direction: sigma / sigma_max     */
    fcsim_summary at_fit;     /* the run at the fitted values: a non-zero
                                 infeasible_steps (overload, relief, lift
                                 flow ... counts) means the fit lands where
                                 the truck cannot do what the cycle asks  */
} fcsim_fit_result;

/* Fit params[0..nparams) (1 to FCSIM_FIT_MAX_PARAMS) to the channels
 * channels[0..nch) of the cycle's meas_* columns (shifted by lag_steps as
 * fcsim_compare), minimising 0.5 sum_c sum_i (w_c (sim - meas) / s_c)^2
 * with s_c the standard deviation of the measured channel (1 when it is
 * 0).  Projected Levenberg-Marquardt on the parameters scaled to [0, 1]
 * (docs/traces.md states the step, damping and tolerances); each
 * Jacobian's runs on up to `jobs` threads; the result does not depend on
 * jobs.  Fills params[i].start/value/std_error/at_bound/identifiable and
 * *out (out->at_fit from one more run at the fitted values).  Returns
 * FCSIM_OK, the runs' errors, FCSIM_EINPUT (unknown or table key, a key
 * given twice, bounds outside the valid range, channel not measured),
 * FCSIM_ENOMEM, FCSIM_EARG (a NULL argument or params[i].key, nparams
 * not 1 to FCSIM_FIT_MAX_PARAMS, nch not 1 to FCSIM_N_CHANNELS, a
 * channel outside fcsim_channel or FCSIM_CH_PUMP -- never simulated --,
 * a weight not > 0). */
fcsim_status fcsim_fit(const fcsim_vehicle *vehicle, const fcsim_cycle *cycle,
                       fcsim_fit_param *params, size_t nparams,
                       const fcsim_fit_channel *channels, size_t nch,
                       long lag_steps, unsigned jobs, fcsim_fit_result *out,
                       fcsim_error *err);

/* ------------------------------------------------------------------ */
/* VDI 2198 cycle generator                                             */
/* ------------------------------------------------------------------ */

/* Writes a VDI 2198-style cycle CSV (time_s, speed_kmh, gear, lift_mps,
 * steer) for counterbalance trucks: laps of lift and lower at A, reverse
 * out with a turn, drive to B, lift and lower, back to A.  Options are set
 * by their command-line names ("track-m", "fwd-kmh", ...); the list with
 * defaults, ranges and help is fcsim_vdi2198_option(i). */
typedef struct fcsim_vdi2198 fcsim_vdi2198;

/* A generator with the default options.  FCSIM_OK, FCSIM_ENOMEM or
 * FCSIM_EARG; free with fcsim_vdi2198_free. */
fcsim_status fcsim_vdi2198_new(fcsim_vdi2198 **out);
void fcsim_vdi2198_free(fcsim_vdi2198 *gen);

/* Set one option from text (strict number, range checked).  FCSIM_OK,
 * FCSIM_EINPUT (unknown option, bad value: err->path is the option's
 * name as given, e.g. "fwd-kmh"; the message says what is wrong with the
 * value, or for an unknown option names the nearest one: "did you mean
 * 'fwd-kmh'?") or FCSIM_EARG (a NULL argument). */
fcsim_status fcsim_vdi2198_set(fcsim_vdi2198 *gen, const char *option,
                               const char *value, fcsim_error *err);

size_t fcsim_vdi2198_option_count(void);
/* The i-th option (key = option name, section = "vdi2198"), or NULL. */
const fcsim_param_info *fcsim_vdi2198_option(size_t i);

/* Check the options against each other, as fcsim_vdi2198_write does
 * before it writes: the forward leg (track-m - offset-m), the lift
 * (lift-m above travel-height-m), the steps (dt-s dividing the lap and
 * duration-s) and the lap's time.  Each option was valid alone, so a
 * program that took them from its user reports these as usage errors.
 * FCSIM_OK, FCSIM_EINPUT (err->path is the option at fault, e.g.
 * "offset-m", or "" for the lap's time), FCSIM_ENOMEM, FCSIM_EARG. */
fcsim_status fcsim_vdi2198_check(const fcsim_vdi2198 *gen, fcsim_error *err);

/* Receives output text; return non-zero to stop. */
typedef int (*fcsim_emit_fn)(void *user, const char *text, size_t len);

/* Write the whole cycle through `emit` (a header comment with every
 * option, then the rows).  FCSIM_OK, FCSIM_EINPUT (the lap does not fit
 * in 3600/cycles-per-hour seconds, or the step does not divide it;
 * err->path is the option at fault, e.g. "dt-s", or "" for the lap),
 * FCSIM_ENOMEM, FCSIM_ESTOPPED (emit returned non-zero), FCSIM_EARG. */
fcsim_status fcsim_vdi2198_write(const fcsim_vdi2198 *gen, fcsim_emit_fn emit,
                                 void *user, fcsim_error *err);

/* ------------------------------------------------------------------ */
/* Formatting (into caller buffers; snprintf semantics)                 */
/* ------------------------------------------------------------------ */

typedef enum fcsim_format {
    FCSIM_FORMAT_TEXT = 0,
    FCSIM_FORMAT_JSON = 1,
    FCSIM_FORMAT_CSV = 2
} fcsim_format;

/* Write the summary as text (like the article's Figure 35 plus the
 * energy audit), JSON (one object, spec key names) or CSV (a header line
 * when `header` is non-zero, then one row).  JSON and CSV numbers are the
 * shortest decimal form that reads back to the same double; NaN values
 * are written as null (JSON) or an empty field (CSV).  Returns the length
 * the full output needs (excluding the NUL); the output was complete iff
 * that is < size.  A NULL summary, or a format other than the three
 * above, writes nothing: 0 and the empty string (when size > 0).  The
 * other format functions follow this convention: buf may be NULL with
 * size 0 to measure, and NULL data gives 0 and the empty string. */
size_t fcsim_format_summary(char *buf, size_t size,
                            const fcsim_summary *summary, fcsim_format format,
                            int header);

/* Provenance of a run: what produced its numbers.  Every path is
 * written as given; each file's content hash is FNV-1a 64 over its bytes
 * (fcsim_file_hash), read when the text is formatted. */
typedef struct fcsim_inputs {
    const char *cycle;             /* the cycle's path, or NULL           */
    const fcsim_vehicle *vehicle;  /* its files (fcsim_vehicle_file, read
                                    * from its memfs if it has one), or
                                    * NULL                                */
    const char *const *sets;       /* the overrides, in order; NULL: none
                                    * (nsets is then ignored); a NULL
                                    * entry is skipped                    */
    size_t nsets;
} fcsim_inputs;

/* fcsim_format_summary with the provenance `inputs` (NULL: none, the same
 * text as fcsim_format_summary): JSON gains a last member "inputs":
 * {"fcsim_version", "hash": "fnv1a64", "cycle": {"path", "fnv1a64"},
 * "vehicle_files": [{"path", "fnv1a64"}...], "sets": [...]} (a hash is
 * null when the file cannot be hashed: "-", a pipe, gone); CSV with its
 * header gains one '#' comment line before it ("# fcsim VERSION; cycle
 * PATH fnv1a64:HEX; vehicle PATH fnv1a64:HEX; ...; set K=V", "-" for a
 * hash that cannot be taken, control bytes as \xNN), CSV without header
 * and text are unchanged.  No time stamp: the same inputs give the same
 * bytes.  Same return convention. */
size_t fcsim_format_summary_inputs(char *buf, size_t size,
                                   const fcsim_summary *summary,
                                   fcsim_format format, int header,
                                   const fcsim_inputs *inputs);

/* The provenance alone: FCSIM_FORMAT_JSON the object of
 * fcsim_format_summary_inputs (and '\n'); FCSIM_FORMAT_CSV its one '#'
 * line; FCSIM_FORMAT_TEXT one '#' line per item ("# fcsim VERSION",
 * "# cycle PATH fnv1a64:HEX", "# vehicle PATH fnv1a64:HEX", "# set K=V"),
 * the per-step CSV's head.  Same return convention (NULL inputs or
 * another format: 0 and the empty string). */
size_t fcsim_format_inputs(char *buf, size_t size, const fcsim_inputs *inputs,
                           fcsim_format format);

/* The provenance read back from its CSV form: `line` is one '#' line as
 * fcsim_format_inputs FCSIM_FORMAT_CSV writes it (its '\n' optional),
 * from this or another machine (the files need not exist: the hashes are
 * the line's); it is written in `format` as fcsim_format_inputs writes
 * the same inputs, the version the line's (the CSV form gives the line
 * back).  A path holding "; " or " fnv1a64:" reads back ambiguously: give
 * every output of one study through this function for the same bytes
 * (`fcsim uncertainty` does).  Same return convention; 0 when line is
 * not such a line (a provenance is never empty). */
size_t fcsim_format_inputs_line(char *buf, size_t size, const char *line,
                                fcsim_format format);

/* The effective vehicle as a vehicle.ini (`fcsim params`): every key of
 * every section in the order of --help, one "key = value ; ORIGIN" line
 * each, ORIGIN "default", "PATH:LINE" (the ini line that set it, an
 * included file's own path) or the override's text ("--set K=V").  A
 * number is its shortest round-trip decimal; an unset optional key is
 * "key = ; default (unset)"; an unset required number or table, which no
 * "key = " line could give back, is a comment "; key = ; unset
 * (required)" or "; key = ; unset (no table)".  A table is its path as
 * opened, made absolute from the current folder; for a memfs vehicle it
 * is written relative to the folder of the vehicle's ini
 * (fcsim_vehicle_file 0) when it lies in that folder, else as opened.
 * Round trip: the text, loaded as a file (anywhere) or, for a memfs
 * vehicle, as an ini in the same folder of the same memfs, gives the same
 * values and tables (a table outside that folder of a memfs only when the
 * ini is in its top folder), and the same missing keys at
 * fcsim_vehicle_check (whose message names the new ini); only the
 * origins differ.  Same return convention as fcsim_format_summary. */
size_t fcsim_format_params(char *buf, size_t size,
                           const fcsim_vehicle *vehicle);

/* FNV-1a 64 of data[0..len): h = 14695981039346656037; for each byte
 * h ^= byte, h *= 1099511628211 (mod 2^64).  Not cryptographic. */
uint64_t fcsim_hash64(const void *data, size_t len);

/* fcsim_hash64 of the bytes of the file at path (looked up in fs when fs
 * is not NULL).  FCSIM_OK and *out; FCSIM_EIO (not a regular file -- a
 * pipe cannot be read twice --, cannot be opened or read, not in fs);
 * FCSIM_EARG (NULL path or out, fs with NULL files and count > 0, or the
 * file's data NULL with len > 0).  A file the library has read to its end
 * (a cycle, a vehicle file, a table) and that has not changed since --
 * the same device, inode, size, modification and status-change times --
 * is not read again: its hash was taken while it was read. */
fcsim_status fcsim_file_hash(const char *path, const fcsim_memfs *fs,
                             uint64_t *out, fcsim_error *err);

/* The header line alone of fcsim_format_summary(..., format, 1) -- the
 * CSV one, ending with '\n' -- for a table of many summaries (a sweep);
 * the empty string for the formats without a header line (text, JSON).
 * Same return convention. */
size_t fcsim_format_summary_header(char *buf, size_t size,
                                   fcsim_format format);

/* Per-step CSV: the header line, and one row with fixed decimals per
 * column (both end with '\n').  Same return convention (a NULL step: 0
 * and the empty string).  A buffer of FCSIM_STEP_ROW_MAX bytes always
 * holds a row and its NUL. */
#define FCSIM_STEP_ROW_MAX 2048
size_t fcsim_format_step_header(char *buf, size_t size);
size_t fcsim_format_step(char *buf, size_t size, const fcsim_step *step);

/* Measured columns (a cycle with meas_* columns, docs/traces.md): the
 * header with measured != 0, and fcsim_format_step_measured's rows, end
 * with the five meas_* columns of stepcols.def (a NaN channel, one the
 * cycle lacks, as an empty field).  fcsim_format_step and
 * fcsim_format_step_header never write them.  The CLI uses the measured
 * pair when the first step has fcsim_step_measured == 1.  Same return
 * convention (a NULL step: 0 and the empty string). */
size_t fcsim_format_step_header_measured(char *buf, size_t size,
                                         int measured);
size_t fcsim_format_step_measured(char *buf, size_t size,
                                  const fcsim_step *step);

/* 1 when one of the step's meas_* members is a number, else 0 (0 for
 * NULL). */
int fcsim_step_measured(const fcsim_step *step);

/* The shortest decimal form of x that strtod reads back to the same
 * double ("null" for NaN/Inf).  Same return convention. */
size_t fcsim_format_double(char *buf, size_t size, double x);

/* ------------------------------------------------------------------ */
/* Per-step CSV reader                                                  */
/* ------------------------------------------------------------------ */

/* Read a per-step CSV as written by fcsim_format_step_header and
 * fcsim_format_step (columns in any order; '_' columns are comments) and
 * call on_step once per row, in file order.  Required columns: time_s,
 * speed_kmh, distance_m, gear, wheel_kw, turbine_rpm, turbine_torque_nm,
 * engine_rpm, pump_torque_nm, hydraulic_kw, aux_kw, engine_torque_nm,
 * engine_kw, fuel_g; missing optional ones read as 0 (mode: stop, flags:
 * none).  time_s must increase strictly; at least one row.  A drive
 * cycle's or a sweep/batch table's header is refused as such ("this
 * looks like a drive cycle ..."), other headers name an unknown column's
 * nearest per-step column.  Returns
 * FCSIM_OK, FCSIM_EINPUT (err at PATH:LINE:COL), FCSIM_EIO, FCSIM_ENOMEM,
 * FCSIM_ESTOPPED (on_step returned non-zero), FCSIM_EARG.  on_step may be
 * NULL (validation only).  path "-" is standard input. */
fcsim_status fcsim_steps_read(const char *path, fcsim_step_fn on_step,
                              void *user, fcsim_error *err);

/* The same from a buffer; `name` (may be NULL) is used in messages. */
fcsim_status fcsim_steps_read_buffer(const char *data, size_t len,
                                     const char *name, fcsim_step_fn on_step,
                                     void *user, fcsim_error *err);

/* ------------------------------------------------------------------ */
/* Engine map of a vehicle                                              */
/* ------------------------------------------------------------------ */

/* A copy of a vehicle's full-load curve and fuel map, evaluated as a run
 * evaluates them (a bsfc map becomes a fuel-rate map with the 0 Nm idle
 * row).  Independent of the vehicle once created.  FCSIM_OK, FCSIM_EINPUT
 * (the vehicle fails fcsim_vehicle_check, e.g. a table is missing),
 * FCSIM_ENOMEM or FCSIM_EARG; free with fcsim_engine_map_free.  The
 * functions below give NaN (or 0 points) for a NULL map. */
typedef struct fcsim_engine_map fcsim_engine_map;

fcsim_status fcsim_engine_map_new(const fcsim_vehicle *vehicle,
                                  fcsim_engine_map **out, fcsim_error *err);
void fcsim_engine_map_free(fcsim_engine_map *map);

/* Speeds covered by the fuel map or the full-load curve, and the highest
 * torque of either.  Every out-pointer may be NULL (that value is then
 * not stored), here and in the two queries below. */
void fcsim_engine_map_range(const fcsim_engine_map *map, double *rpm_lo,
                            double *rpm_hi, double *nm_hi);

/* The fuel map's own grid bounds (g/h grid, after conversion). */
void fcsim_engine_map_fuel_range(const fcsim_engine_map *map, double *rpm_lo,
                                 double *rpm_hi, double *nm_lo,
                                 double *nm_hi);

/* Number of full-load points; sets *rpm and *nm to point i when i is below
 * that number (the count alone: fcsim_engine_map_full_load_points(map, 0,
 * NULL, NULL)). */
size_t fcsim_engine_map_full_load_points(const fcsim_engine_map *map,
                                         size_t i, double *rpm, double *nm);

/* Full-load torque (Nm) at rpm; linear, clamped outside. */
double fcsim_engine_map_full_load(const fcsim_engine_map *map, double rpm);

/* Fuel rate (g/h) at (rpm, Nm), the map's own reading: a grid map
 * bilinear, clamped outside the grid; a scattered map linear in its
 * triangles, the nearest hull edge's value outside (a run also caps the
 * torque at full load and uses the motoring rule below 0 Nm:
 * fcsim_engine_map_point). */
double fcsim_engine_map_fuel(const fcsim_engine_map *map, double rpm,
                             double nm);

/* Specific consumption, g/kWh = fuel / (Nm * rpm * 2 pi / 60 / 1000);
 * NaN when that power is not positive. */
double fcsim_engine_map_bsfc(const fcsim_engine_map *map, double rpm,
                             double nm);

/* One engine point as a run evaluates it (docs/engine-data.md): the fuel
 * rate of the map at (rpm, nm) for nm >= 0, the motoring rule of
 * docs/model.md v2.4 below 0 Nm (0 g/h at or below the motoring torque);
 * the torque is NOT capped at the full-load curve (a run takes the fuel
 * at the full-load torque; the flag says it would).  bsfc is NaN where
 * the power is not positive, and where the map is read outside its range
 * (FCSIM_FLAG_MAP_EXTRAPOLATED: the fuel is then the clamped edge's, not
 * the fuel at this speed and torque).  Above max_rpm the FMEP law's
 * motoring torque is the law's extrapolation.  flags: FCSIM_FLAG_MAP_EXTRAPOLATED (the map
 * is read outside its grid or hull at (rpm, max(nm, 0))),
 * FCSIM_FLAG_OVERLOAD (nm above full load), FCSIM_FLAG_OVERSPEED (rpm
 * above max_rpm, or rated_rpm without it). */
typedef struct fcsim_engine_point {
    double rpm, nm;
    double fuel_g_per_h;
    double bsfc_g_per_kwh;
    double full_load_nm;
    double motoring_nm;  /* <= 0: table column or FMEP law */
    unsigned flags;
} fcsim_engine_point;

/* Evaluate one point; FCSIM_OK, or FCSIM_EARG (NULL argument, rpm or nm
 * not finite; *out untouched). */
fcsim_status fcsim_engine_map_point(const fcsim_engine_map *map, double rpm,
                                    double nm, fcsim_engine_point *out);

/* Called once per point; non-zero stops the reading (FCSIM_ESTOPPED). */
typedef int (*fcsim_engine_point_fn)(void *user,
                                     const fcsim_engine_point *point);

/* Read a CSV of points (columns speed_rpm and torque_nm, or VECTO's
 * `engine speed [rpm]`, `torque [Nm]`) and evaluate each: the whole file
 * is read and checked before the first call, so an input error gives no
 * call.  on_point may be NULL: the file is then only read and checked.
 * FCSIM_OK; FCSIM_EINPUT, FCSIM_EIO (with the file's path and line);
 * FCSIM_ENOMEM; FCSIM_ESTOPPED (on_point returned non-zero: err has the
 * path and the line of that point); FCSIM_EARG (map or path NULL). */
fcsim_status fcsim_engine_map_points(const fcsim_engine_map *map,
                                     const char *path,
                                     fcsim_engine_point_fn on_point,
                                     void *user, fcsim_error *err);

/* ------------------------------------------------------------------ */
/* Physics report of a vehicle (`fcsim check`)                          */
/* ------------------------------------------------------------------ */

/* What an engineer checks before trusting a data set (docs/model.md
 * v2.5).  "The map" is the run's g/h fuel grid (a bsfc map converted,
 * with its 0 Nm idle row); values between nodes are bilinear as in a
 * run.  A figure that is not defined for the vehicle is NaN (the reason
 * is given with the field). */
typedef struct fcsim_vehicle_figures {
    double idle_rpm, rated_rpm;     /* [engine] idle_rpm, rated_rpm         */
    double lhv_mj_per_kg;           /* [fuel] lhv_mj_per_kg                 */
    double marginal_limit;          /* [engine] max_marginal_efficiency     */
    double bsfc_floor_g_per_kwh;    /* [engine] min_bsfc_g_per_kwh          */
    /* Lowest BSFC at a map node (a scattered map: point) with
     * 0 < T <= full load at its speed (NaN: no such node). */
    double bsfc_min_g_per_kwh, bsfc_min_rpm, bsfc_min_nm;
    /* Largest marginal brake efficiency (T2 - T1) w / ((F2 - F1) LHV/3600)
     * over the cell pairs 0 <= T1 < T2 with F2 > F1 (NaN: none); for a
     * scattered map w / (b LHV/3600) over the fired triangles with plane
     * slope b = dF/dT > 0, at the triangle's highest fired speed, T1..T2
     * its fired torque range (docs/model.md v2.5). */
    double marginal_max, marginal_max_rpm, marginal_max_nm1,
        marginal_max_nm2;
    double idle_fuel_g_per_h, idle_fuel_l_per_h;   /* map at idle, 0 Nm    */
    double rated_fuel_g_per_h, rated_fuel_l_per_h; /* map at rated, 0 Nm   */
    /* Friction the map implies: the brake-torque intercept (Nm, < 0) of
     * the Willans line through the map's first two torque nodes >= 0 at
     * idle and at rated speed (NaN if the fuel does not rise there), and
     * as FMEP = -4 pi T / V_d (kPa; NaN without [engine] displacement_cc). */
    double displacement_cc;         /* NaN when not given                   */
    double willans_idle_nm, willans_rated_nm;
    double willans_idle_kpa, willans_rated_kpa;
    /* The motoring curve (fuel cut) at idle and rated, and its FMEP (NaN
     * without displacement_cc). */
    double motoring_idle_nm, motoring_rated_nm;
    double motoring_idle_kpa, motoring_rated_kpa;
    /* Marginal efficiency of the run's fuel ramp from the motoring torque
     * (0 g/h) to 0 Nm: -T_mot w / (F(n, 0) LHV / 3600) (NaN: no fuel). */
    double ramp_idle, ramp_rated;
    /* Converter stall with the turbine held: the speed where full-load
     * torque equals the pump torque mp(0) factor (n/1000)^2 (bracketed
     * between full-load nodes, refined to 1e-12 relative), the engine
     * (pump) torque there and the turbine torque mu(0) times it.  NaN:
     * the converter absorbs more than full load from the lowest full-load
     * speed on, or less up to max_rpm. */
    double stall_rpm, stall_pump_nm, stall_turbine_nm;
    /* The lowest speed ratio nu >= 0 at which the held pump torque
     * mp(nu) n^2 (turbine speed fixed, nu = n_t/n) starts to fall as the
     * pump speeds up, 2 mp < nu mp' on the table's linear segments, or
     * beyond the last row when its mp (held there) is negative; up to it
     * the engine-speed solve has one root (docs/model.md 7).  +inf: none. */
    double held_unique_nu;
    /* Work pump: delivered flow D n eta_v / 1000 at idle and rated; lift
     * pressure (NaN without [hydraulics] lift_area_cm2) and the pump shaft
     * torque it needs, dp D / (2 pi eta_hm) (NaN without a lift area). */
    double pump_flow_idle_l_per_min, pump_flow_rated_l_per_min;
    double standby_pressure_bar, lift_pressure_bar, lift_pump_torque_nm;
    /* 1: the map is scattered points, triangulated (read linearly in its
     * triangles); 0: a grid (bilinear). */
    int map_triangulated;
} fcsim_vehicle_figures;

typedef struct fcsim_report fcsim_report;

/* The physics report of a vehicle: fcsim_vehicle_check first (a first-
 * law violation is its error), then the figures and the warnings -- text
 * lines "PATH:LINE: fuel map: ..." (PATH: alone where no line applies)
 * for: a marginal brake efficiency above [engine]
 * max_marginal_efficiency, a BSFC below [engine] min_bsfc_g_per_kwh at a
 * node within full load, fuel that does not rise with torque, a motoring
 * ramp above the limit; each names the worst cell of its speed row and
 * how many cells of the row have the finding (a scattered map: the worst
 * triangle or point of the map, its CSV lines, and how many).  A program decides how to
 * show them (the library never prints).  Returns FCSIM_OK (*out owns the
 * report, free with fcsim_report_free), FCSIM_EINPUT (as
 * fcsim_vehicle_check), FCSIM_ENOMEM, FCSIM_EARG (NULL vehicle or out);
 * on failure *out is NULL.  Reads the vehicle only. */
fcsim_status fcsim_vehicle_report(const fcsim_vehicle *vehicle,
                                  fcsim_report **out, fcsim_error *err);

/* The figures; NULL for a NULL report.  Owned by the report. */
const fcsim_vehicle_figures *fcsim_report_figures(const fcsim_report *report);

/* Number of warnings (0 for NULL), and the i-th one (NULL past the end);
 * the strings are owned by the report. */
size_t fcsim_report_warning_count(const fcsim_report *report);
const char *fcsim_report_warning(const fcsim_report *report, size_t i);

void fcsim_report_free(fcsim_report *report);

/* ------------------------------------------------------------------ */
/* Plots (SVG)                                                          */
/* ------------------------------------------------------------------ */

/* Collects the steps of a run (or of a per-step CSV) and writes one
 * self-contained SVG (docs/plots.md): (a) speed, (b) engine and turbine
 * speed, (c) power split, (d) cumulative fuel over a shared time axis;
 * with a vehicle also (e) the engine map (BSFC contours, full load, the
 * time spent at each operating point); (f) the energy audit.  Memory is
 * bounded whatever the number of steps: each series keeps the minimum and
 * maximum of at most 1024 buckets of consecutive steps (at most 2048
 * points per series); the operating points go into a 48 x 30 histogram.
 * Same steps, same bytes: numbers are formatted without the locale. */
typedef struct fcsim_plot fcsim_plot;

/* A collector for the steps with from_s < time_s <= to_s (NaN: no limit;
 * from_s < to_s otherwise).  vehicle may be NULL: no engine-map chart,
 * and the schema's defaults of fuel.density_kg_per_l and
 * fuel.lhv_mj_per_kg (fcsim_param_find); else its tables
 * and fuel data are copied (it may be freed afterwards).  FCSIM_OK,
 * FCSIM_EINPUT (the vehicle fails fcsim_vehicle_check), FCSIM_ENOMEM,
 * FCSIM_EARG (bad window).  Free with fcsim_plot_free. */
fcsim_status fcsim_plot_new(const fcsim_vehicle *vehicle, double from_s,
                            double to_s, fcsim_plot **out, fcsim_error *err);

/* A collector with a lead window, the default of `fcsim plot`: when the
 * steps span more than long_s seconds, the time-series panels show only
 * the first lead_s seconds, (start, start + lead_s] with start the first
 * step's time minus its duration (as below), and an
 * overview panel above them shows the whole run's vehicle speed
 * (per-column envelope and mean) with that window shaded; the heading's
 * totals, the engine map and the audit are the window's (the summary
 * passed to fcsim_plot_write is then not used).  Steps spanning at most
 * long_s seconds, or whose window holds no step, are drawn whole: the
 * same bytes as a collector from fcsim_plot_new without a window.  lead_s > 0 and long_s >= 0, finite;
 * else FCSIM_EARG.  Otherwise as fcsim_plot_new (it collects the steps
 * twice, in twice its memory). */
fcsim_status fcsim_plot_new_lead(const fcsim_vehicle *vehicle, double lead_s,
                                 double long_s, fcsim_plot **out,
                                 fcsim_error *err);

/* Add one step (an fcsim_step_fn: pass the plot as `user`).  Always
 * returns 0.  Steps whose time does not increase are ignored.  A step's
 * duration is the time since the previous step; the first step's is the
 * second's (1 s when there is only one), but at most its own time when
 * that is >= 0 (the run does not start before 0). */
int fcsim_plot_step(void *plot, const fcsim_step *step);

/* Write the SVG through `emit`.  title: plain text for the heading (may be
 * NULL).  summary: the run's summary (the same steps without a window)
 * for the heading's totals and the energy audit, or NULL to integrate
 * them from the steps.  FCSIM_OK, FCSIM_EINPUT (no step in the window),
 * FCSIM_ENOMEM, FCSIM_ESTOPPED (emit returned non-zero), FCSIM_EARG. */
fcsim_status fcsim_plot_write(fcsim_plot *plot, const char *title,
                              const fcsim_summary *summary,
                              fcsim_emit_fn emit, void *user,
                              fcsim_error *err);

void fcsim_plot_free(fcsim_plot *plot);

/* The compare plot (docs/plots.md): run `cycle`, and for each channel
 * fcsim_compare compares, one panel of the measured and the simulated
 * values over time and beneath it one of the error (simulated - measured),
 * the phases of fcsim_phase (drive, lift, idle, brake) shaded as
 * background bands, and lag_steps (as fcsim_compare's) stated under the
 * title.  Only the compared intervals ending in (from_s, to_s] (NaN: no
 * limit; from_s < to_s otherwise) are drawn; more than 908 of them are
 * drawn as per-pixel min/max envelopes with the mean line.  title: plain
 * text (may be NULL).  Same inputs, same bytes.  Returns FCSIM_OK,
 * fcsim_compare's errors, FCSIM_EINPUT (no interval in the window),
 * FCSIM_ENOMEM, FCSIM_ESTOPPED (emit returned non-zero), FCSIM_EARG. */
fcsim_status fcsim_compare_plot(const fcsim_vehicle *vehicle,
                                const fcsim_cycle *cycle, long lag_steps,
                                double from_s, double to_s, const char *title,
                                fcsim_emit_fn emit, void *user,
                                fcsim_error *err);

#ifdef __cplusplus
}
#endif

#endif /* FCSIM_H */
