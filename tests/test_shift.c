/* test_shift.c - transmission controller (Eqs. 3.77-3.84): exact shift
** inequalities, shift duration, minimum time in gear, lock-up, and no gear
** hunting over the UDDS and US06 speed traces. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/gearbox.h"
#include "hevsim/shift.h"
#include "hevsim/units.h"

static double const_200(const void *ctx, double w)
{
    (void)ctx;
    (void)w;
    return 200.0;
}

static double const_80(const void *ctx, double w)
{
    (void)ctx;
    (void)w;
    return 80.0;
}

static hev_shift_input ice_input(double w_out, double tau_in)
{
    hev_shift_input in;
    memset(&in, 0, sizeof in);
    in.source = HEV_SHIFT_ICE;
    in.w_out = w_out;
    in.tau_in = tau_in;
    in.tc_locked = true;
    in.eng_tmax = const_200;
    in.mot_tmax = const_80;
    return in;
}

/* Up-shift exactly when the load predicted in the next gear <= L_up_f. */
static void upshift_inequality(void **s)
{
    (void)s;
    hev_shift_def d = hev_shift_def_default();
    const double g1 = 4.171, g2 = 2.340;
    double w_in = 3000.0 * HEV_RPM_TO_RADS;
    double w_out = w_in / g1;
    /* predicted L = tau*g1/g2/200 = 0.50 at tau = 100*g2/g1 */
    double tau_edge = 0.50 * 200.0 * g2 / g1;
    hev_shift_state st;
    hev_shift_output o;
    hev_shift_state_init(&st, 1);
    hev_shift_input in = ice_input(w_out, 0.999 * tau_edge);
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_rel(o.w_in, w_in, 1e-14);
    assert_rel(o.load_up, 0.999 * 0.50, 1e-12);
    assert_true(o.up_cmd);
    assert_int_equal(o.shift, 1);
    assert_int_equal(o.gear, 2);
    hev_shift_state_init(&st, 1);
    in.tau_in = 1.001 * tau_edge;
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_false(o.up_cmd);
    assert_int_equal(o.gear, 1);
    /* light load but the next gear would drop below w_up_min (1300 rpm):
       2000 rpm * 2.340/4.171 = 1122 rpm */
    hev_shift_state_init(&st, 1);
    in = ice_input(2000.0 * HEV_RPM_TO_RADS / g1, 5.0);
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_false(o.up_cmd);
    /* EV / hybrid sources use the motor / the sum */
    hev_shift_state_init(&st, 1);
    in = ice_input(w_out, 10.0);
    in.source = HEV_SHIFT_EV;
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_rel(o.load_rate, 10.0 / 80.0, 1e-15);
    in.source = HEV_SHIFT_HYBRID;
    hev_shift_state_init(&st, 1);
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_rel(o.load_rate, 10.0 / 280.0, 1e-15);
    in.mot_tmax = NULL;
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_ERR_ARG);
}

/* Down-shift when L_r > L_dn_f (and the lower gear is not overspeed), or lugging. */
static void downshift_inequality(void **s)
{
    (void)s;
    hev_shift_def d = hev_shift_def_default();
    const double g3 = 1.521;
    double w_out = 2000.0 * HEV_RPM_TO_RADS / g3;
    hev_shift_state st;
    hev_shift_output o;
    hev_shift_state_init(&st, 3);
    hev_shift_input in = ice_input(w_out, 0.901 * 200.0);
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_true(o.dn_cmd);
    assert_int_equal(o.gear, 2);
    hev_shift_state_init(&st, 3);
    in.tau_in = 0.899 * 200.0;
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_false(o.dn_cmd || o.up_cmd);
    assert_int_equal(o.gear, 3);
    /* full load at 4500 rpm in 3rd: 2nd would give 6923 rpm > 6000: no down-shift */
    hev_shift_state_init(&st, 3);
    in = ice_input(4500.0 * HEV_RPM_TO_RADS / g3, 199.0);
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_false(o.dn_cmd);
    /* lugging: 900 rpm < 1000 rpm forces a down-shift even at light load */
    hev_shift_state_init(&st, 3);
    in = ice_input(900.0 * HEV_RPM_TO_RADS / g3, 20.0);
    assert_int_equal(hev_shift_step(&d, &st, &in, 0.1, &o), HEV_OK);
    assert_true(o.dn_cmd);
    /* hysteresis is required by validation */
    hev_error e;
    d.l_up_f = 0.9;
    assert_int_equal(hev_shift_def_validate(&d, &e), HEV_ERR_VALUE);
    assert_string_equal(e.key, "downshift_load_fraction");
}

