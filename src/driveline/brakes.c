/* brakes.c - friction brakes and regen blending (see brakes.h, docs/vehicle-body.md). */
#include "hevsim/brakes.h"

#include <math.h>

#include "hevsim/units.h"

hev_brake_def hev_brake_def_default(void)
{
    hev_brake_def d;
    d.max_torque = 6000.0;
    d.rule = HEV_BLEND_SERIES;
    d.regen_share = 0.6;
    d.regen_fade_speed = 5.0 * HEV_KMH_TO_MPS;
    return d;
}

hev_status hev_brake_def_validate(const hev_brake_def *d, hev_error *err)
{
#define BAD(key, what) hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key, what)
    if (!(d->max_torque > 0.0) || !isfinite(d->max_torque))
        return BAD("brakes.max_torque", "must be > 0 N*m");
    if (d->rule != HEV_BLEND_SERIES && d->rule != HEV_BLEND_PARALLEL)
        return BAD("brakes.rule", "must be series or parallel");
    if (!(d->regen_share >= 0.0 && d->regen_share <= 1.0))
        return BAD("brakes.regen_share", "must be in [0, 1]");
    if (!(d->regen_fade_speed >= 0.0) || !isfinite(d->regen_fade_speed))
        return BAD("brakes.regen_fade_speed", "must be >= 0 m/s");
#undef BAD
    return HEV_OK;
}

double hev_brake_regen_fade(const hev_brake_def *d, double v)
{
    if (d->regen_fade_speed <= 0.0)
        return v > 0.0 ? 1.0 : 0.0;
    double f = v / d->regen_fade_speed;
    return f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
}

double hev_brake_pedal_torque(const hev_brake_def *d, double pedal)
{
    double p = pedal < 0.0 ? 0.0 : (pedal > 1.0 ? 1.0 : pedal);
    return -p * d->max_torque;
}

void hev_brake_blend(const hev_brake_def *d, const hev_brake_in *in, hev_brake_out *out)
{
    out->regen_torque = 0.0;
    out->friction_torque = 0.0;
    out->unmet = 0.0;
    out->friction_power = 0.0;
    if (!(in->torque_demand < 0.0))
        return;
    double dem = -in->torque_demand;
    double rmax = in->regen_max > 0.0 ? in->regen_max : 0.0;
    double fade = hev_brake_regen_fade(d, in->speed);
    double share = d->rule == HEV_BLEND_SERIES ? 1.0 : d->regen_share;
    double regen = share * fade * dem;
    if (regen > rmax)
        regen = rmax;
    double fric = dem - regen;
    if (fric > d->max_torque) {
        /* Friction saturated: regen takes what it still can (within fade*regen_max),
        ** the rest is unmet. */
        double need = dem - d->max_torque, cap = fade * rmax;
        double extra = need < cap ? need : cap;
        if (extra > regen)
            regen = extra;
        fric = dem - regen;
        if (fric > d->max_torque) {
            out->unmet = fric - d->max_torque;
            fric = d->max_torque;
        }
    }
    out->regen_torque = -regen;
    out->friction_torque = -fric;
    double w = in->wheel_speed > 0.0 ? in->wheel_speed : 0.0;
    out->friction_power = fric * w;
}
