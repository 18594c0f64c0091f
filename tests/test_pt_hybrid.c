/*
** test_pt_hybrid.c - the power-split (ECVT) and parallel (planetary + TC +
** AT) powertrains: kinematics and torque relations by hand (Eq. 3.50,
** steady torque balance, Table 3.4), power balances per evaluation, a
** lossless limit, converter slip/lock-up from its own curves, no gear
** hunting, audits over cycles, no NaN on any cycle.
*/
#include "hev_sim_test.h"

#include <dirent.h>
#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/hevsim.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

/* Store limits wide open. */
static hev_pt_state open_state(void)
{
    hev_pt_state ps;
    memset(&ps, 0, sizeof ps);
    ps.soc = 0.6;
    ps.p_store_charge_max = 1e6;
    ps.p_store_discharge_max = 1e6;
    ps.v_bus = 300.0;
    ps.gear = 1;
    return ps;
}

/* Sum of every loss of an evaluation, W. */
static double loss_sum(const hev_eval *ev)
{
    const hev_losses *l = &ev->loss;
    return l->engine + l->generator + l->motor + l->transmission + l->converter + l->final_drive +
           l->friction_brake + l->accessory;
}

/* Whole-chain balance of one evaluation: fuel + store = wheels + losses. */
static void check_chain(const hev_demand *d, const hev_eval *ev)
{
    double left = ev->p_fuel - ev->p_batt;
    double right = (ev->wheel_force - ev->brake_force) * d->v + loss_sum(ev);
    double scale = fabs(left) + fabs(right) + fabs(ev->p_fuel) + 1.0;
    assert_close(left, right, 1e-9 * scale);
}

/* ---- power split ------------------------------------------------------------- */

/* Engine held at the operating-line speed for its power while the vehicle
** speed varies; MG1 from Eq. 3.50, MG2 on the ring through its reduction;
** tau_MG1 = -N_S/(N_S+N_R) tau_eng exactly; bus and chain balances. */
static void ps_engine_speed_held(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("power-split");
    hev_pt_state ps = open_state();
    const double ns = veh->ecvt.n_sun, nr = veh->ecvt.n_ring, nt = ns + nr;
    const double p = 15e3;
    /* the operating-line speed, raised where the engine's accessories put
    ** the line's torque above what the shaft can give (w = p/tau_max(w)) */
    double w_op = hev_table1d_eval(&veh->op_line, p);
    for (int i = 0; i < 8; ++i) {
        double tmax = hev_engine_max_torque(&veh->engine, w_op) -
                      hev_engine_access_torque(&veh->engine, w_op);
        if (p / w_op <= tmax)
            break;
        w_op = p / tmax * (1.0 + 1e-9);
    }
    printf("15 kW: operating line %.1f rpm, held at %.1f rpm\n",
           hev_table1d_eval(&veh->op_line, p) / HEV_RPM_TO_RADS, w_op / HEV_RPM_TO_RADS);
    double w_first = -1.0;
    for (double v = 2.0; v <= 30.0; v += 2.0) {
        hev_demand d;
        hev_demand_from_speeds(veh, 0.0, 1.0, v, v, 0.0, &d);
        hev_eval ev;
        assert_int_equal(hev_pt_eval(veh, &ps, &d, p, &ev), HEV_OK);
        double w_r = veh->driveline.ratio * v / veh->driveline.wheel_radius;
        /* the MG1 window does not bind at these speeds (10000 rpm) */
        assert_true((nr * w_r - ns * veh->generator.max_speed) / nt < w_op);
        assert_rel(ev.eng_speed, w_op, 1e-12);
        if (w_first < 0.0)
            w_first = ev.eng_speed;
        assert_rel(ev.eng_speed, w_first, 1e-12);
        assert_rel(ev.eng_speed * ev.eng_torque, p, 1e-9);
        assert_rel(ev.gen_speed, (nt * w_op - nr * w_r) / ns, 1e-9);
        assert_rel(ev.mot_speed, veh->ecvt.mg2_ratio * w_r, 1e-12);
        assert_rel(ev.gen_torque, -ns / nt * ev.eng_torque, 1e-14);
        /* ring torque balance: engine's share + MG2 = what the wheels need */
        double ring = nr / nt * ev.eng_torque + veh->ecvt.mg2_ratio * ev.mot_torque;
        double tw = hev_driveline_torque_from_force(&veh->driveline, d.wheel_force);
        assert_rel(ring, hev_driveline_shaft_torque(&veh->driveline, tw), 1e-9);
        assert_true(ev.feasible);
        double bus = ev.p_gen_elec + ev.p_mot_elec + veh->accessory_power + ev.p_batt;
        assert_close(bus, 0.0, 1e-9 * (fabs(ev.p_gen_elec) + fabs(ev.p_mot_elec) + 1.0));
        check_chain(&d, &ev);
    }
    hev_vehicle_free(veh);
}

