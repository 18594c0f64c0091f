/* motor.c - electric motor / generator, seed Section 3.2 (see motor.h). */
#include "hevsim/motor.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/units.h"
#include "components/motor_internal.h"

/* Geometric step of the constant-power envelope breakpoints: the chord of
** tau = P/w between w and 1.06*w overshoots P by at most 8.5e-4. */
#define ENVELOPE_RATIO 1.06

/* --- definition ---------------------------------------------------------- */

/* Table 3.2 (seed, %): rows rpm, columns N*m. */
static const double seed_rpm[8] = {1400, 2100, 2800, 3500, 4200, 4900, 5600, 6300};
static const double seed_nm[7] = {34, 68, 103, 137, 162, 170, 205};
static const double seed_pct[8][7] = {
    {94, 94, 92, 91, 89, 89, 89}, {95, 95, 94, 93, 92, 92, 91},
    {94, 96, 95, 94, 94, 93, 93}, {94, 96, 96, 95, 94, 94, 94},
    {94, 96, 96, 96, 95, 95, 94}, {93, 96, 97, 96, 96, 96, 95},
    {93, 96, 96, 96, 96, 96, 96}, {93, 96, 96, 96, 96, 96, 96},
};

hev_status hev_motor_envelope(hev_table1d *t, double t_peak, double p_max, double w_max,
                              hev_error *err)
{
    if (!(t_peak > 0.0) || !(p_max > 0.0) || !(w_max > 0.0) || !isfinite(t_peak) ||
        !isfinite(p_max) || !isfinite(w_max))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "motor.max_torque",
                             "peak torque, max power and max speed must be positive");
    double x[HEV_TABLE1D_MAX], y[HEV_TABLE1D_MAX];
    double wc = p_max / t_peak; /* corner: t_peak * wc = p_max */
    int n = 0;
    x[n] = 0.0;
    y[n++] = t_peak;
    if (wc >= w_max) {
        x[n] = w_max;
        y[n++] = t_peak;
    } else {
        int seg = (int)ceil(log(w_max / wc) / log(ENVELOPE_RATIO));
        if (seg < 1)
            seg = 1;
        if (seg > HEV_TABLE1D_MAX - 2)
            seg = HEV_TABLE1D_MAX - 2;
        double r = pow(w_max / wc, 1.0 / seg);
        for (int k = 0; k <= seg; ++k) {
            double w = k == seg ? w_max : wc * pow(r, k);
            x[n] = w;
            y[n++] = k == 0 ? t_peak : p_max / w;
        }
    }
    return hev_table1d_init(t, n, x, y, HEV_OOR_CLAMP, "motor.max_torque", err);
}

hev_motor_def hev_motor_def_blank(void)
{
    hev_motor_def d;
    memset(&d, 0, sizeof d);
    d.eta_floor = HEV_MOTOR_ETA_FLOOR_DEFAULT;
    return d;
}

/* The default motor, built once (constants only, the same every time). */
static hev_motor_def default_motor;
static pthread_once_t default_motor_once = PTHREAD_ONCE_INIT;

static void default_motor_build(void)
{
    hev_motor_def d = hev_motor_def_blank();
    snprintf(d.name, sizeof d.name, "seed Table 3.2 / Fig. 3.16 motor");
    d.inertia = 0.035; /* assumed: not given by the seed (Example 3.4 neglects it) */
    d.max_speed = 7000.0 * HEV_RPM_TO_RADS;
    /* Fig. 3.16: 220 N*m, then constant power 80 N*m at 7000 rpm = 58.64 kW. */
    double p_max = 80.0 * 7000.0 * HEV_RPM_TO_RADS;
    (void)hev_motor_envelope(&d.max_torque, 220.0, p_max, d.max_speed, NULL);
    d.max_regen_torque = d.max_torque;
    double x[8], y[7], z[8 * 7];
    for (int i = 0; i < 8; ++i) {
        x[i] = seed_rpm[i] * HEV_RPM_TO_RADS;
        for (int j = 0; j < 7; ++j)
            z[i * 7 + j] = seed_pct[i][j] / 100.0;
    }
    for (int j = 0; j < 7; ++j)
        y[j] = seed_nm[j];
    (void)hev_table2d_init(&d.eff_motor, 8, x, 7, y, z, NULL, HEV_OOR_CLAMP, HEV_OOR_CLAMP,
                           "motor.efficiency", NULL);
    d.eff_regen = d.eff_motor;
    (void)hev_motor_def_prepare(&d, NULL);
    default_motor = d;
}

