/*
** test_property.c - property test over random valid vehicles and random
** cycles (reliability issue: "a property test over random valid vehicles").
**
** Each run: one of the five shipped vehicles with random overrides through
** hev_vehicle_load_with (body mass, Cd, frontal area, Crr, driveline ratio,
** wheel radius, cells in series, initial SOC, accessory power, the energy
** management's thresholds; all within the ranges the files accept), a
** random synthetic cycle (random speed profile with stops, irregular
** sampling, grades up and down within the angles the cycles accept,
** (-pi/2, pi/2): mostly within +-50 %, some steeper), one strategy the
** architecture supports, backward or forward, a random step. Asserted:
**   - the random vehicle loads (the generator keeps to the files' rules);
**   - the run succeeds (the dp strategy may report an infeasible plan,
**     HEV_ERR_INFEASIBLE, on a cycle no SOC trajectory can follow: counted);
**   - every result field and every series sample is finite; speeds >= 0,
**     SOC in [0, 1], the mode times add up to the duration;
**   - the energy audit closes to 1e-9 relative;
**   - the kinetic term is the state's: 1/2 m_eff (v_end^2 - v_0^2);
**   - the run repeated on the same sim, and on a fresh sim, is bit-identical
**     (results and series).
** Deterministic: a fixed seed and this file's own PRNG (splitmix64). The
** count is HEV_PROPERTY_RUNS (default 300, ~30 s); HEV_PROPERTY_SEED
** changes the seed; HEV_PROPERTY_ONLY=K repeats case K alone (K = the
** failing "property run" number + 1); HEV_PROPERTY_VERBOSE=1 prints each
** case's overrides and cycle (time, speed, grade angle). The residual distribution is printed at the end
** (docs/reliability.md gives it for 2000 runs).
*/
#include "hev_sim_test.h"

#include <stdint.h>
#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/ems.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

#define AUDIT_REL 1e-9
#define MAXN 4096

/* ---- the PRNG: splitmix64 (public-domain constants), uniform doubles ---- */

typedef struct rng {
    uint64_t s;
} rng;