/* Bus and chain balances on a sweep of demands x engine requests, incl.
** braking, standstill and the engine off (MG1 free: no torque). */
static void ps_balances_sweep(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("power-split");
    hev_pt_state ps = open_state();
    const double pe[] = {-1.0, 0.0, 3e3, 12e3, 30e3, 60e3};
    const double acc[] = {-2.0, -0.5, 0.0, 0.3, 1.2};
    for (double v = 0.0; v <= 36.0; v += 3.0)
        for (size_t a = 0; a < sizeof acc / sizeof acc[0]; ++a)
            for (size_t k = 0; k < sizeof pe / sizeof pe[0]; ++k) {
                double v1 = v + acc[a];
                if (v1 < 0.0)
                    v1 = 0.0;
                hev_demand d;
                hev_demand_from_speeds(veh, 0.0, 1.0, v, v1, 0.0, &d);
                hev_eval ev;
                assert_int_equal(hev_pt_eval(veh, &ps, &d, pe[k], &ev), HEV_OK);
                double bus = ev.p_gen_elec + ev.p_mot_elec + veh->accessory_power + ev.p_batt;
                assert_close(bus, 0.0,
                             1e-9 * (fabs(ev.p_gen_elec) + fabs(ev.p_mot_elec) + 1.0));
                check_chain(&d, &ev);
                assert_true(fabs(ev.gen_speed) <= veh->generator.max_speed * (1 + 1e-9));
                if (pe[k] < 0.0) {
                    assert_false(ev.engine_on);
                    assert_close(ev.fuel_kg_s, 0.0, 0.0);
                    if (ev.eng_speed == 0.0)
                        assert_close(ev.gen_torque, 0.0, 0.0); /* MG1 spins freely */
                }
                if (d.wheel_force < 0.0 && ev.feasible) /* regen never exceeds demand */
                    assert_true(ev.wheel_force - ev.brake_force <= d.wheel_force + 1e-6);
            }
    hev_vehicle_free(veh);
}

