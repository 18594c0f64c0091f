/* battery_yaml.c - a battery definition as a battery file (battery_yaml.h). */
#include "hevsim/battery_yaml.h"

#include <string.h>

#include "hevsim/table.h"
#include "hevsim/units.h"
#include "io/yaml_emit.h"

#define N_TABLES 9

/* Adds x to the sorted set v[0..*n) unless it is there; false: full. */
static bool set_add(double *v, int *n, double x)
{
    int i = 0;
    while (i < *n && v[i] < x)
        ++i;
    if (i < *n && v[i] == x)
        return true;
    if (*n == HEV_TABLE2D_MAX)
        return false;
    memmove(v + i + 1, v + i, (size_t)(*n - i) * sizeof *v);
    v[i] = x;
    ++*n;
    return true;
}

typedef struct grid {
    double x[HEV_TABLE2D_MAX], y[HEV_TABLE2D_MAX]; /* SOC (-), temperature (K) */
    int nx, ny;
    hev_oor rule;
} grid;

/* The union of the tables' breakpoints; their one out-of-range rule. */
static hev_status make_grid(const hev_table2d *const *t, grid *g, hev_error *err)
{
    g->nx = g->ny = 0;
    g->rule = t[0]->x_rule;
    for (int k = 0; k < N_TABLES; ++k) {
        if (t[k]->x_rule != g->rule || t[k]->y_rule != g->rule)
            return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "tables.out_of_range",
                                 "the tables' out-of-range rules differ: a battery file "
                                 "has one");
        for (int i = 0; i < t[k]->nx; ++i)
            if (!set_add(g->x, &g->nx, t[k]->x[i]))
                return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "tables.soc_pct",
                                     "more than %d SOC breakpoints in all", HEV_TABLE2D_MAX);
        for (int j = 0; j < t[k]->ny; ++j)
            if (!set_add(g->y, &g->ny, t[k]->y[j]))
                return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, "tables.temp_c",
                                     "more than %d temperatures in all", HEV_TABLE2D_MAX);
    }
    return HEV_OK;
}

/* key: the table on the grid, a flat list for one temperature, else one
** row (over SOC) per temperature, as the reader takes it. */
static void table(hev_yemit *y, struct fy_node *map, const char *key, const hev_table2d *t,
                  const grid *g)
{
    double row[HEV_TABLE2D_MAX * HEV_TABLE2D_MAX];
    for (int j = 0; j < g->ny; ++j)
        for (int i = 0; i < g->nx; ++i)
            row[j * g->nx + i] = hev_table2d_eval(t, g->x[i], g->y[j], 0.0);
    if (g->ny == 1)
        hev_yemit_nums(y, map, key, "%.17g", row, g->nx, 1.0, 0.0);
    else
        hev_yemit_rows(y, map, key, "%.17g", row, g->ny, g->nx, g->nx);
}

/* Two tables equal everywhere on the grid. */
static bool same_on(const hev_table2d *a, const hev_table2d *b, const grid *g)
{
    for (int j = 0; j < g->ny; ++j)
        for (int i = 0; i < g->nx; ++i)
            if (hev_table2d_eval(a, g->x[i], g->y[j], 0.0) !=
                hev_table2d_eval(b, g->x[i], g->y[j], 0.0))
                return false;
    return true;
}

/* A charge/discharge pair: one key when the two are the same. */
static void pair(hev_yemit *y, struct fy_node *map, const char *both, const char *chg,
                 const char *dis, const hev_table2d *c, const hev_table2d *d, const grid *g)
{
    if (same_on(c, d, g)) {
        table(y, map, both, c, g);
    } else {
        table(y, map, chg, c, g);
        table(y, map, dis, d, g);
    }
}

