/* ultracap.c - ultracapacitor pack of the seed's Section 2.3.3: ESR + C || R_leak,
** V = Q/C, E = CV^2/2, usable energy C(Vmax^2 - Vmin^2)/2; exact step (ultracap.h). */
#include "hevsim/ultracap.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "hevsim/units.h"
#include "components/store_common.h"
#include "components/store_math.h"

/*
** Default: Maxwell BCAP3000 P270 K04 cells (3000 F, 2.7 V, ESR 0.29 mOhm,
** 0.51 kg, leakage 5.2 mA at 2.7 V -> R_leak = 519 Ohm), 48 in
** series (129.6 V rated), usable window 1/2 V_rated .. V_rated.
** Source and assumptions: data/ultracaps/maxwell_bcap3000.yaml.
*/
hev_ultracap_def hev_ultracap_def_default(void)
{
    hev_ultracap_def d;
    memset(&d, 0, sizeof d);
    strcpy(d.name, "maxwell_bcap3000_48s");
    d.capacitance = 3000.0;
    d.esr = 0.29e-3;
    d.r_leak = 2.7 / 5.2e-3;
    d.v_cell_min = 1.35;
    d.v_cell_max = 2.7;
    d.i_cell_max = 1900.0;
    d.n_series = 48;
    d.n_parallel = 1;
    d.cell_mass = 0.51;
    d.extra_mass = 0.0;
    d.cell_volume = 0.0;        /* not given in the datasheet excerpt used */
    d.specific_heat = 1176.47;  /* 600 J/K thermal capacitance / 0.51 kg */
    d.h_cool = 48.0 / 3.2;      /* 3.2 K/W case-to-ambient per cell */
    d.t_coolant = 25.0 + HEV_CELSIUS_K;
    return d;
}

static bool pos(double v)
{
    return v > 0.0 && isfinite(v);
}

hev_status hev_ultracap_def_validate(const hev_ultracap_def *d, hev_error *err)
{
    if (!pos(d->capacitance)) return hev_store_bad(err, "capacitance", "must be > 0");
    if (!pos(d->esr)) return hev_store_bad(err, "esr", "must be > 0");
    if (!pos(d->r_leak)) return hev_store_bad(err, "r_leak", "must be > 0");
    if (!(d->v_cell_min >= 0.0) || !(d->v_cell_max > d->v_cell_min) || !isfinite(d->v_cell_max))
        return hev_store_bad(err, "v_cell_max", "need 0 <= v_cell_min < v_cell_max");
    if (!pos(d->i_cell_max)) return hev_store_bad(err, "i_cell_max", "must be > 0");
    if (d->n_series < 1) return hev_store_bad(err, "n_series", "must be >= 1");
    if (d->n_parallel < 1) return hev_store_bad(err, "n_parallel", "must be >= 1");
    if (!pos(d->cell_mass)) return hev_store_bad(err, "cell_mass", "must be > 0");
    if (!(d->extra_mass >= 0.0) || !isfinite(d->extra_mass))
        return hev_store_bad(err, "extra_mass", "must be >= 0");
    if (!(d->cell_volume >= 0.0) || !isfinite(d->cell_volume))
        return hev_store_bad(err, "cell_volume", "must be >= 0");
    if (!pos(d->specific_heat)) return hev_store_bad(err, "specific_heat", "must be > 0");
    if (!(d->h_cool >= 0.0) || !isfinite(d->h_cool))
        return hev_store_bad(err, "h_cool", "must be >= 0");
    if (!pos(d->t_coolant)) return hev_store_bad(err, "t_coolant", "must be > 0 K");
    return HEV_OK;
}

double hev_ultracap_capacitance(const hev_ultracap_def *d)
{
    return d->capacitance * d->n_parallel / d->n_series;
}
double hev_ultracap_esr(const hev_ultracap_def *d)
{
    return d->esr * d->n_series / d->n_parallel;
}
double hev_ultracap_r_leak(const hev_ultracap_def *d)
{
    return d->r_leak * d->n_series / d->n_parallel;
}
void hev_ultracap_voltage_limits(const hev_ultracap_def *d, double *v_min, double *v_max)
{
    hev_pack_voltage_window(d->v_cell_min, d->v_cell_max, d->n_series, v_min, v_max);
}
double hev_ultracap_current_max(const hev_ultracap_def *d)
{
    return d->i_cell_max * d->n_parallel;
}
double hev_ultracap_mass(const hev_ultracap_def *d)
{
    return hev_pack_mass(d->cell_mass, d->n_series, d->n_parallel, d->extra_mass);
}
double hev_ultracap_volume(const hev_ultracap_def *d)
{
    return hev_pack_volume(d->cell_volume, d->n_series, d->n_parallel);
}
double hev_ultracap_usable_energy(const hev_ultracap_def *d)
{
    double vmin, vmax;
    hev_ultracap_voltage_limits(d, &vmin, &vmax);
    return 0.5 * hev_ultracap_capacitance(d) * (vmax * vmax - vmin * vmin);
}

