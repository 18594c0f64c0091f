/*
** battery.h - battery pack: equivalent circuit, SOC, lumped thermal model
** (seed Section 3.3, Eqs. 3.37-3.49; spec MODELS.md section 4).
**
** SIGN CONVENTION: current I and terminal power P > 0 CHARGE the pack
** (the seed's Fig. 3.20/3.22 "+charge, -discharge").
**
** Circuit (Fig. 3.19): V_t = V_oc + I*R_ohm + V_dyn            (Eqs. 3.37-3.39)
**                      dV_dyn/dt = -V_dyn/(R_dyn*C_dyn) + I/C_dyn (3.40-3.41)
** SOC:                 dSOC/dt = eta*I/(3600*Cap_Ah), eta on charge only (3.43)
** Thermal:             M*c*dT/dt = I^2 R_ohm + V_dyn^2/R_dyn + dS*I*eta*T/F*n_s
**                                  + h*(T_coolant - T)         (Eqs. 3.44-3.49)
**
** Parameters are CELL values in 2-D tables over (SOC in [0,1], temperature in
** K), separately for charge (I > 0) and discharge (I < 0). At I == 0 the set
** follows the sign of V_dyn (relaxation after a charge pulse uses the charge
** set; V_dyn <= 0 uses the discharge set). Out-of-range queries follow each
** table's rule (the presets clamp both axes). Cell -> pack:
**   V x n_s,  R x n_s/n_p,  C x n_p/n_s,  capacity (A*h) x n_p,
**   cell current limits x n_p, cell voltage limits x n_s.
**
** One step holds the current constant and freezes the parameters at the
** step's start (SOC0, T0, sign of I): the RC branch is stepped EXACTLY
** (V_dyn <- V_dyn*e^(-dt/tau) + I*R_dyn*(1 - e^(-dt/tau))), SOC exactly, and
** every energy in hev_store_out is the exact integral over the step, so the
** electrical audit closes to round-off (see store_out.h, docs/battery.md).
** Faraday's constant: the seed's 96487 C/mol (HEV_FARADAY_SEED).
*/
#ifndef HEVSIM_BATTERY_H
#define HEVSIM_BATTERY_H

#include <stdbool.h>

#include "hevsim/status.h"
#include "hevsim/store_out.h"
#include "hevsim/table.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hev_battery_def {
    char name[64];
    /* cell parameters over (x = SOC [0..1], y = temperature K) */
    hev_table2d v_oc_chg, v_oc_dis;   /* V, open-circuit voltage (Eq. 3.38) */
    hev_table2d r_ohm_chg, r_ohm_dis; /* Ohm, ohmic resistance (Eq. 3.39) */
    hev_table2d r_dyn_chg, r_dyn_dis; /* Ohm, RC-branch resistance (Eq. 3.40) */
    hev_table2d c_dyn_chg, c_dyn_dis; /* F, RC-branch capacitance (Eq. 3.41) */
    hev_table2d eta_chg;              /* 1, coulombic efficiency on charge, (0, 1] (Eq. 3.43) */
    double capacity_ah;               /* A*h, cell capacity (> 0) */
    int n_series;                     /* cells in series per string (>= 1) */
    int n_parallel;                   /* strings in parallel (>= 1) */
    /* limits */
    double v_cell_min;                /* V, minimum cell terminal voltage */
    double v_cell_max;                /* V, maximum cell terminal voltage */
    double i_cell_max_chg;            /* A, maximum charge current per cell (magnitude, > 0) */
    double i_cell_max_dis;            /* A, maximum discharge current per cell (magnitude, > 0) */
    double soc_min, soc_max;          /* 1, usable SOC window, 0 <= min < max <= 1 */
    /* mass, volume, thermal (Eqs. 3.44-3.49) */
    double cell_mass;                 /* kg per cell (> 0) */
    double extra_mass;                /* kg, pack structure/cooling beyond the cells (>= 0) */
    double cell_volume;               /* m^3 per cell; 0 = unknown (no W/L, Wh/L figures) */
    double specific_heat;             /* J/(kg*K), C_ESS of the whole pack mass (> 0) */
    double h_bat;                     /* W/K, pack-to-coolant heat transfer (>= 0) */
    double t_coolant;                 /* K, coolant temperature */
    double d_entropy;                 /* J/(mol*K), reaction entropy dS per cell (Eq. 3.48) */
} hev_battery_def;

typedef struct hev_battery_state {
    double soc;         /* 1, state of charge in [0, 1] (may leave the window) */
    double v_dyn;       /* V, pack RC-branch voltage */
    double temperature; /* K, lumped pack temperature */
} hev_battery_state;

