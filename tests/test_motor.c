/* test_motor.c - motor/generator (seed Section 3.2): map, envelope, out-of-map
** loss model, step (Eqs. 3.22-3.34), bus current (Eqs. 3.35-3.36), files. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/check.h"
#include "hevsim/io.h"
#include "hevsim/motor.h"
#include "hevsim/units.h"

#define RPM HEV_RPM_TO_RADS

/* The seed's Table 3.2 (%), typed again here from the seed, independently of
** src/components/motor.c and data/motors/seed_table32.yaml. */
static const double t32_rpm[8] = {1400, 2100, 2800, 3500, 4200, 4900, 5600, 6300};
static const double t32_nm[7] = {34, 68, 103, 137, 162, 170, 205};
static const double t32[8][7] = {
    {94, 94, 92, 91, 89, 89, 89}, {95, 95, 94, 93, 92, 92, 91},
    {94, 96, 95, 94, 94, 93, 93}, {94, 96, 96, 95, 94, 94, 94},
    {94, 96, 96, 96, 95, 95, 94}, {93, 96, 97, 96, 96, 96, 95},
    {93, 96, 96, 96, 96, 96, 96}, {93, 96, 96, 96, 96, 96, 96},
};

/* P_max of the seed envelope: 80 N*m at 7000 rpm (Fig. 3.16). */
static const double P_MAX = 80.0 * 7000.0 * HEV_RPM_TO_RADS; /* 58643.06 W */

static hev_motor_def *load_def(const char *name)
{
    hev_motor_def *d = malloc(sizeof *d);
    hev_error err;
    char path[1024];
    assert_int_equal(hev_find_data(name, path, sizeof path), HEV_OK);
    if (hev_motor_def_load(path, d, &err) != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s", buf);
    }
    return d;
}

static void efficiency_exact_at_table_points(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    hev_motor_def *f = load_def("motors/seed_table32.yaml");
    hev_error err;
    assert_int_equal(hev_motor_def_validate(&d, &err), HEV_OK);
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 7; ++j) {
            double w = t32_rpm[i] * RPM, t = t32_nm[j], eta = t32[i][j] / 100.0;
            assert_close(hev_motor_efficiency(&d, t, w), eta, 1e-12);
            assert_close(hev_motor_efficiency(&d, -t, w), eta, 1e-12);  /* regen: same table */
            assert_close(hev_motor_efficiency(&d, -t, -w), eta, 1e-12); /* reverse motoring */
            assert_close(hev_motor_efficiency(f, t, w), eta, 1e-12);
            assert_close(hev_motor_efficiency(f, -t, w), eta, 1e-12);
        }
    /* Bilinear between: (3150 rpm, 85.5 N*m) is the centre of the cell with
    ** corners 96, 95, 96, 96 -> 95.75 %. */
    assert_close(hev_motor_efficiency(&d, 85.5, 3150 * RPM), 0.9575, 1e-12);
    free(f);
}

static void elec_power_at_grid_points(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    /* 3500 rpm = 366.519143 rad/s, 103 N*m: P_mech = 37751.4717 W, eta 0.96
    ** -> motoring P_e = P/eta = 39324.4497 W (Eq. 3.25), regenerating
    ** P_e = -eta*P = -36241.4129 W (Eq. 3.30). */
    double w = 3500 * RPM;
    assert_close(hev_motor_elec_power(&d, 103.0, w), 39324.4497, 1e-3);
    assert_close(hev_motor_elec_power(&d, -103.0, w), -36241.4129, 1e-3);
    /* 1400 rpm, 205 N*m: P = 30054.5697 W, eta 0.89 -> 33769.1795 W. */
    assert_close(hev_motor_elec_power(&d, 205.0, 1400 * RPM), 33769.1795, 1e-3);
    assert_close(hev_motor_elec_power(&d, -205.0, 1400 * RPM), -0.89 * 30054.5697, 1e-3);
    /* Loss power = P_e - P_mech >= 0 in both quadrants. */
    assert_close(hev_motor_loss_power(&d, 103.0, w), 39324.4497 - 37751.4717, 1e-3);
    assert_close(hev_motor_loss_power(&d, -103.0, w), 37751.4717 - 36241.4129, 1e-3);
}

