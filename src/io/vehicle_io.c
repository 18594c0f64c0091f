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
#include "hevsim/scale.h"
#include "hevsim/units.h"
#include "io/cfg.h"
#include "io/comp_cache.h"
#include "io/loaders.h"
#include "io/yaml_guard.h"


/* The body, driveline, brakes and driver mappings are read by their modules'
** readers (driveline_io.c), through hev_def_read_fn adapters like the
** components below. A section may be left out (defaults), but one
** that is given must state its main numbers rather than inherit defaults. */
static hev_status read_section(hev_cfg *c, hev_node *root, const char *key,
                               const char *const *required, hev_def_read_fn read, void *def)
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
    static const char *const need_rl[] = {"mass_kg", NULL}; /* with body.road_load */
    hev_node *m = hev_cfg_map(c, root, "body", false);
    const bool rl = m && hev_cfg_get(c, m, "road_load");
    return read_section(c, root, "body", rl ? need_rl : need, body_read, b);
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

/* ems.fastsim: FASTSim's HEV control parameters (docs/fastsim.md). */
static hev_status read_ems_fastsim(hev_cfg *c, hev_node *ems, hev_ems_fastsim *f)
{
    hev_node *m = hev_cfg_map(c, ems, "fastsim", false);
    if (!m)
        return c->err->status;
    static const char *const keys[] = {
        "accel_buffer_mph", "accel_buffer_soc_share", "high_acc_buffer_soc", "chg_to_fc_max_eff",
        "dischg_to_fc_max_eff", "idle_fc_kw", "max_regen", "ess_to_fuel_ok_error", "stop_start",
        "max_fc_eff_kw", "mc_peak_eff", "ess_max_kwh", "source", "note", NULL};
    bool ss = f->stop_start != 0;
    hev_status s;
    if ((s = hev_cfg_check_keys(c, m, keys)) ||
        (s = hev_cfg_num(c, m, "accel_buffer_mph", HEV_MPH_TO_MPS, 0.0, 1e3, false,
                         &f->accel_buffer_speed)) ||
        (s = hev_cfg_num(c, m, "accel_buffer_soc_share", 1.0, 0.0, 1.0, false,
                         &f->accel_buffer_share)) ||
        (s = hev_cfg_num(c, m, "high_acc_buffer_soc", 1.0, 0.0, 1.0, false, &f->high_acc_buffer)) ||
        (s = hev_cfg_num(c, m, "chg_to_fc_max_eff", 1.0, 0.0, 1.0, false, &f->chg_to_fc_max_eff)) ||
        (s = hev_cfg_num(c, m, "dischg_to_fc_max_eff", 1.0, 0.0, 1.0, false,
                         &f->dischg_to_fc_max_eff)) ||
        (s = hev_cfg_num(c, m, "idle_fc_kw", HEV_KW, 0.0, 1e4, false, &f->idle_fc)) ||
        (s = hev_cfg_num(c, m, "max_regen", 1.0, 0.0, 1.0, false, &f->max_regen)) ||
        (s = hev_cfg_num(c, m, "ess_to_fuel_ok_error", 1.0, 1e-9, 1.0, false,
                         &f->ess_to_fuel_ok_error)) ||
        (s = hev_cfg_bool(c, m, "stop_start", false, &ss)) ||
        (s = hev_cfg_num(c, m, "max_fc_eff_kw", HEV_KW, 0.0, 1e4, false, &f->max_fc_eff)) ||
        (s = hev_cfg_num(c, m, "mc_peak_eff", 1.0, 0.0, 1.0, false, &f->mc_peak_eff)) ||
        (s = hev_cfg_num(c, m, "ess_max_kwh", HEV_KWH_J, 0.0, 1e5, false, &f->ess_energy)))
        return s;
    f->stop_start = ss ? 1 : 0;
    return HEV_OK;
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
        "dp_soc_points", "dp_soc_min", "dp_soc_max", "fastsim", "source", "note", NULL};
    static const char *const kinds[] = {"thermostat", "power_follower", "rule", "engine",
                                        "electric", "ecms", "dp", "fastsim", NULL};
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
        (s = hev_cfg_num(c, m, "dp_soc_max", 1.0, 0.0, 1.0, false, &p->dp_soc_max)) ||
        (s = read_ems_fastsim(c, m, &p->fastsim)))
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

