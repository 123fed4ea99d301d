/* test_run.c -- whole runs: hand-worked operating points, infeasibility,
 * the energy audit on every fixture, streaming = in-memory. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "core/simtest.h"
#include "fcsim.h"

#define PI 3.14159265358979323846
#define FIX "tests/fixtures/"
#define REF "data/tmsn-alf-3500/"
#define REF_CYCLE "tests/fixtures/vdi2198-1.7m.csv"

typedef struct capture {
    fcsim_step last;
    unsigned long n;
    unsigned flags_or;
    int finite;
    int stop_after;
} capture;

static int grab(void *user, const fcsim_step *s)
{
    capture *c = user;
    const double *d[] = {&s->speed_kmh, &s->accel_mps2, &s->wheel_force_n,
                         &s->turbine_rpm, &s->turbine_torque_nm,
                         &s->speed_ratio, &s->engine_rpm, &s->pump_torque_nm,
                         &s->hydraulic_kw, &s->aux_kw, &s->engine_torque_nm,
                         &s->fuel_g_per_h, &s->fuel_g, &s->distance_m};
    size_t i;
    c->last = *s;
    c->n++;
    c->flags_or |= s->flags;
    for (i = 0; i < sizeof d / sizeof d[0]; i++)
        if (!isfinite(*d[i]))
            c->finite = 0;
    return c->stop_after && c->n >= (unsigned long)c->stop_after;
}

/* Run `cycle_text` on the ini with overrides; 0 on success. */
static int run_text(const char *ini, const char *const *sets,
                    const char *cycle_text, capture *cap, fcsim_summary *s,
                    fcsim_error *err)
{
    fcsim_vehicle *v = NULL;
    fcsim_cycle *c = NULL;
    int rc = -1;
    memset(cap, 0, sizeof *cap);
    cap->finite = 1;
    if (fcsim_vehicle_load(ini, &v, err) != FCSIM_OK)
        return -1;
    for (; sets && *sets; sets++)
        if (fcsim_vehicle_set(v, *sets, NULL, err) != FCSIM_OK)
            goto done;
    if (fcsim_cycle_load_buffer(cycle_text, strlen(cycle_text), "c.csv", &c,
                                err) != FCSIM_OK)
        goto done;
    rc = fcsim_run(v, c, grab, cap, s, err) == FCSIM_OK ? 0 : -1;
done:
    fcsim_cycle_free(c);
    fcsim_vehicle_free(v);
    return rc;
}

/* engine_work = traction + creep + driveline + converter + hydraulic +
 * auxiliaries + inertia, and traction + unmet - brake = rolling + aero +
 * grade + towing + kinetic, each to 1e-9 of the sum of |terms|. */
static void check_audit(const fcsim_summary *s)
{
    const fcsim_energy *e = &s->energy_kj;
    double eng[] = {e->wheel_traction, e->creep_brake,  e->driveline_loss,
                    e->converter_loss, e->hydraulic,    e->auxiliaries,
                    e->engine_inertia};
    double whl[] = {e->rolling, e->aero, e->grade, e->towing, e->kinetic};
    double sum = 0, scale = fabs(e->engine_work);
    size_t i;
    for (i = 0; i < 7; i++) {
        sum += eng[i];
        scale += fabs(eng[i]);
    }
    CHECK(fabs(e->engine_work - sum) <= 1e-9 * scale);
    sum = 0;
    scale = fabs(e->wheel_traction) + fabs(e->unmet_traction) + fabs(e->brake);
    for (i = 0; i < 5; i++) {
        sum += whl[i];
        scale += fabs(whl[i]);
    }
    CHECK(fabs(e->wheel_traction + e->unmet_traction - e->brake - sum) <=
          1e-9 * scale);
}

/* simple.ini at constant 18.8496 km/h: n_t = 1000 rpm; towing 2400 N ->
 * T_w = 1200 Nm, T_t = 120 Nm, so g(nu) = 120: nu = 0.5, mu = 1.5,
 * n_p = 2000 rpm, T_p = 80 Nm; fuel = 200 + 0.2*2000 + 20*80 = 2200 g/h. */
TEST(run_constant_speed_by_hand)
{
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    fcsim_cycle *c = NULL;
    fcsim_vehicle *v = NULL;
    CHECK(fcsim_vehicle_load(FIX "simple.ini", &v, &err) == FCSIM_OK);
    CHECK(fcsim_cycle_load(FIX "const1000.csv", &c, &err) == FCSIM_OK);
    memset(&cap, 0, sizeof cap);
    CHECK(fcsim_run(v, c, grab, &cap, &s, &err) == FCSIM_OK);
    CHECK(cap.n == 10 && s.intervals == 10);
    CHECK(cap.last.mode == FCSIM_MODE_DRIVE && cap.last.gear == 'F');
    CHECK_REL(cap.last.wheel_force_n, 2400, 1e-14);
    CHECK_REL(cap.last.turbine_rpm, 1000, 1e-14);
    CHECK_REL(cap.last.turbine_torque_nm, 120, 1e-14);
    CHECK_REL(cap.last.speed_ratio, 0.5, 1e-12);
    CHECK_REL(cap.last.engine_rpm, 2000, 1e-12);
    CHECK_REL(cap.last.pump_torque_nm, 80, 1e-12);
    CHECK_REL(cap.last.engine_torque_nm, 80, 1e-12);
    CHECK_REL(cap.last.fuel_g_per_h, 2200, 1e-12);
    CHECK_REL(s.fuel_g, 2200.0 * 10 / 3600, 1e-12);
    CHECK_REL(s.fuel_l, 2200.0 * 10 / 3600 / 836, 1e-12);
    CHECK_REL(s.distance_km, 10 * 1000 * 2 * PI / 60 * 0.5 / 10 / 1000, 1e-12);
    /* engine 80 Nm * 2000 rpm for 10 s; wheels 2400 N * 5.236 m/s * 10 s */
    CHECK_REL(s.energy_kj.engine_work, 80 * 2000 * 2 * PI / 60 * 10 / 1000,
              1e-12);
    CHECK_REL(s.energy_kj.wheel_traction, 2400 * 5.2359877559829887 * 10 / 1e3,
              1e-12);
    CHECK_REL(s.energy_kj.converter_loss, 0.25 * s.energy_kj.engine_work,
              1e-12); /* efficiency mu*nu = 0.75 */
    CHECK_REL(s.energy_kj.fuel, s.fuel_g * 120, 1e-15); /* simple.ini LHV */
    CHECK_REL(s.mean_engine_kw, 80 * 2000 * 2 * PI / 60 / 1000, 1e-12);
    check_audit(&s);
    fcsim_cycle_free(c);
    fcsim_vehicle_free(v);
}

/* 0.8 driveline efficiency: T_t = 1200/(10*0.8) = 150 Nm; driveline loss
 * = 20 % of the turbine energy. */
TEST(run_driveline_loss_by_hand)
{
    static const char *const sets[] = {"driveline.gearbox_efficiency=0.8",
                                       NULL};
    static const char cyc[] = "time_s,speed_kmh\n0,18.849555921538759\n"
                              "2,18.849555921538759\n";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    CHECK(run_text(FIX "simple.ini", sets, cyc, &cap, &s, &err) == 0);
    CHECK_REL(cap.last.turbine_torque_nm, 150, 1e-13);
    CHECK_REL(s.energy_kj.driveline_loss,
              0.2 * 150 * 1000 * 2 * PI / 60 * 2 / 1000, 1e-12);
    check_audit(&s);
}

/* Creep: n_t = 200 rpm (3.7699 km/h), towing 100 N -> T_t = 5 Nm, whose
 * own solution needs only ~410 rpm; the engine stays at idle 800:
 * nu' = 0.25, mp = 30, mu = 1.75: T_p = 19.2 Nm, T_t' = 33.6 Nm;
 * surplus (33.6 - 5) Nm at 20.944 rad/s goes to the brakes. */
