/*
** ems_params.c - the energy-management parameters a vehicle file holds:
** their defaults and range checks (ems_params.h).
**
** Plain data of the vehicle definition, beside it in the powertrains layer:
** the vehicle reads and validates them without the strategies (control/),
** which read them in turn.
*/
#include "hevsim/ems_params.h"

#include <math.h>
#include <string.h>

#include "hevsim/units.h"

hev_ems_params hev_ems_params_default(void)
{
    hev_ems_params p;
    memset(&p, 0, sizeof p);
    p.kind = HEV_EMS_THERMOSTAT;
    p.soc_target = 0.60;
    p.soc_low = 0.50;
    p.soc_high = 0.70;
    p.p_on = 0.0;              /* best-efficiency power of the operating line */
    p.p_min = 5e3;
    p.p_max = 0.0;             /* engine maximum */
    p.k_soc = 200e3;           /* 2 kW per 1 % SOC below target */
    p.p_on_threshold = 8e3;
    p.p_off_threshold = 4e3;
    p.v_engine_on = 50.0 * HEV_KMH_TO_MPS;
    p.soc_ev_min = 0.45;
    p.t_min_on = 10.0;
    p.t_min_off = 0.0;
    p.ecms_s0 = 2.5;
    p.ecms_kp = 5.0;
    p.ecms_ki = 0.0;
    p.dp_soc_points = 201; /* 101 can tie ECMS within the grid error (docs) */
    p.dp_soc_min = 0.30;
    p.dp_soc_max = 0.80;
    return p;
}

#define CHECK(cond, field, msg)                                                          \
    do {                                                                                 \
        if (!(cond))                                                                     \
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "ems." field, "%s", msg); \
    } while (0)

hev_status hev_ems_params_validate(const hev_ems_params *p, hev_error *err)
{
    CHECK(p->kind >= 0 && p->kind < HEV_EMS_KIND_COUNT, "strategy", "unknown strategy");
    CHECK(p->soc_low >= 0.0 && p->soc_low < p->soc_high && p->soc_high <= 1.0, "soc_low",
          "need 0 <= soc_low < soc_high <= 1");
    CHECK(p->soc_target >= 0.0 && p->soc_target <= 1.0, "soc_target", "must be in [0, 1]");
    CHECK(isfinite(p->p_on), "p_on_kw", "must be finite");
    CHECK(isfinite(p->p_min) && p->p_min >= 0.0, "p_min_kw", "must be >= 0");
    CHECK(isfinite(p->p_max), "p_max_kw", "must be finite");
    CHECK(p->p_max <= 0.0 || p->p_max >= p->p_min, "p_max_kw", "must be >= p_min_kw");
    CHECK(isfinite(p->k_soc) && p->k_soc >= 0.0, "k_soc_kw", "must be >= 0");
    CHECK(isfinite(p->p_on_threshold), "p_on_threshold_kw", "must be finite");
    CHECK(isfinite(p->p_off_threshold) && p->p_off_threshold <= p->p_on_threshold,
          "p_off_threshold_kw", "must be <= p_on_threshold_kw");
    CHECK(isfinite(p->v_engine_on) && p->v_engine_on >= 0.0, "v_engine_on_kmh", "must be >= 0");
    CHECK(p->soc_ev_min >= 0.0 && p->soc_ev_min <= 1.0, "soc_ev_min", "must be in [0, 1]");
    CHECK(isfinite(p->t_min_on) && p->t_min_on >= 0.0, "t_min_on_s", "must be >= 0");
    CHECK(isfinite(p->t_min_off) && p->t_min_off >= 0.0, "t_min_off_s", "must be >= 0");
    CHECK(p->dp_soc_points >= 2, "dp_soc_points", "must be >= 2");
    CHECK(p->dp_soc_min < p->dp_soc_max, "dp_soc_min", "must be < dp_soc_max");
    return HEV_OK;
}
