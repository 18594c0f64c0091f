/*
** planetary.h - simple planetary gear set and the clutch modes of the seed's
** conceptual input-split system (Fig. 3.25, Table 3.4, Eqs. 3.50-3.64).
**
** Layout (Fig. 3.25): engine -clutch 1- carrier (C); motor -clutch 2- sun (S);
** ring (R) -clutch 3- transmission input shaft (tx). A clutch state is written
** as three digits c1 c2 c3 (1 = engaged), e.g. 011 = engine declutched.
**
** Kinematic constraint (Eq. 3.50, teeth; Eq. 3.51 the same with radii):
**     N_S*w_S + N_R*w_R - (N_S + N_R)*w_C = 0
** Lossless steady torque balance, torques applied ON the members by their
** shafts:  tau_S : tau_R : tau_C = N_S : N_R : -(N_S + N_R), so that
** tau_S*w_S + tau_R*w_R + tau_C*w_C = 0 for every speed triple.
**
** Sign conventions of this API:
**   tau_eng, tau_mot  torque the machine puts INTO the gear set at its shaft,
**                     > 0 along the shaft's positive rotation; p_eng =
**                     tau_eng*w_eng, p_mot = tau_mot*w_mot are the shaft
**                     powers the machines deliver (> 0: motoring/driving,
**                     < 0: generating/absorbing).
**   tau_tx            torque DELIVERED to the transmission input shaft;
**                     p_tx = tau_tx*w_tx > 0 propels the vehicle.
**   Lossless: p_tx = p_eng + p_mot (Eq. 3.61 generalised to every mode).
** Table 3.4's sign columns are read as the signs of the power each shaft
** puts into the gear set: motor = sign(p_mot), engine = sign(p_eng),
** tx input = -sign(p_tx) (the table writes "-" for the tx input whenever the
** vehicle is driven). Under that reading every row of the table is
** consistent with the power balance (docs/transmission.md).
** Note: in mode 011 the sun and ring turn in opposite senses (Eq. 3.52): at
** positive vehicle speed the motor turns backwards, so a motor that
** propels has tau_mot < 0 and w_mot < 0 (p_mot > 0).
**
** Reflected inertias follow energy, J_ref = J*(w_src/w_target)^2; the seed's
** printed 101 and 110 inertia formulas use the wrong ratio (scrambled) and
** are NOT reproduced (docs/transmission.md). In 111 the seed's sum of
** per-path reflections (each path with the other input held) is used.
*/
#ifndef HEVSIM_PLANETARY_H
#define HEVSIM_PLANETARY_H

#include <stdbool.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hev_planetary_def {
    double n_sun;       /* sun teeth N_S (or radius r_S, any unit), > 0 */
    double n_ring;      /* ring teeth N_R (or radius r_R, same unit), > n_sun */
    double mesh_eff;    /* mesh efficiency per power path in (0, 1]; 1 = seed
                           (lossless). Applied as eff^sign(p_source) to each
                           source's power on its way to the driven shaft. */
    double j_sun;       /* inertia of the sun gear itself, kg*m^2, >= 0 */
    double j_carrier;   /* inertia of carrier + pinions, kg*m^2, >= 0 */
    double j_ring;      /* inertia of the ring gear itself, kg*m^2, >= 0 */
    double v_still;     /* vehicle speed below which the vehicle counts as
                           stationary (modes 110), m/s, > 0 */
} hev_planetary_def;

/* Defaults: N_S = 30, N_R = 78 (the Prius-like set of data/ecvt), lossless,
** zero member inertias, v_still = 0.1 m/s. */
hev_planetary_def hev_planetary_def_default(void);
hev_status hev_planetary_def_validate(const hev_planetary_def *def, hev_error *err);
/* Reads a file of kind `planetary` (keys: n_sun, n_ring, mesh_efficiency,
** j_sun_kgm2, j_carrier_kgm2, j_ring_kgm2, v_still_mps, source). */
hev_status hev_planetary_def_load(const char *path, hev_planetary_def *def, hev_error *err);

