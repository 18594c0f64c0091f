/*
** test_perf.c - the performance shortcuts give exactly the numbers of the
** plain paths they replace (docs/performance.md):
**   - table interval search (interpolation guess) = the unique bracketing
**     interval, checked against an independent linear-scan interpolation;
**   - hev_table2d_lookup_row / _col = hev_table2d_lookup on a breakpoint line;
**   - hev_table1d_eval_many = hev_table1d_eval on shared and other axes;
**   - hev_battery_prepare + hev_battery_step_power_prepared = the limits of
**     hev_battery_power_limits and the step of hev_battery_step_power,
**     including a stale prep (another state) and an over-limit request;
**   - hev_store_prepare / hev_store_step_power_prepared for a battery store;
**   - the motor's zero-torque shortcut (+0 W) is the limit of the full model;
**   - hev_engine_emission_rates_lam = hev_engine_emission_rates, and its
**     memo (hev_engine_rates_memo) answers only for the query it holds;
**   - a row look-up on the first / last speed breakpoint is the map's corner
**     value itself (the motor's out-of-map loss reads corners directly);
**   - a powertrain evaluation with the envelope memo (hev_pt_state.memo,
**     shared by many evaluations at varying speeds and engine powers) equals
**     the one without;
**   - the power-split zero-store estimate (which fills only the bus balance)
**     is its definition, p0 - p_batt(p0)/0.93 clamped to [0, P_max], with
**     p_batt from the full evaluation at p0 with the store limits open;
**   - the step memo (hev_pt_step_memo, kept by a backward sim across its
**     runs) answers only for the demand it holds, and only within the
**     step's store limits; a sim's runs that reuse it equal runs of a sim
**     that forgot it (hev_sim_forget), series included;
**   - the traction motor's drive memo (series) answers only for its demand
**     and, when braking, its regeneration room;
**   - hev_fmax / hev_fmin = libm's fmax / fmin on every pair of special
**     values (signed zeros, infinities, NaN, denormals);
**   - hev_tc_steady_seg with any segment hint = hev_tc_steady of the
**     unprepared converter, for a converter whose residual falls along its
**     breakpoints and for one made not to (where the hint must be ignored).
** "Exactly" is bit for bit: the shortcuts are meant to change nothing.
*/
#include "hev_test.h"

#include <string.h>

#include "hevsim/battery.h"
#include "hevsim/cycle.h"
#include "hevsim/engine.h"
#include "hevsim/motor.h"
#include "hevsim/numerics.h"
#include "hevsim/powertrain.h"
#include "hevsim/sim.h"
#include "hevsim/store.h"
#include "hevsim/table.h"
#include "hevsim/torque_converter.h"
#include "hevsim/vehicle.h"