TEST(run_creep_by_hand)
{
    static const char *const sets[] = {"vehicle.towing_force_n=100", NULL};
    static const char cyc[] = "time_s,speed_kmh\n0,3.7699111843077517\n"
                              "1,3.7699111843077517\n";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    double wt = 200 * 2 * PI / 60, we = 800 * 2 * PI / 60;
    CHECK(run_text(FIX "simple.ini", sets, cyc, &cap, &s, &err) == 0);
    CHECK(cap.last.mode == FCSIM_MODE_CREEP);
    CHECK_REL(cap.last.engine_rpm, 800, 1e-15);
    CHECK_REL(cap.last.speed_ratio, 0.25, 1e-13);
    CHECK_REL(cap.last.pump_torque_nm, 19.2, 1e-13);
    CHECK_REL(cap.last.turbine_torque_nm, 33.6, 1e-13);
    CHECK_REL(s.energy_kj.creep_brake, (33.6 - 5) * wt / 1000, 1e-12);
    CHECK_REL(s.energy_kj.converter_loss, (19.2 * we - 33.6 * wt) / 1000,
              1e-12);
    /* 800 rpm is below the map's 1000 rpm row: clamped there */
    CHECK_REL(cap.last.fuel_g_per_h, 200 + 0.2 * 1000 + 20 * 19.2, 1e-13);
    check_audit(&s);
}

/* Standstill in gear: stalled converter at idle, T_p = 40*0.64 = 25.6 Nm,
 * all of it converter loss.  In N: no converter load at all. */
TEST(run_stall_and_neutral_standstill)
{
    static const char fwd[] = "time_s,speed_kmh,gear\n0,0,F\n1,0,F\n";
    static const char neu[] = "time_s,speed_kmh,gear\n0,0,N\n1,0,N\n";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    CHECK(run_text(FIX "simple.ini", NULL, fwd, &cap, &s, &err) == 0);
    CHECK(cap.last.mode == FCSIM_MODE_STALL);
    CHECK_REL(cap.last.pump_torque_nm, 25.6, 1e-13);
    CHECK_REL(s.energy_kj.converter_loss, 25.6 * 800 * 2 * PI / 60 / 1000,
              1e-12);
    CHECK(s.distance_km == 0 && isnan(s.fuel_l_per_100km));
    check_audit(&s);
    CHECK(run_text(FIX "simple.ini", NULL, neu, &cap, &s, &err) == 0);
    CHECK(cap.last.mode == FCSIM_MODE_STOP && cap.last.pump_torque_nm == 0);
    CHECK_REL(cap.last.fuel_g_per_h, 400, 1e-13); /* 0 Nm, clamped 1000 rpm */
}

/* converter.capacity_factor 2 scales mp1000 in every mode: stall at idle
 * T_p = 2*40*0.64 = 51.2 Nm with turbine 2*51.2; creep (n_t 200 rpm,
 * towing 100 N: T_t = 5 Nm) nu' = 0.25, T_p = 2*30*0.64 = 38.4 Nm, turbine
 * 1.75*38.4 >= 5 Nm, and the surplus goes to the brakes. */
TEST(run_capacity_factor_in_held_modes)
{
    static const char *const f2[] = {"converter.capacity_factor=2",
                                     "vehicle.towing_force_n=100", NULL};
    static const char stall[] = "time_s,speed_kmh,gear\n0,0,F\n1,0,F\n";
    static const char creep[] = "time_s,speed_kmh\n0,3.7699111843077517\n"
                                "1,3.7699111843077517\n";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    CHECK(run_text(FIX "simple.ini", f2, stall, &cap, &s, &err) == 0);
    CHECK(cap.last.mode == FCSIM_MODE_STALL);
    CHECK_REL(cap.last.pump_torque_nm, 51.2, 1e-13);
    CHECK_REL(cap.last.turbine_torque_nm, 2 * 51.2, 1e-13);
    CHECK(run_text(FIX "simple.ini", f2, creep, &cap, &s, &err) == 0);
    CHECK(cap.last.mode == FCSIM_MODE_CREEP);
    CHECK_REL(cap.last.pump_torque_nm, 38.4, 1e-13);
    CHECK_REL(cap.last.turbine_torque_nm, 1.75 * 38.4, 1e-13);
    CHECK_REL(s.energy_kj.creep_brake,
              (1.75 * 38.4 - 5) * 200 * 2 * PI / 60 / 1000, 1e-12);
    check_audit(&s);
}

/* Lift 0.25 m/s of 1000 kg (g = 10) on 50 cm^2 with a 50 cc pump:
 * p = 20 bar, Q = 75 L/min -> 1500 rpm, P = 2.5 kW = m g v, T = 15.915 Nm,
 * fuel = 200 + 300 + 20*15.9155 g/h. */
TEST(run_lift_by_hand)
{
    static const char *const sets[] = {
        "hydraulics.pump_displacement_cc=50", "hydraulics.lifted_mass_kg=1000",
        "hydraulics.lift_area_cm2=50", NULL};
    static const char cyc[] = "time_s,speed_kmh,lift_mps\n0,0,0\n2,0,0.25\n";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    double t = 2500 / (1500 * 2 * PI / 60);
    CHECK(run_text(FIX "simple.ini", sets, cyc, &cap, &s, &err) == 0);
    CHECK_REL(cap.last.engine_rpm, 1500, 1e-13);
    CHECK_REL(cap.last.hydraulic_kw, 2.5, 1e-13);
    CHECK_REL(cap.last.engine_torque_nm, t, 1e-13);
    CHECK_REL(cap.last.fuel_g_per_h, 200 + 0.2 * 1500 + 20 * t, 1e-13);
    CHECK_REL(s.energy_kj.hydraulic, 5, 1e-13);
    check_audit(&s);
}

TEST(run_lift_needs_area)
{
    static const char cyc[] = "time_s,speed_kmh,lift_mps\n0,0,0\n2,0,0.25\n";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    CHECK(run_text(FIX "simple.ini", NULL, cyc, &cap, &s, &err) < 0);
    CHECK_HAS(err.text, "c.csv:3:5: lift_mps > 0 needs [hydraulics] "
                        "lift_area_cm2");
}

TEST(run_infeasible_intervals_are_counted)
{
    static const char *const heavy[] = {"vehicle.towing_force_n=20000", NULL};
    static const char *const fast[] = {"engine.max_rpm=2500",
                                       "vehicle.towing_force_n=6000", NULL};
    static const char cyc[] = "time_s,speed_kmh,gear\n0,18.849555921538759,F\n"
                              "1,18.849555921538759,F\n"
                              "2,18.849555921538759,N\n";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    CHECK(run_text(FIX "simple.ini", heavy, cyc, &cap, &s, &err) == 0);
    CHECK(s.overload_steps == 1 && s.neutral_traction_steps == 1);
    CHECK(s.infeasible_steps == 2 && s.first_infeasible_s == 1);
    CHECK((cap.last.flags & FCSIM_FLAGS_INFEASIBLE) == FCSIM_FLAG_NEUTRAL);
    CHECK(s.energy_kj.unmet_traction > 0);
    check_audit(&s);
    CHECK(run_text(FIX "simple.ini", fast, cyc, &cap, &s, &err) == 0);
    CHECK(s.overspeed_steps == 1);
}

