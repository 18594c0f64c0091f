/* test_battery.c - battery pack: closed forms, energy audit, limits, convergence, files. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/battery.h"
#include "hevsim/store.h"
#include "hevsim/units.h"

/* A pack with flat (constant) tables: 10 s x 2 p cells of 3.6 V, 1 mOhm,
** 2 mOhm || 5000 F, 2 A*h -> pack 36 V, 5 mOhm, 10 mOhm || 1000 F (tau 10 s), 4 A*h. */
static hev_battery_def *flat_def(double eta)
{
    hev_battery_def *d = malloc(sizeof *d);
    *d = hev_battery_def_default();
    hev_table2d_constant(&d->v_oc_chg, 3.6);
    hev_table2d_constant(&d->v_oc_dis, 3.6);
    hev_table2d_constant(&d->r_ohm_chg, 0.001);
    hev_table2d_constant(&d->r_ohm_dis, 0.001);
    hev_table2d_constant(&d->r_dyn_chg, 0.002);
    hev_table2d_constant(&d->r_dyn_dis, 0.002);
    hev_table2d_constant(&d->c_dyn_chg, 5000.0);
    hev_table2d_constant(&d->c_dyn_dis, 5000.0);
    hev_table2d_constant(&d->eta_chg, eta);
    d->n_series = 10;
    d->n_parallel = 2;
    d->capacity_ah = 2.0;
    d->v_cell_min = 0.5;
    d->v_cell_max = 10.0;
    d->i_cell_max_chg = d->i_cell_max_dis = 1e4;
    d->cell_mass = 0.1; /* 2 kg pack */
    d->specific_heat = 1000.0;
    d->h_bat = 20.0; /* thermal time constant 100 s */
    return d;
}

static double residual(const hev_store_out *o)
{
    return o->e_terminal - (o->e_stored + o->e_ohmic + o->e_rc_heat + o->e_rc_cap +
                            o->e_coulombic + o->e_leak);
}

static double magnitude(const hev_store_out *o)
{
    return fabs(o->e_terminal) + fabs(o->e_stored) + fabs(o->e_ohmic) + fabs(o->e_rc_heat) +
           fabs(o->e_rc_cap) + fabs(o->e_coulombic);
}

/* Constant current: V_dyn(t) = I*R*(1 - e^(-t/tau)) at every step, for any dt. */
static void rc_step_response_closed_form(void **state)
{
    (void)state;
    hev_battery_def *d = flat_def(1.0);
    const double I = 20.0, R = 0.01, tau = 10.0, R0 = 0.005, Voc = 36.0;
    const double dts[] = {0.1, 0.75, 3.0, 30.0};
    for (int m = 0; m < 4; ++m) {
        hev_battery_state st = hev_battery_state_init(0.5, 298.15);
        hev_store_out o;
        const int n = (int)llround(30.0 / dts[m]);
        for (int k = 1; k <= n; ++k) {
            assert_int_equal(hev_battery_step_current(d, &st, I, dts[m], &o), HEV_OK);
            const double t = k * dts[m];
            const double want = I * R * (1.0 - exp(-t / tau));
            assert_rel(st.v_dyn, want, 1e-12);
            assert_rel(o.v_end, Voc + I * R0 + want, 1e-13);
        }
        /* dt-independent: the same V_dyn at t = 30 s whatever the step */
        assert_rel(st.v_dyn, I * R * (1.0 - exp(-3.0)), 1e-12);
    }
    /* relaxation at zero current: V_dyn decays as e^(-t/tau) */
    hev_battery_state st = hev_battery_state_init(0.5, 298.15);
    st.v_dyn = -0.3;
    hev_store_out o;
    hev_battery_step_current(d, &st, 0.0, 25.0, &o);
    assert_rel(st.v_dyn, -0.3 * exp(-2.5), 1e-13);
    free(d);
}

