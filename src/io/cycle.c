/* cycle.c -- drive-cycle CSV: header mapping and row validation. */
#include "io/cycle.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/hash.h"
#include "base/num.h"
#include "base/util.h"
#include "io/hugemem.h"

#define COL_NAME(id, name, unit, req, lo, hi, hint, help) name,
#define COL_REQUIRED(id, name, unit, req, lo, hi, hint, help) req,
#define COL_LIMITS(id, name, unit, req, lo, hi, hint, help) {lo, hi, hint},
#define COL_INFO(id, name, unit, req, lo, hi, hint, help)                    \
    {name, unit, req, lo, hi, help},
static const char *const cycle_cols[CC_N] = {CYCLE_COLUMNS(COL_NAME)};
static const int cycle_required[CC_N] = {CYCLE_COLUMNS(COL_REQUIRED)};

/* The valid range of each numeric column (the gear's is unused), shared
 * by the fast and the general row paths. */
static const struct {
    double lo, hi;
    const char *hint;
} limits[CC_N] = {CYCLE_COLUMNS(COL_LIMITS)};

static const fcsim_column_info column_info[CC_N] = {CYCLE_COLUMNS(COL_INFO)};

const fcsim_column_info *fcsim_cycle_column(size_t i)
{
    return i < CC_N ? &column_info[i] : NULL;
}

#define MIN_STEP_S 0.999999e-6 /* 1 us, less a margin for decimal times */

static int in_range(int c, double x)
{
    return x >= limits[c].lo && x <= limits[c].hi;
}

/* Read the header record; FCSIM_OK or an error status. */
static fcsim_status read_header(cycle_reader *r, fcsim_error *err)
{
    int got = csv_next(&r->csv, err);
    r->have_prev = 0;
    r->grade = 0;
    r->cos_a = 1;
    r->sin_a = 0;
    if (got == 0)
        err_set(err, FCSIM_EINPUT, r->csv.io.name, 0, 0,
                "empty cycle file; it needs a header line (time_s,speed_kmh"
                ",...) and at least two rows");
    if (got <= 0 || csv_map_header(&r->csv, cycle_cols, cycle_required, CC_N,
                                   r->col, "cycle", err) < 0) {
        csv_close(&r->csv);
        return err->status;
    }
    r->width = r->csv.nfields;
    r->in_place = 0;
    {
        size_t f;
        int c;
        for (f = 0; f < r->width; f++)
            r->fieldcol[f] = -1;
        for (c = 0; c < CC_N; c++)
            if (r->col[c] >= 0)
                r->fieldcol[r->col[c]] = (signed char)c;
        for (c = 0; c < CC_N; c++)
            r->absent[c] = r->col[c] < 0 && (c == CC_HYD || c >= CC_MEAS_FIRST)
                               ? NAN : 0;
    }
    return FCSIM_OK;
}

fcsim_status cycle_reader_open(cycle_reader *r, const char *path,
                               fcsim_error *err)
{
    fcsim_status st = csv_open(&r->csv, path, NULL, "cycle", err);
    return st != FCSIM_OK ? st : read_header(r, err);
}

fcsim_status cycle_reader_open_buffer(cycle_reader *r, const char *data,
                                      size_t len, const char *name,
                                      fcsim_error *err)
{
    fcsim_status st = csv_open_buffer(&r->csv, data, len, name, err);
    return st != FCSIM_OK ? st : read_header(r, err);
}

void cycle_reader_close(cycle_reader *r)
{
    csv_close(&r->csv);
}

long long cycle_reader_size(const cycle_reader *r)
{
    return r->csv.io.size;
}

