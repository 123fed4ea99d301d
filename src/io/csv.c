/* csv.c -- CSV record reader over lineio. */
#include "io/csv.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "base/err.h"
#include "base/num.h"
#include "base/util.h"

#define CSV_TEXT_CAP ((size_t)FCSIM_MAX_LINE + 8)
/* The copy of the line starts this small and grows with the lines (a
 * 64 KiB block per table read would take fresh pages of memory). */
#define CSV_TEXT_FIRST ((size_t)1024)

static fcsim_status csv_init(csv_reader *r, fcsim_error *err)
{
    r->text_cap = CSV_TEXT_FIRST;
    r->text = malloc(r->text_cap);
    if (!r->text) {
        lineio_close(&r->io);
        return err_nomem(err, r->io.name);
    }
    r->nfields = 0;
    r->line = 0;
    return FCSIM_OK;
}

fcsim_status csv_open(csv_reader *r, const char *path, const fcsim_memfs *fs,
                      const char *what, fcsim_error *err)
{
    fcsim_status st;
    memset(r, 0, sizeof *r);
    st = lineio_open(&r->io, path, fs, what, err);
    if (st != FCSIM_OK)
        return st;
    return csv_init(r, err);
}

fcsim_status csv_open_buffer(csv_reader *r, const char *data, size_t len,
                             const char *name, fcsim_error *err)
{
    memset(r, 0, sizeof *r);
    lineio_open_buffer(&r->io, data, len, name);
    return csv_init(r, err);
}

void csv_close(csv_reader *r)
{
    lineio_close(&r->io);
    free(r->text);
    r->text = NULL;
}


/* Fail with a located message; returns -1. */
static int fail(const csv_reader *r, long col, const char *msg,
                fcsim_error *err)
{
    err_set(err, FCSIM_EINPUT, r->io.name, r->line, col, "%s", msg);
    return -1;
}

/* Unquote the field that starts at the '"' at t[i] in place; the field's
 * text ends up at t[*out..).  Returns the index after the field's
 * trailing blanks, or (size_t)-1 on error. */
static size_t unquote(csv_reader *r, char *t, size_t i, size_t len,
                      size_t *out, fcsim_error *err)
{
    size_t o = i, open_col = i + 1;
    i++;
    *out = o;
    for (;;) {
        if (i >= len) {
            err_set(err, FCSIM_EINPUT, r->io.name, r->line, (long)open_col,
                    "unterminated quoted field; add the closing '\"' (a "
                    "quoted field cannot span lines)");
            return (size_t)-1;
        }
        if (t[i] == '"') {
            if (i + 1 < len && t[i + 1] == '"') {
                t[o++] = '"';
                i += 2;
                continue;
            }
            i++;
            break;
        }
        t[o++] = t[i++];
    }
    t[o] = '\0';
    r->field[r->nfields - 1].len = o - *out;
    while (i < len && util_is_blank(t[i]))
        i++;
    if (i < len && t[i] != ',') {
        fail(r, (long)i + 1,
             "unexpected text after a closing quote; put a ',' between "
             "fields",
             err);
        return (size_t)-1;
    }
    return i;
}

/* Room in r->text for a line of len bytes and its NUL; 0 or -1. */
static int text_room(csv_reader *r, size_t len, fcsim_error *err)
{
    size_t cap = r->text_cap;
    char *t;
    if (len < cap)
        return 0;
    while (cap <= len)
        cap = 2 * cap < CSV_TEXT_CAP ? 2 * cap : CSV_TEXT_CAP;
    if (cap <= len || (t = realloc(r->text, cap)) == NULL) {
        err_nomem(err, r->io.name);
        return -1;
    }
    r->text = t;
    r->text_cap = cap;
    return 0;
}

/* Split one line into fields, in a copy of the line; 0 or -1. */
static int split(csv_reader *r, const char *s, size_t len, fcsim_error *err)
{
    char *t;
    size_t i = 0;
    int quotes;
    if (text_room(r, len, err) < 0)
        return -1;
    t = r->text;
    quotes = memchr(s, '"', len) != NULL; /* most lines have none */
    memcpy(t, s, len);
    t[len] = '\0';
    r->nfields = 0;
    r->line_end_col = (long)len + 1;
    for (;;) {
        csv_field *f;
        while (i < len && util_is_blank(t[i]))
            i++;
        if (r->nfields == FCSIM_MAX_FIELDS)
            return fail(r, (long)i + 1,
                        "too many fields (the limit is 256 per line)", err);
        f = &r->field[r->nfields++];
        f->col = (long)i + 1;
        if (quotes && i < len && t[i] == '"') {
            size_t start;
            i = unquote(r, t, i, len, &start, err);
            if (i == (size_t)-1)
                return -1;
            f->s = t + start;
        } else {
            const char *comma = memchr(t + i, ',', len - i);
            size_t end = comma ? (size_t)(comma - t) : len;
            const char *q = quotes ? memchr(t + i, '"', end - i) : NULL;
            size_t e = end;
            if (q)
                return fail(r, (long)(q - t) + 1,
                            "stray '\"' inside an unquoted field; quote the "
                            "whole field or remove it",
                            err);
            while (e > i && util_is_blank(t[e - 1]))
                e--;
            t[e] = '\0';
            f->s = t + i;
            f->len = e - i;
            i = end;
        }
        if (i >= len)
            return 0;
        t[i++] = '\0'; /* the comma */
    }
}

