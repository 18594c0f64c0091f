/*
** vehicle.h - a whole vehicle: architecture, body, driveline and the
** components it uses, read from a `kind: vehicle` YAML file.
**
** A vehicle file names each component by file (resolved relative to the
** vehicle file first, then through hev_find_data, e.g.
** `engine: ../engines/seed_diesel_1p8.yaml`) or holds it inline as a
** mapping with the component file's keys. Keys: docs/vehicles.md.
**
** The struct is public so that powertrain files (src/powertrains/pt_<arch>.c) can read
** it; treat it as read-only after hev_vehicle_load / hev_vehicle_prepare.
** It is large (component maps), so it lives on the heap: load returns an
** owned pointer, free it with hev_vehicle_free.
**
** Roles of the electric machines by architecture:
**   series:      generator = engine-driven generator, motor = traction motor
**   power_split: generator = MG1 (sun), motor = MG2 (ring side)
**   parallel:    motor = the planetary device's motor (sun)
**   bev:         motor = traction motor
*/
#ifndef HEVSIM_VEHICLE_H
#define HEVSIM_VEHICLE_H

#include <stdbool.h>

#include "hevsim/body.h"
#include "hevsim/brakes.h"
#include "hevsim/driveline.h"
#include "hevsim/driver.h"
#include "hevsim/ecvt.h"
#include "hevsim/ems_params.h"
#include "hevsim/engine.h"
#include "hevsim/gearbox.h"
#include "hevsim/motor.h"
#include "hevsim/planetary.h"
#include "hevsim/powertrain.h"
#include "hevsim/shift.h"
#include "hevsim/status.h"
#include "hevsim/store.h"
#include "hevsim/table.h"
#include "hevsim/torque_converter.h"