static void envelope_and_constant_power(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    double wc = P_MAX / 220.0; /* corner 266.559 rad/s = 2545.45 rpm */
    assert_close(hev_motor_max_torque(&d, 0.0), 220.0, 1e-12);
    assert_close(hev_motor_max_torque(&d, 1000 * RPM), 220.0, 1e-12);
    assert_close(hev_motor_max_torque(&d, wc), 220.0, 1e-9);
    assert_close(hev_motor_max_torque(&d, 7000 * RPM), 80.0, 1e-9);
    assert_close(hev_motor_max_torque(&d, -7000 * RPM), 80.0, 1e-9);
    assert_close(hev_motor_max_regen_torque(&d, 7000 * RPM), 80.0, 1e-9);
    /* Constant power between the corner and max speed: tau*w = P_max exactly
    ** at the breakpoints, within 1e-3 between (chord of a hyperbola lies
    ** above it by at most (r-1)^2/(4r), r = 1.06 -> 8.5e-4). */
    for (int k = 0; k <= 400; ++k) {
        double w = wc + (7000 * RPM - wc) * k / 400.0;
        double p = hev_motor_max_torque(&d, w) * w;
        assert_true(p >= P_MAX * (1.0 - 1e-12));
        assert_true(p <= P_MAX * (1.0 + 1e-3));
    }
    for (int i = 1; i < d.max_torque.n; ++i)
        assert_rel(d.max_torque.y[i] * d.max_torque.x[i], P_MAX, 1e-12);
    /* Beyond max speed no motoring torque; regeneration still allowed. */
    assert_true(hev_motor_max_torque(&d, 7100 * RPM) == 0.0);
    assert_true(hev_motor_max_regen_torque(&d, 7100 * RPM) > 0.0);
}

static hev_motor_outputs step1(const hev_motor_def *d, double demand, double w, double acc,
                               bool passive)
{
    hev_motor_state st = hev_motor_state_init();
    hev_motor_inputs in = {.torque_demand = demand, .speed = w, .accel = acc, .v_bus = 375.0,
                           .passive = passive};
    hev_motor_outputs out;
    assert_int_equal(hev_motor_step(d, &st, &in, 0.1, &out), HEV_OK);
    return out;
}

static void demand_beyond_envelope_is_clipped_and_flagged(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    d.inertia = 0.0;
    hev_motor_outputs o = step1(&d, 300.0, 1000 * RPM, 0.0, false);
    assert_true(o.limited);
    assert_close(o.torque_em, 220.0, 1e-12);
    assert_close(o.torque, 220.0, 1e-12);
    assert_int_equal(o.mode, HEV_MOTOR_PROPULSION);
    /* Regenerating at 5000 rpm: limit P_max / w. */
    o = step1(&d, -300.0, 5000 * RPM, 0.0, false);
    assert_true(o.limited);
    assert_true(o.torque_em >= -P_MAX / (5000 * RPM) * (1 + 1e-3));
    assert_true(o.torque_em <= -P_MAX / (5000 * RPM));
    assert_int_equal(o.mode, HEV_MOTOR_REGEN);
    assert_true(o.current < 0.0); /* fed to the bus */
    /* Inside the envelope: not limited, delivered = demand. */
    o = step1(&d, 103.0, 3500 * RPM, 0.0, false);
    assert_false(o.limited);
    assert_close(o.torque, 103.0, 1e-12);
    assert_close(o.p_elec, 39324.4497, 1e-3);
    assert_close(o.current, 39324.4497 / 375.0, 1e-5); /* Eq. 3.27: 104.865 A */
    /* Reverse motoring uses the motoring envelope. */
    o = step1(&d, -300.0, -1000 * RPM, 0.0, false);
    assert_true(o.limited);
    assert_close(o.torque_em, -220.0, 1e-12);
    assert_int_equal(o.mode, HEV_MOTOR_PROPULSION);
    /* Above max speed: no motoring torque. */
    o = step1(&d, 50.0, 7200 * RPM, 0.0, false);
    assert_true(o.limited);
    assert_true(o.torque_em == 0.0);
}

