/* dp.c - SOC-grid dynamic programming (see include/hevsim/dp.h). */
#include "hevsim/dp.h"

#include <math.h>
#include <stdlib.h>

#include "hevsim/numerics.h"

struct hev_dp {
    hev_dp_def def;
    double h;     /* grid spacing, fraction */
    double inv_h; /* 1/h */
    float *value; /* (N+1) x n_soc, row k = V_k */
};

hev_dp_def hev_dp_def_default(void)
{
    hev_dp_def d;
    d.n_steps = 0;
    d.n_controls = 1;
    d.n_soc = 101;
    d.soc_min = 0.4;
    d.soc_max = 0.8;
    d.soc_target = 0.6;
    d.soc_tol = 0.0;
    d.terminal_penalty = 1000.0;
    d.window_penalty = INFINITY;
    return d;
}

hev_status hev_dp_def_validate(const hev_dp_def *d, hev_error *err)
{
    hev_error_clear(err);
    if (d->n_steps < 1)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dp.n_steps",
                             "must be >= 1 (got %d)", d->n_steps);
    if (d->n_controls < 1 || d->n_controls > 65535)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dp.n_controls",
                             "must be in 1..65535 (got %d)", d->n_controls);
    if (d->n_soc < 2)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dp.n_soc",
                             "must be >= 2 (got %d)", d->n_soc);
    if (!isfinite(d->soc_min) || !isfinite(d->soc_max) || !(d->soc_max > d->soc_min))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dp.soc_max",
                             "must be finite and above soc_min (%g..%g)", d->soc_min,
                             d->soc_max);
    if (!isfinite(d->soc_target) || d->soc_target < d->soc_min || d->soc_target > d->soc_max)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dp.soc_target",
                             "must lie in [soc_min, soc_max] (got %g)", d->soc_target);
    if (!isfinite(d->soc_tol) || d->soc_tol < 0.0)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dp.soc_tol",
                             "must be finite and >= 0 (got %g)", d->soc_tol);
    if (!(d->window_penalty > 0.0)) /* also rejects NaN; +inf allowed */
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dp.window_penalty",
                             "must be > 0 or infinite (got %g)", d->window_penalty);
    if (!(d->terminal_penalty > 0.0)) /* also rejects NaN; +inf allowed */
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "dp.terminal_penalty",
                             "must be > 0 or infinite (got %g)", d->terminal_penalty);
    return HEV_OK;
}

hev_status hev_dp_create(const hev_dp_def *def, hev_dp **out, hev_error *err)
{
    *out = NULL;
    hev_status s = hev_dp_def_validate(def, err);
    if (s != HEV_OK)
        return s;
    size_t cells = (size_t)(def->n_steps + 1) * (size_t)def->n_soc;
    hev_dp *dp = malloc(sizeof *dp);
    float *v = malloc(cells * sizeof *v);
    if (!dp || !v) {
        free(dp);
        free(v);
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, "dp",
                             "cannot allocate %zu cost-to-go cells", cells);
    }
    dp->def = *def;
    dp->h = (def->soc_max - def->soc_min) / (double)(def->n_soc - 1);
    dp->inv_h = 1.0 / dp->h;
    dp->value = v;
    for (size_t i = 0; i < cells; ++i)
        v[i] = INFINITY;
    *out = dp;
    return HEV_OK;
}

void hev_dp_free(hev_dp *dp)
{
    if (!dp)
        return;
    free(dp->value);
    free(dp);
}

size_t hev_dp_memory_bytes(const hev_dp *dp)
{
    return sizeof *dp +
           (size_t)(dp->def.n_steps + 1) * (size_t)dp->def.n_soc * sizeof(float);
}

const hev_dp_def *hev_dp_get_def(const hev_dp *dp)
{
    return &dp->def;
}

double hev_dp_grid_soc(const hev_dp *dp, int i)
{
    /* endpoint exact, no accumulation: s_i = min + i*h */
    if (i >= dp->def.n_soc - 1)
        return dp->def.soc_max;
    return dp->def.soc_min + (double)i * dp->h;
}

/* Cost of ending a step at soc: 0 inside [soc_min, soc_max], else
** window_penalty per unit SOC outside (+inf when the window is hard). */
static double window_cost(const hev_dp *dp, double soc)
{
    const hev_dp_def *d = &dp->def;
    if (isnan(soc))
        return INFINITY;
    double out = soc < d->soc_min ? d->soc_min - soc : (soc > d->soc_max ? soc - d->soc_max : 0.0);
    if (out <= 0.0)
        return 0.0;
    return d->window_penalty * out; /* +inf * positive = +inf, never NaN */
}

double hev_dp_terminal_cost(const hev_dp *dp, double soc)
{
    const hev_dp_def *d = &dp->def;
    double w = window_cost(dp, soc);
    if (isinf(w))
        return INFINITY;
    double excess = fabs(soc - d->soc_target) - d->soc_tol;
    if (excess <= 0.0)
        return w;
    return w + d->terminal_penalty * excess;
}

