/*
** chemistry_io.c - reading `kind: chemistry` files (data/chemistries/<name>.yaml,
** format in docs/chemistry.md) and finding a preset by name; the presets' names
** and the pack sizing are in components/chemistry.c.
*/
#define _POSIX_C_SOURCE 200809L
#include "hevsim/chemistry.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "hevsim/io.h"
#include "io/loaders.h"

/* A range: {min: a, max: b} or a single number (min = max). Values * scale. */
static hev_status read_range(hev_cfg *c, hev_node *map, const char *key, double scale,
                             bool required, hev_range *r, bool *present)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (present)
        *present = n != NULL;
    if (!n) {
        if (!required)
            return HEV_OK;
        return hev_cfg_num(c, map, key, 1.0, 0, 0, true, &r->min); /* reports missing */
    }
    if (hev_cfg_is_scalar(n)) {
        double v;
        hev_status s = hev_cfg_node_num(c, n, &v);
        if (s != HEV_OK)
            return s;
        if (v < 0)
            return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "must be >= 0");
        r->min = r->max = v * scale;
        return HEV_OK;
    }
    if (!hev_cfg_is_map(n))
        return hev_cfg_error_at(c, n, HEV_ERR_PARSE, "expected a number or {min: .., max: ..}");
    const char *keys[] = {"min", "max", NULL};
    hev_status s = hev_cfg_check_keys(c, n, keys);
    double lo = 0, hi = 0;
    if (s == HEV_OK)
        s = hev_cfg_num(c, n, "min", 1.0, 0.0, 1e12, true, &lo);
    if (s == HEV_OK)
        s = hev_cfg_num(c, n, "max", 1.0, 0.0, 1e12, true, &hi);
    if (s != HEV_OK)
        return s;
    if (hi < lo)
        return hev_cfg_error_at(c, hev_cfg_get(c, n, "max"), HEV_ERR_VALUE,
                                "max (%g) is below min (%g)", hi, lo);
    r->min = lo * scale;
    r->max = hi * scale;
    return HEV_OK;
}

static hev_status read_cell(hev_cfg *c, hev_node *m, hev_cell_ranges *cr)
{
    const char *keys[] = {"specific_energy_wh_kg", "energy_density_wh_l", "specific_power_w_kg",
                          "power_density_w_l", "round_trip_pct", "self_discharge_pct_month",
                          "cycle_life", "pe_ratio_per_h", "nominal_voltage_v", "note",
                          "source", NULL};
    hev_status s = hev_cfg_check_keys(c, m, keys);
    memset(cr, 0, sizeof *cr);
    if (s == HEV_OK)
        s = read_range(c, m, "specific_energy_wh_kg", 1.0, true, &cr->specific_energy, NULL);
    if (s == HEV_OK)
        s = read_range(c, m, "energy_density_wh_l", 1.0, true, &cr->energy_density, NULL);
    if (s == HEV_OK)
        s = read_range(c, m, "specific_power_w_kg", 1.0, true, &cr->specific_power, NULL);
    if (s == HEV_OK)
        s = read_range(c, m, "power_density_w_l", 1.0, false, &cr->power_density,
                       &cr->has_power_density);
    if (s == HEV_OK)
        s = read_range(c, m, "round_trip_pct", 0.01, true, &cr->round_trip_eff, NULL);
    if (s == HEV_OK)
        s = read_range(c, m, "self_discharge_pct_month", 0.01, true, &cr->self_discharge,
                       NULL);
    if (s == HEV_OK)
        s = read_range(c, m, "cycle_life", 1.0, true, &cr->cycle_life, NULL);
    if (s == HEV_OK)
        s = read_range(c, m, "pe_ratio_per_h", 1.0, false, &cr->pe_ratio, &cr->has_pe_ratio);
    if (s == HEV_OK)
        s = read_range(c, m, "nominal_voltage_v", 1.0, true, &cr->nominal_voltage, NULL);
    if (s == HEV_OK && cr->round_trip_eff.max > 1.0)
        s = hev_cfg_error_at(c, hev_cfg_get(c, m, "round_trip_pct"), HEV_ERR_VALUE,
                             "round-trip efficiency above 100 %%");
    const char *pos[] = {"specific_energy_wh_kg", "specific_power_w_kg", "nominal_voltage_v",
                         NULL};
    const hev_range *pr[] = {&cr->specific_energy, &cr->specific_power, &cr->nominal_voltage};
    for (int i = 0; s == HEV_OK && pos[i]; ++i)
        if (!(pr[i]->min > 0))
            s = hev_cfg_error_at(c, hev_cfg_get(c, m, pos[i]), HEV_ERR_VALUE, "must be > 0");
    return s;
}

