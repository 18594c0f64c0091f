/*
** test_dynamic.c - the dynamic run (HEV_SIM_DYNAMIC, docs/dynamic.md): the
** engine's states in the vehicle loop. Independent expectations only: the
** energy audit, the closed form of a start (Eq. 3.1 with constant starter
** torque), the count of starts of a scripted stop/go, convergence in dt.
*/
#include "hev_sim_test.h"

#include <math.h>

#include "hevsim/sim.h"
#include "hevsim/soc_correct.h"
#include "hevsim/units.h"

static const char *const vehicles[] = {"bev", "conventional", "power-split", "seed-parallel",
                                       "seed-series"};
#define N_VEH (int)(sizeof vehicles / sizeof vehicles[0])

static hev_results run_dynamic(const hev_vehicle *veh, const hev_cycle *c, double dt)
{
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false; /* one run: nothing here needs the balanced figure */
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
            /* 20 ms: the audit is exact at any step (and it halves the time) */
            hev_results r = run_dynamic(veh, &cyc, 0.02);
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
        hev_cycle_free(&cyc);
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
    double d_lo, d_hi;
    hev_test_crank_drag(e, &d_lo, &d_hi);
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
    hev_test_stop_go_cycle(3, &sg);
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
    hev_cycle_free(&sg);
    hev_cycle_free(&udds);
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
    hev_test_stop_go_cycle(N, &cyc);
    hev_vehicle *ps = hev_test_vehicle("power-split");
    hev_results r = run_dynamic(ps, &cyc, 0.01);
    assert_int_equal(r.engine_starts, N);
    hev_vehicle_free(ps);
    hev_vehicle *cv = hev_test_vehicle("conventional");
    r = run_dynamic(cv, &cyc, 0.01);
    assert_int_equal(r.engine_starts, 1);
    assert_true(r.audit.starter_j > 0.0);
    hev_vehicle_free(cv);
    hev_cycle_free(&cyc);
}

/*
** Seed-parallel starts its engine in Table 3.4's 110: the motor cranks
** through the sun, the ring stationary and off the transmission, so while
** it cranks on the move the clutch state is 110 and nothing drives the
** wheels: on the level the vehicle cannot gain speed (road loads only),
** although the trace it follows is accelerating then.
*/
static void test_parallel_crank_110(void **state)
{
    (void)state;
    hev_cycle cyc;
    hev_test_stop_go_cycle(4, &cyc);
    hev_vehicle *veh = hev_test_vehicle("seed-parallel");
    hev_results r;
    hev_sim *sim = hev_test_sim(veh, &cyc, HEV_SIM_DYNAMIC, 0.01, &r);
    const hev_sim_series ser = hev_sim_get_series(sim);
    int moving_cranks = 0;
    for (int k = 1; k < ser.n; ++k) {
        if (ser.engine_state[k] != HEV_ENGINE_CRANKING || !(ser.v[k - 1] > 0.5))
            continue;
        ++moving_cranks;
        assert_int_equal(ser.clutch[k], 110);
        if (ser.v[k] > ser.v[k - 1])
            fail_msg("t = %g s: %.9g -> %.9g m/s while cranking in 110", ser.t[k], ser.v[k - 1],
                     ser.v[k]);
    }
    assert_true(r.engine_starts >= 1);
    assert_true(moving_cranks > 0); /* the cycle does make it crank on the move */
    hev_sim_free(sim);
    hev_vehicle_free(veh);
    hev_cycle_free(&cyc);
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
    hev_cycle_free(&cyc);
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

/*
** The converter's stall (Eqs. 3.65-3.69): the conventional car at rest asked
** for more than it can give (tyres made grippy, mu 3, so that they do not
** decide) gives, in first gear, the turbine torque tau_r(0) eta(0) tau_p of
** the stall speed w_s at which the pump's absorption (w_s / K(0))^2 equals
** the engine's full-load torque less accessories and alternator (solved
** here by bisection), through gear 1 and the final drive.
*/
static void test_converter_stall(void **state)
{
    (void)state;
    const hev_override ov = {"body.tire_friction", "3"};
    hev_vehicle *veh = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_with("conventional", &ov, 1, &veh, &err), HEV_OK);
    const hev_engine_def *e = &veh->engine;
    const hev_tc_def *tc = &veh->torque_converter;
    const double k0 = hev_table1d_eval(&tc->k_factor, 0.0);
    double lo = e->w_idle, hi = e->w_max;
    for (int i = 0; i < 80; ++i) {
        double w = 0.5 * (lo + hi), q = w / k0;
        double avail = hev_engine_max_torque(e, w) - hev_engine_access_torque(e, w) -
                       veh->accessory_power / (veh->alternator_eff * w);
        if (q * q < avail)
            lo = w;
        else
            hi = w;
    }
    const double q = lo / k0, tau_t = hev_table1d_eval(&tc->torque_ratio, 0.0) *
                                      hev_table1d_eval(&tc->eta, 0.0) * q * q;
    const hev_driveline_def *dl = &veh->driveline;
    const double f_expect = tau_t * hev_gearbox_ratio(&veh->gearbox, 1) *
                            hev_gearbox_eta(&veh->gearbox, 1) * dl->ratio * dl->eff_drive /
                            dl->wheel_radius;
    hev_pt_state ps;
    memset(&ps, 0, sizeof ps);
    ps.gear = 1;
    ps.gear_cmd = 1; /* unlocked: tc_lockup false */
    hev_demand d;
    memset(&d, 0, sizeof d);
    d.dt = 0.01;
    d.wheel_force = 1e6;
    d.wheel_torque = d.wheel_force * dl->wheel_radius;
    hev_eval ev;
    assert_int_equal(hev_pt_eval(veh, &ps, &d, 0.0, &ev), HEV_OK);
    assert_int_equal(ev.gear, 1);
    assert_close(ev.eng_speed, lo, 1e-6 * lo);
    assert_close(ev.wheel_force, f_expect, 1e-6 * f_expect);
    hev_vehicle_free(veh);
}

