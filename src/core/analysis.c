/* analysis.c -- studies made of many runs: the sensitivity of the fuel
 * rate to each key (central differences) and the calibration of one key
 * to a measured fuel rate (Illinois regula falsi).  Built on the public
 * API only (clone, set, run). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/util.h"
#include "core/analysis.h"
#include "fcsim.h"

/* ------------------------------------------------------------------ */
/* Shared                                                               */
/* ------------------------------------------------------------------ */

fcsim_status analysis_set(fcsim_vehicle *v, const char *key, double x,
                          const char *origin, fcsim_error *err)
{
    char a[256], num[40];
    fcsim_format_double(num, sizeof num, x);
    snprintf(a, sizeof a, "%s=%s", key, num);
    return fcsim_vehicle_set(v, a, origin, err);
}

fcsim_status analysis_progress(fcsim_progress_fn progress, void *ctx,
                               uint64_t done, uint64_t total,
                               fcsim_error *err)
{
    if (progress && progress(ctx, done, total) != 0)
        return err_set(err, FCSIM_ESTOPPED, NULL, 0, 0,
                       "stopped by the progress callback");
    return FCSIM_OK;
}

/* A clone of v with key = x (shortest exact text), the override named
 * `origin`; NULL with err on failure. */
static fcsim_vehicle *with_value(const fcsim_vehicle *v, const char *key,
                                 double x, const char *origin,
                                 fcsim_error *err)
{
    fcsim_vehicle *c = fcsim_vehicle_clone(v);
    if (!c) {
        err_nomem(err, key);
        return NULL;
    }
    if (analysis_set(c, key, x, origin, err) != FCSIM_OK) {
        fcsim_vehicle_free(c);
        return NULL;
    }
    return c;
}

/* ------------------------------------------------------------------ */
/* Sensitivity                                                          */
/* ------------------------------------------------------------------ */

/* Set the two values of one item from its base; 1 if the key can be
 * perturbed by h (numeric, set, non-zero, a step that changes it). */
static int plan_item(const fcsim_vehicle *v, fcsim_sensitivity_item *it,
                     double h)
{
    const fcsim_param_info *p = fcsim_param_find(it->key);
    double x0, up, dn;
    if (!p || p->kind == FCSIM_PARAM_TABLE ||
        fcsim_vehicle_get(v, it->key, &x0, NULL) != FCSIM_OK ||
        !(isfinite(x0) && x0 != 0))
        return 0;
    up = x0 * (1 + h);
    dn = x0 * (1 - h);
    it->difference = FCSIM_DIFF_CENTRAL;
    if (up > p->hi || (p->hi_open && up >= p->hi)) {
        up = x0;
        it->difference = FCSIM_DIFF_BACKWARD;
    } else if (dn < p->lo || (p->lo_open && dn <= p->lo)) {
        dn = x0;
        it->difference = FCSIM_DIFF_FORWARD;
    }
    it->value = x0;
    it->lo = dn;
    it->hi = up;
    return dn != up;
}

/* A result with every key planned: the perturbed ones first, then the
 * others, each group in the given order; NULL when out of memory. */
static fcsim_sensitivity_result *plan_all(const fcsim_vehicle *v,
                                          const char *const *keys, size_t n,
                                          double h)
{
    fcsim_sensitivity_result *r = calloc(1, sizeof *r);
    size_t i, pass, k = 0;
    if (!r || !(r->items = calloc(n ? n : 1, sizeof *r->items))) {
        free(r);
        return NULL;
    }
    r->step = h;
    for (pass = 0; pass < 2; pass++)
        for (i = 0; i < n; i++) {
            fcsim_sensitivity_item it;
            memset(&it, 0, sizeof it);
            it.key = keys[i];
            it.perturbed = plan_item(v, &it, h);
            if (it.perturbed != (pass == 0))
                continue;
            if (!it.perturbed)
                it.value = it.lo = it.hi = NAN;
            it.lph_lo = it.lph_hi = it.elasticity = NAN;
            if (!(it.key = util_strdup(keys[i]))) {
                fcsim_sensitivity_free(r);
                return NULL;
            }
            r->items[k++] = it;
            r->count = k;
            if (pass == 0)
                r->perturbed = k;
        }
    return r;
}

/* The vehicles of the runs: 2 per perturbed item, then the base; 0 or -1
 * with err. */
static int build_runs(const fcsim_vehicle *v,
                      const fcsim_sensitivity_result *r, fcsim_vehicle **vs,
                      fcsim_error *err)
{
    size_t i, n = r->perturbed;
    for (i = 0; i < n; i++) {
        const fcsim_sensitivity_item *it = &r->items[i];
        if (!(vs[2 * i] = with_value(v, it->key, it->lo, "sensitivity", err)) ||
            !(vs[2 * i + 1] =
                  with_value(v, it->key, it->hi, "sensitivity", err)))
            return -1;
    }
    if (!(vs[2 * n] = fcsim_vehicle_clone(v)))
        return err_nomem(err, NULL), -1;
    return 0;
}

