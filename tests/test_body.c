/* test_body.c - road load, equivalent mass, coast-down against its closed
** form, driveline torque/speed/power mapping, brake blending. */
#include "hev_test.h"

#include "hevsim/body.h"
#include "hevsim/brakes.h"
#include "hevsim/driveline.h"
#include "hevsim/driver.h"
#include "io/loaders.h"

static const double g0 = 9.80665;

/* A hand-chosen body so that the expected numbers are written out here. */
static hev_body_def test_body(void)
{
    hev_body_def b = hev_body_def_default();
    b.mass = 1500.0;
    b.crr = 0.01;
    b.crr_speed = 0.0;
    b.cd = 0.3;
    b.frontal_area = 2.2;
    b.air_density = 1.2;
    b.rotating_mass_factor = 0.0;
    return b;
}

static void test_road_force_by_hand(void **state)
{
    (void)state;
    hev_body_def b = test_body();
    hev_error err;
    assert_int_equal(hev_body_def_validate(&b, &err), HEV_OK);
    /* standstill, level: m*g*Crr = 1500*9.80665*0.01 */
    assert_close(hev_body_road_force(&b, 0.0, 0.0), 147.09975, 1e-9);
    /* 20 m/s level: + 0.5*1.2*0.3*2.2*400 = 158.4 N */
    assert_close(hev_body_road_force(&b, 20.0, 0.0), 147.09975 + 158.4, 1e-9);
    assert_close(hev_body_aero_force(&b, 20.0), 158.4, 1e-12);
    /* 5 % slope angle: m g (Crr cos + sin) */
    double th = 0.05;
    double f = 1500.0 * g0 * (0.01 * cos(th) + sin(th)) + 158.4;
    assert_close(hev_body_road_force(&b, 20.0, th), f, 1e-9);
    assert_close(hev_body_rolling_force(&b, 20.0, th) + hev_body_grade_force(&b, th) +
                     hev_body_aero_force(&b, 20.0), f, 1e-9);
    /* downhill: grade force negative */
    assert_true(hev_body_grade_force(&b, -0.05) < 0.0);
    /* speed term of Crr */
    b.crr_speed = 1e-4; /* s/m */
    assert_close(hev_body_rolling_force(&b, 30.0, 0.0), 1500.0 * g0 * (0.01 + 0.003), 1e-9);
    /* validation names the field */
    b.cd = -1.0;
    assert_int_equal(hev_body_def_validate(&b, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "body.cd");
}

static void test_equivalent_mass_and_inverse(void **state)
{
    (void)state;
    hev_body_def b = test_body();
    hev_driveline_def d = hev_driveline_def_default();
    d.ratio = 4.0;
    d.wheel_radius = 0.3;
    d.wheel_inertia = 3.0;
    d.shaft_inertia = 0.01;
    /* J at wheels = 3 + (0.01 + 0.2)*16 = 6.36 kg m^2; /0.09 = 70.666.. kg */
    double j = hev_driveline_inertia_at_wheels(&d, 0.2);
    assert_close(j, 6.36, 1e-12);
    double m_eff = hev_body_equiv_mass(&b, j, d.wheel_radius);
    assert_close(m_eff, 1500.0 + 6.36 / 0.09, 1e-9);
    b.rotating_mass_factor = 0.04;
    assert_close(hev_body_equiv_mass(&b, 0.0, 0.3), 1560.0, 1e-9);
    b.rotating_mass_factor = 0.0;
    /* tractive force and its inverse */
    for (double a = -3.0; a <= 3.0; a += 0.75) {
        double f = hev_body_tractive_force(&b, m_eff, 17.0, a, 0.02);
        assert_close(f, hev_body_road_force(&b, 17.0, 0.02) + m_eff * a, 1e-9);
        assert_close(hev_body_accel(&b, m_eff, 17.0, f, 0.02), a, 1e-12);
    }
}

/* Closed form written here independently of the library:
** dv/dt = -(A + C v^2), A = g m Crr / m_eff, C = rho Cd Af / (2 m_eff). */
static double coast_closed(double A, double C, double v0, double t)
{
    double k = sqrt(A * C), phi = atan(v0 * sqrt(C / A));
    if (t >= phi / k)
        return 0.0;
    return sqrt(A / C) * tan(phi - k * t);
}

static void test_coastdown_closed_form(void **state)
{
    (void)state;
    hev_body_def b = test_body();
    double m_eff = 1550.0;
    double A = g0 * b.mass * b.crr / m_eff;
    double C = 0.5 * b.air_density * b.cd * b.frontal_area / m_eff;
    double v0 = 30.0;
    double t_stop = atan(v0 * sqrt(C / A)) / sqrt(A * C);
    /* RK4 on the library's acceleration with zero tractive force */
    double v = v0, h = 0.01;
    for (int k = 0; k < 6000; ++k) {
        double t = (double)(k + 1) * h;
        if (t > t_stop - 1.0)
            break;
        double k1 = hev_body_accel(&b, m_eff, v, 0.0, 0.0);
        double k2 = hev_body_accel(&b, m_eff, v + 0.5 * h * k1, 0.0, 0.0);
        double k3 = hev_body_accel(&b, m_eff, v + 0.5 * h * k2, 0.0, 0.0);
        double k4 = hev_body_accel(&b, m_eff, v + h * k3, 0.0, 0.0);
        v += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
        if ((k + 1) % 1000 == 0)
            assert_close(v, coast_closed(A, C, v0, t), 1e-9);
    }
    /* the library's closed form is the same function */
    for (double t = 0.0; t < t_stop + 10.0; t += 7.3)
        assert_close(hev_body_coastdown_speed(&b, m_eff, v0, t), coast_closed(A, C, v0, t), 1e-12);
    /* hev_body_step (explicit, first order): error at t = 60 s halves with dt */
    double errs[3];
    double dts[3] = {0.2, 0.1, 0.05};
    for (int i = 0; i < 3; ++i) {
        double vv = v0, dist = 0.0;
        int n = (int)lround(60.0 / dts[i]);
        for (int k = 0; k < n; ++k) {
            double dd;
            vv = hev_body_step(&b, m_eff, vv, 0.0, 0.0, 0.0, dts[i], &dd);
            dist += dd;
        }
        errs[i] = fabs(vv - coast_closed(A, C, v0, 60.0));
        printf("  step dt %.2f: v(60 s) error %.3e m/s\n", dts[i], errs[i]);
    }
    assert_true(errs[0] < 0.02);
    assert_close(errs[0] / errs[1], 2.0, 0.2);
    assert_close(errs[1] / errs[2], 2.0, 0.2);
    /* it stops within a step of t_stop and never reverses */
    double vv = v0, h2 = 0.05;
    int k_stop = -1;
    for (int k = 0; k < (int)((t_stop + 60.0) / h2); ++k) {
        vv = hev_body_step(&b, m_eff, vv, 0.0, 0.0, 0.0, h2, NULL);
        assert_true(vv >= 0.0);
        if (vv == 0.0 && k_stop < 0)
            k_stop = k;
    }
    assert_true(k_stop >= 0);
    assert_close((double)(k_stop + 1) * h2, t_stop, 0.2);
    printf("  t_stop closed form %.3f s, stepped %.3f s\n", t_stop, (double)(k_stop + 1) * h2);
    /* braking at standstill holds; a drive force below static resistance does not move it */
    assert_close(hev_body_step(&b, m_eff, 0.0, 100.0, 0.0, 0.0, 0.1, NULL), 0.0, 0.0);
    assert_true(hev_body_step(&b, m_eff, 0.0, 500.0, 0.0, 0.0, 0.1, NULL) > 0.0);
    assert_close(hev_body_step(&b, m_eff, 0.0, 500.0, 1000.0, 0.0, 0.1, NULL), 0.0, 0.0);
}

static void test_driveline_mapping(void **state)
{
    (void)state;
    hev_driveline_def d = hev_driveline_def_default();
    d.ratio = 3.0;
    d.eff_drive = 0.95;
    d.eff_coast = 0.9;
    d.wheel_radius = 0.3;
    hev_error err;
    assert_int_equal(hev_driveline_def_validate(&d, &err), HEV_OK);
    double v = 15.0;
    double ww = hev_driveline_wheel_speed(&d, v), ws = hev_driveline_shaft_speed(&d, v);
    assert_close(ww, 50.0, 1e-12);
    assert_close(ws, 150.0, 1e-12);
    /* driving: shaft power * eff = wheel power */
    double tw = 600.0, ts = hev_driveline_shaft_torque(&d, tw);
    assert_close(ts * ws * 0.95, tw * ww, 1e-9);
    assert_close(hev_driveline_wheel_torque(&d, ts), tw, 1e-12);
    assert_close(hev_driveline_loss(&d, tw, ww), tw * ww * (1.0 / 0.95 - 1.0), 1e-9);
    /* regenerating: wheel power * eff = shaft power (both negative) */
    tw = -600.0;
    ts = hev_driveline_shaft_torque(&d, tw);
    assert_close(ts * ws, tw * ww * 0.9, 1e-9);
    assert_close(hev_driveline_wheel_torque(&d, ts), tw, 1e-12);
    assert_close(hev_driveline_loss(&d, tw, ww), -tw * ww * 0.1, 1e-9);
    assert_close(hev_driveline_force_from_torque(&d, 300.0), 1000.0, 1e-12);
    assert_close(hev_driveline_torque_from_force(&d, 1000.0), 300.0, 1e-12);
    d.eff_drive = 1.2;
    assert_int_equal(hev_driveline_def_validate(&d, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "driveline.eff_drive");
}

static void test_brake_blending(void **state)
{
    (void)state;
    hev_brake_def d = hev_brake_def_default();
    d.max_torque = 3000.0;
    d.regen_fade_speed = 5.0 / 3.6;
    hev_error err;
    assert_int_equal(hev_brake_def_validate(&d, &err), HEV_OK);
    hev_brake_out o;
    /* series: regen first up to its limit */
    hev_brake_in in = {-1000.0, 20.0, 60.0, 600.0};
    hev_brake_blend(&d, &in, &o);
    assert_close(o.regen_torque, -600.0, 1e-12);
    assert_close(o.friction_torque, -400.0, 1e-12);
    assert_close(o.friction_power, 400.0 * 60.0, 1e-9);
    assert_close(o.unmet, 0.0, 0.0);
    /* fade: at 2.5 km/h half the demand may go to regen */
    in.speed = 2.5 / 3.6;
    hev_brake_blend(&d, &in, &o);
    assert_close(o.regen_torque, -500.0, 1e-9);
    assert_close(o.friction_torque, -500.0, 1e-9);
    /* standstill: all friction */
    in.speed = 0.0;
    in.wheel_speed = 0.0;
    hev_brake_blend(&d, &in, &o);
    assert_close(o.regen_torque, 0.0, 0.0);
    assert_close(o.friction_torque, -1000.0, 1e-12);
    assert_close(o.friction_power, 0.0, 0.0);
    /* parallel: fixed share */
    d.rule = HEV_BLEND_PARALLEL;
    d.regen_share = 0.6;
    hev_brake_in p = {-1000.0, 20.0, 60.0, 5000.0};
    hev_brake_blend(&d, &p, &o);
    assert_close(o.regen_torque, -600.0, 1e-9);
    assert_close(o.friction_torque, -400.0, 1e-9);
    /* friction saturated: regen takes the overflow, then unmet */
    p.torque_demand = -6000.0;
    p.regen_max = 2000.0;
    hev_brake_blend(&d, &p, &o);
    assert_close(o.friction_torque, -3000.0, 1e-9);
    assert_close(o.regen_torque, -2000.0, 1e-9);
    assert_close(o.unmet, 1000.0, 1e-9);
    /* every case: regen + friction - unmet = demand; signs */
    for (int r = 0; r < 2; ++r) {
        d.rule = r ? HEV_BLEND_PARALLEL : HEV_BLEND_SERIES;
        for (double dem = -8000.0; dem <= 500.0; dem += 250.0)
            for (double v = 0.0; v < 30.0; v += 0.7) {
                hev_brake_in q = {dem, v, v / 0.3, 1500.0};
                hev_brake_blend(&d, &q, &o);
                double want = dem < 0.0 ? dem : 0.0;
                assert_close(o.regen_torque + o.friction_torque - o.unmet, want, 1e-9);
                assert_true(o.regen_torque <= 0.0 && o.friction_torque <= 0.0);
                assert_true(-o.regen_torque <= 1500.0 + 1e-9);
                assert_true(-o.friction_torque <= d.max_torque + 1e-9);
                assert_close(o.friction_power, -o.friction_torque * v / 0.3, 1e-6);
            }
    }
    assert_close(hev_brake_pedal_torque(&d, 0.5), -1500.0, 1e-12);
    assert_close(hev_brake_pedal_torque(&d, 2.0), -3000.0, 1e-12);
}

/* Inline YAML readers: units scaled, absent keys keep defaults, typos and
** out-of-range values located at file:line:col. */
static void test_yaml_readers(void **state)
{
    (void)state;
    const char *text = "body:\n  mass_kg: 1450\n  cd: 0.27\n"
                       "driveline:\n  ratio: 3.9\n  wheel_radius_m: 0.31\n"
                       "brakes:\n  blending: parallel\n  regen_fade_speed_kmh: 7.2\n"
                       "driver:\n  antiwindup: backcalc\n  kp: 0.2\n";
    hev_cfg c;
    hev_error err;
    hev_error_clear(&err);
    assert_int_equal(hev_cfg_open_string(&c, "veh.yaml", text, &err), HEV_OK);
    hev_node *root = hev_cfg_root(&c);
    hev_body_def b = hev_body_def_default();
    hev_driveline_def d = hev_driveline_def_default();
    hev_brake_def br = hev_brake_def_default();
    hev_driver_def dr = hev_driver_def_default();
    assert_int_equal(hev_body_def_read(&c, hev_cfg_map(&c, root, "body", true), &b), HEV_OK);
    assert_int_equal(hev_driveline_def_read(&c, hev_cfg_map(&c, root, "driveline", true), &d), HEV_OK);
    assert_int_equal(hev_brake_def_read(&c, hev_cfg_map(&c, root, "brakes", true), &br), HEV_OK);
    assert_int_equal(hev_driver_def_read(&c, hev_cfg_map(&c, root, "driver", true), &dr), HEV_OK);
    assert_close(b.mass, 1450.0, 0.0);
    assert_close(b.cd, 0.27, 0.0);
    assert_close(b.crr, hev_body_def_default().crr, 0.0);
    assert_close(d.ratio, 3.9, 0.0);
    assert_close(d.wheel_radius, 0.31, 0.0);
    assert_int_equal(br.rule, HEV_BLEND_PARALLEL);
    assert_close(br.regen_fade_speed, 2.0, 1e-12);
    assert_int_equal(dr.antiwindup, HEV_AW_BACKCALC);
    assert_close(dr.kp, 0.2, 0.0);
    hev_cfg_close(&c);

    const char *bad = "body:\n  mass_kg: 1450\n  cdd: 0.27\n";
    hev_error_clear(&err);
    assert_int_equal(hev_cfg_open_string(&c, "bad.yaml", bad, &err), HEV_OK);
    root = hev_cfg_root(&c);
    b = hev_body_def_default();
    assert_true(hev_body_def_read(&c, hev_cfg_map(&c, root, "body", true), &b) != HEV_OK);
    assert_int_equal(err.line, 3);
    hev_cfg_close(&c);
    const char *bad2 = "driveline:\n  eff_drive: 1.5\n";
    hev_error_clear(&err);
    assert_int_equal(hev_cfg_open_string(&c, "bad2.yaml", bad2, &err), HEV_OK);
    root = hev_cfg_root(&c);
    assert_true(hev_driveline_def_read(&c, hev_cfg_map(&c, root, "driveline", true), &d) != HEV_OK);
    assert_int_equal(err.line, 2);
    char msg[1600];
    hev_error_format(&err, msg, sizeof msg);
    printf("  %s\n", msg);
    hev_cfg_close(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_road_force_by_hand),
        cmocka_unit_test(test_equivalent_mass_and_inverse),
        cmocka_unit_test(test_coastdown_closed_form),
        cmocka_unit_test(test_driveline_mapping),
        cmocka_unit_test(test_brake_blending),
        cmocka_unit_test(test_yaml_readers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
