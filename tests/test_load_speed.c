/*
** test_load_speed.c - the load-time shortcuts (docs/performance.md, "Loading
** (us_load)") give exactly the results of the plain evaluations they replace:
**   - hev_table_axis_at + hev_table2d_lookup_at (and hev_table2d_lookup_rising
**     down a column) = hev_table2d_lookup, for
**     rising queries walked from the previous interval, for stale or bad
**     hints, outside the breakpoints and on infeasible cells;
**   - hev_engine_operating_line = the plain search its header describes (every
**     power level against every candidate speed through hev_engine_fuel_rate,
**     then the feasibility pass), written out here independently, for every
**     shipped engine and for map variants (torque axis, extrapolation);
**   - hev_engine_curve_best_efficiency = the best hev_engine_brake_efficiency
**     on the max-torque curve over the same speeds, taken one by one;
**   - hev_table1d_eval_from = hev_table1d_eval for rising and other queries;
**   - a YAML number (hev_cfg_node_num, its digits-only fast path) = strtod
**     of its text, bit for bit, and the same texts refused as before
**     (signs alone, hex, inf, tiny, trailing junk);
**   - the YAML guard's 8-byte ASCII step: every byte value at every offset
**     of a line (so at each place in a word and in the byte-wise tail) is
**     accepted or refused, at its column, as YAML's printable set says;
**   - the motor's loss fit (hev_motor_def_prepare) = the plain non-negative
**     least squares motor.h describes, each of the 15 subsets of free
**     coefficients with its normal equations summed point by point and
**     solved by Gaussian elimination, written out here, for every shipped
**     motor and the default one, both quadrants;
**   - hev_cycle_epa_band_series = hev_cycle_epa_band at each time, for the
**     shipped cycles at the steps runs use and for a made-up trace with
**     uneven samples, times before and past its span and a zero step.
** "Exactly" is bit for bit.
*/
#include "hev_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/engine.h"
#include "hevsim/motor.h"
#include "hevsim/table.h"
#include "io/cfg.h"
#include "io/yaml_guard.h"

static bool same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* ---- table location helpers ------------------------------------------------ */

/* a deterministic pseudo-random number in [0, 1) */
static double rnd(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return (double)((*s >> 8) & 0xffffu) / 65536.0;
}

static void fill_table(hev_table2d *t, unsigned *s, hev_oor xr, hev_oor yr)
{
    memset(t, 0, sizeof *t);
    t->nx = 7;
    t->ny = 5;
    for (int i = 0; i < t->nx; ++i)
        t->x[i] = i == 0 ? -1.0 : t->x[i - 1] + 0.2 + rnd(s);
    for (int j = 0; j < t->ny; ++j)
        t->y[j] = j == 0 ? 10.0 : t->y[j - 1] + 1.0 + 3.0 * rnd(s);
    for (int i = 0; i < t->nx; ++i)
        for (int j = 0; j < t->ny; ++j) {
            t->infeasible[i][j] = rnd(s) < 0.15;
            t->n_infeasible += t->infeasible[i][j];
            t->z[i][j] = t->infeasible[i][j] ? 0.0 : 5.0 * rnd(s) - 1.0;
        }
    t->x_rule = xr;
    t->y_rule = yr;
}

/* One query both ways: same flags, same value. */
static void check_at(const hev_table2d *t, double x, double y, int hint)
{
    double z0 = 0.0, z1 = 0.0;
    const unsigned f0 = hev_table2d_lookup(t, x, y, &z0);
    const hev_table_at ax = hev_table_axis_at(t->x, t->nx, x, t->x_rule, hint);
    const hev_table_at ay = hev_table_axis_at(t->y, t->ny, y, t->y_rule, -1);
    const unsigned f1 = hev_table2d_lookup_at(t, ax, ay, &z1);
    if (f0 != f1 || !same_bits(z0, z1))
        fail_msg("at (%.17g, %.17g) hint %d: lookup %u %.17g, lookup_at %u %.17g", x, y,
                 hint, f0, z0, f1, z1);
}

