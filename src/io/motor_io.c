/* motor_io.c - reading `kind: motor` files and inline motor mappings (format in
** docs/motor.md; the model is components/motor.c). */
#include "hevsim/motor.h"

#include "hevsim/units.h"
#include "components/motor_internal.h"
#include "io/loaders.h"

/* Element [i] (and [j] if j >= 0) of a sequence under map.key. */
static hev_node *seq_node(hev_cfg *c, hev_node *map, const char *key, int i, int j)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (n && i >= 0)
        n = hev_cfg_seq_at(n, i);
    if (n && j >= 0)
        n = hev_cfg_seq_at(n, j);
    return n;
}

/* max_torque / max_regen_torque: a table {speed_rpm, torque_nm} or the
** constant-torque/constant-power form {peak_torque_nm, max_power_kw}. */
static hev_status read_envelope(hev_cfg *c, hev_node *map, const char *key, double w_max,
                                bool required, hev_table1d *t)
{
    hev_node *m = hev_cfg_map(c, map, key, required);
    if (!m)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    hev_status s;
    if (hev_cfg_get(c, m, "peak_torque_nm") || hev_cfg_get(c, m, "max_power_kw")) {
        static const char *const keys[] = {"peak_torque_nm", "max_power_kw", "note", "source",
                                           NULL};
        double tp = 0.0, pm = 0.0;
        if ((s = hev_cfg_check_keys(c, m, keys)) ||
            (s = hev_cfg_num(c, m, "peak_torque_nm", 1.0, 1e-6, 1e6, true, &tp)) ||
            (s = hev_cfg_num(c, m, "max_power_kw", HEV_KW, 1e-6, 1e6, true, &pm)))
            return s;
        hev_error e;
        hev_error_clear(&e);
        if (hev_motor_envelope(t, tp, pm, w_max, &e) != HEV_OK)
            return hev_cfg_error_at(c, m, e.status, "%s", e.message);
        return HEV_OK;
    }
    if ((s = hev_cfg_table1d(c, map, key, "speed_rpm", HEV_RPM_TO_RADS, "torque_nm", 1.0, true,
                             t)))
        return s;
    for (int i = 0; i < t->n; ++i) {
        if (t->x[i] < 0.0)
            return hev_cfg_error_at(c, seq_node(c, m, "speed_rpm", i, -1), HEV_ERR_VALUE,
                                    "speed must be >= 0 (the envelope is over |speed|)");
        if (t->y[i] < 0.0)
            return hev_cfg_error_at(c, seq_node(c, m, "torque_nm", i, -1), HEV_ERR_VALUE,
                                    "torque limit must be >= 0 (a magnitude)");
    }
    return HEV_OK;
}

static hev_status read_map(hev_cfg *c, hev_node *map, const char *key, bool required,
                           hev_table2d *t)
{
    hev_node *m = hev_cfg_get(c, map, key);
    if (!m && !required)
        return HEV_OK;
    hev_status s = hev_cfg_table2d(c, map, key, "speed_rpm", HEV_RPM_TO_RADS, "torque_nm", 1.0,
                                   "efficiency_pct", 0.01, required, t);
    if (s != HEV_OK)
        return s;
    if (!(t->x[0] > 0.0))
        return hev_cfg_error_at(c, seq_node(c, m, "speed_rpm", 0, -1), HEV_ERR_TABLE,
                                "speed breakpoints must be > 0 (below the table the fitted "
                                "loss model applies)");
    if (!(t->y[0] > 0.0))
        return hev_cfg_error_at(c, seq_node(c, m, "torque_nm", 0, -1), HEV_ERR_TABLE,
                                "torque breakpoints must be > 0 (magnitudes; below the table "
                                "the fitted loss model applies)");
    for (int i = 0; i < t->nx; ++i)
        for (int j = 0; j < t->ny; ++j) {
            /* the cell's node is looked up only for a message */
            if (t->infeasible[i][j])
                return hev_cfg_error_at(c, seq_node(c, m, "efficiency_pct", i, j),
                                        HEV_ERR_TABLE,
                                        "an efficiency map may not have empty cells");
            if (!(t->z[i][j] > 0.0 && t->z[i][j] <= 1.0))
                return hev_cfg_error_at(c, seq_node(c, m, "efficiency_pct", i, j),
                                        HEV_ERR_VALUE, "efficiency %g %% is outside (0, 100]",
                                        100.0 * t->z[i][j]);
        }
    return HEV_OK;
}

