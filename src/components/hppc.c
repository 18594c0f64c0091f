/* hppc.c - HPPC test (seed Fig. 3.20): profile, run, identification (see hppc.h);
** records are read and written as CSV in io/hppc_io.c. */
#include "hevsim/hppc.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/table.h"

/* ---- test definition ----------------------------------------------------- */

hev_hppc_def hev_hppc_def_default(void)
{
    hev_hppc_def d;
    d.capacity_ah = 4.4; /* Table 3.3 pack */
    d.soc_start = 1.0;
    d.soc_end = 0.0;
    d.soc_step = 0.1;
    d.initial_rest = 60.0;
    d.dis_c_rate = 5.0; /* Fig. 3.20: 5-10C, 10-20 s */
    d.dis_duration = 10.0;
    d.pulse_rest = 40.0; /* Fig. 3.20: 40-60 s */
    d.chg_c_rate = 5.0;
    d.chg_duration = 10.0;
    d.step_c_rate = 1.0;   /* Fig. 3.20: 1C discharge to the next SOC */
    d.long_rest = 3600.0;  /* Fig. 3.20: 1 or 2 h rest */
    return d;
}

static int n_levels_of(const hev_hppc_def *d)
{
    return (int)lround((d->soc_start - d->soc_end) / d->soc_step) + 1;
}

hev_status hev_hppc_def_validate(const hev_hppc_def *d, hev_error *err)
{
#define REQ(cond, field, ...)                                                    \
    do {                                                                         \
        if (!(cond))                                                             \
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, field, __VA_ARGS__); \
    } while (0)
    REQ(isfinite(d->capacity_ah) && d->capacity_ah > 0, "capacity_ah", "must be > 0");
    REQ(d->soc_start >= 0 && d->soc_start <= 1, "soc_start", "must be in [0, 1]");
    REQ(d->soc_end >= 0 && d->soc_end <= d->soc_start, "soc_end",
        "must be in [0, soc_start]");
    REQ(isfinite(d->soc_step) && d->soc_step > 0 && d->soc_step <= 1, "soc_step",
        "must be in (0, 1]");
    double nl = (d->soc_start - d->soc_end) / d->soc_step;
    REQ(fabs(nl - round(nl)) < 1e-6, "soc_step",
        "soc_start - soc_end (%g) is not a whole number of steps of %g",
        d->soc_start - d->soc_end, d->soc_step);
    REQ(n_levels_of(d) <= 255, "soc_step", "more than 255 SOC levels");
    REQ(isfinite(d->dis_c_rate) && d->dis_c_rate > 0, "dis_c_rate", "must be > 0");
    REQ(isfinite(d->chg_c_rate) && d->chg_c_rate > 0, "chg_c_rate", "must be > 0");
    REQ(isfinite(d->step_c_rate) && d->step_c_rate > 0, "step_c_rate", "must be > 0");
    REQ(isfinite(d->dis_duration) && d->dis_duration > 0, "dis_duration", "must be > 0");
    REQ(isfinite(d->chg_duration) && d->chg_duration > 0, "chg_duration", "must be > 0");
    REQ(isfinite(d->pulse_rest) && d->pulse_rest > 0, "pulse_rest", "must be > 0");
    REQ(isfinite(d->initial_rest) && d->initial_rest >= 0, "initial_rest", "must be >= 0");
    REQ(isfinite(d->long_rest) && d->long_rest > 0, "long_rest", "must be > 0");
#undef REQ
    return HEV_OK;
}

/* ---- profile ------------------------------------------------------------- */

static long steps_of(double duration, double dt)
{
    return lround(duration / dt);
}

void hev_hppc_profile_free(hev_hppc_profile *p)
{
    if (!p)
        return;
    free(p->t);
    free(p->current);
    free(p->phase);
    free(p->level);
    memset(p, 0, sizeof *p);
}

