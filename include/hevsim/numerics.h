/*
** numerics.h - small numerical helpers shared by components and controllers.
*/
#ifndef HEVSIM_NUMERICS_H
#define HEVSIM_NUMERICS_H

#include <string.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

static inline double hev_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* fmax / fmin without the libm call: glibc's result for every pair of
** arguments, signed zeros (the second argument on a tie) and NaN (the other
** argument) included (tests/test_perf.c checks them against libm). */
static inline double hev_fmax(double a, double b)
{
    return (a > b || b != b) ? a : b;
}

static inline double hev_fmin(double a, double b)
{
    return (a < b || b != b) ? a : b;
}

/* The bit pattern of x: the key of the memos that must hit only on the very
** same argument (a -0.0 is not a 0.0 there, and a hit returns what the call
** would compute). */
static inline unsigned long long hev_double_bits(double x)
{
    unsigned long long u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static inline double hev_sign(double v)
{
    return (v > 0.0) - (v < 0.0);
}

typedef double (*hev_scalar_fn)(double x, void *ctx);

/*
** Brent's method: a root of f in [a, b], where f(a) and f(b) differ in sign
** (or one is zero). Converges to |b - a| <= tol (absolute) within max_iter
** iterations. Returns HEV_ERR_ARG if the root is not bracketed,
** HEV_ERR_NUMERIC if it does not converge.
*/
hev_status hev_root_brent(hev_scalar_fn f, void *ctx, double a, double b,
                          double tol, int max_iter, double *root);

/*
** Exact step of a first-order lag driven by a constant input over dt:
** x' = (u*gain - x)/tau  ->  x(dt) = x*e + gain*u*(1 - e), e = exp(-dt/tau).
** tau <= 0 means no lag (returns gain*u).
*/
double hev_lag_step(double x, double u_gain, double tau, double dt);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_NUMERICS_H */
