/* test_results_json.c - the library's results: one definition of the
** SOC-corrected figure (hev_simulate = a run + hev_sim_balance, the path
** `hevsim run` takes; hev_sim_run alone labels its one-run estimate), and
** hev_results_to_json: the documented keys, null for what a vehicle lacks,
** never NaN. */
#include "hev_sim_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/results_json.h"
#include "hevsim/sim.h"
#include "hevsim/soc_correct.h"

/* hev_simulate's figure is the balance's over the same run, and a balance
** that converged is charge-sustaining: its run ends where it started. */
static void simulate_is_balanced(void **state)
{
    (void)state;
    static const char *const hybrids[] = {"power-split", "seed-parallel", "seed-series"};
    hev_cycle udds;
    hev_test_cycle("udds", &udds);
    for (size_t i = 0; i < sizeof hybrids / sizeof hybrids[0]; ++i) {
        hev_vehicle *v = hev_test_vehicle(hybrids[i]);
        hev_sim_options o = hev_sim_options_default();
        hev_results lib, one, bal;
        hev_error err;
        assert_int_equal(hev_simulate(v, &udds, &o, &lib, &err), HEV_OK);
        hev_sim *sim = NULL;
        assert_int_equal(hev_sim_create(v, &udds, &o, &sim, &err), HEV_OK);
        assert_int_equal(hev_sim_run(sim, &one, &err), HEV_OK);
        assert_int_equal(one.soc_correction, HEV_SOCCOR_ONE_RUN); /* not a balance */
        bal = one;
        assert_int_equal(hev_sim_balance(sim, v, &bal, &err), HEV_OK);
        assert_true(bal.soc_correction == HEV_SOCCOR_ITERATED ||
                    bal.soc_correction == HEV_SOCCOR_LINEAR);
        assert_int_equal(lib.soc_correction, bal.soc_correction);
        assert_true(lib.fuel_l_per_100km_soc_corrected == bal.fuel_l_per_100km_soc_corrected);
        assert_true(lib.fuel_l_per_100km == one.fuel_l_per_100km); /* the nominal run's */
        if (bal.soc_correction == HEV_SOCCOR_ITERATED) {
            /* the balanced run at its own initial SOC ends where it started */
            hev_soc_corr_options co = hev_soc_corr_options_default();
            co.soc_lo = v->soc_min;
            co.soc_hi = v->soc_max;
            hev_soc_corrected c;
            hev_results b2;
            assert_int_equal(hev_sim_soc_corrected(sim, &co, NULL, &c, &b2, &err), HEV_OK);
            assert_true(fabs(c.iter_soc_final - c.iter_soc_initial) <= co.tol_soc);
            assert_true(c.fuel_l_per_100km == lib.fuel_l_per_100km_soc_corrected);
        }
        hev_sim_free(sim);
        hev_vehicle_free(v);
    }
    hev_cycle_free(&udds);
}

static char *json_of(const char *vehicle, bool with_vehicle)
{
    hev_cycle udds;
    hev_test_cycle("udds", &udds);
    hev_vehicle *v = hev_test_vehicle(vehicle);
    hev_sim_options o = hev_sim_options_default();
    hev_results r;
    hev_error err;
    assert_int_equal(hev_simulate(v, &udds, &o, &r, &err), HEV_OK);
    hev_json_options jo = hev_json_options_default();
    if (with_vehicle) {
        jo.vehicle = v;
        jo.cycle = udds.name;
    }
    char *s = hev_results_to_json(&r, &jo, &err);
    assert_non_null(s);
    hev_vehicle_free(v);
    hev_cycle_free(&udds);
    return s;
}

static bool has(const char *json, const char *text)
{
    return strstr(json, text) != NULL;
}

/* A conventional car has no store: its SOC and store figures are null; a
** BEV has no engine: its fuel and engine figures are null. With and
** without the vehicle in the options (then read from soc_correction). */
static void null_for_what_is_missing(void **state)
{
    (void)state;
    for (int w = 0; w < 2; ++w) {
        char *c = json_of("conventional", w);
        assert_true(has(c, "\"soc_initial\":null"));
        assert_true(has(c, "\"store_temp_max_c\":null"));
        assert_true(has(c, "\"store_current_min_a\":null"));
        assert_true(has(c, "\"elec_wh_per_km\":null"));
        assert_false(has(c, "\"fuel_l\":null"));
        assert_false(has(c, "\"engine_temp_final_c\":null"));
        assert_true(has(c, w ? "\"vehicle\":\"conventional\"" : "\"vehicle\":null"));
        assert_false(has(c, "nan") || has(c, "NaN") || has(c, "inf"));
        hev_free(c);
        char *b = json_of("bev", w);
        assert_true(has(b, "\"fuel_l\":null"));
        assert_true(has(b, "\"mpg_us\":null"));
        assert_true(has(b, "\"engine_temp_initial_c\":null"));
        assert_true(has(b, "\"cold_start\":null"));
        assert_true(has(b, "\"fuel_l_per_100km_soc_corrected\":null"));
        assert_false(has(b, "\"soc_final\":null"));
        assert_false(has(b, "\"store_temp_final_c\":null"));
        hev_free(b);
        char *h = json_of("power-split", w);
        assert_false(has(h, "\"soc_final\":null"));
        assert_false(has(h, "\"fuel_l\":null"));
        assert_true(has(h, "\"soc_correction\":\"iterated\"") ||
                    has(h, "\"soc_correction\":\"linear_j1711\""));
        hev_free(h);
    }
}

static void bad_arguments(void **state)
{
    (void)state;
    hev_error err;
    assert_null(hev_results_to_json(NULL, NULL, &err));
    assert_int_equal(err.status, HEV_ERR_ARG);
    hev_results r;
    memset(&r, 0, sizeof r);
    r.soc_initial = NAN; /* never NaN in the text */
    r.store_depleted_s = -1.0;
    char *s = hev_results_to_json(&r, NULL, &err);
    assert_non_null(s);
    assert_true(has(s, "\"soc_initial\":null"));
    assert_true(has(s, "\"store_depleted_s\":null"));
    assert_true(has(s, "\"mode\":\"backward\""));
    hev_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(simulate_is_balanced),
        cmocka_unit_test(null_for_what_is_missing),
        cmocka_unit_test(bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
