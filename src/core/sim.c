/* sim.c -- the interval loop: a sequence of named model steps.
 *
 * Rows are taken a batch at a time (RUN_BATCH intervals; one for a pipe),
 * and each batch is simulated in two halves:
 *   1. for every interval of the batch, what depends on its two rows only
 *      (interval_prepare): motion -> road load -> turbine speed; then, for
 *      the traction intervals, the converter points that carry their
 *      torques, solved as one batch (step_drive_points);
 *   2. then, interval by interval in order, what depends on the engine
 *      speed of the interval before (interval_finish): speed floor (idle,
 *      lift flow, rate limits) -> converter mode (drive, creep, brake,
 *      stall) -> hydraulics -> auxiliaries -> engine (inertia, full load,
 *      fuel) -> accounting -> the step queued for the caller;
 * and the batch's steps are handed to the step callback at its end.  In
 * a run without a step callback, a standing interval skips the first
 * half (standing_first) and, when its engine side repeats the last
 * standing interval's, the second as well: it books what that one
 * booked (step_standing_quick).  A loaded cycle's rows are read in
 * place, a streamed one's a batch at a time into the loop's buffer.
 * Everything the loop needs is prepared once in model_prepare; the loop
 * itself does not allocate. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/auxiliaries.h"
#include "model/converter.h"
#include "io/cycle.h"
#include "model/driveline.h"
#include "model/engine.h"
#include "base/roots.h"
#include "table/enginetab.h"
#include "base/err.h"
#include "model/hydraulics.h"
#include "model/roadload.h"
#include "io/rowpipe.h"
#include "table/table.h"
#include "core/simtest.h"
#include "core/vehicle.h"
#include "base/util.h"
#include "base/inline.h"


int simtest_flags; /* simtest.h: 0 but in the unit tests */

/* ------------------------------------------------------------------ */
/* The prepared model                                                   */
/* ------------------------------------------------------------------ */

typedef struct model {
    roadload_params road;
    driveline_params line;
    driveline_gear fwd, rev;
    hyd_params hyd;
    double hyd_nm_per_kw;   /* shaft torque * rad/s per kW at the outlet */
    aux_params aux;
    const tc_table *tc;
    double tc_factor;   /* capacity factor applied to mp1000 */
    double inv_tc_factor;
    double nu_couple;   /* coupling speed ratio: mp = 0 there */
    const curve *full_load;
    engine_params eng;
    grid fuel;          /* g/h over rpm x Nm (fuelmap_run_grid's) */
    double idle_rpm, max_rpm;
    double relief_bar;  /* relief valve, bar (HUGE_VAL: none given) */
    double cub_aux0, cub_aux1, cub_aux3; /* n*T_aux = aux0 + aux1 n + aux3 n^3 */
    double cub_lift, cub_standby; /* n*T_hyd per rpm: lifting, standby */
    double cub_steer, cub_hyd;    /* per unit steer; per measured kW */
    double cub_j;                 /* J*w'/2: n*T_in = cub_j/dt (n^2 - n0^2) */
    double density, lhv;
} model;

/* The engine's physics parameters (after m->fuel is set). */
static void engine_prepare(const params *p, model *m)
{
    const fullload *fl = &p->engine_full_load->u.fl;
    m->eng.full_load = &fl->torque;
    m->eng.motoring = fl->motoring.n ? &fl->motoring : NULL;
    m->eng.fmep_a = p->engine_motoring_fmep_kpa;
    m->eng.fmep_b = p->engine_motoring_fmep_kpa_per_krpm;
    m->eng.fmep_c = p->engine_motoring_fmep_kpa_per_krpm2;
    m->eng.disp_m3 = p->engine_displacement_cc * 1e-6;
    m->eng.inertia = p->engine_inertia_kgm2;
    m->eng.fuel = &m->fuel;
    m->eng.fuel_sc = p->engine_fuel_map->u.fm.is_scatter
                         ? &p->engine_fuel_map->u.fm.sc
                         : NULL;
}

static void model_free(model *m)
{
    grid_free(&m->fuel);
}

/* The constants of the engine-speed solve's cubics (trial_cubic): n
 * times the pump's torque h*kW/w with kW = p*D*n*eta_v/600000 +
 * steer*kW_steer (or the measured kW), n times the auxiliaries'
 * 1000*kW/w with the fan's cube and the charge pump's line, n times the
 * inertia torque J*w'*(n^2 - n0^2)/(2*n*dt); w' = rad/s per rpm
 * (docs/model.md 7). */
static void cubic_prepare(model *m)
{
    const double c = UTIL_RPM_TO_RAD, h = m->hyd_nm_per_kw;
    double per = m->aux.per_rpm, q = m->hyd.disp_cc * m->hyd.eta_v / 600000;
    m->cub_aux0 = 1000 * m->aux.const_kw / c;
    m->cub_aux1 = 1000 * m->aux.tpump_kw * per / c;
    m->cub_aux3 = 1000 * m->aux.fan_kw * per * per * per / c;
    m->cub_lift = h * m->hyd.p_lift * q / c;
    m->cub_standby = h * m->hyd.p_standby * q / c;
    m->cub_steer = h * m->hyd.steer_kw / c;
    m->cub_hyd = h / c;
    m->cub_j = m->eng.inertia * c / 2;
}

/* Build the model from a checked vehicle; FCSIM_OK or an error. */
static fcsim_status model_prepare(const fcsim_vehicle *v, model *m,
                                  fcsim_error *err)
{
    const params *p = &v->p;
    double i_axle = p->driveline_differential_ratio * p->driveline_hub_ratio;
    double rev = isnan(p->driveline_gear_ratio_reverse)
                     ? p->driveline_gear_ratio_forward
                     : p->driveline_gear_ratio_reverse;
    fcsim_status st = fcsim_vehicle_check(v, err);
    memset(m, 0, sizeof *m);
    if (st != FCSIM_OK)
        return st;
    m->road.mass = p->vehicle_mass_kg;
    m->road.f0 = p->vehicle_rolling_coeff;
    m->road.k_v = p->vehicle_rolling_speed_coeff_s2_m2;
    m->road.g = p->vehicle_gravity_m_s2;
    m->road.half_rho_cda = 0.5 * p->vehicle_air_density_kg_m3 *
                           p->vehicle_drag_coeff * p->vehicle_frontal_area_m2;
    m->road.phi = p->vehicle_rotating_mass_factor;
    m->road.tow = p->vehicle_towing_force_n;
    m->line.ratio_fwd = p->driveline_gear_ratio_forward * i_axle;
    m->line.ratio_rev = rev * i_axle;
    m->line.eff = p->driveline_gearbox_efficiency * p->driveline_axle_efficiency;
    m->line.radius = p->vehicle_wheel_radius_m;
    m->fwd = driveline_prepare(&m->line, 'F');
    m->rev = driveline_prepare(&m->line, 'R');
    m->hyd.disp_cc = p->hydraulics_pump_displacement_cc;
    m->hyd.eta_v = p->hydraulics_volumetric_efficiency;
    m->hyd.eta_hm = p->hydraulics_hydromechanical_efficiency;
    m->hyd.p_standby = p->hydraulics_standby_pressure_bar;
    m->hyd.lift_area = p->hydraulics_lift_area_cm2;
    m->hyd.p_lift = isnan(m->hyd.lift_area)
                        ? 0
                        : hyd_lift_pressure(p->hydraulics_lifted_mass_kg,
                                            m->road.g, m->hyd.lift_area,
                                            p->hydraulics_lift_efficiency);
    m->hyd.lift_rpm = p->hydraulics_lift_rpm;
    m->relief_bar = isnan(p->hydraulics_relief_pressure_bar)
                        ? HUGE_VAL
                        : p->hydraulics_relief_pressure_bar;
    m->hyd.steer_kw = p->hydraulics_steer_kw;
    m->hyd_nm_per_kw = hyd_shaft_torque(&m->hyd, 1, 1);
    m->aux.per_rpm = 1 / p->engine_rated_rpm;
    m->aux.fan_kw = p->auxiliaries_fan_kw_at_rated;
    m->aux.tpump_kw = p->auxiliaries_transmission_pump_kw_at_rated;
    m->aux.const_kw = p->auxiliaries_alternator_kw + p->auxiliaries_other_kw;
    m->tc = &p->converter_table->u.tc;
    m->tc_factor = p->converter_capacity_factor;
    m->inv_tc_factor = 1 / m->tc_factor;
    m->nu_couple = m->tc->nu_hi[m->tc->nseg - 1];
    m->full_load = &p->engine_full_load->u.fl.torque;
    m->idle_rpm = p->engine_idle_rpm;
    m->max_rpm = isnan(p->engine_max_rpm) ? p->engine_rated_rpm
                                          : p->engine_max_rpm;
    m->density = p->fuel_density_kg_per_l;
    m->lhv = p->fuel_lhv_mj_per_kg;
    if (!p->engine_fuel_map->u.fm.is_scatter && /* else engine_prepare's */
        fuelmap_run_grid(&p->engine_fuel_map->u.fm, m->idle_rpm,
                         p->engine_idle_fuel_g_per_h, &m->fuel) < 0)
        return err_nomem(err, p->engine_fuel_map->path);
    engine_prepare(p, m);
    cubic_prepare(m);
    return FCSIM_OK;
}

