/*
** vehicle_io.c - reading `kind: vehicle` files: the sections, the strategy's
** parameters, the components (by file name or inline), overrides, the list
** of shipped vehicles and `hevsim check` of a vehicle file (see vehicle.h,
** docs/vehicles.md). The vehicle's defaults and the precomputation done once
** at load are in src/powertrains/vehicle.c.
*/
#define _POSIX_C_SOURCE 200809L
#include "hevsim/vehicle.h"

#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hevsim/io.h"
#include "hevsim/units.h"
#include "io/cfg.h"
#include "io/loaders.h"


/* The body, driveline, brakes and driver mappings are read by their modules'
** readers (driveline_io.c). A section may be left out (defaults), but one
** that is given must state its main numbers rather than inherit defaults. */
typedef hev_status (*section_read_fn)(hev_cfg *c, hev_node *map, void *def);

static hev_status read_section(hev_cfg *c, hev_node *root, const char *key,
                               const char *const *required, section_read_fn read, void *def)
{
    hev_node *m = hev_cfg_map(c, root, key, false); /* a section may be left out */
    if (!m)
        return c->err->status;
    hev_status s = read(c, m, def); /* typos and bad values first */
    return s == HEV_OK && required ? hev_cfg_require(c, m, required) : s;
}

static hev_status body_read(hev_cfg *c, hev_node *m, void *d) { return hev_body_def_read(c, m, d); }
static hev_status driveline_read(hev_cfg *c, hev_node *m, void *d)
{
    return hev_driveline_def_read(c, m, d);
}
static hev_status brakes_read(hev_cfg *c, hev_node *m, void *d) { return hev_brake_def_read(c, m, d); }
static hev_status driver_read(hev_cfg *c, hev_node *m, void *d) { return hev_driver_def_read(c, m, d); }

static hev_status read_body(hev_cfg *c, hev_node *root, hev_body_def *b)
{
    static const char *const need[] = {"mass_kg", "crr", "cd", "frontal_area_m2", NULL};
    return read_section(c, root, "body", need, body_read, b);
}

static hev_status read_driveline(hev_cfg *c, hev_node *root, hev_driveline_def *d)
{
    static const char *const need[] = {"ratio", "wheel_radius_m", NULL};
    return read_section(c, root, "driveline", need, driveline_read, d);
}

static hev_status read_brakes(hev_cfg *c, hev_node *root, hev_brake_def *b)
{
    return read_section(c, root, "brakes", NULL, brakes_read, b);
}

static hev_status read_driver(hev_cfg *c, hev_node *root, hev_driver_def *d)
{
    return read_section(c, root, "driver", NULL, driver_read, d);
}

