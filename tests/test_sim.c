/* test_sim.c - drive-cycle simulation: the energy audit on every shipped
** vehicle x every shared cycle, backward vs forward, dt convergence, the
** seed's Examples 3.3 and 3.4, the BEV against a hand road-load integral. */
#include "hev_sim_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/io.h"
#include "hevsim/motor.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

static hev_results run(const hev_vehicle *v, const hev_cycle *c, hev_sim_mode mode, double dt,
                       const char *ems)
{
    hev_sim_options o = hev_sim_options_default();
    o.mode = mode;
    o.dt = dt;
    o.ems = ems;
    hev_results r;
    hev_error err;
    hev_status s = hev_simulate(v, c, &o, &r, &err);
    if (s != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s on %s (%s, dt %g): %s", v->name, c->name,
                 mode == HEV_SIM_FORWARD ? "forward" : "backward", dt, buf);
    }
    return r;
}

static void check_finite(const hev_results *r)
{
    const double *f[] = {&r->distance_m, &r->fuel_kg, &r->fuel_l, &r->fuel_l_per_100km,
                         &r->mpg_us, &r->co2_g_per_km, &r->elec_wh_per_km, &r->soc_initial,
                         &r->soc_final, &r->fuel_l_per_100km_soc_corrected,
                         &r->max_speed_shortfall_mps, &r->audit.residual_rel,
                         &r->audit.fuel_j, &r->audit.store_j, &r->audit.kinetic_j};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; ++i)
        assert_finite(*f[i]);
    for (int i = 0; i < HEV_SPECIES_COUNT; ++i)
        assert_finite(r->emis_g_per_km[i]);
    double tm = 0.0;
    for (int i = 0; i < HEV_MODE_COUNT; ++i)
        tm += r->time_in_mode_s[i];
    assert_close(tm, r->duration_s, 1e-6 * r->duration_s); /* modes cover the run */
}

typedef struct names {
    int n;
    char name[64][128];
} names;

static void add(const char *name, const char *path, void *ctx)
{
    (void)path;
    names *c = ctx;
    if (c->n < 64)
        snprintf(c->name[c->n++], sizeof c->name[0], "%s", name);
}

/* The main correctness net: every shipped vehicle on every cycle of
** ../shared/cycles, backward at 1 s and forward at 0.1 s, closes its energy
** audit within HEV_AUDIT_TOL = 1e-9 (hev_sim_run fails otherwise) and has no NaN. */
static void audit_closes_everywhere(void **state)
{
    (void)state;
    names veh = {0};
    hev_vehicle_list(add, &veh);
    assert_true(veh.n >= 3);
    const char *cycles[] = {"udds", "ftp75", "hwfet", "us06", "sc03", "la92", "nycc",
                            "wltc_class3b", "wltc_class3a", "nedc", "idc", "wmtc", "ftpmc1b"};
    for (int i = 0; i < veh.n; ++i) {
        hev_vehicle *v = hev_test_vehicle(veh.name[i]);
        for (size_t j = 0; j < sizeof cycles / sizeof cycles[0]; ++j) {
            hev_cycle c;
            hev_test_cycle(cycles[j], &c);
            hev_results b = run(v, &c, HEV_SIM_BACKWARD, 1.0, NULL);
            assert_true(b.audit.residual_rel <= HEV_AUDIT_TOL);
            check_finite(&b);
            hev_results f = run(v, &c, HEV_SIM_FORWARD, 0.1, NULL);
            assert_true(f.audit.residual_rel <= HEV_AUDIT_TOL);
            check_finite(&f);
            /* the audit's kinetic term is the state's: 1/2 m_eff (v_end^2 - v_0^2) = 0
            ** for cycles that start and end at rest */
            assert_close(b.audit.kinetic_j, 0.0, 1e-9 * b.audit.right_j);
            hev_cycle_free(&c);
        }
        hev_vehicle_free(v);
    }
}

