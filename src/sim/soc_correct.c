/* soc_correct.c - SOC-corrected fuel economy: iterated and J1711-style linear
** (see include/hevsim/soc_correct.h, docs/energy-management.md). */
#include "hevsim/soc_correct.h"

#include <math.h>
#include <string.h>

#include "hevsim/numerics.h"

hev_soc_corr_options hev_soc_corr_options_default(void)
{
    hev_soc_corr_options o;
    o.tol_soc = 1e-4;
    o.max_runs = 12;
    o.spread = 0.03;
    o.points = 3;
    o.soc_lo = 0.05;
    o.soc_hi = 0.95;
    return o;
}

/* One full run at initial SOC s0; *g = final - initial. */
static hev_status run_at(hev_sim *sim, double s0, hev_results *res, double *g, hev_error *err)
{
    hev_status s = hev_sim_set_soc_initial(sim, s0);
    if (s != HEV_OK)
        return hev_error_set(err, s, NULL, 0, 0, "soc_initial",
                             "cannot set initial SOC %g", s0);
    s = hev_sim_run(sim, res, err);
    if (s != HEV_OK)
        return s;
    *g = res->soc_final - res->soc_initial;
    return HEV_OK;
}

/* Net energy gained by the store's chemistry over a run, J. */
static double store_gain_j(const hev_results *r)
{
    return -r->audit.store_j;
}

