#define _POSIX_C_SOURCE 200809L
/*
** cmd_sweep.c - `hevsim sweep VEHICLE --cycle C[,C2...] --set KEY=V1,V2,...
** [--set ...] [--ems E[,E2...]] [--forward] [--dt S] [--out sweep.csv]
** [--json]`: a design study. Every combination of the listed cycles,
** strategies and override values is run (the overrides change the vehicle
** file's document before it is read, hev_vehicle_load_with), one results
** row each: a table on stdout, a CSV with --out, a JSON array with --json.
** All combinations are checked (loaded) before the first is simulated, so a
** bad value fails at once with nothing written.
*/
#include <stdlib.h>
#include <string.h>

#include "cli_out.h"
#include "hevsim/csv.h"
#include "hevsim/io.h"
#include "run_util.h"

#define SWEEP_MAX_SETS 8
#define SWEEP_MAX_VALUES 64
#define SWEEP_MAX_LIST 16

typedef struct sweep_set {
    char key[128];
    int n;
    char *value[SWEEP_MAX_VALUES];
} sweep_set;

typedef struct sweep_args {
    const char *vehicle;
    char *cycles[SWEEP_MAX_LIST];
    int n_cycles;
    char *ems[SWEEP_MAX_LIST];
    int n_ems;
    sweep_set set[SWEEP_MAX_SETS];
    int n_sets;
    cli_opts o; /* --json, --out */
    bool forward;
    double dt;
    char *buffers[2 + SWEEP_MAX_SETS]; /* strdup'd option texts split in place */
    int n_buffers;
} sweep_args;

/*
** Splits a comma-separated list in place into items[] (at most max).
** Returns the count, -1 for too many, 0 when an item is empty ("a,,b",
** "a,", "" itself): every value given is meant, none is dropped.
*/
static int split_list(char *text, char **items, int max)
{
    int n = 0;
    for (char *p = text;; ++n) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        if (!*p)
            return 0;
        if (n == max)
            return -1;
        items[n] = p;
        if (!comma)
            return n + 1;
        p = comma + 1;
    }
}

static char *keep(sweep_args *a, const char *text)
{
    char *s = strdup(text);
    if (s)
        a->buffers[a->n_buffers++] = s;
    return s;
}

static void free_args(sweep_args *a)
{
    for (int i = 0; i < a->n_buffers; ++i)
        free(a->buffers[i]);
}

/* --cycle C1,C2 / --ems E1,E2: one comma-separated list each, given once. */
static int list_opt(const cli_opt *opt, const char *value)
{
    sweep_args *a = opt->ctx;
    const bool cyc = !strcmp(opt->name, "cycle");
    if (cyc ? a->n_cycles : a->n_ems)
        return cli_usage_error("sweep: give --%s once, with a comma-separated list", opt->name);
    char *t = keep(a, value);
    if (!t)
        return cli_nomem("sweep", opt->name);
    int n = split_list(t, cyc ? a->cycles : a->ems, SWEEP_MAX_LIST);
    if (n == 0)
        return cli_usage_error("sweep: --%s '%s': an empty name in the list", opt->name, value);
    if (n < 0)
        return cli_usage_error("sweep: --%s: 1 to %d comma-separated names", opt->name,
                               SWEEP_MAX_LIST);
    *(cyc ? &a->n_cycles : &a->n_ems) = n;
    return CLI_EXIT_OK;
}

