/* test_engine.c - engine model (seed Section 3.1): closed forms, the seed's
** examples, Table 3.1 look-ups, operating line, state machine, bad files. */
#include "hev_sim_test.h"

#include <string.h>

#include "hevsim/engine.h"
#include "hevsim/io.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

#define T_ROOM (20.0 + HEV_CELSIUS_K)
#define RPM HEV_RPM_TO_RADS

static hev_engine_def *new_def(void)
{
    hev_engine_def *d = malloc(sizeof *d);
    assert_non_null(d);
    *d = hev_engine_def_default();
    return d;
}

static hev_engine_inputs crank_inputs(double starter)
{
    hev_engine_inputs in;
    memset(&in, 0, sizeof in);
    in.run = true;
    in.starter_torque = starter;
    in.ambient_temp = T_ROOM;
    return in;
}

/* Eq. 3.1 with constant net torque: w(t) = (tau_net / J) t exactly. */
static void cranking_constant_net_torque(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    hev_table1d_constant(&d->alpha3, 0.0);
    hev_table1d_constant(&d->alpha4, 0.0);
    hev_table1d_constant(&d->alpha2, 10.0);
    hev_table1d_constant(&d->access_power, 0.0);
    d->access_torque_const = 5.0;
    assert_int_equal(hev_engine_def_validate(d, NULL), HEV_OK);
    hev_engine_state st;
    hev_engine_state_init(d, &st, T_ROOM);
    hev_engine_inputs in = crank_inputs(50.0);
    const double dt = 1e-3, a = (50.0 - 10.0 - 5.0) / d->inertia; /* 175 rad/s^2 */
    for (int k = 1; k <= 150; ++k) { /* 0.15 s: 26 rad/s, below the 36.65 rad/s firing */
        hev_engine_outputs out;
        assert_int_equal(hev_engine_step(d, &st, &in, dt, &out), HEV_OK);
        assert_int_equal(out.mode, HEV_ENGINE_CRANKING);
        assert_close(out.speed, a * k * dt, 1e-10);
        assert_true(out.fuel_rate == 0.0); /* no combustion while cranking */
    }
    free(d);
}

/* Static breakaway (Eq. 3.3 as a threshold): 30 N*m for the seed's engine. */
static void breakaway_threshold(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    assert_close(hev_engine_breakaway_torque(d, T_ROOM), 30.0, 1e-12);
    hev_engine_state st;
    hev_engine_state_init(d, &st, T_ROOM);
    hev_engine_inputs in = crank_inputs(29.0);
    hev_engine_outputs out;
    for (int k = 0; k < 100; ++k)
        hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_true(st.speed == 0.0);
    in.starter_torque = 31.0; /* above breakaway, above Coulomb + accessories (23.2) */
    hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_true(st.speed > 0.0);
    free(d);
}

/*
** Closed form of Eq. 3.1 for the seed's engine below 800 rpm, where the
** accessory torque is constant (500 W / 83.78 rad/s = 5.968 N*m):
** J dw/dt = A - B w - C w^2, A = 50 - 5.968 - 17.27, B = 28.99/wm,
** C = 98.63/wm^2: a Riccati equation with roots w+ > 0 > w-:
** w(t) = (w+ - R w-)/(1 - R), R = (w+/w-) exp(-lambda t), lambda = C (w+ - w-)/J.
*/
typedef struct riccati {
    double wp, wn, lam;
} riccati;

static riccati seed_riccati(void)
{
    const double J = 0.2, wm = 4500.0 * RPM;
    const double A = 50.0 - 500.0 / (800.0 * RPM) - 17.27, B = 28.99 / wm, C = 98.63 / (wm * wm);
    riccati r;
    r.wp = (-B + sqrt(B * B + 4 * A * C)) / (2 * C);
    r.wn = (-B - sqrt(B * B + 4 * A * C)) / (2 * C);
    r.lam = C * (r.wp - r.wn) / J;
    return r;
}

static double riccati_w(riccati r, double t)
{
    const double R = (r.wp / r.wn) * exp(-r.lam * t);
    return (r.wp - R * r.wn) / (1.0 - R);
}

static double riccati_time(riccati r, double w)
{
    const double Rf = (w - r.wp) / (w - r.wn);
    return -log(Rf * r.wn / r.wp) / r.lam;
}

/* Crank with the seed's model at dt up to t_end; returns w(t_end), or the
** interpolated firing time in *t_fire (NAN if not fired). */
static double crank(const hev_engine_def *d, double dt, double t_end, double *t_fire)
{
    hev_engine_state st;
    hev_engine_state_init(d, &st, T_ROOM);
    hev_engine_inputs in = crank_inputs(50.0);
    const int n = (int)lround(t_end / dt);
    if (t_fire)
        *t_fire = NAN;
    for (int k = 1; k <= n; ++k) {
        const double w0 = st.speed;
        hev_engine_outputs out;
        hev_engine_step(d, &st, &in, dt, &out);
        if (out.fired && t_fire)
            *t_fire = (k - 1) * dt + dt * (d->w_fire - w0) / (out.speed - w0);
    }
    return st.speed;
}

static void fire_time_matches_closed_form(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    const riccati r = seed_riccati();
    const double t_exact = riccati_time(r, 350.0 * RPM);
    /* The seed's Fig. 3.6(b): fires within ~0.2-0.3 s. The spec's check
    ** without accessories: 36.65 rad/s / ((50 - 17.27)/0.2) = 0.224 s. */
    assert_true(t_exact > 0.2 && t_exact < 0.3);
    assert_close(350.0 * RPM / ((50.0 - 17.27) / 0.2), 0.224, 1e-3);
    double t_fire;
    crank(d, 1e-4, 0.4, &t_fire);
    assert_close(t_fire, t_exact, 2e-4);
    free(d);
}

/* First-order integrator: the error at t = 0.2 s halves with dt. */
static void cranking_converges_first_order(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    const riccati r = seed_riccati();
    const double w_exact = riccati_w(r, 0.2);
    assert_true(w_exact < d->w_fire); /* still cranking at 0.2 s */
    double e[4];
    for (int i = 0; i < 4; ++i)
        e[i] = fabs(crank(d, 2e-3 / (1 << i), 0.2, NULL) - w_exact);
    for (int i = 0; i < 3; ++i) {
        const double ratio = e[i] / e[i + 1];
        if (!(ratio > 1.8 && ratio < 2.2))
            fail_msg("error ratio %g at dt = %g (errors %g, %g)", ratio, 2e-3 / (1 << i), e[i],
                     e[i + 1]);
    }
    assert_true(e[3] < 0.05); /* rad/s */
    free(d);
}