/* Eq. 3.43: SOC(t) = SOC0 + eta*I*t/(3600*Cap) on charge, I*t/(3600*Cap) on discharge. */
static void coulomb_counting_closed_form(void **state)
{
    (void)state;
    hev_battery_def *d = flat_def(0.95);
    hev_battery_state st = hev_battery_state_init(0.2, 298.15);
    hev_store_out o;
    for (int k = 0; k < 900; ++k)
        hev_battery_step_current(d, &st, 8.0, 1.0, &o);
    assert_rel(st.soc, 0.2 + 0.95 * 8.0 * 900.0 / (3600.0 * 4.0), 1e-12); /* 0.675 */
    for (int k = 0; k < 450; ++k)
        hev_battery_step_current(d, &st, -4.0, 2.0, &o);
    assert_rel(st.soc, 0.675 - 4.0 * 900.0 / (3600.0 * 4.0), 1e-12); /* 0.425 */
    /* coulombic loss = V_oc*(1 - eta)*I*dt on charge */
    hev_battery_step_current(d, &st, 8.0, 1.0, &o);
    assert_rel(o.e_coulombic, 36.0 * 0.05 * 8.0, 1e-12);
    assert_rel(o.e_stored, 36.0 * 0.95 * 8.0, 1e-12);
    free(d);
}

/* Constant heat H from t = 0 (RC branch already settled): T(t) = Tc + H/h*(1 - e^(-t*h/mc)). */
static void thermal_steady_state(void **state)
{
    (void)state;
    hev_battery_def *d = flat_def(1.0);
    const double I = -50.0, R0 = 0.005, R1 = 0.01, h = 20.0, mc = 2.0 * 1000.0;
    const double H = I * I * (R0 + R1); /* 37.5 W */
    const double tc = d->t_coolant;
    hev_battery_state st = hev_battery_state_init(0.5, tc);
    st.v_dyn = I * R1; /* settled: V_dyn^2/R1 = I^2*R1 constant */
    hev_store_out o;
    for (int k = 1; k <= 3000; ++k) {
        hev_battery_step_current(d, &st, I, 1.0, &o);
        if (k == 50 || k == 200)
            assert_rel(st.temperature - tc, H / h * (1.0 - exp(-k * h / mc)), 1e-9);
    }
    assert_close(st.temperature, tc + H / h, 1e-9);
    /* with reversible heat dS*I*T/F per series cell: T = (H + h*Tc)/(h - k) */
    d->d_entropy = -30.0;
    const double k = d->d_entropy * I * d->n_series / HEV_FARADAY_SEED;
    for (int s = 0; s < 3000; ++s)
        hev_battery_step_current(d, &st, I, 1.0, &o);
    assert_close(st.temperature, (H + h * tc) / (h - k), 1e-8);
    free(d);
}

static double urand(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (double)(*s >> 8) / 16777216.0;
}

/* Energy audit over a long random-current run on Table 3.3 with SOC-dependent
** coulombic efficiency and reversible heat: per step ~1e-12, over the run 1e-9. */
static void energy_balance_random_run(void **state)
{
    (void)state;
    hev_battery_def *d = malloc(sizeof *d);
    *d = hev_battery_def_default();
    const double soc[3] = {0.0, 0.5, 1.0}, tk = 298.15, eta[3] = {0.99, 0.97, 0.9};
    hev_table2d_init(&d->eta_chg, 3, soc, 1, &tk, eta, NULL, HEV_OOR_CLAMP, HEV_OOR_CLAMP, "eta",
                     NULL);
    d->d_entropy = -15.0;
    hev_battery_state st = hev_battery_state_init(0.6, 298.15);
    const double t0 = st.temperature, mc = hev_battery_mass(d) * d->specific_heat;
    hev_store_out o;
    unsigned seed = 12345u;
    double res = 0.0, mag = 0.0, heat = 0.0, i = 0.0, e_term = 0.0, e_int = 0.0;
    for (int k = 0; k < 40000; ++k) {
        if (k % 37 == 0) {
            i = -150.0 + 250.0 * urand(&seed);
            if (st.soc > 0.85) i = -fabs(i);
            if (st.soc < 0.25) i = fabs(i);
        }
        const double dt = 0.01 + 2.0 * urand(&seed);
        assert_int_equal(hev_battery_step_current(d, &st, i, dt, &o), HEV_OK);
        const double r = residual(&o);
        if (!(fabs(r) <= 1e-12 * magnitude(&o) + 1e-300))
            fail_msg("step %d: residual %g of %g", k, r, magnitude(&o));
        res += r;
        mag += magnitude(&o);
        e_term += o.e_terminal;
        e_int += o.e_stored + o.e_ohmic + o.e_rc_heat + o.e_rc_cap + o.e_coulombic;
        heat += o.e_ohmic + o.e_rc_heat + o.e_reversible + o.e_dissipated;
    }
    assert_true(fabs(res) <= 1e-9 * mag);
    assert_rel(e_term, e_int, 1e-9);
    /* thermal audit: m*c*(T1 - T0) = heat generated + reversible + exchanged */
    assert_rel(mc * (st.temperature - t0), heat, 1e-9);
    free(d);
}