#ifdef __cplusplus
extern "C" {
#endif

struct hev_vehicle {
    char name[64];         /* e.g. "seed-series" */
    char path[512];        /* file it was read from ("" if built in code) */
    hev_arch arch;

    hev_body_def body;
    hev_driveline_def driveline;  /* final drive between the powertrain output and wheels */
    hev_brake_def brakes;
    hev_driver_def driver;        /* forward-looking runs */

    bool has_engine;
    hev_engine_def engine;
    bool has_generator;
    hev_motor_def generator;      /* series generator / MG1 */
    double gen_ratio;             /* generator speed / engine speed (series), - (> 0) */
    bool has_motor;
    hev_motor_def motor;          /* traction motor / MG2 / planetary motor */
    double motor_ratio;           /* motor speed / final-drive input speed (series, BEV), - */
    bool has_store;
    hev_store store;              /* definition + INITIAL state (soc_initial, temperature) */
    bool has_gearbox;
    hev_gearbox_def gearbox;
    hev_shift_def shift;          /* shift schedule parameters (conventional, parallel) */
    bool has_torque_converter;
    hev_tc_def torque_converter;
    bool has_planetary;
    hev_planetary_def planetary;
    bool has_ecvt;
    hev_ecvt_def ecvt;

    double accessory_power;       /* constant accessory load, W (electrical from the bus
                                     when there is a store, else mechanical on the engine) */
    double alternator_eff;        /* conventional: accessory power / engine shaft power, (0,1] */
    double soc_initial;           /* -, 0..1 */
    double soc_min, soc_max;      /* SOC window energy management keeps to, - */
    double temperature;           /* ambient = initial component temperature, K */
    hev_ems_params ems;           /* the vehicle's default strategy and its parameters */
    bool op_line_given;           /* op_line comes from the file's `operating_line:` instead
                                     of hev_engine_operating_line (checked feasible at load) */

    /* ---- precomputed at load (hev_vehicle_prepare); read-only ---------- */
    double m_eff;                 /* equivalent translational mass, kg */
    double f_traction_flat;       /* the tyres' tractive limit on the level, N
                                     (hev_body_traction_limit at 0; it scales with cos) */
    double f_brake_flat;          /* their braking limit on the level, mu m g, N */
    double j_wheels;              /* rotating inertia reflected to the wheels, kg*m^2 */
    hev_table1d op_line;          /* engine operating line: speed (rad/s) vs brake power (W) */
    double p_engine_max;          /* largest brake power on the operating line, W */
    double p_engine_best;         /* brake power of best efficiency on the line, W */
    double eta_engine_best;       /* brake efficiency there, - */
    double fuel_top_power;        /* fuel map: highest power breakpoint (power-axis maps), W */
    double co2_per_kg_fuel;       /* kg CO2 per kg fuel */
    /* emission/fuel temperature factors at the engine's thermostat
    ** temperature (hev_engine_temp_factor), -, used by every engine
    ** evaluation; like the fields above, refreshed by preparing the vehicle */
    double lambda_hot[HEV_SPECIES_COUNT];
    /* ideal_parallel with a motor, at its fixed speed (half the maximum): the
    ** envelope's motoring and braking mechanical powers, the
    ** electrical powers at them (drawn; fed, as a magnitude) and the braking
    ** power whose output feeds the accessories (pt_ideal_parallel.c); 0
    ** otherwise */
    double ip_p_drive, ip_p_regen, ip_e_drive, ip_e_regen, ip_regen_for_acc;
};

/* While on, loads keep the component files they read (the definition read
** from each, by file, the overrides applied to it and the definition it
** started from) for later loads in this process: a study that loads one
** vehicle many times with different overrides reads each unchanged
** component file once (`hevsim sweep` and `optimize` turn it on). Results
** are the same; a file that changed is read again. Off (the default) frees
** what is held. Thread-safe. */
void hev_vehicle_cache(bool on);

/* Reads a `kind: vehicle` file (path, or a name under data/vehicles/ via
** hev_find_data) and prepares it. Errors are located (file:line:col: key). */
hev_status hev_vehicle_load(const char *path, hev_vehicle **out, hev_error *err);
/* A bare name ("power-split") is data/vehicles/<name>.yaml on the data path
** (never a file of the current directory); a name with a '/' or an
** extension is a path, read as given. Loads and prepares it. */
hev_status hev_vehicle_load_by_name(const char *name, hev_vehicle **out, hev_error *err);
/* Parses vehicle YAML text held in memory; `name` is used in messages and
** component paths are resolved relative to `dir` (NULL: current directory). */
hev_status hev_vehicle_load_string(const char *name, const char *text, const char *dir,
                                   hev_vehicle **out, hev_error *err);
void hev_vehicle_free(hev_vehicle *veh);

/* One change to a vehicle file before it is read: a dotted key path into
** the file ("body.mass_kg", "ems.soc_target", "driveline.ratio") and the
** new value as YAML text ("1500", "0.55", "rule", "[0, 45]"). */
typedef struct hev_override {
    const char *key;
    const char *value;
} hev_override;

/* Like hev_vehicle_load_by_name, with the overrides applied to the file's
** document before it is read (so every check a file gets applies to them).
** An override of a key inside a component given by file name
** ("engine.max_speed_rpm" with `engine: FILE`) is applied to that file's
** document as it is read for this vehicle; "scale.*" keys resize components
** (hevsim/scale.h; the `scale:` mapping is added when absent). An invalid
** override value is reported as "--set KEY=VALUE: key: what is wrong". */
hev_status hev_vehicle_load_with(const char *name, const hev_override *ov, int n_ov,
                                 hev_vehicle **out, hev_error *err);

/* A vehicle of an architecture with every component at its default
** (seed presets); not prepared. NULL on allocation failure. */
hev_vehicle *hev_vehicle_new(hev_arch arch);
/* Validates every component and computes the precomputed fields. Call after
** changing fields by hand. */
hev_status hev_vehicle_prepare(hev_vehicle *veh, hev_error *err);

/* Read-only accessors, for bindings that do not mirror the struct (the
** Python package): the vehicle's name and file, architecture, test mass
** (body.mass, kg), whether it has an engine / a store / a motor / a stepped
** gearbox, and its engine (NULL without). */
const char *hev_vehicle_name(const hev_vehicle *veh);
const char *hev_vehicle_path(const hev_vehicle *veh);
hev_arch hev_vehicle_arch(const hev_vehicle *veh);
double hev_vehicle_mass(const hev_vehicle *veh);
bool hev_vehicle_has_engine(const hev_vehicle *veh);
bool hev_vehicle_has_store(const hev_vehicle *veh);
bool hev_vehicle_has_motor(const hev_vehicle *veh);
bool hev_vehicle_has_gearbox(const hev_vehicle *veh);
const hev_engine_def *hev_vehicle_engine(const hev_vehicle *veh);
/* The engine's idle and maximum speeds, rad/s (0 without an engine). */
double hev_vehicle_engine_idle_speed(const hev_vehicle *veh);
double hev_vehicle_engine_max_speed(const hev_vehicle *veh);

/* Lists the shipped vehicles (vehicles/NAME.yaml in each data search
** directory, io.h: HEVSIM_DATA_PATH first, then the data directory; the first
** holding a name wins): fn(name, path, ctx) in name order. Returns the count
** (-1 on error). */
typedef void (*hev_vehicle_list_fn)(const char *name, const char *path, void *ctx);
int hev_vehicle_list(hev_vehicle_list_fn fn, void *ctx);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_VEHICLE_H */
