/* driveline.c - final drive and wheels (see driveline.h, docs/vehicle-body.md). */
#include "hevsim/driveline.h"

#include <math.h>

hev_driveline_def hev_driveline_def_default(void)
{
    hev_driveline_def d;
    d.ratio = 3.5;
    d.eff_drive = 0.97;
    d.eff_coast = 0.97;
    d.wheel_radius = 0.336;        /* FASTSim 2016 Kia Optima Hybrid, wheel_radius_m */
    d.wheel_inertia = 4.0 * 0.815; /* 4 x wheel_inertia_kg_m2 of the same row */
    d.shaft_inertia = 0.0;
    return d;
}

hev_status hev_driveline_def_validate(const hev_driveline_def *d, hev_error *err)
{
#define BAD(key, what) hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key, what)
    if (!(d->ratio > 0.0) || !isfinite(d->ratio))
        return BAD("driveline.ratio", "must be > 0");
    if (!(d->eff_drive > 0.0 && d->eff_drive <= 1.0))
        return BAD("driveline.eff_drive", "must be in (0, 1]");
    if (!(d->eff_coast > 0.0 && d->eff_coast <= 1.0))
        return BAD("driveline.eff_coast", "must be in (0, 1]");
    if (!(d->wheel_radius > 0.0) || !isfinite(d->wheel_radius))
        return BAD("driveline.wheel_radius", "must be > 0 m");
    if (!(d->wheel_inertia >= 0.0) || !isfinite(d->wheel_inertia))
        return BAD("driveline.wheel_inertia", "must be >= 0 kg*m^2");
    if (!(d->shaft_inertia >= 0.0) || !isfinite(d->shaft_inertia))
        return BAD("driveline.shaft_inertia", "must be >= 0 kg*m^2");
#undef BAD
    return HEV_OK;
}

double hev_driveline_wheel_speed(const hev_driveline_def *d, double v)
{
    return v / d->wheel_radius;
}

double hev_driveline_shaft_speed(const hev_driveline_def *d, double v)
{
    return d->ratio * v / d->wheel_radius;
}

double hev_driveline_force_from_torque(const hev_driveline_def *d, double wheel_torque)
{
    return wheel_torque / d->wheel_radius;
}

double hev_driveline_torque_from_force(const hev_driveline_def *d, double force)
{
    return force * d->wheel_radius;
}

/* Driving (power shaft -> wheels) when the wheel torque propels (w >= 0). */
double hev_driveline_shaft_torque(const hev_driveline_def *d, double wheel_torque)
{
    if (wheel_torque >= 0.0)
        return wheel_torque / (d->ratio * d->eff_drive);
    return wheel_torque * d->eff_coast / d->ratio;
}

double hev_driveline_wheel_torque(const hev_driveline_def *d, double shaft_torque)
{
    if (shaft_torque >= 0.0)
        return shaft_torque * d->ratio * d->eff_drive;
    return shaft_torque * d->ratio / d->eff_coast;
}

double hev_driveline_loss(const hev_driveline_def *d, double wheel_torque, double w_wheel)
{
    double p_wheel = wheel_torque * w_wheel;
    double p_shaft = hev_driveline_shaft_torque(d, wheel_torque) * d->ratio * w_wheel;
    return fabs(p_shaft - p_wheel);
}

double hev_driveline_inertia_at_wheels(const hev_driveline_def *d, double j_upstream)
{
    return d->wheel_inertia + (d->shaft_inertia + j_upstream) * d->ratio * d->ratio;
}
