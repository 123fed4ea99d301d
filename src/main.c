/* main.c -- the fcsim command: the only code that talks to the user. */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fcsim.h"

enum exit_code {
    EXIT_OK = 0,
    EXIT_EXPECT = 1,
    EXIT_USAGE = 2,
    EXIT_INPUT = 3,
    EXIT_STRICT = 4
};

static const char *prog = "fcsim";

/* ------------------------------------------------------------------ */
/* Messages                                                             */
/* ------------------------------------------------------------------ */

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "%s: ", prog);
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\nTry '%s --help' for the options.\n", prog);
    return EXIT_USAGE;
}

static int report_error(const fcsim_error *err)
{
    fprintf(stderr, "%s\n", err->text);
    return err->status == FCSIM_EARG ? EXIT_USAGE : EXIT_INPUT;
}

static void print_keys(FILE *f)
{
    size_t i;
    const char *section = "";
    fprintf(f, "\nvehicle.ini keys (* required, (x) default, [table] CSV path):\n");
    for (i = 0; i < fcsim_param_count(); i++) {
        const fcsim_param_info *p = fcsim_param(i);
        char def[64] = "";
        if (strcmp(p->section, section) != 0) {
            fprintf(f, "  [%s]\n", p->section);
            section = p->section;
        }
        if (p->kind == FCSIM_PARAM_REQUIRED)
            snprintf(def, sizeof def, "*");
        else if (p->kind == FCSIM_PARAM_DEFAULT)
            snprintf(def, sizeof def, "(%g)", p->default_value);
        else if (p->kind == FCSIM_PARAM_TABLE)
            snprintf(def, sizeof def, "[table] *");
        fprintf(f, "    %-30s %-10s %-9s %s\n", p->key, def, p->unit, p->help);
    }
}

static void print_help(void)
{
    printf(
        "Usage: %s [OPTIONS] CYCLE.csv VEHICLE.ini\n"
        "Backward-facing drive-cycle fuel-consumption simulator.\n"
        "\n"
        "Options:\n"
        "  -o, --steps FILE            write the per-step CSV to FILE ('-' = "
        "stdout)\n"
        "  -s, --set SECTION.KEY=VALUE override one vehicle.ini value "
        "(repeatable;\n"
        "                              table paths relative to the current "
        "folder)\n"
        "  -f, --format text|json|csv  summary format on stdout (default "
        "text)\n"
        "      --no-header             csv summary without its header line\n"
        "      --expect-lph X[:PCT]    exit 1 unless fuel L/h is within PCT %% "
        "(default 5)\n"
        "                              of X\n"
        "      --strict                infeasible intervals (overload, "
        "overspeed, traction\n"
        "                              in neutral, lift flow limited) are "
        "errors: exit 4\n"
        "      --plot FILE.svg         write the charts of the run (docs/plots.md)"
        "\n"
        "  -h, --help                  show this help and the vehicle.ini "
        "keys\n"
        "  -V, --version               show the version\n"
        "\n"
        "Exit status: 0 ok; 1 expectation failed; 2 usage error; 3 input or "
        "output\n"
        "error (message 'PATH:LINE:COL: ...' on stderr, no output file); 4 "
        "infeasible\n"
        "intervals under --strict.\n"
        "\n"
        "Other commands:\n"
        "  %s plot STEPS.csv ...   SVG charts of a per-step CSV (%s plot "
        "--help)\n"
        "  %s cycle vdi2198 ...    write a VDI 2198-style cycle\n",
        prog, prog, prog, prog);
    print_keys(stdout);
}

/* ------------------------------------------------------------------ */
/* Options                                                              */
/* ------------------------------------------------------------------ */

typedef struct options {
    const char *steps;
    const char **sets;
    size_t nsets;
    fcsim_format format;
    int header;
    int strict;
    int expect;
    double expect_lph, expect_pct;
    const char *cycle, *vehicle;
    const char *plot;   /* --plot FILE.svg, or NULL */
} options;

