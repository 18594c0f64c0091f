/* test_hppc.c - HPPC profile (Fig. 3.20), run, identification, CSV errors. */
#include "hev_test.h"

#include <string.h>

#include "hevsim/battery.h"
#include "hevsim/hppc.h"
#include "hevsim/io.h"

/* Table 3.3 of the seed (MODELS.md section 4), typed in as the independent
** reference: rows V_oc, R_ohm chg, R_ohm dis, R_dyn chg, R_dyn dis, C_dyn chg,
** C_dyn dis at SOC 0, 10, ..., 100 %. */
static const double T33[7][11] = {
    {106.24, 116.36, 125.04, 132.44, 138.72, 144.04, 148.6, 152.52, 155.96, 159.08, 162.08},
    {0.0988, 0.0944, 0.0904, 0.0876, 0.0852, 0.0836, 0.0820, 0.0812, 0.0804, 0.0800, 0.0792},
    {0.1128, 0.1024, 0.0956, 0.0916, 0.0888, 0.0868, 0.0852, 0.0836, 0.0824, 0.0816, 0.082},
    {0.8488, 0.7076, 0.5852, 0.4816, 0.3956, 0.3276, 0.2764, 0.2420, 0.2240, 0.2220, 0.2356},
    {0.4396, 0.4280, 0.3904, 0.3408, 0.2892, 0.2436, 0.2088, 0.1856, 0.1724, 0.1652, 0.156},
    {73.6, 86.1, 97.6, 108.0, 117.5, 125.7, 132.9, 139.0, 143.9, 147.6, 150.1},
    {43.8, 63.8, 80.5, 94.3, 105.5, 114.7, 122.0, 128.0, 132.9, 137.2, 141.2}};
static const char *const T33_NAMES[7] = {"V_oc", "R_ohm_chg", "R_ohm_dis", "R_dyn_chg",
                                         "R_dyn_dis", "C_dyn_chg", "C_dyn_dis"};

static void point_values(const hev_hppc_point *p, double v[7])
{
    v[0] = p->v_oc;
    v[1] = p->r_ohm_chg;
    v[2] = p->r_ohm_dis;
    v[3] = p->r_dyn_chg;
    v[4] = p->r_dyn_dis;
    v[5] = p->c_dyn_chg;
    v[6] = p->c_dyn_dis;
}

/* Simulated HPPC record of the Table 3.3 pack (battery default). */
static void simulate(const hev_battery_def *def, const hev_hppc_def *hd, double dt,
                     hev_hppc_profile *prof, hev_hppc_record *rec)
{
    hev_error err;
    hev_error_clear(&err);
    assert_int_equal(hev_hppc_profile_make(hd, dt, prof, &err), HEV_OK);
    hev_battery_state st = hev_battery_state_init(hd->soc_start, def->t_coolant);
    assert_int_equal(hev_hppc_run(def, &st, prof, rec, &err), HEV_OK);
    assert_int_equal(rec->n, prof->n + 1);
}

/* Coulomb count of the profile (Eq. 3.43, eta = 1): every SOC step is 10 %,
** the pulse pair is charge-neutral, phases have the stated durations. */
static void profile_soc_steps_are_ten_percent(void **state)
{
    (void)state;
    hev_hppc_def hd = hev_hppc_def_default();
    hev_hppc_profile p;
    hev_error err;
    assert_int_equal(hev_hppc_profile_make(&hd, 0.1, &p, &err), HEV_OK);
    assert_int_equal(p.n_levels, 11);
    /* 60 s + 11 x (10 + 40 + 10 + 40 s) + 10 x (360 s + 3600 s) at 0.1 s */
    assert_int_equal(p.n, 600 + 11 * 1000 + 10 * (3600 + 36000));
    double q = 0; /* A*s */
    int long_rest_ends = 0;
    int n_dis = 0, n_chg = 0;
    for (int k = 0; k < p.n; ++k) {
        assert_close(p.t[k], k * 0.1, 1e-9);
        q += p.current[k] * p.dt;
        n_dis += p.phase[k] == HEV_HPPC_DIS_PULSE;
        n_chg += p.phase[k] == HEV_HPPC_CHG_PULSE;
        if (p.phase[k] == HEV_HPPC_DIS_PULSE)
            assert_close(p.current[k], -5 * 4.4, 1e-12);
        if (p.phase[k] == HEV_HPPC_CHG_PULSE)
            assert_close(p.current[k], 5 * 4.4, 1e-12);
        bool end_long = p.phase[k] == HEV_HPPC_LONG_REST &&
                        (k + 1 == p.n || p.phase[k + 1] != HEV_HPPC_LONG_REST);
        if (end_long) {
            ++long_rest_ends;
            double soc = 1.0 + q / (3600.0 * 4.4);
            assert_close(soc, 1.0 - 0.1 * long_rest_ends, 1e-12);
            assert_int_equal(p.level[k], long_rest_ends);
        }
    }
    assert_int_equal(long_rest_ends, 10);
    assert_int_equal(n_dis, 11 * 100);
    assert_int_equal(n_chg, 11 * 100);
    /* after the last level's pulses the pack is at 0 % exactly */
    assert_close(1.0 + q / (3600.0 * 4.4), 0.0, 1e-12);
    assert_close(p.step_current, 4.4, 1e-12); /* 1C, pulses are charge-neutral */
    hev_hppc_profile_free(&p);
}