static uint64_t rng_next(rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* Uniform in [a, b). */
static double uni(rng *r, double a, double b)
{
    return a + (b - a) * ((double)(rng_next(r) >> 11) * 0x1.0p-53);
}

/* Uniform integer in [a, b]. */
static int uni_int(rng *r, int a, int b)
{
    return a + (int)(rng_next(r) % (uint64_t)(b - a + 1));
}

/* ---- a random vehicle ----------------------------------------------------- */

static const char *const base_names[] = {"bev", "conventional", "power-split", "seed-parallel",
                                         "seed-series"};
#define N_BASE 5

typedef struct overrides {
    int n;
    hev_override ov[24];
    char key[24][48];
    char val[24][48];
} overrides;

static void ov_add(overrides *o, const char *key, double v)
{
    snprintf(o->key[o->n], sizeof o->key[0], "%s", key);
    snprintf(o->val[o->n], sizeof o->val[0], "%.6g", v);
    o->ov[o->n].key = o->key[o->n];
    o->ov[o->n].value = o->val[o->n];
    ++o->n;
}

/*
** Random overrides of the base vehicle b (loaded as shipped), within the
** ranges its file accepts and physically plausible for a car; *soc0 is the
** run's initial SOC (a BEV starts near empty one time in five, to drive it
** into its pack's lower limit).
*/
static void random_overrides(rng *r, const hev_vehicle *b, bool dp, overrides *o, double *soc0)
{
    o->n = 0;
    ov_add(o, "body.mass_kg", b->body.mass * uni(r, 0.7, 1.5));
    ov_add(o, "body.cd", uni(r, 0.2, 0.45));
    ov_add(o, "body.frontal_area_m2", uni(r, 1.6, 3.2));
    ov_add(o, "body.crr", uni(r, 0.005, 0.015));
    if (b->arch != HEV_ARCH_POWER_SPLIT) /* there the ECVT file holds the final drive */
        ov_add(o, "driveline.ratio", b->driveline.ratio * uni(r, 0.75, 1.35));
    ov_add(o, "driveline.wheel_radius_m", uni(r, 0.27, 0.36));
    ov_add(o, "accessory_power_w", uni(r, 0.0, 2000.0));
    *soc0 = -1.0;
    if (b->has_store && b->store.kind == HEV_STORE_BATTERY) {
        int ns = b->store.def.battery.n_series;
        ov_add(o, "store_cells.n_series", (double)uni_int(r, (int)(0.75 * ns), (int)(1.3 * ns)));
        ov_add(o, "store_cells.n_parallel", (double)b->store.def.battery.n_parallel);
        *soc0 = uni(r, b->soc_min + 0.02, b->soc_max - 0.02);
        if (!b->has_engine && uni(r, 0.0, 1.0) < 0.2)
            *soc0 = b->soc_min + uni(r, 0.0, 0.02);
    }
    if (b->has_engine && b->has_store) { /* the hybrids' energy management */
        double lo = b->soc_min, hi = b->soc_max;
        double target = uni(r, lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
        ov_add(o, "ems.soc_target", target);
        ov_add(o, "ems.soc_low", uni(r, lo, target));
        ov_add(o, "ems.soc_high", uni(r, target + 1e-3, hi));
        ov_add(o, "ems.soc_ev_min", uni(r, lo, hi));
        ov_add(o, "ems.v_engine_on_kmh", uni(r, 10.0, 90.0));
        double on = uni(r, -5.0, 20.0);
        ov_add(o, "ems.p_on_threshold_kw", on);
        ov_add(o, "ems.p_off_threshold_kw", on - uni(r, 0.0, 8.0));
        ov_add(o, "ems.k_soc_kw", uni(r, 20.0, 500.0));
        ov_add(o, "ems.t_min_on_s", uni(r, 0.0, 15.0));
        if (dp)
            ov_add(o, "ems.dp_soc_points", (double)uni_int(r, 21, 61));
    }
}

/* ---- a random cycle --------------------------------------------------------- */

typedef struct rcycle {
    int n;
    double t[MAXN], v[MAXN], g[MAXN];
} rcycle;

/* A grade angle: level, within +-50 %, or (one in six) steeper up to
** +-1.5 rad (1410 %). */
static double random_grade(rng *r)
{
    double u = uni(r, 0.0, 1.0);
    if (u < 0.25)
        return 0.0;
    if (u < 0.83)
        return atan(uni(r, -0.5, 0.5));
    return uni(r, -1.5, 1.5);
}

/*
** Stops, accelerations to random speeds (up to 35 m/s), cruises and
** decelerations (to a stop two times in five), sampled every 0.5-2 s
** (irregular), 60-400 s long; the grade is piecewise constant over 5-60 s
** segments (it ramps between two samples).
*/
static void random_cycle(rng *r, rcycle *c)
{
    const double T = uni(r, 60.0, 400.0);
    double t = 0.0, v = 0.0, g = random_grade(r), t_grade = uni(r, 5.0, 60.0);
    int n = 0;
    while (n < MAXN - 1 && t < T) {
        int phase = v <= 0.0 ? uni_int(r, 0, 1) : uni_int(r, 1, 3); /* 0 stop 1 acc 2 cruise 3 dec */
        double dur = phase == 0 ? uni(r, 2.0, 20.0) : (phase == 2 ? uni(r, 3.0, 40.0) : 0.0);
        double a = 0.0, target = v;
        if (phase == 1) {
            target = uni(r, v, 35.0);
            a = uni(r, 0.3, 3.5);
            dur = (target - v) / a;
        } else if (phase == 3) {
            target = uni(r, 0.0, 1.0) < 0.4 ? 0.0 : uni(r, 0.0, v);
            a = -uni(r, 0.5, 4.0);
            dur = (target - v) / a;
        }
        const double t_end = t + dur;
        while (n < MAXN - 1 && t < t_end && t < T) {
            c->t[n] = t;
            c->v[n] = v;
            c->g[n] = g;
            ++n;
            double h = uni(r, 0.5, 2.0);
            if (t + h > t_end)
                h = t_end - t + 1e-6;
            t += h;
            v = phase == 1 || phase == 3 ? v + a * h : v;
            if ((phase == 1 && v > target) || (phase == 3 && v < target))
                v = target;
            if (v < 0.0)
                v = 0.0;
            if (t >= t_grade) {
                g = random_grade(r);
                t_grade = t + uni(r, 5.0, 60.0);
            }
        }
    }
    c->t[n] = t;
    c->v[n] = 0.0; /* ends at rest */
    c->g[n] = g;
    c->n = n + 1;
}

/* ---- the checks --------------------------------------------------------------- */

/* Every double of the results, finite. */
static bool results_finite(const hev_results *r, const char **bad)
{
#define F(x)                                                                                  \
    if (!isfinite(r->x)) {                                                                    \
        *bad = #x;                                                                            \
        return false;                                                                         \
    }
    F(dt) F(duration_s) F(distance_m) F(distance_trace_m) F(fuel_kg) F(fuel_l)
    F(fuel_l_per_100km) F(mpg_us) F(co2_g) F(co2_g_per_km) F(store_terminal_out_j)
    F(elec_wh_per_km) F(regen_j) F(soc_initial) F(soc_final) F(soc_min) F(soc_max)
    F(fuel_l_per_100km_soc_corrected) F(soc_correction_eff) F(engine_on_s)
    F(engine_power_min_w) F(engine_power_max_w) F(bus_demand_min_w) F(bus_demand_max_w) F(map_extrapolated_s) F(infeasible_s)
    F(store_depleted_s) F(accessory_unmet_j) F(store_current_min_a) F(store_current_max_a)
    F(store_voltage_min_v) F(store_voltage_max_v) F(store_temp_initial) F(store_temp_max)
    F(store_temp_final) F(engine_temp_initial) F(engine_temp_final) F(cold_fuel_extra_kg)
    F(longest_miss_s) F(max_speed_shortfall_mps) F(distance_error_m) F(distance_error_rel)
    F(audit.fuel_j) F(audit.store_j) F(audit.aero_j) F(audit.rolling_j) F(audit.grade_j)
    F(audit.kinetic_j) F(audit.loss_engine_j) F(audit.loss_generator_j) F(audit.loss_motor_j)
    F(audit.loss_transmission_j) F(audit.loss_converter_j) F(audit.loss_final_drive_j)
    F(audit.loss_brake_j) F(audit.starter_j) F(audit.rotating_j) F(engine_start_fuel_g)
    F(engine_start_energy_j)
    F(audit.loss_store_j) F(audit.accessory_j) F(audit.left_j) F(audit.right_j)
    F(audit.residual_j) F(audit.residual_rel)
    for (int i = 0; i < HEV_SPECIES_COUNT; ++i) {
        F(emis_g[i]) F(emis_g_per_km[i])
    }
    for (int i = 0; i < HEV_MODE_COUNT; ++i) {
        F(time_in_mode_s[i])
    }
#undef F
    return true;
}

/* Every series sample finite; speeds >= 0; SOC within [0, 1]. */
static bool series_ok(const hev_sim_series *s, const char **bad)
{
    const double *cols[] = {s->t, s->v_trace, s->v, s->wheel_force, s->p_engine, s->eng_speed,
                            s->eng_torque, s->mot_speed, s->mot_torque, s->gen_speed,
                            s->gen_torque, s->p_batt, s->i_batt, s->v_batt, s->soc,
                            s->fuel_g_s, s->fuel_cum_l, s->brake_force, s->store_temp,
                            s->store_heat, s->eng_temp};
    for (size_t j = 0; j < sizeof cols / sizeof cols[0]; ++j)
        for (int i = 0; i < s->n; ++i)
            if (!isfinite(cols[j][i])) {
                *bad = "a series sample is not finite";
                return false;
            }
    for (int i = 0; i < s->n; ++i)
        if (s->v[i] < 0.0 || s->soc[i] < 0.0 || s->soc[i] > 1.0) {
            *bad = "speed < 0 or SOC outside [0, 1]";
            return false;
        }
    return true;
}

/* The series of two runs, bit for bit. */
static bool series_same(const hev_sim_series *a, const hev_sim_series *b)
{
    if (a->n != b->n)
        return false;
    const size_t n = (size_t)a->n * sizeof(double);
    const double *ca[] = {a->v, a->wheel_force, a->p_engine, a->p_batt, a->soc, a->fuel_cum_l,
                          a->brake_force, a->store_temp, a->eng_temp};
    const double *cb[] = {b->v, b->wheel_force, b->p_engine, b->p_batt, b->soc, b->fuel_cum_l,
                          b->brake_force, b->store_temp, b->eng_temp};
    for (size_t j = 0; j < sizeof ca / sizeof ca[0]; ++j)
        if (memcmp(ca[j], cb[j], n) != 0)
            return false;
    return memcmp(a->gear, b->gear, (size_t)a->n * sizeof(int)) == 0 &&
           memcmp(a->mode, b->mode, (size_t)a->n * sizeof(int)) == 0;
}

/* ---- the property ------------------------------------------------------------- */

typedef struct tally {
    int runs, dp_infeasible;
    double *residual; /* one per completed run */
    int n_residual;
} tally;

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The strategies veh's architecture supports (hev_ems_at order). */
static int strategies_for(const hev_vehicle *veh, const hev_ems_strategy **out)
{
    int n = 0;
    for (int i = 0; hev_ems_at(i); ++i)
        if (hev_ems_at(i)->archs & (1u << (unsigned)veh->arch))
            out[n++] = hev_ems_at(i);
    return n;
}

/* Fails the test with everything needed to repeat case `k`. */
#define CASE_FAIL(...)                                                                         \
    fail_msg("property run %d (seed %llu, %s, %s, %s, dt %g, %d cycle samples): %s", k,       \
             (unsigned long long)seed, base_names[vi], st->name,                              \
             fwd ? "forward" : "backward", dt, cyc.n, buf_msg(__VA_ARGS__))

static char msg_buf[512];
static const char *buf_msg(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg_buf, sizeof msg_buf, fmt, ap);
    va_end(ap);
    return msg_buf;
}

/* One case k: vehicle, cycle, strategy and mode from the case's own stream. */
static void property_case(int k, uint64_t seed, hev_vehicle *const *base, tally *ty,
                          rcycle *rc)
{
    rng r = {seed ^ (0xD1B54A32D192ED03ULL * ((uint64_t)(unsigned)k + 1u))};
    const int vi = k % N_BASE;
    const hev_ems_strategy *strats[16];
    const int ns = strategies_for(base[vi], strats);
    const hev_ems_strategy *st = strats[(k / N_BASE) % ns];
    const bool fwd = ((k / N_BASE) / ns) % 2 == 1;
    const bool dp = strcmp(st->name, "dp") == 0;
    const double dt = fwd ? (dp ? uni(&r, 0.2, 0.5) : uni(&r, 0.05, 0.3)) : uni(&r, 0.5, 2.0);
    overrides ov;
    double soc0;
    random_overrides(&r, base[vi], dp, &ov, &soc0);
    random_cycle(&r, rc);
    hev_error err;
    hev_cycle cyc = {0};
    if (hev_cycle_from_arrays(rc->n, rc->t, rc->v, rc->g, "random", &cyc, &err) != HEV_OK)
        CASE_FAIL("cycle refused: %s: %s", err.key, err.message);
    if (getenv("HEV_PROPERTY_VERBOSE")) { /* the case, to rebuild it elsewhere */
        printf("case %d: %s %s %s dt %.17g soc0 %.17g\n", k + 1, base_names[vi], st->name,
               fwd ? "forward" : "backward", dt, soc0);
        for (int i = 0; i < ov.n; ++i)
            printf("  --set %s=%s\n", ov.key[i], ov.val[i]);
        for (int i = 0; i < rc->n; ++i)
            printf("  %.17g,%.17g,%.17g\n", rc->t[i], rc->v[i], rc->g[i]);
    }
    hev_vehicle *veh = NULL;
    if (hev_vehicle_load_with(base_names[vi], ov.ov, ov.n, &veh, &err) != HEV_OK) {
        CASE_FAIL("the random vehicle is refused: %s: %s", err.key, err.message);
    }
    hev_sim_options o = hev_sim_options_default();
    o.mode = fwd ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
    o.dt = dt;
    o.ems = st->name;
    o.soc_initial = soc0;
    hev_sim *sim = NULL, *sim2 = NULL;
    hev_results a, b, c;
    hev_status s = hev_sim_create(veh, &cyc, &o, &sim, &err);
    if (s != HEV_OK)
        CASE_FAIL("create: %s: %s", err.key, err.message);
    s = hev_sim_run(sim, &a, &err);
    ++ty->runs;
    if (s == HEV_ERR_INFEASIBLE && dp) {
        ++ty->dp_infeasible;
    } else {
        if (s != HEV_OK)
            CASE_FAIL("run: %s: %s", err.key, err.message);
        const char *bad = NULL;
        if (!results_finite(&a, &bad))
            CASE_FAIL("result %s is not finite", bad);
        if (!(a.audit.residual_rel <= AUDIT_REL))
            CASE_FAIL("audit residual %.3g relative (%.6g J)", a.audit.residual_rel,
                      a.audit.residual_j);
        ty->residual[ty->n_residual++] = a.audit.residual_rel;
        hev_sim_series sa = hev_sim_get_series(sim);
        if (!series_ok(&sa, &bad))
            CASE_FAIL("%s", bad);
        double tm = 0.0;
        for (int i = 0; i < HEV_MODE_COUNT; ++i)
            tm += a.time_in_mode_s[i];
        if (!(fabs(tm - a.duration_s) <= 1e-9 * a.duration_s))
            CASE_FAIL("mode times %.12g s != duration %.12g s", tm, a.duration_s);
        const double v0 = sa.v[0], vn = sa.v[sa.n - 1];
        const double ke = 0.5 * veh->m_eff * (vn * vn - v0 * v0);
        const double scale = fmax(fmax(fabs(a.audit.left_j), fabs(a.audit.right_j)),
                                  fmax(fabs(ke), 1.0));
        if (!(fabs(a.audit.kinetic_j - ke) <= 1e-9 * scale))
            CASE_FAIL("kinetic term %.9g J != the state's %.9g J", a.audit.kinetic_j, ke);
        /* the same run again on this sim, and on a fresh one: bit-identical */
        double *copy = malloc((size_t)sa.n * sizeof *copy);
        assert_non_null(copy);
        memcpy(copy, sa.p_batt, (size_t)sa.n * sizeof *copy);
        if (hev_sim_run(sim, &b, &err) != HEV_OK || memcmp(&a, &b, sizeof a) != 0)
            CASE_FAIL("the repeated run differs");
        if (memcmp(copy, hev_sim_get_series(sim).p_batt, (size_t)sa.n * sizeof *copy) != 0)
            CASE_FAIL("the repeated run's series differs");
        free(copy);
        if (k % 4 == 0) {
            if (hev_sim_create(veh, &cyc, &o, &sim2, &err) != HEV_OK ||
                hev_sim_run(sim2, &c, &err) != HEV_OK || memcmp(&a, &c, sizeof a) != 0)
                CASE_FAIL("a fresh sim's run differs");
            hev_sim_series s1 = hev_sim_get_series(sim), s2 = hev_sim_get_series(sim2);
            if (!series_same(&s1, &s2))
                CASE_FAIL("a fresh sim's series differs");
        }
    }
    hev_sim_free(sim2);
    hev_sim_free(sim);
    hev_vehicle_free(veh);
    hev_cycle_free(&cyc);
}

static int env_int(const char *name, int dflt)
{
    const char *s = getenv(name);
    if (!s || !*s)
        return dflt;
    char *end;
    long v = strtol(s, &end, 10);
    if (*end || v < 1 || v > 10000000)
        fail_msg("%s: '%s' is not a whole number in [1, 10000000]", name, s);
    return (int)v;
}

static void random_vehicles_and_cycles(void **state)
{
    (void)state;
    const int runs = env_int("HEV_PROPERTY_RUNS", 300);
    const uint64_t seed = (uint64_t)env_int("HEV_PROPERTY_SEED", 20240613);
    hev_vehicle *base[N_BASE];
    for (int i = 0; i < N_BASE; ++i)
        base[i] = hev_test_vehicle(base_names[i]);
    tally ty = {0, 0, calloc((size_t)runs, sizeof(double)), 0};
    rcycle *rc = malloc(sizeof *rc);
    assert_non_null(ty.residual);
    assert_non_null(rc);
    const int only = env_int("HEV_PROPERTY_ONLY", 0); /* 1-based case, to repeat one */
    for (int k = only ? only - 1 : 0; k < (only ? only : runs); ++k)
        property_case(k, seed, base, &ty, rc);
    qsort(ty.residual, (size_t)ty.n_residual, sizeof(double), cmp_double);
    const int n = ty.n_residual;
    printf("property: %d runs, %d dp plans infeasible; audit residual_rel over %d runs: "
           "median %.3g, 99th percentile %.3g, max %.3g\n",
           ty.runs, ty.dp_infeasible, n, n ? ty.residual[n / 2] : 0.0,
           n ? ty.residual[(int)(0.99 * (n - 1))] : 0.0, n ? ty.residual[n - 1] : 0.0);
    assert_true(only || n >= runs / 2); /* most cases really ran */
    free(rc);
    free(ty.residual);
    for (int i = 0; i < N_BASE; ++i)
        hev_vehicle_free(base[i]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_vehicles_and_cycles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
