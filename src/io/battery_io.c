/*
** battery_io.c - reading `kind: battery` files (format in docs/battery.md).
**
** Parameter tables share one SOC axis (soc_pct) and one temperature axis
** (temp_c) and are written as the seed prints Table 3.3: one row per
** temperature, one value per SOC (a single flat list when there is one
** temperature). `level: pack` says the tables hold whole-pack values (as
** Table 3.3 does); they are converted to cell values with n_series/n_parallel.
*/
#include <math.h>
#include <string.h>

#include "hevsim/battery.h"
#include "hevsim/units.h"
#include "io/loaders.h"

/*
** The largest cell value each parameter may take (the bounds the battery's
** validate() applies, checked here so that a bad value is reported at its
** own key and line): V, ohm, ohm, F, and 1 for the coulombic efficiency.
*/
static double cell_max(const char *key)
{
    if (!strncmp(key, "v_oc", 4))
        return 1e4;
    if (!strncmp(key, "r_ohm", 5))
        return 1e3;
    if (!strncmp(key, "r_dyn", 5))
        return 1e6;
    if (!strncmp(key, "c_dyn", 5))
        return 1e9;
    return 1.0;
}

/* Reads table `key` (rows per temperature) into t with the given axes; each
** value times scale (the cell value) in (0, cell_max(key)]. */
static hev_status read_param(hev_cfg *c, hev_node *m, const char *key, const double *soc,
                             int ns, const double *temp, int nt, hev_oor rule, double scale,
                             bool required, bool *found, hev_table2d *t)
{
    const double hi = cell_max(key);
    hev_node *v = hev_cfg_get(c, m, key);
    *found = v != NULL;
    if (!v) {
        if (!required)
            return HEV_OK;
        return hev_cfg_num(c, m, key, 1.0, 0, 0, true, &scale); /* reports "missing" */
    }
    if (!hev_cfg_is_seq(v))
        return hev_cfg_error_at(c, v, HEV_ERR_TABLE,
                                "expected a list of %d values (one per SOC) or %d such rows "
                                "(one per temperature)", ns, nt);
    bool flat = hev_cfg_seq_len(v) > 0 && hev_cfg_is_scalar(hev_cfg_seq_at(v, 0));
    int rows = flat ? 1 : hev_cfg_seq_len(v);
    if (rows != nt)
        return hev_cfg_error_at(c, v, HEV_ERR_TABLE,
                                "%d rows for %d temperature breakpoints (temp_c)", rows, nt);
    memset(t, 0, sizeof *t);
    for (int j = 0; j < nt; ++j) {
        hev_node *row = flat ? v : hev_cfg_seq_at(v, j);
        if (!hev_cfg_is_seq(row) || hev_cfg_seq_len(row) != ns)
            return hev_cfg_error_at(c, row, HEV_ERR_TABLE,
                                    "expected %d values, one per SOC breakpoint (soc_pct)", ns);
        for (int i = 0; i < ns; ++i) {
            hev_node *e = hev_cfg_seq_at(row, i);
            double z;
            hev_status s = hev_cfg_node_num(c, e, &z);
            if (s != HEV_OK)
                return s;
            if (!(z > 0.0) || !isfinite(z))
                return hev_cfg_error_at(c, e, HEV_ERR_VALUE, "%g must be > 0", z);
            if (!(z * scale <= hi) && scale == 1.0)
                return hev_cfg_error_at(c, e, HEV_ERR_VALUE, "%g is outside (0, %g]", z, hi);
            if (!(z * scale <= hi))
                return hev_cfg_error_at(c, e, HEV_ERR_VALUE,
                                        "%g is %g per cell (level: pack), outside (0, %g]", z,
                                        z * scale, hi);
            t->z[i][j] = z * scale;
        }
    }
    t->nx = ns;
    t->ny = nt;
    memcpy(t->x, soc, (size_t)ns * sizeof *soc);
    memcpy(t->y, temp, (size_t)nt * sizeof *temp);
    t->x_rule = t->y_rule = rule;
    return HEV_OK;
}

static hev_status read_axis(hev_cfg *c, hev_node *m, const char *key, double scale,
                            double offset, double lo, double hi, double *x, int *n)
{
    hev_status s = hev_cfg_num_array(c, m, key, scale, HEV_TABLE2D_MAX, true, x, n);
    if (s != HEV_OK)
        return s;
    hev_node *seq = hev_cfg_get(c, m, key);
    if (*n < 1)
        return hev_cfg_error_at(c, seq, HEV_ERR_TABLE, "a table needs at least one breakpoint");
    for (int i = 0; i < *n; ++i) {
        if (x[i] < lo * scale || x[i] > hi * scale)
            return hev_cfg_error_at(c, hev_cfg_seq_at(seq, i), HEV_ERR_VALUE,
                                    "%g is outside [%g, %g]", x[i] / scale, lo, hi);
        if (i > 0 && !(x[i] > x[i - 1]))
            return hev_cfg_error_at(c, hev_cfg_seq_at(seq, i), HEV_ERR_TABLE,
                                    "breakpoints must be strictly increasing (%g after %g)",
                                    x[i] / scale, x[i - 1] / scale);
    }
    for (int i = 0; i < *n; ++i)
        x[i] += offset;
    return HEV_OK;
}