/* MG1 overspeed rule: at 45 m/s the free MG1 would pass -w1max with the
** engine at rest, so the unfuelled engine is spun at the speed holding MG1
** at -w1max; with the engine on (60 m/s), its speed is raised to that
** bound above the operating line. */
static void ps_mg1_overspeed(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("power-split");
    hev_pt_state ps = open_state();
    const double ns = veh->ecvt.n_sun, nr = veh->ecvt.n_ring, nt = ns + nr;
    const double w1 = veh->generator.max_speed;
    const double v = 45.0;
    hev_demand d;
    hev_demand_from_speeds(veh, 0.0, 1.0, v, v, 0.0, &d);
    double w_r = veh->driveline.ratio * v / veh->driveline.wheel_radius;
    assert_true(nr / ns * w_r > w1); /* would overspeed */
    double w_lo = (nr * w_r - ns * w1) / nt;
    hev_eval ev;
    assert_int_equal(hev_pt_eval(veh, &ps, &d, -1.0, &ev), HEV_OK);
    assert_false(ev.engine_on);
    assert_close(ev.fuel_kg_s, 0.0, 0.0);
    assert_rel(ev.eng_speed, w_lo, 1e-12);
    assert_rel(ev.gen_speed, -w1, 1e-9);
    assert_true(ev.eng_torque < 0.0); /* closed-throttle drag */
    assert_rel(ev.loss.engine, -ev.eng_torque * ev.eng_speed, 1e-12);
    check_chain(&d, &ev);
    /* engine on at 60 m/s (beyond MG2's speed: what matters here is MG1) */
    hev_demand_from_speeds(veh, 0.0, 1.0, 60.0, 60.0, 0.0, &d);
    w_r = veh->driveline.ratio * 60.0 / veh->driveline.wheel_radius;
    w_lo = (nr * w_r - ns * w1) / nt;
    assert_int_equal(hev_pt_eval(veh, &ps, &d, 5e3, &ev), HEV_OK);
    assert_true(ev.engine_on);
    assert_true(hev_table1d_eval(&veh->op_line, 5e3) < w_lo);
    assert_rel(ev.eng_speed, w_lo, 1e-12);
    assert_rel(ev.eng_speed * ev.eng_torque, 5e3, 1e-9);
    assert_true(ev.gen_speed >= -w1 * (1.0 + 1e-9));
    check_chain(&d, &ev);
    hev_vehicle_free(veh);
}

/* A motor with efficiency 1 everywhere (map box covering every point). */
static void lossless_motor(hev_motor_def *m)
{
    double x[2] = {1e-9, 1e5}, y[2] = {1e-9, 1e5}, z[4] = {1.0, 1.0, 1.0, 1.0};
    hev_error e;
    assert_int_equal(hev_table2d_init(&m->eff_motor, 2, x, 2, y, z, NULL, HEV_OOR_CLAMP,
                                      HEV_OOR_CLAMP, "eff", &e),
                     HEV_OK);
    m->eff_regen = m->eff_motor;
    assert_int_equal(hev_motor_def_prepare(m, &e), HEV_OK);
}

/* Lossless limit (machines eta = 1, final drive eta = 1, no accessories):
** wheel power + battery (charging) power = engine brake power. */
static void ps_lossless_limit(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("power-split");
    lossless_motor(&veh->generator);
    lossless_motor(&veh->motor);
    veh->driveline.eff_drive = veh->driveline.eff_coast = 1.0;
    veh->accessory_power = 0.0;
    hev_error e;
    assert_int_equal(hev_vehicle_prepare(veh, &e), HEV_OK);
    hev_pt_state ps = open_state();
    const double pe[] = {0.0, 5e3, 20e3, 45e3};
    for (double v = 1.0; v <= 31.0; v += 5.0)
        for (size_t k = 0; k < sizeof pe / sizeof pe[0]; ++k)
            for (double a = -0.4; a <= 1.01; a += 0.7) {
                hev_demand d;
                hev_demand_from_speeds(veh, 0.0, 1.0, v, v + a, 0.0, &d);
                hev_eval ev;
                assert_int_equal(hev_pt_eval(veh, &ps, &d, pe[k], &ev), HEV_OK);
                double p_wheel = ev.wheel_force * d.v;
                assert_close(p_wheel + ev.p_batt, ev.p_engine, 1e-9 * (fabs(ev.p_engine) + 1e3));
                assert_close(ev.loss.generator, 0.0, 1e-9 * 1e3);
                assert_close(ev.loss.motor, 0.0, 1e-9 * 1e3);
            }
    hev_vehicle_free(veh);
}

/* Zero-store request keeps the store nearly idle (linearised: within 10 %
** of the wheel power or 300 W). */
static void ps_zero_store(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("power-split");
    hev_pt_state ps = open_state();
    for (double v = 5.0; v <= 30.0; v += 5.0) {
        hev_demand d;
        hev_demand_from_speeds(veh, 0.0, 1.0, v, v + 0.3, 0.0, &d);
        double p = hev_pt_engine_power_for_zero_store(veh, &ps, &d);
        hev_eval ev;
        assert_int_equal(hev_pt_eval(veh, &ps, &d, p, &ev), HEV_OK);
        assert_true(fabs(ev.p_batt) <= 300.0 + 0.1 * d.wheel_force * d.v);
    }
    hev_vehicle_free(veh);
}