TEST(run_braking_and_overrun)
{
    static const char *const sets[] = {"vehicle.towing_force_n=0", NULL};
    static const char cyc[] = "time_s,speed_kmh,gear\n0,18.849555921538759,F\n"
                              "5,0,F\n";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    CHECK(run_text(FIX "simple.ini", sets, cyc, &cap, &s, &err) == 0);
    /* 9.42 -> 0 km/h mean over the interval: n_t = 500 rpm against the
     * pump held at idle 800: nu' = 0.625, mp = 15, mu = 1.375 */
    CHECK(cap.last.mode == FCSIM_MODE_BRAKE);
    CHECK_REL(cap.last.speed_ratio, 0.625, 1e-12);
    CHECK_REL(cap.last.pump_torque_nm, 15 * 0.64, 1e-12);
    /* kinetic energy 0.5*1000*5.236^2 = 13.708 kJ all to the brakes */
    CHECK_REL(s.energy_kj.brake, 0.5 * 1000 * 5.2359877559829887 *
                                     5.2359877559829887 / 1000, 1e-12);
    CHECK_REL(s.energy_kj.creep_brake,
              1.375 * 9.6 * 500 * 2 * PI / 60 * 5 / 1000, 1e-12);
    check_audit(&s);
}

/* Direction reversal (docs/model.md 4b): forward at 18.85 km/h, then R
 * selected while braking from 18.85 to 3.77 km/h in 1 s.  The truck keeps
 * rolling forward; mean 3.1416 m/s: |n_t| = 600 rpm, the engine at idle
 * 800 (J = 0): nu = -600/800 = -0.75.  Stall row extended: mu = 2,
 * mp = 40: T_p = 40 * 0.64 = 25.6 Nm, T_t = 51.2 Nm against the wheels.
 * E_p = 25.6 * 83.776 = 2144.66 J, E_t = 51.2 * 62.832 = 3216.99 J; the
 * reversal heat E_p + E_t = 5361.65 J.  The wheels need
 * -(2400 * 3.1416 + 500 (1.0472^2 - 5.2360^2)) = 5619.65 J of braking;
 * the converter takes E_t / eff of it, the service brake the rest. */
TEST(run_reversal_by_hand)
{
    static const char cyc[] = "time_s,speed_kmh,gear\n0,18.849555921538759,F\n"
                              "1,18.849555921538759,F\n"
                              "2,3.7699111843077517,R\n";
    static const char *const lossy[] = {"driveline.gearbox_efficiency=0.8",
                                        NULL};
    static const char *const table[] = {
        "converter.table=" FIX "conv_reversal.csv", NULL};
    capture cap;
    fcsim_summary s, s1;
    fcsim_error err;
    double wt = 600 * 2 * PI / 60, we = 800 * 2 * PI / 60;
    double v = 0.5 * (5.2359877559829887 + 1.0471975511965976);
    double need = -(2400 * v + 500 * (1.0471975511965976 * 1.0471975511965976 -
                                      5.2359877559829887 * 5.2359877559829887));
    double e_p = 25.6 * we, e_t = 51.2 * wt;
    CHECK_REL(need, 5619.65, 1e-6);
    CHECK(run_text(FIX "simple.ini", NULL, cyc, &cap, &s, &err) == 0);
    CHECK(cap.last.mode == FCSIM_MODE_REVERSE && cap.last.gear == 'R');
    CHECK_REL(cap.last.turbine_rpm, 600, 1e-13);
    CHECK_REL(cap.last.engine_rpm, 800, 1e-15);
    CHECK_REL(cap.last.speed_ratio, -0.75, 1e-13);
    CHECK_REL(cap.last.pump_torque_nm, 25.6, 1e-13);
    CHECK_REL(cap.last.turbine_torque_nm, -51.2, 1e-13);
    CHECK_REL(cap.last.engine_torque_nm, 25.6, 1e-13);
    CHECK(cap.flags_or == FCSIM_FLAG_MAP_EXTRAPOLATED); /* 800 < 1000 rpm */
    CHECK_REL(s.energy_kj.reversal, (e_p + e_t) / 1000, 1e-12);
    CHECK_REL(s.energy_kj.reversal, 5.36165, 1e-5);
    /* interval 1 is drive with nothing to brake: all braking is the
     * reversal's, E_t from the converter, the rest friction */
    CHECK_REL(s.energy_kj.brake, need / 1000, 1e-12);
    CHECK_REL(s.energy_kj.friction_brakes, (need - e_t) / 1000, 1e-12);
    CHECK(s.energy_kj.unmet_traction == 0 && s.plugging_steps == 0);
    check_audit(&s);
    /* through a driveline of 0.8 the wheels give E_t / 0.8 */
    CHECK(run_text(FIX "simple.ini", lossy, cyc, &cap, &s1, &err) == 0);
    CHECK_REL(s1.energy_kj.reversal, s.energy_kj.reversal, 1e-12);
    CHECK_REL(s1.energy_kj.friction_brakes, (need - e_t / 0.8) / 1000, 1e-12);
    check_audit(&s1);
    /* a row at nu = -1 (mu 3, mp 60): at -0.75 mu = 2.75, mp = 55 */
    CHECK(run_text(FIX "simple.ini", table, cyc, &cap, &s1, &err) == 0);
    CHECK_REL(cap.last.pump_torque_nm, 55 * 0.64, 1e-13);
    CHECK_REL(cap.last.turbine_torque_nm, -2.75 * 55 * 0.64, 1e-13);
    CHECK_REL(s1.energy_kj.reversal,
              (55 * 0.64 * we + 2.75 * 55 * 0.64 * wt) / 1000, 1e-12);
    check_audit(&s1);
}

/* R selected at a steady 18.85 km/h forward: the old model drove the truck
 * on in R (mode drive, reverse-gear traction).  Now the truck keeps its
 * direction and the converter brakes it (|n_t| = 1000 rpm, nu = -1.25,
 * T_t = 51.2 Nm): 5361.65 J taken from the wheels where the cycle wants
 * 2400 N * 5.236 m/s = 12566.4 J of traction; the sum is unmet, and the
 * interval is flagged. Standing still between F and R is no reversal. */
TEST(run_reversal_while_rolling_is_not_traction)
{
    static const char cyc[] = "time_s,speed_kmh,gear\n0,18.849555921538759,F\n"
                              "1,18.849555921538759,F\n"
                              "2,18.849555921538759,R\n";
    static const char via_stop[] = "time_s,speed_kmh,gear\n0,18.849555921538759,F\n"
                                   "1,0,F\n2,18.849555921538759,R\n";
    capture cap;
    fcsim_summary s, s1;
    fcsim_error err;
    double wt = 1000 * 2 * PI / 60, e_w = 2400 * 5.2359877559829887;
    CHECK(run_text(FIX "simple.ini", NULL, cyc, &cap, &s, &err) == 0);
    CHECK(cap.last.mode == FCSIM_MODE_REVERSE);
    CHECK(cap.last.mode != FCSIM_MODE_DRIVE);
    CHECK_REL(cap.last.speed_ratio, -1.25, 1e-13);
    CHECK_REL(cap.last.turbine_torque_nm, -51.2, 1e-13);
    CHECK(cap.last.flags & FCSIM_FLAG_PLUGGING);
    CHECK(s.plugging_steps == 1 && s.infeasible_steps == 1 &&
          s.first_infeasible_s == 2);
    /* only interval 1 is traction */
    CHECK_REL(s.energy_kj.wheel_traction, e_w / 1000, 1e-12);
    CHECK_REL(s.energy_kj.unmet_traction, (e_w + 51.2 * wt) / 1000, 1e-12);
    CHECK_REL(s.energy_kj.friction_brakes, 0, 1e-12);
    check_audit(&s);
    CHECK(run_text(FIX "simple.ini", NULL, via_stop, &cap, &s1, &err) == 0);
    CHECK(cap.last.mode == FCSIM_MODE_DRIVE && s1.energy_kj.reversal == 0);
    CHECK(s1.infeasible_steps == 0);
}

typedef struct membuf {
    char *p;
    size_t n, cap;
} membuf;

