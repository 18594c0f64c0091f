/*
** test_dp.c - the generic SOC-grid dynamic programming solver (dp.h) on
** problems whose optimum is known independently: a convex split problem with
** an analytic optimum, and brute-force enumeration on a tiny horizon.
*/
#include "hev_test.h"

#include <string.h>

#include "hevsim/dp.h"

/* ---- 1. convex split with a fixed total: analytic optimum ---------------
** Each step a demand D_k is met by engine e_k = D_k - b_k and battery b_k
** (integer levels -6..6). Cost alpha*e_k^2 (convex), state s' = s - b*0.01,
** terminal s_N = s_0 (penalty 1000 per unit SOC, i.e. 10 per 0.01, far above
** what one unit of imbalance could save, alpha*(2*5+1) = 0.11).
** Lagrange: minimise sum alpha*(D_k - b_k)^2 s.t. sum b_k = 0 gives
** e_k = mean(D) = 5 for every k, b_k = D_k - 5 (integers, so also the
** integer optimum), J* = N*alpha*25 = 12*0.01*25 = 3.0. Transitions land
** exactly on the 0.01 grid, so there is no interpolation error at all. */
static const int conv_D[12] = {3, 7, 1, 5, 9, 2, 6, 4, 8, 5, 3, 7};

static void conv_stage(void *ctx, int k, int u, double soc, int i_soc, hev_dp_stage *out)
{
    (void)ctx;
    (void)i_soc;
    int b = u - 6;
    double e = (double)(conv_D[k] - b);
    out->feasible = e >= 0.0; /* engine cannot absorb power */
    out->cost = 0.01 * e * e;
    out->soc_next = soc - 0.01 * (double)b;
}

static void test_convex_split_analytic(void **state)
{
    (void)state;
    hev_dp_def d = hev_dp_def_default();
    d.n_steps = 12;
    d.n_controls = 13;
    d.n_soc = 41; /* h = 0.01 on [0.3, 0.7] */
    d.soc_min = 0.3;
    d.soc_max = 0.7;
    d.soc_target = 0.5;
    hev_dp *dp;
    hev_error err;
    assert_int_equal(hev_dp_create(&d, &dp, &err), HEV_OK);
    assert_int_equal(hev_dp_backward(dp, conv_stage, NULL), HEV_OK);
    int u[12];
    double soc[13], J, phi;
    assert_int_equal(hev_dp_forward(dp, 0.5, conv_stage, NULL, u, soc, &J, &phi), HEV_OK);
    assert_close(J, 3.0, 1e-12);
    assert_close(phi, 0.0, 1e-9);
    assert_close(soc[12], 0.5, 1e-12);
    for (int k = 0; k < 12; ++k)
        assert_int_equal(u[k] - 6, conv_D[k] - 5);
    /* the cost-to-go at the start equals J* (float table: ~1e-7 relative) */
    assert_close(hev_dp_cost_to_go(dp, 0, 0.5), 3.0, 3.0 * 1e-6);
    /* memory: (N+1) x n_soc floats plus the object */
    assert_true(hev_dp_memory_bytes(dp) >= 13u * 41u * sizeof(float));
    hev_dp_free(dp);
}

/* ---- 2. brute force on a tiny horizon, off-grid transitions -------------
** 4 battery levels, SOC-dependent convex cost, lossy transition (charging
** stores less than discharging removes), soft terminal constraint. */
#define BF_N 6
#define BF_U 4
static const double bf_b[BF_U] = {-1.0, 0.0, 0.7, 1.6};
static const double bf_D[BF_N] = {1.2, 0.3, 2.1, 0.0, 1.7, 0.9};

static void bf_stage(void *ctx, int k, int u, double soc, int i_soc, hev_dp_stage *out)
{
    (void)ctx;
    (void)i_soc;
    double b = bf_b[u], e = bf_D[k] - b;
    out->feasible = e >= -0.5;
    out->cost = (e + 0.5) * (e + 0.5) * (1.0 + 12.0 * (soc - 0.5) + 300.0 * (soc - 0.51) * (soc - 0.51)) + 0.05 * e;
    out->soc_next = soc - 0.013 * b - 0.002 * b * b;
}

