/*
** powertrain.h - what energy management evaluates: one quasi-static step of
** a vehicle's powertrain for a given wheel demand and engine power request.
**
** hev_pt_eval() is a pure function of (vehicle, state, demand, p_engine): it
** chooses everything the energy manager does not (engine speed from the
** operating line or the gear, clutch mode, motor torques, friction braking),
** fills hev_eval and changes nothing. It allocates nothing and is cheap
** (tables are precomputed in the vehicle at load), so controllers (ECMS,
** dynamic programming) may call it many times per step.
**
** Sign conventions (as in every hevsim header):
**   - store terminal power p_batt > 0 CHARGES the store;
**   - motor/generator torque > 0 propels (drives its shaft forwards); motor
**     electrical power > 0 is drawn FROM the bus (negative when generating);
**   - wheel torque > 0 propels the vehicle; friction brake torque is a
**     magnitude (>= 0) that opposes motion.
**
** Architectures: one file per architecture, src/powertrains/pt_<arch>.c, registered by
** one line in the dispatch table of src/powertrains/powertrain.c (see src/powertrains/pt_internal.h).
*/
#ifndef HEVSIM_POWERTRAIN_H
#define HEVSIM_POWERTRAIN_H

#include <stdbool.h>

#include "hevsim/engine.h" /* hev_species */
#include "hevsim/shift.h"
#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hev_vehicle hev_vehicle; /* vehicle.h */

/* Vehicle architectures. */
typedef enum hev_arch {
    HEV_ARCH_CONVENTIONAL = 0, /* engine + gearbox + final drive */
    HEV_ARCH_SERIES = 1,       /* engine-generator -> bus <- store; traction motor */
    HEV_ARCH_PARALLEL = 2,     /* the seed's planetary device + torque converter + AT */
    HEV_ARCH_POWER_SPLIT = 3,  /* one-mode input-split ECVT (Prius-like) */
    HEV_ARCH_BEV = 4,          /* traction motor + store */
    HEV_ARCH_IDEAL_PARALLEL = 5, /* FASTSim's power-coupled HEV: engine + motor powers add */
    HEV_ARCH_P2 = 6,           /* engine -clutch- motor -> converter / launch clutch -> AT */
    HEV_ARCH_COUNT
} hev_arch;

/* "conventional", "series", "parallel", "power_split", "bev", "p2"; NULL if out of range. */
const char *hev_arch_name(hev_arch a);
/* Architecture by name; HEV_ERR_NOT_FOUND if unknown. */
hev_status hev_arch_from_name(const char *name, hev_arch *out);

/* Operating modes, for "time in each mode" (hev_results.time_in_mode_s). */
typedef enum hev_mode {
    HEV_MODE_STANDSTILL = 0, /* vehicle at rest (engine may idle or charge) */
    HEV_MODE_ELECTRIC = 1,   /* propelling, engine off */
    HEV_MODE_ENGINE = 2,     /* propelling, engine on, store idle (|p_batt| small) */
    HEV_MODE_ASSIST = 3,     /* propelling, engine on, store discharging */
    HEV_MODE_CHARGE = 4,     /* propelling or coasting, engine on, store charging */
    HEV_MODE_REGEN = 5,      /* braking with the engine off (regen and/or friction) */
    HEV_MODE_COUNT
} hev_mode;

/* "standstill", "electric", "engine", "assist", "charge", "regen". */
const char *hev_mode_name(hev_mode m);

/* One step's demand, at the wheels. */
typedef struct hev_demand {
    double t;            /* start of the step, s */
    double dt;           /* step length, s */
    double v;            /* vehicle speed used for the step's powers (step midpoint), m/s, >= 0 */
    double a;            /* acceleration over the step, (v_end - v_start)/dt, m/s^2 */
    double grade;        /* road slope angle, rad, > 0 uphill */
    double wheel_force;  /* tractive force required at the tyres (road load + inertia), N, > 0 propels */
    double wheel_torque; /* the same as torque on the driven axle, N*m (= wheel_force * r_wheel) */
    double wheel_speed;  /* driven-axle speed, rad/s (= v / r_wheel) */
} hev_demand;