/* A power-split vehicle whose driveline ratio disagrees with its ECVT file
** is rejected, located at the driveline key. */
static void ps_bad_ratio_rejected(void **state)
{
    (void)state;
    const char *text = "kind: vehicle\n"
                       "architecture: power_split\n"
                       "driveline:\n"
                       "  ratio: 3.0\n"
                       "  wheel_radius_m: 0.3\n"
                       "engine: ../engines/prius_2zr_fxe_1p8.yaml\n"
                       "generator: ../motors/prius_mg1.yaml\n"
                       "motor: ../motors/prius_mg2.yaml\n"
                       "ecvt: ../ecvt/prius_like.yaml\n"
                       "store: ../batteries/seed_table33.yaml\n";
    hev_vehicle *veh = NULL;
    hev_error err;
    hev_status s = hev_vehicle_load_string("bad.yaml", text, HEV_DATA_DIR "/vehicles", &veh, &err);
    assert_int_equal(s, HEV_ERR_VALUE);
    assert_null(veh);
    assert_int_equal(err.line, 3); /* the driveline mapping */
    assert_non_null(strstr(err.message, "final_drive_ratio"));
}

/* ---- parallel ---------------------------------------------------------------- */

typedef struct par_geo {
    double ns, nr, nt;
} par_geo;

static par_geo geo(const hev_vehicle *veh)
{
    par_geo g = {veh->planetary.n_sun, veh->planetary.n_ring, 0.0};
    g.nt = g.ns + g.nr;
    return g;
}

/* Turbine (gearbox input) speed of an evaluation, rad/s. */
static double turbine_speed(const hev_vehicle *veh, const hev_eval *ev, const hev_demand *d)
{
    return hev_gearbox_ratio(&veh->gearbox, ev->gear) * veh->driveline.ratio * d->wheel_speed;
}

/* 011 EV and regen at cruise (converter locked): w_mot = -(N_R/N_S) w_tx,
** Table 3.4 signs (motor +, engine 0 / motor -, tx +). */
static void par_mode_011(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("seed-parallel");
    par_geo g = geo(veh);
    hev_pt_state ps = open_state();
    ps.gear = 4;
    ps.gear_time = 100.0;
    hev_demand d;
    hev_demand_from_speeds(veh, 0.0, 1.0, 12.0, 12.3, 0.0, &d); /* EV */
    hev_eval ev;
    assert_int_equal(hev_pt_eval(veh, &ps, &d, -1.0, &ev), HEV_OK);
    double w_tx = turbine_speed(veh, &ev, &d);
    assert_true(w_tx >= veh->shift.w_lock_min); /* locked: pump = turbine */
    assert_rel(ev.mot_speed, -(g.nr / g.ns) * w_tx, 1e-12);
    assert_true(ev.mot_torque * ev.mot_speed > 0.0); /* motor puts power in (+) */
    assert_false(ev.engine_on);
    assert_close(ev.eng_speed, 0.0, 0.0);
    assert_true(ev.feasible);
    check_chain(&d, &ev);
    hev_demand_from_speeds(veh, 0.0, 1.0, 12.0, 11.0, 0.0, &d); /* regen */
    assert_int_equal(hev_pt_eval(veh, &ps, &d, -1.0, &ev), HEV_OK);
    w_tx = turbine_speed(veh, &ev, &d);
    assert_rel(ev.mot_speed, -(g.nr / g.ns) * w_tx, 1e-12);
    assert_true(ev.mot_torque * ev.mot_speed < 0.0); /* motor takes power (-) */
    assert_true(ev.p_batt > 0.0);                    /* and charges */
    check_chain(&d, &ev);
    hev_vehicle_free(veh);
}