hev_status hev_hppc_profile_make(const hev_hppc_def *d, double dt, hev_hppc_profile *p,
                                 hev_error *err)
{
    memset(p, 0, sizeof *p);
    hev_status s = hev_hppc_def_validate(d, err);
    if (s != HEV_OK)
        return s;
    if (!(isfinite(dt) && dt > 0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dt", "must be > 0");
    const long n_init = steps_of(d->initial_rest, dt);
    const long n_dis = steps_of(d->dis_duration, dt);
    const long n_chg = steps_of(d->chg_duration, dt);
    const long n_rest = steps_of(d->pulse_rest, dt);
    const long n_step = steps_of(d->soc_step * 3600.0 / d->step_c_rate, dt);
    const long n_long = steps_of(d->long_rest, dt);
    if (n_dis < 2 || n_chg < 2 || n_rest < 1 || n_step < 1 || n_long < 1)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dt",
                             "dt = %g s is too coarse for the test's phases", dt);
    const int nl = n_levels_of(d);
    const long per_level = n_dis + n_rest + n_chg + n_rest;
    const long total = n_init + nl * per_level + (nl - 1) * (n_step + n_long);
    if (total > 200000000L)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dt",
                             "dt = %g s gives %ld steps (too many)", dt, total);
    const double i_dis = -d->dis_c_rate * d->capacity_ah;
    const double i_chg = d->chg_c_rate * d->capacity_ah;
    /* Eq. 3.43 with eta = 1: the SOC-step discharge also removes whatever
    ** net charge the pulses left, so that the rest points sit exactly
    ** soc_step apart. */
    const double q_step = d->soc_step * d->capacity_ah * 3600.0;  /* C */
    const double q_pulses = (i_dis * (double)n_dis + i_chg * (double)n_chg) * dt; /* C, signed */
    const double i_step = -(q_step + q_pulses) / ((double)n_step * dt);
    if (!(i_step < 0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "chg_c_rate",
                             "charge pulses exceed the SOC step");
    size_t n = (size_t)total;
    p->t = malloc(n * sizeof *p->t);
    p->current = malloc(n * sizeof *p->current);
    p->phase = malloc(n);
    p->level = malloc(n);
    if (!p->t || !p->current || !p->phase || !p->level) {
        hev_hppc_profile_free(p);
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "profile of %zu steps", n);
    }
    p->n = (int)total;
    p->dt = dt;
    p->n_levels = nl;
    p->step_current = -i_step;
    long k = 0;
#define FILL(count, cur, ph, lv)                                                 \
    for (long j_ = 0; j_ < (count); ++j_, ++k) {                                 \
        p->t[k] = (double)k * dt;                                                \
        p->current[k] = (cur);                                                   \
        p->phase[k] = (unsigned char)(ph);                                       \
        p->level[k] = (unsigned char)(lv);                                       \
    }
    FILL(n_init, 0.0, HEV_HPPC_INITIAL_REST, 0);
    for (int lv = 0; lv < nl; ++lv) {
        FILL(n_dis, i_dis, HEV_HPPC_DIS_PULSE, lv);
        FILL(n_rest, 0.0, HEV_HPPC_PULSE_REST, lv);
        FILL(n_chg, i_chg, HEV_HPPC_CHG_PULSE, lv);
        FILL(n_rest, 0.0, HEV_HPPC_POST_REST, lv);
        if (lv + 1 < nl) {
            FILL(n_step, i_step, HEV_HPPC_SOC_STEP, lv);
            FILL(n_long, 0.0, HEV_HPPC_LONG_REST, lv + 1);
        }
    }
#undef FILL
    return HEV_OK;
}

/* ---- records ------------------------------------------------------------- */

void hev_hppc_record_free(hev_hppc_record *r)
{
    if (!r)
        return;
    free(r->t);
    free(r->current);
    free(r->voltage);
    memset(r, 0, sizeof *r);
}

static hev_status record_alloc(hev_hppc_record *r, size_t n)
{
    memset(r, 0, sizeof *r);
    r->t = malloc(n * sizeof *r->t);
    r->current = malloc(n * sizeof *r->current);
    r->voltage = malloc(n * sizeof *r->voltage);
    if (!r->t || !r->current || !r->voltage) {
        hev_hppc_record_free(r);
        return HEV_ERR_NOMEM;
    }
    return HEV_OK;
}

/* ---- exponential fit ----------------------------------------------------- */

/* Least squares of y ~ a + b*e(s) for fixed tau; returns the residual sum. */
static double lin_fit(const double *s, const double *y, int n, double tau, double *a,
                      double *b)
{
    double me = 0, my = 0;
    for (int j = 0; j < n; ++j) {
        me += exp(-s[j] / tau);
        my += y[j];
    }
    me /= n;
    my /= n;
    double see = 0, sey = 0;
    for (int j = 0; j < n; ++j) {
        double de = exp(-s[j] / tau) - me;
        see += de * de;
        sey += de * (y[j] - my);
    }
    double bb = see > 0 ? sey / see : 0.0;
    double aa = my - bb * me;
    double ssr = 0;
    for (int j = 0; j < n; ++j) {
        double r = y[j] - aa - bb * exp(-s[j] / tau);
        ssr += r * r;
    }
    *a = aa;
    *b = bb;
    return ssr;
}