/* Parse column c (if present) into *out within its limits; 0 or -1. */
static int ranged(cycle_reader *r, int c, double *out, fcsim_error *err)
{
    char x[NUM_STR_MAX], lo[NUM_STR_MAX], hi[NUM_STR_MAX];
    const csv_field *f;
    if (r->col[c] < 0)
        return 0;
    if (csv_number(&r->csv, (size_t)r->col[c], cycle_cols[c], out, err) < 0)
        return -1;
    if (in_range(c, *out))
        return 0;
    f = &r->csv.field[r->col[c]];
    err_set(err, FCSIM_EINPUT, r->csv.io.name, r->csv.line, f->col,
            "%s = %s is out of range [%s, %s]%s", cycle_cols[c],
            num_str(x, *out), num_str(lo, limits[c].lo),
            num_str(hi, limits[c].hi), limits[c].hint);
    return -1;
}

/* The gear column (if present): 'F', 'R', 'N', or 0 when empty. */
static int parse_gear(cycle_reader *r, char *gear, fcsim_error *err)
{
    const csv_field *f;
    char g;
    *gear = 0;
    if (r->col[CC_GEAR] < 0)
        return 0;
    f = &r->csv.field[r->col[CC_GEAR]];
    if (f->len == 0)
        return 0;
    g = f->len == 1 ? (char)(f->s[0] & ~0x20) : '?';
    if (g != 'F' && g != 'R' && g != 'N') {
        err_set(err, FCSIM_EINPUT, r->csv.io.name, r->csv.line, f->col,
                "gear '%.20s' is not F, R or N (forward, reverse, neutral; "
                "empty = F when moving, N at standstill)",
                f->s);
        return -1;
    }
    *gear = g;
    return 0;
}

static int parse_time(cycle_reader *r, double *t, fcsim_error *err)
{
    const csv_field *f = &r->csv.field[r->col[CC_TIME]];
    if (ranged(r, CC_TIME, t, err) < 0)
        return -1;
    if (r->have_prev && !(*t > r->prev_t)) {
        char a[NUM_STR_MAX], b[NUM_STR_MAX];
        err_set(err, FCSIM_EINPUT, r->csv.io.name, r->csv.line, f->col,
                "time_s %s does not increase (line %ld has %s); times must "
                "increase strictly",
                num_str(a, *t), r->prev_line, num_str(b, r->prev_t));
        return -1;
    }
    if (r->have_prev && !(*t - r->prev_t >= MIN_STEP_S)) {
        err_set(err, FCSIM_EINPUT, r->csv.io.name, r->csv.line, f->col,
                "time_s %g is less than 1 microsecond after line %ld; the "
                "shortest time step is 1e-6 s",
                *t, r->prev_line);
        return -1;
    }
    return 0;
}

/* The row's grade angle, from the cache when the grade repeats. */
static void set_grade(cycle_reader *r, double grade, cycle_row *row)
{
    if (grade != r->grade) {
        double a = atan(grade / 100);
        r->grade = grade;
        r->cos_a = cos(a);
        r->sin_a = sin(a);
    }
    row->cos_a = r->cos_a;
    row->sin_a = r->sin_a;
}

/* The row from its checked values v[CC_*] (absent columns as in
 * r->absent), the gear (0: default) and lift_mps's source column -- for
 * both row paths. */
static inline void build_row(cycle_reader *r, const double *v, char gear,
                             int lift_col, cycle_row *row)
{
    set_grade(r, v[CC_GRADE], row);
    row->t = v[CC_TIME];
    row->v = v[CC_SPEED] / 3.6;
    row->lift = v[CC_LIFT];
    row->steer = v[CC_STEER];
    row->hyd_kw = v[CC_HYD];
    memcpy(row->meas, v + CC_MEAS_FIRST, sizeof row->meas);
    row->line = r->csv.line;
    row->lift_col = lift_col;
    row->gear = gear;
}

/* Scan one field of the fast path at *pp; 0 when the line needs the
 * general path.  Every scan stops at '\r', '\n' or a NUL. */
