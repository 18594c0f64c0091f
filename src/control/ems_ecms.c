/*
** ems_ecms.c - equivalent consumption minimisation strategy (see ems_opt.h,
** docs/energy-management.md).
*/
#include <math.h>

#include "control/ems_model.h"
#include "hevsim/ems_opt.h"
#include "hevsim/vehicle.h"

/* scratch slot: 1 while the engine is off after a forced stop (below). */
#define ECMS_FORCED_STOP 0

/* Equivalence factor s(SOC) (without updating the integral). */
static double ecms_factor(const hev_ems_params *p, const hev_ems_state *st, double soc)
{
    return p->ecms_s0 + p->ecms_kp * (p->soc_target - soc) + p->ecms_ki * st->integral;
}

static hev_status ecms_init(const hev_vehicle *veh, const hev_ems_params *p,
                            const hev_ems_context *ctx, hev_ems_state *st, hev_error *err)
{
    if (!veh->has_engine || !veh->has_store)
        return hev_error_set(err, HEV_ERR_MODE, NULL, 0, 0, "ems",
                             "ecms needs an engine and an energy store");
    if (!isfinite(p->ecms_s0) || !isfinite(p->ecms_kp) || !isfinite(p->ecms_ki))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "ems.ecms_s0",
                             "ECMS parameters must be finite");
    st->integral = 0.0;
    st->scratch[ECMS_FORCED_STOP] = 0.0;
    st->s = ecms_factor(p, st, ctx ? ctx->soc_initial : p->soc_target);
    return HEV_OK;
}

/*
** The off time a start waits for. A stop before the minimum on time
** (forced: no candidate with the engine on was admissible) shows that the
** start before it could not be kept; a start is then held back for the
** minimum on time as well (documented choice, docs/energy-management.md:
** the crank and the synchronisations around it cost more than the start
** could win, and in a dynamic run each takes the drive off the wheels).
*/
static double restart_hold(const hev_ems_params *p, const hev_ems_state *st)
{
    if (st->scratch[ECMS_FORCED_STOP] != 0.0 && p->t_min_on > p->t_min_off)
        return p->t_min_on;
    return p->t_min_off;
}

/* Does candidate u's SOC change dsoc keep the vehicle's window [lo, hi]
** (a hard constraint, as in DP; engine off (u = 0) may charge beyond hi:
** its regen excess goes to the friction brakes)? */
static bool keeps_window(double soc, double dsoc, int u, double lo, double hi)
{
    return !((dsoc < 0.0 && soc + dsoc < lo) || (dsoc > 0.0 && u != 0 && soc + dsoc > hi));
}

/*
** Nothing admissible: the candidate with the smallest shortfall among those
** the store delivers that keep the SOC window, so a demand no candidate
** meets is not met from the store's last reserve (the engine then cannot be
** started in a dynamic run: the vehicle would be stranded); among those,
** one that keeps the minimum on / off times (keep[u]) if any does, since
** switching meets no more of the demand than staying; none such: fallback,
** the smallest shortfall of all.
*/
static double least_within(const hev_store_pt *sp, double soc, double win_lo, double win_hi,
                           double dt, const hev_eval *ev, const int *ok, const int *keep,
                           const double *pe, int n, double fallback)
{
    double least = INFINITY, p = fallback;
    for (int pass = 0; pass < 2 && !isfinite(least); ++pass) {
        for (int u = 0; u < n; ++u) {
            double cur, pchem, dsoc;
            if ((pass == 0 && !keep[u]) || !ok[u] ||
                !hev_store_pt_power(sp, ev[u].p_batt, dt, &cur, &pchem, &dsoc))
                continue;
            if (!keeps_window(soc, dsoc, u, win_lo, win_hi))
                continue;
            if (ev[u].shortfall_force < least) {
                least = ev[u].shortfall_force;
                p = pe[u];
            }
        }
    }
    return p;
}

