/*
** results.h - what a drive-cycle simulation reports: fuel, emissions,
** electrical energy, SOC, SOC-corrected fuel economy, modes, trace miss,
** and the energy audit. Definitions: docs/simulation.md.
*/
#ifndef HEVSIM_RESULTS_H
#define HEVSIM_RESULTS_H

#include <stdbool.h>
#include <stddef.h>

#include "hevsim/powertrain.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
** Energy audit over the run, J. Every term is integrated per step from the
** component that produces it (not derived as a remainder; in a dynamic run
** the engine's loss while it is not loaded is its fuel and crank work less
** what its shaft stores and drives, docs/dynamic.md):
**   fuel_j + store_j + starter_j = aero_j + rolling_j + grade_j + kinetic_j
**                      + rotating_j + loss_engine_j + loss_generator_j
**                      + loss_motor_j + loss_transmission_j + loss_converter_j
**                      + loss_final_drive_j + loss_brake_j + loss_store_j
**                      + accessory_j
** residual_j = left - right; residual_rel = |residual_j| / max(|left|, |right|,
** |grade_j|, |kinetic_j|, 1 J): relative to the largest energy that enters or
** leaves (a descent's potential energy and a slowing vehicle's kinetic energy
** are inputs too; on a level cycle from rest to rest this is max(|left|,
** |right|)). A run whose residual_rel exceeds HEV_AUDIT_TOL fails with
** HEV_ERR_AUDIT.
*/
#define HEV_AUDIT_TOL 1e-9

/* sizeof(hev_results), for bindings that allocate it without its layout. */
size_t hev_results_size(void);

typedef struct hev_audit {
    double fuel_j;            /* fuel burned x lower heating value, J */
    double store_j;           /* chemical energy released by the store (net; < 0 if it gained), J */
    double aero_j;            /* aerodynamic drag work, J */
    double rolling_j;         /* rolling resistance work, J */
    double grade_j;           /* work against gravity on grades (potential energy gained), J */
    double kinetic_j;         /* kinetic energy change incl. rotating inertia, J */
    double loss_engine_j;     /* J */
    double loss_generator_j;  /* J */
    double loss_motor_j;      /* J */
    double loss_transmission_j; /* gearbox, planetary, launch clutch, J */
    double loss_converter_j;  /* torque converter, J */
    double loss_final_drive_j;/* J */
    double loss_brake_j;      /* friction brakes, J */
    double loss_store_j;      /* store internal: ohmic + RC heat + coulombic + RC energy change, J */
    double accessory_j;       /* accessory consumption, J */
    double starter_j;         /* drawn from a conventional car's 12 V starter battery (its
                                 starter, and the accessories while the engine is not
                                 running), dynamic runs, J; 0 otherwise */
    double rotating_j;        /* work on rotating parts outside m_eff: the engine (with
                                 the machine geared to it) in dynamic runs, and the parts a
                                 stepped gearbox ties to the wheels (hev_pt_rotating_mass)
                                 in the gear of each step; from rest to rest it is what the
                                 shifts dissipated in the clutches, J */
    double left_j;            /* fuel_j + store_j + starter_j */
    double right_j;           /* sum of the other terms */
    double residual_j;        /* left_j - right_j */
    double residual_rel;      /* |residual_j| / max(|left_j|, |right_j|, |grade_j|, |kinetic_j|, 1 J) */
} hev_audit;

/*
** How fuel_l_per_100km_soc_corrected was obtained. Its one definition for a
** hybrid is the charge-balanced figure of hev_sim_balance (soc_correct.h):
** ITERATED, else LINEAR; hev_simulate and every command of hevsim report
** that. hev_sim_run alone cannot (it is one run), and fills the field with
** its one-run estimate, labelled ONE_RUN so that it is never taken for the
** balanced figure.
*/
typedef enum hev_soc_correction {
    HEV_SOCCOR_NONE = 0,     /* no store (conventional): equals the uncorrected figure */
    HEV_SOCCOR_LINEAR = 1,   /* SAE J1711-style linear regression of fuel on the store's
                                net energy change over runs from several initial SOCs
                                (soc_correct.h (b)) */
    HEV_SOCCOR_ITERATED = 2, /* initial SOC iterated until final = initial (control engineer) */
    HEV_SOCCOR_NOT_APPLICABLE = 3, /* BEV: no fuel */
    HEV_SOCCOR_ONE_RUN = 4   /* hev_sim_run's estimate from this one run: the store's net
                                energy charged back at the run's own engine-to-store
                                efficiency (docs/simulation.md); not a balance */
} hev_soc_correction;

/*
** Quantities a vehicle does not have. hev_results holds numbers for every
** field, but some mean nothing for some vehicles, and the writers (CSV
** series, hev_results_to_json, hevsim's reports) leave them empty in CSV
** and null in JSON, never 0 (0 degC is a real temperature, 0 L a real
** consumption):
**   no engine (BEV): fuel_*, mpg_us, co2_*, emis_*,
**     fuel_l_per_100km_soc_corrected (soc_correction NOT_APPLICABLE),
**     engine_starts, engine_on_s, map_extrapolated_s, cold_start,
**     engine_temp_*, cold_fuel_extra_kg; series: engine speed, torque and
**     temperature, fuel rate and cumulative fuel;
**   no store (conventional): elec_wh_per_km, soc_*, store_current_*,
**     store_voltage_*, store_temp_*; series: store power, current,
**     voltage, SOC, temperature and heat.
**   no motor (conventional): bus_demand_*.
*/