static hev_status read_ems(hev_cfg *c, hev_node *root, hev_ems_params *p)
{
    hev_node *m = hev_cfg_map(c, root, "ems", false);
    if (!m)
        return c->err->status;
    static const char *const keys[] = {
        "strategy", "soc_target", "soc_low", "soc_high", "p_on_kw", "p_min_kw", "p_max_kw",
        "k_soc_kw", "p_on_threshold_kw", "p_off_threshold_kw", "v_engine_on_kmh",
        "soc_ev_min", "t_min_on_s", "t_min_off_s", "ecms_s0", "ecms_kp", "ecms_ki",
        "dp_soc_points", "dp_soc_min", "dp_soc_max", "source", "note", NULL};
    static const char *const kinds[] = {"thermostat", "power_follower", "rule", "engine",
                                        "electric", "ecms", "dp", NULL};
    int k = (int)p->kind;
    hev_status s;
    if ((s = hev_cfg_check_keys(c, m, keys)) ||
        (s = hev_cfg_enum(c, m, "strategy", kinds, false, &k)) ||
        (s = hev_cfg_num(c, m, "soc_target", 1.0, 0.0, 1.0, false, &p->soc_target)) ||
        (s = hev_cfg_num(c, m, "soc_low", 1.0, 0.0, 1.0, false, &p->soc_low)) ||
        (s = hev_cfg_num(c, m, "soc_high", 1.0, 0.0, 1.0, false, &p->soc_high)) ||
        (s = hev_cfg_num(c, m, "p_on_kw", HEV_KW, -1e4, 1e4, false, &p->p_on)) ||
        (s = hev_cfg_num(c, m, "p_min_kw", HEV_KW, 0.0, 1e4, false, &p->p_min)) ||
        (s = hev_cfg_num(c, m, "p_max_kw", HEV_KW, -1e4, 1e4, false, &p->p_max)) ||
        (s = hev_cfg_num(c, m, "k_soc_kw", HEV_KW, 0.0, 1e6, false, &p->k_soc)) ||
        (s = hev_cfg_num(c, m, "p_on_threshold_kw", HEV_KW, -1e4, 1e4, false,
                         &p->p_on_threshold)) ||
        (s = hev_cfg_num(c, m, "p_off_threshold_kw", HEV_KW, -1e4, 1e4, false,
                         &p->p_off_threshold)) ||
        (s = hev_cfg_num(c, m, "v_engine_on_kmh", HEV_KMH_TO_MPS, 0.0, 1e3, false,
                         &p->v_engine_on)) ||
        (s = hev_cfg_num(c, m, "soc_ev_min", 1.0, 0.0, 1.0, false, &p->soc_ev_min)) ||
        (s = hev_cfg_num(c, m, "t_min_on_s", 1.0, 0.0, 1e5, false, &p->t_min_on)) ||
        (s = hev_cfg_num(c, m, "t_min_off_s", 1.0, 0.0, 1e5, false, &p->t_min_off)) ||
        (s = hev_cfg_num(c, m, "ecms_s0", 1.0, 0.0, 100.0, false, &p->ecms_s0)) ||
        (s = hev_cfg_num(c, m, "ecms_kp", 1.0, -1e4, 1e4, false, &p->ecms_kp)) ||
        (s = hev_cfg_num(c, m, "ecms_ki", 1.0, -1e4, 1e4, false, &p->ecms_ki)) ||
        (s = hev_cfg_int(c, m, "dp_soc_points", 2, 100000, false, &p->dp_soc_points)) ||
        (s = hev_cfg_num(c, m, "dp_soc_min", 1.0, 0.0, 1.0, false, &p->dp_soc_min)) ||
        (s = hev_cfg_num(c, m, "dp_soc_max", 1.0, 0.0, 1.0, false, &p->dp_soc_max)))
        return s;
    p->kind = (hev_ems_kind)k;
    hev_error e;
    hev_error_clear(&e);
    if (hev_ems_params_validate(p, &e) != HEV_OK) {
        const char *sub = strncmp(e.key, "ems.", 4) == 0 ? e.key + 4 : e.key;
        hev_node *at = hev_cfg_get(c, m, sub);
        return hev_cfg_error_at(c, at ? at : m, e.status, "%s", e.message);
    }
    return HEV_OK;
}

typedef hev_status (*comp_read_fn)(hev_cfg *c, hev_node *map, void *def);

static hev_status rd_engine(hev_cfg *c, hev_node *m, void *d) { return hev_engine_def_read(c, m, d); }
static hev_status rd_motor(hev_cfg *c, hev_node *m, void *d)
{
    hev_status s = hev_motor_def_read(c, m, d);
    if (s == HEV_OK) {
        hev_error e;
        hev_error_clear(&e);
        if (hev_motor_def_prepare(d, &e) != HEV_OK)
            return hev_cfg_error_at(c, m, e.status, "%s%s%s", e.key, e.key[0] ? ": " : "",
                                    e.message);
    }
    return s;
}
static hev_status rd_store(hev_cfg *c, hev_node *m, void *d) { return hev_store_read(c, m, d); }
static hev_status rd_gearbox(hev_cfg *c, hev_node *m, void *d) { return hev_gearbox_def_read(c, m, d); }
static hev_status rd_shift(hev_cfg *c, hev_node *m, void *d) { return hev_shift_def_read(c, m, d); }
static hev_status rd_tc(hev_cfg *c, hev_node *m, void *d) { return hev_tc_def_read(c, m, d); }
static hev_status rd_planetary(hev_cfg *c, hev_node *m, void *d) { return hev_planetary_def_read(c, m, d); }
static hev_status rd_ecvt(hev_cfg *c, hev_node *m, void *d) { return hev_ecvt_def_read(c, m, d); }

