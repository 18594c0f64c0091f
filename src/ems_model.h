/*
** ems_model.h - private: the reduced energy-store model that ECMS and the
** dynamic programming use to price and predict battery power.
**
** R-int model (RC branch of Eq. 3.40-3.41 neglected, i.e. V_dyn = 0):
**   V_t = V_oc(SOC) + I*R_ohm(SOC)                     (Eqs. 3.37-3.39)
**   P   = V_t*I  ->  I = 2P / (V_oc + sqrt(V_oc^2 + 4 R P))   (P, I > 0 charge)
**   dSOC = k*I*dt with k = eta/(3600 Cap_Ah) (Eq. 3.43, eta on charge only)
**   P_chem = V_oc*eta*I  (power into / out of the stored energy)
** Ultracapacitor: V_oc -> V_c(SOC) from SOC = (V_c^2 - V_min^2)/(V_max^2 -
** V_min^2), R -> ESR, k = V_c/E_usable (energy-based SOC), leakage neglected.
** Parameters are frozen at the store's present temperature.
*/
#ifndef HEVSIM_EMS_MODEL_H
#define HEVSIM_EMS_MODEL_H

#include "hevsim/powertrain.h"
#include "hevsim/store.h"

typedef struct hev_store_pt {
    double soc;                /* - */
    double v_oc_c, r_c, k_c;   /* charge set: V, Ohm, dSOC per A*s */
    double v_oc_d, r_d, k_d;   /* discharge set */
    double eta_c;              /* coulombic efficiency on charge, - */
    double p_chg_max;          /* W, >= 0: current limit and V_max */
    double p_dis_max;          /* W, >= 0: current limit, V_min, maximum-power point */
} hev_store_pt;

/* Model parameters of store s (its kind, def, temperature) at soc. */
void hev_store_pt_at(const hev_store *s, double soc, hev_store_pt *pt);

/*
** Terminal power p (W, > 0 charges) held over dt: fills *current (A),
** *p_chem (W, power into the stored energy, > 0 charging) and *dsoc.
** Returns 1 when deliverable, 0 when beyond the discharge or charge limit
** (outputs still filled, for a power clamped to the limit).
*/
int hev_store_pt_power(const hev_store_pt *pt, double p, double dt, double *current,
                       double *p_chem, double *dsoc);

/*
** Which of n evaluated candidates of one step an optimiser may pick:
** feasible ones; or, when none is (the demand cannot be met whatever the
** engine does), those with the step's smallest shortfall force (+1e-9
** relative, +1e-6 N) -- among those whose only limit is the motor's if there
** are any, else among all. The simulation then reports the trace miss.
** Candidates with flags == ~0u (not evaluated) never qualify. adm[i] = 0/1.
** Returns the number admissible.
*/
int hev_ems_admissible(const hev_eval *ev, int n, int *adm);

#endif /* HEVSIM_EMS_MODEL_H */
