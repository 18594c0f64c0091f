/* test_ecvt.c - one-mode input-split ECVT: engine speed held by MG1, torque
** balance, power paths and the MG1 + MG2 + battery power balance. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/ecvt.h"
#include "hevsim/planetary.h"
#include "hevsim/units.h"

#define NS 30.0
#define NR 78.0
#define NT 108.0

static double wheel_speed(const hev_ecvt_def *d, double v_kmh)
{
    return v_kmh * HEV_KMH_TO_MPS / d->wheel_radius;
}

/* Engine held at 2000 rpm from 0 to 150 km/h: the MG1 command from Eq. 3.50
** puts the carrier exactly at the target whatever the ring speed. */
static void engine_speed_held(void **s)
{
    (void)s;
    hev_ecvt_def d = hev_ecvt_def_default();
    hev_planetary_def pg = hev_planetary_def_default();
    pg.n_sun = d.n_sun;
    pg.n_ring = d.n_ring;
    const double w_eng = 2000.0 * HEV_RPM_TO_RADS;
    for (int k = 0; k <= 150; ++k) {
        double w_ring = d.fd_ratio * wheel_speed(&d, (double)k);
        double w_mg1 = hev_ecvt_mg1_speed(&d, w_eng, w_ring);
        assert_rel(hev_pg_carrier_speed(&pg, w_mg1, w_ring), w_eng, 1e-14);
        /* by hand: w_MG1 = (108 w_eng - 78 w_ring)/30 */
        assert_close(w_mg1, (NT * w_eng - NR * w_ring) / NS, 1e-13 * NT / NS * w_eng);
        hev_ecvt_input in = {w_eng, 90.0, wheel_speed(&d, (double)k), 500.0, false};
        hev_ecvt_result r;
        assert_int_equal(hev_ecvt_solve(&d, NULL, &in, &r), HEV_OK);
        assert_close(r.w_eng, w_eng, 0.0);
        assert_close(r.w_ring, w_ring, 1e-15 * fabs(w_ring));
        assert_close(r.w_mg1, w_mg1, 1e-15 * fabs(w_mg1));
        assert_close(r.w_mg2, 2.636 * w_ring, 1e-15 * fabs(w_ring) * 2.636);
    }
    /* mechanical point: MG1 stopped at w_ring = 108/78 w_eng */
    assert_close(hev_ecvt_mg1_speed(&d, w_eng, NT / NR * w_eng), 0.0, 1e-12);
}

static void torque_balance_and_paths(void **s)
{
    (void)s;
    hev_ecvt_def d = hev_ecvt_def_default();
    const double w_eng = 2000.0 * HEV_RPM_TO_RADS, tau_eng = 20000.0 / w_eng;
    hev_ecvt_input in = {w_eng, tau_eng, wheel_speed(&d, 50.0), 400.0, false};
    hev_ecvt_result r;
    assert_int_equal(hev_ecvt_solve(&d, NULL, &in, &r), HEV_OK);
    assert_rel(r.tau_mg1, -NS / NT * tau_eng, 1e-15);
    assert_rel(r.tau_ring_pg, NR / NT * tau_eng, 1e-15);
    /* ring balance: tau_ring_pg + mg2_ratio*tau_MG2 = wheel torque / fd */
    assert_rel(r.tau_ring_pg + 2.636 * r.tau_mg2, 400.0 / 3.267, 1e-14);
    /* engine power = mechanical path + electrical path */
    assert_rel(r.p_mech + r.p_split, r.p_eng, 1e-14);
    assert_rel(r.p_eng, 20000.0, 1e-14);
    /* electrical share from the speeds: (N_S/N_T) w_MG1 / w_eng */
    assert_rel(r.elec_share, NS / NT * r.w_mg1 / w_eng, 1e-13);
    assert_int_equal(r.mode, HEV_ECVT_POWER_SPLIT); /* 50 km/h < mechanical point */
    /* lossless: every shaft's power sums up to the wheel */
    double scale = fabs(r.p_eng) + fabs(r.p_mg1) + fabs(r.p_mg2);
    assert_close(r.p_eng + r.p_mg1 + r.p_mg2 - r.p_wheel, 0.0, 1e-12 * scale);
    assert_close(r.p_batt - (r.p_eng - r.p_wheel), 0.0, 1e-12 * scale);
}

/* A machine loss model for the callback: P_elec = tau*w + 0.05*tau^2 + 100 W. */
static double quad_loss(const void *ctx, double tau, double w)
{
    const double *k = ctx;
    return tau * w + k[0] * tau * tau + k[1];
}

