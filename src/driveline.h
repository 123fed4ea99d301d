/* driveline.h -- gearbox and axle between turbine and wheels (internal). */
#ifndef FCSIM_DRIVELINE_H
#define FCSIM_DRIVELINE_H

typedef struct driveline_params {
    double ratio_fwd;  /* overall turbine/wheel speed ratio in F */
    double ratio_rev;  /* ... in R */
    double eff;        /* gearbox * axle efficiency */
    double radius;     /* wheel radius, m */
} driveline_params;

/* Overall ratio for gear 'F' or 'R'. */
double driveline_ratio(const driveline_params *p, char gear);

/* Turbine speed (rpm) at vehicle speed v (m/s) through overall ratio i. */
double driveline_turbine_rpm(const driveline_params *p, double i, double v);

/* Turbine torque (Nm) that delivers wheel force `force` (> 0) through
 * ratio i with the driveline losses. */
double driveline_turbine_torque(const driveline_params *p, double i,
                                double force);

#endif