/*
** A component given as a file name (relative to the vehicle file, then via
** hev_find_data) or as an inline mapping. *present tells whether the key
** was there. Errors inside a component file are located in that file.
*/
static hev_status read_component(hev_cfg *c, hev_node *root, const char *key, const char *dir,
                                 const char *const *kinds, comp_read_fn rd, void *def,
                                 bool *present)
{
    hev_node *n = hev_cfg_get(c, root, key);
    *present = n != NULL;
    if (!n)
        return HEV_OK;
    if (hev_cfg_is_map(n))
        return rd(c, n, def);
    char name[512];
    if (hev_cfg_str(c, root, key, name, sizeof name, true) != HEV_OK)
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected a file name or a mapping");
    char path[1100] = "";
    bool found = false;
    if (name[0] != '/' && dir && dir[0]) {
        snprintf(path, sizeof path, "%s/%s", dir, name);
        found = access(path, R_OK) == 0;
    }
    if (!found)
        found = hev_find_data(name, path, sizeof path) == HEV_OK;
    if (!found)
        return hev_cfg_error_at(c, n, HEV_ERR_NOT_FOUND,
                                "cannot find component file '%s' (looked beside the vehicle "
                                "file, in HEVSIM_DATA_PATH and in data/)", name);
    hev_cfg sub;
    hev_status s = hev_cfg_open(&sub, path, c->err);
    if (s != HEV_OK)
        return s;
    hev_node *r = hev_cfg_root(&sub);
    if (!r) {
        hev_cfg_close(&sub);
        return c->err->status;
    }
    char kind[64] = "";
    s = hev_cfg_str(&sub, r, "kind", kind, sizeof kind, true);
    if (s == HEV_OK) {
        bool ok = false;
        for (int i = 0; kinds[i]; ++i)
            ok = ok || strcmp(kind, kinds[i]) == 0;
        if (!ok)
            s = hev_cfg_error_at(&sub, hev_cfg_get(&sub, r, "kind"), HEV_ERR_VALUE,
                                 "'%s' of the vehicle needs kind '%s', found '%s'", key, kinds[0],
                                 kind);
    }
    if (s == HEV_OK)
        s = rd(&sub, r, def);
    hev_cfg_close(&sub);
    return s;
}

