/*
** torque_converter.h - hydrodynamic torque converter with lock-up clutch
** (seed Section 3.4.2, Eqs. 3.65-3.73, Fig. 3.28).
**
** Definitions (Eqs. 3.65-3.68; the extraction lost the square roots):
**   speed ratio  s_r = w_turbine / w_pump
**   torque ratio tau_r = tau_turbine / tau_pump        (curve f(s_r))
**   K-factor     K = N_pump[rpm] / sqrt(tau_pump[N*m]) (curve K(s_r))
**   C-factor     C = w_pump[rad/s] / sqrt(tau_pump)  = K * pi/30
** Standard capacity relation: tau_pump = (N_pump / K(s_r))^2.
**
** Step (Eqs. 3.69-3.73), pump = transmission input shaft (tx_in):
**   tau_out = tau_in * tau_r * eta_tc(s_r)       (3.69)
**   w_out   = w_in * s_r                         (3.70)
**   J_out   = J_in * tau_r^2 + J_tc               (3.71, the seed's form)
**   s_r = 1                                 locked
**       = min(w_in, w_out_prev + k_w*dt)/w_in  unlocked, w_in >= w_coast
**       = s_r|coast(tau_in, w_in)           unlocked, w_in <  w_coast
**   tau_r = 1 locked, f(s_r) otherwise.
** Interpretation: eta_tc of Eq. 3.69 is an EXTRA calibratable loss factor
** (table vs s_r, default 1); the converter's efficiency reported is
** P_out/P_in = s_r * tau_r * eta_tc, so with the default it is s_r*tau_r.
** s_r|coast is the look-up "lookup(tau_in, w_in)" of Eq. 3.72, realised as
** the inverse of the capacity curve: the s_r at which (N_in/K(s_r))^2 =
** tau_in (clamped to the table's s_r range; s_r = 0 if w_in <= 0; the
** table's top s_r if tau_in <= the capacity there).
** Sign convention: tau_in > 0 drives the turbine (engine side drives).
*/
#ifndef HEVSIM_TORQUE_CONVERTER_H
#define HEVSIM_TORQUE_CONVERTER_H

#include <stdbool.h>

#include "hevsim/status.h"
#include "hevsim/table.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hev_tc_def {
    hev_table1d torque_ratio; /* tau_r vs s_r (x: -, y: -), x in [0, ~1] */
    hev_table1d k_factor;     /* K vs s_r, y in rad/s/sqrt(N*m) (= C-factor;
                                 files give rpm/sqrt(N*m)), increasing */
    hev_table1d eta;          /* extra efficiency factor vs s_r, (0, 1]; default 1 */
    double k_w;               /* slip-rate limit k_omega: max rise of turbine
                                 speed per second when unlocked, rad/s^2, > 0 */
    double w_coast;           /* pump speed below which the converter coasts, rad/s, >= 0 */
    double j_tc;              /* converter (turbine side) inertia J_tc, kg*m^2, >= 0 */
    double eta_locked;        /* efficiency when locked, (0, 1], default 1 */
    /* precomputed by hev_tc_def_prepare (0: not prepared; refreshed by preparing
    ** the vehicle): the coupling ratio smax = min(1, last K breakpoint) with K and
    ** the gain there, and whether the steady residual falls along the K
    ** breakpoints for every load (gain non-increasing, K non-decreasing, ratios
    ** >= 0), which lets hev_tc_steady_seg try a previous solve's segment */
    bool prepared, seg_monotone;
    double prep_smax, prep_k, prep_gain;
} hev_tc_def;

/* The preset data/transmissions/tc_generic.yaml, built in (same numbers). */
hev_tc_def hev_tc_def_default(void);
hev_status hev_tc_def_validate(const hev_tc_def *def, hev_error *err);
/* Fills def's precomputed fields (above) from its tables. */
void hev_tc_def_prepare(hev_tc_def *def);
/* Reads a file of kind `torque_converter`. */
hev_status hev_tc_def_load(const char *path, hev_tc_def *def, hev_error *err);

typedef enum hev_tc_mode {
    HEV_TC_CONVERTING = 0, /* unlocked, w_in >= w_coast */
    HEV_TC_LOCKED,         /* lock-up clutch closed: s_r = tau_r = 1 */
    HEV_TC_SHIFTING,       /* unlocked because the gearbox is shifting */
    HEV_TC_COASTING        /* unlocked, w_in < w_coast */
} hev_tc_mode;