static double bf_terminal(double s, double s0)
{
    return 5.0 * fabs(s - s0);
}

/* Exhaustive minimum over all BF_U^BF_N sequences, with the same bounds. */
static double brute_force(double s0, double smin, double smax)
{
    double best = INFINITY;
    int seq[BF_N];
    long total = 1;
    for (int k = 0; k < BF_N; ++k)
        total *= BF_U;
    for (long code = 0; code < total; ++code) {
        long c = code;
        for (int k = 0; k < BF_N; ++k) {
            seq[k] = (int)(c % BF_U);
            c /= BF_U;
        }
        double s = s0, J = 0.0;
        int ok = 1;
        for (int k = 0; k < BF_N && ok; ++k) {
            hev_dp_stage st;
            bf_stage(NULL, k, seq[k], s, -1, &st);
            if (!st.feasible || st.soc_next < smin || st.soc_next > smax)
                ok = 0;
            J += st.cost;
            s = st.soc_next;
        }
        if (ok && J + bf_terminal(s, s0) < best)
            best = J + bf_terminal(s, s0);
    }
    return best;
}

static double dp_solve_bf(int n_soc, double s0, double smin, double smax)
{
    hev_dp_def d = hev_dp_def_default();
    d.n_steps = BF_N;
    d.n_controls = BF_U;
    d.n_soc = n_soc;
    d.soc_min = smin;
    d.soc_max = smax;
    d.soc_target = s0;
    d.terminal_penalty = 5.0;
    hev_dp *dp;
    hev_error err;
    assert_int_equal(hev_dp_create(&d, &dp, &err), HEV_OK);
    assert_int_equal(hev_dp_backward(dp, bf_stage, NULL), HEV_OK);
    double J, phi;
    assert_int_equal(hev_dp_forward(dp, s0, bf_stage, NULL, NULL, NULL, &J, &phi), HEV_OK);
    assert_finite(J);
    assert_finite(phi);
    hev_dp_free(dp);
    return J + phi;
}

static void test_brute_force_tiny_horizon(void **state)
{
    (void)state;
    const double s0 = 0.5037, smin = 0.45, smax = 0.56;
    double Jbf = brute_force(s0, smin, smax);
    assert_finite(Jbf);
    /* The forward pass returns a real sequence evaluated exactly, so it can
    ** never beat the exhaustive minimum (1e-12: summation order). Coarse
    ** grids may miss the optimum (the interpolated V is poor; the gap is not
    ** monotone in n). On a fine
    ** grid the interpolation error of V is below the gap between the best and
    ** second-best sequences, so DP finds the exact optimum. */
    const int grids[] = {3, 5, 11, 41, 161, 1101};
    for (int g = 0; g < 6; ++g) {
        double J = dp_solve_bf(grids[g], s0, smin, smax);
        double gap = J - Jbf;
        assert_true(gap >= -1e-12);
        if (grids[g] >= 161)
            assert_close(gap, 0.0, 1e-12);
    }
}

/* ---- 3. infeasible everywhere: +inf, never NaN --------------------------- */
static void never_stage(void *ctx, int k, int u, double soc, int i_soc, hev_dp_stage *out)
{
    (void)ctx;
    (void)k;
    (void)u;
    (void)i_soc;
    out->feasible = 0;
    out->cost = NAN; /* ignored because infeasible */
    out->soc_next = soc;
}

