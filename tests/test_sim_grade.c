/* test_sim_grade.c - the energy audit on steep grades and where the vehicle
** falls behind the trace (reliability issue, class 3), and a store that runs
** empty as a result, not an error (class 7). Every cycle is built here with
** hev_cycle_from_arrays; grades are angles theta = atan(percent / 100). */
#include "hev_sim_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

static const char *const vehicles[] = {"bev", "conventional", "power-split", "seed-parallel",
                                       "seed-series"};
#define N_VEH (sizeof vehicles / sizeof vehicles[0])

/* The audit contract of the reliability issue: closes to 1e-9 on any valid input. */
#define AUDIT_REL 1e-9

static double grade_angle(double percent) { return atan(percent / 100.0); }

/* Runs veh over c; fails the test with the located message on an error. */
static void run_sim(const hev_vehicle *veh, const hev_cycle *c, hev_sim_mode mode, double dt,
                    double soc, hev_sim **sim, hev_results *r)
{
    hev_sim_options o = hev_sim_options_default();
    o.mode = mode;
    o.dt = dt;
    o.soc_initial = soc;
    hev_error err;
    hev_status s = hev_sim_create(veh, c, &o, sim, &err);
    if (s == HEV_OK)
        s = hev_sim_run(*sim, r, &err);
    if (s != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s on %s (%s, dt %g): %s", veh->name, c->name,
                 mode == HEV_SIM_FORWARD ? "forward" : "backward", dt, buf);
    }
}

/* No NaN or infinity in the series; the speed never negative (no rollback). */
static void check_series(const hev_sim *sim)
{
    hev_sim_series s = hev_sim_get_series(sim);
    assert_true(s.n >= 2);
    const double *cols[] = {s.v, s.wheel_force, s.p_engine, s.p_batt, s.soc, s.fuel_g_s,
                            s.fuel_cum_l, s.brake_force, s.store_temp, s.eng_temp};
    for (int i = 0; i < s.n; ++i) {
        for (size_t j = 0; j < sizeof cols / sizeof cols[0]; ++j)
            assert_finite(cols[j][i]);
        assert_true(s.v[i] >= 0.0);
    }
}

/*
** A drive with every kind of grade step: accelerate on the level to
** 20 m/s, hold it while the road climbs at +g (from t = 40 s), then falls
** at -g (t = 100 s), brake to a stop at t = 180 s on the descent, stand
** there, and stand again on the climb. The grade steps within one second
** (linear between samples), so the vehicle meets a grade it may not climb at
** speed, stops within a step, stands on it and restarts.
*/
static void climb_cycle(double percent, hev_cycle *c)
{
    enum { N = 211 };
    double t[N], v[N], g[N];
    const double th = grade_angle(percent);
    for (int i = 0; i < N; ++i) {
        t[i] = i;
        v[i] = i < 20 ? i : (i < 160 ? 20.0 : (i < 180 ? 20.0 - (i - 160) : 0.0));
        g[i] = i < 40 ? 0.0 : (i < 100 ? th : (i < 195 ? -th : th));
    }
    hev_error err;
    if (hev_cycle_from_arrays(N, t, v, g, "climb", c, &err) != HEV_OK)
        fail_msg("climb cycle: %s: %s", err.key, err.message);
}

/*
** Class 3: the audit closes to 1e-9 relative on every shipped vehicle,
** backward (1 s) and forward (0.1 s), with grades 0 .. 50 % up and down and
** beyond (100 %, and 1.5 rad = 1410 %, near the (-pi/2, pi/2) the cycles
** accept): the vehicle that cannot climb falls behind, stops within a step
** and is held; its road energies and kinetic energy are those of the motion
** it really made. Before the fix: 6.8e-6 (20 %) up to 4.5 % (50 %) lost.
*/
static void audit_closes_on_grades(void **state)
{
    (void)state;
    const double grades[] = {0.0, 5.0, 10.0, 20.0, 30.0, 50.0, 100.0, 100.0 * tan(1.5)};
    for (size_t i = 0; i < N_VEH; ++i) {
        hev_vehicle *veh = hev_test_vehicle(vehicles[i]);
        for (size_t j = 0; j < sizeof grades / sizeof grades[0]; ++j) {
            hev_cycle c;
            climb_cycle(grades[j], &c);
            for (int m = 0; m < 2; ++m) {
                hev_sim *sim = NULL;
                hev_results r;
                run_sim(veh, &c, m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD, m ? 0.1 : 1.0, -1.0,
                        &sim, &r);
                if (!(r.audit.residual_rel <= AUDIT_REL))
                    fail_msg("%s, %g %% grade, %s: audit residual %.3g relative (%.6g J)",
                             vehicles[i], grades[j], m ? "forward" : "backward",
                             r.audit.residual_rel, r.audit.residual_j);
                check_series(sim);
                assert_finite(r.distance_m);
                assert_finite(r.fuel_l_per_100km);
                hev_sim_free(sim);
            }
            hev_cycle_free(&c);
        }
        hev_vehicle_free(veh);
    }
}