static void axis_at_equals_lookup(void **state)
{
    (void)state;
    unsigned s = 12345u;
    const hev_oor rules[2] = {HEV_OOR_CLAMP, HEV_OOR_EXTRAPOLATE};
    hev_table2d *t = malloc(sizeof *t);
    assert_non_null(t);
    for (int r = 0; r < 4; ++r) {
        fill_table(t, &s, rules[r & 1], rules[r >> 1]);
        const double x0 = t->x[0] - 1.0, x1 = t->x[t->nx - 1] + 1.0;
        for (int col = 0; col < 12; ++col) {
            const double y = t->y[0] - 2.0 + (t->y[t->ny - 1] - t->y[0] + 4.0) * rnd(&s);
            /* rising x from below the range to above it, walked from the
            ** last interval as the engine's operating line does */
            int hint = -1;
            for (int k = 0; k <= 400; ++k) {
                const double x = x0 + (x1 - x0) * k / 400.0;
                check_at(t, x, y, hint);
                hint = hev_table_axis_at(t->x, t->nx, x, t->x_rule, hint).lo;
            }
            /* the same rising queries as one column */
            double xs[64], zs[64];
            unsigned fl[64];
            for (int k = 0; k < 64; ++k)
                xs[k] = x0 + (x1 - x0) * k / 63.0;
            hev_table2d_lookup_rising(t, xs, 64, hev_table_axis_at(t->y, t->ny, y, t->y_rule, -1),
                                      zs, fl);
            for (int k = 0; k < 64; ++k) {
                double z0 = 0.0;
                const unsigned f0 = hev_table2d_lookup(t, xs[k], y, &z0);
                if (f0 != fl[k] || !same_bits(z0, zs[k]))
                    fail_msg("column at (%.17g, %.17g): lookup %u %.17g, rising %u %.17g", xs[k],
                             y, f0, z0, fl[k], zs[k]);
            }
            /* on every breakpoint, with hints below, at and past it */
            for (int i = 0; i < t->nx; ++i)
                for (int h = -2; h <= t->nx; ++h)
                    check_at(t, t->x[i], t->y[col % t->ny], h);
            /* random queries with random (often wrong) hints */
            for (int k = 0; k < 200; ++k)
                check_at(t, x0 + (x1 - x0) * rnd(&s), y, (int)(rnd(&s) * 9.0) - 1);
        }
        check_at(t, NAN, t->y[1], 3);
        check_at(t, t->x[2], NAN, 1);
    }
    free(t);
}

/* ---- the engine's operating line ------------------------------------------- */

/* The plain search, level by level over every speed (engine.h). */
static bool plain_fuel(const hev_engine_def *d, double p, double w, double *m)
{
    if (!(w > 0.0))
        return false;
    return !(hev_engine_fuel_rate(d, p / w, w, m) & HEV_LOOKUP_INFEASIBLE);
}

static bool plain_segment(const hev_engine_def *d, double p0, double w0, double p1, double w1)
{
    double m;
    for (int k = 1; k < 16; ++k) {
        const double t = k / 16.0;
        if (!plain_fuel(d, p0 + t * (p1 - p0), w0 + t * (w1 - w0), &m))
            return false;
    }
    return true;
}