/* Linear interpolation of row V_k at soc; +inf outside the grid or when both
** bracketing points are infeasible; one infeasible end: the other's value. */
static double interp_row(const hev_dp *dp, const float *row, double soc)
{
    const int n = dp->def.n_soc;
    double x = (soc - dp->def.soc_min) * dp->inv_h; /* outside: priced by window_cost */
    if (!(x > 0.0))
        return (double)row[0];
    if (x >= (double)(n - 1))
        return (double)row[n - 1];
    int j = (int)x;
    double w = x - (double)j; /* weight of j+1, in [0, 1) */
    double a = (double)row[j], b = (double)row[j + 1];
    /* Boundary of the feasible set inside [s_j, s_j+1]: take the feasible
    ** end's value (a conservative +inf would let the infeasible region creep
    ** one cell per step whenever steps move the SOC less than a grid cell).
    ** The forward pass still checks the real transitions. */
    if (a == INFINITY)
        return b;
    if (b == INFINITY)
        return a;
    return a + w * (b - a);
}

/* Value of the next state after step k: exact phi at the last step. */
static double next_value(const hev_dp *dp, int k, double soc_next)
{
    if (k == dp->def.n_steps - 1)
        return hev_dp_terminal_cost(dp, soc_next);
    double w = window_cost(dp, soc_next);
    if (isinf(w))
        return INFINITY;
    return w + interp_row(dp, dp->value + (size_t)(k + 1) * (size_t)dp->def.n_soc, soc_next);
}

/* min over u of c + V_{k+1}(s'); returns argmin or -1. */
static int minimise(const hev_dp *dp, int k, double soc, int i_soc, hev_dp_stage_fn stage,
                    void *ctx, hev_dp_stage *best_st, double *best_val)
{
    int best = -1;
    double bv = INFINITY;
    hev_dp_stage st, keep = {0, 0.0, soc};
    for (int u = 0; u < dp->def.n_controls; ++u) {
        st.feasible = 0;
        st.cost = 0.0;
        st.soc_next = soc;
        stage(ctx, k, u, soc, i_soc, &st);
        if (!st.feasible || !isfinite(st.cost) || !isfinite(st.soc_next))
            continue;
        double v = st.cost + next_value(dp, k, st.soc_next);
        if (v < bv) { /* strict: ties keep the lowest index; inf never wins */
            bv = v;
            best = u;
            keep = st;
        }
    }
    if (best_st)
        *best_st = keep;
    if (best_val)
        *best_val = bv;
    return best;
}

hev_status hev_dp_backward(hev_dp *dp, hev_dp_stage_fn stage, void *ctx)
{
    const hev_dp_def *d = &dp->def;
    const int n = d->n_soc;
    float *last = dp->value + (size_t)d->n_steps * (size_t)n;
    for (int i = 0; i < n; ++i)
        last[i] = (float)hev_dp_terminal_cost(dp, hev_dp_grid_soc(dp, i));
    for (int k = d->n_steps - 1; k >= 0; --k) {
        float *row = dp->value + (size_t)k * (size_t)n;
        for (int i = 0; i < n; ++i) {
            double v;
            (void)minimise(dp, k, hev_dp_grid_soc(dp, i), i, stage, ctx, NULL, &v);
            row[i] = (float)v; /* +inf stays +inf */
        }
    }
    for (int i = 0; i < n; ++i)
        if (isfinite(dp->value[i]))
            return HEV_OK;
    return HEV_ERR_INFEASIBLE;
}

double hev_dp_cost_to_go(const hev_dp *dp, int k, double soc)
{
    if (k < 0 || k > dp->def.n_steps)
        return INFINITY;
    if (k == dp->def.n_steps)
        return hev_dp_terminal_cost(dp, soc);
    double w = window_cost(dp, soc);
    if (isinf(w))
        return INFINITY;
    return w + interp_row(dp, dp->value + (size_t)k * (size_t)dp->def.n_soc, soc);
}

int hev_dp_decide(const hev_dp *dp, int k, double soc, hev_dp_stage_fn stage, void *ctx,
                  hev_dp_stage *chosen, double *value)
{
    if (k < 0 || k >= dp->def.n_steps) {
        if (value)
            *value = INFINITY;
        return -1;
    }
    return minimise(dp, k, soc, -1, stage, ctx, chosen, value);
}

hev_status hev_dp_forward(const hev_dp *dp, double soc0, hev_dp_stage_fn stage, void *ctx,
                          int *u_seq, double *soc_seq, double *stage_cost, double *terminal)
{
    double s = soc0, total = 0.0, pen = 0.0;
    hev_status status = HEV_OK;
    if (soc_seq)
        soc_seq[0] = s;
    for (int k = 0; k < dp->def.n_steps; ++k) {
        hev_dp_stage st;
        int u = hev_dp_decide(dp, k, s, stage, ctx, &st, NULL);
        if (u < 0) {
            status = HEV_ERR_INFEASIBLE;
            for (int j = k; j < dp->def.n_steps; ++j) {
                if (u_seq)
                    u_seq[j] = -1;
                if (soc_seq)
                    soc_seq[j + 1] = s;
            }
            break;
        }
        total += st.cost;
        s = st.soc_next;
        if (k < dp->def.n_steps - 1)
            pen += window_cost(dp, s); /* the last step's is in the terminal cost */
        if (u_seq)
            u_seq[k] = u;
        if (soc_seq)
            soc_seq[k + 1] = s;
    }
    if (stage_cost)
        *stage_cost = status == HEV_OK ? total : INFINITY;
    if (terminal)
        *terminal = status == HEV_OK ? pen + hev_dp_terminal_cost(dp, s) : INFINITY;
    return status;
}