/* bitwise equality of two doubles (NaN payloads aside, which never occur here) */
#define assert_same(a, b)                                                              \
    do {                                                                               \
        double a_ = (a), b_ = (b);                                                     \
        if (memcmp(&a_, &b_, sizeof a_) != 0)                                          \
            fail_msg("%s = %.17g differs from %s = %.17g", #a, a_, #b, b_);            \
    } while (0)

/* Reference 1-D interpolation by a linear scan (independent of table.c's
** search): the interval i with x[i] <= q < x[i+1], ends as in table.h. */
static double ref_interp(const hev_table1d *t, double q)
{
    int n = t->n, i = 0;
    if (q >= t->x[n - 1])
        i = n - 2;
    else
        while (i < n - 2 && t->x[i + 1] <= q)
            ++i;
    double w = (q - t->x[i]) / (t->x[i + 1] - t->x[i]);
    if (t->rule == HEV_OOR_CLAMP && (w < 0.0 || w > 1.0))
        w = w < 0.0 ? 0.0 : 1.0;
    return t->y[i] + w * (t->y[i + 1] - t->y[i]);
}

static void table1d_search_matches_scan(void **state)
{
    (void)state;
    /* uneven axes: geometric (a motor envelope), clustered, two points */
    double xg[20], yg[20], xc[9] = {0, 0.001, 0.002, 0.5, 7, 7.5, 8, 100, 1000};
    double yc[9] = {3, -1, 4, 1, -5, 9, 2, 6, 5};
    for (int i = 0; i < 20; ++i) {
        xg[i] = i == 0 ? 0.0 : 10.0 * pow(1.4, i);
        yg[i] = sin(0.7 * i) + 0.1 * i;
    }
    double x2[2] = {-1, 3}, y2[2] = {2, -4};
    struct { int n; const double *x, *y; } axes[3] = {{20, xg, yg}, {9, xc, yc}, {2, x2, y2}};
    int checked = 0;
    for (int a = 0; a < 3; ++a)
        for (int rule = 0; rule < 2; ++rule) {
            hev_table1d t;
            assert_int_equal(hev_table1d_init(&t, axes[a].n, axes[a].x, axes[a].y,
                                              (hev_oor)rule, "t", NULL), HEV_OK);
            double lo = t.x[0], hi = t.x[t.n - 1], span = hi - lo;
            for (int k = -50; k <= 1050; ++k) {
                double q = lo + span * (k / 1000.0) * (k / 1000.0 > 0 ? k / 1000.0 : 1.0);
                assert_same(hev_table1d_eval(&t, q), ref_interp(&t, q));
                ++checked;
            }
            for (int i = 0; i < t.n; ++i) { /* every breakpoint itself */
                assert_same(hev_table1d_eval(&t, t.x[i]), ref_interp(&t, t.x[i]));
                assert_same(hev_table1d_eval(&t, t.x[i]), t.y[i]);
            }
        }
    assert_true(checked > 6000);
}

static void table2d_row_col_equal_lookup(void **state)
{
    (void)state;
    const double x[5] = {0, 1, 2.5, 4, 10}, y[4] = {-2, 0, 3, 3.5};
    double z[20];
    unsigned char bad[20] = {0};
    for (int i = 0; i < 20; ++i)
        z[i] = cos(1.3 * i) * 10.0 + i;
    bad[1 * 4 + 2] = 1; /* one infeasible cell: stencils touching it must say so */
    for (int rule = 0; rule < 4; ++rule) {
        hev_table2d t;
        assert_int_equal(hev_table2d_init(&t, 5, x, 4, y, z, bad, (hev_oor)(rule & 1),
                                          (hev_oor)(rule >> 1), "t", NULL), HEV_OK);
        int n_inf = 0;
        for (int k = -20; k <= 120; ++k) {
            double qx = -1.0 + 12.0 * k / 100.0, qy = -3.0 + 7.0 * k / 100.0;
            for (int j = 0; j < t.ny; ++j) {
                double a, b;
                unsigned fa = hev_table2d_lookup_row(&t, qx, j, &a);
                unsigned fb = hev_table2d_lookup(&t, qx, t.y[j], &b);
                assert_int_equal(fa, fb);
                assert_same(a, b);
                n_inf += (fa & HEV_LOOKUP_INFEASIBLE) != 0;
            }
            for (int i = 0; i < t.nx; ++i) {
                double a, b;
                unsigned fa = hev_table2d_lookup_col(&t, i, qy, &a);
                unsigned fb = hev_table2d_lookup(&t, t.x[i], qy, &b);
                assert_int_equal(fa, fb);
                assert_same(a, b);
                n_inf += (fa & HEV_LOOKUP_INFEASIBLE) != 0;
            }
        }
        assert_true(n_inf > 0); /* the infeasible cell was met */
    }
    /* one-row / one-column tables */
    hev_table2d c;
    double z1[5] = {1, 2, 3, 4, 5};
    double y1[1] = {7};
    assert_int_equal(hev_table2d_init(&c, 5, x, 1, y1, z1, NULL, HEV_OOR_CLAMP, HEV_OOR_CLAMP,
                                      "c", NULL), HEV_OK);
    for (int k = 0; k <= 24; ++k) {
        double a, b, q = -1.0 + 0.5 * k;
        assert_int_equal(hev_table2d_lookup_row(&c, q, 0, &a), hev_table2d_lookup(&c, q, 7, &b));
        assert_same(a, b);
        assert_int_equal(hev_table2d_lookup_col(&c, 2, q, &a), hev_table2d_lookup(&c, 2.5, q, &b));
        assert_same(a, b);
    }
}

static void table1d_eval_many_equals_eval(void **state)
{
    (void)state;
    const double xa[6] = {0, 0.2, 0.5, 0.8, 0.9, 1.0}, xb[6] = {0, 0.2, 0.55, 0.8, 0.9, 1.0};
    const double y1[6] = {2, 1.8, 1.5, 1.2, 1.1, 1.0}, y2[6] = {140, 150, 170, 200, 260, 500};
    const double y3[6] = {0.1, 0.5, 0.8, 0.9, 0.95, 0.97}, y4[6] = {1, 2, 4, 8, 16, 32};
    hev_table1d t1, t2, t3, t4, t5, t6;
    hev_table1d_init(&t1, 6, xa, y1, HEV_OOR_CLAMP, "t1", NULL);
    hev_table1d_init(&t2, 6, xa, y2, HEV_OOR_CLAMP, "t2", NULL);
    hev_table1d_init(&t3, 6, xa, y3, HEV_OOR_EXTRAPOLATE, "t3", NULL); /* other rule */
    hev_table1d_init(&t4, 6, xb, y4, HEV_OOR_CLAMP, "t4", NULL);       /* other axis */
    hev_table1d_init(&t5, 5, xa, y4, HEV_OOR_CLAMP, "t5", NULL);       /* other size */
    hev_table1d_constant(&t6, 3.25);
    const hev_table1d *ts[6] = {&t1, &t2, &t3, &t4, &t5, &t6};
    for (int k = -30; k <= 130; ++k) {
        double q = k / 100.0 + (k % 7 == 0 ? 0.05 : 0.0), out[6];
        hev_table1d_eval_many(ts, 6, q, out);
        for (int i = 0; i < 6; ++i)
            assert_same(out[i], hev_table1d_eval(ts[i], q));
        const hev_table1d *first_const[2] = {&t6, &t1};
        hev_table1d_eval_many(first_const, 2, q, out);
        assert_same(out[0], 3.25);
        assert_same(out[1], hev_table1d_eval(&t1, q));
    }
}

/* Zero torque: +0 W without the look-ups; the full out-of-map formula tends
** to 0 with the torque (loss ~ |tau|/tau_0), continuous from both sides. */
static void motor_zero_torque_draws_nothing(void **state)
{
    (void)state;
    hev_motor_def m = hev_motor_def_default();
    assert_int_equal(hev_motor_def_prepare(&m, NULL), HEV_OK);
    const double ws[5] = {0.0, 1.0, 150.0, -300.0, 0.999 * m.max_speed};
    for (int i = 0; i < 5; ++i) {
        assert_same(hev_motor_elec_power(&m, 0.0, ws[i]), 0.0);
        assert_same(hev_motor_elec_power(&m, -0.0, ws[i]), 0.0);
        double lp = hev_motor_elec_power(&m, 1e-9, ws[i]);
        double ln = hev_motor_elec_power(&m, -1e-9, ws[i]);
        assert_true(fabs(lp) < 1e-3 && fabs(ln) < 1e-3);
        if (ws[i] > 0.0)
            assert_true(lp > 0.0); /* motoring just above zero torque draws power */
    }
}

/* Emission rates with precomputed temperature factors = with the temperature. */
static void engine_rates_with_factors_equal_plain(void **state)
{
    (void)state;
    hev_engine_def e = hev_engine_def_default();
    const double temps[3] = {253.15, 300.0, e.t_thermostat};
    int n = 0;
    for (int a = 0; a < 3; ++a) {
        double lam[HEV_SPECIES_COUNT];
        for (int k = 0; k < HEV_SPECIES_COUNT; ++k)
            lam[k] = hev_engine_temp_factor(&e, (hev_species)k, temps[a]);
        for (int i = 0; i <= 20; ++i)
            for (int j = -2; j <= 20; ++j) {
                double w = e.w_idle + (e.w_max - e.w_idle) * i / 20.0;
                double tb = hev_engine_max_torque(&e, w) * j / 19.0;
                double g1[HEV_SPECIES_COUNT], g2[HEV_SPECIES_COUNT];
                unsigned f1 = hev_engine_emission_rates(&e, tb, w, temps[a], g1);
                unsigned f2 = hev_engine_emission_rates_lam(&e, tb, w, lam, g2);
                assert_int_equal(f1, f2);
                for (int k = 0; k < HEV_SPECIES_COUNT; ++k)
                    assert_same(g1[k], g2[k]);
                n += g1[HEV_SPECIES_FUEL] > 0.0;
            }
    }
    assert_true(n > 100);
}

/* One rates memo carried through queries that repeat and that differ from
** the held one only in the torque, the speed, the factors or the engine:
** every answer equals the plain call's, flags included. */
static void engine_rates_memo_changes_nothing(void **state)
{
    (void)state;
    hev_engine_def e[2] = {hev_engine_def_default(), hev_engine_def_default()};
    for (int i = 0; i < e[1].fuel_map.nx; ++i) /* a second engine: another fuel map */
        for (int j = 0; j < e[1].fuel_map.ny; ++j)
            e[1].fuel_map.z[i][j] *= 1.25;
    double lam[2][HEV_SPECIES_COUNT];
    for (int k = 0; k < HEV_SPECIES_COUNT; ++k) {
        lam[0][k] = hev_engine_temp_factor(&e[0], (hev_species)k, e[0].t_thermostat);
        lam[1][k] = hev_engine_temp_factor(&e[0], (hev_species)k, 260.0);
    }
    hev_engine_rates_memo m;
    memset(&m, 0, sizeof m);
    int fuelled = 0, ti = 5, wi = 7, li = 0, di = 0;
    for (int n = 0; n < 4000; ++n) {
        /* each query differs from the one before in one part (torque, speed,
        ** factors, engine) or, every third, not at all */
        if (n % 3) {
            const int part = (n / 3) % 4;
            ti = part == 0 ? (ti + 7) % 23 : ti;
            wi = part == 1 ? (wi + 5) % 13 : wi;
            li ^= part == 2;
            di ^= part == 3;
        }
        const double w = e[0].w_idle + (e[0].w_max - e[0].w_idle) * wi / 12.0;
        const double tb = 0.9 * hev_engine_max_torque(&e[0], e[0].w_idle) * (ti - 2) / 20.0;
        double g1[HEV_SPECIES_COUNT], g2[HEV_SPECIES_COUNT];
        const unsigned f1 = hev_engine_emission_rates_lam(&e[di], tb, w, lam[li], g1);
        const unsigned f2 = hev_engine_emission_rates_memo(&e[di], tb, w, lam[li], g2, &m);
        assert_int_equal(f1, f2);
        for (int k = 0; k < HEV_SPECIES_COUNT; ++k)
            assert_same(g1[k], g2[k]);
        fuelled += g1[HEV_SPECIES_FUEL] > 0.0;
    }
    assert_true(fuelled > 1000);
}

static void assert_same_out(const hev_store_out *a, const hev_store_out *b)
{
    assert_same(a->current, b->current);
    assert_same(a->power, b->power);
    assert_same(a->v_terminal, b->v_terminal);
    assert_same(a->v_start, b->v_start);
    assert_same(a->v_end, b->v_end);
    assert_same(a->v_oc, b->v_oc);
    assert_same(a->soc, b->soc);
    assert_same(a->temperature, b->temperature);
    assert_same(a->e_terminal, b->e_terminal);
    assert_same(a->e_stored, b->e_stored);
    assert_same(a->e_ohmic, b->e_ohmic);
    assert_same(a->e_rc_heat, b->e_rc_heat);
    assert_same(a->e_rc_cap, b->e_rc_cap);
    assert_same(a->e_coulombic, b->e_coulombic);
    assert_same(a->e_reversible, b->e_reversible);
    assert_same(a->e_dissipated, b->e_dissipated);
    assert_same(a->heat, b->heat);
    assert_same(a->p_limit, b->p_limit);
    assert_int_equal(a->limit_flags, b->limit_flags);
}

static void battery_prepared_step_equals_plain(void **state)
{
    (void)state;
    hev_battery_def d = hev_battery_def_default();
    d.d_entropy = -20.0; /* reversible heat on: the thermal step depends on the current */
    d.soc_max = 0.95;
    const double socs[5] = {0.02, 0.31, 0.6, 0.949, 0.9999};
    const double vdyn[3] = {0.0, 0.8, -1.1};
    const double dts[2] = {1.0, 0.01};
    int n_limit = 0, n_ok = 0;
    for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 2; ++c) {
                hev_battery_state st0 = {socs[a], vdyn[b], 300.0};
                hev_battery_prep prep;
                assert_int_equal(hev_battery_prepare(&d, &st0, dts[c], &prep), HEV_OK);
                double pc, pd;
                assert_int_equal(hev_battery_power_limits(&d, &st0, dts[c], &pc, &pd), HEV_OK);
                assert_same(prep.p_chg_max, pc);
                assert_same(prep.p_dis_max, pd);
                /* powers: zero, inside both limits, at them, beyond them */
                const double pw[9] = {0.0, 0.3 * pc, -0.3 * pd, pc, -pd, 1.5 * pc + 1.0,
                                      -1.5 * pd - 1.0, 1e-3, -1e-3};
                for (int k = 0; k < 9; ++k) {
                    hev_battery_state s1 = st0, s2 = st0;
                    hev_store_out o1, o2;
                    hev_status r1 = hev_battery_step_power(&d, &s1, pw[k], dts[c], &o1);
                    hev_status r2 =
                        hev_battery_step_power_prepared(&d, &s2, &prep, pw[k], dts[c], &o2);
                    assert_int_equal(r1, r2);
                    assert_same_out(&o1, &o2);
                    assert_same(s1.soc, s2.soc);
                    assert_same(s1.v_dyn, s2.v_dyn);
                    assert_same(s1.temperature, s2.temperature);
                    n_limit += r1 == HEV_ERR_LIMIT;
                    n_ok += r1 == HEV_OK;
                    /* a prep for another state (s1 after the step) or dt is not used */
                    if (r1 == HEV_OK && pw[k] != 0.0) {
                        hev_battery_state s3 = s1, s4 = s1;
                        hev_store_out o3, o4;
                        assert_int_equal(hev_battery_step_power(&d, &s3, 0.5 * pw[k], dts[c], &o3),
                                         hev_battery_step_power_prepared(&d, &s4, &prep,
                                                                         0.5 * pw[k], dts[c], &o4));
                        assert_same_out(&o3, &o4);
                        hev_battery_state s5 = st0;
                        hev_store_out o5;
                        hev_battery_state s6 = st0;
                        hev_store_out o6;
                        assert_int_equal(hev_battery_step_power(&d, &s5, pw[k], 2.0 * dts[c], &o5),
                                         hev_battery_step_power_prepared(&d, &s6, &prep, pw[k],
                                                                         2.0 * dts[c], &o6));
                        assert_same_out(&o5, &o6);
                    }
                }
            }
    assert_true(n_limit > 0 && n_ok > 0);
}