/* The closed-form RC heat against numerical quadrature of V_dyn(t)^2/R_dyn. */
static void rc_heat_matches_quadrature(void **state)
{
    (void)state;
    hev_battery_def *d = flat_def(1.0);
    const double R = 0.01, C = 1000.0, tau = R * C, I = -37.0, v0 = 0.21, dt = 13.0;
    hev_battery_state st = hev_battery_state_init(0.5, 298.15);
    st.v_dyn = v0;
    hev_store_out o;
    hev_battery_step_current(d, &st, I, dt, &o);
    /* Simpson on 2000 intervals */
    const int n = 2000;
    double s = 0.0;
    for (int k = 0; k <= n; ++k) {
        double t = dt * k / n;
        double v = I * R + (v0 - I * R) * exp(-t / tau);
        double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        s += w * v * v / R;
    }
    s *= dt / n / 3.0;
    assert_rel(o.e_rc_heat, s, 1e-10);
    assert_rel(o.e_rc_cap, 0.5 * C * (st.v_dyn * st.v_dyn - v0 * v0), 1e-13);
    free(d);
}

/* Power input: V*I = P to 1e-9; beyond the limit HEV_ERR_LIMIT, state unchanged. */
static void power_input_solves_and_limits(void **state)
{
    (void)state;
    hev_battery_def *d = malloc(sizeof *d);
    *d = hev_battery_def_default();
    const double socs[] = {0.15, 0.5, 0.85};
    const double vds[] = {-2.0, 0.0, 1.5};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            hev_battery_state st0 = hev_battery_state_init(socs[a], 298.15);
            st0.v_dyn = vds[b];
            double pc, pd;
            assert_int_equal(hev_battery_power_limits(d, &st0, 0.5, &pc, &pd), HEV_OK);
            assert_true(pc > 0.0 && pd > 0.0);
            const double fr[] = {-1.0, -0.7, -0.2, 0.3, 0.8, 1.0};
            for (int f = 0; f < 6; ++f) {
                const double P = fr[f] > 0 ? fr[f] * pc : fr[f] * pd;
                hev_battery_state st = st0;
                hev_store_out o;
                assert_int_equal(hev_battery_step_power(d, &st, P, 0.5, &o), HEV_OK);
                assert_rel(o.power, P, 1e-9);
                assert_rel(o.v_terminal * o.current, P, 1e-9);
                assert_true(P > 0 ? o.current > 0 : o.current < 0);
                /* the same current imposed gives the same power */
                hev_battery_state s2 = st0;
                hev_store_out o2;
                hev_battery_step_current(d, &s2, o.current, 0.5, &o2);
                assert_rel(o2.e_terminal / 0.5, P, 1e-9);
                /* limits respected at the limit powers */
                double vmin, vmax;
                hev_battery_voltage_limits(d, &vmin, &vmax);
                assert_true(o.v_start <= vmax * (1 + 1e-9) && o.v_end <= vmax * (1 + 1e-9));
                assert_true(o.v_start >= vmin * (1 - 1e-9) && o.v_end >= vmin * (1 - 1e-9));
                assert_true(fabs(o.current) <= 200.0 * (1 + 1e-9));
            }
            /* beyond the limits */
            hev_battery_state st = st0;
            hev_store_out o;
            assert_int_equal(hev_battery_step_power(d, &st, 1.01 * pc, 0.5, &o), HEV_ERR_LIMIT);
            assert_true(memcmp(&st, &st0, sizeof st) == 0);
            assert_rel(o.p_limit, pc, 1e-12);
            assert_true(o.limit_flags != 0);
            assert_int_equal(hev_battery_step_power(d, &st, -1.01 * pd, 0.5, &o), HEV_ERR_LIMIT);
            assert_true(memcmp(&st, &st0, sizeof st) == 0);
            assert_rel(o.p_limit, -pd, 1e-12);
        }
    free(d);
}