/* ------------------------------------------------------------------ */
/* Run state and one interval's working values                          */
/* ------------------------------------------------------------------ */

/* Energy accumulators, J, in the order of fcsim_energy. */
enum {
    E_TRACTION, E_UNMET, E_BRAKE, E_ROLL, E_AERO, E_GRADE, E_TOW, E_KIN,
    E_CREEP, E_DRIVELINE, E_CONVERTER, E_HYD, E_AUX, E_INERTIA, E_ENGINE,
    E_REVERSAL, E_N
};

/* What an interval adds to the engine side of the audit, J, and to the
 * fuel, g (engine_increments). */
typedef struct engine_book {
    double converter, hyd, aux, inertia, engine, fuel;
} engine_book;

/* The engine side of a standing interval at a steady speed: what the
 * next one takes over when its inputs are the same (step_standing_repeat). */
#define STANDING_RESULTS(X)                                                 \
    X(nu) X(t_pump) X(t_turb) X(hyd_kw) X(t_hyd) X(aux_kw) X(t_aux)          \
    X(t_inertia) X(t_e) X(t_max) X(t_mot) X(fuel_rate) X(w_e) X(inv_w)
#define STANDING_FIELD(f) double f;
typedef struct standing_state {
    int valid;
    fcsim_mode mode;
    unsigned flags;      /* the interval's (a standing one's are its
                            lift's and its engine side's) */
    double n_e, lift, steer, hyd_in;   /* the inputs */
    double dt;           /* its time step, and what it booked: */
    engine_book book;
    STANDING_RESULTS(STANDING_FIELD)   /* the results, as in interval */
} standing_state;
#undef STANDING_FIELD

/* Steps are handed to the caller in batches of this many, so that the
 * intervals are simulated back to back: a callback after each interval
 * (formatting a CSV row, say) would leave no room to overlap one
 * interval's latency-bound arithmetic with the next one's.  8, not 64
 * as before: a batch's interval records (some 450 bytes each) then stay
 * in a 32 KiB L1 cache between the two halves; measured 3-4 % faster on
 * the AMD VM (docs/performance.md, third kernel round). */
#define RUN_BATCH 8
_Static_assert(RUN_BATCH <= TC_BATCH, "a batch of drive points fits tc_solve_batch");

typedef struct run {
    const model *m;
    const char *source;     /* cycle name for messages */
    int has_hyd;            /* the cycle has a hyd_kw column */
    size_t c_tc, c_held, c_fl, c_mot, c_fx, c_fy; /* lookup caches */
    size_t c_fl_solve;      /* the full load's in the solve, whose trial
                               speeds would move c_fl off the demand's */
    double n_prev;          /* engine speed of the last interval, rpm */
    int dir;                /* direction of motion: +1 forward, -1 back,
                               0 none yet; changes only at standstill */
    double dist, fuel_g;
    double e[E_N];
    unsigned long intervals, n_over, n_speed, n_neutral, n_lift, n_relief,
        n_bad, n_extrap, n_plug;
    double first_bad;
    double peak_rpm;        /* highest engine speed so far, rpm */
    double t0;
    fcsim_step_fn on_step;
    void *user;
    standing_state last;          /* the last standing interval's engine
                                     side (step_standing_repeat) */
    size_t batch;                 /* rows read, and steps handed, at once */
    size_t npend;                 /* steps not yet handed to on_step */
    fcsim_step pend[RUN_BATCH];
    long pend_line[RUN_BATCH];    /* their cycle lines */
} run;

typedef struct interval {
    double dt, inv_dt, v, a;
    int standing;           /* both speeds 0 */
    char gear;
    roadload rl;
    double n_t, w_t;        /* turbine speed rpm, rad/s */
    double t_req;           /* turbine torque the wheels need (traction) */
    int traction;           /* drive or creep */
    int reversal;           /* gear against the motion while moving */
    double e_plug;          /* reversal: energy the converter takes from
                               the wheels, J (turbine energy / eff) */
    tc_point solved;        /* the converter carrying t_req (traction) */
    double floor;           /* engine speed floor, rpm */
    double lift_need;       /* engine speed the lift flow needs (0: none) */
    unsigned flags;
    fcsim_mode mode;
    double n_e, w_e, inv_w; /* engine speed, rpm, rad/s, 1/(rad/s) */
    double nu, t_pump, t_turb;
    double hyd_kw, t_hyd, aux_kw, t_aux, t_inertia, t_e;
    double t_max, t_mot;    /* full-load and motoring torque at n_e */
    double limits_rpm;      /* the speed t_max and t_mot were taken at */
    double fuel_rate;       /* g/h */
    const cycle_row *row;   /* row b (hydraulics inputs) */
    run *r;                 /* for the engine-speed solve */
    int prepared;           /* the first half is done (standing_first) */
} interval;

/* ------------------------------------------------------------------ */
/* The steps                                                            */
/* ------------------------------------------------------------------ */

/* Interval timing, mean speed, acceleration, gear and direction: the
 * direction of motion is the gear's when the interval starts at
 * standstill (or none was set), else it is kept; a gear against it
 * while moving is a reversal (docs/model.md section 4b). */
FCSIM_HOT void step_motion(run *r, const cycle_row *a, const cycle_row *b,
                        interval *iv)
{
    int want;
    iv->dt = b->t - a->t;
    iv->inv_dt = 1 / iv->dt;
    iv->v = 0.5 * (a->v + b->v);
    iv->standing = a->v + b->v == 0; /* speeds are >= 0 (the loader's) */
    iv->a = (b->v - a->v) * iv->inv_dt;
    iv->gear = b->gear ? b->gear : (iv->v > 0 ? 'F' : 'N');
    iv->flags = 0;
    want = iv->gear == 'F' ? 1 : (iv->gear == 'R' ? -1 : 0);
    if (!(a->v > 0) || r->dir == 0)
        r->dir = want;
    iv->reversal = iv->v > 0 && want != 0 && want != r->dir;
    iv->prepared = 1;
}

/* The first half of a standing interval (both speeds 0) of a run
 * without a step callback: step_standing_quick books it, or
 * standing_late completes it in the second half. */
static void standing_first(interval *iv)
{
    iv->traction = 0;
    iv->prepared = 0;
}

/* Wheel force and resistance energies (row b's grade). */
FCSIM_HOT void step_roadload(const model *m, const cycle_row *a,
                          const cycle_row *b, interval *iv)
{
    roadload_eval(&m->road, a->v, b->v, iv->dt, iv->a, b->cos_a, b->sin_a,
                  &iv->rl);
}

/* Engine speed floor: idle, or what lifting needs (the demand; section
 * 7 of docs/model.md decides what the engine reaches); -1 if the
 * vehicle lacks the data to lift. */
static int step_speed_floor(const run *r, const cycle_row *b, interval *iv,
                            fcsim_error *err)
{
    const model *m = r->m;
    double need = 0;
    iv->floor = m->idle_rpm;
    iv->lift_need = 0;
    if (b->lift > 0) {
        if (isnan(m->hyd.lift_area) || !(m->hyd.disp_cc > 0)) {
            err_set(err, FCSIM_EINPUT, r->source, b->line, b->lift_col,
                    "lift_mps > 0 needs [hydraulics] %s in the vehicle (%s)",
                    isnan(m->hyd.lift_area) ? "lift_area_cm2"
                                            : "pump_displacement_cc",
                    isnan(m->hyd.lift_area) ? "piston area / mast ratio, cm^2"
                                            : "pump cm^3/rev, > 0");
            return -1;
        }
        need = hyd_lift_rpm(&m->hyd, b->lift);
        if (need > iv->floor)
            iv->floor = need;
        if (!isnan(m->hyd.lift_rpm) && m->hyd.lift_rpm > iv->floor)
            iv->floor = m->hyd.lift_rpm;
        if (iv->floor > m->max_rpm)
            iv->floor = m->max_rpm;
        iv->lift_need = need;
        if (m->hyd.p_lift > m->relief_bar) /* the valve opens: no lift */
            iv->flags |= FCSIM_FLAG_RELIEF;
    }
    return 0;
}

