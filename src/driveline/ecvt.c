/* ecvt.c - one-mode input-split ECVT, steady solution (see ecvt.h). */
#include "hevsim/ecvt.h"

#include <math.h>
#include <string.h>


/* Same numbers as data/ecvt/prius_like.yaml (sources there and in docs/ecvt.md). */
hev_ecvt_def hev_ecvt_def_default(void)
{
    hev_ecvt_def d;
    d.n_sun = 30.0;
    d.n_ring = 78.0;
    d.fd_ratio = 3.267;
    d.fd_eta = 1.0;
    d.mg2_ratio = 2.636;
    d.wheel_radius = 0.30;
    d.w_still = 1e-3;
    return d;
}

hev_status hev_ecvt_def_validate(const hev_ecvt_def *d, hev_error *err)
{
    if (!(d->n_sun > 0.0 && isfinite(d->n_sun)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "n_sun", "must be > 0");
    if (!(d->n_ring > d->n_sun && isfinite(d->n_ring)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "n_ring",
                             "must be larger than n_sun = %g (got %g)", d->n_sun, d->n_ring);
    if (!(d->fd_ratio > 0.0 && isfinite(d->fd_ratio)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "final_drive_ratio",
                             "must be > 0");
    if (!(d->fd_eta > 0.0 && d->fd_eta <= 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "final_drive_efficiency",
                             "must be in (0, 1]");
    if (!(d->mg2_ratio > 0.0 && isfinite(d->mg2_ratio)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "mg2_ratio", "must be > 0");
    if (!(d->wheel_radius > 0.0 && isfinite(d->wheel_radius)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "wheel_radius_m", "must be > 0");
    if (!(d->w_still > 0.0 && isfinite(d->w_still)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "standstill_rad_s",
                             "must be > 0");
    return HEV_OK;
}

const char *hev_ecvt_mode_name(hev_ecvt_mode m)
{
    switch (m) {
    case HEV_ECVT_ELECTRIC: return "electric";
    case HEV_ECVT_LOAD_SHARING: return "load_sharing";
    case HEV_ECVT_SERIES: return "series";
    case HEV_ECVT_POWER_SPLIT: return "power_split";
    }
    return "invalid";
}

double hev_ecvt_mg1_speed(const hev_ecvt_def *d, double w_eng, double w_ring)
{
    /* Eq. 3.50 solved for the sun */
    return ((d->n_sun + d->n_ring) * w_eng - d->n_ring * w_ring) / d->n_sun;
}

/* Electrical power of a machine: callback, or a constant efficiency. */
static double elec(hev_elec_power_fn fn, const void *ctx, double eta, double tau, double w)
{
    if (fn)
        return fn(ctx, tau, w);
    double p = tau * w;
    return p > 0.0 ? p / eta : p * eta;
}

hev_status hev_ecvt_solve(const hev_ecvt_def *d, const hev_ecvt_machines *mach,
                          const hev_ecvt_input *in, hev_ecvt_result *r)
{
    /* (the success path sets every field of r; the error paths zero it) */
    if (!isfinite(in->w_eng) || !isfinite(in->tau_eng) || !isfinite(in->w_wheel) ||
        !isfinite(in->tau_wheel) || in->w_eng < 0.0) {
        memset(r, 0, sizeof *r);
        return HEV_ERR_ARG;
    }
    static const hev_ecvt_machines lossless = {NULL, NULL, NULL, NULL, 1.0, 1.0};
    if (!mach)
        mach = &lossless;
    if ((!mach->mg1_elec && !(mach->mg1_eta > 0.0 && mach->mg1_eta <= 1.0)) ||
        (!mach->mg2_elec && !(mach->mg2_eta > 0.0 && mach->mg2_eta <= 1.0))) {
        memset(r, 0, sizeof *r);
        return HEV_ERR_ARG;
    }

    const double ns = d->n_sun, nr = d->n_ring, nt = ns + nr;
    r->w_eng = in->w_eng;
    r->tau_eng = in->tau_eng;
    r->w_ring = in->at_ring ? in->w_wheel : d->fd_ratio * in->w_wheel;
    r->w_mg1 = hev_ecvt_mg1_speed(d, in->w_eng, r->w_ring);
    r->w_mg2 = d->mg2_ratio * r->w_ring;

    /* final drive: the ring torque that meets the wheel demand, efficiency by
       power direction (ring drives the wheels when p_wheel > 0) */
    r->p_wheel = in->tau_wheel * in->w_wheel;
    if (in->at_ring) {
        r->tau_ring_demand = in->tau_wheel;
    } else {
        bool ring_drives = r->p_wheel > 0.0 || (r->p_wheel == 0.0 && in->tau_wheel >= 0.0);
        r->tau_ring_demand = ring_drives ? in->tau_wheel / (d->fd_ratio * d->fd_eta)
                                         : in->tau_wheel * d->fd_eta / d->fd_ratio;
    }
    r->p_fd_loss = r->tau_ring_demand * r->w_ring - r->p_wheel;

    /* steady lossless torque balance of the set */
    r->tau_mg1 = -ns / nt * in->tau_eng;
    r->tau_ring_pg = nr / nt * in->tau_eng;
    r->tau_mg2 = (r->tau_ring_demand - r->tau_ring_pg) / d->mg2_ratio;

    r->p_eng = in->tau_eng * in->w_eng;
    r->p_mg1 = r->tau_mg1 * r->w_mg1;
    r->p_mg2 = r->tau_mg2 * r->w_mg2;
    r->p_mech = r->tau_ring_pg * r->w_ring;
    r->p_split = -r->p_mg1;
    r->elec_share = r->p_eng != 0.0 ? r->p_split / r->p_eng : 0.0;
    r->p_mg1_elec = elec(mach->mg1_elec, mach->mg1_ctx, mach->mg1_eta, r->tau_mg1, r->w_mg1);
    r->p_mg2_elec = elec(mach->mg2_elec, mach->mg2_ctx, mach->mg2_eta, r->tau_mg2, r->w_mg2);
    r->p_batt = -(r->p_mg1_elec + r->p_mg2_elec);
    if (!isfinite(r->p_mg1_elec) || !isfinite(r->p_mg2_elec)) {
        r->mode = HEV_ECVT_ELECTRIC; /* (0, as the zeroed result had it) */
        return HEV_ERR_NUMERIC;
    }

    bool engine_on = !(in->w_eng == 0.0 && in->tau_eng == 0.0);
    if (!engine_on)
        r->mode = HEV_ECVT_ELECTRIC;
    else if (fabs(r->w_ring) <= d->w_still)
        r->mode = HEV_ECVT_SERIES;
    else if (r->p_mg1 < 0.0)
        r->mode = HEV_ECVT_POWER_SPLIT;
    else
        r->mode = HEV_ECVT_LOAD_SHARING;
    return HEV_OK;
}
