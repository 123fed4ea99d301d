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
        "  -h, --help                  show this help and the vehicle.ini "
        "keys\n"
        "  -V, --version               show the version\n"
        "\n"
        "Exit status: 0 ok; 1 expectation failed; 2 usage error; 3 input or "
        "output\n"
        "error (message 'PATH:LINE:COL: ...' on stderr, no output file); 4 "
        "infeasible\n"
        "intervals under --strict.\n",
        prog);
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
} outfile;

/* Same file (device and inode) as an existing path? */
static int same_file(const struct stat *a, const char *path)
{
    struct stat b;
    return stat(path, &b) == 0 && a->st_dev == b.st_dev &&
           a->st_ino == b.st_ino;
}

/* Refuse a target that is one of the inputs; 0 or -1 (message printed). */
static int check_not_input(const char *target, const char *cycle,
                           const fcsim_vehicle *v)
{
    struct stat st;
    size_t i;
    const char *in;
    if (stat(target, &st) != 0)
        return 0;
    if (same_file(&st, cycle)) {
        fprintf(stderr, "%s: refusing to write the per-step CSV over the "
                        "cycle file; choose another --steps path\n", target);
        return -1;
    }
    for (i = 0; (in = fcsim_vehicle_file(v, i)) != NULL; i++)
        if (same_file(&st, in)) {
            fprintf(stderr, "%s: refusing to write the per-step CSV over the "
                            "input file %s; choose another --steps path\n",
                    target, in);
            return -1;
        }
    return 0;
}

/* Open the output; 0 or -1 (message printed). */
static int out_open(outfile *o, const char *target)
{
    struct stat st;
    memset(o, 0, sizeof *o);
    o->target = strcmp(target, "-") == 0 ? NULL : target;
    if (!o->target) {
        o->f = tmpfile();
    } else if (stat(target, &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode)) {
            fprintf(stderr, "%s: is a folder; give a file name for --steps\n",
                    target);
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
        fprintf(stderr, "%s: cannot write the per-step CSV: %s\n",
                o->target ? o->target : "stdout", strerror(errno));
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
        fprintf(stderr, "%s: cannot write the per-step CSV: %s\n", name,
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
    outfile out;
    size_t i;
    int code = EXIT_INPUT, have_out = 0;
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
    }
    if (fcsim_run_file(v, o->cycle, have_out ? on_step : NULL,
                       have_out ? &out : NULL, &s, &err) != FCSIM_OK) {
        if (err.status == FCSIM_ESTOPPED)
            fprintf(stderr, "%s: cannot write the per-step CSV: %s\n",
                    o->steps, strerror(out.saved_errno));
        else
            report_error(&err);
        goto done;
    }
    if (have_out) {
        have_out = 0;
        if (out_commit(&out) < 0)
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

int main(int argc, char **argv)
{
    options o;
    int done, code;
    if (argc >= 2 && strcmp(argv[1], "cycle") == 0)
        return cmd_cycle(argc, argv);
    code = parse_options(argc, argv, &o, &done);
    if (code == EXIT_OK && !done)
        code = simulate(&o);
    free(o.sets);
    return code;
}
