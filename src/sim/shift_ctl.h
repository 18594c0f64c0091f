/*
** shift_ctl.h - private to src/sim: the transmission controller of a
** stepped-gearbox vehicle (conventional, parallel) with persistent state
** over the run (shift.h, Eqs. 3.77-3.84): the gear it commands, the shift in
** progress (Eq. 3.83) and the lock-up command (Eq. 3.84) go to the
** powertrain through hev_pt_state (gear_cmd, shifting, tc_lockup).
**
** It samples the step's demand: the converter input torque tau_in is the
** torque at the gearbox input in the engaged gear (the turbine's, divided
** by the converter's torque ratio when it slips), the output speed that of
** the final-drive input at the step's speed. In every mode the gear is the
** controller's; only a dynamic run interrupts the torque while shifting
** (the shift time of the schedule), the quasi-static modes take a shift as
** instant and only keep its timing (no new shift before it ends).
*/
#ifndef HEVSIM_SIM_SHIFT_CTL_H
#define HEVSIM_SIM_SHIFT_CTL_H

#include <stdbool.h>

#include "hevsim/powertrain.h"
#include "hevsim/shift.h"
#include "hevsim/vehicle.h"

typedef struct shift_ctl {
    bool active;          /* the vehicle has a stepped gearbox */
    hev_shift_state st;
    hev_shift_output out; /* the last step's output */
    double s_r;           /* converter speed ratio of the last step (1 locked) */
    bool locked;          /* converter locked in the last step */
    double slip;          /* its pump - turbine speed in the last step, rad/s (>= 0) */
    double tau_filt;      /* converter input torque, low-pass filtered, N*m */
    bool has_tau;         /* tau_filt valid */
} shift_ctl;

/* Gear 1, nothing shifting, converter unlocked. */
void shift_ctl_init(shift_ctl *sc, const hev_vehicle *veh);

/* One controller step on the demand d: fills ps->gear_cmd, ps->tc_lockup and
** (dynamic: a dynamic run) ps->shifting, ps->shift_torque and the lock-up
** clutch's slip ps->tc_slip_max (shrinking at k_omega, Eqs. 3.70-3.72).
** HEV_ERR_NUMERIC on failure. */
hev_status shift_ctl_step(shift_ctl *sc, const hev_vehicle *veh, const hev_demand *d,
                          bool engine_on, bool interrupt, double dt, hev_pt_state *ps);

/* After the evaluation: a gear the powertrain had to change (kick-down, over-
** speed) becomes the controller's, and the converter's state is kept. */
void shift_ctl_after(shift_ctl *sc, const hev_eval *ev);

#endif /* HEVSIM_SIM_SHIFT_CTL_H */
