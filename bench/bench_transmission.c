/* bench_transmission.c - ns per planetary mode evaluation, torque-converter
** step, shift-controller step and ECVT steady solve (median of repeated
** runs; prints, never fails). */
#include "bench_util.h"

#include <string.h>

#include "hevsim/ecvt.h"
#include "hevsim/planetary.h"
#include "hevsim/shift.h"
#include "hevsim/torque_converter.h"

#define RUNS 15

static double tmax_flat(const void *ctx, double w)
{
    (void)ctx;
    return 200.0 + 1e-3 * w;
}

int main(void)
{
    double samples[RUNS];
    const int n = 2000000;

    /* planetary: mode 111 (the most work) and 011 */
    hev_planetary_def pg = hev_planetary_def_default();
    for (int r = 0; r < RUNS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int i = 0; i < n; ++i) {
            hev_pg_input in = {0};
            in.mode = HEV_PG_HYBRID_DRIVE;
            in.w_eng = 150.0;
            in.tau_eng = 100.0;
            in.w_mot = -80.0 - 1e-4 * (double)(i & 1023);
            in.tau_mot = -27.0;
            in.j_eng = 0.2;
            in.j_mot = 0.05;
            hev_pg_result res;
            hev_pg_eval(&pg, &in, &res);
            acc += res.tau_tx;
        }
        samples[r] = (bench_now() - t0) / n * 1e9;
        bench_sink = acc;
    }
    printf("planetary mode 111 (hev_pg_eval):      %.1f ns/eval\n", bench_median(samples, RUNS));

    /* torque converter step, unlocked (two table look-ups + pump torque) */
    hev_tc_def tc = hev_tc_def_default();
    for (int r = 0; r < RUNS; ++r) {
        hev_tc_state st;
        hev_tc_state_init(&st, 0.0);
        double acc = 0.0, t0 = bench_now();
        for (int i = 0; i < n; ++i) {
            hev_tc_input in = {220.0, 150.0, 0.15, false, false};
            if ((i & 255) == 0)
                st.w_out = 0.0;
            hev_tc_output o;
            hev_tc_step(&tc, &st, &in, 0.01, &o);
            acc += o.tau_out;
        }
        samples[r] = (bench_now() - t0) / n * 1e9;
        bench_sink = acc;
    }
    printf("torque converter step (hev_tc_step):   %.1f ns/step\n", bench_median(samples, RUNS));

    /* shift controller step */
    hev_shift_def sd = hev_shift_def_default();
    for (int r = 0; r < RUNS; ++r) {
        hev_shift_state st;
        hev_shift_state_init(&st, 1);
        double acc = 0.0, t0 = bench_now();
        for (int i = 0; i < n; ++i) {
            hev_shift_input in;
            memset(&in, 0, sizeof in);
            in.source = HEV_SHIFT_ICE;
            in.w_out = 20.0 + 0.05 * (double)(i & 2047);
            in.tau_in = 80.0;
            in.tc_locked = true;
            in.eng_tmax = tmax_flat;
            hev_shift_output o;
            hev_shift_step(&sd, &st, &in, 0.1, &o);
            acc += o.ratio;
        }
        samples[r] = (bench_now() - t0) / n * 1e9;
        bench_sink = acc;
    }
    printf("shift controller step (hev_shift_step): %.1f ns/step\n", bench_median(samples, RUNS));

    /* ECVT steady solve, constant machine efficiencies */
    hev_ecvt_def ed = hev_ecvt_def_default();
    hev_ecvt_machines m = {NULL, NULL, NULL, NULL, 0.9, 0.92};
    for (int r = 0; r < RUNS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int i = 0; i < n; ++i) {
            hev_ecvt_input in = {209.0, 95.0, 0.05 * (double)(i & 2047), 600.0, false};
            hev_ecvt_result res;
            hev_ecvt_solve(&ed, &m, &in, &res);
            acc += res.p_batt;
        }
        samples[r] = (bench_now() - t0) / n * 1e9;
        bench_sink = acc;
    }
    printf("ECVT steady solve (hev_ecvt_solve):    %.1f ns/solve\n", bench_median(samples, RUNS));
    return 0;
}
