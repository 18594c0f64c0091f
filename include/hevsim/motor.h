/*
** motor.h - electric motor / generator (seed Section 3.2, MODELS.md §3).
**
** A system-level model (BLDC or induction alike): the external mechanical
** and electrical behaviour of motor + inverter + controller.
**
**   Eq. 3.22/3.28  tau_em = tau_demand + tau_spin(w) + J*dw/dt, clipped to
**                  the envelope (motoring or regenerating)
**   Eq. 3.23/3.32  tau_spin = a1*[w == 0]*sgn(demand) + a2*w + a3*sgn(w)
**   Eq. 3.24-3.25  motoring:     P_elec = P_mech / eta(tau, w)
**   Eq. 3.30       regenerating: P_elec = eta(tau, w) * P_mech
**   Eq. 3.27/3.33  I = P_elec / V_bus
**   Eq. 3.34       spinning (passive): no electromagnetic torque, the shaft
**                  feels only the spin loss (and the rotor inertia)
**   Eq. 3.35-3.36  a whole trace: bus current from speed and demand torque
**
** Sign conventions (hevsim-wide):
**   - torque > 0 propels (forward); speed > 0 is forward rotation;
**   - mechanical power P_mech = tau_em * w > 0 when motoring, < 0 when
**     regenerating (tau and w of opposite sign);
**   - electrical power P_elec > 0 is DRAWN FROM the bus, < 0 is fed to it;
**   - bus current I = P_elec / V_bus > 0 is drawn from the bus. (Note: the
**     battery's current > 0 CHARGES it, so battery current = -sum of
**     motor bus currents, plus accessories.)
**
** Efficiency map and out-of-map rule (documented choice, docs/motor.md):
**   the map holds eta at (|w|, |tau|) breakpoints (x = speed, y = torque
**   magnitude); inside its box [w_0, w_n] x [tau_0, tau_n] eta is bilinear in
**   the table. Outside the box the loss power comes from a model fitted to
**   the table at load time (hev_motor_def_prepare) by weighted non-negative
**   least squares:  P_loss = k_c*tau^2 + k_i*|w| + k_w*|w|^3 + C,
**   scaled by the ratio table/fit at the nearest point of the box (so the
**   loss is continuous across the box edge) and, below the table's lowest
**   torque tau_0, multiplied by |tau|/tau_0 (so P_loss -> 0 as tau -> 0 and
**   P_elec(0, w) = 0, as Eq. 3.35 and the spinning mode say). Then
**   P_elec = P_mech + P_loss, finite for every input (w = 0 gives the stall
**   copper loss). hev_motor_efficiency reports the matching eta, floored at
**   eta_floor (so it is never 0).
**
** Envelope: max_torque(|w|) for motoring (tau*w >= 0, also tau != 0 at
** w = 0) and max_regen_torque(|w|) for regenerating (tau*w < 0), both
** magnitudes >= 0 in 1-D tables over |w|; above max_speed the motoring
** torque is 0 (regeneration still allowed, so the machine can brake).
*/
#ifndef HEVSIM_MOTOR_H
#define HEVSIM_MOTOR_H

#include <stdbool.h>

#include "hevsim/status.h"
#include "hevsim/table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Loss model fitted to an efficiency map (see the comment above). */
typedef struct hev_motor_loss_fit {
    double k_c;       /* copper-loss coefficient, W/(N*m)^2 */
    double k_i;       /* iron/friction coefficient, W/(rad/s) */
    double k_w;       /* windage coefficient, W/(rad/s)^3 */
    double c;         /* constant (inverter) loss, W */
    double rms_eta;   /* RMS of eta_fit - eta_table over the table points, fraction */
    double max_eta;   /* max |eta_fit - eta_table| over the table points, fraction */
    bool valid;       /* set by hev_motor_def_prepare */
} hev_motor_loss_fit;

