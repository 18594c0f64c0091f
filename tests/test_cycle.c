/* test_cycle.c - drive cycles: the shared cycles against PROVENANCE.md's
** table, the EPA text format, bad files located to line:column, the search
** path and its not-found message, resampling error bounds, EPA band. */
#define _POSIX_C_SOURCE 200809L
#include "hev_test.h"

#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hevsim/cycle.h"
#include "hevsim/units.h"

/* ../shared/cycles/PROVENANCE.md, statistics table (independent reference:
** computed by the data curator from the CSVs, not by hevsim). */
typedef struct ref_row {
    const char *file;
    int points;
    double duration_s, distance_km, max_kmh, max_mph, avg_kmh, idle, amax, amin;
} ref_row;

static const ref_row provenance[] = {
    {"udds.csv", 1370, 1369, 11.9902, 91.25, 56.70, 31.53, 0.189, 1.475, -1.475},
    {"ftp75.csv", 1875, 1874, 17.7694, 91.25, 56.70, 34.14, 0.191, 1.475, -1.475},
    {"hwfet.csv", 766, 765, 16.5065, 96.40, 59.90, 77.68, 0.008, 1.431, -1.475},
    {"us06.csv", 601, 600, 12.8876, 129.23, 80.30, 77.33, 0.075, 3.755, -3.085},
    {"sc03.csv", 601, 600, 5.7606, 88.19, 54.80, 34.56, 0.195, 2.280, -2.727},
    {"la92.csv", 1436, 1435, 15.7974, 108.15, 67.20, 39.63, 0.163, 3.085, -3.934},
    {"nycc.csv", 599, 598, 1.8984, 44.58, 27.70, 11.43, 0.351, 2.682, -2.638},
    {"wltc_class3b.csv", 1801, 1800, 23.2663, 131.30, 81.59, 46.53, 0.130, 1.667, -1.500},
    {"wltc_class3a.csv", 1801, 1800, 23.1936, 131.30, 81.59, 46.39, 0.130, 1.667, -1.500},
    {"nedc.csv", 1180, 1179, 11.0222, 120.00, 74.56, 33.66, 0.259, 1.389, -1.543},
    {"idc.csv", 1180, 1179, 10.6762, 90.00, 55.92, 32.60, 0.259, 1.389, -1.543},
    {"wmtc.csv", 1801, 1800, 28.9154, 125.30, 77.86, 57.83, 0.095, 2.694, -2.000},
    {"ftpmc1b.csv", 1875, 1874, 15.4558, 58.70, 36.47, 29.69, 0.191, 1.472, -1.472},
};

static void test_shared_cycles_match_provenance(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof provenance / sizeof provenance[0]; ++i) {
        const ref_row *r = &provenance[i];
        char rel[128], path[1024];
        snprintf(rel, sizeof rel, "cycles/%s", r->file);
        hev_test_shared(rel, path, sizeof path);
        hev_cycle c = {0};
        hev_error err;
        hev_status s = hev_cycle_read_file(path, &c, &err);
        if (s != HEV_OK) {
            char msg[1600];
            hev_error_format(&err, msg, sizeof msg);
            fail_msg("%s: %s", r->file, msg);
        }
        hev_cycle_summary st;
        assert_int_equal(hev_cycle_stats(&c, &st), HEV_OK);
        printf("  %-18s ok\n", r->file);
        assert_int_equal(st.points, r->points);
        assert_close(st.duration_s, r->duration_s, 1e-9);
        /* the table rounds: half a unit of its last digit (+ round-off) */
        assert_close(st.distance_m / 1000.0, r->distance_km, 0.5e-4 + 1e-9);
        assert_close(st.max_speed_mps * 3.6, r->max_kmh, 0.005 + 1e-9);
        assert_close(st.max_speed_mps / HEV_MPH_TO_MPS, r->max_mph, 0.005 + 1e-9);
        assert_close(st.avg_speed_mps * 3.6, r->avg_kmh, 0.005 + 1e-9);
        assert_close(st.idle_fraction, r->idle, 0.0005 + 1e-9);
        assert_close(st.max_accel_mps2, r->amax, 0.0005 + 1e-9);
        assert_close(st.max_decel_mps2, r->amin, 0.0005 + 1e-9);
        /* no cycle here has grade */
        for (int k = 0; k < c.n; ++k)
            assert_true(c.grade[k] == 0.0);
        hev_cycle_free(&c);
    }
}