/* With no voltage/current limit the discharge power is capped at the
** maximum-power point b^2/(4*Reff), Reff = R0 + R1*(1 - g), b = Voc + g*Vd0. */
static void maximum_power_point(void **state)
{
    (void)state;
    hev_battery_def *d = flat_def(1.0);
    d->v_cell_min = 0.0;
    hev_battery_state st = hev_battery_state_init(0.5, 298.15);
    st.v_dyn = -0.4;
    const double dt = 2.0, tau = 10.0, g = tau * (1.0 - exp(-dt / tau)) / dt;
    const double reff = 0.005 + 0.01 * (1.0 - g), b = 36.0 + g * (-0.4);
    double pc, pd;
    hev_battery_power_limits(d, &st, dt, &pc, &pd);
    assert_rel(pd, b * b / (4.0 * reff), 1e-12);
    hev_store_out o;
    hev_battery_state s2 = st;
    assert_int_equal(hev_battery_step_power(d, &s2, -1.001 * pd, dt, &o), HEV_ERR_LIMIT);
    assert_true(o.limit_flags & HEV_STORE_LIM_P_MAX);
    assert_int_equal(hev_battery_step_power(d, &s2, -0.999 * pd, dt, &o), HEV_OK);
    assert_rel(o.power, -0.999 * pd, 1e-9);
    /* the physical (small-current) root */
    assert_true(fabs(o.current) < b / (2.0 * reff));
    free(d);
}

/* The current limits bind exactly and the SOC window is respected. */
static void current_and_soc_limits(void **state)
{
    (void)state;
    hev_battery_def *d = flat_def(0.9);
    d->i_cell_max_chg = 30.0; /* pack 60 A */
    d->i_cell_max_dis = 50.0; /* pack 100 A */
    d->soc_max = 0.9;
    d->soc_min = 0.1;
    hev_battery_state st = hev_battery_state_init(0.5, 298.15);
    double ic, id;
    hev_battery_current_limits(d, &st, 1.0, &ic, &id);
    assert_rel(ic, 60.0, 1e-15);
    assert_rel(id, 100.0, 1e-15);
    /* near the top of the window the SOC bound takes over: (0.9 - soc)*Cap/(eta*dt) */
    st.soc = 0.9 - 1e-4;
    hev_battery_current_limits(d, &st, 10.0, &ic, &id);
    assert_rel(ic, 1e-4 * 4.0 * 3600.0 / (0.9 * 10.0), 1e-9);
    double pc, pd;
    hev_battery_power_limits(d, &st, 10.0, &pc, &pd);
    hev_store_out o;
    assert_int_equal(hev_battery_step_power(d, &st, pc, 10.0, &o), HEV_OK);
    assert_close(st.soc, 0.9, 1e-12);
    /* at the top: no charge power at all */
    hev_battery_power_limits(d, &st, 10.0, &pc, &pd);
    assert_true(pc == 0.0 && pd > 0.0);
    assert_int_equal(hev_battery_step_power(d, &st, 1.0, 10.0, &o), HEV_ERR_LIMIT);
    assert_true(o.limit_flags & HEV_STORE_LIM_SOC_MAX);
    /* a current step is always taken; crossing is flagged */
    assert_int_equal(hev_battery_step_current(d, &st, 100.0, 1.0, &o), HEV_OK);
    assert_true(o.limit_flags & HEV_STORE_LIM_I_CHG);
    assert_true(o.limit_flags & HEV_STORE_LIM_SOC_MAX);
    free(d);
}

/* Voltage input: the end-of-step terminal voltage is the requested one. */
static void voltage_input(void **state)
{
    (void)state;
    hev_battery_def *d = malloc(sizeof *d);
    *d = hev_battery_def_default();
    hev_battery_state st = hev_battery_state_init(0.4, 298.15);
    hev_store_out o;
    for (int k = 0; k < 100; ++k) { /* constant-voltage charge at 150 V (120 A at first) */
        assert_int_equal(hev_battery_step_voltage(d, &st, 150.0, 1.0, &o), HEV_OK);
        assert_rel(o.v_end, 150.0, 1e-12);
        assert_true(o.current > 0.0);
    }
    const double vd = hev_battery_voltage(d, &st, 0.0) - 5.0; /* below rest: discharges */
    assert_int_equal(hev_battery_step_voltage(d, &st, vd, 1.0, &o), HEV_OK);
    assert_true(o.current < 0.0);
    assert_rel(o.v_end, vd, 1e-12);
    hev_battery_state s0 = st;
    assert_int_equal(hev_battery_step_voltage(d, &st, 170.0, 1.0, &o), HEV_ERR_LIMIT);
    assert_true(memcmp(&s0, &st, sizeof st) == 0);
    free(d);
}