static hev_status read_vehicle(hev_cfg *c, hev_node *root, const char *dir, hev_vehicle **out)
{
    static const char *const keys[] = {
        "kind", "name", "source", "note", "architecture", "body", "driveline", "brakes",
        "driver", "engine", "generator", "generator_ratio", "motor", "motor_ratio", "store",
        "gearbox", "shift", "torque_converter", "planetary", "ecvt", "accessory_power_w",
        "alternator_efficiency", "store_cells", "operating_line", "soc_initial", "soc_min", "soc_max", "ambient_temp_c", "ems",
        NULL};
    static const char *const archs[] = {"conventional", "series", "parallel", "power_split",
                                        "bev", NULL};
    static const char *const k_engine[] = {"engine", NULL};
    static const char *const k_motor[] = {"motor", NULL};
    static const char *const k_store[] = {"battery", "ultracap", NULL};
    static const char *const k_gearbox[] = {"gearbox", NULL};
    static const char *const k_shift[] = {"shift", NULL};
    static const char *const k_tc[] = {"torque_converter", NULL};
    static const char *const k_pg[] = {"planetary", NULL};
    static const char *const k_ecvt[] = {"ecvt", NULL};
    hev_status s = hev_cfg_expect_kind(c, root, "vehicle");
    if (s != HEV_OK || (s = hev_cfg_check_keys(c, root, keys)) != HEV_OK)
        return s;
    int arch = 0;
    if ((s = hev_cfg_enum(c, root, "architecture", archs, true, &arch)) != HEV_OK)
        return s;
    hev_vehicle *v = hev_vehicle_new((hev_arch)arch);
    if (!v)
        return hev_error_set(c->err, HEV_ERR_NOMEM, c->path, 0, 0, NULL, "out of memory");
    snprintf(v->path, sizeof v->path, "%s", c->path);
    double temp_c = v->temperature - HEV_CELSIUS_K;
    bool p_engine = false, p_gen = false, p_motor = false, p_store = false, p_gb = false;
    bool p_shift = false, p_tc = false, p_pg = false, p_ecvt = false;
    if ((s = hev_cfg_str(c, root, "name", v->name, sizeof v->name, false)) ||
        (s = read_body(c, root, &v->body)) || (s = read_driveline(c, root, &v->driveline)) ||
        (s = read_brakes(c, root, &v->brakes)) || (s = read_driver(c, root, &v->driver)) ||
        (s = read_ems(c, root, &v->ems)) ||
        (s = read_component(c, root, "engine", dir, k_engine, rd_engine, &v->engine, &p_engine)) ||
        (s = read_component(c, root, "generator", dir, k_motor, rd_motor, &v->generator, &p_gen)) ||
        (s = read_component(c, root, "motor", dir, k_motor, rd_motor, &v->motor, &p_motor)) ||
        (s = read_component(c, root, "store", dir, k_store, rd_store, &v->store, &p_store)) ||
        (s = read_component(c, root, "gearbox", dir, k_gearbox, rd_gearbox, &v->gearbox, &p_gb)) ||
        (s = read_component(c, root, "shift", dir, k_shift, rd_shift, &v->shift, &p_shift)) ||
        (s = read_component(c, root, "torque_converter", dir, k_tc, rd_tc, &v->torque_converter,
                            &p_tc)) ||
        (s = read_component(c, root, "planetary", dir, k_pg, rd_planetary, &v->planetary, &p_pg)) ||
        (s = read_component(c, root, "ecvt", dir, k_ecvt, rd_ecvt, &v->ecvt, &p_ecvt)) ||
        (s = hev_cfg_num(c, root, "generator_ratio", 1.0, 1e-3, 1e3, false, &v->gen_ratio)) ||
        (s = hev_cfg_num(c, root, "motor_ratio", 1.0, 1e-3, 1e3, false, &v->motor_ratio)) ||
        (s = hev_cfg_num(c, root, "accessory_power_w", 1.0, 0.0, 1e6, false,
                         &v->accessory_power)) ||
        (s = hev_cfg_num(c, root, "alternator_efficiency", 1.0, 0.01, 1.0, false,
                         &v->alternator_eff)) ||
        (s = hev_cfg_num(c, root, "soc_initial", 1.0, 0.0, 1.0, false, &v->soc_initial)) ||
        (s = hev_cfg_num(c, root, "soc_min", 1.0, 0.0, 1.0, false, &v->soc_min)) ||
        (s = hev_cfg_num(c, root, "soc_max", 1.0, 0.0, 1.0, false, &v->soc_max)) ||
        (s = hev_cfg_num(c, root, "ambient_temp_c", 1.0, -60.0, 80.0, false, &temp_c)) ||
        (s = hev_cfg_table1d(c, root, "operating_line", "power_kw", HEV_KW, "speed_rpm",
                             HEV_RPM_TO_RADS, false, &v->op_line))) {
        hev_vehicle_free(v);
        return s;
    }
    v->temperature = temp_c + HEV_CELSIUS_K;
    v->op_line_given = hev_cfg_get(c, root, "operating_line") != NULL;
    /* store_cells: {n_series, n_parallel} re-arranges the named pack's cells
    ** (a documented scaling of e.g. the Table 3.3 pack) */
    hev_node *sc = hev_cfg_map(c, root, "store_cells", false);
    if (sc) {
        static const char *const sckeys[] = {"n_series", "n_parallel", "note", NULL};
        int ns = 0, np = 0;
        if (v->store.kind != HEV_STORE_BATTERY)
            s = hev_cfg_error_at(c, sc, HEV_ERR_KEY, "store_cells needs a battery store");
        else if (!(s = hev_cfg_check_keys(c, sc, sckeys))) {
            ns = v->store.def.battery.n_series;
            np = v->store.def.battery.n_parallel;
            if (!(s = hev_cfg_int(c, sc, "n_series", 1, 100000, false, &ns)) &&
                !(s = hev_cfg_int(c, sc, "n_parallel", 1, 100000, false, &np))) {
                v->store.def.battery.n_series = ns;
                v->store.def.battery.n_parallel = np;
            }
        }
        if (s != HEV_OK) {
            hev_vehicle_free(v);
            return s;
        }
    } else if (c->err->status != HEV_OK) {
        s = c->err->status;
        hev_vehicle_free(v);
        return s;
    }
    /* what the architecture needs must be named in the file */
    struct {
        bool need, present;
        const char *key;
    } req[] = {
        {v->has_engine, p_engine, "engine"},   {v->has_generator, p_gen, "generator"},
        {v->has_motor, p_motor, "motor"},      {v->has_store, p_store, "store"},
        {v->has_gearbox, p_gb, "gearbox"},
    };
    for (size_t i = 0; i < sizeof req / sizeof req[0]; ++i)
        if (req[i].need && !req[i].present) {
            s = hev_cfg_error_at(c, hev_cfg_get(c, root, "architecture"), HEV_ERR_KEY,
                                 "a %s vehicle needs '%s'", archs[arch], req[i].key);
            hev_vehicle_free(v);
            return s;
        }
    (void)p_shift;
    (void)p_tc;
    (void)p_pg;
    (void)p_ecvt;
    hev_error e;
    hev_error_clear(&e);
    if ((s = hev_vehicle_prepare(v, &e)) != HEV_OK) {
        /* locate the complaint at the key it names, when the file has it */
        char top[256];
        snprintf(top, sizeof top, "%.255s", e.key);
        char *dot = strchr(top, '.');
        if (dot)
            *dot = '\0';
        hev_node *at = top[0] ? hev_cfg_get(c, root, top) : NULL;
        s = hev_cfg_error_at(c, at ? at : root, s, "%s%s%s", at ? "" : e.key,
                             at ? "" : ": ", e.message);
        hev_vehicle_free(v);
        return s;
    }
    *out = v;
    return HEV_OK;
}