/* --set KEY=V1,V2,...: repeated, each one a further dimension, in order. */
static int set_opt(const cli_opt *opt, const char *kv)
{
    sweep_args *a = opt->ctx;
    const char *eq = strchr(kv, '=');
    if (a->n_sets == SWEEP_MAX_SETS)
        return cli_usage_error("sweep: at most %d --set options", SWEEP_MAX_SETS);
    sweep_set *s = &a->set[a->n_sets];
    if (!eq || eq == kv || (size_t)(eq - kv) >= sizeof s->key)
        return cli_usage_error("sweep: --set needs KEY=VALUE[,VALUE...], got '%s'", kv);
    snprintf(s->key, sizeof s->key, "%.*s", (int)(eq - kv), kv);
    char *t = keep(a, eq + 1);
    if (!t)
        return cli_nomem("sweep", "--set");
    s->n = split_list(t, s->value, SWEEP_MAX_VALUES);
    if (s->n == 0)
        return cli_usage_error("sweep: --set %s: an empty value in '%s'", s->key, eq + 1);
    if (s->n < 0)
        return cli_usage_error("sweep: --set %s: 1 to %d comma-separated values", s->key,
                               SWEEP_MAX_VALUES);
    ++a->n_sets;
    return CLI_EXIT_OK;
}

/* Returns -1 when parsed, else the exit code (message printed). */
static int parse(int argc, char **argv, sweep_args *a)
{
    memset(a, 0, sizeof *a);
    a->dt = -1.0;
    const cli_opt opts[] = {
        CLI_OPT_JSON_OUT_AS(&a->o, "FILE.csv", "write one row per combination as CSV"),
        {.name = "forward", .kind = CLI_OPT_FLAG, .b = &a->forward,
         .help = "forward-looking simulation (driver model) instead of backward"},
        cli_run_dt_opt(&a->dt),
        {.name = "cycle", .kind = CLI_OPT_CALL, .ctx = a, .call = list_opt, .unit = "C1,C2,...",
         .def = "udds", .help = "drive cycles"},
        {.name = "ems", .kind = CLI_OPT_CALL, .ctx = a, .call = list_opt, .unit = "E1,E2,...",
         .def = "the vehicle's", .help = "energy management strategies"},
        {.name = "set", .kind = CLI_OPT_CALL, .ctx = a, .call = set_opt,
         .unit = "KEY=V1,V2,...", .help = "vehicle-file values to sweep (repeatable)"},
        {.name = NULL},
    };
    const cli_optspec spec = {.cmd = "sweep", .opts = opts, .min_pos = 1,
                              .too_few = "give a vehicle (name or file; see 'hevsim list')",
                              .max_pos = 1};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    a->vehicle = pos.v[0];
    if (a->o.out && (rc = cli_out_check("sweep", "out", a->o.out, NULL)) != CLI_EXIT_OK)
        return rc;
    if (!a->n_cycles) {
        a->cycles[0] = "udds";
        a->n_cycles = 1;
    }
    if (!a->n_ems) {
        a->ems[0] = NULL; /* the vehicle's own strategy */
        a->n_ems = 1;
    }
    return -1;
}

/* Combination index -> override values (mixed radix over the sets). */
static void combination(const sweep_args *a, long k, hev_override *ov)
{
    for (int i = a->n_sets - 1; i >= 0; --i) {
        ov[i].key = a->set[i].key;
        ov[i].value = a->set[i].value[k % a->set[i].n];
        k /= a->set[i].n;
    }
}

/* The comment lines (hev_csv_write_meta) and the header: the vehicle as
** named, the cycles and strategies of the sweep, comma-separated. */
static void csv_header(FILE *f, const sweep_args *a)
{
    char cycles[1024] = "", ems[1024] = "";
    for (int i = 0; i < a->n_cycles; ++i)
        snprintf(cycles + strlen(cycles), sizeof cycles - strlen(cycles), "%s%s", i ? "," : "",
                 a->cycles[i]);
    for (int i = 0; i < a->n_ems; ++i)
        snprintf(ems + strlen(ems), sizeof ems - strlen(ems), "%s%s", i ? "," : "",
                 a->ems[i] ? a->ems[i] : "the vehicle's own");
    const hev_csv_meta m = {a->vehicle, cycles, a->forward ? "forward" : "backward", ems,
                            a->dt > 0.0 ? a->dt : (a->forward ? 0.1 : 1.0)};
    hev_csv_write_meta(f, &m);
    fprintf(f, "cycle,ems");
    for (int i = 0; i < a->n_sets; ++i)
        fprintf(f, ",%s", a->set[i].key);
    fprintf(f, ",distance_km,fuel_l_per_100km,fuel_l_per_100km_soc_corrected,mpg_us,"
               "co2_g_per_km,elec_wh_per_km,soc_initial,soc_final,trace_miss,"
               "max_speed_shortfall_mps,audit_residual_rel\n");
}