/* V at the end of each long rest (and of the initial rest) is Table 3.3's
** V_oc: after 1 h the RC voltage is below e^(-3600/62.5) of its start
** (largest tau = 0.8488 Ohm x 73.6 F = 62.5 s), so 1e-9 V is generous. */
static void ocv_at_rest_ends_is_table_voc(void **state)
{
    (void)state;
    hev_battery_def *def = malloc(sizeof *def);
    *def = hev_battery_def_default();
    hev_hppc_def hd = hev_hppc_def_default();
    hev_hppc_profile p;
    hev_hppc_record r;
    simulate(def, &hd, 0.1, &p, &r);
    int level = 10; /* SOC 100 % is index 10 of the table */
    for (int k = 0; k < p.n; ++k) {
        bool rest = p.phase[k] == HEV_HPPC_INITIAL_REST || p.phase[k] == HEV_HPPC_LONG_REST;
        bool end = rest && (p.phase[k + 1] != p.phase[k]);
        if (end) {
            assert_close(r.voltage[k + 1], T33[0][level], 1e-9);
            --level;
        }
    }
    assert_int_equal(level, -1);
    hev_hppc_profile_free(&p);
    hev_hppc_record_free(&r);
    free(def);
}

/* The fit recovers a, b, tau of an exact exponential. */
static void exp_fit_recovers_closed_form(void **state)
{
    (void)state;
    double s[200], y[200];
    for (int j = 0; j < 200; ++j) {
        s[j] = 0.05 * (j + 1);
        y[j] = -3.25 + 1.75 * exp(-s[j] / 4.2);
    }
    double a, b, tau, rms;
    assert_int_equal(hev_hppc_fit_exp(s, y, 200, 0.01, 1e4, &a, &b, &tau, &rms), HEV_OK);
    assert_rel(tau, 4.2, 1e-8);
    assert_rel(a, -3.25, 1e-8);
    assert_rel(b, 1.75, 1e-8);
    assert_true(rms < 1e-9);
    /* a straight line has no time constant inside the bounds */
    for (int j = 0; j < 200; ++j)
        y[j] = 1.0 + 0.1 * s[j];
    assert_int_not_equal(hev_hppc_fit_exp(s, y, 200, 0.01, 100.0, &a, &b, &tau, &rms), HEV_OK);
}

static void set_const(hev_table2d *t, double v)
{
    hev_table2d_constant(t, v);
}

/* A pack whose parameters do not depend on SOC: every pulse is an exact
** single exponential, so the direct fits alone recover it to round-off. */
static void flat_pack_recovered_exactly(void **state)
{
    (void)state;
    hev_battery_def *def = malloc(sizeof *def);
    *def = hev_battery_def_default();
    def->n_series = 1;
    def->v_cell_max = 1000.0;
    def->v_cell_min = 0.0;
    set_const(&def->v_oc_chg, 150.0);
    set_const(&def->v_oc_dis, 150.0);
    set_const(&def->r_ohm_chg, 0.05);
    set_const(&def->r_ohm_dis, 0.07);
    set_const(&def->r_dyn_chg, 0.2);
    set_const(&def->r_dyn_dis, 0.3);
    set_const(&def->c_dyn_chg, 200.0);
    set_const(&def->c_dyn_dis, 100.0);
    const double want[7] = {150.0, 0.05, 0.07, 0.2, 0.3, 200.0, 100.0};
    hev_hppc_def hd = hev_hppc_def_default();
    hd.long_rest = 1200.0; /* tau <= 40 s: 30 tau */
    hev_hppc_profile p;
    hev_hppc_record r;
    simulate(def, &hd, 0.1, &p, &r);
    hev_hppc_ident_opts o = hev_hppc_ident_opts_default(4.4);
    o.refine_iter = 0;
    hev_hppc_result *res = malloc(sizeof *res);
    hev_error err;
    assert_int_equal(hev_hppc_identify(&r, &o, res, &err), HEV_OK);
    assert_int_equal(res->n, 11);
    for (int i = 0; i < res->n; ++i) {
        double v[7];
        point_values(&res->p[i], v);
        assert_close(res->p[i].soc, 0.1 * i, 1e-12);
        for (int k = 0; k < 7; ++k)
            assert_rel(v[k], want[k], 1e-6);
    }
    hev_hppc_profile_free(&p);
    hev_hppc_record_free(&r);
    free(res);
    free(def);
}