/* Eq. 3.83 shift duration; minimum time in gear; Eq. 3.84 lock-up. */
static void timing_and_lockup(void **s)
{
    (void)s;
    hev_shift_def d = hev_shift_def_default(); /* t_gsh 0.5 s, t_min 2 s */
    const double dt = 0.1, g1 = 4.171;
    hev_shift_state st;
    hev_shift_output o;
    hev_shift_state_init(&st, 1);
    double w_out = 3000.0 * HEV_RPM_TO_RADS / g1;
    hev_shift_input in = ice_input(w_out, 5.0); /* light: up-shift wanted everywhere */
    int shifts = 0, shifting_steps = 0;
    long last_shift = -1000;
    for (long k = 0; k < 200; ++k) {
        /* keep the input speed at 3000 rpm in whatever gear: w_out follows */
        in.w_out = 3000.0 * HEV_RPM_TO_RADS / d.ratio[st.gear - 1];
        assert_int_equal(hev_shift_step(&d, &st, &in, dt, &o), HEV_OK);
        if (o.shifting) {
            ++shifting_steps;
            assert_false(o.lockup);
        }
        if (o.shift) {
            ++shifts;
            /* after a shift: 0.5 s shifting + 2 s in gear before the next */
            if (last_shift >= 0)
                assert_true((double)(k - last_shift) * dt >= 0.5 + 2.0 - 1e-9);
            last_shift = k;
        }
        assert_true(o.gear >= 1 && o.gear <= 6);
    }
    assert_int_equal(shifts, 5);                /* 1 -> 6 */
    assert_int_equal(shifting_steps, 5 * 5);    /* 0.5 s / 0.1 s per shift */
    assert_int_equal(o.gear, 6);
    /* steady output in 6th: locked (w_in = 3000 rpm >= 1100 rpm) */
    assert_true(o.lockup);
    /* a one-step blip of 10 rad/s^2 is filtered (HEV_SHIFT_ACCEL_TAU = 0.5 s:
    ** 2 rad/s^2 seen): still locked */
    in.w_out += 10.0 * dt;
    assert_int_equal(hev_shift_step(&d, &st, &in, dt, &o), HEV_OK);
    assert_true(o.lockup);
    /* output accelerating at 10 rad/s^2 (> 5) for 2 s: the filtered value
    ** 10 (1 - 0.8^21) = 9.9 rad/s^2 > 5: not locked */
    for (int k = 0; k < 20; ++k) {
        in.w_out += 10.0 * dt;
        assert_int_equal(hev_shift_step(&d, &st, &in, dt, &o), HEV_OK);
    }
    assert_false(o.lockup);
    /* standstill: straight back to first gear */
    in.w_out = 0.0;
    assert_int_equal(hev_shift_step(&d, &st, &in, dt, &o), HEV_OK);
    assert_int_equal(o.gear, 1);
    /* unlocked: the input speed is w_tc_out/s_r (Eq. 3.78) */
    assert_rel(hev_shift_input_speed(2.0, 100.0, false, 0.8), 250.0, 1e-15);
    assert_rel(hev_shift_input_speed(2.0, 100.0, true, 0.8), 200.0, 1e-15);
    /* overrun (s_r > 1: the wheels drive, the pump idles): the gearbox input */
    assert_rel(hev_shift_input_speed(2.0, 100.0, false, 1.5), 200.0, 1e-15);
    assert_rel(hev_shift_input_speed(2.0, 100.0, false, 1.0), 200.0, 1e-15);
}

/* ---- drive-cycle check --------------------------------------------------------- */

#define MAXPTS 2000

/* Reads "time_s,speed_mps" CSV (header line first). Returns the count. */
static int read_trace(const char *rel, double *t, double *v)
{
    char path[1024];
    hev_test_shared(rel, path, sizeof path);
    FILE *f = fopen(path, "r");
    if (!f)
        fail_msg("cannot open %s", path);
    char line[256];
    int n = 0;
    if (!fgets(line, sizeof line, f))
        fail_msg("empty %s", path);
    while (n < MAXPTS && fgets(line, sizeof line, f))
        if (sscanf(line, "%lf,%lf", &t[n], &v[n]) == 2)
            ++n;
    fclose(f);
    return n;
}

