/*
** ems.h - energy management: each step, choose the engine power request
** (and with it on/off) that hev_pt_eval() then executes.
**
** A strategy is a named entry of a table (hev_ems_find("thermostat")), so
** that `hevsim run ... --ems NAME` selects one. Strategies implemented in
** src/control/ems.c: "thermostat" and "power_follower" (series), "rule" (parallel,
** power split; also runs series), "engine" (conventional: the engine always
** follows the demand) and "electric" (BEV: engine never on). ECMS and
** dynamic programming live in their own files (src/control/ems_ecms.c, src/numerics/dp.c) and
** add their entries to the table in src/control/ems.c.
**
** Parameters (hev_ems_params, ems_params.h) come from the vehicle file's
** `ems:` mapping; state (hev_ems_state) is owned by the simulation, one per
** run.
*/
#ifndef HEVSIM_EMS_H
#define HEVSIM_EMS_H

#include <stdbool.h>

#include "hevsim/ems_params.h"
#include "hevsim/powertrain.h"
#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Per-run state of a strategy. Zeroed by hev_ems_init(). */
typedef struct hev_ems_state {
    const struct hev_ems_strategy *strategy; /* selected entry */
    bool engine_on;      /* decision of the previous step */
    double t_on;         /* time the engine has been on (since last start), s */
    double t_off;        /* time it has been off, s */
    bool prev_on;        /* engine_on and t_on before the last decision (hev_ems_keep_on) */
    double prev_t_on;
    double integral;     /* integrator for SOC feedback (strategy-defined) */
    double s;            /* current equivalence factor (ECMS), - */
    long step;           /* index of the step being decided */
    void *plan;          /* strategy-owned data (e.g. the DP policy), freed by release */
    double scratch[8];   /* strategy-defined */
    /* An evaluation the strategy made while deciding, at the very state and
    ** demand it was given and at engine power eval_p (W, < 0: off): the
    ** simulation reuses it when the decision is that power instead of
    ** evaluating again (hev_ems_decide clears it; strategies may leave it). */
    bool eval_valid;
    double eval_p;
    hev_eval eval;
    /* Resource limits a strategy's init checks its tables against before
    ** allocating them (dp: grid points, cells, memory; limits.h), set by
    ** hev_ems_init_limited: NULL = hev_limits_from_env(). */
    const struct hev_limits *limits;
    double memory_used_bytes; /* bytes the run already holds, counted against the limit */
} hev_ems_state;

/*
** Context a strategy may need at init: the resampled cycle and step (DP
** solves over the whole trace here). cycle may be NULL for strategies that
** do not look ahead.
*/
struct hev_cycle;
typedef struct hev_ems_context {
    const struct hev_cycle *cycle; /* resampled trace the run follows, or NULL */
    double dt;                     /* step, s */
    double soc_initial;            /* SOC at t = 0, - */
    bool forward;                  /* forward-looking run (trace not known exactly) */
} hev_ems_context;

typedef struct hev_ems_strategy {
    const char *name;    /* "thermostat", "power_follower", "rule", "ecms", "dp", ... */
    hev_ems_kind kind;
    unsigned archs;      /* bit (1u << hev_arch) for each architecture it supports */
    const char *summary; /* one line */
    /* Prepares st (already zeroed, strategy set). May be NULL. */
    hev_status (*init)(const hev_vehicle *veh, const hev_ems_params *p,
                       const hev_ems_context *ctx, hev_ems_state *st, hev_error *err);
    /* Chooses the engine power request for this step, W (< 0: engine off). */
    hev_status (*decide)(const hev_vehicle *veh, const hev_ems_params *p,
                         hev_ems_state *st, const hev_pt_state *pst,
                         const hev_demand *d, double *p_engine);
    /* Frees st->plan. May be NULL. */
    void (*release)(hev_ems_state *st);
} hev_ems_strategy;

/* Strategy by name, or NULL. */
const hev_ems_strategy *hev_ems_find(const char *name);
/* Strategy by kind, or NULL when not compiled in. */
const hev_ems_strategy *hev_ems_by_kind(hev_ems_kind kind);
/* i-th registered strategy (0..), NULL past the end. */
const hev_ems_strategy *hev_ems_at(int i);
/* Name of a kind ("thermostat", ...). */
const char *hev_ems_kind_name(hev_ems_kind kind);

/* Zeroes st, selects the strategy and runs its init. HEV_ERR_MODE when the
** strategy does not support the vehicle's architecture. */
hev_status hev_ems_init(const hev_ems_strategy *s, const hev_vehicle *veh,
                        const hev_ems_params *p, const hev_ems_context *ctx,
                        hev_ems_state *st, hev_error *err);
/* hev_ems_init with the run's resource limits (NULL: the environment's,
** hev_limits_from_env) and the bytes the run already holds: a strategy whose
** tables would exceed them fails with HEV_ERR_RESOURCE before allocating. */
hev_status hev_ems_init_limited(const hev_ems_strategy *s, const hev_vehicle *veh,
                                const hev_ems_params *p, const hev_ems_context *ctx,
                                const struct hev_limits *limits, double memory_used_bytes,
                                hev_ems_state *st, hev_error *err);
/* One decision: *p_engine (W, < 0 off). Updates st's on/off timers with d->dt. */
hev_status hev_ems_decide(const hev_vehicle *veh, const hev_ems_params *p,
                          hev_ems_state *st, const hev_pt_state *pst,
                          const hev_demand *d, double *p_engine);
/* The last decision was off, but the engine stays on over its step (dt, s):
** a dynamic run's start under way runs to its end. The on/off timers are
** those an "on" decision would have left, so the strategy's minimum on
** time counts from the start. No effect when the decision was on. */
void hev_ems_keep_on(hev_ems_state *st, double dt);
/* Releases strategy-owned memory (safe to call twice). */
void hev_ems_release(hev_ems_state *st);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_EMS_H */