/* The held converter's pump torque at engine speed n (inv_n = 1/n) with
 * the turbine at n_t (signed: < 0 against the pump), scaled by the
 * capacity factor; its torque ratio into *mu (tc_held's point). */
FCSIM_HOT double held_pump_nm(const model *m, double n_t, double n,
                              double inv_n, size_t *cache, double *nu,
                              double *mu)
{
    double q = n * 1e-3;
    *nu = n_t * inv_n;
    return tc_held_mp(m->tc, *nu, cache, mu) * q * q * m->tc_factor;
}

/* Converter held at engine speed n: pump torque and turbine torque
 * (in reversal the turbine turns against the pump: nu < 0, and its
 * torque is counted against the way the wheels turn it). */
static void converter_held(run *r, interval *iv, double n, double inv_n)
{
    double mu;
    iv->t_pump = held_pump_nm(r->m, iv->reversal ? -iv->n_t : iv->n_t, n,
                              inv_n, &r->c_held, &iv->nu, &mu);
    iv->t_turb = mu * iv->t_pump; /* of the scaled pump torque */
    if (iv->reversal) /* it acts with the pump, against the wheels */
        iv->t_turb = -iv->t_turb;
}

/* Turbine speed and torque, and whether the interval asks for traction
 * (its converter point comes from step_drive_points) -- what depends on
 * the cycle only, not on the engine speed of the interval before. */
FCSIM_HOT void step_turbine(run *r, interval *iv)
{
    const model *m = r->m;
    const driveline_gear *g;
    iv->traction = 0;
    iv->n_t = iv->w_t = iv->t_req = 0;
    if (iv->gear == 'N' || !(iv->v > 0))
        return;
    g = iv->gear == 'R' ? &m->rev : &m->fwd;
    iv->n_t = g->rpm_per_mps * iv->v;
    iv->w_t = iv->n_t * UTIL_RPM_TO_RAD;
    if (iv->reversal || !(iv->rl.force > 0))
        return;
    iv->traction = 1;
    iv->t_req = g->nm_per_n * iv->rl.force;
}

/* The converter points that carry the traction intervals' torques
 * (iv[0..n)), solved as one batch.  A table scaled by f carries T at
 * the point where the unscaled one carries T/f; the pump torque T_t/mu
 * is the same. */
static void step_drive_points(run *r, interval *iv, size_t n)
{
    const model *m = r->m;
    double n_t[RUN_BATCH], t_t[RUN_BATCH];
    tc_point pt[RUN_BATCH];
    size_t idx[RUN_BATCH], k = 0, i;
    for (i = 0; i < n; i++)
        if (iv[i].traction) {
            idx[k] = i;
            n_t[k] = iv[i].n_t;
            t_t[k++] = iv[i].t_req * m->inv_tc_factor;
        }
    tc_solve_batch(m->tc, k, n_t, t_t, &r->c_tc, pt);
    for (i = 0; i < k; i++) {
        iv[idx[i]].solved = pt[i];
        iv[idx[i]].solved.t_pump *= m->tc_factor;
    }
}

/* The interval's mode and demanded engine speed, and the converter's
 * torques for the drive point; a converter held at the demanded speed
 * (stall, reversal, brake, creep) is evaluated there by loads_at, the
 * first thing step_engine_speed does. */
static void step_converter(interval *iv)
{
    iv->nu = iv->t_pump = iv->t_turb = 0;
    iv->n_e = iv->floor;
    if (iv->gear == 'N') {
        iv->mode = iv->v > 0 ? FCSIM_MODE_NEUTRAL : FCSIM_MODE_STOP;
        if (iv->v > 0 && iv->rl.force > 0)
            iv->flags |= FCSIM_FLAG_NEUTRAL;
        return;
    }
    if (!(iv->v > 0)) {
        iv->mode = FCSIM_MODE_STALL;
    } else if (iv->reversal) {
        iv->mode = FCSIM_MODE_REVERSE;
    } else if (!iv->traction) {
        iv->mode = FCSIM_MODE_BRAKE;
    } else if (iv->solved.n_pump >= iv->floor) {
        iv->mode = FCSIM_MODE_DRIVE;
        iv->n_e = iv->solved.n_pump;
        iv->nu = iv->solved.nu;
        iv->t_pump = iv->solved.t_pump;
        iv->t_turb = iv->t_req;
    } else {
        iv->mode = FCSIM_MODE_CREEP;
    }
}

/* Work hydraulics: measured power, or lift/standby plus steering (at
 * iv->n_e, with iv->inv_w set). */
static void step_hydraulics(const run *r, const cycle_row *b, interval *iv)
{
    const model *m = r->m;
    iv->hyd_kw = r->has_hyd ? b->hyd_kw
                            : hyd_power_kw(&m->hyd, iv->n_e, b->lift, b->steer);
    iv->t_hyd = iv->hyd_kw * m->hyd_nm_per_kw * iv->inv_w;
}

/* Fan, charge pump, alternator and other crank loads. */
static void step_auxiliaries(const run *r, interval *iv)
{
    iv->aux_kw = aux_power_kw(&r->m->aux, iv->n_e);
    iv->t_aux = iv->aux_kw * 1000 * iv->inv_w;
}

/* The loads on the engine when it turns at n rpm in this interval: the
 * converter (the drive point when n is the speed it asks for, else held
 * at n), the pump, the auxiliaries and the inertia torque of the step
 * from the last interval's speed; returns their sum, Nm. */
static double loads_at(run *r, interval *iv, double n)
{
    const model *m = r->m;
    double inv_n = 1 / n;
    if (iv->mode == FCSIM_MODE_DRIVE && n == iv->solved.n_pump) {
        iv->nu = iv->solved.nu;
        iv->t_pump = iv->solved.t_pump;
        iv->t_turb = iv->t_req;
    } else if (iv->mode != FCSIM_MODE_NEUTRAL && iv->mode != FCSIM_MODE_STOP) {
        converter_held(r, iv, n, inv_n);
    }
    iv->n_e = n;
    iv->w_e = n * UTIL_RPM_TO_RAD;
    iv->inv_w = inv_n * (1 / UTIL_RPM_TO_RAD);
    step_hydraulics(r, iv->row, iv);
    step_auxiliaries(r, iv);
    iv->t_inertia = engine_inertia_inv_nm(&m->eng, r->n_prev * UTIL_RPM_TO_RAD,
                                          iv->w_e, iv->inv_w, iv->inv_dt);
    return iv->t_pump + iv->t_hyd + iv->t_aux + iv->t_inertia;
}

/* A trial speed of the solve: what loads_at needs that does not depend
 * on the speed, taken once per interval, so that the root function sums
 * the same loads by the same arithmetic without filling the interval's
 * record (loads_at fills it at the root). */
typedef struct trial {
    run *r;
    const interval *iv;
    int held;           /* the converter is held at the trial speed */
    double n_t;         /* turbine speed as tc_held takes it (signed) */
    double w0;          /* the last interval's speed, rad/s */
    double lift, steer; /* row b's hydraulics inputs */
    double l0, l1, l2, l3; /* n*(loads but the converter's), a cubic in n:
                              pump, auxiliaries, inertia (cell_build) */
} trial;

/* n times the loads but the converter's, as a cubic in the engine speed
 * n (rpm), from cubic_prepare's constants (t's lift and steer set). */
static void trial_cubic(const model *m, const interval *iv, int has_hyd,
                        double n0, trial *t)
{
    double j = m->cub_j * iv->inv_dt;
    t->l0 = m->cub_aux0 - j * n0 * n0;
    t->l1 = m->cub_aux1;
    t->l2 = j;
    t->l3 = m->cub_aux3;
    if (has_hyd) {
        t->l0 += m->cub_hyd * iv->row->hyd_kw;
    } else {
        t->l1 += t->lift > 0 ? m->cub_lift : m->cub_standby;
        t->l0 += m->cub_steer * t->steer;
    }
}

