/*
** engine.h - internal combustion engine (seed Section 3.1, MODELS.md §2).
**
** Four states with the transitions inside the model:
**   OFF --(run requested)--> CRANKING --(speed >= firing speed)--> IDLE
**   IDLE --(clutched or torque demand > 0)--> ON --(open clutch, no demand)--> IDLE
**   any --(run not requested)--> OFF;  IDLE/ON --(speed < stall speed)--> OFF
** Cranking: Eq. 3.1; closed-throttle torque: Eqs. 3.2-3.6; off: Eq. 3.7;
** idle governor: Eqs. 3.8-3.9 in the discrete form 3.21; on: Eqs. 3.10-3.14;
** fuel and emissions with temperature factors: Eqs. 3.15-3.19.
**
** Sign conventions:
**   - speeds are >= 0 (the crankshaft turns one way only; w = 0 is at rest);
**   - the closed-throttle torque tau_cct and the accessory torque are
**     RETARDING MAGNITUDES (>= 0) acting against rotation (MODELS.md
**     Interpretation; the seed prints the Eq. 3.20 coefficients negative);
**   - the brake torque (output of hev_engine_step, argument of the fuel map)
**     is the torque the crankshaft delivers to what it drives, > 0 drives
**     the load, < 0 brakes it (engine off and clutched: Eq. 3.7);
**   - "brake torque" for the fuel map is the torque after the engine's own
**     friction tau_cct and BEFORE the accessories: accessories are an
**     external load the combustion must also supply (docs/engine.md).
** Units: SI everywhere (rad/s, N*m, W, J, K, kg, s) except where a field
** name says otherwise (displacement_l, density_kg_per_l, g/s emissions,
** g/kg emission indices).
*/
#ifndef HEVSIM_ENGINE_H
#define HEVSIM_ENGINE_H

#include <stdbool.h>

#include "hevsim/status.h"
#include "hevsim/table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Molar masses for CO2 from fuel carbon (IUPAC standard atomic weights). */
#define HEV_M_CO2_G_MOL 44.01  /* g/mol CO2 */
#define HEV_M_C_G_MOL 12.011   /* g/mol C */

/* ---- fuel --------------------------------------------------------------- */

typedef struct hev_fuel {
    char name[32];           /* "diesel", "gasoline", or user-given */
    double density_kg_per_l; /* kg/L (liquid, ~15 degC) */
    double lhv;              /* lower heating value, J/kg */
    double carbon_fraction;  /* carbon mass fraction, kg C per kg fuel */
} hev_fuel;

/* Presets (sources in docs/engine.md: Argonne GREET fuel specifications). */
hev_fuel hev_fuel_diesel(void);
hev_fuel hev_fuel_gasoline(void);
/* Preset by name ("diesel", "gasoline"); HEV_ERR_NOT_FOUND otherwise. */
/* Hydrogen: LHV 120 MJ/kg, no carbon (src/components/engine.c). */
hev_fuel hev_fuel_hydrogen(void);
hev_status hev_fuel_by_name(const char *name, hev_fuel *out);
/* kg CO2 per kg fuel burnt completely: carbon_fraction * 44.01 / 12.011. */
double hev_fuel_co2_per_kg(const hev_fuel *f);

/* ---- emissions ------------------------------------------------------------ */

typedef enum hev_species {
    HEV_SPECIES_FUEL = 0, /* only for temperature factors (lambda_fuel, Eq. 3.15) */
    HEV_SPECIES_CO = 1,
    HEV_SPECIES_HC = 2,
    HEV_SPECIES_NOX = 3,
    HEV_SPECIES_PM = 4,
    HEV_SPECIES_COUNT = 5
} hev_species;

/* "fuel", "co", "hc", "nox", "pm". */
const char *hev_species_name(hev_species s);

/* ---- definition ------------------------------------------------------------ */

typedef enum hev_fuel_model {
    HEV_FUEL_MODEL_TABLE = 0,  /* 2-D hot fuel map (Table 3.1) */
    HEV_FUEL_MODEL_WILLANS = 1 /* fuel power = (P_brake + P_friction(w)) / eta_ind */
} hev_fuel_model;

typedef enum hev_fuel_map_axis {
    HEV_FUEL_AXIS_POWER = 0, /* fuel_map.x is brake power, W (Table 3.1) */
    HEV_FUEL_AXIS_TORQUE = 1 /* fuel_map.x is brake torque, N*m */
} hev_fuel_map_axis;