/* Parse "X[:PCT]"; 0 or -1. */
static int parse_expect(const char *s, double *x, double *pct)
{
    char *end;
    errno = 0;
    *x = strtod(s, &end);
    *pct = 5;
    if (end == s || errno || !isfinite(*x) || *x <= 0)
        return -1;
    if (*end == ':') {
        const char *p = end + 1;
        *pct = strtod(p, &end);
        if (end == p || errno || !isfinite(*pct) || *pct < 0)
            return -1;
    }
    return *end == '\0' ? 0 : -1;
}

/* Non-zero when s looks like SECTION.KEY=VALUE. */
static int is_assignment(const char *s)
{
    const char *eq = strchr(s, '=');
    const char *dot = strchr(s, '.');
    return eq && dot && dot > s && dot + 1 < eq;
}

/* Parse argv; EXIT_OK, or an exit code to return (after printing). */
static int parse_options(int argc, char **argv, options *o, int *done)
{
    static const struct option longs[] = {
        {"steps", required_argument, NULL, 'o'},
        {"set", required_argument, NULL, 's'},
        {"format", required_argument, NULL, 'f'},
        {"no-header", no_argument, NULL, 'H'},
        {"expect-lph", required_argument, NULL, 'E'},
        {"strict", no_argument, NULL, 'S'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {"plot", required_argument, NULL, 'P'},
        {NULL, 0, NULL, 0}};
    int c;
    *done = 0;
    memset(o, 0, sizeof *o);
    o->header = 1;
    o->sets = calloc((size_t)argc, sizeof *o->sets);
    if (!o->sets)
        return usage_error("%s", "out of memory");
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":o:s:f:hV", longs, NULL)) != -1) {
        switch (c) {
        case 'o': o->steps = optarg; break;
        case 's':
            if (!is_assignment(optarg))
                return usage_error("--set '%s': expected SECTION.KEY=VALUE "
                                   "(e.g. vehicle.mass_kg=8510)",
                                   optarg);
            o->sets[o->nsets++] = optarg;
            break;
        case 'f':
            if (strcmp(optarg, "text") == 0)
                o->format = FCSIM_FORMAT_TEXT;
            else if (strcmp(optarg, "json") == 0)
                o->format = FCSIM_FORMAT_JSON;
            else if (strcmp(optarg, "csv") == 0)
                o->format = FCSIM_FORMAT_CSV;
            else
                return usage_error("--format '%s': expected text, json or csv",
                                   optarg);
            break;
        case 'H': o->header = 0; break;
        case 'E':
            if (parse_expect(optarg, &o->expect_lph, &o->expect_pct) < 0)
                return usage_error("--expect-lph '%s': expected X or X:PCT "
                                   "with X > 0 L/h and PCT >= 0 %%",
                                   optarg);
            o->expect = 1;
            break;
        case 'S': o->strict = 1; break;
        case 'P':
            if (strcmp(optarg, "-") == 0)
                return usage_error("--plot '%s': give an SVG file name",
                                   optarg);
            o->plot = optarg;
            break;
        case 'h': print_help(); *done = 1; return EXIT_OK;
        case 'V': printf("fcsim %s\n", FCSIM_VERSION); *done = 1; return EXIT_OK;
        case ':': return usage_error("option '%s' needs a value", argv[optind - 1]);
        default: return usage_error("unknown option '%s'", argv[optind - 1]);
        }
    }
    if (argc - optind != 2)
        return usage_error("%s", argc - optind < 2
                                     ? "expected CYCLE.csv and VEHICLE.ini"
                                     : "too many arguments; expected CYCLE.csv "
                                       "and VEHICLE.ini");
    o->cycle = argv[optind];
    o->vehicle = argv[optind + 1];
    if (o->plot && o->steps && strcmp(o->plot, o->steps) == 0)
        return usage_error("--plot '%s' is also the --steps file; give two "
                           "names", o->plot);
    return EXIT_OK;
}

/* ------------------------------------------------------------------ */
/* Output files: written under a temporary name, renamed on success     */
/* ------------------------------------------------------------------ */

typedef struct outfile {
    const char *target;  /* user's path, or NULL for stdout */
    char *tmp;           /* temporary path (NULL: writing in place) */
    FILE *f;
    int failed;          /* a write failed */
    int saved_errno;
    const char *what;    /* for messages: "the per-step CSV", "the SVG" */
    const char *opt;     /* the option that names the file */
} outfile;

