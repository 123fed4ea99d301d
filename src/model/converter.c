/* converter.c -- torque converter: table checks, closed-form solve. */
#include "model/converter.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/csvtab.h"
#include "base/err.h"
#include "table/table.h"

void tc_free(tc_table *tc)
{
    free(tc->nu);
    free(tc->mu);
    free(tc->mp);
    free(tc->neg_g);
    free(tc->c0);
    free(tc->c1);
    free(tc->c2);
    free(tc->nu_hi);
    free(tc->mu_slope);
    free(tc->rnu);
    free(tc->rmu);
    free(tc->rmp);
    free(tc->nu_iw);
    table_index_free(&tc->nu_index);
    memset(tc, 0, sizeof *tc);
}

/* Check the table's values row by row; 0 or -1. */
static int check_values(const csvtab *t, fcsim_error *err)
{
    size_t i;
    if (csvtab_increasing(t, 0, "speed_ratio", err) < 0 ||
        csvtab_range(t, 0, "speed_ratio", -100, 100, "converter table",
                     err) < 0 ||
        csvtab_range(t, 1, "torque_ratio", -100, 100, "converter table",
                     err) < 0 ||
        csvtab_range(t, 2, "mp1000_nm", -1e6, 1e6, "converter table", err) < 0)
        return -1;
    for (i = 0; i < t->rows; i++)
        if (!(t->col[1][i] >= 0.01))
            return err_set(err, FCSIM_EINPUT, t->path, t->line[i],
                           t->colpos[1][i],
                           "torque_ratio must be at least 0.01 (got %g)",
                           t->col[1][i]),
                   -1;
    return 0;
}

/* The stall row (now row 0) must absorb torque; 0 or -1. */
static int check_stall(const csvtab *t, fcsim_error *err)
{
    if (!(t->col[2][0] >= 0.001))
        return err_set(err, FCSIM_EINPUT, t->path, t->line[0],
                       t->colpos[2][0],
                       "mp1000_nm at stall must be positive, at least 0.001 "
                       "(got %g): the converter must absorb torque at stall",
                       t->col[2][0]),
               -1;
    return 0;
}

/* Rows below speed ratio 0 (turbine turning against the pump): each must
 * absorb torque, and on each segment the held pump torque
 * mp(-n_t/n_p) n_p^2 must rise with n_p, i.e. 2 mp > nu mp' (linear in
 * nu, so both ends suffice); 0 or -1. */
static int check_reversal(const csvtab *t, size_t z, fcsim_error *err)
{
    const double *nu = t->col[0], *mp = t->col[2];
    size_t j;
    for (j = 0; j < z; j++) {
        double s = (mp[j + 1] - mp[j]) / (nu[j + 1] - nu[j]);
        if (!(mp[j] >= 0.001))
            return err_set(err, FCSIM_EINPUT, t->path, t->line[j],
                           t->colpos[2][j],
                           "mp1000_nm below speed ratio 0 must be positive, "
                           "at least 0.001 (got %g): a turbine turning "
                           "against the pump loads it",
                           mp[j]),
                   -1;
        if (!(2 * mp[j] > nu[j] * s) || !(2 * mp[j + 1] > nu[j + 1] * s))
            return err_set(err, FCSIM_EINPUT, t->path, t->line[j + 1], 0,
                           "mp1000_nm falls so steeply between speed ratios "
                           "%g and %g that the held pump torque would fall "
                           "as the pump speeds up (2 mp > nu dmp/dnu fails); "
                           "check mp1000_nm there",
                           nu[j], nu[j + 1]),
                   -1;
    }
    return 0;
}

/* Split off the rows below speed ratio 0 into tc's reversal arrays (with
 * the stall row as their last node) and drop them from t, so that t
 * starts at the stall row; 0 or -1. */