/*
** A vehicle that meets, at 20 m/s, a 1.2 rad (257 %) climb it cannot hold:
** gravity alone (m g sin 1.2 = 0.93 m g) exceeds what any shipped powertrain
** gives, so it slows down monotonically, stops and is held by the brakes.
** All its motion is on the one grade, so by bookkeeping
**   grade_j   = m g sin(theta) * distance,
**   kinetic_j = -1/2 m_eff v0^2,
** and the stopping distance is at least the coasting one with every road
** force at its largest, 1/2 m_eff v0^2 / (m g (sin + crr cos) + aero(v0)
** + m g crr_speed v0 cos) (drive force only lengthens it).
*/
static void stops_on_a_grade_it_cannot_climb(void **state)
{
    (void)state;
    const double th = 1.2, v0 = 20.0;
    double t[61], v[61], g[61];
    for (int i = 0; i < 61; ++i) {
        t[i] = i;
        v[i] = v0;
        g[i] = th;
    }
    hev_cycle c;
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(61, t, v, g, "wall", &c, &err), HEV_OK);
    for (size_t i = 0; i < N_VEH; ++i) {
        hev_vehicle *veh = hev_test_vehicle(vehicles[i]);
        const hev_body_def *b = &veh->body;
        const double mg = b->mass * HEV_G0;
        for (int m = 0; m < 2; ++m) {
            hev_sim *sim = NULL;
            hev_results r;
            run_sim(veh, &c, m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD, m ? 0.1 : 1.0, -1.0, &sim,
                    &r);
            assert_true(r.audit.residual_rel <= AUDIT_REL);
            assert_rel(r.audit.grade_j, mg * sin(th) * r.distance_m, 1e-12);
            assert_rel(r.audit.kinetic_j, -0.5 * veh->m_eff * v0 * v0, 1e-12);
            double r_max = mg * (sin(th) + (b->crr + b->crr_speed * v0) * cos(th)) +
                           hev_body_aero_force(b, v0);
            assert_true(r.distance_m >= 0.5 * veh->m_eff * v0 * v0 / r_max * (1.0 - 1e-12));
            assert_true(r.trace_miss);
            hev_sim_series s = hev_sim_get_series(sim);
            for (int k = 1; k < s.n; ++k)
                assert_true(s.v[k] <= s.v[k - 1]); /* slows down, never rolls back */
            assert_true(s.v[s.n - 1] == 0.0);
            check_series(sim);
            hev_sim_free(sim);
        }
        hev_vehicle_free(veh);
    }
    hev_cycle_free(&c);
}

/*
** One step by hand: the BEV at 2 m/s on a 1.2 rad climb, one 1 s step. It
** decelerates at more than g sin(theta) = 9.1 m/s^2, so it stops within the
** step: the distance is less than the step's midpoint speed times dt
** (1 m, what the step booked before the fix) and at least the coasting
** distance; the kinetic term is the whole -1/2 m_eff v0^2 and the audit
** closes term by term.
*/
static void one_step_stop(void **state)
{
    (void)state;
    const double th = 1.2, v0 = 2.0;
    const double t[2] = {0.0, 1.0}, v[2] = {v0, v0}, g[2] = {th, th};
    hev_cycle c;
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(2, t, v, g, "step", &c, &err), HEV_OK);
    hev_vehicle *veh = hev_test_vehicle("bev");
    hev_sim *sim = NULL;
    hev_results r;
    run_sim(veh, &c, HEV_SIM_BACKWARD, 1.0, -1.0, &sim, &r);
    const hev_body_def *b = &veh->body;
    const double mg = b->mass * HEV_G0;
    const double r_max = mg * (sin(th) + b->crr * cos(th)) + hev_body_aero_force(b, v0) +
                         mg * b->crr_speed * v0 * cos(th);
    assert_true(r.distance_m < 0.5 * v0 * 1.0);
    assert_true(r.distance_m >= 0.5 * veh->m_eff * v0 * v0 / r_max * (1.0 - 1e-12));
    assert_rel(r.audit.kinetic_j, -0.5 * veh->m_eff * v0 * v0, 1e-12);
    assert_rel(r.audit.grade_j, mg * sin(th) * r.distance_m, 1e-12);
    assert_true(r.audit.residual_rel <= 1e-12);
    hev_sim_free(sim);
    hev_vehicle_free(veh);
    hev_cycle_free(&c);
}