/* SOC-dependent parameters: the result converges (first order) as dt halves. */
static void converges_as_dt_halves(void **state)
{
    (void)state;
    hev_battery_def *d = malloc(sizeof *d);
    *d = hev_battery_def_default();
    double v[7];
    for (int m = 0; m < 7; ++m) {
        const double dt = 8.0 / (double)(1 << m); /* 8 .. 0.125 s */
        const int n = (int)llround(1600.0 / dt);
        hev_battery_state st = hev_battery_state_init(0.9, 298.15);
        hev_store_out o;
        for (int k = 0; k < n; ++k)
            hev_battery_step_current(d, &st, -4.4, dt, &o); /* 1C for 1600 s */
        v[m] = o.v_end;
        assert_rel(st.soc, 0.9 - 1600.0 / 3600.0, 1e-12); /* exact whatever dt */
    }
    /* Richardson: differences shrink by ~2 per halving */
    for (int m = 0; m + 2 < 7; ++m) {
        double r = (v[m] - v[m + 1]) / (v[m + 1] - v[m + 2]);
        if (!(r > 1.7 && r < 2.3))
            fail_msg("ratio %g at level %d (%g %g %g)", r, m, v[m], v[m + 1], v[m + 2]);
    }
    assert_true(fabs(v[6] - v[5]) < 5e-3);
    free(d);
}

/* Table 3.3 (seed p. 57) at the grid SOCs, pack level, typed from the spec. */
static void table33_reproduced(void **state)
{
    (void)state;
    static const double voc[] = {106.24, 116.36, 125.04, 132.44, 138.72, 144.04,
                                 148.6,  152.52, 155.96, 159.08, 162.08};
    static const double rc[] = {0.0988, 0.0944, 0.0904, 0.0876, 0.0852, 0.0836,
                                0.0820, 0.0812, 0.0804, 0.0800, 0.0792};
    static const double rd[] = {0.1128, 0.1024, 0.0956, 0.0916, 0.0888, 0.0868,
                                0.0852, 0.0836, 0.0824, 0.0816, 0.082};
    static const double dc[] = {0.8488, 0.7076, 0.5852, 0.4816, 0.3956, 0.3276,
                                0.2764, 0.2420, 0.2240, 0.2220, 0.2356};
    static const double dd[] = {0.4396, 0.4280, 0.3904, 0.3408, 0.2892, 0.2436,
                                0.2088, 0.1856, 0.1724, 0.1652, 0.156};
    static const double cc[] = {73.6, 86.1, 97.6, 108.0, 117.5, 125.7,
                                132.9, 139.0, 143.9, 147.6, 150.1};
    static const double cd[] = {43.8, 63.8, 80.5, 94.3, 105.5, 114.7,
                                122.0, 128.0, 132.9, 137.2, 141.2};
    hev_battery_def *d = malloc(sizeof *d), *f = malloc(sizeof *f);
    *d = hev_battery_def_default();
    hev_error err;
    char path[1024];
    snprintf(path, sizeof path, "%s/batteries/seed_table33.yaml", HEV_DATA_DIR);
    if (hev_battery_def_load(path, f, &err) != HEV_OK) {
        char b[1600];
        hev_error_format(&err, b, sizeof b);
        fail_msg("%s", b);
    }
    const hev_battery_def *defs[2] = {d, f};
    for (int w = 0; w < 2; ++w)
        for (int i = 0; i <= 10; ++i) {
            hev_battery_params pc, pd;
            hev_battery_params_at(defs[w], 0.1 * i, 298.15, true, &pc);
            hev_battery_params_at(defs[w], 0.1 * i, 298.15, false, &pd);
            assert_rel(pc.v_oc, voc[i], 1e-14);
            assert_rel(pd.v_oc, voc[i], 1e-14);
            assert_rel(pc.r_ohm, rc[i], 1e-14);
            assert_rel(pd.r_ohm, rd[i], 1e-14);
            assert_rel(pc.r_dyn, dc[i], 1e-14);
            assert_rel(pd.r_dyn, dd[i], 1e-14);
            assert_rel(pc.c_dyn, cc[i], 1e-14);
            assert_rel(pd.c_dyn, cd[i], 1e-14);
            /* clamped in temperature: the single 25 degC column everywhere */
            hev_battery_params pt;
            hev_battery_params_at(defs[w], 0.1 * i, 253.15, false, &pt);
            assert_rel(pt.r_dyn, dd[i], 1e-14);
        }
    /* linear between grid points */
    hev_battery_params p;
    hev_battery_params_at(d, 0.55, 298.15, false, &p);
    assert_rel(p.v_oc, 0.5 * (144.04 + 148.6), 1e-13);
    assert_rel(hev_battery_capacity_ah(f), 4.4, 1e-15);
    /* nominal energy: 4.4 A*h x trapezoid of V_oc over SOC (hand sum: 140.69 V -> 619.04 Wh) */
    double s = 0.5 * (voc[0] + voc[10]);
    for (int i = 1; i < 10; ++i) s += voc[i];
    assert_rel(hev_battery_nominal_energy(d, 298.15), 4.4 * 3600.0 * s * 0.1, 1e-12);
    free(d);
    free(f);
}