/* A copy of the one built by default_motor_build: each vehicle and motor
** file starts from it (twice per hybrid), and its map fits cost far more
** than the copy. */
hev_motor_def hev_motor_def_default(void)
{
    pthread_once(&default_motor_once, default_motor_build);
    return default_motor;
}

static hev_status check_envelope(const hev_table1d *t, const char *key, hev_error *err)
{
    hev_status s = hev_table1d_validate(t, key, err);
    if (s != HEV_OK)
        return s;
    for (int i = 0; i < t->n; ++i) {
        if (t->x[i] < 0.0)
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "speed breakpoint %d is negative (the envelope is over |w|)", i);
        if (t->y[i] < 0.0)
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "torque %d is negative (limits are magnitudes)", i);
    }
    return HEV_OK;
}

static hev_status check_map(const hev_table2d *t, const char *key, hev_error *err)
{
    hev_status s = hev_table2d_validate(t, key, err);
    if (s != HEV_OK)
        return s;
    if (t->n_infeasible)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                             "an efficiency map may not have infeasible cells");
    if (!(t->x[0] > 0.0) || !(t->y[0] > 0.0))
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                             "speed and torque breakpoints must be > 0 (the loss fit needs "
                             "P_mech > 0 at every point)");
    for (int i = 0; i < t->nx; ++i)
        for (int j = 0; j < t->ny; ++j)
            if (!(t->z[i][j] > 0.0 && t->z[i][j] <= 1.0))
                return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                     "efficiency z[%d][%d] = %g is outside (0, 1]", i, j,
                                     t->z[i][j]);
    return HEV_OK;
}

static hev_status validate_fields(const hev_motor_def *d, hev_error *err)
{
    if (!isfinite(d->inertia) || d->inertia < 0.0)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "motor.inertia",
                             "must be finite and >= 0 kg*m^2");
    if (!isfinite(d->max_speed) || !(d->max_speed > 0.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "motor.max_speed",
                             "must be finite and > 0 rad/s");
    const double *spin[3] = {&d->spin_static, &d->spin_viscous, &d->spin_coulomb};
    const char *spin_key[3] = {"motor.spin_static", "motor.spin_viscous", "motor.spin_coulomb"};
    for (int k = 0; k < 3; ++k)
        if (!isfinite(*spin[k]) || *spin[k] < 0.0)
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, spin_key[k],
                                 "must be finite and >= 0");
    if (!(d->eta_floor > 0.0 && d->eta_floor < 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "motor.eta_floor",
                             "must be in (0, 1)");
    hev_status s;
    if ((s = check_envelope(&d->max_torque, "motor.max_torque", err)) ||
        (s = check_envelope(&d->max_regen_torque, "motor.max_regen_torque", err)) ||
        (s = check_map(&d->eff_motor, "motor.eff_motor", err)) ||
        (s = check_map(&d->eff_regen, "motor.eff_regen", err)))
        return s;
    return HEV_OK;
}

hev_status hev_motor_def_validate(const hev_motor_def *def, hev_error *err)
{
    hev_status s = validate_fields(def, err);
    if (s != HEV_OK)
        return s;
    if (!def->fit_motor.valid || !def->fit_regen.valid)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "motor.fit_motor",
                             "loss model not fitted: call hev_motor_def_prepare");
    return HEV_OK;
}

/* --- loss model ----------------------------------------------------------- */

static double fit_eval(const hev_motor_loss_fit *f, double tau, double w)
{
    return f->k_c * tau * tau + f->k_i * w + f->k_w * w * w * w + f->c;
}

/* Loss the map implies at a point with P = tau*w > 0 (magnitudes). */
static double map_loss(double p, double eta, bool regen)
{
    return regen ? p * (1.0 - eta) : p * (1.0 / eta - 1.0);
}

static double eta_from_ratio(double r, bool regen)
{
    return regen ? 1.0 - r : 1.0 / (1.0 + r);
}