static int split_reversal(tc_table *tc, csvtab *t, fcsim_error *err)
{
    size_t z = 0, c, n;
    while (z < t->rows && t->col[0][z] < 0)
        z++;
    if (z == t->rows || t->col[0][z] != 0)
        return err_set(err, FCSIM_EINPUT, t->path,
                       t->line[z < t->rows ? z : t->rows - 1],
                       t->colpos[0][z < t->rows ? z : t->rows - 1],
                       "the table needs a row at speed_ratio 0 (stall); "
                       "rows below 0 (turbine against the pump) are "
                       "optional, traction starts at 0"),
               -1;
    if (z == 0)
        return 0;
    if (check_reversal(t, z, err) < 0)
        return -1;
    n = z + 1;
    tc->rnu = malloc(n * sizeof *tc->rnu);
    tc->rmu = malloc(n * sizeof *tc->rmu);
    tc->rmp = malloc(n * sizeof *tc->rmp);
    if (!tc->rnu || !tc->rmu || !tc->rmp)
        return err_nomem(err, t->path), -1;
    memcpy(tc->rnu, t->col[0], n * sizeof *tc->rnu);
    memcpy(tc->rmu, t->col[1], n * sizeof *tc->rmu);
    memcpy(tc->rmp, t->col[2], n * sizeof *tc->rmp);
    tc->nrev = n;
    t->rows -= z;
    for (c = 0; c < 3; c++) {
        memmove(t->col[c], t->col[c] + z, t->rows * sizeof *t->col[c]);
        memmove(t->colpos[c], t->colpos[c] + z,
                t->rows * sizeof *t->colpos[c]);
    }
    memmove(t->line, t->line + z, t->rows * sizeof *t->line);
    return 0;
}

/* Coefficients of mu*mp on segment j and its derivative sign check. */
static int prepare_segment(tc_table *tc, size_t j, const csvtab *t,
                           fcsim_error *err)
{
    double dnu = tc->nu[j + 1] - tc->nu[j];
    double a1 = (tc->mu[j + 1] - tc->mu[j]) / dnu;
    double b1 = (tc->mp[j + 1] - tc->mp[j]) / dnu;
    double a0 = tc->mu[j] - a1 * tc->nu[j];
    double b0 = tc->mp[j] - b1 * tc->nu[j];
    double hi = tc->nu[j + 1], lo = tc->nu[j];
    tc->mu_slope[j] = a1;
    tc->c2[j] = a1 * b1;
    tc->c1[j] = a0 * b1 + a1 * b0;
    tc->c0[j] = a0 * b0;
    if (tc->mp[j + 1] < 0)
        hi = tc->nu[j] + tc->mp[j] / (tc->mp[j] - tc->mp[j + 1]) * dnu;
    tc->nu_hi[j] = hi;
    /* d/dnu (mu*mp/nu^2) = -(c1*nu + 2*c0)/nu^3 must be < 0; the bracket
     * is linear in nu, so both segment ends suffice. */
    if (!(tc->c1[j] * lo + 2 * tc->c0[j] > 0) ||
        !(tc->c1[j] * hi + 2 * tc->c0[j] >= 0)) {
        err_set(err, FCSIM_EINPUT, t->path, t->line[j + 1], 0,
                "torque_ratio*mp1000_nm/speed_ratio^2 must fall as the speed "
                "ratio rises, but it does not between speed ratios %g and %g; "
                "otherwise two operating points carry the same load (check "
                "mp1000_nm for a rise)",
                tc->nu[j], tc->nu[j + 1]);
        return -1;
    }
    return 0;
}

