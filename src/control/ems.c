/*
** ems.c - energy-management strategies and their name table (see ems.h).
** Thermostat and power follower are the classic series-HEV strategies; the
** rule-based one serves parallel and power-split vehicles (and series).
*/
#include "hevsim/ems.h"

#include <math.h>
#include <string.h>

#include "hevsim/ems_opt.h" /* CONTROL: hev_ems_strategy_ecms, _dp */
#include "hevsim/numerics.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

#define ARCH_BIT(a) (1u << (unsigned)(a))
#define ALL_HYBRIDS \
    (ARCH_BIT(HEV_ARCH_SERIES) | ARCH_BIT(HEV_ARCH_PARALLEL) | ARCH_BIT(HEV_ARCH_POWER_SPLIT) | \
     ARCH_BIT(HEV_ARCH_IDEAL_PARALLEL) | ARCH_BIT(HEV_ARCH_P2))

/* ---- helpers ---------------------------------------------------------------- */

static double p_max_of(const hev_vehicle *veh, const hev_ems_params *p)
{
    return p->p_max > 0.0 && p->p_max < veh->p_engine_max ? p->p_max : veh->p_engine_max;
}

/* Would driving with the engine off fail to meet the demand (store limit)? */
/* (The engine-off evaluation is kept in st for the simulation to reuse.) */
static bool engine_needed(const hev_vehicle *veh, hev_ems_state *st, const hev_pt_state *pst,
                          const hev_demand *d)
{
    hev_eval *ev = &st->eval;
    if (hev_pt_eval(veh, pst, d, -1.0, ev) != HEV_OK)
        return true;
    st->eval_p = -1.0;
    st->eval_valid = true;
    return !ev->feasible && (ev->flags & HEV_PT_STORE_LIMIT) && d->wheel_force > 0.0;
}

/* Applies the minimum on / off times to a wanted state. */
static bool hold_times(const hev_ems_params *p, const hev_ems_state *st, bool want_on)
{
    if (st->engine_on && !want_on && st->t_on < p->t_min_on)
        return true;
    if (!st->engine_on && want_on && st->t_off < p->t_min_off)
        return false;
    return want_on;
}

/* ---- thermostat (series) ------------------------------------------------------ */
/* Engine on at soc <= soc_low, off at soc >= soc_high (hysteresis), at a
** fixed power (p_on, or the operating line's best-efficiency power). It also
** starts when the store alone cannot meet the demand. */
static hev_status thermostat_decide(const hev_vehicle *veh, const hev_ems_params *p,
                                    hev_ems_state *st, const hev_pt_state *pst,
                                    const hev_demand *d, double *p_engine)
{
    bool on = st->engine_on;
    if (pst->soc <= p->soc_low)
        on = true;
    else if (pst->soc >= p->soc_high)
        on = false;
    on = hold_times(p, st, on);
    double pw = p->p_on > 0.0 ? p->p_on : veh->p_engine_best;
    if (!on && engine_needed(veh, st, pst, d)) {
        on = true;
        double pz = hev_pt_engine_power_for_zero_store(veh, pst, d);
        if (pz > pw)
            pw = pz;
    }
    *p_engine = on ? hev_clamp(pw, 0.0, veh->p_engine_max) : -1.0;
    return HEV_OK;
}

/* ---- power follower (series) --------------------------------------------------- */
/* Engine follows the demand (the power that keeps the store idle) plus SOC
** feedback k_soc*(soc_target - soc), within [p_min, p_max]. On when the
** demand exceeds p_on_threshold or soc <= soc_low; off when the demand is
** below p_off_threshold and soc > soc_target, or soc >= soc_high;
** minimum on / off times. */
static hev_status follower_decide(const hev_vehicle *veh, const hev_ems_params *p,
                                  hev_ems_state *st, const hev_pt_state *pst,
                                  const hev_demand *d, double *p_engine)
{
    double pz = hev_pt_engine_power_for_zero_store(veh, pst, d);
    if (pz < 0.0)
        pz = 0.0;
    bool on = st->engine_on;
    if (!on && (pz > p->p_on_threshold || pst->soc <= p->soc_low))
        on = true;
    else if (on && ((pz < p->p_off_threshold && pst->soc > p->soc_target) ||
                    pst->soc >= p->soc_high))
        on = false;
    on = hold_times(p, st, on);
    if (!on && engine_needed(veh, st, pst, d))
        on = true;
    if (!on) {
        *p_engine = -1.0;
        return HEV_OK;
    }
    double pw = pz + p->k_soc * (p->soc_target - pst->soc);
    *p_engine = hev_clamp(pw, p->p_min, p_max_of(veh, p));
    return HEV_OK;
}

