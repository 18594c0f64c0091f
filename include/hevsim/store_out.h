/*
** store_out.h - the output of one energy-store step (battery or ultracap).
**
** Sign convention: current and terminal power > 0 CHARGE the store.
**
** Every step integrates its energies EXACTLY for a current held constant over
** the step (parameters frozen at the step's start state, see docs/battery.md),
** so the electrical audit closes to round-off:
**
**   e_terminal = e_stored + e_ohmic + e_rc_heat + e_rc_cap + e_coulombic + e_leak
**
** e_reversible and e_dissipated belong to the thermal audit:
**   m*c*(T1 - T0) = e_ohmic + e_rc_heat + e_leak + e_reversible + e_dissipated
** (the coulombic loss is not counted as heat, Eq. 3.44; see docs/battery.md).
*/
#ifndef HEVSIM_STORE_OUT_H
#define HEVSIM_STORE_OUT_H

#ifdef __cplusplus
extern "C" {
#endif

/* Bits of hev_store_out.limit_flags: which limit a step touched or a request
** would have crossed. */
enum {
    HEV_STORE_LIM_NONE = 0,
    HEV_STORE_LIM_V_MAX = 1,    /* terminal voltage above its maximum */
    HEV_STORE_LIM_V_MIN = 2,    /* terminal voltage below its minimum */
    HEV_STORE_LIM_I_CHG = 4,    /* charge current above its maximum */
    HEV_STORE_LIM_I_DIS = 8,    /* discharge current above its maximum */
    HEV_STORE_LIM_SOC_MAX = 16, /* SOC would rise above the window */
    HEV_STORE_LIM_SOC_MIN = 32, /* SOC would fall below the window */
    HEV_STORE_LIM_P_MAX = 64    /* beyond the maximum-power point (discharge) */
};

typedef struct hev_store_out {
    double current;        /* A, terminal current held over the step, > 0 charges */
    double power;          /* W, step-average terminal power = e_terminal/dt */
    double v_terminal;     /* V, step-average terminal voltage (power = v_terminal*current) */
    double v_start;        /* V, terminal voltage just after the step's start */
    double v_end;          /* V, terminal voltage at the step's end (step parameters) */
    double v_oc;           /* V, open-circuit (battery) / capacitor (ultracap) voltage at start */
    double soc;            /* 1, state of charge at the step's end */
    double temperature;    /* K, store temperature at the step's end */
    /* energies over the step, J (exact for piecewise-constant current) */
    double e_terminal;     /* J, integral of V*I dt, > 0 when charging */
    double e_stored;       /* J, into chemistry (V_oc*eta*I*dt) or into the ultracap's C */
    double e_ohmic;        /* J, I^2*R_ohm*dt (ultracap: ESR) */
    double e_rc_heat;      /* J, integral of V_dyn^2/R_dyn dt (battery RC branch) */
    double e_rc_cap;       /* J, 1/2*C_dyn*(V_dyn1^2 - V_dyn0^2) (battery RC branch) */
    double e_coulombic;    /* J, V_oc*(1 - eta)*I*dt, charge lost to side reactions */
    double e_leak;         /* J, ultracap leakage (self-discharge) loss */
    double e_reversible;   /* J, reversible (entropic) heat, Eq. 3.48 (thermal audit) */
    double e_dissipated;   /* J, heat from coolant into the store, Eq. 3.49 (< 0 = cooling) */
    double heat;           /* W, step-average irreversible heat generation */
    double p_limit;        /* W, on HEV_ERR_LIMIT: achievable power in the requested
                              direction (signed); otherwise the same-direction limit */
    unsigned limit_flags;  /* HEV_STORE_LIM_* bits */
} hev_store_out;

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_STORE_OUT_H */