/* Flat tables: the round-trip efficiency has a closed form. */
static void round_trip_closed_form(void **state)
{
    (void)state;
    hev_battery_def *d = flat_def(1.0);
    const double Voc = 36.0, R0 = 0.005, R1 = 0.01, tau = 10.0, cap = 4.0;
    const double I = 2.0 * cap, T = 0.6 * 3600.0 * cap / I; /* 2C, SOC 0.8 -> 0.2 */
    hev_battery_round_trip_result r;
    assert_int_equal(hev_battery_round_trip(d, 0.2, 0.8, 2.0, 298.15, 0.3, &r), HEV_OK);
    const double a = exp(-T / tau);
    const double e_out = I * T * (Voc - I * R0) - I * (I * R1 * (T - tau * (1 - a)));
    const double vd1 = -I * R1 * (1 - a);
    const double e_in = I * T * (Voc + I * R0) + I * (I * R1 * T + (vd1 - I * R1) * tau * (1 - a));
    assert_rel(r.e_out, e_out, 1e-9);
    assert_rel(r.e_in, e_in, 1e-9);
    assert_rel(r.efficiency, e_out / e_in, 1e-9);
    assert_rel(r.t_discharge, T, 1e-12);
    free(d);
}

/* Peak pulse power: the found power is deliverable, 0.1 % more is not. */
static void peak_power_brackets(void **state)
{
    (void)state;
    hev_battery_def *d = malloc(sizeof *d);
    *d = hev_battery_def_default();
    double pc, pd;
    assert_int_equal(hev_battery_peak_power(d, 0.5, 298.15, 10.0, 0.1, &pc, &pd), HEV_OK);
    assert_true(pc > 1e3 && pd > 1e3);
    const double scale[2] = {1.0, 1.001};
    for (int k = 0; k < 2; ++k) {
        for (int sgn = 0; sgn < 2; ++sgn) {
            hev_battery_state st = hev_battery_state_init(0.5, 298.15);
            hev_store_out o;
            hev_status s = HEV_OK;
            const double P = sgn ? -pd * scale[k] : pc * scale[k];
            for (int n = 0; n < 100 && s == HEV_OK; ++n)
                s = hev_battery_step_power(d, &st, P, 0.1, &o);
            assert_int_equal(s, k == 0 ? HEV_OK : HEV_ERR_LIMIT);
        }
    }
    /* a 10-s pulse is no larger than the 0.1-s instantaneous limit */
    hev_battery_state st = hev_battery_state_init(0.5, 298.15);
    double ic, id;
    hev_battery_power_limits(d, &st, 0.1, &ic, &id);
    assert_true(pc <= ic && pd <= id);
    free(d);
}

static void expect_file_error(const char *name, const char *text, const char *want)
{
    char path[1024];
    hev_test_write(name, text, path, sizeof path);
    hev_battery_def *d = malloc(sizeof *d);
    hev_error err;
    assert_int_not_equal(hev_battery_def_load(path, d, &err), HEV_OK);
    char buf[1600], full[1200];
    hev_error_format(&err, buf, sizeof buf);
    snprintf(full, sizeof full, "%s:%s", path, want);
    if (!strstr(buf, full))
        fail_msg("error '%s' does not contain '%s'", buf, full);
    free(d);
}