/*
** Class 7: a BEV whose pack is at its lowest SOC cannot give any power. The
** run is a result, not an error: it exits OK, the vehicle stands (no
** traction power, distance 0), the whole accessory load goes unmet
** (accessory_unmet_j = P_acc * duration), the store is reported depleted
** from the first step, the trace is missed and the audit closes.
*/
static void bev_starting_empty(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("bev");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    for (int m = 0; m < 2; ++m) {
        hev_sim *sim = NULL;
        hev_results r;
        run_sim(veh, &c, m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD, m ? 0.1 : 1.0,
                veh->store.def.battery.soc_min, &sim, &r);
        assert_true(r.trace_miss);
        assert_close(r.distance_m, 0.0, 1e-9);
        assert_close(r.store_depleted_s, c.t[0], 1e-12);
        assert_rel(r.accessory_unmet_j, veh->accessory_power * r.duration_s, 1e-9);
        assert_true(r.audit.residual_rel <= AUDIT_REL);
        check_series(sim);
        hev_sim_free(sim);
    }
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/*
** Class 7: a BEV that runs its pack empty during UDDS (started 3 % of SOC
** above its minimum) goes on with what the store gives: the run succeeds,
** the store is reported depleted at a time within the cycle, the SOC ends at
** the minimum (to 1e-6), the vehicle falls behind (trace miss, distance
** short of the trace) and ends at rest with the trace; the audit closes.
*/
static void bev_runs_empty(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("bev");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    const double soc_min = veh->store.def.battery.soc_min;
    for (int m = 0; m < 2; ++m) {
        hev_sim *sim = NULL;
        hev_results r;
        run_sim(veh, &c, m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD, m ? 0.1 : 1.0, soc_min + 0.03,
                &sim, &r);
        assert_true(r.store_depleted_s > c.t[0]);
        assert_true(r.store_depleted_s < c.t[c.n - 1]);
        assert_close(r.soc_final, soc_min, 1e-6);
        assert_true(r.trace_miss);
        assert_true(r.distance_m < r.distance_trace_m);
        assert_true(r.accessory_unmet_j > 0.0);
        assert_true(r.accessory_unmet_j <= veh->accessory_power * r.duration_s);
        assert_true(r.audit.residual_rel <= AUDIT_REL);
        hev_sim_series s = hev_sim_get_series(sim);
        assert_true(s.v[s.n - 1] == 0.0);
        check_series(sim);
        hev_sim_free(sim);
    }
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/* A run that keeps to the trace never reports the store depleted or an unmet accessory load. */
static void normal_run_not_depleted(void **state)
{
    (void)state;
    hev_cycle c;
    hev_test_cycle("udds", &c);
    for (size_t i = 0; i < N_VEH; ++i) {
        hev_vehicle *veh = hev_test_vehicle(vehicles[i]);
        hev_sim *sim = NULL;
        hev_results r;
        run_sim(veh, &c, HEV_SIM_BACKWARD, 1.0, -1.0, &sim, &r);
        assert_true(r.store_depleted_s < 0.0);
        assert_true(r.accessory_unmet_j == 0.0);
        hev_sim_free(sim);
        hev_vehicle_free(veh);
    }
    hev_cycle_free(&c);
}

/* Runs veh (with overrides ov) on a constant-grade cycle at speed v (m/s,
** from the first sample) for T s; the run must succeed with the audit
** closed. soc < 0: the vehicle's own; strategy NULL: the vehicle's. */
static void run_constant(const char *name, const hev_override *ov, int n_ov, double v,
                         double grade, double T, double soc, const char *strategy)
{
    enum { N = 64 };
    double t[N], vv[N], g[N];
    for (int i = 0; i < N; ++i) {
        t[i] = T * i / (N - 1);
        vv[i] = v;
        g[i] = grade;
    }
    hev_cycle c;
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(N, t, vv, g, "constant", &c, &err), HEV_OK);
    hev_vehicle *veh = NULL;
    if (hev_vehicle_load_with(name, ov, n_ov, &veh, &err) != HEV_OK)
        fail_msg("%s: %s: %s", name, err.key, err.message);
    for (int m = 0; m < 2; ++m) {
        hev_sim_options o = hev_sim_options_default();
        o.mode = m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
        o.dt = m ? 0.1 : 1.440907584916133; /* backward: a step that divides neither the
                                               cycle's span nor its sampling */
        o.soc_initial = soc;
        o.ems = strategy;
        hev_sim *sim = NULL;
        hev_results r;
        hev_status s = hev_sim_create(veh, &c, &o, &sim, &err);
        if (s == HEV_OK)
            s = hev_sim_run(sim, &r, &err);
        if (s != HEV_OK)
            fail_msg("%s at %g m/s on %g rad (%s): %s", name, v, grade,
                     m ? "forward" : "backward", err.message);
        assert_true(r.audit.residual_rel <= AUDIT_REL);
        assert_true(r.soc_max <= veh->soc_max + 1e-9 || soc > veh->soc_max);
        check_series(sim);
        hev_sim_free(sim);
    }
    hev_vehicle_free(veh);
    hev_cycle_free(&c);
}

/*
** A full store (found by the property test, case 398): a heavy power split
** (2209 kg) meets at 30 m/s an 81 degree (1.418 rad) descent with its pack
** at the top of its window. Gravity beats the saturated brakes, the car runs
** away, and with the engine off MG1 would overspeed, so the unfuelled engine
** is spun and MG1, holding it against its drag, generates (3.75 kW at
** 38 m/s) more than the accessories take. The full store takes nothing, so
** the surplus is dissipated in MG1 (its loss) instead of being refused by
** the store (before: "store cannot deliver", exit 1).
*/
static void full_store_on_a_descent(void **state)
{
    (void)state;
    const hev_override ov[] = {{"body.mass_kg", "2209.32"},
                               {"driveline.wheel_radius_m", "0.311327"},
                               {"accessory_power_w", "1059.07"}};
    hev_vehicle *veh = hev_test_vehicle("power-split");
    const double soc_max = veh->soc_max;
    hev_vehicle_free(veh);
    const double grades[] = {-1.4182, -0.8, -0.3};
    for (int j = 0; j < 3; ++j) {
        run_constant("power-split", ov, 3, 30.0, grades[j], 60.0, soc_max, NULL);
        run_constant("power-split", ov, 3, 30.0, grades[j], 60.0, soc_max, "ecms");
    }
}

/*
** The parallel car's electric launch up a grade it can barely take (found
** by the property test): the converter slips, the motor's speed follows the
** pump torque, so where the store's limit cuts the torque the motor's draw
** is checked again at the new speed (before: 2.7 kW beyond the store's
** limit, "store cannot deliver").
*/
static void parallel_launch_on_a_climb(void **state)
{
    (void)state;
    const hev_override ov[] = {{"accessory_power_w", "1868"}};
    const double grades[] = {0.5, 0.8, 0.958, 1.2};
    for (int j = 0; j < 4; ++j)
        for (int e = 0; e < 2; ++e) {
            enum { N = 40 };
            double t[N], v[N], g[N];
            for (int i = 0; i < N; ++i) {
                t[i] = i;
                v[i] = i < 20 ? i * 1.1 : 21.2;
                g[i] = grades[j];
            }
            hev_cycle c;
            hev_error err;
            assert_int_equal(hev_cycle_from_arrays(N, t, v, g, "launch", &c, &err), HEV_OK);
            hev_vehicle *veh = NULL;
            assert_int_equal(hev_vehicle_load_with("seed-parallel", ov, 1, &veh, &err), HEV_OK);
            for (int m = 0; m < 2; ++m) {
                hev_sim_options o = hev_sim_options_default();
                o.mode = m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
                o.dt = m ? 0.1 : 1.15165;
                o.ems = e ? "ecms" : "rule";
                o.soc_initial = 0.309;
                hev_results r;
                hev_status s = hev_simulate(veh, &c, &o, &r, &err);
                if (s != HEV_OK)
                    fail_msg("seed-parallel launch on %g rad (%s, %s): %s", grades[j], o.ems,
                             m ? "forward" : "backward", err.message);
                assert_true(r.audit.residual_rel <= AUDIT_REL);
            }
            hev_vehicle_free(veh);
            hev_cycle_free(&c);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(audit_closes_on_grades),
        cmocka_unit_test(stops_on_a_grade_it_cannot_climb),
        cmocka_unit_test(one_step_stop),
        cmocka_unit_test(bev_starting_empty),
        cmocka_unit_test(bev_runs_empty),
        cmocka_unit_test(normal_run_not_depleted),
        cmocka_unit_test(full_store_on_a_descent),
        cmocka_unit_test(parallel_launch_on_a_climb),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