hev_status hev_chemistry_read(hev_cfg *c, hev_node *root, hev_chemistry *ch)
{
    memset(ch, 0, sizeof *ch);
    const char *keys[] = {"kind", "name", "description", "source", "cell", "cell_ev",
                          "cathode", "limits", "ocv", NULL};
    hev_status s = hev_cfg_check_keys(c, root, keys);
    if (s == HEV_OK)
        s = hev_cfg_str(c, root, "name", ch->name, sizeof ch->name, true);
    if (s == HEV_OK)
        s = hev_cfg_str(c, root, "description", ch->description, sizeof ch->description,
                        false);
    if (s != HEV_OK)
        return s;
    hev_node *srcn = hev_cfg_get(c, root, "source");
    if (!srcn || !hev_cfg_is_scalar(srcn))
        return hev_cfg_error_at(c, srcn ? srcn : root, HEV_ERR_KEY,
                                "a text 'source:' saying where the numbers come from is required");
    hev_node *m = hev_cfg_map(c, root, "cell", true);
    if (!m)
        return c->err->status;
    if ((s = read_cell(c, m, &ch->cell)) != HEV_OK)
        return s;
    m = hev_cfg_map(c, root, "cell_ev", false);
    if (c->err->status)
        return c->err->status;
    ch->has_ev = m != NULL;
    if (m) {
        if ((s = read_cell(c, m, &ch->cell_ev)) != HEV_OK)
            return s;
    } else {
        ch->cell_ev = ch->cell;
    }
    m = hev_cfg_map(c, root, "cathode", false);
    if (c->err->status)
        return c->err->status;
    ch->has_cathode = m != NULL;
    if (m) {
        const char *ck[] = {"compound", "structure", "potential_v", "specific_capacity_mah_g",
                            "specific_energy_wh_kg", NULL};
        hev_cathode *ca = &ch->cathode;
        if ((s = hev_cfg_check_keys(c, m, ck)) ||
            (s = hev_cfg_str(c, m, "compound", ca->compound, sizeof ca->compound, true)) ||
            (s = hev_cfg_str(c, m, "structure", ca->structure, sizeof ca->structure, true)) ||
            (s = hev_cfg_num(c, m, "potential_v", 1.0, 0.5, 6.0, true, &ca->potential)) ||
            (s = read_range(c, m, "specific_capacity_mah_g", 1.0, true,
                            &ca->specific_capacity, NULL)) ||
            (s = read_range(c, m, "specific_energy_wh_kg", 1.0, true, &ca->specific_energy,
                            NULL)))
            return s;
    }
    m = hev_cfg_map(c, root, "limits", true);
    if (!m)
        return c->err->status;
    const char *lk[] = {"v_min_v", "v_max_v", "source", NULL};
    if ((s = hev_cfg_check_keys(c, m, lk)) ||
        (s = hev_cfg_num(c, m, "v_min_v", 1.0, 0.1, 10.0, true, &ch->v_min)) ||
        (s = hev_cfg_num(c, m, "v_max_v", 1.0, 0.1, 10.0, true, &ch->v_max)))
        return s;
    if (!(ch->v_max > ch->v_min))
        return hev_cfg_error_at(c, hev_cfg_get(c, m, "v_max_v"), HEV_ERR_VALUE,
                                "v_max_v must exceed v_min_v");
    if ((s = hev_cfg_table1d(c, root, "ocv", "soc_pct", 0.01, "voltage_v", 1.0, true,
                             &ch->ocv)) != HEV_OK)
        return s;
    hev_node *ocv = hev_cfg_map(c, root, "ocv", true);
    if (!hev_cfg_get(c, ocv, "source"))
        return hev_cfg_error_at(c, ocv, HEV_ERR_KEY,
                                "ocv needs a source: note (e.g. 'representative, read off "
                                "Fig. 2.13')");
    hev_node *ys = hev_cfg_get(c, ocv, "voltage_v");
    hev_node *xs = hev_cfg_get(c, ocv, "soc_pct");
    if (ch->ocv.x[0] > 1e-12 || ch->ocv.x[ch->ocv.n - 1] < 1.0 - 1e-12)
        return hev_cfg_error_at(c, xs, HEV_ERR_TABLE, "soc_pct must run from 0 to 100");
    for (int i = 0; i < ch->ocv.n; ++i) {
        if (i > 0 && ch->ocv.y[i] < ch->ocv.y[i - 1])
            return hev_cfg_error_at(c, hev_cfg_seq_at(ys, i), HEV_ERR_TABLE,
                                    "OCV must not decrease with SOC (%g after %g)",
                                    ch->ocv.y[i], ch->ocv.y[i - 1]);
        if (ch->ocv.y[i] < ch->v_min || ch->ocv.y[i] > ch->v_max)
            return hev_cfg_error_at(c, hev_cfg_seq_at(ys, i), HEV_ERR_VALUE,
                                    "OCV %g V outside the limits [%g, %g] V", ch->ocv.y[i],
                                    ch->v_min, ch->v_max);
    }
    return HEV_OK;
}

