/*
** cmd_hppc.c - `hevsim hppc generate|identify`: the HPPC test of Fig. 3.20.
**   hevsim hppc generate [--pack FILE] [--dt S] [--c-rate C] [--pulse-s P]
**                        [--rest-s R] [--long-rest-s L] --out FILE.csv [--json]
**     runs the test on the pack (default: the Table 3.3 pack) and writes
**     time_s,current_a,voltage_v.
**   hevsim hppc identify FILE.csv [--capacity-ah X] [--series N] [--no-refine]
**                        [--out params.yaml] [--json]
**     identifies V_oc, R_ohm, R_dyn, C_dyn (charge, discharge) vs SOC and
**     optionally writes them as a battery file.
** Failed runs leave no output file (hev_outfile).
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/csv.h"
#include "cli.h"
#include "cli_opt.h"
#include "cli_out.h"
#include "hevsim/battery.h"
#include "hevsim/hppc.h"
#include "hevsim/io.h"
#include "hevsim/units.h"

/* Terminal voltage range of a record. */
static void voltage_range(const hev_hppc_record *rec, double *vmin, double *vmax)
{
    *vmin = HUGE_VAL;
    *vmax = -HUGE_VAL;
    for (int k = 0; k < rec->n; ++k) {
        *vmin = fmin(*vmin, rec->voltage[k]);
        *vmax = fmax(*vmax, rec->voltage[k]);
    }
}

typedef struct gen_args {
    cli_opts o;
    const char *pack;
    double dt, c_rate, pulse, rest, long_rest; /* < 0: the test's default */
} gen_args;

/* argv[0] is "generate". Returns -1 when parsed, else the exit code. */
static int gen_parse(int argc, char **argv, gen_args *a)
{
    *a = (gen_args){.dt = 0.1, .c_rate = -1, .pulse = -1, .rest = -1, .long_rest = -1};
    cli_opt opts[] = {
        CLI_OPT_JSON_OUT(&a->o),
        {.name = "pack", .kind = CLI_OPT_STRING, .s = &a->pack, .unit = "FILE",
         .def = "the Table 3.3 pack", .help = "battery pack to test"},
        {.name = "dt", .kind = CLI_OPT_DOUBLE, .d = &a->dt, .lo = 1e-4, .hi = 10.0, .unit = "s",
         .def = "0.1", .help = "simulation and record step"},
        {.name = "c-rate", .kind = CLI_OPT_DOUBLE, .d = &a->c_rate, .lo = 1e-3, .hi = 100.0,
         .unit = "C", .def = "5", .help = "pulse current (charge and discharge)"},
        {.name = "pulse-s", .kind = CLI_OPT_DOUBLE, .d = &a->pulse, .lo = 1e-3, .hi = 1e4,
         .unit = "s", .def = "10", .help = "pulse length"},
        {.name = "rest-s", .kind = CLI_OPT_DOUBLE, .d = &a->rest, .lo = 1e-3, .hi = 1e5,
         .unit = "s", .def = "40", .help = "rest after a pulse"},
        {.name = "long-rest-s", .kind = CLI_OPT_DOUBLE, .d = &a->long_rest, .lo = 1e-3,
         .hi = 1e6, .unit = "s", .def = "3600", .help = "OCV rest at each SOC level"},
        {.name = NULL},
    };
    opts[1].unit = "FILE.csv";
    opts[1].help = "write the record (time_s,current_a,voltage_v); required";
    const cli_optspec spec = {.cmd = "hppc generate", .val_cmd = "hppc", .opts = opts,
                              .max_pos = 0,
                              .too_many = "unknown argument '%s'",
                              .unknown = "unknown argument '%s'"};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    if (!a->o.out)
        return cli_usage_error("hppc generate: give --out FILE.csv");
    if ((rc = cli_out_check("hppc generate", "out", a->o.out, NULL)) != CLI_EXIT_OK)
        return rc;
    return -1;
}