/*
** Optional memo of a motor's torque envelope at one speed, shared by the
** several evaluations of one step (an energy management's estimates and the
** executed point ask for the traction motor's envelope at the same speed).
** Keyed by the motor and the exact speed (bit pattern), so a hit returns the
** value the look-up would compute: results are the same with or without a
** memo. The vehicle must not change while the memo holds its entries
** (hev_pt_memo_clear after a change). Zeroed (memset, hev_pt_memo_clear) =
** empty.
*/
struct hev_pt_step_memo;

typedef struct hev_pt_memo {
    const void *motor;        /* the motor (hev_motor_def) held, NULL: none */
    unsigned long long w;     /* bit pattern of its speed query, rad/s */
    unsigned have;            /* bit 0: t_max held, bit 1: t_regen held */
    double t_max;             /* hev_motor_max_torque there, N*m */
    double t_regen;           /* hev_motor_max_regen_torque there, N*m */
    struct hev_pt_step_memo *step; /* this step's slot of a memo kept across runs (below),
                                      NULL: none */
    struct hev_pt_drive_memo *drive; /* the traction motor's point of a step (series, BEV:
                                        the estimate and the evaluation ask for the same
                                        one), NULL: none */
    hev_engine_rates_memo *rates; /* the engine's last fuel and emission query (series and
                                     power split: a dynamic run's engine asks it again),
                                     NULL: none */
    int tc_seg;               /* the torque converter's last steady point's capacity-table
                                 segment (hev_tc_steady_seg's hint: a wrong one costs two
                                 look-ups, never a bit of the result) */
} hev_pt_memo;

void hev_pt_memo_clear(hev_pt_memo *m);

/*
** The simulation state the powertrain needs but never changes. The
** simulation fills it before each step from the store and the controllers.
*/
typedef struct hev_pt_state {
    double soc;                   /* store state of charge, 0..1 */
    double p_store_charge_max;    /* largest terminal power the store accepts this step, W, >= 0 */
    double p_store_discharge_max; /* largest terminal power it delivers this step, W, >= 0 */
    double v_bus;                 /* store terminal (bus) voltage estimate, V (for currents) */
    int gear;                     /* gear engaged in the previous step, 1-based (0: none / neutral) */
    double gear_time;             /* time spent in that gear, s */
    bool engine_on;               /* engine was on in the previous step */
    double engine_speed;          /* engine speed in the previous step, rad/s (a dynamic run:
                                     the engine's speed state) */
    hev_pt_memo *memo;            /* look-up memo the evaluations may use (NULL: none; the
                                     caller owns it; a const state still fills it) */
    /* The transmission controller's outputs for this step (Eqs. 3.77-3.84),
    ** when a persistent controller runs (the simulation's, src/sim/shift_ctl.c):
    ** gear_cmd 0 = none, the powertrain applies the controller's rules for one
    ** step from (gear, gear_time) itself. */
    int gear_cmd;                 /* commanded gear, 1-based (0: no controller) */
    bool shifting;                /* a shift is in progress: the gearbox passes at most
                                     shift_torque x its full-load force */
    double shift_torque;          /* fraction of the full-load force while shifting, [0, 1] */
    bool tc_lockup;               /* lock-up command (Eq. 3.84), with gear_cmd > 0 */
    bool gear_strict;             /* the commanded gear is the gear: no kick-down or over-speed
                                     shift of the powertrain's own (a dynamic run, where the
                                     controller decides every shift); else a quasi-static run's
                                     powertrain may leave it to follow the trace */
    double tc_slip_max;           /* rad/s: while locking up, the lock-up clutch still slips
                                     by this (its slip shrinks at the converter's rate
                                     k_omega, a dynamic run); 0: it locks at once */
    bool cranking;                /* the engine is cranked through the powertrain this step
                                     (a dynamic run): seed-parallel's motor cranks in Table
                                     3.4's 110, the ring free of the transmission, so the
                                     powertrain gives no traction (the simulation books the
                                     crank itself) */
    bool syncing;                 /* seed-parallel, a dynamic run: clutch 2 is open while the
                                     motor brings its rotor to the speed of the clutch mode
                                     ahead (docs/dynamic.md), so the set passes no torque:
                                     no traction, a running engine idles declutched (the
                                     simulation books the rotor) */
    bool engine_inertial;         /* a dynamic run: engine_speed is the engine's speed state at
                                     the step's start, and a powertrain that chooses the
                                     engine's speed (seed-parallel's 111) keeps it within what
                                     the engine's torque moves its own inertia to over the
                                     step (Eq. 3.12) */
    bool rotor_booked;            /* seed-parallel, a dynamic run: the simulation books the
                                     motor rotor's kinetic energy itself this step (the rotor
                                     tied to the engine in 111 or 110, or synchronising), so
                                     hev_pt_rotating_mass leaves it out */
} hev_pt_state;

