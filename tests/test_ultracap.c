/* test_ultracap.c - ultracapacitor: E = 1/2 C V^2, dV/dt = I/C, ESR loss, leakage decay. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/store.h"
#include "hevsim/ultracap.h"
#include "hevsim/units.h"

/* One cell pack with no practical leakage unless set. */
static hev_ultracap_def cell_def(double r_leak)
{
    hev_ultracap_def d = hev_ultracap_def_default();
    d.n_series = 1;
    d.n_parallel = 1;
    d.capacitance = 3000.0;
    d.esr = 0.29e-3;
    d.r_leak = r_leak;
    d.v_cell_min = 0.0;
    d.v_cell_max = 2.7;
    d.i_cell_max = 1900.0;
    return d;
}

static double residual(const hev_store_out *o)
{
    return o->e_terminal - (o->e_stored + o->e_ohmic + o->e_rc_heat + o->e_rc_cap +
                            o->e_coulombic + o->e_leak);
}

/* Constant-current charging from 0 V: V = I*t/C, E = 1/2*C*V^2, ESR loss I^2*R*t. */
static void constant_current_charge(void **state)
{
    (void)state;
    hev_ultracap_def d = cell_def(1e15);
    hev_ultracap_state st = {0.0, 298.15};
    const double I = 100.0, C = 3000.0, R = 0.29e-3;
    hev_store_out o;
    double e_st = 0.0, e_esr = 0.0, e_term = 0.0;
    for (int k = 1; k <= 80; ++k) {
        assert_int_equal(hev_ultracap_step_current(&d, &st, I, 1.0, &o), HEV_OK);
        assert_rel(st.v_cap, I * k / C, 1e-9); /* dV/dt = I/C */
        e_st += o.e_stored;
        e_esr += o.e_ohmic;
        e_term += o.e_terminal;
        assert_true(fabs(residual(&o)) <= 1e-12 * fabs(o.e_terminal));
    }
    const double v = I * 80.0 / C;
    assert_rel(e_st, 0.5 * C * v * v, 1e-9);
    assert_rel(e_esr, I * I * R * 80.0, 1e-12);
    assert_rel(e_term, 0.5 * C * v * v + I * I * R * 80.0, 1e-9);
    assert_rel(o.v_end, v + I * R, 1e-9);
}

/* Leakage only: V(t) = V0*e^(-t/(R*C)), exact for any step. */
static void leakage_decay(void **state)
{
    (void)state;
    hev_ultracap_def d = cell_def(519.23);
    const double tau = 519.23 * 3000.0;
    hev_ultracap_state st = {2.5, 298.15};
    hev_store_out o;
    hev_ultracap_step_current(&d, &st, 0.0, 86400.0, &o); /* one day in one step */
    assert_rel(st.v_cap, 2.5 * exp(-86400.0 / tau), 1e-13);
    /* all the energy lost went to the leakage resistance */
    assert_rel(o.e_leak, -o.e_stored, 1e-12);
    assert_rel(o.e_leak, 0.5 * 3000.0 * (2.5 * 2.5 - st.v_cap * st.v_cap), 1e-12);
    hev_ultracap_state s2 = {2.5, 298.15};
    for (int k = 0; k < 24; ++k)
        hev_ultracap_step_current(&d, &s2, 0.0, 3600.0, &o);
    assert_rel(s2.v_cap, st.v_cap, 1e-13);
}

/* Pack scaling, SOC on the usable window, usable energy 1/2*C*(Vmax^2 - Vmin^2). */
static void pack_soc_and_usable_energy(void **state)
{
    (void)state;
    hev_ultracap_def d = hev_ultracap_def_default(); /* 48 s x 1 p BCAP3000 */
    const double C = 3000.0 / 48.0, vmax = 2.7 * 48.0, vmin = 1.35 * 48.0;
    assert_rel(hev_ultracap_capacitance(&d), C, 1e-15);
    assert_rel(hev_ultracap_esr(&d), 0.29e-3 * 48.0, 1e-15);
    assert_rel(hev_ultracap_usable_energy(&d), 0.5 * C * (vmax * vmax - vmin * vmin), 1e-14);
    assert_rel(hev_ultracap_mass(&d), 0.51 * 48.0, 1e-15);
    hev_ultracap_state s = {vmax, 298.15};
    assert_rel(hev_ultracap_soc(&d, &s), 1.0, 1e-15);
    s.v_cap = vmin;
    assert_close(hev_ultracap_soc(&d, &s), 0.0, 1e-15);
    s = hev_ultracap_state_at_soc(&d, 0.5, 298.15);
    assert_rel(s.v_cap * s.v_cap, 0.5 * (vmax * vmax + vmin * vmin), 1e-14);
    /* the file gives the same pack */
    hev_ultracap_def f;
    hev_error err;
    char path[1024];
    snprintf(path, sizeof path, "%s/ultracaps/maxwell_bcap3000.yaml", HEV_DATA_DIR);
    assert_int_equal(hev_ultracap_def_load(path, &f, &err), HEV_OK);
    assert_rel(hev_ultracap_capacitance(&f), C, 1e-15);
    assert_rel(hev_ultracap_r_leak(&f), 48.0 * 2.7 / 5.2e-3, 1e-14);
}

static double urand(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (double)(*s >> 8) / 16777216.0;
}

