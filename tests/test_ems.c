/*
** test_ems.c - optimisation-based energy management on a shipped vehicle
** (seed-series over UDDS): the reduced store model ECMS and DP use (against
** the battery module's own step), DP as a
** lower bound of every causal strategy at the same start and end SOC, the
** SOC-corrected (charge-sustaining) fuel economy, ECMS monotone in its
** equivalence factor, DP converging as its SOC grid refines, no NaN.
**
** What "same SOC constraint" means here (stated once):
**  - a causal strategy S whose charge-balancing iteration converges is run
**    from its balanced initial SOC s0* (it ends within 1e-4 of s0*); DP is
**    run from the same s0* with the terminal constraint SOC_N = s0*. DP's
**    fuel, plus the fuel it would need to make up any net store energy it
**    used beyond S's (priced at a pessimistic 15 % fuel -> stored energy
**    efficiency), must not exceed S's fuel.
**  - the thermostat's final SOC jumps with its initial SOC (the iteration
**    has no root); it is compared through its SAE J1711-style intercept
**    (fuel at zero net store energy change) with DP from the nominal SOC,
**    whose net store energy change is ~0 (charged as above if not).
*/
#include "hev_test.h"

#include <string.h>

#include "control/ems_model.h"
#include "hevsim/cycle.h"
#include "hevsim/ems_opt.h"
#include "hevsim/sim.h"
#include "hevsim/soc_correct.h"
#include "hevsim/vehicle.h"

#define PESSIMISTIC_ETA 0.15 /* fuel -> stored energy, a lower bound of the path */

static hev_vehicle *veh;
static hev_cycle udds;

static int setup(void **state)
{
    (void)state;
    hev_error err;
    if (hev_vehicle_load_by_name("seed-series", &veh, &err) != HEV_OK)
        return -1;
    memset(&udds, 0, sizeof udds);
    if (hev_cycle_load("udds", &udds, &err) != HEV_OK)
        return -1;
    return 0;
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
    hev_status s = hev_simulate(veh, &udds, &o, r, &err);
    if (s != HEV_OK)
        fail_msg("%s from SOC %g: %s (%s)", ems, soc0, err.message, hev_status_str(s));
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
    hev_status s = hev_sim_soc_corrected(sim, &co, NULL, c, b, &err);
    if (s != HEV_OK)
        fail_msg("%s: %s", ems, err.message);
    hev_sim_free(sim);
    assert_finite(c->fuel_l_per_100km);
    assert_finite(b->fuel_l_per_100km_soc_corrected);
}

/* ---- the reduced store model against the battery module's own step -------
** For a current held over the step, the battery (battery.h) solves the
** step-average power exactly; the reduced model must give the same current,
** SOC change and stored energy from the same start state -- the RC state
** entering only through the bus voltage at zero current, V_oc + V_dyn. */
static void test_store_model_vs_battery(void **state)
{
    (void)state;
    const hev_battery_def *bd = &veh->store.def.battery;
    const double temp = veh->store.state.battery.temperature;
    const double vdyn0[] = {0.0, 0.8, -1.5};
    const double P[] = {-20e3, -3e3, 4e3, 25e3};
    const double dt = 1.0;
    for (int j = 0; j < 3; ++j) {
        hev_battery_state st = hev_battery_state_init(0.6, temp);
        st.v_dyn = vdyn0[j];
        double v_bus = hev_battery_voltage(bd, &st, 0.0);
        hev_store_pt sp;
        hev_store_pt_at(&veh->store, 0.6, dt, v_bus, &sp);
        for (int i = 0; i < 4; ++i) {
            double cur, pchem, dsoc;
            assert_true(hev_store_pt_power(&sp, P[i], dt, &cur, &pchem, &dsoc));
            hev_battery_state s2 = st;
            hev_store_out o;
            assert_int_equal(hev_battery_step_power(bd, &s2, P[i], dt, &o), HEV_OK);
            assert_rel(cur, o.current, 1e-9);
            assert_close(dsoc, o.soc - 0.6, 1e-12);
            assert_rel(pchem * dt, o.e_stored, 1e-9); /* V_oc*eta*I*dt (Eq. 3.43) */
            assert_true(cur * P[i] > 0.0);
        }
    }
    /* discharge limit never beyond the maximum-power point b^2 / (4 R) */
    hev_store_pt sp;
    hev_store_pt_at(&veh->store, 0.6, dt, 0.0, &sp);
    assert_true(sp.p_dis_max <= sp.b_d * sp.b_d / (4.0 * sp.r_d) * (1 + 1e-12));
    double cur, pchem, dsoc;
    assert_false(hev_store_pt_power(&sp, -1.01 * sp.p_dis_max - 1.0, 1.0, &cur, &pchem, &dsoc));
    assert_false(hev_store_pt_power(&sp, 1.01 * sp.p_chg_max + 1.0, 1.0, &cur, &pchem, &dsoc));
}