static hev_status plain_line(const hev_engine_def *d, hev_table1d *out)
{
    double wlo = d->w_idle, whi = d->w_max;
    const bool table = d->fuel_model == HEV_FUEL_MODEL_TABLE;
    if (table) {
        wlo = fmax(wlo, d->fuel_map.y[0]);
        whi = fmin(whi, d->fuel_map.y[d->fuel_map.ny - 1]);
    }
    if (!(whi > wlo))
        return HEV_ERR_TABLE;
    double ws[256 + HEV_TABLE2D_MAX];
    int nw = 0;
    for (int k = 0; k < 256; ++k)
        ws[nw++] = wlo + (whi - wlo) * k / 255;
    for (int j = 0; table && j < d->fuel_map.ny; ++j)
        if (d->fuel_map.y[j] > wlo && d->fuel_map.y[j] < whi)
            ws[nw++] = d->fuel_map.y[j];
    for (int a = 1; a < nw; ++a) /* sorted by a plain insertion sort */
        for (int b = a; b > 0 && ws[b - 1] > ws[b]; --b) {
            const double tmp = ws[b];
            ws[b] = ws[b - 1];
            ws[b - 1] = tmp;
        }
    double pmax = 0.0;
    for (int k = 0; k < nw; ++k)
        pmax = fmax(pmax, hev_engine_max_torque(d, ws[k]) * ws[k]);
    memset(out, 0, sizeof *out);
    out->rule = HEV_OOR_CLAMP;
    for (int i = 0; i < HEV_TABLE1D_MAX; ++i) {
        const double p = pmax * (1.0 - 1e-9) * i / (HEV_TABLE1D_MAX - 1);
        double best = INFINITY, wbest = 0.0, m;
        for (int k = 0; k < nw; ++k)
            if (plain_fuel(d, p, ws[k], &m) && m < best * (1.0 - 1e-12)) {
                best = m;
                wbest = ws[k];
            }
        if (isfinite(best)) {
            out->x[out->n] = p;
            out->y[out->n++] = wbest;
        }
    }
    if (out->n < 2)
        return HEV_ERR_INFEASIBLE;
    for (int i = out->n - 2; i >= 0; --i) {
        double m;
        if (plain_segment(d, out->x[i], out->y[i], out->x[i + 1], out->y[i + 1]))
            continue;
        if (!plain_fuel(d, out->x[i], out->y[i + 1], &m) ||
            !plain_segment(d, out->x[i], out->y[i + 1], out->x[i + 1], out->y[i + 1]))
            return HEV_ERR_INFEASIBLE;
        out->y[i] = out->y[i + 1];
    }
    return HEV_OK;
}

static void check_line(const hev_engine_def *d, const char *what)
{
    hev_table1d *a = calloc(1, sizeof *a), *b = calloc(1, sizeof *b);
    assert_non_null(a);
    assert_non_null(b);
    const hev_status sa = hev_engine_operating_line(d, a);
    const hev_status sb = plain_line(d, b);
    if (sa != sb)
        fail_msg("%s: status %d, plain search %d", what, (int)sa, (int)sb);
    if (sa == HEV_OK) {
        assert_true(a->n >= 2);
        if (a->n != b->n || a->rule != b->rule)
            fail_msg("%s: %d levels, plain search %d", what, a->n, b->n);
        for (int i = 0; i < a->n; ++i)
            if (!same_bits(a->x[i], b->x[i]) || !same_bits(a->y[i], b->y[i]))
                fail_msg("%s: level %d (%.17g W, %.17g rad/s), plain (%.17g, %.17g)", what,
                         i, a->x[i], a->y[i], b->x[i], b->y[i]);
    }
    free(a);
    free(b);
}

static void operating_line_equals_plain_search(void **state)
{
    (void)state;
    static const char *const files[] = {
        "engines/seed_diesel_1p8.yaml", "engines/prius_2zr_fxe_1p8.yaml",
        "engines/si_2p0_conventional.yaml", "engines/si_2p0_mapped.yaml"};
    hev_engine_def *d = malloc(sizeof *d);
    assert_non_null(d);
    int n_table = 0;
    for (size_t f = 0; f < sizeof files / sizeof files[0]; ++f) {
        hev_error err;
        assert_int_equal(hev_engine_def_load(files[f], d, &err), HEV_OK);
        check_line(d, files[f]);
        if (d->fuel_model != HEV_FUEL_MODEL_TABLE)
            continue;
        ++n_table;
        /* the same map extrapolated in power, then read as a torque map */
        d->fuel_map.x_rule = HEV_OOR_EXTRAPOLATE;
        check_line(d, "extrapolated map");
        d->fuel_axis = HEV_FUEL_AXIS_TORQUE;
        check_line(d, "torque-axis map");
        /* an idle speed inside the map's speed range, a lower torque curve */
        d->w_idle = 0.5 * (d->fuel_map.y[0] + d->fuel_map.y[1]);
        for (int i = 0; i < d->max_torque.n; ++i)
            d->max_torque.y[i] *= 0.6;
        check_line(d, "raised idle, lower torque curve");
    }
    assert_true(n_table >= 1); /* the map path was exercised */
    free(d);
}

