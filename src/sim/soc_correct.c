/* soc_correct.c - SOC-corrected fuel economy: iterated and J1711-style linear
** (see include/hevsim/soc_correct.h, docs/energy-management.md). */
#include "hevsim/soc_correct.h"

#include <math.h>
#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/units.h"

hev_soc_corr_options hev_soc_corr_options_default(void)
{
    hev_soc_corr_options o;
    o.tol_soc = 1e-4;
    o.max_runs = 12;
    o.spread = 0.03;
    o.points = 3;
    o.soc_lo = 0.05;
    o.soc_hi = 0.95;
    o.linear = true;
    return o;
}

/* A trial run must drive the nominal run's distance within this share. */
#define DISTANCE_SHARE 0.99

/*
** One full run at initial SOC s0; *g = final - initial. A run that drives
** less than DISTANCE_SHARE of the nominal run's distance d_nom is a failed
** run, not a point of the balance: a car stranded at the window's floor
** (in a dynamic run a store at its floor cannot crank the engine) burns
** nothing and ends where it started, a "balance" at 0 L/100 km.
*/
static hev_status run_at(hev_sim *sim, double s0, double d_nom, hev_results *res, double *g,
                         hev_error *err)
{
    hev_status s = hev_sim_set_soc_initial(sim, s0);
    if (s != HEV_OK)
        return hev_error_set(err, s, NULL, 0, 0, "soc_initial",
                             "cannot set initial SOC %g", s0);
    s = hev_sim_run(sim, res, err);
    if (s != HEV_OK)
        return s;
    if (res->distance_m < DISTANCE_SHARE * d_nom)
        return hev_error_set(err, HEV_ERR_INFEASIBLE, NULL, 0, 0, "soc_initial",
                             "the run from SOC %g drove %.3f km of the nominal run's %.3f km",
                             s0, res->distance_m / 1e3, d_nom / 1e3);
    *g = res->soc_final - res->soc_initial;
    return HEV_OK;
}

/* Net energy gained by the store's chemistry over a run, J. */
static double store_gain_j(const hev_results *r)
{
    return -r->audit.store_j;
}

/* Options as given, with out-of-range ones replaced by what works. */
static hev_soc_corr_options options_normalized(const hev_soc_corr_options *opt_in)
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
    return opt;
}

/*
** A run that failed from some initial SOC (e.g. the store cannot take what
** the strategy asks at the window's edge) is counted and the search goes on
** without it; out of memory, a resource limit or a bad argument is fatal
** (no other initial SOC changes them; true: the sim is
** set back to its own initial SOC and the caller returns the status).
*/
static bool run_failed(hev_sim *sim, double s_nom, hev_status s, hev_soc_corrected *out)
{
    if (s == HEV_ERR_NOMEM || s == HEV_ERR_RESOURCE || s == HEV_ERR_ARG) {
        hev_sim_set_soc_initial(sim, s_nom);
        return true;
    }
    out->failed_runs++;
    if (out->first_failure == HEV_OK)
        out->first_failure = s;
    return false;
}

/* ---- (a) iterate the initial SOC --------------------------------------------- */

/* The search's points: the last evaluated (x0, g0), the next to run x1, and
** the tightest sign-change bracket among all evaluated points. */
typedef struct soc_search {
    double x0, g0, x1;
    double xp, gp, xm, gm; /* g > 0 at xp, g < 0 at xm; NAN: none yet */
    int bisect_next;
} soc_search;

/* Adds (x0, g0) to the bracket where it tightens it. */
static void bracket_add(soc_search *q)
{
    if (q->g0 > 0.0 && (isnan(q->xp) || isnan(q->xm) || fabs(q->x0 - q->xm) < fabs(q->xp - q->xm)))
        q->xp = q->x0, q->gp = q->g0;
    if (q->g0 < 0.0 && (isnan(q->xm) || isnan(q->xp) || fabs(q->x0 - q->xp) < fabs(q->xm - q->xp)))
        q->xm = q->x0, q->gm = q->g0;
}