static int to_membuf(void *user, const char *text, size_t len)
{
    membuf *b = user;
    if (b->n + len > b->cap) {
        size_t cap = 2 * (b->n + len);
        char *q = realloc(b->p, cap);
        if (!q)
            return 1;
        b->p = q;
        b->cap = cap;
    }
    memcpy(b->p + b->n, text, len);
    b->n += len;
    return 0;
}

/* The reference truck on a generated hour with rolling reversals (the
 * whole reverse-out braking in F): the converter brakes the truck, never
 * harder than the cycle asks (docs/model.md 4b: at idle 3951 N against
 * about 8450 N), the audit closes, and the fuel is above the stop-first
 * cycle's. */
TEST(run_rolling_reversal_reference_audit)
{
    fcsim_vdi2198 *g = NULL;
    fcsim_vehicle *v = NULL;
    fcsim_cycle *c = NULL;
    fcsim_summary s, s0;
    fcsim_error err;
    membuf b = {NULL, 0, 0};
    CHECK(fcsim_vehicle_load(REF "vehicle.ini", &v, &err) == FCSIM_OK);
    /* the generator's defaults: the committed reference cycle */
    CHECK(fcsim_cycle_load("cycles/vdi2198.csv", &c, &err) == FCSIM_OK);
    CHECK(fcsim_run(v, c, NULL, NULL, &s0, &err) == FCSIM_OK);
    CHECK(s0.energy_kj.reversal == 0);
    fcsim_cycle_free(c);
    c = NULL;
    CHECK(fcsim_vdi2198_new(&g) == FCSIM_OK);
    CHECK(fcsim_vdi2198_set(g, "rolling-reversal", "1", &err) == FCSIM_OK);
    CHECK(fcsim_vdi2198_write(g, to_membuf, &b, &err) == FCSIM_OK);
    CHECK(fcsim_cycle_load_buffer(b.p, b.n, "rolling.csv", &c, &err) ==
          FCSIM_OK);
    CHECK(c && fcsim_run(v, c, NULL, NULL, &s, &err) == FCSIM_OK);
    CHECK(s.energy_kj.reversal > 0 && s.plugging_steps == 0);
    CHECK(s.infeasible_steps == 0);
    CHECK_REL(s.distance_km, s0.distance_km, 1e-9);
    CHECK(s.fuel_g > s0.fuel_g);
    CHECK(s.energy_kj.friction_brakes < s0.energy_kj.friction_brakes);
    check_audit(&s);
    free(b.p);
    fcsim_cycle_free(c);
    fcsim_vdi2198_free(g);
    fcsim_vehicle_free(v);
}

TEST(run_callback_can_stop)
{
    fcsim_vehicle *v = NULL;
    fcsim_cycle *c = NULL;
    fcsim_summary s;
    fcsim_error err;
    capture cap;
    memset(&cap, 0, sizeof cap);
    cap.stop_after = 3;
    CHECK(fcsim_vehicle_load(FIX "simple.ini", &v, &err) == FCSIM_OK);
    CHECK(fcsim_cycle_load(FIX "const1000.csv", &c, &err) == FCSIM_OK);
    CHECK(fcsim_run(v, c, grab, &cap, &s, &err) == FCSIM_ESTOPPED);
    CHECK(cap.n == 3);
    fcsim_cycle_free(c);
    fcsim_vehicle_free(v);
}

/* Every (cycle, vehicle) pair the tests use: the audit closes, nothing is
 * NaN or infinite, and streaming gives the same bits as a loaded cycle. */
TEST(run_audit_closes_on_every_fixture)
{
    static const char *const pairs[][2] = {
        {FIX "const1000.csv", FIX "simple.ini"},
        {"tests/fixtures/vdi2198-1.7m.csv", "data/tmsn-alf-3500/vehicle.ini"},
        {"tests/fixtures/vdi2198-1.7m.csv", FIX "simple.ini"},
        {FIX "mixed.csv", "data/tmsn-alf-3500/vehicle.ini"},
        {FIX "mixed.csv", FIX "simple.ini"},
        {FIX "hyd.csv", "data/tmsn-alf-3500/vehicle.ini"},
        {"tests/fixtures/vdi2198-1.7m.csv", "data/tmsn-alf-3500/article-scope.ini"},
    };
    size_t i;
    for (i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        fcsim_vehicle *v = NULL;
        fcsim_cycle *c = NULL;
        fcsim_summary a, b;
        fcsim_error err;
        capture cap;
        memset(&cap, 0, sizeof cap);
        cap.finite = 1;
        CHECK(fcsim_vehicle_load(pairs[i][1], &v, &err) == FCSIM_OK);
        if (!v) {
            fprintf(stderr, "%s\n", err.text);
            continue;
        }
        CHECK(fcsim_vehicle_set(v, "hydraulics.lift_area_cm2=24.63", NULL,
                                &err) == FCSIM_OK);
        CHECK(fcsim_vehicle_set(v, "hydraulics.pump_displacement_cc=31.5",
                                NULL, &err) == FCSIM_OK);
        CHECK(fcsim_cycle_load(pairs[i][0], &c, &err) == FCSIM_OK);
        CHECK(fcsim_run(v, c, grab, &cap, &a, &err) == FCSIM_OK);
        CHECK(fcsim_run_file(v, pairs[i][0], NULL, NULL, &b, &err) ==
              FCSIM_OK);
        CHECK(memcmp(&a, &b, sizeof a) == 0);
        CHECK(cap.finite);
        check_audit(&a);
        fcsim_cycle_free(c);
        fcsim_vehicle_free(v);
    }
}

/* Floor run-up limited to 400 rpm/s in 0.5 s steps, from idle 800 to a
 * lift speed of 1500 rpm: 1000, 1200, 1400, 1500; the lift flow needs
 * 1500 rpm, so the three limited intervals are lift-limited.  J = 0.1:
 * the inertia torque is 0.1 * (200 rpm * 2 pi/60)/0.5 s = 4.1888 Nm.
 * Falling at 1000 rpm/s: 1500 -> 1000 -> 800. */
/* Engine speed by the torque balance (docs/model.md 7).  The fixture's
 * full load is a flat 300 Nm; J = 10 kg m^2; lifting needs 1500 rpm and
 * loads the engine with the pump's 20 bar * 50 cm^3 / (2 pi) = 15.9 Nm;
 * nothing else loads it at standstill in N.  Run-up at full load:
 * J (w^2 - w0^2) / (2 w dt) = T_max - T_hyd, so
 * w = a + sqrt(a^2 + w0^2), a = dt (T_max - T_hyd) / J.  Run-down with
 * the fuel cut and a constant motoring torque T_m = -a0 V / (4 pi):
 * w = b + sqrt(b^2 + w0^2), b = dt T_m / J. */