static void curve_best_equals_plain_scan(void **state)
{
    (void)state;
    static const char *const files[] = {
        "engines/seed_diesel_1p8.yaml", "engines/prius_2zr_fxe_1p8.yaml",
        "engines/si_2p0_conventional.yaml", "engines/si_2p0_mapped.yaml"};
    static const int ns[] = {2000, 7, 1};
    hev_engine_def *d = malloc(sizeof *d);
    assert_non_null(d);
    for (size_t f = 0; f < sizeof files / sizeof files[0]; ++f) {
        hev_error err;
        assert_int_equal(hev_engine_def_load(files[f], d, &err), HEV_OK);
        for (int pass = 0; pass < 2; ++pass) {
            if (pass == 1) /* a speed range past the torque curve's ends */
                d->w_idle = 0.5 * d->max_torque.x[0];
            for (size_t k = 0; k < sizeof ns / sizeof ns[0]; ++k) {
                double best = 0.0;
                for (int i = 0; i <= ns[k]; ++i) {
                    const double w = d->w_idle + (d->w_max - d->w_idle) * i / (double)ns[k];
                    best = fmax(best,
                                hev_engine_brake_efficiency(d, hev_engine_max_torque(d, w), w));
                }
                const double got = hev_engine_curve_best_efficiency(d, ns[k]);
                if (!same_bits(got, best))
                    fail_msg("%s, n %d: %.17g, plain scan %.17g", files[f], ns[k], got, best);
            }
        }
    }
    free(d);
}

static void table1d_eval_from_equals_eval(void **state)
{
    (void)state;
    unsigned s = 99u;
    hev_table1d *t = calloc(1, sizeof *t);
    assert_non_null(t);
    for (int r = 0; r < 6; ++r) {
        t->n = 1 + r * 5;
        t->rule = r & 1 ? HEV_OOR_EXTRAPOLATE : HEV_OOR_CLAMP;
        for (int i = 0; i < t->n; ++i) {
            t->x[i] = i == 0 ? -2.0 : t->x[i - 1] + 0.1 + rnd(&s);
            t->y[i] = 10.0 * rnd(&s) - 5.0;
        }
        const double x0 = t->x[0] - 1.0, x1 = t->x[t->n - 1] + 1.0;
        int hint = -1;
        for (int k = 0; k <= 300; ++k) { /* rising, then random with stale hints */
            const double x = k < 200 ? x0 + (x1 - x0) * k / 199.0 : x0 + (x1 - x0) * rnd(&s);
            const double a = hev_table1d_eval(t, x), b = hev_table1d_eval_from(t, x, &hint);
            if (!same_bits(a, b))
                fail_msg("n %d at %.17g: eval %.17g, eval_from %.17g", t->n, x, a, b);
        }
    }
    free(t);
}

/* ---- the motor's loss fit ---------------------------------------------------- */

/* loss implied by the map at p = tau*w (motor.h: eta = P/(P+L) motoring,
** (P-L)/P regenerating) */
static double plain_loss(double p, double eta, bool regen)
{
    return regen ? p * (1.0 - eta) : p * (1.0 / eta - 1.0);
}

