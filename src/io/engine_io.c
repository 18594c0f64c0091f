/* engine_io.c - reading `kind: engine` files (see engine.h, docs/engine.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hevsim/engine.h"
#include "hevsim/units.h"
#include "io/loaders.h"

/* Reads a list under `key` of map, which must have exactly n values. */
static hev_status read_list_n(hev_cfg *c, hev_node *map, const char *key, int n, double *out)
{
    int got = 0;
    hev_status s = hev_cfg_num_array(c, map, key, 1.0, HEV_TABLE1D_MAX, true, out, &got);
    if (s != HEV_OK)
        return s;
    if (got != n)
        return hev_cfg_error_at(c, hev_cfg_get(c, map, key), HEV_ERR_TABLE,
                                "%d values for %d temperature breakpoints", got, n);
    return HEV_OK;
}

/* temp_c axis (degC in the file, K inside), strictly increasing. */
static hev_status read_temp_axis(hev_cfg *c, hev_node *map, double *x, int *n)
{
    hev_status s = hev_cfg_num_array(c, map, "temp_c", 1.0, HEV_TABLE1D_MAX, true, x, n);
    if (s != HEV_OK)
        return s;
    hev_node *seq = hev_cfg_get(c, map, "temp_c");
    if (*n < 1)
        return hev_cfg_error_at(c, seq, HEV_ERR_TABLE, "needs at least one temperature");
    for (int i = 0; i < *n; ++i) {
        if (i > 0 && !(x[i] > x[i - 1]))
            return hev_cfg_error_at(c, hev_cfg_seq_at(seq, i), HEV_ERR_TABLE,
                                    "temperatures must be strictly increasing (%g after %g)",
                                    x[i], x[i - 1]);
        if (x[i] < -HEV_CELSIUS_K)
            return hev_cfg_error_at(c, hev_cfg_seq_at(seq, i), HEV_ERR_VALUE,
                                    "%g degC is below absolute zero", x[i]);
    }
    for (int i = 0; i < *n; ++i)
        x[i] += HEV_CELSIUS_K;
    return HEV_OK;
}

static void fill_table(hev_table1d *t, int n, const double *x, const double *y, double yscale)
{
    memset(t, 0, sizeof *t);
    t->n = n;
    for (int i = 0; i < n; ++i) {
        t->x[i] = x[i];
        t->y[i] = y[i] * yscale;
    }
    t->rule = HEV_OOR_CLAMP;
}

static hev_status read_fuel(hev_cfg *c, hev_node *root, hev_engine_def *d)
{
    hev_node *n = hev_cfg_get(c, root, "fuel");
    if (!n) /* required: the defaults are the seed's diesel */
        return hev_cfg_str(c, root, "fuel", d->fuel.name, sizeof d->fuel.name, true);
    if (hev_cfg_is_scalar(n)) {
        char name[32] = "";
        hev_status s = hev_cfg_str(c, root, "fuel", name, sizeof name, true);
        if (s != HEV_OK)
            return s;
        if (hev_fuel_by_name(name, &d->fuel) != HEV_OK)
            return hev_cfg_error_at(c, n, HEV_ERR_VALUE,
                                    "unknown fuel '%s' (presets: diesel, gasoline, hydrogen; or give a "
                                    "mapping with density_kg_per_l, lhv_mj_per_kg, carbon_fraction)",
                                    name);
        return HEV_OK;
    }
    static const char *const keys[] = {"name", "preset", "density_kg_per_l", "lhv_mj_per_kg",
                                       "carbon_fraction", "source", "note", NULL};
    hev_status s = hev_cfg_check_keys(c, n, keys);
    if (s != HEV_OK)
        return s;
    char preset[32] = "";
    if ((s = hev_cfg_str(c, n, "preset", preset, sizeof preset, false)))
        return s;
    if (preset[0] && hev_fuel_by_name(preset, &d->fuel) != HEV_OK)
        return hev_cfg_error_at(c, hev_cfg_get(c, n, "preset"), HEV_ERR_VALUE,
                                "unknown fuel preset '%s' (diesel, gasoline, hydrogen)", preset);
    bool need = !preset[0];
    if ((s = hev_cfg_str(c, n, "name", d->fuel.name, sizeof d->fuel.name, need)) ||
        (s = hev_cfg_num(c, n, "density_kg_per_l", 1.0, 0.3, 1.5, need, &d->fuel.density_kg_per_l)) ||
        (s = hev_cfg_num(c, n, "lhv_mj_per_kg", 1e6, 1.0, 150.0, need, &d->fuel.lhv)) ||
        (s = hev_cfg_num(c, n, "carbon_fraction", 1.0, 0.0, 1.0, need, &d->fuel.carbon_fraction)))
        return s;
    return HEV_OK;
}