static void store_prepared_step_equals_plain(void **state)
{
    (void)state;
    hev_battery_def d = hev_battery_def_default();
    hev_store s1, s2;
    hev_store_init_battery(&s1, &d, 0.55, 298.15);
    hev_store_init_battery(&s2, &d, 0.55, 298.15);
    /* a drive-cycle-like power sequence, stepping both stores */
    for (int k = 0; k < 200; ++k) {
        hev_store_prep prep;
        assert_int_equal(hev_store_prepare(&s2, 1.0, &prep), HEV_OK);
        double pc, pd;
        assert_int_equal(hev_store_power_limits(&s1, 1.0, &pc, &pd), HEV_OK);
        assert_same(prep.p_chg_max, pc);
        assert_same(prep.p_dis_max, pd);
        double p = 4000.0 * sin(0.21 * k) - 500.0 * cos(0.05 * k);
        if (k % 17 == 0)
            p = 0.0;
        hev_store_out o1, o2;
        assert_int_equal(hev_store_step_power(&s1, p, 1.0, &o1),
                         hev_store_step_power_prepared(&s2, &prep, p, 1.0, &o2));
        assert_same_out(&o1, &o2);
        assert_same(hev_store_soc(&s1), hev_store_soc(&s2));
    }
    assert_true(fabs(hev_store_soc(&s1) - 0.55) > 1e-6); /* it really moved */
}

