/* test_readers.c -- line, CSV and INI readers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "io/csv.h"
#include "io/lineio.h"
#include "io/ini.h"
#include "io/rowpipe.h"

static int open_csv(csv_reader *r, const char *text, fcsim_error *err)
{
    return csv_open_buffer(r, text, strlen(text), "t.csv", err) == FCSIM_OK;
}

TEST(csv_fields_quotes_comments_crlf_bom)
{
    csv_reader r;
    fcsim_error err;
    const char *text = "\xEF\xBB\xBF" "a, b ,\"c,d\"\r\n"
                       "# comment\r\n"
                       "\r\n"
                       "   \n"
                       "1,\" two \",\"say \"\"hi\"\"\"\n"
                       "x,,z";
    CHECK(open_csv(&r, text, &err));
    CHECK(csv_next(&r, &err) == 1);
    CHECK(r.nfields == 3);
    CHECK_STR(r.field[0].s, "a");
    CHECK_STR(r.field[1].s, "b");
    CHECK_STR(r.field[2].s, "c,d");
    CHECK(r.line == 1 && r.field[1].col == 4);
    CHECK(csv_next(&r, &err) == 1);
    CHECK(r.line == 5);
    CHECK_STR(r.field[1].s, " two ");
    CHECK_STR(r.field[2].s, "say \"hi\"");
    CHECK(csv_next(&r, &err) == 1);
    CHECK(r.nfields == 3 && r.field[1].len == 0);
    CHECK_STR(r.field[2].s, "z");
    CHECK(csv_next(&r, &err) == 0);
    csv_close(&r);
}

TEST(csv_errors_have_line_and_column)
{
    csv_reader r;
    fcsim_error err;
    CHECK(open_csv(&r, "a,b\n1,\"open\n", &err));
    CHECK(csv_next(&r, &err) == 1);
    CHECK(csv_next(&r, &err) == -1);
    CHECK(err.line == 2 && err.col == 3);
    CHECK_HAS(err.text, "t.csv:2:3: unterminated quoted field");
    csv_close(&r);

    CHECK(open_csv(&r, "a,b\n1,\"x\"y\n", &err));
    CHECK(csv_next(&r, &err) == 1);
    CHECK(csv_next(&r, &err) == -1);
    CHECK_HAS(err.text, "t.csv:2:6: unexpected text after a closing quote");
    csv_close(&r);

    {
        static const char nul[] = "a,b\n1,2\0\n";
        CHECK(csv_open_buffer(&r, nul, sizeof nul - 1, "t.csv", &err) ==
              FCSIM_OK);
        CHECK(csv_next(&r, &err) == 1);
        CHECK(csv_next(&r, &err) == -1);
        CHECK_HAS(err.text, "t.csv:2:4: NUL byte");
        csv_close(&r);
    }
}

TEST(csv_header_mapping)
{
    static const char *const names[] = {"time_s", "speed_kmh", "gear"};
    static const int required[] = {1, 1, 0};
    csv_reader r;
    fcsim_error err;
    int idx[3];
    CHECK(open_csv(&r, "speed_kmh,_note,time_s\n", &err));
    CHECK(csv_next(&r, &err) == 1);
    CHECK(csv_map_header(&r, names, required, 3, idx, "cycle", &err) == 0);
    CHECK(idx[0] == 2 && idx[1] == 0 && idx[2] == -1);
    csv_close(&r);

    CHECK(open_csv(&r, "time_s,sped_kmh\n", &err));
    CHECK(csv_next(&r, &err) == 1);
    CHECK(csv_map_header(&r, names, required, 3, idx, "cycle", &err) < 0);
    CHECK_HAS(err.text, "t.csv:1:8: unknown column 'sped_kmh'");
    CHECK_HAS(err.text, "did you mean 'speed_kmh'?");
    csv_close(&r);

    CHECK(open_csv(&r, "time_s,speed_kmh,time_s\n", &err));
    CHECK(csv_next(&r, &err) == 1);
    CHECK(csv_map_header(&r, names, required, 3, idx, "cycle", &err) < 0);
    CHECK_HAS(err.text, "t.csv:1:18: duplicate column 'time_s'");
    csv_close(&r);

    CHECK(open_csv(&r, "time_s\n", &err));
    CHECK(csv_next(&r, &err) == 1);
    CHECK(csv_map_header(&r, names, required, 3, idx, "cycle", &err) < 0);
    CHECK_HAS(err.text, "no 'speed_kmh' column");
    csv_close(&r);
}

TEST(csv_long_line_is_an_error_not_truncation)
{
    size_t n = (size_t)FCSIM_MAX_LINE + 10, i;
    char *text = malloc(n + 8);
    csv_reader r;
    fcsim_error err;
    memcpy(text, "a\n", 2);
    for (i = 2; i < n; i++)
        text[i] = '1';
    text[n] = '\n';
    CHECK(csv_open_buffer(&r, text, n + 1, "t.csv", &err) == FCSIM_OK);
    CHECK(csv_next(&r, &err) == 1);
    CHECK(csv_next(&r, &err) == -1);
    CHECK_HAS(err.text, "t.csv:2: line is longer than 65536 bytes");
    csv_close(&r);
    free(text);
}

/* Lines 1..n, CRLF on every third and LF otherwise, a bare CR at
 * column 4 of line `bad` (0: none): more than 64 KB, so the blocks
 * read from a file split CRLF pairs and lines. */
