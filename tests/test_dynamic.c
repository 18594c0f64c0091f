/*
** test_dynamic.c - the dynamic run (HEV_SIM_DYNAMIC, docs/dynamic.md): the
** engine's states in the vehicle loop. Independent expectations only: the
** energy audit, the closed form of a start (Eq. 3.1 with constant starter
** torque), the count of starts of a scripted stop/go, convergence in dt.
*/
#include "hev_sim_test.h"

#include <math.h>

#include "hevsim/sim.h"

static const char *const vehicles[] = {"bev", "conventional", "power-split", "seed-parallel",
                                       "seed-series"};
#define N_VEH (int)(sizeof vehicles / sizeof vehicles[0])

/* N trips to 100 km/h (20 s up, 20 s cruise, 20 s down) with 40 s stops. */
static void stop_go_cycle(int n, hev_cycle *cyc)
{
    enum { PER = 100, NMAX = 10 * PER + 1 };
    double t[NMAX], v[NMAX];
    const int ns = n * PER + 1;
    for (int i = 0; i < ns; ++i) {
        int p = i % PER;
        t[i] = i;
        double vk = p < 20 ? p / 20.0 : p < 40 ? 1.0 : p < 60 ? (60 - p) / 20.0 : 0.0;
        v[i] = vk * 100.0 / 3.6;
    }
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(ns, t, v, NULL, "stop-go", cyc, &err), HEV_OK);
}

static hev_results run_dynamic(const hev_vehicle *veh, const hev_cycle *c, double dt)
{
    hev_sim_options o = hev_sim_options_default();
    o.mode = HEV_SIM_DYNAMIC;
    o.dt = dt;
    hev_results r;
    hev_error err;
    if (hev_simulate(veh, c, &o, &r, &err) != HEV_OK)
        fail_msg("%s on %s: %s", veh->name, c->name, err.message);
    return r;
}

/* The audit closes (HEV_AUDIT_TOL, checked by the run itself) with the new
** terms, and the engine-state times add up to the cycle's duration. */
static void test_audit_every_vehicle(void **state)
{
    (void)state;
    const char *cycles[] = {"udds", "hwfet", "us06"};
    for (int c = 0; c < 3; ++c) {
        hev_cycle cyc;
        hev_test_cycle(cycles[c], &cyc);
        for (int i = 0; i < N_VEH; ++i) {
            hev_vehicle *veh = hev_test_vehicle(vehicles[i]);
            hev_results r = run_dynamic(veh, &cyc, 0.01);
            assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
            if (veh->has_engine) {
                double sum = 0.0;
                for (int k = 0; k < 4; ++k)
                    sum += r.engine_state_s[k];
                assert_close(sum, r.steps * r.dt, 1e-6 * sum);
                assert_true(r.engine_starts >= 1);
                assert_true(r.engine_start_energy_j > 0.0);
            }
            hev_vehicle_free(veh);
        }
    }
}

/*
** A start under constant crank torque (Eq. 3.1): w(t) = (tau_s - drag) t / J
** while the drag (closed-throttle + accessory torque) is constant, so the
** time to the firing speed lies between J w_f / (tau_s - d_lo) and
** J w_f / (tau_s - d_hi), d_lo / d_hi the drag's extremes on (0, w_f]. J is
** the engine's with the machine geared to it (k^2 J_mot). The crank torque
** is the seed's 50 N*m (Example 3.1), the engines' drag well below it.
*/
static void check_crank_time(const char *name, const hev_cycle *cyc, double k, double j_mach)
{
    hev_vehicle *veh = hev_test_vehicle(name);
    const hev_engine_def *e = &veh->engine;
    const double T = e->t_thermostat, tau_s = 50.0;
    double d_lo = INFINITY, d_hi = 0.0;
    for (int i = 1; i <= 200; ++i) {
        double w = e->w_fire * i / 200.0;
        double d = hev_engine_cct(e, w, T) + hev_engine_access_torque(e, w);
        d_lo = fmin(d_lo, d);
        d_hi = fmax(d_hi, d);
    }
    /* the 50 N*m applies (docs/dynamic.md: 1.5 x breakaway or drag, if larger) */
    assert_true(1.5 * fmax(d_hi, hev_engine_breakaway_torque(e, T)) < tau_s);
    const double J = e->inertia + k * k * j_mach, dt = 0.01;
    hev_results r = run_dynamic(veh, cyc, dt);
    const double t_crank = r.engine_state_s[1] / r.engine_starts;
    print_message("%s: %d starts, crank %.4f s, bounds %.4f..%.4f s\n", name, r.engine_starts, t_crank, J * e->w_fire / (tau_s - d_lo), J * e->w_fire / (tau_s - d_hi));
    assert_true(t_crank >= J * e->w_fire / (tau_s - d_lo) - dt);
    assert_true(t_crank <= J * e->w_fire / (tau_s - d_hi) + dt);
    hev_vehicle_free(veh);
}

