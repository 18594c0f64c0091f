/* bench_pt_hybrid.c - the hybrid powertrains of pt_power_split.c and
** pt_parallel.c: ns per hev_pt_eval over UDDS's demands, and us per
** simulated UDDS cycle backward (dt 1 s) and forward (dt 0.01 s), median
** of repeated runs after loading (prints, never fails). */
#include "bench_util.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

#define RUNS 15

static void bench_vehicle(const char *name, const hev_cycle *udds)
{
    hev_vehicle *veh = NULL;
    hev_error err;
    if (hev_vehicle_load_by_name(name, &veh, &err) != HEV_OK) {
        printf("%s: %s\n", name, err.message);
        return;
    }
    double samples[RUNS];

    /* hev_pt_eval alone: UDDS's demands (1 s), engine off and at 15 kW */
    hev_pt_state ps;
    memset(&ps, 0, sizeof ps);
    ps.soc = 0.6;
    ps.p_store_charge_max = ps.p_store_discharge_max = 30e3;
    ps.v_bus = 300.0;
    ps.gear = 3;
    ps.gear_time = 10.0;
    int n = udds->n - 1;
    for (int r = 0; r < RUNS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int i = 0; i < n; ++i) {
            hev_demand d;
            hev_demand_from_speeds(veh, udds->t[i], 1.0, udds->v[i], udds->v[i + 1], 0.0, &d);
            hev_eval ev;
            hev_pt_eval(veh, &ps, &d, (i & 1) ? 15e3 : -1.0, &ev);
            acc += ev.p_batt;
        }
        samples[r] = (bench_now() - t0) / n * 1e9;
        bench_sink = acc;
    }
    printf("%-14s hev_pt_eval (+ demand):          %8.1f ns/eval\n", name,
           bench_median(samples, RUNS));

    const double dts[2] = {1.0, 0.01};
    for (int m = 0; m < 2; ++m) {
        hev_sim_options opt = hev_sim_options_default();
        opt.mode = m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
        opt.dt = dts[m];
        opt.record = false;
        hev_sim *sim = NULL;
        if (hev_sim_create(veh, udds, &opt, &sim, &err) != HEV_OK) {
            printf("%s: %s\n", name, err.message);
            continue;
        }
        int runs = m ? 5 : RUNS;
        for (int r = 0; r < runs; ++r) {
            hev_results res;
            double t0 = bench_now();
            hev_sim_run(sim, &res, &err);
            samples[r] = (bench_now() - t0) * 1e6;
            bench_sink = res.fuel_l;
        }
        printf("%-14s UDDS %s dt %-4g s:            %8.1f us/cycle (%d steps)\n", name,
               m ? "forward " : "backward", dts[m], bench_median(samples, runs),
               hev_sim_steps(sim));
        hev_sim_free(sim);
    }
    hev_vehicle_free(veh);
}

int main(void)
{
    hev_cycle udds;
    hev_error err;
    if (hev_cycle_load("udds", &udds, &err) != HEV_OK) {
        printf("udds: %s\n", err.message);
        return 0;
    }
    bench_vehicle("power-split", &udds);
    bench_vehicle("seed-parallel", &udds);
    hev_cycle_free(&udds);
    return 0;
}
