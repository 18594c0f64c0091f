/*
** sim.h - fixed-step drive-cycle simulation of a vehicle.
**
** One step is a named sequence of phases, one function each (src/sim/sim.c):
**   cycle -> driver -> energy management -> powertrain -> engine coolant ->
**   store -> vehicle dynamics -> integration -> recording.
** BACKWARD-looking: the wheel demand comes from the trace (speed at the
** start of the step -> trace speed at its end); FORWARD-looking: a PI
** driver (driver.h) turns the speed error into accelerator / brake, which
** become a wheel force request; in both the powertrain limits what is
** delivered and the body dynamics give the next speed, so a vehicle that
** cannot follow the trace falls behind and the miss is reported. The same
** vehicle file runs both ways. DYNAMIC is forward with the seed's engine
** states in the loop (src/sim/engine_dyn.h): the energy manager's starts
** go through cranking and the idle governor, the engine's speed is a state
** with its inertia. Time is t = k*dt from the step counter.
**
** The hev_sim object owns all its memory; arrays are sized once at create,
** nothing is allocated while stepping.
*/
#ifndef HEVSIM_SIM_H
#define HEVSIM_SIM_H

#include <stdbool.h>

#include "hevsim/ems.h"
#include "hevsim/limits.h"
#include "hevsim/powertrain.h"
#include "hevsim/results.h"
#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

struct hev_cycle;

typedef enum hev_sim_mode {
    HEV_SIM_BACKWARD = 0, /* demand from the trace (quasi-static) */
    HEV_SIM_FORWARD = 1,  /* driver closes the loop on speed */
    HEV_SIM_DYNAMIC = 2   /* forward, with the seed's component dynamics in the loop:
                             the engine's states and speed (cranking, idle governor,
                             inertia, run-down), docs/dynamic.md; dt 0.01 s advised */
} hev_sim_mode;

typedef struct hev_sim_options {
    hev_sim_mode mode;   /* default backward */
    double dt;           /* step, s (default 1 backward, 0.1 forward) */
    const char *ems;     /* strategy name, NULL = the vehicle's own */
    double soc_initial;  /* < 0: the vehicle's initial SOC */
    bool record;         /* keep the time series (hev_sim_series); the series is always
                            recorded at present (the trace check needs it; it is cheap) */
    bool check_audit;    /* fail with HEV_ERR_AUDIT when the audit does not close (default true) */
    double engine_start_temp; /* engine coolant temperature at the start, K;
                            <= 0 (default, HEV_SIM_ENGINE_HOT): hot = the engine's
                            t_thermostat. Below hot the run is a cold start: the
                            coolant follows hev_engine_coolant_step and the fuel and
                            emission rates are multiplied by lambda_x(T)/lambda_x(T_hot)
                            (Eqs. 3.15-3.19); the energy management still decides on
                            the hot maps (docs/simulation.md). No effect without engine. */
    const hev_limits *limits; /* resource limits (limits.h), checked before allocating;
                            NULL (default): hev_limits_from_env() at create */
    bool soc_balance;    /* hev_simulate: the SOC-corrected figure by hev_sim_balance, as
                            hevsim reports it (default true); false: one run, and the
                            figure is the run's one-run estimate, labelled so
                            (HEV_SOCCOR_ONE_RUN) */
} hev_sim_options;

/* engine_start_temp value meaning "the engine's hot (thermostat) temperature". */
#define HEV_SIM_ENGINE_HOT 0.0

/* Defaults: backward, dt = 1 s, vehicle's EMS and SOC, record on, audit on, hot engine. */
hev_sim_options hev_sim_options_default(void);

typedef struct hev_sim hev_sim;

/*
** Time series of a run (arrays of n samples, one per step END, plus the
** initial sample at index 0: n = steps + 1). Units in the names' comments.
*/
typedef struct hev_sim_series {
    int n;
    const double *t;          /* s */
    const double *v_trace;    /* trace speed, m/s */
    const double *v;          /* vehicle speed, m/s */
    const double *wheel_force;/* force required at the tyres in the step ending here, N */
    const double *p_engine;   /* engine brake power, W */
    const double *eng_speed;  /* rad/s */
    const double *eng_torque; /* N*m */
    const double *mot_speed;  /* traction motor / MG2, rad/s */
    const double *mot_torque; /* N*m */
    const double *gen_speed;  /* generator / MG1, rad/s */
    const double *gen_torque; /* N*m */
    const double *p_batt;     /* store terminal power, W, > 0 charges */
    const double *i_batt;     /* store current, A, > 0 charges */
    const double *v_batt;     /* store terminal voltage, V */
    const double *soc;        /* - */
    const double *fuel_g_s;   /* g/s */
    const double *fuel_cum_l; /* cumulative fuel, L */
    const double *brake_force;/* friction brake force, N */
    const double *store_temp; /* store (lumped pack) temperature, K (0 without a store) */
    const double *store_heat; /* store heat generated over the step ending here (irreversible
                                 ohmic + RC + leakage, plus reversible heat Eq. 3.48), W:
                                 M*c*dT/dt = store_heat - h*(T - T_coolant) (Eqs. 3.44-3.49) */
    const double *eng_temp;   /* engine coolant temperature, K (0 without an engine) */
    const double *pump_speed; /* torque converter impeller, rad/s (0 without a converter) */
    const double *turbine_speed; /* torque converter turbine, rad/s (0 without) */
    const int *gear;          /* - */
    const int *mode;          /* hev_mode */
    const int *engine_state;  /* hev_engine_mode: off 0, cranking 1, idle 2, on 3 (backward and
                                 forward: off, on, or idle at an idle point) */
    const int *clutch;        /* Table 3.4 clutch state as digits (11, 101, 110, 111); 0 without */
} hev_sim_series;