typedef struct hev_engine_def {
    char name[64];         /* label */
    hev_fuel fuel;         /* fuel burnt (properties, CO2) */
    double displacement_l; /* swept volume d of Eq. 3.2, L */
    double inertia;        /* J_eng, crankshaft + flywheel, kg*m^2 */
    double w_idle;         /* idle speed target of the governor, rad/s */
    double w_fire;         /* firing speed: cranking -> idle, rad/s */
    double w_stall;        /* below this speed a running engine stalls -> off, rad/s */
    double w_max;          /* omega_max_eng of Eq. 3.2 and rev limit, rad/s */

    /* Closed-throttle torque, Eq. 3.2, as retarding magnitudes vs coolant
    ** temperature (x: K). alpha1 per litre (static breakaway, N*m/L);
    ** alpha2 Coulomb, alpha3 viscous, alpha4 compression (N*m). */
    hev_table1d alpha1, alpha2, alpha3, alpha4;

    /* Accessories: power drawn vs speed (x: rad/s, y: W), Fig. 3.6(a); the
    ** torque is P/w (Eq. 3.10) plus a constant torque part (Eq. 3.7). */
    hev_table1d access_power;
    double access_torque_const; /* N*m, constant-torque accessories (>= 0) */

    hev_table1d max_torque; /* tau_max(w) of Eq. 3.14 (x: rad/s, y: N*m) */

    /* Hot fuel consumption (g_fuel_hot of Eq. 3.15). */
    hev_fuel_model fuel_model;
    hev_fuel_map_axis fuel_axis; /* table model: what fuel_map.x is */
    hev_table2d fuel_map;        /* table model: x power W or torque N*m,
                                 ** y speed rad/s, z kg/s; infeasible cells */
    double willans_eta;          /* Willans model: indicated efficiency (0,1] */
    double willans_fmep[3];      /* friction mep a, b, c: fmep = a + b*n + c*n^2,
                                 ** Pa, with n = speed in krpm (Heywood Eq. 13.15 form) */

    /* Emissions: g per kg of (hot) fuel for CO, HC, NOx, PM (index by
    ** hev_species; [HEV_SPECIES_FUEL] unused, 0). Used for a species
    ** without a map. */
    double emission_index[HEV_SPECIES_COUNT];
    /* Hot emission maps g_x_hot(tau, w) of Eqs. 3.16-3.19, per species
    ** (optional; [HEV_SPECIES_FUEL] never set): when has_emission_map[x],
    ** the rate is emission_map[x] (x: brake power W or brake torque N*m as
    ** emission_axis[x] says, y: speed rad/s, z: g/s, infeasible cells only
    ** where the fuel map has them, same axes) instead of EI_x * hot fuel. */
    bool has_emission_map[HEV_SPECIES_COUNT];
    hev_fuel_map_axis emission_axis[HEV_SPECIES_COUNT];
    hev_table2d emission_map[HEV_SPECIES_COUNT];
    /* Temperature factors lambda_x(T), Eqs. 3.15-3.19 (x: coolant K), 1 when hot. */
    hev_table1d temp_factor[HEV_SPECIES_COUNT];

    /* Lumped coolant warm-up model (docs/engine.md):
    ** C dT/dt = f_cool * P_fuel - UA (T - T_amb), T <= T_thermostat. */
    double thermal_capacity; /* C, J/K */
    double coolant_fraction; /* f_cool, share of fuel power to the coolant, [0,1] */
    double ua_ambient;       /* UA, W/K */
    double t_thermostat;     /* thermostat set temperature, K */

    /* Idle governor, Eq. 3.21:
    ** tau = kp e(k) + ki Ts sum e(i) + kd (e(k) - e(k-1))/Ts, e in rad/s. */
    double gov_kp;          /* N*m per rad/s */
    double gov_ki;          /* N*m per rad (per rad/s per s) */
    double gov_kd;          /* N*m per rad/s^2 */
    double gov_ts;          /* sample time Ts, s (> 0) */
    bool gov_feedforward;   /* add tau_ref = tau_access + tau_cct (Eq. 3.8) */
} hev_engine_def;

/* The seed's 1.8 L 85 kW diesel of Example 3.1 with the Table 3.1 map and
** the documented choices of docs/engine.md (same as
** data/engines/seed_diesel_1p8.yaml). */
hev_engine_def hev_engine_def_default(void);
/* Names the first wrong field in err->key. */
hev_status hev_engine_def_validate(const hev_engine_def *def, hev_error *err);
/* Reads a `kind: engine` YAML file (found through hev_find_data). */
hev_status hev_engine_def_load(const char *path, hev_engine_def *def, hev_error *err);

/* ---- static characteristics -------------------------------------------- */

