/* chemistry.c - chemistry presets (Tables 2.1-2.5, Fig. 2.13) and pack sizing. */
#include "hevsim/chemistry.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hevsim/units.h"

const char *const hev_chemistry_names[] = {"lead_acid", "nimh", "lco", "nmc", "nca",
                                           "lmo", "lmn", "lfp", NULL};

double hev_range_pick_value(hev_range r, hev_range_pick pick)
{
    switch (pick) {
    case HEV_RANGE_MAX:
        return r.max;
    case HEV_RANGE_MID:
        return 0.5 * (r.min + r.max);
    case HEV_RANGE_MIN:
    default:
        return r.min;
    }
}

hev_status hev_chemistry_validate(const hev_chemistry *ch, hev_error *err)
{
    const hev_cell_ranges *cr[2] = {&ch->cell, &ch->cell_ev};
    for (int k = 0; k < 2; ++k) {
        const hev_range *r[] = {&cr[k]->specific_energy, &cr[k]->energy_density,
                                &cr[k]->specific_power, &cr[k]->round_trip_eff,
                                &cr[k]->self_discharge, &cr[k]->cycle_life,
                                &cr[k]->nominal_voltage};
        for (size_t i = 0; i < sizeof r / sizeof r[0]; ++i)
            if (!(r[i]->min >= 0 && r[i]->max >= r[i]->min && isfinite(r[i]->max)))
                return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, k ? "cell_ev" : "cell",
                                     "range %zu invalid", i);
        if (!(cr[k]->specific_energy.min > 0 && cr[k]->specific_power.min > 0 &&
              cr[k]->nominal_voltage.min > 0))
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, k ? "cell_ev" : "cell",
                                 "specific energy, specific power and voltage must be > 0");
    }
    if (!(ch->v_max > ch->v_min && ch->v_min > 0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "limits", "need 0 < v_min < v_max");
    hev_status s = hev_table1d_validate(&ch->ocv, "ocv", err);
    if (s != HEV_OK)
        return s;
    for (int i = 0; i < ch->ocv.n; ++i)
        if ((i > 0 && ch->ocv.y[i] < ch->ocv.y[i - 1]) || ch->ocv.y[i] < ch->v_min ||
            ch->ocv.y[i] > ch->v_max)
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "ocv.voltage_v",
                                 "OCV must be non-decreasing and within the limits");
    return HEV_OK;
}

/* ---- sizing -------------------------------------------------------------- */

/*
** Split of the 10-s discharge resistance into ohmic and RC parts, taken from
** Table 3.3 at 50 % SOC (discharge): R_ohm = 0.0868, R_dyn = 0.2436 Ohm,
** C_dyn = 114.7 F, so tau = 27.94 s and
**   R_10s = R_ohm + R_dyn*(1 - exp(-10/tau)).
** Documented choice (docs/chemistry.md): every chemistry gets this shape.
*/
#define T33_R_OHM 0.0868
#define T33_R_DYN 0.2436
#define T33_C_DYN 114.7
#define PULSE_S 10.0

static hev_status table_const(hev_table2d *t, double v, double temp)
{
    double x[2] = {0.0, 1.0}, y[1] = {temp}, z[2] = {v, v};
    return hev_table2d_init(t, 2, x, 1, y, z, NULL, HEV_OOR_CLAMP, HEV_OOR_CLAMP, NULL, NULL);
}