/*
** The next initial SOC after the run at x1 gave g1 (unclamped): false
** position inside a bracket, every other step bisection (a guaranteed
** shrink); else a bounded secant step. false: no root within reach (the
** final SOC follows the initial one almost one-to-one, |dg/ds0| < 0.05, the
** strategy returns to wherever it starts, e.g. DP).
*/
static bool next_soc(soc_search *q, double g1, double *xn)
{
    const double x0 = q->x0, g0 = q->g0, x1 = q->x1;
    int bracketed = (g1 > 0.0 && !isnan(q->xm)) || (g1 < 0.0 && !isnan(q->xp)) ||
                    (!isnan(q->xp) && !isnan(q->xm));
    if (bracketed) {
        /* bracket including the new point */
        double ax = g1 > 0.0 ? x1 : q->xp, ag = g1 > 0.0 ? g1 : q->gp;
        double bx = g1 < 0.0 ? x1 : q->xm, bg = g1 < 0.0 ? g1 : q->gm;
        if (g1 > 0.0 && !isnan(q->xp) && fabs(q->xp - bx) < fabs(x1 - bx))
            ax = q->xp, ag = q->gp;
        if (g1 < 0.0 && !isnan(q->xm) && fabs(q->xm - ax) < fabs(x1 - ax))
            bx = q->xm, bg = q->gm;
        *xn = q->bisect_next ? 0.5 * (ax + bx) : ax - ag * (bx - ax) / (bg - ag);
        q->bisect_next = !q->bisect_next;
        if (!(*xn > fmin(ax, bx) && *xn < fmax(ax, bx)))
            *xn = 0.5 * (ax + bx);
    } else if (fabs(g1 - g0) < 0.05 * fabs(x1 - x0)) {
        return false;
    } else if (g1 != g0) {
        *xn = x1 - g1 * (x1 - x0) / (g1 - g0);    /* secant */
        *xn = hev_clamp(*xn, x1 - 0.2, x1 + 0.2); /* no bracket yet: bounded step */
    } else {
        *xn = x1 + g1;
    }
    return true;
}

/*
** (a): runs from new initial SOCs until one ends where it started (|g| <=
** tol_soc), starting with a fixed-point step from the nominal run; a failed
** run ends the search (keeping what was found, the failure counted). *best
** is the run closest to balance, *runs counts the runs with the nominal.
*/
static hev_status iterate_soc(hev_sim *sim, const hev_soc_corr_options *opt,
                              const hev_results *nom, hev_soc_corrected *out, hev_results *best,
                              int *runs, hev_error *err)
{
    soc_search q = {nom->soc_initial, nom->soc_final - nom->soc_initial, 0.0,
                    NAN, NAN, NAN, NAN, 0};
    *best = *nom;
    double best_abs = fabs(q.g0);
    *runs = 1;
    if (!(fabs(q.g0) > opt->tol_soc))
        return HEV_OK;
    q.x1 = hev_clamp(q.x0 + q.g0, opt->soc_lo, opt->soc_hi); /* fixed-point step */
    for (;;) {
        bracket_add(&q);
        if (*runs >= opt->max_runs || q.x1 == q.x0)
            break; /* out of runs, or pinned at the window's edge */
        hev_results r;
        double g1 = 0.0, xn = 0.0; /* (run_at sets g1 on success) */
        hev_status s = run_at(sim, q.x1, nom->distance_m, &r, &g1, err);
        if (s != HEV_OK)
            return run_failed(sim, nom->soc_initial, s, out) ? s : HEV_OK;
        ++*runs;
        if (fabs(g1) < best_abs) {
            best_abs = fabs(g1);
            *best = r;
        }
        if (fabs(g1) <= opt->tol_soc || !next_soc(&q, g1, &xn))
            break; /* balanced; or no root within reach: (b) around the best point */
        q.x0 = q.x1;
        q.g0 = g1;
        q.x1 = hev_clamp(xn, opt->soc_lo, opt->soc_hi);
    }
    return HEV_OK;
}

/* ---- (b) J1711-style linear correction ------------------------------------------ */