/* Solves the n x n system a*x = b (n <= 4) by Gaussian elimination with
** partial pivoting; false when singular. */
static bool solve_small(int n, double a[4][4], double *b, double *x)
{
    for (int k = 0; k < n; ++k) {
        int p = k;
        for (int i = k + 1; i < n; ++i)
            if (fabs(a[i][k]) > fabs(a[p][k]))
                p = i;
        if (!(fabs(a[p][k]) > 1e-12))
            return false;
        if (p != k) {
            for (int j = 0; j < n; ++j) {
                double t = a[k][j];
                a[k][j] = a[p][j];
                a[p][j] = t;
            }
            double t = b[k];
            b[k] = b[p];
            b[p] = t;
        }
        for (int i = k + 1; i < n; ++i) {
            double m = a[i][k] / a[k][k];
            for (int j = k; j < n; ++j)
                a[i][j] -= m * a[k][j];
            b[i] -= m * b[k];
        }
    }
    for (int i = n - 1; i >= 0; --i) {
        double s = b[i];
        for (int j = i + 1; j < n; ++j)
            s -= a[i][j] * x[j];
        x[i] = s / a[i][i];
    }
    return true;
}

/*
** Weighted non-negative least squares of P_loss = k_c*tau^2 + k_i*w +
** k_w*w^3 + C to the map's implied losses, with weight 1/P_mech per point
** (so the residual is in efficiency terms, as the table is). Four unknowns:
** the exact NNLS optimum is the best of the 15 non-empty subsets of free
** coefficients whose unconstrained optimum is non-negative.
*/
static hev_status fit_losses(const hev_table2d *m, bool regen, hev_motor_loss_fit *f,
                             const char *key, hev_error *err)
{
    memset(f, 0, sizeof *f);
    int np = m->nx * m->ny;
    double scale[4] = {0, 0, 0, 0};
    for (int i = 0; i < m->nx; ++i)
        for (int j = 0; j < m->ny; ++j) {
            double w = m->x[i], t = m->y[j], p = t * w;
            double phi[4] = {t * t / p, w / p, w * w * w / p, 1.0 / p};
            for (int k = 0; k < 4; ++k)
                scale[k] = fmax(scale[k], fabs(phi[k]));
        }
    /* The normal equations of every subset sum the same per-point terms in
    ** the same (grid) order, whichever subset: a subset's a[r][c] and b[r]
    ** are the entries [idx[r]][idx[c]] and [idx[r]] of the full 4 x 4 sums,
    ** so those are accumulated once (each entry the same additions), with
    ** the map's losses the residuals reuse. */
    double a_all[4][4] = {{0}}, b_all[4] = {0};
    double loss[HEV_TABLE2D_MAX * HEV_TABLE2D_MAX]; /* the map's loss per point */
    for (int i = 0; i < m->nx; ++i)
        for (int j = 0; j < m->ny; ++j) {
            double w = m->x[i], t = m->y[j], p = t * w;
            double phi[4] = {t * t / p, w / p, w * w * w / p, 1.0 / p};
            loss[i * m->ny + j] = map_loss(p, m->z[i][j], regen);
            double rhs = loss[i * m->ny + j] / p;
            for (int r = 0; r < 4; ++r) {
                double pr = phi[r] / scale[r];
                b_all[r] += pr * rhs;
                for (int c = 0; c < 4; ++c)
                    a_all[r][c] += pr * phi[c] / scale[c];
            }
        }
    double best_res = INFINITY, best[4] = {0, 0, 0, 0};
    for (int mask = 1; mask < 16; ++mask) {
        int idx[4], n = 0;
        for (int k = 0; k < 4; ++k)
            if (mask & (1 << k))
                idx[n++] = k;
        double a[4][4] = {{0}}, b[4] = {0}, x[4] = {0};
        for (int r = 0; r < n; ++r) {
            b[r] = b_all[idx[r]];
            for (int c = 0; c < n; ++c)
                a[r][c] = a_all[idx[r]][idx[c]];
        }
        if (!solve_small(n, a, b, x))
            continue;
        double coef[4] = {0, 0, 0, 0};
        bool ok = true;
        for (int r = 0; r < n; ++r) {
            coef[idx[r]] = x[r] / scale[idx[r]];
            if (!(coef[idx[r]] >= 0.0))
                ok = false;
        }
        if (!ok)
            continue;
        /* the residual; a partial sum of squares never decreases, so once it
        ** reaches the best so far this subset cannot win and the rest is
        ** skipped (the choice below is the same) */
        double res = 0.0;
        for (int i = 0; i < m->nx && res < best_res; ++i)
            for (int j = 0; j < m->ny; ++j) {
                double w = m->x[i], t = m->y[j], p = t * w;
                double e = (coef[0] * t * t + coef[1] * w + coef[2] * w * w * w + coef[3] -
                            loss[i * m->ny + j]) / p;
                res += e * e;
            }
        if (res < best_res) {
            best_res = res;
            memcpy(best, coef, sizeof best);
        }
    }
    if (!isfinite(best_res))
        return hev_error_set(err, HEV_ERR_NUMERIC, NULL, 0, 0, key,
                             "cannot fit the loss model to the efficiency map");
    f->k_c = best[0];
    f->k_i = best[1];
    f->k_w = best[2];
    f->c = best[3];
    double sum2 = 0.0, maxd = 0.0;
    for (int i = 0; i < m->nx; ++i)
        for (int j = 0; j < m->ny; ++j) {
            double w = m->x[i], t = m->y[j];
            double eta = eta_from_ratio(fit_eval(f, t, w) / (t * w), regen);
            double dlt = fabs(eta - m->z[i][j]);
            sum2 += dlt * dlt;
            maxd = fmax(maxd, dlt);
        }
    f->rms_eta = sqrt(sum2 / np);
    f->max_eta = maxd;
    f->valid = true;
    return HEV_OK;
}