/* Energy audit over a random run; power input solves V*I = P; limits. */
static void energy_audit_and_power_input(void **state)
{
    (void)state;
    hev_ultracap_def d = hev_ultracap_def_default();
    hev_ultracap_state st = hev_ultracap_state_at_soc(&d, 0.6, 298.15);
    const double e0 = 0.5 * hev_ultracap_capacitance(&d) * st.v_cap * st.v_cap;
    const double mc = hev_ultracap_mass(&d) * d.specific_heat, t0 = st.temperature;
    hev_store_out o;
    unsigned seed = 7u;
    double term = 0.0, loss = 0.0, heat = 0.0, mag = 0.0;
    for (int k = 0; k < 20000; ++k) {
        double pc, pd;
        const double dt = 0.05 + urand(&seed);
        assert_int_equal(hev_ultracap_power_limits(&d, &st, dt, &pc, &pd), HEV_OK);
        double u = urand(&seed);
        double P = u < 0.5 ? -pd * 0.9 * (0.5 - u) : pc * 0.9 * (u - 0.5);
        assert_int_equal(hev_ultracap_step_power(&d, &st, P, dt, &o), HEV_OK);
        assert_rel(o.power, P, 1e-9);
        assert_rel(o.v_terminal * o.current, P, 1e-9);
        double vmin, vmax;
        hev_ultracap_voltage_limits(&d, &vmin, &vmax);
        assert_true(o.v_end <= vmax * (1 + 1e-9) && o.v_end >= vmin * (1 - 1e-9));
        term += o.e_terminal;
        loss += o.e_ohmic + o.e_leak;
        heat += o.e_ohmic + o.e_leak + o.e_dissipated;
        mag += fabs(o.e_terminal);
    }
    const double e1 = 0.5 * hev_ultracap_capacitance(&d) * st.v_cap * st.v_cap;
    assert_true(fabs(term - (e1 - e0) - loss) <= 1e-9 * mag);
    assert_rel(mc * (st.temperature - t0), heat, 1e-9);
    /* beyond the limit: HEV_ERR_LIMIT, state unchanged */
    double pc, pd;
    hev_ultracap_power_limits(&d, &st, 1.0, &pc, &pd);
    hev_ultracap_state s0 = st;
    assert_int_equal(hev_ultracap_step_power(&d, &st, 1.01 * pc, 1.0, &o), HEV_ERR_LIMIT);
    assert_true(memcmp(&s0, &st, sizeof st) == 0);
    assert_rel(o.p_limit, pc, 1e-12);
    assert_int_equal(hev_ultracap_step_power(&d, &st, -1.01 * pd, 1.0, &o), HEV_ERR_LIMIT);
    /* at the bottom of the window no discharge power is left */
    st.v_cap = 1.35 * 48.0;
    hev_ultracap_power_limits(&d, &st, 1.0, &pc, &pd);
    assert_true(pd == 0.0 && pc > 0.0);
}

/* ESR loss at a constant current is I^2*ESR*dt whatever the state. */
static void esr_loss_and_store(void **state)
{
    (void)state;
    hev_ultracap_def d = hev_ultracap_def_default();
    hev_store s;
    hev_store_init_ultracap(&s, &d, 0.5, 298.15);
    hev_store_out o;
    assert_int_equal(hev_store_step_current(&s, -300.0, 2.0, &o), HEV_OK);
    assert_rel(o.e_ohmic, 300.0 * 300.0 * 0.29e-3 * 48.0 * 2.0, 1e-14);
    assert_int_equal(s.kind, HEV_STORE_ULTRACAP);
    assert_rel(hev_store_soc(&s), o.soc, 1e-15);
    assert_rel(hev_store_voltage(&s), s.state.ultracap.v_cap, 1e-15);
    /* voltage input: the end-of-step terminal voltage is held */
    double v = s.state.ultracap.v_cap + 2.0;
    assert_int_equal(hev_store_step_voltage(&s, v, 0.5, &o), HEV_OK);
    assert_rel(o.v_end, v, 1e-12);
}

static void bad_file_rejected(void **state)
{
    (void)state;
    char path[1024];
    hev_test_write("uc_typo.yaml",
                   "kind: ultracap\n"
                   "cell:\n"
                   "  capacitance_f: 3000\n"
                   "  esr_mohms: 0.29\n",
                   path, sizeof path);
    hev_ultracap_def d;
    hev_error err;
    assert_int_not_equal(hev_ultracap_def_load(path, &d, &err), HEV_OK);
    char buf[1600], want[1200];
    hev_error_format(&err, buf, sizeof buf);
    snprintf(want, sizeof want, "%s:4:14: cell.esr_mohms: unknown key", path);
    if (!strstr(buf, want))
        fail_msg("'%s' does not contain '%s'", buf, want);
    hev_test_write("uc_neg.yaml",
                   "kind: ultracap\n"
                   "cell:\n"
                   "  capacitance_f: -3\n",
                   path, sizeof path);
    assert_int_not_equal(hev_ultracap_def_load(path, &d, &err), HEV_OK);
    hev_error_format(&err, buf, sizeof buf);
    snprintf(want, sizeof want, "%s:3:18: cell.capacitance_f:", path);
    if (!strstr(buf, want))
        fail_msg("'%s' does not contain '%s'", buf, want);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constant_current_charge),
        cmocka_unit_test(leakage_decay),
        cmocka_unit_test(pack_soc_and_usable_energy),
        cmocka_unit_test(energy_audit_and_power_input),
        cmocka_unit_test(esr_loss_and_store),
        cmocka_unit_test(bad_file_rejected),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