hev_status hev_hppc_fit_exp(const double *s, const double *y, int n, double tau_lo,
                            double tau_hi, double *a, double *b, double *tau, double *rms)
{
    if (n < 4 || !(tau_lo > 0) || !(tau_hi > tau_lo))
        return HEV_ERR_ARG;
    /* Coarse scan in log(tau), then golden-section search around the best. */
    enum { NSCAN = 97 };
    const double u0 = log(tau_lo), u1 = log(tau_hi);
    double best = HUGE_VAL;
    int ib = 0;
    double ta, tb;
    for (int i = 0; i < NSCAN; ++i) {
        double u = u0 + (u1 - u0) * i / (NSCAN - 1);
        double f = lin_fit(s, y, n, exp(u), &ta, &tb);
        if (f < best) {
            best = f;
            ib = i;
        }
    }
    double lo = u0 + (u1 - u0) * (ib > 0 ? ib - 1 : 0) / (NSCAN - 1);
    double hi = u0 + (u1 - u0) * (ib < NSCAN - 1 ? ib + 1 : NSCAN - 1) / (NSCAN - 1);
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = lin_fit(s, y, n, exp(x1), &ta, &tb);
    double f2 = lin_fit(s, y, n, exp(x2), &ta, &tb);
    for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
        if (f1 <= f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = lin_fit(s, y, n, exp(x1), &ta, &tb);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = lin_fit(s, y, n, exp(x2), &ta, &tb);
        }
    }
    double u = 0.5 * (lo + hi);
    double ssr = lin_fit(s, y, n, exp(u), a, b);
    *tau = exp(u);
    *rms = sqrt(ssr / n);
    if (u - u0 < 1e-6 * (u1 - u0) || u1 - u < 1e-6 * (u1 - u0))
        return HEV_ERR_NUMERIC; /* minimum on the search bound */
    return HEV_OK;
}

/* ---- identification ------------------------------------------------------ */

hev_hppc_ident_opts hev_hppc_ident_opts_default(double capacity_ah)
{
    hev_hppc_ident_opts o;
    o.capacity_ah = capacity_ah;
    o.soc_start = 1.0;
    o.coulombic_eff = 1.0;
    o.rest_current = 0.01 * capacity_ah;
    o.min_long_rest = 600.0;
    o.max_pulse = 120.0;
    o.refine_iter = 30;
    o.refine_tol = 1e-6;
    return o;
}

/* One run of rows [first, last] of the same class (-1, 0, +1). */
typedef struct seg {
    int first, last, cls;
} seg;

static int cls_of(double i, double rest)
{
    return i > rest ? 1 : (i < -rest ? -1 : 0);
}

static int cmp_point(const void *pa, const void *pb)
{
    const hev_hppc_point *a = pa, *b = pb;
    return (a->soc > b->soc) - (a->soc < b->soc);
}

/* Work arrays of one identification (n rows each) and the V_oc(SOC) table. */
typedef struct ident_work {
    double *soc;     /* SOC at each row (Eq. 3.43) */
    seg *segs;       /* runs of rows 1..n-1 of one class */
    int ns;          /* number of runs */
    int *lvl;        /* SOC point (index into res->p) each row belongs to */
    double *sv, *yv; /* one pulse's fit samples: time from its start, V - V_oc */
    hev_table1d ocv; /* V_oc(SOC) from the points, clamped outside */
} ident_work;

static void work_free(ident_work *w)
{
    free(w->soc);
    free(w->segs);
    free(w->sv);
    free(w->yv);
    free(w->lvl);
}

static bool work_alloc(ident_work *w, int n)
{
    w->soc = malloc((size_t)n * sizeof *w->soc);
    w->segs = malloc((size_t)n * sizeof *w->segs);
    w->sv = malloc((size_t)n * sizeof *w->sv);
    w->yv = malloc((size_t)n * sizeof *w->yv);
    w->lvl = malloc((size_t)n * sizeof *w->lvl);
    return w->soc && w->segs && w->sv && w->yv && w->lvl;
}