static hev_status read_closed_throttle(hev_cfg *c, hev_node *root, hev_engine_def *d, bool required)
{
    hev_node *m = hev_cfg_map(c, root, "closed_throttle", required);
    if (!m)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    static const char *const keys[] = {"temp_c", "static_nm", "coulomb_nm", "viscous_nm",
                                       "compression_nm", "source", "note", NULL};
    hev_status s = hev_cfg_check_keys(c, m, keys);
    if (s != HEV_OK)
        return s;
    double x[HEV_TABLE1D_MAX], y[HEV_TABLE1D_MAX];
    int n = 0;
    if ((s = read_temp_axis(c, m, x, &n)))
        return s;
    hev_table1d *dst[4] = {&d->alpha1, &d->alpha2, &d->alpha3, &d->alpha4};
    const char *names[4] = {"static_nm", "coulomb_nm", "viscous_nm", "compression_nm"};
    for (int k = 0; k < 4; ++k) {
        if ((s = read_list_n(c, m, names[k], n, y)))
            return s;
        for (int i = 0; i < n; ++i)
            if (y[i] < 0.0) /* magnitudes: the seed prints them negative (Eq. 3.20) */
                return hev_cfg_error_at(c, hev_cfg_seq_at(hev_cfg_get(c, m, names[k]), i),
                                        HEV_ERR_VALUE,
                                        "%g: give the retarding magnitude (>= 0); the sign is "
                                        "applied against rotation", y[i]);
        /* static_nm is alpha1*d as Eq. 3.20 prints it; alpha1 is per litre */
        fill_table(dst[k], n, x, y, k == 0 ? 1.0 / d->displacement_l : 1.0);
    }
    return HEV_OK;
}

static hev_status read_fuel_map(hev_cfg *c, hev_node *root, hev_engine_def *d)
{
    hev_node *m = hev_cfg_map(c, root, "fuel_map", true);
    if (!m)
        return c->err->status;
    const bool by_power = hev_cfg_get(c, m, "power_kw") != NULL;
    if (!by_power && !hev_cfg_get(c, m, "torque_nm"))
        return hev_cfg_error_at(c, m, HEV_ERR_KEY,
                                "the map needs a first axis 'power_kw' or 'torque_nm'");
    const bool ml = hev_cfg_get(c, m, "fuel_ml_s") != NULL;
    if (!ml && !hev_cfg_get(c, m, "fuel_g_s"))
        return hev_cfg_error_at(c, m, HEV_ERR_KEY, "the map needs 'fuel_ml_s' or 'fuel_g_s'");
    d->fuel_axis = by_power ? HEV_FUEL_AXIS_POWER : HEV_FUEL_AXIS_TORQUE;
    const double zscale = ml ? 1e-3 * d->fuel.density_kg_per_l : 1e-3;
    hev_status s = hev_cfg_table2d(c, root, "fuel_map", by_power ? "power_kw" : "torque_nm",
                                   by_power ? HEV_KW : 1.0, "speed_rpm", HEV_RPM_TO_RADS,
                                   ml ? "fuel_ml_s" : "fuel_g_s", zscale, true, &d->fuel_map);
    if (s != HEV_OK)
        return s;
    hev_node *z = hev_cfg_get(c, m, ml ? "fuel_ml_s" : "fuel_g_s");
    for (int i = 0; i < d->fuel_map.nx; ++i)
        for (int j = 0; j < d->fuel_map.ny; ++j)
            if (!d->fuel_map.infeasible[i][j] && d->fuel_map.z[i][j] < 0.0)
                return hev_cfg_error_at(c, hev_cfg_seq_at(hev_cfg_seq_at(z, i), j), HEV_ERR_VALUE,
                                        "fuel rate must be >= 0");
    return HEV_OK;
}