static void test_all_infeasible(void **state)
{
    (void)state;
    hev_dp_def d = hev_dp_def_default();
    d.n_steps = 5;
    d.n_controls = 3;
    hev_dp *dp;
    hev_error err;
    assert_int_equal(hev_dp_create(&d, &dp, &err), HEV_OK);
    assert_int_equal(hev_dp_backward(dp, never_stage, NULL), HEV_ERR_INFEASIBLE);
    for (int k = 0; k < 5; ++k)
        for (int i = 0; i < d.n_soc; ++i) {
            double v = hev_dp_cost_to_go(dp, k, hev_dp_grid_soc(dp, i));
            assert_true(!isnan(v));
            assert_true(isinf(v) && v > 0);
        }
    double val = 0.0;
    assert_int_equal(hev_dp_decide(dp, 0, 0.6, never_stage, NULL, NULL, &val), -1);
    assert_true(isinf(val));
    int u[5];
    double J, phi;
    assert_int_equal(hev_dp_forward(dp, 0.6, never_stage, NULL, u, NULL, &J, &phi),
                     HEV_ERR_INFEASIBLE);
    assert_int_equal(u[0], -1);
    assert_true(isinf(J));
    hev_dp_free(dp);
}

/* ---- 4. hard terminal window and state bounds ----------------------------
** Controls: discharge (-0.02 SOC, cost 0), hold (0, cost 1), charge (+0.015,
** off-grid, cost 3); 10 steps from 0.6, hard window |s_N - 0.6| <= 0.01.
** With nd discharges, nc charges and 10-nd-nc holds: J = 10 + 2 nc - nd and
** the window needs |0.015 nc - 0.02 nd| <= 0.01, i.e. nd <= 0.75 nc + 0.5,
** so J >= 9.5 + 1.25 nc: nc = 0 (then nd = 0) gives J* = 10, all holds;
** any nc >= 1 gives J >= 10.75. Checks the hard window is respected and no
** NaN appears where +inf meets interpolation. */
static void win_stage(void *ctx, int k, int u, double soc, int i_soc, hev_dp_stage *out)
{
    (void)ctx;
    (void)k;
    (void)i_soc;
    static const double ds[3] = {-0.02, 0.0, 0.015};
    static const double c[3] = {0.0, 1.0, 3.0};
    out->feasible = 1;
    out->cost = c[u];
    out->soc_next = soc + ds[u];
}

static void test_hard_window(void **state)
{
    (void)state;
    hev_dp_def d = hev_dp_def_default();
    d.n_steps = 10;
    d.n_controls = 3;
    d.n_soc = 81;
    d.soc_min = 0.5;
    d.soc_max = 0.7;
    d.soc_target = 0.6;
    d.soc_tol = 0.01;
    d.terminal_penalty = INFINITY;
    hev_dp *dp;
    hev_error err;
    assert_int_equal(hev_dp_create(&d, &dp, &err), HEV_OK);
    assert_int_equal(hev_dp_backward(dp, win_stage, NULL), HEV_OK);
    for (int k = 0; k <= 10; ++k)
        for (int i = 0; i < d.n_soc; ++i)
            assert_true(!isnan(hev_dp_cost_to_go(dp, k, hev_dp_grid_soc(dp, i))));
    double soc[11], J, phi;
    assert_int_equal(hev_dp_forward(dp, 0.6, win_stage, NULL, NULL, soc, &J, &phi), HEV_OK);
    assert_true(fabs(soc[10] - 0.6) <= 0.01 + 1e-12);
    assert_close(phi, 0.0, 0.0);
    assert_close(J, 10.0, 1e-12);
    hev_dp_free(dp);
}

/* ---- 5. soft state window: unavoidable violation, least cost ---------------
** Two steps from the floor s0 = 0.5 of the window [0.5, 0.7], both controls
** discharge: u0 (-0.02, cost 0) and u1 (-0.01, cost 5). Ending a step at s
** below 0.5 costs W*(0.5 - s); terminal target 0.5 with a negligible 1e-3
** penalty. By hand (cost + window penalties after step 1 and step 2):
**   W = 100:  (u0,u0) 0+2+4 = 6;  (u1,u0) 5+1+3 = 9;  (u0,u1) 5+2+3 = 10;
**             (u1,u1) 10+1+2 = 13  -> (u0,u0), 6 (+ 4e-5 terminal)
**   W = 1000: (u0,u0) 20+40 = 60; (u1,u0) 5+10+30 = 45; (u0,u1) 5+20+30 = 55;
**             (u1,u1) 10+10+20 = 40 -> (u1,u1), 40 (+ 2e-5 terminal)
** The problem is never "infeasible", and a strong W minimises the violation. */
static void floor_stage(void *ctx, int k, int u, double soc, int i_soc, hev_dp_stage *out)
{
    (void)ctx;
    (void)k;
    (void)i_soc;
    out->feasible = 1;
    out->cost = u == 0 ? 0.0 : 5.0;
    out->soc_next = soc + (u == 0 ? -0.02 : -0.01);
}

