/*
** ultracap.h - ultracapacitor pack (seed Section 2.3.3; MODELS.md section 1).
**
** SIGN CONVENTION: current I and terminal power P > 0 CHARGE the pack.
**
** Model: series ESR + ideal capacitor C with a parallel leakage resistance
** R_leak (self-discharge). With V_c the capacitor voltage (state):
**   V_t = V_c + I*ESR,   C*dV_c/dt = I - V_c/R_leak,   Q = C*V_c,  E = 1/2*C*V_c^2.
** A step holds I constant and integrates V_c EXACTLY
** (V_c <- I*R_leak + (V_c - I*R_leak)*e^(-dt/(R_leak*C))), with the energies
** of store_out.h in closed form: e_stored = 1/2*C*(V_c1^2 - V_c0^2),
** e_ohmic = I^2*ESR*dt, e_leak = integral of V_c^2/R_leak dt.
** Cell -> pack: C x n_p/n_s, ESR and R_leak x n_s/n_p, voltages x n_s,
** current limit x n_p.
** SOC is defined on the usable window as the usable-energy fraction
**   SOC = (V_c^2 - V_min^2)/(V_max^2 - V_min^2),
** so usable energy = 1/2*C*(V_max^2 - V_min^2) and SOC 0..1 spans it.
** Voltage limits apply to the terminal voltage (start and end of a step) and
** to V_c (the SOC window). Lumped thermal model as the battery's (no
** reversible heat): M*c*dT/dt = I^2*ESR + V_c^2/R_leak + h*(T_coolant - T).
*/
#ifndef HEVSIM_ULTRACAP_H
#define HEVSIM_ULTRACAP_H

#include "hevsim/status.h"
#include "hevsim/store_out.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hev_ultracap_def {
    char name[64];
    double capacitance;   /* F per cell (> 0) */
    double esr;           /* Ohm per cell (> 0) */
    double r_leak;        /* Ohm per cell, leakage resistance (> 0) */
    double v_cell_min;    /* V, bottom of the usable window (>= 0) */
    double v_cell_max;    /* V, rated cell voltage (> v_cell_min) */
    double i_cell_max;    /* A, current limit per cell, both directions (> 0) */
    int n_series;         /* cells in series (>= 1) */
    int n_parallel;       /* strings in parallel (>= 1) */
    double cell_mass;     /* kg per cell (> 0) */
    double extra_mass;    /* kg, pack structure (>= 0) */
    double cell_volume;   /* m^3 per cell, 0 = unknown */
    double specific_heat; /* J/(kg*K) (> 0) */
    double h_cool;        /* W/K, pack-to-coolant heat transfer (>= 0) */
    double t_coolant;     /* K */
} hev_ultracap_def;

typedef struct hev_ultracap_state {
    double v_cap;       /* V, pack capacitor voltage */
    double temperature; /* K */
} hev_ultracap_state;

/* A pack of Maxwell BCAP3000 cells (data/ultracaps/maxwell_bcap3000.yaml). */
hev_ultracap_def hev_ultracap_def_default(void);
hev_status hev_ultracap_def_validate(const hev_ultracap_def *def, hev_error *err);
hev_status hev_ultracap_def_load(const char *path, hev_ultracap_def *def, hev_error *err);

/* State at a given SOC (usable-energy fraction) and temperature (K). */
hev_ultracap_state hev_ultracap_state_at_soc(const hev_ultracap_def *def, double soc,
                                             double temperature);

/* Pack values: C (F), ESR (Ohm), R_leak (Ohm), window (V), current limit (A),
** mass (kg), volume (m^3, 0 = unknown), usable energy 1/2*C*(Vmax^2-Vmin^2) (J). */
double hev_ultracap_capacitance(const hev_ultracap_def *def);
double hev_ultracap_esr(const hev_ultracap_def *def);
double hev_ultracap_r_leak(const hev_ultracap_def *def);
void hev_ultracap_voltage_limits(const hev_ultracap_def *def, double *v_min, double *v_max);
double hev_ultracap_current_max(const hev_ultracap_def *def);
double hev_ultracap_mass(const hev_ultracap_def *def);
double hev_ultracap_volume(const hev_ultracap_def *def);
double hev_ultracap_usable_energy(const hev_ultracap_def *def);

double hev_ultracap_soc(const hev_ultracap_def *def, const hev_ultracap_state *st);
/* Terminal voltage for current I now: V_c + I*ESR, V. */
double hev_ultracap_voltage(const hev_ultracap_def *def, const hev_ultracap_state *st,
                            double current);

/* Same shapes and status rules as the battery (battery.h). */
hev_status hev_ultracap_step_current(const hev_ultracap_def *def, hev_ultracap_state *st,
                                     double current, double dt, hev_store_out *out);
hev_status hev_ultracap_step_power(const hev_ultracap_def *def, hev_ultracap_state *st,
                                   double power, double dt, hev_store_out *out);
hev_status hev_ultracap_step_voltage(const hev_ultracap_def *def, hev_ultracap_state *st,
                                     double voltage, double dt, hev_store_out *out);
hev_status hev_ultracap_current_limits(const hev_ultracap_def *def,
                                       const hev_ultracap_state *st, double dt,
                                       double *i_chg_max, double *i_dis_max);
hev_status hev_ultracap_power_limits(const hev_ultracap_def *def, const hev_ultracap_state *st,
                                     double dt, double *p_chg_max, double *p_dis_max);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_ULTRACAP_H */
