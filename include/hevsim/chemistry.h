/*
** chemistry.h - battery chemistry presets (seed Section 2.3.2, Tables 2.1-2.5,
** Fig. 2.13) and pack sizing from a chemistry.
**
** A chemistry file (kind: chemistry, data/chemistries/<name>.yaml) holds the
** cell-level ranges of the seed's tables as min/max pairs and a
** representative open-circuit-voltage curve OCV(SOC) per cell.
** Naming (MODELS.md Section 1): Wh/kg = specific energy, Wh/L = energy
** density, W/kg = specific power, W/L = power density (the seed swaps the
** words "density" and "specific" in places).
**
** Sign conventions: as everywhere in hevsim, battery current > 0 charges.
*/
#ifndef HEVSIM_CHEMISTRY_H
#define HEVSIM_CHEMISTRY_H

#include <stdbool.h>

#include "hevsim/battery.h"
#include "hevsim/status.h"
#include "hevsim/table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A range of the seed's tables; min == max for single values ("~2.1 V"). */
typedef struct hev_range {
    double min;
    double max;
} hev_range;

/* Cell-level figures of one table column (units in each field). Ranges whose
** table gives nothing are {0, 0} with the `has_` flag false. */
typedef struct hev_cell_ranges {
    hev_range specific_energy;   /* Wh/kg (file key specific_energy_wh_kg) */
    hev_range energy_density;    /* Wh/L */
    hev_range specific_power;    /* W/kg (10-s pulse for Li-ion, Table 2.5) */
    hev_range power_density;     /* W/L; has_power_density */
    hev_range round_trip_eff;    /* fraction 0..1 (file: round_trip_pct) */
    hev_range self_discharge;    /* fraction per month (file: self_discharge_pct_month) */
    hev_range cycle_life;        /* full cycles */
    hev_range pe_ratio;          /* 1/h; has_pe_ratio */
    hev_range nominal_voltage;   /* V per cell */
    bool has_power_density;
    bool has_pe_ratio;
} hev_cell_ranges;

/* Table 2.3: Li-ion cathode material (has_cathode false for lead-acid, NiMH). */
typedef struct hev_cathode {
    char compound[64];            /* e.g. "LiNi1/3Mn1/3Co1/3O2" */
    char structure[32];           /* layered / spinel / olivine */
    double potential;             /* V vs Li/Li+, average */
    hev_range specific_capacity;  /* mAh/g of cathode material (as in the table) */
    hev_range specific_energy;    /* Wh/kg of cathode material */
} hev_cathode;

typedef struct hev_chemistry {
    char name[32];             /* short name: lead_acid, nimh, lco, nmc, ... */
    char description[128];
    hev_cell_ranges cell;      /* HEV column (Tables 2.1, 2.2, 2.5 HEV) */
    hev_cell_ranges cell_ev;   /* EV column of Table 2.5; copy of cell if absent */
    bool has_ev;
    bool has_cathode;
    hev_cathode cathode;
    hev_table1d ocv;           /* V per cell vs SOC (fraction 0..1), clamped */
    double v_min;              /* V per cell, lowest terminal voltage allowed */
    double v_max;              /* V per cell, highest terminal voltage allowed */
} hev_chemistry;

/* Names of the shipped presets (NULL-terminated), in the order of the seed. */
extern const char *const hev_chemistry_names[];

/* Loads a chemistry file; `name_or_path` may be a preset name ("nmc") or a
** path. Errors are located (file:line:col: key). */
hev_status hev_chemistry_load(const char *name_or_path, hev_chemistry *chem,
                              hev_error *err);
/* Checks ranges (min <= max, positive), OCV monotone non-decreasing and
** inside [v_min, v_max]. */
hev_status hev_chemistry_validate(const hev_chemistry *chem, hev_error *err);

/* Which end of each range a sizing uses. */
typedef enum hev_range_pick {
    HEV_RANGE_MIN = 0, /* conservative: lowest specific energy/power (default) */
    HEV_RANGE_MID = 1,
    HEV_RANGE_MAX = 2
} hev_range_pick;

double hev_range_pick_value(hev_range r, hev_range_pick pick);

typedef struct hev_sizing_req {
    double energy;       /* J, nominal energy the pack must hold, > 0 */
    double power;        /* W, 10-s discharge power the pack must give, > 0 */
    double bus_voltage;  /* V, nominal pack voltage wanted, > 0 */
    double cell_capacity_ah; /* A*h of one cell; <= 0: one string of cells
                                sized to the need (n_parallel = 1) */
    hev_range_pick pick; /* which end of the table ranges */
    bool ev_column;      /* Li-ion: use Table 2.5's EV column, else HEV */
} hev_sizing_req;

typedef enum hev_sizing_bind {
    HEV_SIZING_ENERGY = 0, /* mass set by energy / specific energy */
    HEV_SIZING_POWER = 1   /* mass set by power / specific power */
} hev_sizing_bind;

typedef struct hev_sizing {
    int n_series;            /* cells in series: ceil(bus_voltage / v_nominal) */
    int n_parallel;          /* strings in parallel */
    double cell_capacity_ah; /* A*h per cell */
    double v_nominal_cell;   /* V, nominal cell voltage used */
    double specific_energy;  /* Wh/kg used */
    double specific_power;   /* W/kg used */
    double mass_for_energy;  /* kg = energy / specific energy */
    double mass_for_power;   /* kg = power / specific power */
    double mass;             /* kg of the pack (cells) actually chosen */
    double energy;           /* J, nominal energy of the chosen pack */
    double power;            /* W, 10-s power of the chosen pack = mass * specific power */
    double pack_voltage;     /* V, nominal: n_series * v_nominal_cell */
    double r_10s_cell;       /* Ohm, 10-s discharge resistance per cell (after r_scale) */
    double r_scale;          /* 1, factor applied to the closed-form resistance so that
                                the simulated peak power matches (1 if def == NULL) */
    double power_simulated;  /* W, simulated 10-s peak discharge power of the def at
                                50 % SOC (hev_battery_peak_power); 0 if def == NULL */
    hev_sizing_bind binding; /* which requirement set the mass */
} hev_sizing;

/*
** Sizes a pack of `chem` for the requirement and fills a battery definition
** (if def != NULL): OCV = chemistry curve, R from the specific power by the
** 10-s pulse definition at the minimum voltage:
**     P_cell = v_min * (OCV(50 %) - v_min) / R_10s          (documented choice)
** with R_10s split into R_ohm and an RC branch by the Table 3.3 ratios at
** 50 % SOC, then scaled until the def's SIMULATED 10-s peak discharge power
** at 50 % SOC (hev_battery_peak_power) is mass x specific power, within
** +0.1 % and never below (see docs/chemistry.md).
*/
hev_status hev_chemistry_size_pack(const hev_chemistry *chem, const hev_sizing_req *req,
                                   hev_sizing *out, hev_battery_def *def, hev_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_CHEMISTRY_H */