static inline int fast_field(int c, const char **pp, double *v, char *gear)
{
    const char *p = *pp;
    if (c == CC_GEAR) {
        if ((unsigned char)*p > ' ' && *p != ',') { /* not empty */
            char g = (char)(*p & ~0x20);
            if (g != 'F' && g != 'R' && g != 'N')
                return 0;
            *gear = g;
            p++;
        }
    } else if (c >= 0) {
        if (!num_scan_fast(p, &v[c], &p) || !in_range(c, v[c]))
            return 0;
    } else { /* a comment column: up to the comma, unless quoted */
        while (*p != ',' && *p != '"' && *p != '\n' && *p != '\r' &&
               *p != '\0')
            p++;
        if (*p == '"')
            return 0;
    }
    *pp = p;
    return 1;
}

/* The common row at s: no quotes, short plain numbers, every value within
 * its column's range, checked as it is read (a quote stops a number or a
 * gear, so such a line takes the general path), into v[CC_*] (absent
 * columns as in r->absent), *gear and *lift_col.  The byte after the last
 * field and its blanks, which the caller checks is the line's end; NULL
 * when the general path must read the line (and report its errors).
 * Every scan stops at '\r', '\n' or a NUL, and one of them ends s.
 * With h, the bytes before the one returned are hashed into *h (FNV-1a)
 * a field at a time, so that the hash's serial chain overlaps the parsing
 * of the next field rather than stalling the row after it. */
static inline const char *scan_row(const cycle_reader *r, const char *s,
                                   double *v, char *gear, int *lift_col,
                                   uint64_t *h)
{
    const char *p = s, *q = s;
    size_t f;
    memcpy(v, r->absent, sizeof(double) * CC_N);
    *gear = 0;
    *lift_col = 0;
    for (f = 0;; f++) {
        int c = r->fieldcol[f];
        while ((unsigned char)*p <= ' ' && util_is_blank(*p))
            p++; /* the terminators are not blanks */
        if (c == CC_LIFT)
            *lift_col = (int)(p - s) + 1;
        if (!fast_field(c, &p, v, gear))
            return NULL;
        while ((unsigned char)*p <= ' ' && util_is_blank(*p))
            p++;
        if (h) {
            *h = hash_fnv1a64_inline(*h, q, (size_t)(p - q));
            q = p;
        }
        if (f + 1 == r->width)
            return p;
        if (*p != ',')
            return NULL;
        p++;
    }
}

/* The fast path for the line s[0..len) that lineio_next returned (followed
 * by '\r', '\n' or a NUL); 1 with *row, or 0. */
static int fast_row(cycle_reader *r, const char *s, size_t len,
                    cycle_row *row)
{
    double v[CC_N];
    char gear;
    int lift_col;
    if (scan_row(r, s, v, &gear, &lift_col, NULL) != s + len ||
        (r->have_prev && !(v[CC_TIME] - r->prev_t >= MIN_STEP_S)))
        return 0;
    build_row(r, v, gear, lift_col, row);
    return 1;
}

/* The fast path on the line in place at the reader's position
 * (lineio_peek), consumed when it reads: 1 with *row, or 0 when the line
 * must come from lineio_next (a comment, a blank line, a line at the end
 * of the block read or of the source, one the fast path does not read). */
static int fast_row_in_place(cycle_reader *r, cycle_row *row)
{
    lineio *io = &r->csv.io;
    const char *s = lineio_peek(io), *e, *end;
    double v[CC_N];
    char gear;
    int lift_col;
    uint64_t h = io->hash;
    if (!s)
        return 0;
    e = io->hashing ? scan_row(r, s, v, &gear, &lift_col, &h)
                    : scan_row(r, s, v, &gear, &lift_col, NULL);
    if (!e)
        return 0;
    end = *e == '\r' ? e + 1 : e; /* the '\n' */
    if (*end != '\n' || (size_t)(e - s) > (size_t)FCSIM_MAX_LINE ||
        (r->have_prev && !(v[CC_TIME] - r->prev_t >= MIN_STEP_S)))
        return 0;
    if (io->hashing) /* the fields' bytes are in h: the terminator */
        lineio_take_hashed(io, (size_t)(end + 1 - s),
                           hash_fnv1a64_inline(h, e, (size_t)(end + 1 - e)));
    else
        lineio_take(io, (size_t)(end + 1 - s));
    r->csv.line = io->lineno;
    r->in_place++;
    build_row(r, v, gear, lift_col, row);
    return 1;
}

