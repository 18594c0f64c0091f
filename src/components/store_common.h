/*
** store_common.h - private: what the battery (battery.c) and the
** ultracapacitor (ultracap.c) do the same way as energy stores, beside the
** shared closed forms of store_math.h: the checks of a step's inputs and of a
** definition, the pack from its cells, the limit flags of a step, the output
** of a refused step, and the current of a step asked for a power.
**
** Both stores step with the current constant over dt, so a step's terminal
** energy is quadratic in it: P(I) = reff*I^2 + b*I (each store says what reff
** and b are). Sign convention as in store_out.h: current and power > 0 charge.
*/
#ifndef HEV_STORE_COMMON_H
#define HEV_STORE_COMMON_H

#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "hevsim/status.h"
#include "hevsim/store.h" /* HEV_STORE_TOL, hev_store_limit_edge */
#include "hevsim/store_out.h"

/* A step's input (current, power, voltage or state) and dt cannot be used. */
static inline bool hev_store_bad_input(double v, double dt)
{
    return !isfinite(v) || !(dt > 0.0) || !isfinite(dt);
}

/* A definition's value error at field `key` (the validators' one shape). */
static inline hev_status hev_store_bad(hev_error *err, const char *key, const char *what)
{
    return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key, "%s", what);
}

/* The pack from its cells: mass (kg, cells plus extra), volume (m^3) and
** voltage window (V, n_series cells). */
static inline double hev_pack_mass(double cell_mass, int n_series, int n_parallel,
                                   double extra_mass)
{
    return cell_mass * n_series * n_parallel + extra_mass;
}

static inline double hev_pack_volume(double cell_volume, int n_series, int n_parallel)
{
    return cell_volume * n_series * n_parallel;
}

static inline void hev_pack_voltage_window(double v_cell_min, double v_cell_max, int n_series,
                                           double *v_min, double *v_max)
{
    *v_min = v_cell_min * n_series;
    *v_max = v_cell_max * n_series;
}

/*
** HEV_STORE_LIM_V_* / _I_* flags of a step with current i whose terminal
** voltage is v_start at its start and v_end at its end (one held voltage:
** both the same), against the window [v_min, v_max] and the current bounds
** i_chg_max, i_dis_max (magnitudes), each with the relative tolerance.
*/
static inline unsigned hev_store_vi_flags(double v_start, double v_end, double v_min,
                                          double v_max, double i, double i_chg_max,
                                          double i_dis_max)
{
    const double tol = HEV_STORE_TOL;
    unsigned f = 0;
    if (v_start > v_max * (1 + tol) || v_end > v_max * (1 + tol))
        f |= HEV_STORE_LIM_V_MAX;
    if (v_start < v_min * (1 - tol) || v_end < v_min * (1 - tol))
        f |= HEV_STORE_LIM_V_MIN;
    if (i > i_chg_max * (1 + tol))
        f |= HEV_STORE_LIM_I_CHG;
    if (-i > i_dis_max * (1 + tol))
        f |= HEV_STORE_LIM_I_DIS;
    return f;
}

/* A power request beyond the direction's limit p_max (a magnitude), past
** round-off. */
static inline bool hev_store_beyond(double power, double p_max)
{
    return fabs(power) > hev_store_limit_edge(p_max);
}

/* The output of a step refused by a limit: nothing flows, the state (SOC,
** temperature) stays; the caller adds what was asked (p_limit or current). */
static inline void hev_store_out_refused(hev_store_out *o, unsigned flags, double soc,
                                         double temperature)
{
    memset(o, 0, sizeof *o);
    o->limit_flags = flags;
    o->soc = soc;
    o->temperature = temperature;
}

/*
** *i = the current giving power p on the branch of P(I) = reff*I^2 + b*I
** through zero (stable form of (-b + sqrt(b^2 + 4*reff*p))/(2*reff) for
** b > 0); false, *i untouched, when p lies beyond the parabola's extremum.
*/
static inline bool hev_store_current_for_power(double reff, double b, double p, double *i)
{
    const double disc = b * b + 4.0 * reff * p;
    if (disc < 0.0)
        return false;
    const double sq = sqrt(disc);
    *i = b > 0.0 ? 2.0 * p / (b + sq) : (-b + sq) / (2.0 * reff);
    return true;
}

#endif /* HEV_STORE_COMMON_H */