/* The root of a document just opened with status `opened` (a file or text
** read into c); when it has none the document is closed and the error that
** c->err holds is returned. */
static hev_status document_root(hev_cfg *c, hev_status opened, hev_node **root)
{
    if (opened != HEV_OK)
        return opened;
    *root = hev_cfg_root(c);
    if (*root)
        return HEV_OK;
    hev_cfg_close(c);
    return c->err->status;
}

/* "battery or ultracap": the kinds a key accepts, for a message. */
static void kinds_text(const char *const *kinds, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; kinds[i] && n < size; ++i) {
        int w = snprintf(buf + n, size - n, "%s%s", i == 0 ? "" : kinds[i + 1] ? ", " : " or ",
                         kinds[i]);
        if (w > 0)
            n += (size_t)w;
    }
}

/* Length of the component key an override's key path starts with
** ("engine" of "engine.max_speed_rpm"), 0 when it names no component. */
static size_t component_prefix(const char *key)
{
    static const char *const comps[] = {"engine", "generator", "motor", "store", "gearbox",
                                        "shift", "torque_converter", "planetary", "ecvt",
                                        NULL};
    for (int i = 0; comps[i]; ++i) {
        size_t n = strlen(comps[i]);
        if (!strncmp(key, comps[i], n) && key[n] == '.')
            return n;
    }
    return 0;
}

/* The overrides of c that reach into the component file of vehicle key
** `key`, applied to the file's document sub (shown as the user wrote them). */
static hev_status apply_component_overrides(hev_cfg *c, hev_cfg *sub, const char *key)
{
    hev_status s = HEV_OK;
    size_t n = strlen(key);
    for (int i = 0; i < c->n_sub_ov && s == HEV_OK; ++i) {
        const hev_override *o = &c->sub_ov[i];
        if (component_prefix(o->key) == n && !strncmp(o->key, key, n))
            s = hev_cfg_set_as(sub, o->key + n + 1, o->value, o->key);
    }
    return s;
}

/*
** Reads the component file at path (named at node ref of c's file) with rd.
** What makes the reference wrong is reported at the reference: a file that
** cannot be opened, has no kind: or is of another kind. Errors inside a
** file of the right kind are located in that file.
*/
static hev_status read_component_file_once(hev_cfg *c, hev_node *ref, const char *key,
                                           const char *path, const char *const *kinds,
                                           hev_def_read_fn rd, void *def)
{
    hev_cfg sub;
    hev_error e;
    hev_status s = hev_cfg_open(&sub, path, &e);
    if (s == HEV_ERR_IO)
        return hev_cfg_error_at(c, ref, s, "%s", e.message);
    sub.err = c->err;
    if (s != HEV_OK) {
        *c->err = e;
        return s;
    }
    hev_node *r = hev_cfg_root(&sub);
    if (!r) {
        hev_cfg_close(&sub);
        return c->err->status;
    }
    char want[128], kind[64] = "";
    kinds_text(kinds, want, sizeof want);
    hev_node *kn = hev_cfg_get(&sub, r, "kind");
    bool ok = false;
    if (kn && hev_cfg_str(&sub, r, "kind", kind, sizeof kind, true) == HEV_OK)
        for (int i = 0; kinds[i]; ++i)
            ok = ok || strcmp(kind, kinds[i]) == 0;
    if (!ok && c->err->status == HEV_OK)
        s = kn ? hev_cfg_error_at(c, ref, HEV_ERR_VALUE,
                                  "%s is a file of kind '%s'; '%s' needs kind %s", path, kind,
                                  key, want)
               : hev_cfg_error_at(c, ref, HEV_ERR_VALUE,
                                  "%s has no 'kind:' key; '%s' needs a file of kind %s", path,
                                  key, want);
    else if (!ok)
        s = c->err->status;
    if (s == HEV_OK)
        s = apply_component_overrides(c, &sub, key);
    if (s == HEV_OK)
        s = rd(&sub, r, def);
    hev_cfg_close(&sub);
    return s;
}

/* The overrides of c that reach into the component file of `key`, as
** "key=value" lines (comp_cache.h); false when they do not fit in out. */
static bool component_overrides_text(const hev_cfg *c, const char *key, char *out, size_t size)
{
    size_t n = strlen(key), used = 0;
    out[0] = '\0';
    for (int i = 0; i < c->n_sub_ov; ++i) {
        const hev_override *o = &c->sub_ov[i];
        if (component_prefix(o->key) != n || strncmp(o->key, key, n))
            continue;
        int w = snprintf(out + used, size - used, "%s=%s\n", o->key, o->value);
        if (w < 0 || (size_t)w >= size - used)
            return false;
        used += (size_t)w;
    }
    return true;
}