typedef struct hev_motor_def {
    char name[64];
    double inertia;             /* J_mot, rotor inertia, kg*m^2 (>= 0) */
    double max_speed;           /* rad/s (> 0); no motoring torque above it */
    hev_table1d max_torque;     /* x: |w| rad/s, y: motoring torque limit N*m (>= 0) */
    hev_table1d max_regen_torque; /* x: |w| rad/s, y: regen torque limit N*m, magnitude */
    hev_table2d eff_motor;      /* x: |w| rad/s (> 0), y: |tau| N*m (> 0), z: eta (0,1] */
    hev_table2d eff_regen;      /* same axes, regenerating quadrant */
    double spin_static;         /* a1, static friction at standstill, N*m (>= 0) */
    double spin_viscous;        /* a2, viscous friction, N*m*s/rad (>= 0) */
    double spin_coulomb;        /* a3, Coulomb friction, N*m (>= 0) */
    double eta_floor;           /* lowest efficiency ever reported, fraction (0,1) */
    hev_motor_loss_fit fit_motor; /* filled by hev_motor_def_prepare */
    hev_motor_loss_fit fit_regen; /* filled by hev_motor_def_prepare */
} hev_motor_def;

/*
** The seed's motor: Table 3.2 efficiency (both quadrants), Fig. 3.16
** envelope read as 220 N*m constant torque up to the corner speed where
** 220*w = P_max, then constant power P_max = 80 N*m * 7000 rpm = 58.64 kW
** (corner 2546 rpm), max speed 7000 rpm; spin loss 0 (Example 3.4 neglects
** it); inertia 0.035 kg*m^2 (assumed, not in the seed). Prepared.
*/
hev_motor_def hev_motor_def_default(void);

/* Fills a 1-D envelope table: constant torque t_peak up to the corner speed
** P/t_peak, then constant power p_max (geometric breakpoints, relative
** error of tau*w vs p_max below 1e-3 between breakpoints) up to w_max. */
hev_status hev_motor_envelope(hev_table1d *t, double t_peak, double p_max, double w_max,
                              hev_error *err);

/* Checks every field; err names the wrong one (key "motor.<field>"). Also
** checks that the loss fits are present (call hev_motor_def_prepare). */
hev_status hev_motor_def_validate(const hev_motor_def *def, hev_error *err);

/* Validates and fits the out-of-map loss models (call after changing the
** maps by hand). */
hev_status hev_motor_def_prepare(hev_motor_def *def, hev_error *err);

/* Loads a `kind: motor` YAML file (keys: docs/motor.md) and prepares it. */
hev_status hev_motor_def_load(const char *path, hev_motor_def *def, hev_error *err);

/* Motoring torque limit at speed w (any sign), N*m, >= 0. */
double hev_motor_max_torque(const hev_motor_def *def, double w);
/* Regenerating torque limit (magnitude) at speed w, N*m, >= 0. */
double hev_motor_max_regen_torque(const hev_motor_def *def, double w);

/* Efficiency at electromagnetic torque `torque` (N*m) and speed w (rad/s),
** in [eta_floor, 1]: the map inside its box, the fitted loss model outside. */
double hev_motor_efficiency(const hev_motor_def *def, double torque, double w);

/* Electrical power drawn from the bus, W (< 0 when generating), Eqs.
** 3.35-3.36: P_mech/eta motoring, eta*P_mech regenerating; finite for every
** finite input (w = 0, torque = 0 included). Torque assumed inside the
** envelope (not clipped here). */
double hev_motor_elec_power(const hev_motor_def *def, double torque, double w);
/* Electrical power (W) to deliver shaft torque tau at speed w with the
** machine's spin loss (Eqs. 3.22-3.23, 3.28, 3.32): the electromagnetic
** torque is tau + tau_spin(w), tau_spin = a2 w + a3 sgn(w), plus a1 sgn(tau)
** at standstill; zero shaft torque on a turning rotor is held against its
** drag (the controller's choice; Eq. 3.34's passive spinning is
** hev_motor_step's). Equal to hev_motor_elec_power when the spin
** coefficients are 0. The powertrains use this one. */
double hev_motor_drive_power(const hev_motor_def *def, double tau, double w);
/* The torque tau (N*m) scaled down (same sign, bisection on the share)
** until the machine at speed w draws at most draw_max and feeds at most
** feed_max (W) on the bus (hev_motor_drive_power). */
double hev_motor_bus_torque(const hev_motor_def *def, double tau, double w, double draw_max,
                            double feed_max);