static void trial_prepare(run *r, const interval *iv, trial *t)
{
    t->r = r;
    t->iv = iv;
    t->held = !(iv->mode == FCSIM_MODE_NEUTRAL || iv->mode == FCSIM_MODE_STOP);
    t->n_t = iv->reversal ? -iv->n_t : iv->n_t;
    t->w0 = r->n_prev * UTIL_RPM_TO_RAD;
    t->lift = iv->row->lift;
    t->steer = iv->row->steer;
    trial_cubic(r->m, iv, r->has_hyd, r->n_prev, t);
}

/* loads_at's sum at n, bit for bit, without side effects but the
 * lookup caches. */
FCSIM_HOT double trial_loads(const trial *t, double n)
{
    const model *m = t->r->m;
    const interval *iv = t->iv;
    double t_pump = 0, inv_n = 1 / n, w = n * UTIL_RPM_TO_RAD, hyd_kw, nu, mu;
    double inv_w = inv_n * (1 / UTIL_RPM_TO_RAD);
    if (iv->mode == FCSIM_MODE_DRIVE && n == iv->solved.n_pump)
        t_pump = iv->solved.t_pump;
    else if (t->held)
        t_pump = held_pump_nm(m, t->n_t, n, inv_n, &t->r->c_held, &nu, &mu);
    hyd_kw = t->r->has_hyd ? iv->row->hyd_kw
                           : hyd_power_kw(&m->hyd, n, t->lift, t->steer);
    return t_pump + hyd_kw * m->hyd_nm_per_kw * inv_w +
           aux_power_kw(&m->aux, n) * 1000 * inv_w +
           engine_inertia_inv_nm(&m->eng, t->w0, w, inv_w, iv->inv_dt);
}

/* Full-load surplus at trial speed n: positive while the engine can
 * carry its loads there (root: the fastest run-up). */
FCSIM_HOT double trial_surplus(void *ctx, double n)
{
    const trial *t = ctx;
    return curve_eval(t->r->m->full_load, n, &t->r->c_fl_solve) -
           trial_loads(t, n);
}

/* Torque above motoring at trial speed n: negative while the loads
 * drive the engine harder than its friction can absorb (root: the
 * slowest run-down, or the speed the converter's overrun holds the
 * engine at). */
FCSIM_HOT double trial_above_motoring(void *ctx, double n)
{
    const trial *t = ctx;
    return trial_loads(t, n) -
           engine_motoring_nm(&t->r->m->eng, n, &t->r->c_mot);
}

#define SPEED_TOL 1e-12 /* relative width of the engine-speed bracket */
#define SPEED_ITER 100  /* evaluations at most (about 5 from the guess) */

/* ------------------------------------------------------------------ */
/* The engine-speed solve by cells                                      */
/* ------------------------------------------------------------------ */

/* Between the nodes of the tables it reads, every torque of the balance
 * is a polynomial in the engine speed n or one over n: the held
 * converter's pump torque f*mp(n_t/n)*(n/1000)^2 with mp linear in the
 * speed ratio, the pump's and auxiliaries' torques (their powers over
 * the shaft speed), the inertia torque J*w'(w^2 - w0^2)/(2*w*dt), and
 * the full-load or motoring torque (linear in n between table nodes, or
 * the FMEP law's quadratic).  So n*f(n) is a cubic there (docs/model.md
 * v2.2, "Cells"); a cell is one such piece, named by
 * the converter's and the limit curve's segments. */
typedef struct cell {
    double c0, c1, c2, c3; /* n*f(n) = c0 + c1 n + c2 n^2 + c3 n^3 */
    double n_lo, n_hi;     /* the limit curve's piece: the speeds whose
                              lookup finds it, [n_lo, n_hi), rpm */
    double nu_lo, nu_hi;   /* the converter's: the speed ratios n_t/n
                              whose lookup finds it, [nu_lo, nu_hi) */
} cell;

/* The upper end of the half-open range [lo, hi) of a table's last piece,
 * which holds its last node too (a lookup at x[n-1] finds the piece
 * below it, not the clamped end above). */
static double past(double x)
{
    return nextafter(x, HUGE_VAL);
}

/* mp(nu) = alpha + beta*nu on the converter's piece holding nu, as
 * tc_held_mp interpolates it, and the speed ratios whose lookup finds
 * that piece: the rows at or above 0 for nu >= 0 (a clamped end's reach
 * to infinity, or to 0), the rows below 0 or the stall row for nu < 0. */
static void cell_converter(const tc_table *tc, double nu, size_t *cache,
                           double *alpha, double *beta, cell *ce)
{
    const double *x = tc->nu, *y = tc->mp;
    size_t n = tc->n, j;
    int rev = nu < 0;
    ce->nu_lo = rev ? -HUGE_VAL : 0;
    ce->nu_hi = rev ? 0 : HUGE_VAL;
    *beta = 0;
    if (rev) {
        if (tc->nrev == 0) { /* the stall row extended */
            *alpha = tc->mp[0];
            return;
        }
        x = tc->rnu;
        y = tc->rmp;
        n = tc->nrev;
        j = table_find(x, n, nu, cache);
    } else {
        j = table_find_indexed(x, n, nu, cache, &tc->nu_index);
    }
    if (nu < x[j]) { /* clamped below the first node */
        *alpha = y[0];
        ce->nu_hi = x[0];
        return;
    }
    if (nu > x[j + 1]) { /* clamped above the last node */
        *alpha = y[n - 1];
        ce->nu_lo = past(x[n - 1]);
        return;
    }
    *beta = x == tc->nu ? (y[j + 1] - y[j]) * tc->nu_iw[j]
                        : (y[j + 1] - y[j]) / (x[j + 1] - x[j]);
    *alpha = y[j] - x[j] * *beta;
    ce->nu_lo = x[j];
    if (j + 2 < n)
        ce->nu_hi = x[j + 1];
    else if (!rev || past(x[j + 1]) < 0)
        ce->nu_hi = past(x[j + 1]);
}

/* T(n) = y0 + s*n on the piece of curve c holding n (clamped ends flat),
 * and the piece's speeds. */
static void cell_curve(const curve *c, double n, size_t *cache, double *y0,
                       double *sl, cell *ce)
{
    size_t i = table_find(c->x, c->n, n, cache);
    ce->n_lo = -HUGE_VAL;
    ce->n_hi = HUGE_VAL;
    *sl = 0;
    if (n < c->x[i]) {
        *y0 = c->y[0];
        ce->n_hi = c->x[0];
        return;
    }
    if (n > c->x[i + 1]) {
        *y0 = c->y[c->n - 1];
        ce->n_lo = past(c->x[c->n - 1]);
        return;
    }
    *sl = c->ix ? (c->y[i + 1] - c->y[i]) * c->ix[i]
                : (c->y[i + 1] - c->y[i]) / (c->x[i + 1] - c->x[i]);
    *y0 = c->y[i] - c->x[i] * *sl;
    ce->n_lo = c->x[i];
    ce->n_hi = i + 2 < c->n ? c->x[i + 1] : past(c->x[i + 1]);
}

/* The cubic n*f(n) of the cell holding speed n; sgn = -1 for the full-load
 * surplus (f = T_fl - loads), +1 for the torque above motoring (f =
 * loads - T_mot). */
static void cell_build(const trial *t, int sgn, double n, cell *ce)
{
    const model *m = t->r->m;
    double l2 = t->l2, l3 = t->l3, y0, sl, a, b;
    ce->nu_lo = -HUGE_VAL;
    ce->nu_hi = HUGE_VAL;
    if (t->held) {
        cell_converter(m->tc, t->n_t / n, &t->r->c_held, &a, &b, ce);
        l3 += m->tc_factor * a * 1e-6;
        l2 += m->tc_factor * b * t->n_t * 1e-6;
    }
    if (sgn < 0) {
        cell_curve(m->full_load, n, &t->r->c_fl_solve, &y0, &sl, ce);
        ce->c0 = -t->l0;
        ce->c1 = y0 - t->l1;
        ce->c2 = sl - l2;
        ce->c3 = -l3;
    } else if (m->eng.motoring) {
        cell_curve(m->eng.motoring, n, &t->r->c_mot, &y0, &sl, ce);
        ce->c0 = t->l0;
        ce->c1 = t->l1 - y0;
        ce->c2 = l2 - sl;
        ce->c3 = l3;
    } else { /* -FMEP(n)*V/(4*pi), FMEP in kPa with n in krpm */
        double k = -1000 * m->eng.disp_m3 / (4 * 3.14159265358979323846);
        ce->n_lo = -HUGE_VAL;
        ce->n_hi = HUGE_VAL;
        ce->c0 = t->l0;
        ce->c1 = t->l1 - k * m->eng.fmep_a;
        ce->c2 = l2 - k * m->eng.fmep_b * 1e-3;
        ce->c3 = l3 - k * m->eng.fmep_c * 1e-6;
    }
}

