/*
** scale.h - component scaling for design studies (docs/sweep.md, "Scaling
** rules"): an engine or an electric machine resized to a new peak power, a
** battery pack re-arranged to a new number of cells, and the vehicle's mass
** following each change.
**
** The rule for the engine and the machines is the photographic one that
** FASTSim applies to its power-based maps (efficiency as a function of the
** fraction of rated power, NREL/fastsim fastsim/vehicle.py: fc_kw_out_array =
** fc_max_kw * fc_perc_out_array): with k = P_new / P_old every extensive
** quantity is multiplied by k at the same speeds - the torque curves, the
** torque or power axis of the maps and the fuel rate (so the efficiency at a
** given speed and fraction of the peak torque is unchanged), the friction
** torques, the rotor/crank inertia, the governor gains, the coolant's heat
** capacity and its loss to ambient - so that speed and temperature
** trajectories at the same fraction of load are unchanged. Speed limits,
** accessories and emission indices (per kg of fuel) stay.
** The mass follows FASTSim's component masses (set_veh_mass there):
** engine fc_max_kw / fc_kw_per_kg, machine mc_pe_kg_per_kw * mc_max_kw, the
** pack from its cells (hev_battery_mass).
*/
#ifndef HEVSIM_SCALE_H
#define HEVSIM_SCALE_H

#include "hevsim/engine.h"
#include "hevsim/motor.h"
#include "hevsim/status.h"

struct hev_vehicle;

/* FASTSim's default specific powers (RustVehicle defaults): fuel converter
** fc_kw_per_kg = 2.13 kW/kg, motor + power electronics mc_pe_kg_per_kw =
** 0.833 kg/kW. */
#define HEV_SCALE_ENGINE_KW_PER_KG 2.13
#define HEV_SCALE_MOTOR_KG_PER_KW 0.833

/* Peak brake power on the max-torque curve, W (the exact maximum of tau(w)*w
** of the piecewise-linear curve, up to w_max). */
double hev_engine_def_peak_power(const hev_engine_def *def);
/* Peak motoring power on the envelope, W (the same maximum, up to max_speed). */
double hev_motor_def_peak_power(const hev_motor_def *def);

/* Multiplies the engine's extensive quantities by k (> 0), see above. */
hev_status hev_engine_def_scale(hev_engine_def *def, double k, hev_error *err);
/* Multiplies the machine's torques, torque axes, spin losses and inertia by
** k (> 0) and refits its loss models (hev_motor_def_prepare). */
hev_status hev_motor_def_scale(hev_motor_def *def, double k, hev_error *err);

/* What to scale in a vehicle: a power <= 0 or a cell count <= 0 leaves that
** component as it is. */
typedef struct hev_scale {
    double engine_power;      /* W, new engine peak power */
    double motor_power;       /* W, new traction motor / MG2 peak power */
    double generator_power;   /* W, new generator / MG1 peak power */
    int cells_series;         /* battery cells in series */
    int cells_parallel;       /* battery strings in parallel */
    double engine_kw_per_kg;  /* engine specific power, kW/kg (> 0) */
    double motor_kg_per_kw;   /* machine mass per power, kg/kW (>= 0) */
} hev_scale;

/* No change, FASTSim's specific powers. */
hev_scale hev_scale_none(void);

/*
** Applies s to a vehicle that was read but not prepared: resizes the
** components, moves the operating line given in the file along with the
** engine's power (same speeds at the same fraction of power) and adds the
** components' mass changes to body.mass_kg. err->key names the scale key at
** fault ("scale.engine_power_kw": no engine, a non-positive mass).
*/
hev_status hev_vehicle_scale(struct hev_vehicle *v, const hev_scale *s, hev_error *err);

#endif /* HEVSIM_SCALE_H */
