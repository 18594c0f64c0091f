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

#include "cli.h"
#include "hevsim/battery.h"
#include "hevsim/hppc.h"
#include "hevsim/io.h"
#include "hevsim/units.h"

static int num_opt(int argc, char **argv, int *i, double lo, double hi, double *out)
{
    if (*i + 1 >= argc)
        return cli_usage_error("hppc: %s needs a value", argv[*i]);
    char *end;
    double v = strtod(argv[*i + 1], &end);
    if (end == argv[*i + 1] || *end || !isfinite(v) || v < lo || v > hi)
        return cli_usage_error("hppc: %s: '%s' is not a number in [%g, %g]", argv[*i],
                               argv[*i + 1], lo, hi);
    *out = v;
    ++*i;
    return CLI_EXIT_OK;
}

static int generate(int argc, char **argv)
{
    cli_opts o = {0};
    const char *pack = NULL;
    double dt = 0.1, c_rate = -1, pulse = -1, rest = -1, long_rest = -1;
    for (int i = 2; i < argc; ++i) {
        int rc = CLI_EXIT_OK;
        if (cli_common_opt(argc, argv, &i, &o))
            continue;
        if (!strcmp(argv[i], "--pack") && i + 1 < argc) pack = argv[++i];
        else if (!strcmp(argv[i], "--dt")) rc = num_opt(argc, argv, &i, 1e-4, 10.0, &dt);
        else if (!strcmp(argv[i], "--c-rate")) rc = num_opt(argc, argv, &i, 1e-3, 100.0, &c_rate);
        else if (!strcmp(argv[i], "--pulse-s")) rc = num_opt(argc, argv, &i, 1e-3, 1e4, &pulse);
        else if (!strcmp(argv[i], "--rest-s")) rc = num_opt(argc, argv, &i, 1e-3, 1e5, &rest);
        else if (!strcmp(argv[i], "--long-rest-s")) rc = num_opt(argc, argv, &i, 1e-3, 1e6, &long_rest);
        else return cli_usage_error("hppc generate: unknown argument '%s'", argv[i]);
        if (rc != CLI_EXIT_OK)
            return rc;
    }
    if (!o.out)
        return cli_usage_error("hppc generate: give --out FILE.csv");
    hev_battery_def *def = malloc(sizeof *def);
    if (!def)
        return CLI_EXIT_FAIL;
    hev_error err;
    hev_error_clear(&err);
    int rc = CLI_EXIT_OK;
    hev_hppc_profile prof = {0};
    hev_hppc_record rec = {0};
    if (!pack || !strcmp(pack, "default"))
        *def = hev_battery_def_default();
    else if (hev_battery_def_load(pack, def, &err) != HEV_OK) {
        free(def);
        return cli_fail(&err);
    }
    hev_hppc_def hd = hev_hppc_def_default();
    hd.capacity_ah = hev_battery_capacity_ah(def);
    if (c_rate > 0)
        hd.dis_c_rate = hd.chg_c_rate = c_rate;
    if (pulse > 0)
        hd.dis_duration = hd.chg_duration = pulse;
    if (rest > 0)
        hd.pulse_rest = rest;
    if (long_rest > 0)
        hd.long_rest = long_rest;
    if (hev_hppc_profile_make(&hd, dt, &prof, &err) != HEV_OK) {
        rc = cli_fail(&err);
        goto done;
    }
    hev_battery_state st = hev_battery_state_init(hd.soc_start, def->t_coolant);
    if (hev_hppc_run(def, &st, &prof, &rec, &err) != HEV_OK) {
        fprintf(stderr, "hevsim: hppc generate: %s\n", err.message);
        rc = CLI_EXIT_FAIL;
        goto done;
    }
    hev_outfile of;
    if (hev_outfile_open(&of, o.out, &err) != HEV_OK) {
        rc = cli_fail(&err);
        goto done;
    }
    if (hev_hppc_record_write(&rec, of.f) != HEV_OK) {
        hev_outfile_abort(&of);
        rc = CLI_EXIT_FAIL;
        goto done;
    }
    if (hev_outfile_commit(&of, &err) != HEV_OK) {
        rc = cli_fail(&err);
        goto done;
    }
    double vmin = HUGE_VAL, vmax = -HUGE_VAL;
    for (int k = 0; k < rec.n; ++k) {
        vmin = fmin(vmin, rec.voltage[k]);
        vmax = fmax(vmax, rec.voltage[k]);
    }
    const double dur = rec.t[rec.n - 1];
    if (o.json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "pack", def->name);
        cJSON_AddStringToObject(j, "out", o.out);
        cli_json_num(j, "rows", rec.n);
        cli_json_num(j, "duration_s", dur);
        cli_json_num(j, "dt_s", dt);
        cli_json_num(j, "levels", prof.n_levels);
        cli_json_num(j, "capacity_ah", hd.capacity_ah);
        cli_json_num(j, "pulse_current_a", hd.dis_c_rate * hd.capacity_ah);
        cli_json_num(j, "v_min_v", vmin);
        cli_json_num(j, "v_max_v", vmax);
        cli_print_json(j);
    } else {
        printf("HPPC test (Fig. 3.20) on %s: %d SOC levels, %.0f s, %d rows at dt %g s\n",
               def->name, prof.n_levels, dur, rec.n, dt);
        printf("  pulses %g C (%g A) for %g s, rests %g s, 1C steps, %g s OCV rests\n",
               hd.dis_c_rate, hd.dis_c_rate * hd.capacity_ah, hd.dis_duration, hd.pulse_rest,
               hd.long_rest);
        printf("  terminal voltage %.3f .. %.3f V; wrote %s\n", vmin, vmax, o.out);
    }