hev_status hev_chemistry_check_file(hev_cfg *c, hev_node *root)
{
    hev_chemistry ch;
    hev_status s = hev_chemistry_read(c, root, &ch);
    hev_error e;
    hev_error_clear(&e);
    if (s == HEV_OK && hev_chemistry_validate(&ch, &e) != HEV_OK)
        s = hev_cfg_error_from(c, root, &e);
    return s; /* what hev_chemistry_load accepts */
}

hev_status hev_chemistry_load(const char *name_or_path, hev_chemistry *chem, hev_error *err)
{
    hev_error_clear(err);
    char path[1024];
    char rel[256];
    bool preset = false;
    for (int i = 0; hev_chemistry_names[i]; ++i)
        if (!strcmp(name_or_path, hev_chemistry_names[i]))
            preset = true;
    if (preset) {
        snprintf(rel, sizeof rel, "chemistries/%s.yaml", name_or_path);
        if (hev_find_data(rel, path, sizeof path) != HEV_OK)
            return hev_error_set(err, HEV_ERR_NOT_FOUND, rel, 0, 0, NULL,
                                 "chemistry preset file not found under data/");
    } else {
        snprintf(path, sizeof path, "%s", name_or_path);
    }
    hev_cfg c;
    hev_status s = hev_cfg_open(&c, path, err);
    if (s != HEV_OK) {
        struct stat sb;
        if (!preset && s == HEV_ERR_IO && stat(name_or_path, &sb) != 0) { /* no such file */
            char list[256] = "";
            size_t n = 0;
            for (int i = 0; hev_chemistry_names[i] && n < sizeof list; ++i) {
                int w = snprintf(list + n, sizeof list - n, "%s%s", i ? ", " : "",
                                 hev_chemistry_names[i]);
                if (w > 0)
                    n += (size_t)w;
            }
            return hev_error_set(err, HEV_ERR_NOT_FOUND, name_or_path, 0, 0, NULL,
                                 "neither a chemistry file nor a preset (%s)", list);
        }
        return s;
    }
    hev_node *root = hev_cfg_root(&c);
    if (!root)
        s = err->status;
    if (s == HEV_OK)
        s = hev_cfg_expect_kind(&c, root, "chemistry");
    if (s == HEV_OK)
        s = hev_chemistry_read(&c, root, chem);
    hev_error e;
    hev_error_clear(&e);
    if (s == HEV_OK && hev_chemistry_validate(chem, &e) != HEV_OK)
        s = hev_cfg_error_from(&c, root, &e);
    hev_cfg_close(&c);
    return s;
}