static void finite_everywhere(void **state)
{
    (void)state;
    const char *files[] = {"motors/seed_table32.yaml", "motors/prius_mg1.yaml",
                           "motors/prius_mg2.yaml", "motors/bev_leaf_em61.yaml"};
    for (int fi = 0; fi < 4; ++fi) {
        hev_motor_def *d = load_def(files[fi]);
        d->spin_viscous = 0.01;
        d->spin_coulomb = 0.3;
        d->spin_static = 1.0;
        for (int i = -60; i <= 60; ++i) {
            double w = i * 250.0 * RPM; /* -15000 .. 15000 rpm, 0 included */
            for (int j = -60; j <= 60; ++j) {
                double t = j * 5.0; /* -300 .. 300 N*m, 0 included */
                double eta = hev_motor_efficiency(d, t, w);
                assert_finite(eta);
                assert_true(eta >= d->eta_floor && eta <= 1.0);
                double pe = hev_motor_elec_power(d, t, w);
                assert_finite(pe);
                assert_true(pe - t * w >= -1e-9 * (1.0 + fabs(t * w))); /* loss >= 0 */
                hev_motor_outputs o = step1(d, t, w, j * 10.0, (i + j) % 7 == 0);
                assert_finite(o.torque);
                assert_finite(o.p_elec);
                assert_finite(o.current);
                assert_finite(o.p_loss);
                if (o.mode != HEV_MOTOR_SPINNING)
                    assert_close(o.efficiency, hev_motor_efficiency(d, o.torque_em, w), 1e-12);
            }
        }
        /* Zero torque: no electrical power (Eq. 3.35 at tau = 0). */
        assert_true(hev_motor_elec_power(d, 0.0, 3000 * RPM) == 0.0);
        assert_true(hev_motor_elec_power(d, 0.0, 0.0) == 0.0);
        /* Stall: positive, finite copper loss. */
        assert_true(hev_motor_elec_power(d, 100.0, 0.0) > 0.0);
        free(d);
    }
}

static void loss_fit_matches_table(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    /* Table 3.2 is rounded to 1 %, so a 4-term loss model cannot do better
    ** than about +-0.5 points. Tolerance: RMS <= 0.6 points, worst point <=
    ** 2.5 points, recomputed here from the coefficients. */
    for (int q = 0; q < 2; ++q) {
        const hev_motor_loss_fit *f = q ? &d.fit_regen : &d.fit_motor;
        assert_true(f->valid);
        assert_true(f->k_c >= 0 && f->k_i >= 0 && f->k_w >= 0 && f->c >= 0);
        double s2 = 0, worst = 0;
        for (int i = 0; i < 8; ++i)
            for (int j = 0; j < 7; ++j) {
                double w = t32_rpm[i] * RPM, t = t32_nm[j], p = t * w;
                double loss = f->k_c * t * t + f->k_i * w + f->k_w * w * w * w + f->c;
                double eta = q ? (p - loss) / p : p / (p + loss);
                double e = eta - t32[i][j] / 100.0;
                s2 += e * e;
                worst = fmax(worst, fabs(e));
            }
        double rms = sqrt(s2 / 56.0);
        assert_true(rms <= 0.006);
        assert_true(worst <= 0.025);
        assert_close(rms, f->rms_eta, 1e-12);
    }
    /* Continuity across the map's box edges (the table/fit ratio rule). */
    double w0 = 1400 * RPM;
    assert_rel(hev_motor_elec_power(&d, 100.0, w0 * (1 - 1e-9)),
               hev_motor_elec_power(&d, 100.0, w0), 1e-6);
    assert_rel(hev_motor_elec_power(&d, 34.0 * (1 - 1e-9), 3000 * RPM),
               hev_motor_elec_power(&d, 34.0, 3000 * RPM), 1e-6);
    assert_rel(hev_motor_elec_power(&d, -205.0 * (1 + 1e-9), 5000 * RPM),
               hev_motor_elec_power(&d, -205.0, 5000 * RPM), 1e-6);
    /* Outside the map, motoring: eta reported = P_mech / P_elec. */
    double w = 500 * RPM;
    assert_rel(hev_motor_efficiency(&d, 100.0, w), 100.0 * w / hev_motor_elec_power(&d, 100.0, w),
               1e-12);
    /* Below the lowest torque the loss is proportional to |tau|: P_e - P_m
    ** halves when tau halves (same speed). */
    double l10 = hev_motor_loss_power(&d, 10.0, 3000 * RPM);
    double l5 = hev_motor_loss_power(&d, 5.0, 3000 * RPM);
    assert_true(l10 > 0.0);
    /* loss = s*(k_c tau^2 + rest)*tau/tau0: ratio 2*(k_c*100 + r)/(k_c*25 + r) */
    double r = d.fit_motor.k_i * 3000 * RPM + d.fit_motor.k_w * pow(3000 * RPM, 3) + d.fit_motor.c;
    assert_rel(l10 / l5, 2.0 * (d.fit_motor.k_c * 100.0 + r) / (d.fit_motor.k_c * 25.0 + r), 1e-9);
}

