/*
** store_io.c - reading energy stores: `kind: ultracap` files, a battery or
** ultracap mapping inline in a vehicle file (hev_store_read) or a file of
** either kind (hev_store_load), and the pieces both store readers share
** (the `thermal:` mapping, ordering errors). Formats: docs/ultracap.md,
** docs/battery.md; the battery's own tables are read in battery_io.c.
*/
#include "hevsim/store.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/io.h"
#include "hevsim/units.h"
#include "io/loaders.h"

/* ---- shared by the battery and ultracap readers ---------------------------- */

/*
** One `thermal:` mapping for both stores (loaders.h); the coolant temperature
** goes through degC and back (t - K + K), as both readers always did, so an
** absent key leaves the same value they left.
*/
hev_status hev_store_thermal_read(hev_cfg *c, hev_node *map, double *specific_heat, double *h,
                                  double *t_coolant, double *d_entropy)
{
    static const char *const keys[] = {"specific_heat_j_kgk", "h_w_k", "coolant_temp_c", "note",
                                       NULL};
    static const char *const keys_entropy[] = {"specific_heat_j_kgk", "h_w_k", "coolant_temp_c",
                                               "d_entropy_j_molk", "note", NULL};
    hev_node *th = hev_cfg_map(c, map, "thermal", false);
    if (c->err->status)
        return c->err->status;
    if (!th)
        return HEV_OK;
    double tc = *t_coolant - HEV_CELSIUS_K;
    hev_status s;
    if ((s = hev_cfg_check_keys(c, th, d_entropy ? keys_entropy : keys)) ||
        (s = hev_cfg_num(c, th, "specific_heat_j_kgk", 1.0, 1e-6, 1e6, false, specific_heat)) ||
        (s = hev_cfg_num(c, th, "h_w_k", 1.0, 0.0, 1e9, false, h)) ||
        (s = hev_cfg_num(c, th, "coolant_temp_c", 1.0, -273.0, 1000.0, false, &tc)) ||
        (d_entropy &&
         (s = hev_cfg_num(c, th, "d_entropy_j_molk", 1.0, -1e4, 1e4, false, d_entropy))))
        return s;
    *t_coolant = tc + HEV_CELSIUS_K;
    return HEV_OK;
}

hev_status hev_store_order_error(hev_cfg *c, hev_node *map, const char *key, const char *what)
{
    hev_node *n = hev_cfg_get(c, map, key);
    return hev_cfg_error_at(c, n ? n : map, HEV_ERR_VALUE, "%s", what);
}

/* ---- ultracap (kind: ultracap) ----------------------------------------------- */

hev_status hev_ultracap_def_read(hev_cfg *c, hev_node *map, hev_ultracap_def *d)
{
    static const char *const keys[] = {"kind", "name", "source", "note", "cell", "pack",
                                       "thermal", NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, map, keys)))
        return s;
    hev_cfg_str(c, map, "name", d->name, sizeof d->name, false);
    hev_node *cell = hev_cfg_map(c, map, "cell", true);
    if (!cell)
        return c->err->status;
    static const char *const ckeys[] = {"capacitance_f", "esr_mohm", "leakage_current_ma",
                                        "leakage_resistance_ohm", "v_rated_v", "v_min_v",
                                        "i_max_a", "mass_kg", "volume_l", "note", NULL};
    if ((s = hev_cfg_check_keys(c, cell, ckeys)) ||
        (s = hev_cfg_num(c, cell, "capacitance_f", 1.0, 1e-12, 1e9, true, &d->capacitance)) ||
        (s = hev_cfg_num(c, cell, "esr_mohm", 1e-3, 1e-9, 1e9, true, &d->esr)) ||
        (s = hev_cfg_num(c, cell, "v_rated_v", 1.0, 1e-6, 1e4, true, &d->v_cell_max)) ||
        (s = hev_cfg_num(c, cell, "v_min_v", 1.0, 0.0, 1e4, false, &d->v_cell_min)) ||
        (s = hev_cfg_num(c, cell, "i_max_a", 1.0, 1e-9, 1e9, true, &d->i_cell_max)) ||
        (s = hev_cfg_num(c, cell, "mass_kg", 1.0, 1e-9, 1e6, true, &d->cell_mass)) ||
        (s = hev_cfg_num(c, cell, "volume_l", 1e-3, 0.0, 1e6, false, &d->cell_volume)))
        return s;
    hev_node *lr = hev_cfg_get(c, cell, "leakage_resistance_ohm");
    hev_node *lc = hev_cfg_get(c, cell, "leakage_current_ma");
    if (lr && lc)
        return hev_cfg_error_at(c, lr, HEV_ERR_KEY,
                                "give leakage_resistance_ohm or leakage_current_ma, not both");
    if (lr) {
        if ((s = hev_cfg_num(c, cell, "leakage_resistance_ohm", 1.0, 1e-9, 1e15, true,
                             &d->r_leak)))
            return s;
    } else if (lc) {
        double ma = 0;
        if ((s = hev_cfg_num(c, cell, "leakage_current_ma", 1e-3, 1e-12, 1e9, true, &ma)))
            return s;
        d->r_leak = d->v_cell_max / ma; /* leakage current quoted at the rated voltage */
    }
    if (!(d->v_cell_max > d->v_cell_min))
        return hev_store_order_error(c, cell, "v_min_v", "v_min_v must be below v_rated_v");
    hev_node *pk = hev_cfg_map(c, map, "pack", true);
    if (!pk)
        return c->err->status;
    static const char *const pkeys[] = {"n_series", "n_parallel", "extra_mass_kg", "note", NULL};
    if ((s = hev_cfg_check_keys(c, pk, pkeys)) ||
        (s = hev_cfg_int(c, pk, "n_series", 1, 100000, true, &d->n_series)) ||
        (s = hev_cfg_int(c, pk, "n_parallel", 1, 100000, true, &d->n_parallel)) ||
        (s = hev_cfg_num(c, pk, "extra_mass_kg", 1.0, 0.0, 1e6, false, &d->extra_mass)))
        return s;
    return hev_store_thermal_read(c, map, &d->specific_heat, &d->h_cool, &d->t_coolant, NULL);
}