hev_status hev_motor_def_prepare(hev_motor_def *def, hev_error *err)
{
    hev_status s = validate_fields(def, err);
    if (s != HEV_OK)
        return s;
    if ((s = fit_losses(&def->eff_motor, false, &def->fit_motor, "motor.eff_motor", err)) ||
        (s = fit_losses(&def->eff_regen, true, &def->fit_regen, "motor.eff_regen", err)))
        return s;
    return HEV_OK;
}

/* --- envelope, efficiency, power ------------------------------------------ */

/* fmax(0.0, t) without the libm call: the same value for every t (also
** -0.0, which fmax returns as given, and NaN, for which it returns 0.0). */
static inline double max0(double t)
{
    return t >= 0.0 ? t : 0.0;
}

double hev_motor_max_torque(const hev_motor_def *def, double w)
{
    double a = fabs(w);
    if (a > def->max_speed)
        return 0.0;
    return max0(hev_table1d_eval(&def->max_torque, a));
}

double hev_motor_max_regen_torque(const hev_motor_def *def, double w)
{
    return max0(hev_table1d_eval(&def->max_regen_torque, fabs(w)));
}

static bool in_box(const hev_table2d *m, double t, double w)
{
    return w >= m->x[0] && w <= m->x[m->nx - 1] && t >= m->y[0] && t <= m->y[m->ny - 1];
}

static double map_eta(const hev_table2d *m, double t, double w)
{
    double eta;
    (void)hev_table2d_lookup(m, w, t, &eta);
    return eta;
}

/*
** Loss outside the map box, magnitudes t = |tau|, w = |w|: the fit, times
** the table/fit ratio at the nearest box point (continuity at the edge),
** times t/tau_0 below the lowest torque breakpoint (-> 0 as tau -> 0).
** Returned without the t/tau_0 factor in *per_tau0 so callers can form
** loss/P_mech without dividing by a vanishing torque.
*/
static double out_loss(const hev_table2d *m, const hev_motor_loss_fit *f, bool regen,
                       double t, double w, double *unfactored)
{
    double tb = hev_clamp(t, m->y[0], m->y[m->ny - 1]);
    double wb = hev_clamp(w, m->x[0], m->x[m->nx - 1]);
    double fb = fit_eval(f, tb, wb);
    /* the nearest box point lies on an edge: the map there without locating
    ** the clamped axis (table.h: the same value as map_eta, bit for bit) */
    double eta;
    const int jc = tb == m->y[0] ? 0 : (tb == m->y[m->ny - 1] ? m->ny - 1 : -1);
    const int ic = wb == m->x[0] ? 0 : (wb == m->x[m->nx - 1] ? m->nx - 1 : -1);
    if (jc >= 0 && ic >= 0)
        /* a corner: the row look-up at wb = x[0] has weight 1 - 0 on x[0]
        ** (at x[nx-1]: weight 1 on it, t = a/a = 1), so its sum is
        ** 0.0 + 1.0*z = z exactly (z > 0, no infeasible cells: validated) */
        eta = m->z[ic][jc];
    else if (tb == m->y[0])
        (void)hev_table2d_lookup_row(m, wb, 0, &eta);
    else if (tb == m->y[m->ny - 1])
        (void)hev_table2d_lookup_row(m, wb, m->ny - 1, &eta);
    else if (wb == m->x[0])
        (void)hev_table2d_lookup_col(m, 0, tb, &eta);
    else if (wb == m->x[m->nx - 1])
        (void)hev_table2d_lookup_col(m, m->nx - 1, tb, &eta);
    else
        eta = map_eta(m, tb, wb);
    double lb = map_loss(tb * wb, eta, regen);
    double s = fb > 0.0 ? lb / fb : 0.0;
    double l = s * fit_eval(f, t, w);
    *unfactored = l;
    return t < m->y[0] ? l * (t / m->y[0]) : l;
}