/* Elasticities from the finished runs; FCSIM_OK or the first failure. */
static fcsim_status collect(fcsim_sensitivity_result *r,
                            const fcsim_summary *sum, const fcsim_status *st,
                            const fcsim_error *errs, fcsim_error *err)
{
    size_t i, n = r->perturbed;
    for (i = 0; i < 2 * n + 1; i++)
        if (st[i] != FCSIM_OK) {
            *err = errs[i];
            return st[i];
        }
    r->fuel_l_per_h = sum[2 * n].fuel_l_per_h;
    if (n > 0 && !(r->fuel_l_per_h != 0))
        return err_set(err, FCSIM_EINPUT, NULL, 0, 0,
                       "the base fuel rate is %g L/h: elasticities are "
                       "undefined",
                       r->fuel_l_per_h);
    for (i = 0; i < n; i++) {
        fcsim_sensitivity_item *it = &r->items[i];
        it->lph_lo = sum[2 * i].fuel_l_per_h;
        it->lph_hi = sum[2 * i + 1].fuel_l_per_h;
        it->elasticity = ((it->lph_hi - it->lph_lo) / r->fuel_l_per_h) /
                         ((it->hi - it->lo) / it->value);
        it->infeasible_steps =
            sum[2 * i].infeasible_steps + sum[2 * i + 1].infeasible_steps;
    }
    return FCSIM_OK;
}

/* |e| rounded to 40 significant bits (about 12 digits): the sort key,
 * so that elasticities equal but for the runs' rounding (fuel density
 * and peak efficiency both give -1.0025 on the reference truck) sort
 * by key, and equality stays transitive as qsort needs. */
static double rank_key(double e)
{
    int ex;
    double m = frexp(fabs(e), &ex);
    return isfinite(m) ? ldexp(nearbyint(ldexp(m, 40)), ex - 40) : fabs(e);
}

/* By decreasing rank_key, then by key. */
static int cmp_item(const void *a, const void *b)
{
    const fcsim_sensitivity_item *x = a, *y = b;
    double dx = rank_key(x->elasticity), dy = rank_key(y->elasticity);
    if (dx != dy)
        return dx < dy ? 1 : -1;
    return strcmp(x->key, y->key);
}

/* A progress callback and its context. */
typedef struct progress_to {
    fcsim_progress_fn fn;
    void *ctx;
} progress_to;

/* Runs per chunk of run_chunks: k runs per job, k = m / (8 jobs) clamped
 * to 1..8, so a study of m >= 8 jobs runs reports progress about 8 times
 * or more (a caller can stop it early) and a long one in chunks of 8
 * runs per job (a batch starts its threads: ~0.1 ms per chunk). */
static size_t chunk_runs(size_t m, unsigned jobs)
{
    size_t j = jobs ? jobs : 1, k = m / (8 * j);
    return j * (k < 1 ? 1 : k > 8 ? 8 : k);
}

/* fcsim_run_batch over vs[0..m) in chunks of chunk_runs, reporting
 * progress after each (the runs are independent: chunking changes no
 * result); FCSIM_OK or the batch's or the callback's failure. */
static fcsim_status run_chunks(fcsim_vehicle *const *vs, size_t m,
                               const fcsim_cycle *c, unsigned jobs,
                               fcsim_summary *sum, fcsim_status *st,
                               fcsim_error *errs, const progress_to *pr,
                               fcsim_error *err)
{
    size_t step = chunk_runs(m, jobs), at;
    fcsim_status rc = FCSIM_OK;
    for (at = 0; at < m && rc == FCSIM_OK; at += step) {
        size_t n = m - at < step ? m - at : step;
        rc = fcsim_run_batch(vs + at, n, c, jobs, sum + at, st + at,
                             errs + at);
        if (rc != FCSIM_OK)
            err_set(err, rc, NULL, 0, 0, "fcsim_run_batch failed");
        else
            rc = analysis_progress(pr->fn, pr->ctx, at + n, m, err);
    }
    return rc;
}

