/* ini.c -- INI reader as a callback over a line reader. */
#include "io/ini.h"

#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/util.h"

#define INI_NAME_MAX 128


/* Trim blanks from both ends of s[*b..*e). */
static void trim(const char *s, size_t *b, size_t *e)
{
    while (*b < *e && util_is_blank(s[*b]))
        (*b)++;
    while (*e > *b && util_is_blank(s[*e - 1]))
        (*e)--;
}

/* End of the content before an inline comment (a ';' or '#' after a
 * blank, or at position `from` itself). */
static size_t comment_start(const char *s, size_t from, size_t len)
{
    size_t i;
    for (i = from; i < len; i++)
        if ((s[i] == ';' || s[i] == '#') && (i == from || util_is_blank(s[i - 1])))
            return i;
    return len;
}

typedef struct ini_state {
    lineio *io;
    char section[INI_NAME_MAX + 1];
    char *scratch; /* key and value of the current line */
    size_t scratch_cap;
} ini_state;

/* Room for n bytes at st->scratch (grown with the lines: most are
 * short); 0 or -1. */
static int scratch_room(ini_state *st, size_t n, fcsim_error *err)
{
    char *p;
    if (n <= st->scratch_cap)
        return 0;
    p = realloc(st->scratch, n > 2 * st->scratch_cap ? n : 2 * st->scratch_cap);
    if (!p) {
        err_nomem(err, st->io->name);
        return -1;
    }
    st->scratch = p;
    st->scratch_cap = n > 2 * st->scratch_cap ? n : 2 * st->scratch_cap;
    return 0;
}

static int syntax(const ini_state *st, long col, const char *msg,
                  fcsim_error *err)
{
    err_set(err, FCSIM_EINPUT, st->io->name, st->io->lineno, col, "%s", msg);
    return -1;
}

static int parse_section(ini_state *st, const char *s, size_t i, size_t len,
                         ini_handler h, void *user, fcsim_error *err)
{
    const char *close = memchr(s + i, ']', len - i);
    size_t b = i + 1, e, rest;
    ini_item item;
    if (!close)
        return syntax(st, (long)i + 1,
                      "section header without ']'; write [name]", err);
    e = (size_t)(close - s);
    trim(s, &b, &e);
    if (b == e)
        return syntax(st, (long)i + 1, "empty section name; write [name]", err);
    if (e - b > INI_NAME_MAX)
        return syntax(st, (long)b + 1, "section name is too long", err);
    rest = (size_t)(close - s) + 1;
    while (rest < len && util_is_blank(s[rest]))
        rest++;
    if (rest < len && s[rest] != ';' && s[rest] != '#')
        return syntax(st, (long)rest + 1,
                      "text after the section header; put it on its own line",
                      err);
    memcpy(st->section, s + b, e - b);
    st->section[e - b] = '\0';
    item.section = st->section;
    item.key = NULL;
    item.value = NULL;
    item.line = st->io->lineno;
    item.key_col = (long)b + 1;
    item.value_col = 0;
    return h(user, &item, err);
}

static int parse_pair(ini_state *st, const char *s, size_t i, size_t len,
                      ini_handler h, void *user, fcsim_error *err)
{
    const char *eq = memchr(s + i, '=', len - i);
    size_t kb = i, ke, vb, ve;
    ini_item item;
    if (!eq)
        return syntax(st, (long)i + 1,
                      "expected 'key = value' or '[section]'", err);
    ke = (size_t)(eq - s);
    trim(s, &kb, &ke);
    if (kb == ke)
        return syntax(st, (long)i + 1, "missing key before '='", err);
    vb = (size_t)(eq - s) + 1;
    while (vb < len && util_is_blank(s[vb]))
        vb++;
    if (vb < len && s[vb] == '"') {
        const char *q = memchr(s + vb + 1, '"', len - vb - 1);
        size_t after;
        if (!q)
            return syntax(st, (long)vb + 1,
                          "unterminated quoted value; add the closing '\"'",
                          err);
        after = (size_t)(q - s) + 1;
        while (after < len && util_is_blank(s[after]))
            after++;
        if (after < len && s[after] != ';' && s[after] != '#')
            return syntax(st, (long)after + 1,
                          "text after a quoted value; remove it or quote it",
                          err);
        vb++;
        ve = (size_t)(q - s);
    } else {
        ve = comment_start(s, vb, len);
        trim(s, &vb, &ve);
    }
    if (scratch_room(st, (ke - kb) + (ve - vb) + 2, err) < 0)
        return -1;
    memcpy(st->scratch, s + kb, ke - kb);
    st->scratch[ke - kb] = '\0';
    memcpy(st->scratch + (ke - kb) + 1, s + vb, ve - vb);
    st->scratch[(ke - kb) + 1 + (ve - vb)] = '\0';
    item.section = st->section;
    item.key = st->scratch;
    item.value = st->scratch + (ke - kb) + 1;
    item.line = st->io->lineno;
    item.key_col = (long)kb + 1;
    item.value_col = (long)vb + 1;
    return h(user, &item, err);
}

int ini_parse(lineio *io, ini_handler handler, void *user, fcsim_error *err)
{
    ini_state st;
    int rc = 0;
    st.io = io;
    st.section[0] = '\0';
    st.scratch_cap = 256;
    st.scratch = malloc(st.scratch_cap);
    if (!st.scratch) {
        err_nomem(err, io->name);
        return -1;
    }
    for (;;) {
        const char *s;
        size_t len, i = 0;
        int got = lineio_next(io, &s, &len, err);
        if (got <= 0) {
            rc = got;
            break;
        }
        while (i < len && util_is_blank(s[i]))
            i++;
        if (i == len || s[i] == ';' || s[i] == '#')
            continue;
        rc = s[i] == '[' ? parse_section(&st, s, i, len, handler, user, err)
                         : parse_pair(&st, s, i, len, handler, user, err);
        if (rc < 0)
            break;
    }
    free(st.scratch);
    return rc < 0 ? -1 : 0;
}

int ini_parse_string(const char *text, const char *name, ini_handler handler,
                     void *user, fcsim_error *err)
{
    lineio io;
    int rc;
    lineio_open_buffer(&io, text, strlen(text), name);
    rc = ini_parse(&io, handler, user, err);
    lineio_close(&io);
    return rc;
}