TEST(run_engine_runup_and_rundown_by_hand)
{
    static const char *const sets[] = {
        "hydraulics.pump_displacement_cc=50", "hydraulics.lifted_mass_kg=1000",
        "hydraulics.lift_area_cm2=50", "engine.inertia_kgm2=10",
        "engine.motoring_fmep_kpa_per_krpm=0",
        "engine.motoring_fmep_kpa_per_krpm2=0", NULL};
    static const char cyc[] = "time_s,speed_kmh,gear,lift_mps\n0,0,N,0\n"
                              "0.5,0,N,0.25\n1,0,N,0.25\n1.5,0,N,0\n";
    double t_hyd = 20 * 50 / (2 * PI * 10), t_m = -90e3 * 1e-3 / (4 * PI);
    double w0 = 800 * 2 * PI / 60, a = 0.5 * (300 - t_hyd) / 10, w1, w2, b,
           w3;
    fcsim_vehicle *v = NULL;
    fcsim_cycle *c = NULL;
    fcsim_summary s;
    fcsim_error err;
    capture cap;
    size_t i;
    w1 = a + sqrt(a * a + w0 * w0);
    w2 = a + sqrt(a * a + w1 * w1);
    b = 0.5 * t_m / 10;
    w3 = b + sqrt(b * b + w2 * w2);
    memset(&cap, 0, sizeof cap);
    CHECK(fcsim_vehicle_load(FIX "simple.ini", &v, &err) == FCSIM_OK);
    for (i = 0; sets[i]; i++)
        CHECK(fcsim_vehicle_set(v, sets[i], NULL, &err) == FCSIM_OK);
    CHECK(fcsim_cycle_load_buffer(cyc, sizeof cyc - 1, "c.csv", &c, &err) ==
          FCSIM_OK);
    {
        const double want[] = {w1, w2, w3};
        for (i = 0; i < 3; i++) {
            cap.stop_after = (int)i + 1;
            cap.n = 0;
            CHECK(fcsim_run(v, c, grab, &cap, &s, &err) == FCSIM_ESTOPPED);
            CHECK_REL(cap.last.engine_rpm, want[i] * 60 / (2 * PI), 1e-9);
        }
    }
    /* the run-up intervals are lift-limited, at full load; the run-down
     * interval runs at the motoring torque with its fuel cut */
    cap.stop_after = 1;
    cap.n = 0;
    CHECK(fcsim_run(v, c, grab, &cap, &s, &err) == FCSIM_ESTOPPED);
    /* (800-1000 rpm is below the fixture map's speeds: also a notice) */
    CHECK(cap.last.flags == (FCSIM_FLAG_LIFT | FCSIM_FLAG_MAP_EXTRAPOLATED));
    CHECK_REL(cap.last.engine_torque_nm, 300, 1e-9);
    cap.stop_after = 3;
    cap.n = 0;
    CHECK(fcsim_run(v, c, grab, &cap, &s, &err) == FCSIM_ESTOPPED);
    CHECK(cap.last.flags == 0);
    CHECK_REL(cap.last.engine_torque_nm, t_m, 1e-9);
    /* at the motoring torque to the speed solve's 1e-10: fuel cut, but
     * for the ramp above it (0.005 g/h per Nm here) */
    CHECK(cap.last.fuel_g_per_h < 1e-6);
    cap.stop_after = 0;
    CHECK(fcsim_run(v, c, grab, &cap, &s, &err) == FCSIM_OK);
    CHECK(s.lift_limited_steps == 2);
    /* inertia energy = 0.5 J (w3^2 - w_idle^2): the run ends above idle */
    CHECK_REL(s.energy_kj.engine_inertia, 0.5 * 10 * (w3 * w3 - w0 * w0) / 1000,
              1e-9);
    check_audit(&s);
    fcsim_cycle_free(c);
    fcsim_vehicle_free(v);
}

/* An independent audit line: on every interval with fuel, the fuel power
 * exceeds the engine's brake power (engine losses > 0). */
typedef struct losses {
    double lhv;
    unsigned long fuelled, bad;
} losses;

static int check_losses(void *user, const fcsim_step *s)
{
    losses *l = user;
    if (s->fuel_g_per_h > 0) {
        l->fuelled++;
        l->bad += !(s->fuel_g_per_h / 3600 * l->lhv * 1e3 > /* W */
                    s->engine_kw * 1000);
    }
    return 0;
}

TEST(run_engine_losses_positive_when_fuelled)
{
    fcsim_vehicle *v = NULL;
    fcsim_summary s;
    fcsim_error err;
    losses l = {42.8, 0, 0};
    CHECK(fcsim_vehicle_load(REF "vehicle.ini", &v, &err) == FCSIM_OK);
    CHECK(fcsim_vehicle_get(v, "fuel.lhv_mj_per_kg", &l.lhv, &err) ==
          FCSIM_OK);
    CHECK(fcsim_run_file(v, REF_CYCLE, check_losses, &l, &s, &err) ==
          FCSIM_OK);
    CHECK(l.fuelled > 10000 && l.bad == 0);
    CHECK_REL(s.energy_kj.engine_losses,
              s.energy_kj.fuel - s.energy_kj.engine_work, 1e-12);
    CHECK(s.energy_kj.engine_losses > 0);
    CHECK_REL(s.energy_kj.friction_brakes,
              s.energy_kj.brake + s.energy_kj.creep_brake, 1e-12);
    fcsim_vehicle_free(v);
}

/* Fuel rises with engine inertia on the reference truck when the
 * operator lifts at 2100 rpm (a little above the 2040 rpm the lift flow
 * needs): the run-ups at full load store 1/2 J w^2 that the run-downs
 * give back only in part.  The inertia energy of the closed hour
 * telescopes to zero at every J.  (With lifting at full throttle, 2400
 * rpm, fuel first rises and then FALLS with J: a slower run-up spends
 * less time throttling the open-centre flow at lift pressure at 2400 rpm
 * -- a physical effect, stated in docs/validation.md -- so that case
 * checks only the telescoping.) */
TEST(run_fuel_monotonic_in_inertia)
{
    static const char *const js[] = {"engine.inertia_kgm2=0",
                                     "engine.inertia_kgm2=0.25",
                                     "engine.inertia_kgm2=0.5",
                                     "engine.inertia_kgm2=0.75",
                                     "engine.inertia_kgm2=1"};
    static const char *const lift[] = {"hydraulics.lift_rpm=2100",
                                       "hydraulics.lift_rpm=2400"};
    fcsim_vehicle *v = NULL;
    fcsim_summary s;
    fcsim_error err;
    double last;
    size_t i, l;
    CHECK(fcsim_vehicle_load(REF "vehicle.ini", &v, &err) == FCSIM_OK);
    for (l = 0; l < 2; l++) {
        CHECK(fcsim_vehicle_set(v, lift[l], NULL, &err) == FCSIM_OK);
        last = 0;
        for (i = 0; i < 5; i++) {
            CHECK(fcsim_vehicle_set(v, js[i], NULL, &err) == FCSIM_OK);
            CHECK(fcsim_run_file(v, REF_CYCLE, NULL, NULL, &s, &err) ==
                  FCSIM_OK);
            CHECK(l == 1 || s.fuel_l_per_h > last);
            CHECK(fabs(s.energy_kj.engine_inertia) <=
                  1e-9 * s.energy_kj.engine_work);
            last = s.fuel_l_per_h;
        }
    }
    fcsim_vehicle_free(v);
}

/* Extreme but valid inputs: nothing NaN or infinite comes out, and the
 * audit still closes.  Each case is a set of overrides on the reference
 * truck and an inline cycle. */
