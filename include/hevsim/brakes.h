/*
** brakes.h - friction brakes and regen/friction blending (MODELS.md section 7).
**
** Torques here are at the WHEELS (N*m), negative = braking (decelerating a
** forward-moving vehicle). A braking demand T_dem < 0 is split into a regen
** request T_regen (for the electric machine, reflected to the wheels) and a
** friction torque T_fric, T_regen + T_fric = T_dem unless the friction
** brakes saturate (then `unmet` > 0).
**
** Blending rules (documented choice, docs/vehicle-body.md):
**  HEV_BLEND_SERIES   regen first: |T_regen| = min(regen_max, fade(v)*|T_dem|),
**                     friction takes the rest.
**  HEV_BLEND_PARALLEL fixed share: |T_regen| = min(regen_max,
**                     regen_share*fade(v)*|T_dem|) (e.g. the front-axle share
**                     of the braking on a front-drive car), friction the rest.
**  fade(v) = clamp(v / regen_fade_speed, 0, 1): regen fades out linearly
**  below regen_fade_speed (default 5 km/h) where the machine cannot brake
**  efficiently and the vehicle must be held by friction.
** Energy: friction_power = |T_fric| * w_wheel (W, >= 0) is dissipated heat;
** the regen share is the machine's business (its own losses and the store).
*/
#ifndef HEVSIM_BRAKES_H
#define HEVSIM_BRAKES_H

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum hev_blend_rule {
    HEV_BLEND_SERIES = 0,   /* regen first, friction the rest */
    HEV_BLEND_PARALLEL = 1  /* fixed regen share of every braking demand */
} hev_blend_rule;

typedef struct hev_brake_def {
    double max_torque;        /* friction brake torque capacity, all wheels, N*m (> 0) */
    hev_blend_rule rule;      /* blending rule */
    double regen_share;       /* PARALLEL: share of the demand given to regen, - [0, 1] */
    double regen_fade_speed;  /* speed below which regen fades linearly to 0, m/s (>= 0;
                                 0 = no fade) */
} hev_brake_def;

/*
** Defaults: max_torque 6000 N*m (about 1.2 g at 0.336 m radius for 1600 kg:
** enough for any standard cycle), SERIES, regen_share 0.6, fade speed 5 km/h.
*/
hev_brake_def hev_brake_def_default(void);
hev_status hev_brake_def_validate(const hev_brake_def *d, hev_error *err);

typedef struct hev_brake_in {
    double torque_demand; /* total wheel torque demanded for braking, N*m (< 0 brakes;
                             >= 0 gives zero outputs) */
    double speed;         /* vehicle speed, m/s (>= 0), for the fade */
    double wheel_speed;   /* wheel speed, rad/s (>= 0), for the friction power */
    double regen_max;     /* regen torque available at the wheels (motor and store
                             limits reflected), magnitude, N*m (>= 0) */
} hev_brake_in;

typedef struct hev_brake_out {
    double regen_torque;    /* wheel torque requested from the machine, N*m (<= 0) */
    double friction_torque; /* friction brake torque at the wheels, N*m (<= 0) */
    double unmet;           /* braking demand not met (friction saturated), N*m (>= 0) */
    double friction_power;  /* heat dissipated in the friction brakes, W (>= 0) */
} hev_brake_out;

/* Splits a braking demand (pure function, no state). */
void hev_brake_blend(const hev_brake_def *d, const hev_brake_in *in, hev_brake_out *out);

/* Wheel braking torque demanded by a brake pedal command in [0, 1]: -pedal*max_torque, N*m. */
double hev_brake_pedal_torque(const hev_brake_def *d, double pedal);

/* Regen fraction fade(v) in [0, 1] for vehicle speed v (m/s). */
double hev_brake_regen_fade(const hev_brake_def *d, double v);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_BRAKES_H */