/* Same file (device and inode) as an existing path? */
static int same_file(const struct stat *a, const char *path)
{
    struct stat b;
    return stat(path, &b) == 0 && a->st_dev == b.st_dev &&
           a->st_ino == b.st_ino;
}

/* Refuse a target (`what`, named by option `opt`) that is the input file
 * `in0` (`in0_what`) or a file of v (may be NULL); 0 or -1 (printed). */
static int check_not_input_as(const char *target, const char *in0,
                              const char *in0_what, const fcsim_vehicle *v,
                              const char *what, const char *opt)
{
    struct stat st;
    size_t i;
    const char *in;
    if (stat(target, &st) != 0)
        return 0;
    if (same_file(&st, in0)) {
        fprintf(stderr, "%s: refusing to write %s over the %s; choose "
                        "another %s path\n", target, what, in0_what, opt);
        return -1;
    }
    for (i = 0; v && (in = fcsim_vehicle_file(v, i)) != NULL; i++)
        if (same_file(&st, in)) {
            fprintf(stderr, "%s: refusing to write %s over the input file %s; "
                            "choose another %s path\n", target, what, in, opt);
            return -1;
        }
    return 0;
}

static int check_not_input(const char *target, const char *cycle,
                           const fcsim_vehicle *v)
{
    return check_not_input_as(target, cycle, "cycle file", v,
                              "the per-step CSV", "--steps");
}

/* Open the output (`what`, named by option `opt`); 0 or -1 (printed). */
static int out_open_as(outfile *o, const char *target, const char *what,
                       const char *opt)
{
    struct stat st;
    memset(o, 0, sizeof *o);
    o->what = what;
    o->opt = opt;
    o->target = strcmp(target, "-") == 0 ? NULL : target;
    if (!o->target) {
        o->f = tmpfile();
    } else if (stat(target, &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode)) {
            fprintf(stderr, "%s: is a folder; give a file name for %s\n",
                    target, o->opt);
            return -1;
        }
        o->f = fopen(target, "w"); /* a device or FIFO: write in place */
    } else {
        const char *slash = strrchr(target, '/');
        size_t dl = slash ? (size_t)(slash - target) + 1 : 0;
        int fd;
        o->tmp = malloc(dl + 16);
        if (!o->tmp)
            return -1;
        memcpy(o->tmp, target, dl);
        memcpy(o->tmp + dl, ".fcsim-XXXXXX", 14);
        fd = mkstemp(o->tmp);
        if (fd >= 0) {
            mode_t mask = umask(0);
            umask(mask);
            fchmod(fd, 0666 & ~mask);
            o->f = fdopen(fd, "w");
            if (!o->f)
                close(fd);
        }
    }
    if (!o->f) {
        fprintf(stderr, "%s: cannot write %s: %s\n",
                o->target ? o->target : "stdout", o->what, strerror(errno));
        if (o->tmp) {
            unlink(o->tmp);
            free(o->tmp);
            o->tmp = NULL;
        }
        return -1;
    }
    setvbuf(o->f, NULL, _IOFBF, 1 << 20);
    return 0;
}

static int out_open(outfile *o, const char *target)
{
    return out_open_as(o, target, "the per-step CSV", "--steps");
}

static void out_write(outfile *o, const char *s, size_t n)
{
    if (!o->failed && fwrite(s, 1, n, o->f) != n) {
        o->failed = 1;
        o->saved_errno = errno;
    }
}

/* Drop a failed output. */
static void out_discard(outfile *o)
{
    if (o->f)
        fclose(o->f);
    if (o->tmp)
        unlink(o->tmp);
    free(o->tmp);
    memset(o, 0, sizeof *o);
}

/* Copy a finished temporary stream to stdout; 0 or -1. */
static int copy_to_stdout(FILE *f)
{
    char buf[1 << 16];
    size_t n;
    rewind(f);
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        if (fwrite(buf, 1, n, stdout) != n)
            return -1;
    return ferror(f) || fflush(stdout) != 0 ? -1 : 0;
}

