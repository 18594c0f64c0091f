/* bench_motor.c - ns per hev_motor_step and per efficiency / electrical-power
** look-up (seed motor), median of repeated runs. Prints figures only. */
#include "bench_util.h"

#include "hevsim/motor.h"
#include "hevsim/units.h"

#define N_PTS 4096
#define REPS 31

/* Operating points spread over the envelope, inside and outside the map. */
static void make_points(double *w, double *t)
{
    unsigned s = 12345u;
    for (int k = 0; k < N_PTS; ++k) {
        s = s * 1103515245u + 12345u;
        w[k] = (double)(s >> 8 & 0xffff) / 65535.0 * 7000.0 * HEV_RPM_TO_RADS;
        s = s * 1103515245u + 12345u;
        t[k] = ((double)(s >> 8 & 0xffff) / 65535.0 - 0.4) * 350.0;
    }
}

int main(void)
{
    static double w[N_PTS], t[N_PTS];
    make_points(w, t);
    hev_motor_def d = hev_motor_def_default();
    double samples[REPS];

    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int k = 0; k < N_PTS; ++k)
            acc += hev_motor_efficiency(&d, t[k], w[k]);
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
    }
    printf("motor efficiency lookup: %.1f ns (median of %d x %d)\n",
           bench_median(samples, REPS), REPS, N_PTS);

    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int k = 0; k < N_PTS; ++k)
            acc += hev_motor_elec_power(&d, t[k], w[k]);
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
    }
    printf("motor elec_power:        %.1f ns (median of %d x %d)\n",
           bench_median(samples, REPS), REPS, N_PTS);

    hev_motor_state st = hev_motor_state_init();
    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int k = 0; k < N_PTS; ++k) {
            hev_motor_inputs in = {.torque_demand = t[k], .speed = w[k], .accel = 10.0,
                                   .v_bus = 375.0};
            hev_motor_outputs o;
            hev_motor_step(&d, &st, &in, 0.1, &o);
            acc += o.current;
        }
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
    }
    printf("motor step:              %.1f ns (median of %d x %d)\n",
           bench_median(samples, REPS), REPS, N_PTS);
    return 0;
}