/* ultracap branch: V_c from the energy-based SOC, ESR, dSOC = V_c I dt / E_usable */
static void test_store_model_ultracap(void **state)
{
    (void)state;
    hev_ultracap_def d = hev_ultracap_def_default();
    hev_store s;
    hev_store_init_ultracap(&s, &d, 0.5, 298.15);
    hev_store_pt sp;
    hev_store_pt_at(&s, 0.5, 1.0, 0.0, &sp);
    double vmin, vmax;
    hev_ultracap_voltage_limits(&d, &vmin, &vmax);
    double vc = sqrt(vmin * vmin + 0.5 * (vmax * vmax - vmin * vmin));
    double r = hev_ultracap_esr(&d), e = hev_ultracap_usable_energy(&d);
    assert_close(sp.v_oc_c, vc, 1e-9 * vc);
    const double P[] = {-0.5 * sp.p_dis_max, 0.5 * sp.p_chg_max};
    for (int i = 0; i < 2; ++i) {
        double cur, pchem, dsoc;
        assert_true(hev_store_pt_power(&sp, P[i], 1.0, &cur, &pchem, &dsoc));
        assert_close((vc + cur * r) * cur, P[i], 1e-9 * fabs(P[i]));
        assert_close(dsoc, vc * cur / e, 1e-12);
        assert_close(pchem, vc * cur, 1e-9 * fabs(P[i]));
    }
}

/* ---- DP is a lower bound of every causal strategy ------------------------ */
static double deficit_fuel_kg(const hev_results *dp, const hev_results *ref)
{
    double extra = dp->audit.store_j - ref->audit.store_j; /* J released beyond ref */
    return extra > 0.0 ? extra / (veh->engine.fuel.lhv * PESSIMISTIC_ETA) : 0.0;
}

static void test_dp_not_above_causal(void **state)
{
    (void)state;
    const int saved = veh->ems.dp_soc_points;
    /* 201 points: DP's own grid error is ~0.03 % there (vs 401 points); at
    ** 101 it is ~0.14 %, not far from the 0.2-0.3 % by which a well-tuned
    ** ECMS trails the optimum on a highway cycle. */
    veh->ems.dp_soc_points = 201;
    const char *causal[] = {"thermostat", "power_follower", "rule", "ecms"};
    for (int i = 0; i < 4; ++i) {
        hev_soc_corrected c;
        hev_results b, d, zero;
        balance(causal[i], &c, &b);
        if (c.iter_converged) {
            /* same start and end SOC: the balanced run */
            run("dp", b.soc_initial, &d);
            assert_true(fabs(d.soc_final - d.soc_initial) <= 0.005);
            double dp_fuel = d.fuel_kg + deficit_fuel_kg(&d, &b);
            if (!(dp_fuel <= b.fuel_kg))
                fail_msg("dp %.6f kg (+deficit) > %s %.6f kg from SOC %.4f", dp_fuel,
                         causal[i], b.fuel_kg, b.soc_initial);
        } else {
            /* no balanced run exists: the J1711 intercept (zero net store
            ** energy) against DP from the regression's centre SOC */
            assert_true(c.lin_ok);
            run("dp", c.lin_soc_centre, &d);
            assert_true(fabs(d.soc_final - d.soc_initial) <= 0.005);
            memset(&zero, 0, sizeof zero);
            double dp_l = (d.fuel_kg + deficit_fuel_kg(&d, &zero)) /
                          veh->engine.fuel.density_kg_per_l / (d.distance_m / 1e5);
            if (!(dp_l <= c.lin_fuel_l_per_100km))
                fail_msg("dp %.4f L/100 km > %s (J1711) %.4f", dp_l, causal[i],
                         c.lin_fuel_l_per_100km);
        }
    }
    veh->ems.dp_soc_points = saved;
}