/* Finish the output: flush, close, rename; 0 or -1 (message printed). */
static int out_commit(outfile *o)
{
    const char *name = o->target ? o->target : "stdout";
    if (!o->failed && fflush(o->f) != 0) {
        o->failed = 1;
        o->saved_errno = errno;
    }
    if (!o->failed && !o->target && copy_to_stdout(o->f) < 0) {
        o->failed = 1;
        o->saved_errno = errno;
    }
    if (fclose(o->f) != 0 && !o->failed) {
        o->failed = 1;
        o->saved_errno = errno;
    }
    o->f = NULL;
    if (!o->failed && o->tmp && rename(o->tmp, o->target) != 0) {
        o->failed = 1;
        o->saved_errno = errno;
    }
    if (o->failed) {
        fprintf(stderr, "%s: cannot write %s: %s\n", name, o->what,
                strerror(o->saved_errno));
        out_discard(o);
        return -1;
    }
    free(o->tmp);
    o->tmp = NULL;
    return 0;
}

static int on_step(void *user, const fcsim_step *s)
{
    outfile *o = user;
    char line[1024];
    size_t n = fcsim_format_step(line, sizeof line, s);
    out_write(o, line, n < sizeof line ? n : sizeof line - 1);
    return o->failed;
}

/* ------------------------------------------------------------------ */
/* The run                                                              */
/* ------------------------------------------------------------------ */

/* Where a run's steps go: the per-step CSV and/or a plot. */
typedef struct run_out {
    outfile *steps;
    fcsim_plot *plot;
} run_out;

static int on_run_step(void *user, const fcsim_step *s)
{
    run_out *r = user;
    if (r->plot)
        fcsim_plot_step(r->plot, s);
    return r->steps ? on_step(r->steps, s) : 0;
}

static int emit_out(void *user, const char *text, size_t len);

/* Format a finished plot into its open output; 0, or -1 (printed; the
 * output is discarded unless a write failed, which out_commit reports). */
static int plot_to(outfile *out, fcsim_plot *plot, const char *title,
                   const char *source, const fcsim_summary *s)
{
    fcsim_error err;
    if (fcsim_plot_write(plot, title, s, emit_out, out, &err) == FCSIM_OK ||
        err.status == FCSIM_ESTOPPED)
        return 0;
    fprintf(stderr, "%s: %s\n", source, err.message);
    out_discard(out);
    return -1;
}

/* Collector and output for --plot; 0 or -1 (printed). */
static int plot_open(const options *o, const fcsim_vehicle *v,
                     fcsim_plot **plot, outfile *out)
{
    fcsim_error err;
    if (check_not_input_as(o->plot, o->cycle, "cycle file", v, "the SVG",
                           "--plot") < 0)
        return -1;
    if (fcsim_plot_new(v, NAN, NAN, plot, &err) != FCSIM_OK) {
        report_error(&err);
        return -1;
    }
    return out_open_as(out, o->plot, "the SVG", "--plot");
}

static int print_summary(const options *o, const fcsim_summary *s)
{
    char small[4096], *buf = small;
    size_t n = fcsim_format_summary(small, sizeof small, s, o->format,
                                    o->header);
    if (n >= sizeof small) {
        buf = malloc(n + 1);
        if (!buf)
            return -1;
        fcsim_format_summary(buf, n + 1, s, o->format, o->header);
    }
    if (o->format == FCSIM_FORMAT_TEXT)
        printf("fcsim %s: %s on %s\n\n", FCSIM_VERSION, o->cycle, o->vehicle);
    fwrite(buf, 1, n, stdout);
    if (buf != small)
        free(buf);
    return fflush(stdout) == 0 ? 0 : -1;
}