/*
** read_component_file_once through the study's cache (comp_cache.h) when it
** is on: the same file, overrides and starting definition (size bytes at
** def) give the definition held from an earlier load; a successful read is
** held for the next. Off, or with overrides too long to key: just the read.
*/
static hev_status read_component_file(hev_cfg *c, hev_node *ref, const char *key,
                                      const char *path, const char *const *kinds,
                                      hev_def_read_fn rd, void *def, size_t size)
{
    char ovs[2048];
    if (!comp_cache_enabled() || !component_overrides_text(c, key, ovs, sizeof ovs))
        return read_component_file_once(c, ref, key, path, kinds, rd, def);
    unsigned char *before = malloc(size);
    if (!before)
        return read_component_file_once(c, ref, key, path, kinds, rd, def);
    memcpy(before, def, size);
    comp_cache_key k = {.rd = rd, .path = path, .overrides = ovs, .before = before, .size = size};
    hev_status s = HEV_OK;
    if (!comp_cache_get(&k, def) &&
        (s = read_component_file_once(c, ref, key, path, kinds, rd, def)) == HEV_OK)
        comp_cache_put(&k, def);
    free(before);
    return s;
}

/*
** A component given as a file name (resolved as hev_cfg_find_ref says) or
** as an inline mapping. *present tells whether the key was there. Errors
** inside a component file are located in that file.
*/
static hev_status read_component(hev_cfg *c, hev_node *root, const char *key,
                                 const char *const *kinds, hev_def_read_fn rd, void *def,
                                 size_t size, bool *present)
{
    hev_node *n = hev_cfg_get(c, root, key);
    *present = n != NULL;
    if (!n)
        return HEV_OK;
    if (hev_cfg_is_map(n))
        return rd(c, n, def);
    char name[512];
    if (!hev_cfg_is_scalar(n) || hev_cfg_str(c, root, key, name, sizeof name, true) != HEV_OK)
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected a file name or a mapping");
    char path[1100] = "";
    hev_status s = hev_cfg_find_ref(c, n, name, path, sizeof path);
    if (s != HEV_OK)
        return s;
    return read_component_file(c, n, key, path, kinds, rd, def, size);
}

static const char *const archs[] = {"conventional", "series", "parallel", "power_split", "bev",
                                    "ideal_parallel", "p2", NULL};

/* Checks `kind: vehicle` and the file's keys and reads its architecture. */
static hev_status read_architecture(hev_cfg *c, hev_node *root, int *arch)
{
    static const char *const keys[] = {
        "kind", "name", "source", "note", "architecture", "body", "driveline", "brakes",
        "driver", "engine", "generator", "generator_ratio", "motor", "motor_ratio", "store",
        "gearbox", "shift", "torque_converter", "planetary", "ecvt", "accessory_power_w",
        "alternator_efficiency", "store_cells", "operating_line", "soc_initial", "soc_min",
        "soc_max", "ambient_temp_c", "ems", "scale", NULL};
    hev_status s = hev_cfg_expect_kind(c, root, "vehicle");
    if (s != HEV_OK || (s = hev_cfg_check_keys(c, root, keys)) != HEV_OK)
        return s;
    return hev_cfg_enum(c, root, "architecture", archs, true, arch);
}

/* The name, the body / driveline / brakes / driver sections and the
** strategy's parameters. */
static hev_status read_sections(hev_cfg *c, hev_node *root, hev_vehicle *v)
{
    hev_status s;
    if ((s = hev_cfg_str(c, root, "name", v->name, sizeof v->name, false)) ||
        (s = read_body(c, root, &v->body)) || (s = read_driveline(c, root, &v->driveline)) ||
        (s = read_brakes(c, root, &v->brakes)) || (s = read_driver(c, root, &v->driver)) ||
        (s = read_ems(c, root, &v->ems)))
        return s;
    return HEV_OK;
}

/* Which of the components an architecture may need the file names. */
typedef struct comp_present {
    bool engine, generator, motor, store, gearbox;
} comp_present;

