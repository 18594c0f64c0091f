/* limits.c - resource limits and their environment overrides (see limits.h,
** docs/simulation.md "Resource limits"). */
#include "hevsim/limits.h"

#include <errno.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define MIB (1024LL * 1024LL)
/* Largest memory limit accepted: 1 PiB (no overflow of bytes in a long long). */
#define MEMORY_MB_CAP (1024LL * 1024LL * 1024LL)
/* Largest grid / cell limits accepted: what an int index and a size_t hold. */
#define INT_CAP 2147483647LL
#define CELLS_CAP (1LL << 50)

hev_limits hev_limits_default(void)
{
    hev_limits l;
    l.max_steps = 10000000LL;      /* ftp75 (1874 s) at 1 ms: 1.87e6 steps, x5 margin */
    l.max_dp_points = 5001;        /* the default grid is 201 points */
    l.max_dp_cells = 10000000LL;   /* ftp75 at 0.05 s x 201 points: 7.5e6 cells */
    l.max_memory_bytes = 4096 * MIB; /* 1e7 steps of series + demands: 3.0 GiB */
    return l;
}

hev_status hev_limits_validate(const hev_limits *l, hev_error *err)
{
    if (!l)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL, "no limits");
    if (!(l->max_steps >= 1 && l->max_steps <= HEV_LIMITS_STEPS_CAP))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "max_steps",
                             "must be in [1, %lld], got %lld", HEV_LIMITS_STEPS_CAP,
                             l->max_steps);
    if (!(l->max_dp_points >= 1 && l->max_dp_points <= INT_CAP))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "max_dp_points",
                             "must be in [1, %lld], got %lld", INT_CAP, l->max_dp_points);
    if (!(l->max_dp_cells >= 1 && l->max_dp_cells <= CELLS_CAP))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "max_dp_cells",
                             "must be in [1, %lld], got %lld", CELLS_CAP, l->max_dp_cells);
    if (!(l->max_memory_bytes >= 1 && l->max_memory_bytes <= MEMORY_MB_CAP * MIB))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "max_memory_bytes",
                             "must be in [1, %lld], got %lld", MEMORY_MB_CAP * MIB,
                             l->max_memory_bytes);
    return HEV_OK;
}

/*
** One variable: unset leaves *field; set, it must be a whole number in
** [1, cap] written with digits only (no sign, space, exponent or unit), so
** that "", "1e7", "-5" and "10MB" are errors rather than silently read as
** something else.
*/
static hev_status env_whole(const char *name, long long cap, long long *field, hev_error *err)
{
    const char *s = getenv(name);
    if (!s)
        return HEV_OK;
    bool digits = *s != '\0';
    for (const char *p = s; *p && digits; ++p)
        digits = *p >= '0' && *p <= '9';
    long long v = 0;
    if (digits) {
        errno = 0;
        char *end = NULL;
        v = strtoll(s, &end, 10);
        digits = errno == 0 && end && *end == '\0';
    }
    if (!digits || v < 1 || v > cap)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, name,
                             "'%.64s' is not a whole number in [1, %lld]", s, cap);
    *field = v;
    return HEV_OK;
}

hev_status hev_limits_from_env(hev_limits *out, hev_error *err)
{
    hev_limits l = hev_limits_default();
    *out = l;
    long long mb = l.max_memory_bytes / MIB;
    hev_status s;
    if ((s = env_whole(HEV_LIMITS_ENV_STEPS, HEV_LIMITS_STEPS_CAP, &l.max_steps, err)) ||
        (s = env_whole(HEV_LIMITS_ENV_DP_POINTS, INT_CAP, &l.max_dp_points, err)) ||
        (s = env_whole(HEV_LIMITS_ENV_DP_CELLS, CELLS_CAP, &l.max_dp_cells, err)) ||
        (s = env_whole(HEV_LIMITS_ENV_MEMORY_MB, MEMORY_MB_CAP, &mb, err)))
        return s;
    l.max_memory_bytes = mb * MIB;
    *out = l;
    return HEV_OK;
}