/* Speed n (> 0) lies in the cell: the lookups at n find its pieces, the
 * limit curve's at n and the converter's at n_t/n (the same division
 * cell_build takes), as building the cell at n would (a node belongs to
 * one piece only: the two cubics meet there in exact arithmetic, not to
 * the bit; found in review). */
static int cell_holds(const cell *ce, const trial *t, double n)
{
    double nu;
    if (!(n >= ce->n_lo && n < ce->n_hi))
        return 0;
    if (!t->held)
        return 1;
    nu = t->n_t / n;
    return nu >= ce->nu_lo && nu < ce->nu_hi;
}

/* Halley's method on the cell's cubic from x in (lo, hi): the root, or
 * NAN when a step leaves the bracket or 10 steps do not settle.  It
 * stops after a step shorter than 1e-6 of the speed: Halley's error
 * after a step is of the order of the step cubed, far below the cubic's
 * rounding.  The cubic is evaluated in Estrin's form (two short chains,
 * not one long one: the loop is latency-bound). */
static double cell_root(const cell *ce, double x, double lo, double hi)
{
    int k;
    for (k = 0; k < 10; k++) {
        double g = (ce->c3 * x + ce->c2) * (x * x) + (ce->c1 * x + ce->c0);
        double d1 = (3 * ce->c3 * x + 2 * ce->c2) * x + ce->c1;
        double d2 = 6 * ce->c3 * x + 2 * ce->c2;
        double den = d1 * d1 - 0.5 * g * d2, dx;
        if (!(den != 0))
            return NAN;
        dx = g * d1 / den;
        x -= dx;
        if (!(x > lo && x < hi))
            return NAN;
        if (fabs(dx) <= 1e-6 * x)
            return x;
    }
    return NAN;
}

/* A root of f in the bracket [a, b] (fa = f(a), fb = f(b) of opposite
 * signs) from the secant's point: Halley's method on the cubic of the
 * cell holding the trial, moving to the cell the root falls in (at most
 * 4 cells); NAN when that fails.  Which side of the root it lies on is
 * the caller's to check (with the interval's own loads). */
static double solve_cells(trial *t, int sgn, double a, double fa, double b,
                          double fb)
{
    double lo = a < b ? a : b, hi = a < b ? b : a;
    double x = a - fa * (b - a) / (fb - fa); /* the secant's */
    int k;
    if (!(x > lo && x < hi))
        x = 0.5 * (a + b);
    for (k = 0; k < 4; k++) {
        cell ce;
        cell_build(t, sgn, x, &ce);
        x = cell_root(&ce, x, lo, hi);
        if (!(x == x))
            return NAN;
        if (cell_holds(&ce, t, x))
            return x;
    }
    return NAN;
}

/* f at the interval's engine speed x, from the loads loads_at put in iv
 * (the sums the trial functions form, bit for bit): sgn = -1 the
 * full-load surplus, +1 the torque above motoring. */
static double solved_excess(run *r, interval *iv, int sgn, double x)
{
    double load = iv->t_pump + iv->t_hyd + iv->t_aux + iv->t_inertia;
    iv->t_max = curve_eval(r->m->full_load, x, &r->c_fl_solve);
    iv->t_mot = engine_motoring_nm(&r->m->eng, x, &r->c_mot);
    iv->limits_rpm = x; /* step_engine takes both from here */
    return sgn < 0 ? iv->t_max - load : load - iv->t_mot;
}

/* The interval's loads at the root of f in the bracket [a, b] (fa, fb
 * of opposite signs, fb's side feasible): the cells'
 * root moved 0.45*SPEED_TOL of the speed towards b -- on fb's side, as
 * the cubic's rounding is far smaller, which f itself then confirms (or
 * one more such step, at most 4 in all) -- else the bracketed search's
 * (roots_guided_inline to SPEED_TOL). */
static void solve_speed(double (*f)(void *, double), trial *t, interval *iv,
                        int sgn, double a, double fa, double b, double fb)
{
    run *r = t->r;
    double lo = a < b ? a : b, hi = a < b ? b : a, x, fx;
    int k;
    if (fa == 0 || fb == 0) { /* iv->limits_rpm is NAN */
        loads_at(r, iv, fa == 0 ? a : b);
        return;
    }
    x = simtest_flags & SIMTEST_BRACKETED ? NAN
                                          : solve_cells(t, sgn, a, fa, b, fb);
    for (k = 0; k < 4 && x == x; k++) {
        x += (b > x ? 1 : -1) * 0.45 * SPEED_TOL * x;
        if (!(x > lo && x < hi)) { /* past b: the root lies within a
                                      step of it, and b is feasible */
            loads_at(r, iv, b);
            return;
        }
        loads_at(r, iv, x);
        fx = solved_excess(r, iv, sgn, x);
        if (fx == 0 || (fx > 0) == (fb > 0))
            return;
    }
    iv->limits_rpm = NAN;
    loads_at(r, iv, roots_guided_inline(f, t, a, fa, b, fb, NAN, SPEED_TOL,
                                        SPEED_ITER));
}

/* The engine speed of the interval by the torque balance (docs/model.md
 * section 7): the demanded speed when the engine's torque there lies
 * between its motoring and full-load torque; else the speed where it
 * meets the limit, between the last interval's speed and the demand. */
FCSIM_HOT void step_engine_speed(run *r, interval *iv)
{
    const model *m = r->m;
    double n_dem = iv->n_e, n0 = r->n_prev, hi, f, f_lo, f_hi;
    double load = loads_at(r, iv, n_dem); /* the demand, evaluated once */
    trial t;
    iv->limits_rpm = NAN; /* t_max and t_mot not yet known at n_e */
    iv->t_max = curve_eval(m->full_load, n_dem, &r->c_fl);
    f = iv->t_max - load;
    if (f < 0 && n_dem > n0) { /* cannot run up that fast */
        trial_prepare(r, iv, &t);
        f_lo = trial_surplus(&t, n0);
        if (f_lo < 0) { /* not even the last speed: stays overloaded (at
                           exactly full load it holds it: the solve's b) */
            loads_at(r, iv, n0);
            iv->flags |= FCSIM_FLAG_OVERLOAD;
            return;
        }
        solve_speed(trial_surplus, &t, iv, -1, n_dem, f, n0, f_lo);
        if (iv->traction && iv->n_e < iv->solved.n_pump)
            iv->flags |= FCSIM_FLAG_OVERLOAD; /* traction not delivered */
        return;
    }
    iv->t_mot = engine_motoring_nm(&m->eng, n_dem, &r->c_mot);
    f = load - iv->t_mot;
    if (!(f < 0)) { /* the engine can follow: iv holds n_dem's loads */
        iv->limits_rpm = n_dem; /* and both limits there */
        return;
    }
    hi = fmax(fmax(n0, iv->n_t / m->nu_couple), n_dem);
    trial_prepare(r, iv, &t);
    f_hi = trial_above_motoring(&t, hi);
    if (f_hi < 0) { /* no speed absorbs the loads (cannot happen with a
                       table that reaches mp = 0): stay at the bound */
        loads_at(r, iv, hi);
        iv->flags |= FCSIM_FLAG_OVERLOAD;
        return;
    }
    solve_speed(trial_above_motoring, &t, iv, 1, n_dem, f, hi, f_hi);
}

