/*
** transmission_io.c - reading the transmission files: `kind: planetary`,
** `torque_converter`, `gearbox`, `shift` and `ecvt` (formats in
** docs/transmission.md and docs/ecvt.md; the models are in driveline/).
** Each reader reads a mapping (file root or inline), range-checking every
** value where it is read, then runs the def's validate() and locates its
** message at the key it names.
*/
#include "hevsim/ecvt.h"
#include "hevsim/gearbox.h"
#include "hevsim/planetary.h"
#include "hevsim/shift.h"
#include "hevsim/torque_converter.h"
#include "hevsim/units.h"
#include "io/loaders.h"

/* A validate() status s as the reader's result: HEV_OK, or its error e
** located at the key it names inside map (hev_cfg_error_from). */
static hev_status validated(hev_cfg *c, hev_node *map, hev_status s, const hev_error *e)
{
    return s == HEV_OK ? HEV_OK : hev_cfg_error_from(c, map, e);
}

/* ---- planetary gear set (kind: planetary) ------------------------------ */

hev_status hev_planetary_def_read(hev_cfg *c, hev_node *map, hev_planetary_def *d)
{
    static const char *const keys[] = {"kind", "name", "source", "note", "n_sun", "n_ring",
                                       "mesh_efficiency", "j_sun_kgm2", "j_carrier_kgm2",
                                       "j_ring_kgm2", "v_still_mps", NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, map, keys)) ||
        (s = hev_cfg_num(c, map, "n_sun", 1.0, 1.0, 1e4, true, &d->n_sun)) ||
        (s = hev_cfg_num(c, map, "n_ring", 1.0, 1.0, 1e4, true, &d->n_ring)) ||
        (s = hev_cfg_num(c, map, "mesh_efficiency", 1.0, 0.01, 1.0, false, &d->mesh_eff)) ||
        (s = hev_cfg_num(c, map, "j_sun_kgm2", 1.0, 0.0, 1e3, false, &d->j_sun)) ||
        (s = hev_cfg_num(c, map, "j_carrier_kgm2", 1.0, 0.0, 1e3, false, &d->j_carrier)) ||
        (s = hev_cfg_num(c, map, "j_ring_kgm2", 1.0, 0.0, 1e3, false, &d->j_ring)) ||
        (s = hev_cfg_num(c, map, "v_still_mps", 1.0, 1e-6, 10.0, false, &d->v_still)))
        return s;
    hev_error e;
    hev_error_clear(&e);
    return validated(c, map, hev_planetary_def_validate(d, &e), &e);
}

static void init_planetary(void *def)
{
    *(hev_planetary_def *)def = hev_planetary_def_default();
}

static hev_status read_planetary(hev_cfg *c, hev_node *map, void *def)
{
    return hev_planetary_def_read(c, map, def);
}

hev_status hev_planetary_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "planetary", init_planetary, read_planetary,
                         sizeof(hev_planetary_def));
}

hev_status hev_planetary_def_load(const char *path, hev_planetary_def *def, hev_error *err)
{
    return hev_def_load_file(path, "planetary", init_planetary, read_planetary, def, sizeof *def,
                             err);
}

/* ---- torque converter (kind: torque_converter) ------------------------- */

hev_status hev_tc_def_read(hev_cfg *c, hev_node *map, hev_tc_def *d)
{
    static const char *const keys[] = {"kind", "name", "source", "note", "torque_ratio",
                                       "k_factor", "efficiency", "slip_rate_limit_rad_s2",
                                       "coasting_speed_rpm", "inertia_kgm2",
                                       "locked_efficiency", NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, map, keys)) ||
        (s = hev_cfg_table1d(c, map, "torque_ratio", "speed_ratio", 1.0, "ratio", 1.0, true,
                             &d->torque_ratio)) ||
        (s = hev_cfg_table1d(c, map, "k_factor", "speed_ratio", 1.0, "rpm_per_sqrt_nm",
                             HEV_RPM_TO_RADS, true, &d->k_factor)) ||
        (s = hev_cfg_table1d(c, map, "efficiency", "speed_ratio", 1.0, "factor", 1.0, false,
                             &d->eta)) ||
        (s = hev_cfg_num(c, map, "slip_rate_limit_rad_s2", 1.0, 1e-6, 1e6, false, &d->k_w)) ||
        (s = hev_cfg_num(c, map, "coasting_speed_rpm", HEV_RPM_TO_RADS, 0.0, 1e5, false,
                         &d->w_coast)) ||
        (s = hev_cfg_num(c, map, "inertia_kgm2", 1.0, 0.0, 1e3, false, &d->j_tc)) ||
        (s = hev_cfg_num(c, map, "locked_efficiency", 1.0, 0.01, 1.0, false, &d->eta_locked)))
        return s;
    hev_error e;
    hev_error_clear(&e);
    return validated(c, map, hev_tc_def_validate(d, &e), &e);
}

