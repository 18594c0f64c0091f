/* test_threads.c - the library used from several threads at once (the
** "Thread safety" paragraph of hevsim/hevsim.h): threads that each load
** vehicles (with overrides, component-file overrides and scaling), run them
** on one shared read-only cycle and SOC-correct them give bit-identical
** results to the same work done on one thread. Run once under
** ThreadSanitizer too (docs/sweep.md). */
#include "hev_test.h"

#include <pthread.h>
#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

#define N_THREADS 4
#define N_JOBS 12

typedef struct job {
    const char *vehicle;
    hev_override ov[2];
    int n_ov;
    double fuel, elec, soc; /* results */
    hev_status status;
} job;

static const hev_cycle *shared_cycle;

static void run_job(job *j)
{
    hev_vehicle *v = NULL;
    hev_error err;
    j->status = hev_vehicle_load_with(j->vehicle, j->ov, j->n_ov, &v, &err);
    if (j->status != HEV_OK)
        return;
    hev_sim_options o = hev_sim_options_default();
    hev_results r;
    j->status = hev_simulate(v, shared_cycle, &o, &r, &err);
    j->fuel = r.fuel_l_per_100km;
    j->elec = r.elec_wh_per_km;
    j->soc = r.soc_final;
    hev_vehicle_free(v);
}

typedef struct slice {
    job *jobs;
    int first, step;
} slice;

static void *worker(void *arg)
{
    slice *s = arg;
    for (int i = s->first; i < N_JOBS; i += s->step)
        run_job(&s->jobs[i]);
    return NULL;
}

static void fill(job *jobs)
{
    static const char *const veh[] = {"power-split", "seed-series", "bev", "conventional"};
    static const char *const mass[] = {"1300", "1500", "1700"};
    for (int i = 0; i < N_JOBS; ++i) {
        memset(&jobs[i], 0, sizeof jobs[i]);
        jobs[i].vehicle = veh[i % 4];
        jobs[i].ov[0] = (hev_override){"body.mass_kg", mass[i % 3]};
        jobs[i].ov[1] = i % 4 == 2 ? (hev_override){"motor.max_speed_rpm", "9000"}
                                   : (hev_override){"scale.engine_power_kw", "70"};
        jobs[i].n_ov = 2;
    }
}

static void threads_match_one_thread(void **state)
{
    (void)state;
    hev_cycle c;
    hev_error err;
    memset(&c, 0, sizeof c);
    if (hev_cycle_load("udds", &c, &err) != HEV_OK)
        fail_msg("udds: %s", err.message);
    shared_cycle = &c;
    job serial[N_JOBS], par[N_JOBS];
    fill(serial);
    fill(par);
    for (int i = 0; i < N_JOBS; ++i)
        run_job(&serial[i]);
    pthread_t t[N_THREADS];
    slice s[N_THREADS];
    for (int k = 0; k < N_THREADS; ++k) {
        s[k] = (slice){par, k, N_THREADS};
        assert_int_equal(pthread_create(&t[k], NULL, worker, &s[k]), 0);
    }
    for (int k = 0; k < N_THREADS; ++k)
        pthread_join(t[k], NULL);
    for (int i = 0; i < N_JOBS; ++i) {
        if (serial[i].status != HEV_OK || par[i].status != HEV_OK)
            fail_msg("job %d (%s): status %d / %d", i, serial[i].vehicle, serial[i].status,
                     par[i].status);
        /* bit for bit: nothing a thread does reaches another's run */
        assert_true(memcmp(&serial[i].fuel, &par[i].fuel, sizeof(double)) == 0);
        assert_true(memcmp(&serial[i].elec, &par[i].elec, sizeof(double)) == 0);
        assert_true(memcmp(&serial[i].soc, &par[i].soc, sizeof(double)) == 0);
    }
    /* the overrides were applied: the same car at two masses differs */
    assert_true(serial[0].fuel != serial[4].fuel);
    hev_cycle_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(threads_match_one_thread),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
