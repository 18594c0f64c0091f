/* cycle.c - drive-cycle traces: building from arrays, resampling,
** interpolation, statistics, EPA speed tolerance (see cycle.h,
** docs/cycles.md). The files are read in io/cycle_io.c.
**
** A trace is a sampled function of time and knows no vehicle, so it sits in
** numerics: every layer above may hold one (the strategies plan over it,
** the simulation follows it). */
#include "hevsim/cycle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/units.h"

void hev_cycle_free(hev_cycle *c)
{
    if (!c)
        return;
    free(c->t);
    free(c->v);
    free(c->grade);
    memset(c, 0, sizeof *c);
}

static hev_status cycle_alloc(hev_cycle *c, int n)
{
    memset(c, 0, sizeof *c);
    c->t = malloc((size_t)n * sizeof *c->t);
    c->v = malloc((size_t)n * sizeof *c->v);
    c->grade = calloc((size_t)n, sizeof *c->grade);
    if (!c->t || !c->v || !c->grade) {
        hev_cycle_free(c);
        return HEV_ERR_NOMEM;
    }
    c->n = n;
    return HEV_OK;
}

hev_status hev_cycle_from_arrays(int n, const double *t, const double *v,
                                 const double *grade, const char *name,
                                 hev_cycle *out, hev_error *err)
{
    if (!out || !t || !v || n < 2)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL,
                             "a cycle needs at least 2 samples");
    for (int i = 0; i < n; ++i) {
        char key[32];
        if (!isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1]))) {
            snprintf(key, sizeof key, "t[%d]", i);
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "time must be finite and strictly increasing");
        }
        if (!isfinite(v[i]) || v[i] < 0.0) {
            snprintf(key, sizeof key, "v[%d]", i);
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "speed must be finite and >= 0");
        }
        if (grade && (!isfinite(grade[i]) || fabs(grade[i]) >= 0.5 * HEV_PI)) {
            snprintf(key, sizeof key, "grade[%d]", i);
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "grade angle must be finite and within (-pi/2, pi/2) rad");
        }
    }
    hev_cycle tmp;
    if (cycle_alloc(&tmp, n) != HEV_OK)
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    memcpy(tmp.t, t, (size_t)n * sizeof *t);
    memcpy(tmp.v, v, (size_t)n * sizeof *v);
    if (grade)
        memcpy(tmp.grade, grade, (size_t)n * sizeof *grade);
    snprintf(tmp.name, sizeof tmp.name, "%s", name ? name : "");
    *out = tmp;
    return HEV_OK;
}

/* ---- resampling, interpolation ------------------------------------------ */