static void init_tc(void *def)
{
    *(hev_tc_def *)def = hev_tc_def_default();
}

static hev_status read_tc(hev_cfg *c, hev_node *map, void *def)
{
    return hev_tc_def_read(c, map, def);
}

hev_status hev_tc_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "torque_converter", init_tc, read_tc, sizeof(hev_tc_def));
}

hev_status hev_tc_def_load(const char *path, hev_tc_def *def, hev_error *err)
{
    return hev_def_load_file(path, "torque_converter", init_tc, read_tc, def, sizeof *def, err);
}

/* ---- gearbox (kind: gearbox) ------------------------------------------- */

hev_status hev_gearbox_def_read(hev_cfg *c, hev_node *map, hev_gearbox_def *d)
{
    static const char *const keys[] = {"kind", "name", "source", "note", "ratios",
                                       "efficiencies", "reverse_ratio", "reverse_efficiency",
                                       "inertia_kgm2", NULL};
    hev_status s;
    int n = 0, ne = 0;
    double r[HEV_GEARBOX_MAX_GEARS], e[HEV_GEARBOX_MAX_GEARS];
    if ((s = hev_cfg_check_keys(c, map, keys)) ||
        (s = hev_cfg_num_array(c, map, "ratios", 1.0, HEV_GEARBOX_MAX_GEARS, true, r, &n)))
        return s;
    hev_node *en = hev_cfg_get(c, map, "efficiencies");
    if (en) {
        if ((s = hev_cfg_num_array(c, map, "efficiencies", 1.0, HEV_GEARBOX_MAX_GEARS, true, e,
                                   &ne)))
            return s;
        if (ne != n)
            return hev_cfg_error_at(c, en, HEV_ERR_VALUE, "%d efficiencies for %d gears", ne,
                                    n);
    } else {
        for (int i = 0; i < n; ++i)
            e[i] = 1.0;
    }
    d->n_gears = n;
    for (int i = 0; i < n; ++i) {
        d->ratio[i] = r[i];
        d->eta[i] = e[i];
    }
    if ((s = hev_cfg_num(c, map, "reverse_ratio", 1.0, 0.0, 100.0, false, &d->reverse_ratio)) ||
        (s = hev_cfg_num(c, map, "reverse_efficiency", 1.0, 0.01, 1.0, false,
                         &d->reverse_eta)) ||
        (s = hev_cfg_num(c, map, "inertia_kgm2", 1.0, 0.0, 1e3, false, &d->j_gear)))
        return s;
    hev_error err;
    hev_error_clear(&err);
    return validated(c, map, hev_gearbox_def_validate(d, &err), &err);
}

static void init_gearbox(void *def)
{
    *(hev_gearbox_def *)def = hev_gearbox_def_default();
}

static hev_status read_gearbox(hev_cfg *c, hev_node *map, void *def)
{
    return hev_gearbox_def_read(c, map, def);
}

hev_status hev_gearbox_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "gearbox", init_gearbox, read_gearbox, sizeof(hev_gearbox_def));
}

hev_status hev_gearbox_def_load(const char *path, hev_gearbox_def *def, hev_error *err)
{
    return hev_def_load_file(path, "gearbox", init_gearbox, read_gearbox, def, sizeof *def, err);
}

/* ---- shift controller (kind: shift) ------------------------------------ */