TEST(run_extreme_inputs_stay_finite)
{
    static const char *const heavy[] = {"vehicle.mass_kg=1e7",
                                        "vehicle.rotating_mass_factor=10",
                                        "engine.inertia_kgm2=1000", NULL};
    static const char *const light[] = {"vehicle.mass_kg=1e-6",
                                        "vehicle.wheel_radius_m=10",
                                        "driveline.gear_ratio_forward=1000",
                                        "engine.idle_rpm=1",
                                        "engine.rated_rpm=1e5",
                                        "engine.max_rpm=1e5", NULL};
    static const char *const hydro[] = {"hydraulics.pump_displacement_cc=1e5",
                                        "hydraulics.lifted_mass_kg=1e6",
                                        "hydraulics.lift_area_cm2=0.01",
                                        "hydraulics.volumetric_efficiency=0.01",
                                        "hydraulics.hydromechanical_efficiency=0.01",
                                        "driveline.axle_efficiency=0.01",
                                        "auxiliaries.fan_kw_at_rated=1e4", NULL};
    static const char tiny_dt[] = "time_s,speed_kmh,gear,lift_mps\n"
                                  "0,0,N,0\n1e-6,0.001,F,0\n2e-6,1000,F,10\n"
                                  "3e-6,0,R,-10\n1,1000,R,0\n1.000001,0,N,10\n"
                                  "2,1e-300,F,0\n3,1e-300,F,0\n"
                                  "1e10,1000,F,10\n";
    static const char grades[] = "time_s,speed_kmh,grade_pct\n0,5,100\n"
                                 "1,5,-100\n2,0,100\n3,999,-100\n4,0,0\n";
    const char *const *sets[] = {heavy, light, hydro, NULL};
    const char *cycles[] = {tiny_dt, grades};
    size_t i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 2; j++) {
            capture cap;
            fcsim_summary s;
            fcsim_error err;
            const char *const none[] = {NULL};
            const double *d = &s.duration_s;
            CHECK(run_text("data/tmsn-alf-3500/vehicle.ini",
                           sets[i] ? sets[i] : none, cycles[j], &cap, &s,
                           &err) == 0);
            CHECK(cap.finite);
            for (; d <= &s.mean_engine_kw; d++)
                CHECK(isfinite(*d) || d == &s.fuel_l_per_100km);
            CHECK(isfinite(s.energy_kj.engine_work) &&
                  isfinite(s.energy_kj.fuel));
            check_audit(&s);
        }
}

/* Every numeric key alone at each end of its valid range (the nearest
 * double inside an open bound) on a cycle with lifting, lowering, reverse
 * and grades: the run either stops on a key relation (FCSIM_EINPUT) or
 * gives finite steps and summary.  (capacity_factor = 1e-300 once gave a
 * NaN engine power.) */
TEST(run_every_key_at_its_range_ends_stays_finite)
{
    static const char cyc[] = "time_s,speed_kmh,gear,lift_mps,grade_pct,steer\n"
                              "0,0,N,0,0,0\n1,0,F,0.4,0,0\n2,0,F,-0.45,0,0\n"
                              "3,6,R,0,-20,1\n4,0,R,0,0,1\n5,15,F,0,20,0.2\n"
                              "6,19,F,0,0,0\n7,0,F,0,0,0\n8,0,N,0,0,0\n";
    size_t i, runs = 0;
    int end;
    for (i = 0; i < fcsim_param_count(); i++) {
        const fcsim_param_info *p = fcsim_param(i);
        if (p->kind == FCSIM_PARAM_TABLE)
            continue;
        for (end = 0; end < 2; end++) {
            double x = end ? p->hi : p->lo;
            char set[160];
            const char *sets[] = {set, NULL};
            capture cap;
            fcsim_summary s;
            fcsim_error err;
            if (end ? p->hi_open : p->lo_open)
                x = nextafter(x, end ? -HUGE_VAL : HUGE_VAL);
            snprintf(set, sizeof set, "%s.%s=%.17g", p->section, p->key, x);
            memset(&err, 0, sizeof err);
            if (run_text("data/tmsn-alf-3500/vehicle.ini", sets, cyc, &cap,
                         &s, &err) != 0) {
                CHECK(err.status == FCSIM_EINPUT);
                continue;
            }
            runs++;
            CHECK(cap.finite);
            CHECK(isfinite(s.fuel_g) && isfinite(s.fuel_l_per_h) &&
                  isfinite(s.mean_engine_kw) &&
                  isfinite(s.energy_kj.engine_work) &&
                  isfinite(s.energy_kj.auxiliaries) &&
                  isfinite(s.energy_kj.fuel));
        }
    }
    CHECK(runs >= 60); /* most ends are runnable, not relation errors */
}

/* A 300-row cycle at 5 km/h; row `bad` (1-based data row, 0: none) has
 * lift 0.25 (simple.ini cannot lift) or, with `text`, a speed that is
 * not a number.  malloc'd. */
static char *batch_cycle(int bad, int text)
{
    char *s = malloc(300 * 24 + 64);
    size_t len = 0;
    int i;
    if (!s)
        return NULL;
    len += (size_t)sprintf(s, "time_s,speed_kmh,lift_mps\n");
    for (i = 1; i <= 300; i++)
        len += (size_t)sprintf(s + len, "%d,%s,%s\n", i,
                               i == bad && text ? "x" : "5",
                               i == bad && !text ? "0.25" : "0");
    return s;
}

/* Steps go to the callback in batches; the observable order is still one
 * at a time: every step before an error or a stop arrives, none after. */
TEST(run_steps_before_an_error_or_a_stop_all_arrive)
{
    char *lift = batch_cycle(200, 0), *bad = batch_cycle(200, 1);
    char *plain = batch_cycle(0, 0);
    char path[] = "/tmp/fcsim-test-XXXXXX";
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    fcsim_vehicle *v = NULL;
    FILE *f;
    int fd;
    CHECK(lift && bad && plain);
    if (!lift || !bad || !plain)
        goto done;
    /* an interval's error at row 200: the 198 intervals before it */
    CHECK(run_text(FIX "simple.ini", NULL, lift, &cap, &s, &err) < 0);
    CHECK(cap.n == 198);
    CHECK_HAS(err.text, "c.csv:201:");
    /* a stop at the 70th step: 70 steps, the stop names its line */
    memset(&cap, 0, sizeof cap);
    cap.stop_after = 70;
    CHECK(fcsim_vehicle_load(FIX "simple.ini", &v, &err) == FCSIM_OK);
    {
        fcsim_cycle *c = NULL;
        CHECK(fcsim_cycle_load_buffer(plain, strlen(plain), "c.csv", &c,
                                      &err) == FCSIM_OK);
        CHECK(fcsim_run(v, c, grab, &cap, &s, &err) == FCSIM_ESTOPPED);
        CHECK(cap.n == 70);
        CHECK(err.line == 72); /* data row 71 ends step 70 */
        fcsim_cycle_free(c);
    }
    /* the reader's error at row 200 of a streamed file: 198 steps first */
    fd = mkstemp(path);
    CHECK(fd >= 0);
    f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (f) {
        fputs(bad, f);
        fclose(f);
        memset(&cap, 0, sizeof cap);
        CHECK(fcsim_run_file(v, path, grab, &cap, &s, &err) == FCSIM_EINPUT);
        CHECK(cap.n == 198);
        CHECK(err.line == 201 && err.col == 5);
        unlink(path);
    }
done:
    fcsim_vehicle_free(v);
    free(lift);
    free(bad);
    free(plain);
}

/* The summary's header line alone is the first line of a summary
 * formatted with its header, for each format that has one (CSV), and
 * empty for the others; header + headerless row = the summary with its
 * header; a short buffer is cut with the full length returned. */
TEST(summary_header_is_the_first_line_of_a_summary)
{
    static const fcsim_format formats[] = {FCSIM_FORMAT_TEXT,
                                           FCSIM_FORMAT_JSON, FCSIM_FORMAT_CSV};
    capture cap;
    fcsim_summary s;
    fcsim_error err;
    char full[8192], head[4096], row[4096], tiny[8];
    size_t i, n, h;
    const char *nl;
    CHECK(run_text(FIX "simple.ini", NULL,
                   "time_s,speed_kmh\n0,0\n1,3.6\n2,7.2\n", &cap, &s,
                   &err) == 0);
    for (i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        n = fcsim_format_summary(full, sizeof full, &s, formats[i], 1);
        h = fcsim_format_summary_header(head, sizeof head, formats[i]);
        CHECK(n < sizeof full && h < sizeof head);
        if (formats[i] != FCSIM_FORMAT_CSV) {
            CHECK(h == 0 && head[0] == '\0');
            continue;
        }
        nl = strchr(full, '\n');
        CHECK(nl && h == (size_t)(nl - full) + 1);
        CHECK(nl && memcmp(head, full, h) == 0 && head[h] == '\0');
        CHECK(strncmp(head, "duration_s,distance_km,", 23) == 0);
        CHECK_HAS(head, ",energy_kj.fuel,energy_kj.engine_losses,"
                        "energy_kj.friction_brakes,energy_kj.reversal,"
                        "engine_work_per_fuel_pct,peak_engine_rpm\n");
        fcsim_format_summary(row, sizeof row, &s, formats[i], 0);
        CHECK(strlen(head) + strlen(row) == n);
        CHECK(strncmp(full + h, row, n - h) == 0);
        CHECK(fcsim_format_summary_header(tiny, sizeof tiny, formats[i]) == h);
        CHECK_STR(tiny, "duratio");
    }
}

