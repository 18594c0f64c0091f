/* test_gearbox.c - ratios, efficiency by power direction, inertia (Eqs. 3.74-3.76). */
#include "hev_test.h"

#include <string.h>

#include "hevsim/gearbox.h"

static void forward_drive_and_coast(void **s)
{
    (void)s;
    hev_gearbox_def d = hev_gearbox_def_default();
    hev_gearbox_output o;
    /* gear 1 (4.171, eta 0.96), engine side drives */
    assert_int_equal(hev_gearbox_forward(&d, 1, 300.0, 100.0, 0.2, &o), HEV_OK);
    assert_rel(o.w_out, 300.0 / 4.171, 1e-15);
    assert_rel(o.tau_out, 4.171 * 0.96 * 100.0, 1e-15);
    assert_rel(o.w_out * o.tau_out, 0.96 * 300.0 * 100.0, 1e-14);
    assert_rel(o.p_loss, 0.04 * 30000.0, 1e-12);
    /* wheels drive (engine braking / regen through the box): divide */
    assert_int_equal(hev_gearbox_forward(&d, 3, 300.0, -50.0, 0.2, &o), HEV_OK);
    assert_rel(o.tau_out, 1.521 * -50.0 / 0.97, 1e-15);
    double p_in = 300.0 * -50.0, p_out = o.w_out * o.tau_out;
    /* power flows from the output: the engine side gets 0.97 of it */
    assert_rel(p_in, 0.97 * p_out, 1e-14);
    assert_true(fabs(p_in) <= fabs(p_out));
    assert_true(o.p_loss > 0.0);
    /* power out <= power in in both directions, every gear */
    for (int g = 1; g <= d.n_gears; ++g)
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            assert_int_equal(hev_gearbox_forward(&d, g, 250.0, sgn * 80.0, 0.0, &o), HEV_OK);
            double pin = 250.0 * sgn * 80.0, pout = o.w_out * o.tau_out;
            double from = sgn > 0 ? pin : -pout, to = sgn > 0 ? pout : -pin;
            assert_true(to <= from);
            assert_rel(to, hev_gearbox_eta(&d, g) * from, 1e-14);
        }
    /* at zero speed the torque sign decides */
    assert_int_equal(hev_gearbox_forward(&d, 2, 0.0, 10.0, 0.0, &o), HEV_OK);
    assert_rel(o.tau_out, 2.340 * 0.96 * 10.0, 1e-15);
}

static void inertia_from_energy(void **s)
{
    (void)s;
    hev_gearbox_def d = hev_gearbox_def_default();
    d.j_gear = 0.0;
    hev_gearbox_output o;
    double w_in = 400.0, j_in = 0.25;
    for (int g = 1; g <= d.n_gears; ++g) {
        assert_int_equal(hev_gearbox_forward(&d, g, w_in, 10.0, j_in, &o), HEV_OK);
        assert_rel(o.j_out * o.w_out * o.w_out, j_in * w_in * w_in, 1e-14);
    }
    d.j_gear = 0.02;
    assert_int_equal(hev_gearbox_forward(&d, 2, w_in, 10.0, j_in, &o), HEV_OK);
    assert_rel(o.j_out, 2.340 * 2.340 * j_in + 0.02, 1e-15); /* Eq. 3.76 */
}

static void backward_inverts_forward(void **s)
{
    (void)s;
    hev_gearbox_def d = hev_gearbox_def_default();
    for (int g = -1; g <= d.n_gears; ++g) {
        if (g == 0)
            continue;
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            double w_in = 0.0, tau_in = 0.0;
            assert_int_equal(hev_gearbox_backward(&d, g, 50.0, sgn * 400.0, &w_in, &tau_in),
                             HEV_OK);
            hev_gearbox_output o;
            assert_int_equal(hev_gearbox_forward(&d, g, w_in, tau_in, 0.0, &o), HEV_OK);
            assert_rel(o.w_out, 50.0, 1e-14);
            assert_rel(o.tau_out, sgn * 400.0, 1e-14);
        }
    }
    double w, t;
    assert_int_equal(hev_gearbox_backward(&d, 0, 1.0, 1.0, &w, &t), HEV_ERR_MODE);
}

static void neutral_reverse_bad_gear(void **s)
{
    (void)s;
    hev_gearbox_def d = hev_gearbox_def_default();
    hev_gearbox_output o;
    assert_int_equal(hev_gearbox_forward(&d, 0, 300.0, 100.0, 0.2, &o), HEV_OK);
    assert_close(o.tau_out, 0.0, 0.0);
    assert_close(hev_gearbox_ratio(&d, -1), -3.403, 0.0);
    assert_int_equal(hev_gearbox_forward(&d, -1, 300.0, 100.0, 0.2, &o), HEV_OK);
    assert_true(o.w_out < 0.0 && o.tau_out < 0.0);
    assert_rel(o.w_out * o.tau_out, 0.95 * 300.0 * 100.0, 1e-14);
    assert_int_equal(hev_gearbox_forward(&d, 7, 300.0, 100.0, 0.2, &o), HEV_ERR_ARG);
    assert_int_equal(hev_gearbox_forward(&d, 1, NAN, 100.0, 0.2, &o), HEV_ERR_ARG);
}

static void files(void **s)
{
    (void)s;
    hev_gearbox_def f, b = hev_gearbox_def_default();
    memset(&f, 0, sizeof f);
    hev_error e;
    assert_int_equal(hev_gearbox_def_load("transmissions/at6.yaml", &f, &e), HEV_OK);
    assert_int_equal(f.n_gears, 6);
    for (int i = 0; i < 6; ++i) {
        assert_close(f.ratio[i], b.ratio[i], 0.0);
        assert_close(f.eta[i], b.eta[i], 0.0);
    }
    assert_close(f.reverse_ratio, 3.403, 0.0);
    char p[512];
    hev_test_write("gb_bad.yaml", "kind: gearbox\nratios: [3.5, 2.0, 2.1]\n", p, sizeof p);
    assert_int_equal(hev_gearbox_def_load(p, &f, &e), HEV_ERR_VALUE);
    assert_int_equal(e.line, 2);
    assert_string_equal(e.key, "ratios");
    hev_test_write("gb_bad2.yaml", "kind: gearbox\nratios: [3.5, 2.0]\nefficiencies: [0.9]\n",
                   p, sizeof p);
    assert_int_equal(hev_gearbox_def_load(p, &f, &e), HEV_ERR_VALUE);
    assert_int_equal(e.line, 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(forward_drive_and_coast),
        cmocka_unit_test(inertia_from_energy),
        cmocka_unit_test(backward_inverts_forward),
        cmocka_unit_test(neutral_reverse_bad_gear),
        cmocka_unit_test(files),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