/* ---- rule-based (parallel, power split, series) ------------------------------- */
/* Electric driving while soc > soc_ev_min, speed < v_engine_on and the
** demand < p_on_threshold (once on: < p_off_threshold, after t_min_on);
** otherwise the engine follows the demand plus SOC correction in
** [p_min, p_max]. */
static hev_status rule_decide(const hev_vehicle *veh, const hev_ems_params *p, hev_ems_state *st,
                              const hev_pt_state *pst, const hev_demand *d, double *p_engine)
{
    double pz = hev_pt_engine_power_for_zero_store(veh, pst, d);
    if (pz < 0.0)
        pz = 0.0;
    double thr = st->engine_on ? p->p_off_threshold : p->p_on_threshold;
    bool ev_ok = pst->soc > p->soc_ev_min && d->v < p->v_engine_on && pz < thr;
    bool on = hold_times(p, st, !ev_ok);
    if (!on && engine_needed(veh, st, pst, d))
        on = true;
    if (!on) {
        *p_engine = -1.0;
        return HEV_OK;
    }
    double pw = pz + p->k_soc * (p->soc_target - pst->soc);
    *p_engine = hev_clamp(pw, p->p_min, p_max_of(veh, p));
    return HEV_OK;
}

/* ---- conventional / BEV ---------------------------------------------------------- */
static hev_status engine_decide(const hev_vehicle *veh, const hev_ems_params *p,
                                hev_ems_state *st, const hev_pt_state *pst,
                                const hev_demand *d, double *p_engine)
{
    (void)p;
    (void)st;
    double pz = hev_pt_engine_power_for_zero_store(veh, pst, d);
    *p_engine = pz > 0.0 ? pz : 0.0;
    return HEV_OK;
}

static hev_status electric_decide(const hev_vehicle *veh, const hev_ems_params *p,
                                  hev_ems_state *st, const hev_pt_state *pst,
                                  const hev_demand *d, double *p_engine)
{
    (void)veh;
    (void)p;
    (void)st;
    (void)pst;
    (void)d;
    *p_engine = -1.0;
    return HEV_OK;
}

static const hev_ems_strategy s_thermostat = {
    "thermostat", HEV_EMS_THERMOSTAT, ARCH_BIT(HEV_ARCH_SERIES),
    "series: engine on at soc_low, off at soc_high, fixed best-efficiency power",
    NULL, thermostat_decide, NULL};
static const hev_ems_strategy s_follower = {
    "power_follower", HEV_EMS_POWER_FOLLOWER, ARCH_BIT(HEV_ARCH_SERIES),
    "series: engine follows demand + SOC feedback within [p_min, p_max]",
    NULL, follower_decide, NULL};
static const hev_ems_strategy s_rule = {
    "rule", HEV_EMS_RULE, ALL_HYBRIDS,
    "rule-based: electric at low power/speed when SOC allows, else follow demand + SOC",
    NULL, rule_decide, NULL};
static const hev_ems_strategy s_engine = {
    "engine", HEV_EMS_ENGINE, ARCH_BIT(HEV_ARCH_CONVENTIONAL) | ARCH_BIT(HEV_ARCH_IDEAL_PARALLEL),
    "conventional: the engine is always on and follows the demand", NULL, engine_decide, NULL};
static const hev_ems_strategy s_electric = {
    "electric", HEV_EMS_ELECTRIC, ARCH_BIT(HEV_ARCH_BEV),
    "battery-electric: no engine", NULL, electric_decide, NULL};

