/* vdi2198.c -- VDI 2198-style fuel-consumption cycle for counterbalance
 * trucks: a lap A -> B -> A of lifts, reverse-out turns and forward legs,
 * repeated; docs/cycles.md states what the standard fixes and what the
 * defaults choose. */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "fcsim.h"
#include "num.h"

struct fcsim_vdi2198 {
#define FCSIM_VDI(name, opt, def, lo, hi, unit, help) double name;
#include "vdi2198.def"
#undef FCSIM_VDI
};

enum {
#define FCSIM_VDI(name, opt, def, lo, hi, unit, help) VDI_##name,
#include "vdi2198.def"
#undef FCSIM_VDI
    N_VDI
};

static const fcsim_param_info vdi_info[N_VDI] = {
#define FCSIM_VDI(name, opt, def, lo, hi, unit, help)                        \
    {"vdi2198", opt, FCSIM_PARAM_DEFAULT, def, lo, hi, 0, 0, unit, help},
#include "vdi2198.def"
#undef FCSIM_VDI
};

static double *vdi_slot(fcsim_vdi2198 *p, int i)
{
    static const size_t offsets[N_VDI] = {
#define FCSIM_VDI(name, opt, def, lo, hi, unit, help)                        \
    offsetof(fcsim_vdi2198, name),
#include "vdi2198.def"
#undef FCSIM_VDI
    };
    return (double *)(void *)((char *)p + offsets[i]);
}

static double vdi_get(const fcsim_vdi2198 *p, int i)
{
    return *vdi_slot((fcsim_vdi2198 *)(void *)(size_t)p, i);
}

size_t fcsim_vdi2198_option_count(void) { return N_VDI; }

const fcsim_param_info *fcsim_vdi2198_option(size_t i)
{
    return i < N_VDI ? &vdi_info[i] : NULL;
}

fcsim_status fcsim_vdi2198_new(fcsim_vdi2198 **out)
{
    fcsim_vdi2198 *p;
    int i;
    if (!out)
        return FCSIM_EARG;
    *out = NULL;
    p = malloc(sizeof *p);
    if (!p)
        return FCSIM_ENOMEM;
    for (i = 0; i < N_VDI; i++)
        *vdi_slot(p, i) = vdi_info[i].default_value;
    *out = p;
    return FCSIM_OK;
}

void fcsim_vdi2198_free(fcsim_vdi2198 *p) { free(p); }

fcsim_status fcsim_vdi2198_set(fcsim_vdi2198 *p, const char *option,
                               const char *value, fcsim_error *err)
{
    fcsim_error local;
    double x;
    num_result r;
    int i;
    if (!err)
        err = &local;
    if (!p || !option || !value)
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_vdi2198_set: NULL argument");
    for (i = 0; i < N_VDI; i++)
        if (strcmp(vdi_info[i].key, option) == 0)
            break;
    if (i == N_VDI)
        return err_set(err, FCSIM_EINPUT, NULL, 0, 0,
                       "unknown cycle option '--%s'", option);
    r = num_parse(value, strlen(value), &x);
    if (r != NUM_OK)
        return err_set(err, FCSIM_EINPUT, NULL, 0, 0, "--%s '%.40s' %s",
                       option, value, num_result_text(r));
    if (x < vdi_info[i].lo || x > vdi_info[i].hi)
        return err_set(err, FCSIM_EINPUT, NULL, 0, 0,
                       "--%s %g is out of range [%g, %g] %s (%s)", option, x,
                       vdi_info[i].lo, vdi_info[i].hi, vdi_info[i].unit,
                       vdi_info[i].help);
    *vdi_slot(p, i) = x;
    return FCSIM_OK;
}

/* ------------------------------------------------------------------ */
/* Planning a lap                                                       */
/* ------------------------------------------------------------------ */

/* A run of steps with linear speed from v0 to v1 (m/s). */
typedef struct phase {
    long steps;
    double v0, v1;
    char gear;
    double lift;  /* m/s */
    double steer;
} phase;

#define MAX_PHASES 32

typedef struct lap {
    phase ph[MAX_PHASES];
    int n;
    long steps;     /* all phases */
    double meters;
} lap;

static long whole_steps(double seconds, double dt)
{
    return lround(seconds / dt);
}

