/*
** ems_opt.h - optimisation-based energy management: ECMS (causal,
** instantaneous) and dynamic programming over the whole cycle (non-causal,
** the benchmark optimum). Both are entries of the strategy table of ems.h
** ("ecms", "dp"); this header adds what tests, benches and reports need.
** Equations, parameters and defaults: docs/energy-management.md.
**
** Sign conventions as everywhere: store terminal power > 0 CHARGES; engine
** power request < 0 means engine off.
**
** ECMS: each step, over the candidates {off} U {HEV_ECMS_LEVELS powers evenly
** spaced over hev_pt_engine_power_range}, minimise the equivalent fuel power
**     J(u) = m_f(u)*LHV - s(SOC)*P_chem(u)                       [W]
** where P_chem is the power into the store's stored energy (> 0 charging;
** R-int store model at the present SOC: P_chem = V_oc*eta*I, so discharge
** costs |P_term|/eta_dis and charge credits P_term*eta_chg, with the
** instantaneous efficiencies eta_dis = V_t/V_oc, eta_chg = eta_c*V_oc/V_t),
**     s(SOC) = ecms_s0 + ecms_kp*(soc_target - SOC) + ecms_ki*integral(soc_target - SOC) dt.
** Minimum on / off times (t_min_on, t_min_off) prevent chattering: only a
** candidate that meets the demand may break them, and after a stop before
** t_min_on a restart waits max(t_min_off, t_min_on) (docs/energy-management.md,
** "Restart hold").
**
** DP ("dp"): at init, the demands of the whole resampled trace are evaluated
** once per step and candidate (hev_pt_eval; fuel and terminal power do not
** depend on SOC), then dp.h solves on a SOC grid with the R-int store model
** (RC branch neglected, parameters at the initial temperature) and the
** terminal constraint SOC_N = SOC_0. In the run, each step re-chooses the
** candidate minimising stage fuel + V_{k+1}(predicted SOC) at the run's
** ACTUAL SOC and demand (closed-loop use of the cost-to-go), so model
** mismatch does not accumulate into an SOC drift.
*/
#ifndef HEVSIM_EMS_OPT_H
#define HEVSIM_EMS_OPT_H

#include <stddef.h>

#include "hevsim/ems.h"
#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

struct hev_cycle;

#define HEV_ECMS_LEVELS 40 /* engine-on power levels per step besides "off" */
#define HEV_DP_LEVELS 40   /* engine-on power levels per step in DP besides "off" */
/*
** DP's terminal constraint SOC_N = SOC_0 and SOC window are soft, priced at
** multiples of a PESSIMISTIC fuel value of one unit of SOC,
**     v = E_store / (LHV * HEV_DP_PENALTY_ETA)      [kg fuel per unit SOC],
** (E_store: hev_store_energy_capacity, J): terminal HEV_DP_TERMINAL_FACTOR*v,
** window HEV_DP_WINDOW_FACTOR*v. Above the real marginal value of SOC
** (fuel -> stored energy is ~25-35 % efficient) they act as constraints; a
** penalty far steeper (the first version used 1000 kg per unit SOC) puts a
** kink into V_k that linear interpolation on the grid smears, costing up to
** 0.5 % fuel at 101 points (docs/energy-management.md).
*/
#define HEV_DP_PENALTY_ETA 0.15
#define HEV_DP_TERMINAL_FACTOR 2.0
#define HEV_DP_WINDOW_FACTOR 10.0

/* The strategy table entries (registered in src/control/ems.c). */
extern const hev_ems_strategy hev_ems_strategy_ecms;
extern const hev_ems_strategy hev_ems_strategy_dp;
/* FASTSim's HEV control logic (src/control/ems_fastsim.c, docs/fastsim.md). */
extern const hev_ems_strategy hev_ems_strategy_fastsim;

/* What the DP solve produced (model figures, before the full re-simulation). */
typedef struct hev_dp_info {
    int steps;              /* N */
    int soc_points;         /* grid size */
    int controls;           /* candidates per step (1 + HEV_DP_LEVELS) */
    double soc_min, soc_max;/* grid window, - */
    double soc_target;      /* terminal target = initial SOC, - */
    double terminal_penalty;/* kg fuel per unit SOC off the target at the end */
    double window_penalty;  /* kg fuel per unit SOC outside the window, per step */
    double fuel_kg;         /* optimal fuel of the DP's own model, kg */
    double soc_final_model; /* final SOC of the DP model's forward pass, - */
    double solve_s;         /* wall time of precompute + backward + forward, s (informative) */
    size_t memory_bytes;    /* cost-to-go table + precomputed candidates, bytes */
    long fallback_steps;    /* run steps where no candidate was finite (powertrain's
                               zero-store power used instead) */
} hev_dp_info;

/* Info of a "dp" strategy state after hev_ems_init; HEV_ERR_ARG if st is not dp. */
hev_status hev_ems_dp_info(const hev_ems_state *st, hev_dp_info *out);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_EMS_OPT_H */
