/* bench_engine.c - ns per hev_engine_step (idle and clutched-on states) and
** per hot fuel-map look-up (Table 3.1 and Willans), median of repeated runs.
** Prints figures only. */
#include "bench_util.h"

#include <string.h>

#include "hevsim/engine.h"
#include "hevsim/units.h"

#define N_PTS 4096
#define REPS 31

/* Points over 0..40 kW and 1000..3600 rpm (some infeasible / extrapolated). */
static void make_points(double *w, double *t)
{
    unsigned s = 12345u;
    for (int k = 0; k < N_PTS; ++k) {
        s = s * 1103515245u + 12345u;
        w[k] = (1000.0 + (double)(s >> 8 & 0xffff) / 65535.0 * 2600.0) * HEV_RPM_TO_RADS;
        s = s * 1103515245u + 12345u;
        t[k] = (double)(s >> 8 & 0xffff) / 65535.0 * 40e3 / w[k];
    }
}

static double bench_fuel(const hev_engine_def *d, const double *w, const double *t)
{
    double samples[REPS];
    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, kg, t0 = bench_now();
        for (int k = 0; k < N_PTS; ++k) {
            hev_engine_fuel_rate(d, t[k], w[k], &kg);
            acc += kg;
        }
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
    }
    return bench_median(samples, REPS);
}

static double bench_step(const hev_engine_def *d, hev_engine_inputs *in, const double *w,
                         const double *t, bool clutched)
{
    double samples[REPS];
    hev_engine_state st;
    hev_engine_state_init(d, &st, 90.0 + HEV_CELSIUS_K);
    st.mode = clutched ? HEV_ENGINE_ON : HEV_ENGINE_IDLE;
    st.speed = d->w_idle;
    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, t0 = bench_now();
        hev_engine_outputs out;
        for (int k = 0; k < N_PTS; ++k) {
            if (clutched) {
                in->shaft_speed = w[k];
                in->torque_demand = t[k];
            }
            hev_engine_step(d, &st, in, 1e-3, &out);
            acc += out.fuel_rate;
        }
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
    }
    return bench_median(samples, REPS);
}

int main(void)
{
    static double w[N_PTS], t[N_PTS];
    make_points(w, t);
    static hev_engine_def d, g;
    d = hev_engine_def_default();
    hev_error err;
    bool have_g = hev_engine_def_load("engines/prius_2zr_fxe_1p8.yaml", &g, &err) == HEV_OK;

    printf("engine fuel lookup (Table 3.1):  %.1f ns (median of %d x %d)\n", bench_fuel(&d, w, t),
           REPS, N_PTS);
    if (have_g)
        printf("engine fuel lookup (Willans):    %.1f ns\n", bench_fuel(&g, w, t));

    hev_engine_inputs in;
    memset(&in, 0, sizeof in);
    in.run = true;
    in.ambient_temp = 20.0 + HEV_CELSIUS_K;
    printf("engine step, idle (governor):    %.1f ns\n", bench_step(&d, &in, w, t, false));
    in.clutched = true;
    printf("engine step, on (clutched):      %.1f ns\n", bench_step(&d, &in, w, t, true));
    return 0;
}