/* Checks every identified point against Table 3.3 within rel; returns the
** worst relative error. */
static double compare_t33(const hev_hppc_result *res, double rel)
{
    assert_int_equal(res->n, 11);
    double worst = 0;
    for (int i = 0; i < 11; ++i) {
        double v[7];
        point_values(&res->p[i], v);
        assert_close(res->p[i].soc, 0.1 * i, 1e-9);
        for (int k = 0; k < 7; ++k) {
            double e = fabs(v[k] - T33[k][i]) / T33[k][i];
            if (e > worst)
                worst = e;
            if (!(e <= rel))
                fail_msg("%s at SOC %d %%: identified %.6g, Table 3.3 %.6g (rel err %.3g > %.3g)",
                         T33_NAMES[k], 10 * i, v[k], T33[k][i], e, rel);
        }
    }
    return worst;
}

/*
** Acceptance: the Table 3.3 pack identified from its own simulated HPPC
** record (default test: 5C 10-s pulses, 40-s rests, 1C steps, 1-h rests,
** dt = 0.1 s) recovers every parameter within 2 %, also after writing the
** table as a battery file and loading it back.
*/
static void table33_recovered_within_2pct(void **state)
{
    (void)state;
    hev_battery_def *def = malloc(sizeof *def);
    *def = hev_battery_def_default();
    hev_hppc_def hd = hev_hppc_def_default();
    hev_hppc_profile p;
    hev_hppc_record r;
    simulate(def, &hd, 0.1, &p, &r);
    hev_hppc_ident_opts o = hev_hppc_ident_opts_default(4.4);
    hev_hppc_result *res = malloc(sizeof *res);
    hev_error err;
    assert_int_equal(hev_hppc_identify(&r, &o, res, &err), HEV_OK);
    double worst = compare_t33(res, 0.02);
    print_message("Table 3.3 from its HPPC record: worst relative error %.3g after %d "
                  "drift-correction iterations\n", worst, res->refine_done);
    assert_true(worst < 1e-5); /* what the method achieves; 2 % is the requirement */

    /* write -> load -> same numbers (pack level: cell value x 40) */
    char path[1024];
    hev_test_write("hppc_t33.yaml", "", path, sizeof path);
    FILE *f = fopen(path, "w");
    hev_hppc_yaml_opts yo = hev_hppc_yaml_opts_default();
    yo.n_series = 40;
    assert_int_equal(hev_hppc_write_battery_yaml(res, &yo, f, &err), HEV_OK);
    fclose(f);
    hev_battery_def *back = malloc(sizeof *back);
    hev_error_clear(&err);
    hev_status s = hev_battery_def_load(path, back, &err);
    if (s != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("reload: %s", buf);
    }
    assert_int_equal(back->n_series, 40);
    for (int i = 0; i < 11; ++i) {
        hev_battery_params pc, pd;
        hev_battery_params_at(back, 0.1 * i, back->t_coolant, true, &pc);
        hev_battery_params_at(back, 0.1 * i, back->t_coolant, false, &pd);
        const double v[7] = {pc.v_oc, pc.r_ohm, pd.r_ohm, pc.r_dyn, pd.r_dyn, pc.c_dyn, pd.c_dyn};
        for (int k = 0; k < 7; ++k)
            assert_rel(v[k], T33[k][i], 0.02);
    }
    free(back);
    hev_hppc_profile_free(&p);
    hev_hppc_record_free(&r);
    free(res);
    free(def);
}