static char *crlf_text(long n, long bad, size_t *len)
{
    char *t = malloc((size_t)n * 32 + 1);
    size_t k = 0;
    long i;
    for (i = 1; i <= n; i++)
        k += (size_t)sprintf(t + k, "%s%07ld,abcdefgh%s", i == bad ? "ab\rc" : "",
                             i, i % 3 == 0 ? "\r\n" : "\n");
    *len = k;
    return t;
}

/* Read every line of io: the number read, -1 after an error; each line
 * must be line i's text without its CR. */
static long read_lines(lineio *io, long bad, fcsim_error *err)
{
    const char *s;
    size_t len;
    long i = 0;
    int got;
    while ((got = lineio_next(io, &s, &len, err)) == 1) {
        char want[64];
        i++;
        snprintf(want, sizeof want, "%07ld,abcdefgh", i);
        if (i == bad || len != strlen(want) || memcmp(s, want, len) != 0)
            return -2;
    }
    return got < 0 ? -1 : i;
}

TEST(lineio_cr_found_per_block_as_per_line)
{
    static const long bad[] = {0, 1, 2, 3, 2979, 2980, 9000, 12000};
    char path[] = "/tmp/fcsim-test-crlf-XXXXXX";
    size_t b;
    for (b = 0; b < sizeof bad / sizeof bad[0]; b++) {
        size_t len;
        char *t = crlf_text(12000, bad[b], &len), want[80];
        lineio io;
        fcsim_error err;
        int fd = mkstemp(path), mode;
        FILE *f = fd >= 0 ? fdopen(fd, "wb") : NULL;
        CHECK(f != NULL && fwrite(t, 1, len, f) == len && fclose(f) == 0);
        snprintf(want, sizeof want, ":%ld:3: carriage return inside a line",
                 bad[b]);
        for (mode = 0; mode < 2; mode++) {
            if (mode == 0)
                lineio_open_buffer(&io, t, len, "t.csv");
            else
                CHECK(lineio_open(&io, path, NULL, "cycle", &err) == FCSIM_OK);
            err.text[0] = '\0';
            if (bad[b] == 0) {
                CHECK(read_lines(&io, 0, &err) == 12000);
            } else {
                CHECK(read_lines(&io, bad[b], &err) == -1);
                CHECK_HAS(err.text, want);
            }
            lineio_close(&io);
        }
        remove(path);
        memcpy(path + strlen(path) - 6, "XXXXXX", 6);
        free(t);
    }
}

/* The file at path with text; 1 when written. */
static int put_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    size_t n = strlen(text);
    return f && fwrite(text, 1, n, f) == n && fclose(f) == 0;
}

/* Read every line of path with lineio (all of it when whole, else one). */
static void read_file_lines(const char *path, int whole)
{
    lineio io;
    fcsim_error err;
    const char *s;
    size_t len;
    CHECK(lineio_open(&io, path, NULL, "cycle", &err) == FCSIM_OK);
    while (lineio_next(&io, &s, &len, &err) == 1 && whole)
        ;
    lineio_close(&io);
}