static void test_soft_window(void **state)
{
    (void)state;
    const double W[2] = {100.0, 1000.0}, expect[2] = {6.0 + 4e-5, 40.0 + 2e-5};
    const int u_expect[2] = {0, 1};
    for (int c = 0; c < 2; ++c) {
        hev_dp_def d = hev_dp_def_default();
        d.n_steps = 2;
        d.n_controls = 2;
        d.n_soc = 21;
        d.soc_min = 0.5;
        d.soc_max = 0.7;
        d.soc_target = 0.5;
        d.terminal_penalty = 1e-3;
        d.window_penalty = W[c];
        hev_dp *dp;
        hev_error err;
        assert_int_equal(hev_dp_create(&d, &dp, &err), HEV_OK);
        assert_int_equal(hev_dp_backward(dp, floor_stage, NULL), HEV_OK);
        int u[2];
        double J, pen;
        assert_int_equal(hev_dp_forward(dp, 0.5, floor_stage, NULL, u, NULL, &J, &pen), HEV_OK);
        assert_close(J + pen, expect[c], 1e-9);
        assert_int_equal(u[0], u_expect[c]);
        assert_int_equal(u[1], u_expect[c]);
        hev_dp_free(dp);
    }
    /* the same problem with the default hard window is infeasible from 0.5
    ** (grid points from 0.54 up can afford two discharges) */
    hev_dp_def d = hev_dp_def_default();
    d.n_steps = 2;
    d.n_controls = 2;
    d.soc_min = 0.5;
    d.soc_max = 0.7;
    d.soc_target = 0.5;
    hev_dp *dp;
    hev_error err;
    assert_int_equal(hev_dp_create(&d, &dp, &err), HEV_OK);
    assert_int_equal(hev_dp_backward(dp, floor_stage, NULL), HEV_OK);
    assert_true(isinf(hev_dp_cost_to_go(dp, 0, 0.5)));
    assert_true(isfinite(hev_dp_cost_to_go(dp, 0, 0.54)));
    double J, pen;
    assert_int_equal(hev_dp_forward(dp, 0.5, floor_stage, NULL, NULL, NULL, &J, &pen),
                     HEV_ERR_INFEASIBLE);
    assert_true(isinf(J) && isinf(pen));
    hev_dp_free(dp);
}

static void test_validate(void **state)
{
    (void)state;
    hev_error err;
    hev_dp_def d = hev_dp_def_default();
    d.n_steps = 10;
    assert_int_equal(hev_dp_def_validate(&d, &err), HEV_OK);
    d.n_soc = 1;
    assert_int_equal(hev_dp_def_validate(&d, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "dp.n_soc");
    d = hev_dp_def_default();
    d.n_steps = 10;
    d.soc_target = 0.9;
    assert_int_equal(hev_dp_def_validate(&d, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "dp.soc_target");
    d.soc_target = 0.6;
    d.terminal_penalty = NAN;
    assert_int_equal(hev_dp_def_validate(&d, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "dp.terminal_penalty");
    d.terminal_penalty = 1.0;
    d.window_penalty = 0.0;
    assert_int_equal(hev_dp_def_validate(&d, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "dp.window_penalty");
    d.window_penalty = INFINITY;
    d.n_controls = 70000;
    assert_int_equal(hev_dp_def_validate(&d, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "dp.n_controls");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_convex_split_analytic),
        cmocka_unit_test(test_brute_force_tiny_horizon),
        cmocka_unit_test(test_all_infeasible),
        cmocka_unit_test(test_hard_window),
        cmocka_unit_test(test_soft_window),
        cmocka_unit_test(test_validate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
