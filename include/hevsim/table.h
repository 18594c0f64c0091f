/*
** table.h - 1-D and 2-D look-up tables with linear interpolation.
**
** Tables are plain values with fixed capacity (no allocation), so component
** definitions that hold them can be copied and compared freely.
**
** Out-of-range rule, chosen per axis of each table:
**   HEV_OOR_CLAMP        hold the end value (the default);
**   HEV_OOR_EXTRAPOLATE  continue the slope of the last two breakpoints.
** A 2-D table may mark cells infeasible (the seed's Table 3.1 has them): a
** query whose interpolation stencil touches an infeasible cell with non-zero
** weight is reported as infeasible, never silently given a number.
** Breakpoints must be finite and strictly increasing; init/validate say
** which one is not.
*/
#ifndef HEVSIM_TABLE_H
#define HEVSIM_TABLE_H

#include <stdbool.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HEV_TABLE1D_MAX 64 /* breakpoints of a 1-D table */
#define HEV_TABLE2D_MAX 32 /* breakpoints per axis of a 2-D table */

typedef enum hev_oor {
    HEV_OOR_CLAMP = 0,
    HEV_OOR_EXTRAPOLATE = 1
} hev_oor;

/* Flags returned by the *_lookup functions (bitwise OR). */
enum {
    HEV_LOOKUP_OK = 0,
    HEV_LOOKUP_OUT_OF_RANGE = 1, /* query outside the breakpoints (rule applied) */
    HEV_LOOKUP_INFEASIBLE = 2    /* stencil touches an infeasible cell */
};

typedef struct hev_table1d {
    int n;                     /* number of breakpoints, >= 1 */
    double x[HEV_TABLE1D_MAX]; /* breakpoints, strictly increasing */
    double y[HEV_TABLE1D_MAX]; /* values at x */
    hev_oor rule;              /* out-of-range rule on both ends */
} hev_table1d;

typedef struct hev_table2d {
    int nx, ny;                                       /* breakpoints, >= 1 each */
    double x[HEV_TABLE2D_MAX];                        /* first axis */
    double y[HEV_TABLE2D_MAX];                        /* second axis */
    double z[HEV_TABLE2D_MAX][HEV_TABLE2D_MAX];       /* z[i][j] at (x[i], y[j]) */
    unsigned char infeasible[HEV_TABLE2D_MAX][HEV_TABLE2D_MAX]; /* 1 = not reachable */
    int n_infeasible;                                 /* count of marked cells (look-ups
                                                         check the marks only when > 0) */
    hev_oor x_rule, y_rule;                           /* out-of-range rule per axis */
} hev_table2d;

/* Fills a 1-D table from arrays and validates it. err may be NULL; key names
** the table in messages. */
hev_status hev_table1d_init(hev_table1d *t, int n, const double *x,
                            const double *y, hev_oor rule, const char *key,
                            hev_error *err);
hev_status hev_table1d_validate(const hev_table1d *t, const char *key, hev_error *err);
/* A 1-D table holding the constant v. */
void hev_table1d_constant(hev_table1d *t, double v);

/* Value at x (rule applied outside the breakpoints). */
double hev_table1d_eval(const hev_table1d *t, double x);
/* Same, returning HEV_LOOKUP_* flags. */
unsigned hev_table1d_lookup(const hev_table1d *t, double x, double *out);
/* Several tables on one axis (performance): out[i] = hev_table1d_eval(ts[i], x)
** bit for bit; the interval found for ts[0] is reused by every table whose
** axis has the same size, rule and bracketing breakpoints. */
void hev_table1d_eval_many(const hev_table1d *const *ts, int k, double x, double *out);
/* Inverse of a strictly monotone table: the x where y = v (clamped to the
** breakpoint range). Returns HEV_ERR_TABLE if y is not strictly monotone. */
hev_status hev_table1d_inverse(const hev_table1d *t, double v, double *x);

/* Fills a 2-D table. z is row-major, z[i*ny + j] at (x[i], y[j]).
** infeasible may be NULL (all cells feasible); same layout as z. */
hev_status hev_table2d_init(hev_table2d *t, int nx, const double *x, int ny,
                            const double *y, const double *z,
                            const unsigned char *infeasible, hev_oor x_rule,
                            hev_oor y_rule, const char *key, hev_error *err);
hev_status hev_table2d_validate(const hev_table2d *t, const char *key, hev_error *err);
/* A 2-D table holding the constant v. */
void hev_table2d_constant(hev_table2d *t, double v);

/* Bilinear value at (x, y); returns HEV_LOOKUP_* flags. When the result is
** infeasible, *out is 0 and must not be used. */
unsigned hev_table2d_lookup(const hev_table2d *t, double x, double y, double *out);
/* On a breakpoint line (performance): hev_table2d_lookup(t, x, t->y[j], out)
** and hev_table2d_lookup(t, t->x[i], y, out), bit for bit, without locating
** the axis whose breakpoint is given (0 <= j < ny, 0 <= i < nx). */
unsigned hev_table2d_lookup_row(const hev_table2d *t, double x, int j, double *out);
unsigned hev_table2d_lookup_col(const hev_table2d *t, int i, double y, double *out);
/* Where a query falls on one axis (performance, load time): the interval lo,
** the weight w of x[lo+1] and the HEV_LOOKUP_OUT_OF_RANGE flag, exactly as
** the look-ups above find them. hint is an interval found for a smaller
** query (a walk forward from it); any hint (e.g. -1) falls back to the
** search, so the result never depends on it. */
typedef struct hev_table_at {
    int lo;
    double w;
    unsigned flags;
} hev_table_at;
hev_table_at hev_table_axis_at(const double *x, int n, double q, hev_oor rule, int hint);
/* hev_table2d_lookup_at for n queries x[0..n-1] (rising, for speed) at
** the y location ay: z[i] and flags[i], bit for bit. */
void hev_table2d_lookup_rising(const hev_table2d *t, const double *x, int n, hev_table_at ay,
                               double *z, unsigned *flags);
/* hev_table1d_eval(t, x) bit for bit, the interval walked forward from
** *hint (-1: none) and left there for the next, larger x. */
double hev_table1d_eval_from(const hev_table1d *t, double x, int *hint);
/* hev_table2d_lookup(t, x, y, out) bit for bit, given ax and ay, the
** locations of x on t->x and of y on t->y (hev_table_axis_at). */
unsigned hev_table2d_lookup_at(const hev_table2d *t, hev_table_at ax, hev_table_at ay,
                               double *out);
/* Convenience: the value, or `fallback` when infeasible. */
double hev_table2d_eval(const hev_table2d *t, double x, double y, double fallback);

/* Lowest and highest z over feasible cells. */
void hev_table2d_range(const hev_table2d *t, double *zmin, double *zmax);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_TABLE_H */
