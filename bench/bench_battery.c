/* bench_battery.c - ns per battery step: current input (table look-ups at the
** step's SOC/T + exact RC, SOC and thermal update + closed-form energies),
** power input (limits + quadratic solve + step), power limits alone, and the
** ultracap current step; median of repeated runs. Prints figures only. */
#include "bench_util.h"

#include <string.h>

#include "hevsim/battery.h"
#include "hevsim/ultracap.h"

#define N_PTS 4096
#define REPS 51

static double currents[N_PTS];

static void make_currents(void)
{
    unsigned s = 2024u;
    for (int k = 0; k < N_PTS; ++k) {
        s = s * 1103515245u + 12345u;
        currents[k] = -150.0 + 250.0 * (double)(s >> 8 & 0xffff) / 65535.0;
    }
}

static double bench_current(const hev_battery_def *d)
{
    double samples[REPS];
    hev_battery_state st = hev_battery_state_init(0.6, 298.15);
    hev_store_out o;
    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int k = 0; k < N_PTS; ++k) {
            hev_battery_step_current(d, &st, currents[k], 0.1, &o);
            acc += o.e_terminal;
        }
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
        st.soc = 0.6;
    }
    return bench_median(samples, REPS);
}

static double bench_power(const hev_battery_def *d)
{
    double samples[REPS];
    hev_battery_state st = hev_battery_state_init(0.6, 298.15);
    hev_store_out o;
    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int k = 0; k < N_PTS; ++k) {
            hev_battery_step_power(d, &st, 100.0 * currents[k], 0.1, &o); /* -15..+10 kW */
            acc += o.current;
        }
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
        st.soc = 0.6;
    }
    return bench_median(samples, REPS);
}

static double bench_limits(const hev_battery_def *d)
{
    double samples[REPS];
    hev_battery_state st = hev_battery_state_init(0.6, 298.15);
    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int k = 0; k < N_PTS; ++k) {
            double pc, pd;
            st.v_dyn = 0.01 * currents[k];
            hev_battery_power_limits(d, &st, 0.1, &pc, &pd);
            acc += pc - pd;
        }
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
    }
    return bench_median(samples, REPS);
}

static double bench_ultracap(void)
{
    double samples[REPS];
    hev_ultracap_def d = hev_ultracap_def_default();
    hev_ultracap_state st = hev_ultracap_state_at_soc(&d, 0.5, 298.15);
    hev_store_out o;
    for (int r = 0; r < REPS; ++r) {
        double acc = 0.0, t0 = bench_now();
        for (int k = 0; k < N_PTS; ++k) {
            hev_ultracap_step_current(&d, &st, currents[k], 0.1, &o);
            acc += o.e_terminal;
        }
        samples[r] = (bench_now() - t0) / N_PTS * 1e9;
        bench_sink = acc;
        st = hev_ultracap_state_at_soc(&d, 0.5, 298.15);
    }
    return bench_median(samples, REPS);
}

int main(void)
{
    static hev_battery_def d;
    d = hev_battery_def_default();
    make_currents();
    printf("benchmark,ns_per_call\n");
    printf("battery_step_current,%.1f\n", bench_current(&d));
    printf("battery_step_power,%.1f\n", bench_power(&d));
    printf("battery_power_limits,%.1f\n", bench_limits(&d));
    printf("ultracap_step_current,%.1f\n", bench_ultracap());
    return 0;
}