/* a*x = b by Gaussian elimination with partial pivoting (n <= 4) */
static bool plain_solve(int n, double a[4][4], double *b, double *x)
{
    for (int k = 0; k < n; ++k) {
        int p = k;
        for (int i = k + 1; i < n; ++i)
            if (fabs(a[i][k]) > fabs(a[p][k]))
                p = i;
        if (!(fabs(a[p][k]) > 1e-12))
            return false;
        for (int j = 0; j < n && p != k; ++j) {
            const double t = a[k][j];
            a[k][j] = a[p][j];
            a[p][j] = t;
        }
        if (p != k) {
            const double t = b[k];
            b[k] = b[p];
            b[p] = t;
        }
        for (int i = k + 1; i < n; ++i) {
            const double f = a[i][k] / a[k][k];
            for (int j = k; j < n; ++j)
                a[i][j] -= f * a[k][j];
            b[i] -= f * b[k];
        }
    }
    for (int i = n - 1; i >= 0; --i) {
        double v = b[i];
        for (int j = i + 1; j < n; ++j)
            v -= a[i][j] * x[j];
        x[i] = v / a[i][i];
    }
    return true;
}

/* phi_k(t, w) = basis function k over P = t*w: t^2, w, w^3, 1 */
static void plain_phi(double t, double w, double *phi)
{
    const double p = t * w;
    phi[0] = t * t / p;
    phi[1] = w / p;
    phi[2] = w * w * w / p;
    phi[3] = 1.0 / p;
}

/* The plain fit: coef[4] and the residual of the best admissible subset. */
static void plain_fit(const hev_table2d *m, bool regen, double *best)
{
    double scale[4] = {0, 0, 0, 0}, phi[4];
    for (int i = 0; i < m->nx; ++i)
        for (int j = 0; j < m->ny; ++j) {
            plain_phi(m->y[j], m->x[i], phi);
            for (int k = 0; k < 4; ++k)
                scale[k] = fmax(scale[k], fabs(phi[k]));
        }
    double best_res = INFINITY;
    for (int mask = 1; mask < 16; ++mask) {
        int idx[4], n = 0;
        for (int k = 0; k < 4; ++k)
            if (mask & (1 << k))
                idx[n++] = k;
        double a[4][4] = {{0}}, b[4] = {0}, x[4] = {0}, coef[4] = {0, 0, 0, 0};
        for (int i = 0; i < m->nx; ++i)
            for (int j = 0; j < m->ny; ++j) {
                const double w = m->x[i], t = m->y[j], p = t * w;
                plain_phi(t, w, phi);
                const double rhs = plain_loss(p, m->z[i][j], regen) / p;
                for (int r = 0; r < n; ++r) {
                    const double pr = phi[idx[r]] / scale[idx[r]];
                    b[r] += pr * rhs;
                    for (int c = 0; c < n; ++c)
                        a[r][c] += pr * phi[idx[c]] / scale[idx[c]];
                }
            }
        if (!plain_solve(n, a, b, x))
            continue;
        bool ok = true;
        for (int r = 0; r < n; ++r) {
            coef[idx[r]] = x[r] / scale[idx[r]];
            ok = ok && coef[idx[r]] >= 0.0;
        }
        if (!ok)
            continue;
        double res = 0.0;
        for (int i = 0; i < m->nx; ++i)
            for (int j = 0; j < m->ny; ++j) {
                const double w = m->x[i], t = m->y[j], p = t * w;
                const double e = (coef[0] * t * t + coef[1] * w + coef[2] * w * w * w +
                                  coef[3] - plain_loss(p, m->z[i][j], regen)) / p;
                res += e * e;
            }
        if (res < best_res) {
            best_res = res;
            memcpy(best, coef, sizeof coef);
        }
    }
    assert_true(isfinite(best_res));
}

static void check_fit(const hev_table2d *m, bool regen, const hev_motor_loss_fit *f,
                      const char *what)
{
    double c[4];
    plain_fit(m, regen, c);
    const double got[4] = {f->k_c, f->k_i, f->k_w, f->c};
    assert_true(f->valid);
    for (int k = 0; k < 4; ++k)
        if (!same_bits(got[k], c[k]))
            fail_msg("%s (%s): coefficient %d = %.17g, plain fit %.17g", what,
                     regen ? "regen" : "motor", k, got[k], c[k]);
}