/* Row look-ups exactly on the first / last x breakpoint return the corner
** cells (weight 1 on them): what out_loss reads directly at a corner. */
static void table2d_row_on_edge_is_corner(void **state)
{
    (void)state;
    hev_motor_def m = hev_motor_def_default();
    const hev_table2d *t = &m.eff_motor;
    for (int j = 0; j < t->ny; ++j) {
        double z;
        (void)hev_table2d_lookup_row(t, t->x[0], j, &z);
        assert_same(z, t->z[0][j]);
        (void)hev_table2d_lookup_row(t, t->x[t->nx - 1], j, &z);
        assert_same(z, t->z[t->nx - 1][j]);
    }
    /* and the motor's out-of-map power at the corners' clamped points is
    ** continuous with the map there (the fit times the map/fit ratio) */
    const double w0 = t->x[0], t0 = t->y[0];
    double p_in = hev_motor_elec_power(&m, t0, w0);
    double p_out = hev_motor_elec_power(&m, t0 * (1.0 - 1e-12), w0 * (1.0 - 1e-12));
    assert_true(fabs(p_out - p_in) <= 1e-6 * p_in);
}

static void assert_same_eval(const hev_eval *a, const hev_eval *b)
{
    assert_int_equal(a->feasible, b->feasible);
    assert_int_equal(a->flags, b->flags);
    assert_int_equal(a->mode, b->mode);
    assert_int_equal(a->engine_on, b->engine_on);
    assert_same(a->fuel_kg_s, b->fuel_kg_s);
    assert_same(a->p_batt, b->p_batt);
    assert_same(a->eng_speed, b->eng_speed);
    assert_same(a->eng_torque, b->eng_torque);
    assert_same(a->gen_speed, b->gen_speed);
    assert_same(a->gen_torque, b->gen_torque);
    assert_same(a->p_gen_elec, b->p_gen_elec);
    assert_same(a->mot_speed, b->mot_speed);
    assert_same(a->mot_torque, b->mot_torque);
    assert_same(a->p_mot_elec, b->p_mot_elec);
    assert_same(a->wheel_force, b->wheel_force);
    assert_same(a->brake_force, b->brake_force);
    assert_same(a->loss.motor, b->loss.motor);
    assert_same(a->loss.generator, b->loss.generator);
}

