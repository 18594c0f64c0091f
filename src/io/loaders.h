/*
** loaders.h - private: readers of component definitions from an open YAML
** document, so that a vehicle file can hold a component inline or name a
** component file. Each reader fills `def` (already holding defaults) from the
** mapping `map`, reporting errors through the cfg.
**
** The table `hev_kinds` in check.c maps a file's `kind:` to its reader, so
** that `hevsim check FILE` validates any component or vehicle file.
*/
#ifndef HEVSIM_LOADERS_H
#define HEVSIM_LOADERS_H

#include "io/cfg.h"

/* Reader that validates a whole file of one kind (used by `hevsim check`). */
typedef hev_status (*hev_kind_check_fn)(hev_cfg *c, hev_node *root);

typedef struct hev_kind {
    const char *name;      /* value of the file's `kind:` key */
    hev_kind_check_fn check;
} hev_kind;

/* Registered kinds (check.c), terminated by {NULL, NULL}. */
extern const hev_kind hev_kinds[];

/* Reads `kind:` of root and checks it equals expected (error otherwise). */
hev_status hev_cfg_expect_kind(hev_cfg *c, hev_node *root, const char *expected);

/*
** One way to load a definition of any kind (loaders.c), so every module's
** hev_xxx_def_load and `hevsim check` entry behaves the same:
**   init(def)            fills the defaults (the file overrides them);
**   read(cfg, map, def)  reads the mapping into def (and may validate).
** hev_def_load_file finds path (as given, else through hev_find_data),
** checks `kind:`, reads into a heap scratch copy (definitions can be large)
** and copies it into *def only on success. hev_def_check does the same for
** an open document and discards the result.
*/
typedef void (*hev_def_init_fn)(void *def);
typedef hev_status (*hev_def_read_fn)(hev_cfg *c, hev_node *map, void *def);
hev_status hev_def_load_file(const char *path, const char *kind, hev_def_init_fn init,
                             hev_def_read_fn read, void *def, size_t size, hev_error *err);
hev_status hev_def_check(hev_cfg *c, hev_node *root, const char *kind, hev_def_init_fn init,
                         hev_def_read_fn read, size_t size);

/*
** Finds the file a reference `name` (written at node n of c's file) names:
** beside c's file (c->dir), then in the folder above it, then through
** hev_find_shipped; an absolute name as it is. Never the current directory.
** Errors are located at n: an empty name, a directory or other non-file,
** nothing found.
*/
hev_status hev_cfg_find_ref(hev_cfg *c, hev_node *n, const char *name, char *path,
                            size_t size);

/* Turns a validate() error into a located cfg error: at the node of the
** first key named by e->key inside map when present, else at map. */
hev_status hev_cfg_error_from(hev_cfg *c, hev_node *map, const hev_error *e);

/* motor_io.c: reader of a motor mapping (file root or inline) and `kind: motor` checker. */
struct hev_motor_def;
hev_status hev_motor_def_read(hev_cfg *c, hev_node *map, struct hev_motor_def *def);
hev_status hev_motor_check(hev_cfg *c, hev_node *root);

/* energy storage (battery_io.c, store_io.c) */
struct hev_battery_def;
struct hev_ultracap_def;
struct hev_store;
hev_status hev_battery_def_read(hev_cfg *c, hev_node *map, struct hev_battery_def *def);
hev_status hev_battery_check(hev_cfg *c, hev_node *root);
hev_status hev_ultracap_def_read(hev_cfg *c, hev_node *map, struct hev_ultracap_def *def);
hev_status hev_ultracap_check(hev_cfg *c, hev_node *root);
/* A mapping with `kind: battery|ultracap` (inline in a vehicle file). */
hev_status hev_store_read(hev_cfg *c, hev_node *map, struct hev_store *s);
/* Shared by the battery and ultracap readers (store_io.c). The optional
** `thermal:` mapping of map: specific_heat_j_kgk, h_w_k, coolant_temp_c (into
** *t_coolant in K; absent keys keep the values given) and, when d_entropy is
** not NULL (battery), d_entropy_j_molk. */
hev_status hev_store_thermal_read(hev_cfg *c, hev_node *map, double *specific_heat, double *h,
                                  double *t_coolant, double *d_entropy);