TEST(lineio_hash_of_a_file_read_whole)
{
    char path[] = "/tmp/fcsim-test-hash-XXXXXX";
    const char *a = "\xEF\xBB\xBFt,v\r\n# c\n\n0,1\r\n1,2", *b = "x\ny\nz\n";
    struct stat st;
    filehash_id id;
    uint64_t h = 0;
    fcsim_error err;
    int fd = mkstemp(path);
    CHECK(fd >= 0 && close(fd) == 0 && put_file(path, a));
    read_file_lines(path, 0); /* one line: not noted */
    CHECK(stat(path, &st) == 0);
    filehash_id_of(&st, &id);
    CHECK(!filehash_lookup(&id, &h));
    read_file_lines(path, 1); /* every byte, the BOM and CRs too */
    CHECK(filehash_lookup(&id, &h));
    CHECK(h == fcsim_hash64(a, strlen(a)));
    CHECK(fcsim_file_hash(path, NULL, &h, &err) == FCSIM_OK);
    CHECK(h == fcsim_hash64(a, strlen(a)));
    /* rewritten after the read (a new inode): hashed from the file again */
    CHECK(remove(path) == 0 && put_file(path, b));
    CHECK(fcsim_file_hash(path, NULL, &h, &err) == FCSIM_OK);
    CHECK(h == fcsim_hash64(b, strlen(b)));
    remove(path);
}

typedef struct seen {
    char log[1024];
} seen;

static int record(void *user, const ini_item *it, fcsim_error *err)
{
    seen *s = user;
    size_t n = strlen(s->log);
    (void)err;
    if (it->key)
        snprintf(s->log + n, sizeof s->log - n, "%s.%s=%s@%ld:%ld;",
                 it->section, it->key, it->value, it->line, it->value_col);
    else
        snprintf(s->log + n, sizeof s->log - n, "[%s]@%ld;", it->section,
                 it->line);
    return 0;
}

TEST(ini_sections_pairs_comments)
{
    seen s = {""};
    fcsim_error err;
    const char *text = "; comment\n"
                       "top = 1\n"
                       "[ one ]   ; trailing\n"
                       "  a = 1.5   ; inline\n"
                       "b=x#y\n"
                       "c = \"q ; r\"  # after\n"
                       "# hash comment\n"
                       "[two]\n"
                       "d =\n";
    CHECK(ini_parse_string(text, "v.ini", record, &s, &err) == 0);
    CHECK_STR(s.log, ".top=1@2:7;[one]@3;one.a=1.5@4:7;one.b=x#y@5:3;"
                     "one.c=q ; r@6:6;[two]@8;two.d=@9:4;");
}

TEST(ini_syntax_errors)
{
    seen s = {""};
    fcsim_error err;
    CHECK(ini_parse_string("[a\n", "v.ini", record, &s, &err) < 0);
    CHECK_HAS(err.text, "v.ini:1:1: section header without ']'");
    CHECK(ini_parse_string("[a]\nno equals\n", "v.ini", record, &s, &err) <
          0);
    CHECK_HAS(err.text, "v.ini:2:1: expected 'key = value'");
    CHECK(ini_parse_string("[a]\n = 3\n", "v.ini", record, &s, &err) < 0);
    CHECK_HAS(err.text, "v.ini:2:2: missing key");
    CHECK(ini_parse_string("[a] x\n", "v.ini", record, &s, &err) < 0);
    CHECK_HAS(err.text, "v.ini:1:5: text after the section header");
    CHECK(ini_parse_string("[a]\nk = \"open\n", "v.ini", record, &s, &err) <
          0);
    CHECK_HAS(err.text, "v.ini:2:5: unterminated quoted value");
}

/* ------------------------------------------------------------------ */
/* The reader thread gives what the reader gives                        */
/* ------------------------------------------------------------------ */

#define PIPE_TEST_ROWS 5000 /* several turns of the pipe's ring */