/* Starts the engine idling at w (skipping cranking). */
static void idle_at(const hev_engine_def *d, hev_engine_state *st, double w)
{
    hev_engine_state_init(d, st, T_ROOM);
    st->mode = HEV_ENGINE_IDLE;
    st->speed = w;
}

/*
** P-only governor without feed-forward: steady state kp e = tau_acc + tau_cct
** at w = w_i - e (accessory torque constant below 800 rpm):
** (a4/wm^2) w^2 + (a3/wm + kp) w + (tau_acc + a2 - kp w_i) = 0.
*/
static void governor_p_only_steady_error(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    d->gov_feedforward = false;
    d->gov_ki = 0.0;
    const double wm = 4500.0 * RPM, wi = 770.0 * RPM, kp = 4.0;
    const double qa = 98.63 / (wm * wm), qb = 28.99 / wm + kp,
                 qc = 500.0 / (800.0 * RPM) + 17.27 - kp * wi;
    const double w_ss = (-qb + sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
    hev_engine_state st;
    idle_at(d, &st, wi);
    hev_engine_inputs in = crank_inputs(0.0);
    hev_engine_outputs out;
    for (int k = 0; k < 10000; ++k) /* 10 s */
        hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_int_equal(out.mode, HEV_ENGINE_IDLE);
    assert_close(st.speed, w_ss, 1e-8);
    /* tens of rpm low (about 72): the literal gains cannot hold 770 rpm alone */
    assert_true((wi - w_ss) * HEV_RADS_TO_RPM > 60.0 && (wi - w_ss) * HEV_RADS_TO_RPM < 80.0);
    free(d);
}

/*
** With the Eq. 3.8 feed-forward the load is cancelled, so the discrete PID's
** quasi-steady balance is J de/dt = -(kp e + ki S) (S = Ts sum e) with e
** decaying as de/dt = -(ki/kp) e (time constant kp/ki = 400 s), hence
** e = -ki S / (kp - J ki / kp).
*/
static void governor_feedforward_steady_error(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    hev_engine_state st;
    idle_at(d, &st, d->w_idle - 10.0);
    hev_engine_inputs in = crank_inputs(0.0);
    hev_engine_outputs out;
    for (int k = 0; k < 20000; ++k) /* 20 s */
        hev_engine_step(d, &st, &in, 1e-3, &out);
    const double e = d->w_idle - st.speed;
    const double kp = d->gov_kp, ki = d->gov_ki;
    assert_close(e, -ki * st.gov_sum / (kp - d->inertia * ki / kp), 1e-8); /* ~1e-3 rad/s */
    assert_true(fabs(e) < 0.01); /* rad/s */
    free(d);
}

/* Example 3.1/3.2 together: fired, idle near 770 rpm after 1 s, governor
** torque within [0, tau_max(w)] throughout (Eq. 3.21 limits). */
static void seed_examples_and_governor_limits(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    hev_engine_state st;
    hev_engine_state_init(d, &st, T_ROOM);
    hev_engine_inputs in = crank_inputs(50.0);
    hev_engine_outputs out;
    bool fired = false, hit_limit = false;
    for (int k = 1; k <= 1000; ++k) {
        const double w0 = st.speed;
        hev_engine_step(d, &st, &in, 1e-3, &out);
        fired |= out.fired;
        assert_true(out.torque_gen >= 0.0);
        assert_true(out.torque_gen <= hev_engine_max_torque(d, w0) + 1e-12);
        hit_limit |= out.limited;
    }
    assert_true(fired);
    assert_true(hit_limit); /* kp e = 4 * 44 rad/s > tau_max just after firing */
    assert_int_equal(out.mode, HEV_ENGINE_IDLE);
    assert_close(st.speed * HEV_RADS_TO_RPM, 770.0, 0.02 * 770.0);
    free(d);
}

/* A dt longer than Ts is split into sub-steps: one 0.1 s step equals ten
** 0.01 s steps, and the idle stays put even at dt = 1 s (without the split
** the discrete loop 1 - dt kp / J would be unstable for dt >= 0.1 s). */
static void long_steps_are_substepped(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    hev_engine_state a, b;
    idle_at(d, &a, d->w_idle - 20.0);
    idle_at(d, &b, d->w_idle - 20.0);
    hev_engine_inputs in = crank_inputs(0.0);
    hev_engine_outputs oa, ob;
    double fuel_b = 0.0;
    assert_int_equal(hev_engine_step(d, &a, &in, 0.1, &oa), HEV_OK);
    for (int k = 0; k < 10; ++k) {
        hev_engine_step(d, &b, &in, 0.01, &ob);
        fuel_b += ob.fuel_rate / 10.0;
    }
    assert_close(a.speed, b.speed, 1e-12);
    assert_close(oa.fuel_rate, fuel_b, 1e-15);
    for (int k = 0; k < 30; ++k)
        hev_engine_step(d, &a, &in, 1.0, &oa);
    assert_close(a.speed, d->w_idle, 0.02 * d->w_idle);
    assert_int_equal(oa.mode, HEV_ENGINE_IDLE);
    free(d);
}

/* Table 3.1 as printed (mL/s), an independent copy of the seed's numbers. */
static const double T31_KW[6] = {0, 5, 10, 15, 20, 25};
static const double T31_RPM[10] = {1600, 1800, 2000, 2200, 2400, 2600, 2800, 3000, 3200, 3400};
static const double T31[6][10] = {
    {0.092, 0.183, 0.183, 0.366, 0.366, 0.801, 0.801, 0.985, 1.076, 1.168},
    {0.275, 0.275, 0.366, 0.710, 0.710, 0.985, 1.076, 1.168, 1.259, 1.420},
    {0.527, 0.527, 0.618, 0.893, 0.893, 1.214, 1.351, 1.420, 1.511, 1.649},
    {0.710, 0.710, 0.801, 1.168, 1.168, 1.466, 1.603, 1.695, 1.786, 1.878},
    {-1, 1.076, 1.076, 1.466, 1.420, 1.786, 1.878, 1.992, 2.084, 2.153},
    {-1, 1.351, 1.420, 1.695, 1.786, 2.153, 2.198, 2.290, 2.359, 2.404}};

static double ml_s(const hev_engine_def *d, double kw, double rpm, unsigned *flags)
{
    double kg;
    const double w = rpm * RPM;
    *flags = hev_engine_fuel_rate(d, kw * 1e3 / w, w, &kg);
    return kg / d->fuel.density_kg_per_l * 1e3;
}

static void check_table31(const hev_engine_def *d)
{
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 10; ++j) {
            unsigned f;
            const double v = ml_s(d, T31_KW[i], T31_RPM[j], &f);
            if (T31[i][j] < 0) {
                assert_true(f & HEV_LOOKUP_INFEASIBLE);
                continue;
            }
            assert_int_equal(f, HEV_LOOKUP_OK);
            assert_close(v, T31[i][j], 1e-12);
        }
}

