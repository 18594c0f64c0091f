/* test_fastsim.c - `hevsim import fastsim` and --ems fastsim (docs/fastsim.md):
** every row of ../shared/reference-vehicles/fastsim_hev_params.csv (read in
** place) imports, loads and runs UDDS, HWFET and US06 with every strategy its
** architecture supports, the audit closing; the imported 2016 Prius (row 36)
** with FASTSim's control and charge balance lands within +-2 % of FASTSim
** 2.0.22's published figures; the FASTSim defaults and mappings hold. */
#include "hev_sim_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hevsim/cycle.h"
#include "hevsim/ems.h"
#include "hevsim/fastsim.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"
#include "hevsim/check.h"
#include "hevsim/units.h"
#include "hevsim/engine.h"
#include "hevsim/motor.h"
#include "io/fastsim.h"

#define KWH_PER_GAL 33.7 /* FASTSim's and EPA's gasoline-gallon equivalent */
#define M_PER_MI 1609.344

typedef struct written {
    int n;
    char path[16][1100];
} written;

static void on_file(const char *path, const char *name, void *ctx)
{
    (void)name;
    written *w = ctx;
    if (w->n < 16)
        snprintf(w->path[w->n++], sizeof w->path[0], "%s", path);
}

static const char *tmp_dir(const char *leaf)
{
    static char d[1024];
    const char *base = getenv("HEV_TEST_TMP");
    snprintf(d, sizeof d, "%s/%s", base ? base : "/tmp", leaf);
    mkdir(base ? base : "/tmp", 0777);
    mkdir(d, 0777);
    return d;
}

static const char *db_csv(void)
{
    static char p[4096];
    snprintf(p, sizeof p, "%s/reference-vehicles/fastsim_hev_params.csv", hev_shared_dir());
    return p;
}

/* mpgge = miles / (fuel energy in kWh / 33.7) */
static double mpgge(const hev_results *r)
{
    return (r->distance_m / M_PER_MI) / (r->audit.fuel_j / 3.6e6 / KWH_PER_GAL);
}

static hev_vehicle *load_path(const char *path)
{
    return hev_test_vehicle(path);
}

