/*
** driveline.h - final drive and wheels (MODELS.md section 7).
**
** The final drive couples its input shaft (the transmission / ECVT output)
** to the driven wheels:  w_shaft = ratio * w_wheel,  w_wheel = v / r_wheel.
** Torque passes with an efficiency chosen by the direction of power flow:
**   driving (shaft -> wheels, T_wheel*w >= 0):  T_wheel = T_shaft*ratio*eff_drive
**   coasting/regen (wheels -> shaft):           T_wheel = T_shaft*ratio/eff_coast
** (so the loss is always >= 0). Direction is judged from the sign of the
** wheel torque for forward motion (w >= 0); a vehicle does not run backwards
** in hevsim. Signs: torque > 0 propels, speeds >= 0 forward.
*/
#ifndef HEVSIM_DRIVELINE_H
#define HEVSIM_DRIVELINE_H

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hev_driveline_def {
    double ratio;          /* final drive ratio w_shaft / w_wheel, - (> 0) */
    double eff_drive;      /* efficiency shaft -> wheels, - (0, 1] */
    double eff_coast;      /* efficiency wheels -> shaft (regen, engine braking), - (0, 1] */
    double wheel_radius;   /* dynamic rolling radius, m (> 0) */
    double wheel_inertia;  /* inertia of ALL wheels (+ hubs, brake discs, half-shafts), kg*m^2 (>= 0) */
    double shaft_inertia;  /* final-drive input shaft / differential inertia, kg*m^2 (>= 0),
                              reflected to the wheels by ratio^2 */
} hev_driveline_def;

/*
** Defaults: a mid-size front-drive car. wheel_radius 0.336 m and
** wheel_inertia 4 x 0.815 kg*m^2 from FASTSim's 2016 Kia Optima Hybrid row
** (../shared/reference-vehicles, wheel_radius_m, wheel_inertia_kg_m2 x
** num_wheels); ratio 3.5, eff 0.97 both ways and shaft_inertia 0 are round
** documented choices (docs/vehicle-body.md), not data.
*/
hev_driveline_def hev_driveline_def_default(void);
/* Checks every field; err->key names the wrong one ("driveline.ratio"). */
hev_status hev_driveline_def_validate(const hev_driveline_def *d, hev_error *err);

/* Wheel speed for vehicle speed v (m/s): v / r_wheel, rad/s. */
double hev_driveline_wheel_speed(const hev_driveline_def *d, double v);
/* Final-drive input shaft speed for vehicle speed v: ratio * v / r_wheel, rad/s. */
double hev_driveline_shaft_speed(const hev_driveline_def *d, double v);
/* Wheel torque (N*m) <-> tractive force at the contact patch (N): F = T / r. */
double hev_driveline_force_from_torque(const hev_driveline_def *d, double wheel_torque);
double hev_driveline_torque_from_force(const hev_driveline_def *d, double force);

/* Shaft torque (N*m) needed for a wheel torque (N*m), efficiency by power direction. */
double hev_driveline_shaft_torque(const hev_driveline_def *d, double wheel_torque);
/* Wheel torque (N*m) delivered by a shaft torque (N*m) (inverse of the above). */
double hev_driveline_wheel_torque(const hev_driveline_def *d, double shaft_torque);
/* Power lost in the final drive (W, >= 0) when transmitting wheel_torque at wheel speed w. */
double hev_driveline_loss(const hev_driveline_def *d, double wheel_torque, double w_wheel);

/*
** Rotating inertia seen at the wheels, kg*m^2:
**   J = wheel_inertia + (shaft_inertia + j_upstream) * ratio^2,
** where j_upstream is the inertia already reflected to the final-drive input
** shaft by the transmission (kg*m^2; 0 if none). Divide by r_wheel^2 for the
** equivalent mass (hev_body_equiv_mass).
*/
double hev_driveline_inertia_at_wheels(const hev_driveline_def *d, double j_upstream);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_DRIVELINE_H */
