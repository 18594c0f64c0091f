/*
** store.h - one energy-store interface over a battery or an ultracapacitor.
** The vehicle simulation uses only this.
**
** SIGN CONVENTION: current and terminal power > 0 CHARGE the store.
** Step semantics are those of battery.h / ultracap.h: a current step is
** always taken (limits reported in out->limit_flags); a power step that is
** not deliverable returns HEV_ERR_LIMIT with the state unchanged and
** out->p_limit = the achievable power in the requested direction.
*/
#ifndef HEVSIM_STORE_H
#define HEVSIM_STORE_H

#include "hevsim/battery.h"
#include "hevsim/status.h"
#include "hevsim/store_out.h"
#include "hevsim/ultracap.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The stores' acceptance tolerance: the limit flags and a power request's
** check take a power within p_max (1 + HEV_STORE_TOL) + HEV_STORE_TOL W of a
** limit p_max as at it (hev_store_limit_edge). */
#define HEV_STORE_TOL 1e-12

static inline double hev_store_limit_edge(double p_max)
{
    return p_max * (1.0 + HEV_STORE_TOL) + HEV_STORE_TOL;
}

typedef enum hev_store_kind {
    HEV_STORE_BATTERY = 0,
    HEV_STORE_ULTRACAP = 1
} hev_store_kind;

/* A store: its definition and its state, tagged by kind. Plain value. */
typedef struct hev_store {
    hev_store_kind kind;
    union {
        hev_battery_def battery;
        hev_ultracap_def ultracap;
    } def;
    union {
        hev_battery_state battery;
        hev_ultracap_state ultracap;
    } state;
} hev_store;

/* Fill a store from a definition at an initial SOC (1) and temperature (K). */
void hev_store_init_battery(hev_store *s, const hev_battery_def *def, double soc,
                            double temperature);
void hev_store_init_ultracap(hev_store *s, const hev_ultracap_def *def, double soc,
                             double temperature);
/* Reads a `kind: battery` or `kind: ultracap` file; the store starts at soc
** and temperature (K). */
hev_status hev_store_load(const char *path, hev_store *s, double soc, double temperature,
                          hev_error *err);
hev_status hev_store_validate(const hev_store *s, hev_error *err);

hev_status hev_store_step_current(hev_store *s, double current, double dt, hev_store_out *out);
hev_status hev_store_step_power(hev_store *s, double power, double dt, hev_store_out *out);
hev_status hev_store_step_voltage(hev_store *s, double voltage, double dt, hev_store_out *out);
/* Magnitudes (W, >= 0) available over the next step of dt. */
hev_status hev_store_power_limits(const hev_store *s, double dt, double *p_chg_max,
                                  double *p_dis_max);

/*
** Limits once, step reused (performance): hev_store_prepare gives the same
** magnitudes as hev_store_power_limits and keeps what the store's next
** hev_store_step_power_prepared needs (battery: parameters, RC coefficients
** and limits at the present state); the step's results are bit-identical to
** hev_store_step_power. A prep for another state or dt is recomputed.
*/
typedef struct hev_store_prep {
    hev_store_kind kind;
    double p_chg_max;          /* W, >= 0 */
    double p_dis_max;          /* W, >= 0 */
    hev_battery_prep battery;  /* battery stores only */
} hev_store_prep;
hev_status hev_store_prepare(const hev_store *s, double dt, hev_store_prep *prep);
hev_status hev_store_step_power_prepared(hev_store *s, const hev_store_prep *prep, double power,
                                         double dt, hev_store_out *out);

double hev_store_soc(const hev_store *s);         /* 1 */
double hev_store_voltage(const hev_store *s);     /* V, terminal voltage at zero current */
double hev_store_terminal_voltage(const hev_store *s, double current); /* V, at current I */
double hev_store_temperature(const hev_store *s); /* K */
double hev_store_mass(const hev_store *s);        /* kg */
/* Energy between SOC 0 and 1, J (battery: nominal at the present temperature;
** ultracap: usable energy). */
double hev_store_energy_capacity(const hev_store *s);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_STORE_H */