static void add(lap *l, long steps, double v0, double v1, char gear,
                double lift, double steer)
{
    phase *p;
    if (steps <= 0)
        return;
    p = &l->ph[l->n++];
    p->steps = steps;
    p->v0 = v0;
    p->v1 = v1;
    p->gear = gear;
    p->lift = lift;
    p->steer = steer;
    l->steps += steps;
}

/* A trapezoidal (or triangular) move of d metres whose phases last whole
 * steps; the peak speed is adjusted so the distance is exact. */
static void add_move(lap *l, double d, double vmax, double acc, double dec,
                     double dt, char gear, double steer)
{
    double ramps = vmax * vmax / (2 * acc) + vmax * vmax / (2 * dec);
    double ta, td, tc = 0, v;
    long na, nd, nc;
    if (ramps > d) {
        double vpk = sqrt(2 * d * acc * dec / (acc + dec));
        ta = vpk / acc;
        td = vpk / dec;
    } else {
        ta = vmax / acc;
        td = vmax / dec;
        tc = (d - ramps) / vmax;
    }
    na = whole_steps(ta, dt);
    nd = whole_steps(td, dt);
    nc = whole_steps(tc, dt);
    if (na < 1)
        na = 1;
    if (nd < 1)
        nd = 1;
    v = d / (dt * ((double)na / 2 + (double)nc + (double)nd / 2));
    add(l, na, 0, v, gear, 0, steer);
    add(l, nc, v, v, gear, 0, steer);
    add(l, nd, v, 0, gear, 0, steer);
    l->meters += d;
}

/* Lift (speed > 0) or lower over `stroke` metres in whole steps. */
static void add_lift(lap *l, double stroke, double speed, double dt, int up)
{
    long n = whole_steps(stroke / speed, dt);
    if (n < 1)
        n = 1;
    add(l, n, 0, 0, 'N', (up ? 1 : -1) * stroke / ((double)n * dt), 0);
}

/* One station visit: lift, pause, lower, dwell, reverse out, shuttle,
 * forward to the other station. */
static void add_station(lap *l, const fcsim_vdi2198 *p, long extra_dwell)
{
    double dt = p->dt_s, stroke = p->lift_m - p->travel_height_m;
    add_lift(l, stroke, p->lift_mps, dt, 1);
    add(l, whole_steps(p->dwell_top_s, dt), 0, 0, 'N', 0, 0);
    add_lift(l, stroke, p->lower_mps, dt, 0);
    add(l, whole_steps(p->dwell_s, dt) + extra_dwell, 0, 0, 'N', 0, 0);
    add_move(l, p->reverse_m, p->rev_kmh / 3.6, p->rev_accel, p->rev_decel,
             dt, 'R', p->steer_reverse);
    add(l, whole_steps(p->shuttle_s, dt), 0, 0, 'N', 0, 0);
    add_move(l, p->track_m - p->offset_m, p->fwd_kmh / 3.6, p->fwd_accel,
             p->fwd_decel, dt, 'F', p->steer_forward);
}

/* Plan a lap that lasts exactly 3600/cycles_per_hour; 0 or -1. */
static int plan_lap(const fcsim_vdi2198 *p, lap *l, fcsim_error *err)
{
    double lap_s = 3600 / p->cycles_per_hour, dt = p->dt_s;
    long want = whole_steps(lap_s, dt), spare;
    if (fabs((double)want * dt - lap_s) > 1e-9 * lap_s)
        return err_set(err, FCSIM_EINPUT, "--dt-s", 0, 0,
                       "the lap time %g s is not a whole number of %g s "
                       "steps; choose a dt-s that divides it",
                       lap_s, dt),
               -1;
    if (!(p->lift_m > p->travel_height_m))
        return err_set(err, FCSIM_EINPUT, "--lift-m", 0, 0,
                       "lift-m (%g) must be above travel-height-m (%g)",
                       p->lift_m, p->travel_height_m),
               -1;
    if (!(p->track_m - p->offset_m >= 0.1))
        return err_set(err, FCSIM_EINPUT, "--offset-m", 0, 0,
                       "offset-m (%g) leaves no forward leg of track-m (%g)",
                       p->offset_m, p->track_m),
               -1;
    memset(l, 0, sizeof *l);
    add_station(l, p, 0);
    add_station(l, p, 0);
    spare = want - l->steps;
    if (spare < 0)
        return err_set(err, FCSIM_EINPUT, "fcsim cycle vdi2198", 0, 0,
                       "one lap needs %.1f s with these speeds, more than "
                       "the %.1f s that %g cycles per hour allow; raise the "
                       "speeds or lower cycles-per-hour",
                       (double)l->steps * dt, lap_s, p->cycles_per_hour),
               -1;
    memset(l, 0, sizeof *l);
    add_station(l, p, spare / 2);
    add_station(l, p, spare - spare / 2);
    return 0;
}

