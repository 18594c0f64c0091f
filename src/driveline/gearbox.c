/* gearbox.c - step-ratio gearbox (see gearbox.h). */
#include "hevsim/gearbox.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>


/* Same numbers as data/transmissions/at6.yaml (ZF 6HP26 ratios; assumed
** efficiencies and inertia, see the file's source: note). */
hev_gearbox_def hev_gearbox_def_default(void)
{
    static const double r[6] = {4.171, 2.340, 1.521, 1.143, 0.867, 0.691};
    static const double e[6] = {0.96, 0.96, 0.97, 0.97, 0.97, 0.97};
    hev_gearbox_def d;
    memset(&d, 0, sizeof d);
    d.n_gears = 6;
    for (int i = 0; i < 6; ++i) {
        d.ratio[i] = r[i];
        d.eta[i] = e[i];
    }
    d.reverse_ratio = 3.403;
    d.reverse_eta = 0.95;
    d.j_gear = 0.02;
    return d;
}

hev_status hev_gearbox_def_validate(const hev_gearbox_def *d, hev_error *err)
{
    if (d->n_gears < 1 || d->n_gears > HEV_GEARBOX_MAX_GEARS)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "ratios",
                             "need 1..%d gears (got %d)", HEV_GEARBOX_MAX_GEARS, d->n_gears);
    for (int i = 0; i < d->n_gears; ++i) {
        if (!(d->ratio[i] > 0.0 && isfinite(d->ratio[i])))
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "ratios",
                                 "ratio of gear %d must be > 0 (got %g)", i + 1, d->ratio[i]);
        if (i > 0 && !(d->ratio[i] < d->ratio[i - 1]))
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "ratios",
                                 "ratios must decrease strictly (gear %d: %g after %g)", i + 1,
                                 d->ratio[i], d->ratio[i - 1]);
        if (!(d->eta[i] > 0.0 && d->eta[i] <= 1.0))
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "efficiencies",
                                 "efficiency of gear %d must be in (0, 1] (got %g)", i + 1,
                                 d->eta[i]);
    }
    if (!(d->reverse_ratio >= 0.0 && isfinite(d->reverse_ratio)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "reverse_ratio", "must be >= 0");
    if (!(d->reverse_eta > 0.0 && d->reverse_eta <= 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "reverse_efficiency",
                             "must be in (0, 1]");
    if (!(d->j_gear >= 0.0 && isfinite(d->j_gear)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "inertia_kgm2", "must be >= 0");
    return HEV_OK;
}

double hev_gearbox_ratio(const hev_gearbox_def *d, int gear)
{
    if (gear >= 1 && gear <= d->n_gears)
        return d->ratio[gear - 1];
    if (gear == -1 && d->reverse_ratio > 0.0)
        return -d->reverse_ratio;
    return 0.0;
}

double hev_gearbox_eta(const hev_gearbox_def *d, int gear)
{
    if (gear >= 1 && gear <= d->n_gears)
        return d->eta[gear - 1];
    if (gear == -1)
        return d->reverse_eta;
    return 1.0;
}

/* Power flows from the engine side when it puts positive power in; at zero
** speed the sign of the torque decides. */
static bool engine_side_drives(double tau_in, double w_in)
{
    double p = tau_in * w_in;
    return p > 0.0 || (p == 0.0 && tau_in >= 0.0);
}

hev_status hev_gearbox_forward(const hev_gearbox_def *d, int gear, double w_in, double tau_in,
                               double j_in, hev_gearbox_output *out)
{
    memset(out, 0, sizeof *out);
    if (!isfinite(w_in) || !isfinite(tau_in) || !isfinite(j_in))
        return HEV_ERR_ARG;
    if (gear == 0) {
        out->j_out = d->j_gear;
        return HEV_OK;
    }
    double g = hev_gearbox_ratio(d, gear);
    if (g == 0.0)
        return HEV_ERR_ARG;
    double eta = hev_gearbox_eta(d, gear);
    out->w_out = w_in / g;                               /* Eq. 3.74 */
    out->tau_out = engine_side_drives(tau_in, w_in) ? g * eta * tau_in  /* Eq. 3.75 */
                                                    : g * tau_in / eta; /* wheels drive */
    out->j_out = g * g * j_in + d->j_gear;               /* Eq. 3.76 */
    out->p_loss = tau_in * w_in - out->tau_out * out->w_out;
    return HEV_OK;
}

hev_status hev_gearbox_backward(const hev_gearbox_def *d, int gear, double w_out,
                                double tau_out, double *w_in, double *tau_in)
{
    if (!isfinite(w_out) || !isfinite(tau_out))
        return HEV_ERR_ARG;
    if (gear == 0)
        return HEV_ERR_MODE;
    double g = hev_gearbox_ratio(d, gear);
    if (g == 0.0)
        return HEV_ERR_ARG;
    double eta = hev_gearbox_eta(d, gear);
    *w_in = g * w_out;
    /* power delivered at the output > 0: the engine side drives */
    double p = tau_out * w_out;
    bool drives = p > 0.0 || (p == 0.0 && tau_out * g >= 0.0);
    *tau_in = drives ? tau_out / (g * eta) : tau_out * eta / g;
    return HEV_OK;
}