/* The generated test: a JSON object or three lines of text. */
static void gen_print(const gen_args *a, const hev_battery_def *def, const hev_hppc_def *hd,
                      const hev_hppc_profile *prof, const hev_hppc_record *rec)
{
    double vmin, vmax;
    voltage_range(rec, &vmin, &vmax);
    const double dur = rec->t[rec->n - 1];
    if (a->o.json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "pack", def->name);
        cJSON_AddStringToObject(j, "out", a->o.out);
        cli_json_num(j, "rows", rec->n);
        cli_json_num(j, "duration_s", dur);
        cli_json_num(j, "dt_s", a->dt);
        cli_json_num(j, "levels", prof->n_levels);
        cli_json_num(j, "capacity_ah", hd->capacity_ah);
        cli_json_num(j, "pulse_current_a", hd->dis_c_rate * hd->capacity_ah);
        cli_json_num(j, "v_min_v", vmin);
        cli_json_num(j, "v_max_v", vmax);
        cli_print_json(j);
    } else {
        printf("HPPC test (Fig. 3.20) on %s: %d SOC levels, %.0f s, %d rows at dt %g s\n",
               def->name, prof->n_levels, dur, rec->n, a->dt);
        printf("  pulses %g C (%g A) for %g s, rests %g s, 1C steps, %g s OCV rests\n",
               hd->dis_c_rate, hd->dis_c_rate * hd->capacity_ah, hd->dis_duration,
               hd->pulse_rest, hd->long_rest);
        printf("  terminal voltage %.3f .. %.3f V; wrote %s\n", vmin, vmax, a->o.out);
    }
}

/* Runs the test profile on def and writes the record to a->o.out. */
static int gen_run(const gen_args *a, const hev_battery_def *def)
{
    hev_error err;
    hev_error_clear(&err);
    int rc = CLI_EXIT_OK;
    hev_hppc_profile prof = {0};
    hev_hppc_record rec = {0};
    hev_hppc_def hd = hev_hppc_def_default();
    hd.capacity_ah = hev_battery_capacity_ah(def);
    if (a->c_rate > 0)
        hd.dis_c_rate = hd.chg_c_rate = a->c_rate;
    if (a->pulse > 0)
        hd.dis_duration = hd.chg_duration = a->pulse;
    if (a->rest > 0)
        hd.pulse_rest = a->rest;
    if (a->long_rest > 0)
        hd.long_rest = a->long_rest;
    if (hev_hppc_profile_make(&hd, a->dt, &prof, &err) != HEV_OK) {
        rc = cli_fail(&err);
        goto done;
    }
    hev_battery_state st = hev_battery_state_init(hd.soc_start, def->t_coolant);
    if (hev_hppc_run(def, &st, &prof, &rec, &err) != HEV_OK) {
        fprintf(stderr, "hevsim: hppc generate: %s\n", err.message);
        rc = cli_exit_status(err.status, true);
        goto done;
    }
    hev_outfile of;
    if (hev_outfile_open(&of, a->o.out, &err) != HEV_OK) {
        rc = cli_fail(&err);
        goto done;
    }
    const hev_csv_meta m = {def->name, "HPPC test (Fig. 3.20)", NULL, NULL, a->dt};
    hev_csv_write_meta(of.f, &m);
    if (hev_hppc_record_write(&rec, of.f) != HEV_OK) {
        hev_outfile_abort(&of);
        fprintf(stderr, "%s: cannot write the record\n", a->o.out);
        rc = cli_exit_status(HEV_ERR_IO, false);
        goto done;
    }
    if (hev_outfile_commit(&of, &err) != HEV_OK) {
        rc = cli_fail(&err);
        goto done;
    }
    gen_print(a, def, &hd, &prof, &rec);
done:
    hev_hppc_profile_free(&prof);
    hev_hppc_record_free(&rec);
    return rc;
}

static int generate(int argc, char **argv)
{
    gen_args a;
    int rc = gen_parse(argc, argv, &a);
    if (rc >= 0)
        return rc;
    hev_battery_def *def = malloc(sizeof *def);
    if (!def)
        return cli_nomem("hppc generate", "the pack");
    hev_error err;
    hev_error_clear(&err);
    if (!a.pack || !strcmp(a.pack, "default"))
        *def = hev_battery_def_default();
    else if (hev_battery_def_load(a.pack, def, &err) != HEV_OK) {
        free(def);
        return cli_fail(&err);
    }
    rc = gen_run(&a, def);
    free(def);
    return rc;
}