/* ------------------------------------------------------------------ */
/* Writing                                                              */
/* ------------------------------------------------------------------ */

typedef struct writer {
    fcsim_emit_fn emit;
    void *user;
    int stopped;
} writer;

static void put(writer *w, const char *s, size_t n)
{
    if (!w->stopped && w->emit(w->user, s, n) != 0)
        w->stopped = 1;
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void putf(writer *w, const char *fmt, ...)
{
    char buf[1024];
    int n;
    va_list ap;
    va_start(ap, fmt);
    n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n > 0)
        put(w, buf, (size_t)n < sizeof buf ? (size_t)n : sizeof buf - 1);
}

static void write_header(writer *w, const fcsim_vdi2198 *p, const lap *l,
                         long total)
{
    int i;
    putf(w, "# VDI 2198-style fuel-consumption cycle for counterbalance "
            "trucks, written by fcsim %s.\n", FCSIM_VERSION);
    putf(w, "# Not an official trace: VDI 2198 fixes the sequence (lift the "
            "rated load at A, lower, reverse out and\n# turn, drive to B, lift "
            "and lower, return), the station spacing, the lift height and "
            "the laps per hour,\n# not the speeds; docs/cycles.md gives the "
            "choices.  Regenerate with:\n# fcsim cycle vdi2198");
    for (i = 0; i < N_VDI; i++)
        putf(w, "%s--%s %g", i % 4 == 3 ? " \\\n#   " : " ", vdi_info[i].key,
             vdi_get(p, i));
    putf(w, "\n# Lap: %.3f s, %.3f m driven; %ld rows of %g s.\n",
         (double)l->steps * p->dt_s, l->meters, total + 1, p->dt_s);
    put(w, "time_s,speed_kmh,gear,lift_mps,steer\n", 37);
}

static void write_row(writer *w, double t, double v, char gear, double lift,
                      double steer)
{
    char a[NUM_FIXED_MAX + 1], b[NUM_FIXED_MAX + 1], c[NUM_FIXED_MAX + 1],
        d[NUM_FIXED_MAX + 1];
    a[num_fixed(a, t, 3)] = '\0';
    b[num_fixed(b, v * 3.6, 6)] = '\0';
    c[num_fixed(c, lift, 4)] = '\0';
    d[num_fixed(d, steer, 2)] = '\0';
    putf(w, "%s,%s,%c,%s,%s\n", a, b, gear, c, d);
}

fcsim_status fcsim_vdi2198_write(const fcsim_vdi2198 *p, fcsim_emit_fn emit,
                                 void *user, fcsim_error *err)
{
    fcsim_error local;
    writer w;
    lap l;
    long total, k = 0;
    if (!err)
        err = &local;
    if (!p || !emit)
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_vdi2198_write: NULL argument");
    if (plan_lap(p, &l, err) < 0)
        return FCSIM_EINPUT;
    total = whole_steps(p->duration_s, p->dt_s);
    if (fabs((double)total * p->dt_s - p->duration_s) > 1e-9 * p->duration_s)
        return err_set(err, FCSIM_EINPUT, "--duration-s", 0, 0,
                       "duration-s %g is not a whole number of %g s steps",
                       p->duration_s, p->dt_s);
    w.emit = emit;
    w.user = user;
    w.stopped = 0;
    write_header(&w, p, &l, total);
    write_row(&w, 0, 0, 'N', 0, 0);
    while (k < total && !w.stopped) {
        int i;
        for (i = 0; i < l.n && k < total; i++) {
            const phase *ph = &l.ph[i];
            long s;
            for (s = 1; s <= ph->steps && k < total; s++) {
                double f = (double)s / (double)ph->steps;
                k++;
                write_row(&w, (double)k * p->dt_s,
                          ph->v0 + f * (ph->v1 - ph->v0), ph->gear, ph->lift,
                          ph->steer);
            }
        }
    }
    if (w.stopped)
        return err_set(err, FCSIM_ESTOPPED, NULL, 0, 0,
                       "writing the cycle was stopped by its output callback");
    return FCSIM_OK;
}