/* Backward and forward agree on fuel within 2 % where the trace is followed. */
static void backward_forward_agree(void **state)
{
    (void)state;
    const char *vs[] = {"seed-series", "conventional", "bev"};
    const char *cs[] = {"udds", "hwfet"};
    for (int i = 0; i < 3; ++i) {
        hev_vehicle *v = hev_test_vehicle(vs[i]);
        for (int j = 0; j < 2; ++j) {
            hev_cycle c;
            hev_test_cycle(cs[j], &c);
            hev_results b = run(v, &c, HEV_SIM_BACKWARD, 1.0, NULL);
            hev_results f = run(v, &c, HEV_SIM_FORWARD, 0.1, NULL);
            assert_false(b.trace_miss);
            assert_false(f.trace_miss); /* the PI driver stays inside the EPA band */
            if (v->has_engine)
                assert_rel(f.fuel_kg, b.fuel_kg, 0.02);
            else
                assert_rel(f.elec_wh_per_km, b.elec_wh_per_km, 0.02);
            assert_rel(f.distance_m, b.distance_m, 0.005);
            hev_cycle_free(&c);
        }
        hev_vehicle_free(v);
    }
}

/*
** Forward at the backward step (1 s, FASTSim's own step): the driver's
** gains are tuned for 0.1 s, so at 1 s its feedback is held within one
** step's reach (sim.c, driver_gain_bound) and it still follows the trace:
** fuel (BEV: Wh/km) within 2 % of the backward run at the same step, the
** distance within 1 %, inside the EPA band. (Unbounded, the driver rang
** between full throttle and full brake: UDDS at 12.1 L/100 km for
** seed-parallel against 3.8 backward, 246 samples off the trace.)
*/
static void forward_at_backward_step(void **state)
{
    (void)state;
    const char *vs[] = {"seed-series", "seed-parallel", "power-split", "p2", "conventional",
                        "bev"};
    hev_cycle c;
    hev_test_cycle("udds", &c);
    for (int i = 0; i < 6; ++i) {
        hev_vehicle *v = hev_test_vehicle(vs[i]);
        hev_results b = run(v, &c, HEV_SIM_BACKWARD, 1.0, NULL);
        hev_results f = run(v, &c, HEV_SIM_FORWARD, 1.0, NULL);
        if (f.trace_miss)
            fail_msg("%s: forward at 1 s leaves the EPA band", vs[i]);
        if (v->has_engine)
            assert_rel(f.fuel_kg, b.fuel_kg, 0.02);
        else
            assert_rel(f.elec_wh_per_km, b.elec_wh_per_km, 0.02);
        assert_rel(f.distance_m, b.distance_m, 0.01);
        hev_vehicle_free(v);
    }
    hev_cycle_free(&c);
}

/*
** The driver's feed-forward is the trace's own force, so wherever the
** powertrain and the brakes deliver it the vehicle stays on the trace; the
** PI only corrects what they do not give. A trace that speeds up to 15 m/s
** at 1.5 m/s^2, cruises and brakes to rest at 1.5 m/s^2 (about 0.15 g,
** well within every car's brakes and regen blending) is followed within
** 0.05 m/s from 1 s into the braking to the stop, forward at 0.1 s and
** dynamic at 0.01 s, by every shipped vehicle (the launch is not held to
** it: seed-parallel's dynamic start takes the drive off the wheels while
** it cranks in clutch mode 110, docs/dynamic.md). (The braking feed-forward
** was once scaled by the brakes' force instead of the driver's braking
** gain: the vehicle ran 0.45 m/s ahead on every deceleration, UDDS 26-39 m
** long, inside the EPA band and so never flagged.)
*/
static void follows_braking_ramp(void **state)
{
    (void)state;
    enum { N = 31 };
    double t[N], v[N];
    for (int k = 0; k < N; ++k) {
        t[k] = k;
        v[k] = k <= 10 ? 1.5 * k : k <= 15 ? 15.0 : k <= 25 ? 15.0 - 1.5 * (k - 15) : 0.0;
    }
    hev_cycle c;
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(N, t, v, NULL, "brake-ramp", &c, &err), HEV_OK);
    const char *vs[] = {"seed-series", "seed-parallel", "power-split", "p2", "conventional",
                        "bev"};
    for (int i = 0; i < 6; ++i) {
        hev_vehicle *veh = hev_test_vehicle(vs[i]);
        for (int m = 0; m < 2; ++m) {
            hev_results r;
            hev_sim *sim =
                hev_test_sim(veh, &c, m ? HEV_SIM_DYNAMIC : HEV_SIM_FORWARD, m ? 0.01 : 0.1, &r);
            hev_sim_series ser = hev_sim_get_series(sim);
            double worst = 0.0, at = 0.0;
            for (int k = 0; k < ser.n; ++k) /* braking, from 1 s into it */
                if (ser.t[k] >= 16.0 && fabs(ser.v[k] - ser.v_trace[k]) > worst) {
                    worst = fabs(ser.v[k] - ser.v_trace[k]);
                    at = ser.t[k];
                }
            if (worst > 0.05)
                fail_msg("%s %s: %.3f m/s off the braking trace at %.2f s", vs[i],
                         m ? "dynamic" : "forward", worst, at);
            assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
            hev_sim_free(sim);
        }
        hev_vehicle_free(veh);
    }
    hev_cycle_free(&c);
}

