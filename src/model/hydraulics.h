/* hydraulics.h -- fixed-displacement work pump on the engine (internal). */
#ifndef FCSIM_HYDRAULICS_H
#define FCSIM_HYDRAULICS_H

#include "base/inline.h"

typedef struct hyd_params {
    double disp_cc;     /* cm^3/rev */
    double eta_v;       /* volumetric efficiency */
    double eta_hm;      /* hydromechanical efficiency */
    double p_standby;   /* bar */
    double p_lift;      /* bar, from the lifted mass and area */
    double lift_area;   /* cm^2 (NaN = not given) */
    double lift_rpm;    /* rpm held while lifting (NaN = flow demand) */
    double steer_kw;    /* at steer = 1 */
} hyd_params;

/* Lift pressure (bar) of lifted mass m (kg) on area a (cm^2). */
double hyd_lift_pressure(double m, double g, double a, double eta_lift);

/* Engine speed (rpm) the lift flow of fork speed lift (m/s, > 0) needs. */
double hyd_lift_rpm(const hyd_params *p, double lift);

/* Pump-outlet power (kW) at engine speed n (rpm): lift (lift > 0) or
 * standby, plus steering. */
FCSIM_HOT double hyd_power_kw(const hyd_params *p, double n,
                              double lift, double steer)
{
    double q_pump = p->disp_cc * n * p->eta_v * 1e-3; /* L/min */
    double pressure = lift > 0 ? p->p_lift : p->p_standby;
    return pressure * q_pump * (1.0 / 600) + steer * p->steer_kw;
}

/* Shaft torque (Nm) that pump-outlet power kw needs at w (rad/s): the
 * pump turns its geometric displacement, so the leakage (1 - eta_v) is
 * paid for: T = kw*1000/(eta_v*eta_hm*w) = dp*D/(2*pi*eta_hm). */
double hyd_shaft_torque(const hyd_params *p, double kw, double w);

#endif
