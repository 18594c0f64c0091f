/* test_chemistry.c - chemistry presets (Tables 2.1-2.5, Fig. 2.13) and pack sizing. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/battery.h"
#include "hevsim/check.h"
#include "hevsim/chemistry.h"
#include "hevsim/io.h"
#include "hevsim/units.h"

static void load(const char *name, hev_chemistry *ch)
{
    hev_error err;
    hev_status s = hev_chemistry_load(name, ch, &err);
    if (s != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s: %s", name, buf);
    }
}

static void range_is(hev_range r, double lo, double hi, const char *what)
{
    if (fabs(r.min - lo) > 1e-9 * fabs(lo) + 1e-12 || fabs(r.max - hi) > 1e-9 * fabs(hi) + 1e-12)
        fail_msg("%s: [%g, %g], table says [%g, %g]", what, r.min, r.max, lo, hi);
}

/* Every preset loads and passes `hevsim check`. */
static void every_preset_loads_and_checks(void **state)
{
    (void)state;
    int n = 0;
    for (int i = 0; hev_chemistry_names[i]; ++i, ++n) {
        hev_chemistry ch;
        load(hev_chemistry_names[i], &ch);
        assert_string_equal(ch.name, hev_chemistry_names[i]);
        char rel[128], path[1024];
        snprintf(rel, sizeof rel, "chemistries/%s.yaml", hev_chemistry_names[i]);
        assert_int_equal(hev_find_data(rel, path, sizeof path), HEV_OK);
        hev_error err;
        assert_int_equal(hev_check_file(path, &err), HEV_OK);
    }
    assert_int_equal(n, 8);
}

/* The numbers are the seed's (MODELS.md section 1), typed in here. */
static void numbers_are_the_tables(void **state)
{
    (void)state;
    hev_chemistry ch;
    load("lead_acid", &ch); /* Table 2.1 */
    range_is(ch.cell.specific_energy, 35, 40, "lead-acid Wh/kg");
    range_is(ch.cell.energy_density, 60, 75, "lead-acid Wh/L");
    range_is(ch.cell.specific_power, 150, 200, "lead-acid W/kg");
    range_is(ch.cell.round_trip_eff, 0.70, 0.90, "lead-acid round trip");
    range_is(ch.cell.self_discharge, 0.05, 0.15, "lead-acid self-discharge");
    range_is(ch.cell.cycle_life, 500, 800, "lead-acid cycles");
    range_is(ch.cell.nominal_voltage, 2.1, 2.1, "lead-acid V");
    assert_false(ch.has_cathode);
    load("nimh", &ch); /* Table 2.2 */
    range_is(ch.cell.specific_energy, 60, 80, "NiMH Wh/kg");
    range_is(ch.cell.energy_density, 160, 200, "NiMH Wh/L");
    range_is(ch.cell.specific_power, 240, 300, "NiMH W/kg");
    range_is(ch.cell.round_trip_eff, 0.75, 0.95, "NiMH round trip");
    range_is(ch.cell.self_discharge, 0.10, 0.20, "NiMH self-discharge");
    range_is(ch.cell.cycle_life, 800, 1000, "NiMH cycles");
    range_is(ch.cell.nominal_voltage, 1.2, 1.2, "NiMH V");
    /* Table 2.3 (cathodes) and Table 2.5 (Li-ion cell, HEV / EV columns) */
    const struct {
        const char *name;
        double v, cap_lo, cap_hi, e_lo, e_hi;
    } cath[] = {{"lco", 4.2, 120, 140, 520, 570}, {"nmc", 4.0, 160, 180, 610, 660},
                {"nca", 4.0, 180, 200, 700, 760}, {"lmo", 4.1, 100, 120, 420, 500},
                {"lmn", 4.7, 100, 120, 460, 520}, {"lfp", 3.4, 150, 170, 520, 580}};
    for (size_t i = 0; i < sizeof cath / sizeof cath[0]; ++i) {
        load(cath[i].name, &ch);
        assert_true(ch.has_cathode);
        assert_close(ch.cathode.potential, cath[i].v, 1e-12);
        range_is(ch.cathode.specific_capacity, cath[i].cap_lo, cath[i].cap_hi, cath[i].name);
        range_is(ch.cathode.specific_energy, cath[i].e_lo, cath[i].e_hi, cath[i].name);
        range_is(ch.cell.specific_energy, 50, 100, "Li-ion HEV Wh/kg");
        range_is(ch.cell.energy_density, 70, 200, "Li-ion HEV Wh/L");
        range_is(ch.cell.specific_power, 1000, 4500, "Li-ion HEV W/kg");
        range_is(ch.cell.power_density, 2000, 9000, "Li-ion HEV W/L");
        range_is(ch.cell.round_trip_eff, 0.92, 0.97, "Li-ion HEV round trip");
        range_is(ch.cell.self_discharge, 0.0, 0.05, "Li-ion HEV self-discharge");
        range_is(ch.cell.pe_ratio, 25, 50, "Li-ion HEV P/E");
        range_is(ch.cell.cycle_life, 2000, 4000, "Li-ion HEV cycles");
        assert_true(ch.has_ev);
        range_is(ch.cell_ev.specific_energy, 150, 230, "Li-ion EV Wh/kg");
        range_is(ch.cell_ev.energy_density, 250, 550, "Li-ion EV Wh/L");
        range_is(ch.cell_ev.specific_power, 1000, 3000, "Li-ion EV W/kg");
        range_is(ch.cell_ev.power_density, 2000, 4000, "Li-ion EV W/L");
        range_is(ch.cell_ev.round_trip_eff, 0.94, 0.98, "Li-ion EV round trip");
        range_is(ch.cell_ev.self_discharge, 0.0, 0.03, "Li-ion EV self-discharge");
        range_is(ch.cell_ev.pe_ratio, 10, 25, "Li-ion EV P/E");
        range_is(ch.cell_ev.cycle_life, 1500, 3000, "Li-ion EV cycles");
        /* Table 2.5 ~3.75 V; LFP 3.3 V (Section 2.3.2.3 text); LMN derived 4.6 V */
        double vn = !strcmp(cath[i].name, "lfp") ? 3.3 : !strcmp(cath[i].name, "lmn") ? 4.6 : 3.75;
        range_is(ch.cell.nominal_voltage, vn, vn, cath[i].name);
    }
}