/* tau_max(w), N*m; 0 for w < 0 or w > w_max. */
double hev_engine_max_torque(const hev_engine_def *def, double w);
/* Moving-shaft closed-throttle torque magnitude, Eqs. 3.2, 3.4-3.6 (w > 0):
** alpha2 + alpha3 w/w_max + alpha4 (w/w_max)^2 at coolant temperature T (K).
** Returns 0 at w <= 0 (see hev_engine_breakaway_torque). */
double hev_engine_cct(const hev_engine_def *def, double w, double temp);
/* Static breakaway torque alpha1(T) * d, Eq. 3.3, N*m. */
double hev_engine_breakaway_torque(const hev_engine_def *def, double temp);
/* Accessory torque magnitude at w, N*m: constant part + P_acc(w)/w, with
** the w -> 0 guard P_acc(w_g)/w_g, w_g = 1 rad/s. */
double hev_engine_access_torque(const hev_engine_def *def, double w);

/* Hot fuel rate at brake torque (N*m) and speed (rad/s), kg/s (>= 0).
** Returns HEV_LOOKUP_* flags: INFEASIBLE when the map cell is not reachable,
** torque > tau_max(w), w > w_max or w < 0 (*kg_per_s = 0 then);
** OUT_OF_RANGE when a map rule (clamp/extrapolate) was applied.
** Brake torque below 0 (partly fuelled, tau_b in [-tau_cct, 0)): the 0-power
** fuel scaled by (tau_b + tau_cct)/tau_cct at the thermostat temperature. */
unsigned hev_engine_fuel_rate(const hev_engine_def *def, double torque_nm, double w,
                              double *kg_per_s);
/* lambda_x(T), Eqs. 3.15-3.19 (temp: coolant K). */
double hev_engine_temp_factor(const hev_engine_def *def, hev_species s, double temp);
/* Emission rates g/s at brake torque, speed and coolant temperature:
** g_s[x] = lambda_x(T) * g_x_hot (Eqs. 3.16-3.19) with g_x_hot the species'
** map at (torque or power, speed) when it has one, else EI_x * hot fuel;
** g_s[FUEL] = fuel rate g/s with lambda_fuel (Eq. 3.15). No fuel, no
** emissions: every rate is 0 where the hot fuel is 0 (infeasible, at rest,
** fuel cut). Below zero brake torque (partly fuelled) a map is read at zero
** torque and scaled like the fuel, hot(tau)/hot(0). Returns the fuel
** look-up's flags (a map's own out-of-range rule is not flagged). */
unsigned hev_engine_emission_rates(const hev_engine_def *def, double torque_nm, double w,
                                   double temp, double g_s[HEV_SPECIES_COUNT]);
/* The same with the temperature factors given, lam[k] = hev_engine_temp_factor(def, k, T)
** (performance: factors computed once for a fixed temperature); bit-identical. */
unsigned hev_engine_emission_rates_lam(const hev_engine_def *def, double torque_nm, double w,
                                       const double lam[HEV_SPECIES_COUNT],
                                       double g_s[HEV_SPECIES_COUNT]);

/*
** Memo of one hev_engine_emission_rates_lam query. The key is the engine,
** the query's bit patterns and the factors' bits; the value is the rates
** and the flags, so a hit is what the call computes. Zeroed = empty; the
** engine must not change while the memo holds it. (A dynamic run asks the
** powertrain's point again when the engine's speed holds.)
*/
typedef struct hev_engine_rates_memo {
    const hev_engine_def *def;        /* NULL: empty */
    unsigned long long tb, w;         /* bit patterns of torque_nm and w */
    double lam[HEV_SPECIES_COUNT];
    unsigned flags;
    double g[HEV_SPECIES_COUNT];
} hev_engine_rates_memo;

/* hev_engine_emission_rates_lam through the memo m (NULL: none): a hit is
** copied out, a miss is computed and held. */
unsigned hev_engine_emission_rates_memo(const hev_engine_def *def, double torque_nm, double w,
                                        const double lam[HEV_SPECIES_COUNT],
                                        double g_s[HEV_SPECIES_COUNT],
                                        hev_engine_rates_memo *m);
/* Lumped coolant warm-up model over dt (s) from temp (K) with fuel power
** fuel_power (W, the fuel actually burnt) and ambient_temp (K):
** C dT/dt = f_cool * P_fuel - UA (T - T_amb), integrated exactly for constant
** P_fuel; a rise is capped at t_thermostat (the thermostat opens) and a
** coolant already above it does not rise further. Returns T(dt), K. Used by
** hev_engine_step and by the vehicle simulation's cold start (sim.h). */
double hev_engine_coolant_step(const hev_engine_def *def, double temp, double fuel_power,
                               double ambient_temp, double dt);
/* Brake thermal efficiency tau*w / (m_fuel_hot * LHV) in [0, 1); 0 when
** infeasible, at zero fuel or non-positive brake power. */
double hev_engine_brake_efficiency(const hev_engine_def *def, double torque_nm, double w);