static void table31_exact_and_infeasible(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    check_table31(d);
    /* the data file holds the same table */
    hev_error err;
    assert_int_equal(hev_engine_def_load("engines/seed_diesel_1p8.yaml", d, &err), HEV_OK);
    check_table31(d);
    unsigned f;
    /* bilinear between grid points: 2.5 kW at 1700 rpm = mean of 4 cells */
    assert_close(ml_s(d, 2.5, 1700, &f), (0.092 + 0.183 + 0.275 + 0.275) / 4, 1e-12);
    assert_int_equal(f, HEV_LOOKUP_OK);
    /* any stencil touching the 1600 rpm cells of 20/25 kW is infeasible */
    ml_s(d, 17.0, 1700, &f);
    assert_true(f & HEV_LOOKUP_INFEASIBLE);
    ml_s(d, 17.0, 1800, &f);
    assert_false(f & HEV_LOOKUP_INFEASIBLE);
    /* above the max-torque curve: infeasible (600 rpm region clamps at 100 N*m) */
    double kg;
    assert_true(hev_engine_fuel_rate(d, 300.0, 2000 * RPM, &kg) & HEV_LOOKUP_INFEASIBLE);
    /* below the map's speeds: clamped and reported */
    ml_s(d, 0.0, 770, &f);
    assert_true(f & HEV_LOOKUP_OUT_OF_RANGE);
    free(d);
}

/* Above 25 kW: constant marginal fuel per kW from the 20 and 25 kW rows. */
static void extrapolation_above_25kw(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    unsigned f;
    for (int j = 1; j < 10; ++j) {
        const double z20 = T31[4][j], z25 = T31[5][j];
        for (double kw = 30.0; kw <= 35.0; kw += 5.0) {
            const double v = ml_s(d, kw, T31_RPM[j], &f);
            if (f & HEV_LOOKUP_INFEASIBLE)
                continue; /* above the torque curve */
            assert_true(f & HEV_LOOKUP_OUT_OF_RANGE);
            assert_close(v, z25 + (kw - 25.0) / 5.0 * (z25 - z20), 1e-12);
        }
    }
    ml_s(d, 35.0, 2400, &f);
    assert_false(f & HEV_LOOKUP_INFEASIBLE);
    assert_close(ml_s(d, 35.0, 2400, &f), 1.786 + 2.0 * (1.786 - 1.420), 1e-12);
    ml_s(d, 30.0, 1600, &f); /* the 1600 rpm column stays infeasible */
    assert_true(f & HEV_LOOKUP_INFEASIBLE);
    free(d);
}

static void check_operating_line(const hev_engine_def *d, double w_lo, double w_hi)
{
    hev_table1d ol;
    assert_int_equal(hev_engine_operating_line(d, &ol), HEV_OK);
    assert_true(ol.n >= 32);
    assert_true(ol.x[0] == 0.0);
    for (int i = 0; i < ol.n; ++i) {
        assert_true(ol.y[i] >= w_lo - 1e-9 && ol.y[i] <= w_hi + 1e-9);
        if (i > 0) /* speed rises (or holds) with power, as in Fig. 3.10 */
            assert_true(ol.y[i] >= ol.y[i - 1] - 1e-9);
    }
    /* never infeasible, also between the breakpoints */
    for (int k = 0; k <= 2000; ++k) {
        const double p = ol.x[ol.n - 1] * k / 2000.0, w = hev_table1d_eval(&ol, p);
        double kg;
        unsigned f = hev_engine_fuel_rate(d, p / w, w, &kg);
        if (f & HEV_LOOKUP_INFEASIBLE)
            fail_msg("operating line infeasible at %g W, %g rpm", p, w * HEV_RADS_TO_RPM);
    }
}

static void operating_line_feasible_monotone(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    check_operating_line(d, 1600 * RPM, 3400 * RPM);
    hev_table1d ol;
    hev_engine_operating_line(d, &ol);
    /* 0 kW: cheapest cell is 0.092 mL/s at 1600 rpm; 20 kW: 1800 rpm (1.076,
    ** tied with 2000, ties go low; 1600 is infeasible). */
    assert_close(ol.y[0], 1600 * RPM, 1e-9);
    assert_close(hev_table1d_eval(&ol, 20e3), 1800 * RPM, 1e-9);
    hev_error err;
    assert_int_equal(hev_engine_def_load("engines/prius_2zr_fxe_1p8.yaml", d, &err), HEV_OK);
    check_operating_line(d, d->w_idle, d->w_max);
    assert_int_equal(hev_engine_def_load("engines/si_2p0_conventional.yaml", d, &err), HEV_OK);
    check_operating_line(d, d->w_idle, d->w_max);
    free(d);
}

/* Willans model: fuel power = (tau w + fmep Vd w / 4 pi) / eta; the loader
** calibrates eta so the best brake efficiency on the max-torque curve is
** the file's 0.40; the closed-throttle torque equals the friction torque. */
static void willans_engine(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    hev_error err;
    assert_int_equal(hev_engine_def_load("engines/prius_2zr_fxe_1p8.yaml", d, &err), HEV_OK);
    const double w = 3000 * RPM, n = 3.0, tq = 100.0;
    const double fmep = (0.97 + 0.15 * n + 0.05 * n * n) * 1e5;
    const double tf = fmep * 1.798e-3 / (4 * HEV_PI);
    double kg;
    assert_int_equal(hev_engine_fuel_rate(d, tq, w, &kg), HEV_LOOKUP_OK);
    assert_rel(kg, (tq + tf) * w / d->willans_eta / d->fuel.lhv, 1e-12);
    assert_rel(hev_engine_cct(d, w, T_ROOM), tf, 1e-12);
    hev_engine_fuel_rate(d, -tf, w, &kg); /* motored at zero fuel */
    assert_close(kg, 0.0, 1e-15);
    double best = 0.0;
    for (int k = 0; k <= 4000; ++k) {
        const double wk = d->w_idle + (d->w_max - d->w_idle) * k / 4000.0;
        best = fmax(best, hev_engine_brake_efficiency(d, hev_engine_max_torque(d, wk), wk));
    }
    assert_close(best, 0.40, 1e-4);
    free(d);
}

