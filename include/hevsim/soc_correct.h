/*
** soc_correct.h - SOC-corrected (charge-sustaining) fuel economy of a
** hybrid over a cycle, by two methods (docs/energy-management.md):
**
** (a) ITERATED (charge-balanced run): find the initial SOC s0 with
**     g(s0) = SOC_final(s0) - s0 = 0 by a safeguarded secant (Illinois
**     regula falsi once a sign change is bracketed; a fixed-point step
**     s1 = SOC_final(s0) to start; steps clamped to the vehicle's SOC
**     window). Each evaluation is a full run. Converged when |g| <= tol_soc.
**     The result is an actual run of the full model that ends where it
**     started: no linearity assumption.
** (b) SAE J1711-style LINEAR correction: runs at n initial SOCs spread over
**     s_c +- spread, s_c = the initial SOC closest to balance that (a) found
**     (so that the points straddle dE = 0), a least-squares line fuel = a + b*dE through the
**     (net store energy change dE = energy gained by the store's chemistry,
**     J; fuel in L/100 km) points; the corrected figure is the intercept a
**     (fuel at dE = 0). If the spread of dE is below 1e-3 of the fuel
**     energy (e.g. DP, which balances itself from any start) the centre
**     run's own single-run correction (results.h) is used (lin_ok only when
**     every |dE| is that small too).
** (a) stops early when |dg/ds0| < 0.05 before a bracket is found (the final
**     SOC follows the initial one: no root within reach).
**
** A vehicle without store (conventional) or without fuel (BEV) is returned
** as the simulation reports it (method NONE / NOT_APPLICABLE, one run).
**
** REPORTED: (a) when it converges, else (b) (e.g. a thermostat whose final
** SOC jumps with the initial SOC, so that g has no root). Why: (a) is a real
** charge-balanced trajectory (what "charge-sustaining" means, and how
** FASTSim's "charge-balanced" figures are made), while (b) assumes fuel is
** linear in dE across different trajectories; (b) is the fallback because it
** always gives a number from runs that all succeeded.
*/
#ifndef HEVSIM_SOC_CORRECT_H
#define HEVSIM_SOC_CORRECT_H

#include <stdbool.h>

#include "hevsim/results.h"
#include "hevsim/sim.h"
#include "hevsim/status.h"
#include "hevsim/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hev_soc_corr_options {
    double tol_soc;   /* (a) |SOC_final - SOC_initial| accepted, - (default 1e-4) */
    int max_runs;     /* (a) full runs at most (default 12) */
    double spread;    /* (b) initial SOCs over s_c +- spread, - (default 0.03) */
    int points;       /* (b) number of initial SOCs, >= 2 (default 3) */
    double soc_lo;    /* initial SOCs tried stay in [soc_lo, soc_hi], - (default 0.05, */
    double soc_hi;    /*   0.95; set them to the vehicle's soc_min/soc_max) */
    bool linear;      /* (b) also when (a) converged (default true); false: (b) only as
                         (a)'s fallback, its runs saved (hev_sim_balance) */
} hev_soc_corr_options;

hev_soc_corr_options hev_soc_corr_options_default(void);

typedef struct hev_soc_corrected {
    hev_soc_correction method;   /* what fuel_l_per_100km is: ITERATED or LINEAR
                                    (NONE / NOT_APPLICABLE without store / fuel) */
    double fuel_l_per_100km;     /* the reported charge-sustaining figure, L/100 km */
    /* (a) */
    bool iter_converged;
    int iter_runs;               /* runs used */
    double iter_soc_initial;     /* balanced initial SOC, - */
    double iter_soc_final;       /* its final SOC, - */
    double iter_fuel_l_per_100km;/* fuel of the balanced run, L/100 km (NAN if not converged) */
    /* (b) */
    bool lin_ok;
    int lin_runs;                /* points of the regression */
    double lin_soc_centre;       /* s_c, - */
    double lin_fuel_l_per_100km; /* intercept at dE = 0, L/100 km */
    double lin_slope;            /* d(fuel)/d(dE), L/100 km per kWh gained by the store */
    double lin_de_min_j, lin_de_max_j; /* range of dE over the runs, J */
    /* runs that failed (their status; e.g. HEV_ERR_LIMIT when the store
    ** cannot take what the strategy asks from a start at the window's edge,
    ** HEV_ERR_INFEASIBLE when a run drives less than 99 % of the nominal
    ** run's distance: a car stranded at the SOC floor ends where it started):
    ** (a) stops at the first, (b) leaves such points out */
    int failed_runs;
    hev_status first_failure;
} hev_soc_corrected;