hev_status hev_shift_def_read(hev_cfg *c, hev_node *map, hev_shift_def *d)
{
    static const char *const keys[] = {"kind", "name", "source", "note", "gearbox",
                                       "upshift_load_fraction", "downshift_load_fraction",
                                       "shift_time_s", "min_time_in_gear_s",
                                       "upshift_min_speed_rpm", "downshift_speed_rpm",
                                       "max_input_speed_rpm", "standstill_speed_rpm",
                                       "lockup_max_accel_rad_s2", "lockup_min_speed_rpm", NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, map, keys)))
        return s;
    hev_node *g = hev_cfg_get(c, map, "gearbox");
    if (g) {
        hev_gearbox_def gb = hev_gearbox_def_default();
        if (hev_cfg_is_map(g)) {
            if ((s = hev_gearbox_def_read(c, g, &gb)))
                return s;
        } else {
            char name[512], path[1100];
            hev_error e;
            if ((s = hev_cfg_str(c, map, "gearbox", name, sizeof name, true)) ||
                (s = hev_cfg_find_ref(c, g, name, path, sizeof path)))
                return s;
            if (hev_gearbox_def_load(path, &gb, &e) != HEV_OK) {
                char msg[1600];
                hev_error_format(&e, msg, sizeof msg);
                return hev_cfg_error_at(c, g, e.status, "%s", msg);
            }
        }
        hev_shift_def_set_gearbox(d, &gb);
    }
    if ((s = hev_cfg_num(c, map, "upshift_load_fraction", 1.0, 0.0, 1.0, false, &d->l_up_f)) ||
        (s = hev_cfg_num(c, map, "downshift_load_fraction", 1.0, 0.0, 1.0, false,
                         &d->l_dn_f)) ||
        (s = hev_cfg_num(c, map, "shift_time_s", 1.0, 0.0, 10.0, false, &d->t_gsh)) ||
        (s = hev_cfg_num(c, map, "min_time_in_gear_s", 1.0, 0.0, 100.0, false,
                         &d->t_min_gear)) ||
        (s = hev_cfg_num(c, map, "upshift_min_speed_rpm", HEV_RPM_TO_RADS, 1.0, 1e5, false,
                         &d->w_up_min)) ||
        (s = hev_cfg_num(c, map, "downshift_speed_rpm", HEV_RPM_TO_RADS, 1.0, 1e5, false,
                         &d->w_dn_min)) ||
        (s = hev_cfg_num(c, map, "max_input_speed_rpm", HEV_RPM_TO_RADS, 1.0, 1e5, false,
                         &d->w_in_max)) ||
        (s = hev_cfg_num(c, map, "standstill_speed_rpm", HEV_RPM_TO_RADS, 0.0, 1e4, false,
                         &d->w_out_still)) ||
        (s = hev_cfg_num(c, map, "lockup_max_accel_rad_s2", 1.0, 0.0, 1e6, false,
                         &d->a_lock_max)) ||
        (s = hev_cfg_num(c, map, "lockup_min_speed_rpm", HEV_RPM_TO_RADS, 0.0, 1e5, false,
                         &d->w_lock_min)))
        return s;
    hev_error e;
    hev_error_clear(&e);
    return validated(c, map, hev_shift_def_validate(d, &e), &e);
}

static void init_shift(void *def)
{
    *(hev_shift_def *)def = hev_shift_def_default();
}

static hev_status read_shift(hev_cfg *c, hev_node *map, void *def)
{
    return hev_shift_def_read(c, map, def);
}

hev_status hev_shift_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "shift", init_shift, read_shift, sizeof(hev_shift_def));
}

hev_status hev_shift_def_load(const char *path, hev_shift_def *def, hev_error *err)
{
    return hev_def_load_file(path, "shift", init_shift, read_shift, def, sizeof *def, err);
}

/* ---- one-mode ECVT (kind: ecvt) ---------------------------------------- */

hev_status hev_ecvt_def_read(hev_cfg *c, hev_node *map, hev_ecvt_def *d)
{
    static const char *const keys[] = {"kind", "name", "source", "note", "n_sun", "n_ring",
                                       "final_drive_ratio", "final_drive_efficiency",
                                       "mg2_ratio", "wheel_radius_m", "standstill_rad_s",
                                       NULL};
    hev_status s;
    if ((s = hev_cfg_check_keys(c, map, keys)) ||
        (s = hev_cfg_num(c, map, "n_sun", 1.0, 1.0, 1e4, true, &d->n_sun)) ||
        (s = hev_cfg_num(c, map, "n_ring", 1.0, 1.0, 1e4, true, &d->n_ring)) ||
        (s = hev_cfg_num(c, map, "final_drive_ratio", 1.0, 0.01, 100.0, true, &d->fd_ratio)) ||
        (s = hev_cfg_num(c, map, "final_drive_efficiency", 1.0, 0.01, 1.0, false,
                         &d->fd_eta)) ||
        (s = hev_cfg_num(c, map, "mg2_ratio", 1.0, 0.01, 100.0, false, &d->mg2_ratio)) ||
        (s = hev_cfg_num(c, map, "wheel_radius_m", 1.0, 0.05, 5.0, false, &d->wheel_radius)) ||
        (s = hev_cfg_num(c, map, "standstill_rad_s", 1.0, 1e-9, 10.0, false, &d->w_still)))
        return s;
    hev_error e;
    hev_error_clear(&e);
    return validated(c, map, hev_ecvt_def_validate(d, &e), &e);
}

static void init_ecvt(void *def)
{
    *(hev_ecvt_def *)def = hev_ecvt_def_default();
}

static hev_status read_ecvt(hev_cfg *c, hev_node *map, void *def)
{
    return hev_ecvt_def_read(c, map, def);
}

hev_status hev_ecvt_check(hev_cfg *c, hev_node *root)
{
    return hev_def_check(c, root, "ecvt", init_ecvt, read_ecvt, sizeof(hev_ecvt_def));
}

hev_status hev_ecvt_def_load(const char *path, hev_ecvt_def *def, hev_error *err)
{
    return hev_def_load_file(path, "ecvt", init_ecvt, read_ecvt, def, sizeof *def, err);
}
