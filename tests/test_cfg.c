/* test_cfg.c - YAML reading: values, tables, and located error messages. */
#include "hev_test.h"

#include <string.h>

#include "io/cfg.h"
#include "hevsim/units.h"

static void reads_values_and_tables(void **state)
{
    (void)state;
    const char *text =
        "kind: thing\n"
        "mass_kg: 12.5\n"
        "count: 3\n"
        "curve:\n"
        "  speed_rpm: [0, 1000, 2000]\n"
        "  torque_nm: [100, 150, 120]\n"
        "  out_of_range: extrapolate\n"
        "map:\n"
        "  power_kw: [0, 5]\n"
        "  speed_rpm: [1600, 1800, 2000]\n"
        "  fuel_ml_s: [[0.1, 0.2, 0.3], [~, 0.5, 0.6]]\n";
    hev_cfg c;
    hev_error err;
    hev_error_clear(&err);
    assert_int_equal(hev_cfg_open_string(&c, "mem.yaml", text, &err), HEV_OK);
    hev_node *root = hev_cfg_root(&c);
    assert_non_null(root);
    double m = 0;
    int n = 0;
    assert_int_equal(hev_cfg_num(&c, root, "mass_kg", 1.0, 0, 1e9, true, &m), HEV_OK);
    assert_true(m == 12.5);
    assert_int_equal(hev_cfg_int(&c, root, "count", 0, 10, true, &n), HEV_OK);
    assert_int_equal(n, 3);
    hev_table1d t;
    assert_int_equal(hev_cfg_table1d(&c, root, "curve", "speed_rpm", HEV_RPM_TO_RADS,
                                     "torque_nm", 1.0, true, &t), HEV_OK);
    assert_int_equal(t.n, 3);
    assert_close(t.x[1], 1000 * HEV_RPM_TO_RADS, 1e-12);
    assert_int_equal(t.rule, HEV_OOR_EXTRAPOLATE);
    hev_table2d *t2 = malloc(sizeof *t2);
    assert_int_equal(hev_cfg_table2d(&c, root, "map", "power_kw", 1000.0, "speed_rpm",
                                     HEV_RPM_TO_RADS, "fuel_ml_s", 1.0, true, t2), HEV_OK);
    assert_int_equal(t2->n_infeasible, 1);
    assert_true(t2->infeasible[1][0]);
    assert_close(t2->z[1][2], 0.6, 1e-15);
    free(t2);
    hev_cfg_close(&c);
}

/* Opens text, runs one getter through fn, and returns the formatted error. */
static void expect_error(const char *text, const char *want)
{
    hev_cfg c;
    hev_error err;
    hev_error_clear(&err);
    hev_status s = hev_cfg_open_string(&c, "bad.yaml", text, &err);
    if (s == HEV_OK) {
        hev_node *root = hev_cfg_root(&c);
        if (root) {
            double v = 0;
            hev_table1d t;
            const char *keys[] = {"kind", "mass_kg", "curve", NULL};
            if ((s = hev_cfg_check_keys(&c, root, keys)) == HEV_OK &&
                (s = hev_cfg_num(&c, root, "mass_kg", 1.0, 0.0, 1e6, true, &v)) == HEV_OK)
                s = hev_cfg_table1d(&c, root, "curve", "speed_rpm", 1.0, "torque_nm", 1.0,
                                    true, &t);
        }
        hev_cfg_close(&c);
    }
    assert_int_not_equal(err.status, HEV_OK);
    char buf[1600];
    hev_error_format(&err, buf, sizeof buf);
    if (!strstr(buf, want))
        fail_msg("error '%s' does not contain '%s'", buf, want);
}

static void errors_name_file_line_column_key(void **state)
{
    (void)state;
    expect_error("kind: x\nmass_kg: heavy\n", "bad.yaml:2:10: mass_kg: 'heavy' is not a number");
    expect_error("kind: x\nmass_kg: -3\n", "bad.yaml:2:10: mass_kg: -3 is outside");
    expect_error("kind: x\nmas_kg: 3\n", "bad.yaml:2:9: mas_kg: unknown key 'mas_kg'");
    expect_error("kind: x\n", "bad.yaml:1:1: mass_kg: required key is missing");
    expect_error("kind: x\nmass_kg: 1\ncurve:\n  speed_rpm: [0, 2, 1]\n  torque_nm: [1, 2, 3]\n",
                 "bad.yaml:4:21: curve.speed_rpm[2]: breakpoints must be strictly increasing");
    expect_error("kind: x\nmass_kg: 1\ncurve:\n  speed_rpm: [0, 1, 2]\n  torque_nm: [1, 2]\n",
                 "curve.torque_nm: 2 values for 3 breakpoints");
    expect_error("kind: x\nmass_kg: \"abc\n", "bad.yaml:2:");
    expect_error("kind: x\nmass_kg: nan\n", "not a finite number");
}

static void missing_file_is_io_error(void **state)
{
    (void)state;
    hev_cfg c;
    hev_error err;
    hev_error_clear(&err);
    assert_int_equal(hev_cfg_open(&c, "/nonexistent/x.yaml", &err), HEV_ERR_IO);
    assert_non_null(strstr(err.message, "cannot open"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reads_values_and_tables),
        cmocka_unit_test(errors_name_file_line_column_key),
        cmocka_unit_test(missing_file_is_io_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
