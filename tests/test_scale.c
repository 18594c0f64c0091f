/* test_scale.c - component overrides and scaling (hevsim/scale.h,
** docs/sweep.md "Scaling rules"): an override reaches the component file a
** vehicle names (and only that component), a scaled engine or machine has
** the peak power asked for and the same efficiency at the same speed and
** fraction of torque, a re-arranged pack has its cells, and the vehicle's
** mass follows by the stated specific powers and cell mass. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/battery.h"
#include "hevsim/scale.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

static hev_vehicle *load_with(const char *name, const hev_override *ov, int n)
{
    hev_vehicle *v = NULL;
    hev_error err;
    if (hev_vehicle_load_with(name, ov, n, &v, &err) != HEV_OK)
        fail_msg("%s: %s (%s)", name, err.message, err.file);
    return v;
}

/* seed-series names one motor file for both machines: an override of
** motor.* changes the traction motor only. */
static void override_reaches_the_named_file(void **state)
{
    (void)state;
    hev_vehicle *base = load_with("seed-series", NULL, 0);
    const hev_override ov[] = {{"motor.max_torque.max_power_kw", "40"},
                               {"engine.max_speed_rpm", "4100"}};
    hev_vehicle *v = load_with("seed-series", ov, 2);
    assert_rel(hev_motor_def_peak_power(&v->motor), 40e3, 2e-3);
    assert_true(hev_motor_def_peak_power(&v->generator) ==
                hev_motor_def_peak_power(&base->generator));
    assert_rel(v->engine.w_max, 4100 * HEV_RPM_TO_RADS, 1e-12);
    assert_true(v->body.mass == base->body.mass); /* a file edit is not a scaling */
    hev_vehicle_free(v);
    hev_vehicle_free(base);
}

static void engine_scaling_keeps_efficiency_at_the_same_load_fraction(void **state)
{
    (void)state;
    const char *names[] = {"power-split", "seed-series"}; /* Willans, table map */
    for (int n = 0; n < 2; ++n) {
        hev_vehicle *base = load_with(names[n], NULL, 0);
        const double p0 = hev_engine_def_peak_power(&base->engine);
        hev_override ov = {"scale.engine_power_kw", "55"};
        hev_vehicle *v = load_with(names[n], &ov, 1);
        const double k = 55e3 / p0;
        assert_rel(hev_engine_def_peak_power(&v->engine), 55e3, 1e-12);
        /* FASTSim's mass rule: fc_max_kw / fc_kw_per_kg */
        assert_rel(v->body.mass, base->body.mass + (55.0 - p0 / 1e3) / 2.13, 1e-12);
        for (double w = 120.0; w < base->engine.w_max; w += 60.0) {
            double tmax = hev_engine_max_torque(&base->engine, w);
            assert_rel(hev_engine_max_torque(&v->engine, w), k * tmax, 1e-12);
            for (double f = 0.2; f < 1.0; f += 0.2) {
                double e0 = hev_engine_brake_efficiency(&base->engine, f * tmax, w);
                double e1 = hev_engine_brake_efficiency(&v->engine, k * f * tmax, w);
                assert_close(e1, e0, 1e-9);
            }
        }
        if (base->op_line_given) /* the file's line moves with the power */
            assert_rel(v->op_line.x[v->op_line.n - 1], k * base->op_line.x[base->op_line.n - 1],
                       1e-12);
        hev_vehicle_free(v);
        hev_vehicle_free(base);
    }
}

static void machine_scaling_keeps_efficiency_at_the_same_torque_fraction(void **state)
{
    (void)state;
    hev_vehicle *base = load_with("power-split", NULL, 0);
    const hev_override ov[] = {{"scale.motor_power_kw", "90"},
                               {"scale.generator_power_kw", "30"}};
    hev_vehicle *v = load_with("power-split", ov, 2);
    const double p0 = hev_motor_def_peak_power(&base->motor);
    const double g0 = hev_motor_def_peak_power(&base->generator);
    assert_rel(hev_motor_def_peak_power(&v->motor), 90e3, 1e-12);
    assert_rel(hev_motor_def_peak_power(&v->generator), 30e3, 1e-12);
    assert_rel(v->body.mass, base->body.mass + 0.833 * (90.0 - p0 / 1e3 + 30.0 - g0 / 1e3),
               1e-12);
    const double k = 90e3 / p0;
    const hev_table2d *m = &base->motor.eff_motor; /* inside the map's box */
    for (int i = 0; i < m->nx; ++i)
        for (int j = 0; j < m->ny; ++j) {
            double e0 = hev_motor_efficiency(&base->motor, m->y[j], m->x[i]);
            double e1 = hev_motor_efficiency(&v->motor, k * m->y[j], m->x[i]);
            assert_close(e1, e0, 1e-12);
        }
    hev_vehicle_free(v);
    hev_vehicle_free(base);
}

static void cells_rearranged_with_pack_mass(void **state)
{
    (void)state;
    hev_vehicle *base = load_with("power-split", NULL, 0);
    const hev_override ov[] = {{"scale.cells_series", "60"}, {"scale.cells_parallel", "3"}};
    hev_vehicle *v = load_with("power-split", ov, 2);
    const hev_battery_def *b0 = &base->store.def.battery, *b = &v->store.def.battery;
    assert_int_equal(b->n_series, 60);
    assert_int_equal(b->n_parallel, 3);
    const double dm = b->cell_mass * (60.0 * 3.0 - b0->n_series * b0->n_parallel);
    assert_rel(v->body.mass, base->body.mass + dm, 1e-12);
    assert_rel(hev_battery_mass(b) - hev_battery_mass(b0), dm, 1e-12);
    hev_vehicle_free(v);
    hev_vehicle_free(base);
}

static void scaling_what_is_not_there_is_an_error(void **state)
{
    (void)state;
    struct {
        const char *veh, *key, *value, *text;
    } cases[] = {
        {"bev", "scale.engine_power_kw", "80", "scale.engine_power_kw: the vehicle has no engine"},
        {"conventional", "scale.cells_series", "10", "scale.cells_series: needs a battery"},
        {"bev", "scale.cells_series", "0", "scale.cells_series"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        hev_override ov = {cases[i].key, cases[i].value};
        hev_vehicle *v = NULL;
        hev_error err;
        hev_status s = hev_vehicle_load_with(cases[i].veh, &ov, 1, &v, &err);
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        assert_null(v);
        if (s == HEV_OK || !strstr(buf, cases[i].text) || !strstr(buf, "--set "))
            fail_msg("case %zu: '%s'", i, buf);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(override_reaches_the_named_file),
        cmocka_unit_test(engine_scaling_keeps_efficiency_at_the_same_load_fraction),
        cmocka_unit_test(machine_scaling_keeps_efficiency_at_the_same_torque_fraction),
        cmocka_unit_test(cells_rearranged_with_pack_mass),
        cmocka_unit_test(scaling_what_is_not_there_is_an_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