/* Willans: indicated efficiency given, or calibrated so that the best brake
** efficiency on the max-torque curve (speeds >= idle) equals a target. */
static hev_status read_willans(hev_cfg *c, hev_node *root, hev_engine_def *d)
{
    hev_node *m = hev_cfg_map(c, root, "willans", true);
    if (!m)
        return c->err->status;
    static const char *const keys[] = {"indicated_efficiency", "peak_brake_efficiency",
                                       "fmep_bar", "source", "note", NULL};
    hev_status s = hev_cfg_check_keys(c, m, keys);
    if (s != HEV_OK)
        return s;
    int n = 0;
    if ((s = hev_cfg_num_array(c, m, "fmep_bar", 1e5, 3, true, d->willans_fmep, &n)))
        return s;
    if (n != 3)
        return hev_cfg_error_at(c, hev_cfg_get(c, m, "fmep_bar"), HEV_ERR_VALUE,
                                "expected [a, b, c]: fmep = a + b n + c n^2 bar, n in 1000 rpm");
    const bool has_eta = hev_cfg_get(c, m, "indicated_efficiency") != NULL;
    const bool has_peak = hev_cfg_get(c, m, "peak_brake_efficiency") != NULL;
    if (has_eta == has_peak)
        return hev_cfg_error_at(c, m, HEV_ERR_KEY,
                                "give exactly one of indicated_efficiency, peak_brake_efficiency");
    if (has_eta)
        return hev_cfg_num(c, m, "indicated_efficiency", 1.0, 1e-3, 1.0, true, &d->willans_eta);
    double peak = 0.0;
    if ((s = hev_cfg_num(c, m, "peak_brake_efficiency", 1.0, 1e-3, 0.9, true, &peak)))
        return s;
    /* ratio bmep/(bmep+fmep) on the max-torque curve: BTE = eta_i * ratio */
    d->willans_eta = 1.0;
    /* = the ratio at eta_i = 1, its best over 2001 speeds */
    const double best = hev_engine_curve_best_efficiency(d, 2000);
    if (!(best > 0.0))
        return hev_cfg_error_at(c, hev_cfg_get(c, m, "peak_brake_efficiency"), HEV_ERR_VALUE,
                                "cannot calibrate: no positive brake power on the max-torque curve");
    d->willans_eta = peak / best;
    if (d->willans_eta > 1.0)
        return hev_cfg_error_at(c, hev_cfg_get(c, m, "peak_brake_efficiency"), HEV_ERR_VALUE,
                                "%g needs an indicated efficiency %g > 1 with this friction",
                                peak, d->willans_eta);
    return HEV_OK;
}

static const char *const species_keys[HEV_SPECIES_COUNT] = {"fuel", "co", "hc", "nox", "pm"};

/*
** emissions.map: one 2-D hot map per species that has one (co, hc, nox,
** pm), each with the fuel map's conventions: first axis power_kw or
** torque_nm, speed_rpm, rates g_s (rows per first-axis breakpoint, `~` for
** an infeasible cell). Rates must be >= 0; the rest (shapes, increasing
** axes, where `~` may stand) is checked by hev_cfg_table2d and the
** definition's validation, each located.
*/
static hev_status read_emission_maps(hev_cfg *c, hev_node *m, hev_engine_def *d)
{
    hev_node *mm = hev_cfg_map(c, m, "map", false);
    if (!mm)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    static const char *const keys[] = {"co", "hc", "nox", "pm", "source", "note", NULL};
    hev_status s = hev_cfg_check_keys(c, mm, keys);
    if (s != HEV_OK)
        return s;
    int n = 0;
    for (int k = 1; k < HEV_SPECIES_COUNT; ++k) {
        d->has_emission_map[k] = false;
        hev_node *t = hev_cfg_map(c, mm, species_keys[k], false);
        if (!t) {
            if (c->err && c->err->status)
                return c->err->status;
            continue;
        }
        const bool by_power = hev_cfg_get(c, t, "power_kw") != NULL;
        if (!by_power && !hev_cfg_get(c, t, "torque_nm"))
            return hev_cfg_error_at(c, t, HEV_ERR_KEY,
                                    "the map needs a first axis 'power_kw' or 'torque_nm'");
        if (by_power && hev_cfg_get(c, t, "torque_nm"))
            return hev_cfg_error_at(c, hev_cfg_get(c, t, "torque_nm"), HEV_ERR_KEY,
                                    "give one first axis, 'power_kw' or 'torque_nm'");
        hev_table2d *tab = &d->emission_map[k];
        if ((s = hev_cfg_table2d(c, mm, species_keys[k], by_power ? "power_kw" : "torque_nm",
                                 by_power ? HEV_KW : 1.0, "speed_rpm", HEV_RPM_TO_RADS, "g_s",
                                 1.0, true, tab)))
            return s;
        hev_node *z = hev_cfg_get(c, t, "g_s");
        for (int i = 0; i < tab->nx; ++i)
            for (int j = 0; j < tab->ny; ++j)
                if (!tab->infeasible[i][j] && tab->z[i][j] < 0.0)
                    return hev_cfg_error_at(c, hev_cfg_seq_at(hev_cfg_seq_at(z, i), j),
                                            HEV_ERR_VALUE, "emission rate %g g/s must be >= 0",
                                            tab->z[i][j]);
        d->emission_axis[k] = by_power ? HEV_FUEL_AXIS_POWER : HEV_FUEL_AXIS_TORQUE;
        d->has_emission_map[k] = true;
        ++n;
    }
    if (n == 0)
        return hev_cfg_error_at(c, mm, HEV_ERR_KEY, "no species mapped (co, hc, nox, pm)");
    return HEV_OK;
}