static hev_status check_ident_args(const hev_hppc_record *r, const hev_hppc_ident_opts *o,
                                   hev_error *err)
{
    if (!(o->capacity_ah > 0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "capacity_ah", "must be > 0");
    if (!(o->coulombic_eff > 0 && o->coulombic_eff <= 1))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "coulombic_eff",
                             "must be in (0, 1]");
    if (r->n < 2)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, NULL, "record has < 2 rows");
    return HEV_OK;
}

/* Eq. 3.43: coulomb counting; row k's current flowed over (t[k-1], t[k]]. */
static void count_soc(const hev_hppc_record *r, const hev_hppc_ident_opts *o, double *soc)
{
    soc[0] = o->soc_start;
    for (int k = 1; k < r->n; ++k) {
        double i = r->current[k];
        double eta = i > 0 ? o->coulombic_eff : 1.0;
        soc[k] = soc[k - 1] + eta * i * (r->t[k] - r->t[k - 1]) / (3600.0 * o->capacity_ah);
    }
}

/* Segments of rows 1..n-1 by class (rest, charge, discharge); row 0 belongs
** to the first rest. Returns their number. */
static int find_segments(const hev_hppc_record *r, const hev_hppc_ident_opts *o, seg *segs)
{
    int ns = 0;
    for (int k = 1; k < r->n; ++k) {
        int c = cls_of(r->current[k], o->rest_current);
        if (ns > 0 && segs[ns - 1].cls == c)
            segs[ns - 1].last = k;
        else
            segs[ns++] = (seg){k, k, c};
    }
    return ns;
}

/*
** OCV points: end of the initial rest (the record starts rested) and of
** every rest at least min_long_rest long, each with its SOC and voltage;
** marks every row with the point of the rest it follows (w->lvl).
*/
static hev_status find_ocv_points(const hev_hppc_record *r, const hev_hppc_ident_opts *o,
                                  ident_work *w, hev_hppc_result *res, hev_error *err)
{
    const seg *segs = w->segs;
    const int ns = w->ns;
    int np = 0;
    int ocv_row_first = 0;
    if (ns > 0 && segs[0].cls == 0)
        ocv_row_first = segs[0].last;
    res->p[np].soc = w->soc[ocv_row_first];
    res->p[np].v_oc = r->voltage[ocv_row_first];
    for (int k = 0; k <= ocv_row_first; ++k)
        w->lvl[k] = 0;
    ++np;
    int cur_level = 0;
    for (int i = 0; i < ns; ++i) {
        const seg *g = &segs[i];
        for (int k = g->first; k <= g->last; ++k)
            w->lvl[k] = cur_level;
        if (g->last <= ocv_row_first)
            continue;
        double dur = r->t[g->last] - r->t[g->first - 1];
        if (g->cls == 0 && dur >= o->min_long_rest) {
            if (np >= HEV_HPPC_MAX_POINTS)
                return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, NULL,
                                     "more than %d OCV rests", HEV_HPPC_MAX_POINTS);
            res->p[np].soc = w->soc[g->last];
            res->p[np].v_oc = r->voltage[g->last];
            cur_level = np++;
            for (int k = g->first; k <= g->last; ++k)
                w->lvl[k] = cur_level;
        }
    }
    res->n = np;
    return HEV_OK;
}

/* V_oc(SOC) table from the points (sorted copy; clamped outside). */
static hev_status build_ocv_table(const hev_hppc_result *res, hev_table1d *ocv,
                                  hev_error *err)
{
    const int np = res->n;
    hev_hppc_point tmp[HEV_HPPC_MAX_POINTS];
    memcpy(tmp, res->p, (size_t)np * sizeof tmp[0]);
    qsort(tmp, (size_t)np, sizeof tmp[0], cmp_point);
    ocv->n = 0;
    ocv->rule = HEV_OOR_CLAMP;
    for (int i = 0; i < np; ++i) {
        if (ocv->n > 0 && !(tmp[i].soc > ocv->x[ocv->n - 1] + 1e-9))
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, NULL,
                                 "two OCV rests at the same SOC %.4f", tmp[i].soc);
        ocv->x[ocv->n] = tmp[i].soc;
        ocv->y[ocv->n] = tmp[i].v_oc;
        ++ocv->n;
    }
    return HEV_OK;
}