/* Engine torque, limits and fuel at the interval's engine speed. */
FCSIM_HOT void step_engine(run *r, interval *iv)
{
    const model *m = r->m;
    double t_fuel;
    int extrapolated;
    iv->t_e = iv->t_pump + iv->t_hyd + iv->t_aux + iv->t_inertia;
    if (!(iv->limits_rpm == iv->n_e)) {
        iv->t_max = curve_eval(m->full_load, iv->n_e, &r->c_fl);
        iv->t_mot = engine_motoring_nm(&m->eng, iv->n_e, &r->c_mot);
    }
    t_fuel = iv->t_e;
    if (iv->t_e > iv->t_max) {
        iv->flags |= FCSIM_FLAG_OVERLOAD;
        t_fuel = iv->t_max;
    }
    if (iv->n_e > m->max_rpm)
        iv->flags |= FCSIM_FLAG_OVERSPEED;
    iv->fuel_rate = engine_fuel_g_per_h(&m->eng, iv->n_e, t_fuel, iv->t_mot,
                                        &r->c_fx, &r->c_fy, &extrapolated);
    if (extrapolated)
        iv->flags |= FCSIM_FLAG_MAP_EXTRAPOLATED;
    r->n_prev = iv->n_e;
}

/* The engine side's energies of interval iv and its fuel into k (e_pump
 * and e_tdel: the pump's and the turbine's energy). */
static void engine_increments(const interval *iv, double e_pump,
                              double e_tdel, engine_book *k)
{
    double dt = iv->dt;
    k->converter = e_pump - e_tdel;
    k->hyd = iv->t_hyd * iv->w_e * dt;
    k->aux = iv->t_aux * iv->w_e * dt;
    k->inertia = iv->t_inertia * iv->w_e * dt;
    k->engine = iv->t_e * iv->w_e * dt;
    k->fuel = iv->fuel_rate * dt * (1.0 / 3600);
}

/* a and b are the same double, bit for bit (-0 is not 0: a measured
 * hydraulic power of -0 kW is passed on as -0). */
static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* The inputs of the engine side of a standing interval in mode mode
 * ending at row b, compared with those st was taken at: the same mode,
 * last interval's speed (the demand follows from the mode and lift: a
 * steady speed, no inertia torque), lift, steer and measured hydraulic
 * power, bit for bit, give the same results bit for bit (the time step
 * enters only through the inertia torque, 0 here). */
static int standing_same(const run *r, const cycle_row *b, fcsim_mode mode,
                         const standing_state *st)
{
    return st->valid && mode == st->mode && r->n_prev == st->n_e &&
           same_bits(b->lift, st->lift) && same_bits(b->steer, st->steer) &&
           (!r->has_hyd || same_bits(b->hyd_kw, st->hyd_in));
}

/* A standing interval whose engine-side inputs repeat the last standing
 * interval's takes its results (1), else 0: idling and lifting at a
 * standstill are half of a VDI 2198 cycle. */
static int step_standing_repeat(run *r, const cycle_row *b, interval *iv)
{
    const standing_state *st = &r->last;
    if ((simtest_flags & SIMTEST_NO_REPEAT) || !iv->standing ||
        iv->n_e != st->n_e || !standing_same(r, b, iv->mode, st))
        return 0;
#define STANDING_TAKE(f) iv->f = st->f;
    STANDING_RESULTS(STANDING_TAKE)
#undef STANDING_TAKE
    iv->limits_rpm = st->n_e;
    iv->flags |= st->flags;
    return 1;
}

/* Keep a standing interval's engine side for the next when it ran at a
 * steady speed (n0: the speed of the interval before; no inertia
 * torque), else forget the last one. */
static void standing_keep(run *r, const cycle_row *b, const interval *iv,
                          double n0)
{
    standing_state *st = &r->last;
    st->valid = iv->standing && iv->n_e == n0;
    if (!st->valid)
        return;
    st->mode = iv->mode;
    st->flags = iv->flags;
    st->n_e = iv->n_e;
    st->lift = b->lift;
    st->steer = b->steer;
    st->hyd_in = b->hyd_kw;
    st->dt = iv->dt;
    engine_increments(iv, iv->t_pump * iv->w_e * iv->dt, 0, &st->book);
#define STANDING_KEEP(f) st->f = iv->f;
    STANDING_RESULTS(STANDING_KEEP)
#undef STANDING_KEEP
}

/* Reversal at the wheels, or overrun (the turbine absorbing work): the
 * turbine energy the truck supplies, through the driveline (1/eff), is
 * the converter's braking; flagged when it exceeds the braking the cycle
 * asks for, none while it asks for traction (docs/model.md 4b and 9). */
static void step_plugging(const run *r, interval *iv)
{
    double e_t = -iv->t_turb * iv->w_t * iv->dt, need, e_c;
    iv->e_plug = 0;
    if (!iv->reversal && !(e_t > 0 && iv->v > 0))
        return;
    e_c = e_t / r->m->line.eff;
    need = -(iv->rl.e_roll + iv->rl.e_aero + iv->rl.e_grade + iv->rl.e_tow +
             iv->rl.e_kin);
    if (iv->reversal)
        iv->e_plug = e_c;
    else if (need < 0)
        need = 0;
    if (e_c > need + 1e-12 * fabs(need))
        iv->flags |= FCSIM_FLAG_PLUGGING;
}

/* The flag counters and the first infeasible interval. */
static void count_flags(run *r, const cycle_row *b, unsigned flags)
{
    r->n_over += (flags & FCSIM_FLAG_OVERLOAD) != 0;
    r->n_speed += (flags & FCSIM_FLAG_OVERSPEED) != 0;
    r->n_neutral += (flags & FCSIM_FLAG_NEUTRAL) != 0;
    r->n_lift += (flags & FCSIM_FLAG_LIFT) != 0;
    r->n_relief += (flags & FCSIM_FLAG_RELIEF) != 0;
    r->n_extrap += (flags & FCSIM_FLAG_MAP_EXTRAPOLATED) != 0;
    r->n_plug += (flags & FCSIM_FLAG_PLUGGING) != 0;
    if (flags & FCSIM_FLAGS_INFEASIBLE) {
        r->n_bad++;
        if (isnan(r->first_bad))
            r->first_bad = b->t;
    }
}

/* The turbine absorbs work (e_tdel < 0, overrun without reversal): the
 * wheels drive it through the driveline, so it takes e_c = |e_tdel|/eta
 * from them, of which e_c - |e_tdel| is driveline heat.  It spares the
 * brakes at most the braking the cycle needs (none while the cycle asks
 * for traction, whose wheel work is then all unmet); a surplus is braking
 * the cycle does not ask for, booked as brake and as unmet traction, so
 * that brake + creep_brake never goes below 0 (docs/model.md 9). */
static void book_turbine_braking(run *r, const interval *iv, double e_wheel,
                                 double e_tdel)
{
    double *e = r->e;
    double e_c = -e_tdel / r->m->line.eff;
    double need = 0, excess;
    if (iv->v > 0 && iv->rl.force > 0)
        e[E_UNMET] += e_wheel;
    else
        need = -e_wheel;
    excess = e_c - need;
    e[E_BRAKE] += need;
    if (excess > 0) {
        e[E_BRAKE] += excess;
        e[E_UNMET] += excess;
    }
    e[E_DRIVELINE] += e_c + e_tdel;
    e[E_CREEP] -= e_c;
}

/* Book k, the engine speed n_e and the flags of the interval ending at
 * row b. */
static void book_engine(run *r, const cycle_row *b, const engine_book *k,
                        double n_e, unsigned flags)
{
    double *e = r->e;
    e[E_CONVERTER] += k->converter;
    e[E_HYD] += k->hyd;
    e[E_AUX] += k->aux;
    e[E_INERTIA] += k->inertia;
    e[E_ENGINE] += k->engine;
    r->fuel_g += k->fuel;
    r->intervals++;
    if (n_e > r->peak_rpm)
        r->peak_rpm = n_e;
    if (flags) /* most intervals have none */
        count_flags(r, b, flags);
}

/* The engine side of the energy audit, the fuel and the counters. */
static void account_engine(run *r, const cycle_row *b, const interval *iv,
                           double e_pump, double e_tdel)
{
    engine_book k;
    engine_increments(iv, e_pump, e_tdel, &k);
    book_engine(r, b, &k, iv->n_e, iv->flags);
}

/* A standing interval from row a to row b whose engine side repeats the
 * last standing interval's (step_standing_repeat's inputs, and the same
 * time step) books what that one booked (1), else 0.  For a run without
 * a step callback: nothing else of the interval is needed (a standing
 * interval's floor, mode and flags follow from the gear and lift it
 * compares, and it has no turbine work, plugging or wheel energies). */
