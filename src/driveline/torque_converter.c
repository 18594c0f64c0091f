/* torque_converter.c - torque converter with lock-up (see torque_converter.h). */
#include "hevsim/torque_converter.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/units.h"

/*
** The built-in preset equals data/transmissions/tc_generic.yaml: the classic
** three-element converter shape (torque ratio about linear from the stall
** value 2.0 to 1.0 at the coupling point s_r = 0.87; capacity factor nearly
** flat to s_r ~ 0.6, then rising steeply towards s_r = 1). See the file's
** source: note and docs/transmission.md.
*/
static const double preset_sr[] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6,
                                   0.7, 0.8, 0.87, 0.9, 0.95, 0.98, 1.0};
static const double preset_tr[] = {2.0, 1.885, 1.770, 1.655, 1.540, 1.425, 1.310,
                                   1.195, 1.080, 1.0, 1.0, 1.0, 1.0, 1.0};
static const double preset_k_rpm[] = {140.0, 140.5, 141.0, 142.0, 144.0, 147.0, 151.0,
                                      158.0, 175.0, 200.0, 225.0, 310.0, 500.0, 1500.0};

hev_tc_def hev_tc_def_default(void)
{
    hev_tc_def d;
    memset(&d, 0, sizeof d);
    int n = (int)(sizeof preset_sr / sizeof preset_sr[0]);
    double k[sizeof preset_k_rpm / sizeof preset_k_rpm[0]];
    for (int i = 0; i < n; ++i)
        k[i] = preset_k_rpm[i] * HEV_RPM_TO_RADS;
    hev_table1d_init(&d.torque_ratio, n, preset_sr, preset_tr, HEV_OOR_CLAMP, "torque_ratio",
                     NULL);
    hev_table1d_init(&d.k_factor, n, preset_sr, k, HEV_OOR_CLAMP, "k_factor", NULL);
    hev_table1d_constant(&d.eta, 1.0);
    d.k_w = 150.0;
    d.w_coast = 650.0 * HEV_RPM_TO_RADS;
    d.j_tc = 0.05;
    d.eta_locked = 1.0;
    return d;
}