/* Stores one pulse's parameters on the point's charge or discharge side. */
static void set_pulse(hev_hppc_point *pt, int cls, double r_ohm, double r_dyn, double c_dyn,
                      double tau, double rms)
{
    if (cls > 0) {
        pt->r_ohm_chg = r_ohm;
        pt->r_dyn_chg = r_dyn;
        pt->c_dyn_chg = c_dyn;
        pt->tau_chg = tau;
        pt->rms_chg = rms;
        pt->has_chg = true;
    } else {
        pt->r_ohm_dis = r_ohm;
        pt->r_dyn_dis = r_dyn;
        pt->c_dyn_dis = c_dyn;
        pt->tau_dis = tau;
        pt->rms_dis = rms;
        pt->has_dis = true;
    }
}

/*
** Fits the pulse g (rows g->first..g->last, after the rest ending at row
** k0): its mean current, V - V_oc(SOC) against the time from t[k0] fitted
** as a + b*exp(-s/tau), then R_ohm, R_dyn, C_dyn into pt.
*/
static hev_status fit_pulse(const hev_hppc_record *r, ident_work *w, const seg *g, int k0,
                            hev_hppc_point *pt, hev_error *err)
{
    const double *soc = w->soc;
    int m = 0;
    double isum = 0;
    for (int k = g->first; k <= g->last; ++k)
        isum += r->current[k];
    const double cur = isum / (g->last - g->first + 1);
    for (int k = g->first; k <= g->last; ++k, ++m) {
        w->sv[m] = r->t[k] - r->t[k0];
        w->yv[m] = r->voltage[k] - hev_table1d_eval(&w->ocv, soc[k]);
    }
    double a, b, tau, rms;
    hev_status fs = hev_hppc_fit_exp(w->sv, w->yv, m, 0.05 * w->sv[0], 1000.0 * w->sv[m - 1],
                                     &a, &b, &tau, &rms);
    if (fs != HEV_OK)
        return hev_error_set(err, HEV_ERR_NUMERIC, NULL, 0, 0, NULL,
                             "%s pulse at t = %g s: no exponential relaxation found "
                             "(%d samples)", g->cls > 0 ? "charge" : "discharge", r->t[k0], m);
    const double vdyn0 = r->voltage[k0] - hev_table1d_eval(&w->ocv, soc[k0]);
    const double r_ohm = (a + b - vdyn0) / cur; /* Eq. 3.39: jump at t0 */
    const double r_dyn = a / cur - r_ohm;       /* Eq. 3.41 steady state */
    const double c_dyn = tau / r_dyn;
    set_pulse(pt, g->cls, r_ohm, r_dyn, c_dyn, tau, rms);
    return HEV_OK;
}

/* Pulses: short constant-sign segments right after a rest; the first pulse
** of each sign per point is fitted. */
static hev_status fit_pulses(const hev_hppc_record *r, const hev_hppc_ident_opts *o,
                             ident_work *w, hev_hppc_result *res, hev_error *err)
{
    for (int i = 1; i < w->ns; ++i) {
        const seg *g = &w->segs[i];
        if (g->cls == 0 || w->segs[i - 1].cls != 0)
            continue;
        const int k0 = g->first - 1; /* last rest row: the pulse starts at t[k0] */
        double dur = r->t[g->last] - r->t[k0];
        if (dur > o->max_pulse)
            continue;
        hev_hppc_point *pt = &res->p[w->lvl[k0]];
        if ((g->cls > 0 && pt->has_chg) || (g->cls < 0 && pt->has_dis))
            continue; /* first pulse of each sign per level */
        hev_status st = fit_pulse(r, w, g, k0, pt, err);
        if (st != HEV_OK)
            return st;
    }
    return HEV_OK;
}

/* The direct fits (hppc.h): SOC, segments, OCV points and table, pulses. */
static hev_status identify_direct(const hev_hppc_record *r, const hev_hppc_ident_opts *o,
                                  hev_hppc_result *res, hev_error *err)
{
    memset(res, 0, sizeof *res);
    hev_status st = check_ident_args(r, o, err);
    if (st != HEV_OK)
        return st;
    res->capacity_ah = o->capacity_ah;
    ident_work w = {0};
    if (!work_alloc(&w, r->n)) {
        st = hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "out of memory");
        goto done;
    }
    count_soc(r, o, w.soc);
    w.ns = find_segments(r, o, w.segs);
    if ((st = find_ocv_points(r, o, &w, res, err)) != HEV_OK)
        goto done;
    if ((st = build_ocv_table(res, &w.ocv, err)) != HEV_OK)
        goto done;
    if ((st = fit_pulses(r, o, &w, res, err)) != HEV_OK)
        goto done;
    qsort(res->p, (size_t)res->n, sizeof res->p[0], cmp_point);