typedef struct hev_tc_state {
    double w_out; /* turbine speed at the end of the last step, rad/s */
} hev_tc_state;

typedef struct hev_tc_input {
    double w_in;   /* pump (tx input shaft) speed, rad/s */
    double tau_in; /* torque on the pump (tx input shaft), N*m */
    double j_in;   /* inertia on the tx input shaft, kg*m^2 */
    bool lockup;   /* lock-up command (from the controller, Eq. 3.84) */
    bool shifting; /* the gearbox is shifting (forces unlocked) */
} hev_tc_input;

typedef struct hev_tc_output {
    hev_tc_mode mode;
    double s_r;        /* speed ratio, - */
    double tau_r;      /* torque ratio, - */
    double eta;        /* efficiency P_out/P_in = s_r*tau_r*eta_tc (1*eta_locked locked), - */
    double w_out;      /* turbine speed, rad/s */
    double tau_out;    /* turbine torque, N*m */
    double j_out;      /* inertia on the turbine shaft, kg*m^2 */
    double tau_pump;   /* capacity torque (N_in/K(s_r))^2 absorbed by the pump
                          when unlocked, N*m (tau_in when locked) */
    double p_loss;     /* power lost, w_in*tau_in - w_out*tau_out, W */
} hev_tc_output;

void hev_tc_state_init(hev_tc_state *st, double w_out);
/* One step (Eqs. 3.69-3.73). Returns HEV_ERR_ARG for non-finite inputs or dt <= 0. */
hev_status hev_tc_step(const hev_tc_def *def, hev_tc_state *st, const hev_tc_input *in,
                       double dt, hev_tc_output *out);

/* tau_r = f(s_r) (curve value, s_r clamped to the table). */
double hev_tc_torque_ratio(const hev_tc_def *def, double s_r);
/* K(s_r) in rad/s/sqrt(N*m). */
double hev_tc_k_factor(const hev_tc_def *def, double s_r);
/* Capacity torque (w_pump/K(s_r))^2 with w in rad/s and K in rad/s/sqrt(N*m), N*m. */
double hev_tc_pump_torque(const hev_tc_def *def, double w_pump, double s_r);
/* Eq. 3.79: s_r from a C-factor (rad/s/sqrt(N*m)), inverse of the K curve. */
hev_status hev_tc_speed_ratio_from_c(const hev_tc_def *def, double c_factor, double *s_r);
/*
** Steady (backward) use: the pump speed at which the converter absorbs
** tau_pump (> 0) with the turbine at w_turbine (>= 0): solves
** tau_pump = (w_p/K(w_t/w_p))^2 for w_p >= w_t. Returns the speed ratio too.
*/
/* Turbine torque per pump torque when unlocked: tau_r(s) * eta_tc(s), -. */
double hev_tc_gain(const hev_tc_def *def, double s_r);
/*
** Steady point of the unlocked converter delivering turbine torque tau_t
** (> 0) at turbine speed w_t (>= 0) (Eqs. 3.65-3.69): the speed ratio s at
** which gain(s) * (w_t/(s K(s)))^2 = tau_t (the turbine torque falls with
** s; bracketed by the capacity table's break points, then Brent), the pump speed w_t/s and torque tau_t/gain(s). At stall
** (w_t = 0) s = 0. A torque the converter can pass at its coupling point
** (the table's top ratio, at most 1) is passed there.
*/
void hev_tc_steady(const hev_tc_def *def, double w_t, double tau_t, double *w_p, double *tau_p,
                   double *s);
/* hev_tc_steady, bit for bit, with a segment hint: *seg (in: an index of
** the capacity table's axis to try first, a previous solve's; -1: none; out:
** the segment of this solve, -1 when none was searched). Only a prepared
** converter whose residual falls along its breakpoints (seg_monotone) uses
** the hint: then the segment with F(x[i]) > 0 >= F(x[i+1]) is the one the
** bisection over the break points finds, checked with two evaluations. A
** search over loads at one turbine speed (the conventional car's deliverable
** share) mostly stays on one segment. */
void hev_tc_steady_seg(const hev_tc_def *def, double w_t, double tau_t, double *w_p,
                       double *tau_p, double *s, int *seg);
hev_status hev_tc_solve_pump_speed(const hev_tc_def *def, double w_turbine, double tau_pump,
                                   double *w_pump, double *s_r);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_TORQUE_CONVERTER_H */
