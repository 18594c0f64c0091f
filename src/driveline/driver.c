/* driver.c - PI driver with feed-forward and anti-windup (see driver.h). */
#include "hevsim/driver.h"

#include <math.h>

hev_driver_def hev_driver_def_for_vehicle(double m_eff, double f_drive_max,
                                          double f_brake_max, double dt)
{
    hev_driver_def d;
    double tau = 1.5 * dt > 0.6 ? 1.5 * dt : 0.6;
    d.kp = m_eff / (f_drive_max * tau);
    d.ki = d.kp / 5.0;
    d.kff = m_eff / f_drive_max; /* inertia force of the trace's acceleration */
    d.brake_scale = f_drive_max / f_brake_max;
    d.antiwindup = HEV_AW_CLAMP;
    d.t_track = 1.0;
    d.stop_speed = 0.1;
    d.stop_brake = 0.3;
    return d;
}

hev_driver_def hev_driver_def_default(void)
{
    return hev_driver_def_for_vehicle(1630.0, 5000.0, 17860.0, 0.1);
}

hev_status hev_driver_def_validate(const hev_driver_def *d, hev_error *err)
{
#define BAD(key, what) hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key, what)
    if (!(d->kp >= 0.0) || !isfinite(d->kp))
        return BAD("driver.kp", "must be >= 0");
    if (!(d->ki >= 0.0) || !isfinite(d->ki))
        return BAD("driver.ki", "must be >= 0");
    if (!isfinite(d->kff))
        return BAD("driver.kff", "must be finite");
    if (!(d->brake_scale > 0.0) || !isfinite(d->brake_scale))
        return BAD("driver.brake_scale", "must be > 0");
    if (d->antiwindup != HEV_AW_CLAMP && d->antiwindup != HEV_AW_BACKCALC &&
        d->antiwindup != HEV_AW_NONE)
        return BAD("driver.antiwindup", "must be clamp, backcalc or none");
    if (!(d->t_track > 0.0) || !isfinite(d->t_track))
        return BAD("driver.t_track", "must be > 0 s");
    if (!(d->stop_speed >= 0.0) || !isfinite(d->stop_speed))
        return BAD("driver.stop_speed", "must be >= 0 m/s");
    if (!(d->stop_brake >= 0.0 && d->stop_brake <= 1.0))
        return BAD("driver.stop_brake", "must be in [0, 1]");
#undef BAD
    return HEV_OK;
}

void hev_driver_reset(hev_driver_state *s)
{
    s->integral = 0.0;
}

void hev_driver_step(const hev_driver_def *d, hev_driver_state *s,
                     const hev_driver_in *in, double dt, hev_driver_out *out)
{
    double e = in->v_ref - in->v;
    out->error = e;
    if (in->v_ref <= 0.0 && in->v_ref_next <= 0.0 && in->v < d->stop_speed) {
        /* Standstill: hold the brake, forget the integral. */
        s->integral = 0.0;
        out->accel = 0.0;
        out->brake = d->stop_brake;
        out->u = -d->stop_brake / d->brake_scale;
        out->u_unsat = out->u;
        return;
    }
    double u_min = -1.0 / d->brake_scale, u_max = 1.0;
    double a_ref = dt > 0.0 ? (in->v_ref_next - in->v_ref) / dt : 0.0;
    double u_p = in->u_ff + d->kff * a_ref + d->kp * e;
    double i_new = s->integral + e * dt;
    double u = u_p + d->ki * i_new;
    switch (d->antiwindup) {
    case HEV_AW_CLAMP:
        /* Conditional integration: do not integrate further into saturation. */
        if ((u > u_max && e > 0.0) || (u < u_min && e < 0.0)) {
            i_new = s->integral;
            u = u_p + d->ki * i_new;
        }
        break;
    case HEV_AW_BACKCALC: {
        double u_old = u_p + d->ki * s->integral;
        double u_sat = u_old > u_max ? u_max : (u_old < u_min ? u_min : u_old);
        double kt = d->ki > 0.0 ? 1.0 / (d->ki * d->t_track) : 0.0;
        i_new = s->integral + dt * (e + kt * (u_sat - u_old));
        u = u_p + d->ki * i_new;
        break;
    }
    case HEV_AW_NONE:
    default:
        break;
    }
    s->integral = i_new;
    out->u_unsat = u;
    double us = u > u_max ? u_max : (u < u_min ? u_min : u);
    out->u = us;
    out->accel = us > 0.0 ? us : 0.0;
    double br = us < 0.0 ? -us * d->brake_scale : 0.0;
    out->brake = br > 1.0 ? 1.0 : br;
}
