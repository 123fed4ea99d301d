/* roadload.h -- resistances at the wheels over one interval (internal). */
#ifndef FCSIM_ROADLOAD_H
#define FCSIM_ROADLOAD_H

#include "base/inline.h"

typedef struct roadload_params {
    double mass;        /* kg */
    double f0;          /* rolling coefficient */
    double g;           /* m/s^2 */
    double half_rho_cda; /* 0.5*rho*Cd*A, kg/m */
    double phi;         /* rotating-mass factor */
    double tow;         /* N, while moving */
    double k_v;         /* speed coefficient of rolling, s^2/m^2 */
} roadload_params;

typedef struct roadload {
    double force;   /* total wheel force demand, N (+ = traction) */
    double e_roll, e_aero, e_grade, e_tow, e_kin; /* J over the interval */
} roadload;

/* Forces at the mean speed v = (v0+v1)/2 and acceleration a =
 * (v1-v0)/dt, and each resistance's energy (force*v*dt; kinetic as
 * 0.5*phi*m*(v1^2 - v0^2)).  Rolling and towing act only while moving. */
FCSIM_HOT void roadload_eval(const roadload_params *p, double v0, double v1,
                             double dt, double a, double cos_a, double sin_a,
                             roadload *out)
{
    double v = 0.5 * (v0 + v1);
    double mg = p->mass * p->g;
    double f_grade = mg * sin_a;
    double f_roll, f_aero, f_acc, f_tow, vdt;
    if (v0 == 0 && v1 == 0) { /* standing: what the general case gives */
        out->force = f_grade + 0.0; /* + 0: -0 -> +0, as the sum below */
        out->e_roll = out->e_aero = out->e_grade = out->e_tow = 0;
        out->e_kin = 0;
        return;
    }
    f_roll = v > 0 ? p->f0 * (1 + v * v * p->k_v) * mg * cos_a : 0;
    f_aero = p->half_rho_cda * v * v;
    f_acc = p->phi * p->mass * a;
    f_tow = v > 0 ? p->tow : 0;
    vdt = v * dt;
    out->force = f_roll + f_aero + f_grade + f_acc + f_tow;
    out->e_roll = f_roll * vdt;
    out->e_aero = f_aero * vdt;
    out->e_grade = f_grade * vdt;
    out->e_tow = f_tow * vdt;
    out->e_kin = 0.5 * p->phi * p->mass * (v1 * v1 - v0 * v0);
}

#endif
