/* driveline.c -- ratios and losses from the turbine to the wheels. */
#include "driveline.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

double driveline_ratio(const driveline_params *p, char gear)
{
    return gear == 'R' ? p->ratio_rev : p->ratio_fwd;
}

double driveline_turbine_rpm(const driveline_params *p, double i, double v)
{
    return v / p->radius * (60 / (2 * M_PI)) * i;
}

double driveline_turbine_torque(const driveline_params *p, double i,
                                double force)
{
    return force * p->radius / (i * p->eff);
}