/* EPA schedule text as published (title line, header line, tab rows, CRLF). */
static void test_epa_text_format(void **state)
{
    (void)state;
    const char *text =
        "EPA Urban Dynamometer Driving Schedule\t\t\r\n"
        "Test Time, secs\tTarget Speed, mph\t\r\n"
        "0\t0.0\t\r\n"
        "1\t0.0\r\n"
        "2\t3.0\r\n"
        "3\t5.9\r\n"
        "4\t8.6\r\n";
    char path[1024];
    hev_test_write("epa_udds_like.txt", text, path, sizeof path);
    hev_cycle c = {0};
    hev_error err;
    assert_int_equal(hev_cycle_read_file(path, &c, &err), HEV_OK);
    assert_int_equal(c.n, 5);
    assert_string_equal(c.name, "epa_udds_like");
    static const double mph[] = {0.0, 0.0, 3.0, 5.9, 8.6};
    for (int k = 0; k < 5; ++k) {
        assert_close(c.t[k], (double)k, 0.0);
        assert_close(c.v[k], mph[k] * 0.44704, 1e-12);
    }
    hev_cycle_free(&c);

    /* The short header form, space separated, LF. */
    const char *t2 = "EPA US06 Driving Schedule\nseconds mph\n0 0\n1 0.4\n2 1.9\n";
    assert_int_equal(hev_cycle_parse("us06col.txt", t2, &c, &err), HEV_OK);
    assert_int_equal(c.n, 3);
    assert_close(c.v[2], 1.9 * 0.44704, 1e-12);
    hev_cycle_free(&c);

    /* Header with two-space separation and commas inside the column names. */
    const char *t3 = "EPA Highway Fuel Economy Test Driving Schedule\n"
                     "Test Time, secs  Target Speed, mph\n0  0\n1  2.0\n";
    assert_int_equal(hev_cycle_parse("hwycol.txt", t3, &c, &err), HEV_OK);
    assert_close(c.v[1], 2.0 * 0.44704, 1e-12);
    hev_cycle_free(&c);

    /* CSV with km/h and a grade column (rise/run fraction -> angle atan). */
    const char *t4 = "time_s,speed_kmh,grade\n0,0,0\n1,36,0.05\n2,72,-0.02\n";
    assert_int_equal(hev_cycle_parse("kmh.csv", t4, &c, &err), HEV_OK);
    assert_close(c.v[1], 10.0, 1e-12);
    assert_close(c.v[2], 20.0, 1e-12);
    assert_close(c.grade[1], atan(0.05), 1e-15);
    assert_close(c.grade[2], atan(-0.02), 1e-15);
    hev_cycle_free(&c);

    /* CSV without a header: time_s, speed_mps; grade in percent by name. */
    assert_int_equal(hev_cycle_parse("nohdr.csv", "0,0\n1,1.5\n", &c, &err), HEV_OK);
    assert_close(c.v[1], 1.5, 0.0);
    hev_cycle_free(&c);
    assert_int_equal(hev_cycle_parse("pct.csv", "time_s,speed_mps,grade_pct\n0,1,3\n1,1,3\n",
                                     &c, &err), HEV_OK);
    assert_close(c.grade[0], atan(0.03), 1e-15);
    hev_cycle_free(&c);
}

typedef struct bad_case {
    const char *text;
    int line, col;
    const char *words; /* expected in the message */
} bad_case;