/* Power split on the UDDS demands: every evaluation (engine off, the
** rule's zero-store estimate, several engine powers, tight store limits)
** with one memo carried through all of them = the same without a memo. */
static void pt_memo_changes_nothing(void **state)
{
    (void)state;
    hev_vehicle *veh = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_by_name("power-split", &veh, &err), HEV_OK);
    hev_cycle cyc;
    memset(&cyc, 0, sizeof cyc);
    assert_int_equal(hev_cycle_load("udds", &cyc, &err), HEV_OK);
    hev_pt_memo memo;
    hev_pt_memo_clear(&memo);
    hev_pt_state plain;
    memset(&plain, 0, sizeof plain);
    plain.soc = 0.6;
    plain.v_bus = 200.0;
    plain.gear = 1;
    const double pe[5] = {-1.0, 0.0, 8e3, 25e3, 80e3};
    int hits = 0;
    for (int q = 0; q < 3 * (cyc.n - 1); ++q) {
        /* the trace's step, and a hard acceleration / braking from its
        ** speed (MG2's envelope binds: a memo hit at another speed would
        ** show) */
        const int k = q / 3;
        const double v0 = cyc.v[k];
        const double v1 = q % 3 == 0 ? cyc.v[k + 1] : (q % 3 == 1 ? v0 + 4.0 : v0 - 4.0);
        hev_demand d;
        hev_demand_from_speeds(veh, cyc.t[k], 1.0, v0, v1 > 0.0 ? v1 : 0.0, 0.0, &d);
        for (int lim = 0; lim < 2; ++lim) {
            plain.p_store_charge_max = plain.p_store_discharge_max = lim ? 3e3 : 30e3;
            hev_pt_state memod = plain;
            memod.memo = &memo;
            assert_same(hev_pt_engine_power_for_zero_store(veh, &plain, &d),
                        hev_pt_engine_power_for_zero_store(veh, &memod, &d));
            for (int i = 0; i < 5; ++i) {
                hev_eval a, b;
                hev_status sa = hev_pt_eval(veh, &plain, &d, pe[i], &a);
                hev_status sb = hev_pt_eval(veh, &memod, &d, pe[i], &b);
                assert_int_equal(sa, sb);
                if (sa == HEV_OK)
                    assert_same_eval(&a, &b);
                hits += memo.have != 0;
            }
        }
    }
    assert_true(hits > 0); /* the memo was in use */
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