/* Eq. 3.50: the constraint residual N_S*w_s + N_R*w_r - (N_S+N_R)*w_c, rad/s*teeth. */
double hev_pg_residual(const hev_planetary_def *def, double w_s, double w_c, double w_r);
/* Eq. 3.50 solved for one member (the others given), rad/s. */
double hev_pg_sun_speed(const hev_planetary_def *def, double w_c, double w_r);
double hev_pg_carrier_speed(const hev_planetary_def *def, double w_s, double w_r);
double hev_pg_ring_speed(const hev_planetary_def *def, double w_s, double w_c);

/* Lossless steady torque balance from the carrier torque tau_c (N*m, applied
** on the carrier): tau_s = -N_S/(N_S+N_R)*tau_c, tau_r = -N_R/(N_S+N_R)*tau_c
** (torques applied ON sun and ring). Either pointer may be NULL. */
void hev_pg_torques_from_carrier(const hev_planetary_def *def, double tau_c,
                                 double *tau_s, double *tau_r);

/* Clutch states (c1 c2 c3 as a 3-bit number, c1 = most significant). */
typedef enum hev_pg_clutch {
    HEV_PG_CLUTCH_011 = 3, /* engine declutched, carrier held */
    HEV_PG_CLUTCH_101 = 5, /* motor declutched, sun held */
    HEV_PG_CLUTCH_110 = 6, /* transmission declutched, ring held */
    HEV_PG_CLUTCH_111 = 7  /* all engaged */
} hev_pg_clutch;

/* The seven operating modes of Table 3.4. */
typedef enum hev_pg_mode {
    HEV_PG_REGEN = 0,          /* 011 tx -> ring -> sun -> motor; signs mot -, eng 0, tx + */
    HEV_PG_EV,                 /* 011 motor -> sun -> ring -> tx;  +, 0, - */
    HEV_PG_ENGINE_ONLY,        /* 101 engine -> carrier -> ring;   0, +, - */
    HEV_PG_CRANKING,           /* 110 motor -> sun -> carrier -> engine; +, -, 0 */
    HEV_PG_STATIONARY_CHARGE,  /* 110 engine -> carrier -> sun -> motor; -, +, 0 */
    HEV_PG_HYBRID_DRIVE,       /* 111 engine + motor -> ring; +, +, - */
    HEV_PG_ENGINE_CHARGE,      /* 111 engine -> ring + sun -> motor; -, +, - */
    HEV_PG_MODE_COUNT
} hev_pg_mode;

hev_pg_clutch hev_pg_mode_clutch(hev_pg_mode mode);
const char *hev_pg_mode_name(hev_pg_mode mode); /* "regen", "ev", ... */

/* Table 3.4 sign pattern of a mode: signs of the power each shaft puts into
** the gear set (+1, 0, -1): motor, engine, tx input. */
typedef struct hev_pg_signs {
    int mot, eng, tx;
} hev_pg_signs;
hev_pg_signs hev_pg_mode_signs(hev_pg_mode mode);

/* One evaluation of a clutch mode (inputs of Eqs. 3.52-3.64). */
typedef struct hev_pg_input {
    hev_pg_mode mode;
    double w_eng;       /* engine shaft speed, rad/s (used by 101, 111) */
    double tau_eng;     /* engine shaft torque into the set, N*m (101, 111) */
    double j_eng;       /* lumped inertia on the engine shaft, kg*m^2 */
    double w_mot;       /* motor shaft speed, rad/s (used by 011, 110, 111) */
    double tau_mot;     /* motor shaft torque into the set, N*m (011, 110, 111) */
    double j_mot;       /* lumped inertia on the motor shaft, kg*m^2 */
    double j_tx_shaft;  /* inertia of the tx input shaft itself, kg*m^2 */
    double j_eng_shaft; /* inertia of the engine-side shaft itself (110), kg*m^2 */
    double v_vehicle;   /* vehicle speed, m/s (110 needs |v| <= v_still) */
} hev_pg_input;