/* Engine full-load torque of a 2.5 L gasoline engine, N*m vs rad/s
** (generic shape: 120 N*m at 600 rpm, 200 at 1500, 230 at 4500, 200 at
** 6000, 150 at 6500). */
static double engine_tmax(const void *ctx, double w)
{
    (void)ctx;
    static const double rpm[] = {600, 1500, 4500, 6000, 6500};
    static const double tq[] = {120, 200, 230, 200, 150};
    double n = w * HEV_RADS_TO_RPM;
    if (n <= rpm[0])
        return tq[0];
    for (int i = 1; i < 5; ++i)
        if (n <= rpm[i])
            return tq[i - 1] + (tq[i] - tq[i - 1]) * (n - rpm[i - 1]) / (rpm[i] - rpm[i - 1]);
    return tq[4];
}

typedef struct cycle_stats {
    int shifts, up, down;
    int reversals_fast; /* opposite shift less than t_min_gear + t_gsh after the last */
    int hunts;          /* opposite shifts within 10 s at the same operating
                           point (|dv| < 1.5 m/s and |da| < 0.15 m/s^2) */
    int gear_min, gear_max;
    double max_w_in;    /* rad/s */
} cycle_stats;

/*
** Load estimate (documented in docs/transmission.md): mid-size car, mass
** 1500 kg (x1.05 for rotating parts in the inertia term), C_rr 0.010,
** C_d*A = 0.66 m^2, air 1.2 kg/m^3, wheel radius 0.31 m, final drive 3.2.
** Trace interpolated linearly to dt = 0.1 s; acceleration from the trace's
** 1-s segments; demand at the converter input = wheel torque /(fd*g*eta),
** limited below at -20 N*m (engine drag; the brakes take the rest).
** Converter assumed locked for the speed estimate.
*/
static cycle_stats run_trace(const double *t, const double *v, int n, const hev_shift_def *d)
{
    const double m = 1500.0, crr = 0.010, cda = 0.66, rho = 1.2, rw = 0.31, fd = 3.2;
    const double dt = 0.1;
    hev_gearbox_def gb = hev_gearbox_def_default();
    hev_shift_state st;
    hev_shift_state_init(&st, 1);
    cycle_stats cs = {0, 0, 0, 0, 0, 99, 0, 0.0};
    long steps = (long)((t[n - 1] - t[0]) / dt);
    long last_k = -100000;
    int last_dir = 0;
    double last_v = 0.0, last_a = 0.0;
    for (long k = 0; k <= steps; ++k) {
        double tk = t[0] + (double)k * dt;
        int i = (int)((tk - t[0]) / (t[1] - t[0]));
        if (i >= n - 1)
            i = n - 2;
        double fr = (tk - t[i]) / (t[i + 1] - t[i]);
        double vk = v[i] + fr * (v[i + 1] - v[i]);
        double a = (v[i + 1] - v[i]) / (t[i + 1] - t[i]);
        double force = m * HEV_G0 * crr * (vk > 0.01 ? 1.0 : 0.0) + 0.5 * rho * cda * vk * vk +
                       1.05 * m * a;
        double g = d->ratio[st.gear - 1];
        double tau_in = force * rw / (fd * g * hev_gearbox_eta(&gb, st.gear));
        if (tau_in < -20.0)
            tau_in = -20.0;
        hev_shift_input in;
        memset(&in, 0, sizeof in);
        in.source = HEV_SHIFT_ICE;
        in.w_out = vk / rw * fd;
        in.tau_in = tau_in;
        in.tc_locked = true;
        in.eng_tmax = engine_tmax;
        hev_shift_output o;
        assert_int_equal(hev_shift_step(d, &st, &in, dt, &o), HEV_OK);
        if (o.gear < cs.gear_min)
            cs.gear_min = o.gear;
        if (o.gear > cs.gear_max)
            cs.gear_max = o.gear;
        if (o.w_in > cs.max_w_in)
            cs.max_w_in = o.w_in;
        if (o.shift && vk > 0.05) {
            ++cs.shifts;
            if (o.shift > 0)
                ++cs.up;
            else
                ++cs.down;
            if (last_dir && o.shift != last_dir &&
                (double)(k - last_k) * dt < d->t_min_gear + d->t_gsh - 1e-9)
                ++cs.reversals_fast;
            if (last_dir && o.shift != last_dir && (double)(k - last_k) * dt < 10.0 &&
                fabs(vk - last_v) < 1.5 && fabs(a - last_a) < 0.15)
                ++cs.hunts;
            last_v = vk;
            last_a = a;
            last_k = k;
            last_dir = o.shift;
        }
    }
    return cs;
}