/* Fuel properties and CO2 from carbon (44.01/12.011); emissions Eqs. 3.16-3.19. */
static void fuel_co2_emissions(void **state)
{
    (void)state;
    const hev_fuel dz = hev_fuel_diesel(), gs = hev_fuel_gasoline();
    assert_close(dz.density_kg_per_l, 3.167 / 3.785411784, 1e-12);
    assert_close(dz.lhv / 1e6, 128450 * 1055.05585262 / 3.167 / 1e6, 1e-9);
    assert_close(gs.density_kg_per_l, 2.819 / 3.785411784, 1e-12);
    assert_close(hev_fuel_co2_per_kg(&dz), 0.865 * 44.01 / 12.011, 1e-12);
    /* kg CO2 per litre of diesel ~2.65 (a widely quoted 2.6-2.7) */
    assert_close(hev_fuel_co2_per_kg(&dz) * dz.density_kg_per_l, 2.65, 0.05);
    hev_engine_def *d = new_def();
    double g[HEV_SPECIES_COUNT], kg;
    const double w = 2000 * RPM, tq = 10e3 / w; /* 10 kW: 0.618 mL/s */
    hev_engine_fuel_rate(d, tq, w, &kg);
    assert_close(kg, 0.618e-3 * dz.density_kg_per_l, 1e-15);
    hev_engine_emission_rates(d, tq, w, T_ROOM, g);
    /* at 20 degC: lambda_fuel 1.2, CO x3; EI_CO = 0.50 g/km / (0.054 L/km * rho) */
    assert_close(g[HEV_SPECIES_FUEL], 1e3 * kg * 1.2, 1e-12);
    assert_close(g[HEV_SPECIES_CO], 3.0 * kg * 0.50 / (0.054 * dz.density_kg_per_l), 1e-12);
    hev_engine_emission_rates(d, tq, w, d->t_thermostat, g);
    assert_close(g[HEV_SPECIES_NOX], kg * 0.25 / (0.054 * dz.density_kg_per_l), 1e-12);
    free(d);
}

/* Lumped warm-up at constant heat input: T(t) = Ta + (q/UA)(1 - exp(-UA t/C)),
** capped at the thermostat temperature. */
static void warmup_closed_form(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    for (int s = 0; s < HEV_SPECIES_COUNT; ++s)
        hev_table1d_constant(&d->temp_factor[s], 1.0);
    d->ua_ambient = 50.0;
    hev_engine_state st;
    idle_at(d, &st, d->w_idle);
    hev_engine_inputs in = crank_inputs(0.0);
    hev_engine_outputs out;
    for (int k = 0; k < 5000; ++k) /* settle the governor (5 s) */
        hev_engine_step(d, &st, &in, 1e-3, &out);
    const double q = d->coolant_fraction * out.fuel_power, t0 = st.coolant_temp;
    assert_true(q > 500.0);
    const double dt = 0.01;
    for (int k = 1; k <= 60000; ++k) { /* 600 s */
        hev_engine_step(d, &st, &in, dt, &out);
        const double t = k * dt;
        double expect = T_ROOM + (t0 - T_ROOM) * exp(-d->ua_ambient * t / d->thermal_capacity) +
                        q / d->ua_ambient * (1.0 - exp(-d->ua_ambient * t / d->thermal_capacity));
        expect = fmin(expect, d->t_thermostat);
        assert_close(st.coolant_temp, expect, 1e-6 * q / d->ua_ambient);
    }
    free(d);
}

/* cranking -> idle -> on -> off with the model's own transitions. */
static void state_transitions(void **state)
{
    (void)state;
    hev_engine_def *d = new_def();
    hev_engine_state st;
    hev_engine_state_init(d, &st, d->t_thermostat);
    hev_engine_inputs in = crank_inputs(50.0);
    in.ambient_temp = d->t_thermostat;
    hev_engine_outputs out;
    hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_int_equal(out.mode, HEV_ENGINE_CRANKING);
    int k = 0;
    while (out.mode == HEV_ENGINE_CRANKING && k++ < 1000)
        hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_int_equal(out.mode, HEV_ENGINE_IDLE);
    for (k = 0; k < 1000; ++k)
        hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_true(out.fuel_rate > 0.0);
    /* clutch in at a steady 2000 rpm with 50 N*m demand: Eq. 3.13, tau_a = 0 */
    const double w = 2000 * RPM, T = st.coolant_temp;
    in.clutched = true;
    in.shaft_speed = w;
    in.torque_demand = 50.0;
    hev_engine_step(d, &st, &in, 1e-3, &out); /* jumps to w: tau_a large, limited */
    assert_int_equal(out.mode, HEV_ENGINE_ON);
    hev_engine_step(d, &st, &in, 1e-3, &out);
    const double acc = 500.0 / w, cct = 17.27 + 28.99 * w / d->w_max +
                                         98.63 * (w / d->w_max) * (w / d->w_max);
    assert_close(out.torque_gen, 50.0 + acc + hev_engine_cct(d, w, T), 1e-9);
    assert_close(hev_engine_cct(d, w, T), cct, 1e-12);
    assert_close(out.torque_brake, 50.0, 1e-9);
    assert_close(out.shortfall, 0.0, 1e-12);
    /* hot fuel at brake torque tau_gen - tau_cct = 50 + acc */
    double kg;
    hev_engine_fuel_rate(d, 50.0 + acc, w, &kg);
    assert_close(out.fuel_rate, kg, 1e-15);
    /* demand above the curve: Eq. 3.14 limits, shortfall reported */
    in.torque_demand = 400.0;
    hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_true(out.limited);
    const double tmax = hev_engine_max_torque(d, w);
    assert_close(out.torque_gen, tmax, 1e-12);
    assert_close(out.shortfall, 400.0 - (tmax - acc - cct), 1e-9);
    /* key off while clutched: Eq. 3.7 braking torque, no fuel */
    in.run = false;
    hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_int_equal(out.mode, HEV_ENGINE_OFF);
    assert_close(out.torque_brake, -(acc + cct), 1e-9);
    assert_true(out.fuel_rate == 0.0);
    /* declutched: spins down to rest and stays there (guard w -> 0) */
    in.clutched = false;
    for (k = 0; k < 5000; ++k) {
        hev_engine_step(d, &st, &in, 1e-3, &out);
        assert_true(out.speed >= 0.0);
    }
    assert_true(st.speed == 0.0);
    /* idle -> on (free shaft) -> idle when the demand goes away */
    idle_at(d, &st, d->w_idle);
    in = crank_inputs(0.0);
    in.torque_demand = 20.0;
    hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_int_equal(out.mode, HEV_ENGINE_ON);
    in.torque_demand = 0.0;
    hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_int_equal(out.mode, HEV_ENGINE_IDLE);
    /* stall: a clutched shaft dragged below the stall speed */
    in.clutched = true;
    in.shaft_speed = 100 * RPM;
    hev_engine_step(d, &st, &in, 1e-3, &out);
    assert_true(out.stalled);
    assert_int_equal(out.mode, HEV_ENGINE_OFF);
    /* bad step arguments */
    assert_int_equal(hev_engine_step(d, &st, &in, 0.0, &out), HEV_ERR_ARG);
    in.torque_demand = NAN;
    assert_int_equal(hev_engine_step(d, &st, &in, 1e-3, &out), HEV_ERR_ARG);
    free(d);
}