static void init_def(void *def)
{
    *(hev_ultracap_def *)def = hev_ultracap_def_default();
}

/* Reads and validates (validate() names the field; loaders add the file). */
static hev_status read_valid(hev_cfg *c, hev_node *map, void *def)
{
    hev_status s = hev_ultracap_def_read(c, map, def);
    if (s != HEV_OK)
        return s;
    hev_error e;
    hev_error_clear(&e);
    return hev_ultracap_def_validate(def, &e) == HEV_OK ? HEV_OK : hev_cfg_error_from(c, map, &e);
}

/* `hevsim check` entry for kind: ultracap. */
hev_status hev_ultracap_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "ultracap", init_def, read_valid, sizeof(hev_ultracap_def));
}

hev_status hev_ultracap_def_load(const char *path, hev_ultracap_def *def, hev_error *err)
{
    return hev_def_load_file(path, "ultracap", init_def, read_valid, def, sizeof *def, err);
}

/* ---- either store ----------------------------------------------------------- */

/* Reads a battery or ultracap mapping; the state starts at SOC 0.5 and the
** coolant temperature (the vehicle sets its own initial state). */
hev_status hev_store_read(hev_cfg *c, hev_node *map, hev_store *s)
{
    char kind[64] = "";
    hev_status st = hev_cfg_str(c, map, "kind", kind, sizeof kind, true);
    if (st != HEV_OK)
        return st;
    if (!strcmp(kind, "battery")) {
        hev_battery_def d = hev_battery_def_default();
        if ((st = hev_battery_def_read(c, map, &d)))
            return st;
        hev_store_init_battery(s, &d, 0.5, d.t_coolant);
    } else if (!strcmp(kind, "ultracap")) {
        hev_ultracap_def d = hev_ultracap_def_default();
        if ((st = hev_ultracap_def_read(c, map, &d)))
            return st;
        hev_store_init_ultracap(s, &d, 0.5, d.t_coolant);
    } else {
        return hev_cfg_error_at(c, hev_cfg_get(c, map, "kind"), HEV_ERR_VALUE,
                                "expected kind 'battery' or 'ultracap', found '%s'", kind);
    }
    hev_error e;
    hev_error_clear(&e);
    return hev_store_validate(s, &e) == HEV_OK ? HEV_OK : hev_cfg_error_from(c, map, &e);
}

hev_status hev_store_load(const char *path, hev_store *s, double soc, double temperature,
                          hev_error *err)
{
    hev_cfg c;
    hev_error_clear(err);
    char full[1024];
    if (hev_find_data(path, full, sizeof full) != HEV_OK)
        snprintf(full, sizeof full, "%s", path);
    hev_status st = hev_cfg_open(&c, full, err);
    if (st != HEV_OK)
        return st;
    hev_node *root = hev_cfg_root(&c);
    if (!root) {
        hev_cfg_close(&c);
        return err->status;
    }
    hev_store *tmp = malloc(sizeof *tmp);
    if (!tmp) {
        hev_cfg_close(&c);
        return HEV_ERR_NOMEM;
    }
    st = hev_store_read(&c, root, tmp);
    if (st == HEV_OK) {
        if (tmp->kind == HEV_STORE_BATTERY)
            tmp->state.battery = hev_battery_state_init(soc, temperature);
        else
            tmp->state.ultracap = hev_ultracap_state_at_soc(&tmp->def.ultracap, soc, temperature);
        *s = *tmp;
    }
    free(tmp);
    hev_cfg_close(&c);
    return st;
}