typedef unit_steps all_steps; /* check.h: all the steps of a run */

/* A new temporary file (path: a mkstemp template, filled in) holding
 * text; 0, or -1 when it cannot be written. */
static int temp_file(char *path, const char *text)
{
    int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f)
        return -1;
    return fputs(text, f) >= 0 && fclose(f) == 0 ? 0 : -1;
}

/* Run vehicle v on cycle path with the loop switches flags (simtest.h)
 * into *a and *s; FCSIM_OK or the run's status. */
static fcsim_status run_with(const fcsim_vehicle *v, const char *path,
                             int flags, all_steps *a, fcsim_summary *s)
{
    fcsim_error err;
    fcsim_status st;
    a->n = 0;
    simtest_flags = flags;
    st = fcsim_run_file(v, path, unit_keep_step, a, s, &err);
    simtest_flags = 0;
    return st;
}

/* The engine-speed solve by cells (Halley on each cell's cubic, then the
 * feasible side checked) against the bracketed search it falls back to
 * (to 1e-12 of the speed): on the reference truck and the 1.7 m cycle,
 * with three engine inertias and on the 2.5 t truck, every interval's
 * engine speed agrees to 1e-11 (each lies within 1e-12 of its root, on
 * its feasible side, and the speed is the next interval's state: over a
 * run-down of some 7 intervals the two differ by up to 2.2e-12), the
 * fuel rate to 1e-9 relative or 1e-6 g/h (at
 * a run-down root it is the ramp's residual above the motoring torque),
 * the flags exactly, and the run's fuel to 1e-10.  The cycles' brakes
 * make the engine run down: at least 300 intervals solve. */
TEST(run_solve_by_cells_equals_the_bracketed_search)
{
    static const char *const set[] = {"engine.inertia_kgm2=0.7",
                                      "engine.inertia_kgm2=0.1",
                                      "engine.inertia_kgm2=3", NULL};
    static const char *const veh[] = {REF "vehicle.ini",
                                      "data/generic-2500/vehicle.ini"};
    all_steps a, b;
    fcsim_summary sa, sb;
    fcsim_error err;
    size_t k, i, solved;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    for (k = 0; k < 4; k++) {
        fcsim_vehicle *v = NULL;
        CHECK(fcsim_vehicle_load(veh[k == 3], &v, &err) == FCSIM_OK);
        if (!v)
            continue;
        if (k < 3)
            CHECK(fcsim_vehicle_set(v, set[k], NULL, &err) == FCSIM_OK);
        CHECK(run_with(v, REF_CYCLE, 0, &a, &sa) == FCSIM_OK);
        CHECK(run_with(v, REF_CYCLE, SIMTEST_BRACKETED, &b, &sb) == FCSIM_OK);
        CHECK(a.n == b.n && a.n > 1000);
        for (i = solved = 0; i < a.n && i < b.n; i++) {
            CHECK_REL(a.s[i].engine_rpm, b.s[i].engine_rpm, 1e-11);
            CHECK_REL_FLOOR(a.s[i].fuel_g_per_h, b.s[i].fuel_g_per_h, 1e-9,
                            1e3);
            CHECK(a.s[i].flags == b.s[i].flags);
            solved += a.s[i].mode == FCSIM_MODE_BRAKE &&
                      a.s[i].engine_rpm > 801;
        }
        CHECK(solved >= 300);
        CHECK_REL(sa.fuel_l_per_h, sb.fuel_l_per_h, 1e-10);
        CHECK(sa.infeasible_steps == sb.infeasible_steps);
        fcsim_vehicle_free(v);
    }
    free(a.s);
    free(b.s);
}

/* A run-up whose root lands exactly on a full-load node (1300 rpm, from
 * the 1200-1300 rpm piece): the lookup at 1300 rpm finds the piece
 * above, so the solve goes on there, as building the cell at the root
 * did before (found in review: taking the node as part of both pieces
 * gave fuel 0.3485808111302436 g, 6e-13 relative off, and moved 8 terms
 * of the summary).  The inertia is bisected so that the root falls on
 * the node; the fuel expected is what 76f61e7 (the cell built at the
 * root) gave, compared to 1e-14 relative. */
TEST(run_root_on_a_node_takes_the_piece_above)
{
    static const char cyc[] = "time_s,speed_kmh,gear,lift_mps\n"
                              "0,0,N,0\n0.25,0,N,0.4\n";
    char path[] = "/tmp/fcsim-test-XXXXXX";
    fcsim_vehicle *v = NULL;
    fcsim_summary s;
    fcsim_error err;
    CHECK(fcsim_vehicle_load(REF "vehicle.ini", &v, &err) == FCSIM_OK);
    CHECK(fcsim_vehicle_set(v, "engine.inertia_kgm2=0.37215017481712115",
                            "test", &err) == FCSIM_OK);
    CHECK(temp_file(path, cyc) == 0);
    CHECK(fcsim_run_file(v, path, NULL, NULL, &s, &err) == FCSIM_OK);
    CHECK_REL(s.fuel_g, 0.3485808111304559, 1e-14);
    unlink(path);
    fcsim_vehicle_free(v);
}

/* Without engine inertia, a truck lifting at a standstill in gear with
 * the lift speed set above what full load allows lugs at the speed
 * where full load carries the stalled converter and the pump; the next
 * intervals start there, at exactly full load or a rounding off it: the
 * engine holds that speed, feasible (the flow is delivered), in every
 * interval -- it used to be flagged overload when the rounding fell
 * below (found in review: 5 of 6 intervals, depending on the last bit),
 * and the cells' solve and the bracketed search agree on it. */
TEST(run_lugging_without_inertia_is_not_overload)
{
    static const char cyc[] = "time_s,speed_kmh,gear,lift_mps\n0,0,F,0\n"
                              "0.25,0,F,0.2\n0.5,0,F,0.2\n0.75,0,F,0.2\n"
                              "1,0,F,0.2\n1.25,0,F,0.2\n1.5,0,F,0.2\n";
    char path[] = "/tmp/fcsim-test-XXXXXX";
    all_steps a, b;
    fcsim_summary sa, sb;
    fcsim_vehicle *v = NULL;
    fcsim_error err;
    size_t i;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    CHECK(temp_file(path, cyc) == 0);
    CHECK(fcsim_vehicle_load(REF "vehicle.ini", &v, &err) == FCSIM_OK);
    CHECK(fcsim_vehicle_set(v, "engine.inertia_kgm2=0", NULL, &err) ==
          FCSIM_OK);
    CHECK(run_with(v, path, 0, &a, &sa) == FCSIM_OK);
    CHECK(run_with(v, path, SIMTEST_BRACKETED, &b, &sb) == FCSIM_OK);
    CHECK(a.n == 6 && b.n == 6);
    for (i = 1; i < a.n && i < b.n; i++) {
        CHECK(a.s[i].flags == 0 && b.s[i].flags == 0);
        CHECK(a.s[i].engine_rpm < 2100); /* below the lift_rpm asked */
        CHECK_REL(a.s[i].engine_rpm, a.s[1].engine_rpm, 1e-11);
        CHECK_REL(a.s[i].engine_rpm, b.s[i].engine_rpm, 1e-11);
    }
    CHECK(sa.infeasible_steps == 0 && sb.infeasible_steps == 0);
    unlink(path);
    fcsim_vehicle_free(v);
    free(a.s);
    free(b.s);
}