static void motor_fit_equals_plain_nnls(void **state)
{
    (void)state;
    static const char *const files[] = {
        "motors/bev_leaf_em61.yaml", "motors/p2_tmed_35kw.yaml", "motors/prius_mg1.yaml",
        "motors/prius_mg2.yaml", "motors/seed_table32.yaml"};
    hev_motor_def *d = malloc(sizeof *d);
    assert_non_null(d);
    *d = hev_motor_def_default();
    check_fit(&d->eff_motor, false, &d->fit_motor, "default motor");
    check_fit(&d->eff_regen, true, &d->fit_regen, "default motor");
    for (size_t f = 0; f < sizeof files / sizeof files[0]; ++f) {
        hev_error err;
        assert_int_equal(hev_motor_def_load(files[f], d, &err), HEV_OK);
        check_fit(&d->eff_motor, false, &d->fit_motor, files[f]);
        check_fit(&d->eff_regen, true, &d->fit_regen, files[f]);
    }
    free(d);
}

/* ---- the EPA band over a run's times ---------------------------------------- */

static void check_band(const hev_cycle *c, double t0, double dt, size_t n)
{
    double *lo = malloc(2 * n * sizeof *lo);
    assert_non_null(lo);
    double *hi = lo + n;
    hev_cycle_epa_band_series(c, t0, dt, n, lo, hi);
    for (size_t j = 0; j < n; ++j) {
        double l, h;
        hev_cycle_epa_band(c, t0 + (double)j * dt, &l, &h);
        if (!same_bits(l, lo[j]) || !same_bits(h, hi[j]))
            fail_msg("%s, dt %g, t %.17g: band [%.17g, %.17g], series [%.17g, %.17g]",
                     c->name, dt, t0 + (double)j * dt, l, h, lo[j], hi[j]);
    }
    free(lo);
}

static void epa_band_series_equals_band(void **state)
{
    (void)state;
    static const char *const cycles[] = {"udds", "hwfet", "us06", "nycc", "wltc_class3b"};
    static const double dts[] = {1.0, 0.1, 0.37, 2.5};
    for (size_t k = 0; k < sizeof cycles / sizeof cycles[0]; ++k) {
        hev_cycle c = {0};
        hev_error err;
        assert_int_equal(hev_cycle_load(cycles[k], &c, &err), HEV_OK);
        const double span = c.t[c.n - 1] - c.t[0];
        for (size_t d = 0; d < sizeof dts / sizeof dts[0]; ++d)
            check_band(&c, c.t[0], dts[d], (size_t)(span / dts[d]) + 1);
        hev_cycle_free(&c);
    }
    /* uneven samples, a trace starting after 0, times outside its span */
    double t[40], v[40];
    unsigned s = 777u;
    for (int i = 0; i < 40; ++i) {
        t[i] = i == 0 ? 3.0 : t[i - 1] + 0.05 + 2.0 * rnd(&s);
        v[i] = 20.0 * rnd(&s);
    }
    hev_cycle c = {0};
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(40, t, v, NULL, "uneven", &c, &err), HEV_OK);
    check_band(&c, 0.0, 0.25, (size_t)((t[39] + 5.0) / 0.25));
    check_band(&c, t[5], 0.0, 7); /* a zero step: one time, seven times */
    check_band(&c, t[39] + 0.5, 1.0, 4);
    hev_cycle_free(&c);
}

/* ---- YAML numbers ------------------------------------------------------------- */

/* The number under key x of the text "x: <num>": its status and value. */
static hev_status cfg_number(const char *num, double *v)
{
    char text[160];
    snprintf(text, sizeof text, "x: %s\n", num);
    hev_cfg c;
    hev_error err;
    hev_error_clear(&err);
    hev_status s = hev_cfg_open_string(&c, "num.yaml", text, &err);
    if (s != HEV_OK)
        return s; /* not YAML at all ("x: -" starts a list) */
    s = hev_cfg_node_num(&c, hev_cfg_get(&c, hev_cfg_root(&c), "x"), v);
    hev_cfg_close(&c);
    return s;
}