static void test_crank_time_closed_form(void **state)
{
    (void)state;
    /* each start from rest: the stop-go cycle's stops outlast the run-down
    ** (a restart while the engine still turns needs no cranking) */
    hev_cycle sg, udds;
    stop_go_cycle(3, &sg);
    hev_test_cycle("udds", &udds);
    hev_vehicle *ps = hev_test_vehicle("power-split");
    const double k_ps = (ps->ecvt.n_ring + ps->ecvt.n_sun) / ps->ecvt.n_sun;
    const double j_mg1 = ps->generator.inertia;
    hev_vehicle_free(ps);
    check_crank_time("power-split", &sg, k_ps, j_mg1);
    hev_vehicle *se = hev_test_vehicle("seed-series");
    const double k_se = se->gen_ratio, j_gen = se->generator.inertia;
    hev_vehicle_free(se);
    check_crank_time("seed-series", &udds, k_se, j_gen);
    check_crank_time("conventional", &udds, 1.0, 0.0); /* starter pinion: no inertia */
}

/*
** Scripted stop/go: N trips to 100 km/h (the power-split car's rule needs
** the engine above 60 km/h whatever the SOC) with 40 s stops (it stops the
** engine at rest): exactly N starts, and the conventional car starts once.
*/
static void test_start_count_stop_go(void **state)
{
    (void)state;
    enum { N = 4 };
    hev_cycle cyc;
    stop_go_cycle(N, &cyc);
    hev_vehicle *ps = hev_test_vehicle("power-split");
    hev_results r = run_dynamic(ps, &cyc, 0.01);
    assert_int_equal(r.engine_starts, N);
    hev_vehicle_free(ps);
    hev_vehicle *cv = hev_test_vehicle("conventional");
    r = run_dynamic(cv, &cyc, 0.01);
    assert_int_equal(r.engine_starts, 1);
    assert_true(r.audit.starter_j > 0.0);
    hev_vehicle_free(cv);
}

/* Convergence in dt: the 10 ms -> 5 ms change in fuel is below 0.5 %. */
static void test_dt_convergence(void **state)
{
    (void)state;
    const char *names[] = {"power-split", "conventional", "seed-parallel"};
    hev_cycle cyc;
    hev_test_cycle("udds", &cyc);
    for (int i = 0; i < 3; ++i) {
        hev_vehicle *veh = hev_test_vehicle(names[i]);
        double f10 = run_dynamic(veh, &cyc, 0.01).fuel_l_per_100km;
        double f5 = run_dynamic(veh, &cyc, 0.005).fuel_l_per_100km;
        assert_true(fabs(f10 - f5) < 0.005 * f5);
        hev_vehicle_free(veh);
    }
}

/*
** Traction (body.h): the conventional car (front drive, mu 0.9, 60 % on the
** front axle, h/L = 0.55/2.7) climbs at 50 km/h no steeper than the slope at
** which the tyres' limit mu m g f cos(theta)/(1 + mu h/L) equals gravity,
** rolling and drag (solved here by bisection from the body's own numbers);
** its engine could do more, so the tyres decide it (within 0.5 %).
*/
static void test_gradeability_traction(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("conventional");
    const hev_body_def *b = &veh->body;
    const double v = 50.0 / 3.6, mg = b->mass * 9.80665;
    const double aero = 0.5 * b->air_density * b->cd * b->frontal_area * v * v;
    const double k = b->mu * b->cg_height / b->wheelbase;
    double lo = 0.0, hi = 1.2;
    for (int i = 0; i < 60; ++i) {
        double th = 0.5 * (lo + hi);
        double tyres = b->mu * mg * b->driven_load_share * cos(th) / (1.0 + k);
        double road = mg * (sin(th) + (b->crr + b->crr_speed * v) * cos(th)) + aero;
        if (tyres >= road)
            lo = th;
        else
            hi = th;
    }
    hev_perf p;
    hev_error err;
    assert_int_equal(hev_perf_run(veh, 0.05, v, &p, &err), HEV_OK);
    assert_close(p.gradeability, tan(lo), 0.005 * tan(lo));
    hev_vehicle_free(veh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_audit_every_vehicle),
        cmocka_unit_test(test_crank_time_closed_form),
        cmocka_unit_test(test_start_count_stop_go),
        cmocka_unit_test(test_dt_convergence),
        cmocka_unit_test(test_gradeability_traction),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