/* Every component key of the file, in the file's documented order. */
static hev_status read_components(hev_cfg *c, hev_node *root, hev_vehicle *v,
                                  comp_present *p)
{
    static const char *const k_engine[] = {"engine", NULL};
    static const char *const k_motor[] = {"motor", NULL};
    static const char *const k_store[] = {"battery", "ultracap", NULL};
    static const char *const k_gearbox[] = {"gearbox", NULL};
    static const char *const k_shift[] = {"shift", NULL};
    static const char *const k_tc[] = {"torque_converter", NULL};
    static const char *const k_pg[] = {"planetary", NULL};
    static const char *const k_ecvt[] = {"ecvt", NULL};
    bool opt; /* an optional component: its presence is not checked */
    bool tc_given;
    hev_status s;
    if ((s = read_component(c, root, "engine", k_engine, rd_engine, &v->engine,
                            sizeof v->engine, &p->engine)) ||
        (s = read_component(c, root, "generator", k_motor, rd_motor, &v->generator,
                            sizeof v->generator, &p->generator)) ||
        (s = read_component(c, root, "motor", k_motor, rd_motor, &v->motor, sizeof v->motor,
                            &p->motor)) ||
        (s = read_component(c, root, "store", k_store, rd_store, &v->store, sizeof v->store,
                            &p->store)) ||
        (s = read_component(c, root, "gearbox", k_gearbox, rd_gearbox, &v->gearbox,
                            sizeof v->gearbox, &p->gearbox)) ||
        (s = read_component(c, root, "shift", k_shift, rd_shift, &v->shift, sizeof v->shift,
                            &opt)) ||
        (s = read_component(c, root, "torque_converter", k_tc, rd_tc, &v->torque_converter,
                            sizeof v->torque_converter, &tc_given)) ||
        (s = read_component(c, root, "planetary", k_pg, rd_planetary, &v->planetary,
                            sizeof v->planetary, &opt)) ||
        (s = read_component(c, root, "ecvt", k_ecvt, rd_ecvt, &v->ecvt, sizeof v->ecvt, &opt)))
        return s;
    if (v->arch == HEV_ARCH_CONVENTIONAL || v->arch == HEV_ARCH_P2) /* a launch clutch without */
        v->has_torque_converter = tc_given;
    if (v->arch == HEV_ARCH_IDEAL_PARALLEL) { /* without both: FASTSim's conventional */
        v->has_motor = p->motor;
        v->has_store = p->store;
    }
    return HEV_OK;
}

/* The vehicle's own numbers (ratios, accessory load, SOC window, ambient
** temperature) and its operating line when the file gives one. */
static hev_status read_numbers(hev_cfg *c, hev_node *root, hev_vehicle *v)
{
    double temp_c = v->temperature - HEV_CELSIUS_K;
    hev_status s;
    if ((s = hev_cfg_num(c, root, "generator_ratio", 1.0, 1e-3, 1e3, false, &v->gen_ratio)) ||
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
                             HEV_RPM_TO_RADS, false, &v->op_line)))
        return s;
    v->temperature = temp_c + HEV_CELSIUS_K;
    v->op_line_given = hev_cfg_get(c, root, "operating_line") != NULL;
    return HEV_OK;
}

/* store_cells: {n_series, n_parallel} re-arranges the named pack's cells
** (a documented scaling of e.g. the Table 3.3 pack). */
static hev_status read_store_cells(hev_cfg *c, hev_node *root, hev_vehicle *v)
{
    hev_node *sc = hev_cfg_map(c, root, "store_cells", false);
    if (!sc)
        return c->err->status;
    static const char *const sckeys[] = {"n_series", "n_parallel", "note", NULL};
    int ns = 0, np = 0;
    hev_status s;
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
    return s;
}