done:
    work_free(&w);
    return st;
}

/* ---- drift correction ---------------------------------------------------- */

hev_status hev_hppc_result_to_battery_def(const hev_hppc_result *res, double eta,
                                          double temp_k, hev_battery_def *def, hev_error *err)
{
    hev_battery_def d = hev_battery_def_default();
    snprintf(d.name, sizeof d.name, "hppc identified");
    const int n = res->n;
    if (n < 1 || n > HEV_TABLE2D_MAX)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, NULL,
                             "%d SOC points (1..%d supported)", n, HEV_TABLE2D_MAX);
    double x[HEV_TABLE2D_MAX], y[1] = {temp_k}, z[7][HEV_TABLE2D_MAX];
    for (int i = 0; i < n; ++i) {
        const hev_hppc_point *p = &res->p[i];
        x[i] = p->soc;
        z[0][i] = p->v_oc;
        z[1][i] = p->r_ohm_chg;
        z[2][i] = p->r_ohm_dis;
        z[3][i] = p->r_dyn_chg;
        z[4][i] = p->r_dyn_dis;
        z[5][i] = p->c_dyn_chg;
        z[6][i] = p->c_dyn_dis;
    }
    hev_table2d *t[7] = {&d.v_oc_chg, &d.r_ohm_chg, &d.r_ohm_dis, &d.r_dyn_chg,
                         &d.r_dyn_dis, &d.c_dyn_chg, &d.c_dyn_dis};
    for (int k = 0; k < 7; ++k) {
        hev_status s = hev_table2d_init(t[k], n, x, 1, y, z[k], NULL, HEV_OOR_CLAMP,
                                        HEV_OOR_CLAMP, "hppc", err);
        if (s != HEV_OK)
            return s;
    }
    d.v_oc_dis = d.v_oc_chg;
    hev_table2d_constant(&d.eta_chg, eta);
    d.capacity_ah = res->capacity_ah;
    d.n_series = 1;
    d.n_parallel = 1;
    d.v_cell_min = 0.0;
    d.v_cell_max = 1e6;
    d.i_cell_max_chg = 1e9;
    d.i_cell_max_dis = 1e9;
    d.soc_min = 0.0;
    d.soc_max = 1.0;
    d.t_coolant = temp_k;
    d.h_bat = 0.0;
    d.d_entropy = 0.0;
    hev_status s = hev_battery_def_validate(&d, err);
    if (s == HEV_OK)
        *def = d;
    return s;
}

/* The six dynamic parameters of a point, by index. */
static double *dyn_param(hev_hppc_point *p, int k)
{
    double *v[6] = {&p->r_ohm_chg, &p->r_ohm_dis, &p->r_dyn_chg,
                    &p->r_dyn_dis, &p->c_dyn_chg, &p->c_dyn_dis};
    return v[k];
}