static void dir_of(const char *path, char *dir, size_t n)
{
    snprintf(dir, n, "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash)
        *slash = '\0';
    else
        snprintf(dir, n, ".");
}

/* Opens the file `full`, applies the overrides and reads the vehicle. */
static hev_status load_file(const char *full, const hev_override *ov, int n_ov,
                            hev_vehicle **out, hev_error *err)
{
    hev_cfg c;
    hev_status s = hev_cfg_open(&c, full, err);
    if (s != HEV_OK)
        return s;
    hev_node *root = hev_cfg_root(&c);
    if (!root) {
        hev_cfg_close(&c);
        return err->status;
    }
    for (int i = 0; i < n_ov && s == HEV_OK; ++i)
        s = hev_cfg_set(&c, ov[i].key, ov[i].value);
    char dir[1024];
    dir_of(full, dir, sizeof dir);
    if (s == HEV_OK)
        s = read_vehicle(&c, root, dir, out);
    hev_cfg_close(&c);
    if (s != HEV_OK && n_ov > 0) {
        /* an error at an overridden key is the override's, not the file's */
        for (int i = 0; i < n_ov; ++i) {
            size_t len = strlen(ov[i].key);
            if (!strncmp(err->key, ov[i].key, len) &&
                (err->key[len] == '\0' || err->key[len] == '.' || err->key[len] == '[')) {
                snprintf(err->file, sizeof err->file, "--set %.200s=%.200s", ov[i].key,
                         ov[i].value);
                err->line = err->column = 0;
                break;
            }
        }
    }
    return s;
}

hev_status hev_vehicle_load(const char *path, hev_vehicle **out, hev_error *err)
{
    char full[1024];
    hev_error_clear(err);
    *out = NULL;
    if (hev_find_data(path, full, sizeof full) != HEV_OK)
        return hev_error_set(err, HEV_ERR_NOT_FOUND, path, 0, 0, NULL,
                             "cannot find the vehicle file (also searched HEVSIM_DATA_PATH "
                             "and data/)");
    return load_file(full, NULL, 0, out, err);
}

hev_status hev_vehicle_load_string(const char *name, const char *text, const char *dir,
                                   hev_vehicle **out, hev_error *err)
{
    hev_error_clear(err);
    *out = NULL;
    hev_cfg c;
    hev_status s = hev_cfg_open_string(&c, name, text, err);
    if (s != HEV_OK)
        return s;
    hev_node *root = hev_cfg_root(&c);
    if (!root) {
        hev_cfg_close(&c);
        return err->status;
    }
    s = read_vehicle(&c, root, dir ? dir : ".", out);
    hev_cfg_close(&c);
    return s;
}

hev_status hev_vehicle_load_with(const char *name, const hev_override *ov, int n_ov,
                                 hev_vehicle **out, hev_error *err)
{
    hev_error_clear(err);
    *out = NULL;
    if (!name || !name[0])
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL, "no vehicle name");
    if (access(name, R_OK) == 0)
        return load_file(name, ov, n_ov, out, err);
    char rel[600], full[1024];
    snprintf(rel, sizeof rel, "vehicles/%s.yaml", name);
    if (hev_find_data(rel, full, sizeof full) != HEV_OK) {
        char list[1024] = "";
        size_t n = 0;
        DIR *d = opendir(HEV_DATA_DIR "/vehicles");
        struct dirent *de;
        while (d && (de = readdir(d)) != NULL) {
            size_t len = strlen(de->d_name);
            if (len > 5 && strcmp(de->d_name + len - 5, ".yaml") == 0 && n < sizeof list - 80) {
                int w = snprintf(list + n, sizeof list - n, "%s%.*s", n ? ", " : "",
                                 (int)(len - 5), de->d_name);
                if (w > 0)
                    n += (size_t)w;
            }
        }
        if (d)
            closedir(d);
        return hev_error_set(err, HEV_ERR_NOT_FOUND, name, 0, 0, NULL,
                             "no such vehicle file or shipped vehicle (shipped: %s)", list);
    }
    return load_file(full, ov, n_ov, out, err);
}