/* Loads text as an engine file; returns the formatted error. */
static void expect_bad(const char *name, const char *text, const char *want)
{
    char path[512], buf[1600];
    hev_test_write(name, text, path, sizeof path);
    hev_engine_def *d = new_def();
    hev_error err;
    assert_int_not_equal(hev_engine_def_load(path, d, &err), HEV_OK);
    hev_error_format(&err, buf, sizeof buf);
    char full[700];
    snprintf(full, sizeof full, "%s:%s", path, want);
    if (!strstr(buf, full))
        fail_msg("error '%s' does not contain '%s'", buf, full);
    free(d);
}

/* Like expect_bad, for a message at line `line` of the file holding `what`
** (the key and the complaint). */
static void expect_bad_at(const char *name, const char *text, int line, const char *what)
{
    char path[512], buf[1600], at[600];
    hev_test_write(name, text, path, sizeof path);
    hev_engine_def *d = new_def();
    hev_error err;
    assert_int_not_equal(hev_engine_def_load(path, d, &err), HEV_OK);
    hev_error_format(&err, buf, sizeof buf);
    snprintf(at, sizeof at, "%s:%d:", path, line);
    if (!strstr(buf, at) || !strstr(buf, what))
        fail_msg("error '%s' does not hold '%s' and '%s'", buf, at, what);
    free(d);
}

#define GOOD_HEAD                                                                  \
    "kind: engine\n"                                                               \
    "fuel: diesel\n"                                                               \
    "displacement_l: 1.8\n"                                                        \
    "inertia_kg_m2: 0.2\n"
#define GOOD_TAIL                                                                  \
    "max_speed_rpm: 4500\n"                                                        \
    "closed_throttle: {temp_c: [20], static_nm: [30], coulomb_nm: [17.27], "       \
    "viscous_nm: [28.99], compression_nm: [98.63]}\n"                              \
    "max_torque: {speed_rpm: [600, 4500], torque_nm: [100, 150]}\n"                \
    "fuel_map:\n"                                                                  \
    "  power_kw: [0, 5]\n"                                                         \
    "  speed_rpm: [1600, 1800]\n"                                                  \
    "  fuel_ml_s: [[0.1, 0.2], [0.3, 0.4]]\n"

static void bad_files_rejected_with_location(void **state)
{
    (void)state;
    /* a minimal good file first, so the failures below are the edits */
    char path[512];
    hev_test_write("eng_ok.yaml",
                   GOOD_HEAD "idle_speed_rpm: 770\nfiring_speed_rpm: 350\n" GOOD_TAIL, path,
                   sizeof path);
    hev_engine_def *d = new_def();
    hev_error err;
    assert_int_equal(hev_engine_def_load(path, d, &err), HEV_OK);
    free(d);
    /* idle below firing speed: cross-field check located at the key */
    expect_bad("eng_b1.yaml", GOOD_HEAD "idle_speed_rpm: 300\nfiring_speed_rpm: 350\n" GOOD_TAIL,
               "6:19: firing_speed_rpm: ");
    /* a typo in a key */
    expect_bad("eng_b2.yaml",
               GOOD_HEAD "idle_speed_rpm: 770\nfiring_speed_rpm: 350\nstal_speed_rpm: 200\n" GOOD_TAIL,
               "7:17: stal_speed_rpm: unknown key");
    /* a negative (seed-signed) friction coefficient */
    expect_bad("eng_b3.yaml",
               GOOD_HEAD "idle_speed_rpm: 770\nfiring_speed_rpm: 350\nmax_speed_rpm: 4500\n"
                         "closed_throttle: {temp_c: [20], static_nm: [30], coulomb_nm: [-17.27], "
                         "viscous_nm: [28.99], compression_nm: [98.63]}\n"
                         "max_torque: {speed_rpm: [600, 4500], torque_nm: [100, 150]}\n",
               "8:63: closed_throttle.coulomb_nm[0]: -17.27: give the retarding magnitude");
    /* a fuel map row with a missing value */
    expect_bad("eng_b4.yaml",
               GOOD_HEAD "idle_speed_rpm: 770\nfiring_speed_rpm: 350\n"
                         "max_speed_rpm: 4500\n"
                         "closed_throttle: {temp_c: [20], static_nm: [30], coulomb_nm: [17.27], "
                         "viscous_nm: [28.99], compression_nm: [98.63]}\n"
                         "max_torque: {speed_rpm: [600, 4500], torque_nm: [100, 150]}\n"
                         "fuel_map:\n  power_kw: [0, 5]\n  speed_rpm: [1600, 1800]\n"
                         "  fuel_ml_s: [[0.1, 0.2], [0.3]]\n",
               "13:28: fuel_map.fuel_ml_s[1]: row has 1 values");
    /* unknown fuel preset */
    expect_bad("eng_b5.yaml", "kind: engine\nfuel: kerosene\n", "2:7: fuel: unknown fuel");
}