/* Pack-level parameters at one operating point (after cell -> pack scaling). */
typedef struct hev_battery_params {
    double v_oc;     /* V */
    double r_ohm;    /* Ohm */
    double r_dyn;    /* Ohm */
    double c_dyn;    /* F */
    double eta;      /* 1, coulombic efficiency applied to I (1 on discharge) */
    double cap_c;    /* C (A*s), pack capacity */
    bool charge;     /* true: charge set */
} hev_battery_params;

/* The seed's Table 3.3 pack (4.4 A*h, 40 cells in series, 25 degC, BOL),
** stored as 40 series cells with cell values = table/40 (C_dyn x 40); the
** limits, mass and thermal values are documented assumptions (docs/battery.md). */
hev_battery_def hev_battery_def_default(void);
/* Checks every field and table; err names the wrong field. */
hev_status hev_battery_def_validate(const hev_battery_def *def, hev_error *err);
/* Reads a `kind: battery` file (located errors). */
hev_status hev_battery_def_load(const char *path, hev_battery_def *def, hev_error *err);

/* Initial state: SOC, temperature (K), V_dyn = 0 (rested). */
hev_battery_state hev_battery_state_init(double soc, double temperature);

/* Pack parameters at (soc, T) for the charge (charge = true) or discharge set. */
void hev_battery_params_at(const hev_battery_def *def, double soc, double temperature,
                           bool charge, hev_battery_params *p);

/* Pack capacity, A*h; pack mass, kg; pack volume, m^3 (0 = unknown);
** pack voltage limits, V; pack current limits (magnitudes), A. */
double hev_battery_capacity_ah(const hev_battery_def *def);
double hev_battery_mass(const hev_battery_def *def);
double hev_battery_volume(const hev_battery_def *def);
void hev_battery_voltage_limits(const hev_battery_def *def, double *v_min, double *v_max);
void hev_battery_current_max(const hev_battery_def *def, double *i_chg, double *i_dis);

/* Terminal voltage right now for a current I (V_oc + I*R_ohm + V_dyn), V. */
double hev_battery_voltage(const hev_battery_def *def, const hev_battery_state *st,
                           double current);

/*
** One step with the terminal current held at `current` (A, > 0 charges) for
** dt (s). The current is imposed: the step is always taken; limits crossed
** are reported in out->limit_flags. HEV_ERR_ARG for dt <= 0 or non-finite input.
*/
hev_status hev_battery_step_current(const hev_battery_def *def, hev_battery_state *st,
                                    double current, double dt, hev_store_out *out);

/*
** One step delivering the step-average terminal power `power` (W, > 0 charges):
** solves Reff*I^2 + b*I = P with V_dyn's exact step average (closed form).
** If the power is not deliverable over the step (voltage, current or SOC
** limit, or beyond the maximum-power point) returns HEV_ERR_LIMIT, leaves the
** state UNCHANGED, sets out->p_limit to the achievable power in the requested
** direction (signed) and out->limit_flags to the binding limit. No clipping.
*/
hev_status hev_battery_step_power(const hev_battery_def *def, hev_battery_state *st,
                                  double power, double dt, hev_store_out *out);

/*
** One step with the terminal voltage at the END of the step held to `voltage`
** (V): the current follows in closed form. HEV_ERR_LIMIT (state unchanged,
** out->current = the current it would need) when that current crosses the
** current or SOC limit or the voltage is outside the pack's window.
*/
hev_status hev_battery_step_voltage(const hev_battery_def *def, hev_battery_state *st,
                                    double voltage, double dt, hev_store_out *out);

/*
** Largest charge / discharge current magnitudes (A, >= 0) and terminal powers
** (W, >= 0) a step of dt can hold without crossing the voltage limits (at the
** step's start and end), the current limits or the SOC window; discharge power
** is also capped at the maximum-power point. Any output pointer may be NULL.
*/
hev_status hev_battery_current_limits(const hev_battery_def *def, const hev_battery_state *st,
                                      double dt, double *i_chg_max, double *i_dis_max);
hev_status hev_battery_power_limits(const hev_battery_def *def, const hev_battery_state *st,
                                    double dt, double *p_chg_max, double *p_dis_max);

/*
** Limits computed once, step reused (performance): hev_battery_prepare fills
** both directions' limits at a state for a step of dt (the same numbers as
** hev_battery_power_limits); hev_battery_step_power_prepared then takes the
** step of hev_battery_step_power from that same state without recomputing
** the parameters, RC coefficients and limits -- bit-identical results. If
** the state or dt differ from the prepared ones it recomputes (still exact).
*/
typedef struct hev_battery_prep {
    bool valid;              /* prepared without error */
    hev_battery_state st;    /* the state it was prepared for */
    double dt;               /* s, the step it was prepared for */
    double p_chg_max;        /* W, >= 0, as hev_battery_power_limits */
    double p_dis_max;        /* W, >= 0 */
    double priv[2][32];      /* per direction (charge, discharge): private to battery.c */
} hev_battery_prep;