double hev_motor_efficiency(const hev_motor_def *def, double torque, double w)
{
    bool regen = torque * w < 0.0;
    const hev_table2d *m = regen ? &def->eff_regen : &def->eff_motor;
    const hev_motor_loss_fit *f = regen ? &def->fit_regen : &def->fit_motor;
    double t = fabs(torque), a = fabs(w);
    double eta;
    if (in_box(m, t, a)) {
        eta = map_eta(m, t, a);
    } else if (!(a > 0.0)) {
        eta = def->eta_floor; /* standstill: no mechanical output at all */
    } else {
        double l0;
        double l = out_loss(m, f, regen, t, a, &l0);
        /* loss / P_mech; below tau_0 the t factors cancel: l0 / (tau_0 * w). */
        double r = t < m->y[0] ? l0 / (m->y[0] * a) : l / (t * a);
        eta = eta_from_ratio(r, regen);
    }
    return hev_clamp(eta, def->eta_floor, 1.0);
}

double hev_motor_elec_power(const hev_motor_def *def, double torque, double w)
{
    /* Zero torque is below the map (validated: tau_0 > 0): the out-of-map
    ** loss carries the factor |tau|/tau_0 = 0 times a finite, non-negative
    ** loss (eta in (0, 1], fit coefficients >= 0), so the result below is
    ** exactly +0 W for any sane speed; return it without the look-ups. */
    if (torque == 0.0 && fabs(w) <= 1e6)
        return 0.0;
    double p = torque * w;
    bool regen = p < 0.0;
    const hev_table2d *m = regen ? &def->eff_regen : &def->eff_motor;
    double t = fabs(torque), a = fabs(w);
    if (in_box(m, t, a)) {
        double eta = map_eta(m, t, a);
        return regen ? eta * p : p / eta; /* Eqs. 3.25 / 3.30 */
    }
    double l0;
    return p + out_loss(m, regen ? &def->fit_regen : &def->fit_motor, regen, t, a, &l0);
}

double hev_motor_loss_power(const hev_motor_def *def, double torque, double w)
{
    return hev_motor_elec_power(def, torque, w) - torque * w;
}

/* --- step ------------------------------------------------------------------ */

hev_motor_state hev_motor_state_init(void)
{
    hev_motor_state s;
    memset(&s, 0, sizeof s);
    s.mode = HEV_MOTOR_SPINNING;
    return s;
}

/* Torque bounds [lo, hi] on tau_em at speed w: motoring quadrant uses the
** motoring envelope, the generating quadrant the regen envelope. */
static void torque_bounds(const hev_motor_def *def, double w, double *lo, double *hi)
{
    double tm = hev_motor_max_torque(def, w);
    if (w > 0.0) {
        *hi = tm;
        *lo = -hev_motor_max_regen_torque(def, w);
    } else if (w < 0.0) {
        *hi = hev_motor_max_regen_torque(def, w);
        *lo = -tm;
    } else {
        *hi = tm; /* stall: either sign is motoring */
        *lo = -tm;
    }
}

double hev_motor_drive_power(const hev_motor_def *def, double tau, double w)
{
    double spin = def->spin_viscous * w + def->spin_coulomb * hev_sign(w);
    if (w == 0.0)
        spin += def->spin_static * hev_sign(tau);
    return hev_motor_elec_power(def, tau + spin, w);
}

double hev_motor_bus_torque(const hev_motor_def *def, double tau, double w, double draw_max,
                            double feed_max)
{
    double pe = hev_motor_drive_power(def, tau, w);
    if (pe <= draw_max && -pe <= feed_max)
        return tau;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 50; ++i) {
        double mid = 0.5 * (lo + hi);
        double q = hev_motor_drive_power(def, mid * tau, w);
        if (q <= draw_max && -q <= feed_max)
            lo = mid;
        else
            hi = mid;
    }
    return lo * tau;
}