/*
** The direct fits alone are biased by the SOC drift within a pulse (the
** parameters are interpolated in SOC); the bias shrinks with the drift:
** with 0.2C pulses (0.056 % SOC per pulse) it is below 1 %, and at 5C
** (1.39 % SOC) above 2 % - which is why the drift correction exists.
*/
static void direct_fit_bias_scales_with_drift(void **state)
{
    (void)state;
    hev_battery_def *def = malloc(sizeof *def);
    *def = hev_battery_def_default();
    hev_hppc_result *res = malloc(sizeof *res);
    double worst[2];
    const double rate[2] = {0.2, 5.0};
    for (int c = 0; c < 2; ++c) {
        hev_hppc_def hd = hev_hppc_def_default();
        hd.dis_c_rate = hd.chg_c_rate = rate[c];
        hev_hppc_profile p;
        hev_hppc_record r;
        simulate(def, &hd, 0.1, &p, &r);
        hev_hppc_ident_opts o = hev_hppc_ident_opts_default(4.4);
        o.refine_iter = 0;
        o.rest_current = 0.001; /* the 0.2C pulse is 0.88 A */
        hev_error err;
        assert_int_equal(hev_hppc_identify(&r, &o, res, &err), HEV_OK);
        worst[c] = compare_t33(res, 1.0);
        hev_hppc_profile_free(&p);
        hev_hppc_record_free(&r);
    }
    assert_true(worst[0] < 0.01);
    assert_true(worst[1] > 0.02);
    /* roughly linear in the drift: 25x the rate, > 10x the error */
    assert_true(worst[1] > 10 * worst[0]);
    free(res);
    free(def);
}

static void expect_csv_error(const char *name, const char *text, const char *want)
{
    char path[1024];
    hev_test_write(name, text, path, sizeof path);
    hev_hppc_record r;
    hev_error err;
    hev_error_clear(&err);
    assert_int_not_equal(hev_hppc_record_load(path, &r, &err), HEV_OK);
    char buf[1600], full[1700];
    hev_error_format(&err, buf, sizeof buf);
    snprintf(full, sizeof full, "%s%s", path, want);
    if (strcmp(buf, full) != 0)
        fail_msg("error '%s', expected '%s'", buf, full);
}

static void bad_csv_rejected_with_location(void **state)
{
    (void)state;
    expect_csv_error("bad1.csv", "time_s,current_a,volt\n0,0,3.7\n",
                     ":1:18: voltage_v: header column 3 must be 'voltage_v', found 'volt'");
    expect_csv_error("bad2.csv", "time_s,current_a,voltage_v\n0,0,3.7\n1, -2.0, 3.6x\n",
                     ":3:10: voltage_v: '3.6x' is not a finite number");
    expect_csv_error("bad3.csv", "time_s,current_a,voltage_v\n0,0,3.7\n1,0,3.7\n1,0,3.7\n",
                     ":4:1: time_s: time must increase strictly (1 after 1)");
    expect_csv_error("bad4.csv", "time_s,current_a,voltage_v\n0,0,3.7\n1,0\n",
                     ":3:1: expected 3 comma-separated columns (time_s,current_a,voltage_v), "
                     "found 2");
    expect_csv_error("bad5.csv", "# comment\n\ntime_s,current_a,voltage_v\n0,,3.7\n1,0,3.7\n",
                     ":4:3: current_a: '' is not a finite number");
    expect_csv_error("bad6.csv", "time_s,current_a,voltage_v\n0,0,3.7\n",
                     ":2:1: a record needs at least 2 rows, found 1");
}

/* Written records load back to the printed precision. */
static void csv_round_trip(void **state)
{
    (void)state;
    double t[3] = {0, 0.5, 1.0}, i[3] = {0, -22.0, 22.0}, v[3] = {162.08, 158.123456789, 163};
    hev_hppc_record r = {3, t, i, v};
    char path[1024];
    hev_test_write("rt.csv", "", path, sizeof path);
    FILE *f = fopen(path, "w");
    assert_int_equal(hev_hppc_record_write(&r, f), HEV_OK);
    fclose(f);
    hev_hppc_record b;
    hev_error err;
    assert_int_equal(hev_hppc_record_load(path, &b, &err), HEV_OK);
    assert_int_equal(b.n, 3);
    for (int k = 0; k < 3; ++k) {
        assert_close(b.t[k], t[k], 1e-12);
        assert_close(b.current[k], i[k], 1e-12);
        assert_close(b.voltage[k], v[k], 1e-9);
    }
    hev_hppc_record_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(profile_soc_steps_are_ten_percent),
        cmocka_unit_test(ocv_at_rest_ends_is_table_voc),
        cmocka_unit_test(exp_fit_recovers_closed_form),
        cmocka_unit_test(flat_pack_recovered_exactly),
        cmocka_unit_test(table33_recovered_within_2pct),
        cmocka_unit_test(direct_fit_bias_scales_with_drift),
        cmocka_unit_test(bad_csv_rejected_with_location),
        cmocka_unit_test(csv_round_trip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