/* ---- emission maps (Eqs. 3.16-3.19 with g_x_hot(tau, w) maps) ------------- */

/* A small table engine: fuel map 0/5 kW x 1600/1800 rpm, CO/HC/PM by index,
** NOx by a 2 x 2 torque map; NOx twice as high at 20 degC as when hot. */
#define MAP_ENGINE                                                                 \
    GOOD_HEAD "idle_speed_rpm: 770\nfiring_speed_rpm: 350\n" GOOD_TAIL              \
    "emissions:\n"                                                                 \
    "  index_g_per_kg: {co: 10, hc: 1, pm: 0.5}\n"                                 \
    "  map:\n"                                                                     \
    "    nox:\n"                                                                   \
    "      torque_nm: [0, 20]\n"                                                   \
    "      speed_rpm: [1600, 1800]\n"                                              \
    "      g_s: [[0.001, 0.002], [0.003, 0.005]]\n"                                \
    "  temp_factor: {temp_c: [20, 90], nox: [2.0, 1.0]}\n"

static hev_engine_def *load_text(const char *name, const char *text)
{
    char path[512], buf[1600];
    hev_test_write(name, text, path, sizeof path);
    hev_engine_def *d = new_def();
    hev_error err;
    if (hev_engine_def_load(path, d, &err) != HEV_OK) {
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s", buf);
    }
    return d;
}

/* The map's value at its nodes, bilinear between them (the fuel map's
** convention), times lambda_x(T); the species without a map keep EI * fuel. */
static void emission_map_values(void **state)
{
    (void)state;
    hev_engine_def *d = load_text("eng_map.yaml", MAP_ENGINE);
    assert_true(d->has_emission_map[HEV_SPECIES_NOX]);
    assert_false(d->has_emission_map[HEV_SPECIES_CO]);
    const double hot = d->t_thermostat;
    double g[HEV_SPECIES_COUNT], kg;
    /* a node: (20 N*m, 1800 rpm) -> 0.005 g/s; CO = 10 g/kg * fuel */
    assert_int_equal(hev_engine_emission_rates(d, 20.0, 1800 * RPM, hot, g), HEV_LOOKUP_OK);
    hev_engine_fuel_rate(d, 20.0, 1800 * RPM, &kg);
    assert_close(g[HEV_SPECIES_NOX], 0.005, 1e-15);
    assert_close(g[HEV_SPECIES_CO], 10.0 * kg, 1e-15);
    assert_close(g[HEV_SPECIES_PM], 0.5 * kg, 1e-15);
    assert_close(g[HEV_SPECIES_FUEL], 1e3 * kg, 1e-15);
    /* another node and the cell centre: the mean of the four nodes */
    hev_engine_emission_rates(d, 0.0, 1800 * RPM, hot, g);
    assert_close(g[HEV_SPECIES_NOX], 0.002, 1e-15);
    hev_engine_emission_rates(d, 10.0, 1700 * RPM, hot, g);
    assert_close(g[HEV_SPECIES_NOX], (0.001 + 0.002 + 0.003 + 0.005) / 4, 1e-15);
    /* cold: lambda_NOx(20 degC) = 2 multiplies the map */
    hev_engine_emission_rates(d, 10.0, 1700 * RPM, T_ROOM, g);
    assert_close(g[HEV_SPECIES_NOX], 2.0 * (0.001 + 0.002 + 0.003 + 0.005) / 4, 1e-15);
    /* the _lam form is the same numbers */
    double lam[HEV_SPECIES_COUNT], g2[HEV_SPECIES_COUNT];
    for (int k = 0; k < HEV_SPECIES_COUNT; ++k)
        lam[k] = hev_engine_temp_factor(d, (hev_species)k, T_ROOM);
    hev_engine_emission_rates_lam(d, 10.0, 1700 * RPM, lam, g2);
    for (int k = 0; k < HEV_SPECIES_COUNT; ++k)
        assert_true(g2[k] == g[k]);
    /* partly fuelled (tau_b = -tau_cct/2): the zero-torque value scaled as the
    ** fuel is, by (tau_b + tau_cct)/tau_cct = 1/2; fuel cut (tau_b = -tau_cct): 0 */
    const double w = 1700 * RPM, cct = hev_engine_cct(d, w, hot);
    hev_engine_emission_rates(d, -0.5 * cct, w, hot, g);
    assert_close(g[HEV_SPECIES_NOX], 0.5 * (0.001 + 0.002) / 2, 1e-15);
    hev_engine_emission_rates(d, -cct, w, hot, g);
    assert_close(g[HEV_SPECIES_NOX], 0.0, 0.0);
    /* no fuel, no emissions: at rest and above the max-torque curve */
    hev_engine_emission_rates(d, 10.0, 0.0, hot, g);
    assert_close(g[HEV_SPECIES_NOX], 0.0, 0.0);
    assert_true(hev_engine_emission_rates(d, 500.0, w, hot, g) & HEV_LOOKUP_INFEASIBLE);
    assert_close(g[HEV_SPECIES_NOX], 0.0, 0.0);
    /* the step reads the same map: clutched at a steady speed, ON */
    hev_engine_state st;
    hev_engine_state_init(d, &st, hot);
    st.mode = HEV_ENGINE_ON;
    st.speed = w;
    hev_engine_inputs in = crank_inputs(0.0);
    in.clutched = true;
    in.shaft_speed = w;
    in.torque_demand = 5.0;
    in.ambient_temp = hot;
    hev_engine_outputs out;
    assert_int_equal(hev_engine_step(d, &st, &in, 1e-3, &out), HEV_OK);
    const double tb = out.torque_gen - out.torque_cct;
    hev_engine_emission_rates(d, tb, w, hot, g);
    assert_rel(out.emissions_g_s[HEV_SPECIES_NOX], g[HEV_SPECIES_NOX], 1e-12);
    assert_true(g[HEV_SPECIES_NOX] > 0.001);
    free(d);
}

