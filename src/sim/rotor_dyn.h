/*
** rotor_dyn.h - private to src/sim: the seed-parallel motor's rotor speed as a
** state in the dynamic run (HEV_SIM_DYNAMIC, docs/dynamic.md, "The motor's
** rotor").
**
** While a Table 3.4 clutch mode holds, the rotor turns at the mode's
** kinematic speed (Eq. 3.50) and its inertia is in the equations of motion
** where the mode ties it: to the ring in 011 and 111 (hev_pt_rotating_mass,
** Eqs. 3.53 and 3.64), to the engine in 110 and 111 (the engine's inertia,
** engine_dyn, Eqs. 3.57 and 3.60). A change of mode that moves that speed
** (011 -> 111 by (N_S + N_R)/N_S times the engine's speed, 011 -> 110 by
** N_R/N_S times the ring's, and back) cannot close clutch 2 at once: the
** clutch opens, the set passes no torque (hev_pt_state.syncing: no
** traction, a running engine idles declutched) and the motor brings its
** rotor to the new mode's speed at the torque its envelope and the store
** allow (documented choice, docs/dynamic.md: the seed lists the clutch
** states, not how the controller passes between them). The mode engages in
** the step after the rotor arrives. Meanwhile
** the rotor's kinetic energy 1/2 J w^2 changes at the motor's expense: its
** electric power from its map at the sub-step's mean speed, the difference
** the motor's loss, the kinetic energy the audit's rotating entry.
*/
#ifndef HEVSIM_SIM_ROTOR_DYN_H
#define HEVSIM_SIM_ROTOR_DYN_H

#include <stdbool.h>

#include "hevsim/motor.h"
#include "hevsim/powertrain.h"
#include "hevsim/vehicle.h"

/* What a clutch mode ties the rotor to (its kinematic speed's relation). */
typedef enum dyn_rotor_tie {
    DYN_ROTOR_SYNC = -1,  /* clutch 2 open, synchronising */
    DYN_ROTOR_RING = 0,   /* 011 (and at rest): -(N_R/N_S) w_ring */
    DYN_ROTOR_WILLIS = 1, /* 111: ((N_S + N_R) w_eng - N_R w_ring)/N_S */
    DYN_ROTOR_ENGINE = 2, /* 110: (N_S + N_R)/N_S w_eng (ring held) */
    DYN_ROTOR_FREE = 3    /* 101: clutch 2 open, the sun held; the rotor keeps its speed */
} dyn_rotor_tie;

typedef struct dyn_rotor {
    bool active;               /* seed-parallel car in a dynamic run */
    const hev_motor_def *motor;
    double j;                  /* rotor inertia, kg*m^2 */
    double w;                  /* rotor speed at the last step's end, rad/s */
    dyn_rotor_tie tie;         /* the mode engaged, DYN_ROTOR_SYNC while synchronising */
    dyn_rotor_tie goal;        /* synchronising: the mode it synchronises for */
    double target;             /* synchronising: that mode's rotor speed this step, rad/s */
    bool arrived;              /* synchronising: the rotor reached its target last step */
    bool closing;              /* this step engages with a speed difference the motor
                                  closes (dyn_rotor_must_sync) */
    /* counters of the run */
    int syncs;                 /* synchronisations begun */
    int forced;                /* of them, closed on a speed difference the motor could
                                  not bring the rotor over (no torque: its energy unbooked) */
    double sync_s;             /* time spent synchronising, s */
} dyn_rotor;

/* Sets up the rotor for a run: at rest, engaged in 011. Inactive unless the
** vehicle is the seed-parallel car and the run dynamic. */
void dyn_rotor_init(dyn_rotor *r, const hev_vehicle *veh, bool dynamic);

/* The tie of a step's evaluation (its clutch digits) and the rotor speed it
** asks for, rad/s: the evaluation's (in 111 Willis' relation with the
** strategy's engine speed, at which the engine's power is read); cranking:
** the step cranks in 110, where the rotor turns at w_crank (the crank
** machine's ratio times the engine's speed). */
dyn_rotor_tie dyn_rotor_tie_of(const hev_eval *ev, bool cranking, double w_crank, double *w_k);

/* Must the step (of dt) synchronise before the mode (tie, rotor speed w_k)
** can engage? Starts (or retargets) a synchronisation if so. A difference
** the motor's torque closes within half a step engages at once (the motor
** gives it, dyn_rotor_apply), so a synchronisation's time is rounded to the
** nearer step. */
bool dyn_rotor_must_sync(dyn_rotor *r, dyn_rotor_tie tie, double w_k, double dt);

/* Is the rotor synchronising for the mode tie (a crank: DYN_ROTOR_ENGINE)? */
bool dyn_rotor_syncing_for(const dyn_rotor *r, dyn_rotor_tie tie);

/* The step's rotor, booked in ev (the motor's torque, speed, electric
** power, loss and the bus) and in *rot_j (J, the rotor's kinetic energy
** change):
**  - synchronising (r->tie == DYN_ROTOR_SYNC): the motor drives it toward
**    r->target at what its envelope and the store's floor p_lo (W, the most
**    negative store power; > 0 charges) allow over dt;
**  - engaged: it takes the mode's speed w_k; its kinetic energy is the
**    step's mass's (in_mass: 011 with the converter locked,
**    hev_pt_rotor_in_mass) or, cranking, the engine's inertia's; else the
**    motor gives its inertia torque on top of the evaluation's (111, 110
**    charging, 011 with the converter slipping, and a step that engages
**    with a speed difference).
**  - 101: declutched, it keeps its speed. */
void dyn_rotor_apply(dyn_rotor *r, double w_k, bool in_mass, bool cranking, double p_lo,
                     double dt, hev_eval *ev, double *rot_j);

#endif
