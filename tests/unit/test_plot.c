/* test_plot.c -- SVG plots: number formatting, ticks, the axis transform,
 * escaping, the XML checker, the per-step CSV reader, the engine map,
 * and whole plots (well-formed, deterministic, extremes drawn where the
 * data puts them, bounded memory, integrals equal to the run's audit). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fcsim.h"
#include "out/plot.h"
#include "io/stepcols.h"
#include "out/svg.h"
#include "xmlcheck.h"

#define PI 3.14159265358979323846
#define REF_CYCLE "tests/fixtures/vdi2198-1.7m.csv"
#define REF_VEHICLE "data/tmsn-alf-3500/vehicle.ini"

/* A growing output buffer for emit callbacks. */
typedef struct membuf {
    char *data;
    size_t len, cap;
    int fail_after; /* > 0: emit fails once len exceeds it */
} membuf;

static int mem_emit(void *user, const char *text, size_t len)
{
    membuf *m = user;
    if (m->fail_after > 0 && m->len > (size_t)m->fail_after)
        return 1;
    if (m->len + len + 1 > m->cap) {
        size_t cap = (m->len + len + 1) * 2;
        char *d = realloc(m->data, cap);
        if (!d)
            return 1;
        m->data = d;
        m->cap = cap;
    }
    memcpy(m->data + m->len, text, len);
    m->len += len;
    m->data[m->len] = '\0';
    return 0;
}

static membuf put_buf;

static const char *put(const char *fmt, double v)
{
    membuf *mp = &put_buf;
    svg s;
    mp->len = 0;
    svg_init(&s, mem_emit, mp);
    svg_put(&s, fmt, v);
    svg_finish(&s);
    return mp->data ? mp->data : "";
}

TEST(svg_fixed_rounds_without_locale_or_negative_zero)
{
    char b[32];
    CHECK_STR(put("%f", 1.005), "1.00"); /* the binary value is below */
    CHECK_STR(put("%f", 2.675), "2.67"); /* so is this one's (num_fixed) */
    CHECK_STR(put("%f", 0.125), "0.12"); /* a tie: to even, as printf */
    CHECK_STR(put("%f", 0.375), "0.38");
    CHECK_STR(put("%f", -0.001), "0.00");
    CHECK_STR(put("%f", -0.0), "0.00");
    CHECK_STR(put("%f", -12.345), "-12.35");
    CHECK_STR(put("%1", 99.96), "100.0");
    CHECK_STR(put("%3", 0.0005), "0.001");
    CHECK_STR(put("%f", NAN), "0.00");
    CHECK_STR(put("%f", 1e300), "1000000000000.00");
    b[svg_fixed(b, 0.05, 2)] = '\0';
    CHECK_STR(b, "0.05");
    b[svg_fixed(b, 7.0, 0)] = '\0';
    CHECK_STR(b, "7");
    b[svg_fixed(b, 3.14159, 4)] = '\0';
    CHECK_STR(b, "3.1416");
    free(put_buf.data);
    memset(&put_buf, 0, sizeof put_buf);
}

/* A 1-2-5 step? */
static int is_nice(double step)
{
    double m = step / pow(10, floor(log10(step) + 1e-12));
    return fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 || fabs(m - 5) < 1e-9;
}

TEST(svg_ticks_are_nice_and_cover_the_range)
{
    double lo = 0, hi = 3600, step;
    long k0, k1, i;
    int dec = svg_ticks(&lo, &hi, 9, 0, &step, &k0, &k1);
    CHECK(step == 500 && k0 == 0 && k1 == 7 && dec == 0);
    CHECK(lo == 0 && hi == 3600);
    lo = 0.37;
    hi = 0.52;
    dec = svg_ticks(&lo, &hi, 5, 1, &step, &k0, &k1);
    CHECK_REL(step, 0.05, 1e-12);
    CHECK(dec == 2);
    CHECK_REL(lo, 0.35, 1e-12);
    CHECK_REL(hi, 0.55, 1e-12);
    lo = hi = 5; /* degenerate: widened */
    svg_ticks(&lo, &hi, 5, 1, &step, &k0, &k1);
    CHECK(lo < 5 && hi > 5);
    /* many ranges: nice steps, the extended axis covers the data, about
     * `target` intervals */
    srand(7);
    for (i = 0; i < 2000; i++) {
        double a = (rand() / (double)RAND_MAX - 0.5) * pow(10, rand() % 9 - 3);
        double b = a + (rand() / (double)RAND_MAX + 1e-3) * pow(10, rand() % 9 - 3);
        double l = a, h = b;
        long n;
        svg_ticks(&l, &h, 6, 1, &step, &k0, &k1);
        n = k1 - k0;
        CHECK(is_nice(step));
        CHECK(l <= a + 1e-9 * step && h >= b - 1e-9 * step);
        CHECK(n >= 2 && n <= 16);
        CHECK(fabs(l - (double)k0 * step) <= 1e-9 * step);
    }
}

TEST(svg_axis_maps_and_unmaps)
{
    svg_axis a = {0, 12, 212, 92}; /* y axis: pixels grow downwards */
    CHECK(svg_map(&a, 0) == 212);
    CHECK(svg_map(&a, 12) == 92);
    CHECK_REL(svg_map(&a, 6), 152, 1e-15);
    CHECK_REL(svg_unmap(&a, svg_map(&a, 3.7)), 3.7, 1e-14);
    CHECK_REL(svg_unmap(&a, 100), 11.2, 1e-14);
}