/* The general path over the current line's fields, each checked with
 * its error located; 1 or -1. */
static int slow_row(cycle_reader *r, cycle_row *row, fcsim_error *err)
{
    double v[CC_N];
    char gear;
    int lift_col =
        r->col[CC_LIFT] >= 0 ? (int)r->csv.field[r->col[CC_LIFT]].col : 0;
    memcpy(v, r->absent, sizeof v);
    if (csv_check_width(&r->csv, r->width, err) < 0 ||
        parse_time(r, &v[CC_TIME], err) < 0 ||
        ranged(r, CC_SPEED, &v[CC_SPEED], err) < 0 ||
        ranged(r, CC_GRADE, &v[CC_GRADE], err) < 0 ||
        parse_gear(r, &gear, err) < 0 ||
        ranged(r, CC_HYD, &v[CC_HYD], err) < 0 ||
        ranged(r, CC_LIFT, &v[CC_LIFT], err) < 0 ||
        ranged(r, CC_STEER, &v[CC_STEER], err) < 0)
        return -1;
    {
        int c;
        for (c = CC_MEAS_FIRST; c < CC_N; c++)
            if (ranged(r, c, &v[c], err) < 0)
                return -1;
    }
    build_row(r, v, gear, lift_col, row);
    return 1;
}

int cycle_reader_next(cycle_reader *r, cycle_row *row, fcsim_error *err)
{
    if (!fast_row_in_place(r, row)) {
        const char *s;
        size_t len;
        int got = csv_next_line(&r->csv, &s, &len, err);
        if (got <= 0)
            return got;
        if (!fast_row(r, s, len, row) &&
            (csv_split(&r->csv, s, len, err) < 0 || slow_row(r, row, err) < 0))
            return -1;
    }
    r->have_prev = 1;
    r->prev_t = row->t;
    r->prev_line = row->line;
    return 1;
}

/* ------------------------------------------------------------------ */
/* Whole cycles in memory                                               */
/* ------------------------------------------------------------------ */

/* Rows the whole source is expected to hold, from the n rows read so far
 * and the bytes they took (a sixteenth more, and 64), but no more than the
 * rest of it could hold (a row has at least width + 2 bytes: two digits,
 * the commas and a newline); 0 when its size is not known. */
static size_t estimate_rows(const cycle_reader *r, size_t n)
{
    long long size = r->csv.io.size, done = lineio_offset(&r->csv.io);
    double est, most;
    if (size < 0 || done <= 0 || done > size)
        return 0;
    est = (double)n * (double)size / (double)done * 1.0625 + 64;
    most = (double)n + (double)(size - done) / (double)(r->width + 2) + 1;
    if (est > most)
        est = most;
    return est < (double)(SIZE_MAX / sizeof(cycle_row)) ? (size_t)est : 0;
}

/* Room for ncap rows at c->rows (c->n of them kept), on huge pages when
 * large; the new array, or NULL when out of memory (c->rows kept). */
static cycle_row *resize_rows(fcsim_cycle *c, size_t cap, size_t ncap)
{
    cycle_row *rows;
    if (ncap > SIZE_MAX / sizeof *rows)
        return NULL;
    if (cap == 1024 && ncap * sizeof *rows >= HUGEMEM_MIN) {
        rows = hugemem_alloc(ncap * sizeof *rows); /* aligned: a fresh block */
        if (rows) {
            memcpy(rows, c->rows, c->n * sizeof *rows);
            free(c->rows);
        }
    } else {
        rows = realloc(c->rows, ncap * sizeof *rows);
        if (rows)
            hugemem_advise(rows, ncap * sizeof *rows);
    }
    return rows;
}