/* index_g_per_kg / limit_g_per_km: the indices of the species WITHOUT a map
** (all of them, when the block is there); a mapped species must not be
** listed (one source per species). */
static hev_status read_emission_index(hev_cfg *c, hev_node *m, hev_engine_def *d)
{
    hev_node *ix = hev_cfg_map(c, m, "index_g_per_kg", false);
    hev_node *lim = hev_cfg_map(c, m, "limit_g_per_km", false);
    if (c->err && c->err->status)
        return c->err->status;
    if (ix && lim)
        return hev_cfg_error_at(c, lim, HEV_ERR_KEY,
                                "give index_g_per_kg or limit_g_per_km, not both");
    int unmapped = 0;
    for (int k = 1; k < HEV_SPECIES_COUNT; ++k)
        unmapped += d->has_emission_map[k] ? 0 : 1;
    hev_node *src = ix ? ix : lim;
    if (!src) {
        if (unmapped > 0 && unmapped < HEV_SPECIES_COUNT - 1)
            return hev_cfg_error_at(c, hev_cfg_get(c, m, "map"), HEV_ERR_KEY,
                                    "%d species have no map: give their index_g_per_kg or "
                                    "limit_g_per_km", unmapped);
        return HEV_OK;
    }
    static const char *const sk[] = {"co", "hc", "nox", "pm", "source", "note", NULL};
    hev_status s = hev_cfg_check_keys(c, src, sk);
    if (s != HEV_OK)
        return s;
    double scale = 1.0;
    if (lim) { /* g/km divided by the reference fuel mass per km */
        double l100 = 0.0;
        if ((s = hev_cfg_num(c, m, "reference_fuel_l_per_100km", 1.0, 0.1, 100.0, true, &l100)))
            return s;
        scale = 1.0 / (l100 / 100.0 * d->fuel.density_kg_per_l);
    }
    for (int k = 1; k < HEV_SPECIES_COUNT; ++k) {
        if (d->has_emission_map[k]) {
            hev_node *dup = hev_cfg_get(c, src, species_keys[k]);
            if (dup)
                return hev_cfg_error_at(c, dup, HEV_ERR_KEY,
                                        "%s has a map (emissions.map.%s): give it one way only",
                                        species_keys[k], species_keys[k]);
            continue;
        }
        if ((s = hev_cfg_num(c, src, species_keys[k], scale, 0.0, 1e4, true,
                             &d->emission_index[k])))
            return s;
    }
    return HEV_OK;
}