/* Exit code for the checks on a finished run (messages on stderr). */
static int verdict(const options *o, const fcsim_summary *s)
{
    if (o->strict && s->infeasible_steps > 0) {
        fprintf(stderr,
                "%s: %lu infeasible intervals (overload %lu, overspeed %lu, "
                "traction in neutral %lu, lift flow limited %lu); the first "
                "ends at %.3f s (--strict)\n",
                o->cycle, s->infeasible_steps, s->overload_steps,
                s->overspeed_steps, s->neutral_traction_steps,
                s->lift_limited_steps, s->first_infeasible_s);
        return EXIT_STRICT;
    }
    if (o->expect) {
        double dev = 100 * (s->fuel_l_per_h - o->expect_lph) / o->expect_lph;
        int ok = fabs(dev) <= o->expect_pct;
        fprintf(stderr, "%s: fuel %.4g L/h is %+.2f %% from the expected %g "
                        "L/h (tolerance %g %%): %s\n",
                prog, s->fuel_l_per_h, dev, o->expect_lph, o->expect_pct,
                ok ? "ok" : "FAILED");
        if (!ok)
            return EXIT_EXPECT;
    }
    return EXIT_OK;
}

static int simulate(const options *o)
{
    fcsim_error err;
    fcsim_vehicle *v = NULL;
    fcsim_summary s;
    outfile out, pout;
    fcsim_plot *plot = NULL;
    run_out ro = {NULL, NULL};
    size_t i;
    int code = EXIT_INPUT, have_out = 0, have_plot = 0;
    if (fcsim_vehicle_load(o->vehicle, &v, &err) != FCSIM_OK)
        return report_error(&err);
    for (i = 0; i < o->nsets; i++)
        if (fcsim_vehicle_set(v, o->sets[i], "--set", &err) != FCSIM_OK) {
            code = report_error(&err);
            goto done;
        }
    if (fcsim_vehicle_check(v, &err) != FCSIM_OK) {
        code = report_error(&err);
        goto done;
    }
    if (o->steps) {
        if ((strcmp(o->steps, "-") != 0 &&
             check_not_input(o->steps, o->cycle, v) < 0) ||
            out_open(&out, o->steps) < 0)
            goto done;
        have_out = 1;
        {
            char head[512];
            size_t n = fcsim_format_step_header(head, sizeof head);
            out_write(&out, head, n);
        }
        ro.steps = &out;
    }
    if (o->plot) {
        if (plot_open(o, v, &plot, &pout) < 0)
            goto done;
        have_plot = 1;
        ro.plot = plot;
    }
    if (fcsim_run_file(v, o->cycle, have_out || have_plot ? on_run_step : NULL,
                       &ro, &s, &err) != FCSIM_OK) {
        if (err.status == FCSIM_ESTOPPED)
            fprintf(stderr, "%s: cannot write the per-step CSV: %s\n",
                    o->steps, strerror(out.saved_errno));
        else
            report_error(&err);
        goto done;
    }
    if (have_plot) {
        char title[2 * FCSIM_PATH_MAX + 32];
        snprintf(title, sizeof title, "fcsim: %s on %s", o->cycle, o->vehicle);
        if (plot_to(&pout, plot, title, o->plot, &s) < 0) {
            have_plot = 0;
            goto done;
        }
    }
    if (have_out) {
        have_out = 0;
        if (out_commit(&out) < 0)
            goto done;
    }
    if (have_plot) {
        have_plot = 0;
        if (out_commit(&pout) < 0)
            goto done;
    }
    if (print_summary(o, &s) < 0) {
        fprintf(stderr, "%s: cannot write the summary to stdout: %s\n", prog,
                strerror(errno));
        goto done;
    }
    code = verdict(o, &s);
done:
    if (have_out)
        out_discard(&out);
    if (have_plot)
        out_discard(&pout);
    fcsim_plot_free(plot);
    fcsim_vehicle_free(v);
    return code;
}

/* ------------------------------------------------------------------ */
/* fcsim cycle vdi2198                                                  */
/* ------------------------------------------------------------------ */

static void print_cycle_help(void)
{
    size_t i;
    printf("Usage: %s cycle vdi2198 [OPTIONS] [-o FILE]\n"
           "Write a VDI 2198-style cycle CSV for counterbalance trucks "
           "(default: stdout).\n\nOptions (default in brackets):\n",
           prog);
    for (i = 0; i < fcsim_vdi2198_option_count(); i++) {
        const fcsim_param_info *p = fcsim_vdi2198_option(i);
        char head[64];
        snprintf(head, sizeof head, "--%s X", p->key);
        printf("  %-22s %s, %s [%g]\n", head, p->help, p->unit,
               p->default_value);
    }
    printf("  %-22s output file ('-' = stdout)\n  %-22s this help\n",
           "-o, --output FILE", "-h, --help");
}

