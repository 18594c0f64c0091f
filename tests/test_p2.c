/*
** test_p2.c - the P2 parallel hybrid (pt_p2.c, docs/p2.md). Independent
** expectations only: the energy audit on three cycles in every mode and
** strategy; electric driving with the clutch open (engine at rest, no fuel)
** and the power chain of such a point; the start's crank time against
** Eq. 3.1's closed form; the engine's and the motor's torque limits at the
** wheels; the shift controller shifting.
*/
#include "hev_sim_test.h"

#include <math.h>

#include "hevsim/powertrain.h"
#include "hevsim/sim.h"

static hev_results run_mode(const hev_vehicle *veh, const hev_cycle *c, hev_sim_mode mode,
                            const char *ems, double dt)
{
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false; /* one run: nothing here needs the balanced figure */
    o.mode = mode;
    o.dt = dt;
    o.ems = ems;
    hev_results r;
    hev_error err;
    if (hev_simulate(veh, c, &o, &r, &err) != HEV_OK)
        fail_msg("%s on %s (%s, mode %d): %s", veh->name, c->name, ems ? ems : "own", (int)mode,
                 err.message);
    return r;
}

/* The shipped car with a torque converter instead of the launch clutch
** (the generic converter file), through the override API. */
static hev_vehicle *p2_with_converter(void)
{
    const hev_override ov = {"torque_converter", "../transmissions/tc_generic.yaml"};
    hev_vehicle *v = NULL;
    hev_error err;
    if (hev_vehicle_load_with("p2", &ov, 1, &v, &err) != HEV_OK)
        fail_msg("p2 with a converter: %s", err.message);
    assert_true(v->has_torque_converter);
    return v;
}

/* The audit closes (HEV_AUDIT_TOL, checked by the run itself and here) on
** UDDS, HWFET and US06 with rule and ECMS backward, forward and dynamic and
** DP backward; the converter variant backward and forward. */
static void test_audit_all_modes(void **state)
{
    (void)state;
    const char *cycles[] = {"udds", "hwfet", "us06"};
    const char *ems[] = {"rule", "ecms"};
    const hev_sim_mode modes[] = {HEV_SIM_BACKWARD, HEV_SIM_FORWARD, HEV_SIM_DYNAMIC};
    const double dts[] = {1.0, 0.1, 0.02};
    hev_vehicle *veh = hev_test_vehicle("p2");
    hev_vehicle *tc = p2_with_converter();
    for (int c = 0; c < 3; ++c) {
        hev_cycle cyc;
        hev_test_cycle(cycles[c], &cyc);
        for (int e = 0; e < 2; ++e)
            for (int m = 0; m < 3; ++m) {
                hev_results r = run_mode(veh, &cyc, modes[m], ems[e], dts[m]);
                assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
                assert_true(r.fuel_kg > 0.0);
                if (m < 2) {
                    r = run_mode(tc, &cyc, modes[m], ems[e], dts[m]);
                    assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
                }
            }
        hev_results r = run_mode(veh, &cyc, HEV_SIM_BACKWARD, "dp", 1.0);
        assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
        hev_cycle_free(&cyc);
    }
    hev_vehicle_free(tc);
    hev_vehicle_free(veh);
}

/* A demand at v (m/s) and acceleration a (m/s^2) on the level. */
static hev_demand demand_at(const hev_vehicle *veh, double v, double a)
{
    hev_demand d;
    hev_demand_from_speeds(veh, 0.0, 1.0, v - 0.5 * a, v + 0.5 * a, 0.0, &d);
    return d;
}

static hev_pt_state state_free(void)
{
    hev_pt_state st;
    memset(&st, 0, sizeof st);
    st.soc = 0.6;
    st.p_store_charge_max = st.p_store_discharge_max = 1e6;
    st.v_bus = 270.0;
    st.gear = 1;
    return st;
}