hev_status hev_chemistry_size_pack(const hev_chemistry *ch, const hev_sizing_req *req,
                                   hev_sizing *out, hev_battery_def *def, hev_error *err)
{
    memset(out, 0, sizeof *out);
    if (!(req->energy > 0 && isfinite(req->energy)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "energy", "must be > 0");
    if (!(req->power > 0 && isfinite(req->power)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "power", "must be > 0");
    if (!(req->bus_voltage > 0 && isfinite(req->bus_voltage)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "bus_voltage", "must be > 0");
    const hev_cell_ranges *cr = req->ev_column ? &ch->cell_ev : &ch->cell;
    const double v_nom = hev_range_pick_value(cr->nominal_voltage, req->pick);
    const double e_spec = hev_range_pick_value(cr->specific_energy, req->pick); /* Wh/kg */
    const double p_spec = hev_range_pick_value(cr->specific_power, req->pick);  /* W/kg */
    const double e_wh = req->energy / HEV_WH_J;
    out->v_nominal_cell = v_nom;
    out->specific_energy = e_spec;
    out->specific_power = p_spec;
    out->n_series = (int)ceil(req->bus_voltage / v_nom - 1e-9);
    if (out->n_series < 1)
        out->n_series = 1;
    out->mass_for_energy = e_wh / e_spec;
    out->mass_for_power = req->power / p_spec;
    out->binding = out->mass_for_power > out->mass_for_energy ? HEV_SIZING_POWER
                                                              : HEV_SIZING_ENERGY;
    const double m_need = fmax(out->mass_for_energy, out->mass_for_power);
    /* Capacity the string must have so that mass = energy / specific energy. */
    const double e_need_wh = m_need * e_spec;
    const double ah_need = e_need_wh / (out->n_series * v_nom);
    if (req->cell_capacity_ah > 0) {
        out->cell_capacity_ah = req->cell_capacity_ah;
        out->n_parallel = (int)ceil(ah_need / req->cell_capacity_ah - 1e-9);
        if (out->n_parallel < 1)
            out->n_parallel = 1;
    } else {
        out->cell_capacity_ah = ah_need;
        out->n_parallel = 1;
    }
    const int n_cells = out->n_series * out->n_parallel;
    const double cell_wh = out->cell_capacity_ah * v_nom;
    const double cell_mass = cell_wh / e_spec;
    out->mass = n_cells * cell_mass;
    out->energy = n_cells * cell_wh * HEV_WH_J;
    out->power = out->mass * p_spec;
    out->pack_voltage = out->n_series * v_nom;
    /* Resistance from the specific power: the 10-s pulse definition at the
    ** minimum voltage, P_cell = v_min*(OCV(50 %) - v_min)/R_10s. */
    const double ocv50 = hev_table1d_eval(&ch->ocv, 0.5);
    const double p_cell = cell_mass * p_spec;
    const double r10 = ch->v_min * (ocv50 - ch->v_min) / p_cell;
    out->r_10s_cell = r10;
    out->r_scale = 1.0;
    if (!def)
        return HEV_OK;
    const double tau = T33_R_DYN * T33_C_DYN;
    const double g = 1.0 - exp(-PULSE_S / tau);
    const double f_ohm = T33_R_OHM / (T33_R_OHM + T33_R_DYN * g);
    const double r_ohm = f_ohm * r10;
    const double r_dyn = (1.0 - f_ohm) * r10 / g;
    const double c_dyn = tau / r_dyn;
    hev_battery_def d = hev_battery_def_default();
    snprintf(d.name, sizeof d.name, "%s sized pack", ch->name);
    const double temp = d.t_coolant;
    double xs[HEV_TABLE1D_MAX], zs[HEV_TABLE1D_MAX], ys[1] = {temp};
    for (int i = 0; i < ch->ocv.n; ++i) {
        xs[i] = ch->ocv.x[i];
        zs[i] = ch->ocv.y[i];
    }
    hev_status s = hev_table2d_init(&d.v_oc_chg, ch->ocv.n, xs, 1, ys, zs, NULL, HEV_OOR_CLAMP,
                                    HEV_OOR_CLAMP, "ocv", err);
    if (s == HEV_OK)
        d.v_oc_dis = d.v_oc_chg;
    if (s == HEV_OK)
        s = table_const(&d.r_ohm_chg, r_ohm, temp);
    if (s == HEV_OK)
        s = table_const(&d.r_ohm_dis, r_ohm, temp);
    if (s == HEV_OK)
        s = table_const(&d.r_dyn_chg, r_dyn, temp);
    if (s == HEV_OK)
        s = table_const(&d.r_dyn_dis, r_dyn, temp);
    if (s == HEV_OK)
        s = table_const(&d.c_dyn_chg, c_dyn, temp);
    if (s == HEV_OK)
        s = table_const(&d.c_dyn_dis, c_dyn, temp);
    if (s == HEV_OK)
        s = table_const(&d.eta_chg, 1.0, temp);
    if (s != HEV_OK)
        return s;
    d.capacity_ah = out->cell_capacity_ah;
    d.n_series = out->n_series;
    d.n_parallel = out->n_parallel;
    d.v_cell_min = ch->v_min;
    d.v_cell_max = ch->v_max;
    /* Current limits set so that the voltage limits bind first. */
    d.i_cell_max_dis = (ocv50 - ch->v_min) / r_ohm;
    d.i_cell_max_chg = (ch->v_max - ocv50) / r_ohm;
    d.cell_mass = cell_mass;
    d.extra_mass = 0.0;
    d.cell_volume = cr->energy_density.min > 0
                        ? cell_wh / hev_range_pick_value(cr->energy_density, req->pick) * 1e-3
                        : 0.0;
    s = hev_battery_def_validate(&d, err);
    if (s != HEV_OK)
        return s;
    /* The closed form ignores the SOC drift and the constant-power shape of
    ** the pulse; scale both resistances (and 1/C, keeping tau) until the
    ** simulated 10-s peak discharge power at 50 % SOC (MODELS.md section 1,
    ** hev_battery_peak_power) is the chemistry's specific power x mass, to
    ** within +0.1 % (never below). P ~ 1/R, so R <- R * P_sim / P_target. */
    const double p_target = out->power;
    double k = 1.0;
    for (int it = 0; it < 20; ++it) {
        double p_chg = 0, p_dis = 0;
        s = hev_battery_peak_power(&d, 0.5, temp, PULSE_S, 0.05, &p_chg, &p_dis);
        if (s != HEV_OK)
            return hev_error_set(err, s, NULL, 0, 0, "power", "peak-power simulation failed");
        out->power_simulated = p_dis;
        double ratio = p_dis / p_target;
        if (ratio >= 1.0 && ratio < 1.001)
            break;
        double f = ratio / 1.0004; /* aim just above the target */
        k *= f;
        s = table_const(&d.r_ohm_chg, r_ohm * k, temp);
        if (s == HEV_OK)
            s = table_const(&d.r_ohm_dis, r_ohm * k, temp);
        if (s == HEV_OK)
            s = table_const(&d.r_dyn_chg, r_dyn * k, temp);
        if (s == HEV_OK)
            s = table_const(&d.r_dyn_dis, r_dyn * k, temp);
        if (s == HEV_OK)
            s = table_const(&d.c_dyn_chg, c_dyn / k, temp);
        if (s == HEV_OK)
            s = table_const(&d.c_dyn_dis, c_dyn / k, temp);
        if (s != HEV_OK)
            return s;
        d.i_cell_max_dis = (ocv50 - ch->v_min) / (r_ohm * k);
        d.i_cell_max_chg = (ch->v_max - ocv50) / (r_ohm * k);
    }
    if (!(out->power_simulated >= p_target))
        return hev_error_set(err, HEV_ERR_NUMERIC, NULL, 0, 0, "power",
                             "could not match the simulated peak power (%g W vs %g W)",
                             out->power_simulated, p_target);
    out->r_10s_cell = r10 * k;
    out->r_scale = k;
    *def = d;
    return HEV_OK;
}