static void test_bad_files_located(void **state)
{
    (void)state;
    static const bad_case cases[] = {
        {"time_s,speed_mps\n0,0\n1,abc\n", 3, 3, "not a number"},
        {"time_s,speed_mps\n0,0\n1,1\n1,2\n", 4, 1, "not after"},
        {"time_s,speed_mps\n0,0\n2,1\n1.5,2\n", 4, 1, "not after"},
        {"time_s,speed_mps\n0,0\n1,  -1\n", 3, 5, "negative speed"},
        {"time_s,speed_mps\n0,0\n1,nan\n", 3, 3, "not a finite number"},
        {"time_s,speed_mps\n0,0\n1,inf\n", 3, 3, "not a finite number"},
        {"time_s,speed_mps\n0,0\n1,,2\n", 3, 3, "empty field"},
        {"time_s,speed_mps\n0,0\n1\n", 3, 2, "missing speed"},
        {"time_s,speed_mps\n0,0\n1,2,3\n", 3, 5, "extra column"},
        {"time_s,speed_furlongs\n0,0\n1,2\n", 1, 1, "cannot tell the columns"},
        {"seconds\tmph\r\n0\t0\r\n1\tx1\r\n", 3, 3, "not a number"},
        {"time_s,speed_mps\n0,0\n", 2, 1, "at least 2"},
        {"", 1, 1, "at least 2"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        char name[64], path[1024];
        snprintf(name, sizeof name, "bad_cycle_%zu.csv", i);
        hev_test_write(name, cases[i].text, path, sizeof path);
        hev_cycle c = {0};
        hev_error err;
        hev_error_clear(&err);
        hev_status s = hev_cycle_read_file(path, &c, &err);
        char msg[1600];
        hev_error_format(&err, msg, sizeof msg);
        printf("  %s\n", msg);
        assert_true(s != HEV_OK);
        assert_null(c.t);
        assert_int_equal(err.line, cases[i].line);
        assert_int_equal(err.column, cases[i].col);
        char loc[1200];
        snprintf(loc, sizeof loc, "%s:%d:%d: ", path, cases[i].line, cases[i].col);
        assert_true(strncmp(msg, loc, strlen(loc)) == 0);
        assert_non_null(strstr(msg, cases[i].words));
    }
}

static int list_count;
static int list_has_udds, list_has_mine, list_sorted = 1;
static char list_prev[256];
static char list_udds_path[1200];

static void list_cb(const char *name, const char *path, void *ctx)
{
    (void)ctx;
    ++list_count;
    if (!strcmp(name, "udds")) {
        ++list_has_udds;
        snprintf(list_udds_path, sizeof list_udds_path, "%s", path);
    }
    if (!strcmp(name, "my_test_cycle"))
        ++list_has_mine;
    if (list_prev[0] && strcmp(list_prev, name) >= 0)
        list_sorted = 0;
    snprintf(list_prev, sizeof list_prev, "%s", name);
}

static void test_name_lookup_and_not_found(void **state)
{
    (void)state;
    char dir[1024], path[1200], p2[1200];
    const char *tmp = getenv("HEV_TEST_TMP") ? getenv("HEV_TEST_TMP") : "/tmp";
    snprintf(dir, sizeof dir, "%s/cycdir_%ld", tmp, (long)getpid());
    mkdir(tmp, 0777);
    assert_int_equal(mkdir(dir, 0777), 0);
    snprintf(path, sizeof path, "%s/my_test_cycle.csv", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("time_s,speed_mps\n0,0\n1,2\n2,0\n", f);
    fclose(f);
    /* a udds.csv in the user directory shadows the shared one */
    snprintf(p2, sizeof p2, "%s/udds.txt", dir);
    f = fopen(p2, "w");
    assert_non_null(f);
    fputs("seconds\tmph\n0\t0\n1\t10\n", f);
    fclose(f);

    char env[1200];
    snprintf(env, sizeof env, "/nonexistent/cycles_a:%s", dir);
    setenv("HEVSIM_CYCLE_PATH", env, 1);

    hev_cycle c = {0};
    hev_error err;
    assert_int_equal(hev_cycle_load("my_test_cycle", &c, &err), HEV_OK);
    assert_int_equal(c.n, 3);
    assert_string_equal(c.path, path);
    hev_cycle_free(&c);
    assert_int_equal(hev_cycle_load("udds", &c, &err), HEV_OK);
    assert_int_equal(c.n, 2); /* the user's, not the shared 1370-point UDDS */
    assert_close(c.v[1], 10 * 0.44704, 1e-12);
    hev_cycle_free(&c);
    /* us06 only in the built-in shared directory */
    assert_int_equal(hev_cycle_load("us06", &c, &err), HEV_OK);
    assert_int_equal(c.n, 601);
    hev_cycle_free(&c);

    /* search directories in order: env entries, then built-in incl. shared/cycles */
    char d[1024];
    assert_true(hev_cycle_search_dir(0, d, sizeof d));
    assert_string_equal(d, "/nonexistent/cycles_a");
    assert_true(hev_cycle_search_dir(1, d, sizeof d));
    assert_string_equal(d, dir);
    int last = 1;
    while (hev_cycle_search_dir(last + 1, d, sizeof d))
        ++last;
    hev_cycle_search_dir(last, d, sizeof d);
    char shared[1100];
    snprintf(shared, sizeof shared, "%s/cycles", HEV_SHARED_DIR);
    assert_string_equal(d, shared);

    /* not found: every place looked, and where the EPA publishes schedules */
    hev_error_clear(&err);
    assert_int_equal(hev_cycle_load("no_such_cycle", &c, &err), HEV_ERR_NOT_FOUND);
    char msg[1600];
    hev_error_format(&err, msg, sizeof msg);
    printf("  %s\n", msg);
    assert_non_null(strstr(msg, "no_such_cycle.csv"));
    assert_non_null(strstr(msg, "no_such_cycle.txt"));
    for (int i = 0; hev_cycle_search_dir(i, d, sizeof d); ++i)
        assert_non_null(strstr(msg, d));
    assert_non_null(strstr(msg, "/nonexistent/cycles_a"));
    assert_non_null(strstr(msg, shared));
    assert_non_null(strstr(msg, "https://www.epa.gov/vehicle-and-fuel-emissions-testing/"
                                "dynamometer-drive-schedules"));
    /* a path that does not exist is an I/O error naming the path */
    assert_int_equal(hev_cycle_load("/nonexistent/x.csv", &c, &err), HEV_ERR_IO);
    assert_string_equal(err.file, "/nonexistent/x.csv");

    /* listing: distinct names in order, the first directory wins */
    int n = hev_cycle_list(list_cb, NULL);
    assert_int_equal(n, list_count);
    assert_int_equal(list_has_udds, 1);
    assert_int_equal(list_has_mine, 1);
    assert_true(list_sorted);
    assert_string_equal(list_udds_path, p2);
    assert_true(n >= 14); /* 13 shared + my_test_cycle */

    unsetenv("HEVSIM_CYCLE_PATH");
    remove(path);
    remove(p2);
    rmdir(dir);
}

/* Resampling a piecewise-linear trace: trapezoid error per original kink is
** at most |slope change|*dt^2/8, plus the truncated tail (< dt long). */
static void test_resample_distance_bound(void **state)
{
    (void)state;
    char path[1024];
    hev_cycle raw = {0};
    hev_error err;
    assert_int_equal(hev_cycle_read_file(hev_test_shared("cycles/udds.csv", path, sizeof path),
                                         &raw, &err), HEV_OK);
    hev_cycle_summary s0;
    hev_cycle_stats(&raw, &s0);
    double kinks = 0.0;
    for (int i = 1; i + 1 < raw.n; ++i)
        kinks += fabs((raw.v[i + 1] - raw.v[i]) - (raw.v[i] - raw.v[i - 1]));
    static const double dts[] = {0.7, 0.3, 0.13, 0.07, 0.03, 0.013};
    double prev_bound = INFINITY;
    for (size_t i = 0; i < sizeof dts / sizeof dts[0]; ++i) {
        double dt = dts[i];
        hev_cycle r = {0};
        assert_int_equal(hev_cycle_resample(&raw, dt, &r), HEV_OK);
        for (int k = 0; k < r.n; k += 97)
            assert_true(r.t[k] == raw.t[0] + (double)k * dt);
        assert_true(r.t[r.n - 1] <= raw.t[raw.n - 1]);
        assert_true(raw.t[raw.n - 1] - r.t[r.n - 1] < dt);
        hev_cycle_summary s;
        hev_cycle_stats(&r, &s);
        double e = fabs(s.distance_m - s0.distance_m);
        double bound = kinks * dt * dt / 8.0 + dt * raw.v[raw.n - 1] + 1e-9;
        printf("  dt %.2f s: distance error %.3e m (bound %.3e m)\n", dt, e, bound);
        assert_true(e <= bound);
        /* the bound itself is O(dt^2): below 5 mm at dt = 0.013 s */
        assert_true(bound < prev_bound);
        prev_bound = bound;
        hev_cycle_free(&r);
    }
    assert_true(prev_bound < 5e-3);
    /* a step that divides the sample spacing reproduces the distance exactly */
    hev_cycle r = {0};
    assert_int_equal(hev_cycle_resample(&raw, 0.5, &r), HEV_OK);
    hev_cycle_summary s;
    hev_cycle_stats(&r, &s);
    assert_int_equal(r.n, 2 * 1369 + 1);
    assert_close(s.distance_m, s0.distance_m, 1e-8);
    hev_cycle_free(&r);
    assert_int_equal(hev_cycle_resample(&raw, 0.0, &r), HEV_ERR_ARG);
    assert_int_equal(hev_cycle_resample(&raw, -1.0, &r), HEV_ERR_ARG);
    hev_cycle_free(&raw);
}

/* EPA band on closed-form traces: ramp v = t (slope 1 m/s^2) on [0, 20]. */
static void test_epa_band_and_trace_check(void **state)
{
    (void)state;
    double t[21], v[21];
    for (int i = 0; i <= 20; ++i) {
        t[i] = i;
        v[i] = i;
    }
    hev_cycle c = {0};
    hev_error err;
    assert_int_equal(hev_cycle_from_arrays(21, t, v, NULL, "ramp", &c, &err), HEV_OK);
    const double tol = 2.0 * 0.44704; /* 2 mph, 40 CFR 86.115-78 */
    double lo, hi;
    hev_cycle_epa_band(&c, 5.5, &lo, &hi);
    assert_close(lo, 4.5 - tol, 1e-12);
    assert_close(hi, 6.5 + tol, 1e-12);
    hev_cycle_epa_band(&c, 0.0, &lo, &hi); /* window clipped at the start */
    assert_close(lo, 0.0 - tol, 1e-12);
    assert_close(hi, 1.0 + tol, 1e-12);

    /* actual = trace: no miss, zero distance error */
    hev_trace_check tc;
    assert_int_equal(hev_cycle_trace_check(&c, t, v, 21, &tc), HEV_OK);
    assert_int_equal(tc.misses, 0);
    assert_close(tc.distance_error_m, 0.0, 1e-12);
    assert_close(tc.distance_trace_m, 200.0, 1e-12);

    /* lagging by 1.5 s is inside (lower = t - 1 - tol), by 2 s is not: the
    ** shortfall is (t - 2) - (t - 1 - tol) below... = 1 - tol = 0.10592 m/s */
    double a[21], b[21];
    for (int i = 0; i <= 20; ++i) {
        a[i] = i >= 1.5 ? t[i] - 1.5 : 0.0;
        b[i] = i >= 2 ? t[i] - 2.0 : 0.0;
    }
    assert_int_equal(hev_cycle_trace_check(&c, t, a, 21, &tc), HEV_OK);
    assert_int_equal(tc.misses, 0);
    assert_int_equal(hev_cycle_trace_check(&c, t, b, 21, &tc), HEV_OK);
    /* t = 2..19 miss (at t = 20 the window is clipped: lower = 19 - tol; 18 < that: miss);
    ** at t=0,1 b=0 >= lower = -tol and 0 - tol: inside. */
    assert_int_equal(tc.misses, 19);
    assert_close(tc.max_shortfall_mps, 1.0 - tol, 1e-12);
    assert_close(tc.longest_miss_s, 19.0, 1e-12);
    /* distance: trace 200 m, actual = integral of max(t-2,0) = 18^2/2 = 162 m */
    assert_close(tc.distance_actual_m, 162.0, 1e-12);
    assert_close(tc.distance_error_m, -38.0, 1e-12);
    assert_close(tc.distance_error_rel, -0.19, 1e-12);
    hev_cycle_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shared_cycles_match_provenance),
        cmocka_unit_test(test_epa_text_format),
        cmocka_unit_test(test_bad_files_located),
        cmocka_unit_test(test_name_lookup_and_not_found),
        cmocka_unit_test(test_resample_distance_bound),
        cmocka_unit_test(test_epa_band_and_trace_check),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
