/*
** engine_dyn.h - private to src/sim: the engine as a state machine with its
** speed as a state, in the dynamic run (HEV_SIM_DYNAMIC, docs/dynamic.md).
**
** The powertrain's evaluation stays quasi-static: it says where the engine
** should run this step (speed, brake torque) or that it is off. This layer
** holds what the evaluation has no memory of, the seed's engine states
** (Section 3.1, engine.h):
**   off -> cranking (Eq. 3.1: the starter, the generator or MG1 / the
**   planetary motor turns the crankshaft through its inertia against the
**   closed-throttle torque) -> fires at w_fire -> idle (the Eq. 3.21
**   governor) -> on (Eqs. 3.10-3.14: the inertia torque J dw/dt is asked of
**   the engine on top of its load, so spinning up costs fuel, and the speed
**   rises only as fast as the torque reserve allows) -> off (Eq. 3.7: the
**   shaft runs down under the closed-throttle and accessory torques).
** The energy manager's start and stop decisions pass through it: while the
** engine is not yet running the step is evaluated with the engine off, so a
** start takes the time it takes. Every joule is booked: the crank energy
** from the bus (or the 12 V starter battery of a conventional car), the
** rotating kinetic energy of the engine (and the machine geared to it), the
** fuel of the start.
*/
#ifndef HEVSIM_SIM_ENGINE_DYN_H
#define HEVSIM_SIM_ENGINE_DYN_H

#include <stdbool.h>

#include "hevsim/engine.h"
#include "hevsim/powertrain.h"
#include "hevsim/vehicle.h"

/* Engine states counted in the results (the machine's, plus "running down"
** counted as off). */
enum { DYN_ENG_OFF = 0, DYN_ENG_CRANKING, DYN_ENG_IDLE, DYN_ENG_ON, DYN_ENG_NSTATES };

typedef struct dyn_engine {
    bool active;               /* the vehicle has an engine */
    hev_engine_def def;        /* the engine; its inertia is the sub-step's (j_tied or
                                  j_free, run_free) */
    double j_tied;             /* kg*m^2, the engine's inertia with the crank machine geared
                                  to it (J_eng + k^2 J_mot, Eqs. 3.57, 3.60) */
    double j_free;             /* kg*m^2, the engine's own: seed-parallel's motor turns with
                                  the crankshaft only while it cranks (110); on, its rotor is
                                  the simulation's state (rotor_dyn.h); idling declutched and
                                  running down, the engine turns alone. Other cars: = j_tied
                                  (their machine is always geared) */
    hev_engine_state st;       /* the machine's state (mode, speed, governor) */
    bool tied;                 /* the crank machine turns with the crankshaft this step
                                  (j_tied, else j_free): always but for the
                                  seed-parallel car outside 110 (the simulation's) */
    const hev_motor_def *crank_motor; /* machine that cranks, NULL: the 12 V starter */
    double k_crank;            /* crank machine speed / engine speed, - */
    bool crank_is_generator;   /* its losses are the generator's (else the motor's) */
    bool crank_clutch;         /* P2: it cranks through the slipping disconnect clutch at
                                  its own speed crank_w_mot (the step's motor speed) */
    double crank_w_mot;        /* rad/s */
    double crank_tau_step;     /* the crank torque of this step, N*m (crank_torque, less
                                  where the store cannot also feed it) */
    double crank_torque;       /* N*m at the crankshaft while cranking */
    double starter_eff;        /* 12 V starter efficiency (conventional), - */
    bool starting;             /* a start is under way (until the engine first runs on) */
    double ring_speed;         /* power split: the ring's speed this step, rad/s (the wheels') */
    double mg2_torque;         /* power split: MG2's torque of the evaluation this step, N*m */
    hev_engine_rates_memo *rates; /* the run's memo of the last fuel query (the powertrain's
                                     point, asked again when the speed holds), NULL: none */
    /* counters of the run */
    int starts;
    double start_fuel_kg, start_energy_j;
    double state_s[DYN_ENG_NSTATES];
} dyn_engine;

/* What a step books beyond the evaluation's own fields, J. */
typedef struct dyn_engine_book {
    double rotating_j;  /* change of the engine's rotating kinetic energy */
    double starter_j;   /* energy drawn from the 12 V starter battery */
} dyn_engine_book;

/* Sets up the machine for a run: the engine at rest (off), coolant at temp. */
void dyn_engine_init(dyn_engine *de, const hev_vehicle *veh, double temp);

/* The engine power the step's evaluation may use: the energy manager's
** request p_req (W, < 0: off) when the engine runs (on, or idle and up to
** speed), else -1 (the step runs with the engine off while it starts).
** An engine whose speed the powertrain sets from its power (the operating
** line: series, power split) rises along the line only as fast as half its
** torque reserve accelerates it over dt (documented choice), the power being
** the line's at the speed it reaches; slowing down, the request stands and
** the shaft runs down on its own. */
double dyn_engine_gate(dyn_engine *de, const hev_vehicle *veh, double p_req, double dt);

/* Is a start under way (cranked, not yet run up to speed)? */
bool dyn_engine_starting(const dyn_engine *de);

/* Will a step that wants the engine on crank it (off or cranking now)? */
bool dyn_engine_cranks(const dyn_engine *de, bool want_on);

/* The store power (W, >= 0) a crank at full torque draws this step: 0 when
** the step does not crank or a starter on its own battery cranks (the
** conventional car). sim.c keeps it from traction, so a start that is
** wanted gets its torque and the drive gives way, rather than the start
** waiting while traction holds the store at its limit. The machines' speeds
** are the last step's (those of this step's evaluation are not known yet). */
double dyn_engine_crank_reserve(const dyn_engine *de, const hev_vehicle *veh, bool want_on,
                                double dt);

/*
** Advances the machine over the step whose evaluation is ev (engine point or
** engine off), wanting it running when want_on. w_sync > 0: a gear shift is
** in progress and the clutches bring the engine to the new gear's input
** speed w_sync, so an idle point runs on at that speed instead of under the
** governor (its inertia pays or returns the difference). p_batt_min: the
** lowest store power of the step (minus its discharge limit, W): what the
** generator / MG1 may draw to spin the engine up; p_batt_max: the highest
** (its charge limit), what the generator may add while the engine runs
** down. Fills ev's engine fields, fuel, emissions and losses from the
** machine, adds the crank machine's
** electrical power to ev->p_batt, and returns in bk what the audit needs
** beyond ev. HEV_ERR_NUMERIC if the engine step fails.
*/
hev_status dyn_engine_apply(dyn_engine *de, const hev_vehicle *veh, bool want_on, double w_sync,
                            double p_batt_min, double p_batt_max, double dt, hev_eval *ev,
                            dyn_engine_book *bk);

#endif /* HEVSIM_SIM_ENGINE_DYN_H */
