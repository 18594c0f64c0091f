/* table.c - look-up tables (see table.h). */
#include "hevsim/table.h"

#include <math.h>
#include <string.h>

static hev_status check_axis(const double *x, int n, int max, const char *key,
                             const char *axis, hev_error *err)
{
    if (n < 1 || n > max)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                             "%s has %d breakpoints (allowed 1..%d)", axis, n, max);
    for (int i = 0; i < n; ++i) {
        if (!isfinite(x[i]))
            return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                                 "%s[%d] is not a finite number", axis, i);
        if (i > 0 && !(x[i] > x[i - 1]))
            return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                                 "%s[%d] = %g is not greater than %s[%d] = %g "
                                 "(breakpoints must be strictly increasing)",
                                 axis, i, x[i], axis, i - 1, x[i - 1]);
    }
    return HEV_OK;
}

/*
** Locates x in the breakpoints: returns i with x[i] <= q < x[i+1] (i in
** 0..n-2) and the weight w of x[i+1]. Outside the range the rule decides
** whether w is clamped to [0,1] or left free (linear extrapolation).
*/
static inline int locate(const double *x, int n, double q, hev_oor rule, double *w,
                  unsigned *flags)
{
    if (n == 1) {
        *w = 0.0;
        if (q != x[0])
            *flags |= HEV_LOOKUP_OUT_OF_RANGE;
        return 0;
    }
    const double x0 = x[0], xn = x[n - 1];
    int lo = 0;
    if (q > x0 && q < xn) {
        /* branch-free bisection over the n-1 intervals: the last i with
        ** x[i] <= q (x[0] < q < x[n-1]); the interval found, x[lo] <= q <
        ** x[lo+1], is unique, so any correct search gives the same result
        ** (tests/test_perf.c checks it against a linear scan) */
        const double *base = x;
        int len = n - 1;
        while (len > 1) {
            const int half = len / 2;
            base = base[half] <= q ? base + half : base;
            len -= half;
        }
        lo = (int)(base - x);
    } else if (q >= xn) {
        lo = n - 2;
    }
    double t = (q - x[lo]) / (x[lo + 1] - x[lo]);
    if (t < 0.0 || t > 1.0) {
        *flags |= HEV_LOOKUP_OUT_OF_RANGE;
        if (rule == HEV_OOR_CLAMP)
            t = t < 0.0 ? 0.0 : 1.0;
    }
    *w = t;
    return lo;
}

hev_status hev_table1d_validate(const hev_table1d *t, const char *key, hev_error *err)
{
    hev_status s = check_axis(t->x, t->n, HEV_TABLE1D_MAX, key, "x", err);
    if (s != HEV_OK)
        return s;
    for (int i = 0; i < t->n; ++i)
        if (!isfinite(t->y[i]))
            return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                                 "y[%d] is not a finite number", i);
    return HEV_OK;
}

hev_status hev_table1d_init(hev_table1d *t, int n, const double *x,
                            const double *y, hev_oor rule, const char *key,
                            hev_error *err)
{
    memset(t, 0, sizeof *t);
    if (n < 1 || n > HEV_TABLE1D_MAX)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                             "%d breakpoints (allowed 1..%d)", n, HEV_TABLE1D_MAX);
    t->n = n;
    memcpy(t->x, x, (size_t)n * sizeof *x);
    memcpy(t->y, y, (size_t)n * sizeof *y);
    t->rule = rule;
    return hev_table1d_validate(t, key, err);
}

void hev_table1d_constant(hev_table1d *t, double v)
{
    memset(t, 0, sizeof *t);
    t->n = 1;
    t->x[0] = 0.0;
    t->y[0] = v;
}

unsigned hev_table1d_lookup(const hev_table1d *t, double x, double *out)
{
    unsigned flags = HEV_LOOKUP_OK;
    double w;
    int i = locate(t->x, t->n, x, t->rule, &w, &flags);
    *out = t->n == 1 ? t->y[0] : t->y[i] + w * (t->y[i + 1] - t->y[i]);
    return flags;
}

