/*
** fastsim_balance.c - FASTSim's charge-balancing iteration for an HEV
** (hev_fastsim_balance, soc_correct.h; docs/fastsim.md). Re-derived from
** NREL/fastsim python/fastsim/simdrive.py SimDrive.sim_drive (HEV branch):
** start at the middle of the SOC window; run the cycle; the next run starts
** at this run's final SOC; stop when the store's net energy change is at
** most ess_to_fuel_ok_error of the fuel energy (or after 30 runs); the
** reported figure is one more run from the last final SOC. hev_sim_balance
** (soc_correct.c) takes it for a sim whose strategy is `fastsim`.
*/
#include "hevsim/soc_correct.h"

#include <math.h>
#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

#define FS_SIM_COUNT_MAX 30 /* simdrive.py SimDriveParams.sim_count_max */

hev_status hev_sim_fastsim_balance(hev_sim *sim, const hev_vehicle *veh,
                                   const hev_results *first, hev_fastsim_balanced *out,
                                   hev_error *err)
{
    memset(out, 0, sizeof *out);
    const double e_store = veh->ems.fastsim.ess_energy;
    const double tol = veh->ems.fastsim.ess_to_fuel_ok_error > 0.0
                           ? veh->ems.fastsim.ess_to_fuel_ok_error
                           : 0.005;
    if (!(e_store > 0.0))
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "ems.fastsim.ess_max_kwh",
                             "FASTSim's balance needs the store's energy (written by "
                             "`hevsim import fastsim`)");
    double soc0 = 0.5 * (veh->soc_min + veh->soc_max);
    double ratio = 1.0;
    int runs = 0;
    hev_status s = HEV_OK;
    /* a run the caller has from the starting SOC is the first iteration's */
    bool reuse = first && hev_sim_get_soc_initial(sim) == soc0;
    while (ratio > tol && runs < FS_SIM_COUNT_MAX) {
        if (reuse)
            out->results = *first;
        else if ((s = hev_sim_set_soc_initial(sim, soc0)) != HEV_OK ||
                 (s = hev_sim_run(sim, &out->results, err)) != HEV_OK)
            break;
        reuse = false;
        ++runs;
        const double fuel = out->results.audit.fuel_j;
        ratio = fuel > 0.0 ? fabs(out->results.soc_initial - out->results.soc_final) *
                                 e_store / fuel
                           : 0.0;
        soc0 = hev_clamp(out->results.soc_final, veh->soc_min, veh->soc_max);
    }
    if (s == HEV_OK && (s = hev_sim_set_soc_initial(sim, soc0)) == HEV_OK)
        s = hev_sim_run(sim, &out->results, err);
    out->runs = runs + 1;
    out->converged = ratio <= tol;
    out->ess_to_fuel = ratio;
    return s;
}

hev_status hev_fastsim_balance(const hev_vehicle *veh, const struct hev_cycle *cycle,
                               const hev_sim_options *opt, hev_fastsim_balanced *out,
                               hev_error *err)
{
    memset(out, 0, sizeof *out);
    hev_sim_options o = *opt;
    o.soc_balance = false;
    hev_sim *sim = NULL;
    hev_status s = hev_sim_create(veh, cycle, &o, &sim, err);
    if (s == HEV_OK)
        s = hev_sim_fastsim_balance(sim, veh, NULL, out, err);
    hev_sim_free(sim);
    return s;
}