/* 111: Eq. 3.50 holds, tau_mot = -N_S/(N_S+N_R) tau_eng (static balance),
** the requested power is delivered; hybrid drive (motor +) below the
** mechanical point, engine drives + motor charges (motor -) above it. 101
** when the store can take nothing: w_eng = N_R/(N_S+N_R) w_tx, motor idle. */
static void par_mode_111_101(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("seed-parallel");
    par_geo g = geo(veh);
    hev_pt_state ps = open_state();
    ps.gear = 4;
    ps.gear_time = 100.0;
    hev_demand d;
    hev_demand_from_speeds(veh, 0.0, 1.0, 15.0, 15.6, 0.0, &d);
    hev_eval ev;
    assert_int_equal(hev_pt_eval(veh, &ps, &d, 10e3, &ev), HEV_OK);
    double w_tx = turbine_speed(veh, &ev, &d);
    assert_true(w_tx >= veh->shift.w_lock_min);
    double p_tx = d.wheel_force * d.v; /* for the sign only */
    double w_mech = g.nr / g.nt * w_tx;
    for (int k = 0; k < 2; ++k) {
        double p = k == 0 ? 0.6 * p_tx : 1.8 * p_tx; /* below / above the wheel power */
        assert_int_equal(hev_pt_eval(veh, &ps, &d, p, &ev), HEV_OK);
        assert_true(ev.engine_on);
        assert_close(g.ns * ev.mot_speed + g.nr * w_tx - g.nt * ev.eng_speed, 0.0,
                     1e-9 * g.nt * ev.eng_speed);
        assert_rel(ev.mot_torque, -g.ns / g.nt * ev.eng_torque, 1e-12);
        assert_rel(ev.p_engine, p, 1e-9);
        double p_mot = ev.mot_torque * ev.mot_speed;
        if (k == 0) {
            assert_true(ev.eng_speed < w_mech && p_mot > 0.0); /* hybrid drive: + + - */
            assert_true(ev.p_batt < 0.0);
        } else {
            assert_true(ev.eng_speed > w_mech && p_mot < 0.0); /* engine drives, motor charges */
            assert_true(ev.p_batt > 0.0);
        }
        check_chain(&d, &ev);
    }
    /* store closed (accessories only): 101, sun held */
    ps.p_store_discharge_max = veh->accessory_power;
    ps.p_store_charge_max = 0.0;
    assert_int_equal(hev_pt_eval(veh, &ps, &d, 1.8 * p_tx, &ev), HEV_OK);
    assert_rel(ev.eng_speed, w_mech, 1e-12);
    assert_close(ev.mot_torque, 0.0, 0.0);
    assert_close(ev.p_mot_elec, 0.0, 0.0);
    check_chain(&d, &ev);
    hev_vehicle_free(veh);
}

/* 110 at standstill: w_mot = (N_S+N_R)/N_S w_eng, tau_mot = -N_S/(N_S+N_R)
** tau_eng, engine power into the store (motor -, engine +, tx 0). */
static void par_mode_110(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("seed-parallel");
    par_geo g = geo(veh);
    hev_pt_state ps = open_state();
    hev_demand d;
    hev_demand_from_speeds(veh, 0.0, 1.0, 0.0, 0.0, 0.0, &d);
    hev_eval ev;
    assert_int_equal(hev_pt_eval(veh, &ps, &d, 6e3, &ev), HEV_OK);
    assert_true(ev.engine_on);
    assert_rel(ev.mot_speed, g.nt / g.ns * ev.eng_speed, 1e-12);
    assert_rel(ev.mot_torque, -g.ns / g.nt * ev.eng_torque, 1e-12);
    assert_rel(ev.p_engine, 6e3, 1e-9);
    assert_true(ev.mot_torque * ev.mot_speed < 0.0 && ev.p_batt > 0.0);
    assert_close(ev.wheel_force, 0.0, 0.0);
    check_chain(&d, &ev);
    hev_vehicle_free(veh);
}

