/*
** hppc.h - hybrid pulse power characterization (HPPC) test of the seed's
** Fig. 3.20: generate the current profile, run it on a battery pack, and
** identify the equivalent-circuit parameters (Fig. 3.19, Eqs. 3.37-3.41)
** V_oc, R_ohm, R_dyn, C_dyn - charge and discharge - versus SOC from a
** voltage/current record (simulated, or a user's CSV file).
**
** Sign convention: current > 0 CHARGES the pack (seed Fig. 3.20
** "+charge, -discharge").
**
** Test sequence (one "level" per SOC step, starting full and rested):
**   initial rest -> [ discharge pulse -> rest -> charge pulse -> rest ->
**   discharge of one SOC step -> long rest ] at each level; the last level
**   (soc_end) has the pulses but no further SOC step.
** The voltage at the end of each (long or initial) rest is the OCV.
**
** Record convention (CSV `time_s,current_a,voltage_v`): row k holds the
** time t_k, the current that flowed during (t_{k-1}, t_k] and the terminal
** voltage at t_k. Row 0 is the state before the first step (its current is
** not used). A simulated record is exact under this convention.
*/
#ifndef HEVSIM_HPPC_H
#define HEVSIM_HPPC_H

#include <stdbool.h>
#include <stdio.h>

#include "hevsim/battery.h"
#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Phase marker of each profile step. */
typedef enum hev_hppc_phase {
    HEV_HPPC_INITIAL_REST = 0, /* rest after full charge */
    HEV_HPPC_DIS_PULSE = 1,    /* discharge pulse */
    HEV_HPPC_PULSE_REST = 2,   /* rest between the pulses */
    HEV_HPPC_CHG_PULSE = 3,    /* charge pulse */
    HEV_HPPC_POST_REST = 4,    /* rest after the charge pulse */
    HEV_HPPC_SOC_STEP = 5,     /* 1C discharge of one SOC step */
    HEV_HPPC_LONG_REST = 6     /* long rest establishing the OCV */
} hev_hppc_phase;

/* Test definition. C-rates refer to capacity_ah (1C = capacity_ah A). */
typedef struct hev_hppc_def {
    double capacity_ah;    /* A*h, pack capacity, > 0 (default 4.4, Table 3.3) */
    double soc_start;      /* fraction, first level (default 1.0) */
    double soc_end;        /* fraction, last level (default 0.0) */
    double soc_step;       /* fraction, SOC step between levels (default 0.1) */
    double initial_rest;   /* s, rest before the first pulse (default 60) */
    double dis_c_rate;     /* 1/h, discharge pulse magnitude (default 5) */
    double dis_duration;   /* s, discharge pulse width (default 10) */
    double pulse_rest;     /* s, rest after each pulse (default 40; seed 40-60) */
    double chg_c_rate;     /* 1/h, charge pulse magnitude (default 5) */
    double chg_duration;   /* s, charge pulse width (default 10) */
    double step_c_rate;    /* 1/h, SOC-step discharge rate (default 1) */
    double long_rest;      /* s, rest establishing the OCV (default 3600; seed 1-2 h) */
} hev_hppc_def;

hev_hppc_def hev_hppc_def_default(void);
hev_status hev_hppc_def_validate(const hev_hppc_def *def, hev_error *err);

/* The profile sampled at dt: step k covers [t[k], t[k] + dt) with current
** current[k]. Arrays are allocated once by hev_hppc_profile_make. */
typedef struct hev_hppc_profile {
    int n;                 /* number of steps */
    double dt;             /* s */
    double *t;             /* s, t[k] = k*dt, start of step k */
    double *current;       /* A, > 0 charges */
    unsigned char *phase;  /* hev_hppc_phase of step k */
    unsigned char *level;  /* SOC level index of step k (0 = soc_start) */
    int n_levels;          /* number of SOC levels */
    double step_current;   /* A, SOC-step discharge magnitude actually used
                              (adjusted so one step moves exactly soc_step) */
} hev_hppc_profile;

/*
** Builds the profile. Durations are rounded to whole steps of dt; the
** pulses keep equal charge in and out, and the SOC-step current is set so
** that each step removes exactly soc_step * capacity (Eq. 3.43, eta = 1).
*/
hev_status hev_hppc_profile_make(const hev_hppc_def *def, double dt,
                                 hev_hppc_profile *prof, hev_error *err);
void hev_hppc_profile_free(hev_hppc_profile *prof);

/* A voltage/current record (see the record convention above). */
typedef struct hev_hppc_record {
    int n;            /* rows */
    double *t;        /* s, strictly increasing */
    double *current;  /* A, > 0 charges */
    double *voltage;  /* V, terminal */
} hev_hppc_record;

void hev_hppc_record_free(hev_hppc_record *rec);

/*
** Runs the profile on a pack from `state0` (e.g. SOC 1, relaxed) with the
** battery's current-driven step; the record gets prof->n + 1 rows. Returns
** the battery's status if a step fails (e.g. a limit), with the time.
*/
hev_status hev_hppc_run(const hev_battery_def *def, const hev_battery_state *state0,
                        const hev_hppc_profile *prof, hev_hppc_record *rec,
                        hev_error *err);

/* Reads a CSV `time_s,current_a,voltage_v` (header required; blank lines
** and lines starting with '#' skipped). Errors: file:line:col: column: what. */
hev_status hev_hppc_record_load(const char *path, hev_hppc_record *rec, hev_error *err);
/* Writes the record as CSV (same format). */
hev_status hev_hppc_record_write(const hev_hppc_record *rec, FILE *f);