/* A pair key_chg/key_dis, or one key for both. */
static hev_status read_pair(hev_cfg *c, hev_node *m, const char *both, const char *chg,
                            const char *dis, const double *soc, int ns, const double *temp,
                            int nt, hev_oor rule, double scale, hev_table2d *tc, hev_table2d *td)
{
    bool fb = false, fc = false, fd = false;
    hev_status s;
    if ((s = read_param(c, m, both, soc, ns, temp, nt, rule, scale, false, &fb, tc)))
        return s;
    if (fb) {
        *td = *tc;
        if (hev_cfg_get(c, m, chg) || hev_cfg_get(c, m, dis))
            return hev_cfg_error_at(c, hev_cfg_get(c, m, both), HEV_ERR_KEY,
                                    "give either '%s' or '%s' and '%s', not both", both, chg, dis);
        return HEV_OK;
    }
    if ((s = read_param(c, m, chg, soc, ns, temp, nt, rule, scale, true, &fc, tc)) ||
        (s = read_param(c, m, dis, soc, ns, temp, nt, rule, scale, true, &fd, td)))
        return s;
    return HEV_OK;
}

static const char *const level_names[] = {"cell", "pack", NULL};
static const char *const oor_names[] = {"clamp", "extrapolate", NULL};

/*
** The `tables:` mapping: one SOC axis and one temperature axis, the
** parameter tables on them (pairs charge/discharge or one for both;
** `level: pack` converts to cell values) and the coulombic efficiency.
*/
static hev_status read_tables(hev_cfg *c, hev_node *map, hev_battery_def *d)
{
    hev_node *t = hev_cfg_map(c, map, "tables", true);
    if (!t)
        return c->err->status;
    static const char *const tkeys[] = {
        "level", "soc_pct", "temp_c", "out_of_range", "note", "source", "v_oc_v", "v_oc_chg_v",
        "v_oc_dis_v", "r_ohm_ohm", "r_ohm_chg_ohm", "r_ohm_dis_ohm", "r_dyn_ohm", "r_dyn_chg_ohm",
        "r_dyn_dis_ohm", "c_dyn_f", "c_dyn_chg_f", "c_dyn_dis_f", "coulombic_efficiency", NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, t, tkeys)))
        return s;
    int level = 0, rule = 0, ns = 0, nt = 0;
    double soc[HEV_TABLE2D_MAX], temp[HEV_TABLE2D_MAX];
    if ((s = hev_cfg_enum(c, t, "level", level_names, false, &level)) ||
        (s = hev_cfg_enum(c, t, "out_of_range", oor_names, false, &rule)) ||
        (s = read_axis(c, t, "soc_pct", 0.01, 0.0, 0.0, 100.0, soc, &ns)) ||
        (s = read_axis(c, t, "temp_c", 1.0, HEV_CELSIUS_K, -273.15, 1000.0, temp, &nt)))
        return s;
    /* level: pack -> cell values: V / n_s, R * n_p / n_s, C * n_s / n_p. */
    const double ks = level == 1 ? (double)d->n_series : 1.0;
    const double kp = level == 1 ? (double)d->n_parallel : 1.0;
    const hev_oor r = (hev_oor)rule;
    if ((s = read_pair(c, t, "v_oc_v", "v_oc_chg_v", "v_oc_dis_v", soc, ns, temp, nt, r,
                       1.0 / ks, &d->v_oc_chg, &d->v_oc_dis)) ||
        (s = read_pair(c, t, "r_ohm_ohm", "r_ohm_chg_ohm", "r_ohm_dis_ohm", soc, ns, temp, nt, r,
                       kp / ks, &d->r_ohm_chg, &d->r_ohm_dis)) ||
        (s = read_pair(c, t, "r_dyn_ohm", "r_dyn_chg_ohm", "r_dyn_dis_ohm", soc, ns, temp, nt, r,
                       kp / ks, &d->r_dyn_chg, &d->r_dyn_dis)) ||
        (s = read_pair(c, t, "c_dyn_f", "c_dyn_chg_f", "c_dyn_dis_f", soc, ns, temp, nt, r,
                       ks / kp, &d->c_dyn_chg, &d->c_dyn_dis)))
        return s;
    hev_node *eta = hev_cfg_get(c, t, "coulombic_efficiency");
    if (eta && hev_cfg_is_scalar(eta)) {
        double e = 1.0;
        if ((s = hev_cfg_num(c, t, "coulombic_efficiency", 1.0, 1e-6, 1.0, true, &e)))
            return s;
        hev_table2d_constant(&d->eta_chg, e);
    } else if (eta) {
        bool f;
        if ((s = read_param(c, t, "coulombic_efficiency", soc, ns, temp, nt, r, 1.0, true, &f,
                            &d->eta_chg)))
            return s;
        for (int i = 0; i < ns; ++i)
            for (int j = 0; j < nt; ++j)
                if (d->eta_chg.z[i][j] > 1.0)
                    return hev_cfg_error_at(c, eta, HEV_ERR_VALUE,
                                            "coulombic efficiency %g is above 1",
                                            d->eta_chg.z[i][j]);
    }
    return HEV_OK;
}