hev_status hev_sim_soc_corrected(hev_sim *sim, const hev_soc_corr_options *opt_in,
                                 const hev_results *nominal, hev_soc_corrected *out, hev_results *balanced,
                                 hev_error *err)
{
    hev_soc_corr_options opt = opt_in ? *opt_in : hev_soc_corr_options_default();
    if (opt.points < 2)
        opt.points = 2;
    if (opt.max_runs < 1)
        opt.max_runs = 1;
    if (!(opt.soc_hi > opt.soc_lo)) {
        opt.soc_lo = 0.05;
        opt.soc_hi = 0.95;
    }
    memset(out, 0, sizeof *out);
    out->iter_fuel_l_per_100km = NAN;
    out->lin_fuel_l_per_100km = NAN;
    hev_error_clear(err);

    /* nominal run: the sim's own initial SOC */
    hev_results nom, r;
    hev_status s = HEV_OK;
    if (nominal)
        nom = *nominal;
    else if ((s = hev_sim_run(sim, &nom, err)) != HEV_OK)
        return s;
    const double s_nom = nom.soc_initial;
    if (nom.soc_correction == HEV_SOCCOR_NONE || nom.soc_correction == HEV_SOCCOR_NOT_APPLICABLE) {
        /* no store (conventional) or no fuel (BEV): nothing to balance */
        out->method = nom.soc_correction;
        out->fuel_l_per_100km = nom.fuel_l_per_100km_soc_corrected;
        if (balanced)
            *balanced = nom;
        return HEV_OK;
    }

    /* ---- (a) iterate the initial SOC ----------------------------------- */
    double x0 = s_nom, g0 = nom.soc_final - nom.soc_initial;
    hev_results best = nom;
    double best_abs = fabs(g0);
    int runs = 1;
    if (fabs(g0) > opt.tol_soc) {
        /* tightest sign-change bracket among all evaluated points */
        double xp = NAN, gp = NAN, xm = NAN, gm = NAN; /* g > 0 at xp, g < 0 at xm */
        double x1 = hev_clamp(x0 + g0, opt.soc_lo, opt.soc_hi); /* fixed-point step */
        double g1 = g0;
        int bisect_next = 0;
        for (;;) {
            /* add (x0, g0) to the bracket */
            if (g0 > 0.0 && (isnan(xp) || isnan(xm) || fabs(x0 - xm) < fabs(xp - xm)))
                xp = x0, gp = g0;
            if (g0 < 0.0 && (isnan(xm) || isnan(xp) || fabs(x0 - xp) < fabs(xm - xp)))
                xm = x0, gm = g0;
            if (runs >= opt.max_runs || x1 == x0)
                break;
            s = run_at(sim, x1, &r, &g1, err);
            if (s != HEV_OK) {
                /* a run that fails from this initial SOC (e.g. the store
                ** cannot take what the strategy asks at the window's edge)
                ** ends the search: keep what was found, report the failure */
                if (s == HEV_ERR_NOMEM || s == HEV_ERR_ARG) {
                    hev_sim_set_soc_initial(sim, s_nom);
                    return s;
                }
                out->failed_runs++;
                out->first_failure = s;
                s = HEV_OK;
                break;
            }
            ++runs;
            if (fabs(g1) < best_abs) {
                best_abs = fabs(g1);
                best = r;
            }
            if (fabs(g1) <= opt.tol_soc)
                break;
            double xn;
            int bracketed = (g1 > 0.0 && !isnan(xm)) || (g1 < 0.0 && !isnan(xp)) ||
                            (!isnan(xp) && !isnan(xm));
            if (bracketed) {
                /* bracket including the new point */
                double ax = g1 > 0.0 ? x1 : xp, ag = g1 > 0.0 ? g1 : gp;
                double bx = g1 < 0.0 ? x1 : xm, bg = g1 < 0.0 ? g1 : gm;
                if (g1 > 0.0 && !isnan(xp) && fabs(xp - bx) < fabs(x1 - bx))
                    ax = xp, ag = gp;
                if (g1 < 0.0 && !isnan(xm) && fabs(xm - ax) < fabs(x1 - ax))
                    bx = xm, bg = gm;
                /* false position, every other step bisection (guaranteed shrink) */
                xn = bisect_next ? 0.5 * (ax + bx) : ax - ag * (bx - ax) / (bg - ag);
                bisect_next = !bisect_next;
                if (!(xn > fmin(ax, bx) && xn < fmax(ax, bx)))
                    xn = 0.5 * (ax + bx);
            } else if (fabs(g1 - g0) < 0.05 * fabs(x1 - x0)) {
                /* final SOC follows the initial one almost one-to-one (|dg/ds0|
                ** < 0.05: the strategy returns to wherever it starts, e.g. DP):
                ** no root within reach; (b) around the best point instead */
                break;
            } else if (g1 != g0) {
                xn = x1 - g1 * (x1 - x0) / (g1 - g0); /* secant */
                xn = hev_clamp(xn, x1 - 0.2, x1 + 0.2); /* no bracket yet: bounded step */
            } else {
                xn = x1 + g1;
            }
            xn = hev_clamp(xn, opt.soc_lo, opt.soc_hi);
            x0 = x1;
            g0 = g1;
            x1 = xn; /* x1 == x0 (pinned at the window edge) ends the loop above */
        }
    }
    out->iter_runs = runs;
    out->iter_converged = best_abs <= opt.tol_soc;
    out->iter_soc_initial = best.soc_initial;
    out->iter_soc_final = best.soc_final;
    if (out->iter_converged)
        out->iter_fuel_l_per_100km = best.fuel_l_per_100km;

    /* ---- (b) J1711-style linear correction ----------------------------- */
    double sx = 0, sy = 0, sxx = 0, sxy = 0, demin = INFINITY, demax = -INFINITY;
    double fuel_energy = 0.0;
    int n = 0;
    /* centred on the initial SOC closest to balance found by (a), so that
    ** the points straddle dE = 0 (interpolation rather than extrapolation) */
    const double s_c = hev_clamp(best.soc_initial, opt.soc_lo, opt.soc_hi);
    out->lin_soc_centre = s_c;
    for (int j = 0; j < opt.points; ++j) {
        double x = s_c - opt.spread + 2.0 * opt.spread * (double)j / (double)(opt.points - 1);
        x = hev_clamp(x, opt.soc_lo, opt.soc_hi);
        double g;
        const hev_results *rr = &r;
        if (x == best.soc_initial) {
            rr = &best;
        } else {
            s = run_at(sim, x, &r, &g, err);
            if (s != HEV_OK) {
                if (s == HEV_ERR_NOMEM || s == HEV_ERR_ARG) {
                    hev_sim_set_soc_initial(sim, s_nom);
                    return s;
                }
                out->failed_runs++; /* this point is left out of the regression */
                if (out->first_failure == HEV_OK)
                    out->first_failure = s;
                s = HEV_OK;
                continue;
            }
        }
        double de = store_gain_j(rr), f = rr->fuel_l_per_100km;
        sx += de;
        sy += f;
        sxx += de * de;
        sxy += de * f;
        demin = fmin(demin, de);
        demax = fmax(demax, de);
        fuel_energy = fmax(fuel_energy, rr->audit.fuel_j);
        ++n;
    }
    out->lin_runs = n;
    if (n < 2 && !out->iter_converged) {
        hev_sim_set_soc_initial(sim, s_nom);
        return hev_error_set(err, out->first_failure != HEV_OK ? out->first_failure
                                                               : HEV_ERR_NUMERIC,
                             NULL, 0, 0, "soc_correction",
                             "no balanced run and fewer than 2 runs for the linear "
                             "correction (%d runs failed)", out->failed_runs);
    }
    out->lin_de_min_j = demin;
    out->lin_de_max_j = demax;
    double mx = sx / n, my = sy / n, vxx = sxx / n - mx * mx;
    double scale = fmax(fuel_energy, 1.0);
    if (demax - demin < 1e-3 * scale) {
        /* no usable spread in dE (e.g. DP, which balances itself from any
        ** start): the centre run with the simulation's own single-run
        ** correction of its small residual (results.h), valid when every
        ** run is nearly balanced */
        (void)my;
        out->lin_slope = 0.0;
        out->lin_fuel_l_per_100km = best.fuel_l_per_100km_soc_corrected;
        out->lin_ok = fmax(fabs(demin), fabs(demax)) < 1e-3 * scale;
    } else {
        double b = (sxy / n - mx * my) / vxx;
        out->lin_slope = b * 3.6e6; /* per kWh */
        out->lin_fuel_l_per_100km = my - b * mx;
        out->lin_ok = isfinite(out->lin_fuel_l_per_100km);
    }

    /* ---- choice --------------------------------------------------------- */
    if (out->iter_converged) {
        out->method = HEV_SOCCOR_ITERATED;
        out->fuel_l_per_100km = out->iter_fuel_l_per_100km;
        if (balanced)
            *balanced = best;
    } else {
        out->method = HEV_SOCCOR_LINEAR;
        out->fuel_l_per_100km = out->lin_fuel_l_per_100km;
        if (balanced)
            *balanced = nom;
    }
    if (balanced) {
        balanced->fuel_l_per_100km_soc_corrected = out->fuel_l_per_100km;
        balanced->soc_correction = out->method;
    }
    hev_sim_set_soc_initial(sim, s_nom);
    return HEV_OK;
}