static int emit_out(void *user, const char *text, size_t len)
{
    outfile *o = user;
    out_write(o, text, len);
    return o->failed;
}

static int cmd_cycle(int argc, char **argv)
{
    enum { MAXO = 64 };
    struct option longs[MAXO + 3];
    size_t i, n = fcsim_vdi2198_option_count();
    const char *output = "-";
    fcsim_vdi2198 *gen = NULL;
    fcsim_error err;
    outfile out;
    int c, idx, code = EXIT_INPUT;
    if (argc < 3 || strcmp(argv[2], "vdi2198") != 0) {
        if (argc >= 3 && (!strcmp(argv[2], "-h") || !strcmp(argv[2], "--help"))) {
            print_cycle_help();
            return EXIT_OK;
        }
        return usage_error("%s", "fcsim cycle: the only cycle type is "
                                 "'vdi2198' (fcsim cycle vdi2198 --help)");
    }
    if (n > MAXO || fcsim_vdi2198_new(&gen) != FCSIM_OK)
        return usage_error("%s", "out of memory");
    for (i = 0; i < n; i++) {
        longs[i].name = fcsim_vdi2198_option(i)->key;
        longs[i].has_arg = required_argument;
        longs[i].flag = NULL;
        longs[i].val = 1000 + (int)i;
    }
    longs[n].name = "output";
    longs[n].has_arg = required_argument;
    longs[n].flag = NULL;
    longs[n].val = 'o';
    longs[n + 1].name = "help";
    longs[n + 1].has_arg = no_argument;
    longs[n + 1].flag = NULL;
    longs[n + 1].val = 'h';
    memset(&longs[n + 2], 0, sizeof longs[n + 2]);
    opterr = 0;
    optind = 3;
    while ((c = getopt_long(argc, argv, ":o:h", longs, &idx)) != -1) {
        if (c == 'o') {
            output = optarg;
        } else if (c == 'h') {
            print_cycle_help();
            fcsim_vdi2198_free(gen);
            return EXIT_OK;
        } else if (c >= 1000) {
            const char *key = fcsim_vdi2198_option((size_t)(c - 1000))->key;
            if (fcsim_vdi2198_set(gen, key, optarg, &err) != FCSIM_OK) {
                code = usage_error("%s", err.message);
                goto done;
            }
        } else {
            code = usage_error(c == ':' ? "option '%s' needs a value"
                                        : "unknown option '%s'",
                               argv[optind - 1]);
            goto done;
        }
    }
    if (optind < argc) {
        code = usage_error("unexpected argument '%s'", argv[optind]);
        goto done;
    }
    if (out_open(&out, output) < 0)
        goto done;
    if (fcsim_vdi2198_write(gen, emit_out, &out, &err) != FCSIM_OK) {
        if (err.status == FCSIM_ESTOPPED)
            out_commit(&out); /* reports the write error */
        else {
            out_discard(&out);
            code = report_error(&err);
        }
        goto done;
    }
    code = out_commit(&out) < 0 ? EXIT_INPUT : EXIT_OK;
done:
    fcsim_vdi2198_free(gen);
    return code;
}

/* ------------------------------------------------------------------ */
/* fcsim plot                                                           */
/* ------------------------------------------------------------------ */

static void print_plot_help(void)
{
    printf("Usage: %s plot STEPS.csv [-o FILE.svg] [--from S] [--to S] "
           "[--vehicle VEHICLE.ini]\n"
           "Charts of a per-step CSV (written with %s CYCLE VEHICLE -o "
           "STEPS.csv) as one SVG:\n"
           "speed, engine/turbine speed, power split, cumulative fuel, the "
           "energy audit,\n"
           "and with --vehicle the engine map (docs/plots.md).\n\n"
           "  -o, --output FILE     the SVG ('-' = stdout, the default)\n"
           "      --from S          only steps with time_s > S\n"
           "      --to S            only steps with time_s <= S\n"
           "      --vehicle FILE    vehicle.ini: engine map, fuel density and "
           "heating value\n"
           "  -h, --help            this help\n",
           prog, prog);
}