/*
** scale: {engine_power_kw, motor_power_kw, generator_power_kw, cells_series,
** cells_parallel, engine_kw_per_kg, motor_kg_per_kw}: the components resized
** and the vehicle's mass following (hevsim/scale.h, docs/sweep.md). A
** complaint is located at the key it names.
*/
static hev_status read_scale(hev_cfg *c, hev_node *root, hev_vehicle *v)
{
    hev_node *sm = hev_cfg_map(c, root, "scale", false);
    if (!sm)
        return c->err->status;
    static const char *const keys[] = {"engine_power_kw", "motor_power_kw",
                                       "generator_power_kw", "cells_series", "cells_parallel",
                                       "engine_kw_per_kg", "motor_kg_per_kw", "note", NULL};
    hev_scale sc = hev_scale_none();
    hev_status s;
    if ((s = hev_cfg_check_keys(c, sm, keys)) ||
        (s = hev_cfg_num(c, sm, "engine_power_kw", HEV_KW, 0.1, 1e4, false, &sc.engine_power)) ||
        (s = hev_cfg_num(c, sm, "motor_power_kw", HEV_KW, 0.1, 1e4, false, &sc.motor_power)) ||
        (s = hev_cfg_num(c, sm, "generator_power_kw", HEV_KW, 0.1, 1e4, false,
                         &sc.generator_power)) ||
        (s = hev_cfg_int(c, sm, "cells_series", 1, 100000, false, &sc.cells_series)) ||
        (s = hev_cfg_int(c, sm, "cells_parallel", 1, 100000, false, &sc.cells_parallel)) ||
        (s = hev_cfg_num(c, sm, "engine_kw_per_kg", 1.0, 0.01, 100.0, false,
                         &sc.engine_kw_per_kg)) ||
        (s = hev_cfg_num(c, sm, "motor_kg_per_kw", 1.0, 0.0, 100.0, false,
                         &sc.motor_kg_per_kw)))
        return s;
    hev_error e;
    hev_error_clear(&e);
    if (hev_vehicle_scale(v, &sc, &e) == HEV_OK)
        return HEV_OK;
    const char *sub = strncmp(e.key, "scale.", 6) == 0 ? e.key + 6 : "";
    hev_node *at = sub[0] ? hev_cfg_get(c, sm, sub) : NULL;
    return hev_cfg_error_at(c, at ? at : sm, e.status, "%s", e.message);
}

/* What the architecture needs must be named in the file. */
static hev_status check_required(hev_cfg *c, hev_node *root, const hev_vehicle *v, int arch,
                                 const comp_present *p)
{
    struct {
        bool need, present;
        const char *key;
    } req[] = {
        {v->has_engine, p->engine, "engine"},   {v->has_generator, p->generator, "generator"},
        {v->has_motor, p->motor, "motor"},      {v->has_store, p->store, "store"},
        {v->has_gearbox, p->gearbox, "gearbox"},
    };
    for (size_t i = 0; i < sizeof req / sizeof req[0]; ++i)
        if (req[i].need && !req[i].present)
            return hev_cfg_error_at(c, hev_cfg_get(c, root, "architecture"), HEV_ERR_KEY,
                                    "a %s vehicle needs '%s'", archs[arch], req[i].key);
    return HEV_OK;
}

/* Prepares the vehicle; locates a complaint at the key it names, when the
** file has it. */
static hev_status prepare_located(hev_cfg *c, hev_node *root, hev_vehicle *v)
{
    hev_error e;
    hev_error_clear(&e);
    hev_status s = hev_vehicle_prepare(v, &e);
    if (s == HEV_OK)
        return HEV_OK;
    hev_node *at = e.key[0] ? hev_cfg_node_at(root, e.key) : NULL;
    return hev_cfg_error_at(c, at ? at : root, s, "%s%s%s", at ? "" : e.key,
                            at || !e.key[0] ? "" : ": ", e.message);
}

/*
** A whole vehicle file: architecture, then the architecture's defaults
** overridden by the sections, components and numbers the file gives (in
** that order: the first error wins), then prepared. *out only on success.
*/
static hev_status read_vehicle(hev_cfg *c, hev_node *root, hev_vehicle **out)
{
    int arch = 0;
    hev_status s = read_architecture(c, root, &arch);
    if (s != HEV_OK)
        return s;
    hev_vehicle *v = hev_vehicle_new((hev_arch)arch);
    if (!v)
        return hev_error_set(c->err, HEV_ERR_NOMEM, c->path, 0, 0, NULL, "out of memory");
    snprintf(v->path, sizeof v->path, "%s", c->path);
    comp_present p = {false, false, false, false, false};
    if ((s = read_sections(c, root, v)) || (s = read_components(c, root, v, &p)) ||
        (s = read_numbers(c, root, v)) || (s = read_store_cells(c, root, v)) ||
        (s = read_scale(c, root, v)) ||
        (s = check_required(c, root, v, arch, &p)) || (s = prepare_located(c, root, v))) {
        hev_vehicle_free(v);
        return s;
    }
    *out = v;
    return HEV_OK;
}