/*
** Runs (a), and (b) when opt->linear or when (a) does not converge, on sim
** (which is left set to its original initial SOC). Without (b), its lin_*
** fields are 0 and lin_fuel_l_per_100km NAN.
** nominal: the results of a run of sim at its own initial SOC if the caller
** already has them (e.g. `hevsim run` after writing its CSV), else NULL (one
** more run). The sim's time series afterwards are those of its last run, not
** of the nominal one. balanced (may be NULL) receives the results of
** the reported method's representative run: the balanced run for (a), the
** nominal-SOC run for (b), with fuel_l_per_100km_soc_corrected, soc_correction
** filled. A run that fails at a trial initial SOC is counted (failed_runs)
** and skipped; an error is returned only when neither method has a result
** (or for NOMEM / ARG, or when the nominal run fails).
*/
hev_status hev_sim_soc_corrected(hev_sim *sim, const hev_soc_corr_options *opt,
                                 const hev_results *nominal, hev_soc_corrected *out, hev_results *balanced,
                                 hev_error *err);

/*
** The one definition of a hybrid's SOC-corrected figure, used by
** hev_simulate and every command of hevsim: hev_sim_soc_corrected with the
** default options and the vehicle's own SOC window [soc_min, soc_max]. res
** holds a run of sim at its own initial SOC; its
** fuel_l_per_100km_soc_corrected and soc_correction become the reported
** method's (ITERATED or LINEAR). A vehicle without store or engine keeps
** its figure (NONE, NOT_APPLICABLE). When neither method has a result
** (every trial run failed), res keeps the run's one-run estimate
** (HEV_SOCCOR_ONE_RUN) and HEV_OK is returned; out of memory, a resource
** limit or a bad argument is returned. sim's series afterwards are those of
** its last run (write them first).
*/
hev_status hev_sim_balance(hev_sim *sim, const hev_vehicle *veh, hev_results *res,
                           hev_error *err);

/* The charge-balanced run of hev_fastsim_balance. */
typedef struct hev_fastsim_balanced {
    hev_results results; /* the reported run (started at the last final SOC) */
    int runs;            /* iterations, the reported run included (the first may be the
                            caller's run, hev_sim_fastsim_balance) */
    bool converged;      /* |dSOC| * E_store / E_fuel <= ess_to_fuel_ok_error */
    double ess_to_fuel;  /* that ratio at the last iteration, - */
} hev_fastsim_balanced;

/*
** FASTSim's charge balancing (simdrive.py sim_drive): runs from the middle of
** the SOC window, each next run from the last final SOC, until the store's
** energy change is at most ems.fastsim.ess_to_fuel_ok_error of the fuel
** energy (at most 30 runs), then reports one more run from the last final
** SOC. opt as for hev_simulate (its soc_initial is not used). Needs the
** vehicle's ems.fastsim.ess_max_kwh (written by the importer). hev_sim_balance
** uses it for a sim whose strategy is `fastsim` (src/sim/fastsim_balance.c).
*/
hev_status hev_fastsim_balance(const struct hev_vehicle *veh, const struct hev_cycle *cycle,
                               const hev_sim_options *opt, hev_fastsim_balanced *out,
                               hev_error *err);

/* The same on an existing sim of veh; it is left at the reported run's initial
** SOC (the caller sets its own back) with that run's series. first: NULL, or
** the results of a run of sim from its current initial SOC; when that SOC is
** the middle of the window, where the iteration starts, it is the
** iteration's first run (the same numbers) and is not run again. */
hev_status hev_sim_fastsim_balance(hev_sim *sim, const struct hev_vehicle *veh,
                                   const hev_results *first, hev_fastsim_balanced *out,
                                   hev_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_SOC_CORRECT_H */