static hev_status read_emissions(hev_cfg *c, hev_node *root, hev_engine_def *d)
{
    hev_node *m = hev_cfg_map(c, root, "emissions", false);
    if (!m)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    static const char *const keys[] = {"index_g_per_kg", "limit_g_per_km",
                                       "reference_fuel_l_per_100km", "map", "temp_factor",
                                       "source", "note", NULL};
    hev_status s = hev_cfg_check_keys(c, m, keys);
    if (s || (s = read_emission_maps(c, m, d)) || (s = read_emission_index(c, m, d)))
        return s;
    hev_node *tf = hev_cfg_map(c, m, "temp_factor", false);
    if (!tf)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    static const char *const tk[] = {"temp_c", "fuel", "co", "hc", "nox", "pm", "source", "note", NULL};
    if ((s = hev_cfg_check_keys(c, tf, tk)))
        return s;
    double x[HEV_TABLE1D_MAX], y[HEV_TABLE1D_MAX];
    int n = 0;
    if ((s = read_temp_axis(c, tf, x, &n)))
        return s;
    for (int k = 0; k < HEV_SPECIES_COUNT; ++k) {
        if (!hev_cfg_get(c, tf, species_keys[k])) {
            hev_table1d_constant(&d->temp_factor[k], 1.0);
            continue;
        }
        if ((s = read_list_n(c, tf, species_keys[k], n, y)))
            return s;
        for (int i = 0; i < n; ++i)
            if (!(y[i] > 0.0))
                return hev_cfg_error_at(c, hev_cfg_seq_at(hev_cfg_get(c, tf, species_keys[k]), i),
                                        HEV_ERR_VALUE, "a temperature factor must be > 0");
        fill_table(&d->temp_factor[k], n, x, y, 1.0);
    }
    return HEV_OK;
}

static hev_status read_thermal(hev_cfg *c, hev_node *root, hev_engine_def *d)
{
    hev_node *m = hev_cfg_map(c, root, "thermal", false);
    if (!m)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    static const char *const keys[] = {"capacity_kj_per_k", "coolant_fraction", "ua_w_per_k",
                                       "thermostat_c", "source", "note", NULL};
    hev_status s = hev_cfg_check_keys(c, m, keys);
    double tc = d->t_thermostat - HEV_CELSIUS_K;
    if (s || (s = hev_cfg_num(c, m, "capacity_kj_per_k", 1e3, 1e-3, 1e4, false, &d->thermal_capacity)) ||
        (s = hev_cfg_num(c, m, "coolant_fraction", 1.0, 0.0, 1.0, false, &d->coolant_fraction)) ||
        (s = hev_cfg_num(c, m, "ua_w_per_k", 1.0, 0.0, 1e5, false, &d->ua_ambient)) ||
        (s = hev_cfg_num(c, m, "thermostat_c", 1.0, 0.0, 200.0, false, &tc)))
        return s;
    d->t_thermostat = tc + HEV_CELSIUS_K;
    return HEV_OK;
}

static hev_status read_governor(hev_cfg *c, hev_node *root, hev_engine_def *d)
{
    hev_node *m = hev_cfg_map(c, root, "governor", false);
    if (!m)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    static const char *const keys[] = {"kp", "ki", "kd", "sample_time_s", "feedforward",
                                       "source", "note", NULL};
    hev_status s = hev_cfg_check_keys(c, m, keys);
    if (s || (s = hev_cfg_num(c, m, "kp", 1.0, 0.0, 1e6, false, &d->gov_kp)) ||
        (s = hev_cfg_num(c, m, "ki", 1.0, 0.0, 1e6, false, &d->gov_ki)) ||
        (s = hev_cfg_num(c, m, "kd", 1.0, 0.0, 1e6, false, &d->gov_kd)) ||
        (s = hev_cfg_num(c, m, "sample_time_s", 1.0, 1e-6, 10.0, false, &d->gov_ts)) ||
        (s = hev_cfg_bool(c, m, "feedforward", false, &d->gov_feedforward)))
        return s;
    return HEV_OK;
}

/* Closed-throttle torque from the Willans friction: tau = fmep Vd / (4 pi)
** written in the Eq. 3.2 form; breakaway alpha1 d = (30/17.27) alpha2, the
** ratio of the seed's Eq. 3.20 (documented choice). */
static void cct_from_fmep(hev_engine_def *d)
{
    const double k = d->displacement_l * 1e-3 / (4.0 * HEV_PI); /* m^3 / rad */
    const double nmax = d->w_max * HEV_RADS_TO_RPM * 1e-3;      /* krpm */
    const double a2 = d->willans_fmep[0] * k;
    hev_table1d_constant(&d->alpha2, a2);
    hev_table1d_constant(&d->alpha3, d->willans_fmep[1] * k * nmax);
    hev_table1d_constant(&d->alpha4, d->willans_fmep[2] * k * nmax * nmax);
    hev_table1d_constant(&d->alpha1, a2 * (30.0 / 17.27) / d->displacement_l);
}