static cycle_stats run_cycle(const char *rel)
{
    static double t[MAXPTS], v[MAXPTS];
    int n = read_trace(rel, t, v);
    assert_true(n > 100);
    hev_gearbox_def gb = hev_gearbox_def_default();
    hev_shift_def d = hev_shift_def_default();
    hev_shift_def_set_gearbox(&d, &gb);
    hev_error e;
    assert_int_equal(hev_shift_def_validate(&d, &e), HEV_OK);
    return run_trace(t, v, n, &d);
}

/* The hunting metric can fail: a controller without hysteresis and without
** a minimum time in gear (not accepted by validation) hunts at a steady
** 85 km/h (0.001 m/s^2 acceleration); the validated default holds
** its gear. */
static void hunting_metric_detects_hunting(void **s)
{
    (void)s;
    static double t[400], v[400];
    for (int i = 0; i < 400; ++i) {
        t[i] = i;
        v[i] = 23.6 + 0.001 * i;
    }
    hev_gearbox_def gb = hev_gearbox_def_default();
    hev_shift_def bad = hev_shift_def_default();
    hev_shift_def_set_gearbox(&bad, &gb);
    bad.l_up_f = 0.30;
    bad.l_dn_f = 0.20; /* inverted: up-shift and down-shift bands overlap */
    bad.t_min_gear = 0.0;
    hev_error e;
    assert_int_not_equal(hev_shift_def_validate(&bad, &e), HEV_OK);
    cycle_stats cb = run_trace(t, v, 400, &bad);
    printf("no hysteresis: %d shifts, hunts %d\n", cb.shifts, cb.hunts);
    assert_true(cb.hunts > 10);
    hev_shift_def good = hev_shift_def_default();
    hev_shift_def_set_gearbox(&good, &gb);
    cycle_stats cg = run_trace(t, v, 400, &good);
    assert_int_equal(cg.hunts, 0);
    assert_true(cg.shifts <= 5); /* from 1st up to its cruise gear, then none */
}

static void no_hunting_udds(void **s)
{
    (void)s;
    cycle_stats cs = run_cycle("cycles/udds.csv");
    printf("UDDS: %d shifts (%d up, %d down), gears %d..%d, max input %.0f rpm, hunts %d\n",
           cs.shifts, cs.up, cs.down, cs.gear_min, cs.gear_max, cs.max_w_in * HEV_RADS_TO_RPM,
           cs.hunts);
    assert_int_equal(cs.reversals_fast, 0);
    assert_int_equal(cs.hunts, 0);
    assert_int_equal(cs.gear_min, 1);
    assert_true(cs.gear_max >= 5 && cs.gear_max <= 6); /* 91 km/h top speed */
    /* UDDS has 17 launches from standstill; each climbs through the gears */
    assert_true(cs.up >= 2 * 17);
    assert_true(cs.shifts <= 400);
    assert_true(cs.max_w_in <= 6000.0 * HEV_RPM_TO_RADS * 1.02);
}

static void no_hunting_us06(void **s)
{
    (void)s;
    cycle_stats cs = run_cycle("cycles/us06.csv");
    printf("US06: %d shifts (%d up, %d down), gears %d..%d, max input %.0f rpm, hunts %d\n",
           cs.shifts, cs.up, cs.down, cs.gear_min, cs.gear_max, cs.max_w_in * HEV_RADS_TO_RPM,
           cs.hunts);
    assert_int_equal(cs.reversals_fast, 0);
    assert_int_equal(cs.hunts, 0);
    assert_int_equal(cs.gear_min, 1);
    assert_int_equal(cs.gear_max, 6); /* 129 km/h top speed */
    assert_true(cs.down >= 5);        /* hard accelerations demand kick-downs */
    assert_true(cs.shifts <= 250);
    assert_true(cs.max_w_in <= 6000.0 * HEV_RPM_TO_RADS * 1.02);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(upshift_inequality),
        cmocka_unit_test(downshift_inequality),
        cmocka_unit_test(timing_and_lockup),
        cmocka_unit_test(hunting_metric_detects_hunting),
        cmocka_unit_test(no_hunting_udds),
        cmocka_unit_test(no_hunting_us06),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
