/* numerics.c - root finding and exact first-order steps (see numerics.h). */
#include "hevsim/numerics.h"

#include <math.h>

hev_status hev_root_brent(hev_scalar_fn f, void *ctx, double a, double b,
                          double tol, int max_iter, double *root)
{
    double fa = f(a, ctx), fb = f(b, ctx);
    if (!isfinite(fa) || !isfinite(fb))
        return HEV_ERR_NUMERIC;
    if (fa == 0.0) { *root = a; return HEV_OK; }
    if (fb == 0.0) { *root = b; return HEV_OK; }
    if ((fa > 0.0) == (fb > 0.0))
        return HEV_ERR_ARG;
    double c = a, fc = fa, d = b - a, e = d;
    for (int it = 0; it < max_iter; ++it) {
        if ((fb > 0.0) == (fc > 0.0)) { c = a; fc = fa; d = e = b - a; }
        if (fabs(fc) < fabs(fb)) {
            a = b; b = c; c = a;
            fa = fb; fb = fc; fc = fa;
        }
        double tol1 = 2.0 * 2.2204460492503131e-16 * fabs(b) + 0.5 * tol;
        double xm = 0.5 * (c - b);
        if (fabs(xm) <= tol1 || fb == 0.0) { *root = b; return HEV_OK; }
        if (fabs(e) >= tol1 && fabs(fa) > fabs(fb)) {
            /* Inverse quadratic interpolation or secant step. */
            double s = fb / fa, p, q;
            if (a == c) {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                double qa = fa / fc, r = fb / fc;
                p = s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (p > 0.0) q = -q; else p = -p;
            double min1 = 3.0 * xm * q - fabs(tol1 * q), min2 = fabs(e * q);
            if (2.0 * p < (min1 < min2 ? min1 : min2)) { e = d; d = p / q; }
            else { d = xm; e = d; }
        } else {
            d = xm; e = d; /* bisection */
        }
        a = b; fa = fb;
        b += fabs(d) > tol1 ? d : (xm > 0.0 ? tol1 : -tol1);
        fb = f(b, ctx);
        if (!isfinite(fb))
            return HEV_ERR_NUMERIC;
    }
    return HEV_ERR_NUMERIC;
}

double hev_lag_step(double x, double u_gain, double tau, double dt)
{
    if (!(tau > 0.0))
        return u_gain;
    double e = exp(-dt / tau);
    return x * e + u_gain * (1.0 - e);
}
