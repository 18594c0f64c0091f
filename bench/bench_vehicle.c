/*
** bench_vehicle.c - microseconds per simulated UDDS cycle (median of
** repeated runs, after loading) for each shipped vehicle: backward-looking
** at 1 s steps and forward-looking at 10 ms steps. Prints figures; never
** passes or fails on time.
*/
#include "bench_util.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/io.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

typedef struct vlist {
    int n;
    char name[32][64];
} vlist;

static void add(const char *name, const char *path, void *ctx)
{
    (void)path;
    vlist *l = ctx;
    if (l->n < 32)
        snprintf(l->name[l->n++], sizeof l->name[0], "%s", name);
}

static double time_run(hev_sim *sim, int runs, hev_results *res)
{
    double t[64];
    hev_error err;
    if (runs > 64)
        runs = 64;
    for (int i = 0; i < runs; ++i) {
        double t0 = bench_now();
        hev_sim_run(sim, res, &err);
        t[i] = bench_now() - t0;
    }
    return bench_median(t, runs);
}

int main(void)
{
    vlist l = {0};
    hev_vehicle_list(add, &l);
    char path[1024];
    snprintf(path, sizeof path, "%s/cycles/udds.csv", hev_shared_dir());
    hev_cycle cyc = {0};
    hev_error err;
    if (hev_cycle_load(path, &cyc, &err) != HEV_OK) {
        fprintf(stderr, "cannot load %s\n", path);
        return 1;
    }
    printf("vehicle,mode,dt_s,steps,us_per_cycle,ns_per_step,fuel_l_per_100km,elec_wh_per_km\n");
    for (int i = 0; i < l.n; ++i) {
        hev_vehicle *v = NULL;
        if (hev_vehicle_load_by_name(l.name[i], &v, &err) != HEV_OK) {
            printf("%s,skipped (%s)\n", l.name[i], err.message);
            continue;
        }
        for (int m = 0; m < 2; ++m) {
            hev_sim_options o = hev_sim_options_default();
            o.mode = m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
            o.dt = m ? 0.01 : 1.0;
            hev_sim *sim = NULL;
            if (hev_sim_create(v, &cyc, &o, &sim, &err) != HEV_OK) {
                printf("%s,%s,skipped (%s)\n", l.name[i], m ? "forward" : "backward", err.message);
                continue;
            }
            hev_results r;
            memset(&r, 0, sizeof r);
            hev_sim_run(sim, &r, &err); /* warm-up */
            double med = time_run(sim, m ? 7 : 51, &r);
            printf("%s,%s,%g,%d,%.1f,%.0f,%.3f,%.1f\n", l.name[i], m ? "forward" : "backward",
                   o.dt, hev_sim_steps(sim), med * 1e6, med * 1e9 / hev_sim_steps(sim),
                   r.fuel_l_per_100km, r.elec_wh_per_km);
            bench_sink = r.fuel_kg;
            hev_sim_free(sim);
        }
        hev_vehicle_free(v);
    }
    hev_cycle_free(&cyc);
    return 0;
}
