/*
** limits.h - resource limits: how much work and memory one simulation may
** ask for. Every allocation that grows with the input (the run's steps, the
** dp strategy's grid) is checked against them BEFORE it is made; a request
** beyond a limit fails with HEV_ERR_RESOURCE and a message that names the
** limit, the figure asked for and the environment variable that raises it:
**
**   "... needs 13690000 steps, which exceeds the limit of 10000000 steps
**    (HEVSIM_MAX_STEPS raises it)"
**
** Defaults (hev_limits_default, docs/simulation.md "Resource limits") let
** every shipped cycle (the longest spans 1874 s) run at dt = 1 ms with the
** default strategies, and the dp strategy at its default grid down to
** dt = 0.05 s, with margin; they stay far below what a desktop holds.
**
** Environment overrides (hev_limits_from_env), each a whole number >= 1:
**   HEVSIM_MAX_STEPS      steps of one run          (default 10000000, at most 100000000)
**   HEVSIM_MAX_DP_POINTS  dp SOC grid points        (default 5001)
**   HEVSIM_MAX_DP_CELLS   dp cells, points x steps  (default 10000000)
**   HEVSIM_MAX_MEMORY_MB  a run's arrays + dp tables, MiB (default 4096)
** A value that is not such a number is an error naming the variable.
*/
#ifndef HEVSIM_LIMITS_H
#define HEVSIM_LIMITS_H

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HEV_LIMITS_ENV_STEPS "HEVSIM_MAX_STEPS"
#define HEV_LIMITS_ENV_DP_POINTS "HEVSIM_MAX_DP_POINTS"
#define HEV_LIMITS_ENV_DP_CELLS "HEVSIM_MAX_DP_CELLS"
#define HEV_LIMITS_ENV_MEMORY_MB "HEVSIM_MAX_MEMORY_MB"

/* The largest max_steps: the resampler's own bound (hev_cycle_resample). */
#define HEV_LIMITS_STEPS_CAP 100000000LL

typedef struct hev_limits {
    long long max_steps;        /* steps of one simulation run (resampled cycle), 1..1e8 */
    long long max_dp_points;    /* SOC grid points of the dp strategy, >= 1 */
    long long max_dp_cells;     /* dp cost-to-go cells, (steps + 1) x SOC points, >= 1 */
    long long max_memory_bytes; /* a run's arrays (series, trace, demands) plus its dp
                                   tables, bytes, >= 1 */
} hev_limits;

/* The defaults above. */
hev_limits hev_limits_default(void);

/*
** The defaults with each variable that is set overriding its field. An
** invalid value (empty, not a whole number, < 1, too large) fails with
** HEV_ERR_VALUE, key = the variable's name; *out then holds the defaults.
*/
hev_status hev_limits_from_env(hev_limits *out, hev_error *err);

/* Checks the fields' ranges; names the wrong one in err. */
hev_status hev_limits_validate(const hev_limits *l, hev_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_LIMITS_H */
