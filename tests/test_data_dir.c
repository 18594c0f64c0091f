/*
** test_data_dir.c - where the data are found (io.h, docs/install.md): the
** data directory of a build tree comes from the marker CMake writes beside
** this test program (the same folder as HEV_DATA_DIR, which only the tests
** have compiled in); HEVSIM_DATA_PATH entries come first, in order, empty
** entries skipped; hev_set_data_dir replaces the data directory and the
** vehicle list follows it; HEVSIM_SHARED_DIR wins over the build tree's
** ../shared. The installed layout is checked by tests/cli_install.sh.
*/
#define _POSIX_C_SOURCE 200809L
#include "hev_test.h"

#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hevsim/io.h"
#include "hevsim/vehicle.h"

static void test_build_tree_default(void **state)
{
    (void)state;
    char d[1024];
    unsetenv("HEVSIM_DATA_PATH");
    unsetenv("HEVSIM_SHARED_DIR");
    assert_int_equal(hev_data_dir(d, sizeof d), HEV_OK);
    assert_string_equal(d, HEV_DATA_DIR);
    assert_string_equal(hev_shared_dir(), HEV_SHARED_DIR);
    assert_true(hev_data_search_dir(0, d, sizeof d));
    assert_string_equal(d, HEV_DATA_DIR);
    assert_false(hev_data_search_dir(1, d, sizeof d));
    char path[1200];
    assert_int_equal(hev_find_shipped("vehicles/power-split.yaml", path, sizeof path), HEV_OK);
    assert_string_equal(path, HEV_DATA_DIR "/vehicles/power-split.yaml");
    assert_int_equal(hev_data_dir(NULL, 4), HEV_ERR_ARG);
}

static void test_env_order(void **state)
{
    (void)state;
    char d[1024];
    setenv("HEVSIM_DATA_PATH", "/nonexistent/a::/nonexistent/b:", 1);
    assert_true(hev_data_search_dir(0, d, sizeof d));
    assert_string_equal(d, "/nonexistent/a");
    assert_true(hev_data_search_dir(1, d, sizeof d));
    assert_string_equal(d, "/nonexistent/b");
    assert_true(hev_data_search_dir(2, d, sizeof d));
    assert_string_equal(d, HEV_DATA_DIR);
    assert_false(hev_data_search_dir(3, d, sizeof d));
    assert_false(hev_data_search_dir(-1, d, sizeof d));
    unsetenv("HEVSIM_DATA_PATH");
    setenv("HEVSIM_SHARED_DIR", "/nonexistent/shared", 1);
    assert_string_equal(hev_shared_dir(), "/nonexistent/shared");
    unsetenv("HEVSIM_SHARED_DIR");
}

static void count_vehicle(const char *name, const char *path, void *ctx)
{
    int *n = ctx;
    ++n[0];
    if (!strcmp(name, "only-here"))
        n[1] = strstr(path, "/vehicles/only-here.yaml") != NULL;
    if (!strcmp(name, "power-split"))
        n[2] = 1;
}

static void test_set_data_dir(void **state)
{
    (void)state;
    const char *base = getenv("HEV_TEST_TMP") ? getenv("HEV_TEST_TMP") : "/tmp";
    char dir[900], vdir[1000], file[1100];
    snprintf(dir, sizeof dir, "%s/data_dir_%ld", base, (long)getpid());
    snprintf(vdir, sizeof vdir, "%s/vehicles", dir);
    snprintf(file, sizeof file, "%s/only-here.yaml", vdir);
    mkdir(base, 0777);
    assert_int_equal(mkdir(dir, 0777), 0);
    assert_int_equal(mkdir(vdir, 0777), 0);
    FILE *f = fopen(file, "w");
    assert_non_null(f);
    fputs("kind: vehicle\n", f);
    fclose(f);

    unsetenv("HEVSIM_DATA_PATH");
    hev_set_data_dir(dir);
    char d[1024];
    assert_int_equal(hev_data_dir(d, sizeof d), HEV_OK);
    assert_string_equal(d, dir);
    int n[3] = {0, 0, 0};
    assert_int_equal(hev_vehicle_list(count_vehicle, n), 1); /* the shipped ones are not here */
    assert_int_equal(n[0], 1);
    assert_int_equal(n[1], 1);
    assert_int_equal(n[2], 0);
    /* the shipped data through HEVSIM_DATA_PATH: listed too, that folder first */
    setenv("HEVSIM_DATA_PATH", HEV_DATA_DIR, 1);
    memset(n, 0, sizeof n);
    assert_true(hev_vehicle_list(count_vehicle, n) >= 6);
    assert_int_equal(n[1], 1);
    assert_int_equal(n[2], 1);
    unsetenv("HEVSIM_DATA_PATH");
    /* an unknown name lists what there is */
    hev_vehicle *v = NULL;
    hev_error err;
    assert_int_equal(hev_vehicle_load_by_name("no-such-car", &v, &err), HEV_ERR_NOT_FOUND);
    assert_non_null(strstr(err.message, "shipped: only-here;"));
    /* nowhere: the message says so, no empty list */
    hev_set_data_dir("/nonexistent/data");
    assert_int_equal(hev_vehicle_load_by_name("no-such-car", &v, &err), HEV_ERR_NOT_FOUND);
    assert_null(strstr(err.message, "shipped: ;"));
    assert_non_null(strstr(err.message, "no vehicles/ found"));
    hev_set_data_dir(NULL);
    assert_int_equal(hev_data_dir(d, sizeof d), HEV_OK);
    assert_string_equal(d, HEV_DATA_DIR);

    remove(file);
    rmdir(vdir);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_build_tree_default),
        cmocka_unit_test(test_env_order),
        cmocka_unit_test(test_set_data_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