/* ---- charge-sustaining results end where they start ---------------------- */
static void test_charge_sustaining(void **state)
{
    (void)state;
    const char *ems[] = {"thermostat", "power_follower", "rule", "ecms", "dp"};
    for (int i = 0; i < 5; ++i) {
        hev_soc_corrected c;
        hev_results b;
        balance(ems[i], &c, &b);
        assert_int_equal(b.soc_correction, c.method);
        assert_close(b.fuel_l_per_100km_soc_corrected, c.fuel_l_per_100km, 0.0);
        assert_true(c.lin_ok);
        if (c.iter_converged) {
            /* the reported figure is a real run that ends at its start SOC */
            assert_int_equal(c.method, HEV_SOCCOR_ITERATED);
            assert_true(fabs(b.soc_final - b.soc_initial) <= 0.005);
            assert_true(fabs(c.iter_soc_final - c.iter_soc_initial) <= 1e-4);
            assert_close(c.fuel_l_per_100km, b.fuel_l_per_100km, 1e-12);
        } else {
            /* final SOC jumps with the initial one (engine starts move in or
            ** out of the cycle): the linear correction, from points that
            ** straddle zero net store energy */
            assert_int_equal(c.method, HEV_SOCCOR_LINEAR);
            assert_close(c.fuel_l_per_100km, c.lin_fuel_l_per_100km, 0.0);
            assert_true(c.lin_de_min_j < 0.0 && c.lin_de_max_j > 0.0);
        }
    }
    /* a strategy whose final SOC is continuous in the initial one (the power
    ** follower keeps the engine on and regulates SOC proportionally) and DP
    ** (which returns to its start from anywhere) must balance */
    const char *must[] = {"power_follower", "dp"};
    for (int i = 0; i < 2; ++i) {
        hev_soc_corrected c;
        hev_results b;
        balance(must[i], &c, &b);
        assert_true(c.iter_converged);
    }
    /* both methods estimate the same quantity: where the J1711 points
    ** straddle dE = 0 they agree closely with the balanced run */
    hev_soc_corrected c;
    hev_results b;
    balance("power_follower", &c, &b);
    assert_true(c.lin_de_min_j < 0.0 && c.lin_de_max_j > 0.0);
    assert_rel(c.lin_fuel_l_per_100km, c.iter_fuel_l_per_100km, 0.02);
}

/* ---- ECMS: a larger equivalence factor uses less battery energy --------- */
static void test_ecms_monotone(void **state)
{
    (void)state;
    hev_ems_params saved = veh->ems;
    /* s(SOC) = s0 + kp (target - SOC) with the vehicle's kp; s0 over a range
    ** where the run reaches neither end of the SOC window (there the window,
    ** not s, decides, and the energy saturates) */
    const double s0[] = {2.0, 2.5, 3.0, 3.5};
    double prev = INFINITY;
    for (int i = 0; i < 4; ++i) {
        veh->ems.ecms_s0 = s0[i];
        hev_results r;
        run("ecms", veh->soc_initial, &r);
        assert_true(r.soc_min > veh->soc_min + 0.01 && r.soc_max < veh->soc_max - 0.01);
        /* net chemical energy released by the store, J (< 0: it gained) */
        if (!(r.audit.store_j < prev))
            fail_msg("s0 = %g: store released %.0f J, not less than %.0f J at the smaller s0",
                     s0[i], r.audit.store_j, prev);
        prev = r.audit.store_j;
    }
    veh->ems = saved;
}

/* ---- DP converges as the SOC grid refines -------------------------------- */
static void test_dp_grid_convergence(void **state)
{
    (void)state;
    /* the first 600 s of UDDS (hills 1-3; keeps the test fast under ASan) */
    hev_cycle full, rc;
    memset(&full, 0, sizeof full);
    memset(&rc, 0, sizeof rc);
    assert_int_equal(hev_cycle_resample(&udds, 1.0, &full), HEV_OK);
    hev_error cerr;
    assert_int_equal(hev_cycle_from_arrays(601, full.t, full.v, full.grade, "udds600", &rc, &cerr), HEV_OK);
    hev_cycle_free(&full);
    const int pts[] = {51, 101, 201, 401};
    double J[4];
    hev_ems_params p = veh->ems;
    for (int i = 0; i < 4; ++i) {
        p.dp_soc_points = pts[i];
        hev_ems_context ctx = {&rc, 1.0, veh->soc_initial, false};
        hev_ems_state st;
        hev_error err;
        assert_int_equal(hev_ems_init(&hev_ems_strategy_dp, veh, &p, &ctx, &st, &err), HEV_OK);
        hev_dp_info in;
        assert_int_equal(hev_ems_dp_info(&st, &in), HEV_OK);
        J[i] = in.fuel_kg;
        assert_finite(J[i]);
        assert_true(fabs(in.soc_final_model - veh->soc_initial) <= 1e-3);
        assert_true(in.memory_bytes >= (size_t)(in.steps + 1) * (size_t)pts[i] * 4u);
        hev_ems_release(&st);
    }
    /* the distance to the finest grid shrinks with each refinement */
    for (int i = 0; i < 2; ++i)
        if (!(fabs(J[i + 1] - J[3]) < fabs(J[i] - J[3])))
            fail_msg("n = %d: |J - J(401)| = %.3g kg not below n = %d's %.3g kg", pts[i + 1],
                     fabs(J[i + 1] - J[3]), pts[i], fabs(J[i] - J[3]));
    /* and the finest two agree within 0.25 % (0.10 % measured) */
    assert_rel(J[2], J[3], 0.0025);
    hev_cycle_free(&rc);
}