TEST(svg_text_is_escaped_and_valid_utf8)
{
    static membuf m;
    svg s;
    m.len = 0;
    svg_init(&s, mem_emit, &m);
    svg_put(&s, "<t a=\"%t\">%t</t>", "x\"y'<&>", "a\xff" "b\x01" "c\xC3\xA9\xE2\x80\x93");
    CHECK(svg_finish(&s) == 0);
    CHECK_STR(m.data, "<t a=\"x&quot;y&apos;&lt;&amp;&gt;\">a?b?c\xC3\xA9\xE2\x80\x93</t>");
    CHECK(xml_check(m.data, m.len, NULL, 0) == 0);
    free(m.data);
    m.data = NULL;
    m.cap = 0;
}

static int xml_ok(const char *doc) { return xml_check(doc, strlen(doc), NULL, 0) == 0; }

static const char *xml_err(const char *doc)
{
    static char msg[200];
    return xml_check(doc, strlen(doc), msg, sizeof msg) == 0 ? "" : msg;
}

TEST(xmlcheck_accepts_and_rejects)
{
    CHECK(xml_ok("<?xml version=\"1.0\"?>\n<a x='1' y=\"&lt;&#65;&#x42;\">t &amp; "
                 "u<!-- c --><b/><![CDATA[<&]]></a>\n"));
    CHECK(xml_ok("<svg xmlns=\"http://www.w3.org/2000/svg\"><g><text>\xC3\xA9"
                 "</text></g></svg>"));
    CHECK_HAS(xml_err("<a><b></a></b>"), "1:7: end tag does not match");
    CHECK_HAS(xml_err("<a x=1/>"), "without quotes");
    CHECK_HAS(xml_err("<a x=\"1\" x=\"2\"/>"), "duplicate attribute");
    CHECK_HAS(xml_err("<a x=\"1\"y=\"2\"/>"), "separated by white space");
    CHECK_HAS(xml_err("<a>&nbsp;</a>"), "'&' that does not start");
    CHECK_HAS(xml_err("<a>a & b</a>"), "'&' that does not start");
    CHECK_HAS(xml_err("<a x=\"<\"/>"), "'<' inside an attribute");
    CHECK_HAS(xml_err("<a/><b/>"), "a second root element");
    CHECK_HAS(xml_err("<a/>x"), "text outside the root");
    CHECK_HAS(xml_err("<a>"), "not closed");
    CHECK_HAS(xml_err("</a>"), "end tag without a start tag");
    CHECK_HAS(xml_err(""), "no root element");
    CHECK_HAS(xml_err("<a>\xff</a>"), "invalid UTF-8");
    CHECK_HAS(xml_err("<a>\xC0\x80</a>"), "invalid UTF-8");
    CHECK_HAS(xml_err("<a>\x01</a>"), "control character");
    CHECK_HAS(xml_err("<a><!-- a -- b --></a>"), "'--' inside a comment");
    CHECK_HAS(xml_err("<a>&#0;</a>"), "bad character reference");
    CHECK_HAS(xml_err("<a>]]></a>"), "']]>' in text");
    CHECK_HAS(xml_err("<a/>\n<?xml version=\"1.0\"?>"), "2:1: the XML declaration");
    CHECK_HAS(xml_err("<!DOCTYPE a><a/>"), "DOCTYPE");
    CHECK_HAS(xml_err("<1a/>"), "bad element name");
}

/* ------------------------------------------------------------------ */
/* Per-step CSV                                                         */
/* ------------------------------------------------------------------ */

typedef unit_steps steps; /* check.h */
#define keep_step unit_keep_step

/* The reference run's steps, in memory. */
static int reference_steps(steps *k, fcsim_summary *sum)
{
    fcsim_vehicle *v = NULL;
    fcsim_error err;
    int rc;
    memset(k, 0, sizeof *k);
    if (fcsim_vehicle_load(REF_VEHICLE, &v, &err) != FCSIM_OK)
        return -1;
    rc = fcsim_run_file(v, REF_CYCLE, keep_step, k, sum, &err) == FCSIM_OK ? 0 : -1;
    fcsim_vehicle_free(v);
    return rc;
}

TEST(steps_csv_reads_back_what_fcsim_writes)
{
    steps a, b;
    fcsim_summary sum;
    membuf m = {NULL, 0, 0, 0};
    fcsim_error err;
    char line[1024];
    size_t i, n;
    CHECK(reference_steps(&a, &sum) == 0);
    n = fcsim_format_step_header(line, sizeof line);
    mem_emit(&m, line, n);
    for (i = 0; i < a.n; i++) {
        n = fcsim_format_step(line, sizeof line, &a.s[i]);
        mem_emit(&m, line, n);
    }
    memset(&b, 0, sizeof b);
    CHECK(fcsim_steps_read_buffer(m.data, m.len, "s.csv", keep_step, &b, &err) == FCSIM_OK);
    CHECK(b.n == a.n && a.n == 14400);
    for (i = 0; i < a.n && i < b.n; i++) {
        const fcsim_step *x = &a.s[i], *y = &b.s[i];
        CHECK(fabs(x->time_s - y->time_s) <= 5e-4);
        CHECK(fabs(x->engine_rpm - y->engine_rpm) <= 5e-3);
        CHECK(fabs(x->fuel_g - y->fuel_g) <= 5e-6);
        CHECK(fabs(x->engine_kw - y->engine_kw) <= 5e-5);
        CHECK(x->gear == y->gear && x->mode == y->mode && x->flags == y->flags);
        if (check_failures)
            break;
    }
    free(a.s);
    free(b.s);
    free(m.data);
}

static const char *steps_err(const char *text)
{
    static fcsim_error err;
    if (fcsim_steps_read_buffer(text, strlen(text), "s.csv", NULL, NULL, &err) == FCSIM_OK)
        return "";
    return err.text;
}