/* Opens the file `full`, applies the overrides and reads the vehicle. */
static hev_status load_file(const char *full, const hev_override *ov, int n_ov,
                            hev_vehicle **out, hev_error *err)
{
    hev_cfg c;
    hev_node *root = NULL;
    hev_status s = document_root(&c, hev_cfg_open(&c, full, err), &root);
    if (s != HEV_OK)
        return s;
    if (n_ov > HEV_CFG_MAX_SETS)
        s = hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL, "more than %d overrides",
                          HEV_CFG_MAX_SETS);
    hev_override sub[HEV_CFG_MAX_SETS];
    for (int i = 0; i < n_ov && s == HEV_OK; ++i) {
        size_t n = component_prefix(ov[i].key);
        char head[32];
        snprintf(head, sizeof head, "%.*s", (int)n, ov[i].key);
        hev_node *ref = n ? hev_cfg_get(&c, root, head) : NULL;
        if (ref && hev_cfg_is_scalar(ref)) /* a component file: when it is read */
            sub[c.n_sub_ov++] = ov[i];
        else if (!strncmp(ov[i].key, "scale.", 6) && !hev_cfg_add_map(&c, root, "scale"))
            s = hev_error_set(err, HEV_ERR_KEY, NULL, 0, 0, "scale", "not a mapping in %s",
                              full);
        else
            s = hev_cfg_set(&c, ov[i].key, ov[i].value);
    }
    c.sub_ov = sub;
    if (s == HEV_OK)
        s = read_vehicle(&c, root, out);
    hev_cfg_close(&c);
    /* an error the file's readers set without a node (a validator's key)
    ** at an overridden key is the override's, not the file's */
    bool in_file = s != HEV_OK && (!err->file[0] || !strcmp(err->file, full));
    for (int i = 0; in_file && i < n_ov; ++i) {
        size_t len = strlen(ov[i].key);
        if (!strncmp(err->key, ov[i].key, len) &&
            (err->key[len] == '\0' || err->key[len] == '.' || err->key[len] == '[')) {
            char shown[100];
            hev_printable(ov[i].value, shown, sizeof shown);
            snprintf(err->file, sizeof err->file, "--set %.200s=%s", ov[i].key, shown);
            err->line = err->column = 0;
            break;
        }
    }
    return s;
}

/* A vehicle file by path or through hev_find_data, without overrides. */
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

/* A vehicle from YAML text; component files are found relative to dir. */
hev_status hev_vehicle_load_string(const char *name, const char *text, const char *dir,
                                   hev_vehicle **out, hev_error *err)
{
    hev_error_clear(err);
    *out = NULL;
    hev_cfg c;
    hev_node *root = NULL;
    hev_status s = document_root(&c, hev_cfg_open_string(&c, name, text, err), &root);
    if (s != HEV_OK)
        return s;
    snprintf(c.dir, sizeof c.dir, "%s", dir ? dir : ".");
    s = read_vehicle(&c, root, out);
    hev_cfg_close(&c);
    return s;
}

/* Length of a file name's stem when it ends in ".yaml" (and has one), else 0. */
static size_t yaml_stem_len(const char *file)
{
    size_t len = strlen(file);
    return len > 5 && strcmp(file + len - 5, ".yaml") == 0 ? len - 5 : 0;
}

/* The shipped vehicles: the names of the vehicles/NAME.yaml files in the
** data search directories (hev_data_search_dir), the first directory holding
** a name wins, as hev_find_shipped finds it; in name order, at most max.
** names[i] and paths[i] are allocated (free both). Returns the count. */
typedef struct shipped_vehicle {
    char *name;
    char *path;
} shipped_vehicle;

static int cmp_shipped(const void *a, const void *b)
{
    return strcmp(((const shipped_vehicle *)a)->name, ((const shipped_vehicle *)b)->name);
}

