/* fuzz_common.c -- shared checks of the fuzz harnesses. */
#include "fuzz_common.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void fuzz_fail(const char *what, const char *file, int line)
{
    fprintf(stderr, "FUZZ_CHECK failed: %s (%s:%d)\n", what, file, line);
    abort();
}

char *fuzz_strndup(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (!d)
        abort();
    if (n)
        memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

void fuzz_one_file(fcsim_memfs *fs, fcsim_memfile *f, const char *path,
                   const uint8_t *data, size_t size)
{
    f->path = path;
    f->data = (const char *)data;
    f->len = size;
    fs->files = f;
    fs->count = 1;
}

void fuzz_check_error(const fcsim_error *e, fcsim_status st)
{
    FUZZ_CHECK(st != FCSIM_OK);
    FUZZ_CHECK(e->status == st);
    FUZZ_CHECK(memchr(e->path, '\0', sizeof e->path) != NULL);
    FUZZ_CHECK(memchr(e->message, '\0', sizeof e->message) != NULL);
    FUZZ_CHECK(memchr(e->text, '\0', sizeof e->text) != NULL);
    FUZZ_CHECK(e->message[0] != '\0');
    FUZZ_CHECK(e->text[0] != '\0');
    FUZZ_CHECK(e->line >= 0 && e->col >= 0);
    FUZZ_CHECK(e->line > 0 || e->col == 0);
    FUZZ_CHECK(strlen(fcsim_status_name(st)) > 0);
}

size_t fuzz_split(const char *data, size_t size, const char **part,
                  size_t *len, size_t max)
{
    size_t i, n = 0, start = 0, pos = 0;
    for (i = 0; i < max; i++) {
        part[i] = "";
        len[i] = 0;
    }
    while (pos <= size && n < max) {
        const char *nl = pos < size ? memchr(data + pos, '\n', size - pos)
                                    : NULL;
        size_t end = nl ? (size_t)(nl - data) : size; /* this line's end */
        size_t ll = end - pos;
        if (n + 1 < max && ll >= 2 && data[pos] == '%' && data[pos + 1] == '%' &&
            (ll == 2 || (ll == 3 && data[pos + 2] == '\r'))) {
            part[n] = data + start;
            len[n] = pos - start;
            n++;
            start = nl ? end + 1 : size;
        }
        if (!nl)
            break;
        pos = end + 1;
    }
    if (n < max) {
        part[n] = data + start;
        len[n] = size - start;
        n++;
    }
    return n;
}

/* ------------------------------------------------------------------ */
/* Formatting                                                          */
/* ------------------------------------------------------------------ */

/* Split s at ',' into at most max fields (pointers into a copy). */
static size_t split_commas(char *s, char **f, size_t max)
{
    size_t n = 0;
    for (;;) {
        char *c = strchr(s, ',');
        if (n == max)
            return n + 1; /* too many */
        f[n++] = s;
        if (!c)
            return n;
        *c = '\0';
        s = c + 1;
    }
}

/* A fixed-decimal field as num_fixed writes it. */
static void check_fixed(const char *text, double x, int decimals)
{
    char *end;
    double p, k, tol;
    if (!isfinite(x)) {
        FUZZ_CHECK(strcmp(text, "nan") == 0);
        return;
    }
    p = strtod(text, &end);
    FUZZ_CHECK(end != text && *end == '\0');
    FUZZ_CHECK(text[0] != '-' || p < 0); /* never "-0.000" */
    if (strchr(text, 'e'))
        k = decimals > 6 ? 6 : decimals, tol = 0.51 * pow(10, -k) * fabs(x);
    else
        tol = 0.51 * pow(10, -decimals) + 1e-15 * fabs(x);
    if (isinf(p) && fabs(x) > 1.7e308)
        return; /* "%.*e" rounded past DBL_MAX: reads back as inf */
    if (!(fabs(p - x) <= tol))
        fprintf(stderr, "fixed field '%s' (%d decimals) for %.17g\n", text,
                decimals, x);
    FUZZ_CHECK(fabs(p - x) <= tol);
}

/* snprintf semantics: the needed length, a full copy, a truncated copy. */
typedef size_t (*fmt_fn)(char *buf, size_t size, const void *obj, int a,
                         int b);

static char *format_all(fmt_fn fn, const void *obj, int a, int b)
{
    size_t n = fn(NULL, 0, obj, a, b), m, half;
    char *buf = malloc(n + 1), *cut;
    char one[1] = {'x'};
    if (!buf)
        abort();
    memset(buf, 'x', n + 1);
    m = fn(buf, n + 1, obj, a, b);
    FUZZ_CHECK(m == n);
    FUZZ_CHECK(buf[n] == '\0' && strlen(buf) == n);
    half = n / 2 + 1;
    cut = malloc(half);
    if (!cut)
        abort();
    FUZZ_CHECK(fn(cut, half, obj, a, b) == n);
    FUZZ_CHECK(cut[half - 1] == '\0');
    FUZZ_CHECK(memcmp(cut, buf, half - 1) == 0);
    free(cut);
    if (n % 8 == 0) /* sometimes: the one-byte buffer */
        FUZZ_CHECK(fn(one, 1, obj, a, b) == n && one[0] == '\0');
    return buf;
}

static size_t fmt_step(char *buf, size_t size, const void *obj, int a, int b)
{
    (void)a;
    (void)b;
    return fcsim_format_step(buf, size, obj);
}

static size_t fmt_summary(char *buf, size_t size, const void *obj, int a,
                          int b)
{
    return fcsim_format_summary(buf, size, obj, (fcsim_format)a, b);
}

void fuzz_check_step_format(const fcsim_step *s)
{
    /* written out here, not taken from src/io/stepcols.h: an oracle */
    static const char *const modes[] = {"stop",  "stall",   "drive",
                                        "creep", "brake",   "neutral",
                                        "reverse"};
    static const char *const flag_names[] = {
        "overload", "overspeed",        "neutral", "lift",
        "relief",   "map_extrapolated", "plugging"};
    const double v[] = {s->time_s,           s->speed_kmh,
                        s->accel_mps2,       s->distance_m,
                        0,                   0,
                        s->wheel_force_n,    s->wheel_kw,
                        s->turbine_rpm,      s->turbine_torque_nm,
                        s->speed_ratio,      s->engine_rpm,
                        s->pump_torque_nm,   s->hydraulic_kw,
                        s->aux_kw,           s->engine_torque_nm,
                        s->engine_kw,        s->fuel_g_per_h,
                        s->fuel_g};
    static const int dec[] = {3, 4, 4, 3, 0, 0, 2, 4, 2, 3,
                              5, 2, 3, 4, 4, 3, 4, 3, 5};
    char *line = format_all(fmt_step, s, 0, 0), *f[21], flags[128];
    size_t n = strlen(line), nf, i;
    unsigned mode = (unsigned)s->mode, k;
    char hdr[1024];
    size_t hn = fcsim_format_step_header(hdr, sizeof hdr);
    FUZZ_CHECK(hn < sizeof hdr && hn > 0 && hdr[hn - 1] == '\n');
    FUZZ_CHECK(n > 0 && line[n - 1] == '\n');
    line[n - 1] = '\0';
    if (s->gear == ',' || s->gear == '\n' || s->gear == '\0') {
        free(line);
        return;
    }
    nf = split_commas(line, f, 20);
    FUZZ_CHECK(nf == 20);
    for (i = 0; i < 19; i++)
        if (i != 4 && i != 5)
            check_fixed(f[i], v[i], dec[i]);
    FUZZ_CHECK(f[4][0] == s->gear && f[4][1] == '\0');
    FUZZ_CHECK(strcmp(f[5], modes[mode < 7 ? mode : 0]) == 0);
    flags[0] = '\0';
    for (k = 0; k < 7; k++)
        if (s->flags & (1u << k)) {
            if (flags[0])
                strcat(flags, "|");
            strcat(flags, flag_names[k]);
        }
    FUZZ_CHECK(strcmp(f[19], flags) == 0);
    free(line);
}

typedef struct named {
    const char *name;
    double value;
} named;

#define N_SUMMARY 38

static void summary_values(const fcsim_summary *s, named out[N_SUMMARY])
{
    const fcsim_energy *e = &s->energy_kj;
    const named t[N_SUMMARY] = {
        {"duration_s", s->duration_s},
        {"distance_km", s->distance_km},
        {"fuel_g", s->fuel_g},
        {"fuel_l", s->fuel_l},
        {"fuel_l_per_h", s->fuel_l_per_h},
        {"fuel_l_per_100km", s->fuel_l_per_100km},
        {"mean_engine_kw", s->mean_engine_kw},
        {"intervals", (double)s->intervals},
        {"overload_steps", (double)s->overload_steps},
        {"overspeed_steps", (double)s->overspeed_steps},
        {"neutral_traction_steps", (double)s->neutral_traction_steps},
        {"lift_limited_steps", (double)s->lift_limited_steps},
        {"relief_limited_steps", (double)s->relief_limited_steps},
        {"infeasible_steps", (double)s->infeasible_steps},
        {"first_infeasible_s", s->first_infeasible_s},
        {"map_extrapolated_steps", (double)s->map_extrapolated_steps},
        {"plugging_steps", (double)s->plugging_steps},
        {"engine_work_per_fuel_pct",
         e->fuel > 0 ? 100 * e->engine_work / e->fuel : NAN},
        {"peak_engine_rpm", s->peak_engine_rpm},
        {"wheel_traction", e->wheel_traction},
        {"unmet_traction", e->unmet_traction},
        {"brake", e->brake},
        {"rolling", e->rolling},
        {"aero", e->aero},
        {"grade", e->grade},
        {"towing", e->towing},
        {"kinetic", e->kinetic},
        {"creep_brake", e->creep_brake},
        {"driveline_loss", e->driveline_loss},
        {"converter_loss", e->converter_loss},
        {"hydraulic", e->hydraulic},
        {"auxiliaries", e->auxiliaries},
        {"engine_inertia", e->engine_inertia},
        {"engine_work", e->engine_work},
        {"fuel", e->fuel},
        {"engine_losses", e->engine_losses},
        {"friction_brakes", e->friction_brakes},
        {"reversal", e->reversal}};
    memcpy(out, t, sizeof t);
}

/* A shortest-form number (or its NaN spelling) read back exactly. */
static void check_exact(const char *text, size_t len, double x,
                        const char *nan_text)
{
    char buf[64], *end;
    double p;
    FUZZ_CHECK(len < sizeof buf);
    memcpy(buf, text, len);
    buf[len] = '\0';
    if (!isfinite(x)) {
        FUZZ_CHECK(strcmp(buf, nan_text) == 0);
        return;
    }
    p = strtod(buf, &end);
    FUZZ_CHECK(end != buf && *end == '\0');
    FUZZ_CHECK(p == x);
}

void fuzz_check_summary_format(const fcsim_summary *s)
{
    named v[N_SUMMARY];
    char *text, *json, *csv, *csv_body, *nl, *h[N_SUMMARY + 1],
        *r[N_SUMMARY + 1];
    size_t i, nh, nr;
    summary_values(s, v);

    text = format_all(fmt_summary, s, FCSIM_FORMAT_TEXT, 0);
    FUZZ_CHECK(strlen(text) > 0);
    free(text);

    json = format_all(fmt_summary, s, FCSIM_FORMAT_JSON, 0);
    FUZZ_CHECK(json[0] == '{');
    FUZZ_CHECK(strstr(json, "nan") == NULL);
    for (i = 0; i < N_SUMMARY; i++) {
        char key[64];
        const char *at, *p;
        snprintf(key, sizeof key, "\"%s\": ", v[i].name);
        at = strstr(json, key);
        FUZZ_CHECK(at != NULL);
        at += strlen(key);
        p = at + strcspn(at, ",\n");
        check_exact(at, (size_t)(p - at), v[i].value, "null");
    }
    free(json);

    csv = format_all(fmt_summary, s, FCSIM_FORMAT_CSV, 1);
    csv_body = format_all(fmt_summary, s, FCSIM_FORMAT_CSV, 0);
    nl = strchr(csv, '\n');
    FUZZ_CHECK(nl != NULL);
    FUZZ_CHECK(strcmp(nl + 1, csv_body) == 0);
    free(csv_body);
    *nl = '\0';
    FUZZ_CHECK(nl[1] != '\0' && nl[strlen(nl + 1)] == '\n');
    nl[strlen(nl + 1)] = '\0';
    nh = split_commas(csv, h, N_SUMMARY);
    nr = split_commas(nl + 1, r, N_SUMMARY);
    FUZZ_CHECK(nh == N_SUMMARY && nr == N_SUMMARY);
    for (i = 0; i < N_SUMMARY; i++) {
        const char *name = strncmp(h[i], "energy_kj.", 10) == 0 ? h[i] + 10
                                                                : h[i];
        size_t k;
        for (k = 0; k < N_SUMMARY; k++)
            if (strcmp(v[k].name, name) == 0)
                break;
        FUZZ_CHECK(k < N_SUMMARY);
        check_exact(r[i], strlen(r[i]), v[k].value, "");
    }
    free(csv);
}

/* ------------------------------------------------------------------ */
/* Runs                                                                */
/* ------------------------------------------------------------------ */

typedef struct step_ctx {
    size_t n;
    double t, dist, fuel;
    int deep;
} step_ctx;

static int on_step(void *user, const fcsim_step *s)
{
    step_ctx *c = user;
    FUZZ_CHECK(isfinite(s->time_s));
    FUZZ_CHECK(isfinite(s->speed_kmh));
    FUZZ_CHECK(isfinite(s->accel_mps2));
    FUZZ_CHECK(isfinite(s->distance_m));
    FUZZ_CHECK(isfinite(s->wheel_force_n));
    FUZZ_CHECK(isfinite(s->wheel_kw));
    FUZZ_CHECK(isfinite(s->turbine_rpm));
    FUZZ_CHECK(isfinite(s->turbine_torque_nm));
    FUZZ_CHECK(isfinite(s->speed_ratio));
    FUZZ_CHECK(isfinite(s->engine_rpm));
    FUZZ_CHECK(isfinite(s->pump_torque_nm));
    FUZZ_CHECK(isfinite(s->hydraulic_kw));
    FUZZ_CHECK(isfinite(s->aux_kw));
    FUZZ_CHECK(isfinite(s->engine_torque_nm));
    FUZZ_CHECK(isfinite(s->engine_kw));
    FUZZ_CHECK(isfinite(s->fuel_g_per_h));
    FUZZ_CHECK(isfinite(s->fuel_g));
    FUZZ_CHECK(s->gear == 'F' || s->gear == 'R' || s->gear == 'N');
    FUZZ_CHECK((unsigned)s->mode <= FCSIM_MODE_REVERSE);
    FUZZ_CHECK(s->flags < 128); /* the 7 FCSIM_FLAG_* bits */
    FUZZ_CHECK((s->gear == 'N') ==
               (s->mode == FCSIM_MODE_STOP || s->mode == FCSIM_MODE_NEUTRAL));
    FUZZ_CHECK(s->speed_kmh >= 0);
    FUZZ_CHECK(s->engine_rpm > 0);
    FUZZ_CHECK(s->fuel_g_per_h >= 0);
    FUZZ_CHECK(s->distance_m >= 0 && s->fuel_g >= 0);
    if (c->n > 0) {
        FUZZ_CHECK(s->time_s > c->t);
        FUZZ_CHECK(s->distance_m >= c->dist);
        FUZZ_CHECK(s->fuel_g >= c->fuel);
    }
    c->n++;
    c->t = s->time_s;
    c->dist = s->distance_m;
    c->fuel = s->fuel_g;
    if (c->deep && (c->n <= 16 || c->n % 32 == 0)) /* the slow part */
        fuzz_check_step_format(s);
    return 0;
}

/* |lhs - rhs| within rounding of the terms' magnitudes. */
static void check_balance(const double *lhs, size_t nl, const double *rhs,
                          size_t nr)
{
    double a = 0, b = 0, scale = 0;
    size_t i;
    for (i = 0; i < nl; i++)
        a += lhs[i], scale += fabs(lhs[i]);
    for (i = 0; i < nr; i++)
        b += rhs[i], scale += fabs(rhs[i]);
    FUZZ_CHECK(fabs(a - b) <= 1e-6 * scale);
}

void fuzz_check_summary_values(const fcsim_summary *s)
{
    const fcsim_energy *e = &s->energy_kj;
    named v[N_SUMMARY];
    size_t i;
    summary_values(s, v);
    for (i = 0; i < N_SUMMARY; i++) {
        if (strcmp(v[i].name, "fuel_l_per_100km") == 0 ||
            strcmp(v[i].name, "first_infeasible_s") == 0 ||
            strcmp(v[i].name, "engine_work_per_fuel_pct") == 0)
            continue;
        if (!isfinite(v[i].value)) {
            fprintf(stderr, "summary %s = %g\n", v[i].name, v[i].value);
            FUZZ_CHECK(isfinite(v[i].value));
        }
    }
    FUZZ_CHECK(s->duration_s > 0);
    FUZZ_CHECK(s->distance_km >= 0 && s->fuel_g >= 0 && s->fuel_l >= 0);
    FUZZ_CHECK(s->fuel_l_per_h >= 0);
    FUZZ_CHECK(s->intervals >= 1);
    FUZZ_CHECK(s->infeasible_steps <= s->intervals);
    FUZZ_CHECK(s->overload_steps <= s->infeasible_steps);
    FUZZ_CHECK(s->overspeed_steps <= s->infeasible_steps);
    FUZZ_CHECK(s->neutral_traction_steps <= s->infeasible_steps);
    FUZZ_CHECK(s->lift_limited_steps <= s->infeasible_steps);
    FUZZ_CHECK(s->relief_limited_steps <= s->infeasible_steps);
    FUZZ_CHECK(s->plugging_steps <= s->infeasible_steps);
    /* the six infeasible kinds (map_extrapolated is a notice) */
    FUZZ_CHECK(s->infeasible_steps <=
               s->overload_steps + s->overspeed_steps +
                   s->neutral_traction_steps + s->lift_limited_steps +
                   s->relief_limited_steps + s->plugging_steps);
    FUZZ_CHECK((s->infeasible_steps == 0) == (isnan(s->first_infeasible_s) != 0));
    FUZZ_CHECK(isnan(s->first_infeasible_s) || isfinite(s->first_infeasible_s));
    /* "NaN when the distance is zero": a number otherwise */
    FUZZ_CHECK((s->distance_km == 0) == (isnan(s->fuel_l_per_100km) != 0));
    FUZZ_CHECK(isnan(s->fuel_l_per_100km) || isfinite(s->fuel_l_per_100km));
    {
        /* engine_work = wheel_traction + creep_brake + driveline_loss
         *   + converter_loss + hydraulic + auxiliaries + engine_inertia */
        const double l1[] = {e->engine_work};
        const double r1[] = {e->wheel_traction, e->creep_brake,
                             e->driveline_loss, e->converter_loss,
                             e->hydraulic,      e->auxiliaries,
                             e->engine_inertia};
        /* wheel_traction + unmet_traction - brake
         *   = rolling + aero + grade + towing + kinetic */
        const double l2[] = {e->wheel_traction, e->unmet_traction, -e->brake};
        const double r2[] = {e->rolling, e->aero, e->grade, e->towing,
                             e->kinetic};
        check_balance(l1, 1, r1, 7);
        check_balance(l2, 3, r2, 5);
        /* the friction brakes never return energy (docs/model.md 9) */
        FUZZ_CHECK(e->friction_brakes >=
                   -1e-9 * (fabs(e->brake) + fabs(e->creep_brake)) - 1e-9);
    }
}

void fuzz_run_checked(const fcsim_vehicle *vehicle, const fcsim_cycle *cycle,
                      int deep)
{
    step_ctx c;
    fcsim_summary s, quick;
    fcsim_error err, err2;
    fcsim_status st;
    memset(&c, 0, sizeof c);
    c.deep = deep;
    memset(&err, 0, sizeof err);
    memset(&err2, 0, sizeof err2);
    memset(&s, 0, sizeof s);
    memset(&quick, 0, sizeof quick);
    st = fcsim_run(vehicle, cycle, on_step, &c, &s, &err);
    /* without a step callback the loop takes shortcuts (a repeated
     * standing interval books its audit only): the same status, error
     * and summary, bit for bit */
    FUZZ_CHECK(fcsim_run(vehicle, cycle, NULL, NULL, &quick, &err2) == st);
    FUZZ_CHECK(memcmp(&s, &quick, sizeof s) == 0);
    FUZZ_CHECK(st == FCSIM_OK || (err2.line == err.line &&
                                  strcmp(err2.message, err.message) == 0));
    if (st != FCSIM_OK) {
        FUZZ_CHECK(st == FCSIM_EINPUT);
        fuzz_check_error(&err, st);
        return;
    }
    FUZZ_CHECK(c.n + 1 == fcsim_cycle_rows(cycle));
    FUZZ_CHECK(s.intervals == c.n);
    fuzz_check_summary_values(&s);
    if (deep)
        fuzz_check_summary_format(&s);
}