/* Converter: slips at launch, on its steady point tau_p = (w_p/K(s))^2 with
** torque ratio tau_t = tau_r(s) tau_p; locked at speed (pump = turbine). */
static void par_converter(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("seed-parallel");
    par_geo g = geo(veh);
    const hev_tc_def *tc = &veh->torque_converter;
    hev_pt_state ps = open_state();
    hev_demand d;
    hev_demand_from_speeds(veh, 0.0, 1.0, 0.0, 1.2, 0.0, &d); /* launch, EV */
    hev_eval ev;
    assert_int_equal(hev_pt_eval(veh, &ps, &d, -1.0, &ev), HEV_OK);
    assert_int_equal(ev.gear, 1);
    double w_t = turbine_speed(veh, &ev, &d);
    double w_p = -ev.mot_speed * g.ns / g.nr;      /* 011: pump from the motor */
    double tau_p = -(g.nr / g.ns) * ev.mot_torque; /* torque into the pump */
    assert_true(w_p > 1.5 * w_t);                  /* slipping */
    double s = w_t / w_p;
    double q = w_p / hev_tc_k_factor(tc, s);
    assert_rel(tau_p, q * q, 1e-6);
    /* the turbine torque it gives carries the demand through gearbox + final drive */
    double tau_t = hev_tc_torque_ratio(tc, s) * tau_p;
    double gr = hev_gearbox_ratio(&veh->gearbox, 1), eta = hev_gearbox_eta(&veh->gearbox, 1);
    double f = tau_t * gr * eta * veh->driveline.ratio * veh->driveline.eff_drive /
               veh->driveline.wheel_radius;
    assert_rel(f, d.wheel_force, 1e-6);
    /* the converter's own audit entry: its slip power */
    assert_rel(ev.loss.converter, tau_p * w_p - tau_t * w_t, 1e-6);
    check_chain(&d, &ev);
    /* at speed: locked */
    ps.gear = 3;
    ps.gear_time = 100.0;
    hev_demand_from_speeds(veh, 0.0, 1.0, 14.0, 14.2, 0.0, &d);
    assert_int_equal(hev_pt_eval(veh, &ps, &d, -1.0, &ev), HEV_OK);
    w_t = turbine_speed(veh, &ev, &d);
    assert_rel(-ev.mot_speed * g.ns / g.nr, w_t, 1e-12);
    hev_vehicle_free(veh);
}

/* ---- over cycles (sim.h) -------------------------------------------------------- */