double hev_ultracap_soc(const hev_ultracap_def *d, const hev_ultracap_state *st)
{
    double vmin, vmax;
    hev_ultracap_voltage_limits(d, &vmin, &vmax);
    return (st->v_cap * st->v_cap - vmin * vmin) / (vmax * vmax - vmin * vmin);
}

hev_ultracap_state hev_ultracap_state_at_soc(const hev_ultracap_def *d, double soc,
                                             double temperature)
{
    double vmin, vmax;
    hev_ultracap_voltage_limits(d, &vmin, &vmax);
    double v2 = vmin * vmin + soc * (vmax * vmax - vmin * vmin);
    hev_ultracap_state s = {v2 > 0.0 ? sqrt(v2) : 0.0, temperature};
    return s;
}

double hev_ultracap_voltage(const hev_ultracap_def *d, const hev_ultracap_state *st,
                            double current)
{
    return st->v_cap + current * hev_ultracap_esr(d);
}

/* Exact step with constant current i; fills every energy, advances the state. */
static void step_core(const hev_ultracap_def *d, hev_ultracap_state *st, double i, double dt,
                      hev_store_out *o)
{
    const double c = hev_ultracap_capacitance(d), esr = hev_ultracap_esr(d);
    const double rl = hev_ultracap_r_leak(d);
    double vmin, vmax, imax = hev_ultracap_current_max(d);
    hev_ultracap_voltage_limits(d, &vmin, &vmax);
    hev_rc_step rc;
    hev_rc_coeffs(rl, c, dt, &rc);
    hev_rc_apply(st->v_cap, i, rl, c, dt, &rc);
    memset(o, 0, sizeof *o);
    o->current = i;
    o->v_oc = st->v_cap;
    o->v_start = st->v_cap + i * esr;
    o->v_end = rc.v1 + i * esr;
    o->v_terminal = rc.int_v / dt + i * esr;
    o->e_ohmic = i * i * esr * dt;
    o->e_terminal = i * rc.int_v + o->e_ohmic;
    o->power = o->e_terminal / dt;
    o->e_stored = rc.e_cap; /* 1/2*C*(V1^2 - V0^2) */
    o->e_leak = rc.heat;    /* integral of V_c^2/R_leak */
    o->limit_flags = hev_store_vi_flags(o->v_start, o->v_end, vmin, vmax, i, imax, imax);
    const double mc = hev_ultracap_mass(d) * d->specific_heat;
    const double q = (o->e_ohmic + o->e_leak) / dt;
    double t1, int_t;
    hev_thermal_step(st->temperature, q, 0.0, d->h_cool, d->t_coolant, mc, dt, &t1, &int_t);
    o->heat = q;
    o->e_dissipated = d->h_cool * (d->t_coolant * dt - int_t);
    st->v_cap = rc.v1;
    st->temperature = t1;
    o->soc = hev_ultracap_soc(d, st);
    o->temperature = t1;
}

hev_status hev_ultracap_step_current(const hev_ultracap_def *d, hev_ultracap_state *st,
                                     double current, double dt, hev_store_out *out)
{
    if (hev_store_bad_input(current, dt))
        return HEV_ERR_ARG;
    step_core(d, st, current, dt, out);
    return HEV_OK;
}

typedef struct uc_limit {
    double i_lim; /* A, signed */
    unsigned flag;
    double reff, b;
} uc_limit;