/* fmt of v after a comma, or the comma alone (empty) for a quantity the
** vehicle does not have (results.h). */
static void field(FILE *f, const char *fmt, double v, bool has)
{
    if (has)
        fprintf(f, fmt, v);
    else
        fputc(',', f);
}

static void csv_row(FILE *f, const sweep_args *a, const char *cycle, const char *ems,
                    const hev_override *ov, const hev_vehicle *veh, const hev_results *r)
{
    const bool eng = veh->has_engine, sto = veh->has_store;
    fprintf(f, "%s,%s", cycle, ems);
    for (int i = 0; i < a->n_sets; ++i)
        fprintf(f, ",%s", ov[i].value);
    fprintf(f, ",%.6f", r->distance_m / 1000.0);
    field(f, ",%.6f", r->fuel_l_per_100km, eng);
    field(f, ",%.6f", r->fuel_l_per_100km_soc_corrected, eng);
    field(f, ",%.4f", r->mpg_us, eng);
    field(f, ",%.4f", r->co2_g_per_km, eng);
    field(f, ",%.4f", r->elec_wh_per_km, sto);
    field(f, ",%.6f", r->soc_initial, sto);
    field(f, ",%.6f", r->soc_final, sto);
    fprintf(f, ",%d,%.4f,%.3e\n", r->trace_miss ? 1 : 0, r->max_speed_shortfall_mps,
            r->audit.residual_rel);
}

/* Runs one combination; returns an exit code (CLI_EXIT_OK on success). */
static int run_one(const sweep_args *a, const hev_override *ov, const hev_cycle *cyc,
                   const char *ems, hev_results *res, hev_vehicle **veh_out)
{
    hev_error err;
    hev_vehicle *veh = NULL;
    if (hev_vehicle_load_with(a->vehicle, ov, a->n_sets, &veh, &err) != HEV_OK)
        return cli_fail(&err);
    hev_sim_options opt = hev_sim_options_default();
    opt.mode = a->forward ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
    opt.dt = a->dt > 0.0 ? a->dt : (a->forward ? 0.1 : 1.0);
    opt.ems = ems;
    hev_sim *sim = NULL;
    hev_status s = hev_sim_create(veh, cyc, &opt, &sim, &err);
    int rc = CLI_EXIT_OK;
    if (s != HEV_OK) {
        rc = cli_fail(&err);
    } else if ((s = hev_sim_run(sim, res, &err)) != HEV_OK) {
        rc = cli_fail_run(&err);
    } else {
        rc = cli_soc_correct(veh, sim, res);
    }
    hev_sim_free(sim);
    if (rc == CLI_EXIT_OK && veh_out)
        *veh_out = veh;
    else
        hev_vehicle_free(veh);
    return rc;
}

