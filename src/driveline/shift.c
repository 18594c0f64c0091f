/* shift.c - transmission controller (see shift.h for the exact rules). */
#include "hevsim/shift.h"

#include <math.h>
#include <string.h>

#include "hevsim/units.h"

hev_shift_def hev_shift_def_default(void)
{
    hev_shift_def d;
    memset(&d, 0, sizeof d);
    hev_gearbox_def gb = hev_gearbox_def_default();
    hev_shift_def_set_gearbox(&d, &gb);
    d.l_up_f = 0.50;
    d.l_dn_f = 0.90;
    d.t_gsh = 0.5;
    d.t_min_gear = 2.0;
    d.w_up_min = 1300.0 * HEV_RPM_TO_RADS;
    d.w_dn_min = 1000.0 * HEV_RPM_TO_RADS;
    d.w_in_max = 6000.0 * HEV_RPM_TO_RADS;
    d.w_out_still = 10.0 * HEV_RPM_TO_RADS;
    d.a_lock_max = 5.0;
    d.w_lock_min = 1100.0 * HEV_RPM_TO_RADS;
    return d;
}

void hev_shift_def_set_gearbox(hev_shift_def *d, const hev_gearbox_def *gb)
{
    d->n_gears = gb->n_gears;
    for (int i = 0; i < HEV_GEARBOX_MAX_GEARS; ++i)
        d->ratio[i] = i < gb->n_gears ? gb->ratio[i] : 0.0;
}