/* The optional `limits:` mapping, per cell. */
static hev_status read_limits(hev_cfg *c, hev_node *map, hev_battery_def *d)
{
    hev_node *l = hev_cfg_map(c, map, "limits", false);
    if (c->err->status)
        return c->err->status;
    if (!l)
        return HEV_OK;
    static const char *const lkeys[] = {"v_cell_min_v", "v_cell_max_v", "i_cell_max_chg_a",
                                        "i_cell_max_dis_a", "soc_min_pct", "soc_max_pct",
                                        "note", NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, l, lkeys)) ||
        (s = hev_cfg_num(c, l, "v_cell_min_v", 1.0, 0.0, 1e3, false, &d->v_cell_min)) ||
        (s = hev_cfg_num(c, l, "v_cell_max_v", 1.0, 0.0, 1e3, false, &d->v_cell_max)) ||
        (s = hev_cfg_num(c, l, "i_cell_max_chg_a", 1.0, 1e-9, 1e6, false, &d->i_cell_max_chg)) ||
        (s = hev_cfg_num(c, l, "i_cell_max_dis_a", 1.0, 1e-9, 1e6, false, &d->i_cell_max_dis)) ||
        (s = hev_cfg_num(c, l, "soc_min_pct", 0.01, 0.0, 100.0, false, &d->soc_min)) ||
        (s = hev_cfg_num(c, l, "soc_max_pct", 0.01, 0.0, 100.0, false, &d->soc_max)))
        return s;
    if (!(d->v_cell_max > d->v_cell_min))
        return hev_store_order_error(c, l, "v_cell_max_v", "v_cell_max_v must exceed v_cell_min_v");
    if (!(d->soc_max > d->soc_min))
        return hev_store_order_error(c, l, "soc_max_pct", "soc_max_pct must exceed soc_min_pct");
    return HEV_OK;
}

/* The optional `mass:` mapping: cell mass and volume, the rest of the pack. */
static hev_status read_mass(hev_cfg *c, hev_node *map, hev_battery_def *d)
{
    hev_node *m = hev_cfg_map(c, map, "mass", false);
    if (c->err->status)
        return c->err->status;
    if (!m)
        return HEV_OK;
    static const char *const mkeys[] = {"cell_mass_kg", "extra_mass_kg", "cell_volume_l",
                                        "note", NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, m, mkeys)) ||
        (s = hev_cfg_num(c, m, "cell_mass_kg", 1.0, 1e-9, 1e6, false, &d->cell_mass)) ||
        (s = hev_cfg_num(c, m, "extra_mass_kg", 1.0, 0.0, 1e6, false, &d->extra_mass)) ||
        (s = hev_cfg_num(c, m, "cell_volume_l", 1e-3, 0.0, 1e6, false, &d->cell_volume)))
        return s;
    return HEV_OK;
}

/* The cell counts and capacity, then the tables, limits, mass and thermal
** mappings, in that order (the tables need the counts for `level: pack`). */
hev_status hev_battery_def_read(hev_cfg *c, hev_node *map, hev_battery_def *d)
{
    static const char *const keys[] = {
        "kind", "name", "source", "note", "n_series", "n_parallel", "capacity_ah",
        "tables", "limits", "mass", "thermal", NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, map, keys)))
        return s;
    hev_cfg_str(c, map, "name", d->name, sizeof d->name, false);
    if ((s = hev_cfg_int(c, map, "n_series", 1, 100000, true, &d->n_series)) ||
        (s = hev_cfg_int(c, map, "n_parallel", 1, 100000, true, &d->n_parallel)) ||
        (s = hev_cfg_num(c, map, "capacity_ah", 1.0, 1e-9, 1e6, true, &d->capacity_ah)))
        return s;
    if ((s = read_tables(c, map, d)) || (s = read_limits(c, map, d)) ||
        (s = read_mass(c, map, d)))
        return s;
    return hev_store_thermal_read(c, map, &d->specific_heat, &d->h_bat, &d->t_coolant,
                                  &d->d_entropy);
}

static void init_def(void *def)
{
    *(hev_battery_def *)def = hev_battery_def_default();
}

/* Reads and validates (validate() names the field; loaders add the file). */
static hev_status read_valid(hev_cfg *c, hev_node *map, void *def)
{
    hev_status s = hev_battery_def_read(c, map, def);
    if (s != HEV_OK)
        return s;
    hev_error e;
    hev_error_clear(&e);
    return hev_battery_def_validate(def, &e) == HEV_OK ? HEV_OK : hev_cfg_error_from(c, map, &e);
}

/* `hevsim check` entry for kind: battery. */
hev_status hev_battery_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "battery", init_def, read_valid, sizeof(hev_battery_def));
}

hev_status hev_battery_def_load(const char *path, hev_battery_def *def, hev_error *err)
{
    return hev_def_load_file(path, "battery", init_def, read_valid, def, sizeof *def, err);
}