/* Index j with t[j] <= x < t[j+1] (clamped to [0, n-2]). */
static int seg_index(const hev_cycle *c, double x)
{
    int lo = 0, hi = c->n - 1;
    if (x <= c->t[0])
        return 0;
    if (x >= c->t[hi])
        return hi - 1;
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (c->t[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* y at time x by linear interpolation, given j = seg_index(c, x) when x is
** inside the trace (the ends hold their values). */
static inline double interp_seg(const hev_cycle *c, const double *y, double x, int j)
{
    if (c->n < 1)
        return 0.0;
    if (c->n == 1 || x <= c->t[0])
        return y[0];
    if (x >= c->t[c->n - 1])
        return y[c->n - 1];
    double f = (x - c->t[j]) / (c->t[j + 1] - c->t[j]);
    return y[j] + f * (y[j + 1] - y[j]);
}

static double interp(const hev_cycle *c, const double *y, double x)
{
    const bool inside = c->n > 1 && x > c->t[0] && x < c->t[c->n - 1];
    return interp_seg(c, y, x, inside ? seg_index(c, x) : 0);
}

double hev_cycle_speed_at(const hev_cycle *c, double t)
{
    return interp(c, c->v, t);
}

double hev_cycle_grade_at(const hev_cycle *c, double t)
{
    return interp(c, c->grade, t);
}

double hev_cycle_resample_steps(const hev_cycle *in, double dt)
{
    if (!in || in->n < 2)
        return 0.0;
    return floor((in->t[in->n - 1] - in->t[0]) / dt + 1e-9);
}

hev_status hev_cycle_resample(const hev_cycle *in, double dt, hev_cycle *out)
{
    if (!in || !out || in == out || in->n < 2 || !(dt > 0.0) || !isfinite(dt))
        return HEV_ERR_ARG;
    double t0 = in->t[0];
    double kmax = hev_cycle_resample_steps(in, dt);
    if (kmax < 1.0 || kmax > 1e8)
        return HEV_ERR_ARG;
    int n = (int)kmax + 1;
    hev_cycle r;
    if (cycle_alloc(&r, n) != HEV_OK)
        return HEV_ERR_NOMEM;
    int j = 0;
    for (int k = 0; k < n; ++k) {
        double t = t0 + (double)k * dt;
        if (k == n - 1 && t > in->t[in->n - 1])
            t = in->t[in->n - 1]; /* round-off guard */
        while (j < in->n - 2 && in->t[j + 1] <= t)
            ++j;
        double f = (t - in->t[j]) / (in->t[j + 1] - in->t[j]);
        if (f < 0.0)
            f = 0.0;
        if (f > 1.0)
            f = 1.0;
        r.t[k] = t;
        r.v[k] = in->v[j] + f * (in->v[j + 1] - in->v[j]);
        r.grade[k] = in->grade[j] + f * (in->grade[j + 1] - in->grade[j]);
        if (r.v[k] < 0.0)
            r.v[k] = 0.0;
    }
    snprintf(r.name, sizeof r.name, "%s", in->name);
    snprintf(r.path, sizeof r.path, "%s", in->path);
    *out = r;
    return HEV_OK;
}

/* ---- statistics ----------------------------------------------------------- */

hev_status hev_cycle_stats(const hev_cycle *c, hev_cycle_summary *s)
{
    if (!c || !s || c->n < 2)
        return HEV_ERR_ARG;
    memset(s, 0, sizeof *s);
    s->points = c->n;
    s->duration_s = c->t[c->n - 1] - c->t[0];
    int idle = 0;
    double amax = -INFINITY, amin = INFINITY, vmax = 0.0, dist = 0.0;
    for (int i = 0; i < c->n; ++i) {
        if (c->v[i] == 0.0)
            ++idle;
        if (c->v[i] > vmax)
            vmax = c->v[i];
        if (i + 1 < c->n) {
            double h = c->t[i + 1] - c->t[i];
            dist += 0.5 * (c->v[i] + c->v[i + 1]) * h;
            double a = (c->v[i + 1] - c->v[i]) / h;
            if (a > amax)
                amax = a;
            if (a < amin)
                amin = a;
        }
    }
    s->distance_m = dist;
    s->max_speed_mps = vmax;
    s->avg_speed_mps = s->duration_s > 0.0 ? dist / s->duration_s : 0.0;
    s->idle_fraction = (double)idle / (double)c->n;
    s->max_accel_mps2 = amax;
    s->max_decel_mps2 = amin;
    return HEV_OK;
}

/* ---- EPA speed tolerance ------------------------------------------------ */

/*
** seg_index from a hint: the index seg_index returns is the unique j with
** t[j] <= x < t[j+1] inside the span (0 below it, n-2 above), so a walk
** forward from any j at or below it finds the same one. A hint past x (or
** none, -1) falls back to the search.
*/
static inline int seg_index_from(const hev_cycle *c, double x, int hint)
{
    if (x <= c->t[0])
        return 0;
    if (x >= c->t[c->n - 1])
        return c->n - 2;
    if (hint < 0 || hint > c->n - 2 || !(c->t[hint] <= x))
        return seg_index(c, x);
    while (c->t[hint + 1] <= x) /* stops below n-1: x < t[n-1] */
        ++hint;
    return hint;
}

/* The EPA band at t: the window t -+ HEV_EPA_TIME_TOL_S within the trace,
** the speeds at its ends and every sample inside it, widened by
** HEV_EPA_SPEED_TOL_MPS (cycle.h); the
** ends' segments walked from *ha and *hb (-1: seg_index's search; the same
** segments either way), the segment of a serving both its speed and the
** start of the scan. */
static void band_from(const hev_cycle *c, double t, int *ha, int *hb, double *lower,
                      double *upper)
{
    double a = t - HEV_EPA_TIME_TOL_S, b = t + HEV_EPA_TIME_TOL_S;
    double t0 = c->t[0], t1 = c->t[c->n - 1];
    if (a < t0)
        a = t0;
    if (b > t1)
        b = t1;
    if (a > b)
        a = b = (t < t0 ? t0 : t1);
    *ha = seg_index_from(c, a, *ha);
    *hb = seg_index_from(c, b, *hb);
    double va = interp_seg(c, c->v, a, *ha), vb = interp_seg(c, c->v, b, *hb);
    double lo = va < vb ? va : vb, hi = va > vb ? va : vb;
    for (int i = *ha; i < c->n && c->t[i] <= b; ++i) {
        if (c->t[i] < a)
            continue;
        if (c->v[i] < lo)
            lo = c->v[i];
        if (c->v[i] > hi)
            hi = c->v[i];
    }
    *lower = lo - HEV_EPA_SPEED_TOL_MPS;
    *upper = hi + HEV_EPA_SPEED_TOL_MPS;
}

void hev_cycle_epa_band(const hev_cycle *c, double t, double *lower, double *upper)
{
    int ha = -1, hb = -1; /* no hints: seg_index's segments */
    double lo, hi;
    band_from(c, t, &ha, &hb, &lo, &hi);
    if (lower)
        *lower = lo;
    if (upper)
        *upper = hi;
}

void hev_cycle_epa_band_series(const hev_cycle *c, double t0, double dt, size_t n,
                               double *lower, double *upper)
{
    int ha = -1, hb = -1;
    for (size_t j = 0; j < n; ++j)
        band_from(c, t0 + (double)j * dt, &ha, &hb, &lower[j], &upper[j]);
}

/* Exact integral of the piecewise-linear trace speed over [a, b], m. */
static double trace_integral(const hev_cycle *c, double a, double b)
{
    if (!(b > a))
        return 0.0;
    double s = 0.0;
    /* parts outside the trace's span: constant end values */
    if (a < c->t[0]) {
        double e = b < c->t[0] ? b : c->t[0];
        s += c->v[0] * (e - a);
        a = e;
    }
    if (b > c->t[c->n - 1]) {
        double e = a > c->t[c->n - 1] ? a : c->t[c->n - 1];
        s += c->v[c->n - 1] * (b - e);
        b = e;
    }
    if (!(b > a))
        return s;
    for (int j = seg_index(c, a); j < c->n - 1 && c->t[j] < b; ++j) {
        double x0 = c->t[j] > a ? c->t[j] : a;
        double x1 = c->t[j + 1] < b ? c->t[j + 1] : b;
        if (x1 > x0)
            s += 0.5 * (interp(c, c->v, x0) + interp(c, c->v, x1)) * (x1 - x0);
    }
    return s;
}

hev_status hev_cycle_trace_check(const hev_cycle *trace, const double *t,
                                 const double *v, int n, hev_trace_check *out)
{
    if (!trace || trace->n < 2 || !t || !v || n < 1 || !out)
        return HEV_ERR_ARG;
    memset(out, 0, sizeof *out);
    out->points = n;
    double run_start = 0.0, dist = 0.0;
    int in_run = 0;
    for (int i = 0; i < n; ++i) {
        if (!isfinite(v[i]) || !isfinite(t[i]))
            return HEV_ERR_NUMERIC;
        double lo, hi;
        hev_cycle_epa_band(trace, t[i], &lo, &hi);
        double spacing = i + 1 < n ? t[i + 1] - t[i] : (i > 0 ? t[i] - t[i - 1] : 0.0);
        int miss = v[i] < lo || v[i] > hi;
        if (miss) {
            out->misses++;
            if (!in_run) {
                in_run = 1;
                run_start = t[i];
            }
            double len = t[i] - run_start + spacing;
            if (len > out->longest_miss_s)
                out->longest_miss_s = len;
        } else {
            in_run = 0;
        }
        if (lo - v[i] > out->max_shortfall_mps)
            out->max_shortfall_mps = lo - v[i];
        if (v[i] - hi > out->max_excess_mps)
            out->max_excess_mps = v[i] - hi;
        if (i + 1 < n)
            dist += 0.5 * (v[i] + v[i + 1]) * (t[i + 1] - t[i]);
    }
    out->distance_actual_m = dist;
    out->distance_trace_m = trace_integral(trace, t[0], t[n - 1]);
    out->distance_error_m = out->distance_actual_m - out->distance_trace_m;
    out->distance_error_rel =
        out->distance_trace_m > 0.0 ? out->distance_error_m / out->distance_trace_m : 0.0;
    return HEV_OK;
}
