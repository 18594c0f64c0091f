/* test_table.c - look-up tables: exact at grid points, linear between,
** out-of-range rules, infeasible cells, breakpoint validation. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/table.h"

static void t1d_exact_and_linear(void **state)
{
    (void)state;
    const double x[] = {0.0, 1.0, 3.0, 7.0};
    const double y[] = {2.0, -1.0, 5.0, 5.5};
    hev_table1d t;
    assert_int_equal(hev_table1d_init(&t, 4, x, y, HEV_OOR_CLAMP, "t", NULL), HEV_OK);
    for (int i = 0; i < 4; ++i)
        assert_true(hev_table1d_eval(&t, x[i]) == y[i]); /* exact at grid points */
    /* Linear between: midpoint and a 1/4 point of [1, 3]. */
    assert_close(hev_table1d_eval(&t, 2.0), 2.0, 1e-15);
    assert_close(hev_table1d_eval(&t, 1.5), -1.0 + 0.25 * 6.0, 1e-15);
}

static void t1d_out_of_range_rules(void **state)
{
    (void)state;
    const double x[] = {0.0, 1.0, 2.0};
    const double y[] = {0.0, 10.0, 30.0};
    hev_table1d t;
    assert_int_equal(hev_table1d_init(&t, 3, x, y, HEV_OOR_CLAMP, "t", NULL), HEV_OK);
    double v;
    assert_int_equal(hev_table1d_lookup(&t, 5.0, &v), HEV_LOOKUP_OUT_OF_RANGE);
    assert_true(v == 30.0);
    assert_true(hev_table1d_eval(&t, -1.0) == 0.0);
    t.rule = HEV_OOR_EXTRAPOLATE;
    assert_close(hev_table1d_eval(&t, 3.0), 50.0, 1e-12); /* last slope 20/unit */
    assert_close(hev_table1d_eval(&t, -1.0), -10.0, 1e-12);
}

static void t1d_inverse(void **state)
{
    (void)state;
    const double x[] = {0.0, 0.5, 1.0};
    const double y[] = {3.0, 3.3, 4.2};
    hev_table1d t;
    assert_int_equal(hev_table1d_init(&t, 3, x, y, HEV_OOR_CLAMP, "t", NULL), HEV_OK);
    double q;
    assert_int_equal(hev_table1d_inverse(&t, 3.75, &q), HEV_OK);
    assert_close(q, 0.75, 1e-12);
    assert_close(hev_table1d_eval(&t, q), 3.75, 1e-12);
}

static void t1d_rejects_bad_breakpoints(void **state)
{
    (void)state;
    const double x[] = {0.0, 1.0, 1.0};
    const double y[] = {0.0, 1.0, 2.0};
    hev_table1d t;
    hev_error err;
    hev_error_clear(&err);
    assert_int_equal(hev_table1d_init(&t, 3, x, y, HEV_OOR_CLAMP, "speed", &err), HEV_ERR_TABLE);
    assert_non_null(strstr(err.message, "strictly increasing"));
    assert_string_equal(err.key, "speed");
    const double xn[] = {0.0, NAN};
    hev_error_clear(&err);
    assert_int_equal(hev_table1d_init(&t, 2, xn, y, HEV_OOR_CLAMP, "s", &err), HEV_ERR_TABLE);
    assert_non_null(strstr(err.message, "finite"));
}

static void t2d_bilinear(void **state)
{
    (void)state;
    /* z = 1 + 2x + 3y + 4xy is reproduced exactly by bilinear interpolation. */
    const double x[] = {0.0, 1.0, 2.5};
    const double y[] = {-1.0, 0.0, 2.0, 4.0};
    double z[12];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j)
            z[i * 4 + j] = 1 + 2 * x[i] + 3 * y[j] + 4 * x[i] * y[j];
    hev_table2d *t = malloc(sizeof *t);
    assert_int_equal(hev_table2d_init(t, 3, x, 4, y, z, NULL, HEV_OOR_CLAMP,
                                      HEV_OOR_CLAMP, "m", NULL), HEV_OK);
    for (double qx = 0.0; qx <= 2.5; qx += 0.37)
        for (double qy = -1.0; qy <= 4.0; qy += 0.41) {
            double v;
            assert_int_equal(hev_table2d_lookup(t, qx, qy, &v), HEV_LOOKUP_OK);
            assert_close(v, 1 + 2 * qx + 3 * qy + 4 * qx * qy, 1e-12);
        }
    double v;
    assert_int_equal(hev_table2d_lookup(t, 10.0, 0.0, &v), HEV_LOOKUP_OUT_OF_RANGE);
    assert_close(v, 1 + 2 * 2.5, 1e-12); /* clamped to x = 2.5 */
    t->x_rule = HEV_OOR_EXTRAPOLATE;
    (void)hev_table2d_lookup(t, 3.5, 2.0, &v);
    assert_close(v, 1 + 2 * 3.5 + 3 * 2 + 4 * 3.5 * 2, 1e-12); /* bilinear continues */
    free(t);
}

static void t2d_infeasible_cells(void **state)
{
    (void)state;
    const double x[] = {0.0, 1.0, 2.0};
    const double y[] = {0.0, 1.0};
    const double z[] = {1, 2, 3, 4, 5, 6};
    const unsigned char bad[] = {0, 0, 0, 0, 1, 0}; /* (x=2, y=0) unreachable */
    hev_table2d *t = malloc(sizeof *t);
    assert_int_equal(hev_table2d_init(t, 3, x, 2, y, z, bad, HEV_OOR_CLAMP,
                                      HEV_OOR_CLAMP, "m", NULL), HEV_OK);
    double v;
    assert_int_equal(hev_table2d_lookup(t, 0.5, 0.5, &v), HEV_LOOKUP_OK);
    assert_close(v, 0.25 * (1 + 2 + 3 + 4), 1e-12);
    /* Stencil touching the bad cell with non-zero weight is infeasible. */
    assert_true(hev_table2d_lookup(t, 1.5, 0.5, &v) & HEV_LOOKUP_INFEASIBLE);
    assert_true(v == 0.0);
    /* On the edge x=2, y=1 the bad cell has zero weight: feasible. */
    assert_int_equal(hev_table2d_lookup(t, 2.0, 1.0, &v), HEV_LOOKUP_OK);
    assert_true(v == 6.0);
    assert_close(hev_table2d_eval(t, 1.5, 0.0, -7.0), -7.0, 0.0);
    double lo, hi;
    hev_table2d_range(t, &lo, &hi);
    assert_true(lo == 1.0 && hi == 6.0);
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(t1d_exact_and_linear),
        cmocka_unit_test(t1d_out_of_range_rules),
        cmocka_unit_test(t1d_inverse),
        cmocka_unit_test(t1d_rejects_bad_breakpoints),
        cmocka_unit_test(t2d_bilinear),
        cmocka_unit_test(t2d_infeasible_cells),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