/* Sums of the least-squares line fuel = a + b*dE over the points. */
typedef struct lin_sums {
    double sx, sy, sxx, sxy, demin, demax, fuel_energy;
    int n;
} lin_sums;

static void lin_add(lin_sums *L, const hev_results *rr)
{
    double de = store_gain_j(rr), f = rr->fuel_l_per_100km;
    L->sx += de;
    L->sy += f;
    L->sxx += de * de;
    L->sxy += de * f;
    L->demin = fmin(L->demin, de);
    L->demax = fmax(L->demax, de);
    L->fuel_energy = fmax(L->fuel_energy, rr->audit.fuel_j);
    ++L->n;
}

/*
** (b)'s runs at opt->points initial SOCs over s_c +- spread, centred on the
** initial SOC closest to balance that (a) found, so that the points straddle
** dE = 0 (interpolation rather than extrapolation); a failed run is left out
** of the regression.
*/
static hev_status linear_points(hev_sim *sim, const hev_soc_corr_options *opt,
                                const hev_results *nom, const hev_results *best,
                                hev_soc_corrected *out, lin_sums *L, hev_error *err)
{
    memset(L, 0, sizeof *L);
    L->demin = INFINITY;
    L->demax = -INFINITY;
    const double s_c = hev_clamp(best->soc_initial, opt->soc_lo, opt->soc_hi);
    out->lin_soc_centre = s_c;
    for (int j = 0; j < opt->points; ++j) {
        double x = s_c - opt->spread + 2.0 * opt->spread * (double)j / (double)(opt->points - 1);
        x = hev_clamp(x, opt->soc_lo, opt->soc_hi);
        if (x == best->soc_initial) {
            lin_add(L, best);
            continue;
        }
        hev_results r;
        double g;
        hev_status s = run_at(sim, x, nom->distance_m, &r, &g, err);
        if (s == HEV_OK)
            lin_add(L, &r);
        else if (run_failed(sim, nom->soc_initial, s, out))
            return s;
    }
    return HEV_OK;
}

/*
** (b)'s line: the intercept at dE = 0. With no usable spread in dE (e.g. DP,
** which balances itself from any start) the centre run with the
** simulation's own single-run correction of its small residual (results.h),
** valid when every run is nearly balanced.
*/
static void linear_fit(const lin_sums *L, const hev_results *best, hev_soc_corrected *out)
{
    const int n = L->n;
    out->lin_de_min_j = L->demin;
    out->lin_de_max_j = L->demax;
    double mx = L->sx / n, my = L->sy / n, vxx = L->sxx / n - mx * mx;
    double scale = fmax(L->fuel_energy, 1.0);
    if (L->demax - L->demin < 1e-3 * scale) {
        out->lin_slope = 0.0;
        out->lin_fuel_l_per_100km = best->fuel_l_per_100km_soc_corrected;
        out->lin_ok = fmax(fabs(L->demin), fabs(L->demax)) < 1e-3 * scale;
    } else {
        double b = (L->sxy / n - mx * my) / vxx;
        out->lin_slope = b * HEV_KWH_J; /* per kWh */
        out->lin_fuel_l_per_100km = my - b * mx;
        out->lin_ok = isfinite(out->lin_fuel_l_per_100km);
    }
}

/* ---- both, and the choice ----------------------------------------------------- */

/* The reported figure: (a) when it converged, else (b) (soc_correct.h). */
static void choose(hev_soc_corrected *out, const hev_results *nom, const hev_results *best,
                   hev_results *balanced)
{
    if (out->iter_converged) {
        out->method = HEV_SOCCOR_ITERATED;
        out->fuel_l_per_100km = out->iter_fuel_l_per_100km;
        if (balanced)
            *balanced = *best;
    } else {
        out->method = HEV_SOCCOR_LINEAR;
        out->fuel_l_per_100km = out->lin_fuel_l_per_100km;
        if (balanced)
            *balanced = *nom;
    }
    if (balanced) {
        balanced->fuel_l_per_100km_soc_corrected = out->fuel_l_per_100km;
        balanced->soc_correction = out->method;
    }
}

