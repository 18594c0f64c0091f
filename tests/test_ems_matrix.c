/* test_ems_matrix.c - every shipped vehicle x every shared cycle x every
** energy-management strategy its architecture supports runs to the end:
** no error, no NaN, the energy audit closes (1e-6), the store stays inside
** its SOC window. (test_sim covers each vehicle's default strategy in both
** directions; this covers the strategies a user selects with --ems.) The
** same for dynamic runs with the causal strategies, where in addition no
** start is abandoned: a crank ends with the engine running. */
#include "hev_sim_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/ems.h"
#include "hevsim/io.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

static const char *const vehicles[] = {"seed-series", "seed-parallel", "power-split",
                                       "conventional", "bev"};
static const char *const dyn_vehicles[] = {"seed-series", "seed-parallel", "power-split", "p2",
                                           "conventional", "bev"};
static const char *const cycles[] = {"udds", "ftp75", "hwfet", "us06", "sc03", "la92", "nycc",
                                     "wltc_class3a", "wltc_class3b", "nedc", "idc", "wmtc",
                                     "ftpmc1b"};
/* DP solves the whole cycle first; three contrasting cycles keep it quick. */
static const char *const dp_cycles[] = {"udds", "us06", "la92"};

static bool in_list(const char *name, const char *const *list, size_t n)
{
    for (size_t i = 0; i < n; ++i)
        if (!strcmp(name, list[i]))
            return true;
    return false;
}

static void all_strategies_run(void **state)
{
    (void)state;
    int runs = 0;
    for (size_t iv = 0; iv < sizeof vehicles / sizeof vehicles[0]; ++iv) {
        hev_vehicle *v = hev_test_vehicle(vehicles[iv]);
        hev_error err;
        for (size_t ic = 0; ic < sizeof cycles / sizeof cycles[0]; ++ic) {
            hev_cycle c;
            hev_test_cycle(cycles[ic], &c);
            for (int k = 0; hev_ems_at(k); ++k) {
                const hev_ems_strategy *s = hev_ems_at(k);
                if (!(s->archs & (1u << v->arch)))
                    continue;
                if (!strcmp(s->name, "dp") &&
                    !in_list(cycles[ic], dp_cycles, sizeof dp_cycles / sizeof dp_cycles[0]))
                    continue;
                hev_sim_options o = hev_sim_options_default();
                o.soc_balance = false; /* one run: nothing here needs the balanced figure */
                o.ems = s->name;
                hev_results r;
                if (hev_simulate(v, &c, &o, &r, &err) != HEV_OK) {
                    char buf[1600];
                    hev_error_format(&err, buf, sizeof buf);
                    fail_msg("%s on %s with --ems %s: %s", v->name, cycles[ic], s->name, buf);
                }
                assert_finite(r.fuel_kg);
                assert_finite(r.soc_final);
                assert_finite(r.fuel_l_per_100km_soc_corrected);
                if (!(fabs(r.audit.residual_rel) <= 1e-6))
                    fail_msg("%s on %s with --ems %s: audit residual %g", v->name, cycles[ic],
                             s->name, r.audit.residual_rel);
                if (v->has_store && !(r.soc_min >= v->soc_min - 1e-9 &&
                                      r.soc_max <= v->soc_max + 1e-9))
                    fail_msg("%s on %s with --ems %s: SOC %g..%g outside the window %g..%g",
                             v->name, cycles[ic], s->name, r.soc_min, r.soc_max, v->soc_min,
                             v->soc_max);
                ++runs;
            }
            hev_cycle_free(&c);
        }
        hev_vehicle_free(v);
    }
    assert_true(runs >= 5 * 13); /* every vehicle ran at least its default on every cycle */
}

/* One dynamic run of v on c with strategy ems (NULL: the vehicle's own). */
static void dynamic_run(const hev_vehicle *v, const hev_cycle *c, const char *ems)
{
    hev_sim_options o = hev_sim_options_default();
    o.soc_balance = false;
    o.mode = HEV_SIM_DYNAMIC;
    o.dt = 0.05; /* the audit is exact at any step; the faults this catches showed at 10 to 50 ms */
    o.ems = ems;
    hev_sim *sim = NULL;
    hev_error err;
    hev_results r;
    const char *name = ems ? ems : "own";
    if (hev_sim_create(v, c, &o, &sim, &err) != HEV_OK || hev_sim_run(sim, &r, &err) != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s on %s, dynamic, --ems %s: %s", v->name, c->name, name, buf);
    }
    assert_finite(r.fuel_kg);
    assert_finite(r.soc_final);
    if (!(fabs(r.audit.residual_rel) <= 1e-6))
        fail_msg("%s on %s, dynamic, --ems %s: audit residual %g", v->name, c->name, name,
                 r.audit.residual_rel);
    if (v->has_store && v->store.kind == HEV_STORE_BATTERY &&
        !(r.soc_min >= v->store.def.battery.soc_min - 1e-9 &&
          r.soc_max <= v->store.def.battery.soc_max + 1e-9))
        fail_msg("%s on %s, dynamic, --ems %s: SOC %g..%g outside the battery's %g..%g",
                 v->name, c->name, name, r.soc_min, r.soc_max, v->store.def.battery.soc_min,
                 v->store.def.battery.soc_max);
    /* a crank runs to firing: CRANKING is followed by IDLE or ON, never OFF */
    const hev_sim_series ser = hev_sim_get_series(sim);
    for (int k = 1; k < ser.n; ++k)
        if (ser.engine_state[k - 1] == HEV_ENGINE_CRANKING && ser.engine_state[k] == HEV_ENGINE_OFF)
            fail_msg("%s on %s, dynamic, --ems %s: the start at t = %g s was abandoned", v->name,
                     c->name, name, ser.t[k]);
    hev_sim_free(sim);
}

static void causal_strategies_run_dynamic(void **state)
{
    (void)state;
    static const char *const ems[] = {NULL, "rule", "ecms"};
    int runs = 0;
    for (size_t iv = 0; iv < sizeof dyn_vehicles / sizeof dyn_vehicles[0]; ++iv) {
        hev_vehicle *v = hev_test_vehicle(dyn_vehicles[iv]);
        for (size_t ic = 0; ic < sizeof cycles / sizeof cycles[0]; ++ic) {
            hev_cycle c;
            hev_test_cycle(cycles[ic], &c);
            for (int k = 0; k < 3; ++k) {
                const hev_ems_strategy *s = ems[k] ? hev_ems_find(ems[k]) : NULL;
                if (s && !(s->archs & (1u << v->arch)))
                    continue;
                if (!s && (v->ems.kind == HEV_EMS_RULE || v->ems.kind == HEV_EMS_ECMS))
                    continue; /* its own is run by name */
                dynamic_run(v, &c, ems[k]);
                ++runs;
            }
            hev_cycle_free(&c);
        }
        hev_vehicle_free(v);
    }
    assert_true(runs >= 6 * 13); /* each vehicle at least once on every cycle */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(all_strategies_run),
        cmocka_unit_test(causal_strategies_run_dynamic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
