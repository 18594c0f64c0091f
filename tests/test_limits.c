/* test_limits.c - resource limits (limits.h; reliability issue, class 4):
** checked before anything is allocated, HEV_ERR_RESOURCE with a message
** naming the limit, the figure asked for and the variable that raises it;
** the environment's overrides and their errors; the defaults fit every
** shipped cycle at 1 ms; an allocation failure is reported, never silent. */
#define _POSIX_C_SOURCE 200809L
#include "hev_sim_test.h"

#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "hevsim/cycle.h"
#include "hevsim/limits.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

static void clear_env(void)
{
    unsetenv(HEV_LIMITS_ENV_STEPS);
    unsetenv(HEV_LIMITS_ENV_DP_POINTS);
    unsetenv(HEV_LIMITS_ENV_DP_CELLS);
    unsetenv(HEV_LIMITS_ENV_MEMORY_MB);
}

static void assert_has(const char *text, const char *part)
{
    if (!strstr(text, part))
        fail_msg("'%s' does not say '%s'", text, part);
}

/* hev_sim_create's status for veh on cycle at dt with limits lim (NULL: env). */
static hev_status create(const hev_vehicle *veh, const hev_cycle *c, double dt,
                         const hev_limits *lim, hev_error *err)
{
    hev_sim_options o = hev_sim_options_default();
    o.dt = dt;
    o.limits = lim;
    hev_sim *sim = NULL;
    hev_status s = hev_sim_create(veh, c, &o, &sim, err);
    assert_true((s == HEV_OK) == (sim != NULL));
    hev_sim_free(sim);
    return s;
}

/* The defaults let every shipped cycle run at dt = 1 ms with a margin of at
** least 2 in steps and in memory (the margin the docs promise). */
static void defaults_fit_shipped_cycles(void **state)
{
    (void)state;
    const hev_limits d = hev_limits_default();
    assert_int_equal(hev_limits_validate(&d, NULL), HEV_OK);
    const char *cycles[] = {"udds", "ftp75", "hwfet", "us06", "sc03", "la92", "nycc",
                            "wltc_class3b", "wltc_class3a", "nedc", "idc", "wmtc", "ftpmc1b"};
    for (size_t i = 0; i < sizeof cycles / sizeof cycles[0]; ++i) {
        hev_cycle c;
        hev_test_cycle(cycles[i], &c);
        assert_true(2.0 * hev_cycle_resample_steps(&c, 1e-3) <= (double)d.max_steps);
        assert_true(2.0 * hev_sim_memory_bytes(&c, 1e-3) <= (double)d.max_memory_bytes);
        hev_cycle_free(&c);
    }
}