/* OCV curves: non-decreasing, inside the windows of MODELS.md / Fig. 2.13. */
static void ocv_curves_have_the_figure_shapes(void **state)
{
    (void)state;
    const struct {
        const char *name;
        double lo0, hi0, lo100, hi100; /* OCV(0 %), OCV(100 %) windows, V */
    } w[] = {{"lead_acid", 1.9, 2.0, 2.1, 2.2}, {"nimh", 1.15, 1.25, 1.35, 1.45},
             {"lco", 3.0, 3.6, 4.1, 4.25},      {"nmc", 3.0, 3.4, 4.1, 4.2},
             {"nca", 3.0, 3.4, 4.1, 4.2},       {"lmo", 3.0, 3.6, 4.1, 4.25},
             {"lmn", 3.5, 4.2, 4.6, 4.9},       {"lfp", 2.5, 3.2, 3.3, 3.6}};
    for (size_t i = 0; i < sizeof w / sizeof w[0]; ++i) {
        hev_chemistry ch;
        load(w[i].name, &ch);
        const hev_table1d *t = &ch.ocv;
        assert_close(t->x[0], 0.0, 1e-12);
        assert_close(t->x[t->n - 1], 1.0, 1e-12);
        for (int k = 1; k < t->n; ++k)
            if (t->y[k] < t->y[k - 1])
                fail_msg("%s: OCV falls from %g to %g V", w[i].name, t->y[k - 1], t->y[k]);
        double v0 = hev_table1d_eval(t, 0.0), v1 = hev_table1d_eval(t, 1.0);
        if (v0 < w[i].lo0 || v0 > w[i].hi0 || v1 < w[i].lo100 || v1 > w[i].hi100)
            fail_msg("%s: OCV %g..%g V outside [%g, %g]..[%g, %g]", w[i].name, v0, v1,
                     w[i].lo0, w[i].hi0, w[i].lo100, w[i].hi100);
        assert_true(v0 >= ch.v_min && v1 <= ch.v_max);
    }
    /* LFP: flat plateau near 3.3 V, dV < 0.1 V over 20-80 % SOC;
    ** NMC: sloped, > 0.3 V over the same span (Fig. 2.13). */
    hev_chemistry ch;
    load("lfp", &ch);
    double d = hev_table1d_eval(&ch.ocv, 0.8) - hev_table1d_eval(&ch.ocv, 0.2);
    assert_true(d >= 0 && d < 0.1);
    assert_close(hev_table1d_eval(&ch.ocv, 0.5), 3.3, 0.05);
    load("nmc", &ch);
    assert_true(hev_table1d_eval(&ch.ocv, 0.8) - hev_table1d_eval(&ch.ocv, 0.2) > 0.3);
    /* lead-acid 1.95-2.15 V, NiMH 1.2-1.4 V over the whole SOC range */
    load("lead_acid", &ch);
    for (int k = 0; k < ch.ocv.n; ++k)
        assert_true(ch.ocv.y[k] >= 1.95 - 1e-12 && ch.ocv.y[k] <= 2.15 + 1e-12);
    load("nimh", &ch);
    for (int k = 0; k < ch.ocv.n; ++k)
        assert_true(ch.ocv.y[k] >= 1.2 - 1e-12 && ch.ocv.y[k] <= 1.4 + 1e-12);
}