/* The limits, mass and thermal mappings. */
static void scalars(hev_yemit *y, const hev_battery_def *d)
{
    struct fy_node *l = hev_yemit_map(y, NULL, "limits");
    hev_yemit_num(y, l, "v_cell_min_v", "%.17g", d->v_cell_min);
    hev_yemit_num(y, l, "v_cell_max_v", "%.17g", d->v_cell_max);
    hev_yemit_num(y, l, "i_cell_max_chg_a", "%.17g", d->i_cell_max_chg);
    hev_yemit_num(y, l, "i_cell_max_dis_a", "%.17g", d->i_cell_max_dis);
    hev_yemit_num(y, l, "soc_min_pct", "%.17g", d->soc_min * 100.0);
    hev_yemit_num(y, l, "soc_max_pct", "%.17g", d->soc_max * 100.0);
    struct fy_node *m = hev_yemit_map(y, NULL, "mass");
    hev_yemit_num(y, m, "cell_mass_kg", "%.17g", d->cell_mass);
    hev_yemit_num(y, m, "extra_mass_kg", "%.17g", d->extra_mass);
    if (d->cell_volume > 0.0)
        hev_yemit_num(y, m, "cell_volume_l", "%.17g", d->cell_volume * 1e3);
    struct fy_node *t = hev_yemit_map(y, NULL, "thermal");
    hev_yemit_num(y, t, "specific_heat_j_kgk", "%.17g", d->specific_heat);
    hev_yemit_num(y, t, "h_w_k", "%.17g", d->h_bat);
    hev_yemit_num(y, t, "coolant_temp_c", "%.17g", d->t_coolant - HEV_CELSIUS_K);
    hev_yemit_num(y, t, "d_entropy_j_molk", "%.17g", d->d_entropy);
}

hev_status hev_battery_def_write_yaml(const hev_battery_def *d, const char *source, FILE *f,
                                      hev_error *err)
{
    const hev_table2d *const t[N_TABLES] = {&d->v_oc_chg, &d->v_oc_dis, &d->r_ohm_chg,
                                            &d->r_ohm_dis, &d->r_dyn_chg, &d->r_dyn_dis,
                                            &d->c_dyn_chg, &d->c_dyn_dis, &d->eta_chg};
    grid g;
    hev_status s = make_grid(t, &g, err);
    if (s != HEV_OK)
        return s;
    hev_yemit y;
    if (!hev_yemit_begin(&y))
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    hev_yemit_str(&y, NULL, "kind", "battery");
    hev_yemit_str(&y, NULL, "name", d->name[0] ? d->name : "battery");
    hev_yemit_str(&y, NULL, "source", source ? source : "written by hevsim");
    hev_yemit_int(&y, NULL, "n_series", d->n_series);
    hev_yemit_int(&y, NULL, "n_parallel", d->n_parallel);
    hev_yemit_num(&y, NULL, "capacity_ah", "%.17g", d->capacity_ah);
    struct fy_node *m = hev_yemit_map(&y, NULL, "tables");
    hev_yemit_str(&y, m, "level", "cell");
    hev_yemit_nums(&y, m, "soc_pct", "%.17g", g.x, g.nx, 100.0, 0.0);
    hev_yemit_nums(&y, m, "temp_c", "%.17g", g.y, g.ny, 1.0, -HEV_CELSIUS_K);
    hev_yemit_str(&y, m, "out_of_range", g.rule == HEV_OOR_CLAMP ? "clamp" : "extrapolate");
    pair(&y, m, "v_oc_v", "v_oc_chg_v", "v_oc_dis_v", &d->v_oc_chg, &d->v_oc_dis, &g);
    pair(&y, m, "r_ohm_ohm", "r_ohm_chg_ohm", "r_ohm_dis_ohm", &d->r_ohm_chg, &d->r_ohm_dis, &g);
    pair(&y, m, "r_dyn_ohm", "r_dyn_chg_ohm", "r_dyn_dis_ohm", &d->r_dyn_chg, &d->r_dyn_dis, &g);
    pair(&y, m, "c_dyn_f", "c_dyn_chg_f", "c_dyn_dis_f", &d->c_dyn_chg, &d->c_dyn_dis, &g);
    table(&y, m, "coulombic_efficiency", &d->eta_chg, &g);
    scalars(&y, d);
    return hev_yemit_write(&y, f, err);
}