static int step_standing_quick(run *r, const cycle_row *a,
                               const cycle_row *b)
{
    const standing_state *st = &r->last;
    char gear = b->gear ? b->gear : 'N';
    fcsim_mode mode = gear == 'N' ? FCSIM_MODE_STOP : FCSIM_MODE_STALL;
    if ((simtest_flags & SIMTEST_NO_REPEAT) || !standing_same(r, b, mode, st) ||
        !same_bits(b->t - a->t, st->dt))
        return 0;
    book_engine(r, b, &st->book, st->n_e, st->flags);
    return 1;
}

/* Energy audit, counters, distance and fuel.  A standing interval (both
 * speeds 0) has no wheel energies, no turbine work and no distance: what
 * the general case adds for it is zeros, so it books the engine side
 * only (the same sums). */
static void step_account(run *r, const cycle_row *b, const interval *iv)
{
    const roadload *rl = &iv->rl;
    double *e = r->e, dt = iv->dt;
    if (iv->standing) {
        account_engine(r, b, iv, iv->t_pump * iv->w_e * dt, 0);
        return;
    }
    double e_wheel = rl->e_roll + rl->e_aero + rl->e_grade + rl->e_tow +
                     rl->e_kin;
    double e_pump = iv->t_pump * iv->w_e * dt;
    double e_tdel = iv->t_turb * iv->w_t * dt;
    double e_treq = iv->traction ? iv->t_req * iv->w_t * dt : 0;
    e[E_ROLL] += rl->e_roll;
    e[E_AERO] += rl->e_aero;
    e[E_GRADE] += rl->e_grade;
    e[E_TOW] += rl->e_tow;
    e[E_KIN] += rl->e_kin;
    if (iv->reversal) {
        /* the wheels need -e_wheel of braking; the converter takes e_plug
         * (more: the excess is unmet traction) and the rest is service
         * brake, so brake + creep_brake stays the friction-brake energy */
        double need = -e_wheel, excess = iv->e_plug - need;
        e[E_BRAKE] += excess > 0 ? iv->e_plug : need;
        if (excess > 0)
            e[E_UNMET] += excess;
        e[E_DRIVELINE] += iv->e_plug + e_tdel;
        e[E_CREEP] -= iv->e_plug;
        e[E_REVERSAL] += e_pump - e_tdel;
    } else if (e_tdel < 0) {
        book_turbine_braking(r, iv, e_wheel, e_tdel);
    } else {
        /* an overloaded turbine delivers only e_tdel of e_treq: that share
         * of the wheel work is traction (with its driveline loss), the
         * rest is unmet traction, and nothing is booked as creep */
        double share = 1;
        if (iv->traction && e_tdel < e_treq && e_treq > 0)
            share = e_tdel / e_treq;
        if (iv->v > 0 && rl->force > 0) {
            if (iv->gear == 'N') {
                e[E_UNMET] += e_wheel;
            } else {
                e[E_TRACTION] += e_wheel * share;
                e[E_UNMET] += e_wheel - e_wheel * share;
            }
        } else {
            e[E_BRAKE] -= e_wheel;
        }
        if (iv->traction)
            e[E_DRIVELINE] += (e_treq - e_wheel) * share;
        e[E_CREEP] += e_tdel - e_treq * share;
    }
    r->dist += iv->v * dt;
    account_engine(r, b, iv, e_pump, e_tdel);
}

/* Hand the pending steps to the caller, in order; 0, or -1 when it
 * asked to stop (err filled, naming the step's line). */
static int flush_steps(run *r, fcsim_error *err)
{
    size_t i;
    for (i = 0; i < r->npend; i++)
        if (r->on_step(r->user, &r->pend[i]) != 0) {
            r->npend = 0;
            err_set(err, FCSIM_ESTOPPED, r->source, r->pend_line[i], 0,
                    "the run was stopped by its step callback");
            return -1;
        }
    r->npend = 0;
    return 0;
}

/* Queue the interval for the caller; 0, or -1 when it asked to stop. */
static int step_report(run *r, const cycle_row *b, const interval *iv,
                       fcsim_error *err)
{
    fcsim_step *s;
    if (!r->on_step)
        return 0;
    s = &r->pend[r->npend];
    r->pend_line[r->npend++] = b->line;
    s->time_s = b->t;
    s->speed_kmh = iv->v * 3.6;
    s->accel_mps2 = iv->a;
    s->distance_m = r->dist;
    s->gear = iv->gear;
    s->mode = iv->mode;
    s->wheel_force_n = iv->rl.force;
    s->wheel_kw = iv->rl.force * iv->v / 1000;
    s->turbine_rpm = iv->n_t;
    s->turbine_torque_nm = iv->t_turb;
    s->speed_ratio = iv->nu;
    s->engine_rpm = iv->n_e;
    s->pump_torque_nm = iv->t_pump;
    s->hydraulic_kw = iv->hyd_kw;
    s->aux_kw = iv->aux_kw;
    s->engine_torque_nm = iv->t_e;
    s->engine_kw = iv->t_e * iv->w_e / 1000;
    s->fuel_g_per_h = iv->fuel_rate;
    s->fuel_g = r->fuel_g;
    s->flags = iv->flags;
    s->meas_engine_rpm = b->meas[0];
    s->meas_fuel_g_per_h = b->meas[1];
    s->meas_fuel_l_per_h = b->meas[2];
    s->meas_pump_bar = b->meas[3];
    s->meas_speed_kmh = b->meas[4];
    return r->npend == r->batch ? flush_steps(r, err) : 0;
}

/* The first half of the interval from row a to row b: what depends on
 * the two rows only.  A batch of intervals gets this half first, so that
 * their converter solves (a square root and divisions each) overlap
 * instead of waiting on one another's engine speed. */
FCSIM_HOT void interval_prepare(run *r, const cycle_row *a, const cycle_row *b,
                             interval *iv)
{
    step_motion(r, a, b, iv);
    step_roadload(r->m, a, b, iv);
    step_turbine(r, iv);
}

/* The first half of standing interval iv, after the first halves of the
 * intervals after it in its batch: the direction of motion stays theirs
 * (a standing interval's is never read: the next one starts at rest and
 * sets its own). */
static void standing_late(run *r, const cycle_row *a, const cycle_row *b,
                          interval *iv)
{
    int dir = r->dir;
    interval_prepare(r, a, b, iv);
    r->dir = dir;
}

/* The second half, in order: from the last interval's engine speed on;
 * 0 or -1. */
FCSIM_HOT int interval_finish(run *r, const cycle_row *b, interval *iv,
                           fcsim_error *err)
{
    if (step_speed_floor(r, b, iv, err) < 0)
        return -1;
    step_converter(iv);
    iv->row = b;
    iv->r = r;
    if (!step_standing_repeat(r, b, iv)) {
        double n0 = r->n_prev;
        step_engine_speed(r, iv);
        if (iv->lift_need > iv->n_e) /* the pump cannot deliver the flow */
            iv->flags |= FCSIM_FLAG_LIFT;
        step_engine(r, iv);
        standing_keep(r, b, iv, n0);
    }
    step_plugging(r, iv);
    step_account(r, b, iv);
    return step_report(r, b, iv, err);
}

/* ------------------------------------------------------------------ */
/* Drivers                                                              */
/* ------------------------------------------------------------------ */

typedef int (*next_row_fn)(void *ctx, cycle_row *row, fcsim_error *err);

/* Where a run's rows come from. */
typedef struct mem_src {
    const fcsim_cycle *c;
    size_t i;
} mem_src;

typedef struct row_source {
    next_row_fn next;
    void *ctx;
    const char *name;   /* for messages */
    int has_hyd;        /* the cycle has a hyd_kw column */
    size_t batch;       /* RUN_BATCH, or 1 for a pipe: its rows are used
                           as they arrive, not when 64 have */
} row_source;