#define STEP_HEAD "time_s,speed_kmh,distance_m,gear,wheel_kw,turbine_rpm,turbine_torque_nm," \
                  "engine_rpm,pump_torque_nm,hydraulic_kw,aux_kw,engine_torque_nm,engine_kw,fuel_g"

TEST(steps_csv_errors_are_located)
{
    CHECK_STR(steps_err(STEP_HEAD "\n1,0,0,N,0,0,0,800,0,0,1,10,0.8,0.1\n"), "");
    CHECK_HAS(steps_err(STEP_HEAD "\n1,0,0,N,0,0,0,x,0,0,1,10,0.8,0.1\n"),
              "s.csv:2:15: engine_rpm value 'x' is not a decimal number");
    CHECK_HAS(steps_err(STEP_HEAD "\n1,0,0,Q,0,0,0,800,0,0,1,10,0.8,0.1\n"),
              "s.csv:2:7: gear 'Q' is not F, R or N");
    CHECK_HAS(steps_err(STEP_HEAD "\n2,0,0,N,0,0,0,800,0,0,1,10,0.8,0.1\n"
                                  "2,0,0,N,0,0,0,800,0,0,1,10,0.8,0.1\n"),
              "s.csv:3:1: time_s 2 does not increase (line 2 has 2)");
    CHECK_HAS(steps_err(STEP_HEAD "\n1,0,0,N,0,0,0,800,0,0,1,10,0.8\n"),
              "s.csv:2:31: 13 fields but the header has 14 columns");
    CHECK_HAS(steps_err("time_s,speed_kmh,engine_rpm\n1,0,800\n"),
              "s.csv:1: the header has no 'distance_m' column");
    CHECK_HAS(steps_err("time_s,speed_kmh\n1,0\n"),
              "s.csv:1:1: this looks like a drive cycle");
    CHECK_HAS(steps_err("vehicle.mass_kg,fuel_g,fuel_l_per_h\n1,2,3\n"),
              "s.csv:1:1: this looks like a sweep or batch table");
    CHECK_HAS(steps_err(STEP_HEAD ",fuel_gg\n"), "unknown column 'fuel_gg'");
    CHECK_HAS(steps_err(STEP_HEAD ",flags\n1,0,0,N,0,0,0,800,0,0,1,10,0.8,0.1,over\n"),
              "s.csv:2:36: flags 'over' is not a '|' list");
    CHECK_HAS(steps_err(STEP_HEAD "\n"), "s.csv:1: the per-step file has a header but no rows");
    CHECK_HAS(steps_err(""), "s.csv: empty per-step file");
}

/* Size and alignment of a column kind's C type. */
static void kind_layout(step_kind k, size_t *size, size_t *align)
{
    switch (k) {
    case STEP_KIND_NUM: *size = sizeof(double); *align = _Alignof(double); return;
    case STEP_KIND_GEAR: *size = sizeof(char); *align = _Alignof(char); return;
    case STEP_KIND_MODE: *size = sizeof(fcsim_mode); *align = _Alignof(fcsim_mode); return;
    case STEP_KIND_FLAGS: *size = sizeof(unsigned); *align = _Alignof(unsigned); return;
    case STEP_KIND_MEAS: *size = sizeof(double); *align = _Alignof(double); return;
    }
    *size = *align = 0;
}

/* stepcols.def and struct fcsim_step agree: taken in offset order the
 * columns' members follow one another with no more than alignment
 * padding between them and after the last, so no member of the struct
 * lacks a column (each column is a member of its kind's type: a static
 * check in stepcsv.c).  Only a member of 1 to 3 bytes hidden in the
 * padding after `gear` would slip through. */
