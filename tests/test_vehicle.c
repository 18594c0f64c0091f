/* test_vehicle.c - vehicle files, powertrain evaluation and the EMS table. */
#include "hev_sim_test.h"

#include <string.h>

#include "hevsim/ems.h"
#include "hevsim/numerics.h"
#include "hevsim/powertrain.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

static void count_fn(const char *name, const char *path, void *ctx)
{
    (void)path;
    int *n = ctx;
    hev_error err;
    hev_vehicle *v = NULL;
    hev_status s = hev_vehicle_load(path, &v, &err);
    if (s != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("shipped vehicle %s does not load: %s", name, buf);
    }
    assert_true(v->m_eff > v->body.mass); /* rotating inertia adds mass */
    hev_vehicle_free(v);
    ++*n;
}

static void shipped_vehicles_load(void **state)
{
    (void)state;
    int n = 0;
    int listed = hev_vehicle_list(count_fn, &n);
    assert_int_equal(listed, n);
    assert_true(n >= 3);
    hev_vehicle *v = hev_test_vehicle("seed-series");
    assert_int_equal(v->arch, HEV_ARCH_SERIES);
    /* the Table 3.3 cells re-arranged 104s2p: pack V_oc at the initial 60 %
    ** SOC = 148.6 V (Table 3.3, 40 cells) / 40 * 104 */
    assert_int_equal(v->store.def.battery.n_series, 104);
    assert_close(hev_store_voltage(&v->store), 148.6 / 40.0 * 104.0, 1e-6);
    /* m_eff = m + J_wheels/r^2 + J_motor*(i_fd)^2/r^2, by hand from the file */
    double r = 0.30, mexp = 1500.0 + (3.2 + 0.035 * 3.5 * 3.5) / (r * r);
    assert_close(v->m_eff, mexp, 1e-9);
    hev_vehicle_free(v);
}

static void expect_error(const char *name, const char *text, int line, int col,
                         const char *key_part)
{
    char path[512];
    hev_test_write(name, text, path, sizeof path);
    hev_error err;
    hev_vehicle *v = NULL;
    hev_status s = hev_vehicle_load(path, &v, &err);
    assert_int_not_equal(s, HEV_OK);
    assert_null(v);
    char buf[1600];
    hev_error_format(&err, buf, sizeof buf);
    if (line > 0 && (err.line != line || err.column != col))
        fail_msg("expected %d:%d, got: %s", line, col, buf);
    if (key_part && !strstr(buf, key_part))
        fail_msg("expected '%s' in: %s", key_part, buf);
    if (line > 0 && !strstr(buf, name))
        fail_msg("expected the file name in: %s", buf);
}

static void bad_files_rejected_with_location(void **state)
{
    (void)state;
    char base[4096];
    /* a typo in a body key: located at the offending value */
    snprintf(base, sizeof base,
             "kind: vehicle\n"
             "architecture: bev\n"
             "body:\n"
             "  mass_kg: 1500\n"
             "  crr: 0.009\n"
             "  cd: 0.3\n"
             "  frontal_aera_m2: 2.2\n"
             "driveline: {ratio: 7, wheel_radius_m: 0.3}\n"
             "motor: %s/data/motors/seed_table32.yaml\n"
             "store: %s/data/batteries/seed_table33.yaml\n",
             HEV_SOURCE_DIR, HEV_SOURCE_DIR);
    expect_error("bad_typo.yaml", base, 7, 20, "unknown key 'frontal_aera_m2'");
    /* a value out of range */
    expect_error("bad_mass.yaml",
                 "kind: vehicle\narchitecture: bev\nbody: {mass_kg: -5, crr: 0.01, cd: 0.3, "
                 "frontal_area_m2: 2}\n",
                 3, 17, "body.mass_kg");
    /* unknown architecture */
    expect_error("bad_arch.yaml", "kind: vehicle\narchitecture: steam\n", 2, 15,
                 "architecture");
    /* a series vehicle without its engine */
    snprintf(base, sizeof base,
             "kind: vehicle\n"
             "architecture: series\n"
             "motor: %s/data/motors/seed_table32.yaml\n"
             "generator: %s/data/motors/seed_table32.yaml\n"
             "store: %s/data/batteries/seed_table33.yaml\n",
             HEV_SOURCE_DIR, HEV_SOURCE_DIR, HEV_SOURCE_DIR);
    expect_error("bad_noengine.yaml", base, 2, 15, "needs 'engine'");
    /* a component file that does not exist */
    expect_error("bad_missing.yaml",
                 "kind: vehicle\narchitecture: bev\nmotor: no_such_motor.yaml\n", 3, 8,
                 "no_such_motor.yaml");
    /* wrong kind of component */
    snprintf(base, sizeof base,
             "kind: vehicle\narchitecture: bev\nmotor: %s/data/batteries/seed_table33.yaml\n",
             HEV_SOURCE_DIR);
    /* ... located at the reference: the vehicle's motor: line (issue 13) */
    expect_error("bad_kind.yaml", base, 3, 8,
                 "motor: " HEV_SOURCE_DIR "/data/batteries/seed_table33.yaml is a file of kind "
                 "'battery'; 'motor' needs kind motor");
}