static void summarize(const run *r, double t_end, fcsim_summary *s)
{
    const model *m = r->m;
    fcsim_energy *e = &s->energy_kj;
    memset(s, 0, sizeof *s);
    s->duration_s = t_end - r->t0;
    s->distance_km = r->dist / 1000;
    s->fuel_g = r->fuel_g;
    s->fuel_l = r->fuel_g / (m->density * 1000);
    s->fuel_l_per_h = s->fuel_l / (s->duration_s / 3600);
    s->fuel_l_per_100km =
        r->dist > 0 ? s->fuel_l / s->distance_km * 100 : NAN;
    s->mean_engine_kw = r->e[E_ENGINE] / s->duration_s / 1000;
    s->intervals = r->intervals;
    s->overload_steps = r->n_over;
    s->overspeed_steps = r->n_speed;
    s->neutral_traction_steps = r->n_neutral;
    s->lift_limited_steps = r->n_lift;
    s->relief_limited_steps = r->n_relief;
    s->infeasible_steps = r->n_bad;
    s->map_extrapolated_steps = r->n_extrap;
    s->plugging_steps = r->n_plug;
    s->first_infeasible_s = r->first_bad;
    s->peak_engine_rpm = r->peak_rpm;
    e->wheel_traction = r->e[E_TRACTION] / 1000;
    e->unmet_traction = r->e[E_UNMET] / 1000;
    e->brake = r->e[E_BRAKE] / 1000;
    e->rolling = r->e[E_ROLL] / 1000;
    e->aero = r->e[E_AERO] / 1000;
    e->grade = r->e[E_GRADE] / 1000;
    e->towing = r->e[E_TOW] / 1000;
    e->kinetic = r->e[E_KIN] / 1000;
    e->creep_brake = r->e[E_CREEP] / 1000;
    e->driveline_loss = r->e[E_DRIVELINE] / 1000;
    e->converter_loss = r->e[E_CONVERTER] / 1000;
    e->hydraulic = r->e[E_HYD] / 1000;
    e->auxiliaries = r->e[E_AUX] / 1000;
    e->engine_inertia = r->e[E_INERTIA] / 1000;
    e->engine_work = r->e[E_ENGINE] / 1000;
    e->fuel = r->fuel_g * m->lhv;
    e->engine_losses = e->fuel - e->engine_work;
    e->friction_brakes = e->brake + e->creep_brake;
    e->reversal = r->e[E_REVERSAL] / 1000;
}

static int next_mem(void *ctx, cycle_row *row, fcsim_error *err);

/* The next batch of up to max rows, after the last row of the batch
 * before (buf[0]): their number n, with *got 1 when more may follow, 0
 * at the end, -1 on an error (err filled), and in *rows where the n + 1
 * rows lie -- buf, read into buf[1..n], or a loaded cycle's own rows
 * (next_mem's: not copied). */
static size_t read_rows(const row_source *src, cycle_row *buf, size_t max,
                        const cycle_row **rows, int *got, fcsim_error *err)
{
    size_t n = 0;
    if (src->next == next_mem) {
        mem_src *s = src->ctx; /* s->i >= 1: row 0 came by next_mem */
        n = s->c->n - s->i < max ? s->c->n - s->i : max;
        *rows = &s->c->rows[s->i - 1];
        s->i += n;
        *got = n == max;
        return n;
    }
    *rows = buf;
    while (n < max && (*got = src->next(src->ctx, &buf[1 + n], err)) > 0)
        n++;
    return n;
}

static fcsim_status run_rows(const model *m, const row_source *src,
                             fcsim_step_fn on_step, void *user,
                             fcsim_summary *summary, fcsim_error *err)
{
    run r;
    cycle_row row[RUN_BATCH + 1]; /* the last row of the previous batch,
                                     then this batch's */
    interval iv[RUN_BATCH];
    size_t n = 0, i;
    int got;
    memset(&r, 0, sizeof r);
    r.m = m;
    r.source = src->name;
    r.has_hyd = src->has_hyd;
    r.on_step = on_step;
    r.user = user;
    r.batch = src->batch;
    r.first_bad = NAN;
    r.n_prev = m->idle_rpm;
    got = src->next(src->ctx, &row[0], err);
    if (got > 0)
        r.t0 = row[0].t;
    /* rows are read a batch at a time, then simulated back to back; an
     * error while reading comes after the intervals before it, as it
     * would one row at a time */
    while (got > 0) {
        const cycle_row *rw;
        n = read_rows(src, row, r.batch, &rw, &got, err);
        for (i = 0; i < n; i++)
            if (!on_step && rw[i].v + rw[i + 1].v == 0) /* standing */
                standing_first(&iv[i]);
            else
                interval_prepare(&r, &rw[i], &rw[i + 1], &iv[i]);
        step_drive_points(&r, iv, n);
        for (i = 0; i < n; i++) {
            if (!iv[i].prepared) {
                if (step_standing_quick(&r, &rw[i], &rw[i + 1]))
                    continue;
                standing_late(&r, &rw[i], &rw[i + 1], &iv[i]);
            }
            if (interval_finish(&r, &rw[i + 1], &iv[i], err) < 0) {
                got = -1;
                break;
            }
        }
        if (got < 0 && i < n) /* the interval's error, not the reader's */
            break;
        row[0] = rw[n];
    }
    /* the steps before the end, or before an error, reach the caller
     * first, as they would one at a time */
    if (r.npend > 0 && flush_steps(&r, err) < 0)
        got = -1;
    if (got == 0 && r.intervals == 0)
        err_set(err, FCSIM_EINPUT, src->name, 0, 0,
                "the cycle has fewer than two data rows; it needs at least "
                "one interval");
    if (got == 0 && r.intervals > 0)
        summarize(&r, row[0].t, summary);
    return got == 0 && r.intervals > 0 ? FCSIM_OK : err->status;
}

static int next_mem(void *ctx, cycle_row *row, fcsim_error *err)
{
    mem_src *s = ctx;
    (void)err;
    if (s->i >= s->c->n)
        return 0;
    *row = s->c->rows[s->i++];
    return 1;
}

static int next_file(void *ctx, cycle_row *row, fcsim_error *err)
{
    return cycle_reader_next(ctx, row, err);
}

/* Below this size a reader thread does not pay on a machine like the
 * benchmark's, whose scheduler keeps a new thread on its parent's CPU for
 * the first milliseconds: measured (docs/performance.md), a 1.2 MB cycle
 * ran slower with it, a 12 MB one 10 % faster, a 123 MB one 37 %. */
#ifndef PIPE_MIN_BYTES
#define PIPE_MIN_BYTES (8L << 20)
#endif

/* Non-zero when the file is worth reading on a second thread: a large
 * regular file.  Not a pipe: rows move between the threads in blocks, so
 * a slow writer would hold back rows already written, and a reader
 * blocked in read() would hold up the end of a run that stopped early. */
static int worth_a_thread(const cycle_reader *rd)
{
    return cycle_reader_size(rd) >= PIPE_MIN_BYTES;
}

fcsim_status fcsim_run(const fcsim_vehicle *v, const fcsim_cycle *c,
                       fcsim_step_fn on_step, void *user,
                       fcsim_summary *summary, fcsim_error *err)
{
    fcsim_error local;
    mem_src mem;
    row_source src;
    model m;
    fcsim_status st;
    if (!err)
        err = &local;
    if (!v || !c || !summary)
        return err_set(err, FCSIM_EARG, NULL, 0, 0, "fcsim_run: NULL argument");
    st = model_prepare(v, &m, err);
    if (st != FCSIM_OK)
        return st;
    mem.c = c;
    mem.i = 0;
    src.next = next_mem;
    src.ctx = &mem;
    src.name = c->name;
    src.has_hyd = c->has_hyd;
    src.batch = RUN_BATCH;
    st = run_rows(&m, &src, on_step, user, summary, err);
    model_free(&m);
    return st;
}

fcsim_status fcsim_run_file(const fcsim_vehicle *v, const char *path,
                            fcsim_step_fn on_step, void *user,
                            fcsim_summary *summary, fcsim_error *err)
{
    fcsim_error local;
    cycle_reader rd;
    model m;
    fcsim_status st;
    if (!err)
        err = &local;
    if (!v || !path || !summary)
        return err_set(err, FCSIM_EARG, NULL, 0, 0,
                       "fcsim_run_file: NULL argument");
    st = model_prepare(v, &m, err); /* the vehicle first, then the file */
    if (st != FCSIM_OK)
        return st;
    st = cycle_reader_open(&rd, path, err);
    if (st == FCSIM_OK) {
        rowpipe *pipe = worth_a_thread(&rd) ? rowpipe_start(&rd) : NULL;
        row_source src;
        src.next = pipe ? rowpipe_next : next_file;
        src.ctx = pipe ? (void *)pipe : (void *)&rd;
        src.name = path;
        src.has_hyd = rd.col[CC_HYD] >= 0;
        src.batch = cycle_reader_size(&rd) >= 0 ? RUN_BATCH : 1; /* 1: a pipe */
        st = run_rows(&m, &src, on_step, user, summary, err);
        rowpipe_stop(pipe);
        cycle_reader_close(&rd);
    }
    model_free(&m);
    return st;
}