/* Reasons a point is infeasible or limited (hev_eval.flags, bitwise OR). */
enum {
    HEV_PT_OK = 0,
    HEV_PT_ENGINE_LIMIT = 1u << 0,    /* engine power request above what it can give */
    HEV_PT_MOTOR_LIMIT = 1u << 1,     /* traction torque limited by the motor envelope */
    HEV_PT_STORE_LIMIT = 1u << 2,     /* store charge / discharge power limit hit */
    HEV_PT_GEN_LIMIT = 1u << 3,       /* generator envelope limited the engine power */
    HEV_PT_MAP_EXTRAPOLATED = 1u << 4,/* fuel map extrapolated (power above the table) */
    HEV_PT_SHORTFALL = 1u << 5,       /* wheel demand not met (delivered < required) */
    HEV_PT_NO_ENGINE = 1u << 6,       /* p_engine >= 0 asked of a vehicle without engine */
    HEV_PT_BUS_IMBALANCE = 1u << 7,   /* store cannot take the surplus: engine power dumped */
    HEV_PT_ENGINE_IDLE = 1u << 8,     /* the engine idles declutched at w_idle (its speed is
                                         the idle governor's in a dynamic run) */
    HEV_PT_TRACTION_LIMIT = 1u << 9   /* the tyres cannot transmit the demand (body.h) */
};

/*
** Power losses of one evaluated point, W, each >= 0 (except where noted).
** They are computed from each component's own model (map efficiency,
** fuel rate x LHV), not as a remainder, so that the simulation's energy
** audit is a real check of the power flows.
*/
typedef struct hev_losses {
    double engine;         /* fuel power (LHV) - engine brake (shaft) power, W */
    double generator;      /* generator (series) or MG1 (power split), W */
    double motor;          /* traction motor (series, BEV) or MG2 / planetary motor, W */
    double transmission;   /* gearbox + planetary mesh + launch clutch slip, W */
    double converter;      /* torque converter (slip and its efficiency factor), W */
    double final_drive;    /* final drive, W */
    double friction_brake; /* friction brakes (braking power they dissipate), W */
    double accessory;      /* accessory load (electrical or mechanical), W */
} hev_losses;