static void add_point(cJSON *arr, const hev_hppc_point *p)
{
    cJSON *j = cJSON_CreateObject();
    cli_json_num(j, "soc_pct", 100.0 * p->soc);
    cli_json_num(j, "v_oc_v", p->v_oc);
    if (p->has_chg) {
        cli_json_num(j, "r_ohm_chg_ohm", p->r_ohm_chg);
        cli_json_num(j, "r_dyn_chg_ohm", p->r_dyn_chg);
        cli_json_num(j, "c_dyn_chg_f", p->c_dyn_chg);
        cli_json_num(j, "tau_chg_s", p->tau_chg);
        cli_json_num(j, "fit_rms_chg_v", p->rms_chg);
    }
    if (p->has_dis) {
        cli_json_num(j, "r_ohm_dis_ohm", p->r_ohm_dis);
        cli_json_num(j, "r_dyn_dis_ohm", p->r_dyn_dis);
        cli_json_num(j, "c_dyn_dis_f", p->c_dyn_dis);
        cli_json_num(j, "tau_dis_s", p->tau_dis);
        cli_json_num(j, "fit_rms_dis_v", p->rms_dis);
    }
    cJSON_AddItemToArray(arr, j);
}

typedef struct ident_args {
    cli_opts o;
    const char *file;
    double cap, series;
    bool no_refine;
} ident_args;

/* argv[0] is "identify". Returns -1 when parsed, else the exit code. */
static int ident_parse(int argc, char **argv, ident_args *a)
{
    *a = (ident_args){.cap = 4.4, .series = 1};
    cli_opt opts[] = {
        CLI_OPT_JSON_OUT(&a->o),
        {.name = "capacity-ah", .kind = CLI_OPT_DOUBLE, .d = &a->cap, .lo = 1e-6, .hi = 1e6,
         .unit = "A*h", .def = "4.4", .help = "cell capacity (coulomb counting)"},
        {.name = "series", .kind = CLI_OPT_DOUBLE, .d = &a->series, .lo = 1, .hi = 100000,
         .unit = "cells", .def = "1", .help = "cells in series in the written battery file"},
        {.name = "no-refine", .kind = CLI_OPT_FLAG, .b = &a->no_refine,
         .help = "no drift-correction iterations"},
        {.name = NULL},
    };
    opts[1].unit = "FILE.yaml";
    opts[1].help = "write the identified parameters as a battery file";
    const cli_optspec spec = {.cmd = "hppc identify", .val_cmd = "hppc", .opts = opts,
                              .min_pos = 1,
                              .too_few = "give a CSV record (time_s,current_a,voltage_v)",
                              .max_pos = 1, .too_many = "one record file only"};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    a->file = pos.v[0];
    if (a->series != floor(a->series))
        return cli_usage_error("hppc identify: --series must be a whole number");
    if (a->o.out && (rc = cli_out_check("hppc identify", "out", a->o.out, NULL)) != CLI_EXIT_OK)
        return rc;
    return -1;
}

/* Writes the identified parameters as a battery file to a->o.out. */
static int write_yaml(const ident_args *a, const hev_hppc_record *rec,
                      const hev_hppc_result *res)
{
    hev_error err;
    hev_error_clear(&err);
    hev_hppc_yaml_opts yo = hev_hppc_yaml_opts_default();
    yo.n_series = (int)a->series;
    voltage_range(rec, &yo.v_min, &yo.v_max);
    char src[1400];
    snprintf(src, sizeof src,
             "identified by 'hevsim hppc identify' from %s (capacity %g A*h, coulomb "
             "counting from 100 %% SOC; docs/hppc.md)", a->file, a->cap);
    yo.source = src;
    hev_outfile of;
    if (hev_outfile_open(&of, a->o.out, &err) != HEV_OK)
        return cli_fail(&err);
    if (hev_hppc_write_battery_yaml(res, &yo, of.f, &err) != HEV_OK) {
        hev_outfile_abort(&of);
        snprintf(err.file, sizeof err.file, "%s", a->file);
        return cli_fail(&err);
    }
    if (hev_outfile_commit(&of, &err) != HEV_OK)
        return cli_fail(&err);
    return CLI_EXIT_OK;
}