/* The run's summary on cycle path four ways, all the same bytes as a
 * file run with steps and without the standing repeat: from the file
 * and in memory (whose rows the loop reads in place), each with and
 * without a step callback (without one, a repeated standing interval
 * books its audit only: step_standing_quick), and in memory without the
 * repeat. */
static void summaries_agree(const fcsim_vehicle *v, const char *path)
{
    fcsim_summary ref, s;
    fcsim_cycle *c = NULL;
    fcsim_error err;
    all_steps a;
    int k;
    memset(&a, 0, sizeof a);
    memset(&ref, 0, sizeof ref);
    CHECK(run_with(v, path, SIMTEST_NO_REPEAT, &a, &ref) == FCSIM_OK);
    CHECK(fcsim_cycle_load(path, &c, &err) == FCSIM_OK);
    for (k = 0; k < 5 && c; k++) {
        memset(&s, 0, sizeof s);
        a.n = 0;
        simtest_flags = k == 4 ? SIMTEST_NO_REPEAT : 0;
        if (k == 0)
            CHECK(fcsim_run_file(v, path, unit_keep_step, &a, &s, &err) == FCSIM_OK);
        else if (k == 1)
            CHECK(fcsim_run_file(v, path, NULL, NULL, &s, &err) == FCSIM_OK);
        else if (k == 2)
            CHECK(fcsim_run(v, c, unit_keep_step, &a, &s, &err) == FCSIM_OK);
        else
            CHECK(fcsim_run(v, c, NULL, NULL, &s, &err) == FCSIM_OK);
        simtest_flags = 0;
        CHECK(memcmp(&s, &ref, sizeof s) == 0);
    }
    fcsim_cycle_free(c);
    free(a.s);
}

/* Standing intervals at a standstill that repeat (idling, lifting, a
 * gear change from F to R and N, steps of 1 s and 0.5 s) between
 * stretches of driving forward and back; with and without engine
 * inertia, and with the lift above the relief pressure.  The second
 * cycle stands in gear F while the engine still runs down (no repeat),
 * then reverses from rest across the next batch of intervals: the
 * standing interval's direction must not override the reversing one's
 * (found while writing this test: the reversing was flagged as plugging). */
TEST(run_standing_quick_path_is_exact)
{
    static const char cyc[] = "time_s,speed_kmh,lift_mps,steer,gear\n"
                              "0,0,0,0,F\n1,0,0,0,F\n2,0,0,0,F\n3,0,0,0,R\n"
                              "4,0,0,0,R\n5,3,0,0,R\n6,0,0,0,R\n7,0,0,0,R\n"
                              "8,0,0,0,F\n8.5,0,0,0,F\n9,0,0,0,F\n10,0,0,0,N\n"
                              "11,0,0,0,N\n12,0,0.3,0,N\n13,0,0.3,0,N\n"
                              "14,0,0.3,0.5,N\n15,0,0.3,0.5,N\n16,0,0.3,0.5,N\n"
                              "17,5,0,0,F\n18,5,0,0,F\n19,0,0,0,F\n20,0,0,0,F\n"
                              "21,0,0,0,F\n22,0,0,0,F\n";
    static const char back[] = "time_s,speed_kmh,gear\n"
                               "0,0,F\n1,6,F\n2,6,F\n3,6,F\n4,0,F\n5,0,F\n"
                               "6,3,R\n7,6,R\n8,6,R\n9,6,R\n10,6,R\n11,6,R\n"
                               "12,6,R\n13,6,R\n14,6,R\n15,6,R\n16,6,R\n"
                               "17,6,R\n18,0,R\n";
    char path[] = "/tmp/fcsim-test-XXXXXX", path2[] = "/tmp/fcsim-test-XXXXXX";
    fcsim_vehicle *v = NULL;
    fcsim_error err;
    CHECK(fcsim_vehicle_load(REF "vehicle.ini", &v, &err) == FCSIM_OK);
    CHECK(temp_file(path, cyc) == 0);
    CHECK(temp_file(path2, back) == 0);
    summaries_agree(v, REF_CYCLE);
    summaries_agree(v, path);
    summaries_agree(v, path2);
    CHECK(fcsim_vehicle_set(v, "engine.inertia_kgm2=0", "test", &err) == FCSIM_OK);
    summaries_agree(v, path);
    /* the lift pressure (170.4 bar) above the relief valve's: flagged */
    CHECK(fcsim_vehicle_set(v, "hydraulics.relief_pressure_bar=150", "test",
                            &err) == FCSIM_OK);
    summaries_agree(v, path);
    unlink(path);
    unlink(path2);
    fcsim_vehicle_free(v);
}

/* A standing interval whose engine-side inputs repeat the last one's
 * takes its results: the run is the same bits with and without that
 * shortcut, every step and the summary (the reference truck on the 1.7 m
 * cycle, and with a measured hydraulic-power column). */
TEST(run_standing_repeat_is_exact)
{
    /* (a measured -0 kW after 0 kW is passed on as -0, not as the last
     * interval's +0: found in review) */
    static const char hyd[] = "time_s,speed_kmh,lift_mps,hyd_kw\n"
                              "0,0,0,0\n1,0,0,0\n2,0,0,-0\n3,0,0,-0\n"
                              "4,0,0,1\n5,0,0,1\n6,0,0,2\n7,0,0,2\n"
                              "8,3.6,0,2\n9,0,0,2\n10,0,0,2\n11,0,0.3,2\n"
                              "12,0,0.3,2\n13,0,0.3,2\n";
    char path[] = "/tmp/fcsim-test-XXXXXX";
    all_steps a, b;
    fcsim_summary sa, sb;
    fcsim_vehicle *v = NULL;
    fcsim_error err;
    size_t i, standing;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    CHECK(fcsim_vehicle_load(REF "vehicle.ini", &v, &err) == FCSIM_OK);
    CHECK(run_with(v, REF_CYCLE, 0, &a, &sa) == FCSIM_OK);
    CHECK(run_with(v, REF_CYCLE, SIMTEST_NO_REPEAT, &b, &sb) == FCSIM_OK);
    CHECK(a.n == b.n);
    for (i = standing = 0; i < a.n && i < b.n; i++) {
        CHECK(memcmp(&a.s[i], &b.s[i], sizeof a.s[i]) == 0);
        standing += a.s[i].speed_kmh == 0;
    }
    CHECK(standing > 1000);
    CHECK(memcmp(&sa, &sb, sizeof sa) == 0);
    CHECK(temp_file(path, hyd) == 0);
    CHECK(run_with(v, path, 0, &a, &sa) == FCSIM_OK);
    CHECK(run_with(v, path, SIMTEST_NO_REPEAT, &b, &sb) == FCSIM_OK);
    CHECK(a.n == 13 && b.n == 13);
    for (i = 0; i < a.n && i < b.n; i++)
        CHECK(memcmp(&a.s[i], &b.s[i], sizeof a.s[i]) == 0);
    CHECK(memcmp(&sa, &sb, sizeof sa) == 0);
    /* the measured power is what the pump gives: 0, -0, 1 kW, 2 kW */
    CHECK(a.n == 13 && a.s[0].hydraulic_kw == 0 && !signbit(a.s[0].hydraulic_kw));
    CHECK(a.n == 13 && a.s[1].hydraulic_kw == 0 && signbit(a.s[1].hydraulic_kw));
    CHECK(a.n == 13 && a.s[3].hydraulic_kw == 1 && a.s[5].hydraulic_kw == 2);
    unlink(path);
    fcsim_vehicle_free(v);
    free(a.s);
    free(b.s);
}