hev_status hev_hppc_identify(const hev_hppc_record *r, const hev_hppc_ident_opts *o,
                             hev_hppc_result *res, hev_error *err)
{
    hev_status s = identify_direct(r, o, res, err);
    if (s != HEV_OK || o->refine_iter <= 0)
        return s;
    /* Drift correction needs both pulses at every point and a physical
    ** (positive) first estimate to build the replay model from. */
    for (int i = 0; i < res->n; ++i) {
        if (!res->p[i].has_chg || !res->p[i].has_dis)
            return HEV_OK;
        for (int k = 0; k < 6; ++k)
            if (!(*dyn_param(&res->p[i], k) > 0))
                return HEV_OK;
    }
    hev_hppc_result *data = malloc(sizeof *data);
    hev_hppc_result *sim = malloc(sizeof *sim);
    hev_battery_def *def = malloc(sizeof *def);
    hev_hppc_record rep = {0, NULL, NULL, NULL};
    if (!data || !sim || !def || record_alloc(&rep, (size_t)r->n) != HEV_OK) {
        s = hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "out of memory");
        goto done;
    }
    *data = *res;
    rep.n = r->n;
    memcpy(rep.t, r->t, (size_t)r->n * sizeof *rep.t);
    memcpy(rep.current, r->current, (size_t)r->n * sizeof *rep.current);
    const double temp_k = 298.15; /* single-temperature tables: any value */
    for (int it = 0; it < o->refine_iter; ++it) {
        if ((s = hev_hppc_result_to_battery_def(res, o->coulombic_eff, temp_k, def, err)))
            goto done;
        /* Replay the record's current (row k's current over (t[k-1], t[k]]). */
        hev_battery_state st = hev_battery_state_init(o->soc_start, temp_k);
        rep.voltage[0] = hev_battery_voltage(def, &st, 0.0);
        for (int k = 1; k < r->n; ++k) {
            hev_store_out out;
            if ((s = hev_battery_step_current(def, &st, r->current[k], r->t[k] - r->t[k - 1],
                                              &out))) {
                s = hev_error_set(err, s, NULL, 0, 0, NULL, "replay failed at t = %g s",
                                  r->t[k]);
                goto done;
            }
            rep.voltage[k] = hev_battery_voltage(def, &st, r->current[k]);
        }
        if ((s = identify_direct(&rep, o, sim, err)))
            goto done;
        if (sim->n != res->n) {
            s = hev_error_set(err, HEV_ERR_NUMERIC, NULL, 0, 0, NULL,
                              "drift correction: replay gave %d points, data %d", sim->n,
                              res->n);
            goto done;
        }
        /* p <- p + (direct(data) - direct(replay)); halve a step that would
        ** make a parameter non-positive. */
        double change = 0;
        for (int i = 0; i < res->n; ++i)
            for (int k = 0; k < 6; ++k) {
                double *pv = dyn_param(&res->p[i], k);
                double dv = *dyn_param(&data->p[i], k) - *dyn_param(&sim->p[i], k);
                while (*pv + dv <= 0.5 * *pv)
                    dv *= 0.5;
                *pv += dv;
                change = fmax(change, fabs(dv) / *pv);
            }
        for (int i = 0; i < res->n; ++i) {
            hev_hppc_point *p = &res->p[i];
            p->tau_chg = p->r_dyn_chg * p->c_dyn_chg;
            p->tau_dis = p->r_dyn_dis * p->c_dyn_dis;
        }
        res->refine_done = it + 1;
        res->refine_change = change;
        if (change < o->refine_tol)
            break;
    }
done:
    free(data);
    free(sim);
    free(def);
    hev_hppc_record_free(&rep);
    return s;
}

/* ---- running the test on a pack ------------------------------------------ */

hev_status hev_hppc_run(const hev_battery_def *def, const hev_battery_state *state0,
                        const hev_hppc_profile *prof, hev_hppc_record *rec, hev_error *err)
{
    hev_status s = hev_battery_def_validate(def, err);
    if (s != HEV_OK)
        return s;
    if (record_alloc(rec, (size_t)prof->n + 1) != HEV_OK)
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "record of %d rows",
                             prof->n + 1);
    rec->n = prof->n + 1;
    hev_battery_state st = *state0;
    rec->t[0] = 0.0;
    rec->current[0] = 0.0;
    rec->voltage[0] = hev_battery_voltage(def, &st, 0.0);
    for (int k = 0; k < prof->n; ++k) {
        hev_store_out out;
        const double cur = prof->current[k];
        s = hev_battery_step_current(def, &st, cur, prof->dt, &out);
        if (s != HEV_OK) {
            hev_hppc_record_free(rec);
            return hev_error_set(err, s, NULL, 0, 0, NULL, "battery step failed at t = %g s",
                                 prof->t[k]);
        }
        /* Row k+1: the voltage at t_{k+1} with the step's current still
        ** flowing, V_oc(SOC) + I*R_ohm(SOC) + V_dyn at the step's end
        ** (Eq. 3.37) - the record convention of hppc.h. */
        rec->t[k + 1] = (double)(k + 1) * prof->dt;
        rec->current[k + 1] = cur;
        rec->voltage[k + 1] = hev_battery_voltage(def, &st, cur);
    }
    return HEV_OK;
}

/* Writing the identified table as a battery file (hev_hppc_write_battery_yaml)
** is io/hppc_io.c's, with the YAML emitter. */