typedef struct hev_results {
    int steps;                /* simulated steps */
    double dt;                /* step, s */
    double duration_s;        /* s */
    double distance_m;        /* distance driven (actual), m */
    double distance_trace_m;  /* distance of the trace, m */

    double fuel_kg;           /* kg */
    double fuel_l;            /* L */
    double fuel_l_per_100km;  /* L/100 km over the driven distance (0 if none) */
    double mpg_us;            /* miles per US gallon (0 when no fuel; infinite avoided) */
    double co2_g;             /* g, from fuel carbon */
    double co2_g_per_km;      /* g/km */
    double emis_g[HEV_SPECIES_COUNT];        /* g, by hev_species ([FUEL] = fuel g) */
    double emis_g_per_km[HEV_SPECIES_COUNT]; /* g/km */

    double store_terminal_out_j; /* net energy drawn from the store terminals, J (< 0: net charged) */
    double elec_wh_per_km;    /* store_terminal_out_j per km, Wh/km (the BEV's consumption) */
    double regen_j;           /* energy returned to the store terminals while braking, J */

    double soc_initial;       /* - */
    double soc_final;         /* - */
    double soc_min, soc_max;  /* - */
    double fuel_l_per_100km_soc_corrected; /* charge-sustaining equivalent, L/100 km (see
                                              hev_soc_correction for which one) */
    hev_soc_correction soc_correction;     /* method used */
    double soc_correction_eff;             /* engine fuel -> store terminal efficiency of
                                              the one-run estimate, - */

    double time_in_mode_s[HEV_MODE_COUNT]; /* s */
    int engine_starts;        /* off -> on transitions (dynamic: cranking sequences begun) */
    double engine_on_s;       /* s */
    double engine_start_fuel_g;   /* fuel burnt by starts: from firing until the engine has
                                     run up to (90 % of) its idle speed (dynamic runs; 0
                                     otherwise: a quasi-static start costs nothing), g */
    double engine_start_energy_j; /* crank energy of the starts (electrical, from the
                                     bus or the 12 V battery), dynamic runs, J */
    double engine_state_s[4];     /* time in each engine state: off, cranking, idle, on
                                     (backward / forward: off, -, idle points, on), s */
    int gear_shifts;              /* gear changes of the run (stepped gearboxes) */
    int motor_syncs;              /* seed-parallel, dynamic runs: clutch mode changes that
                                     waited for the motor to bring its rotor to the new
                                     mode's speed (docs/dynamic.md); 0 otherwise */
    double motor_sync_s;          /* time spent in them (no traction), s */
    int motor_sync_forced;        /* of them, closed on a speed difference the motor had no
                                     torque for (a store that cannot spin it up): that jump of
                                     the rotor's kinetic energy is not booked */
    double bus_demand_min_w;  /* lowest power the traction motor (MG2) and the accessories
                                 draw from the bus (Fig. 3.9's "engine-shaft demand" of the
                                 series car), W; vehicles with a motor */
    double bus_demand_max_w;  /* highest, W */
    double engine_power_min_w;/* lowest engine brake power while it runs, W; with an engine */
    double engine_power_max_w;/* highest, W */
    double map_extrapolated_s;/* time the fuel map was extrapolated above its top row, s */
    double infeasible_s;      /* time the powertrain could not meet the demand, s */
    double store_depleted_s;  /* start of the first step at which the store was at its
                                 discharge limit (empty, or at its power limit) while the
                                 demand went unmet, s on the cycle's clock; < 0: never.
                                 Not an error: the vehicle falls behind (trace miss) and
                                 the accessories go short (docs/simulation.md) */
    double accessory_unmet_j; /* accessory energy the store could not feed (shed), J; the
                                 audit's accessory_j is what was fed */

    /* store electrical and thermal ranges over the recorded samples (0 without a store) */
    double store_current_min_a, store_current_max_a; /* A, > 0 charges (step values) */
    double store_voltage_min_v, store_voltage_max_v; /* V, step-average terminal voltage */
    double store_temp_initial;   /* K */
    double store_temp_max;       /* K */
    double store_temp_final;     /* K */

    /* engine coolant (0 without an engine) */
    bool cold_start;             /* started below the hot temperature (sim.h engine_start_temp) */
    double engine_temp_initial;  /* coolant at the start, K */
    double engine_temp_final;    /* coolant at the end, K */
    double cold_fuel_extra_kg;   /* fuel burnt above the hot maps' figure (cold penalty), kg */

    bool trace_miss;          /* some sample outside the EPA band (+-2 mph, +-1 s) */
    int trace_miss_samples;   /* samples outside */
    double longest_miss_s;    /* s */
    double max_speed_shortfall_mps; /* largest (band lower limit - actual), m/s, >= 0 */
    double distance_error_m;  /* actual - trace, m */
    double distance_error_rel;/* - */

    hev_audit audit;
} hev_results;

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_RESULTS_H */