static void bad_chemistry_file_located(void **state)
{
    (void)state;
    char path[1024];
    hev_test_write("bad_chem.yaml",
                   "kind: chemistry\nname: x\nsource: test\n"
                   "cell:\n  specific_energy_wh_kg: {min: 50, max: 40}\n"
                   "  energy_density_wh_l: 1\n  specific_power_w_kg: 1\n  round_trip_pct: 90\n"
                   "  self_discharge_pct_month: 1\n  cycle_life: 1\n  nominal_voltage_v: 1\n"
                   "limits: {v_min_v: 1, v_max_v: 2}\n"
                   "ocv: {source: s, soc_pct: [0, 100], voltage_v: [1.5, 1.6]}\n",
                   path, sizeof path);
    hev_chemistry ch;
    hev_error err;
    assert_int_not_equal(hev_chemistry_load(path, &ch, &err), HEV_OK);
    char buf[1600], want[1200];
    hev_error_format(&err, buf, sizeof buf);
    snprintf(want, sizeof want, "%s:5:41: cell.specific_energy_wh_kg.max: max (40) is below min (50)",
             path);
    assert_string_equal(buf, want);
    /* decreasing OCV is rejected at the offending value */
    hev_test_write("bad_chem2.yaml",
                   "kind: chemistry\nname: x\nsource: test\n"
                   "cell:\n  specific_energy_wh_kg: 50\n"
                   "  energy_density_wh_l: 1\n  specific_power_w_kg: 1\n  round_trip_pct: 90\n"
                   "  self_discharge_pct_month: 1\n  cycle_life: 1\n  nominal_voltage_v: 1\n"
                   "limits: {v_min_v: 1, v_max_v: 2}\n"
                   "ocv: {source: s, soc_pct: [0, 50, 100], voltage_v: [1.5, 1.4, 1.6]}\n",
                   path, sizeof path);
    assert_int_not_equal(hev_chemistry_load(path, &ch, &err), HEV_OK);
    hev_error_format(&err, buf, sizeof buf);
    assert_non_null(strstr(buf, ":13:58: ocv.voltage_v[1]: OCV must not decrease"));
}

