/*
** hev_sim_test.h - fixtures shared by the vehicle/simulation tests: load a
** shipped vehicle or a shared drive cycle, failing the test with the
** located error message when that is not possible.
*/
#ifndef HEV_SIM_TEST_H
#define HEV_SIM_TEST_H

#include "hev_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/io.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

/* A shipped vehicle (data/vehicles/NAME.yaml) or a vehicle file. */
static inline hev_vehicle *hev_test_vehicle(const char *name)
{
    hev_error err;
    hev_vehicle *v = NULL;
    if (hev_vehicle_load_by_name(name, &v, &err) != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s: %s", name, buf);
    }
    return v;
}

/* A run of veh over c with options o; the sim is returned for its series
** (the caller frees it). A failure fails the test with the located error. */
static inline hev_sim *hev_test_sim_with(const hev_vehicle *veh, const hev_cycle *c,
                                         const hev_sim_options *o, hev_results *r)
{
    hev_sim *sim = NULL;
    hev_error err;
    if (hev_sim_create(veh, c, o, &sim, &err) != HEV_OK || hev_sim_run(sim, r, &err) != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s on %s: %s", veh->name, c->name, buf);
    }
    return sim;
}

/* A run of veh over c in mode at step dt, one run (no charge balance). */
static inline hev_sim *hev_test_sim(const hev_vehicle *veh, const hev_cycle *c, hev_sim_mode mode,
                                    double dt, hev_results *r)
{
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false;
    o.mode = mode;
    o.dt = dt;
    return hev_test_sim_with(veh, c, &o, r);
}

/* A trace of n samples (s, m/s) named name, failing the test if invalid. */
static inline void hev_test_trace(int n, const double *t, const double *v, const char *name,
                                  hev_cycle *c)
{
    hev_error err;
    if (hev_cycle_from_arrays(n, t, v, NULL, name, c, &err) != HEV_OK)
        fail_msg("trace %s: %s", name, err.message);
}

/* A cycle of ../shared/cycles, read in place (NAME.csv). */
static inline void hev_test_cycle(const char *name, hev_cycle *c)
{
    char path[4096];
    hev_error err;
    memset(c, 0, sizeof *c);
    snprintf(path, sizeof path, "%s/cycles/%s.csv", hev_shared_dir(), name);
    if (hev_cycle_load(path, c, &err) != HEV_OK)
        fail_msg("cannot load %s: %s", path, err.message);
}

/* The extremes of an engine's drag while it is cranked, closed-throttle +
** accessory torque on (0, w_fire] when hot (N*m; 200 samples). */
static inline void hev_test_crank_drag(const hev_engine_def *e, double *d_lo, double *d_hi)
{
    *d_lo = 1e300;
    *d_hi = 0.0;
    for (int i = 1; i <= 200; ++i) {
        const double w = e->w_fire * i / 200.0;
        const double d = hev_engine_cct(e, w, e->t_thermostat) + hev_engine_access_torque(e, w);
        *d_lo = d < *d_lo ? d : *d_lo;
        *d_hi = d > *d_hi ? d : *d_hi;
    }
}

/* N (1..10) trips to 100 km/h (20 s up, 20 s cruise, 20 s down) with 40 s
** stops, 1 s samples (test_dynamic, test_p2). */
static inline void hev_test_stop_go_cycle(int n, hev_cycle *cyc)
{
    enum { PER = 100, NMAX = 10 * PER + 1 };
    double t[NMAX], v[NMAX];
    const int ns = n * PER + 1;
    for (int i = 0; i < ns; ++i) {
        int p = i % PER;
        t[i] = i;
        double vk = p < 20 ? p / 20.0 : p < 40 ? 1.0 : p < 60 ? (60 - p) / 20.0 : 0.0;
        v[i] = vk * 100.0 / 3.6;
    }
    hev_error err;
    if (hev_cycle_from_arrays(ns, t, v, NULL, "stop-go", cyc, &err) != HEV_OK)
        fail_msg("stop-go cycle: %s", err.message);
}

#endif /* HEV_SIM_TEST_H */