#define HEAD_                                                                    \
    "kind: battery\n"                                                            \
    "n_series: 2\n"                                                              \
    "n_parallel: 1\n"                                                            \
    "capacity_ah: 4\n"

static void bad_files_rejected(void **state)
{
    (void)state;
    /* typo in a key: line 8, column 18 (the value) */
    expect_file_error("bat_typo.yaml",
                      HEAD_
                      "tables:\n"
                      "  soc_pct: [0, 100]\n"
                      "  temp_c: [25]\n"
                      "  r_ohm_chq_ohm: [0.1, 0.1]\n",
                      "8:3: tables.r_ohm_chq_ohm: unknown key");
    /* wrong row length */
    expect_file_error("bat_row.yaml",
                      HEAD_
                      "tables:\n"
                      "  soc_pct: [0, 100]\n"
                      "  temp_c: [25]\n"
                      "  v_oc_v: [3.0, 3.5, 4.0]\n",
                      "8:3: tables.v_oc_v: expected 2 values");
    /* non-positive resistance */
    expect_file_error("bat_neg.yaml",
                      HEAD_
                      "tables:\n"
                      "  soc_pct: [0, 100]\n"
                      "  temp_c: [25]\n"
                      "  v_oc_v: [3.0, 4.0]\n"
                      "  r_ohm_ohm: [0.1, -0.1]\n",
                      "9:20: tables.r_ohm_ohm[1]: -0.1 must be > 0");
    /* SOC breakpoints not increasing */
    expect_file_error("bat_axis.yaml",
                      HEAD_
                      "tables:\n"
                      "  soc_pct: [0, 50, 40]\n",
                      "6:20: tables.soc_pct[2]: breakpoints must be strictly increasing");
    /* a missing table */
    expect_file_error("bat_missing.yaml",
                      HEAD_
                      "tables:\n"
                      "  soc_pct: [0, 100]\n"
                      "  temp_c: [25]\n"
                      "  v_oc_v: [3.0, 4.0]\n",
                      "5:1: tables.r_ohm_chg_ohm: required key is missing");
}

/* The store interface dispatches to the battery unchanged. */
static void store_dispatch(void **state)
{
    (void)state;
    hev_store *s = malloc(sizeof *s);
    hev_battery_def *d = malloc(sizeof *d);
    *d = hev_battery_def_default();
    hev_store_init_battery(s, d, 0.6, 298.15);
    hev_battery_state st = hev_battery_state_init(0.6, 298.15);
    hev_store_out a, b;
    assert_int_equal(hev_store_step_power(s, -5000.0, 1.0, &a), HEV_OK);
    assert_int_equal(hev_battery_step_power(d, &st, -5000.0, 1.0, &b), HEV_OK);
    assert_true(memcmp(&a, &b, sizeof a) == 0);
    assert_rel(hev_store_soc(s), st.soc, 1e-15);
    double pc, pd, qc, qd;
    hev_store_power_limits(s, 1.0, &pc, &pd);
    hev_battery_power_limits(d, &st, 1.0, &qc, &qd);
    assert_true(pc == qc && pd == qd);
    hev_error err;
    char path[1024];
    snprintf(path, sizeof path, "%s/batteries/seed_table33.yaml", HEV_DATA_DIR);
    assert_int_equal(hev_store_load(path, s, 0.5, 298.15, &err), HEV_OK);
    assert_int_equal(s->kind, HEV_STORE_BATTERY);
    assert_rel(hev_store_voltage(s), 144.04, 1e-13);
    free(s);
    free(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rc_step_response_closed_form),
        cmocka_unit_test(coulomb_counting_closed_form),
        cmocka_unit_test(thermal_steady_state),
        cmocka_unit_test(energy_balance_random_run),
        cmocka_unit_test(rc_heat_matches_quadrature),
        cmocka_unit_test(power_input_solves_and_limits),
        cmocka_unit_test(maximum_power_point),
        cmocka_unit_test(current_and_soc_limits),
        cmocka_unit_test(voltage_input),
        cmocka_unit_test(converges_as_dt_halves),
        cmocka_unit_test(table33_reproduced),
        cmocka_unit_test(round_trip_closed_form),
        cmocka_unit_test(peak_power_brackets),
        cmocka_unit_test(bad_files_rejected),
        cmocka_unit_test(store_dispatch),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
