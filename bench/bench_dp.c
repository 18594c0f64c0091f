/* bench_dp.c - energy-management cost: seconds for the DP solve over UDDS
** (precompute + backward + forward, on the SOC grids 101/201/401), the
** whole DP run (solve + simulation), and microseconds per UDDS run with
** ECMS (backward-looking, 1 s steps); median of repeated runs, for the
** seed-series and power-split vehicles. Prints figures only. */
#include "bench_util.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/ems_opt.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

#define REPS_DP 5
#define REPS_ECMS 31

static void bench_vehicle(const char *name, const hev_cycle *udds)
{
    hev_vehicle *veh;
    hev_error err;
    if (hev_vehicle_load_by_name(name, &veh, &err) != HEV_OK) {
        printf("%s: cannot load (%s)\n", name, err.message);
        return;
    }
    hev_cycle rc;
    memset(&rc, 0, sizeof rc);
    hev_cycle_resample(udds, 1.0, &rc);
    const int pts[] = {101, 201, 401};
    for (int g = 0; g < 3; ++g) {
        hev_ems_params p = veh->ems;
        p.dp_soc_points = pts[g];
        double samples[REPS_DP];
        hev_dp_info in;
        memset(&in, 0, sizeof in);
        for (int r = 0; r < REPS_DP; ++r) {
            hev_ems_context ctx = {&rc, 1.0, veh->soc_initial, false};
            hev_ems_state st;
            double t0 = bench_now();
            if (hev_ems_init(&hev_ems_strategy_dp, veh, &p, &ctx, &st, &err) != HEV_OK) {
                printf("%s: dp failed: %s\n", name, err.message);
                break;
            }
            samples[r] = bench_now() - t0;
            hev_ems_dp_info(&st, &in);
            hev_ems_release(&st);
        }
        printf("%-12s dp solve over UDDS, %3d SOC points x %d candidates x %d steps: "
               "%.3f s (median of %d), %.2f MB, model fuel %.4f kg\n",
               name, pts[g], in.controls, in.steps, bench_median(samples, REPS_DP), REPS_DP,
               (double)in.memory_bytes / 1e6, in.fuel_kg);
    }
    /* whole runs through the simulation */
    const char *ems[] = {"ecms", "dp"};
    for (int e = 0; e < 2; ++e) {
        hev_sim_options o = hev_sim_options_default();
        o.ems = ems[e];
        o.record = false;
        hev_sim *sim;
        if (hev_sim_create(veh, udds, &o, &sim, &err) != HEV_OK) {
            printf("%s/%s: %s\n", name, ems[e], err.message);
            continue;
        }
        int reps = e == 0 ? REPS_ECMS : REPS_DP;
        double samples[REPS_ECMS];
        hev_results res;
        for (int r = 0; r < reps; ++r) {
            double t0 = bench_now();
            hev_sim_run(sim, &res, &err);
            samples[r] = bench_now() - t0;
            bench_sink = res.fuel_kg;
        }
        printf("%-12s %-4s run over UDDS (backward, 1 s): %.1f us per cycle (median of %d), "
               "%.3f L/100 km, SOC %.3f -> %.3f\n",
               name, ems[e], bench_median(samples, reps) * 1e6, reps, res.fuel_l_per_100km,
               res.soc_initial, res.soc_final);
        hev_sim_free(sim);
    }
    hev_cycle_free(&rc);
    hev_vehicle_free(veh);
}

int main(void)
{
    hev_cycle udds;
    memset(&udds, 0, sizeof udds);
    hev_error err;
    if (hev_cycle_load("udds", &udds, &err) != HEV_OK) {
        printf("cannot load udds: %s\n", err.message);
        return 1;
    }
    bench_vehicle("seed-series", &udds);
    bench_vehicle("power-split", &udds);
    hev_cycle_free(&udds);
    return 0;
}