static hev_pt_state state_of(const hev_vehicle *v, double soc)
{
    hev_store s = v->store;
    if (s.kind == HEV_STORE_BATTERY)
        s.state.battery = hev_battery_state_init(soc, v->temperature);
    hev_pt_state ps;
    memset(&ps, 0, sizeof ps);
    ps.soc = soc;
    hev_store_power_limits(&s, 1.0, &ps.p_store_charge_max, &ps.p_store_discharge_max);
    ps.v_bus = hev_store_voltage(&s);
    ps.gear = 1;
    return ps;
}

/* Series: bus balance exact, motor in its envelope, operating line speed,
** regen bounded by the store, friction takes the rest, eval is pure. */
static void series_eval_physics(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("seed-series");
    hev_pt_state ps = state_of(v, 0.6);
    hev_demand d;
    /* moderate acceleration at 30 km/h, engine at 20 kW */
    hev_demand_from_speeds(v, 0, 1, 8.0, 8.8, 0.0, &d);
    hev_eval a, b;
    assert_int_equal(hev_pt_eval(v, &ps, &d, 20e3, &a), HEV_OK);
    assert_int_equal(hev_pt_eval(v, &ps, &d, 20e3, &b), HEV_OK);
    assert_memory_equal(&a, &b, sizeof a); /* pure */
    assert_true(a.feasible);
    assert_close(a.p_mot_elec + a.p_gen_elec + v->accessory_power + a.p_batt, 0.0, 1e-9);
    assert_close(a.p_engine, 20e3, 1e-6);
    assert_close(a.eng_speed, hev_table1d_eval(&v->op_line, 20e3), 1e-12);
    assert_close(a.gen_speed, v->gen_ratio * a.eng_speed, 1e-12);
    /* wheel force delivered = demand, through fd efficiency by hand */
    double tw = d.wheel_force * v->driveline.wheel_radius;
    assert_close(a.mot_torque, tw / (v->driveline.ratio * v->driveline.eff_drive), 1e-9);
    assert_close(a.wheel_force, d.wheel_force, 1e-9 * d.wheel_force);
    assert_true(a.p_fuel > a.p_engine); /* efficiency below 1 */
    /* a huge demand is clipped to the motor envelope and reported */
    hev_demand_from_speeds(v, 0, 1, 8.0, 14.0, 0.0, &d);
    assert_int_equal(hev_pt_eval(v, &ps, &d, 20e3, &a), HEV_OK);
    assert_false(a.feasible);
    assert_true(a.flags & HEV_PT_SHORTFALL);
    assert_close(a.mot_torque, hev_motor_max_torque(&v->motor, a.mot_speed), 1e-9);
    /* hard braking from 60 km/h: regen within envelope and charge room,
    ** friction brake takes the rest; net force = demand */
    hev_demand_from_speeds(v, 0, 1, 16.7, 12.0, 0.0, &d);
    assert_int_equal(hev_pt_eval(v, &ps, &d, -1.0, &a), HEV_OK);
    assert_true(a.feasible);
    assert_true(a.mot_torque <= 0.0);
    assert_true(-a.mot_torque <= hev_motor_max_regen_torque(&v->motor, a.mot_speed) + 1e-9);
    assert_true(a.p_batt <= ps.p_store_charge_max * (1 + 1e-9));
    assert_true(a.brake_force > 0.0);
    assert_close(a.wheel_force - a.brake_force, d.wheel_force, 1e-6 * fabs(d.wheel_force));
    assert_int_equal(a.mode, HEV_MODE_REGEN);
    /* a tiny charge room forces more friction braking */
    hev_pt_state tight = ps;
    tight.p_store_charge_max = 1000.0;
    hev_eval c;
    assert_int_equal(hev_pt_eval(v, &tight, &d, -1.0, &c), HEV_OK);
    assert_true(c.p_batt <= 1000.0 * (1 + 1e-9));
    assert_true(c.brake_force > a.brake_force);
    /* standstill: no tractive demand, engine off -> only accessories */
    hev_demand_from_speeds(v, 0, 1, 0.0, 0.0, 0.0, &d);
    assert_int_equal(hev_pt_eval(v, &ps, &d, -1.0, &a), HEV_OK);
    assert_close(a.p_batt, -v->accessory_power, 1e-9);
    assert_int_equal(a.mode, HEV_MODE_STANDSTILL);
    hev_vehicle_free(v);
}

