/*
** battery_char.c - characterization of a battery pack by simulation
** (the terms of the seed's Section 2.3.1, MODELS.md section 1): peak pulse power, round-trip efficiency,
** nominal energy, P/E ratio, specific energy/power, densities.
*/
#include <math.h>
#include <string.h>

#include "hevsim/battery.h"
#include "hevsim/units.h"

/* Splits a duration into n equal steps of at most dt. */
static int n_steps(double duration, double dt, double *h)
{
    int n = (int)ceil(duration / dt - 1e-9);
    if (n < 1)
        n = 1;
    *h = duration / n;
    return n;
}

/* True when every step of a constant-power pulse is deliverable. */
static bool pulse_ok(const hev_battery_def *d, double soc, double temp, double power, int n,
                     double h)
{
    hev_battery_state st = hev_battery_state_init(soc, temp);
    hev_store_out o;
    for (int k = 0; k < n; ++k)
        if (hev_battery_step_power(d, &st, power, h, &o) != HEV_OK)
            return false;
    return true;
}

/* Largest deliverable constant power magnitude in one direction (sign +1/-1). */
static double peak_one(const hev_battery_def *d, double soc, double temp, int n, double h,
                       double sign)
{
    hev_battery_state st = hev_battery_state_init(soc, temp);
    double pc, pd;
    hev_battery_power_limits(d, &st, h, &pc, &pd);
    /* The first step is the least constrained one: its limit bounds the pulse. */
    double hi = sign > 0 ? pc : pd, lo = 0.0;
    if (hi <= 0.0 || pulse_ok(d, soc, temp, sign * hi, n, h))
        return hi > 0.0 ? hi : 0.0;
    for (int it = 0; it < 200 && hi - lo > 1e-9 * hi; ++it) {
        double mid = 0.5 * (lo + hi);
        if (pulse_ok(d, soc, temp, sign * mid, n, h))
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

hev_status hev_battery_peak_power(const hev_battery_def *d, double soc, double temperature,
                                  double pulse_s, double dt, double *p_chg, double *p_dis)
{
    if (!(pulse_s > 0.0) || !(dt > 0.0) || !isfinite(soc) || !isfinite(temperature))
        return HEV_ERR_ARG;
    double h;
    int n = n_steps(pulse_s, dt, &h);
    if (p_chg)
        *p_chg = peak_one(d, soc, temperature, n, h, +1.0);
    if (p_dis)
        *p_dis = peak_one(d, soc, temperature, n, h, -1.0);
    return HEV_OK;
}

hev_status hev_battery_round_trip(const hev_battery_def *d, double soc_lo, double soc_hi,
                                  double c_rate, double temperature, double dt,
                                  hev_battery_round_trip_result *r)
{
    memset(r, 0, sizeof *r);
    if (!(soc_lo >= 0.0) || !(soc_hi > soc_lo) || !(soc_hi <= 1.0) || !(c_rate > 0.0) ||
        !(dt > 0.0) || !isfinite(temperature))
        return HEV_ERR_ARG;
    const double cap_c = hev_battery_capacity_ah(d) * 3600.0;
    const double i = c_rate * hev_battery_capacity_ah(d); /* A */
    const double tol = 1e-13;
    hev_battery_state st = hev_battery_state_init(soc_hi, temperature);
    hev_store_out o;
    /* Discharge soc_hi -> soc_lo; the last step is shortened to land on soc_lo. */
    long k = 0;
    double last = 0.0;
    while (st.soc > soc_lo + tol) {
        double h = (st.soc - soc_lo) * cap_c / i;
        const bool final = h < dt;
        if (!final)
            h = dt;
        hev_battery_step_current(d, &st, -i, h, &o);
        r->e_out -= o.e_terminal;
        r->limit_flags |= o.limit_flags;
        if (final) {
            last = h;
            break;
        }
        ++k;
    }
    r->t_discharge = (double)k * dt + last;
    /* Charge back soc_lo -> soc_hi at the same current (eta at each step's start). */
    k = 0;
    last = 0.0;
    while (st.soc < soc_hi - tol) {
        hev_battery_params p;
        hev_battery_params_at(d, st.soc, st.temperature, true, &p);
        double h = (soc_hi - st.soc) * cap_c / (p.eta * i);
        const bool final = h < dt;
        if (!final)
            h = dt;
        hev_battery_step_current(d, &st, i, h, &o);
        r->e_in += o.e_terminal;
        r->limit_flags |= o.limit_flags;
        if (final) {
            last = h;
            break;
        }
        ++k;
    }
    r->t_charge = (double)k * dt + last;
    r->efficiency = r->e_in > 0.0 ? r->e_out / r->e_in : 0.0;
    return HEV_OK;
}

double hev_battery_nominal_energy(const hev_battery_def *d, double temperature)
{
    /* Trapezoid over the SOC breakpoints: exact for a piecewise-linear table. */
    const hev_table2d *t = &d->v_oc_dis;
    double xs[HEV_TABLE2D_MAX + 2];
    int n = 0;
    xs[n++] = 0.0;
    for (int i = 0; i < t->nx; ++i)
        if (t->x[i] > 0.0 && t->x[i] < 1.0)
            xs[n++] = t->x[i];
    xs[n++] = 1.0;
    double e = 0.0, v0, v1;
    hev_table2d_lookup(t, xs[0], temperature, &v0);
    for (int i = 1; i < n; ++i) {
        hev_table2d_lookup(t, xs[i], temperature, &v1);
        e += 0.5 * (v0 + v1) * (xs[i] - xs[i - 1]);
        v0 = v1;
    }
    return e * d->n_series * hev_battery_capacity_ah(d) * 3600.0;
}

hev_status hev_battery_summarize(const hev_battery_def *d, double soc, double temperature,
                                 double pulse_s, double c_rate, double soc_lo, double soc_hi,
                                 double dt, hev_battery_summary *s)
{
    memset(s, 0, sizeof *s);
    hev_status st = hev_battery_peak_power(d, soc, temperature, pulse_s, dt, &s->p_chg_peak_w,
                                           &s->p_dis_peak_w);
    if (st != HEV_OK)
        return st;
    hev_battery_round_trip_result rt;
    if ((st = hev_battery_round_trip(d, soc_lo, soc_hi, c_rate, temperature, dt, &rt)))
        return st;
    s->round_trip = rt.efficiency;
    s->capacity_ah = hev_battery_capacity_ah(d);
    s->energy_wh = hev_battery_nominal_energy(d, temperature) / HEV_WH_J;
    s->v_nominal = s->energy_wh / s->capacity_ah;
    s->mass_kg = hev_battery_mass(d);
    s->volume_l = hev_battery_volume(d) * 1e3;
    s->pe_ratio_per_h = s->p_dis_peak_w / s->energy_wh;
    s->specific_energy_wh_kg = s->energy_wh / s->mass_kg;
    s->specific_power_w_kg = s->p_dis_peak_w / s->mass_kg;
    if (s->volume_l > 0.0) {
        s->energy_density_wh_l = s->energy_wh / s->volume_l;
        s->power_density_w_l = s->p_dis_peak_w / s->volume_l;
    }
    return HEV_OK;
}

/* Deterministic amplitude factor in [1 - spread, 1 + spread] for block b, slot k. */
static double jitter(int b, int k, double spread)
{
    unsigned x = (unsigned)(b * 7919 + k * 104729 + 12345);
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return 1.0 + spread * (2.0 * (double)(x % 10001u) / 10000.0 - 1.0);
}

double hev_battery_example35_current(double t)
{
    if (!(t >= 0.0) || t >= HEV_EXAMPLE35_DURATION)
        return 0.0;
    const int sec = (int)floor(t);
    const int b = sec / 50, s = sec % 50; /* block, second inside the block */
    /* Phase by block: 0-9 (0-500 s) high SOC, peak -200 A; 10-19 discharge
    ** with -150 A peaks; 20-33 hold near 45-50 %; 34-49 recharge. */
    double peak, cruise;
    if (b < 10) { peak = -200.0; cruise = -6.0; }
    else if (b < 20) { peak = -130.0; cruise = -11.0; }
    else if (b < 34) { peak = -110.0; cruise = -5.5; }
    else { peak = -80.0; cruise = 0.0; }
    const double regen = 100.0;
    if (s < 2) return b < 10 ? peak : peak * jitter(b, 0, 0.1); /* discharge peak */
    if (s < 5) return 0.0;
    if (s == 5) return b < 10 ? 0.85 * regen : regen; /* regeneration peak */
    if (s < 10) return 0.7 * regen * jitter(b, 1, 0.15); /* regeneration */
    if (s < 15) return 0.0;
    if (s < 35) return cruise * jitter(b, 2, 0.3);
    if (s < 40) return -60.0 * jitter(b, 3, 0.3);
    if (s < 45) return 40.0 * jitter(b, 4, 0.3);
    return 0.0;
}