hev_status hev_motor_step(const hev_motor_def *def, hev_motor_state *st,
                          const hev_motor_inputs *in, double dt, hev_motor_outputs *out)
{
    memset(out, 0, sizeof *out);
    if (!isfinite(in->torque_demand) || !isfinite(in->speed) || !isfinite(in->accel) ||
        !isfinite(in->v_bus) || !(in->v_bus > 0.0) || !isfinite(dt) || dt < 0.0)
        return HEV_ERR_ARG;
    double w = in->speed;
    double j_acc = def->inertia * in->accel;
    /* Eq. 3.23: viscous + Coulomb; static friction only at standstill,
    ** opposing whatever torque tries to turn the rotor. */
    double spin = def->spin_viscous * w + def->spin_coulomb * hev_sign(w);
    if (in->passive) {
        /* Eq. 3.34: passively spun, no electromagnetic torque. */
        out->mode = HEV_MOTOR_SPINNING;
        out->torque_spin = spin;
        out->torque = -spin - j_acc;
        out->p_spin = spin * w;
    } else {
        if (w == 0.0)
            spin += def->spin_static * hev_sign(in->torque_demand + j_acc);
        /* Eqs. 3.22 / 3.28 with signed torques (Fig. 3.12: the positive spin
        ** loss reduces the braking torque the generator must supply). */
        double req = in->torque_demand + spin + j_acc;
        double lo, hi;
        torque_bounds(def, w, &lo, &hi);
        double tau = hev_clamp(req, lo, hi);
        out->limited = tau != req;
        out->torque_em = tau;
        out->torque_spin = spin;
        out->torque = tau - spin - j_acc;
        out->p_mech = tau * w;
        out->p_elec = hev_motor_elec_power(def, tau, w); /* Eqs. 3.24-3.25, 3.30 */
        out->p_loss = out->p_elec - out->p_mech;
        out->p_spin = spin * w;
        /* Same value as hev_motor_efficiency, without a second look-up. */
        if (out->p_mech > 0.0 && out->p_elec > 0.0)
            out->efficiency = hev_clamp(out->p_mech / out->p_elec, def->eta_floor, 1.0);
        else if (out->p_mech < 0.0)
            out->efficiency = hev_clamp(out->p_elec / out->p_mech, def->eta_floor, 1.0);
        else
            out->efficiency = hev_motor_efficiency(def, tau, w);
        if (out->p_mech > 0.0 || (w == 0.0 && tau != 0.0))
            out->mode = HEV_MOTOR_PROPULSION;
        else if (out->p_mech < 0.0)
            out->mode = HEV_MOTOR_REGEN;
        else
            out->mode = HEV_MOTOR_SPINNING;
    }
    out->current = out->p_elec / in->v_bus; /* Eqs. 3.27 / 3.33 */
    st->e_elec += out->p_elec * dt;
    st->e_mech += out->p_mech * dt;
    st->e_loss += out->p_loss * dt;
    st->e_spin += out->p_spin * dt;
    st->mode = out->mode;
    return HEV_OK;
}

hev_status hev_motor_bus_current_trace(const hev_motor_def *def, int n, const double *w,
                                       const double *torque_demand, double v_bus,
                                       double *current, double *p_elec, double *torque,
                                       unsigned char *limited)
{
    if (n < 0 || !isfinite(v_bus) || !(v_bus > 0.0))
        return HEV_ERR_ARG;
    for (int k = 0; k < n; ++k)
        if (!isfinite(w[k]) || !isfinite(torque_demand[k]))
            return HEV_ERR_ARG;
    for (int k = 0; k < n; ++k) {
        double lo, hi;
        torque_bounds(def, w[k], &lo, &hi);
        /* Eq. 3.35: min(demand, tau_max) / max(demand, -tau_max). */
        double tau = hev_clamp(torque_demand[k], lo, hi);
        double pe = hev_motor_elec_power(def, tau, w[k]);
        current[k] = pe / v_bus; /* Eq. 3.36 */
        if (p_elec)
            p_elec[k] = pe;
        if (torque)
            torque[k] = tau;
        if (limited)
            limited[k] = tau != torque_demand[k];
    }
    return HEV_OK;
}