/* A cycle text of `rows` rows; row `bad` (1-based, 0: none) has a speed
 * that is not a number.  malloc'd. */
static char *pipe_cycle(int rows, int bad)
{
    size_t cap = 64 + (size_t)rows * 48, len = 0;
    char *s = malloc(cap);
    int i;
    if (!s)
        return NULL;
    len += (size_t)snprintf(s, cap, "time_s,speed_kmh,gear,lift_mps\n");
    for (i = 1; i <= rows; i++)
        len += (size_t)snprintf(s + len, cap - len, "%d.25, %s,%c,%.3f\n", i,
                                i == bad ? "4,5" : (i % 7 ? "12.5" : "0"),
                                "FRN"[i % 3], (i % 11) * 0.01);
    return s;
}

static int same_row(const cycle_row *a, const cycle_row *b)
{
    return a->t == b->t && a->v == b->v && a->cos_a == b->cos_a &&
           a->sin_a == b->sin_a && a->lift == b->lift &&
           a->steer == b->steer && isnan(a->hyd_kw) == isnan(b->hyd_kw) &&
           a->line == b->line && a->lift_col == b->lift_col &&
           a->gear == b->gear;
}

/* Rows through the pipe equal the reader's, then the same end or error;
 * `stop_at` > 0 stops the pipe early after that many rows.  The number of
 * rows read, negated when the reading ended in an error. */
static int pipe_matches_reader(const char *text, int stop_at)
{
    cycle_reader direct, piped;
    fcsim_error e1, e2;
    cycle_row a, b;
    rowpipe *p;
    int g1, g2, n = 0, same = 1;
    CHECK(cycle_reader_open_buffer(&direct, text, strlen(text), "c.csv",
                                   &e1) == FCSIM_OK);
    CHECK(cycle_reader_open_buffer(&piped, text, strlen(text), "c.csv",
                                   &e2) == FCSIM_OK);
    p = rowpipe_start(&piped);
    CHECK(p != NULL);
    if (!p) {
        cycle_reader_close(&direct);
        cycle_reader_close(&piped);
        return 0;
    }
    do {
        g1 = cycle_reader_next(&direct, &a, &e1);
        g2 = rowpipe_next(p, &b, &e2);
        if (g1 != g2 || (g1 > 0 && !same_row(&a, &b)))
            same = 0;
        n += g1 > 0;
    } while (g1 > 0 && g2 > 0 && same && n != stop_at);
    CHECK(same);
    if (stop_at > 0) {
        CHECK(n == stop_at);
    } else if (g1 < 0 && g2 < 0) {
        CHECK_STR(e2.text, e1.text);
        CHECK(rowpipe_next(p, &b, &e2) == -1); /* asked again: the same */
    }
    rowpipe_stop(p);
    cycle_reader_close(&direct);
    cycle_reader_close(&piped);
    return g1 < 0 ? -n : n;
}

TEST(rowpipe_equals_the_reader)
{
    char *full = pipe_cycle(PIPE_TEST_ROWS, 0);
    char *bad = pipe_cycle(PIPE_TEST_ROWS, 3333);
    char *one = pipe_cycle(1, 0);
    CHECK(full && bad && one);
    if (full && bad && one) {
        CHECK(pipe_matches_reader(full, 0) == PIPE_TEST_ROWS); /* the end */
        CHECK(pipe_matches_reader(bad, 0) == -3332); /* then the error */
        CHECK(pipe_matches_reader(one, 0) == 1);     /* less than a block */
        CHECK(pipe_matches_reader(full, 10) == 10);  /* stopped, ring full */
        CHECK(pipe_matches_reader("time_s,speed_kmh\n", 0) == 0);
    }
    free(full);
    free(bad);
    free(one);
}

/* ------------------------------------------------------------------ */
/* Whole cycles: the row array sized from the file                      */
/* ------------------------------------------------------------------ */

/* A cycle of `rows` rows, row i at t = i/4 s and speed (i % 97) / 8 km/h
 * (exact decimals); the first `padded` rows carry a 300-byte comment
 * field, so that an estimate from them undershoots.  malloc'd. */