TEST(steps_columns_cover_struct_fcsim_step)
{
    size_t order[STEP_N_COLS], i, j, end = 0, size, align;
    char want[1024] = "", got[1024];
    for (i = 0; i < STEP_N_COLS; i++)
        order[i] = i;
    for (i = 1; i < STEP_N_COLS; i++) /* insertion sort by offset */
        for (j = i; j > 0 && step_cols[order[j - 1]].offset >
                                 step_cols[order[j]].offset; j--) {
            size_t t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
    for (i = 0; i < STEP_N_COLS; i++) {
        const step_col_info *c = &step_cols[order[i]];
        kind_layout(c->kind, &size, &align);
        CHECK(size > 0);
        if (c->offset != (end + align - 1) / align * align)
            fprintf(stderr, "member before or at %s has no column\n", c->name);
        CHECK(c->offset == (end + align - 1) / align * align);
        end = c->offset + size;
    }
    align = _Alignof(fcsim_step);
    CHECK((end + align - 1) / align * align == sizeof(fcsim_step));
    /* the header is the names in table order */
    for (i = 0; i < STEP_N_COLS; i++) {
        if (step_cols[i].kind == STEP_KIND_MEAS)
            continue;
        if (i > 0)
            strcat(want, ",");
        strcat(want, step_cols[i].name);
        CHECK(step_cols[i].kind == STEP_KIND_NUM ||
              step_cols[i].decimals == 0);
    }
    strcat(want, "\n");
    CHECK(fcsim_format_step_header(got, sizeof got) == strlen(want));
    CHECK_STR(got, want);
    /* the measured header: every column, the meas_* ones last */
    want[0] = '\0';
    for (i = 0; i < STEP_N_COLS; i++) {
        strcat(want, step_cols[i].name);
        strcat(want, i + 1 < STEP_N_COLS ? "," : "\n");
        CHECK((step_cols[i].kind == STEP_KIND_MEAS) ==
              (strncmp(step_cols[i].name, "meas_", 5) == 0));
    }
    CHECK(fcsim_format_step_header_measured(got, sizeof got, 1) ==
          strlen(want));
    CHECK_STR(got, want);
    CHECK(STEP_N_MODES == FCSIM_MODE_REVERSE + 1);
    CHECK(1u << (STEP_N_FLAGS - 1) == FCSIM_FLAG_PLUGGING);
}

static int keep_one(void *user, const fcsim_step *st)
{
    *(fcsim_step *)user = *st;
    return 0;
}

/* A row with every flag and the longest mode word fits, and reads back;
 * the word columns' messages list every word. */
TEST(steps_words_round_trip_and_are_listed)
{
    fcsim_step s, back;
    char row[FCSIM_STEP_ROW_MAX], text[2 * FCSIM_STEP_ROW_MAX];
    size_t n;
    memset(&s, 0, sizeof s);
    s.time_s = 1;
    s.gear = 'R';
    s.mode = FCSIM_MODE_NEUTRAL;
    s.flags = FCSIM_FLAG_OVERLOAD | FCSIM_FLAG_OVERSPEED | FCSIM_FLAG_NEUTRAL |
              FCSIM_FLAG_LIFT;
    s.engine_rpm = -1e300; /* the longest number */
    n = fcsim_format_step_header(text, sizeof text);
    CHECK(fcsim_format_step(row, sizeof row, &s) < sizeof row);
    CHECK_HAS(row, ",R,neutral,");
    CHECK_HAS(row, ",overload|overspeed|neutral|lift\n");
    strcat(text + n, row);
    memset(&back, 0, sizeof back);
    CHECK(fcsim_steps_read_buffer(text, strlen(text), "s.csv", keep_one, &back,
                                  NULL) == FCSIM_OK);
    CHECK(back.gear == 'R' && back.mode == FCSIM_MODE_NEUTRAL &&
          back.flags == s.flags);
    CHECK_HAS(steps_err(STEP_HEAD ",mode\n1,0,0,N,0,0,0,800,0,0,1,10,0.8,0.1,idle\n"),
              "s.csv:2:36: mode 'idle' is not stop, stall, drive, creep, "
              "brake, neutral or reverse");
    CHECK_HAS(steps_err(STEP_HEAD ",flags\n1,0,0,N,0,0,0,800,0,0,1,10,0.8,0.1,lift|x\n"),
              "flags 'lift|x' is not a '|' list of overload, overspeed, "
              "neutral, lift");
}

/* ------------------------------------------------------------------ */
/* Engine map                                                           */
/* ------------------------------------------------------------------ */

TEST(engine_map_evaluates_the_tables)
{
    fcsim_vehicle *v = NULL;
    fcsim_engine_map *m = NULL;
    fcsim_error err;
    double lo, hi, top, n, t;
    CHECK(fcsim_vehicle_load("tests/fixtures/simple.ini", &v, &err) == FCSIM_OK);
    CHECK(fcsim_engine_map_new(v, &m, &err) == FCSIM_OK);
    fcsim_vehicle_free(v); /* the map keeps its own copy */
    if (!m)
        return;
    /* fm_bilinear: fuel = 200 + 0.2 n + 20 T g/h; fl_flat: 300 Nm */
    CHECK_REL(fcsim_engine_map_fuel(m, 2000, 100), 2600, 1e-14);
    CHECK_REL(fcsim_engine_map_bsfc(m, 2000, 100),
              2600 / (100 * 2000 * 2 * PI / 60 / 1000), 1e-14);
    CHECK(isnan(fcsim_engine_map_bsfc(m, 2000, 0)));
    CHECK(fcsim_engine_map_full_load(m, 1234) == 300);
    fcsim_engine_map_range(m, &lo, &hi, &top);
    CHECK(lo == 500 && hi == 3000 && top == 300);
    CHECK(fcsim_engine_map_full_load_points(m, 1, &n, &t) == 2);
    CHECK(n == 3000 && t == 300);
    fcsim_engine_map_free(m);
    /* a bsfc-free reference map: the chart's minimum is the article's */
    CHECK(fcsim_vehicle_load(REF_VEHICLE, &v, &err) == FCSIM_OK);
    CHECK(fcsim_engine_map_new(v, &m, &err) == FCSIM_OK);
    if (m)
        CHECK(fcsim_engine_map_bsfc(m, 1500, 150) > 200);
    fcsim_engine_map_free(m);
    fcsim_vehicle_free(v);
}

/* ------------------------------------------------------------------ */
/* Whole plots                                                          */
/* ------------------------------------------------------------------ */

/* A plot of `k` written into m; FCSIM_OK or the write status. */
static fcsim_status plot_steps(const steps *k, const fcsim_vehicle *v, double from,
                               double to, const fcsim_summary *sum, membuf *m,
                               fcsim_plot **keep)
{
    fcsim_plot *p = NULL;
    fcsim_error err;
    fcsim_status st;
    size_t i;
    if (fcsim_plot_new(v, from, to, &p, &err) != FCSIM_OK)
        return FCSIM_EARG;
    for (i = 0; i < k->n; i++)
        fcsim_plot_step(p, &k->s[i]);
    st = fcsim_plot_write(p, "t<&>", sum, mem_emit, m, &err);
    if (keep)
        *keep = p;
    else
        fcsim_plot_free(p);
    return st;
}

TEST(plot_is_well_formed_and_deterministic)
{
    steps k;
    fcsim_summary sum;
    fcsim_vehicle *v = NULL;
    fcsim_error err;
    membuf a = {NULL, 0, 0, 0}, b = {NULL, 0, 0, 0}, c = {NULL, 0, 0, 0};
    char msg[200];
    CHECK(reference_steps(&k, &sum) == 0);
    CHECK(fcsim_vehicle_load(REF_VEHICLE, &v, &err) == FCSIM_OK);
    CHECK(plot_steps(&k, v, NAN, NAN, &sum, &a, NULL) == FCSIM_OK);
    CHECK(plot_steps(&k, v, NAN, NAN, &sum, &b, NULL) == FCSIM_OK);
    CHECK(a.len == b.len && a.len > 0 && memcmp(a.data, b.data, a.len) == 0);
    CHECK(xml_check(a.data, a.len, msg, sizeof msg) == 0);
    CHECK_HAS(a.data, "<title>t&lt;&amp;&gt;</title>");
    CHECK_HAS(a.data, "id=\"engine-map\"");
    CHECK_HAS(a.data, "id=\"energy-audit\"");
    {   /* the title carries the run's summary */
        char want[96];
        snprintf(want, sizeof want, "%.3f km, %.3f L, %.3f L/h",
                 sum.distance_km, sum.fuel_l, sum.fuel_l_per_h);
        CHECK_HAS(a.data, want);
    }
    CHECK(strstr(a.data, "<script") == NULL && strstr(a.data, "href") == NULL);
    /* without a vehicle: no engine map, a window, still well-formed */
    CHECK(plot_steps(&k, NULL, 0, 60, NULL, &c, NULL) == FCSIM_OK);
    CHECK(xml_check(c.data, c.len, msg, sizeof msg) == 0);
    CHECK(strstr(c.data, "id=\"engine-map\"") == NULL);
    CHECK_HAS(c.data, "0.0\xE2\x80\x93" "60.0 s: 0.054 km");
    /* an emit that fails: FCSIM_ESTOPPED */
    c.len = 0;
    c.fail_after = 1000;
    CHECK(plot_steps(&k, NULL, NAN, NAN, NULL, &c, NULL) == FCSIM_ESTOPPED);
    /* an empty window: FCSIM_EINPUT, nothing written */
    c.len = 0;
    c.fail_after = 0;
    CHECK(plot_steps(&k, NULL, 5000, 6000, NULL, &c, NULL) == FCSIM_EINPUT);
    CHECK(c.len == 0);
    free(a.data);
    free(b.data);
    free(c.data);
    free(k.s);
    fcsim_vehicle_free(v);
}

/* The points of the element of class `cls` of series k in the SVG
 * ("series": the polyline, "envelope": the min/max polygon). */
static size_t element_points(const char *svgtext, const char *cls, int k,
                             double *x, double *y, size_t max)
{
    char key[64];
    const char *p;
    size_t n = 0;
    snprintf(key, sizeof key, "class=\"%s s%d\"", cls, k);
    p = strstr(svgtext, key);
    if (!p || !(p = strstr(p, "points=\"")))
        return 0;
    p += 8;
    while (*p != '"' && n < max) {
        char *end;
        x[n] = strtod(p, &end);
        if (*end != ',')
            break;
        y[n] = strtod(end + 1, &end);
        n++;
        p = end;
        while (*p == ' ' || *p == '\n')
            p++;
    }
    return n;
}

/* The points of the polyline of series k in the SVG. */
static size_t polyline_points(const char *svgtext, int k, double *x, double *y,
                              size_t max)
{
    return element_points(svgtext, "series", k, x, y, max);
}

/* Synthetic steps: a smooth speed with one spike and one dip. */
static void synthetic_steps(steps *k, size_t n, size_t spike, size_t dip)
{
    size_t i;
    memset(k, 0, sizeof *k);
    for (i = 0; i < n; i++) {
        fcsim_step s;
        memset(&s, 0, sizeof s);
        s.time_s = 0.5 * (double)(i + 1);
        s.speed_kmh = 10 + 5 * sin(s.time_s / 7);
        if (i == spike)
            s.speed_kmh = 42.25;
        if (i == dip)
            s.speed_kmh = 1.5;
        s.gear = 'F';
        s.engine_rpm = 1200 + 300 * cos(s.time_s / 11);
        s.engine_kw = 10;
        s.fuel_g = 0.1 * (double)i;
        keep_step(k, &s);
    }
}

TEST(plot_polyline_extremes_map_back_to_the_data)
{
    steps k;
    membuf m = {NULL, 0, 0, 0};
    fcsim_plot *p = NULL;
    plot_layout l;
    size_t n, i, imin = 0, imax = 0, cap = 4 * PLOT_BUCKETS;
    double *x = malloc(cap * sizeof *x), *y = malloc(cap * sizeof *y);
    const svg_axis *ya;
    double tol;
    synthetic_steps(&k, 50000, 31337, 777);
    CHECK(plot_steps(&k, NULL, NAN, NAN, NULL, &m, &p) == FCSIM_OK);
    if (!p || !x || !y)
        return;
    plot_layout_compute(p, &l);
    ya = &l.panel[plot_series_panel(PS_SPEED)].y;
    /* 50 000 steps > PLOT_COLUMNS: an envelope, a point per column */
    n = element_points(m.data, "envelope", PS_SPEED, x, y, cap);
    CHECK(n > PLOT_BUCKETS / 2 && n <= 2 * PLOT_COLUMNS);
    for (i = 0; i < n; i++) {
        if (y[i] < y[imax])
            imax = i; /* pixels grow downwards */
        if (y[i] > y[imin])
            imin = i;
        CHECK(x[i] >= l.x.p0 - 0.005 && x[i] <= l.x.p1 + 0.005);
        CHECK(y[i] >= ya->p1 - 0.005 && y[i] <= ya->p0 + 0.005);
    }
    /* 0.005 px (the %.2f rounding) back in data units */
    tol = 0.005 * fabs((ya->d1 - ya->d0) / (ya->p1 - ya->p0));
    CHECK(fabs(svg_unmap(ya, y[imax]) - 42.25) <= tol);
    CHECK(fabs(svg_unmap(ya, y[imin]) - 1.5) <= tol);
    /* the envelope's points are at the column middles: half a pixel */
    tol = 0.505 * fabs((l.x.d1 - l.x.d0) / (l.x.p1 - l.x.p0));
    CHECK(fabs(svg_unmap(&l.x, x[imax]) - 0.5 * 31338) <= tol);
    CHECK(fabs(svg_unmap(&l.x, x[imin]) - 0.5 * 778) <= tol);
    /* the axis starts at the first interval's start and covers the data */
    CHECK(l.x.d0 == 0 && l.x.d1 == 25000);
    CHECK(ya->d0 <= 1.5 && ya->d1 >= 42.25);
    /* the time axis has 1-2-5 ticks */
    CHECK(is_nice(l.x_step));
    fcsim_plot_free(p);
    free(x);
    free(y);
    free(k.s);
    free(m.data);
}

TEST(plot_memory_is_bounded_and_keeps_extremes)
{
    fcsim_plot *p = NULL;
    fcsim_step s;
    fcsim_error err;
    unsigned long i, n = 3000000;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    size_t b;
    CHECK(fcsim_plot_new(NULL, NAN, NAN, &p, &err) == FCSIM_OK);
    if (!p)
        return;
    memset(&s, 0, sizeof s);
    s.gear = 'F';
    for (i = 0; i < n; i++) {
        s.time_s = 0.1 * (double)(i + 1);
        s.speed_kmh = (double)((i * 7919u) % 10007u);
        fcsim_plot_step(p, &s);
    }
    CHECK(p->nb <= PLOT_BUCKETS && p->nb > PLOT_BUCKETS / 2);
    for (b = 0; b < p->nb; b++) {
        lo = fmin(lo, p->b[b].lo[PS_SPEED]);
        hi = fmax(hi, p->b[b].hi[PS_SPEED]);
    }
    CHECK(lo == 0 && hi == 10006);
    CHECK(p->steps == n);
    fcsim_plot_free(p);
}

TEST(plot_integrals_match_the_run_audit)
{
    steps k;
    fcsim_summary sum;
    fcsim_vehicle *v = NULL;
    fcsim_error err;
    fcsim_plot *p = NULL, *w = NULL;
    membuf m = {NULL, 0, 0, 0};
    const fcsim_energy *e = &sum.energy_kj;
    double cells = 0, dist = 0, fuel = 0;
    size_t i;
    CHECK(reference_steps(&k, &sum) == 0);
    CHECK(fcsim_vehicle_load(REF_VEHICLE, &v, &err) == FCSIM_OK);
    CHECK(plot_steps(&k, v, NAN, NAN, NULL, &m, &p) == FCSIM_OK);
    if (!p)
        return;
    CHECK_REL(p->duration, sum.duration_s, 1e-12);
    CHECK_REL(p->e[PA_ENGINE], e->engine_work, 1e-9);
    CHECK_REL(p->e[PA_PUMP] - p->e[PA_TURBINE], e->converter_loss, 1e-9);
    CHECK_REL(p->e[PA_AUX], e->auxiliaries, 1e-9);
    CHECK_REL(p->e[PA_HYD] / p->eta_hm, e->hydraulic, 1e-9);
    CHECK_REL(p->e[PA_WHEEL], e->wheel_traction, 1e-6);
    CHECK_REL((p->fuel1 - p->fuel0) * p->lhv, e->fuel, 1e-12);
    for (i = 0; i < (size_t)(p->hx * p->hy); i++)
        cells += p->hist[i];
    CHECK_REL(cells + p->hist_out, sum.duration_s, 1e-9);
    /* a window (10, 20]: 40 steps, cumulative values from the window start */
    m.len = 0;
    CHECK(plot_steps(&k, v, 10, 20, NULL, &m, &w) == FCSIM_OK);
    for (i = 0; i < k.n; i++)
        if (k.s[i].time_s > 10 && k.s[i].time_s <= 20) {
            dist += k.s[i].speed_kmh / 3.6 * 0.25;
            fuel += k.s[i].fuel_g_per_h * 0.25 / 3600;
        }
    if (w) {
        CHECK(w->steps == 40);
        CHECK_REL(w->duration, 10, 1e-12);
        CHECK(fabs((w->dist1 - w->dist0) - dist) < 1e-9);
        CHECK(fabs((w->fuel1 - w->fuel0) - fuel) < 1e-9);
    }
    fcsim_plot_free(w);
    fcsim_plot_free(p);
    fcsim_vehicle_free(v);
    free(k.s);
    free(m.data);
}

/* A pseudo-random value in [0, 50) from step i (deterministic). */
static double noise(size_t i)
{
    return (double)((i * 2654435761u) % 50021u) / 1000.4;
}

TEST(plot_envelope_holds_each_columns_extremes)
{
    /* 16 steps per pixel column, stamped at i - 0.5 in the window
     * (0, N]: the buckets (16 steps once compacted) are the columns */
    size_t n = (size_t)PLOT_COLUMNS * 16, i, m;
    steps k;
    membuf out = {NULL, 0, 0, 0};
    fcsim_plot *p = NULL;
    plot_layout l;
    plot_column *col = malloc(PLOT_COLUMNS * sizeof *col);
    double *x = malloc(4 * PLOT_COLUMNS * sizeof *x);
    double *y = malloc(4 * PLOT_COLUMNS * sizeof *y);
    const svg_axis *ya;
    double tol;
    int c;
    memset(&k, 0, sizeof k);
    for (i = 1; i <= n; i++) {
        fcsim_step s;
        memset(&s, 0, sizeof s);
        s.time_s = (double)i - 0.5;
        s.speed_kmh = noise(i);
        s.gear = 'F';
        keep_step(&k, &s);
    }
    CHECK(plot_steps(&k, NULL, 0, (double)n, NULL, &out, &p) == FCSIM_OK);
    if (!p || !col || !x || !y)
        return;
    plot_layout_compute(p, &l);
    CHECK(l.x.d0 == 0 && l.x.d1 == (double)n);
    plot_series_columns(p, PS_SPEED, &l.x, col);
    ya = &l.panel[plot_series_panel(PS_SPEED)].y;
    m = element_points(out.data, "envelope", PS_SPEED, x, y, 4 * PLOT_COLUMNS);
    CHECK(m == 2 * PLOT_COLUMNS);
    tol = 0.005 * fabs((ya->d1 - ya->d0) / (ya->p1 - ya->p0));
    for (c = 0; c < PLOT_COLUMNS; c++) {
        /* the data of column c: steps 16c + 1 .. 16c + 16 */
        double lo = HUGE_VAL, hi = -HUGE_VAL, sum = 0;
        for (i = 16 * (size_t)c + 1; i <= 16 * (size_t)c + 16; i++) {
            lo = fmin(lo, noise(i));
            hi = fmax(hi, noise(i));
            sum += noise(i);
        }
        CHECK(col[c].set && col[c].lo == lo && col[c].hi == hi);
        CHECK(col[c].n == 16 && fabs(col[c].sum / 16 - sum / 16) <= 1e-12 * hi);
        /* the polygon: max left to right, then min right to left */
        CHECK(fabs(svg_unmap(ya, y[c]) - hi) <= tol);
        CHECK(fabs(svg_unmap(ya, y[2 * PLOT_COLUMNS - 1 - (size_t)c]) - lo) <= tol);
        CHECK(fabs(x[c] - (l.x.p0 + c + 0.5)) <= 0.005);
    }
    /* the mean line: one point per column, at the column's mean */
    m = polyline_points(out.data, PS_SPEED, x, y, 4 * PLOT_COLUMNS);
    CHECK(m == PLOT_COLUMNS);
    for (c = 0; c < PLOT_COLUMNS && (size_t)c < m; c++)
        CHECK(fabs(svg_unmap(ya, y[c]) - col[c].sum / 16) <= tol);
    fcsim_plot_free(p);
    free(k.s);
    free(out.data);
    /* buckets across column edges (50 000 steps, 1.5 buckets a column):
     * each column's min and max are values of steps in that column */
    memset(&out, 0, sizeof out);
    synthetic_steps(&k, 50000, 31337, 777);
    CHECK(plot_steps(&k, NULL, NAN, NAN, NULL, &out, &p) == FCSIM_OK);
    if (!p)
        return;
    plot_layout_compute(p, &l);
    plot_series_columns(p, PS_SPEED, &l.x, col);
    for (c = 0; c < PLOT_COLUMNS; c++) {
        int lo_found = 0, hi_found = 0;
        for (i = 0; i < k.n; i++) {
            double f = (k.s[i].time_s - l.x.d0) / (l.x.d1 - l.x.d0) * PLOT_COLUMNS;
            if (f < c || (f >= c + 1 && c < PLOT_COLUMNS - 1))
                continue; /* the axis' end belongs to the last column */
            lo_found |= k.s[i].speed_kmh == col[c].lo;
            hi_found |= k.s[i].speed_kmh == col[c].hi;
        }
        CHECK(!col[c].set || (lo_found && hi_found));
    }
    fcsim_plot_free(p);
    free(col);
    free(x);
    free(y);
    free(k.s);
    free(out.data);
}

TEST(plot_short_series_is_drawn_point_by_point)
{
    /* fewer steps than pixel columns: the exact polyline, no envelope */
    steps k;
    membuf out = {NULL, 0, 0, 0};
    fcsim_plot *p = NULL;
    plot_layout l;
    size_t n = PLOT_COLUMNS - 8, m, i;
    double *x = malloc(2 * n * sizeof *x), *y = malloc(2 * n * sizeof *y);
    double tx, ty;
    const svg_axis *ya;
    synthetic_steps(&k, n, 100, 200);
    CHECK(plot_steps(&k, NULL, NAN, NAN, NULL, &out, &p) == FCSIM_OK);
    if (!p || !x || !y)
        return;
    CHECK(strstr(out.data, "class=\"envelope") == NULL);
    plot_layout_compute(p, &l);
    ya = &l.panel[plot_series_panel(PS_SPEED)].y;
    m = polyline_points(out.data, PS_SPEED, x, y, 2 * n);
    CHECK(m == n);
    tx = 0.005 * fabs((l.x.d1 - l.x.d0) / (l.x.p1 - l.x.p0));
    ty = 0.005 * fabs((ya->d1 - ya->d0) / (ya->p1 - ya->p0));
    for (i = 0; i < m && i < n; i++) {
        CHECK(fabs(svg_unmap(&l.x, x[i]) - k.s[i].time_s) <= tx);
        CHECK(fabs(svg_unmap(ya, y[i]) - k.s[i].speed_kmh) <= ty);
    }
    fcsim_plot_free(p);
    free(x);
    free(y);
    free(k.s);
    free(out.data);
}

/* The rects of the first panel's infeasible bands: their count, and the
 * x and width of the first `max`. */
static size_t band_rects(const char *svgtext, double *x, double *w, size_t max)
{
    const char *p = strstr(svgtext, "<g class=\"infeasible\"");
    const char *end = p ? strstr(p, "</g>") : NULL;
    size_t n = 0;
    while (p && (p = strstr(p, "<rect x=\"")) && p < end) {
        char *e;
        double xv = strtod(p + 9, &e);
        const char *q = strstr(e, "width=\"");
        if (n < max && q) {
            x[n] = xv;
            w[n] = strtod(q + 7, NULL);
        }
        n++;
        p = e;
    }
    return n;
}

/* Count of `needle` in `hay`. */
static size_t count_of(const char *hay, const char *needle)
{
    size_t n = 0;
    while ((hay = strstr(hay, needle)) != NULL) {
        n++;
        hay += strlen(needle);
    }
    return n;
}

TEST(plot_shades_infeasible_intervals)
{
    /* 6000 steps of 0.1 s over 600 s (0.66 s a pixel) */
    steps k;
    membuf out = {NULL, 0, 0, 0};
    fcsim_plot *p = NULL;
    plot_layout l;
    double x[8], w[8];
    size_t i, nb;
    memset(&k, 0, sizeof k);
    for (i = 0; i < 6000; i++) {
        fcsim_step s;
        memset(&s, 0, sizeof s);
        s.time_s = 0.1 * (double)(i + 1);
        s.speed_kmh = 5;
        s.gear = 'F';
        if (i >= 1000 && i < 1100)
            s.flags = FCSIM_FLAG_OVERLOAD;              /* (100, 110] s */
        if (i == 2000)
            s.flags = FCSIM_FLAG_NEUTRAL;               /* one interval */
        if (i >= 3000 && i <= 3010)
            s.flags = FCSIM_FLAG_MAP_EXTRAPOLATED;      /* a notice */
        if (i == 4000)
            s.flags = FCSIM_FLAG_LIFT;
        if (i == 4002)
            s.flags = FCSIM_FLAG_RELIEF;                /* 0.1 s apart */
        if (i == 5000)
            s.flags = FCSIM_FLAG_PLUGGING | FCSIM_FLAG_MAP_EXTRAPOLATED;
        keep_step(&k, &s);
    }
    CHECK(plot_steps(&k, NULL, NAN, NAN, NULL, &out, &p) == FCSIM_OK);
    if (!p)
        return;
    CHECK(p->infeasible == 104 && p->nruns == 5);
    CHECK_HAS(out.data, ">104 infeasible intervals (");
    plot_layout_compute(p, &l);
    nb = band_rects(out.data, x, w, 8);
    CHECK(nb == 4); /* 4002 merges with 4000: closer than a pixel */
    CHECK(count_of(out.data, "<g class=\"infeasible\"") == PLOT_PANELS);
    if (nb == 4) {
        CHECK(fabs(x[0] - svg_map(&l.x, 100)) <= 0.006);
        CHECK(fabs(x[0] + w[0] - svg_map(&l.x, 110)) <= 0.011);
        CHECK(fabs(w[1] - 1) <= 1e-9); /* one interval: 1 px wide */
        CHECK(fabs(svg_map(&l.x, 200.05) - (x[1] + 0.5)) <= 0.011);
        CHECK(x[2] < svg_map(&l.x, 400) && x[2] + w[2] > svg_map(&l.x, 400.3));
        CHECK(x[3] < svg_map(&l.x, 500.05) && x[3] + w[3] > svg_map(&l.x, 500.05));
        /* the map_extrapolated notice is not shaded */
        CHECK(x[3] > svg_map(&l.x, 301.1));
    }
    fcsim_plot_free(p);
    free(out.data);
    /* a window holds its own intervals only; none: no band, "0 ..." */
    memset(&out, 0, sizeof out);
    CHECK(plot_steps(&k, NULL, 0, 60, NULL, &out, NULL) == FCSIM_OK);
    CHECK_HAS(out.data, ">0 infeasible intervals</text>");
    CHECK(strstr(out.data, "class=\"infeasible\"") == NULL);
    free(out.data);
    free(k.s);
}

TEST(plot_infeasible_runs_are_bounded)
{
    /* every other interval infeasible: more runs than kept */
    fcsim_plot *p = NULL;
    fcsim_step s;
    fcsim_error err;
    unsigned long i, n = 20000;
    size_t r = 0;
    int covered = 1;
    CHECK(fcsim_plot_new(NULL, NAN, NAN, &p, &err) == FCSIM_OK);
    if (!p)
        return;
    memset(&s, 0, sizeof s);
    s.gear = 'F';
    for (i = 0; i < n; i++) {
        s.time_s = (double)(i + 1);
        s.flags = i % 2 ? FCSIM_FLAG_OVERSPEED : 0;
        fcsim_plot_step(p, &s);
    }
    CHECK(p->infeasible == n / 2);
    CHECK(p->nruns <= PLOT_RUNS && p->nruns > PLOT_RUNS / 2);
    for (i = 1; i < p->nruns; i++)
        CHECK(p->run_t0[i] > p->run_t1[i - 1]);
    /* every flagged interval (i, i + 1] lies in a run */
    for (i = 1; i < n; i += 2) {
        while (r < p->nruns && p->run_t1[r] < (double)i + 1)
            r++;
        if (r == p->nruns || p->run_t0[r] > (double)i)
            covered = 0;
    }
    CHECK(covered);
    fcsim_plot_free(p);
}