/* FASTSim 2.0.22, 2016 Toyota Prius Two (selection 36), charge-balanced by its
** own iteration (the reference): UDDS 71.43, HWFET 72.39, US06 50.49. */
static void prius_matches_fastsim(void **state)
{
    (void)state;
    written w = {0};
    hev_error err;
    assert_int_equal(hev_fastsim_import(db_csv(), 36, tmp_dir("fastsim_prius"), on_file, &w,
                                        &err),
                     HEV_OK);
    assert_int_equal(w.n, 1);
    hev_vehicle *v = load_path(w.path[0]);
    assert_int_equal(v->arch, HEV_ARCH_IDEAL_PARALLEL);
    const char *cyc[3] = {"udds", "hwfet", "us06"};
    const double ref[3] = {71.43, 72.39, 50.49};
    for (int i = 0; i < 3; ++i) {
        hev_cycle c;
        hev_test_cycle(cyc[i], &c);
        hev_sim_options o = hev_sim_options_default();
        o.ems = "fastsim";
        hev_fastsim_balanced b;
        assert_int_equal(hev_fastsim_balance(v, &c, &o, &b, &err), HEV_OK);
        const double m = mpgge(&b.results);
        print_message("prius %s: %.2f mpgge (FASTSim %.2f, %+.2f %%), %d runs, ratio %.4f, "
                      "SOC %.4f -> %.4f\n",
                      cyc[i], m, ref[i], 100.0 * (m / ref[i] - 1.0), b.runs, b.ess_to_fuel,
                      b.results.soc_initial, b.results.soc_final);
        assert_true(b.converged);
        assert_true(fabs(m / ref[i] - 1.0) <= 0.02);
        assert_true(fabs(b.results.audit.residual_rel) < 1e-6);
        /* `hevsim run --ems fastsim` (hev_sim_balance) reports that same run */
        hev_results r;
        assert_int_equal(hev_simulate(v, &c, &o, &r, &err), HEV_OK);
        assert_int_equal(r.soc_correction, HEV_SOCCOR_ITERATED);
        assert_true(r.fuel_l_per_100km_soc_corrected == b.results.fuel_l_per_100km);
        /* a caller's run from another SOC than the middle is not taken as
        ** the first iteration: the same balance as without it */
        hev_sim *sim = NULL;
        o.soc_initial = 0.3;
        assert_int_equal(hev_sim_create(v, &c, &o, &sim, &err), HEV_OK);
        hev_results r3;
        assert_int_equal(hev_sim_run(sim, &r3, &err), HEV_OK);
        hev_fastsim_balanced b3;
        assert_int_equal(hev_sim_fastsim_balance(sim, v, &r3, &b3, &err), HEV_OK);
        assert_true(b3.results.fuel_l_per_100km == b.results.fuel_l_per_100km);
        assert_int_equal(b3.runs, b.runs);
        hev_sim_free(sim);
        hev_cycle_free(&c);
    }
    /* forward (PI driver, 0.1 s): the coupling slips at launch like a launch
    ** device, so the car follows UDDS; the audit (with that slip) closes */
    hev_cycle c;
    hev_test_cycle("udds", &c);
    const char *fw[2] = {"fastsim", "rule"};
    for (int i = 0; i < 2; ++i) {
        hev_sim_options o = hev_sim_options_default();
        o.ems = fw[i];
        o.mode = HEV_SIM_FORWARD;
        o.dt = 0.1;
        o.soc_balance = false;
        hev_results r;
        assert_int_equal(hev_simulate(v, &c, &o, &r, &err), HEV_OK);
        assert_false(r.trace_miss);
        assert_true(r.fuel_kg > 0.0);
        assert_true(fabs(r.audit.residual_rel) < 1e-6);
    }
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

/* Every row: import, load (the check's reader), run the three cycles with
** every strategy the architecture supports; the audit closes, no NaN, the
** SOC stays in the window. */
static void every_row_runs(void **state)
{
    (void)state;
    written w = {0};
    hev_error err;
    assert_int_equal(hev_fastsim_import(db_csv(), -1, tmp_dir("fastsim_all"), on_file, &w, &err),
                     HEV_OK);
    assert_int_equal(w.n, 9);
    const char *cyc[3] = {"udds", "hwfet", "us06"};
    hev_cycle c[3];
    for (int i = 0; i < 3; ++i)
        hev_test_cycle(cyc[i], &c[i]);
    int runs = 0;
    for (int k = 0; k < w.n; ++k) {
        hev_vehicle *v = load_path(w.path[k]);
        assert_true(hev_check_file(w.path[k], &err) == HEV_OK);
        for (int s = 0; hev_ems_at(s); ++s) {
            const hev_ems_strategy *st = hev_ems_at(s);
            if (!(st->archs & (1u << v->arch)))
                continue;
            for (int i = 0; i < 3; ++i) {
                if (!strcmp(st->name, "dp") && i != 0)
                    continue; /* DP solves the whole cycle first: UDDS only, for time */
                hev_sim_options o = hev_sim_options_default();
                o.ems = st->name;
                o.soc_balance = false;
                hev_results r;
                hev_status rc = hev_simulate(v, &c[i], &o, &r, &err);
                if (rc != HEV_OK)
                    fail_msg("%s %s %s: %s", w.path[k], st->name, cyc[i], err.message);
                assert_true(isfinite(r.fuel_kg) && r.fuel_kg > 0.0);
                assert_true(fabs(r.audit.residual_rel) < 1e-6);
                assert_true(r.soc_min >= v->soc_min - 1e-9 && r.soc_max <= v->soc_max + 1e-9);
                ++runs;
            }
        }
        hev_vehicle_free(v);
    }
    print_message("%d runs\n", runs);
    for (int i = 0; i < 3; ++i)
        hev_cycle_free(&c[i]);
}

/*
** A start the energy manager wants while traction holds the store at its
** limit (the Mirai's small store on UDDS) is cranked at once: the crank's
** draw is kept from traction, and the drive gives way for it. The crank at
** full torque (at least Example 3.1's 50 N*m, docs/dynamic.md) of the fuel
** cell's placeholder shaft, its inertia and the generator's reflected one,
** to the firing speed takes J w_fire / 50 N*m with no drag (the fuel cell
** has none); each start must crank within twice that plus a step. (Before,
** the crank took what traction left and waited: 3.4 s a start.)
*/
static void fuel_cell_starts_under_load(void **state)
{
    (void)state;
    written w = {0};
    hev_error err;
    assert_int_equal(hev_fastsim_import(db_csv(), 24, tmp_dir("fastsim_fc_dyn"), on_file, &w,
                                        &err),
                     HEV_OK);
    hev_vehicle *v = load_path(w.path[0]);
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_results r;
    hev_sim_free(hev_test_sim(v, &c, HEV_SIM_DYNAMIC, 0.01, &r));
    assert_true(r.engine_starts >= 1);
    const double j = v->engine.inertia + v->gen_ratio * v->gen_ratio * v->generator.inertia;
    const double t_crank = j * v->engine.w_fire / 50.0;
    const double per_start = r.engine_state_s[HEV_ENGINE_CRANKING] / r.engine_starts;
    if (!(per_start <= 2.0 * t_crank + 0.01))
        fail_msg("%.3f s cranking per start, the crank at full torque %.3f s", per_start, t_crank);
    assert_true(r.audit.residual_rel <= HEV_AUDIT_TOL);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

/* The fuel-cell rows: hydrogen (no CO2, CO, HC, NOx or PM), and their "mpgge" in gasoline
** gallons equals the hydrogen mass times its LHV over 33.7 kWh. */
static void fuel_cell_is_hydrogen(void **state)
{
    (void)state;
    written w = {0};
    hev_error err;
    assert_int_equal(hev_fastsim_import(db_csv(), 24, tmp_dir("fastsim_fc"), on_file, &w, &err),
                     HEV_OK);
    hev_vehicle *v = load_path(w.path[0]);
    assert_int_equal(v->arch, HEV_ARCH_SERIES);
    assert_string_equal(v->engine.fuel.name, "hydrogen");
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_sim_options o = hev_sim_options_default();
    hev_results r;
    assert_int_equal(hev_simulate(v, &c, &o, &r, &err), HEV_OK);
    assert_true(r.fuel_kg > 0.0);
    assert_true(r.co2_g_per_km == 0.0);
    for (int k = HEV_SPECIES_CO; k < HEV_SPECIES_COUNT; ++k) /* water only */
        assert_true(r.emis_g_per_km[k] == 0.0);
    const double gge = r.fuel_kg * 120.0e6 / 3.6e6 / KWH_PER_GAL;
    assert_close(gge, r.audit.fuel_j / 3.6e6 / KWH_PER_GAL, 1e-9 * gge);
    hev_cycle_free(&c);
    hev_vehicle_free(v);
}

/* The written engine's fuel at each fc_pwr_out_perc point is P / (eff * LHV):
** Prius row 36, fc_max_kw 71, efficiency 0.38 at 14 % (the row's map). */
static void engine_curve_is_fastsim(void **state)
{
    (void)state;
    written w = {0};
    hev_error err;
    assert_int_equal(hev_fastsim_import(db_csv(), 36, tmp_dir("fastsim_eng"), on_file, &w, &err),
                     HEV_OK);
    hev_vehicle *v = load_path(w.path[0]);
    const double p = 0.14 * 71e3, we = 3000.0 * HEV_PI / 30.0;
    double g[HEV_SPECIES_COUNT];
    hev_engine_emission_rates_lam(&v->engine, p / we, we, v->lambda_hot, g);
    const double eff = p / (g[HEV_SPECIES_FUEL] * 1e-3 * v->engine.fuel.lhv);
    assert_close(eff, 0.38, 1e-9);
    /* ... and the same at another speed: FASTSim has no engine speed */
    const double w2 = 5000.0 * HEV_PI / 30.0;
    hev_engine_emission_rates_lam(&v->engine, p / w2, w2, v->lambda_hot, g);
    assert_close(p / (g[HEV_SPECIES_FUEL] * 1e-3 * v->engine.fuel.lhv), 0.38, 1e-9);
    /* the motor at its ideal_parallel speed: the row's 0.94 at 40 % of 53 kW */
    const double wm = 0.5 * v->motor.max_speed, pm = 0.40 * 53e3;
    assert_close(pm / hev_motor_drive_power(&v->motor, pm / wm, wm), 0.94, 1e-6);
    /* FASTSim's mass: veh_override_kg 1635 */
    assert_close(v->body.mass, 1635.0, 1e-9);
    hev_vehicle_free(v);
}

/* A blank mc_eff_map takes FASTSim's blend: RAV4 (row 63) mc_max_kw 128 >= 75,
** so the large-motor curve + (0.95 - 0.94): 0.95 at 40 %. */
static void blank_cells_take_defaults(void **state)
{
    (void)state;
    written w = {0};
    hev_error err;
    assert_int_equal(hev_fastsim_import(db_csv(), 63, tmp_dir("fastsim_rav4"), on_file, &w, &err),
                     HEV_OK);
    hev_vehicle *v = load_path(w.path[0]);
    const double wm = 0.5 * v->motor.max_speed, pm = 0.40 * 128e3;
    assert_close(pm / hev_motor_drive_power(&v->motor, pm / wm, wm), 0.95, 1e-6);
    /* fc_eff_map blank, fc_eff_type Atkinson: FASTSim's 0.40 at 14 % */
    const double p = 0.14 * 131.2431775e3, we = 3000.0 * HEV_PI / 30.0;
    double g[HEV_SPECIES_COUNT];
    hev_engine_emission_rates_lam(&v->engine, p / we, we, v->lambda_hot, g);
    assert_close(p / (g[HEV_SPECIES_FUEL] * 1e-3 * v->engine.fuel.lhv), 0.40, 1e-9);
    hev_vehicle_free(v);
}

/* Text of a file (malloc'ed), NULL when it cannot be read. */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *b = calloc(1, 1 << 20);
    size_t n = b ? fread(b, 1, (1 << 20) - 1, f) : 0;
    (void)n;
    fclose(f);
    return b;
}

/* Writes row as FASTSim 2 YAML at path, the keys of ovr (pairs, NULL-ended)
** given other values; lists as FASTSim 2 writes them (ndarray: v, dim, data). */
static void write_yaml(const hev_fs_vehicle *row, const char *path, const char *const *ovr)
{
    FILE *fy = fopen(path, "w");
    assert_non_null(fy);
    for (int i = 0; i < row->nval; ++i) {
        const hev_fs_value *x = &row->val[i];
        const char *text = x->text;
        for (int k = 0; ovr && ovr[k]; k += 2)
            if (!strcmp(ovr[k], x->key))
                text = ovr[k + 1];
        if (!text[0])
            continue;
        const char *key = !strcmp(x->key, "Scenario name") ? "scenario_name" : x->key;
        char *end;
        (void)strtod(text, &end);
        if (text[0] == '[') {
            int n = 1;
            for (const char *p = text; *p; ++p)
                n += *p == ',';
            fprintf(fy, "%s:\n  v: 1\n  dim:\n  - %d\n  data:\n", key, n);
            for (const char *p = text + 1; *p && *p != ']';) {
                double val = strtod(p, &end);
                if (end == p)
                    break;
                fprintf(fy, "  - %.17g\n", val);
                p = *end == ',' ? end + 1 : end;
                while (*p == ' ')
                    ++p;
            }
        } else if (*end == '\0' && end != text)
            fprintf(fy, "%s: %s\n", key, text);
        else
            fprintf(fy, "%s: \"%s\"\n", key, text);
    }
    fclose(fy);
}

/* The file without its `input:` line (where it came from). */
static void drop_input_line(char *t)
{
    char *p = strstr(t, "\n  input: ");
    if (!p)
        return;
    char *e = strchr(p + 1, '\n');
    memmove(p, e, strlen(e) + 1);
}

/* Row 36 written in FASTSim's single-vehicle CSV layout and as FASTSim 2
** YAML (from the row as read) imports to the same vehicle file as the
** database row, apart from the input's name. */
static void three_formats_agree(void **state)
{
    (void)state;
    hev_fs_file db;
    hev_error err;
    assert_int_equal(hev_fs_read(db_csv(), &db, &err), HEV_OK);
    const hev_fs_vehicle *row = NULL;
    for (int i = 0; i < db.n; ++i) {
        const hev_fs_value *sel = hev_fs_get(&db.veh[i], "selection");
        if (sel && !strcmp(sel->text, "36"))
            row = &db.veh[i];
    }
    assert_non_null(row);
    const char *dir = tmp_dir("fastsim_formats");
    char pcsv[1200], pyaml[1200];
    snprintf(pcsv, sizeof pcsv, "%s/prius_vehicle.csv", dir);
    snprintf(pyaml, sizeof pyaml, "%s/prius_vehicle.yaml", dir);
    FILE *fc = fopen(pcsv, "w");
    assert_non_null(fc);
    fprintf(fc, ",Param Name,Param Value,Param Source / Comments\n");
    for (int i = 0; i < row->nval; ++i) {
        const hev_fs_value *x = &row->val[i];
        fprintf(fc, "%s,%s,\"%s\",\n", i == 0 ? "Category" : "", x->key, x->text);
    }
    fclose(fc);
    write_yaml(row, pyaml, NULL);
    written a = {0}, b = {0}, c = {0};
    const char *outs[3] = {"fastsim_fmt_db", "fastsim_fmt_csv", "fastsim_fmt_yaml"};
    assert_int_equal(hev_fastsim_import(db_csv(), 36, tmp_dir(outs[0]), on_file, &a, &err), HEV_OK);
    assert_int_equal(hev_fastsim_import(pcsv, -1, tmp_dir(outs[1]), on_file, &b, &err), HEV_OK);
    if (hev_fastsim_import(pyaml, -1, tmp_dir(outs[2]), on_file, &c, &err) != HEV_OK)
        fail_msg("%s:%d:%d: %s: %s", err.file, err.line, err.column, err.key, err.message);
    char *ta = slurp(a.path[0]), *tb = slurp(b.path[0]), *tc = slurp(c.path[0]);
    assert_non_null(ta);
    assert_non_null(tb);
    assert_non_null(tc);
    drop_input_line(ta);
    drop_input_line(tb);
    drop_input_line(tc);
    assert_string_equal(ta, tb);
    assert_string_equal(ta, tc);
    free(ta);
    free(tb);
    free(tc);
    hev_fs_file_free(&db);
}

/* The Prius row as a conventional car and as a BEV (a 30 kWh pack): they
** import, run UDDS and obey the first law against the road's needs. */
static void conv_and_bev_rows(void **state)
{
    (void)state;
    hev_fs_file db;
    hev_error err;
    assert_int_equal(hev_fs_read(db_csv(), &db, &err), HEV_OK);
    const hev_fs_vehicle *row = NULL;
    for (int i = 0; i < db.n; ++i) {
        const hev_fs_value *sel = hev_fs_get(&db.veh[i], "selection");
        if (sel && !strcmp(sel->text, "36"))
            row = &db.veh[i];
    }
    assert_non_null(row);
    const char *dir = tmp_dir("fastsim_types");
    char pc[1200], pb[1200];
    snprintf(pc, sizeof pc, "%s/conv.yaml", dir);
    snprintf(pb, sizeof pb, "%s/bev.yaml", dir);
    const char *const oc[] = {"veh_pt_type", "Conv", "alt_eff", "0.5", NULL};
    const char *const ob[] = {"veh_pt_type", "BEV", "ess_max_kwh", "30", "ess_max_kw", "100", NULL};
    write_yaml(row, pc, oc);
    write_yaml(row, pb, ob);
    written wc = {0}, wb = {0};
    assert_int_equal(hev_fastsim_import(pc, -1, tmp_dir("fastsim_conv"), on_file, &wc, &err),
                     HEV_OK);
    assert_int_equal(hev_fastsim_import(pb, -1, tmp_dir("fastsim_bev"), on_file, &wb, &err),
                     HEV_OK);
    hev_vehicle *vc = load_path(wc.path[0]), *vb = load_path(wb.path[0]);
    assert_int_equal(vc->arch, HEV_ARCH_IDEAL_PARALLEL);
    assert_false(vc->has_motor || vc->has_store);
    assert_int_equal(vb->arch, HEV_ARCH_BEV);
    hev_cycle c;
    hev_test_cycle("udds", &c);
    hev_sim_options o = hev_sim_options_default();
    hev_results rc, rb;
    assert_int_equal(hev_simulate(vc, &c, &o, &rc, &err), HEV_OK);
    assert_int_equal(hev_simulate(vb, &c, &o, &rb, &err), HEV_OK);
    const double road_c = rc.audit.aero_j + rc.audit.rolling_j;
    /* the engine's best is 38 %; it drives the road loads and the alternator
    ** (1.05 kW of accessories at 0.5) all along */
    assert_true(rc.audit.fuel_j * 0.38 >= road_c + 1.05e3 / 0.5 * rc.duration_s);
    assert_true(fabs(rc.audit.residual_rel) < 1e-6);
    assert_true(rb.fuel_kg == 0.0);
    assert_true(rb.audit.store_j >= rb.audit.aero_j + rb.audit.rolling_j - rb.audit.kinetic_j);
    assert_true(fabs(rb.audit.residual_rel) < 1e-6);
    /* a conventional car of the same body burns more than the hybrid's
    ** charge-balanced 70-odd mpgge: below 60 */
    assert_true(mpgge(&rc) < 60.0);
    print_message("conv %.1f mpgge, bev %.1f Wh/km\n", mpgge(&rc),
                  rb.audit.store_j / 3.6e3 / (rb.distance_m / 1e3));
    hev_cycle_free(&c);
    hev_vehicle_free(vc);
    hev_vehicle_free(vb);
    hev_fs_file_free(&db);
}

/* Errors name the file, line, column and key. */
static void errors_are_located(void **state)
{
    (void)state;
    const char *dir = tmp_dir("fastsim_err");
    char p[1200];
    snprintf(p, sizeof p, "%s/bad.csv", dir);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fprintf(f, "selection,Scenario name,veh_pt_type,drag_coef\n1,car,HEV,abc\n");
    fclose(f);
    hev_error err;
    assert_int_equal(hev_fastsim_import(p, -1, dir, NULL, NULL, &err), HEV_ERR_VALUE);
    assert_int_equal(err.line, 2);
    assert_int_equal(err.column, 11);
    assert_string_equal(err.key, "drag_coef");
    f = fopen(p, "w");
    fprintf(f, "selection,Scenario name,veh_pt_type\n1,\"car, red,HEV\n");
    fclose(f);
    assert_int_equal(hev_fastsim_import(p, -1, dir, NULL, NULL, &err), HEV_ERR_PARSE);
    assert_int_equal(err.line, 2);
    assert_int_equal(err.column, 3);
    snprintf(p, sizeof p, "%s/bad.yaml", dir);
    f = fopen(p, "w");
    fprintf(f, "scenario_name: car\nveh_pt_type: HEV\ndrag_coef: [1, 2]\n");
    fclose(f);
    assert_int_equal(hev_fastsim_import(p, -1, dir, NULL, NULL, &err), HEV_ERR_VALUE);
    assert_int_equal(err.line, 3);
    assert_string_equal(err.key, "drag_coef");
}

/*
** A database CSV of many rows: each row's vehicle keeps its own values and
** line in the file's order (the vehicles' array grows by doubling; it grew
** by one vehicle, about 93 kB, per row, and a fuzzed file of 1 800 rows took
** minutes to read), and one row beyond HEV_FS_MAX_VEHICLES is refused at
** that row, located.
*/
static void many_rows(void **state)
{
    (void)state;
    const int n = HEV_FS_MAX_VEHICLES;
    const size_t cap = 64 + (size_t)(n + 1) * 32;
    char *text = malloc(cap);
    assert_non_null(text);
    size_t len = (size_t)snprintf(text, cap, "selection,Scenario name\n");
    for (int i = 1; i <= n; ++i)
        len += (size_t)snprintf(text + len, cap - len, "%d,car %d\n", i, i);
    const size_t len_max = len;
    len += (size_t)snprintf(text + len, cap - len, "%d,car %d\n", n + 1, n + 1);
    hev_fs_file f;
    hev_error err;
    assert_int_equal(hev_fs_parse("many.csv", text, len_max, false, &f, &err), HEV_OK);
    assert_int_equal(f.n, n);
    for (int i = 0; i < n; ++i) {
        const hev_fs_value *v = hev_fs_get(&f.veh[i], "selection");
        assert_non_null(v);
        assert_int_equal(atoi(v->text), i + 1);
        assert_int_equal(f.veh[i].line, i + 2);
    }
    hev_fs_file_free(&f);
    assert_int_equal(hev_fs_parse("many.csv", text, len, false, &f, &err), HEV_ERR_PARSE);
    assert_int_equal(err.line, n + 2);
    assert_non_null(strstr(err.message, "vehicles (rows)"));
    assert_null(f.veh);
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(errors_are_located),
        cmocka_unit_test(many_rows),
        cmocka_unit_test(three_formats_agree),
        cmocka_unit_test(conv_and_bev_rows),
        cmocka_unit_test(engine_curve_is_fastsim),
        cmocka_unit_test(blank_cells_take_defaults),
        cmocka_unit_test(fuel_cell_is_hydrogen),
        cmocka_unit_test(fuel_cell_starts_under_load),
        cmocka_unit_test(prius_matches_fastsim),
        cmocka_unit_test(every_row_runs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