hev_status hev_battery_prepare(const hev_battery_def *def, const hev_battery_state *st,
                               double dt, hev_battery_prep *prep);
hev_status hev_battery_step_power_prepared(const hev_battery_def *def, hev_battery_state *st,
                                           const hev_battery_prep *prep, double power,
                                           double dt, hev_store_out *out);

/* ---- characterization by simulation (src/components/battery_char.c) ------------------ */

/*
** Peak charge and discharge power (W, magnitudes) over a pulse of pulse_s
** seconds from rest (V_dyn = 0) at soc and temperature (K): the largest
** CONSTANT terminal power whose every step (dt) is deliverable, i.e. stays
** within the voltage/current/SOC limits and below the maximum-power point
** throughout; found by bisection on simulation (relative tolerance 1e-9).
*/
hev_status hev_battery_peak_power(const hev_battery_def *def, double soc, double temperature,
                                  double pulse_s, double dt, double *p_chg, double *p_dis);

/* Round trip at a C-rate between two SOC end points (docs/battery.md). */
typedef struct hev_battery_round_trip_result {
    double efficiency;  /* 1, e_out / e_in (terminal energies) */
    double e_in;        /* J, terminal energy in while charging soc_lo -> soc_hi */
    double e_out;       /* J, terminal energy out while discharging soc_hi -> soc_lo */
    double t_discharge; /* s */
    double t_charge;    /* s */
    unsigned limit_flags; /* HEV_STORE_LIM_* touched on the way (current imposed) */
} hev_battery_round_trip_result;

/* Starts rested at soc_hi, discharges at c_rate * capacity to soc_lo, then
** charges at the same current back to soc_hi (last steps shortened to land
** exactly on the end points). */
hev_status hev_battery_round_trip(const hev_battery_def *def, double soc_lo, double soc_hi,
                                  double c_rate, double temperature, double dt,
                                  hev_battery_round_trip_result *r);

/* Nominal energy, J: pack capacity x integral of the discharge V_oc over
** SOC 0..1 at temperature (exact for the piecewise-linear table). */
double hev_battery_nominal_energy(const hev_battery_def *def, double temperature);

typedef struct hev_battery_summary {
    double capacity_ah;        /* A*h, pack */
    double energy_wh;          /* Wh, nominal (hev_battery_nominal_energy) */
    double v_nominal;          /* V, energy_wh / capacity_ah */
    double mass_kg;            /* kg, pack */
    double volume_l;           /* L, pack; 0 = unknown */
    double p_chg_peak_w;       /* W, peak charge power (pulse) */
    double p_dis_peak_w;       /* W, peak discharge power (pulse) */
    double pe_ratio_per_h;     /* 1/h, p_dis_peak / energy_wh */
    double specific_energy_wh_kg; /* Wh/kg */
    double specific_power_w_kg;   /* W/kg, peak discharge power / mass */
    double energy_density_wh_l;   /* Wh/L (0 if volume unknown) */
    double power_density_w_l;     /* W/L (0 if volume unknown) */
    double round_trip;         /* 1, round-trip efficiency */
} hev_battery_summary;

/* All of the above at soc / temperature / pulse_s; round trip at c_rate
** between soc_lo and soc_hi. */
hev_status hev_battery_summarize(const hev_battery_def *def, double soc, double temperature,
                                 double pulse_s, double c_rate, double soc_lo, double soc_hi,
                                 double dt, hev_battery_summary *s);

/*
** Example 3.5 current profile (A, > 0 charges) at time t (s), a documented
** stand-in for the seed's Fig. 3.22, which prints no numbers: 50 blocks of
** 50 s (2500 s) of 1-s constant-current segments - a discharge peak, a
** regeneration pulse, a cruise segment and smaller pulses - with amplitudes
** varied by a fixed pseudo-random sequence; the peak discharge is -200 A in
** the first 500 s and smaller later; the charge peak is +100 A. The cruise
** current sets the SOC trend (down, hold, up). See docs/battery.md.
*/
double hev_battery_example35_current(double t);
#define HEV_EXAMPLE35_DURATION 2500.0 /* s */
#define HEV_EXAMPLE35_SOC0 0.76       /* initial SOC */

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_BATTERY_H */