/* Derived data for the closed-form solve; 0 or -1. */
static int prepare(tc_table *tc, const csvtab *t, fcsim_error *err)
{
    size_t j, z = 0;
    for (j = 1; j < tc->n; j++)
        if (tc->mp[j] <= 0) {
            z = j;
            break;
        }
    if (z == 0) {
        err_set(err, FCSIM_EINPUT, t->path, t->line[t->rows - 1], 0,
                "mp1000_nm never reaches 0; add the coupling point (usually "
                "speed_ratio 1, mp1000_nm 0) so that every light load has a "
                "solution");
        return -1;
    }
    tc->nseg = z;
    tc->neg_g = malloc((z + 1) * sizeof *tc->neg_g);
    tc->c0 = malloc(z * sizeof *tc->c0);
    tc->c1 = malloc(z * sizeof *tc->c1);
    tc->c2 = malloc(z * sizeof *tc->c2);
    tc->nu_hi = malloc(z * sizeof *tc->nu_hi);
    tc->mu_slope = malloc(z * sizeof *tc->mu_slope);
    if (!tc->neg_g || !tc->c0 || !tc->c1 || !tc->c2 || !tc->nu_hi ||
        !tc->mu_slope) {
        err_nomem(err, t->path);
        return -1;
    }
    tc->neg_g[0] = -HUGE_VAL;
    for (j = 1; j <= z; j++)
        tc->neg_g[j] = tc->mp[j] <= 0
                           ? 0
                           : -tc->mu[j] * tc->mp[j] / (tc->nu[j] * tc->nu[j]);
    for (j = 0; j < z; j++)
        if (prepare_segment(tc, j, t, err) < 0)
            return -1;
    tc->nu_iw = table_inverse_widths(tc->nu, tc->n);
    if (!tc->nu_iw ||
        table_index_build(&tc->nu_index, tc->nu, tc->n, 4096) < 0) {
        err_nomem(err, t->path);
        return -1;
    }
    return 0;
}

/* The converter table's other spellings: VECTO's .vtcc (its input torque
 * at the reference speed is at 1000 rpm: MP1000) and the fcsim-style
 * names of data/sources/ (docs/engine-data.md). */
static const csvtab_spelling tc_alias[] = {
    {"speed ratio", "-", 1, 0},
    {"torque ratio", "-", 1, 1},
    {"mp1000", "Nm", 1, 2},
    {"input torque at reference rpm", "Nm", 1, 2},
    {"nu", "-", 1, 0},
    {"mu", "-", 1, 1},
    {"speed_ratio", "", 1, 0},
    {"torque_ratio", "", 1, 1},
    {"mp1000_nm", "", 1, 2}};

fcsim_status tc_load(const char *path, const fcsim_memfs *fs, tc_table *tc,
                     fcsim_error *err)
{
    static const char *const names[] = {"speed_ratio", "torque_ratio",
                                        "mp1000_nm"};
    static const int required[] = {1, 1, 1};
    static const csvtab_spec spec = {"converter table", names, required, 3,
                                     tc_alias,
                                     sizeof tc_alias / sizeof tc_alias[0], 0,
                                     2};
    csvtab t;
    fcsim_status st;
    memset(tc, 0, sizeof *tc);
    st = csvtab_read_spec(path, fs, &spec, &t, err);
    if (st != FCSIM_OK)
        return st;
    if (check_values(&t, err) < 0 || split_reversal(tc, &t, err) < 0 ||
        check_stall(&t, err) < 0)
        goto fail;
    tc->n = t.rows;
    tc->nu = t.col[0];
    tc->mu = t.col[1];
    tc->mp = t.col[2];
    t.col[0] = t.col[1] = t.col[2] = NULL;
    if (prepare(tc, &t, err) < 0)
        goto fail;
    csvtab_free(&t);
    return FCSIM_OK;
fail:
    csvtab_free(&t);
    tc_free(tc);
    return err->status;
}

/* The root w of a*w^2 + b*w + c in [lo, hi], where the polynomial is
 * positive at lo and not positive at hi: the larger root when a < 0
 * (concave), the smaller when a > 0, -c/b when a = 0; computed with the
 * cancellation-free pair q = -(b + sign(b) sqrt(disc))/2, {q/a, c/q}, and
 * clamped to [lo, hi] against rounding.  With disc > 0, q/a - c/q =
 * (disc + |b| sqrt(disc))/(2 a q) has the sign of a*q, so the root wanted
 * is q/a when q < 0 and c/q when q > 0, whatever the sign of a: one
 * division, not two. */
static double quadratic_root(double a, double b, double c, double lo,
                             double hi)
{
    double disc = b * b - 4 * a * c;
    double q = -0.5 * (b + copysign(sqrt(disc > 0 ? disc : 0), b));
    double r;
    if (a == 0) {
        r = b != 0 ? -c / b : lo;
    } else if (disc > 0 && q != 0) {
        r = q < 0 ? q / a : c / q;
    } else {
        double x1 = q / a, x2 = q != 0 ? c / q : x1;
        double big = x1 > x2 ? x1 : x2, small = x1 > x2 ? x2 : x1;
        r = a < 0 ? big : small;
    }
    if (!(r >= lo)) /* also NaN */
        r = lo;
    return r > hi ? hi : r;
}