/*
** Coast-down with the rotating inertia (Section 7's m_eff = m + J/r^2): the
** BEV following the closed-form coast-down speed of its own equivalent
** mass, built here from the vehicle data (body mass, wheel and final-drive
** inertia, the motor's rotor through its reduction), asks its powertrain
** for no force: every step's demand is within 1e-5 of the road load it
** balances (0.1 s trace samples and steps: the chord of the curve is exact
** to that order).
*/
static void test_coastdown_rotating_inertia(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("bev");
    const hev_driveline_def *dl = &veh->driveline;
    const double k = veh->motor_ratio * dl->ratio;
    const double j = dl->wheel_inertia + dl->shaft_inertia * dl->ratio * dl->ratio +
                     veh->motor.inertia * k * k;
    const double m = veh->body.mass * (1.0 + veh->body.rotating_mass_factor) +
                     j / (dl->wheel_radius * dl->wheel_radius);
    enum { N = 601 }; /* 60 s in 0.1 s samples */
    double t[N], v[N];
    for (int i = 0; i < N; ++i) {
        t[i] = 0.1 * i;
        v[i] = hev_body_coastdown_speed(&veh->body, m, 30.0, t[i]);
    }
    hev_cycle c;
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(N, t, v, NULL, "coast", &c, &err), HEV_OK);
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false; /* one run: nothing here needs the balanced figure */
    o.dt = 0.1; /* the trace's own samples */
    hev_sim *sim = NULL;
    hev_results r;
    assert_int_equal(hev_sim_create(veh, &c, &o, &sim, &err), HEV_OK);
    assert_int_equal(hev_sim_run(sim, &r, &err), HEV_OK);
    hev_sim_series s = hev_sim_get_series(sim);
    double worst = 0.0;
    for (int i = 1; i < s.n; ++i) {
        double road = hev_body_road_force(&veh->body, s.v[i], 0.0);
        worst = fmax(worst, fabs(s.wheel_force[i]) / road);
    }
    print_message("coast-down: largest demand %.2e of the road load\n", worst);
    assert_true(worst < 1e-5); /* a 1 % error in the rotating mass would show as 1e-2 */
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/*
** The seed-parallel motor's rotor in the equations of motion: in 011 the
** clutches tie the sun to the ring, so an electric launch spins the rotor
** with the wheels (-(N_R/N_S) times the converter's input, Eq. 3.50). On
** every step in one gear, converter locked, electric and propelling, the
** demand's force beyond road load and m_eff a does the work that raises the
** kinetic energy of what the gear ties to the wheels: the motor's rotor and
** the converter, 1/2 J w^2 at the series' own motor and turbine speeds.
** Without the rotor it fails: the demand carries only the converter's
** share, J_tc / (J_tc + (N_R/N_S)^2 J_mot) of that work.
*/
static void test_parallel_rotor_mass(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("seed-parallel");
    enum { N = 3 };
    const double t[N] = {0.0, 40.0, 60.0};
    const double v[N] = {0.0, 45.0 * HEV_KMH_TO_MPS, 45.0 * HEV_KMH_TO_MPS};
    hev_cycle c;
    hev_test_trace(N, t, v, "ev-launch", &c);
    hev_results r;
    hev_sim *sim = hev_test_sim(veh, &c, HEV_SIM_BACKWARD, 1.0, &r);
    hev_sim_series s = hev_sim_get_series(sim);
    const double j_m = veh->motor.inertia, j_t = veh->torque_converter.j_tc;
    int used = 0;
    double worst = 0.0;
    for (int i = 1; i < s.n; ++i) {
        const bool locked = s.pump_speed[i] == s.turbine_speed[i] &&
                            s.pump_speed[i - 1] == s.turbine_speed[i - 1];
        if (s.gear[i] != s.gear[i - 1] || !locked || s.clutch[i] != 11 ||
            s.clutch[i - 1] != 11 || !(s.wheel_force[i] > 0.0) || s.v[i] <= s.v[i - 1])
            continue;
        const double dt = s.t[i] - s.t[i - 1], vm = 0.5 * (s.v[i] + s.v[i - 1]);
        const double a = (s.v[i] - s.v[i - 1]) / dt;
        const double extra = s.wheel_force[i] - hev_body_road_force(&veh->body, vm, 0.0) -
                             veh->m_eff * a;
        /* the series' speeds are the step's, at its mean speed vm: the
        ** rotors' speeds at its ends scale with the vehicle's in one gear */
        const double km = s.mot_speed[i] / vm, kt = s.turbine_speed[i] / vm;
        const double dv2 = s.v[i] * s.v[i] - s.v[i - 1] * s.v[i - 1];
        const double de = 0.5 * (j_m * km * km + j_t * kt * kt) * dv2;
        worst = fmax(worst, fabs(extra * vm * dt - de) / de);
        ++used;
    }
    print_message("rotor mass: %d steps, largest error %.2e of the rotating energy\n", used,
                  worst);
    assert_true(used >= 10);
    assert_true(worst < 1e-9);
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/* Seed-parallel dynamic runs: the motor's rotor speed per step, its clutch
** modes and gears (series of a run the caller frees). */
static hev_sim *parallel_dynamic(const hev_cycle *c, double dt, hev_results *r,
                                 hev_vehicle **veh)
{
    *veh = hev_test_vehicle("seed-parallel");
    return hev_test_sim(*veh, c, HEV_SIM_DYNAMIC, dt, r);
}

/*
** A clutch mode change moves the seed-parallel motor's rotor only as fast
** as its torque allows: over a dynamic UDDS, wherever the clutch state
** changes or the motor synchronises (state 1) in one gear, the rotor's
** speed moves by at most the motor's peak torque over one step, J w' <=
** tau_peak (with 5 % for the ring's own acceleration in the step). Before
** the rotor was a state, the speed jumped to each mode's at once: by up to
** 10 000 rpm in a step. And every recorded motor torque (the mode's, the
** rotor's inertia torque on top, a synchronisation's) stays within the
** motor's envelope at its recorded speed, regenerating or motoring, wherever
** that speed is within the motor's range.
*/
static void test_parallel_rotor_no_jump(void **state)
{
    (void)state;
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_results r;
    hev_vehicle *veh;
    const double dt = 0.01;
    hev_sim *sim = parallel_dynamic(&c, dt, &r, &veh);
    hev_sim_series s = hev_sim_get_series(sim);
    const double reach = hev_motor_max_torque(&veh->motor, 0.0) * dt / veh->motor.inertia;
    double worst = 0.0;
    int changes = 0;
    for (int i = 1; i < s.n; ++i) {
        if (s.gear[i] != s.gear[i - 1] || (s.clutch[i] == s.clutch[i - 1] && s.clutch[i] != 1))
            continue;
        ++changes;
        worst = fmax(worst, fabs(s.mot_speed[i] - s.mot_speed[i - 1]));
    }
    const hev_motor_def *m = &veh->motor;
    double over = 0.0;
    for (int i = 1; i < s.n; ++i) {
        const double w = s.mot_speed[i], tq = s.mot_torque[i];
        if (fabs(w) > m->max_speed)
            continue;
        const double lim =
            tq * w < 0.0 ? hev_motor_max_regen_torque(m, w) : hev_motor_max_torque(m, w);
        over = fmax(over, fabs(tq) - lim);
    }
    print_message("rotor: %d steps of mode changes, largest move %.1f rad/s, reach %.1f rad/s, "
                  "%d syncs, %.2f s; torque beyond the envelope %.3g N*m\n", changes, worst, reach,
                  r.motor_syncs, r.motor_sync_s, over);
    assert_true(over <= 1e-9 * hev_motor_max_torque(m, 0.0));
    assert_true(changes > 100);
    assert_true(r.motor_syncs > 0);
    assert_true(worst <= 1.05 * reach);
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/*
** A shift's torque dip (Eq. 3.83's shift time; the gearbox passes nothing at
** mid-shift) with the engine in 111 keeps the engine engaged: no
** synchronisation leaves 111 and comes back to it without a change of mode.
** Before, the sign of round-off in the zero demand at mid-shift declutched the
** engine to idle, and the motor took its rotor to 011's speed and back at its
** torque limit: 94 such round trips on a dynamic UDDS, each about +-57 kW at
** the store. The run must pass shifts in 111 for the check to bite.
*/
static void test_parallel_shift_dip_engaged(void **state)
{
    (void)state;
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_results r;
    hev_vehicle *veh;
    hev_sim *sim = parallel_dynamic(&c, 0.01, &r, &veh);
    hev_sim_series s = hev_sim_get_series(sim);
    int shifts = 0, trips = 0, from = 0;
    for (int i = 1; i < s.n; ++i) {
        if (s.gear[i] != s.gear[i - 1] && s.clutch[i] == 111 && s.clutch[i - 1] == 111)
            ++shifts;
        if (s.clutch[i] == 1 && s.clutch[i - 1] != 1)
            from = s.clutch[i - 1]; /* a synchronisation begins */
        else if (s.clutch[i] != 1 && s.clutch[i - 1] == 1 && from == 111 && s.clutch[i] == 111)
            ++trips;
    }
    print_message("%d shifts in 111, %d synchronisations out of 111 and back (%d in all)\n",
                  shifts, trips, r.motor_syncs);
    assert_true(shifts >= 20);
    assert_int_equal(trips, 0);
    assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/*
** A start on the move: the crank in 110 needs the rotor at rest, so the
** motor first brings it from EV's -(N_R/N_S) w_ring to 0 at its regenerating
** limit min(tau_peak, P/w) (Fig. 3.16's envelope), the clutches open. The
** time of that synchronisation, counted in 1 ms steps, is its closed form
** J (w0^2 - w_c^2)/(2P) + J w_c/tau_peak from above the corner speed w_c =
** P/tau_peak (J |w0|/tau_peak below it) within 1 % + 2 steps.
*/
static void test_parallel_rotor_sync_time(void **state)
{
    (void)state;
    hev_cycle c;
    hev_test_stop_go_cycle(1, &c);
    hev_results r;
    hev_vehicle *veh;
    const double dt = 0.001;
    hev_sim *sim = parallel_dynamic(&c, dt, &r, &veh);
    hev_sim_series s = hev_sim_get_series(sim);
    int k = 1;
    while (k < s.n && !(s.clutch[k] == 1 && s.clutch[k - 1] == 11))
        ++k;
    assert_true(k < s.n);
    int n = 0;
    while (k + n < s.n && s.clutch[k + n] == 1)
        ++n;
    assert_true(k + n < s.n);
    assert_int_equal(s.clutch[k + n], 110); /* it synchronised for the crank */
    const hev_motor_def *m = &veh->motor;
    const double J = m->inertia, w0 = fabs(s.mot_speed[k - 1]);
    const double tp = hev_motor_max_regen_torque(m, 0.0);
    const double P = hev_motor_max_regen_torque(m, m->max_speed) * m->max_speed;
    const double wc = P / tp;
    const double t_cf = w0 > wc ? J * (w0 * w0 - wc * wc) / (2.0 * P) + J * wc / tp : J * w0 / tp;
    print_message("sync for the crank from %.1f rad/s: %d steps (%.4f s), closed form %.4f s\n",
                  w0, n, n * dt, t_cf);
    assert_true(fabs(n * dt - t_cf) <= 0.01 * t_cf + 2.0 * dt);
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/*
** Shift sequence on a slow ramp (light load): up 0 -> 120 km/h and back
** over 10 min each, every gear passed once up and once down. Up-shifts
** k -> k+1 come where gear k+1 turns the gearbox input at the schedule's
** w_up_min (Eq. 3.81 as used, shift.h; converter locked there: within 2 %,
** the ramp's 1 s steps); down-shifts k+1 -> k where gear k+1's input-speed
** estimate falls to w_dn_min (Eq. 3.82), which the converter's slip below
** its lock-up speed raises above the kinematic w_out g (Eq. 3.78): at the
** kinematic speed or below it by the slip (the generic converter at light
** load near its coupling point: up to 15 %), never above. The hysteresis
** width is then at least w_up_min / w_dn_min.
*/
static void test_shift_ramp_hysteresis(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("conventional");
    enum { N = 4 };
    const double t[N] = {0.0, 600.0, 660.0, 1260.0};
    const double v[N] = {0.0, 120.0 / 3.6, 120.0 / 3.6, 0.0};
    hev_cycle c;
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(N, t, v, NULL, "ramp", &c, &err), HEV_OK);
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false; /* one run: nothing here needs the balanced figure */
    hev_sim *sim = NULL;
    hev_results r;
    assert_int_equal(hev_sim_create(veh, &c, &o, &sim, &err), HEV_OK);
    assert_int_equal(hev_sim_run(sim, &r, &err), HEV_OK);
    hev_sim_series s = hev_sim_get_series(sim);
    double v_up[8] = {0}, v_dn[8] = {0};
    int n_up = 0, n_dn = 0;
    for (int i = 1; i < s.n; ++i) {
        const int a = s.gear[i - 1], b = s.gear[i];
        if (b == a + 1 && a >= 1 && a < 8) {
            v_up[a] = s.v[i];
            ++n_up;
        } else if (b == a - 1 && b >= 1 && b < 8) {
            v_dn[b] = s.v[i];
            ++n_dn;
        }
    }
    const int ng = veh->gearbox.n_gears;
    assert_int_equal(n_up, ng - 1);
    assert_int_equal(n_dn, ng - 1);
    const hev_driveline_def *dl = &veh->driveline;
    const double ratio = veh->shift.w_up_min / veh->shift.w_dn_min;
    for (int k = 1; k < ng; ++k) {
        const double per = dl->wheel_radius / (hev_gearbox_ratio(&veh->gearbox, k + 1) * dl->ratio);
        const double up = veh->shift.w_up_min * per, dn = veh->shift.w_dn_min * per;
        assert_close(v_up[k], up, 0.02 * up);
        assert_true(v_dn[k] <= dn * 1.005 && v_dn[k] >= 0.85 * dn);
        assert_true(v_up[k] / v_dn[k] >= ratio * 0.98);
    }
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/*
** Coasting and braking the conventional car's engine idles and its
** converter runs in overrun (the turbine faster than the pump): the gear
** then follows the gearbox input, the turbine's speed w_out g (shift.c,
** hev_shift_input_speed). A down-shift k -> k-1 while coasting comes only
** once gear k's turbine speed has fallen to w_dn_min, so right after it the
** turbine turns at most w_dn_min g_{k-1}/g_k. On a braking ramp from
** 60 km/h to rest at 1 m/s^2, backward (1 s) and dynamic (10 ms). (With the
** pump's idle speed as the input, every gear read as lugging and the car
** cascaded to first: 3970 rpm at 34 km/h on UDDS.)
*/
static void test_coast_downshifts(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("conventional");
    enum { N = 5 };
    const double v60 = 60.0 * HEV_KMH_TO_MPS, t_brake = v60 / 1.0; /* 1 m/s^2 */
    const double t[N] = {0.0, 20.0, 40.0, 40.0 + t_brake, 60.0 + t_brake};
    const double v[N] = {0.0, v60, v60, 0.0, 0.0};
    hev_cycle c;
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(N, t, v, NULL, "brake-60", &c, &err), HEV_OK);
    const hev_shift_def *sh = &veh->shift;
    for (int m = 0; m < 2; ++m) {
        hev_results r;
        hev_sim *sim =
            hev_test_sim(veh, &c, m ? HEV_SIM_DYNAMIC : HEV_SIM_BACKWARD, m ? 0.01 : 1.0, &r);
        hev_sim_series s = hev_sim_get_series(sim);
        int coast_dn = 0;
        for (int i = 1; i < s.n; ++i) {
            const int a = s.gear[i - 1], b = s.gear[i];
            if (s.t[i] <= 40.0 || b != a - 1 || !(s.v[i] > 0.1))
                continue;
            ++coast_dn;
            const double lim = sh->w_dn_min * sh->ratio[b - 1] / sh->ratio[a - 1];
            if (!(s.turbine_speed[i] <= 1.01 * lim))
                fail_msg("%s: %d -> %d at %.1f km/h with the turbine at %.0f rpm (at most %.0f)",
                         m ? "dynamic" : "backward", a, b, s.v[i] * HEV_MPS_TO_KMH,
                         s.turbine_speed[i] * HEV_RADS_TO_RPM, lim * HEV_RADS_TO_RPM);
        }
        assert_true(coast_dn >= 1); /* it does shift down on the way */
        assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
        hev_sim_free(sim);
    }
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/*
** A store at its SOC floor can give nothing, so it cannot crank an engine its
** machines start (power split, series, seed-parallel, P2): the run goes on
** without error (the crank is limited to what the store can give: none), the
** engine never runs (no fuel), the vehicle stays at rest (no traction either),
** and the SOC never goes below the floor.
*/
static void test_store_floor_no_crank(void **state)
{
    (void)state;
    static const char *const names[] = {"power-split", "seed-series", "seed-parallel", "p2"};
    hev_cycle cyc;
    hev_test_stop_go_cycle(1, &cyc);
    for (int i = 0; i < 4; ++i) {
        hev_vehicle *veh = hev_test_vehicle(names[i]);
        assert_int_equal(veh->store.kind, HEV_STORE_BATTERY);
        const double floor = veh->store.def.battery.soc_min;
        hev_sim_options o = hev_sim_options_default();
        o.soc_balance = false;
        o.mode = HEV_SIM_DYNAMIC;
        o.dt = 0.01;
        o.soc_initial = floor;
        hev_results r;
        hev_error err;
        if (hev_simulate(veh, &cyc, &o, &r, &err) != HEV_OK)
            fail_msg("%s from SOC %g: %s", names[i], floor, err.message);
        assert_true(r.fuel_kg == 0.0);
        assert_true(r.distance_m < 1e-9);
        assert_true(r.soc_min >= floor - 1e-12);
        assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
        hev_vehicle_free(veh);
    }
    hev_cycle_free(&cyc);
}

/*
** A heavy power-split car with a small engine and a small pack on US06 (a
** design-study corner): at the pack's floor MG1 would motor (the engine
** slow on its line at high ring speed) with MG2 unable to feed it, so the
** step is taken with the engine off instead. Backward and dynamic runs end,
** with the trace missed, the audit closed and the SOC never below the
** battery's floor (before: "store refuses ... (internal error)").
*/
static void test_underpowered_store_floor(void **state)
{
    (void)state;
    const hev_override ov[] = {{"body.mass_kg", "3095.871966"},
                               {"scale.engine_power_kw", "34.00623965"},
                               {"scale.motor_power_kw", "187.3504049"},
                               {"scale.cells_series", "43"}};
    hev_vehicle *veh = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_with("power-split", ov, 4, &veh, &err), HEV_OK);
    hev_cycle cyc;
    hev_test_cycle("us06", &cyc);
    for (int m = 0; m < 2; ++m) {
        hev_sim_options o = hev_sim_options_default();
        o.soc_balance = false;
        o.mode = m ? HEV_SIM_DYNAMIC : HEV_SIM_BACKWARD;
        o.dt = m ? 0.01 : 1.0;
        o.ems = "ecms";
        hev_results r;
        if (hev_simulate(veh, &cyc, &o, &r, &err) != HEV_OK)
            fail_msg("%s: %s", m ? "dynamic" : "backward", err.message);
        assert_true(r.trace_miss);
        assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
        assert_true(r.soc_min >= veh->store.def.battery.soc_min - 1e-12);
    }
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

/*
** The generator turns with the engine: MG1 by Willis' relation with the
** ring, w_g = ((N_S + N_R) w_e - N_R w_r) / N_S, w_r = w_MG2 / k_MG2
** (Eq. 3.50), written out here; the series generator by its gear. A
** dynamic UDDS puts the engine off the operating line's speed whenever it
** runs down, spins down after a stop or runs up to idle (before: 15 % of
** the power split's running samples were off by up to 4 700 rpm). Only
** steps where the store cannot take the generator's point may keep the
** line's speed: at most 0.5 % of the samples, and then within 300 rpm.
*/
static void check_generator_kinematics(const char *name)
{
    hev_vehicle *veh = hev_test_vehicle(name);
    hev_cycle cyc;
    hev_test_cycle("udds", &cyc);
    hev_results r;
    hev_sim *sim = hev_test_sim(veh, &cyc, HEV_SIM_DYNAMIC, 0.01, &r);
    const hev_sim_series ss = hev_sim_get_series(sim);
    const bool split = veh->arch == HEV_ARCH_POWER_SPLIT;
    const double ns = veh->ecvt.n_sun, nr = veh->ecvt.n_ring;
    int running = 0, off = 0;
    double worst = 0.0;
    for (int j = 0; j < ss.n; ++j) {
        const double we = ss.eng_speed[j];
        if (!(we > 0.0))
            continue;
        const double wg = split ? ((ns + nr) * we - nr * ss.mot_speed[j] / veh->ecvt.mg2_ratio) / ns
                                : veh->gen_ratio * we;
        const double e = fabs(ss.gen_speed[j] - wg);
        ++running;
        if (e > 1e-9 * (fabs(wg) + 100.0)) {
            ++off;
            worst = fmax(worst, e);
        }
    }
    assert_true(running > 10000);
    if (off > 0.005 * running || worst > 300.0 * HEV_RPM_TO_RADS)
        fail_msg("%s: %d of %d running samples off the generator's kinematics, worst %.0f rpm",
                 name, off, running, worst / HEV_RPM_TO_RADS);
    assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
    hev_sim_free(sim);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

static void test_generator_kinematics(void **state)
{
    (void)state;
    check_generator_kinematics("power-split");
    check_generator_kinematics("seed-series");
}

/*
** ECMS's restart hold (docs/energy-management.md): a stop before the
** minimum on time is forced (no candidate with the engine on was
** admissible), and the next start waits at least that on time. In a
** dynamic seed-parallel UDDS an engine started in a launch idles too slowly
** to carry the load in 111 and has to stop; before the hold it was cranked
** again about a second later, every time (381 starts, the drive off the
** wheels in each crank; 294 of 326 such stops fail
** the check below). From the series: a spell from the first step out
** of "off" to the next "off" that is shorter than t_min_on by more than a
** second (the crank may wait 0.05-0.1 s for its synchronisation, which the
** energy manager already counts as on) ends in a forced stop; the next
** crank begins no earlier than t_min_on after it (within a step), unless
** only a start meets the demand: in the half second before it the car drove
** electrically with the motor near its speed limit or at its torque
** envelope.
*/
/* The motor within 10 % of its speed limit or at its torque envelope,
** driving in 011, in a step of the half second before step j (a crank may
** first wait for a synchronisation). 10 %: where the converter unlocks, its
** slip under the demand's torque turns the pump, and the motor with it,
** faster than the step before recorded (7.5 % at the one early restart of a
** dynamic UDDS, whose electric candidate had the motor at its 7 000 rpm);
** without the hold 294 of 326 early restarts are still outside it. */
static bool motor_at_limit(const hev_motor_def *m, const hev_sim_series *ss, int j)
{
    for (int i = j - 1; i >= 0 && ss->t[i] >= ss->t[j] - 0.5; --i) {
        const double w = fabs(ss->mot_speed[i]);
        if (ss->clutch[i] != 11) /* 011 only: a synchronisation runs at the limit too */
            continue;
        if (w >= 0.9 * m->max_speed ||
            fabs(ss->mot_torque[i]) >= (1.0 - 1e-6) * hev_motor_max_torque(m, w))
            return true;
    }
    return false;
}

static void test_ecms_restart_hold(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("seed-parallel");
    hev_cycle cyc;
    hev_test_cycle("udds", &cyc);
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false;
    o.mode = HEV_SIM_DYNAMIC;
    o.dt = 0.01;
    o.ems = "ecms";
    hev_results r;
    hev_sim *sim = hev_test_sim_with(veh, &cyc, &o, &r);
    const hev_sim_series ss = hev_sim_get_series(sim);
    const double t_min_on = veh->ems.t_min_on, dt = o.dt;
    assert_true(t_min_on >= 2.0);
    int forced = 0, early = 0;
    double t_start = -1.0, t_stop = -1.0, worst = INFINITY;
    for (int j = 1; j < ss.n; ++j) {
        const bool was_off = ss.engine_state[j - 1] == 0, off = ss.engine_state[j] == 0;
        if (was_off && !off) {
            if (t_stop >= 0.0) {
                const double wait = ss.t[j] - t_stop;
                if (wait < t_min_on - 1.5 * dt && !motor_at_limit(&veh->motor, &ss, j))
                    ++early;
                worst = fmin(worst, wait);
                t_stop = -1.0;
            }
            t_start = ss.t[j];
        } else if (!was_off && off && t_start >= 0.0) {
            if (ss.t[j] - t_start < t_min_on - 1.0) {
                ++forced;
                t_stop = ss.t[j];
            }
            t_start = -1.0;
        }
    }
    if (forced == 0)
        fail_msg("no forced stop: the hold was not exercised");
    if (early > 0)
        fail_msg("%d of %d forced stops restarted within t_min_on = %g s (shortest wait %.2f s)",
                 early, forced, t_min_on, worst);
    assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
    hev_sim_free(sim);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

/*
** A charge balance never takes a stranded run for a balanced one: from the
** store's SOC floor a dynamic run cannot crank its engine and the car stays
** at rest (test_store_floor_no_crank), so it burns nothing and ends where it
** started. A search window at the floor leaves the balance only such trial
** runs: each is counted as failed (it drives less than 99 % of the nominal
** run's distance), no result is "balanced" at 0 L/100 km (before: the
** iterated figure of ECMS's seed-parallel US06 was 0 from SOC 0.3).
*/
static void test_balance_not_stranded(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("power-split");
    hev_cycle cyc;
    hev_test_stop_go_cycle(2, &cyc);
    const double floor = veh->store.def.battery.soc_min;
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false;
    o.mode = HEV_SIM_DYNAMIC;
    o.dt = 0.01;
    hev_sim *sim = NULL;
    hev_error err;
    assert_int_equal(hev_sim_create(veh, &cyc, &o, &sim, &err), HEV_OK);
    hev_soc_corr_options co = hev_soc_corr_options_default();
    co.soc_lo = floor;
    co.soc_hi = floor + 1e-9;
    hev_soc_corrected c;
    hev_results b;
    const hev_status s = hev_sim_soc_corrected(sim, &co, NULL, &c, &b, &err);
    assert_true(c.failed_runs >= 1);
    assert_int_equal(c.first_failure, HEV_ERR_INFEASIBLE);
    assert_false(c.iter_converged);
    if (s == HEV_OK)
        assert_true(c.fuel_l_per_100km > 0.0);
    hev_sim_free(sim);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_audit_every_vehicle),
        cmocka_unit_test(test_crank_time_closed_form),
        cmocka_unit_test(test_start_count_stop_go),
        cmocka_unit_test(test_parallel_crank_110),
        cmocka_unit_test(test_dt_convergence),
        cmocka_unit_test(test_gradeability_traction),
        cmocka_unit_test(test_converter_stall),
        cmocka_unit_test(test_coastdown_rotating_inertia),
        cmocka_unit_test(test_parallel_rotor_mass),
        cmocka_unit_test(test_parallel_rotor_no_jump),
        cmocka_unit_test(test_parallel_rotor_sync_time),
        cmocka_unit_test(test_parallel_shift_dip_engaged),
        cmocka_unit_test(test_shift_ramp_hysteresis),
        cmocka_unit_test(test_coast_downshifts),
        cmocka_unit_test(test_store_floor_no_crank),
        cmocka_unit_test(test_underpowered_store_floor),
        cmocka_unit_test(test_generator_kinematics),
        cmocka_unit_test(test_ecms_restart_hold),
        cmocka_unit_test(test_balance_not_stranded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