static char *sized_cycle(long rows, long padded, size_t *len)
{
    size_t cap = 64 + (size_t)rows * 40 + (size_t)padded * 300, n;
    char *s = malloc(cap), pad[301];
    long i;
    if (!s)
        return NULL;
    memset(pad, 'x', 300);
    pad[300] = '\0';
    n = (size_t)snprintf(s, cap, "time_s,speed_kmh,_note\n");
    for (i = 0; i < rows; i++)
        n += (size_t)snprintf(s + n, cap - n, "%.2f,%.3f,%s\n", (double)i / 4,
                              (double)(i % 97) / 8, i < padded ? pad : "");
    *len = n;
    return s;
}

/* Rows of c that differ from sized_cycle's values (t, v, line). */
static long sized_mismatches(const fcsim_cycle *c, long rows)
{
    long i, bad = 0;
    for (i = 0; i < rows; i++)
        bad += c->rows[i].t != (double)i / 4 ||
               c->rows[i].v != (double)(i % 97) / 8 / 3.6 ||
               c->rows[i].line != i + 2;
    return bad;
}

TEST(cycle_load_sizes_rows_from_the_file)
{
    static const long rows[] = {2, 1023, 1024, 1025, 60000, 150000};
    char path[] = "/tmp/fcsim-test-sized-XXXXXX";
    size_t k;
    for (k = 0; k < 2 * sizeof rows / sizeof rows[0]; k++) {
        long n = rows[k / 2], padded = k % 2 ? 4000 : 0;
        size_t len = 0;
        char *t = sized_cycle(n, padded, &len);
        fcsim_cycle *c = NULL;
        fcsim_error err;
        int fd = mkstemp(path);
        FILE *f = fd >= 0 ? fdopen(fd, "wb") : NULL;
        CHECK(t && f && fwrite(t, 1, len, f) == len && fclose(f) == 0);
        CHECK(fcsim_cycle_load(path, &c, &err) == FCSIM_OK && c &&
              c->n == (size_t)n && sized_mismatches(c, n) == 0);
        fcsim_cycle_free(c);
        c = NULL;
        CHECK(t && fcsim_cycle_load_buffer(t, len, "t.csv", &c, &err) ==
                       FCSIM_OK && c && c->n == (size_t)n &&
              sized_mismatches(c, n) == 0);
        fcsim_cycle_free(c);
        remove(path);
        memcpy(path + strlen(path) - 6, "XXXXXX", 6);
        free(t);
    }
}

/* ------------------------------------------------------------------ */
/* Rows read in place equal rows read line by line                      */
/* ------------------------------------------------------------------ */

/* The two rows, bit for bit, field by field (NaN values too). */
static int same_row_bits(const cycle_row *a, const cycle_row *b)
{
    return memcmp(&a->t, &b->t, sizeof a->t) == 0 &&
           memcmp(&a->v, &b->v, sizeof a->v) == 0 &&
           memcmp(&a->cos_a, &b->cos_a, sizeof a->cos_a) == 0 &&
           memcmp(&a->sin_a, &b->sin_a, sizeof a->sin_a) == 0 &&
           memcmp(&a->lift, &b->lift, sizeof a->lift) == 0 &&
           memcmp(&a->steer, &b->steer, sizeof a->steer) == 0 &&
           memcmp(&a->hyd_kw, &b->hyd_kw, sizeof a->hyd_kw) == 0 &&
           memcmp(a->meas, b->meas, sizeof a->meas) == 0 &&
           a->line == b->line && a->lift_col == b->lift_col &&
           a->gear == b->gear;
}

/* Every row of r into *rows (realloc'd, *n of them), r closed: the last
 * cycle_reader_next result (0 at the end, -1 on error). */
static int read_all(cycle_reader *r, cycle_row **rows, size_t *n,
                    fcsim_error *err)
{
    size_t cap = 0;
    int got = -1;
    *n = 0;
    for (;;) {
        if (*n == cap) {
            cycle_row *g = realloc(*rows, (cap = 2 * cap + 64) * sizeof *g);
            if (!g)
                break;
            *rows = g;
        }
        if ((got = cycle_reader_next(r, &(*rows)[*n], err)) <= 0)
            break;
        (*n)++;
    }
    cycle_reader_close(r);
    return got;
}