double hev_table1d_eval(const hev_table1d *t, double x)
{
    /* hev_table1d_lookup without the flags (same arithmetic) */
    if (t->n == 1)
        return t->y[0];
    unsigned flags = HEV_LOOKUP_OK;
    double w;
    int i = locate(t->x, t->n, x, t->rule, &w, &flags);
    return t->y[i] + w * (t->y[i + 1] - t->y[i]);
}

/*
** locate's (lo, t) depends only on n, the rule, q and x[lo], x[lo+1]: each
** branch picks lo from those (q <= x[0]: 0; q >= x[n-1]: n-2; else the unique
** x[lo] <= q < x[lo+1]), so a table with the same n, rule and the same two
** breakpoints there gets the same interval and weight.
*/
void hev_table1d_eval_many(const hev_table1d *const *ts, int k, double x, double *out)
{
    const hev_table1d *a = ts[0];
    if (a->n == 1) {
        for (int i = 0; i < k; ++i)
            out[i] = hev_table1d_eval(ts[i], x);
        return;
    }
    unsigned flags = HEV_LOOKUP_OK;
    double w;
    const int lo = locate(a->x, a->n, x, a->rule, &w, &flags);
    out[0] = a->y[lo] + w * (a->y[lo + 1] - a->y[lo]);
    for (int i = 1; i < k; ++i) {
        const hev_table1d *b = ts[i];
        if (b->n == a->n && b->rule == a->rule && b->x[lo] == a->x[lo] &&
            b->x[lo + 1] == a->x[lo + 1])
            out[i] = b->y[lo] + w * (b->y[lo + 1] - b->y[lo]);
        else
            out[i] = hev_table1d_eval(b, x);
    }
}

hev_status hev_table1d_inverse(const hev_table1d *t, double v, double *x)
{
    if (t->n < 2)
        return HEV_ERR_TABLE;
    double dir = t->y[1] > t->y[0] ? 1.0 : -1.0;
    for (int i = 1; i < t->n; ++i)
        if (!((t->y[i] - t->y[i - 1]) * dir > 0.0))
            return HEV_ERR_TABLE;
    /* Work on a rising copy of the sequence so one search serves both. */
    double q = dir * v;
    if (q <= dir * t->y[0]) {
        *x = t->x[0];
        return HEV_OK;
    }
    if (q >= dir * t->y[t->n - 1]) {
        *x = t->x[t->n - 1];
        return HEV_OK;
    }
    int i = 0;
    while (i < t->n - 2 && dir * t->y[i + 1] <= q)
        ++i;
    double w = (v - t->y[i]) / (t->y[i + 1] - t->y[i]);
    *x = t->x[i] + w * (t->x[i + 1] - t->x[i]);
    return HEV_OK;
}

hev_status hev_table2d_validate(const hev_table2d *t, const char *key, hev_error *err)
{
    hev_status s = check_axis(t->x, t->nx, HEV_TABLE2D_MAX, key, "x", err);
    if (s == HEV_OK)
        s = check_axis(t->y, t->ny, HEV_TABLE2D_MAX, key, "y", err);
    if (s != HEV_OK)
        return s;
    int n_bad = 0;
    for (int i = 0; i < t->nx; ++i)
        for (int j = 0; j < t->ny; ++j) {
            if (t->infeasible[i][j]) {
                ++n_bad;
                continue;
            }
            if (!isfinite(t->z[i][j]))
                return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                                     "z[%d][%d] is not a finite number", i, j);
        }
    if (n_bad == t->nx * t->ny)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                             "every cell is marked infeasible");
    if (n_bad != t->n_infeasible)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                             "infeasible count %d does not match the %d marked cells",
                             t->n_infeasible, n_bad);
    return HEV_OK;
}