/*
** Operating line (the seed's Fig. 3.10 idea): for each power level from 0
** to the highest reachable power, the speed of lowest hot fuel rate among
** feasible points (torque <= tau_max, map cell reachable) within the map's
** speed range and [w_idle, w_max]; ties go to the lower speed. Linear
** interpolation of the result between its breakpoints is checked to stay
** feasible (speeds are raised where it would not). x: W, y: rad/s, clamp.
*/
hev_status hev_engine_operating_line(const hev_engine_def *def, hev_table1d *speed_vs_power);

/* Load time (calibrating a Willans engine to its peak brake efficiency):
** the highest hev_engine_brake_efficiency(def, T(w), w) over w = w_idle +
** (w_max - w_idle) * k / n, k = 0..n, T = hev_engine_max_torque, bit for
** bit, with the torque curve read forward and its limit found once per
** speed. */
double hev_engine_curve_best_efficiency(const hev_engine_def *def, int n);

/* ---- dynamic model: the 4-state step ------------------------------------- */

typedef enum hev_engine_mode {
    HEV_ENGINE_OFF = 0,
    HEV_ENGINE_CRANKING = 1,
    HEV_ENGINE_IDLE = 2,
    HEV_ENGINE_ON = 3
} hev_engine_mode;

const char *hev_engine_mode_str(hev_engine_mode m); /* "off", "cranking", ... */

typedef struct hev_engine_state {
    hev_engine_mode mode;
    double speed;        /* crankshaft speed, rad/s (>= 0) */
    double coolant_temp; /* K */
    double gov_sum;      /* Ts * sum e(i) of Eq. 3.21, rad */
    double gov_prev_err; /* e(k-1), rad/s */
    double gov_torque;   /* governor output held between samples, N*m */
    double gov_clock;    /* time since the last governor sample, s */
    bool gov_primed;     /* false until the first sample after firing */
} hev_engine_state;

/* At rest, off, coolant at temp (K). */
void hev_engine_state_init(const hev_engine_def *def, hev_engine_state *st, double temp);

typedef struct hev_engine_inputs {
    bool run;              /* engine requested running (key on / EMS on) */
    double starter_torque; /* N*m applied by starter or MG while CRANKING (>= 0) */
    double torque_demand;  /* N*m brake torque wanted by the load (ON), Eq. 3.13 */
    bool clutched;         /* crankshaft coupled to a shaft whose speed is imposed */
    double shaft_speed;    /* rad/s, the imposed speed when clutched */
    double ambient_temp;   /* K, for the warm-up model */
    double idle_load;      /* N*m, load on the free shaft while IDLE (e.g. an alternator),
                              held against by the governor (added to its Eq. 3.8
                              feed-forward when gov_feedforward); 0 = none */
} hev_engine_inputs;

typedef struct hev_engine_outputs {
    hev_engine_mode mode;  /* state after the step */
    bool fired;            /* crossed the firing speed in this step */
    bool stalled;          /* dropped below the stall speed in this step */
    double speed;          /* rad/s at the end of the step */
    double torque_gen;     /* tau_gen: combustion torque (governor or Eq. 3.13), N*m */
    double torque_brake;   /* torque delivered to the load, N*m (< 0: braking) */
    double shortfall;      /* torque_demand - delivered when limited (>= 0), N*m */
    bool limited;          /* tau_gen hit tau_max(w) (Eq. 3.14) */
    double torque_cct;     /* closed-throttle torque (magnitude), N*m */
    double torque_access;  /* accessory torque (magnitude), N*m */
    double fuel_rate;      /* kg/s, with lambda_fuel(T) */
    double fuel_power;     /* W, fuel_rate * LHV */
    double emissions_g_s[HEV_SPECIES_COUNT]; /* CO, HC, NOx, PM in g/s ([FUEL]: g/s fuel) */
    double co2_g_s;        /* g/s from fuel carbon */
    double coolant_temp;   /* K at the end of the step */
    unsigned lookup_flags; /* HEV_LOOKUP_* of the fuel look-up */
} hev_engine_outputs;

/*
** Advances the engine by dt (s). Shaft dynamics are semi-implicit: the
** viscous and compression terms are taken at the new speed, the rest at the
** old (first order, unconditionally stable for the retarding terms); the
** speed never goes below 0 and stays 0 while the drive is below breakaway.
** The governor is sampled every gov_ts (zero-order hold in between); a dt
** longer than gov_ts is split into equal sub-steps no longer than gov_ts
** (an imposed shaft speed ramped linearly across them), and the outputs'
** rates and torques are the means over dt. Returns HEV_ERR_ARG for dt <= 0
** or non-finite inputs.
*/
hev_status hev_engine_step(const hev_engine_def *def, hev_engine_state *st,
                           const hev_engine_inputs *in, double dt, hev_engine_outputs *out);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_ENGINE_H */