/*
** The transmission controller reads the converter's speed ratio (Eq. 3.78)
** for its shift rules. In a quasi-static run (backward, forward) that is the
** converter's steady point for the step's own demand, as the powertrain
** solves it, so the gears do not depend on the step: backward at 1 s and
** forward at 10 ms on UDDS spend about as long in each gear (within 30 s;
** UDDS moves for about 1 000 s), and the conventional car's fuel agrees
** within 1 %. (With the state of the step before, a 1 s launch step read a
** ratio far below its own, the estimated pump speed came out high and
** backward shifted 1 -> 2 at 9.5 km/h: 63 s in first against 174 s, fuel
** 1.9 % apart.)
*/
static void quasi_static_gears_agree(void **state)
{
    (void)state;
    const char *vs[] = {"conventional", "seed-parallel"};
    hev_cycle c;
    hev_test_cycle("udds", &c);
    for (int i = 0; i < 2; ++i) {
        hev_vehicle *veh = hev_test_vehicle(vs[i]);
        double t_gear[2][8] = {{0}};
        hev_results r[2];
        for (int m = 0; m < 2; ++m) {
            const double dt = m ? 0.01 : 1.0;
            hev_sim *sim = hev_test_sim(veh, &c, m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD, dt, &r[m]);
            hev_sim_series ser = hev_sim_get_series(sim);
            for (int k = 0; k < ser.n; ++k)
                if (ser.v[k] > 0.1 && ser.gear[k] >= 1 && ser.gear[k] <= 7)
                    t_gear[m][ser.gear[k]] += dt;
            hev_sim_free(sim);
        }
        for (int g = 1; g <= veh->gearbox.n_gears; ++g)
            if (fabs(t_gear[0][g] - t_gear[1][g]) > 30.0)
                fail_msg("%s: %.0f s in gear %d backward, %.0f s forward", vs[i], t_gear[0][g], g,
                         t_gear[1][g]);
        if (!veh->has_store) /* a hybrid's fuel also follows its SOC, not balanced here */
            assert_rel(r[1].fuel_kg, r[0].fuel_kg, 0.01);
        hev_vehicle_free(veh);
    }
    hev_cycle_free(&c);
}

/* Results converge as dt halves (backward 0.5, 0.25, 0.125 s; forward 0.1,
** 0.05, 0.025 s): successive changes shrink or are already below 0.1 %.
** Backward starts at 0.5 s: from 1 s to 0.5 s the conventional car's gear
** events are still pre-asymptotic (changes 0.07 % then 0.18 %, then 0.03 %).
** Forward starts at 0.1 s: the transmission controller's 0.5 s shift and
** its 0.5 s signal filter (shift.h) must span several steps, and at 0.2 s its
** launch up-shift falls one step apart (0.2 -> 0.1 s 0.3 %, -> 0.05 s
** 0.57 %, -> 0.025 s 0.05 % for the conventional car). */
static void converges_with_dt(void **state)
{
    (void)state;
    const char *vs[] = {"seed-series", "conventional", "bev"};
    hev_cycle c;
    hev_test_cycle("udds", &c);
    for (int i = 0; i < 3; ++i) {
        hev_vehicle *v = hev_test_vehicle(vs[i]);
        for (int m = 0; m < 2; ++m) {
            hev_sim_mode mode = m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
            double dts[3] = {m ? 0.1 : 0.5, m ? 0.05 : 0.25, m ? 0.025 : 0.125};
            double y[3];
            for (int k = 0; k < 3; ++k) {
                hev_results r = run(v, &c, mode, dts[k], NULL);
                y[k] = v->has_engine ? r.fuel_kg : r.elec_wh_per_km;
            }
            double d1 = fabs(y[1] - y[0]) / y[2], d2 = fabs(y[2] - y[1]) / y[2];
            if (!(d2 <= d1 + 1e-12 || d2 < 1e-3))
                fail_msg("%s %s: %g %g %g do not converge", v->name, m ? "forward" : "backward",
                         y[0], y[1], y[2]);
            assert_true(d2 < 0.01);
        }
        hev_vehicle_free(v);
    }
    hev_cycle_free(&c);
}