hev_status hev_table2d_init(hev_table2d *t, int nx, const double *x, int ny,
                            const double *y, const double *z,
                            const unsigned char *infeasible, hev_oor x_rule,
                            hev_oor y_rule, const char *key, hev_error *err)
{
    memset(t, 0, sizeof *t);
    if (nx < 1 || nx > HEV_TABLE2D_MAX || ny < 1 || ny > HEV_TABLE2D_MAX)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                             "%d x %d breakpoints (allowed 1..%d per axis)", nx,
                             ny, HEV_TABLE2D_MAX);
    t->nx = nx;
    t->ny = ny;
    memcpy(t->x, x, (size_t)nx * sizeof *x);
    memcpy(t->y, y, (size_t)ny * sizeof *y);
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            unsigned char bad = infeasible ? infeasible[i * ny + j] : 0;
            t->infeasible[i][j] = bad ? 1 : 0;
            t->z[i][j] = bad ? 0.0 : z[i * ny + j];
            t->n_infeasible += bad ? 1 : 0;
        }
    t->x_rule = x_rule;
    t->y_rule = y_rule;
    return hev_table2d_validate(t, key, err);
}

void hev_table2d_constant(hev_table2d *t, double v)
{
    memset(t, 0, sizeof *t);
    t->nx = t->ny = 1;
    t->z[0][0] = v;
}

/* hev_table2d_lookup's arithmetic from given locations (see table.h). */
static inline unsigned lookup_at(const hev_table2d *t, hev_table_at ax, hev_table_at ay,
                                 double *out)
{
    const unsigned flags = ax.flags | ay.flags;
    const int i = ax.lo, j = ay.lo;
    const double u = ax.w, v = ay.w;
    int i1 = t->nx > 1 ? i + 1 : i, j1 = t->ny > 1 ? j + 1 : j;
    const double w00 = (1.0 - u) * (1.0 - v), w10 = u * (1.0 - v);
    const double w01 = (1.0 - u) * v, w11 = u * v;
    /* a corner with zero weight may be infeasible (a table without marked
    ** cells, n_infeasible = 0, has none to check) */
    if (t->n_infeasible > 0 &&
        ((w00 != 0.0 && t->infeasible[i][j]) || (w10 != 0.0 && t->infeasible[i1][j]) ||
         (w01 != 0.0 && t->infeasible[i][j1]) || (w11 != 0.0 && t->infeasible[i1][j1]))) {
        *out = 0.0;
        return flags | HEV_LOOKUP_INFEASIBLE;
    }
    double z = 0.0;
    if (w00 != 0.0) z += w00 * t->z[i][j];
    if (w10 != 0.0) z += w10 * t->z[i1][j];
    if (w01 != 0.0) z += w01 * t->z[i][j1];
    if (w11 != 0.0) z += w11 * t->z[i1][j1];
    *out = z;
    return flags;
}

unsigned hev_table2d_lookup(const hev_table2d *t, double x, double y, double *out)
{
    hev_table_at ax = {0, 0.0, HEV_LOOKUP_OK}, ay = {0, 0.0, HEV_LOOKUP_OK};
    ax.lo = locate(t->x, t->nx, x, t->x_rule, &ax.w, &ax.flags);
    ay.lo = locate(t->y, t->ny, y, t->y_rule, &ay.w, &ay.flags);
    return lookup_at(t, ax, ay, out);
}

/*
** locate with a hint. Inside the range, x[lo] <= q < x[lo+1] has exactly one
** solution, so walking forward from any interval at or below it finds the
** same lo that the bisection finds, and t is then computed by the same
** expression. Outside the range, a hint past q, or no hint: locate itself.
** Used where queries rise monotonically (the engine's operating line).
*/
static inline hev_table_at axis_at(const double *x, int n, double q, hev_oor rule, int hint)
{
    hev_table_at a = {0, 0.0, HEV_LOOKUP_OK};
    if (n < 2 || hint < 0 || hint > n - 2 || !(q > x[0] && q < x[n - 1]) ||
        !(x[hint] <= q)) {
        a.lo = locate(x, n, q, rule, &a.w, &a.flags);
        return a;
    }
    int lo = hint;
    while (x[lo + 1] <= q) /* stops at lo <= n-2: q < x[n-1] */
        ++lo;
    double t = (q - x[lo]) / (x[lo + 1] - x[lo]);
    if (t < 0.0 || t > 1.0) { /* as locate (cannot happen inside the range) */
        a.flags |= HEV_LOOKUP_OUT_OF_RANGE;
        if (rule == HEV_OOR_CLAMP)
            t = t < 0.0 ? 0.0 : 1.0;
    }
    a.lo = lo;
    a.w = t;
    return a;
}