/*
** One decision. Candidates: off, then HEV_ECMS_LEVELS powers over the
** engine's range. Infeasible candidates (demand not met, limits) are skipped;
** so are those the store model cannot deliver and those that would take the
** SOC out of the vehicle's window [soc_min, soc_max], kept 0.005 inside the
** store's own hard window (regen with the engine off excepted). Minimum on/off times exclude
** switching unless only a switch meets the demand. When no candidate is feasible
** the one with the smallest shortfall is taken (the sim reports the miss),
** within the SOC window and the on / off times if any is (least_within).
*/
static hev_status ecms_decide(const hev_vehicle *veh, const hev_ems_params *p,
                              hev_ems_state *st, const hev_pt_state *pst,
                              const hev_demand *d, double *p_engine)
{
    double pmin = -1.0, pmax = -1.0;
    hev_status s = hev_pt_engine_power_range(veh, pst, d, &pmin, &pmax);
    if (s != HEV_OK)
        return s;
    const double lhv = veh->engine.fuel.lhv;
    hev_store_pt sp;
    hev_store_pt_at(&veh->store, pst->soc, d->dt, pst->v_bus, &sp);
    const double sf = ecms_factor(p, st, pst->soc);
    double win_lo, win_hi;
    hev_ems_soc_window(veh, &win_lo, &win_hi);
    const int have_on = pmax >= 0.0 && pmax >= pmin;
    const int n = 1 + (have_on ? HEV_ECMS_LEVELS : 0);
    /* switching allowed by the minimum on / off times (after a forced
    ** stop the off time is at least the on time: restart_hold)? */
    const int may_stop = !st->engine_on || st->t_on >= p->t_min_on;
    const int may_start = st->engine_on || st->t_off >= restart_hold(p, st);

    hev_eval ev[1 + HEV_ECMS_LEVELS];
    double pe[1 + HEV_ECMS_LEVELS];
    int adm[1 + HEV_ECMS_LEVELS], ok[1 + HEV_ECMS_LEVELS], keep[1 + HEV_ECMS_LEVELS];
    double least_short = INFINITY, least_p = -1.0; /* nothing admissible: smallest miss */
    for (int u = 0; u < n; ++u) {
        pe[u] = u == 0 ? -1.0
                       : (n == 2 ? pmax
                                 : pmin + (pmax - pmin) * (double)(u - 1) / (double)(n - 2));
        keep[u] = u == 0 ? may_stop : may_start;
        ok[u] = hev_pt_eval(veh, pst, d, pe[u], &ev[u]) == HEV_OK;
        if (!ok[u]) {
            ev[u].feasible = false;
            ev[u].flags = ~0u;
        } else {
            hev_ems_check_store(pst, &ev[u]);
        }
        if (ok[u] && ev[u].shortfall_force < least_short) {
            least_short = ev[u].shortfall_force;
            least_p = pe[u];
        }
    }
    hev_ems_admissible(ev, n, adm);
    double best_j = INFINITY, best_p = -1.0;     /* admissible, keeps the on/off times */
    double forced_j = INFINITY, forced_p = -1.0; /* feasible, breaks an on/off time */
    for (int u = 0; u < n; ++u) {
        if (!ok[u] || !adm[u])
            continue;
        double cur, pchem, dsoc;
        if (!hev_store_pt_power(&sp, ev[u].p_batt, d->dt, &cur, &pchem, &dsoc) && u != 0)
            continue; /* engine off keeps regen: excess goes to the friction brakes */
        /* the vehicle's SOC window is a hard constraint (as in DP) */
        if (!keeps_window(pst->soc, dsoc, u, win_lo, win_hi))
            continue;
        double j = ev[u].fuel_kg_s * lhv - sf * pchem; /* equivalent fuel power, W */
        if (!isfinite(j))
            continue;
        if (keep[u] && j < best_j) {
            best_j = j;
            best_p = pe[u];
        } else if (!keep[u] && ev[u].feasible && j < forced_j) {
            forced_j = j;
            forced_p = pe[u];
        }
    }
    if (isfinite(best_j))
        *p_engine = best_p;
    else if (isfinite(forced_j))
        *p_engine = forced_p;
    else
        *p_engine = least_within(&sp, pst->soc, win_lo, win_hi, d->dt, ev, ok, keep, pe, n,
                                 least_p);
    if (st->engine_on || *p_engine >= 0.0)
        st->scratch[ECMS_FORCED_STOP] = st->engine_on && !may_stop && *p_engine < 0.0;
    /* integral of the SOC error (anti-windup: only while s stays positive) */
    double e = p->soc_target - pst->soc;
    double integral = st->integral + e * d->dt;
    if (p->ecms_s0 + p->ecms_kp * e + p->ecms_ki * integral > 0.0)
        st->integral = integral;
    st->s = sf;
    return HEV_OK;
}

const hev_ems_strategy hev_ems_strategy_ecms = {
    "ecms",
    HEV_EMS_ECMS,
    (1u << HEV_ARCH_SERIES) | (1u << HEV_ARCH_PARALLEL) | (1u << HEV_ARCH_POWER_SPLIT) |
        (1u << HEV_ARCH_IDEAL_PARALLEL) | (1u << HEV_ARCH_P2),
    "equivalent consumption minimisation, equivalence factor with SOC feedback",
    ecms_init,
    ecms_decide,
    NULL,
};