/* Room for more than c->n rows: the first 1 024 rows in a small block,
 * then room for the rows the file's size predicts (at least a quarter
 * more), on huge pages when large (io/hugemem.h: a page fault per 36 rows
 * otherwise), or twice the room when that cannot be had; 0 or -1 when out
 * of memory. */
static int grow_rows(const cycle_reader *r, fcsim_cycle *c, size_t *cap)
{
    size_t est = estimate_rows(r, c->n), ncap;
    cycle_row *rows = NULL;
    if (*cap == 0)
        ncap = 1024;
    else if (est > *cap + *cap / 4)
        ncap = est;
    else
        ncap = 2 * *cap;
    if (ncap > *cap)
        rows = resize_rows(c, *cap, ncap);
    if (!rows && ncap != 2 * *cap && *cap > 0) { /* the estimate's room */
        ncap = 2 * *cap;
        rows = ncap > *cap ? resize_rows(c, *cap, ncap) : NULL;
    }
    if (!rows)
        return -1;
    c->rows = rows;
    *cap = ncap;
    return 0;
}

static fcsim_status drain(cycle_reader *r, const char *name,
                          fcsim_cycle **out, fcsim_error *err)
{
    fcsim_cycle *c = calloc(1, sizeof *c);
    size_t cap = 0;
    int got;
    if (!c) {
        cycle_reader_close(r);
        return err_nomem(err, name);
    }
    c->has_hyd = r->col[CC_HYD] >= 0;
    {
        int i;
        for (i = 0; i < CC_MEAS_N; i++)
            if (r->col[CC_MEAS_FIRST + i] >= 0)
                c->meas_mask |= 1u << i;
    }
    c->name = util_strdup(name);
    if (!c->name)
        goto nomem;
    for (;;) {
        if (c->n == cap && grow_rows(r, c, &cap) < 0)
            goto nomem;
        got = cycle_reader_next(r, &c->rows[c->n], err);
        if (got <= 0)
            break;
        c->n++;
    }
    if (cap - c->n > 4096) { /* give back the estimate's untouched rest */
        cycle_row *rows = realloc(c->rows, c->n * sizeof *rows);
        if (rows)
            c->rows = rows;
    }
    if (got == 0 && c->n < 2)
        err_set(err, FCSIM_EINPUT, name, c->n ? c->rows[0].line : 0, 0,
                "the cycle has %zu data row%s; it needs at least two (one "
                "interval)",
                c->n, c->n == 1 ? "" : "s");
    cycle_reader_close(r);
    if (got < 0 || c->n < 2) {
        fcsim_cycle_free(c);
        return err->status;
    }
    *out = c;
    return FCSIM_OK;
nomem:
    cycle_reader_close(r);
    fcsim_cycle_free(c);
    return err_nomem(err, name);
}

fcsim_status fcsim_cycle_load(const char *path, fcsim_cycle **out,
                              fcsim_error *err)
{
    fcsim_error local;
    cycle_reader r;
    fcsim_status st;
    if (!err)
        err = &local;
    if (out)
        *out = NULL;
    if (!path || !out)
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_cycle_load: NULL argument");
    st = cycle_reader_open(&r, path, err);
    return st != FCSIM_OK ? st : drain(&r, path, out, err);
}

fcsim_status fcsim_cycle_load_buffer(const char *data, size_t len,
                                     const char *name, fcsim_cycle **out,
                                     fcsim_error *err)
{
    fcsim_error local;
    cycle_reader r;
    fcsim_status st;
    if (!err)
        err = &local;
    if (out)
        *out = NULL;
    if (!out || (!data && len))
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_cycle_load_buffer: NULL argument");
    if (!name)
        name = "cycle";
    st = cycle_reader_open_buffer(&r, data, len, name, err);
    return st != FCSIM_OK ? st : drain(&r, name, out, err);
}

size_t fcsim_cycle_rows(const fcsim_cycle *c)
{
    return c ? c->n : 0;
}

void fcsim_cycle_free(fcsim_cycle *c)
{
    if (!c)
        return;
    free(c->rows);
    free(c->name);
    free(c);
}