/* The bookkeeping of a run that holds whatever the operating line: fuel =
** fuel energy / LHV, litres = kg / density, mpg x L/100 km = 235.21, CO2 from
** the fuel's carbon, the audit closed. */
static void check_3_3_balance(const hev_vehicle *v, const hev_results *r)
{
    assert_rel(r->fuel_kg, r->audit.fuel_j / v->engine.fuel.lhv, 1e-9);
    assert_rel(r->fuel_l, r->fuel_kg / v->engine.fuel.density_kg_per_l, 1e-12);
    assert_rel(r->mpg_us, 235.214583 / r->fuel_l_per_100km, 1e-6);
    assert_rel(r->co2_g_per_km * r->distance_m / 1e3,
               r->fuel_kg * 1e3 * v->engine.fuel.carbon_fraction * 44.01 / 12.011, 1e-9);
    assert_true(fabs(r->audit.residual_rel) < 1e-9);
    assert_close(r->soc_final, r->soc_initial, 0.05); /* charge-sustaining within a few % */
}

/*
** Example 3.3, the series HEV on UDDS. Its operating line is a calibration
** toward the seed's 8.85 L/100 km (seed-series.yaml), so the fuel figure is
** not asserted; what is independent of it is: the trace's 11.99 km; the
** engine-shaft demand, which in a series car is the motor's electrical power
** plus accessories and does not depend on the engine's line at all (same
** for the best-BSFC line, within Fig. 3.9's -20...+40 kW); the bookkeeping;
** and the best-BSFC line, the fuel-optimal speed for each power, burning no
** more at any of its powers than the calibrated line and less over the cycle.
*/
static void example_3_3(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("seed-series");
    hev_vehicle *vb = hev_test_vehicle("seed-series");
    assert_true(v->op_line_given); /* the calibration */
    vb->op_line_given = false;     /* the best-BSFC line of Table 3.1 */
    hev_error err;
    assert_int_equal(hev_vehicle_prepare(vb, &err), HEV_OK);
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_results r = run(v, &c, HEV_SIM_BACKWARD, 1.0, NULL);
    hev_results b = run(vb, &c, HEV_SIM_BACKWARD, 1.0, NULL);
    assert_close(r.distance_m, 11990.2, 1.0); /* PROVENANCE.md: 11.9902 km */
    assert_false(r.trace_miss);
    assert_true(r.bus_demand_min_w < -15e3 && r.bus_demand_min_w > -30e3);
    assert_true(r.bus_demand_max_w > 30e3 && r.bus_demand_max_w < 50e3);
    assert_rel(b.bus_demand_min_w, r.bus_demand_min_w, 1e-12);
    assert_rel(b.bus_demand_max_w, r.bus_demand_max_w, 1e-12);
    check_3_3_balance(v, &r);
    check_3_3_balance(vb, &b);
    /* at each breakpoint power of the best line: no more fuel than at the
    ** calibrated line's speed for that power */
    const hev_table1d *bl = &vb->op_line;
    for (int i = 0; i < bl->n; ++i) {
        const double p = bl->x[i], wb = bl->y[i], wc = hev_table1d_eval(&v->op_line, p);
        double mb, mc;
        if (p > v->p_engine_max)
            break;
        assert_false(hev_engine_fuel_rate(&v->engine, p / wb, wb, &mb) & HEV_LOOKUP_INFEASIBLE);
        if (hev_engine_fuel_rate(&v->engine, p / wc, wc, &mc) & HEV_LOOKUP_INFEASIBLE)
            continue;
        if (!(mb <= mc * (1.0 + 1e-12)))
            fail_msg("%g kW: best line %g rpm burns %g kg/s > calibrated %g rpm %g kg/s",
                     p / 1e3, wb * HEV_RADS_TO_RPM, mb, wc * HEV_RADS_TO_RPM, mc);
    }
    assert_true(b.fuel_l_per_100km_soc_corrected < r.fuel_l_per_100km_soc_corrected);
    assert_true(b.fuel_kg < r.fuel_kg);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
    hev_vehicle_free(vb);
}