/*
** Creates a simulation of veh over cycle (the raw trace; resampled to
** opt->dt inside). veh and cycle must outlive the sim, and veh must not
** change while it exists (the trace's demands, the EPA band and the forward
** driver's force scale are computed here, once). Errors: HEV_ERR_ARG
** (bad options; dt must be in (0, 10] s and at most the cycle's span),
** HEV_ERR_NOT_FOUND (unknown EMS name), HEV_ERR_MODE (EMS does not support
** the architecture), HEV_ERR_VALUE (an invalid HEVSIM_MAX_* variable, key =
** its name), HEV_ERR_RESOURCE (the run's steps or memory beyond opt->limits:
** checked before allocating, the message names the limit and how to raise
** it), HEV_ERR_NOMEM (an allocation failed; the message says which).
*/
hev_status hev_sim_create(const hev_vehicle *veh, const struct hev_cycle *cycle,
                          const hev_sim_options *opt, hev_sim **out, hev_error *err);
/* Bytes hev_sim_create allocates for cycle at step dt (the series, the
** resampled trace, the steps' demands), in double so that a huge request
** cannot wrap: what is checked against limits->max_memory_bytes. 0 when the
** cycle has fewer than one step at dt. A backward sim of a power-split
** vehicle also keeps a step memo (powertrain.h, hev_pt_step_memo), when it
** fits within the limit beside these; results are the same without it. */
double hev_sim_memory_bytes(const struct hev_cycle *cycle, double dt);
/* Drops what the sim keeps from its earlier runs (the step memo of a
** backward run), so that its next run computes as its first did: the same
** results, at a first run's cost (what `hevsim bench` times). */
void hev_sim_forget(hev_sim *sim);
/* Runs the whole cycle from the initial state (may be called again: it
** restarts). Fills res. HEV_ERR_AUDIT when the audit fails (res filled);
** HEV_ERR_RESOURCE when the dp strategy's grid exceeds the limits (checked
** before its tables are allocated). A store that cannot deliver is not an
** error: the vehicle falls behind (res->store_depleted_s, trace miss). */
hev_status hev_sim_run(hev_sim *sim, hev_results *res, hev_error *err);
/* Sets the initial SOC for the next hev_sim_run (SOC-balancing iterations). */
hev_status hev_sim_set_soc_initial(hev_sim *sim, double soc);
/* The initial SOC the sim's runs start from (the options', the vehicle's, or
** the last hev_sim_set_soc_initial). */
double hev_sim_get_soc_initial(const hev_sim *sim);
/* Time series of the last run (valid until the next run or free). */
hev_sim_series hev_sim_get_series(const hev_sim *sim);
/* Number of steps of the resampled cycle. */
int hev_sim_steps(const hev_sim *sim);
/* The resampled cycle the run follows. */
const struct hev_cycle *hev_sim_cycle(const hev_sim *sim);
void hev_sim_free(hev_sim *sim);
/* What a simulation is of, for the writers (the CSV's comment lines). */
typedef struct hev_sim_info {
    const struct hev_vehicle *vehicle;
    const struct hev_cycle *cycle; /* resampled */
    const char *ems;               /* the strategy's name */
    hev_sim_mode mode;
    double dt;                     /* s */
} hev_sim_info;
hev_sim_info hev_sim_get_info(const hev_sim *sim);

/* Convenience: create + run + free. */
hev_status hev_simulate(const hev_vehicle *veh, const struct hev_cycle *cycle,
                        const hev_sim_options *opt, hev_results *res, hev_error *err);

/*
** Writes the time series as CSV (header names each column with its unit)
** through hev_outfile, so that a failure leaves no file. Implemented with
** the other writers in src/io/sim_csv.c, over hev_sim_get_series.
*/
hev_status hev_sim_write_csv(const hev_sim *sim, const char *path, hev_error *err);

/* ---- performance tests (forward, full accelerator) ---------------------- */
typedef struct hev_perf {
    double t_0_60mph_s;       /* s to 60 mph from rest (< 0: not reached in 60 s) */
    double t_0_100kmh_s;      /* s to 100 km/h */
    double top_speed_mps;     /* highest steady speed on the level, m/s */
    double gradeability;      /* largest steady grade at grade_speed_mps, rise/run fraction */
    double grade_speed_mps;   /* speed of the gradeability figure, m/s */
} hev_perf;

/* Runs the performance tests (soc at the vehicle's initial SOC; dt in s, e.g. 0.05;
** grade_speed_mps e.g. 50 km/h). */
hev_status hev_perf_run(const hev_vehicle *veh, double dt, double grade_speed_mps,
                        hev_perf *out, hev_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_SIM_H */