/* A value error `what` located at map.key when present, else at map (for
** "a must exceed b" checks of values that may be absent). */
hev_status hev_store_order_error(hev_cfg *c, hev_node *map, const char *key, const char *what);

/* transmission (transmission_io.c: planetary, torque converter, gearbox, shift, ecvt):
** readers of a mapping (file root or inline) and the `kind:` checkers. */
struct hev_planetary_def;
struct hev_tc_def;
struct hev_gearbox_def;
struct hev_shift_def;
struct hev_ecvt_def;
hev_status hev_planetary_def_read(hev_cfg *c, hev_node *map, struct hev_planetary_def *def);
hev_status hev_planetary_check(hev_cfg *c, hev_node *root);
hev_status hev_tc_def_read(hev_cfg *c, hev_node *map, struct hev_tc_def *def);
hev_status hev_tc_check(hev_cfg *c, hev_node *root);
hev_status hev_gearbox_def_read(hev_cfg *c, hev_node *map, struct hev_gearbox_def *def);
hev_status hev_gearbox_check(hev_cfg *c, hev_node *root);
hev_status hev_shift_def_read(hev_cfg *c, hev_node *map, struct hev_shift_def *def);
hev_status hev_shift_check(hev_cfg *c, hev_node *root);
hev_status hev_ecvt_def_read(hev_cfg *c, hev_node *map, struct hev_ecvt_def *def);
hev_status hev_ecvt_check(hev_cfg *c, hev_node *root);

/* chemistry (chemistry_io.c): reader of a `kind: chemistry` root and its checker. */
struct hev_chemistry;
hev_status hev_chemistry_read(hev_cfg *c, hev_node *root, struct hev_chemistry *chem);
hev_status hev_chemistry_check_file(hev_cfg *c, hev_node *root);

/* engine (engine_io.c): reader of an engine mapping and the `kind: engine` checker. */
struct hev_engine_def;
hev_status hev_engine_def_read(hev_cfg *c, hev_node *map, struct hev_engine_def *def);
hev_status hev_engine_check(hev_cfg *c, hev_node *root);

/* driveline_io.c: readers of inline body / driveline / brakes / driver mappings
** (fill defaults first: absent keys keep the def's value). Keys: body {mass_kg,
** crr, crr_speed_s_per_m, cd, frontal_area_m2, air_density_kg_per_m3,
** rotating_mass_factor}; driveline {ratio, eff_drive, eff_coast, wheel_radius_m,
** wheel_inertia_kgm2, shaft_inertia_kgm2}; brakes {max_torque_nm, blending:
** series|parallel, regen_share, regen_fade_speed_kmh}; driver {kp, ki, kff,
** brake_scale, antiwindup: clamp|backcalc|none, t_track_s, stop_speed_mps,
** stop_brake}; each may also hold source/note strings. */
struct hev_body_def;
struct hev_driveline_def;
struct hev_brake_def;
struct hev_driver_def;
hev_status hev_body_def_read(hev_cfg *c, hev_node *map, struct hev_body_def *def);
hev_status hev_driveline_def_read(hev_cfg *c, hev_node *map, struct hev_driveline_def *def);
hev_status hev_brake_def_read(hev_cfg *c, hev_node *map, struct hev_brake_def *def);
hev_status hev_driver_def_read(hev_cfg *c, hev_node *map, struct hev_driver_def *def);

/* vehicle (vehicle_io.c): the `kind: vehicle` checker. */
hev_status hev_vehicle_check(hev_cfg *c, hev_node *root);

#endif /* HEVSIM_LOADERS_H */