/*
** Electric driving with the clutch open: with the engine off the point has
** the engine at rest and no fuel, the motor alone propels, and its shaft
** power is exactly what reaches the tyres plus the gearbox and final-drive
** losses. On a low-demand trace (a 15 km/h creep, SOC above soc_ev_min)
** the rule keeps the engine off in every sample.
*/
static void test_ev_clutch_open(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("p2");
    hev_pt_state st = state_free();
    const hev_demand d = demand_at(veh, 15.0 / 3.6, 0.3);
    hev_eval ev;
    assert_int_equal(hev_pt_eval(veh, &st, &d, -1.0, &ev), HEV_OK);
    assert_true(ev.feasible);
    assert_false(ev.engine_on);
    assert_true(ev.eng_speed == 0.0 && ev.fuel_kg_s == 0.0 && ev.p_fuel == 0.0);
    assert_int_equal(ev.mode, HEV_MODE_ELECTRIC);
    const double p_shaft = ev.mot_torque * ev.mot_speed;
    assert_true(p_shaft > 0.0);
    assert_close(p_shaft,
                 ev.wheel_force * d.v + ev.loss.transmission + ev.loss.final_drive +
                     ev.loss.converter,
                 1e-9 * p_shaft);
    assert_close(ev.wheel_force, d.wheel_force, 1e-9 * d.wheel_force);
    /* the bus: motor + accessories from the store */
    assert_close(ev.p_batt, -(ev.p_mot_elec + veh->accessory_power), 1e-9);

    enum { N = 181 };
    double t[N], v[N];
    for (int i = 0; i < N; ++i) {
        t[i] = i;
        v[i] = (i < 20 ? i / 20.0 : (i < 160 ? 1.0 : (N - 1 - i) / 20.0)) * 15.0 / 3.6;
    }
    hev_cycle cyc;
    hev_test_trace(N, t, v, "creep", &cyc);
    hev_results r;
    hev_sim *sim = hev_test_sim(veh, &cyc, HEV_SIM_BACKWARD, 1.0, &r);
    hev_sim_series s = hev_sim_get_series(sim);
    int moving = 0;
    for (int j = 0; j < s.n; ++j) {
        assert_true(s.eng_speed[j] == 0.0 && s.fuel_g_s[j] == 0.0);
        moving += s.v[j] > 0.0;
    }
    assert_true(moving > 150);
    assert_true(r.fuel_kg == 0.0 && r.engine_starts == 0);
    hev_sim_free(sim);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

/*
** A start in a dynamic run: the motor turns the crankshaft through the
** slipping disconnect clutch with the constant crank torque tau_s (Eq. 3.1),
** J dw/dt = tau_s - drag(w), J the engine's alone (the motor's rotor is on
** the far side of the slip). So the time to the firing speed lies between
** J w_f / (tau_s - d_lo) and J w_f / (tau_s - d_hi), d_lo / d_hi the drag's
** extremes on (0, w_f]. Each trip starts the engine from rest (the 40 s
** stops outlast the run-down); the starts are counted, and each costs
** crank energy from the bus.
*/
static void test_crank_time_closed_form(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("p2");
    const hev_engine_def *e = &veh->engine;
    const double T = e->t_thermostat;
    double d_lo, d_hi;
    hev_test_crank_drag(e, &d_lo, &d_hi);
    /* the crank torque's documented rule (docs/dynamic.md): Example 3.1's
    ** 50 N*m, or 1.5 x the larger of the breakaway torque and the drag at
    ** the firing speed if that is larger */
    const double drag_fire = hev_engine_cct(e, e->w_fire, T) + hev_engine_access_torque(e, e->w_fire);
    const double tau_s = fmax(50.0, 1.5 * fmax(hev_engine_breakaway_torque(e, T), drag_fire));
    assert_true(d_hi < tau_s);
    hev_cycle sg;
    enum { TRIPS = 3 };
    hev_test_stop_go_cycle(TRIPS, &sg);
    const double dt = 0.01, J = e->inertia;
    hev_results r = run_mode(veh, &sg, HEV_SIM_DYNAMIC, NULL, dt);
    assert_int_equal(r.engine_starts, TRIPS);
    const double t_crank = r.engine_state_s[1] / r.engine_starts;
    print_message("crank torque %.1f N*m, J %.4f, crank %.4f s, bounds %.4f..%.4f s\n", tau_s, J, t_crank, J * e->w_fire / (tau_s - d_lo), J * e->w_fire / (tau_s - d_hi));
    assert_true(t_crank >= J * e->w_fire / (tau_s - d_lo) - dt);
    assert_true(t_crank <= J * e->w_fire / (tau_s - d_hi) + dt);
    /* the crank energy at least the kinetic energy of the shaft at firing */
    assert_true(r.engine_start_energy_j >= TRIPS * 0.5 * J * e->w_fire * e->w_fire);
    assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
    hev_cycle_free(&sg);
    hev_vehicle_free(veh);
}

/*
** The torque limits at the wheels. A demand just below the tyres' limit,
** with the engine at full request, at speeds from 60 to 160 km/h: the
** delivered wheel force is at most what the engine's and the motor's
** maximum torques give through the engaged gear and the final drive,
** (T_e,max(w) + T_m,max(w)) g eta_g i eta_fd / r at w = g i v / r (the
** engine's share 0 above its maximum speed), and where the demand is not
** met at least 99.9 % of it (nothing is held back). Over US06 in every mode,
** every sample's engine and motor torques are within their curves.
*/
static void test_torque_limits_at_wheels(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("p2");
    const hev_driveline_def *dl = &veh->driveline;
    const hev_gearbox_def *gb = &veh->gearbox;
    hev_pt_state st = state_free();
    int short_n = 0;
    for (double kmh = 60.0; kmh <= 160.0; kmh += 20.0) {
        hev_demand d = demand_at(veh, kmh / 3.6, 0.0);
        d.wheel_force = 0.99 * veh->f_traction_flat;
        d.wheel_torque = d.wheel_force * dl->wheel_radius;
        hev_eval ev;
        assert_int_equal(hev_pt_eval(veh, &st, &d, veh->p_engine_max, &ev), HEV_OK);
        assert_false(ev.flags & HEV_PT_TRACTION_LIMIT);
        const int g = ev.gear;
        assert_true(g >= 1 && g <= gb->n_gears);
        const double k = gb->ratio[g - 1] * dl->ratio;
        const double w = k * d.v / dl->wheel_radius;
        const double t_eng = w <= veh->engine.w_max ? hev_engine_max_torque(&veh->engine, w) -
                                                          hev_engine_access_torque(&veh->engine, w)
                                                    : 0.0;
        const double t_max = t_eng + hev_motor_max_torque(&veh->motor, w);
        const double f_max = t_max * k * gb->eta[g - 1] * dl->eff_drive / dl->wheel_radius;
        assert_true(ev.wheel_force <= f_max * (1.0 + 1e-9));
        if (ev.shortfall_force > 0.0) {
            assert_true(ev.wheel_force >= 0.999 * f_max);
            assert_false(ev.feasible);
            ++short_n;
        }
    }
    assert_true(short_n >= 3); /* the powertrain, not the tyres, limits at speed */
    hev_cycle us06;
    hev_test_cycle("us06", &us06);
    const hev_sim_mode modes[] = {HEV_SIM_BACKWARD, HEV_SIM_FORWARD, HEV_SIM_DYNAMIC};
    const double dts[] = {1.0, 0.1, 0.02};
    for (int m = 0; m < 3; ++m) {
        hev_results r;
        hev_sim *sim = hev_test_sim(veh, &us06, modes[m], dts[m], &r);
        hev_sim_series s = hev_sim_get_series(sim);
        for (int j = 0; j < s.n; ++j) {
            const double we = s.eng_speed[j], wm = s.mot_speed[j];
            if (we > 0.0)
                assert_true(s.eng_torque[j] <= hev_engine_max_torque(&veh->engine, we) + 1e-6);
            assert_true(s.mot_torque[j] <= hev_motor_max_torque(&veh->motor, wm) + 1e-6);
            assert_true(-s.mot_torque[j] <= hev_motor_max_regen_torque(&veh->motor, wm) + 1e-6);
        }
        hev_sim_free(sim);
    }
    hev_cycle_free(&us06);
    hev_vehicle_free(veh);
}

/*
** Shifts happen: on UDDS and HWFET the controller uses at least four of the
** six gears, each change counted (a gear used is reached and left, but for
** the last), and a running engine never turns below its idle speed (below
** it the clutch slips with the engine at idle).
*/
static void test_shifts(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("p2");
    const char *cycles[] = {"udds", "hwfet"};
    for (int c = 0; c < 2; ++c) {
        hev_cycle cyc;
        hev_test_cycle(cycles[c], &cyc);
        hev_results r;
        hev_sim *sim = hev_test_sim(veh, &cyc, HEV_SIM_BACKWARD, 1.0, &r);
        hev_sim_series s = hev_sim_get_series(sim);
        int used[HEV_GEARBOX_MAX_GEARS + 1] = {0}, changes = 0, n_used = 0;
        for (int j = 0; j < s.n; ++j) {
            assert_true(s.gear[j] >= 1 && s.gear[j] <= veh->gearbox.n_gears);
            if (s.v[j] > 0.0 && !used[s.gear[j]]++)
                ++n_used;
            if (j > 0 && s.gear[j] != s.gear[j - 1])
                ++changes;
            if (s.eng_speed[j] > 0.0)
                assert_true(s.eng_speed[j] >= veh->engine.w_idle * (1.0 - 1e-9));
        }
        assert_true(n_used >= 4);
        assert_true(r.gear_shifts >= 2 * (n_used - 1));
        assert_true(changes > 0);
        hev_sim_free(sim);
        hev_cycle_free(&cyc);
    }
    hev_vehicle_free(veh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_audit_all_modes),
        cmocka_unit_test(test_ev_clutch_open),
        cmocka_unit_test(test_crank_time_closed_form),
        cmocka_unit_test(test_torque_limits_at_wheels),
        cmocka_unit_test(test_shifts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
