/* test_driver.c - the PI driver keeps a model vehicle inside the EPA speed
** band over UDDS; anti-windup bounds the overshoot after long saturation. */
#include "hev_test.h"

#include "hevsim/body.h"
#include "hevsim/brakes.h"
#include "hevsim/cycle.h"
#include "hevsim/driveline.h"
#include "hevsim/driver.h"

/*
** Model vehicle: the default mid-size car of body.h / driveline.h (1600 kg,
** Cd 0.30, A 2.732 m^2, Crr 0.008, r 0.336 m, 4 x 0.815 kg m^2 wheels) with
** a simple tractive-force actuator: full accelerator gives
** min(5000 N, 100 kW / v) at the wheels (a 100 kW car, ~3 m/s^2 at launch),
** full brake 6000 N m / 0.336 m = 17.9 kN.
*/
typedef struct model {
    hev_body_def body;
    hev_driveline_def dl;
    hev_brake_def br;
    double m_eff, f0, p_max, f_brake;
} model;

static model model_car(double f0, double p_max)
{
    model m;
    m.body = hev_body_def_default();
    m.dl = hev_driveline_def_default();
    m.br = hev_brake_def_default();
    m.m_eff = hev_body_equiv_mass(&m.body, hev_driveline_inertia_at_wheels(&m.dl, 0.0),
                                  m.dl.wheel_radius);
    m.f0 = f0;
    m.p_max = p_max;
    m.f_brake = m.br.max_torque / m.dl.wheel_radius;
    return m;
}

static double f_drive_max(const model *m, double v)
{
    double fp = v > 0.1 ? m->p_max / v : m->p_max / 0.1;
    return fp < m->f0 ? fp : m->f0;
}

/* Runs the forward loop over trace c (already at step dt); v_out gets speeds. */
static void run_forward(const model *m, const hev_driver_def *dd, const hev_cycle *c,
                        double dt, int use_ff, double *v_out, double *u_max)
{
    hev_driver_state s;
    hev_driver_reset(&s);
    double v = c->v[0];
    v_out[0] = v;
    *u_max = 0.0;
    for (int k = 0; k + 1 < c->n; ++k) {
        hev_driver_in in;
        in.v_ref = c->v[k];
        in.v_ref_next = c->v[k + 1];
        in.v = v;
        /* model-based feed-forward of the road load at the target speed */
        in.u_ff = use_ff ? hev_body_road_force(&m->body, in.v_ref_next, c->grade[k]) / m->f0 : 0.0;
        hev_driver_out o;
        hev_driver_step(dd, &s, &in, dt, &o);
        assert_true(o.accel >= 0.0 && o.accel <= 1.0);
        assert_true(o.brake >= 0.0 && o.brake <= 1.0);
        assert_true(o.accel == 0.0 || o.brake == 0.0);
        if (fabs(o.u) > *u_max)
            *u_max = fabs(o.u);
        double fd = o.accel * f_drive_max(m, v);
        double fb = o.brake * m->f_brake;
        v = hev_body_step(&m->body, m->m_eff, v, fd, fb, c->grade[k], dt, NULL);
        assert_finite(v);
        v_out[k + 1] = v;
    }
}

static void udds_case(double dt, int use_ff)
{
    char path[1024];
    hev_cycle raw = {0}, c = {0};
    hev_error err;
    assert_int_equal(hev_cycle_read_file(hev_test_shared("cycles/udds.csv", path, sizeof path),
                                         &raw, &err), HEV_OK);
    assert_int_equal(hev_cycle_resample(&raw, dt, &c), HEV_OK);
    model m = model_car(5000.0, 100e3);
    hev_driver_def dd = hev_driver_def_for_vehicle(m.m_eff, m.f0, m.f_brake, dt);
    assert_int_equal(hev_driver_def_validate(&dd, &err), HEV_OK);
    double *v = malloc((size_t)c.n * sizeof *v);
    assert_non_null(v);
    double umax;
    run_forward(&m, &dd, &c, dt, use_ff, v, &umax);
    hev_trace_check tc;
    assert_int_equal(hev_cycle_trace_check(&raw, c.t, v, c.n, &tc), HEV_OK);
    printf("  dt %.2f s, ff %d: %d misses of %d, max shortfall %.3f m/s, max excess %.3f m/s, "
           "distance error %.3f %%\n", dt, use_ff, tc.misses, tc.points, tc.max_shortfall_mps,
           tc.max_excess_mps, 100.0 * tc.distance_error_rel);
    assert_int_equal(tc.misses, 0);
    assert_true(tc.max_shortfall_mps == 0.0);
    assert_true(fabs(tc.distance_error_rel) < 0.005);
    free(v);
    hev_cycle_free(&c);
    hev_cycle_free(&raw);
}

static void test_udds_inside_epa_band_dt01(void **state)
{
    (void)state;
    udds_case(0.1, 1);
}