/* The text as the line-by-line reader sees it (lineio_next for every
 * line: the reader as it was before lines were read in place) against the
 * reader on it as a file and as a buffer: the same rows bit for bit, the
 * same end or the same message; fcsim_cycle_load of the file notes its
 * hash.  The rows read, negated when the reading failed; *in_place the
 * fewer of the rows read in place in the two. */
static long in_place_matches_lines(const char *text, size_t len,
                                   long *in_place)
{
    char path[] = "/tmp/fcsim-test-inplace-XXXXXX";
    cycle_reader r;
    fcsim_error err, e2;
    cycle_row *want = NULL, *rows = NULL;
    size_t n = 0, m, k;
    int got = -1, g2, mode, fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "wb") : NULL;
    fcsim_cycle *c = NULL;
    *in_place = -1;
    CHECK(f && fwrite(text, 1, len, f) == len && fclose(f) == 0);
    if (cycle_reader_open_buffer(&r, text, len, path, &err) == FCSIM_OK) {
        r.csv.io.mem_scan = 0; /* nothing in place: every line by lineio */
        got = read_all(&r, &want, &n, &err);
    }
    for (mode = 0; mode < 2; mode++) {
        int same;
        CHECK((mode == 0 ? cycle_reader_open(&r, path, &e2)
                         : cycle_reader_open_buffer(&r, text, len, path,
                                                    &e2)) == FCSIM_OK);
        g2 = read_all(&r, &rows, &m, &e2);
        same = g2 == got && m == n;
        for (k = 0; same && k < n; k++)
            same = same_row_bits(&rows[k], &want[k]);
        CHECK(same);
        if (got < 0)
            CHECK_STR(e2.text, err.text);
        if (*in_place < 0 || r.in_place < *in_place)
            *in_place = r.in_place;
    }
    if (fcsim_cycle_load(path, &c, &e2) == FCSIM_OK) { /* its hash noted */
        struct stat sb;
        filehash_id id;
        uint64_t h = 0;
        CHECK(got == 0 && stat(path, &sb) == 0);
        filehash_id_of(&sb, &id);
        CHECK(filehash_lookup(&id, &h) && h == fcsim_hash64(text, len));
        fcsim_cycle_free(c);
    } else {
        CHECK(got < 0 || n < 2);
    }
    remove(path);
    free(want);
    free(rows);
    return got == 0 ? (long)n : -(long)n;
}

/* n rows of every column (and a comment column), row `bad` (1-based)
 * replaced by `badrow`; LF or CRLF line ends; malloc'd, *len set. */
static char *in_place_text(long n, long bad, const char *badrow, int crlf,
                           size_t *len)
{
    size_t cap = 256 + (size_t)n * 160 + strlen(badrow) + 70000, m = 0;
    char *s = malloc(cap);
    const char *nl = crlf ? "\r\n" : "\n";
    long i;
    if (!s)
        return NULL;
    m += (size_t)snprintf(s, cap,
                          "# a comment%s time_s ,speed_kmh,grade_pct,gear,"
                          "lift_mps,steer,hyd_kw,_note,meas_engine_rpm,"
                          "meas_fuel_g_per_h,meas_fuel_l_per_h,meas_pump_bar,"
                          "meas_speed_kmh%s",
                          nl, nl);
    for (i = 1; i <= n; i++) {
        if (i == bad) {
            m += (size_t)snprintf(s + m, cap - m, "%s%s", badrow, nl);
            continue;
        }
        if (i % 97 == 0)
            m += (size_t)snprintf(s + m, cap - m, "%s# note %ld%s  %s", nl,
                                  i, nl, nl); /* blank, comment, blanks */
        m += (size_t)snprintf(
            s + m, cap - m,
            "%ld.%03ld, %ld.%06ld ,%s%ld.%02ld,%s,%s%ld.%04ld,\t0.%02ld,%ld.5,"
            "%s,%ld,%ld.25,0.5,%ld,%ld.125%s",
            i / 4, (i % 4) * 250, i % 13, (i * 7919) % 1000000,
            i % 5 == 0 ? "-" : "", i % 3, i % 100, i % 3 ? "F" : "r",
            i % 2 ? "-" : "+", i % 2, i % 10000, i % 100, i % 40,
            i % 11 ? "free text" : "", 800 + i % 1500, i % 900, i % 250,
            i % 30, nl);
    }
    *len = m;
    return s;
}