static void conventional_eval_physics(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("conventional");
    hev_pt_state ps = state_of(v, 0.0);
    hev_demand d;
    hev_eval a;
    /* at rest: idle fuel, idle speed, accessories through the alternator */
    hev_demand_from_speeds(v, 0, 1, 0.0, 0.0, 0.0, &d);
    assert_int_equal(hev_pt_eval(v, &ps, &d, 0.0, &a), HEV_OK);
    assert_true(a.engine_on);
    assert_close(a.eng_speed, v->engine.w_idle, 1e-12);
    assert_true(a.fuel_kg_s > 0.0);
    assert_close(a.p_engine, v->accessory_power / v->alternator_eff, 1e-6);
    /* cruising at 90 km/h: a gear is chosen, power balance closes */
    ps.gear = 6;
    ps.gear_time = 100;
    hev_demand_from_speeds(v, 0, 1, 25.0, 25.0, 0.0, &d);
    assert_int_equal(hev_pt_eval(v, &ps, &d, 0.0, &a), HEV_OK);
    assert_true(a.feasible);
    assert_true(a.gear >= 5);
    double bal = a.p_fuel - (a.loss.engine + a.loss.accessory + a.loss.transmission +
                             a.loss.converter + a.loss.final_drive) - a.wheel_force * d.v;
    assert_close(bal, 0.0, 1e-6 * a.p_fuel);
    hev_vehicle_free(v);
}

static void bev_eval_and_ems(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("bev");
    hev_pt_state ps = state_of(v, 0.9);
    hev_demand d;
    hev_eval a;
    hev_demand_from_speeds(v, 0, 1, 10.0, 11.0, 0.0, &d);
    assert_int_equal(hev_pt_eval(v, &ps, &d, -1.0, &a), HEV_OK);
    assert_false(a.engine_on);
    assert_close(a.fuel_kg_s, 0.0, 0.0);
    assert_close(a.p_mot_elec + v->accessory_power + a.p_batt, 0.0, 1e-9);
    double pmin, pmax;
    assert_int_equal(hev_pt_engine_power_range(v, &ps, &d, &pmin, &pmax), HEV_OK);
    assert_true(pmin < 0.0 && pmax < 0.0);
    /* EMS table: rule does not support a BEV */
    hev_ems_state es;
    hev_error err;
    assert_int_equal(hev_ems_init(hev_ems_find("rule"), v, &v->ems, NULL, &es, &err),
                     HEV_ERR_MODE);
    assert_int_equal(hev_ems_init(hev_ems_find("electric"), v, &v->ems, NULL, &es, &err),
                     HEV_OK);
    double pe = 0;
    assert_int_equal(hev_ems_decide(v, &v->ems, &es, &ps, &d, &pe), HEV_OK);
    assert_true(pe < 0.0);
    hev_vehicle_free(v);
}

