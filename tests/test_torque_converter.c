/* test_torque_converter.c - converter curves, step (Eqs. 3.69-3.73), lock-up, files. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/torque_converter.h"
#include "hevsim/units.h"

static hev_tc_input drive(double w_in, double tau_in)
{
    hev_tc_input in;
    memset(&in, 0, sizeof in);
    in.w_in = w_in;
    in.tau_in = tau_in;
    in.j_in = 0.15;
    return in;
}

/* Stall: s_r -> 0 gives the stall torque ratio 2.0 of the preset file and
** tau_out = 2.0*tau_in; pump torque (N/K)^2 with K = 140 rpm/sqrt(N*m). */
static void stall(void **s)
{
    (void)s;
    hev_tc_def d = hev_tc_def_default();
    assert_close(hev_tc_torque_ratio(&d, 0.0), 2.0, 0.0);
    hev_tc_state st;
    hev_tc_state_init(&st, 0.0);
    double w = 2000.0 * HEV_RPM_TO_RADS;
    hev_tc_input in = drive(w, 180.0);
    hev_tc_output o;
    double dt = 1e-6;
    assert_int_equal(hev_tc_step(&d, &st, &in, dt, &o), HEV_OK);
    assert_int_equal(o.mode, HEV_TC_CONVERTING);
    assert_rel(o.s_r, 150.0 * dt / w, 1e-12); /* slip-rate limited from rest */
    assert_close(o.tau_r, 2.0, 1e-5);
    assert_rel(o.tau_out, o.tau_r * 180.0, 1e-15);
    double k = 140.0 + (140.5 - 140.0) * o.s_r / 0.1; /* table, linear */
    assert_rel(o.tau_pump, (2000.0 / k) * (2000.0 / k), 1e-12);
    assert_rel(o.eta, o.s_r * o.tau_r, 1e-15);
    assert_rel(o.j_out, 0.15 * o.tau_r * o.tau_r + 0.05, 1e-14); /* Eq. 3.71 */
}

static void efficiency_is_sr_times_tr(void **s)
{
    (void)s;
    hev_tc_def d = hev_tc_def_default();
    double w = 2500.0 * HEV_RPM_TO_RADS, dt = 0.01;
    /* s_r = 0.5 exactly: previous turbine speed 0.5*w - k_w*dt */
    hev_tc_state st;
    hev_tc_state_init(&st, 0.5 * w - 150.0 * dt);
    hev_tc_input in = drive(w, 120.0);
    hev_tc_output o;
    assert_int_equal(hev_tc_step(&d, &st, &in, dt, &o), HEV_OK);
    assert_rel(o.s_r, 0.5, 1e-13);
    assert_rel(o.tau_r, 1.425, 1e-12);                 /* file: 1.425 at 0.5 */
    assert_rel(o.eta, 0.5 * 1.425, 1e-12);
    assert_rel(o.w_out * o.tau_out, o.eta * w * 120.0, 1e-12);
    assert_rel(o.p_loss, w * 120.0 * (1.0 - 0.7125), 1e-12);
    /* over the whole range: efficiency <= 1, loss >= 0, efficiency = s_r*tau_r */
    for (int i = 0; i <= 100; ++i) {
        double sr = 0.01 * i;
        hev_tc_state_init(&st, sr * w - 150.0 * dt);
        assert_int_equal(hev_tc_step(&d, &st, &in, dt, &o), HEV_OK);
        assert_close(o.s_r, sr, 1e-12);
        assert_rel(o.eta, o.s_r * hev_tc_torque_ratio(&d, o.s_r), 1e-12);
        assert_true(o.eta <= 1.0 && o.p_loss >= -1e-9);
    }
}

static void lockup_and_shifting(void **s)
{
    (void)s;
    hev_tc_def d = hev_tc_def_default();
    hev_tc_state st;
    hev_tc_state_init(&st, 100.0);
    double w = 2200.0 * HEV_RPM_TO_RADS;
    hev_tc_input in = drive(w, 150.0);
    in.lockup = true;
    hev_tc_output o;
    assert_int_equal(hev_tc_step(&d, &st, &in, 0.01, &o), HEV_OK);
    assert_int_equal(o.mode, HEV_TC_LOCKED);
    assert_close(o.s_r, 1.0, 0.0);
    assert_close(o.tau_r, 1.0, 0.0);
    assert_close(o.w_out, w, 0.0);
    assert_close(o.tau_out, 150.0, 0.0);
    assert_close(o.p_loss, 0.0, 0.0);
    assert_close(st.w_out, w, 0.0);
    /* a shift in progress opens the lock-up clutch */
    in.shifting = true;
    hev_tc_state_init(&st, 100.0);
    assert_int_equal(hev_tc_step(&d, &st, &in, 0.01, &o), HEV_OK);
    assert_int_equal(o.mode, HEV_TC_SHIFTING);
    assert_rel(o.w_out, 100.0 + 150.0 * 0.01, 1e-14);
}