/* ps_zero_store's definition (pt_power_split.c): p0 = the ring power (if
** > 0) + accessories, capped at the engine maximum; one evaluation at p0
** with open store limits; p0 - p_batt/0.93 in [0, P_max]. */
static void ps_zero_store_is_its_definition(void **state)
{
    (void)state;
    hev_vehicle *veh = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_by_name("power-split", &veh, &err), HEV_OK);
    hev_cycle cyc;
    memset(&cyc, 0, sizeof cyc);
    assert_int_equal(hev_cycle_load("us06", &cyc, &err), HEV_OK);
    hev_pt_state st;
    memset(&st, 0, sizeof st);
    st.soc = 0.6;
    st.v_bus = 200.0;
    st.gear = 1;
    st.p_store_charge_max = st.p_store_discharge_max = 1e30;
    int n_eval = 0;
    for (int k = 0; k + 1 < cyc.n; ++k) {
        hev_demand d;
        hev_demand_from_speeds(veh, cyc.t[k], 1.0, cyc.v[k], cyc.v[k + 1], 0.0, &d);
        const double w_r = veh->driveline.ratio * d.wheel_speed;
        const double tw = hev_driveline_torque_from_force(&veh->driveline, d.wheel_force);
        const double p_ring = hev_driveline_shaft_torque(&veh->driveline, tw) * w_r;
        double p0 = (p_ring > 0.0 ? p_ring : 0.0) + veh->accessory_power;
        if (p0 > veh->p_engine_max)
            p0 = veh->p_engine_max;
        hev_eval ev;
        double want = p0;
        if (hev_pt_eval(veh, &st, &d, p0, &ev) == HEV_OK) {
            want = p0 - ev.p_batt / 0.93;
            want = want < 0.0 ? 0.0 : (want > veh->p_engine_max ? veh->p_engine_max : want);
            ++n_eval;
        }
        assert_same(hev_pt_engine_power_for_zero_store(veh, &st, &d), want);
    }
    assert_true(n_eval > cyc.n / 2);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

/* A step memo filled for one demand (open store limits) and asked again:
** for the same demand it must give the plain evaluation's numbers under
** open and tight limits; for another demand (a step that fell behind its
** trace) and under limits its engine-off point breaks, the plain ones. */
static void step_memo_answers_only_its_demand(void **state)
{
    (void)state;
    hev_vehicle *veh = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_by_name("power-split", &veh, &err), HEV_OK);
    assert_true(hev_pt_uses_step_memo(veh));
    hev_cycle cyc;
    memset(&cyc, 0, sizeof cyc);
    assert_int_equal(hev_cycle_load("us06", &cyc, &err), HEV_OK);
    hev_pt_state plain;
    memset(&plain, 0, sizeof plain);
    plain.soc = 0.6;
    plain.v_bus = 200.0;
    plain.gear = 1;
    int hits = 0, tight = 0;
    for (int k = 0; k + 1 < cyc.n; ++k) {
        hev_demand d, other;
        hev_demand_from_speeds(veh, cyc.t[k], 1.0, cyc.v[k], cyc.v[k + 1], 0.0, &d);
        hev_demand_from_speeds(veh, cyc.t[k], 1.0, cyc.v[k], cyc.v[k + 1] + 0.5, 0.0, &other);
        hev_pt_step_memo slot;
        memset(&slot, 0, sizeof slot);
        hev_pt_memo memo;
        hev_pt_memo_clear(&memo);
        memo.step = &slot;
        hev_pt_state memod = plain;
        memod.memo = &memo;
        memod.p_store_charge_max = memod.p_store_discharge_max = 1e30;
        hev_eval e;
        (void)hev_pt_engine_power_for_zero_store(veh, &memod, &d); /* fills the slot */
        assert_int_equal(hev_pt_eval(veh, &memod, &d, -1.0, &e), HEV_OK);
        assert_int_equal(slot.have, 3u);
        for (int lim = 0; lim < 3; ++lim) {
            /* open, tight (the off point's store power breaks them), and
            ** exactly the off point's own power as the limit */
            double pl = lim == 0 ? 1e30 : lim == 1 ? 0.25 * fabs(slot.point.p_batt)
                                                  : fabs(slot.point.p_batt);
            plain.p_store_charge_max = plain.p_store_discharge_max = pl;
            memod.p_store_charge_max = memod.p_store_discharge_max = pl;
            for (int q = 0; q < 2; ++q) {
                const hev_demand *dq = q ? &other : &d;
                assert_same(hev_pt_engine_power_for_zero_store(veh, &plain, dq),
                            hev_pt_engine_power_for_zero_store(veh, &memod, dq));
                hev_eval a, b;
                hev_status sa = hev_pt_eval(veh, &plain, dq, -1.0, &a);
                assert_int_equal(hev_pt_eval(veh, &memod, dq, -1.0, &b), sa);
                if (sa == HEV_OK)
                    assert_same_eval(&a, &b);
                hits += q == 0;
                tight += lim == 1 && q == 0 && (a.flags & HEV_PT_STORE_LIMIT);
            }
        }
        assert_same(slot.d.wheel_force, d.wheel_force); /* the slot kept its demand */
    }
    assert_true(hits > 0);
    assert_true(tight > 0); /* the tight limits did bind */
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