TEST(cycle_rows_in_place_equal_line_by_line)
{
    /* row `bad` (at t = bad / 4 s unless the case is about time) and the
     * rows read: all 3 000, one fewer for a skipped line, or -(bad - 1)
     * for an error at row `bad` */
    static const struct {
        long bad;
        const char *row;
        long want;
    } cases[] = {
        {0, "", 3000},
        {5, "1.25,2,0,F,0,0,0,\"quoted, note\",800,1,1,1,1", 3000},
        {6, "\"1.5\",2,0,F,0,0,0,x,800,1,1,1,1", 3000}, /* a quoted number */
        {7, "1.75,2,0,F,0,0,0,x\ry,800,1,1,1,1", -6},   /* a bare CR */
        {8, "2,2,0,X,0,0,0,x,800,1,1,1,1", -7},
        {9, "2.25,2000,0,F,0,0,0,x,800,1,1,1,1", -8},  /* out of range */
        {10, "2.5,2,0,F,0,0,0,x,800,1,1,1", -9},       /* a field short */
        {11, "2.75,2,0,F,0,0,0,x,800,1,1,1,1,9", -10}, /* a field more */
        {12, "2.75,2,0,F,0,0,0,x,800,1,1,1,1", -11},   /* time repeats */
        {13, "3.0000001,2,0,F,0,0,0,x,800,1,1,1,1", -12}, /* step < 1 us */
        {14, "3.5,1e0,0,F,0,0,0,x,800,1,1,1,1", 3000}, /* an exponent */
        {15, "3.75,2,0,F,0,0,0,x\x01y,800,1,1,1,1", 3000},
        {16, "4,2,0,F,0,0,0,x,800,1,1,1,1\r", -15}, /* a CR before CRLF */
        {2979, "x", -2978},
        {2980, "", 2999}, /* a blank line */
    };
    size_t k;
    for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        int crlf;
        for (crlf = 0; crlf < 2; crlf++) {
            long in_place;
            size_t len;
            char *t = in_place_text(3000, cases[k].bad, cases[k].row, crlf,
                                    &len);
            CHECK(t != NULL);
            if (!t)
                continue;
            CHECK(in_place_matches_lines(t, len, &in_place) ==
                  (crlf || cases[k].bad != 16 ? cases[k].want : 3000));
            /* all but the lines at the ends of the blocks read, or a
             * few after the comment lines, and the slow path's */
            CHECK(in_place >= (labs(cases[k].want) < 30 ? 1 : 2700));
            free(t);
        }
    }
}

/* in_place_matches_lines of a NUL-terminated text. */
static long in_place_str(const char *text)
{
    long in_place;
    return in_place_matches_lines(text, strlen(text), &in_place);
}

TEST(cycle_rows_in_place_at_the_edges)
{
    /* a NUL byte, a long line of blanks, no newline at the end, a CR at
     * the end, a header only, a row short of the two needed */
    static const char nul[] = "time_s,speed_kmh\n0,1\n1,\0\n2,3\n";
    char *lng;
    size_t n = 70000;
    long in_place;
    CHECK(in_place_matches_lines(nul, sizeof nul - 1, &in_place) == -1);
    CHECK(in_place_str("time_s,speed_kmh\n0,1\n1,2") == 2);
    CHECK(in_place_str("time_s,speed_kmh\n0,1\n1,2\r") == 2);
    CHECK(in_place_str("time_s,speed_kmh\n0,1\n1,2\r\r\n") == -1);
    CHECK(in_place_str("time_s,speed_kmh\n0,1\n") == 1); /* load: too few */
    CHECK(in_place_str("time_s,speed_kmh\n0,1\n1,2\n  \n") == 2);
    CHECK(in_place_str("time_s,speed_kmh\r\n0,1\r\n1,2\r\n") == 2);
    lng = malloc(n + 64);
    CHECK(lng != NULL);
    if (lng) {
        size_t m = (size_t)snprintf(lng, 64, "time_s,speed_kmh\n0,1\n1,");
        memset(lng + m, ' ', n);
        m += n;
        m += (size_t)snprintf(lng + m, 64, "2\n3,4\n");
        CHECK(in_place_matches_lines(lng, m, &in_place) == -1);
        free(lng);
    }
}