hev_status hev_vehicle_load_by_name(const char *name, hev_vehicle **out, hev_error *err)
{
    return hev_vehicle_load_with(name, NULL, 0, out, err);
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

int hev_vehicle_list(hev_vehicle_list_fn fn, void *ctx)
{
    DIR *d = opendir(HEV_DATA_DIR "/vehicles");
    if (!d)
        return 0;
    char *names[256];
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d)) != NULL && n < 256) {
        size_t len = strlen(de->d_name);
        if (len > 5 && strcmp(de->d_name + len - 5, ".yaml") == 0) {
            names[n] = strndup(de->d_name, len - 5);
            if (names[n])
                ++n;
        }
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof names[0], cmp_str);
    for (int i = 0; i < n; ++i) {
        char path[1024];
        snprintf(path, sizeof path, "%s/vehicles/%s.yaml", HEV_DATA_DIR, names[i]);
        if (fn)
            fn(names[i], path, ctx);
        free(names[i]);
    }
    return n;
}

/* `hevsim check` of a vehicle file (registered in check.c). */
hev_status hev_vehicle_check(hev_cfg *c, hev_node *root)
{
    char dir[1024];
    dir_of(c->path, dir, sizeof dir);
    hev_vehicle *v = NULL;
    hev_status s = read_vehicle(c, root, dir, &v);
    hev_vehicle_free(v);
    return s;
}