/* Runs of one backward sim from several initial SOCs (the memo carried
** from run to run, as a balance does) equal the runs of a second sim that
** forgets before each: every total and the whole series, bit for bit. Low
** SOCs make the store's limits bind; US06 makes steps fall behind. */
static void sim_step_memo_changes_nothing(void **state)
{
    (void)state;
    hev_vehicle *veh = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_by_name("power-split", &veh, &err), HEV_OK);
    const char *cycles[2] = {"udds", "us06"};
    const double soc[4] = {0.6, 0.35, 0.8, 0.6};
    for (int c = 0; c < 2; ++c) {
        hev_cycle cyc;
        memset(&cyc, 0, sizeof cyc);
        assert_int_equal(hev_cycle_load(cycles[c], &cyc, &err), HEV_OK);
        hev_sim_options o = hev_sim_options_default();
        hev_sim *a = NULL, *b = NULL;
        assert_int_equal(hev_sim_create(veh, &cyc, &o, &a, &err), HEV_OK);
        assert_int_equal(hev_sim_create(veh, &cyc, &o, &b, &err), HEV_OK);
        for (int i = 0; i < 4; ++i) {
            hev_results ra, rb;
            assert_int_equal(hev_sim_set_soc_initial(a, soc[i]), HEV_OK);
            assert_int_equal(hev_sim_set_soc_initial(b, soc[i]), HEV_OK);
            hev_sim_forget(b);
            assert_int_equal(hev_sim_run(a, &ra, &err), HEV_OK);
            assert_int_equal(hev_sim_run(b, &rb, &err), HEV_OK);
            assert_same(ra.fuel_kg, rb.fuel_kg);
            assert_same(ra.soc_final, rb.soc_final);
            assert_same(ra.audit.residual_j, rb.audit.residual_j);
            assert_same(ra.distance_m, rb.distance_m);
            assert_same(ra.store_current_min_a, rb.store_current_min_a);
            assert_same(ra.infeasible_s, rb.infeasible_s);
            assert_int_equal(ra.engine_starts, rb.engine_starts);
            const hev_sim_series sa = hev_sim_get_series(a), sb = hev_sim_get_series(b);
            assert_int_equal(sa.n, sb.n);
            for (int j = 0; j < sa.n; ++j) {
                assert_same(sa.v[j], sb.v[j]);
                assert_same(sa.p_batt[j], sb.p_batt[j]);
                assert_same(sa.p_engine[j], sb.p_engine[j]);
                assert_same(sa.gen_torque[j], sb.gen_torque[j]);
                assert_same(sa.mot_torque[j], sb.mot_torque[j]);
                assert_same(sa.brake_force[j], sb.brake_force[j]);
                assert_int_equal(sa.mode[j], sb.mode[j]);
            }
        }
        hev_sim_free(a);
        hev_sim_free(b);
        hev_cycle_free(&cyc);
    }
    hev_vehicle_free(veh);
}

