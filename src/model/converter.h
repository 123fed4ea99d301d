/* converter.h -- torque-converter table and its closed-form solution
 * (internal).
 *
 * Table: speed ratio nu = n_turbine/n_pump, torque ratio mu, and
 * mp(nu) = pump torque at 1000 rpm pump speed (T_pump = mp*(n_p/1000)^2).
 * Rows below nu = 0 (turbine against the pump, direction reversal) are
 * optional and kept apart (nrev, rnu...); nu[0] is always the stall row.
 * Traction segments are those from nu = 0 up to the first node where mp
 * reaches zero (the coupling point).  On each segment mu and mp are
 * linear, so mu*mp = c2*nu^2 + c1*nu + c0 and the backward problem
 * "which nu carries turbine torque T_t at turbine speed n_t" is a
 * quadratic (docs/model.md derives it). */
#ifndef FCSIM_CONVERTER_H
#define FCSIM_CONVERTER_H

#include <stddef.h>

#include "fcsim.h"
#include "table/table.h"

typedef struct tc_table {
    size_t n;          /* nodes */
    double *nu, *mu, *mp;
    size_t nseg;       /* traction segments: [nu[j], nu[j+1]], j < nseg */
    double *neg_g;     /* -mu*mp/nu^2 at nodes 0..nseg (increasing; -inf at 0) */
    double *c0, *c1, *c2; /* mu*mp polynomial of each traction segment */
    double *mu_slope;  /* d mu / d nu of each traction segment */
    double *nu_hi;     /* upper end of each traction segment (mp >= 0 part) */
    size_t nrev;       /* reversal nodes: the rows below nu = 0, then the
                          stall row; 0 when the table has none (the stall
                          row is then extended to nu < 0) */
    double *rnu, *rmu, *rmp;
    table_index nu_index; /* over nu[0..n): the held converter's lookups
                             jump with the engine-speed solve */
    double *nu_iw;     /* 1/(nu[j+1] - nu[j]), j < n - 1 */
} tc_table;

/* Load and validate a converter CSV (speed_ratio, torque_ratio,
 * mp1000_nm).  Returns FCSIM_OK or an error status with err filled. */
fcsim_status tc_load(const char *path, const fcsim_memfs *fs, tc_table *tc,
                     fcsim_error *err);

void tc_free(tc_table *tc);

typedef struct tc_point {
    double nu;      /* speed ratio */
    double mu;      /* torque ratio */
    double n_pump;  /* rpm */
    double t_pump;  /* Nm */
} tc_point;

/* Operating point that delivers turbine torque t_t > 0 at turbine speed
 * n_t > 0 (closed form, no iteration).  *cache: segment of the last
 * call. */
void tc_solve(const tc_table *tc, double n_t, double t_t, size_t *cache,
              tc_point *out);

/* tc_solve for n <= TC_BATCH points at once (out[i] from n_t[i], t_t[i]),
 * the same results; the points' arithmetic overlaps. */
#define TC_BATCH 64
void tc_solve_batch(const tc_table *tc, size_t n, const double *n_t,
                    const double *t_t, size_t *cache, tc_point *out);

/* mu and mp at a speed ratio nu < 0 (turbine against the pump): the
 * table's rows below 0, or the stall row extended (docs/model.md 4b). */
void tc_reversal_point(const tc_table *tc, double nu, size_t *cache,
                       double *mu, double *mp);

/* mu (into *mu) and mp at speed ratio nu of the held converter: the rows
 * below 0 (or the stall row extended) for nu < 0, else the table,
 * clamped.  *cache serves both parts (a run stays in one for many
 * calls).  Inlined, an unused *mu costs nothing. */
FCSIM_HOT double tc_held_mp(const tc_table *tc, double nu, size_t *cache,
                            double *mu)
{
    double mp;
    if (nu == 0) { /* stall: the first row (nu[0] = 0) exactly */
        *mu = tc->mu[0];
        mp = tc->mp[0];
    } else if (nu < 0) {
        tc_reversal_point(tc, nu, cache, mu, &mp);
    } else {
        size_t j = table_find_indexed(tc->nu, tc->n, nu, cache,
                                      &tc->nu_index);
        double t = (nu - tc->nu[j]) * tc->nu_iw[j];
        if (t < 0)
            t = 0;
        if (t > 1)
            t = 1;
        *mu = tc->mu[j] + t * (tc->mu[j + 1] - tc->mu[j]);
        mp = tc->mp[j] + t * (tc->mp[j + 1] - tc->mp[j]);
    }
    return mp;
}

/* Pump torque and torque ratio when the pump is held at n_pump and the
 * turbine turns at n_t (speed ratio n_t/n_pump); n_t < 0 is a turbine
 * turning against the pump (reversal, docs/model.md 4b). */
static inline void tc_held(const tc_table *tc, double n_t, double n_pump,
                           size_t *cache, tc_point *out)
{
    double nu = n_t / n_pump, q = n_pump * 1e-3;
    double mp = tc_held_mp(tc, nu, cache, &out->mu);
    out->nu = nu;
    out->n_pump = n_pump;
    out->t_pump = mp * q * q;
}

#endif