/* ---- no NaN on other cycles -------------------------------------------- */
static void test_no_nan(void **state)
{
    (void)state;
    const char *cycles[] = {"us06", "hwfet", "nycc"};
    const char *ems[] = {"ecms", "dp"};
    for (int c = 0; c < 3; ++c) {
        hev_cycle cy;
        memset(&cy, 0, sizeof cy);
        hev_error err;
        assert_int_equal(hev_cycle_load(cycles[c], &cy, &err), HEV_OK);
        for (int e = 0; e < 2; ++e) {
            hev_sim_options o = hev_sim_options_default();
            o.soc_balance = false; /* one run: nothing here needs the balanced figure */
            o.ems = ems[e];
            hev_results r;
            hev_status s = hev_simulate(veh, &cy, &o, &r, &err);
            if (s != HEV_OK)
                fail_msg("%s on %s: %s", ems[e], cycles[c], err.message);
            assert_finite(r.fuel_l_per_100km);
            assert_finite(r.fuel_l_per_100km_soc_corrected);
            assert_finite(r.soc_final);
            assert_finite(r.audit.residual_rel);
            assert_true(r.soc_final >= veh->soc_min - 0.01 && r.soc_final <= veh->soc_max + 0.01);
        }
        hev_cycle_free(&cy);
    }
}

/*
** Nothing feasible: the admissible candidates are those with the smallest
** shortfall of all; a miss due to the motor alone is preferred only among
** those (a motor-only miss that is larger is not taken: an engine-off EV
** point beyond the motor's speed delivers nothing).
*/
static hev_eval miss_eval(double shortfall, unsigned flags)
{
    hev_eval e;
    memset(&e, 0, sizeof e);
    e.feasible = false;
    e.flags = flags | HEV_PT_SHORTFALL;
    e.shortfall_force = shortfall;
    return e;
}

/* hev_ems_admissible on n candidates admits exactly those marked in want. */
static void expect_admitted(const hev_eval *ev, int n, const int *want)
{
    int adm[4], count = 0;
    for (int i = 0; i < n; ++i)
        count += want[i];
    assert_int_equal(hev_ems_admissible(ev, n, adm), count);
    for (int i = 0; i < n; ++i)
        assert_int_equal(adm[i], want[i]);
}

static void test_admissible_smallest_miss(void **state)
{
    (void)state;
    /* the motor-only miss (EV at zero traction) is the largest: not taken */
    const hev_eval a[3] = {miss_eval(2232.0, HEV_PT_MOTOR_LIMIT),
                           miss_eval(948.0, HEV_PT_ENGINE_LIMIT),
                           miss_eval(485.0, HEV_PT_ENGINE_LIMIT)};
    expect_admitted(a, 3, (const int[]){0, 0, 1});
    /* equal smallest misses: the motor-only ones among them */
    const hev_eval b[3] = {miss_eval(100.0, HEV_PT_MOTOR_LIMIT),
                           miss_eval(100.0, HEV_PT_ENGINE_LIMIT),
                           miss_eval(300.0, HEV_PT_MOTOR_LIMIT)};
    expect_admitted(b, 3, (const int[]){1, 0, 0});
    /* a feasible candidate: only the feasible ones */
    hev_eval c[2] = {miss_eval(1.0, HEV_PT_MOTOR_LIMIT), miss_eval(0.0, 0)};
    c[1].feasible = true;
    c[1].flags = 0;
    expect_admitted(c, 2, (const int[]){0, 1});
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_store_model_vs_battery),
        cmocka_unit_test(test_store_model_ultracap),
        cmocka_unit_test(test_dp_not_above_causal),
        cmocka_unit_test(test_charge_sustaining),
        cmocka_unit_test(test_ecms_monotone),
        cmocka_unit_test(test_dp_grid_convergence),
        cmocka_unit_test(test_no_nan),
        cmocka_unit_test(test_admissible_smallest_miss),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