static int shipped_collect(shipped_vehicle *v, int max)
{
    int n = 0;
    char dir[1024], vdir[1100];
    for (int i = 0; n < max && hev_data_search_dir(i, dir, sizeof dir); ++i) {
        snprintf(vdir, sizeof vdir, "%s/vehicles", dir);
        DIR *d = opendir(vdir);
        struct dirent *de;
        while (d && n < max && (de = readdir(d)) != NULL) {
            size_t len = yaml_stem_len(de->d_name);
            int dup = len == 0 || de->d_name[0] == '.';
            for (int k = 0; k < n && !dup; ++k)
                dup = strlen(v[k].name) == len && !strncmp(v[k].name, de->d_name, len);
            if (dup)
                continue;
            v[n].name = strndup(de->d_name, len);
            size_t plen = strlen(vdir) + strlen(de->d_name) + 2;
            v[n].path = malloc(plen);
            if (!v[n].name || !v[n].path) {
                free(v[n].name);
                free(v[n].path);
                continue;
            }
            snprintf(v[n].path, plen, "%s/%s", vdir, de->d_name);
            ++n;
        }
        if (d)
            closedir(d);
    }
    qsort(v, (size_t)n, sizeof v[0], cmp_shipped);
    return n;
}

static void shipped_free(shipped_vehicle *v, int n)
{
    for (int i = 0; i < n; ++i) {
        free(v[i].name);
        free(v[i].path);
    }
}

/* The shipped vehicles' names, comma separated, in name order (for a
** message; names that would not fit are left out); "" when there are none. */
static void shipped_list(char *list, size_t size)
{
    shipped_vehicle v[256];
    int n = shipped_collect(v, 256);
    size_t len = 0;
    list[0] = '\0';
    for (int i = 0; i < n; ++i) {
        if (len + strlen(v[i].name) + 3 < size) {
            int w = snprintf(list + len, size - len, "%s%s", len ? ", " : "", v[i].name);
            if (w > 0)
                len += (size_t)w;
        }
    }
    shipped_free(v, n);
}

/* A path names a file: it holds a '/' or its name has an extension (a '.'
** after its first character). Anything else is a shipped vehicle's name. */
static bool is_path(const char *name)
{
    const char *dot = strrchr(name, '.');
    return strchr(name, '/') != NULL || (dot && dot != name);
}

/* A vehicle file by path, else the shipped data/vehicles/<name>.yaml (also
** searched in HEVSIM_DATA_PATH, never in the current directory: a folder
** or file there named like a shipped vehicle cannot shadow it), with
** overrides (see vehicle.h); an unknown name lists the shipped vehicles. */
hev_status hev_vehicle_load_with(const char *name, const hev_override *ov, int n_ov,
                                 hev_vehicle **out, hev_error *err)
{
    hev_error_clear(err);
    *out = NULL;
    if (!name || !name[0])
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL, "no vehicle name");
    if (is_path(name))
        return load_file(name, ov, n_ov, out, err);
    char rel[600], full[1024];
    snprintf(rel, sizeof rel, "vehicles/%s.yaml", name);
    if (hev_find_shipped(rel, full, sizeof full) != HEV_OK) {
        char list[1024];
        shipped_list(list, sizeof list);
        if (!list[0])
            return hev_error_set(err, HEV_ERR_NOT_FOUND, name, 0, 0, NULL,
                                 "no shipped vehicle of that name (no vehicles/ found in "
                                 "HEVSIM_DATA_PATH or the data directory; a vehicle file is "
                                 "given by a path with a '/' or an extension, e.g. ./%s.yaml)",
                                 name);
        return hev_error_set(err, HEV_ERR_NOT_FOUND, name, 0, 0, NULL,
                             "no shipped vehicle of that name (shipped: %s; a vehicle file is "
                             "given by a path with a '/' or an extension, e.g. ./%s.yaml)",
                             list, name);
    }
    return load_file(full, ov, n_ov, out, err);
}

hev_status hev_vehicle_load_by_name(const char *name, hev_vehicle **out, hev_error *err)
{
    return hev_vehicle_load_with(name, NULL, 0, out, err);
}

/* The shipped vehicles in name order (at most 256), each with its path:
** every data search directory's vehicles/, the first holding a name wins. */
int hev_vehicle_list(hev_vehicle_list_fn fn, void *ctx)
{
    shipped_vehicle v[256];
    int n = shipped_collect(v, 256);
    for (int i = 0; i < n; ++i)
        if (fn)
            fn(v[i].name, v[i].path, ctx);
    shipped_free(v, n);
    return n;
}

/* `hevsim check` of a vehicle file (registered in check.c). */
hev_status hev_vehicle_check(hev_cfg *c, hev_node *root)
{
    hev_vehicle *v = NULL;
    hev_status s = read_vehicle(c, root, &v);
    hev_vehicle_free(v);
    return s;
}
