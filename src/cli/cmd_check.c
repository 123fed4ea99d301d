/* cmd_check.c -- `fcsim check VEHICLE.ini`: the physics report of a
 * vehicle (fcsim_vehicle_report; docs/model.md v2.5), and the warnings a
 * run prints before its summary. */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/options.h"

void help_check(void)
{
    printf("Usage: %s check VEHICLE.ini [--set SECTION.KEY=VALUE ...] "
           "[--format text|json | -q]\n"
           "Physics report of a vehicle, what to check before trusting a "
           "data set: minimum\n"
           "BSFC, fuel at idle and at rated speed with no load, the largest "
           "marginal brake\n"
           "efficiency of the fuel map, the friction the map implies "
           "(Willans line) against\n"
           "the motoring curve, the converter stall point, the work pump's "
           "flow and\n"
           "pressures, and every warning (docs/model.md v2.5).\n\n"
           "  -s, --set SECTION.KEY=VALUE\n"
           "                              override one vehicle.ini value "
           "(repeatable)\n"
           "  -f, --format text|json      report format on stdout (default "
           "text)\n"
           "  -q, --quiet                 no report: the exit status, and the "
           "warnings on\n"
           "                              stderr as a run prints them\n"
           "  -h, --help                  this help\n\n"
           "Exit status: 0 the vehicle passes (warnings do not change it); "
           "2 usage error;\n"
           "3 input error, e.g. a fuel-map cell with marginal brake "
           "efficiency > 1 (the\n"
           "first law), message 'PATH:LINE: ...' on stderr and nothing on "
           "stdout.\n",
           prog);
}

/* Report r's warnings on stderr, as a run prints them. */
static void print_warnings(const fcsim_report *r)
{
    size_t i;
    for (i = 0; i < fcsim_report_warning_count(r); i++)
        fprintf(stderr, "%s: warning: %s\n", prog, fcsim_report_warning(r, i));
}

int print_vehicle_warnings(const fcsim_vehicle *v)
{
    fcsim_report *r;
    fcsim_error err;
    if (fcsim_vehicle_report(v, &r, &err) != FCSIM_OK)
        return report_error(&err);
    print_warnings(r);
    fcsim_report_free(r);
    return EXIT_OK;
}

/* 1 when report r has the warning text w, else 0. */
static int has_warning(const fcsim_report *r, const char *w)
{
    size_t i;
    for (i = 0; i < fcsim_report_warning_count(r); i++)
        if (strcmp(fcsim_report_warning(r, i), w) == 0)
            return 1;
    return 0;
}

/* The warnings the library attributes to the assignment KEY=VALUE (in
 * the clone's report, not in base's, starting "KEY=VALUE: "); printed
 * only when shown is not NULL. */
size_t warn_varied_key(const fcsim_vehicle *base, const char *key,
                       const char *value, const char *shown)
{
    char set[512];
    const fcsim_param_info *p = fcsim_param_find(key);
    fcsim_vehicle *v;
    fcsim_report *rb = NULL, *rv = NULL;
    size_t i, n = 0, len;
    int k = snprintf(set, sizeof set, "%s=%s", key, value);
    if (!p || p->kind == FCSIM_PARAM_TABLE || k < 0 ||
        (size_t)k >= sizeof set)
        return 0;
    len = (size_t)k;
    v = fcsim_vehicle_clone(base);
    if (v && fcsim_vehicle_set(v, set, NULL, NULL) == FCSIM_OK &&
        fcsim_vehicle_report(base, &rb, NULL) == FCSIM_OK &&
        fcsim_vehicle_report(v, &rv, NULL) == FCSIM_OK)
        for (i = 0; i < fcsim_report_warning_count(rv); i++) {
            const char *w = fcsim_report_warning(rv, i);
            if (strncmp(w, set, len) != 0 || strncmp(w + len, ": ", 2) != 0 ||
                has_warning(rb, w))
                continue;
            if (shown)
                fprintf(stderr, "%s: warning: %s%s\n", prog, shown, w + len);
            n++;
        }
    fcsim_report_free(rv);
    fcsim_report_free(rb);
    fcsim_vehicle_free(v);
    return n;
}