/* A run of more steps than the limit is refused before allocating, with
** the figure, the limit and the variable in the message; the steps are
** counted in double, so dt = 1e-9, 1e-300 and the smallest subnormal give
** the same refusal (not an int overflow or "cannot resample"). */
static void steps_limit(void **state)
{
    (void)state;
    clear_env();
    hev_vehicle *veh = hev_test_vehicle("bev");
    hev_cycle c;
    hev_test_cycle("udds", &c); /* 1369 s */
    hev_limits lim = hev_limits_default();
    lim.max_steps = 1000;
    hev_error err;
    assert_int_equal(create(veh, &c, 1.0, &lim, &err), HEV_ERR_RESOURCE);
    assert_has(err.message, "1369 steps");
    assert_has(err.message, "limit of 1000 steps");
    assert_has(err.message, HEV_LIMITS_ENV_STEPS);
    lim.max_steps = 1369;
    assert_int_equal(create(veh, &c, 1.0, &lim, &err), HEV_OK); /* exactly at the limit */
    const double tiny[] = {1e-4, 1e-9, 1e-300, 4.9406564584124654e-324};
    for (size_t i = 0; i < sizeof tiny / sizeof tiny[0]; ++i) {
        assert_int_equal(create(veh, &c, tiny[i], NULL, &err), HEV_ERR_RESOURCE);
        assert_has(err.message, "exceeds the limit of 10000000 steps (HEVSIM_MAX_STEPS raises it)");
    }
    /* a cycle spanning 5e7 s at 1 s (asked ~15 GB before) */
    const double t[2] = {0.0, 5e7}, v[2] = {0.0, 0.0};
    hev_cycle lc;
    assert_int_equal(hev_cycle_from_arrays(2, t, v, NULL, "long", &lc, &err), HEV_OK);
    assert_int_equal(create(veh, &lc, 1.0, NULL, &err), HEV_ERR_RESOURCE);
    assert_has(err.message, "50000000 steps");
    hev_cycle_free(&lc);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/* The memory limit: the run's arrays (hev_sim_memory_bytes) against it. */
static void memory_limit(void **state)
{
    (void)state;
    clear_env();
    hev_vehicle *veh = hev_test_vehicle("bev");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_limits lim = hev_limits_default();
    const double need = hev_sim_memory_bytes(&c, 0.01);
    assert_true(need > 136900.0 * 200.0); /* ~ 300 bytes per step */
    lim.max_memory_bytes = (long long)need - 1;
    hev_error err;
    assert_int_equal(create(veh, &c, 0.01, &lim, &err), HEV_ERR_RESOURCE);
    assert_has(err.message, "MiB");
    assert_has(err.message, HEV_LIMITS_ENV_MEMORY_MB);
    lim.max_memory_bytes = (long long)need + 1;
    assert_int_equal(create(veh, &c, 0.01, &lim, &err), HEV_OK);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/* The environment's overrides: a whole number >= 1 written in digits;
** anything else is an error naming the variable. */
static void env_overrides(void **state)
{
    (void)state;
    clear_env();
    hev_limits l;
    hev_error err;
    setenv(HEV_LIMITS_ENV_STEPS, "1234", 1);
    setenv(HEV_LIMITS_ENV_DP_POINTS, "7", 1);
    setenv(HEV_LIMITS_ENV_DP_CELLS, "99", 1);
    setenv(HEV_LIMITS_ENV_MEMORY_MB, "3", 1);
    assert_int_equal(hev_limits_from_env(&l, &err), HEV_OK);
    assert_true(l.max_steps == 1234 && l.max_dp_points == 7 && l.max_dp_cells == 99);
    assert_true(l.max_memory_bytes == 3LL * 1024 * 1024);
    const char *bad[] = {"", "abc", "-5", "0", "1e7", "10MB", " 12", "12 ", "+3",
                         "100000001", "99999999999999999999999"};
    const char *vars[] = {HEV_LIMITS_ENV_STEPS, HEV_LIMITS_ENV_DP_POINTS, HEV_LIMITS_ENV_DP_CELLS,
                          HEV_LIMITS_ENV_MEMORY_MB};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        clear_env();
        setenv(HEV_LIMITS_ENV_STEPS, bad[i], 1);
        assert_int_equal(hev_limits_from_env(&l, &err), HEV_ERR_VALUE);
        assert_string_equal(err.key, HEV_LIMITS_ENV_STEPS);
    }
    for (size_t i = 0; i < sizeof vars / sizeof vars[0]; ++i) {
        clear_env();
        setenv(vars[i], "x", 1);
        assert_int_equal(hev_limits_from_env(&l, &err), HEV_ERR_VALUE);
        assert_string_equal(err.key, vars[i]);
    }
    /* hev_sim_create with limits = NULL reads the environment */
    clear_env();
    setenv(HEV_LIMITS_ENV_STEPS, "nope", 1);
    hev_vehicle *veh = hev_test_vehicle("bev");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    assert_int_equal(create(veh, &c, 1.0, NULL, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, HEV_LIMITS_ENV_STEPS);
    setenv(HEV_LIMITS_ENV_STEPS, "1368", 1);
    assert_int_equal(create(veh, &c, 1.0, NULL, &err), HEV_ERR_RESOURCE);
    setenv(HEV_LIMITS_ENV_STEPS, "1369", 1);
    assert_int_equal(create(veh, &c, 1.0, NULL, &err), HEV_OK);
    clear_env();
    hev_limits z = hev_limits_default();
    z.max_steps = 0;
    assert_int_equal(create(veh, &c, 1.0, &z, &err), HEV_ERR_VALUE);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/* The step's range message names the range and the value; a step longer
** than the cycle is its own message. */
static void dt_messages(void **state)
{
    (void)state;
    clear_env();
    hev_vehicle *veh = hev_test_vehicle("bev");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_error err;
    const double bad[] = {0.0, -1.0, 20.0, NAN, INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        assert_int_equal(create(veh, &c, bad[i], NULL, &err), HEV_ERR_ARG);
        assert_string_equal(err.key, "dt");
        assert_has(err.message, "(0, 10] s");
        assert_has(err.message, "got");
    }
    const double t[2] = {0.0, 5.0}, v[2] = {0.0, 0.0};
    hev_cycle sc;
    assert_int_equal(hev_cycle_from_arrays(2, t, v, NULL, "short", &sc, &err), HEV_OK);
    assert_int_equal(create(veh, &sc, 8.0, NULL, &err), HEV_ERR_ARG);
    assert_string_equal(err.key, "dt");
    assert_has(err.message, "longer than the cycle");
    hev_cycle_free(&sc);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The dp grid: points, cells and memory are checked before its tables are
** allocated or solved: 100000 SOC points (minutes of work before) fail at
** once; the cell and memory limits name their variables. */
static void dp_limits(void **state)
{
    (void)state;
    clear_env();
    const hev_override ov = {"ems.dp_soc_points", "100000"};
    hev_vehicle *veh = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_with("power-split", &ov, 1, &veh, &err), HEV_OK);
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_sim_options o = hev_sim_options_default();
    o.ems = "dp";
    hev_results r;
    double t0 = now_s();
    assert_int_equal(hev_simulate(veh, &c, &o, &r, &err), HEV_ERR_RESOURCE);
    assert_true(now_s() - t0 < 5.0);
    assert_string_equal(err.key, "ems.dp_soc_points");
    assert_has(err.message, "100000 SOC points exceed the limit of 5001");
    assert_has(err.message, HEV_LIMITS_ENV_DP_POINTS);
    hev_vehicle_free(veh);
    veh = hev_test_vehicle("power-split"); /* 201 points */
    hev_limits lim = hev_limits_default();
    lim.max_dp_cells = 1370 * 201 - 1;
    o.limits = &lim;
    assert_int_equal(hev_simulate(veh, &c, &o, &r, &err), HEV_ERR_RESOURCE);
    assert_has(err.message, "275370 cells");
    assert_has(err.message, HEV_LIMITS_ENV_DP_CELLS);
    lim = hev_limits_default();
    lim.max_memory_bytes = (long long)hev_sim_memory_bytes(&c, 1.0) + 1000;
    assert_int_equal(hev_simulate(veh, &c, &o, &r, &err), HEV_ERR_RESOURCE);
    assert_has(err.message, HEV_LIMITS_ENV_MEMORY_MB);
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
}

/*
** An allocation that fails is reported as HEV_ERR_NOMEM with a message,
** never silently: the address space is capped 64 MiB above its present
** use and a run of 2 million steps (~600 MiB) is allowed by the limits.
** (Skipped under AddressSanitizer, which reserves its own shadow memory.)
*/
static void allocation_failure_reported(void **state)
{
    (void)state;
#if defined(__SANITIZE_ADDRESS__)
    skip();
#else
    clear_env();
    hev_vehicle *veh = hev_test_vehicle("bev");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    struct rlimit old;
    assert_int_equal(getrlimit(RLIMIT_AS, &old), 0);
    long pages = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f || fscanf(f, "%ld", &pages) != 1)
        skip();
    fclose(f);
    struct rlimit cap = old;
    cap.rlim_cur = (rlim_t)pages * 4096u + 64u * 1024u * 1024u;
    if (old.rlim_cur != RLIM_INFINITY && old.rlim_cur < cap.rlim_cur)
        cap.rlim_cur = old.rlim_cur;
    assert_int_equal(setrlimit(RLIMIT_AS, &cap), 0);
    hev_limits lim = hev_limits_default();
    hev_error err;
    hev_status s = create(veh, &c, 1369.0 / 2e6, &lim, &err);
    setrlimit(RLIMIT_AS, &old);
    assert_int_equal(s, HEV_ERR_NOMEM);
    assert_true(strlen(err.message) > 0);
    assert_has(err.message, "out of memory");
    hev_cycle_free(&c);
    hev_vehicle_free(veh);
#endif
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(defaults_fit_shipped_cycles),
        cmocka_unit_test(steps_limit),
        cmocka_unit_test(memory_limit),
        cmocka_unit_test(env_overrides),
        cmocka_unit_test(dt_messages),
        cmocka_unit_test(dp_limits),
        cmocka_unit_test(allocation_failure_reported),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