/* Build, run and collect the runs of a planned result. */
static fcsim_status run_all(const fcsim_vehicle *v, const fcsim_cycle *c,
                            unsigned jobs, const progress_to *pr,
                            fcsim_sensitivity_result *r, fcsim_error *err)
{
    size_t m = 2 * r->perturbed + 1, i;
    fcsim_vehicle **vs = calloc(m, sizeof *vs);
    fcsim_summary *sum = calloc(m, sizeof *sum);
    fcsim_status *st = calloc(m, sizeof *st), rc;
    fcsim_error *errs = calloc(m, sizeof *errs);
    if (!vs || !sum || !st || !errs)
        rc = err_nomem(err, NULL);
    else if (build_runs(v, r, vs, err) < 0)
        rc = err->status;
    else if ((rc = run_chunks(vs, m, c, jobs, sum, st, errs, pr, err)) ==
             FCSIM_OK)
        rc = collect(r, sum, st, errs, err);
    for (i = 0; vs && i < m; i++)
        fcsim_vehicle_free(vs[i]);
    free(vs);
    free(sum);
    free(st);
    free(errs);
    return rc;
}

fcsim_status fcsim_sensitivity(const fcsim_vehicle *v, const fcsim_cycle *c,
                               const char *const *keys, size_t n, double h,
                               unsigned jobs, fcsim_progress_fn progress,
                               void *ctx, fcsim_sensitivity_result **out,
                               fcsim_error *err)
{
    progress_to pr;
    fcsim_error local;
    fcsim_sensitivity_result *r;
    fcsim_status st;
    size_t i;
    if (!err)
        err = &local;
    if (out)
        *out = NULL;
    if (!v || !c || (!keys && n) || !out)
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_sensitivity: NULL argument");
    if (!(h > 0 && h < 0.5))
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_sensitivity: step %g outside (0, 0.5)", h);
    for (i = 0; i < n; i++)
        if (!keys[i])
            return err_set(err, FCSIM_EARG, NULL, 0, 0,
                           "fcsim_sensitivity: keys[%zu] is NULL", i);
    r = plan_all(v, keys, n, h);
    if (!r)
        return err_nomem(err, NULL);
    pr.fn = progress;
    pr.ctx = ctx;
    st = run_all(v, c, jobs, &pr, r, err);
    if (st != FCSIM_OK) {
        fcsim_sensitivity_free(r);
        return st;
    }
    qsort(r->items, r->perturbed, sizeof *r->items, cmp_item);
    *out = r;
    return FCSIM_OK;
}

void fcsim_sensitivity_free(fcsim_sensitivity_result *r)
{
    size_t i;
    if (!r)
        return;
    for (i = 0; i < r->count; i++)
        free((char *)r->items[i].key);
    free(r->items);
    free(r);
}

/* ------------------------------------------------------------------ */
/* Calibration                                                          */
/* ------------------------------------------------------------------ */

/* What the root finder needs to run the vehicle at a value. */
typedef struct trial {
    const fcsim_vehicle *v;
    const fcsim_cycle *c;
    const char *key;
    double target;
    progress_to pr;
    uint64_t runs;      /* made so far, for the progress */
    fcsim_error *err;
} trial;

/* The most runs a calibration makes: the bracket's ends and the
 * iterations. */
#define CALIB_MAX_RUNS (2 + FCSIM_CALIBRATE_MAX_ITER)

/* f(x) = L/h at key = x minus the target (the run's infeasible intervals
 * in *bad), the run counted and reported to the progress; 0, or -1 with
 * the error (a failed run, or the callback asked to stop). */
static int residual_at(trial *t, double x, double *f, unsigned long *bad)
{
    fcsim_vehicle *w = with_value(t->v, t->key, x, "calibrate", t->err);
    fcsim_summary s;
    int rc = -1;
    if (!w)
        return -1;
    if (fcsim_run(w, t->c, NULL, NULL, &s, t->err) == FCSIM_OK) {
        *f = s.fuel_l_per_h - t->target;
        *bad = s.infeasible_steps;
        rc = 0;
    }
    fcsim_vehicle_free(w);
    if (rc == 0 && analysis_progress(t->pr.fn, t->pr.ctx, ++t->runs,
                                     CALIB_MAX_RUNS, t->err) != FCSIM_OK)
        rc = -1;
    return rc;
}

/* Keep x as the answer so far (its residual f, infeasible count bad). */
static void take(fcsim_calibration *o, double x, double f, unsigned long bad)
{
    o->value = x;
    o->residual = f;
    o->infeasible_steps = bad;
}

/* Illinois regula falsi from the bracket in *o, whose ends have the
 * residuals fa, fb of opposite signs; 0 or -1 (a run failed). */