int key_does_nothing(const fcsim_vehicle *base, const char *key)
{
    char text[40];
    double x = NAN;
    if (fcsim_vehicle_get(base, key, &x, NULL) != FCSIM_OK || isnan(x))
        return 0;
    fcsim_format_double(text, sizeof text, x);
    return warn_varied_key(base, key, text, NULL) > 0;
}

int warn_varied_number(const fcsim_vehicle *base, const char *key, double x,
                       const char *shown)
{
    char text[40];
    fcsim_format_double(text, sizeof text, x);
    return warn_varied_key(base, key, text, shown) > 0;
}

/* ------------------------------------------------------------------ */
/* Text                                                                 */
/* ------------------------------------------------------------------ */

/* "%.*f UNIT", or "n/a (why)" for NaN, into buf. */
static const char *num(char *buf, size_t size, double x, int decimals,
                       const char *unit, const char *why)
{
    if (isnan(x))
        snprintf(buf, size, "n/a (%s)", why);
    else
        snprintf(buf, size, "%.*f%s%s", decimals, x, unit[0] ? " " : "",
                 unit);
    return buf;
}

static void text_fuel(const fcsim_vehicle_figures *f)
{
    char a[96];
    printf("Fuel map (the run's g/h %s; LHV %g MJ/kg)\n",
           f->map_triangulated ? "points, triangulated" : "grid",
           f->lhv_mj_per_kg);
    if (isnan(f->bsfc_min_g_per_kwh))
        printf("  minimum BSFC                  n/a (no node within full "
               "load)\n");
    else
        printf("  minimum BSFC                  %.1f g/kWh at %g rpm, %g Nm "
               "(brake efficiency %.3f)\n",
               f->bsfc_min_g_per_kwh, f->bsfc_min_rpm, f->bsfc_min_nm,
               3600 / (f->bsfc_min_g_per_kwh * f->lhv_mj_per_kg));
    printf("  fuel at idle                  %.1f g/h = %.3f L/h (%g rpm, "
           "0 Nm)\n",
           f->idle_fuel_g_per_h, f->idle_fuel_l_per_h, f->idle_rpm);
    printf("  zero load at rated speed      %.1f g/h = %.3f L/h (%g rpm, "
           "0 Nm)\n",
           f->rated_fuel_g_per_h, f->rated_fuel_l_per_h, f->rated_rpm);
    if (isnan(f->marginal_max))
        printf("  largest marginal efficiency   n/a (fuel never rises with "
               "torque)\n");
    else
        printf("  largest marginal efficiency   %.3f at %g rpm, %g -> %g Nm "
               "(warning above %g, error above 1)\n",
               f->marginal_max, f->marginal_max_rpm, f->marginal_max_nm1,
               f->marginal_max_nm2, f->marginal_limit);
    printf("  BSFC floor                    %s\n",
           num(a, sizeof a, f->bsfc_floor_g_per_kwh, 1, "g/kWh", ""));
}

/* One friction line: torque and, with a displacement, its FMEP. */
static void text_friction_line(const char *what, double nm, double kpa,
                               const char *why)
{
    char a[96], b[96];
    printf("  %-29s %s", what, num(a, sizeof a, nm, 2, "Nm", why));
    if (!isnan(nm))
        printf(" = FMEP %s", num(b, sizeof b, kpa, 1, "kPa",
                                 "no [engine] displacement_cc"));
    printf("\n");
}

static void text_friction(const fcsim_vehicle_figures *f)
{
    char a[96], b[96];
    if (isnan(f->displacement_cc))
        printf("Friction (no [engine] displacement_cc: torques only)\n");
    else
        printf("Friction (displacement %g cm^3)\n", f->displacement_cc);
    text_friction_line("map's Willans line at idle", f->willans_idle_nm,
                       f->willans_idle_kpa, "fuel does not rise there");
    text_friction_line("map's Willans line at rated", f->willans_rated_nm,
                       f->willans_rated_kpa, "fuel does not rise there");
    text_friction_line("motoring torque at idle", f->motoring_idle_nm,
                       f->motoring_idle_kpa, "no motoring curve");
    text_friction_line("motoring torque at rated", f->motoring_rated_nm,
                       f->motoring_rated_kpa, "no motoring curve");
    printf("  motoring ramp efficiency      %s at idle, %s at rated\n",
           num(a, sizeof a, f->ramp_idle, 3, "", "no motoring torque"),
           num(b, sizeof b, f->ramp_rated, 3, "", "no motoring torque"));
}