/* '~' in an emission map only where the fuel map has it, on its axes. */
static void emission_map_infeasible_cells(void **state)
{
    (void)state;
    static const char *head = GOOD_HEAD "idle_speed_rpm: 770\nfiring_speed_rpm: 350\n"
                              "max_speed_rpm: 4500\n"
                              "closed_throttle: {temp_c: [20], static_nm: [30], coulomb_nm: "
                              "[17.27], viscous_nm: [28.99], compression_nm: [98.63]}\n"
                              "max_torque: {speed_rpm: [600, 4500], torque_nm: [100, 150]}\n"
                              "fuel_map:\n  power_kw: [0, 5]\n  speed_rpm: [1600, 1800]\n"
                              "  fuel_ml_s: [[0.1, 0.2], [~, 0.4]]\n"
                              "emissions:\n  index_g_per_kg: {co: 10, hc: 1, pm: 0.5}\n  map:\n"
                              "    nox:\n";
    char text[2000];
    snprintf(text, sizeof text, "%s%s", head,
             "      power_kw: [0, 5]\n      speed_rpm: [1600, 1800]\n"
             "      g_s: [[0.001, 0.002], [~, 0.005]]\n");
    hev_engine_def *d = load_text("eng_map_inf.yaml", text);
    double g[HEV_SPECIES_COUNT];
    /* the fuel look-up is infeasible first: every rate 0 */
    assert_true(hev_engine_emission_rates(d, 4e3 / (1650 * RPM), 1650 * RPM, d->t_thermostat, g) &
                HEV_LOOKUP_INFEASIBLE);
    assert_close(g[HEV_SPECIES_NOX], 0.0, 0.0);
    /* on the feasible column: the node value */
    hev_engine_emission_rates(d, 5e3 / (1800 * RPM), 1800 * RPM, d->t_thermostat, g);
    assert_close(g[HEV_SPECIES_NOX], 0.005, 1e-15);
    free(d);
    /* '~' where the fuel map is feasible */
    snprintf(text, sizeof text, "%s%s", head,
             "      power_kw: [0, 5]\n      speed_rpm: [1600, 1800]\n"
             "      g_s: [[~, 0.002], [~, 0.005]]\n");
    expect_bad_at("eng_map_b1.yaml", text, 20, "emissions.map.nox.g_s[0][0]: infeasible cell");
    /* '~' on other axes than the fuel map's */
    snprintf(text, sizeof text, "%s%s", head,
             "      power_kw: [0, 6]\n      speed_rpm: [1600, 1800]\n"
             "      g_s: [[0.001, 0.002], [~, 0.005]]\n");
    expect_bad_at("eng_map_b2.yaml", text, 20, "emissions.map.nox.g_s[1][0]: infeasible cell");
}