/* The segment whose closed form carries t_t at turbine speed n_t (s =
 * n_t/1000, inv_s = 1/s). */
static size_t solve_segment(const tc_table *tc, double t_t, double inv_s,
                            size_t *cache)
{
    double k = t_t * inv_s * inv_s; /* may overflow to +inf: segment 0 */
    size_t j = table_find(tc->neg_g, tc->nseg + 1, -k, cache);
    return j >= tc->nseg ? tc->nseg - 1 : j;
}

/* The point on segment j from its root w = 1000/n_pump. */
static void solve_point(const tc_table *tc, size_t j, double s, double inv_s,
                        double t_t, double w, tc_point *out)
{
    double nu, mu;
    if (!(w > 0)) /* a root at 0 is rounding: take the segment's end */
        w = tc->nu_hi[j] * inv_s;
    nu = w * s;
    if (nu < tc->nu[j])
        nu = tc->nu[j];
    if (nu > tc->nu_hi[j])
        nu = tc->nu_hi[j];
    mu = tc->mu[j] + tc->mu_slope[j] * (nu - tc->nu[j]);
    {   /* inside the segment's node values, which are positive */
        double m0 = tc->mu[j], m1 = tc->mu[j + 1];
        double mlo = m0 < m1 ? m0 : m1, mhi = m0 < m1 ? m1 : m0;
        mu = mu < mlo ? mlo : (mu > mhi ? mhi : mu);
    }
    out->nu = nu;
    out->mu = mu;
    out->n_pump = 1000 / w;
    out->t_pump = t_t / mu;
}

void tc_solve_batch(const tc_table *tc, size_t n, const double *n_t,
                    const double *t_t, size_t *cache, tc_point *out)
{
    /* Unknown w = nu/s = 1000/n_pump with s = n_t/1000: then
     * mu*mp = t_t*w^2 gives (c2 s^2 - t_t) w^2 + c1 s w + c0 = 0,
     * which stays finite as n_t -> 0.  In three passes over the batch,
     * so that the divisions and square roots of different points
     * overlap: segment, root, point. */
    double s[TC_BATCH], inv_s[TC_BATCH], w[TC_BATCH];
    size_t seg[TC_BATCH], i;
    for (i = 0; i < n; i++) {
        s[i] = n_t[i] * 1e-3;
        inv_s[i] = 1000 / n_t[i];
        seg[i] = solve_segment(tc, t_t[i], inv_s[i], cache);
    }
    for (i = 0; i < n; i++) {
        size_t j = seg[i];
        w[i] = quadratic_root(tc->c2[j] * s[i] * s[i] - t_t[i],
                              tc->c1[j] * s[i], tc->c0[j],
                              tc->nu[j] > 0 ? tc->nu[j] * inv_s[i]
                                            : 0, /* 0*inf */
                              tc->nu_hi[j] * inv_s[i]);
    }
    for (i = 0; i < n; i++)
        solve_point(tc, seg[i], s[i], inv_s[i], t_t[i], w[i], &out[i]);
}

void tc_solve(const tc_table *tc, double n_t, double t_t, size_t *cache,
              tc_point *out)
{
    tc_solve_batch(tc, 1, &n_t, &t_t, cache, out);
}

/* Torque ratio and capacity at nu < 0: the table's rows below 0, or the
 * stall row extended (docs/model.md section 4b). */
void tc_reversal_point(const tc_table *tc, double nu, size_t *cache,
                       double *mu, double *mp)
{
    size_t j;
    double t;
    if (tc->nrev == 0) {
        *mu = tc->mu[0];
        *mp = tc->mp[0];
        return;
    }
    j = table_find(tc->rnu, tc->nrev, nu, cache);
    t = table_weight(nu, tc->rnu, NULL, j);
    *mu = tc->rmu[j] + t * (tc->rmu[j + 1] - tc->rmu[j]);
    *mp = tc->rmp[j] + t * (tc->rmp[j + 1] - tc->rmp[j]);
}