/* Series on US06 demands (and harder ones): the zero-store estimate and the
** evaluations at several engine powers and store limits, with one memo
** (envelope and traction drive) carried through all of them, equal the
** same without a memo. Braking steps under another charge limit must not
** take the point held for the first. */
static void drive_memo_changes_nothing(void **state)
{
    (void)state;
    hev_vehicle *veh = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_by_name("seed-series", &veh, &err), HEV_OK);
    hev_cycle cyc;
    memset(&cyc, 0, sizeof cyc);
    assert_int_equal(hev_cycle_load("us06", &cyc, &err), HEV_OK);
    hev_pt_drive_memo dm;
    memset(&dm, 0, sizeof dm);
    hev_pt_memo memo;
    hev_pt_memo_clear(&memo);
    memo.drive = &dm;
    hev_pt_state plain;
    memset(&plain, 0, sizeof plain);
    plain.soc = 0.6;
    plain.v_bus = 300.0;
    const double pe[3] = {-1.0, 0.0, 20e3};
    const double lim[3] = {1e30, 3e3, 0.0};
    int held = 0;
    for (int q = 0; q < 2 * (cyc.n - 1); ++q) {
        const int k = q / 2;
        const double v0 = cyc.v[k];
        const double v1 = q % 2 == 0 ? cyc.v[k + 1] : v0 - 5.0; /* hard braking */
        hev_demand d;
        hev_demand_from_speeds(veh, cyc.t[k], 1.0, v0, v1 > 0.0 ? v1 : 0.0, 0.0, &d);
        for (int l = 0; l < 3; ++l) {
            plain.p_store_charge_max = plain.p_store_discharge_max = lim[l];
            hev_pt_state memod = plain;
            memod.memo = &memo;
            assert_same(hev_pt_engine_power_for_zero_store(veh, &plain, &d),
                        hev_pt_engine_power_for_zero_store(veh, &memod, &d));
            for (int i = 0; i < 3; ++i) {
                hev_eval a, b;
                hev_status sa = hev_pt_eval(veh, &plain, &d, pe[i], &a);
                assert_int_equal(hev_pt_eval(veh, &memod, &d, pe[i], &b), sa);
                if (sa == HEV_OK)
                    assert_same_eval(&a, &b);
            }
            held += dm.veh == veh;
        }
    }
    assert_true(held > 0); /* the memo was in use */
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
}

/* hev_fmax / hev_fmin against libm's own fmax / fmin, called through
** pointers so that the compiler cannot put its builtins in their place. */
static void fmax_fmin_equal_libm(void **state)
{
    (void)state;
    double (*volatile lmax)(double, double) = fmax;
    double (*volatile lmin)(double, double) = fmin;
    const double v[] = {0.0, -0.0, 1.0, -1.0, INFINITY, -INFINITY, NAN, -NAN,
                        5e-324, -5e-324, 1e308, -2.5, 2.5};
    const int n = (int)(sizeof v / sizeof v[0]);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            assert_same(hev_fmax(v[i], v[j]), lmax(v[i], v[j]));
            assert_same(hev_fmin(v[i], v[j]), lmin(v[i], v[j]));
        }
}

/* The steady point with hints (every segment, none, out of range) equals
** the plain solve of the same converter unprepared, bit for bit, over
** turbine speeds and loads; on the generic converter, and on one whose
** torque ratio rises at one breakpoint (not monotone: the hint is ignored). */
static void tc_segment_hint_changes_nothing(void **state)
{
    (void)state;
    for (int variant = 0; variant < 2; ++variant) {
        hev_tc_def plain = hev_tc_def_default();
        if (variant == 1)
            plain.torque_ratio.y[5] = plain.torque_ratio.y[3]; /* rises from [4] to [5] */
        hev_tc_def prep = plain;
        hev_tc_def_prepare(&prep);
        assert_true(prep.prepared);
        assert_int_equal(prep.seg_monotone, variant == 0);
        const int n = plain.k_factor.n;
        int used = 0;
        for (int iw = 0; iw < 40; ++iw) {
            const double w_t = 5.0 + 15.0 * iw; /* rad/s */
            for (int it = 0; it < 40; ++it) {
                const double tau = 1.0 + 12.0 * it; /* N*m */
                double wp0, tp0, s0;
                hev_tc_steady(&plain, w_t, tau, &wp0, &tp0, &s0);
                for (int h = -2; h <= n + 1; ++h) {
                    double wp, tp, sr;
                    int seg = h;
                    hev_tc_steady_seg(&prep, w_t, tau, &wp, &tp, &sr, &seg);
                    assert_same(wp, wp0);
                    assert_same(tp, tp0);
                    assert_same(sr, s0);
                    used += seg == h && h >= 0;
                }
            }
        }
        if (variant == 0)
            assert_true(used > 0); /* hints were taken */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table1d_search_matches_scan),
        cmocka_unit_test(table2d_row_col_equal_lookup),
        cmocka_unit_test(table1d_eval_many_equals_eval),
        cmocka_unit_test(motor_zero_torque_draws_nothing),
        cmocka_unit_test(engine_rates_with_factors_equal_plain),
        cmocka_unit_test(engine_rates_memo_changes_nothing),
        cmocka_unit_test(battery_prepared_step_equals_plain),
        cmocka_unit_test(store_prepared_step_equals_plain),
        cmocka_unit_test(table2d_row_on_edge_is_corner),
        cmocka_unit_test(pt_memo_changes_nothing),
        cmocka_unit_test(ps_zero_store_is_its_definition),
        cmocka_unit_test(step_memo_answers_only_its_demand),
        cmocka_unit_test(sim_step_memo_changes_nothing),
        cmocka_unit_test(drive_memo_changes_nothing),
        cmocka_unit_test(fmax_fmin_equal_libm),
        cmocka_unit_test(tc_segment_hint_changes_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