/* Located errors: wrong shape, negative rate, axes not increasing, a
** species given both ways, maps for some species and no index for the rest. */
static void emission_map_bad_files(void **state)
{
    (void)state;
    static const char *head =
        GOOD_HEAD "idle_speed_rpm: 770\nfiring_speed_rpm: 350\n" GOOD_TAIL "emissions:\n";
    /* the head is 14 lines; the body starts at line 15 */
    static const struct {
        const char *body;
        int line;
        const char *want;
    } cases[] = {
        {"  index_g_per_kg: {co: 10, hc: 1, pm: 0.5}\n  map:\n    nox:\n"
         "      torque_nm: [0, 20]\n      speed_rpm: [1600, 1800]\n"
         "      g_s: [[0.001, 0.002]]\n",
         20, "emissions.map.nox.g_s: expected 2 rows"},
        {"  index_g_per_kg: {co: 10, hc: 1, pm: 0.5}\n  map:\n    nox:\n"
         "      torque_nm: [0, 20]\n      speed_rpm: [1600, 1800]\n"
         "      g_s: [[0.001, 0.002], [0.003]]\n",
         20, "emissions.map.nox.g_s[1]: row has 1 values"},
        {"  index_g_per_kg: {co: 10, hc: 1, pm: 0.5}\n  map:\n    nox:\n"
         "      torque_nm: [0, 20]\n      speed_rpm: [1600, 1800]\n"
         "      g_s: [[0.001, -0.002], [0.003, 0.005]]\n",
         20, "emissions.map.nox.g_s[0][1]: emission rate -0.002 g/s must be >= 0"},
        {"  index_g_per_kg: {co: 10, hc: 1, pm: 0.5}\n  map:\n    nox:\n"
         "      torque_nm: [0, 20]\n      speed_rpm: [1800, 1600]\n"
         "      g_s: [[0.001, 0.002], [0.003, 0.005]]\n",
         19, "emissions.map.nox.speed_rpm[1]: "},
        {"  index_g_per_kg: {co: 10, hc: 1, nox: 2, pm: 0.5}\n  map:\n    nox:\n"
         "      torque_nm: [0, 20]\n      speed_rpm: [1600, 1800]\n"
         "      g_s: [[0.001, 0.002], [0.003, 0.005]]\n",
         15, "emissions.index_g_per_kg.nox: nox has a map"},
        {"  map:\n    nox:\n"
         "      torque_nm: [0, 20]\n      speed_rpm: [1600, 1800]\n"
         "      g_s: [[0.001, 0.002], [0.003, 0.005]]\n",
         15, "emissions.map: 3 species have no map"},
        {"  map:\n    nox:\n"
         "      speed_rpm: [1600, 1800]\n"
         "      g_s: [[0.001, 0.002], [0.003, 0.005]]\n",
         16, "emissions.map.nox: the map needs a first axis"},
        {"  map:\n    co2: {}\n", 16, "emissions.map.co2: unknown key"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        char name[64], text[2000];
        snprintf(name, sizeof name, "eng_map_bad%zu.yaml", i);
        snprintf(text, sizeof text, "%s%s", head, cases[i].body);
        expect_bad_at(name, text, cases[i].line, cases[i].want);
    }
}

/* The shipped mapped engine: the map's values at two nodes (the file's
** numbers), the documented rule's trends, and the same engine otherwise as
** si_2p0_conventional (the same fuel). */
static void shipped_mapped_engine(void **state)
{
    (void)state;
    hev_engine_def *d = new_def(), *ref = new_def();
    hev_error err;
    assert_int_equal(hev_engine_def_load("engines/si_2p0_mapped.yaml", d, &err), HEV_OK);
    assert_int_equal(hev_engine_def_load("engines/si_2p0_conventional.yaml", ref, &err), HEV_OK);
    const double hot = d->t_thermostat;
    double g[HEV_SPECIES_COUNT];
    /* NOx row 80 N*m, column 2500 rpm; row 40 N*m, column 1500 rpm of the file */
    hev_engine_emission_rates(d, 80.0, 2500 * RPM, hot, g);
    assert_close(g[HEV_SPECIES_NOX], 0.003469, 1e-15);
    hev_engine_emission_rates(d, 40.0, 1500 * RPM, hot, g);
    assert_close(g[HEV_SPECIES_NOX], 0.0006922, 1e-15);
    /* between nodes: the mean of rows 80/100 N*m x columns 2500/3000 rpm */
    hev_engine_emission_rates(d, 90.0, 2750 * RPM, hot, g);
    assert_close(g[HEV_SPECIES_NOX], (0.003469 + 0.004419 + 0.004935 + 0.00625) / 4, 1e-15);
    /* per kg fuel at 2500 rpm (tau_max 170 N*m): NOx rises with load up to
    ** the enrichment zone (L > 0.85); HC falls with load; CO and PM rise in it */
    double ei[3][HEV_SPECIES_COUNT];
    const double tq[3] = {20.0, 120.0, 165.0}, w = 2500 * RPM;
    for (int i = 0; i < 3; ++i) {
        double kg;
        hev_engine_emission_rates(d, tq[i], w, hot, g);
        hev_engine_fuel_rate(d, tq[i], w, &kg);
        for (int k = 1; k < HEV_SPECIES_COUNT; ++k)
            ei[i][k] = g[k] / kg;
        /* the same fuel as si_2p0_conventional */
        double kg_ref;
        hev_engine_fuel_rate(ref, tq[i], w, &kg_ref);
        assert_true(kg == kg_ref);
    }
    assert_true(ei[1][HEV_SPECIES_NOX] > 2.0 * ei[0][HEV_SPECIES_NOX]);
    assert_true(ei[0][HEV_SPECIES_HC] > 2.0 * ei[1][HEV_SPECIES_HC]);
    assert_true(ei[2][HEV_SPECIES_CO] > 3.0 * ei[1][HEV_SPECIES_CO]);
    assert_true(ei[2][HEV_SPECIES_PM] > 2.0 * ei[1][HEV_SPECIES_PM]);
    free(d);
    free(ref);
}

/*
** The mapped engine in a vehicle (the conventional car with its engine file
** replaced, as a vehicle file pointing at it would): the run's emissions
** are the sum over the steps of the map rates at the recorded operating
** points and they vary with the operating point.
** Without maps the same car's emissions are exactly EI * fuel.
*/
static void mapped_engine_in_a_vehicle(void **state)
{
    (void)state;
    const hev_override ov = {"engine", "../engines/si_2p0_mapped.yaml"};
    hev_vehicle *v = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_with("conventional", &ov, 1, &v, &err), HEV_OK);
    hev_vehicle *vi = hev_test_vehicle("conventional");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_sim_options o = hev_sim_options_default();
    hev_sim *sim = NULL;
    hev_results r, ri;
    assert_int_equal(hev_sim_create(v, &c, &o, &sim, &err), HEV_OK);
    assert_int_equal(hev_sim_run(sim, &r, &err), HEV_OK);
    assert_int_equal(hev_simulate(vi, &c, &o, &ri, &err), HEV_OK);
    const hev_sim_series s = hev_sim_get_series(sim);
    double sum[HEV_SPECIES_COUNT] = {0}, lo = 1e9, hi = 0.0;
    for (int k = 1; k < s.n; ++k) {
        const double w = s.eng_speed[k], dt = s.t[k] - s.t[k - 1];
        if (!(w > 0.0))
            continue;
        double g[HEV_SPECIES_COUNT];
        const double tb = s.eng_torque[k] + hev_engine_access_torque(&v->engine, w);
        hev_engine_emission_rates_lam(&v->engine, tb, w, v->lambda_hot, g);
        for (int i = 0; i < HEV_SPECIES_COUNT; ++i)
            sum[i] += g[i] * dt;
        if (g[HEV_SPECIES_FUEL] > 0.0) {
            lo = fmin(lo, g[HEV_SPECIES_NOX] / g[HEV_SPECIES_FUEL]);
            hi = fmax(hi, g[HEV_SPECIES_NOX] / g[HEV_SPECIES_FUEL]);
        }
    }
    assert_rel(sum[HEV_SPECIES_FUEL], r.fuel_kg * 1e3, 1e-9);
    for (int i = 1; i < HEV_SPECIES_COUNT; ++i) {
        assert_rel(sum[i], r.emis_g[i], 1e-9);
        /* (the maps' scaling to the indices is a calibration: not asserted) */
        /* the index car: g = EI * fuel, exactly the index path */
        assert_rel(ri.emis_g[i], vi->engine.emission_index[i] * ri.fuel_kg, 1e-12);
    }
    assert_true(r.fuel_kg == ri.fuel_kg); /* same fuel model, same operating points */
    assert_true(hi > 3.0 * lo);           /* NOx per kg fuel follows the operating point */
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
    hev_vehicle_free(vi);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cranking_constant_net_torque),
        cmocka_unit_test(breakaway_threshold),
        cmocka_unit_test(fire_time_matches_closed_form),
        cmocka_unit_test(cranking_converges_first_order),
        cmocka_unit_test(governor_p_only_steady_error),
        cmocka_unit_test(governor_feedforward_steady_error),
        cmocka_unit_test(seed_examples_and_governor_limits),
        cmocka_unit_test(long_steps_are_substepped),
        cmocka_unit_test(table31_exact_and_infeasible),
        cmocka_unit_test(extrapolation_above_25kw),
        cmocka_unit_test(operating_line_feasible_monotone),
        cmocka_unit_test(willans_engine),
        cmocka_unit_test(fuel_co2_emissions),
        cmocka_unit_test(warmup_closed_form),
        cmocka_unit_test(state_transitions),
        cmocka_unit_test(bad_files_rejected_with_location),
        cmocka_unit_test(emission_map_values),
        cmocka_unit_test(emission_map_infeasible_cells),
        cmocka_unit_test(emission_map_bad_files),
        cmocka_unit_test(shipped_mapped_engine),
        cmocka_unit_test(mapped_engine_in_a_vehicle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