/* Electrical loss P_elec - P_mech, W (>= 0). */
double hev_motor_loss_power(const hev_motor_def *def, double torque, double w);

typedef enum hev_motor_mode {
    HEV_MOTOR_SPINNING = 0,   /* Eq. 3.34: passive, no electromagnetic torque */
    HEV_MOTOR_PROPULSION = 1, /* Eqs. 3.22-3.27: tau_em * w > 0 (or w = 0, tau_em != 0) */
    HEV_MOTOR_REGEN = 2       /* Eqs. 3.28-3.33: tau_em * w < 0 */
} hev_motor_mode;

/* Running totals, exactly sum(P * dt) over the steps taken. */
typedef struct hev_motor_state {
    double e_elec;      /* electrical energy drawn from the bus, J */
    double e_mech;      /* electromagnetic (airgap) mechanical energy, J */
    double e_loss;      /* electrical losses (motor + inverter), J */
    double e_spin;      /* spin (friction) losses, J */
    hev_motor_mode mode; /* mode of the last step */
} hev_motor_state;

typedef struct hev_motor_inputs {
    double torque_demand; /* torque wanted at the shaft by the load, N*m (> 0 propels) */
    double speed;         /* shaft speed w, rad/s */
    double accel;         /* dw/dt over the step, rad/s^2 */
    double v_bus;         /* high-voltage bus voltage, V (> 0) */
    bool passive;         /* true: spinning mode (Eq. 3.34), no torque command */
} hev_motor_inputs;

typedef struct hev_motor_outputs {
    hev_motor_mode mode;
    double torque_em;    /* electromagnetic torque tau_mot / tau_regen, N*m (clipped) */
    double torque;       /* torque delivered to the load, N*m: tau_em - tau_spin - J*dw/dt */
    double torque_spin;  /* spin-loss torque tau_spin (opposes rotation), N*m */
    double p_mech;       /* tau_em * w, W */
    double p_elec;       /* drawn from the bus, W */
    double current;      /* p_elec / v_bus, A (> 0 drawn from the bus) */
    double p_loss;       /* electrical loss p_elec - p_mech, W (>= 0) */
    double p_spin;       /* spin-loss power tau_spin * w, W (>= 0) */
    double efficiency;   /* hev_motor_efficiency at (tau_em, w), fraction */
    bool limited;        /* tau_em was clipped to the envelope */
} hev_motor_outputs;

/* Initial state: zero totals, spinning. */
hev_motor_state hev_motor_state_init(void);

/*
** One step: Eqs. 3.22-3.34. HEV_ERR_ARG if v_bus <= 0, dt < 0 or an input
** is not finite (outputs then zero). Energies over dt added to the state.
*/
hev_status hev_motor_step(const hev_motor_def *def, hev_motor_state *st,
                          const hev_motor_inputs *in, double dt, hev_motor_outputs *out);

/*
** Eqs. 3.35-3.36 over a trace (spin loss and inertia neglected, as in the
** seed's Example 3.4): tau = demand clipped to the envelope at w[k],
** P_e = hev_motor_elec_power(tau, w[k]), I[k] = P_e / v_bus (A, > 0 drawn).
** p_elec, torque and limited may be NULL. HEV_ERR_ARG if v_bus <= 0 or an
** input is not finite.
*/
hev_status hev_motor_bus_current_trace(const hev_motor_def *def, int n, const double *w,
                                       const double *torque_demand, double v_bus,
                                       double *current, double *p_elec, double *torque,
                                       unsigned char *limited);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_MOTOR_H */