static void text_converter_pump(const fcsim_vehicle_figures *f)
{
    char a[96], b[96];
    printf("Converter stall (turbine held, engine at full load)\n");
    if (isnan(f->stall_rpm))
        printf("  stall speed                   n/a (full load and pump "
               "torque do not cross\n"
               "                                between the lowest "
               "full-load speed and max_rpm)\n");
    else
        printf("  stall speed                   %.1f rpm (full load = pump "
               "torque, to 1e-12)\n"
               "  stall torque                  %.2f Nm at the pump, %.2f Nm "
               "at the turbine\n",
               f->stall_rpm, f->stall_pump_nm, f->stall_turbine_nm);
    if (isinf(f->held_unique_nu))
        printf("  one engine speed per load     at every speed ratio (the "
               "held pump torque\n"
               "                                rises with pump speed)\n");
    else if (!isnan(f->held_unique_nu))
        printf("  one engine speed per load     up to speed ratio %.3f (above "
               "it the held pump\n"
               "                                torque falls as the pump "
               "speeds up: two roots possible)\n",
               f->held_unique_nu);
    printf("Work pump\n");
    printf("  flow at idle / rated          %.2f / %.2f L/min\n",
           f->pump_flow_idle_l_per_min, f->pump_flow_rated_l_per_min);
    printf("  standby pressure              %.1f bar\n",
           f->standby_pressure_bar);
    printf("  lift pressure                 %s",
           num(a, sizeof a, f->lift_pressure_bar, 1, "bar",
               "no [hydraulics] lift_area_cm2"));
    if (!isnan(f->lift_pressure_bar))
        printf(", pump shaft torque %s",
               num(b, sizeof b, f->lift_pump_torque_nm, 2, "Nm", ""));
    printf("\n");
}

static void print_text(const char *path, const fcsim_report *r)
{
    const fcsim_vehicle_figures *f = fcsim_report_figures(r);
    size_t i, n = fcsim_report_warning_count(r);
    printf("fcsim %s check: %s\n\n", FCSIM_VERSION, path);
    text_fuel(f);
    text_friction(f);
    text_converter_pump(f);
    printf("\nWarnings: %zu\n", n);
    for (i = 0; i < n; i++)
        printf("  %s\n", fcsim_report_warning(r, i));
    printf("\nRESULT: %s\n", n ? "passes the first-law check, with warnings"
                               : "passes the first-law check");
}

/* ------------------------------------------------------------------ */
/* JSON                                                                 */
/* ------------------------------------------------------------------ */

#define FIG(name) {#name, offsetof(fcsim_vehicle_figures, name)}
static const struct {
    const char *name;
    size_t offset;
} fig_fields[] = {
    FIG(idle_rpm), FIG(rated_rpm), FIG(lhv_mj_per_kg), FIG(marginal_limit),
    FIG(bsfc_floor_g_per_kwh), FIG(bsfc_min_g_per_kwh), FIG(bsfc_min_rpm),
    FIG(bsfc_min_nm), FIG(marginal_max), FIG(marginal_max_rpm),
    FIG(marginal_max_nm1), FIG(marginal_max_nm2), FIG(idle_fuel_g_per_h),
    FIG(idle_fuel_l_per_h), FIG(rated_fuel_g_per_h), FIG(rated_fuel_l_per_h),
    FIG(displacement_cc), FIG(willans_idle_nm), FIG(willans_rated_nm),
    FIG(willans_idle_kpa), FIG(willans_rated_kpa), FIG(motoring_idle_nm),
    FIG(motoring_rated_nm), FIG(motoring_idle_kpa), FIG(motoring_rated_kpa),
    FIG(ramp_idle), FIG(ramp_rated), FIG(stall_rpm), FIG(stall_pump_nm),
    FIG(stall_turbine_nm), FIG(held_unique_nu), FIG(pump_flow_idle_l_per_min),
    FIG(pump_flow_rated_l_per_min), FIG(standby_pressure_bar),
    FIG(lift_pressure_bar), FIG(lift_pump_torque_nm)};