static void test_udds_inside_epa_band_variants(void **state)
{
    (void)state;
    udds_case(0.1, 0); /* PI + acceleration feed-forward only */
    udds_case(1.0, 1); /* the tuning rule at the 1 s step of the trace */
}

/* A weak car (1000 N) asked for 20 m/s from rest saturates for ~50 s. */
static double overshoot_after_saturation(hev_antiwindup aw, double *t_reach, double *v_end)
{
    double dt = 0.1;
    int n = 1500; /* 150 s */
    model m = model_car(1000.0, 100e3);
    hev_driver_def dd = hev_driver_def_for_vehicle(m.m_eff, m.f0, m.f_brake, dt);
    dd.antiwindup = aw;
    hev_driver_state s;
    hev_driver_reset(&s);
    double v = 0.0, vmax = 0.0;
    *t_reach = -1.0;
    int saturated = 0;
    for (int k = 0; k < n; ++k) {
        hev_driver_in in = {20.0, 20.0, v, 0.0};
        hev_driver_out o;
        hev_driver_step(&dd, &s, &in, dt, &o);
        if (o.accel >= 1.0)
            ++saturated;
        v = hev_body_step(&m.body, m.m_eff, v, o.accel * f_drive_max(&m, v),
                          o.brake * m.f_brake, 0.0, dt, NULL);
        if (v > vmax)
            vmax = v;
        if (*t_reach < 0.0 && v >= 19.9)
            *t_reach = (double)(k + 1) * dt;
    }
    assert_true(saturated * dt > 30.0); /* it really was saturated for long */
    *v_end = v;
    return vmax - 20.0;
}

static void test_antiwindup_bounds_overshoot(void **state)
{
    (void)state;
    double tr, ve;
    double os_clamp = overshoot_after_saturation(HEV_AW_CLAMP, &tr, &ve);
    printf("  clamp:    overshoot %.3f m/s (within 0.1 m/s at %.1f s, v(150 s) %.4f)\n", os_clamp, tr, ve);
    assert_close(ve, 20.0, 0.02); /* and it does get there */
    assert_true(tr > 0.0 && tr < 80.0);
    double os_back = overshoot_after_saturation(HEV_AW_BACKCALC, &tr, &ve);
    printf("  backcalc: overshoot %.3f m/s (within 0.1 m/s at %.1f s, v(150 s) %.4f)\n", os_back, tr, ve);
    assert_close(ve, 20.0, 0.02);
    assert_true(tr > 0.0 && tr < 80.0);
    double os_none = overshoot_after_saturation(HEV_AW_NONE, &tr, &ve);
    printf("  none:     overshoot %.3f m/s (within 0.1 m/s at %.1f s)\n", os_none, tr);
    /* bounded: well inside the 2 mph (0.894 m/s) band */
    assert_true(os_clamp < 0.3);
    assert_true(os_back < 0.3);
    /* and the test can fail: without anti-windup the overshoot is large */
    assert_true(os_none > 2.0);
}

static void test_standstill_and_signs(void **state)
{
    (void)state;
    hev_driver_def dd = hev_driver_def_default();
    hev_driver_state s = {5.0};
    hev_driver_out o;
    hev_driver_in stop = {0.0, 0.0, 0.0, 0.0};
    hev_driver_step(&dd, &s, &stop, 0.1, &o);
    assert_close(o.accel, 0.0, 0.0);
    assert_close(o.brake, dd.stop_brake, 0.0);
    assert_close(s.integral, 0.0, 0.0);
    /* behind the trace: accelerate; ahead: brake */
    hev_driver_in behind = {10.0, 10.0, 9.0, 0.0};
    hev_driver_step(&dd, &s, &behind, 0.1, &o);
    assert_true(o.accel > 0.0 && o.brake == 0.0);
    hev_driver_reset(&s);
    hev_driver_in ahead = {10.0, 10.0, 11.0, 0.0};
    hev_driver_step(&dd, &s, &ahead, 0.1, &o);
    assert_true(o.brake > 0.0 && o.accel == 0.0);
    /* P part alone, hand-computed: u = kp*e + ki*e*dt */
    hev_driver_reset(&s);
    hev_driver_def p = dd;
    p.kff = 0.0;
    hev_driver_in small = {10.0, 10.0, 9.9, 0.0};
    hev_driver_step(&p, &s, &small, 0.1, &o);
    assert_close(o.u, p.kp * 0.1 + p.ki * 0.1 * 0.1, 1e-12);
    hev_error err;
    p.brake_scale = 0.0;
    assert_int_equal(hev_driver_def_validate(&p, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "driver.brake_scale");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_udds_inside_epa_band_dt01),
        cmocka_unit_test(test_udds_inside_epa_band_variants),
        cmocka_unit_test(test_antiwindup_bounds_overshoot),
        cmocka_unit_test(test_standstill_and_signs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