/* Result of one powertrain evaluation. */
typedef struct hev_eval {
    bool feasible;        /* the request can be executed as evaluated (demand met, limits kept) */
    unsigned flags;       /* HEV_PT_* */
    hev_mode mode;        /* operating mode of this point */

    double fuel_kg_s;     /* fuel mass rate, kg/s (0 when the engine is off) */
    double p_fuel;        /* fuel power, fuel_kg_s * LHV, W */
    double emis_g_s[HEV_SPECIES_COUNT]; /* emission rates, g/s, indexed by hev_species
                                           (engine.h; [HEV_SPECIES_FUEL] = fuel g/s) */
    double co2_g_s;       /* CO2 from fuel carbon, g/s */

    double p_batt;        /* store terminal power, W, > 0 charges */
    bool engine_on;       /* engine running (fuelled) */
    double eng_speed;     /* rad/s */
    double eng_torque;    /* brake torque, N*m */
    double p_engine;      /* engine brake (shaft) power delivered, W */

    double gen_speed;     /* generator / MG1 speed, rad/s */
    double gen_torque;    /* generator / MG1 torque, N*m (< 0 when it absorbs engine power) */
    double p_gen_elec;    /* generator / MG1 electrical power drawn from the bus, W (< 0 generating) */
    double mot_speed;     /* traction motor / MG2 speed, rad/s */
    double mot_torque;    /* traction motor / MG2 torque, N*m */
    double mot_torque_demand; /* torque the motor was asked for before its envelope, N*m */
    double p_mot_elec;    /* traction motor / MG2 electrical power drawn from the bus, W */

    int gear;             /* gear engaged, 1-based (0: none) */
    int clutch;           /* planetary clutch state of Table 3.4 as its digits (clutches
                             1, 2, 3; 1 engaged): 11, 101, 110 or 111; 0 without */
    bool tc_locked;       /* torque converter locked (true without a converter) */
    double tc_pump_speed;    /* converter impeller (pump) speed, rad/s (0: no converter) */
    double tc_turbine_speed; /* converter turbine speed, rad/s (0: no converter) */
    double wheel_force;   /* force the powertrain delivers at the tyres (before friction brakes), N */
    double brake_force;   /* friction brake force magnitude at the tyres, N, >= 0 */
    double shortfall_force; /* required - (delivered - brake) when the demand is not met, N, >= 0 */

    hev_losses loss;      /* W */
} hev_eval;

/*
** Optional memo of what one step's evaluations give that depends on the
** step's demand alone, kept across runs: a backward simulation holds one
** slot per trace step, so the runs of a charge balance, which ask the same
** demands again from other states of charge, reuse them. Its entries are a
** pure function of (vehicle, demand) for the architectures that use it
** (hev_pt_uses_step_memo), held with the demand's bits as the key: a hit is
** the value the evaluation computes. Zeroed = empty; the vehicle must not
** change while it holds entries. Entries:
**  - the zero-store estimate (hev_pt_engine_power_for_zero_store): power
**    split, every step; series, when the demand propels (braking reads the
**    store's charge room);
**  - point: power split, the engine-off point before the store's limits,
**    used when its store power is within the step's limits (then the
**    evaluation is that point); series, the traction motor's point when
**    the demand propels (hev_pt_drive_memo's, the same for every state).
*/
typedef struct hev_pt_step_memo {
    hev_demand d;             /* the demand the entries are for */
    unsigned have;            /* bit 0: zero_store held, bit 1: point held */
    double zero_store;        /* W */
    hev_eval point;           /* see above */
} hev_pt_step_memo;

/*
** The traction motor's point for one demand (series, BEV: hev_pt_memo.drive),
** keyed by the vehicle, the demand's bits and, when it brakes, the bus room
** regeneration may use (propelling does not read it). Zeroed = empty.
*/
typedef struct hev_pt_drive_memo {
    const void *veh;          /* the vehicle held, NULL: none */
    hev_demand d;             /* its demand */
    double regen_max;         /* its regeneration room, W (braking only) */
    hev_eval ev;              /* the point, filled from a cleared evaluation */
} hev_pt_drive_memo;

/* True when the vehicle's architecture uses a step memo (its zero-store
** estimate and engine-off point depend on the demand alone). */
bool hev_pt_uses_step_memo(const hev_vehicle *veh);