static void cfg_numbers_equal_strtod(void **state)
{
    (void)state;
    static const char *const good[] = {
        "0", "-0", "+0", "12.5", "-0.0", "5.", ".5", "+.5", "-.25", "0.1", "0.7447",
        "123456789012345", "1234567890123456", "0.12345678901234567890", "1e3", "2.5E-3",
        "007", "1.8", "4.4e-9", "99999999999999999999999", "0.0000000000000000000000001",
        "3.14159265358979323846"};
    static const char *const bad[] = {"+", "-", ".", "1-2", "--5", "0x10", "inf", "nan",
                                      "1e999", "1e-320", "5 kg", "1.2.3", "+-1"};
    for (size_t i = 0; i < sizeof good / sizeof good[0]; ++i) {
        double v = -1.0;
        assert_int_equal(cfg_number(good[i], &v), HEV_OK);
        const double ref = strtod(good[i], NULL);
        if (!same_bits(v, ref))
            fail_msg("'%s' read as %.17g, strtod %.17g", good[i], v, ref);
    }
    unsigned s = 4242u; /* random decimals of 1..18 digits, point anywhere */
    for (int k = 0; k < 3000; ++k) {
        char num[40];
        int n = 0;
        if (rnd(&s) < 0.3)
            num[n++] = '-';
        const int digits = 1 + (int)(rnd(&s) * 18.0), point = (int)(rnd(&s) * (digits + 1));
        for (int d = 0; d < digits; ++d) {
            if (d == point)
                num[n++] = '.';
            num[n++] = (char)('0' + (int)(rnd(&s) * 10.0));
        }
        num[n] = '\0';
        double v = -1.0;
        assert_int_equal(cfg_number(num, &v), HEV_OK);
        if (!same_bits(v, strtod(num, NULL)))
            fail_msg("'%s' read as %.17g, strtod %.17g", num, v, strtod(num, NULL));
    }
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        double v = 0.0;
        if (cfg_number(bad[i], &v) == HEV_OK)
            fail_msg("'%s' accepted as %.17g", bad[i], v);
    }
}

/* ---- the YAML guard's ASCII fast path ---------------------------------------- */

static void guard_bytes_at_every_offset(void **state)
{
    (void)state;
    char line[40];
    const char base[] = "key: some value with text 0123456789."; /* 37 bytes */
    const int n = (int)strlen(base);
    for (int pos = 0; pos < n; ++pos)
        for (int b = 0; b < 256; ++b) {
            if (b == '\n' || (pos == 0 && b == '%'))
                continue; /* a line break, a directive: other rules */
            memcpy(line, base, (size_t)n + 1);
            line[pos] = (char)b;
            hev_yaml_flaw f;
            memset(&f, 0, sizeof f);
            const bool ok = hev_yaml_guard(line, (size_t)n, false, &f);
            /* YAML 1.2 c-printable in ASCII: tab, CR, 0x20..0x7E; any byte
            ** >= 0x80 alone is not UTF-8 */
            const bool want = b == '\t' || b == '\r' || (b >= 0x20 && b < 0x7F);
            if (ok != want)
                fail_msg("byte 0x%02x at %d: guard says %s", b, pos, ok ? "ok" : f.what);
            if (!ok && (f.line != 1 || f.col != pos + 1))
                fail_msg("byte 0x%02x at %d: flaw at %d:%d", b, pos, f.line, f.col);
        }
    /* a two-byte UTF-8 letter at every offset is text */
    for (int pos = 0; pos + 1 < n; ++pos) {
        memcpy(line, base, (size_t)n + 1);
        line[pos] = (char)0xC3;
        line[pos + 1] = (char)0xA9;
        hev_yaml_flaw f;
        assert_true(hev_yaml_guard(line, (size_t)n, false, &f));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(axis_at_equals_lookup),
        cmocka_unit_test(operating_line_equals_plain_search),
        cmocka_unit_test(curve_best_equals_plain_scan),
        cmocka_unit_test(table1d_eval_from_equals_eval),
        cmocka_unit_test(motor_fit_equals_plain_nnls),
        cmocka_unit_test(epa_band_series_equals_band),
        cmocka_unit_test(cfg_numbers_equal_strtod),
        cmocka_unit_test(guard_bytes_at_every_offset),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