hev_table_at hev_table_axis_at(const double *x, int n, double q, hev_oor rule, int hint)
{
    return axis_at(x, n, q, rule, hint);
}

/* hev_table1d_eval's arithmetic at the interval hev_table_axis_at finds. */
double hev_table1d_eval_from(const hev_table1d *t, double x, int *hint)
{
    if (t->n == 1)
        return t->y[0];
    const hev_table_at a = axis_at(t->x, t->n, x, t->rule, *hint);
    *hint = a.lo;
    return t->y[a.lo] + a.w * (t->y[a.lo + 1] - t->y[a.lo]);
}


unsigned hev_table2d_lookup_at(const hev_table2d *t, hev_table_at ax, hev_table_at ay,
                               double *out)
{
    return lookup_at(t, ax, ay, out);
}

/* lookup_at down one column of rising queries, each walked from the last. */
void hev_table2d_lookup_rising(const hev_table2d *t, const double *x, int n, hev_table_at ay,
                               double *z, unsigned *flags)
{
    int hint = -1;
    for (int i = 0; i < n; ++i) {
        const hev_table_at ax = axis_at(t->x, t->nx, x[i], t->x_rule, hint);
        hint = ax.lo;
        flags[i] = lookup_at(t, ax, ay, &z[i]);
    }
}

/*
** At y = y[j] the y-location of hev_table2d_lookup gives weight v = 0 on
** row j (j < ny-1: x[j] <= q < x[j+1], or the single row) or v = 1 on row
** ny-1 (q >= x[ny-1]: lo = ny-2, t = 1 exactly), and no flag; the corner
** weights are then exactly (1-u) and u on that row and 0 elsewhere, summed
** in the same order. Same for a column.
*/
unsigned hev_table2d_lookup_row(const hev_table2d *t, double x, int j, double *out)
{
    unsigned flags = HEV_LOOKUP_OK;
    double u;
    int i = locate(t->x, t->nx, x, t->x_rule, &u, &flags);
    int i1 = t->nx > 1 ? i + 1 : i;
    const double w0 = 1.0 - u, w1 = u;
    if ((w0 != 0.0 && t->infeasible[i][j]) || (w1 != 0.0 && t->infeasible[i1][j])) {
        *out = 0.0;
        return flags | HEV_LOOKUP_INFEASIBLE;
    }
    double z = 0.0;
    if (w0 != 0.0) z += w0 * t->z[i][j];
    if (w1 != 0.0) z += w1 * t->z[i1][j];
    *out = z;
    return flags;
}

unsigned hev_table2d_lookup_col(const hev_table2d *t, int i, double y, double *out)
{
    unsigned flags = HEV_LOOKUP_OK;
    double v;
    int j = locate(t->y, t->ny, y, t->y_rule, &v, &flags);
    int j1 = t->ny > 1 ? j + 1 : j;
    const double w0 = 1.0 - v, w1 = v;
    if ((w0 != 0.0 && t->infeasible[i][j]) || (w1 != 0.0 && t->infeasible[i][j1])) {
        *out = 0.0;
        return flags | HEV_LOOKUP_INFEASIBLE;
    }
    double z = 0.0;
    if (w0 != 0.0) z += w0 * t->z[i][j];
    if (w1 != 0.0) z += w1 * t->z[i][j1];
    *out = z;
    return flags;
}

double hev_table2d_eval(const hev_table2d *t, double x, double y, double fallback)
{
    double z;
    unsigned f = hev_table2d_lookup(t, x, y, &z);
    return (f & HEV_LOOKUP_INFEASIBLE) ? fallback : z;
}

void hev_table2d_range(const hev_table2d *t, double *zmin, double *zmax)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < t->nx; ++i)
        for (int j = 0; j < t->ny; ++j)
            if (!t->infeasible[i][j]) {
                lo = fmin(lo, t->z[i][j]);
                hi = fmax(hi, t->z[i][j]);
            }
    if (zmin) *zmin = lo;
    if (zmax) *zmax = hi;
}