static void ems_thermostat_and_follower(void **state)
{
    (void)state;
    assert_non_null(hev_ems_find("thermostat"));
    assert_non_null(hev_ems_find("power_follower"));
    assert_non_null(hev_ems_find("rule"));
    assert_null(hev_ems_find("no_such_strategy"));
    hev_vehicle *v = hev_test_vehicle("seed-series");
    hev_ems_params p = v->ems;
    p.soc_low = 0.5;
    p.soc_high = 0.7;
    p.t_min_on = 0.0;
    p.p_on = 12e3;
    hev_ems_state es;
    hev_error err;
    assert_int_equal(hev_ems_init(hev_ems_find("thermostat"), v, &p, NULL, &es, &err), HEV_OK);
    hev_demand d;
    hev_demand_from_speeds(v, 0, 1, 10.0, 10.0, 0.0, &d); /* light cruise */
    double soc_seq[] = {0.60, 0.49, 0.55, 0.65, 0.71, 0.65, 0.55};
    int expect_on[] = {0, 1, 1, 1, 0, 0, 0}; /* hysteresis between the thresholds */
    for (int i = 0; i < 7; ++i) {
        hev_pt_state ps = state_of(v, soc_seq[i]);
        double pe;
        assert_int_equal(hev_ems_decide(v, &p, &es, &ps, &d, &pe), HEV_OK);
        if ((pe >= 0.0) != (expect_on[i] != 0))
            fail_msg("step %d soc %.2f: p_engine %g", i, soc_seq[i], pe);
        if (pe >= 0.0)
            assert_close(pe, 12e3, 1e-9);
    }
    /* power follower: demand + SOC feedback, clamped to [p_min, p_max] */
    p.p_min = 5e3;
    p.p_max = 30e3;
    p.k_soc = 100e3;
    p.soc_target = 0.6;
    p.p_on_threshold = -1e6;
    p.p_off_threshold = -1e6;
    assert_int_equal(hev_ems_init(hev_ems_find("power_follower"), v, &p, NULL, &es, &err),
                     HEV_OK);
    hev_pt_state ps = state_of(v, 0.55);
    double pe, pz = hev_pt_engine_power_for_zero_store(v, &ps, &d);
    assert_int_equal(hev_ems_decide(v, &p, &es, &ps, &d, &pe), HEV_OK);
    assert_close(pe, hev_clamp(pz + 100e3 * 0.05, 5e3, 30e3), 1e-6);
    /* zero-store power really keeps the store idle */
    hev_eval ev;
    assert_int_equal(hev_pt_eval(v, &ps, &d, pz, &ev), HEV_OK);
    assert_close(ev.p_batt, 0.0, 0.02 * pz);
    hev_demand_from_speeds(v, 0, 1, 5.0, 9.0, 0.0, &d); /* strong acceleration */
    assert_int_equal(hev_ems_decide(v, &p, &es, &ps, &d, &pe), HEV_OK);
    assert_true(pe <= 30e3);
    hev_vehicle_free(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(shipped_vehicles_load),
        cmocka_unit_test(bad_files_rejected_with_location),
        cmocka_unit_test(series_eval_physics),
        cmocka_unit_test(conventional_eval_physics),
        cmocka_unit_test(bev_eval_and_ems),
        cmocka_unit_test(ems_thermostat_and_follower),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