/* Example 3.4: bus current over US06 at 375 V (Eqs. 3.35-3.36). Tolerance:
** Fig. 3.17 shows about -150...+200 A. Independently of the maps, the
** envelope caps |P_mech| at 58.64 kW (Fig. 3.16), so motoring current <=
** 58.64 kW / (0.85 * 375 V) = 184 A (Table 3.2 never goes below 89 %,
** 0.85 leaves room for the out-of-map rule) and regenerating current >=
** -58.64 kW / 375 V = -156 A (eta <= 1). US06's demand exceeds the envelope
** both ways, so both ends must come close to it: max >= 120 A, min <= -80 A. */
static void example_3_4(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("seed-series");
    hev_cycle raw, c;
    hev_test_cycle("us06", &raw);
    memset(&c, 0, sizeof c);
    assert_int_equal(hev_cycle_resample(&raw, 1.0, &c), HEV_OK);
    int n = c.n - 1;
    double *w = calloc((size_t)n, sizeof *w), *tau = calloc((size_t)n, sizeof *tau);
    double *cur = calloc((size_t)n, sizeof *cur);
    for (int k = 0; k < n; ++k) {
        hev_demand d;
        hev_demand_from_speeds(v, k, 1.0, c.v[k], c.v[k + 1], 0.0, &d);
        w[k] = hev_driveline_shaft_speed(&v->driveline, d.v);
        tau[k] = hev_driveline_shaft_torque(&v->driveline, d.wheel_torque);
    }
    assert_int_equal(hev_motor_bus_current_trace(&v->motor, n, w, tau, 375.0, cur, NULL, NULL,
                                                 NULL), HEV_OK);
    double lo = 0, hi = 0;
    for (int k = 0; k < n; ++k) {
        lo = cur[k] < lo ? cur[k] : lo;
        hi = cur[k] > hi ? cur[k] : hi;
    }
    assert_true(hi >= 120.0 && hi <= 184.0);
    assert_true(lo <= -80.0 && lo >= -156.4);
    free(w);
    free(tau);
    free(cur);
    hev_cycle_free(&c);
    hev_cycle_free(&raw);
    hev_vehicle_free(v);
}