int csv_next_line(csv_reader *r, const char **line, size_t *len,
                  fcsim_error *err)
{
    for (;;) {
        size_t i = 0;
        int got = lineio_next(&r->io, line, len, err);
        if (got <= 0)
            return got;
        r->line = r->io.lineno;
        while (i < *len && util_is_blank((*line)[i]))
            i++;
        if (i < *len && (*line)[i] != '#')
            return 1;
    }
}

int csv_split(csv_reader *r, const char *line, size_t len, fcsim_error *err)
{
    return split(r, line, len, err);
}

int csv_next(csv_reader *r, fcsim_error *err)
{
    const char *s;
    size_t len;
    int got = csv_next_line(r, &s, &len, err);
    if (got <= 0)
        return got;
    return split(r, s, len, err) < 0 ? -1 : 1;
}

int csv_map_header(const csv_reader *r, const char *const *names,
                   const int *required, size_t n, int *index,
                   const char *what, fcsim_error *err)
{
    size_t i, f;
    for (i = 0; i < n; i++)
        index[i] = -1;
    for (f = 0; f < r->nfields; f++) {
        const csv_field *fd = &r->field[f];
        if (fd->len == 0) {
            err_set(err, FCSIM_EINPUT, r->io.name, r->line, fd->col,
                    "empty column name in the header (a trailing ',' ?); "
                    "name the column or remove the separator");
            return -1;
        }
        if (fd->s[0] == '_')
            continue;
        for (i = 0; i < n; i++)
            if (strcasecmp(fd->s, names[i]) == 0)
                break;
        if (i == n && r->nfields == 1 && memchr(fd->s, ';', fd->len)) {
            err_set(err, FCSIM_EINPUT, r->io.name, r->line, fd->col,
                    "the header is one column '%.60s' containing ';': "
                    "fields are separated by ',' (a ';'-separated export? "
                    "replace ';' by ',' and decimal commas by '.')",
                    fd->s);
            return -1;
        }
        if (i == n) {
            err_set(err, FCSIM_EINPUT, r->io.name, r->line, fd->col,
                    "unknown column '%s' in %s file; did you mean '%s'? "
                    "(prefix a column with '_' to keep it as a comment)",
                    fd->s, what, util_nearest(fd->s, names, n));
            return -1;
        }
        if (index[i] >= 0) {
            err_set(err, FCSIM_EINPUT, r->io.name, r->line, fd->col,
                    "duplicate column '%s' (also column %d); remove one",
                    fd->s, index[i] + 1);
            return -1;
        }
        index[i] = (int)f;
    }
    for (i = 0; i < n; i++)
        if (required[i] && index[i] < 0) {
            err_set(err, FCSIM_EINPUT, r->io.name, r->line, 0,
                    "the header has no '%s' column, which a %s file needs",
                    names[i], what);
            return -1;
        }
    return 0;
}

int csv_check_width(const csv_reader *r, size_t n, fcsim_error *err)
{
    if (r->nfields == n)
        return 0;
    if (r->nfields > n) {
        err_set(err, FCSIM_EINPUT, r->io.name, r->line, r->field[n].col,
                "%zu fields but the header has %zu columns; remove the extra "
                "field (or a trailing ','; a decimal comma splits a number "
                "in two: write 1.5, not 1,5)",
                r->nfields, n);
        return -1;
    }
    err_set(err, FCSIM_EINPUT, r->io.name, r->line, r->line_end_col,
            "%zu fields but the header has %zu columns; add the missing "
            "values",
            r->nfields, n);
    return -1;
}

int csv_number(const csv_reader *r, size_t f, const char *colname,
               double *out, fcsim_error *err)
{
    const csv_field *fd = &r->field[f];
    num_result nr = num_parse(fd->s, fd->len, out);
    if (nr == NUM_OK)
        return 0;
    err_set(err, FCSIM_EINPUT, r->io.name, r->line, fd->col,
            "%s value '%.40s' %s", colname, fd->s, num_result_text(nr));
    return -1;
}
