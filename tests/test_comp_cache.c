/*
** test_comp_cache.c - the component files a study's loads share
** (hev_vehicle_cache, src/io/comp_cache.c):
**   - with the cache on, every shipped vehicle's second load (copies from
**     the cache) has the component definitions of its first (the read that
**     filled it), byte for byte, and runs UDDS to the same results, bit for
**     bit, as the vehicle loaded with the cache off; with and without
**     overrides reaching into a component file, and an override of another
**     value is not served the first one's definition (padding bytes of a
**     struct read from the stack may differ between two reads, so whole
**     vehicles are compared by what they compute);
**   - a component file that changes between two loads is read again.
*/
#include "hev_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/io.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

static hev_vehicle *load(const char *name, const hev_override *ov, int n)
{
    hev_vehicle *v = NULL;
    hev_error err;
    if (hev_vehicle_load_with(name, ov, n, &v, &err) != HEV_OK)
        fail_msg("%s: %s", name, err.message);
    return v;
}

/* The component definitions of b, copied from the cache, are those of a,
** whose read filled it. */
static void assert_same_components(const hev_vehicle *a, const hev_vehicle *b, const char *what)
{
#define SAME(f)                                                                          \
    if (memcmp(&a->f, &b->f, sizeof a->f) != 0)                                          \
        fail_msg("%s: the %s copied from the cache differs", what, #f);
    SAME(engine) SAME(generator) SAME(motor) SAME(store) SAME(gearbox) SAME(shift)
    SAME(torque_converter) SAME(planetary) SAME(ecvt)
#undef SAME
}

/* a and b run UDDS (backward, the vehicle's own strategy, balanced) to the
** same results, bit for bit. */
static void assert_same_runs(const hev_vehicle *a, const hev_vehicle *b, const hev_cycle *c,
                             const char *what)
{
    hev_results ra, rb;
    hev_error err;
    hev_sim_options o = hev_sim_options_default();
    if (hev_simulate(a, c, &o, &ra, &err) != HEV_OK || hev_simulate(b, c, &o, &rb, &err) != HEV_OK)
        fail_msg("%s: %s", what, err.message);
    const double x[] = {ra.fuel_kg, ra.soc_final, ra.audit.residual_j, ra.distance_m,
                        ra.fuel_l_per_100km_soc_corrected, ra.store_current_max_a,
                        ra.co2_g, ra.elec_wh_per_km};
    const double y[] = {rb.fuel_kg, rb.soc_final, rb.audit.residual_j, rb.distance_m,
                        rb.fuel_l_per_100km_soc_corrected, rb.store_current_max_a,
                        rb.co2_g, rb.elec_wh_per_km};
    if (memcmp(x, y, sizeof x) != 0)
        fail_msg("%s: a vehicle loaded through the cache runs differently", what);
}

/* Off, on (filling), on (copying): the same bytes, for each overrides set. */
static void cache_gives_the_same_vehicles(void **state)
{
    (void)state;
    const char *names[] = {"bev", "conventional", "power-split", "seed-series",
                           "seed-parallel", "p2"};
    const hev_override ov_a[] = {{"engine.max_speed_rpm", "5000"}, {"body.mass_kg", "1500"}};
    const hev_override ov_b[] = {{"engine.max_speed_rpm", "5500"}, {"body.mass_kg", "1500"}};
    hev_cycle udds;
    memset(&udds, 0, sizeof udds);
    hev_error err;
    assert_int_equal(hev_cycle_load("udds", &udds, &err), HEV_OK);
    for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
        const bool eng = strcmp(names[i], "bev") != 0;
        for (int set = 0; set < 3; ++set) {
            const hev_override *ov = set == 0 ? NULL : set == 1 ? ov_a : ov_b;
            const int n = set == 0 ? 0 : eng ? 2 : 0;
            hev_vehicle_cache(false);
            hev_vehicle *plain = load(names[i], ov, n);
            hev_vehicle_cache(true);
            if (set == 2) { /* the cache holds set 1's engine: set 2 must not get it */
                hev_vehicle *a = load(names[i], ov_a, n);
                hev_vehicle_free(a);
            }
            hev_vehicle *first = load(names[i], ov, n);
            hev_vehicle *again = load(names[i], ov, n);
            assert_same_components(first, again, names[i]);
            assert_same_runs(plain, again, &udds, names[i]);
            if (set == 2 && eng)
                assert_true(again->engine.w_max > 5400.0 * HEV_PI / 30.0);
            hev_vehicle_free(plain);
            hev_vehicle_free(first);
            hev_vehicle_free(again);
        }
    }
    hev_vehicle_cache(false);
    hev_cycle_free(&udds);
}