/* The identified points: a JSON object or a table. */
static void ident_print(const ident_args *a, const hev_hppc_record *rec,
                        const hev_hppc_result *res)
{
    if (a->o.json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "record", a->file);
        cli_json_num(j, "rows", rec->n);
        cli_json_num(j, "capacity_ah", a->cap);
        cli_json_num(j, "refine_iterations", res->refine_done);
        cli_json_num(j, "refine_last_change", res->refine_change);
        cJSON *arr = cJSON_AddArrayToObject(j, "points");
        for (int i = 0; i < res->n; ++i)
            add_point(arr, &res->p[i]);
        if (a->o.out)
            cJSON_AddStringToObject(j, "out", a->o.out);
        cli_print_json(j);
        return;
    }
    printf("HPPC identification of %s (%d rows, capacity %g A*h, %d drift-correction "
           "iterations)\n", a->file, rec->n, a->cap, res->refine_done);
    printf("%7s %9s %10s %10s %10s %10s %9s %9s\n", "SOC %", "V_oc V", "Rohm_chg",
           "Rohm_dis", "Rdyn_chg", "Rdyn_dis", "Cdyn_chg", "Cdyn_dis");
    for (int i = 0; i < res->n; ++i) {
        const hev_hppc_point *p = &res->p[i];
        printf("%7.2f %9.4f", 100.0 * p->soc, p->v_oc);
        if (p->has_chg && p->has_dis)
            printf(" %10.5f %10.5f %10.5f %10.5f %9.2f %9.2f\n", p->r_ohm_chg, p->r_ohm_dis,
                   p->r_dyn_chg, p->r_dyn_dis, p->c_dyn_chg, p->c_dyn_dis);
        else
            printf("   (no %s pulse)\n", p->has_chg ? "discharge" : "charge");
    }
    if (a->o.out)
        printf("wrote %s\n", a->o.out);
}

/* True if a pulse was identified at some SOC point. */
static bool any_pulse(const hev_hppc_result *res)
{
    for (int i = 0; i < res->n; ++i)
        if (res->p[i].has_chg || res->p[i].has_dis)
            return true;
    return false;
}

static int identify(int argc, char **argv)
{
    ident_args a;
    int rc = ident_parse(argc, argv, &a);
    if (rc >= 0)
        return rc;
    hev_error err;
    hev_error_clear(&err);
    hev_hppc_record rec;
    if (hev_hppc_record_load(a.file, &rec, &err) != HEV_OK)
        return cli_fail(&err);
    hev_hppc_ident_opts io = hev_hppc_ident_opts_default(a.cap);
    if (a.no_refine)
        io.refine_iter = 0;
    hev_hppc_result *res = malloc(sizeof *res);
    if (!res) {
        hev_hppc_record_free(&rec);
        return cli_nomem("hppc identify", "the result");
    }
    if (hev_hppc_identify(&rec, &io, res, &err) != HEV_OK) {
        if (!err.file[0])
            snprintf(err.file, sizeof err.file, "%s", a.file);
        rc = cli_fail(&err);
    } else if (!any_pulse(res)) { /* nothing identified: bad input, --out or not */
        fprintf(stderr, "%s: no charge or discharge pulse in the record (an HPPC test: "
                        "'hevsim hppc generate')\n", a.file);
        rc = cli_exit_status(HEV_ERR_VALUE, false);
    } else if (!a.o.out || (rc = write_yaml(&a, &rec, res)) == CLI_EXIT_OK) {
        ident_print(&a, &rec, res);
        rc = CLI_EXIT_OK;
    }
    free(res);
    hev_hppc_record_free(&rec);
    return rc;
}

int cmd_hppc(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "generate"))
        return generate(argc - 1, argv + 1);
    if (argc >= 2 && !strcmp(argv[1], "identify"))
        return identify(argc - 1, argv + 1);
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")))
        return cli_help_group("hppc");
    return cli_usage_error("hppc: use 'hppc generate --out FILE.csv' or 'hppc identify FILE.csv'");
}