static void direction_limit(const hev_ultracap_def *d, const hev_ultracap_state *st, double dt,
                            bool charge, uc_limit *L)
{
    const double c = hev_ultracap_capacitance(d), esr = hev_ultracap_esr(d);
    const double rl = hev_ultracap_r_leak(d);
    double vmin, vmax, imax = hev_ultracap_current_max(d);
    hev_ultracap_voltage_limits(d, &vmin, &vmax);
    hev_rc_step rc;
    hev_rc_coeffs(rl, c, dt, &rc);
    const double v0 = st->v_cap, s_end = esr + rl * rc.om;
    L->reff = esr + rl * rc.one_m_g;
    L->b = rc.g * v0;
    double vlim = charge ? vmax : vmin;
    double c1 = (vlim - v0 * rc.a) / s_end, c2 = (vlim - v0) / esr;
    if (charge) {
        double lim = imax;
        unsigned f = HEV_STORE_LIM_I_CHG;
        if (c1 < lim) { lim = c1; f = HEV_STORE_LIM_V_MAX; }
        if (c2 < lim) { lim = c2; f = HEV_STORE_LIM_V_MAX; }
        L->i_lim = lim > 0.0 ? lim : 0.0;
        L->flag = f;
    } else {
        double lim = -imax;
        unsigned f = HEV_STORE_LIM_I_DIS;
        if (c1 > lim) { lim = c1; f = HEV_STORE_LIM_V_MIN; }
        if (c2 > lim) { lim = c2; f = HEV_STORE_LIM_V_MIN; }
        L->i_lim = lim < 0.0 ? lim : 0.0;
        L->flag = f;
        double i_mp = -L->b / (2.0 * L->reff);
        if (L->i_lim < i_mp) {
            L->i_lim = i_mp;
            L->flag = HEV_STORE_LIM_P_MAX;
        }
    }
}

static double dir_power(const uc_limit *L)
{
    double p = fabs(L->reff * L->i_lim * L->i_lim + L->b * L->i_lim);
    return (L->i_lim == 0.0) ? 0.0 : p;
}

hev_status hev_ultracap_current_limits(const hev_ultracap_def *d, const hev_ultracap_state *st,
                                       double dt, double *i_chg_max, double *i_dis_max)
{
    if (hev_store_bad_input(st->v_cap, dt))
        return HEV_ERR_ARG;
    uc_limit c, k;
    direction_limit(d, st, dt, true, &c);
    direction_limit(d, st, dt, false, &k);
    if (i_chg_max) *i_chg_max = c.i_lim;
    if (i_dis_max) *i_dis_max = -k.i_lim;
    return HEV_OK;
}

hev_status hev_ultracap_power_limits(const hev_ultracap_def *d, const hev_ultracap_state *st,
                                     double dt, double *p_chg_max, double *p_dis_max)
{
    if (hev_store_bad_input(st->v_cap, dt))
        return HEV_ERR_ARG;
    uc_limit c, k;
    direction_limit(d, st, dt, true, &c);
    direction_limit(d, st, dt, false, &k);
    if (p_chg_max) *p_chg_max = dir_power(&c);
    if (p_dis_max) *p_dis_max = dir_power(&k);
    return HEV_OK;
}

hev_status hev_ultracap_step_power(const hev_ultracap_def *d, hev_ultracap_state *st,
                                   double power, double dt, hev_store_out *out)
{
    if (hev_store_bad_input(power, dt))
        return HEV_ERR_ARG;
    if (power == 0.0)
        return hev_ultracap_step_current(d, st, 0.0, dt, out);
    const bool charge = power > 0.0;
    uc_limit L;
    direction_limit(d, st, dt, charge, &L);
    const double pmax = dir_power(&L);
    if (hev_store_beyond(power, pmax)) {
        hev_store_out_refused(out, L.flag, hev_ultracap_soc(d, st), st->temperature);
        out->p_limit = charge ? pmax : -pmax;
        return HEV_ERR_LIMIT;
    }
    double i;
    if (!hev_store_current_for_power(L.reff, L.b, power, &i))
        i = L.i_lim;
    if (charge ? i > L.i_lim : i < L.i_lim)
        i = L.i_lim;
    step_core(d, st, i, dt, out);
    out->p_limit = charge ? pmax : -pmax;
    return HEV_OK;
}

hev_status hev_ultracap_step_voltage(const hev_ultracap_def *d, hev_ultracap_state *st,
                                     double voltage, double dt, hev_store_out *out)
{
    if (hev_store_bad_input(voltage, dt))
        return HEV_ERR_ARG;
    const double c = hev_ultracap_capacitance(d), esr = hev_ultracap_esr(d);
    const double rl = hev_ultracap_r_leak(d);
    double vmin, vmax, imax = hev_ultracap_current_max(d);
    hev_ultracap_voltage_limits(d, &vmin, &vmax);
    hev_rc_step rc;
    hev_rc_coeffs(rl, c, dt, &rc);
    /* V_end = V_c1 + I*ESR = I*(ESR + R_leak*om) + V_c0*a = voltage. */
    double i = (voltage - st->v_cap * rc.a) / (esr + rl * rc.om);
    unsigned f = hev_store_vi_flags(voltage, voltage, vmin, vmax, i, imax, imax);
    if (f) {
        hev_store_out_refused(out, f, hev_ultracap_soc(d, st), st->temperature);
        out->current = i;
        return HEV_ERR_LIMIT;
    }
    step_core(d, st, i, dt, out);
    out->limit_flags = 0;
    return HEV_OK;
}