done:
    hev_hppc_profile_free(&prof);
    hev_hppc_record_free(&rec);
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

static int identify(int argc, char **argv)
{
    cli_opts o = {0};
    const char *file = NULL;
    double cap = 4.4, series = 1;
    bool refine = true;
    for (int i = 2; i < argc; ++i) {
        int rc = CLI_EXIT_OK;
        if (cli_common_opt(argc, argv, &i, &o))
            continue;
        if (!strcmp(argv[i], "--capacity-ah")) rc = num_opt(argc, argv, &i, 1e-6, 1e6, &cap);
        else if (!strcmp(argv[i], "--series")) rc = num_opt(argc, argv, &i, 1, 100000, &series);
        else if (!strcmp(argv[i], "--no-refine")) refine = false;
        else if (argv[i][0] == '-') return cli_usage_error("hppc identify: unknown option '%s'", argv[i]);
        else if (!file) file = argv[i];
        else return cli_usage_error("hppc identify: one record file only");
        if (rc != CLI_EXIT_OK)
            return rc;
    }
    if (!file)
        return cli_usage_error("hppc identify: give a CSV record (time_s,current_a,voltage_v)");
    if (series != floor(series))
        return cli_usage_error("hppc identify: --series must be a whole number");
    hev_error err;
    hev_error_clear(&err);
    hev_hppc_record rec;
    if (hev_hppc_record_load(file, &rec, &err) != HEV_OK)
        return cli_fail(&err);
    hev_hppc_ident_opts io = hev_hppc_ident_opts_default(cap);
    if (!refine)
        io.refine_iter = 0;
    hev_hppc_result *res = malloc(sizeof *res);
    int rc = CLI_EXIT_OK;
    if (!res) {
        hev_hppc_record_free(&rec);
        return CLI_EXIT_FAIL;
    }
    if (hev_hppc_identify(&rec, &io, res, &err) != HEV_OK) {
        if (!err.file[0])
            snprintf(err.file, sizeof err.file, "%s", file);
        rc = cli_fail(&err);
        goto done;
    }
    if (o.out) {
        double vmin = HUGE_VAL, vmax = -HUGE_VAL;
        for (int k = 0; k < rec.n; ++k) {
            vmin = fmin(vmin, rec.voltage[k]);
            vmax = fmax(vmax, rec.voltage[k]);
        }
        hev_hppc_yaml_opts yo = hev_hppc_yaml_opts_default();
        yo.n_series = (int)series;
        yo.v_min = vmin;
        yo.v_max = vmax;
        char src[1400];
        snprintf(src, sizeof src,
                 "identified by 'hevsim hppc identify' from %s (capacity %g A*h, coulomb "
                 "counting from 100 %% SOC; docs/hppc.md)", file, cap);
        yo.source = src;
        hev_outfile of;
        if (hev_outfile_open(&of, o.out, &err) != HEV_OK) {
            rc = cli_fail(&err);
            goto done;
        }
        if (hev_hppc_write_battery_yaml(res, &yo, of.f, &err) != HEV_OK) {
            hev_outfile_abort(&of);
            snprintf(err.file, sizeof err.file, "%s", file);
            rc = cli_fail(&err);
            goto done;
        }
        if (hev_outfile_commit(&of, &err) != HEV_OK) {
            rc = cli_fail(&err);
            goto done;
        }
    }
    if (o.json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "record", file);
        cli_json_num(j, "rows", rec.n);
        cli_json_num(j, "capacity_ah", cap);
        cli_json_num(j, "refine_iterations", res->refine_done);
        cli_json_num(j, "refine_last_change", res->refine_change);
        cJSON *arr = cJSON_AddArrayToObject(j, "points");
        for (int i = 0; i < res->n; ++i)
            add_point(arr, &res->p[i]);
        if (o.out)
            cJSON_AddStringToObject(j, "out", o.out);
        cli_print_json(j);
    } else {
        printf("HPPC identification of %s (%d rows, capacity %g A*h, %d drift-correction "
               "iterations)\n", file, rec.n, cap, res->refine_done);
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
        if (o.out)
            printf("wrote %s\n", o.out);
    }
done:
    free(res);
    hev_hppc_record_free(&rec);
    return rc;
}

int cmd_hppc(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "generate"))
        return generate(argc, argv);
    if (argc >= 2 && !strcmp(argv[1], "identify"))
        return identify(argc, argv);
    return cli_usage_error("hppc: use 'hppc generate --out FILE.csv' or 'hppc identify FILE.csv'");
}