/*
** Sizing, by hand (NMC, HEV column, conservative ends: 50 Wh/kg, 1000 W/kg,
** 3.75 V):
**  (a) 1.5 kWh, 40 kW, 200 V: energy needs 30 kg, power 40 kg -> POWER binds,
**      mass 40 kg, energy 40 x 50 = 2000 Wh, n_s = ceil(200/3.75) = 54.
**  (b) 20 kWh, 50 kW, 350 V: energy 400 kg, power 50 kg -> ENERGY binds,
**      mass 400 kg, power 400 kW, n_s = ceil(350/3.75) = 94.
**  (c) as (b) with 10 A*h cells: string A*h = 20000/(94*3.75) = 56.74 ->
**      n_p = 6, energy 94*6*10*3.75 = 21150 Wh, mass 423 kg.
*/
static void sizing_meets_both_requirements(void **state)
{
    (void)state;
    hev_chemistry ch;
    load("nmc", &ch);
    hev_battery_def *def = malloc(sizeof *def);
    hev_sizing z;
    hev_error err;
    hev_sizing_req a = {1.5 * HEV_KWH_J, 40e3, 200.0, 0.0, HEV_RANGE_MIN, false};
    assert_int_equal(hev_chemistry_size_pack(&ch, &a, &z, def, &err), HEV_OK);
    assert_int_equal(z.binding, HEV_SIZING_POWER);
    assert_close(z.mass_for_energy, 30.0, 1e-9);
    assert_close(z.mass_for_power, 40.0, 1e-9);
    assert_close(z.mass, 40.0, 1e-9);
    assert_close(z.energy / HEV_WH_J, 2000.0, 1e-6);
    assert_int_equal(z.n_series, 54);
    assert_int_equal(z.n_parallel, 1);
    assert_true(z.energy >= a.energy && z.power >= a.power);
    /* the battery def: simulated 10-s peak at 50 % SOC meets the power, its
    ** mass is the sizing's mass, its capacity gives the energy */
    double p_chg, p_dis;
    assert_int_equal(hev_battery_peak_power(def, 0.5, def->t_coolant, 10.0, 0.05, &p_chg, &p_dis),
                     HEV_OK);
    assert_true(p_dis >= a.power && p_dis <= 1.002 * a.power);
    assert_close(hev_battery_mass(def), 40.0, 1e-9);
    assert_close(hev_battery_capacity_ah(def) * z.pack_voltage, 2000.0, 1e-6);
    assert_int_equal(def->n_series, 54);

    hev_sizing_req b = {20 * HEV_KWH_J, 50e3, 350.0, 0.0, HEV_RANGE_MIN, false};
    assert_int_equal(hev_chemistry_size_pack(&ch, &b, &z, def, &err), HEV_OK);
    assert_int_equal(z.binding, HEV_SIZING_ENERGY);
    assert_close(z.mass, 400.0, 1e-9);
    assert_close(z.power, 400e3, 1e-6);
    assert_int_equal(z.n_series, 94);
    assert_true(z.energy >= b.energy * (1 - 1e-12) && z.power >= b.power);

    b.cell_capacity_ah = 10.0;
    assert_int_equal(hev_chemistry_size_pack(&ch, &b, &z, def, &err), HEV_OK);
    assert_int_equal(z.n_parallel, 6);
    assert_close(z.energy / HEV_WH_J, 21150.0, 1e-6);
    assert_close(z.mass, 423.0, 1e-9);
    assert_true(z.energy >= b.energy && z.power >= b.power);

    /* lead-acid (35 Wh/kg, 150 W/kg) for (a): power 266.7 kg binds */
    load("lead_acid", &ch);
    assert_int_equal(hev_chemistry_size_pack(&ch, &a, &z, NULL, &err), HEV_OK);
    assert_int_equal(z.binding, HEV_SIZING_POWER);
    assert_close(z.mass, 40e3 / 150.0, 1e-9);
    assert_int_equal(z.n_series, 96); /* ceil(200/2.1) = 96 */

    hev_sizing_req bad = a;
    bad.power = -1;
    assert_int_equal(hev_chemistry_size_pack(&ch, &bad, &z, NULL, &err), HEV_ERR_VALUE);
    assert_string_equal(err.key, "power");
    free(def);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_preset_loads_and_checks),
        cmocka_unit_test(numbers_are_the_tables),
        cmocka_unit_test(ocv_curves_have_the_figure_shapes),
        cmocka_unit_test(bad_chemistry_file_located),
        cmocka_unit_test(sizing_meets_both_requirements),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