typedef struct plot_opts {
    const char *output, *vehicle, *steps;
    double from, to;
} plot_opts;

/* A --from/--to value; 0 or -1. */
static int parse_time(const char *s, double *x)
{
    char *end;
    errno = 0;
    *x = strtod(s, &end);
    return end != s && *end == '\0' && !errno && isfinite(*x) ? 0 : -1;
}

/* Parse `fcsim plot` arguments; EXIT_OK (done set after --help) or a code. */
static int parse_plot(int argc, char **argv, plot_opts *po, int *done)
{
    static const struct option longs[] = {
        {"output", required_argument, NULL, 'o'},
        {"from", required_argument, NULL, 'F'},
        {"to", required_argument, NULL, 'T'},
        {"vehicle", required_argument, NULL, 'v'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    int c;
    *done = 0;
    memset(po, 0, sizeof *po);
    po->output = "-";
    po->from = po->to = NAN;
    opterr = 0;
    optind = 2;
    while ((c = getopt_long(argc, argv, ":o:h", longs, NULL)) != -1) {
        switch (c) {
        case 'o': po->output = optarg; break;
        case 'v': po->vehicle = optarg; break;
        case 'F':
        case 'T':
            if (parse_time(optarg, c == 'F' ? &po->from : &po->to) < 0)
                return usage_error("'%s': expected a time in seconds", optarg);
            break;
        case 'h': print_plot_help(); *done = 1; return EXIT_OK;
        case ':': return usage_error("option '%s' needs a value", argv[optind - 1]);
        default: return usage_error("unknown option '%s'", argv[optind - 1]);
        }
    }
    if (argc - optind != 1)
        return usage_error("%s", "plot: expected one STEPS.csv (fcsim "
                                 "plot --help)");
    po->steps = argv[optind];
    if (!(isnan(po->from) || isnan(po->to) || po->from < po->to))
        return usage_error("%s", "--from must be below --to");
    return EXIT_OK;
}

/* Read the steps and write the SVG; an exit code. */
static int plot_file(const plot_opts *po, const fcsim_vehicle *v)
{
    fcsim_error err;
    fcsim_plot *plot = NULL;
    outfile out;
    char title[2 * FCSIM_PATH_MAX + 32];
    int code = EXIT_INPUT;
    if (fcsim_plot_new(v, po->from, po->to, &plot, &err) != FCSIM_OK)
        return report_error(&err);
    if (fcsim_steps_read(po->steps, fcsim_plot_step, plot, &err) != FCSIM_OK) {
        code = report_error(&err);
        goto done;
    }
    if ((strcmp(po->output, "-") != 0 &&
         check_not_input_as(po->output, po->steps, "per-step CSV", v,
                            "the SVG", "-o") < 0) ||
        out_open_as(&out, po->output, "the SVG", "-o") < 0)
        goto done;
    snprintf(title, sizeof title, "fcsim plot: %s%s%s", po->steps,
             v ? " with " : "", v ? po->vehicle : "");
    if (plot_to(&out, plot, title, po->steps, NULL) == 0)
        code = out_commit(&out) < 0 ? EXIT_INPUT : EXIT_OK;
done:
    fcsim_plot_free(plot);
    return code;
}

static int cmd_plot(int argc, char **argv)
{
    plot_opts po;
    fcsim_error err;
    fcsim_vehicle *v = NULL;
    int done, code = parse_plot(argc, argv, &po, &done);
    if (code != EXIT_OK || done)
        return code;
    if (po.vehicle && fcsim_vehicle_load(po.vehicle, &v, &err) != FCSIM_OK)
        return report_error(&err);
    code = plot_file(&po, v);
    fcsim_vehicle_free(v);
    return code;
}

int main(int argc, char **argv)
{
    options o;
    int done, code;
    if (argc >= 2 && strcmp(argv[1], "cycle") == 0)
        return cmd_cycle(argc, argv);
    if (argc >= 2 && strcmp(argv[1], "plot") == 0)
        return cmd_plot(argc, argv);
    code = parse_options(argc, argv, &o, &done);
    if (code == EXIT_OK && !done)
        code = simulate(&o);
    free(o.sets);
    return code;
}