#undef FIG

/* s as a JSON string. */
static void json_string(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20)
            printf("\\u%04x", c);
        else
            putchar(c);
    }
    putchar('"');
}

static int print_json(const char *path, const fcsim_report *r,
                      const fcsim_inputs *in)
{
    const fcsim_vehicle_figures *f = fcsim_report_figures(r);
    size_t i, n = fcsim_report_warning_count(r);
    char buf[40];
    printf("{\n  \"vehicle\": ");
    json_string(path);
    printf(",\n");
    for (i = 0; i < sizeof fig_fields / sizeof fig_fields[0]; i++) {
        double x;
        memcpy(&x, (const char *)f + fig_fields[i].offset, sizeof x);
        fcsim_format_double(buf, sizeof buf, x);
        printf("  \"%s\": %s,\n", fig_fields[i].name, buf);
    }
    printf("  \"warning_count\": %zu,\n  \"warnings\": [", n);
    for (i = 0; i < n; i++) {
        printf(i ? ",\n    " : "\n    ");
        json_string(fcsim_report_warning(r, i));
    }
    printf(n ? "\n  ]" : "]");
    if (print_inputs_member(stdout, "inputs", in, "  ") < 0)
        return -1;
    printf("\n}\n");
    return 0;
}

/* ------------------------------------------------------------------ */
/* The command                                                          */
/* ------------------------------------------------------------------ */

/* No option of its own (an opt_own_fn). */
static int check_option(void *ctx, int c, const char *arg)
{
    (void)ctx;
    (void)c;
    (void)arg;
    return EXIT_OK;
}

int cmd_check(int argc, char **argv)
{
    static const struct option longs[] = {
        {"set", required_argument, NULL, OPT_SET},
        {"format", required_argument, NULL, OPT_FORMAT},
        {"quiet", no_argument, NULL, OPT_QUIET},
        {"help", no_argument, NULL, OPT_HELP},
        {NULL, 0, NULL, 0}};
    cli_opts o;
    fcsim_vehicle *v = NULL;
    fcsim_report *r = NULL;
    fcsim_error err;
    int code = opt_parse(argc, argv, 2, ":s:f:qh", longs, &o, check_option,
                         NULL);
    if (code == EXIT_OK && o.help)
        help_check();
    else if (code == EXIT_OK && o.format == FCSIM_FORMAT_CSV)
        code = usage_error("%s", "check --format: expected text or json");
    else if (code == EXIT_OK && o.quiet && o.format_given)
        code = usage_error("%s", "check: -q prints no report, so --format "
                                 "does nothing; give one of them");
    else if (code == EXIT_OK && o.npos != 1)
        code = usage_error("%s", o.npos < 1 ? "check: expected VEHICLE.ini"
                                            : "check: too many arguments; "
                                              "expected VEHICLE.ini");
    else if (code == EXIT_OK)
        code = load_vehicle(o.pos[0], o.sets, o.nsets, &v);
    if (code == EXIT_OK && v) {
        if (fcsim_vehicle_report(v, &r, &err) != FCSIM_OK)
            code = report_error(&err);
        else if (o.quiet)
            print_warnings(r);
        else if (o.format == FCSIM_FORMAT_JSON) {
            fcsim_inputs in = cli_inputs(NULL, v, o.sets, o.nsets);
            if (print_json(o.pos[0], r, &in) < 0)
                code = EXIT_INPUT;
        }
        else
            print_text(o.pos[0], r);
        /* a failed write to stdout: main's out_stdout_verdict reports it
           once ("fcsim: stdout: ..."), as for every command */
    }
    fcsim_report_free(r);
    fcsim_vehicle_free(v);
    opt_free(&o);
    return code;
}
