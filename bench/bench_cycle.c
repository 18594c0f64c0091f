/* bench_cycle.c - ns per road-load evaluation, ns per driver step, ms to
** load + resample UDDS (median of repeated runs; prints, never fails). */
#include "bench_util.h"

#include "hevsim/body.h"
#include "hevsim/cycle.h"
#include "hevsim/driver.h"
#include "hevsim/io.h"

#define RUNS 15

int main(void)
{
    double samples[RUNS];

    /* road load */
    hev_body_def b = hev_body_def_default();
    const int n_rl = 2000000;
    for (int r = 0; r < RUNS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int i = 0; i < n_rl; ++i) {
            double v = 0.00001 * (double)(i & 4095) * 8.0;
            acc += hev_body_road_force(&b, v, 0.01 * (double)(i & 7));
        }
        samples[r] = (bench_now() - t0) / n_rl * 1e9;
        bench_sink = acc;
    }
    printf("road load (hev_body_road_force):  %.1f ns/eval\n", bench_median(samples, RUNS));

    /* driver step */
    hev_driver_def d = hev_driver_def_default();
    const int n_dr = 2000000;
    for (int r = 0; r < RUNS; ++r) {
        hev_driver_state s;
        hev_driver_reset(&s);
        double acc = 0.0, t0 = bench_now();
        for (int i = 0; i < n_dr; ++i) {
            hev_driver_in in = {10.0, 10.1, 9.9 + 0.0001 * (double)(i & 1023), 0.05};
            hev_driver_out o;
            hev_driver_step(&d, &s, &in, 0.1, &o);
            acc += o.u;
        }
        samples[r] = (bench_now() - t0) / n_dr * 1e9;
        bench_sink = acc;
    }
    printf("driver step (hev_driver_step):    %.1f ns/step\n", bench_median(samples, RUNS));

    /* load + resample UDDS */
    char path[1200];
    snprintf(path, sizeof path, "%s/cycles/udds.csv", hev_shared_dir());
    for (int r = 0; r < RUNS; ++r) {
        double t0 = bench_now();
        hev_cycle c = {0}, rs = {0};
        hev_error err;
        if (hev_cycle_read_file(path, &c, &err) != HEV_OK ||
            hev_cycle_resample(&c, 0.1, &rs) != HEV_OK) {
            fprintf(stderr, "cannot load %s\n", path);
            return 1;
        }
        samples[r] = (bench_now() - t0) * 1e3;
        bench_sink = rs.v[rs.n / 2];
        hev_cycle_free(&c);
        hev_cycle_free(&rs);
    }
    printf("load + resample UDDS to 0.1 s:    %.3f ms\n", bench_median(samples, RUNS));
    for (int r = 0; r < RUNS; ++r) {
        double t0 = bench_now();
        hev_cycle c = {0};
        hev_error err;
        if (hev_cycle_load("udds", &c, &err) != HEV_OK)
            return 1;
        samples[r] = (bench_now() - t0) * 1e3;
        hev_cycle_free(&c);
    }
    printf("load UDDS by name (search path):  %.3f ms\n", bench_median(samples, RUNS));
    return 0;
}