/* Energy audit over a run: electrical energy in = load work + rotor kinetic
** energy + spin loss + electrical loss. Constant acceleration, the step's
** speed taken at the step midpoint, so sum(J*a*w_mid*dt) = J*w_end^2/2
** exactly. */
static void energy_balance_and_inertia(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    d.spin_viscous = 0.02;
    d.spin_coulomb = 0.4;
    hev_motor_state st = hev_motor_state_init();
    const double dt = 0.01, acc = 100.0; /* rad/s^2: 0 -> 300 rad/s in 3 s */
    const int n = 300;
    double e_load = 0.0;
    for (int k = 0; k < n; ++k) {
        double wm = acc * (k + 0.5) * dt;
        hev_motor_inputs in = {.torque_demand = 60.0, .speed = wm, .accel = acc, .v_bus = 375.0};
        hev_motor_outputs o;
        assert_int_equal(hev_motor_step(&d, &st, &in, dt, &o), HEV_OK);
        assert_false(o.limited);
        /* per step: P_e = P_mech + P_loss, P_mech = load + spin + inertia */
        assert_close(o.p_elec, o.p_mech + o.p_loss, 1e-9 * fabs(o.p_elec));
        assert_true(o.p_loss > 0.0);
        assert_close(o.p_mech, o.torque * wm + o.p_spin + d.inertia * acc * wm, 1e-9 * o.p_mech);
        assert_close(o.torque, 60.0, 1e-12);
        e_load += o.torque * wm * dt;
    }
    double w_end = acc * n * dt;
    double e_kin = 0.5 * d.inertia * w_end * w_end;
    assert_rel(st.e_mech, e_load + e_kin + st.e_spin, 1e-12);
    assert_rel(st.e_elec, st.e_mech + st.e_loss, 1e-12);
    /* Closed form of the spin energy: sum (a2*w + a3)*w*dt with w = a*t_mid. */
    double e_spin = 0.0;
    for (int k = 0; k < n; ++k) {
        double wm = acc * (k + 0.5) * dt;
        e_spin += (0.02 * wm + 0.4) * wm * dt;
    }
    assert_rel(st.e_spin, e_spin, 1e-12);

    /* Inertia alone: zero load, no spin loss -> tau_em = J*dw/dt (Eq. 3.22). */
    hev_motor_def d0 = hev_motor_def_default();
    hev_motor_outputs o = step1(&d0, 0.0, 200.0, 150.0, false);
    assert_close(o.torque_em, 0.035 * 150.0, 1e-12);
    assert_close(o.torque, 0.0, 1e-12);
    o = step1(&d0, 0.0, 200.0, -150.0, false); /* decelerating: rotor energy regenerated */
    assert_close(o.torque_em, -0.035 * 150.0, 1e-12);
    assert_int_equal(o.mode, HEV_MOTOR_REGEN);
}