int cmd_sweep(int argc, char **argv)
{
    sweep_args a;
    int rc = parse(argc, argv, &a);
    if (rc >= 0) {
        free_args(&a);
        return rc;
    }
    long n_comb = 1;
    for (int i = 0; i < a.n_sets; ++i)
        n_comb *= a.set[i].n;
    hev_override ov[SWEEP_MAX_SETS];
    hev_cycle cycles[SWEEP_MAX_LIST];
    memset(cycles, 0, sizeof cycles);
    hev_error err;
    hev_outfile of = {0};
    cJSON *arr = a.o.json ? cJSON_CreateArray() : NULL;
    rc = CLI_EXIT_OK;
    /* check everything that can be checked before running anything */
    for (int c = 0; c < a.n_cycles && rc == CLI_EXIT_OK; ++c)
        if (hev_cycle_load(a.cycles[c], &cycles[c], &err) != HEV_OK)
            rc = cli_fail_lookup(&err, CLI_NAME_CYCLE, a.cycles[c]);
    for (long k = 0; k < n_comb && rc == CLI_EXIT_OK; ++k) {
        hev_vehicle *v = NULL;
        combination(&a, k, ov);
        if (hev_vehicle_load_with(a.vehicle, ov, a.n_sets, &v, &err) != HEV_OK)
            rc = cli_fail_lookup(&err, CLI_NAME_VEHICLE, a.vehicle);
        for (int e = 0; e < a.n_ems && rc == CLI_EXIT_OK; ++e)
            if (a.ems[e] && !hev_ems_find(a.ems[e])) {
                rc = cli_usage_error("sweep: unknown energy management '%s'", a.ems[e]);
                cli_did_you_mean(CLI_NAME_EMS, a.ems[e]);
            }
        hev_vehicle_free(v);
    }
    if (rc == CLI_EXIT_OK && a.o.out && hev_outfile_open(&of, a.o.out, &err) != HEV_OK)
        rc = cli_fail(&err);
    if (rc == CLI_EXIT_OK) {
        if (of.f)
            csv_header(of.f, &a);
        if (!a.o.json) {
            printf("%-12s %-14s", "cycle", "ems");
            for (int i = 0; i < a.n_sets; ++i)
                printf(" %14.14s", a.set[i].key);
            printf(" %10s %10s %9s %9s %8s %6s\n", "L/100km", "SOC-corr.", "g CO2/km", "Wh/km",
                   "SOC end", "miss");
        }
    }
    for (int c = 0; c < a.n_cycles && rc == CLI_EXIT_OK; ++c)
        for (int e = 0; e < a.n_ems && rc == CLI_EXIT_OK; ++e)
            for (long k = 0; k < n_comb && rc == CLI_EXIT_OK; ++k) {
                combination(&a, k, ov);
                hev_results r;
                hev_vehicle *veh = NULL;
                if ((rc = run_one(&a, ov, &cycles[c], a.ems[e], &r, &veh)) != CLI_EXIT_OK)
                    break;
                const char *ems = cli_ems_name(veh, a.ems[e]);
                if (of.f)
                    csv_row(of.f, &a, cycles[c].name, ems, ov, veh, &r);
                if (arr) {
                    cJSON *o = cli_results_json(veh, cycles[c].name, ems, a.forward, &r);
                    if (!o) {
                        hev_vehicle_free(veh);
                        rc = cli_nomem("sweep", "results JSON");
                        break;
                    }
                    cJSON *set = cJSON_CreateObject();
                    for (int i = 0; i < a.n_sets; ++i)
                        cJSON_AddStringToObject(set, ov[i].key, ov[i].value);
                    cJSON_AddItemToObject(o, "set", set);
                    cJSON_AddItemToArray(arr, o);
                } else {
                    printf("%-12s %-14s", cycles[c].name, ems);
                    for (int i = 0; i < a.n_sets; ++i)
                        printf(" %14.14s", ov[i].value);
                    printf(" %10.3f %10.3f %9.1f %9.1f %8.4f %6s\n", r.fuel_l_per_100km,
                           r.fuel_l_per_100km_soc_corrected, r.co2_g_per_km, r.elec_wh_per_km,
                           r.soc_final, r.trace_miss ? "yes" : "no");
                }
                hev_vehicle_free(veh);
            }
    if (rc == CLI_EXIT_OK && of.f && hev_outfile_commit(&of, &err) != HEV_OK)
        rc = cli_fail(&err);
    if (rc != CLI_EXIT_OK)
        hev_outfile_abort(&of);
    if (arr) {
        if (rc == CLI_EXIT_OK)
            cli_print_json(arr);
        else
            cJSON_Delete(arr);
    }
    for (int c = 0; c < a.n_cycles; ++c)
        hev_cycle_free(&cycles[c]);
    free_args(&a);
    return rc;
}
