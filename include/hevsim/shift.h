/*
** shift.h - transmission controller: gear selection, shift timing and the
** torque-converter lock-up command (seed Section 3.4.4, Eqs. 3.77-3.84).
**
** Each step, when no shift is in progress (k = current gear, g_k its ratio):
**  1. Input-speed estimate (3.77-3.79): w_tc_out = g_k*w_out;
**     w_in = w_tc_out if locked, w_tc_out/s_r if unlocked (s_r given, e.g.
**     from hev_tc_speed_ratio_from_c; s_r <= 0 is treated as locked, and
**     so is overrun, s_r >= 1, where the pump idles on the engine's
**     governor and the gear's speed is the turbine's).
**  2. Load rate (3.80): L_r = tau_in / tau_max(w_in), tau_max the motor's
**     (EV), the engine's (ICE) or their sum (HYBRID), from callbacks.
**  3. Up-shift (3.81, exact inequality used here):
**        k < n  and  w_up = w_in*g_{k+1}/g_k >= w_up_min  and
**        L_up = (tau_in*g_k/g_{k+1}) / tau_max(w_up) <= L_up_f
**     or (overspeed) k < n and w_in > w_in_max.
**     L_up is the load rate predicted in the next higher gear at the speed
**     that gear gives, for the same output torque.
**  4. Down-shift (3.82, exact inequality used here), only if no up-shift:
**        k > 1  and  w_dn = w_in*g_{k-1}/g_k <= w_in_max  and
**        ( L_r > L_dn_f  or  w_in < w_dn_min ).
**  5. A command is applied only when the time in gear >= t_min_gear; then
**     the gear changes by one, shifting = 1 for t_gsh (3.83), and the time in
**     gear restarts when the shift ends.
**  Standstill: when |w_out| <= w_out_still and not shifting, gear 1 is
**  selected directly (no minimum time).
**  6. Lock-up (3.84): lockup = !shifting and |dw_out/dt| <= a_lock_max and
**     w_in >= w_lock_min (the "cruising: output speed steady" condition).
** Hysteresis (no hunting): validation requires L_up_f < L_dn_f and
** w_up_min > w_dn_min. Then, at steady demand, the gear reached by an
** up-shift has L_r = L_up <= L_up_f < L_dn_f and w_in >= w_up_min > w_dn_min,
** so it does not trigger a down-shift; and after a down-shift the up-shift
** prediction is the previous gear's state, which triggered the down-shift.
** Time is counted in steps (t = n*dt).
*/
#ifndef HEVSIM_SHIFT_H
#define HEVSIM_SHIFT_H

#include <stdbool.h>

#include "hevsim/gearbox.h"
#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Maximum torque available at the tx input at speed w (rad/s), N*m, >= 0. */
typedef double (*hev_tmax_fn)(const void *ctx, double w);

typedef enum hev_shift_source {
    HEV_SHIFT_EV = 0,  /* load rate against the motor's maximum */
    HEV_SHIFT_ICE,     /* against the engine's maximum */
    HEV_SHIFT_HYBRID   /* against the sum */
} hev_shift_source;

typedef struct hev_shift_def {
    int n_gears;                         /* as the gearbox */
    double ratio[HEV_GEARBOX_MAX_GEARS]; /* as the gearbox, strictly decreasing */
    double l_up_f;       /* up-shift load fraction L_up_f, (0, 1) */
    double l_dn_f;       /* down-shift load fraction L_dn_f, (L_up_f, 1] */
    double t_gsh;        /* shift duration t_gsh, s, >= 0 */
    double t_min_gear;   /* minimum time in gear after a shift, s, >= 0 */
    double w_up_min;     /* lowest input speed allowed after an up-shift, rad/s */
    double w_dn_min;     /* input speed below which a down-shift is forced, rad/s, < w_up_min */
    double w_in_max;     /* highest input speed (forced up-shift above), rad/s */
    double w_out_still;  /* output speed at or below which gear 1 is selected, rad/s */
    double a_lock_max;   /* output acceleration magnitude allowing lock-up, rad/s^2 */
    double w_lock_min;   /* lowest input speed for lock-up, rad/s */
} hev_shift_def;

/* Defaults with the ratios of hev_gearbox_def_default(): L_up_f 0.50,
** L_dn_f 0.90, t_gsh 0.5 s, t_min_gear 2 s, w_up_min 1300 rpm, w_dn_min
** 1000 rpm, w_in_max 6000 rpm, w_out_still 10 rpm, a_lock_max 5 rad/s^2,
** w_lock_min 1100 rpm. */
hev_shift_def hev_shift_def_default(void);
/* Copies ratios / gear count from a gearbox. */
void hev_shift_def_set_gearbox(hev_shift_def *def, const hev_gearbox_def *gb);
hev_status hev_shift_def_validate(const hev_shift_def *def, hev_error *err);
/* Reads a file of kind `shift` (the ratios come from a `gearbox:` mapping
** or file named in it, or the default gearbox). */
hev_status hev_shift_def_load(const char *path, hev_shift_def *def, hev_error *err);

/* Time constant of the output-acceleration filter of the lock-up decision,
** s (documented choice, docs/transmission.md). */
#define HEV_SHIFT_ACCEL_TAU 0.5

typedef struct hev_shift_state {
    int gear;             /* engaged (target) gear, 1..n */
    bool shifting;        /* a shift is in progress */
    long steps_shifting;  /* steps since the shift started */
    long steps_in_gear;   /* steps since the last shift ended */
    double w_out_prev;    /* output speed of the previous step, rad/s */
    double accel_filt;    /* output acceleration, low-pass filtered, rad/s^2 (Eq. 3.84) */
    bool has_prev;        /* w_out_prev valid */
} hev_shift_state;

typedef struct hev_shift_input {
    hev_shift_source source;
    double w_out;        /* gearbox output shaft speed, rad/s */
    double tau_in;       /* torque on the converter input shaft, N*m */
    bool tc_locked;      /* converter currently locked */
    double s_r;          /* converter speed ratio when unlocked, - */
    hev_tmax_fn eng_tmax; const void *eng_ctx; /* engine max torque (ICE, HYBRID) */
    hev_tmax_fn mot_tmax; const void *mot_ctx; /* motor max torque (EV, HYBRID) */
} hev_shift_input;

typedef struct hev_shift_output {
    int gear;          /* gear number after this step */
    double ratio;      /* its ratio */
    bool shifting;     /* Eq. 3.83 */
    bool lockup;       /* Eq. 3.84 lock-up command */
    int shift;         /* +1 up-shift started this step, -1 down, 0 none */
    bool up_cmd;       /* Ctrl_up_shift (3.81) this step */
    bool dn_cmd;       /* Ctrl_dn_shift (3.82) this step */
    double w_in;       /* input-speed estimate, rad/s */
    double load_rate;  /* L_r, - */
    double load_up;    /* predicted L_r in the next higher gear (0 if none), - */
} hev_shift_output;

void hev_shift_state_init(hev_shift_state *st, int gear);
/* One controller step. HEV_ERR_ARG for missing callbacks of the selected
** source, non-finite inputs or dt <= 0. */
hev_status hev_shift_step(const hev_shift_def *def, hev_shift_state *st,
                          const hev_shift_input *in, double dt, hev_shift_output *out);

/* Eqs. 3.77-3.78: input speed from output speed, gear ratio and converter state. */
double hev_shift_input_speed(double ratio, double w_out, bool locked, double s_r);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_SHIFT_H */