static void spinning_and_friction(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    d.inertia = 0.0;
    d.spin_viscous = 0.01; /* N*m*s/rad */
    d.spin_coulomb = 0.5;  /* N*m */
    d.spin_static = 2.0;   /* N*m */
    /* Eq. 3.34: passive at +300 rad/s -> -(0.01*300 + 0.5) = -3.5 N*m. */
    hev_motor_outputs o = step1(&d, 50.0, 300.0, 0.0, true);
    assert_int_equal(o.mode, HEV_MOTOR_SPINNING);
    assert_close(o.torque, -3.5, 1e-12);
    assert_true(o.p_elec == 0.0 && o.current == 0.0);
    assert_close(o.p_spin, 3.5 * 300.0, 1e-9);
    o = step1(&d, 50.0, -300.0, 0.0, true);
    assert_close(o.torque, 3.5, 1e-12); /* opposes rotation either way */
    /* Regen: the spin loss helps braking (Fig. 3.12), tau_regen = -100 + 3.5. */
    o = step1(&d, -100.0, 300.0, 0.0, false);
    assert_close(o.torque_em, -96.5, 1e-12);
    assert_close(o.torque, -100.0, 1e-12);
    /* Propulsion: tau_mot = demand + spin (Eq. 3.22). */
    o = step1(&d, 100.0, 300.0, 0.0, false);
    assert_close(o.torque_em, 103.5, 1e-12);
    /* Standstill: static friction alpha1 opposes the applied torque. */
    o = step1(&d, 10.0, 0.0, 0.0, false);
    assert_close(o.torque_em, 12.0, 1e-12);
    assert_int_equal(o.mode, HEV_MOTOR_PROPULSION);
    assert_true(o.p_elec > 0.0); /* stall copper loss */
}

static void bus_current_trace(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    double w[5] = {3500 * RPM, 3500 * RPM, 1000 * RPM, 2000 * RPM, 0.0};
    double tq[5] = {103.0, -103.0, 400.0, 0.0, 0.0};
    double cur[5], pe[5], ta[5];
    unsigned char lim[5];
    assert_int_equal(hev_motor_bus_current_trace(&d, 5, w, tq, 375.0, cur, pe, ta, lim), HEV_OK);
    assert_close(cur[0], 104.8652, 1e-4);  /* 39324.4497 W / 375 V */
    assert_close(cur[1], -96.64377, 1e-4); /* -36241.4129 W / 375 V */
    assert_true(lim[2] && ta[2] == 220.0); /* Eq. 3.35: min(demand, tau_max) */
    assert_close(pe[2], hev_motor_elec_power(&d, 220.0, 1000 * RPM), 1e-9);
    assert_true(cur[3] == 0.0 && cur[4] == 0.0);
    for (int k = 0; k < 5; ++k)
        assert_close(cur[k] * 375.0, pe[k], 1e-9 * (1 + fabs(pe[k])));
    double bad_v = 0.0;
    assert_int_equal(hev_motor_bus_current_trace(&d, 5, w, tq, bad_v, cur, NULL, NULL, NULL),
                     HEV_ERR_ARG);
}

/* Example 3.4 bounds: with the Fig. 3.16 envelope, the Table 3.2 map and
** V_bus = 375 V, the largest currents the motor can take over Fig. 3.14's
** speed range (0-3500 rpm) under Fig. 3.15's demands (-300..+400 N*m) must
** span about Fig. 3.17's -150..+200 A. Hand estimate: regen at 3500 rpm,
** P_max*eta/V = 58643*0.9408/375 = -147 A; motoring at the corner, P_max/eta/V
** with eta ~0.92 (just beyond the map's 205 N*m) = 170 A. Tolerance: the
** figure's axis, read to about 10 %. */
static void example_34_current_bounds(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    double lo = 0.0, hi = 0.0;
    for (int k = 0; k <= 3500; k += 5) {
        double w[2] = {k * RPM, k * RPM}, tq[2] = {400.0, -300.0}, cur[2];
        assert_int_equal(hev_motor_bus_current_trace(&d, 2, w, tq, 375.0, cur, NULL, NULL, NULL),
                         HEV_OK);
        hi = fmax(hi, cur[0]);
        lo = fmin(lo, cur[1]);
    }
    /* 3500 rpm: tau_max = P_max/w = 160 N*m (+ <= 1e-3 chord overshoot), in the
    ** map: eta = 95 - (160-137)/(162-137) = 94.08 % -> -147.125 A. */
    assert_close(lo, -58643.06 * 0.9408 / 375.0, 0.15);
    assert_true(lo >= -165.0 && lo <= -135.0);
    assert_true(hi >= 150.0 && hi <= 220.0);
}