/* Eq. 3.72: the turbine speed rises by at most k_w*dt per step, up to w_in. */
static void slip_rate_limit(void **s)
{
    (void)s;
    hev_tc_def d = hev_tc_def_default();
    hev_tc_state st;
    hev_tc_state_init(&st, 0.0);
    double w = 1500.0 * HEV_RPM_TO_RADS, dt = 0.05;
    hev_tc_input in = drive(w, 100.0);
    hev_tc_output o;
    for (int k = 1; k <= 40; ++k) {
        assert_int_equal(hev_tc_step(&d, &st, &in, dt, &o), HEV_OK);
        double expect = fmin(w, 150.0 * dt * k);
        assert_rel(o.w_out, expect, 1e-12);
        assert_true(o.s_r <= 1.0);
    }
    assert_close(o.s_r, 1.0, 0.0);
}

static void coasting_uses_capacity_curve(void **s)
{
    (void)s;
    hev_tc_def d = hev_tc_def_default();
    hev_tc_state st;
    hev_tc_state_init(&st, 0.0);
    double w = 600.0 * HEV_RPM_TO_RADS; /* below w_coast = 650 rpm */
    hev_tc_input in = drive(w, 10.0);
    hev_tc_output o;
    assert_int_equal(hev_tc_step(&d, &st, &in, 0.01, &o), HEV_OK);
    assert_int_equal(o.mode, HEV_TC_COASTING);
    /* K = 600/sqrt(10) = 189.7 rpm/sqrt(N*m): between 175 (0.8) and 200 (0.87) */
    double k = 600.0 / sqrt(10.0);
    double sr = 0.8 + 0.07 * (k - 175.0) / 25.0;
    assert_rel(o.s_r, sr, 1e-12);
    assert_rel(o.tau_pump, 10.0, 1e-12);
    /* reverse flow: no multiplication, coupling */
    in.tau_in = -5.0;
    assert_int_equal(hev_tc_step(&d, &st, &in, 0.01, &o), HEV_OK);
    assert_close(o.tau_r, 1.0, 0.0);
    assert_close(o.p_loss, 0.0, 1e-12);
}

static void capacity_inverses(void **s)
{
    (void)s;
    hev_tc_def d = hev_tc_def_default();
    /* C-factor <-> s_r (Eq. 3.79) */
    for (double sr = 0.0; sr <= 1.0; sr += 0.05) {
        double c = hev_tc_k_factor(&d, sr), back = -1.0;
        assert_int_equal(hev_tc_speed_ratio_from_c(&d, c, &back), HEV_OK);
        assert_close(back, sr, 1e-12);
    }
    /* pump speed that absorbs 150 N*m with the turbine at 1200 rpm */
    double wt = 1200.0 * HEV_RPM_TO_RADS, wp = 0.0, sr = 0.0;
    assert_int_equal(hev_tc_solve_pump_speed(&d, wt, 150.0, &wp, &sr), HEV_OK);
    assert_true(wp > wt);
    assert_rel(sr, wt / wp, 1e-14);
    assert_rel(hev_tc_pump_torque(&d, wp, sr), 150.0, 1e-8);
    /* stall (turbine held): K = 140 rpm/sqrt(N*m): N = 140*sqrt(150) */
    assert_int_equal(hev_tc_solve_pump_speed(&d, 0.0, 150.0, &wp, &sr), HEV_OK);
    assert_rel(wp * HEV_RADS_TO_RPM, 140.0 * sqrt(150.0), 1e-8);
    assert_close(sr, 0.0, 0.0);
}

static void file_matches_builtin(void **s)
{
    (void)s;
    hev_tc_def f = hev_tc_def_default(), b = hev_tc_def_default();
    hev_error e;
    memset(&f.torque_ratio, 0, sizeof f.torque_ratio);
    assert_int_equal(hev_tc_def_load("transmissions/tc_generic.yaml", &f, &e), HEV_OK);
    assert_int_equal(f.torque_ratio.n, b.torque_ratio.n);
    for (int i = 0; i < b.torque_ratio.n; ++i) {
        assert_close(f.torque_ratio.y[i], b.torque_ratio.y[i], 0.0);
        assert_rel(f.k_factor.y[i], b.k_factor.y[i], 1e-15);
    }
    assert_close(f.k_w, b.k_w, 0.0);
    assert_rel(f.w_coast, b.w_coast, 1e-15);
    char p[512];
    hev_test_write("tc_bad.yaml",
                   "kind: torque_converter\n"
                   "torque_ratio: {speed_ratio: [0, 1], ratio: [2, 1]}\n"
                   "k_factor: {speed_ratio: [0, 1], rpm_per_sqrt_nm: [150, 140]}\n",
                   p, sizeof p);
    assert_int_equal(hev_tc_def_load(p, &f, &e), HEV_ERR_TABLE);
    assert_int_equal(e.line, 3);
    hev_test_write("tc_bad2.yaml",
                   "kind: torque_converter\n"
                   "torque_ratio: {speed_ratio: [0, 1], ratio: [2]}\n"
                   "k_factor: {speed_ratio: [0, 1], rpm_per_sqrt_nm: [140, 150]}\n",
                   p, sizeof p);
    assert_int_not_equal(hev_tc_def_load(p, &f, &e), HEV_OK);
    assert_int_equal(e.line, 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(stall),
        cmocka_unit_test(efficiency_is_sr_times_tr),
        cmocka_unit_test(lockup_and_shifting),
        cmocka_unit_test(slip_rate_limit),
        cmocka_unit_test(coasting_uses_capacity_curve),
        cmocka_unit_test(capacity_inverses),
        cmocka_unit_test(file_matches_builtin),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