/* Identification settings. */
typedef struct hev_hppc_ident_opts {
    double capacity_ah;   /* A*h for coulomb counting, > 0 */
    double soc_start;     /* SOC at row 0 (default 1.0: full, rested) */
    double coulombic_eff; /* applied to charge current (default 1) */
    double rest_current;  /* A, |I| <= this counts as rest (default 0.01 * capacity) */
    double min_long_rest; /* s, a rest at least this long gives an OCV point (default 600) */
    double max_pulse;     /* s, constant-current segments up to this long are pulses (default 120) */
    int refine_iter;      /* drift-correction iterations (default 30; 0 = direct fits only) */
    double refine_tol;    /* stop when the largest relative correction is below this (default 1e-6) */
} hev_hppc_ident_opts;

hev_hppc_ident_opts hev_hppc_ident_opts_default(double capacity_ah);

#define HEV_HPPC_MAX_POINTS 64

/* Identified parameters at one SOC point (pack level). */
typedef struct hev_hppc_point {
    double soc;        /* fraction, by coulomb counting at the end of the rest */
    double v_oc;       /* V, voltage at the end of the rest */
    double r_ohm_chg;  /* Ohm */
    double r_ohm_dis;  /* Ohm */
    double r_dyn_chg;  /* Ohm */
    double r_dyn_dis;  /* Ohm */
    double c_dyn_chg;  /* F */
    double c_dyn_dis;  /* F */
    double tau_chg;    /* s, R_dyn*C_dyn of the charge fit */
    double tau_dis;    /* s */
    double rms_chg;    /* V, rms residual of the charge-pulse fit */
    double rms_dis;    /* V */
    bool has_chg;      /* a charge pulse was found and fitted */
    bool has_dis;
} hev_hppc_point;

typedef struct hev_hppc_result {
    int n;                               /* points, SOC ascending */
    hev_hppc_point p[HEV_HPPC_MAX_POINTS];
    double capacity_ah;                  /* A*h used */
    int refine_done;                     /* drift-correction iterations taken */
    double refine_change;                /* largest relative correction of the last one */
} hev_hppc_result;

/*
** Identifies the parameters from a record:
**  - SOC by coulomb counting from soc_start (Eq. 3.43);
**  - V_oc(SOC) = voltage at the end of each long rest (and of the initial
**    rest), interpolated linearly between points;
**  - each pulse (a constant-current segment after a rest) is fitted as
**      V(t) - V_oc(SOC(t)) = a + b*exp(-(t - t0)/tau)
**    (least squares: golden-section search in log tau, linear in a, b);
**    the jump at t0 gives R_ohm = (a + b - V_dyn(t0)) / I with
**    V_dyn(t0) = V(t0) - V_oc(SOC(t0)), then R_dyn = a/I - R_ohm and
**    C_dyn = tau / R_dyn (Eqs. 3.37, 3.39, 3.41 with I constant).
**  - The direct fits are exact when the parameters stay constant during a
**    pulse; the SOC moves during a pulse, so the parameters (interpolated
**    in SOC) drift and bias the fits. Drift correction (refine_iter > 0):
**    the record's current is replayed through the battery model built from
**    the current estimate p (hev_hppc_result_to_battery_def), the replay is
**    identified directly, and p <- p + (direct(data) - direct(replay)),
**    until the correction is below refine_tol: a fixed point where the
**    model reproduces the data's pulse fits. Skipped (direct fits
**    returned, refine_done = 0) when a point lacks a pulse or a direct
**    estimate is not positive.
*/
hev_status hev_hppc_identify(const hev_hppc_record *rec, const hev_hppc_ident_opts *opts,
                             hev_hppc_result *res, hev_error *err);

/* Battery definition holding the identified pack-level table as one cell
** (n_series = n_parallel = 1, single temperature temp_k, clamped tables,
** coulombic efficiency eta, wide voltage/current limits). */
hev_status hev_hppc_result_to_battery_def(const hev_hppc_result *res, double eta,
                                          double temp_k, hev_battery_def *def,
                                          hev_error *err);

/* Fit of one pulse: samples y[j] at times s[j] (s from the pulse start, > 0).
** Minimizes sum (y - a - b*exp(-s/tau))^2. Returns HEV_ERR_NUMERIC if the
** data show no exponential (tau at the search bound). */
hev_status hev_hppc_fit_exp(const double *s, const double *y, int n, double tau_lo,
                            double tau_hi, double *a, double *b, double *tau,
                            double *rms);

/* How the identified (pack-level) table is written as a battery file. */
typedef struct hev_hppc_yaml_opts {
    const char *name;    /* name: of the battery (NULL: "hppc identified") */
    const char *source;  /* source: note (NULL: a generic note) */
    int n_series;        /* cells in series the pack has (>= 1; tables are written
                            as `level: pack`, so the cell values are table/n_series) */
    int n_parallel;      /* strings in parallel (>= 1) */
    double temp_c;       /* degC, temperature of the test (the single temp_c breakpoint) */
    double v_min;        /* V, pack; > 0: written as limits.v_cell_min_v = v_min/n_series */
    double v_max;        /* V, pack; > 0: written as limits.v_cell_max_v = v_max/n_series */
} hev_hppc_yaml_opts;

hev_hppc_yaml_opts hev_hppc_yaml_opts_default(void);

/* Writes the result as a battery file (kind: battery, the schema of
** data/batteries/seed_table33.yaml) that hev_battery_def_load reads back.
** HEV_ERR_VALUE if a point lacks its charge or discharge pulse. */
hev_status hev_hppc_write_battery_yaml(const hev_hppc_result *res,
                                       const hev_hppc_yaml_opts *opts, FILE *f,
                                       hev_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_HPPC_H */