hev_status hev_tc_def_validate(const hev_tc_def *d, hev_error *err)
{
    hev_status s;
    if ((s = hev_table1d_validate(&d->torque_ratio, "torque_ratio", err)) ||
        (s = hev_table1d_validate(&d->k_factor, "k_factor", err)) ||
        (s = hev_table1d_validate(&d->eta, "efficiency", err)))
        return s;
    const hev_table1d *t = &d->torque_ratio;
    if (t->x[0] < 0.0 || t->x[t->n - 1] > 1.5)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "torque_ratio",
                             "speed ratios must lie in [0, 1.5]");
    for (int i = 0; i < t->n; ++i)
        if (!(t->y[i] > 0.0 && t->y[i] < 10.0))
            return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "torque_ratio",
                                 "torque ratio %g at s_r = %g is outside (0, 10)", t->y[i],
                                 t->x[i]);
    const hev_table1d *k = &d->k_factor;
    if (k->x[0] < 0.0)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "k_factor",
                             "speed ratios must be >= 0");
    for (int i = 0; i < k->n; ++i) {
        if (!(k->y[i] > 0.0))
            return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "k_factor",
                                 "K-factor must be > 0 (at s_r = %g)", k->x[i]);
        if (i > 0 && !(k->y[i] > k->y[i - 1]))
            return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "k_factor",
                                 "K-factor must increase strictly with s_r (at s_r = %g)",
                                 k->x[i]);
    }
    for (int i = 0; i < d->eta.n; ++i)
        if (!(d->eta.y[i] > 0.0 && d->eta.y[i] <= 1.0))
            return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "efficiency",
                                 "efficiency factor %g is outside (0, 1]", d->eta.y[i]);
    if (!(d->k_w > 0.0 && isfinite(d->k_w)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "slip_rate_limit_rad_s2",
                             "must be > 0");
    if (!(d->w_coast >= 0.0 && isfinite(d->w_coast)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "coasting_speed_rpm",
                             "must be >= 0");
    if (!(d->j_tc >= 0.0 && isfinite(d->j_tc)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "inertia_kgm2", "must be >= 0");
    if (!(d->eta_locked > 0.0 && d->eta_locked <= 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "locked_efficiency",
                             "must be in (0, 1]");
    return HEV_OK;
}

/* ---- curves ---------------------------------------------------------------- */

double hev_tc_torque_ratio(const hev_tc_def *d, double s_r)
{
    return hev_table1d_eval(&d->torque_ratio, s_r);
}

double hev_tc_k_factor(const hev_tc_def *d, double s_r)
{
    return hev_table1d_eval(&d->k_factor, s_r);
}

double hev_tc_pump_torque(const hev_tc_def *d, double w_pump, double s_r)
{
    double q = w_pump / hev_tc_k_factor(d, s_r);
    return q * q;
}

hev_status hev_tc_speed_ratio_from_c(const hev_tc_def *d, double c_factor, double *s_r)
{
    if (!isfinite(c_factor))
        return HEV_ERR_ARG;
    return hev_table1d_inverse(&d->k_factor, c_factor, s_r);
}

/* Eq. 3.72, coasting branch: the speed ratio at which the capacity curve
** absorbs tau_in at pump speed w_in. */
static double coast_speed_ratio(const hev_tc_def *d, double tau_in, double w_in)
{
    const hev_table1d *k = &d->k_factor;
    if (w_in <= 1e-9)
        return 0.0;
    if (tau_in <= 0.0)
        return k->x[k->n - 1];
    double sr = 0.0;
    if (hev_tc_speed_ratio_from_c(d, w_in / sqrt(tau_in), &sr) != HEV_OK)
        return 0.0;
    return sr;
}

void hev_tc_state_init(hev_tc_state *st, double w_out)
{
    st->w_out = w_out;
}

hev_status hev_tc_step(const hev_tc_def *d, hev_tc_state *st, const hev_tc_input *in,
                       double dt, hev_tc_output *out)
{
    memset(out, 0, sizeof *out);
    if (!(dt > 0.0) || !isfinite(in->w_in) || !isfinite(in->tau_in) || !isfinite(in->j_in) ||
        !isfinite(st->w_out))
        return HEV_ERR_ARG;
    const double w_in = in->w_in, tau_in = in->tau_in;
    double s_r, tau_r, eta;
    if (in->lockup && !in->shifting) {
        out->mode = HEV_TC_LOCKED;
        s_r = 1.0; /* Eq. 3.72, locked */
        tau_r = 1.0;
        eta = tau_in * w_in >= 0.0 ? d->eta_locked : 1.0 / d->eta_locked;
        out->tau_pump = tau_in;
    } else {
        if (w_in >= d->w_coast && w_in > 1e-9) {
            out->mode = in->shifting ? HEV_TC_SHIFTING : HEV_TC_CONVERTING;
            /* Eq. 3.72: the turbine closes the slip no faster than k_w */
            double w_t = fmin(w_in, st->w_out + d->k_w * dt);
            s_r = hev_clamp(w_t / w_in, 0.0, 1.0);
        } else {
            out->mode = HEV_TC_COASTING;
            s_r = coast_speed_ratio(d, tau_in, w_in);
        }
        if (tau_in < 0.0) {
            /* reverse power flow: the stator freewheels, no multiplication;
               treated as a coupling at s_r = 1 (docs/transmission.md) */
            s_r = w_in > 1e-9 ? 1.0 : 0.0;
            tau_r = 1.0;
            eta = 1.0;
        } else {
            tau_r = hev_tc_torque_ratio(d, s_r);       /* Eq. 3.73 */
            eta = hev_table1d_eval(&d->eta, s_r);      /* calibratable factor */
        }
        out->tau_pump = hev_tc_pump_torque(d, w_in, s_r);
    }
    out->s_r = s_r;
    out->tau_r = tau_r;
    out->tau_out = tau_in * tau_r * eta;             /* Eq. 3.69 */
    out->w_out = w_in * s_r;                         /* Eq. 3.70 */
    out->j_out = in->j_in * tau_r * tau_r + d->j_tc; /* Eq. 3.71 */
    out->eta = s_r * tau_r * (out->mode == HEV_TC_LOCKED ? d->eta_locked : eta);
    out->p_loss = w_in * tau_in - out->w_out * out->tau_out;
    st->w_out = out->w_out;
    return HEV_OK;
}

struct pump_ctx {
    const hev_tc_def *d;
    double w_t, tau;
};

static double pump_residual(double w_p, void *ctx)
{
    const struct pump_ctx *p = ctx;
    double s = w_p > 0.0 ? p->w_t / w_p : 0.0;
    return hev_tc_pump_torque(p->d, w_p, s) - p->tau;
}

hev_status hev_tc_solve_pump_speed(const hev_tc_def *d, double w_turbine, double tau_pump,
                                   double *w_pump, double *s_r)
{
    if (!isfinite(w_turbine) || !isfinite(tau_pump) || w_turbine < 0.0 || !(tau_pump > 0.0))
        return HEV_ERR_ARG;
    struct pump_ctx p = {d, w_turbine, tau_pump};
    double lo = w_turbine;
    if (pump_residual(lo, &p) >= 0.0) { /* capacity at coupling already enough */
        *w_pump = lo;
        *s_r = lo > 0.0 ? 1.0 : 0.0;
        return HEV_OK;
    }
    double hi = lo + 10.0;
    int guard = 0;
    while (pump_residual(hi, &p) < 0.0) {
        hi = 2.0 * hi + 10.0;
        if (++guard > 60)
            return HEV_ERR_NUMERIC;
    }
    double w = 0.0;
    hev_status s = hev_root_brent(pump_residual, &p, lo, hi, 1e-10 * (1.0 + hi), 200, &w);
    if (s != HEV_OK)
        return s;
    *w_pump = w;
    *s_r = w > 0.0 ? w_turbine / w : 0.0;
    return HEV_OK;
}

double hev_tc_gain(const hev_tc_def *tc, double s)
{
    return hev_tc_torque_ratio(tc, s) * hev_table1d_eval(&tc->eta, s);
}

/* K(s) and gain(s) = hev_tc_k_factor(tc, s), hev_tc_gain(tc, s), bit for
** bit, with the speed-ratio axis located once when the tables share it. */
static void tc_k_gain(const hev_tc_def *tc, double s, double *k, double *gain)
{
    const hev_table1d *ts[3] = {&tc->k_factor, &tc->torque_ratio, &tc->eta};
    double v[3];
    hev_table1d_eval_many(ts, 3, s, v);
    *k = v[0];
    *gain = v[1] * v[2];
}

/* The steady balance F(s) = gain(s) w_t^2 - tau_t s^2 K(s)^2 (zero where
** the converter passes tau_t at w_t): positive at s = 0, falling in s, and
** free of the 1/s^2 of the turbine-torque form at stall. */
struct steady_ctx {
    const hev_tc_def *tc;
    double w2, tau;
};

static double steady_residual(double s, void *vctx)
{
    const struct steady_ctx *c = vctx;
    double k, g;
    tc_k_gain(c->tc, s, &k, &g);
    return g * c->w2 - c->tau * s * s * k * k;
}

/*
** Newton's method for F (steady_residual) on the capacity table's segment
** lo, [a, b] inside it, where every table is linear when the three share
** the axis (or are constants): F(s) = tr(s) eta(s) w^2 - tau s^2 K(s)^2 is a polynomial, so
** Newton from the secant point converges in three or four steps. A step
** that leaves the bracket is a bisection. False when the tables do not
** share the segment (Brent then).
*/
static bool steady_newton(const hev_tc_def *tc, int lo, const struct steady_ctx *c, double a,
                          double b, double fa, double fb, double *root)
{
    const hev_table1d *ts[3] = {&tc->k_factor, &tc->torque_ratio, &tc->eta};
    const double x0 = ts[0]->x[lo], x1 = ts[0]->x[lo + 1];
    double y0[3], dy[3];
    for (int i = 0; i < 3; ++i) {
        const hev_table1d *t = ts[i];
        if (t->n == 1) { /* a constant */
            dy[i] = 0.0;
            y0[i] = t->y[0];
            continue;
        }
        if (t->n != ts[0]->n || t->x[lo] != x0 || t->x[lo + 1] != x1)
            return false;
        dy[i] = (t->y[lo + 1] - t->y[lo]) / (x1 - x0);
        y0[i] = t->y[lo];
    }
    if (!(fb <= 0.0))
        return false;
    double s = a + (b - a) * fa / (fa - fb);
    for (int it = 0; it < 40; ++it) {
        const double u = s - x0;
        const double k = y0[0] + dy[0] * u, tr = y0[1] + dy[1] * u, e = y0[2] + dy[2] * u;
        const double f = tr * e * c->w2 - c->tau * s * s * k * k;
        const double df = (dy[1] * e + tr * dy[2]) * c->w2 -
                          c->tau * (2.0 * s * k * k + 2.0 * s * s * k * dy[0]);
        if (f > 0.0)
            a = s;
        else
            b = s;
        const double step = df < 0.0 ? f / df : 0.0;
        if (f == 0.0 || (df < 0.0 && fabs(step) <= 4e-16 * s) || b - a <= 4e-16 * b) {
            *root = s;
            return true;
        }
        double next = s - step;
        if (!(df < 0.0 && next > a && next < b))
            next = 0.5 * (a + b);
        s = next;
    }
    *root = s;
    return true;
}

/*
** The speed ratio in (0, smax) at which F (steady_residual) changes sign:
** the capacity table's break points bracket it by bisection over the
** indices (a handful of evaluations), then Newton's method on the one
** segment, where every table is linear (Brent's where the tables' axes
** differ), to the last bits. The old plain
** bisection of [1e-6, smax] took 48 evaluations; the root differs from its
** midpoint by its 2^-48 width (~1e-15 relative). Never below 1e-6.
*/
static double steady_ratio(const hev_tc_def *tc, double w_t, double tau_t, double smax,
                           int *seg)
{
    struct steady_ctx c = {tc, w_t * w_t, tau_t};
    const double *x = tc->k_factor.x;
    int lo = 0, hi = tc->k_factor.n - 1; /* F(x[lo]) > 0 >= F(min(x[hi], smax)) */
    while (hi > 0 && x[hi - 1] >= smax)
        --hi;
    const int h = seg ? *seg : -1, hi0 = hi;
    /* F at x[lo] and x[hi] once evaluated (NaN: not yet): a pure function,
    ** so the bracket's ends are not evaluated twice */
    double f_lo = NAN, f_hi = NAN;
    if (tc->seg_monotone && h >= 0 && h < hi0) {
        const double r0 = h == 0 ? NAN : steady_residual(x[h], &c);
        if (h == 0 || r0 > 0.0) {
            const double r1 = h + 1 == hi0 ? NAN : steady_residual(x[h + 1], &c);
            if (h + 1 == hi0 || !(r1 > 0.0)) {
                lo = h; /* F falls along x: the bisection below ends on this segment too */
                hi = h + 1;
                f_lo = r0;
                f_hi = r1;
            }
        }
    }
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        const double r = steady_residual(x[mid], &c);
        if (r > 0.0) {
            lo = mid;
            f_lo = r;
        } else {
            hi = mid;
            f_hi = r;
        }
    }
    if (seg)
        *seg = lo;
    const double a = x[lo] > 1e-6 ? x[lo] : 1e-6;
    const double b = x[hi] < smax ? x[hi] : smax;
    const double fa = a == x[lo] && !isnan(f_lo) ? f_lo : steady_residual(a, &c);
    if (!(fa > 0.0))
        return a;
    double s = b;
    const double fb = b == x[hi] && !isnan(f_hi) ? f_hi : steady_residual(b, &c);
    if (!steady_newton(tc, lo, &c, a, b, fa, fb, &s) &&
        hev_root_brent(steady_residual, &c, a, b, 1e-15, 100, &s) != HEV_OK)
        s = b;
    return s;
}

void hev_tc_steady_seg(const hev_tc_def *tc, double w_t, double tau_t, double *w_p,
                       double *tau_p, double *s_out, int *seg)
{
    double smax = tc->k_factor.x[tc->k_factor.n - 1];
    if (smax > 1.0)
        smax = 1.0;
    if (w_t <= 0.0) { /* stall */
        *s_out = 0.0;
        *tau_p = tau_t / hev_tc_gain(tc, 0.0);
        *w_p = hev_tc_k_factor(tc, 0.0) * sqrt(*tau_p);
        if (seg)
            *seg = -1;
        return;
    }
    /* turbine torque at ratio s: gain(s) * (w_t/(s K(s)))^2, falling in s */
    double k_s, g_s;
    if (tc->prepared && tc->prep_smax == smax) {
        k_s = tc->prep_k; /* tc_k_gain(tc, smax), hev_tc_def_prepare's */
        g_s = tc->prep_gain;
    } else {
        tc_k_gain(tc, smax, &k_s, &g_s);
    }
    const double kt = w_t / (smax * k_s);
    /* lighter than the converter's coupling point can slip: coupled */
    const bool coupled = g_s * kt * kt >= tau_t;
    if (coupled && seg)
        *seg = -1;
    const double s = coupled ? smax : steady_ratio(tc, w_t, tau_t, smax, seg);
    *s_out = s;
    *w_p = w_t / s;
    *tau_p = tau_t / hev_tc_gain(tc, s);
}

void hev_tc_steady(const hev_tc_def *tc, double w_t, double tau_t, double *w_p, double *tau_p,
                   double *s_out)
{
    hev_tc_steady_seg(tc, w_t, tau_t, w_p, tau_p, s_out, NULL);
}

void hev_tc_def_prepare(hev_tc_def *tc)
{
    double smax = tc->k_factor.x[tc->k_factor.n - 1];
    if (smax > 1.0)
        smax = 1.0;
    tc->prep_smax = smax;
    tc_k_gain(tc, smax, &tc->prep_k, &tc->prep_gain);
    /* the residual at the breakpoints, gain_i w^2 - tau s_i^2 K_i^2, falls in
    ** i for every w^2, tau >= 0 when gain_i does not rise and s_i, K_i >= 0
    ** do not fall (each rounded product and the difference are monotone) */
    bool mono = tc->k_factor.x[0] >= 0.0;
    double k_prev = 0.0, g_prev = 0.0;
    for (int i = 0; mono && i < tc->k_factor.n; ++i) {
        double k, g;
        tc_k_gain(tc, tc->k_factor.x[i], &k, &g);
        mono = k >= 0.0 && (i == 0 || (k >= k_prev && g <= g_prev));
        k_prev = k;
        g_prev = g;
    }
    tc->seg_monotone = mono;
    tc->prepared = true;
}