static int illinois(trial *t, fcsim_calibration *o, double fa,
                    double fb)
{
    double a = o->lo, b = o->hi;
    int side = 0, it;
    for (it = 1; it <= FCSIM_CALIBRATE_MAX_ITER && o->residual != 0; it++) {
        double cx = (a * fb - b * fa) / (fb - fa), fc;
        unsigned long bad;
        if (!(cx > (a < b ? a : b) && cx < (a < b ? b : a)))
            cx = 0.5 * (a + b);
        if (residual_at(t, cx, &fc, &bad) < 0)
            return -1;
        take(o, cx, fc, bad);
        o->iterations = it;
        if (fabs(fc) <= 1e-10 * t->target || fabs(b - a) <= 1e-13 * fabs(cx))
            return o->converged = 1, 0;
        if (fc * fb > 0) {
            b = cx;
            fb = fc;
            if (side == -1)
                fa /= 2;
            side = -1;
        } else {
            a = cx;
            fa = fc;
            if (side == 1)
                fb /= 2;
            side = 1;
        }
    }
    o->converged = o->residual == 0;
    return 0;
}

/* The bracket [lo, hi] of key (NaN: from its current value); FCSIM_OK or
 * FCSIM_EINPUT with err. */
static fcsim_status bracket(const fcsim_vehicle *v, const char *key,
                            double *lo, double *hi, fcsim_error *err)
{
    const fcsim_param_info *p = fcsim_param_find(key);
    double x0;
    if (!p || p->kind == FCSIM_PARAM_TABLE)
        return err_set(err, FCSIM_EINPUT, key, 0, 0,
                       "expected a numeric vehicle key");
    if (isnan(*lo) && isnan(*hi)) {
        if (fcsim_vehicle_get(v, key, &x0, err) != FCSIM_OK)
            return err->status;
        if (!(isfinite(x0) && x0 > 0))
            return err_set(err, FCSIM_EINPUT, key, 0, 0,
                           "no positive value to start from; give the "
                           "range to search");
        *lo = x0 / 2 < p->lo ? p->lo : x0 / 2;
        *hi = 2 * x0 > p->hi ? p->hi : 2 * x0;
    } else if (*lo < p->lo || *hi > p->hi) {
        return err_set(err, FCSIM_EINPUT, key, 0, 0,
                       "the range [%g, %g] leaves the valid range [%g, %g]",
                       *lo, *hi, p->lo, p->hi);
    }
    return FCSIM_OK;
}

/* Run the bracket's ends and search between them; FCSIM_OK or a failure. */
static fcsim_status solve(trial *t, fcsim_calibration *o)
{
    double fa, fb;
    unsigned long bad_a, bad_b;
    if (residual_at(t, o->lo, &fa, &bad_a) < 0 ||
        residual_at(t, o->hi, &fb, &bad_b) < 0)
        return t->err->status;
    o->lph_lo = fa + t->target;
    o->lph_hi = fb + t->target;
    if (fa * fb > 0)
        return err_set(t->err, FCSIM_EINPUT, t->key, 0, 0,
                       "cannot bracket %g L/h in [%g, %g]: the fuel rate is "
                       "%.4f L/h at %g and %.4f L/h at %g; widen the range",
                       t->target, o->lo, o->hi, o->lph_lo, o->lo, o->lph_hi,
                       o->hi);
    o->bracketed = 1;
    if (fabs(fa) < fabs(fb))
        take(o, o->lo, fa, bad_a);
    else
        take(o, o->hi, fb, bad_b);
    if (illinois(t, o, fa, fb) < 0)
        return t->err->status;
    o->fuel_l_per_h = o->residual + t->target;
    if (t->runs < CALIB_MAX_RUNS)
        return analysis_progress(t->pr.fn, t->pr.ctx, CALIB_MAX_RUNS,
                                 CALIB_MAX_RUNS, t->err);
    return FCSIM_OK;
}

fcsim_status fcsim_calibrate(const fcsim_vehicle *v, const fcsim_cycle *c,
                             const char *key, double target_lph, double lo,
                             double hi, fcsim_progress_fn progress,
                             void *ctx, fcsim_calibration *out,
                             fcsim_error *err)
{
    fcsim_error local;
    fcsim_status st;
    trial t;
    if (!err)
        err = &local;
    if (!v || !c || !key || !out)
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_calibrate: NULL argument");
    memset(out, 0, sizeof *out);
    out->value = out->fuel_l_per_h = out->residual = NAN;
    out->lph_lo = out->lph_hi = NAN;
    if (!(target_lph > 0 && isfinite(target_lph)) || isnan(lo) != isnan(hi) ||
        (!isnan(lo) && !(lo < hi)))
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_calibrate: target %g or range [%g, %g] invalid",
                       target_lph, lo, hi);
    st = bracket(v, key, &lo, &hi, err);
    if (st != FCSIM_OK)
        return st;
    out->lo = lo;
    out->hi = hi;
    t.v = v;
    t.c = c;
    t.key = key;
    t.target = target_lph;
    t.pr.fn = progress;
    t.pr.ctx = ctx;
    t.runs = 0;
    t.err = err;
    return solve(&t, out);
}