hev_status hev_sim_soc_corrected(hev_sim *sim, const hev_soc_corr_options *opt_in,
                                 const hev_results *nominal, hev_soc_corrected *out,
                                 hev_results *balanced, hev_error *err)
{
    const hev_soc_corr_options opt = options_normalized(opt_in);
    memset(out, 0, sizeof *out);
    out->iter_fuel_l_per_100km = NAN;
    out->lin_fuel_l_per_100km = NAN;
    hev_error_clear(err);

    /* nominal run: the sim's own initial SOC */
    hev_results nom, best;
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
    int runs;
    if ((s = iterate_soc(sim, &opt, &nom, out, &best, &runs, err)) != HEV_OK)
        return s;
    out->iter_runs = runs;
    out->iter_converged = fabs(best.soc_final - best.soc_initial) <= opt.tol_soc;
    out->iter_soc_initial = best.soc_initial;
    out->iter_soc_final = best.soc_final;
    if (out->iter_converged)
        out->iter_fuel_l_per_100km = best.fuel_l_per_100km;

    if (out->iter_converged && !opt.linear) { /* (a) is the figure: (b) not asked for */
        out->lin_fuel_l_per_100km = NAN;
        choose(out, &nom, &best, balanced);
        hev_sim_set_soc_initial(sim, s_nom);
        return HEV_OK;
    }
    lin_sums L;
    if ((s = linear_points(sim, &opt, &nom, &best, out, &L, err)) != HEV_OK)
        return s;
    out->lin_runs = L.n;
    if (L.n < 2 && !out->iter_converged) {
        hev_sim_set_soc_initial(sim, s_nom);
        return hev_error_set(err, out->first_failure != HEV_OK ? out->first_failure
                                                               : HEV_ERR_NUMERIC,
                             NULL, 0, 0, "soc_correction",
                             "no balanced run and fewer than 2 runs for the linear "
                             "correction (%d runs failed)", out->failed_runs);
    }
    linear_fit(&L, &best, out);
    choose(out, &nom, &best, balanced);
    hev_sim_set_soc_initial(sim, s_nom);
    return HEV_OK;
}

hev_status hev_sim_balance(hev_sim *sim, const hev_vehicle *veh, hev_results *res,
                           hev_error *err)
{
    hev_error_clear(err);
    if (!sim || !veh || !res)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL, "bad arguments");
    if (!veh->has_engine || !veh->has_store)
        return HEV_OK;
    /* FASTSim's strategy: FASTSim's own iteration, so the figure is FASTSim's */
    const char *ems = hev_sim_get_info(sim).ems;
    if (ems && !strcmp(ems, "fastsim") && veh->ems.fastsim.ess_energy > 0.0) {
        hev_fastsim_balanced b;
        const double s_nom = res->soc_initial;
        hev_status s = hev_sim_fastsim_balance(sim, veh, res, &b, err);
        hev_sim_set_soc_initial(sim, s_nom);
        if (s == HEV_ERR_NOMEM || s == HEV_ERR_RESOURCE)
            return s;
        hev_error_clear(err);
        if (s == HEV_OK && b.converged && isfinite(b.results.fuel_l_per_100km)) {
            res->fuel_l_per_100km_soc_corrected = b.results.fuel_l_per_100km;
            res->soc_correction = HEV_SOCCOR_ITERATED;
            return HEV_OK;
        }
    }
    hev_soc_corr_options o = hev_soc_corr_options_default();
    o.soc_lo = veh->soc_min;
    o.soc_hi = veh->soc_max;
    o.linear = false; /* the figure is (a)'s when it converges: (b) only as its fallback */
    hev_soc_corrected c;
    hev_status s = hev_sim_soc_corrected(sim, &o, res, &c, NULL, err);
    if (s == HEV_ERR_NOMEM || s == HEV_ERR_RESOURCE || s == HEV_ERR_ARG)
        return s;
    hev_error_clear(err);
    if (s == HEV_OK && isfinite(c.fuel_l_per_100km)) {
        res->fuel_l_per_100km_soc_corrected = c.fuel_l_per_100km;
        res->soc_correction = c.method;
    }
    return HEV_OK;
}