TEST(lineio_buffer_of_a_small_file_grows_with_it)
{
    /* opened at 11 bytes (a buffer for those), then 20 000 lines and one
     * of 1 000 bytes appended before the first read: every line is read,
     * into the full-size buffer */
    char path[] = "/tmp/fcsim-test-grow-XXXXXX", longline[1001];
    lineio io;
    fcsim_error err;
    const char *s;
    size_t len;
    long i, lines = 0, bad = 0;
    int fd = mkstemp(path);
    FILE *f;
    memset(longline, 'x', 1000);
    longline[1000] = '\0';
    CHECK(fd >= 0 && close(fd) == 0 && put_file(path, "0,line0000\n"));
    CHECK(lineio_open(&io, path, NULL, "cycle", &err) == FCSIM_OK);
    f = fopen(path, "ab");
    CHECK(f != NULL);
    for (i = 1; f && i <= 20000; i++)
        fprintf(f, "%ld,line%04ld\n", i % 10, i % 10000);
    CHECK(f && fprintf(f, "%s\n", longline) == 1001 && fclose(f) == 0);
    while (lineio_next(&io, &s, &len, &err) == 1) {
        char want[32];
        snprintf(want, sizeof want, "%ld,line%04ld", lines % 10,
                 lines % 10000);
        if (lines == 20001)
            bad += len != 1000 || memcmp(s, longline, len) != 0;
        else
            bad += len != strlen(want) || memcmp(s, want, len) != 0;
        lines++;
    }
    CHECK(lines == 20002 && bad == 0);
    CHECK(io.cap == 4 * (size_t)FCSIM_MAX_LINE);
    lineio_close(&io);
    remove(path);
}

/* ini items: the key and the length and last byte of the value. */
typedef struct long_seen {
    size_t len;
    char last, key[16];
} long_seen;

static int long_record(void *user, const ini_item *it, fcsim_error *err)
{
    long_seen *s = user;
    (void)err;
    if (it->key) {
        s->len = strlen(it->value);
        s->last = s->len ? it->value[s->len - 1] : 0;
        snprintf(s->key, sizeof s->key, "%s", it->key);
    }
    return 0;
}

TEST(csv_and_ini_copies_grow_with_the_lines)
{
    /* lines of 1 000 to 65 536 bytes after short ones: fields and values
     * whole (the copies start small) */
    static const size_t lens[] = {10, 1000, 5000, 65000};
    size_t k;
    for (k = 0; k < sizeof lens / sizeof lens[0]; k++) {
        size_t n = lens[k], m;
        char *t = malloc(n + 64);
        csv_reader r;
        fcsim_error err;
        long_seen s = {0, 0, ""};
        CHECK(t != NULL);
        if (!t)
            continue;
        m = (size_t)snprintf(t, 64, "a,b\n1,2\n\"x");
        memset(t + m, 'y', n);
        m += n;
        m += (size_t)snprintf(t + m, 64, "z\",3\n");
        CHECK(csv_open_buffer(&r, t, m, "t.csv", &err) == FCSIM_OK);
        CHECK(csv_next(&r, &err) == 1 && csv_next(&r, &err) == 1);
        CHECK(csv_next(&r, &err) == 1 && r.nfields == 2 &&
              r.field[0].len == n + 2 && r.field[0].s[n + 1] == 'z' &&
              strcmp(r.field[1].s, "3") == 0);
        csv_close(&r);
        m = (size_t)snprintf(t, 64, "[s]\nk = 1\nlong = x");
        memset(t + m, 'y', n);
        m += n;
        t[m] = '\0';
        CHECK(ini_parse_string(t, "v.ini", long_record, &s, &err) == 0 &&
              strcmp(s.key, "long") == 0 && s.len == n + 1 && s.last == 'y');
        free(t);
    }
}
