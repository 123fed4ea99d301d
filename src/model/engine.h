/* engine.h -- engine physics: motoring torque, inertia, fuel (internal).
 * docs/model.md section 7 derives each function. */
#ifndef FCSIM_ENGINE_H
#define FCSIM_ENGINE_H

#include <stddef.h>

#include "table/scatter.h"
#include "table/table.h"

typedef struct engine_params {
    const curve *full_load;  /* Nm over rpm */
    const curve *motoring;   /* Nm (<= 0) over rpm, or NULL: FMEP law */
    double fmep_a, fmep_b, fmep_c; /* kPa, kPa/krpm, kPa/krpm^2 */
    double disp_m3;          /* swept volume, m^3 (FMEP law) */
    double inertia;          /* kg m^2 */
    const grid *fuel;        /* g/h over rpm x Nm (bilinear), unless: */
    const scatter_map *fuel_sc; /* a scattered g/h map (triangles), or NULL */
} engine_params;

/* Motoring (drag) torque at n rpm: the engine's torque with its fuel cut,
 * <= 0.  From the table's column, else -FMEP(n)*V/(4*pi) (four-stroke).
 * Inline: the engine-speed solve calls it several times an interval. */
FCSIM_HOT double engine_motoring_nm(const engine_params *e, double n,
                                    size_t *cache)
{
    double k, fmep_kpa;
    if (e->motoring)
        return curve_eval(e->motoring, n, cache);
    k = n * 1e-3;
    fmep_kpa = e->fmep_a + e->fmep_b * k + e->fmep_c * k * k;
    /* kPa * m^3 / (4 pi) -> Nm; the constant folds to one multiplier */
    return fmep_kpa * e->disp_m3 * (-1000 / (4 * 3.14159265358979323846));
}

/* Inertia torque (Nm) that books the kinetic-energy change of a speed
 * step from w0 to w (rad/s, w > 0) over dt at the interval's speed w:
 * T*w*dt = J(w^2 - w0^2)/2, so the work telescopes over a run.  Taken
 * with 1/w and 1/dt, which the interval loop has at hand. */
FCSIM_HOT double engine_inertia_inv_nm(const engine_params *e, double w0,
                                       double w, double inv_w,
                                       double inv_dt)
{
    return e->inertia * (w - w0) * (w + w0) * inv_w * (0.5 * inv_dt);
}

/* Fuel rate (g/h) at n rpm and engine torque t: the map at t >= 0; 0 at
 * or below the motoring torque t_mot (< 0); in between linear from 0 at
 * t_mot to the map's zero-torque fuel F_0(n) (VECTO's motoring points).
 * Map points below 0 Nm are not read (a scattered map's are part of its
 * triangulation, which gives F_0).  *extrapolated is set to 1 when the
 * map is read outside its range: a grid's speed or torque range (it is
 * clamped there), a scattered map's convex hull (nearest hull edge); the
 * reading is at (n, max(t, 0)).  A scattered map uses *cx as its
 * triangle cache (*cy unused). */
double engine_scatter_fuel(const scatter_map *sc, double n, double t,
                           double t_mot, size_t *cache, int *extrapolated);

static inline double engine_fuel_g_per_h(const engine_params *e, double n,
                                         double t, double t_mot, size_t *cx,
                                         size_t *cy, int *extrapolated)
{
    const grid *g = e->fuel;
    double fc;
    if (e->fuel_sc)
        return engine_scatter_fuel(e->fuel_sc, n, t, t_mot, cx,
                                   extrapolated);
    /* | rather than ||: four compares, no branch */
    *extrapolated = (n < g->x[0]) | (n > g->x[g->nx - 1]) |
                    (t > g->y[g->ny - 1]) | ((t > 0 ? t : 0) < g->y[0]);
    if (t >= 0) {
        fc = grid_eval(g, n, t, cx, cy);
        return fc > 0 ? fc : 0;
    }
    if (!(t > t_mot)) /* at or below motoring: fuel cut */
        return 0;
    fc = grid_eval(g, n, 0, cx, cy) * (t - t_mot) / -t_mot;
    return fc > 0 ? fc : 0;
}

#endif