/* Gears over UDDS never reverse within the minimum time in gear; a
** sensible number of shifts. */
static void par_no_hunting(void **state)
{
    (void)state;
    hev_vehicle *veh = hev_test_vehicle("seed-parallel");
    hev_cycle cyc;
    hev_test_cycle("udds", &cyc);
    hev_sim_options opt = hev_sim_options_default();
    hev_sim *sim = NULL;
    hev_error err;
    assert_int_equal(hev_sim_create(veh, &cyc, &opt, &sim, &err), HEV_OK);
    hev_results res;
    assert_int_equal(hev_sim_run(sim, &res, &err), HEV_OK);
    hev_sim_series s = hev_sim_get_series(sim);
    int shifts = 0, reversals = 0, last_dir = 0;
    double last_t = -1e9;
    for (int i = 1; i < s.n; ++i) {
        if (s.gear[i] == s.gear[i - 1] || s.v[i] <= 0.0)
            continue;
        int dir = s.gear[i] > s.gear[i - 1] ? 1 : -1;
        if (last_dir && dir != last_dir && s.t[i] - last_t < veh->shift.t_min_gear - 1e-9)
            ++reversals;
        ++shifts;
        last_dir = dir;
        last_t = s.t[i];
    }
    printf("seed-parallel UDDS: %d shifts, %d quick reversals\n", shifts, reversals);
    assert_int_equal(reversals, 0);
    assert_true(shifts > 20 && shifts < 400);
    hev_sim_free(sim);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

static void run_audit(const char *vehicle, const char *cycle, hev_sim_mode mode)
{
    hev_vehicle *veh = hev_test_vehicle(vehicle);
    hev_cycle cyc;
    hev_test_cycle(cycle, &cyc);
    hev_sim_options opt = hev_sim_options_default();
    opt.mode = mode;
    if (mode == HEV_SIM_FORWARD)
        opt.dt = 0.1;
    hev_results res;
    hev_error err;
    hev_status st = hev_simulate(veh, &cyc, &opt, &res, &err);
    if (st != HEV_OK)
        fail_msg("%s on %s: %s", vehicle, cycle, err.message);
    assert_true(res.audit.residual_rel < 1e-6);
    assert_false(res.trace_miss);
    assert_finite(res.fuel_l_per_100km);
    assert_true(res.fuel_l_per_100km > 1.0 && res.fuel_l_per_100km < 15.0);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

static void audits_udds_us06(void **state)
{
    (void)state;
    const char *veh[] = {"power-split", "seed-parallel"};
    for (int i = 0; i < 2; ++i) {
        run_audit(veh[i], "udds", HEV_SIM_BACKWARD);
        run_audit(veh[i], "us06", HEV_SIM_BACKWARD);
        run_audit(veh[i], "udds", HEV_SIM_FORWARD);
        run_audit(veh[i], "us06", HEV_SIM_FORWARD);
    }
}

/* Every cycle of ../shared/cycles, both vehicles, backward: finite series,
** audit closing. */
static void no_nan_all_cycles(void **state)
{
    (void)state;
    char dir[1024];
    hev_test_shared("cycles", dir, sizeof dir);
    DIR *dd = opendir(dir);
    assert_non_null(dd);
    const char *vehs[] = {"power-split", "seed-parallel"};
    hev_vehicle *veh[2] = {hev_test_vehicle(vehs[0]), hev_test_vehicle(vehs[1])};
    struct dirent *de;
    int n = 0;
    while ((de = readdir(dd)) != NULL) {
        size_t len = strlen(de->d_name);
        if (len < 5 || strcmp(de->d_name + len - 4, ".csv") != 0)
            continue;
        char name[256];
        snprintf(name, sizeof name, "%.*s", (int)(len - 4), de->d_name);
        hev_cycle cyc;
        hev_test_cycle(name, &cyc);
        for (int k = 0; k < 2; ++k) {
            hev_sim_options opt = hev_sim_options_default();
            hev_sim *sim = NULL;
            hev_error err;
            assert_int_equal(hev_sim_create(veh[k], &cyc, &opt, &sim, &err), HEV_OK);
            hev_results res;
            if (hev_sim_run(sim, &res, &err) != HEV_OK)
                fail_msg("%s on %s: %s", vehs[k], de->d_name, err.message);
            assert_true(res.audit.residual_rel < 1e-6);
            hev_sim_series s = hev_sim_get_series(sim);
            for (int i = 0; i < s.n; ++i) {
                assert_finite(s.p_engine[i]);
                assert_finite(s.mot_torque[i]);
                assert_finite(s.gen_torque[i]);
                assert_finite(s.p_batt[i]);
                assert_finite(s.fuel_g_s[i]);
                assert_finite(s.soc[i]);
            }
            assert_finite(res.fuel_l_per_100km_soc_corrected);
            hev_sim_free(sim);
        }
        hev_cycle_free(&cyc);
        ++n;
    }
    closedir(dd);
    assert_true(n >= 5);
    hev_vehicle_free(veh[0]);
    hev_vehicle_free(veh[1]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ps_engine_speed_held), cmocka_unit_test(ps_balances_sweep),
        cmocka_unit_test(ps_lossless_limit),    cmocka_unit_test(ps_zero_store),
        cmocka_unit_test(ps_mg1_overspeed),
        cmocka_unit_test(ps_bad_ratio_rejected),
        cmocka_unit_test(par_mode_011),         cmocka_unit_test(par_mode_111_101),
        cmocka_unit_test(par_mode_110),         cmocka_unit_test(par_converter),
        cmocka_unit_test(par_no_hunting),       cmocka_unit_test(audits_udds_us06),
        cmocka_unit_test(no_nan_all_cycles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
