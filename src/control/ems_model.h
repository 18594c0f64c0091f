/*
** ems_model.h - private: the reduced energy-store model that ECMS and the
** dynamic programming use to price and predict battery power.
**
** Battery (Eqs. 3.37-3.43), parameters frozen at the step's start (SOC,
** present temperature) as in battery.h, current I held over the step:
**   V_t,avg = V_oc + f*V_dyn0 + I*(R_ohm + R_dyn*(1 - f)),
**   f = (tau/dt)*(1 - exp(-dt/tau)), tau = R_dyn*C_dyn   (step average of the
**   exact RC solution; f -> 1 for dt << tau)
**   P = V_t,avg*I  ->  I = 2P / (b + sqrt(b^2 + 4 R_eff P)),  b = V_oc + f V_dyn0
**   dSOC = eta*I*dt/(3600 Cap_Ah)  (Eq. 3.43, eta on charge only)
**   P_chem = V_oc*eta*I            (power into the stored energy)
** V_dyn0 is estimated from the bus voltage at zero current
** (hev_pt_state.v_bus = V_oc + V_dyn) when one is given, else 0 (RC branch
** at rest: the DP's backward pass, where the RC state is unknown). With
** V_dyn0 = 0 and dt of 1 s this is the R-int model up to R_dyn*(1 - f) ~ 2 %
** of R_dyn. Ultracapacitor: V_oc -> V_c(SOC) from SOC = (V_c^2 - V_min^2) /
** (V_max^2 - V_min^2), R -> ESR, dSOC = V_c*I*dt/E_usable, leakage neglected.
*/
#ifndef HEVSIM_EMS_MODEL_H
#define HEVSIM_EMS_MODEL_H

#include "hevsim/powertrain.h"
#include "hevsim/store.h"
#include "hevsim/vehicle.h"

typedef struct hev_store_pt {
    double soc;                /* - */
    double v_oc_c, v_oc_d;     /* open-circuit voltage, charge / discharge set, V */
    double b_c, b_d;           /* V_oc + f*V_dyn0, V */
    double r_c, r_d;           /* effective resistance R_ohm + R_dyn*(1 - f), Ohm */
    double k_c, k_d;           /* dSOC per A*s */
    double eta_c;              /* coulombic efficiency on charge, - */
    double p_chg_max;          /* W, >= 0: current limit and V_max */
    double p_dis_max;          /* W, >= 0: current limit, V_min, maximum-power point */
} hev_store_pt;

/* Model of store s (its kind, def, temperature) at soc for a step of dt (s);
** v_bus (V) = the bus voltage at zero current now, <= 0 when unknown. */
void hev_store_pt_at(const hev_store *s, double soc, double dt, double v_bus, hev_store_pt *pt);

/*
** Terminal power p (W, > 0 charges) held over dt: fills *current (A),
** *p_chem (W, power into the stored energy, > 0 charging) and *dsoc.
** Returns 1 when deliverable, 0 when beyond the discharge or charge limit
** (outputs still filled, for a power clamped to the limit).
*/
int hev_store_pt_power(const hev_store_pt *pt, double p, double dt, double *current,
                       double *p_chem, double *dsoc);

/* The SOC window ECMS and DP keep: the vehicle's [soc_min, soc_max], kept at
** least HEV_EMS_STORE_MARGIN inside the store's own hard window (where the
** store refuses even the accessory load). */
#define HEV_EMS_STORE_MARGIN 0.005
void hev_ems_soc_window(const hev_vehicle *veh, double *soc_min, double *soc_max);

/* Private flag: the candidate's terminal power is beyond the store limits the
** simulation will apply this step (executing it would fail the run). */
#define HEV_EMS_BEYOND_STORE (1u << 30)

/* Marks ev infeasible with HEV_EMS_BEYOND_STORE when its p_batt exceeds
** pst's charge / discharge limits (1e-9 relative + 1e-6 W slack). Guards
** against a powertrain that does not check a limit itself. */
void hev_ems_check_store(const hev_pt_state *pst, hev_eval *ev);

/*
** Which of n evaluated candidates of one step an optimiser may pick:
** feasible ones; or, when none is (the demand cannot be met whatever the
** engine does), those with the step's smallest shortfall force (+1e-9
** relative, +1e-6 N) of all -- of those, the ones whose only limit is the
** motor's if there are any. The simulation then reports the trace miss.
** Candidates with flags == ~0u (not evaluated) or HEV_EMS_BEYOND_STORE never
** qualify. adm[i] = 0/1.
** Returns the number admissible.
*/
int hev_ems_admissible(const hev_eval *ev, int n, int *adm);

#endif /* HEVSIM_EMS_MODEL_H */
