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

/* The request's energy, power and bus voltage must be positive and finite. */
static hev_status check_request(const hev_sizing_req *req, hev_error *err)
{
    if (!(req->energy > 0 && isfinite(req->energy)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "energy", "must be > 0");
    if (!(req->power > 0 && isfinite(req->power)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "power", "must be > 0");
    if (!(req->bus_voltage > 0 && isfinite(req->bus_voltage)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "bus_voltage", "must be > 0");
    return HEV_OK;
}

/*
** The string and its cells: the column's figures at the picked end of their
** ranges, n_series from the bus voltage, the mass the energy and the power
** each need (the larger binds), and the cell capacity and n_parallel that
** hold that mass's energy.
*/
static void size_string(const hev_cell_ranges *cr, const hev_sizing_req *req, hev_sizing *out)
{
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
}

/* One cell of the sized pack, as the closed form gives it. */
typedef struct sized_cell {
    double wh;    /* nominal energy, Wh */
    double mass;  /* kg */
    double ocv50; /* OCV at 50 % SOC, V */
    double r10;   /* 10-s discharge resistance, Ohm (before any scaling) */
} sized_cell;

/* The chosen pack's totals (mass, energy, 10-s power, nominal voltage) and
** its cell's energy and mass. */
static void pack_totals(hev_sizing *out, sized_cell *cell)
{
    const double v_nom = out->v_nominal_cell;
    const int n_cells = out->n_series * out->n_parallel;
    cell->wh = out->cell_capacity_ah * v_nom;
    cell->mass = cell->wh / out->specific_energy;
    out->mass = n_cells * cell->mass;
    out->energy = n_cells * cell->wh * HEV_WH_J;
    out->power = out->mass * out->specific_power;
    out->pack_voltage = out->n_series * v_nom;
}

/* Resistance from the specific power: the 10-s pulse definition at the
** minimum voltage, P_cell = v_min*(OCV(50 %) - v_min)/R_10s. */
static void closed_form_r10(const hev_chemistry *ch, hev_sizing *out, sized_cell *cell)
{
    cell->ocv50 = hev_table1d_eval(&ch->ocv, 0.5);
    const double p_cell = cell->mass * out->specific_power;
    cell->r10 = ch->v_min * (cell->ocv50 - ch->v_min) / p_cell;
    out->r_10s_cell = cell->r10;
    out->r_scale = 1.0;
}

/* The cell's RC circuit: ohmic resistance, RC-branch resistance and capacitance. */
typedef struct cell_rc {
    double r_ohm, r_dyn; /* Ohm */
    double c_dyn;        /* F */
} cell_rc;

/* R_10s split into R_ohm and the RC branch by the Table 3.3 ratios (above),
** keeping the branch's time constant tau = T33_R_DYN * T33_C_DYN. */
static cell_rc split_r10(double r10)
{
    const double tau = T33_R_DYN * T33_C_DYN;
    const double g = 1.0 - exp(-PULSE_S / tau);
    const double f_ohm = T33_R_OHM / (T33_R_OHM + T33_R_DYN * g);
    cell_rc rc;
    rc.r_ohm = f_ohm * r10;
    rc.r_dyn = (1.0 - f_ohm) * r10 / g;
    rc.c_dyn = tau / rc.r_dyn;
    return rc;
}

/*
** The def's constant RC tables (both directions, at the def's coolant
** temperature) for r_ohm, r_dyn, c_dyn, and its current limits, set so that
** the voltage limits bind first.
*/
static hev_status set_rc(hev_battery_def *d, const hev_chemistry *ch, double ocv50,
                         double r_ohm, double r_dyn, double c_dyn)
{
    const double temp = d->t_coolant;
    hev_status s = table_const(&d->r_ohm_chg, r_ohm, temp);
    if (s == HEV_OK)
        s = table_const(&d->r_ohm_dis, r_ohm, temp);
    if (s == HEV_OK)
        s = table_const(&d->r_dyn_chg, r_dyn, temp);
    if (s == HEV_OK)
        s = table_const(&d->r_dyn_dis, r_dyn, temp);
    if (s == HEV_OK)
        s = table_const(&d->c_dyn_chg, c_dyn, temp);
    if (s == HEV_OK)
        s = table_const(&d->c_dyn_dis, c_dyn, temp);
    if (s != HEV_OK)
        return s;
    d->i_cell_max_dis = (ocv50 - ch->v_min) / r_ohm;
    d->i_cell_max_chg = (ch->v_max - ocv50) / r_ohm;
    return HEV_OK;
}

/*
** The battery definition of the sized pack, validated: the chemistry's OCV
** curve at one temperature (the default coolant's), the RC circuit rc, no
** coulombic loss, the cell counts, voltage limits, mass and volume.
*/
static hev_status build_def(const hev_chemistry *ch, const hev_cell_ranges *cr,
                            const hev_sizing_req *req, const hev_sizing *out,
                            const sized_cell *cell, const cell_rc *rc, hev_battery_def *d,
                            hev_error *err)
{
    *d = hev_battery_def_default();
    snprintf(d->name, sizeof d->name, "%s sized pack", ch->name);
    const double temp = d->t_coolant;
    double xs[HEV_TABLE1D_MAX], zs[HEV_TABLE1D_MAX], ys[1] = {temp};
    for (int i = 0; i < ch->ocv.n; ++i) {
        xs[i] = ch->ocv.x[i];
        zs[i] = ch->ocv.y[i];
    }
    hev_status s = hev_table2d_init(&d->v_oc_chg, ch->ocv.n, xs, 1, ys, zs, NULL, HEV_OOR_CLAMP,
                                    HEV_OOR_CLAMP, "ocv", err);
    if (s == HEV_OK)
        d->v_oc_dis = d->v_oc_chg;
    if (s == HEV_OK)
        s = set_rc(d, ch, cell->ocv50, rc->r_ohm, rc->r_dyn, rc->c_dyn);
    if (s == HEV_OK)
        s = table_const(&d->eta_chg, 1.0, temp);
    if (s != HEV_OK)
        return s;
    d->capacity_ah = out->cell_capacity_ah;
    d->n_series = out->n_series;
    d->n_parallel = out->n_parallel;
    d->v_cell_min = ch->v_min;
    d->v_cell_max = ch->v_max;
    d->cell_mass = cell->mass;
    d->extra_mass = 0.0;
    d->cell_volume = cr->energy_density.min > 0
                         ? cell->wh / hev_range_pick_value(cr->energy_density, req->pick) * 1e-3
                         : 0.0;
    return hev_battery_def_validate(d, err);
}

/*
** The closed form ignores the SOC drift and the constant-power shape of
** the pulse; scale both resistances (and 1/C, keeping tau) until the
** simulated 10-s peak discharge power at 50 % SOC (MODELS.md section 1,
** hev_battery_peak_power) is the chemistry's specific power x mass, to
** within +0.1 % (never below). P ~ 1/R, so R <- R * P_sim / P_target.
** *k = the factor; out->power_simulated = the last simulated power.
*/
static hev_status match_peak_power(const hev_chemistry *ch, const sized_cell *cell,
                                   const cell_rc *rc, hev_sizing *out, hev_battery_def *d,
                                   double *k_out, hev_error *err)
{
    const double temp = d->t_coolant;
    const double p_target = out->power;
    double k = 1.0;
    for (int it = 0; it < 20; ++it) {
        double p_chg = 0, p_dis = 0;
        hev_status s = hev_battery_peak_power(d, 0.5, temp, PULSE_S, 0.05, &p_chg, &p_dis);
        if (s != HEV_OK)
            return hev_error_set(err, s, NULL, 0, 0, "power", "peak-power simulation failed");
        out->power_simulated = p_dis;
        double ratio = p_dis / p_target;
        if (ratio >= 1.0 && ratio < 1.001)
            break;
        double f = ratio / 1.0004; /* aim just above the target */
        k *= f;
        s = set_rc(d, ch, cell->ocv50, rc->r_ohm * k, rc->r_dyn * k, rc->c_dyn / k);
        if (s != HEV_OK)
            return s;
    }
    if (!(out->power_simulated >= p_target))
        return hev_error_set(err, HEV_ERR_NUMERIC, NULL, 0, 0, "power",
                             "could not match the simulated peak power (%g W vs %g W)",
                             out->power_simulated, p_target);
    *k_out = k;
    return HEV_OK;
}

/* The named steps above, in order; the def only when asked for (def != NULL). */
hev_status hev_chemistry_size_pack(const hev_chemistry *ch, const hev_sizing_req *req,
                                   hev_sizing *out, hev_battery_def *def, hev_error *err)
{
    memset(out, 0, sizeof *out);
    hev_status s = check_request(req, err);
    if (s != HEV_OK)
        return s;
    const hev_cell_ranges *cr = req->ev_column ? &ch->cell_ev : &ch->cell;
    sized_cell cell;
    size_string(cr, req, out);
    pack_totals(out, &cell);
    closed_form_r10(ch, out, &cell);
    if (!def)
        return HEV_OK;
    const cell_rc rc = split_r10(cell.r10);
    hev_battery_def d;
    double k = 1.0;
    if ((s = build_def(ch, cr, req, out, &cell, &rc, &d, err)) ||
        (s = match_peak_power(ch, &cell, &rc, out, &d, &k, err)))
        return s;
    out->r_10s_cell = cell.r10 * k;
    out->r_scale = k;
    *def = d;
    return HEV_OK;
}