/*
** Evaluates one step. p_engine: requested engine brake power, W;
** p_engine < 0 means engine off. Returns HEV_OK whenever ev was filled
** (feasible or not: see ev->feasible/flags); HEV_ERR_ARG for NULL or
** non-finite inputs. When the demand exceeds what the powertrain can do,
** ev describes the best it can do (delivered force below required,
** HEV_PT_SHORTFALL, feasible = false).
*/
hev_status hev_pt_eval(const hev_vehicle *veh, const hev_pt_state *st,
                       const hev_demand *d, double p_engine, hev_eval *ev);

/*
** The transmission controller's view of a vehicle with a stepped gearbox
** (conventional, parallel): the schedule to apply (*sh, the vehicle's, with
** an electric-drive overspeed limit in EV) and the load-rate source and
** maximum-torque callbacks at the converter input (*in; the caller fills
** w_out, tau_in, tc_locked, s_r). engine_on: the engine drives (else EV).
** HEV_ERR_MODE for an architecture without a gearbox.
*/
/*
** The translational mass (kg) of the rotating parts that a stepped gearbox
** ties to the wheels in state st beyond veh->m_eff (which holds the wheels,
** final drive, gearbox output and machines geared to the wheels): the
** converter turbine's inertia J_tc, and the conventional engine's while it
** propels through a locked converter (or a launch clutch) unless
** engine_external (a dynamic run books the engine's inertia itself); in a
** P2 car the motor's while the converter is locked (always without one) and
** the engine's as well while it propels (st->engine_on); in the
** seed-parallel car the motor's, (N_R/N_S)^2 J_mot at the converter's input
** while the converter is locked and clutches 2 and 3 tie the sun to the ring
** (hev_pt_rotor_in_mass: every mode of a quasi-static run, the engine's
** speed being the EMS's choice in 111; in a dynamic run 011 only, where
** st->rotor_booked is false); times (g fd / r_w)^2 in
** the commanded gear (Eqs. 3.50, 3.53, 3.64, 3.71, 3.76). 0 for other
** architectures (docs/dynamic.md). propelling: the step's demand is
** positive.
*/
/* Does hev_pt_rotating_mass hold the seed-parallel motor's rotor in state st
** (its converter locked, the rotor not booked by the simulation)? */
bool hev_pt_rotor_in_mass(const hev_vehicle *veh, const hev_pt_state *st);

double hev_pt_rotating_mass(const hev_vehicle *veh, const hev_pt_state *st, bool propelling,
                            bool engine_external);
/* hev_demand_from_speeds with the equivalent mass m_eff (kg) of the step. */
void hev_demand_from_speeds_m(const hev_vehicle *veh, double m_eff, double t, double dt,
                              double v0, double v1, double grade, hev_demand *d);

hev_status hev_pt_shift_inputs(const hev_vehicle *veh, bool engine_on, hev_shift_def *sh,
                               hev_shift_input *in);

/*
** Range of engine power requests (W) worth evaluating at this step when the
** engine is on: *pmin is the smallest on-power (0 = idle/no load), *pmax the
** largest the engine (and what its power can flow into: wheels, store,
** generator envelope) can take. A vehicle without engine gives -1, -1.
** "engine off" (p_engine = -1) is always a candidate besides this range.
*/
hev_status hev_pt_engine_power_range(const hev_vehicle *veh, const hev_pt_state *st,
                                     const hev_demand *d, double *pmin, double *pmax);

/*
** The engine power (W) the powertrain itself would pick for a "follow the
** demand" request: the power that keeps the store idle (p_batt ~ 0)
** including accessory and component losses, clamped to the engine range.
** Rule-based strategies add their SOC correction to it.
*/
double hev_pt_engine_power_for_zero_store(const hev_vehicle *veh, const hev_pt_state *st,
                                          const hev_demand *d);

/* Fills a demand from the speeds at the start and end of a step (m/s),
** the grade (rad) and the vehicle's body/driveline: road load at the
** midpoint speed plus inertia (m_eff * a). */
void hev_demand_from_speeds(const hev_vehicle *veh, double t, double dt, double v0,
                            double v1, double grade, hev_demand *d);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_POWERTRAIN_H */