static void preset_files(void **state)
{
    (void)state;
    hev_motor_def *d = load_def("motors/prius_mg2.yaml");
    assert_close(hev_motor_max_torque(d, 1000 * RPM), 207.0, 1e-12);
    assert_rel(hev_motor_max_torque(d, 10000 * RPM) * 10000 * RPM, 60000.0, 1e-3);
    assert_true(hev_motor_max_torque(d, 13600 * RPM) == 0.0);
    /* Scaled map: the seed's 1400 rpm / 34 N*m cell at 2700 rpm / 31.9909 N*m. */
    assert_close(hev_motor_efficiency(d, 31.9909, 2700 * RPM), 0.94, 1e-12);
    assert_close(hev_motor_efficiency(d, 192.8864, 12150 * RPM), 0.96, 1e-12);
    assert_close(d->inertia, 0.026, 1e-15);
    free(d);
    d = load_def("motors/bev_leaf_em61.yaml");
    assert_close(hev_motor_max_torque(d, 2000 * RPM), 280.0, 1e-12);
    assert_rel(hev_motor_max_torque(d, 10000 * RPM) * 10000 * RPM, 80000.0, 1e-3);
    free(d);
    d = load_def("motors/prius_mg1.yaml");
    assert_rel(hev_motor_max_torque(d, 9000 * RPM) * 9000 * RPM, 42000.0, 1e-3);
    free(d);
    /* The seed file and the built-in default agree. */
    d = load_def("motors/seed_table32.yaml");
    hev_motor_def def = hev_motor_def_default();
    for (int k = 0; k <= 80; ++k) {
        double w = k * 100.0 * RPM;
        assert_rel(hev_motor_max_torque(d, w) + 1.0, hev_motor_max_torque(&def, w) + 1.0, 1e-6);
        assert_rel(hev_motor_elec_power(d, 150.0, w) + 1.0,
                   hev_motor_elec_power(&def, 150.0, w) + 1.0, 1e-6);
    }
    free(d);
}

static void expect_file_error(const char *text, const char *want)
{
    char path[1024];
    hev_test_write("bad_motor.yaml", text, path, sizeof path);
    hev_error err;
    hev_motor_def *d = malloc(sizeof *d);
    assert_int_not_equal(hev_motor_def_load(path, d, &err), HEV_OK);
    free(d);
    char buf[1600];
    hev_error_format(&err, buf, sizeof buf);
    if (!strstr(buf, want))
        fail_msg("error '%s' does not contain '%s'", buf, want);
    /* `hevsim check` goes through the kind registry to the same reader. */
    hev_error err2;
    assert_int_not_equal(hev_check_file(path, &err2), HEV_OK);
    char buf2[1600];
    hev_error_format(&err2, buf2, sizeof buf2);
    assert_string_equal(buf, buf2);
}

#define HEAD                                                                    \
    "kind: motor\n"                 /* 1 */                                     \
    "inertia_kgm2: 0.03\n"          /* 2 */                                     \
    "max_speed_rpm: 7000\n"         /* 3 */                                     \
    "max_torque:\n"                 /* 4 */                                     \
    "  peak_torque_nm: 220\n"       /* 5 */                                     \
    "  max_power_kw: 58.6\n"        /* 6 */                                     \
    "efficiency:\n"                 /* 7 */                                     \
    "  speed_rpm: [1400, 2100]\n"   /* 8 */

