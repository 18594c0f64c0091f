/* test_override.c - vehicle files with --set style overrides
** (hev_vehicle_load_with): the value lands in the definition, keys absent
** from the file are added, every file check applies to the new values and
** their errors name the override, and a heavier car uses more energy. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

static hev_vehicle *load_with(const char *name, const hev_override *ov, int n)
{
    hev_vehicle *v = NULL;
    hev_error err;
    if (hev_vehicle_load_with(name, ov, n, &v, &err) != HEV_OK)
        fail_msg("%s: %s", name, err.message);
    return v;
}

static void values_land_in_the_definition(void **state)
{
    (void)state;
    hev_vehicle *base = load_with("seed-series", NULL, 0);
    const hev_override ov[] = {{"body.mass_kg", "1723.5"},
                               {"ems.ecms_kp", "7.25"}, /* not in the file: added */
                               {"driveline.ratio", "4"}};
    hev_vehicle *v = load_with("seed-series", ov, 3);
    assert_true(v->body.mass == 1723.5);
    assert_true(v->ems.ecms_kp == 7.25);
    assert_true(v->driveline.ratio == 4.0);
    /* everything else as in the file */
    assert_true(v->body.cd == base->body.cd);
    assert_true(v->soc_initial == base->soc_initial);
    assert_true(base->body.mass != 1723.5);
    hev_vehicle_free(v);
    /* the equivalent mass is recomputed from the new mass (prepare ran);
    ** with the ratio unchanged the rotating part is the same */
    v = load_with("seed-series", ov, 1);
    assert_close(v->m_eff - base->m_eff, 1723.5 - base->body.mass, 1e-9);
    hev_vehicle_free(v);
    hev_vehicle_free(base);
}

static void bad_overrides_are_reported(void **state)
{
    (void)state;
    struct {
        hev_override ov;
        hev_status status;
        const char *text;
    } cases[] = {
        {{"body.mass_kg", "heavy"}, HEV_ERR_VALUE, "--set body.mass_kg=heavy: body.mass_kg: 'heavy' is not a number"},
        {{"body.mass_kg", "-5"}, HEV_ERR_VALUE, "--set body.mass_kg=-5: body.mass_kg: -5 is outside"},
        {{"body.mas_kg", "1500"}, HEV_ERR_KEY, "body.mas_kg: unknown key 'mas_kg'"},
        /* a key of the component file the vehicle names: that file's checks, the override's name */
        {{"engine.max_speed_rpm", "fast"}, HEV_ERR_VALUE, "--set engine.max_speed_rpm=fast: max_speed_rpm: 'fast' is not a number"},
        {{"engine.no_such_key", "1"}, HEV_ERR_KEY, "--set engine.no_such_key=1: no_such_key: unknown key"},
        {{"scale.engine_power_kw", "0"}, HEV_ERR_VALUE, "--set scale.engine_power_kw=0: scale.engine_power_kw:"},
        {{"scale.cells", "3"}, HEV_ERR_KEY, "--set scale.cells=3: scale.cells: unknown key 'cells'"},
        {{"nosuch.key", "1"}, HEV_ERR_KEY, "'nosuch' is not a mapping"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        hev_vehicle *v = NULL;
        hev_error err;
        hev_status s = hev_vehicle_load_with("seed-series", &cases[i].ov, 1, &v, &err);
        assert_null(v);
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        if (s != cases[i].status || !strstr(buf, cases[i].text))
            fail_msg("case %zu: status %s, message '%s'; expected %s with '%s'", i,
                     hev_status_str(s), buf, hev_status_str(cases[i].status), cases[i].text);
    }
}

static void heavier_car_uses_more_energy(void **state)
{
    (void)state;
    hev_cycle c;
    hev_error err;
    memset(&c, 0, sizeof c);
    if (hev_cycle_load("udds", &c, &err) != HEV_OK)
        fail_msg("udds: %s", err.message);
    const char *mass[] = {"1400", "1600", "1800"};
    double wh[3];
    for (int i = 0; i < 3; ++i) {
        hev_override ov = {"body.mass_kg", mass[i]};
        hev_vehicle *v = load_with("bev", &ov, 1);
        hev_sim_options o = hev_sim_options_default();
        hev_results r;
        if (hev_simulate(v, &c, &o, &r, &err) != HEV_OK)
            fail_msg("bev %s kg: %s", mass[i], err.message);
        wh[i] = r.elec_wh_per_km;
        hev_vehicle_free(v);
    }
    /* rolling and inertia loads grow with mass: strictly more energy */
    assert_true(wh[0] < wh[1] && wh[1] < wh[2]);
    hev_cycle_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(values_land_in_the_definition),
        cmocka_unit_test(bad_overrides_are_reported),
        cmocka_unit_test(heavier_car_uses_more_energy),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