static void battery_balance_closes(void **s)
{
    (void)s;
    hev_ecvt_def d = hev_ecvt_def_default();
    d.fd_eta = 0.97;
    static const double k1[2] = {0.05, 100.0}, k2[2] = {0.02, 150.0};
    hev_ecvt_machines m = {quad_loss, k1, quad_loss, k2, 1.0, 1.0};
    const double w_eng = 2500.0 * HEV_RPM_TO_RADS;
    for (int v = 0; v <= 160; v += 20)
        for (int sign = -1; sign <= 1; sign += 2) {
            hev_ecvt_input in = {w_eng, 110.0, wheel_speed(&d, v), sign * 600.0, false};
            hev_ecvt_result r;
            assert_int_equal(hev_ecvt_solve(&d, &m, &in, &r), HEV_OK);
            /* by definition, and against the loss model written out here */
            assert_close(r.p_batt, -(r.p_mg1_elec + r.p_mg2_elec), 0.0);
            double loss = k1[0] * r.tau_mg1 * r.tau_mg1 + k1[1] + k2[0] * r.tau_mg2 * r.tau_mg2 +
                          k2[1];
            /* energy: engine = wheel + battery + machine losses + final-drive loss */
            double scale = fabs(r.p_eng) + fabs(r.p_wheel) + fabs(r.p_batt) + loss;
            assert_close(r.p_eng - r.p_wheel - r.p_batt - loss - r.p_fd_loss, 0.0,
                         1e-12 * scale);
            assert_true(r.p_fd_loss >= 0.0);
        }
    /* constant efficiencies: generating P*eta, motoring P/eta */
    hev_ecvt_machines c = {NULL, NULL, NULL, NULL, 0.9, 0.8};
    hev_ecvt_input in = {w_eng, 110.0, wheel_speed(&d, 40.0), 900.0, false};
    hev_ecvt_result r;
    assert_int_equal(hev_ecvt_solve(&d, &c, &in, &r), HEV_OK);
    assert_true(r.p_mg1 < 0.0 && r.p_mg2 > 0.0);
    assert_rel(r.p_mg1_elec, 0.9 * r.p_mg1, 1e-15);
    assert_rel(r.p_mg2_elec, r.p_mg2 / 0.8, 1e-15);
    /* ring-side demand: same result as the wheel-side one through fd */
    hev_ecvt_def d1 = d;
    d1.fd_eta = 1.0;
    hev_ecvt_input wi = {w_eng, 110.0, wheel_speed(&d, 40.0), 900.0, false};
    hev_ecvt_input ri = {w_eng, 110.0, d.fd_ratio * wheel_speed(&d, 40.0), 900.0 / d.fd_ratio,
                         true};
    hev_ecvt_result rw, rr;
    assert_int_equal(hev_ecvt_solve(&d1, &c, &wi, &rw), HEV_OK);
    assert_int_equal(hev_ecvt_solve(&d1, &c, &ri, &rr), HEV_OK);
    assert_rel(rr.tau_mg2, rw.tau_mg2, 1e-14);
    assert_rel(rr.w_mg1, rw.w_mg1, 1e-14);
    assert_rel(rr.p_batt, rw.p_batt, 1e-13);
    assert_close(rr.p_fd_loss, 0.0, 1e-9);
    c.mg2_eta = 0.0;
    assert_int_equal(hev_ecvt_solve(&d, &c, &in, &r), HEV_ERR_ARG);
}

static void modes(void **s)
{
    (void)s;
    hev_ecvt_def d = hev_ecvt_def_default();
    const double w_eng = 2000.0 * HEV_RPM_TO_RADS;
    hev_ecvt_result r;
    /* standstill, engine on: series (all engine power into MG1) */
    hev_ecvt_input in = {w_eng, 95.0, 0.0, 0.0, false};
    assert_int_equal(hev_ecvt_solve(&d, NULL, &in, &r), HEV_OK);
    assert_int_equal(r.mode, HEV_ECVT_SERIES);
    assert_rel(r.elec_share, 1.0, 1e-14);
    assert_rel(r.p_batt, r.p_eng, 1e-14); /* lossless: charges with all of it */
    /* above the mechanical point (96 km/h at 2000 rpm): MG1 motors */
    in.w_wheel = wheel_speed(&d, 110.0);
    in.tau_wheel = 300.0;
    assert_int_equal(hev_ecvt_solve(&d, NULL, &in, &r), HEV_OK);
    assert_int_equal(r.mode, HEV_ECVT_LOAD_SHARING);
    assert_true(r.w_mg1 < 0.0 && r.elec_share < 0.0); /* power recirculation */
    /* engine off: electric */
    hev_ecvt_input ev = {0.0, 0.0, wheel_speed(&d, 30.0), 200.0, false};
    assert_int_equal(hev_ecvt_solve(&d, NULL, &ev, &r), HEV_OK);
    assert_int_equal(r.mode, HEV_ECVT_ELECTRIC);
    assert_rel(r.p_mg2, r.p_wheel, 1e-14);
    assert_rel(r.p_batt, -r.p_wheel, 1e-14);
    /* bad input */
    in.w_eng = -1.0;
    assert_int_equal(hev_ecvt_solve(&d, NULL, &in, &r), HEV_ERR_ARG);
    in.w_eng = NAN;
    assert_int_equal(hev_ecvt_solve(&d, NULL, &in, &r), HEV_ERR_ARG);
}

static void files(void **s)
{
    (void)s;
    hev_ecvt_def f, b = hev_ecvt_def_default();
    memset(&f, 0, sizeof f);
    hev_error e;
    assert_int_equal(hev_ecvt_def_load("ecvt/prius_like.yaml", &f, &e), HEV_OK);
    assert_true(f.n_sun == b.n_sun && f.n_ring == b.n_ring && f.fd_ratio == b.fd_ratio &&
                f.mg2_ratio == b.mg2_ratio && f.wheel_radius == b.wheel_radius);
    assert_close(f.n_ring / f.n_sun, 2.6, 1e-15);
    char p[512];
    hev_test_write("ecvt_bad.yaml", "kind: ecvt\nn_sun: 30\nn_ring: 78\nfinal_drive_ratio: -3\n",
                   p, sizeof p);
    assert_int_equal(hev_ecvt_def_load(p, &f, &e), HEV_ERR_VALUE);
    assert_int_equal(e.line, 4);
    hev_test_write("ecvt_kind.yaml", "kind: gearbox\nn_sun: 30\n", p, sizeof p);
    assert_int_equal(hev_ecvt_def_load(p, &f, &e), HEV_ERR_VALUE);
    assert_int_equal(e.line, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(engine_speed_held),
        cmocka_unit_test(torque_balance_and_paths),
        cmocka_unit_test(battery_balance_closes),
        cmocka_unit_test(modes),
        cmocka_unit_test(files),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