/* The name table. CONTROL: add the ECMS and DP entries here (one line each,
** e.g. &hev_ems_strategy_ecms, &hev_ems_strategy_dp from ems_opt.h). */
static const hev_ems_strategy *const strategies[] = {
    &s_thermostat,
    &s_follower,
    &s_rule,
    &s_engine,
    &s_electric,
    /* ---- CONTROL: ecms, dp ---- */
    &hev_ems_strategy_ecms,
    &hev_ems_strategy_dp,
    &hev_ems_strategy_fastsim, /* ems_fastsim.c */
    NULL,
};

const hev_ems_strategy *hev_ems_at(int i)
{
    int n = (int)(sizeof strategies / sizeof strategies[0]) - 1;
    return (i >= 0 && i < n) ? strategies[i] : NULL;
}

const hev_ems_strategy *hev_ems_find(const char *name)
{
    for (int i = 0; name && hev_ems_at(i); ++i)
        if (strcmp(hev_ems_at(i)->name, name) == 0)
            return hev_ems_at(i);
    return NULL;
}

const hev_ems_strategy *hev_ems_by_kind(hev_ems_kind kind)
{
    for (int i = 0; hev_ems_at(i); ++i)
        if (hev_ems_at(i)->kind == kind)
            return hev_ems_at(i);
    return NULL;
}

const char *hev_ems_kind_name(hev_ems_kind kind)
{
    static const char *const names[HEV_EMS_KIND_COUNT] = {
        "thermostat", "power_follower", "rule", "engine", "electric", "ecms", "dp", "fastsim"};
    return (kind >= 0 && kind < HEV_EMS_KIND_COUNT) ? names[kind] : "?";
}

hev_status hev_ems_init_limited(const hev_ems_strategy *s, const hev_vehicle *veh,
                                const hev_ems_params *p, const hev_ems_context *ctx,
                                const struct hev_limits *limits, double memory_used_bytes,
                                hev_ems_state *st, hev_error *err)
{
    memset(st, 0, sizeof *st);
    if (!s || !veh || !p)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "ems", "no strategy");
    if (!(s->archs & ARCH_BIT(veh->arch)))
        return hev_error_set(err, HEV_ERR_MODE, NULL, 0, 0, "ems",
                             "strategy '%s' does not support a %s vehicle", s->name,
                             hev_arch_name(veh->arch));
    st->strategy = s;
    st->t_off = 1e9; /* long off: a first start is never held back by t_min_off */
    st->limits = limits;
    st->memory_used_bytes = memory_used_bytes;
    return s->init ? s->init(veh, p, ctx, st, err) : HEV_OK;
}

hev_status hev_ems_init(const hev_ems_strategy *s, const hev_vehicle *veh,
                        const hev_ems_params *p, const hev_ems_context *ctx,
                        hev_ems_state *st, hev_error *err)
{
    return hev_ems_init_limited(s, veh, p, ctx, NULL, 0.0, st, err);
}

hev_status hev_ems_decide(const hev_vehicle *veh, const hev_ems_params *p, hev_ems_state *st,
                          const hev_pt_state *pst, const hev_demand *d, double *p_engine)
{
    if (!st || !st->strategy)
        return HEV_ERR_ARG;
    st->eval_valid = false;
    hev_status s = st->strategy->decide(veh, p, st, pst, d, p_engine);
    if (s != HEV_OK)
        return s;
    if (st->eval_valid && st->eval_p != *p_engine)
        st->eval_valid = false; /* kept for another power than decided */
    bool on = *p_engine >= 0.0;
    st->prev_on = st->engine_on;
    st->prev_t_on = st->t_on;
    if (on) {
        st->t_on = st->engine_on ? st->t_on + d->dt : d->dt;
        st->t_off = 0.0;
    } else {
        st->t_off = st->engine_on ? d->dt : st->t_off + d->dt;
        st->t_on = 0.0;
    }
    st->engine_on = on;
    st->step++;
    return HEV_OK;
}

void hev_ems_keep_on(hev_ems_state *st, double dt)
{
    if (st->engine_on)
        return;
    st->t_on = st->prev_on ? st->prev_t_on + dt : dt;
    st->t_off = 0.0;
    st->engine_on = true;
}

void hev_ems_release(hev_ems_state *st)
{
    if (st && st->strategy && st->strategy->release)
        st->strategy->release(st);
    if (st)
        st->plan = NULL;
}
