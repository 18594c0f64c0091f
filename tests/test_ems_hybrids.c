/*
** test_ems_hybrids.c - DP as the lower bound of the causal strategies, and
** charge-sustaining results, on the shipped power-split and parallel HEVs
** over UDDS
** (the comparison rules are those stated at the top of test_ems.c: same
** start and end SOC, DP charged for any extra net store energy at a
** pessimistic 15 % fuel -> stored-energy efficiency; strategies without a
** balanced run through their J1711 intercept).
*/
#include "hev_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/ems_opt.h"
#include "hevsim/sim.h"
#include "hevsim/soc_correct.h"
#include "hevsim/vehicle.h"

#define PESSIMISTIC_ETA 0.15

static hev_vehicle *veh;
static hev_cycle udds;

static int setup_vehicle(const char *name)
{
    hev_error err;
    if (hev_vehicle_load_by_name(name, &veh, &err) != HEV_OK)
        return -1;
    memset(&udds, 0, sizeof udds);
    return hev_cycle_load("udds", &udds, &err) == HEV_OK ? 0 : -1;
}

static int setup_power_split(void **state)
{
    (void)state;
    return setup_vehicle("power-split");
}

static int setup_parallel(void **state)
{
    (void)state;
    return setup_vehicle("seed-parallel");
}

static int teardown(void **state)
{
    (void)state;
    hev_vehicle_free(veh);
    hev_cycle_free(&udds);
    return 0;
}

static void run(const char *ems, double soc0, hev_results *r)
{
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false; /* one run: nothing here needs the balanced figure */
    o.ems = ems;
    o.soc_initial = soc0;
    hev_error err;
    if (hev_simulate(veh, &udds, &o, r, &err) != HEV_OK)
        fail_msg("%s from SOC %g: %s", ems, soc0, err.message);
    assert_finite(r->fuel_kg);
    assert_finite(r->soc_final);
}

static void balance(const char *ems, hev_soc_corrected *c, hev_results *b)
{
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false; /* one run: nothing here needs the balanced figure */
    o.ems = ems;
    hev_sim *sim;
    hev_error err;
    assert_int_equal(hev_sim_create(veh, &udds, &o, &sim, &err), HEV_OK);
    hev_soc_corr_options co = hev_soc_corr_options_default();
    co.soc_lo = veh->soc_min;
    co.soc_hi = veh->soc_max;
    if (hev_sim_soc_corrected(sim, &co, NULL, c, b, &err) != HEV_OK)
        fail_msg("%s: %s", ems, err.message);
    hev_sim_free(sim);
    assert_finite(c->fuel_l_per_100km);
}

static double deficit_fuel_kg(double store_j_dp, double store_j_ref)
{
    double extra = store_j_dp - store_j_ref;
    return extra > 0.0 ? extra / (veh->engine.fuel.lhv * PESSIMISTIC_ETA) : 0.0;
}

static void test_dp_not_above_causal(void **state)
{
    (void)state;
    const int saved = veh->ems.dp_soc_points;
    veh->ems.dp_soc_points = 201; /* as in test_ems.c */
    int compared = 0;
    for (int i = 0; hev_ems_at(i); ++i) {
        const hev_ems_strategy *s = hev_ems_at(i);
        if (!(s->archs & (1u << veh->arch)) || s->kind == HEV_EMS_DP)
            continue;
        hev_soc_corrected c;
        hev_results b, d;
        balance(s->name, &c, &b);
        if (c.iter_converged) {
            run("dp", b.soc_initial, &d);
            assert_true(fabs(d.soc_final - d.soc_initial) <= 0.005);
            double dp_fuel = d.fuel_kg + deficit_fuel_kg(d.audit.store_j, b.audit.store_j);
            if (!(dp_fuel <= b.fuel_kg))
                fail_msg("dp %.6f kg > %s %.6f kg from SOC %.4f", dp_fuel, s->name, b.fuel_kg,
                         b.soc_initial);
        } else {
            assert_true(c.lin_ok);
            run("dp", c.lin_soc_centre, &d);
            double dp_l = (d.fuel_kg + deficit_fuel_kg(d.audit.store_j, 0.0)) /
                          veh->engine.fuel.density_kg_per_l / (d.distance_m / 1e5);
            if (!(dp_l <= c.lin_fuel_l_per_100km))
                fail_msg("dp %.4f L/100 km > %s (J1711) %.4f", dp_l, s->name,
                         c.lin_fuel_l_per_100km);
        }
        ++compared;
    }
    assert_true(compared >= 2); /* rule and ecms at least */
    veh->ems.dp_soc_points = saved;
}

static void test_charge_sustaining(void **state)
{
    (void)state;
    const char *ems[] = {"rule", "ecms", "dp"};
    for (int i = 0; i < 3; ++i) {
        hev_soc_corrected c;
        hev_results b;
        balance(ems[i], &c, &b);
        assert_int_equal(b.soc_correction, c.method);
        if (c.iter_converged) {
            assert_int_equal(c.method, HEV_SOCCOR_ITERATED);
            assert_true(fabs(b.soc_final - b.soc_initial) <= 0.005);
        } else {
            assert_int_equal(c.method, HEV_SOCCOR_LINEAR);
            assert_true(c.lin_de_min_j < 0.0 && c.lin_de_max_j > 0.0);
        }
    }
    /* DP returns to its start SOC from its own run */
    hev_results d;
    run("dp", veh->soc_initial, &d);
    assert_true(fabs(d.soc_final - d.soc_initial) <= 0.005);
}

static void test_no_nan_us06(void **state)
{
    (void)state;
    hev_cycle cy;
    memset(&cy, 0, sizeof cy);
    hev_error err;
    assert_int_equal(hev_cycle_load("us06", &cy, &err), HEV_OK);
    const char *ems[] = {"ecms", "dp"};
    for (int e = 0; e < 2; ++e) {
        hev_sim_options o = hev_sim_options_default();
        o.soc_balance = false; /* one run: nothing here needs the balanced figure */
        o.ems = ems[e];
        hev_results r;
        if (hev_simulate(veh, &cy, &o, &r, &err) != HEV_OK)
            fail_msg("%s on us06: %s", ems[e], err.message);
        assert_finite(r.fuel_l_per_100km);
        assert_finite(r.soc_final);
        assert_finite(r.audit.residual_rel);
    }
    hev_cycle_free(&cy);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dp_not_above_causal),
        cmocka_unit_test(test_charge_sustaining),
        cmocka_unit_test(test_no_nan_us06),
    };
    int failed = cmocka_run_group_tests_name("power-split", tests, setup_power_split, teardown);
    failed += cmocka_run_group_tests_name("seed-parallel", tests, setup_parallel, teardown);
    return failed;
}