hev_status hev_motor_def_read(hev_cfg *c, hev_node *map, hev_motor_def *def)
{
    static const char *const keys[] = {"kind", "name", "source", "note", "inertia_kgm2",
                                       "max_speed_rpm", "max_torque", "max_regen_torque",
                                       "efficiency", "regen_efficiency", "spin_loss",
                                       "efficiency_floor_pct", NULL};
    static const char *const spin_keys[] = {"static_nm", "viscous_nm_s_per_rad", "coulomb_nm",
                                            "note", "source", NULL};
    hev_status s;
    if (!(def->eta_floor > 0.0 && def->eta_floor < 1.0))
        def->eta_floor = HEV_MOTOR_ETA_FLOOR_DEFAULT; /* a zeroed def from an inline caller */
    if ((s = hev_cfg_check_keys(c, map, keys)) ||
        (s = hev_cfg_str(c, map, "name", def->name, sizeof def->name, false)) ||
        (s = hev_cfg_num(c, map, "inertia_kgm2", 1.0, 0.0, 1e3, true, &def->inertia)) ||
        (s = hev_cfg_num(c, map, "max_speed_rpm", HEV_RPM_TO_RADS, 1.0, 1e6, true,
                         &def->max_speed)) ||
        (s = hev_cfg_num(c, map, "efficiency_floor_pct", 0.01, 0.1, 99.0, false,
                         &def->eta_floor)) ||
        (s = read_envelope(c, map, "max_torque", def->max_speed, true, &def->max_torque)))
        return s;
    def->max_regen_torque = def->max_torque;
    if ((s = read_envelope(c, map, "max_regen_torque", def->max_speed, false,
                           &def->max_regen_torque)) ||
        (s = read_map(c, map, "efficiency", true, &def->eff_motor)))
        return s;
    def->eff_regen = def->eff_motor;
    if ((s = read_map(c, map, "regen_efficiency", false, &def->eff_regen)))
        return s;
    hev_node *sp = hev_cfg_map(c, map, "spin_loss", false);
    if (c->err && c->err->status)
        return c->err->status;
    if (sp && ((s = hev_cfg_check_keys(c, sp, spin_keys)) ||
               (s = hev_cfg_num(c, sp, "static_nm", 1.0, 0.0, 1e4, false, &def->spin_static)) ||
               (s = hev_cfg_num(c, sp, "viscous_nm_s_per_rad", 1.0, 0.0, 1e3, false,
                                &def->spin_viscous)) ||
               (s = hev_cfg_num(c, sp, "coulomb_nm", 1.0, 0.0, 1e4, false,
                                &def->spin_coulomb))))
        return s;
    hev_error e;
    hev_error_clear(&e);
    if ((s = hev_motor_def_prepare(def, &e)) != HEV_OK)
        return hev_cfg_error_at(c, map, s, "%s: %s", e.key, e.message);
    return HEV_OK;
}

static void init_blank(void *def)
{
    *(hev_motor_def *)def = hev_motor_def_blank();
}

static hev_status read_any(hev_cfg *c, hev_node *map, void *def)
{
    return hev_motor_def_read(c, map, def);
}

hev_status hev_motor_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "motor", init_blank, read_any, sizeof(hev_motor_def));
}

hev_status hev_motor_def_load(const char *path, hev_motor_def *def, hev_error *err)
{
    return hev_def_load_file(path, "motor", init_blank, read_any, def, sizeof *def, err);
}