/* Text of a shipped data file. */
static char *shipped_text(const char *rel)
{
    char path[1024];
    if (hev_find_shipped(rel, path, sizeof path) != HEV_OK)
        fail_msg("no %s", rel);
    FILE *f = fopen(path, "rb");
    if (!f)
        fail_msg("cannot read %s", path);
    static char buf[65536];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return buf;
}

/* A vehicle whose engine file is rewritten between two cached loads (a
** different maximum speed, a different size): the second load reads it. */
static void changed_file_is_read_again(void **state)
{
    (void)state;
    char eng_path[1200], veh_path[1200], gb[1024], sh[1024], tc[1024];
    const char *engine = shipped_text("engines/si_2p0_conventional.yaml");
    const char *at = strstr(engine, "max_speed_rpm: 6500");
    assert_non_null(at);
    char *text = malloc(strlen(engine) + 16);
    assert_non_null(text);
    strcpy(text, engine);
    hev_test_write("comp_cache_engine.yaml", text, eng_path, sizeof eng_path);
    assert_int_equal(hev_find_shipped("transmissions/at6.yaml", gb, sizeof gb), HEV_OK);
    assert_int_equal(hev_find_shipped("transmissions/shift_at6.yaml", sh, sizeof sh), HEV_OK);
    assert_int_equal(hev_find_shipped("transmissions/tc_generic.yaml", tc, sizeof tc), HEV_OK);
    char vtext[8192];
    snprintf(vtext, sizeof vtext,
             "kind: vehicle\nname: cache-test\narchitecture: conventional\n"
             "body: {mass_kg: 1450, cd: 0.30, frontal_area_m2: 2.2, crr: 0.009}\n"
             "driveline: {ratio: 3.2, efficiency: 0.97, wheel_radius_m: 0.30}\n"
             "engine: %s\ngearbox: %s\nshift: %s\ntorque_converter: %s\n",
             eng_path, gb, sh, tc);
    hev_test_write("comp_cache_vehicle.yaml", vtext, veh_path, sizeof veh_path);
    hev_vehicle_cache(true);
    hev_vehicle *a = load(veh_path, NULL, 0);
    /* 6500 -> 4800 rpm, and a comment that changes the size */
    size_t off = (size_t)(at - engine);
    memcpy(text + off, "max_speed_rpm: 4800 # changed", 29);
    strcpy(text + off + 29, engine + off + 19);
    hev_test_write("comp_cache_engine.yaml", text, eng_path, sizeof eng_path);
    hev_vehicle *b = load(veh_path, NULL, 0);
    hev_vehicle_cache(false);
    hev_vehicle *c = load(veh_path, NULL, 0);
    assert_true(a->engine.w_max > 6400.0 * HEV_PI / 30.0);
    assert_true(b->engine.w_max < 4900.0 * HEV_PI / 30.0);
    assert_true(b->engine.w_max == c->engine.w_max); /* the file's new value, as uncached */
    hev_vehicle_free(a);
    hev_vehicle_free(b);
    hev_vehicle_free(c);
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cache_gives_the_same_vehicles),
        cmocka_unit_test(changed_file_is_read_again),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