hev_status hev_shift_def_validate(const hev_shift_def *d, hev_error *err)
{
    if (d->n_gears < 1 || d->n_gears > HEV_GEARBOX_MAX_GEARS)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "gearbox", "bad gear count %d",
                             d->n_gears);
    for (int i = 0; i < d->n_gears; ++i)
        if (!(d->ratio[i] > 0.0) || (i > 0 && !(d->ratio[i] < d->ratio[i - 1])))
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "gearbox",
                                 "ratios must be > 0 and decrease strictly (gear %d)", i + 1);
    if (!(d->l_up_f > 0.0 && d->l_up_f < 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "upshift_load_fraction",
                             "must be in (0, 1) (got %g)", d->l_up_f);
    if (!(d->l_dn_f > d->l_up_f && d->l_dn_f <= 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "downshift_load_fraction",
                             "must be in (upshift_load_fraction = %g, 1] (got %g): the gap "
                             "is the hysteresis that prevents hunting",
                             d->l_up_f, d->l_dn_f);
    if (!(d->t_gsh >= 0.0 && isfinite(d->t_gsh)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "shift_time_s", "must be >= 0");
    if (!(d->t_min_gear >= 0.0 && isfinite(d->t_min_gear)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "min_time_in_gear_s",
                             "must be >= 0");
    if (!(d->w_dn_min > 0.0 && isfinite(d->w_dn_min)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "downshift_speed_rpm",
                             "must be > 0");
    if (!(d->w_up_min > d->w_dn_min && isfinite(d->w_up_min)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "upshift_min_speed_rpm",
                             "must exceed downshift_speed_rpm (hysteresis)");
    if (!(d->w_in_max > d->w_up_min && isfinite(d->w_in_max)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "max_input_speed_rpm",
                             "must exceed upshift_min_speed_rpm");
    /* the overspeed up-shift must land above the lugging limit */
    for (int i = 0; i + 1 < d->n_gears; ++i)
        if (!(d->w_in_max * d->ratio[i + 1] / d->ratio[i] > d->w_dn_min))
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "max_input_speed_rpm",
                                 "an overspeed up-shift from gear %d would fall below "
                                 "downshift_speed_rpm",
                                 i + 1);
    if (!(d->w_out_still >= 0.0 && isfinite(d->w_out_still)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "standstill_speed_rpm",
                             "must be >= 0");
    if (!(d->a_lock_max >= 0.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "lockup_max_accel_rad_s2",
                             "must be >= 0");
    if (!(d->w_lock_min >= 0.0 && isfinite(d->w_lock_min)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "lockup_min_speed_rpm",
                             "must be >= 0");
    return HEV_OK;
}

/* ---- controller --------------------------------------------------------------- */

void hev_shift_state_init(hev_shift_state *st, int gear)
{
    memset(st, 0, sizeof *st);
    st->gear = gear < 1 ? 1 : gear;
    /* a fresh controller may shift at once */
    st->steps_in_gear = 1L << 40;
}

/*
** Eq. 3.78's unlocked form reads s_r from the C-factor, whose domain is the
** converter driving (s_r < 1). In overrun (s_r > 1: the wheels drive the
** turbine, the engine idles on its governor) the pump's speed is the
** governor's, not the gear's, and the rules read the gearbox input, as
** locked (documented choice, docs/transmission.md): with the pump's idle
** speed a coasting car lugged below w_dn_min in every gear and cascaded
** down to first (UDDS: 1st at 34 km/h, the turbine at 3970 rpm).
*/
double hev_shift_input_speed(double ratio, double w_out, bool locked, double s_r)
{
    double w_tc_out = ratio * w_out; /* Eq. 3.77 */
    if (locked || !(s_r > 0.0 && s_r < 1.0))
        return w_tc_out;             /* Eq. 3.78, locked (and overrun) */
    return w_tc_out / s_r;           /* Eq. 3.78, unlocked */
}

/* Eq. 3.80: maximum torque by source at input speed w. */
static double tmax(const hev_shift_input *in, double w)
{
    switch (in->source) {
    case HEV_SHIFT_EV:
        return in->mot_tmax(in->mot_ctx, w);
    case HEV_SHIFT_ICE:
        return in->eng_tmax(in->eng_ctx, w);
    case HEV_SHIFT_HYBRID:
    default:
        return in->eng_tmax(in->eng_ctx, w) + in->mot_tmax(in->mot_ctx, w);
    }
}

static double load_rate(double tau, double t_max)
{
    if (t_max > 1e-9)
        return tau / t_max;
    return tau > 0.0 ? 1e9 : 0.0; /* nothing available: any positive demand overloads */
}

hev_status hev_shift_step(const hev_shift_def *d, hev_shift_state *st,
                          const hev_shift_input *in, double dt, hev_shift_output *out)
{
    memset(out, 0, sizeof *out);
    if (!(dt > 0.0) || !isfinite(in->w_out) || !isfinite(in->tau_in) || !isfinite(in->s_r))
        return HEV_ERR_ARG;
    bool need_eng = in->source != HEV_SHIFT_EV, need_mot = in->source != HEV_SHIFT_ICE;
    if ((int)in->source < 0 || in->source > HEV_SHIFT_HYBRID || (need_eng && !in->eng_tmax) ||
        (need_mot && !in->mot_tmax))
        return HEV_ERR_ARG;
    if (st->gear < 1 || st->gear > d->n_gears)
        st->gear = 1;

    const int k = st->gear;
    const double g = d->ratio[k - 1];
    const double w_in = hev_shift_input_speed(g, in->w_out, in->tc_locked, in->s_r);
    out->w_in = w_in;
    out->load_rate = load_rate(in->tau_in, tmax(in, w_in));

    if (st->shifting) {
        /* Eq. 3.83: the shift lasts t_gsh */
        ++st->steps_shifting;
        if ((double)st->steps_shifting * dt >= d->t_gsh) {
            st->shifting = false;
            st->steps_in_gear = 0;
        }
    } else {
        ++st->steps_in_gear;
        bool up = false, dn = false;
        if (k < d->n_gears) {
            /* Eq. 3.81 as used: predicted load in gear k+1 at that gear's speed */
            double g_up = d->ratio[k];
            double w_up = w_in * g_up / g;
            out->load_up = load_rate(in->tau_in * g / g_up, tmax(in, w_up));
            up = (w_up >= d->w_up_min && out->load_up <= d->l_up_f) || w_in > d->w_in_max;
        }
        if (!up && k > 1) {
            /* Eq. 3.82 as used: overload (or lugging) in gear k, lower gear not overspeed */
            double w_dn = w_in * d->ratio[k - 2] / g;
            dn = w_dn <= d->w_in_max && (out->load_rate > d->l_dn_f || w_in < d->w_dn_min);
        }
        out->up_cmd = up;
        out->dn_cmd = dn;
        bool still = fabs(in->w_out) <= d->w_out_still;
        if (still && k != 1) {
            st->gear = 1; /* standstill: first gear directly */
            out->shift = -1;
        } else if (!still && (up || dn) &&
                   (double)st->steps_in_gear * dt >= d->t_min_gear) {
            st->gear = k + (up ? 1 : -1);
            out->shift = up ? 1 : -1;
        }
        if (out->shift) {
            st->shifting = d->t_gsh > 0.0;
            st->steps_shifting = 0;
            st->steps_in_gear = 0;
        }
    }

    /* Eq. 3.84: lock up when not shifting and the output speed is steady;
    ** "steady" on the output acceleration low-pass filtered over
    ** HEV_SHIFT_ACCEL_TAU (a raw step difference would make the lock-up
    ** chatter with the step size; a step of at least the time constant
    ** takes the raw difference) */
    double accel = st->has_prev ? (in->w_out - st->w_out_prev) / dt : 0.0;
    const double kf = dt >= HEV_SHIFT_ACCEL_TAU ? 1.0 : dt / HEV_SHIFT_ACCEL_TAU;
    st->accel_filt = st->has_prev ? st->accel_filt + kf * (accel - st->accel_filt) : 0.0;
    out->lockup = !st->shifting && fabs(st->accel_filt) <= d->a_lock_max && w_in >= d->w_lock_min;
    st->w_out_prev = in->w_out;
    st->has_prev = true;

    out->gear = st->gear;
    out->ratio = d->ratio[st->gear - 1];
    out->shifting = st->shifting;
    return HEV_OK;
}