static void bad_files_rejected_with_location(void **state)
{
    (void)state;
    expect_file_error(HEAD "  torque_nm: [34, 68, 103]\n"
                           "  efficiency_pct:\n"
                           "    - [94, 94, 92]\n"
                           "    - [95, 95, 104]\n",
                      "/bad_motor.yaml:12:16: efficiency.efficiency_pct[1][2]: efficiency 104 % "
                      "is outside (0, 100]");
    expect_file_error(HEAD "  torque_nm: [0, 68, 103]\n"
                           "  efficiency_pct: [[94, 94, 92], [95, 95, 94]]\n",
                      "/bad_motor.yaml:9:15: efficiency.torque_nm[0]: torque breakpoints must be > 0");
    expect_file_error(HEAD "  torque_nm: [34, 68, 103]\n"
                           "  efficiency_pct: [[94, 94, 92], [95, ~, 94]]\n",
                      "/bad_motor.yaml:10:39: efficiency.efficiency_pct[1][1]: an efficiency map "
                      "may not have empty cells");
    expect_file_error(HEAD "  torque_nm: [34, 68, 103]\n"
                           "  efficiency_pct: [[94, 94, 92], [95, 95, 94]]\n"
                           "inertia_kg: 2\n",
                      "/bad_motor.yaml:11:13: inertia_kg: unknown key 'inertia_kg'");
    expect_file_error("kind: motor\ninertia_kgm2: 0.03\nmax_speed_rpm: 7000\n"
                      "max_torque:\n  speed_rpm: [0, 3000]\n  torque_nm: [220, -5]\n"
                      "efficiency:\n  speed_rpm: [1400]\n  torque_nm: [34]\n"
                      "  efficiency_pct: [[94]]\n",
                      "/bad_motor.yaml:6:20: max_torque.torque_nm[1]: torque limit must be >= 0");
    expect_file_error("kind: motor\ninertia_kgm2: 0.03\nmax_speed_rpm: 7000\n",
                      "/bad_motor.yaml:1:1: max_torque: required key is missing");
    expect_file_error("kind: motor\ninertia_kgm2: -1\n",
                      "/bad_motor.yaml:2:15: inertia_kgm2: -1 is outside the allowed range");
}

static void bad_inputs_rejected(void **state)
{
    (void)state;
    hev_motor_def d = hev_motor_def_default();
    hev_motor_state st = hev_motor_state_init();
    hev_motor_outputs o;
    hev_motor_inputs in = {.torque_demand = 10, .speed = 100, .accel = 0, .v_bus = 0.0};
    assert_int_equal(hev_motor_step(&d, &st, &in, 0.1, &o), HEV_ERR_ARG);
    in.v_bus = 375.0;
    in.speed = NAN;
    assert_int_equal(hev_motor_step(&d, &st, &in, 0.1, &o), HEV_ERR_ARG);
    assert_true(st.e_elec == 0.0);
    /* validate names the field; an unprepared def is refused. */
    hev_error err;
    d.inertia = -1.0;
    assert_int_equal(hev_motor_def_validate(&d, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "motor.inertia");
    d = hev_motor_def_default();
    d.fit_motor.valid = false;
    assert_int_not_equal(hev_motor_def_validate(&d, &err), HEV_OK);
    d.eff_motor.z[2][3] = 1.2;
    assert_int_equal(hev_motor_def_prepare(&d, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "motor.eff_motor");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(efficiency_exact_at_table_points),
        cmocka_unit_test(elec_power_at_grid_points),
        cmocka_unit_test(envelope_and_constant_power),
        cmocka_unit_test(demand_beyond_envelope_is_clipped_and_flagged),
        cmocka_unit_test(finite_everywhere),
        cmocka_unit_test(loss_fit_matches_table),
        cmocka_unit_test(energy_balance_and_inertia),
        cmocka_unit_test(spinning_and_friction),
        cmocka_unit_test(bus_current_trace),
        cmocka_unit_test(example_34_current_bounds),
        cmocka_unit_test(preset_files),
        cmocka_unit_test(bad_files_rejected_with_location),
        cmocka_unit_test(bad_inputs_rejected),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
