/* test_sim_thermal.c - temperatures in the drive-cycle simulation: the store's
** lumped thermal energy balance from the recorded series (Eqs. 3.44-3.49), and
** the engine cold start (warm-up model, lambda_x(T) of Eqs. 3.15-3.19): hot
** default unchanged, cold FTP-75 penalties in bag 1, coolant bounds and
** balance, audits of cold runs on every shipped vehicle, backward and forward. */
#include "hev_sim_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/io.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

/* Creates and runs a sim (caller frees); engine_start_temp as given. */
static hev_sim *run_sim(const hev_vehicle *v, const hev_cycle *c, hev_sim_mode mode, double dt,
                        double t_start, hev_results *r)
{
    hev_sim_options o = hev_sim_options_default();
    o.mode = mode;
    o.dt = dt;
    o.engine_start_temp = t_start;
    return hev_test_sim_with(v, c, &o, r);
}

/* ---- store temperature -------------------------------------------------------- */

/*
** Lumped model (Eqs. 3.44-3.49): M*c*dT/dt = Q_gen - h*(T - T_coolant). Over the
** run, from the recorded series:
**   M*c*(T_n - T_0) = sum Q_gen[j]*dt - sum h*(T_mean[j] - T_coolant)*dt.
** The series gives T only at step ends, so T_mean is the trapezoid
** (T[j-1] + T[j])/2. Within a step the model is a linear ODE with constant
** coefficients, so T is monotone (exponential) inside it and the exact mean
** lies between T[j-1] and T[j]: |exact - trapezoid| <= |T[j] - T[j-1]|/2. The
** tolerance is therefore h*dt*sum|dT|/2 (+ 1e-9 relative round-off), a
** rigorous bound; it is checked to be small against the heat itself, so a
** wrong heat term cannot hide in it.
*/
static void store_balance(const char *vname, const char *cname, hev_sim_mode mode, double dt)
{
    hev_vehicle *v = hev_test_vehicle(vname);
    hev_cycle c;
    hev_test_cycle(cname, &c);
    assert_true(v->has_store);
    hev_results r;
    hev_sim *sim = run_sim(v, &c, mode, dt, HEV_SIM_ENGINE_HOT, &r);
    hev_sim_series s = hev_sim_get_series(sim);
    double h, tc, mc = hev_store_mass(&v->store);
    if (v->store.kind == HEV_STORE_BATTERY) {
        h = v->store.def.battery.h_bat;
        tc = v->store.def.battery.t_coolant;
        mc *= v->store.def.battery.specific_heat;
    } else {
        h = v->store.def.ultracap.h_cool;
        tc = v->store.def.ultracap.t_coolant;
        mc *= v->store.def.ultracap.specific_heat;
    }
    double q = 0.0, diss = 0.0, tv = 0.0, qabs = 0.0, tmax = s.store_temp[0];
    for (int j = 1; j < s.n; ++j) {
        assert_finite(s.store_temp[j]);
        assert_finite(s.store_heat[j]);
        q += s.store_heat[j] * dt;
        qabs += fabs(s.store_heat[j]) * dt;
        diss += h * (0.5 * (s.store_temp[j - 1] + s.store_temp[j]) - tc) * dt;
        tv += fabs(s.store_temp[j] - s.store_temp[j - 1]);
        tmax = fmax(tmax, s.store_temp[j]);
        /* stays physical: within 40 K of the start over a drive cycle */
        assert_true(fabs(s.store_temp[j] - s.store_temp[0]) < 40.0);
    }
    const double lhs = mc * (s.store_temp[s.n - 1] - s.store_temp[0]);
    const double bound = h * dt * tv / 2.0 + 1e-9 * (fabs(lhs) + qabs + fabs(diss));
    assert_true(q > 0.0);          /* ohmic heat dominates over a cycle */
    assert_true(bound < 1e-3 * q); /* the tolerance has teeth */
    assert_close(lhs, q - diss, bound);
    /* the results report the same temperatures (K inside) */
    assert_true(s.store_temp[0] == v->temperature);
    assert_true(r.store_temp_initial == s.store_temp[0]);
    assert_true(r.store_temp_final == s.store_temp[s.n - 1]);
    assert_true(r.store_temp_max == tmax);
    /* current and voltage ranges cover every step's value */
    for (int j = 1; j < s.n; ++j) {
        assert_true(s.i_batt[j] >= r.store_current_min_a && s.i_batt[j] <= r.store_current_max_a);
        assert_true(s.v_batt[j] >= r.store_voltage_min_v && s.v_batt[j] <= r.store_voltage_max_v);
    }
    assert_true(r.store_current_min_a < 0.0 && r.store_current_max_a > 0.0); /* both ways */
    assert_true(r.store_voltage_min_v > 0.0 && r.store_voltage_min_v < r.store_voltage_max_v);
    hev_sim_free(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

static void store_thermal_balance(void **state)
{
    (void)state;
    const char *vs[] = {"seed-series", "seed-parallel", "power-split", "bev"};
    for (int i = 0; i < 4; ++i) {
        store_balance(vs[i], "ftp75", HEV_SIM_BACKWARD, 1.0);
        store_balance(vs[i], "us06", HEV_SIM_FORWARD, 0.1);
    }
}

/* ---- cold start --------------------------------------------------------------- */

static void assert_results_identical(const hev_results *a, const hev_results *b)
{
    assert_true(a->fuel_kg == b->fuel_kg);
    assert_true(a->co2_g == b->co2_g);
    for (int i = 0; i < HEV_SPECIES_COUNT; ++i)
        assert_true(a->emis_g[i] == b->emis_g[i]);
    assert_true(a->soc_final == b->soc_final);
    assert_true(a->distance_m == b->distance_m);
    assert_true(a->audit.fuel_j == b->audit.fuel_j);
    assert_true(a->audit.loss_engine_j == b->audit.loss_engine_j);
    assert_true(a->audit.residual_j == b->audit.residual_j);
    assert_true(a->fuel_l_per_100km_soc_corrected == b->fuel_l_per_100km_soc_corrected);
    assert_true(a->engine_starts == b->engine_starts);
}

/* Default options = explicit hot start (t_thermostat), bit for bit, series
** included; a hot run has no cold penalty and keeps the coolant hot. */
static void hot_default_unchanged(void **state)
{
    (void)state;
    const char *vs[] = {"seed-series", "power-split", "conventional"};
    hev_cycle c;
    hev_test_cycle("ftp75", &c);
    for (int i = 0; i < 3; ++i) {
        hev_vehicle *v = hev_test_vehicle(vs[i]);
        for (int m = 0; m < 2; ++m) {
            hev_sim_mode mode = m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
            double dt = m ? 0.1 : 1.0;
            hev_results a, b;
            hev_sim *sa = run_sim(v, &c, mode, dt, HEV_SIM_ENGINE_HOT, &a);
            hev_sim *sb = run_sim(v, &c, mode, dt, v->engine.t_thermostat, &b);
            assert_results_identical(&a, &b);
            hev_sim_series x = hev_sim_get_series(sa), y = hev_sim_get_series(sb);
            assert_int_equal(x.n, y.n);
            assert_memory_equal(x.fuel_g_s, y.fuel_g_s, (size_t)x.n * sizeof(double));
            assert_memory_equal(x.soc, y.soc, (size_t)x.n * sizeof(double));
            assert_false(a.cold_start);
            assert_true(a.cold_fuel_extra_kg == 0.0);
            for (int j = 0; j < x.n; ++j)
                assert_true(x.eng_temp[j] == v->engine.t_thermostat);
            hev_sim_free(sa);
            hev_sim_free(sb);
        }
        hev_vehicle_free(v);
    }
    hev_cycle_free(&c);
}

/*
** Cold FTP-75 (coolant at the vehicle's ambient, 25 degC) against hot:
**  - the EMS decides on hot maps, so the electrical path (SOC series) is
**    identical and each step's cold fuel rate is the hot one times
**    lambda_fuel(T at the step's start) (Eq. 3.15; the shipped engines'
**    lambda is 1 at the thermostat); checked against the hand interpolation
**    of the files' table (20/50/90 degC: 1.20/1.08/1.00) at 25 degC;
**  - more fuel, CO and HC; the extra fuel is at most (lambda_fuel(T_amb) - 1)
**    x hot fuel (the coolant never falls below ambient);
**  - most of the difference (>= 80 %) is in bag 1 (0-505 s): the factors fall
**    to 1 as the coolant warms (warm by ~455-1400 s on the shipped cars);
**  - coolant: never above the thermostat (margin 1e-9 K: the warm-up model
**    caps the rise exactly), non-decreasing in every fuelled step (fuel power
**    x f_cool exceeds UA (T - T_amb) <= 650 W for these engines), and its
**    energy balance C dT = f_cool P_fuel dt - UA (T_mean - T_amb) dt holds
**    until it reaches the thermostat (trapezoid bound as for the store).
*/
static void cold_ftp75_vehicle(const char *vname)
{
    hev_vehicle *v = hev_test_vehicle(vname);
    hev_cycle c;
    hev_test_cycle("ftp75", &c);
    const hev_engine_def *e = &v->engine;
    const double t_amb = v->temperature, t_hot = e->t_thermostat;
    hev_results rh, rc;
    hev_sim *sh = run_sim(v, &c, HEV_SIM_BACKWARD, 1.0, HEV_SIM_ENGINE_HOT, &rh);
    hev_sim *sc = run_sim(v, &c, HEV_SIM_BACKWARD, 1.0, t_amb, &rc);
    hev_sim_series h = hev_sim_get_series(sh), s = hev_sim_get_series(sc);
    assert_true(rc.cold_start);
    assert_true(rc.engine_temp_initial == t_amb);
    assert_close(e->temp_factor[HEV_SPECIES_FUEL].y[0], 1.20, 1e-12); /* the files' table */
    assert_close(hev_engine_temp_factor(e, HEV_SPECIES_FUEL, HEV_CELSIUS_K + 25.0),
                 1.20 - 0.12 * 5.0 / 30.0, 1e-12);
    assert_true(v->lambda_hot[HEV_SPECIES_FUEL] == 1.0);

    assert_memory_equal(h.soc, s.soc, (size_t)s.n * sizeof(double)); /* hot-map decisions */
    for (int j = 1; j < s.n; ++j) {
        double lam = hev_engine_temp_factor(e, HEV_SPECIES_FUEL, s.eng_temp[j - 1]);
        assert_close(s.fuel_g_s[j], h.fuel_g_s[j] * lam, 1e-12 * (1.0 + h.fuel_g_s[j]));
    }
    assert_true(rc.fuel_kg > rh.fuel_kg);
    assert_true(rc.emis_g[HEV_SPECIES_CO] > rh.emis_g[HEV_SPECIES_CO]);
    assert_true(rc.emis_g[HEV_SPECIES_HC] > rh.emis_g[HEV_SPECIES_HC]);
    const double lam_amb = hev_engine_temp_factor(e, HEV_SPECIES_FUEL, t_amb);
    assert_true(rc.fuel_kg - rh.fuel_kg <= (lam_amb - 1.0) * rh.fuel_kg);
    assert_close(rc.cold_fuel_extra_kg, rc.fuel_kg - rh.fuel_kg, 1e-9 * rh.fuel_kg);
    /* bag 1 */
    int j505 = 505; /* dt = 1 s from t = 0 */
    assert_close(s.t[j505], 505.0, 1e-9);
    double d_tot = s.fuel_cum_l[s.n - 1] - h.fuel_cum_l[h.n - 1];
    double d_505 = s.fuel_cum_l[j505] - h.fuel_cum_l[j505];
    assert_true(d_tot > 0.0);
    assert_true(d_505 >= 0.8 * d_tot);
    /* coolant */
    const double lhv = e->fuel.lhv;
    double lhs = 0.0, rhs = 0.0, tv = 0.0, sum = 0.0;
    bool warm = false;
    for (int j = 1; j < s.n; ++j) {
        assert_true(s.eng_temp[j] <= t_hot + 1e-9);
        assert_true(s.eng_temp[j] >= t_amb - 1e-9);
        if (s.fuel_g_s[j] > 0.0)
            assert_true(s.eng_temp[j] >= s.eng_temp[j - 1]);
        if (!warm && s.eng_temp[j] < t_hot) {
            double pf = s.fuel_g_s[j] * 1e-3 * lhv;
            double loss = e->ua_ambient * (0.5 * (s.eng_temp[j - 1] + s.eng_temp[j]) - t_amb);
            lhs += e->thermal_capacity * (s.eng_temp[j] - s.eng_temp[j - 1]);
            rhs += (e->coolant_fraction * pf - loss) * 1.0;
            sum += e->coolant_fraction * pf;
            tv += fabs(s.eng_temp[j] - s.eng_temp[j - 1]);
        } else {
            warm = true;
        }
    }
    assert_true(warm); /* all shipped engines warm up within FTP-75 */
    assert_true(rc.engine_temp_final == t_hot);
    double bound = e->ua_ambient * tv / 2.0 + 1e-9 * sum;
    assert_true(bound < 1e-3 * sum);
    assert_close(lhs, rhs, bound);
    hev_sim_free(sh);
    hev_sim_free(sc);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

static void cold_ftp75(void **state)
{
    (void)state;
    cold_ftp75_vehicle("seed-series");
    cold_ftp75_vehicle("seed-parallel");
    cold_ftp75_vehicle("power-split");
    cold_ftp75_vehicle("conventional");
}

/* Cold runs of every shipped vehicle on FTP-75, backward (1 s) and forward
** (0.1 s): the audit closes (hev_sim_run would fail otherwise), the cold
** penalty is positive for engines, and the BEV is unaffected. */
static void cold_audit_every_vehicle(void **state)
{
    (void)state;
    const char *vs[] = {"seed-series", "seed-parallel", "power-split", "conventional", "bev"};
    hev_cycle c;
    hev_test_cycle("ftp75", &c);
    for (int i = 0; i < 5; ++i) {
        hev_vehicle *v = hev_test_vehicle(vs[i]);
        for (int m = 0; m < 2; ++m) {
            hev_sim_mode mode = m ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
            double dt = m ? 0.1 : 1.0;
            hev_results rh, rc;
            hev_sim_free(run_sim(v, &c, mode, dt, HEV_SIM_ENGINE_HOT, &rh));
            hev_sim_free(run_sim(v, &c, mode, dt, v->temperature, &rc));
            assert_true(rc.audit.residual_rel <= HEV_AUDIT_TOL);
            assert_finite(rc.fuel_kg);
            assert_finite(rc.engine_temp_final);
            if (v->has_engine) {
                assert_true(rc.cold_start);
                assert_true(rc.fuel_kg > rh.fuel_kg);
                assert_true(rc.audit.loss_engine_j > rh.audit.loss_engine_j);
            } else {
                assert_false(rc.cold_start);
                assert_results_identical(&rc, &rh);
            }
        }
        hev_vehicle_free(v);
    }
    hev_cycle_free(&c);
}

static void bad_start_temp(void **state)
{
    (void)state;
    hev_vehicle *v = hev_test_vehicle("conventional");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_sim_options o = hev_sim_options_default();
    o.engine_start_temp = NAN;
    hev_sim *sim = NULL;
    hev_error err;
    assert_int_equal(hev_sim_create(v, &c, &o, &sim, &err), HEV_ERR_ARG);
    assert_string_equal(err.key, "engine_start_temp");
    assert_null(sim);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(store_thermal_balance),
        cmocka_unit_test(hot_default_unchanged),
        cmocka_unit_test(cold_ftp75),
        cmocka_unit_test(cold_audit_every_vehicle),
        cmocka_unit_test(bad_start_temp),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