typedef struct hev_pg_result {
    hev_pg_mode mode;
    hev_pg_clutch clutch;
    /* member speeds, rad/s; they satisfy Eq. 3.50 */
    double w_sun, w_carrier, w_ring;
    /* shaft quantities in this API's conventions (see top of file) */
    double w_eng, w_mot, w_tx;       /* rad/s; a declutched machine's speed is
                                        copied from the input, its power is 0 */
    double tau_eng, tau_mot, tau_tx; /* N*m */
    double p_eng, p_mot, p_tx;       /* W; lossless: p_tx = p_eng + p_mot */
    double p_loss;                   /* mesh loss, W, >= 0 (0 when mesh_eff = 1) */
    /* the seed's model output literally: the driven shaft's speed, torque and
       lumped inertia (tx input for 011/101/111, engine shaft for 110) */
    double w_out;                    /* rad/s */
    double tau_out;                  /* N*m, torque delivered to the driven shaft */
    double j_out;                    /* kg*m^2 */
    /* 111 only: tau_mot minus the motor torque that balances tau_eng in
       steady state (-N_S/(N_S+N_R)*tau_eng), N*m; a nonzero value means the
       members accelerate (the seed's power-sum model, Eq. 3.61-3.62) */
    double balance_residual;
    hev_pg_signs signs;              /* observed power signs (Table 3.4 sense) */
    bool signs_ok;                   /* observed signs fit the mode's pattern
                                        (a zero power fits any sign) */
} hev_pg_result;

/*
** Evaluates a clutch mode: Eqs. 3.52-3.54 (011), 3.55-3.57 (101), 3.58-3.60
** (110), 3.61-3.64 (111). Always fills *out (finite numbers). Returns
**   HEV_ERR_MODE   the command is invalid: a 110 mode with |v| > v_still
**                  (clutch 3 open / cranking while moving), or the powers'
**                  signs contradict the mode's Table 3.4 pattern (signs_ok
**                  false) -- e.g. "regen" with a motoring torque;
**   HEV_ERR_ARG    bad mode or non-finite input;
**   HEV_OK         otherwise.
** In 111 tau_tx = (p_eng + p_mot)/w_tx (Eq. 3.62); when |w_tx| < 1e-9 rad/s
** the static balance tau_tx = N_R/(N_S+N_R)*tau_eng is used instead.
*/
hev_status hev_pg_eval(const hev_planetary_def *def, const hev_pg_input *in,
                       hev_pg_result *out);

/*
** Mode 111 for the parallel powertrain: given the transmission-input speed
** w_tx and torque demand tau_tx (delivered, N*m) and a chosen engine speed
** w_eng and torque tau_eng, returns the motor speed from Eq. 3.50 and the
** motor torque from the power sum (Eq. 3.61): tau_mot = (tau_tx*w_tx -
** tau_eng*w_eng)/w_mot (mesh losses included when mesh_eff < 1). out->mode is
** HYBRID_DRIVE or ENGINE_CHARGE by the sign of p_mot. Returns
** HEV_ERR_INFEASIBLE when |w_mot| < 1e-6 rad/s and the motor power needed is
** not zero (no torque can supply power at zero speed).
*/
hev_status hev_pg_hybrid_split(const hev_planetary_def *def, double w_tx, double tau_tx,
                               double w_eng, double tau_eng, hev_pg_result *out);

/*
** Mode 111, static equilibrium: given w_tx, tau_tx and a chosen w_eng, the
** engine and motor torques that balance the set in steady state:
** tau_eng = (N_S+N_R)/N_R*tau_tx, tau_mot = -N_S/N_R*tau_tx (lossless;
** balance_residual = 0).
*/
hev_status hev_pg_hybrid_static(const hev_planetary_def *def, double w_tx, double tau_tx,
                                double w_eng, hev_pg_result *out);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_PLANETARY_H */