/* The BEV's consumption lies between two hand road-load integrals over UDDS:
** lower = (positive wheel energy - all braking energy + accessories) / km
** (every efficiency 1, every joule of braking recovered); upper = (positive
** wheel energy / 0.8 + accessories) / km (no regen at all, 80 % chain). */
static void bev_wh_per_km_band(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("bev");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_results r = run(v, &c, HEV_SIM_BACKWARD, 1.0, NULL);
    /* numbers of data/vehicles/bev.yaml */
    const double m = 1660.0, crr = 0.008, cd = 0.29, A = 2.27, rho = 1.2, rw = 0.315;
    const double jw = 3.26, jm = 0.043, ifd = 7.94;
    double me = m + (jw + jm * ifd * ifd) / (rw * rw);
    double epos = 0.0, eneg = 0.0, dist = 0.0;
    for (int k = 0; k + 1 < c.n; ++k) {
        double v0 = c.v[k], v1 = c.v[k + 1], vm = 0.5 * (v0 + v1);
        if (v0 == 0.0 && v1 == 0.0)
            continue;
        double f = me * (v1 - v0) + m * 9.80665 * crr + 0.5 * rho * cd * A * vm * vm;
        double p = f * vm;
        if (p > 0)
            epos += p;
        else
            eneg += p;
        dist += vm;
    }
    double eacc = 500.0 * (c.t[c.n - 1] - c.t[0]);
    double lower = (epos + eneg + eacc) / 3600.0 / (dist / 1e3);
    double upper = (epos / 0.8 + eacc) / 3600.0 / (dist / 1e3);
    if (!(r.elec_wh_per_km > lower && r.elec_wh_per_km < upper))
        fail_msg("BEV %.1f Wh/km outside [%.1f, %.1f]", r.elec_wh_per_km, lower, upper);
    assert_true(r.soc_final < r.soc_initial);
    assert_close(r.fuel_kg, 0.0, 0.0);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

/* A vehicle that cannot follow the trace falls behind and says so: the
** 220 N*m motor through 3.5:1 gives at most 220*3.5*0.97/0.30 = 2490 N, i.e.
** about 1.6 m/s^2 for 1545 kg, far below US06's 3.75 m/s^2. */
static void trace_miss_reported(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("seed-series");
    hev_cycle c;
    hev_test_cycle("us06", &c);
    hev_results r = run(v, &c, HEV_SIM_BACKWARD, 1.0, NULL);
    assert_true(r.trace_miss);
    assert_true(r.max_speed_shortfall_mps > 0.5);
    assert_true(r.distance_error_m < 0.0);
    assert_true(r.infeasible_s > 0.0);
    assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
    /* the sim's trace figures (band precomputed at create) equal the cycle
    ** module's own hev_cycle_trace_check on the recorded series */
    hev_sim_options o = hev_sim_options_default();
    hev_sim *sim = NULL;
    hev_error err;
    assert_int_equal(hev_sim_create(v, &c, &o, &sim, &err), HEV_OK);
    hev_results r2;
    assert_int_equal(hev_sim_run(sim, &r2, &err), HEV_OK);
    hev_sim_series ser = hev_sim_get_series(sim);
    hev_trace_check tc;
    assert_int_equal(hev_cycle_trace_check(hev_sim_cycle(sim), ser.t, ser.v, ser.n, &tc), HEV_OK);
    assert_int_equal(r2.trace_miss_samples, tc.misses);
    assert_close(r2.longest_miss_s, tc.longest_miss_s, 1e-9);
    assert_close(r2.max_speed_shortfall_mps, tc.max_shortfall_mps, 1e-12);
    assert_close(r2.distance_error_m, tc.distance_error_m, 1e-6);
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

/* Performance figures: top speed where max force meets road load; hand
** check of the BEV's top speed from its motor limits. */
static void performance(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("bev");
    hev_perf p;
    hev_error err;
    assert_int_equal(hev_perf_run(v, 0.05, 50.0 * HEV_KMH_TO_MPS, &p, &err), HEV_OK);
    assert_true(p.t_0_60mph_s > 5.0 && p.t_0_60mph_s < 20.0);
    assert_true(p.t_0_100kmh_s > p.t_0_60mph_s);
    /* motor max speed 10390 rpm through 7.94 on 0.315 m wheels: 155.7 km/h cap */
    double vcap = 10390.0 * HEV_RPM_TO_RADS / 7.94 * 0.315;
    assert_true(p.top_speed_mps <= vcap + 1e-6);
    double f = hev_body_road_force(&v->body, p.top_speed_mps, 0.0);
    assert_true(f > 0.0);
    assert_true(p.gradeability > 0.1);
    hev_vehicle_free(v);
}

/* Road-load terms against closed forms: 20 m/s for 200 s up a 5 % grade
** (theta = atan 0.05): grade work m g sin(theta) d, rolling m g Crr cos(theta) d,
** aero 1/2 rho Cd A v^3 t, kinetic 0; the audit still closes. */
static void road_loads_closed_form(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("bev");
    double t[3] = {0, 100, 200}, sp[3] = {20, 20, 20};
    double th = atan(0.05), g[3] = {th, th, th};
    hev_cycle c;
    hev_error err;
    memset(&c, 0, sizeof c);
    assert_int_equal(hev_cycle_from_arrays(3, t, sp, g, "hill", &c, &err), HEV_OK);
    hev_results r = run(v, &c, HEV_SIM_BACKWARD, 1.0, NULL);
    const double m = 1660.0, d = 4000.0;
    assert_rel(r.distance_m, d, 1e-12);
    assert_rel(r.audit.grade_j, m * 9.80665 * sin(th) * d, 1e-9);
    assert_rel(r.audit.rolling_j, m * 9.80665 * 0.008 * cos(th) * d, 1e-9);
    assert_rel(r.audit.aero_j, 0.5 * 1.2 * 0.29 * 2.27 * 20.0 * 20.0 * 20.0 * 200.0, 1e-9);
    assert_close(r.audit.kinetic_j, 0.0, 1e-6);
    assert_close(r.audit.accessory_j, 500.0 * 200.0, 1e-6);
    assert_true(r.audit.residual_rel <= 1e-9);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(audit_closes_everywhere),
        cmocka_unit_test(backward_forward_agree),
        cmocka_unit_test(forward_at_backward_step),
        cmocka_unit_test(follows_braking_ramp),
        cmocka_unit_test(quasi_static_gears_agree),
        cmocka_unit_test(converges_with_dt),
        cmocka_unit_test(example_3_3),
        cmocka_unit_test(example_3_4),
        cmocka_unit_test(bev_wh_per_km_band),
        cmocka_unit_test(trace_miss_reported),
        cmocka_unit_test(performance),
        cmocka_unit_test(road_loads_closed_form),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