hev_status hev_engine_def_read(hev_cfg *c, hev_node *root, hev_engine_def *d)
{
    static const char *const keys[] = {
        "kind", "name", "source", "note", "fuel", "displacement_l", "inertia_kg_m2",
        "idle_speed_rpm", "firing_speed_rpm", "stall_speed_rpm", "max_speed_rpm",
        "closed_throttle", "accessories", "accessory_torque_nm", "max_torque", "fuel_model",
        "fuel_map", "willans", "emissions", "thermal", "governor", NULL};
    hev_status s = hev_cfg_check_keys(c, root, keys);
    if (s != HEV_OK)
        return s;
    static const char *const models[] = {"table", "willans", NULL};
    int model = (int)d->fuel_model;
    if ((s = hev_cfg_str(c, root, "name", d->name, sizeof d->name, false)) ||
        (s = read_fuel(c, root, d)) ||
        (s = hev_cfg_num(c, root, "displacement_l", 1.0, 0.01, 100.0, true, &d->displacement_l)) ||
        (s = hev_cfg_num(c, root, "inertia_kg_m2", 1.0, 1e-4, 100.0, true, &d->inertia)) ||
        (s = hev_cfg_num(c, root, "idle_speed_rpm", HEV_RPM_TO_RADS, 1.0, 1e5, true, &d->w_idle)) ||
        (s = hev_cfg_num(c, root, "firing_speed_rpm", HEV_RPM_TO_RADS, 1.0, 1e5, true, &d->w_fire)) ||
        (s = hev_cfg_num(c, root, "stall_speed_rpm", HEV_RPM_TO_RADS, 1.0, 1e5, false, &d->w_stall)) ||
        (s = hev_cfg_num(c, root, "max_speed_rpm", HEV_RPM_TO_RADS, 1.0, 1e5, true, &d->w_max)) ||
        (s = hev_cfg_num(c, root, "accessory_torque_nm", 1.0, 0.0, 1e4, false, &d->access_torque_const)) ||
        (s = hev_cfg_table1d(c, root, "accessories", "speed_rpm", HEV_RPM_TO_RADS, "power_w", 1.0,
                             false, &d->access_power)) ||
        (s = hev_cfg_table1d(c, root, "max_torque", "speed_rpm", HEV_RPM_TO_RADS, "torque_nm", 1.0,
                             true, &d->max_torque)) ||
        (s = hev_cfg_enum(c, root, "fuel_model", models, false, &model)))
        return s;
    d->fuel_model = (hev_fuel_model)model;
    if (d->fuel_model == HEV_FUEL_MODEL_TABLE) {
        if (hev_cfg_get(c, root, "willans"))
            return hev_cfg_error_at(c, hev_cfg_get(c, root, "willans"), HEV_ERR_KEY,
                                    "'willans' needs fuel_model: willans");
        if ((s = read_closed_throttle(c, root, d, true)) || (s = read_fuel_map(c, root, d)))
            return s;
    } else {
        if (hev_cfg_get(c, root, "fuel_map"))
            return hev_cfg_error_at(c, hev_cfg_get(c, root, "fuel_map"), HEV_ERR_KEY,
                                    "'fuel_map' needs fuel_model: table");
        if ((s = read_willans(c, root, d)))
            return s;
        cct_from_fmep(d);
        if ((s = read_closed_throttle(c, root, d, false)))
            return s;
    }
    if ((s = read_emissions(c, root, d)) || (s = read_thermal(c, root, d)) ||
        (s = read_governor(c, root, d)))
        return s;
    /* Cross-field checks, located at the offending key. */
    hev_error e;
    hev_error_clear(&e);
    if (hev_engine_def_validate(d, &e) != HEV_OK) {
        hev_node *at = hev_cfg_node_at(root, e.key);
        return hev_cfg_error_at(c, at ? at : root, e.status, "%s", e.message);
    }
    return HEV_OK;
}

static void init_def(void *def)
{
    *(hev_engine_def *)def = hev_engine_def_default();
}

static hev_status read_any(hev_cfg *c, hev_node *map, void *def)
{
    return hev_engine_def_read(c, map, def);
}

hev_status hev_engine_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "engine", init_def, read_any, sizeof(hev_engine_def));
}

hev_status hev_engine_def_load(const char *path, hev_engine_def *def, hev_error *err)
{
    return hev_def_load_file(path, "engine", init_def, read_any, def, sizeof *def, err);
}
