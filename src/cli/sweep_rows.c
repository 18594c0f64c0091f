#define _POSIX_C_SOURCE 200809L
/*
** sweep_rows.c - the rows of `hevsim sweep` (sweep.h): one per variant, as
** a table line, a CSV line or a JSON Lines object, each formatted by the
** thread that ran the variant so the writer only copies text; and the check
** of a file given to --resume.
*/
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hevsim/csv.h"
#include "hevsim/units.h"
#include "run_util.h"
#include "sweep.h"

void sweep_row_free(sweep_row *r)
{
    free(r->out);
    free(r->file);
    free(r->msg);
    memset(r, 0, sizeof *r);
}

static const char *const csv_cols =
    "mass_kg,distance_km,fuel_l_per_100km,fuel_l_per_100km_soc_corrected,mpg_us,co2_g_per_km,"
    "elec_wh_per_km,soc_initial,soc_final,trace_miss,max_speed_shortfall_mps,"
    "audit_residual_rel,mpgge,engine_starts,engine_start_fuel_g,gear_shifts";
/* added columns go last: the columns before keep their places */
static const char *const csv_perf_cols = "t_0_60mph_s,t_0_100kmh_s,top_speed_kmh,gradeability_pct";

/* Text written with fprintf into a growing buffer (open_memstream). */
typedef struct text {
    FILE *f;
    char *s;
    size_t len;
} text;

static bool text_open(text *t)
{
    t->s = NULL;
    t->len = 0;
    t->f = open_memstream(&t->s, &t->len);
    return t->f != NULL;
}

static char *text_close(text *t)
{
    if (!t->f)
        return NULL;
    bool ok = !ferror(t->f);
    fclose(t->f);
    if (!ok) {
        free(t->s);
        return NULL;
    }
    return t->s;
}

char *sweep_header(const study *st, sweep_fmt f)
{
    text t;
    if ((f != SWEEP_CSV && f != SWEEP_TABLE) || !text_open(&t))
        return NULL;
    if (f == SWEEP_CSV) {
        /* the comment lines of every hevsim CSV (csv.h): the study's vehicle,
        ** cycles and strategies, comma-separated (a --resume checks them too) */
        char cycles[1024] = "", ems[1024] = "";
        for (int i = 0; i < st->n_cycles; ++i)
            snprintf(cycles + strlen(cycles), sizeof cycles - strlen(cycles), "%s%s",
                     i ? "," : "", st->cycle_name[i]);
        for (int i = 0; i < st->n_ems; ++i)
            snprintf(ems + strlen(ems), sizeof ems - strlen(ems), "%s%s", i ? "," : "",
                     st->ems[i] ? st->ems[i] : "the vehicle's own");
        const hev_sim_mode mode = cli_mode(st->forward, st->dynamic);
        const hev_csv_meta m = {st->vehicle, cycles, cli_mode_name(mode), ems,
                                st->dt > 0.0 ? st->dt : cli_default_dt(mode)};
        hev_csv_write_meta(t.f, &m);
        fprintf(t.f, "variant,cycle,ems");
        for (int i = 0; i < st->n_keys; ++i)
            fprintf(t.f, ",%s", st->key[i].key);
        fprintf(t.f, ",%s%s%s,error\n", csv_cols, st->perf ? "," : "",
                st->perf ? csv_perf_cols : "");
    } else {
        fprintf(t.f, "%-12s %-14s", "cycle", "ems");
        for (int i = 0; i < st->n_keys; ++i)
            fprintf(t.f, " %14.14s", st->key[i].key);
        fprintf(t.f, " %10s %10s %9s %9s %8s %6s%s\n", "L/100km", "SOC-corr.", "g CO2/km",
                "Wh/km", "SOC end", "miss", st->perf ? "  0-60 s" : "");
    }
    return text_close(&t);
}

/* An error message on one CSV field: no comma, quote or line break. */
static void csv_safe(const char *msg, char *buf, size_t size)
{
    snprintf(buf, size, "%s", msg);
    for (char *p = buf; *p; ++p)
        if (*p == ',' || *p == '"' || *p == '\n' || *p == '\r')
            *p = *p == ',' ? ';' : ' ';
}

static double t_reached(double t)
{
    return t; /* < 0: not reached in 60 s, written as -1 */
}

/* ",value" when the vehicle has it, else "," (an empty field). */
static void field(FILE *f, bool has, const char *fmt, double v)
{
    fputc(',', f);
    if (has)
        fprintf(f, fmt, v);
}

static void csv_row(FILE *f, const study *st, long k, const char *cycle,
                    const study_values *v, const study_result *r)
{
    fprintf(f, "%ld,%s,%s", k, cycle, r->ems);
    for (int i = 0; i < v->n; ++i)
        fprintf(f, ",%s", v->text[i]);
    if (r->status != CLI_EXIT_OK) {
        char msg[sizeof r->error];
        csv_safe(r->error, msg, sizeof msg);
        for (int i = 0; i < 16 + (st->perf ? 4 : 0); ++i)
            fputc(',', f);
        fprintf(f, ",%s\n", msg);
        return;
    }
    const hev_results *x = &r->r;
    /* what the vehicle lacks is an empty field (docs/cli.md): a BEV's fuel
    ** and engine figures, a conventional car's store figures */
    const bool e = r->has_engine, s = r->has_store;
    fprintf(f, ",%.3f,%.6f", r->mass_kg, x->distance_m / 1000.0);
    field(f, e, "%.6f", x->fuel_l_per_100km);
    field(f, e, "%.6f", x->fuel_l_per_100km_soc_corrected);
    field(f, e, "%.4f", x->mpg_us);
    field(f, e, "%.4f", x->co2_g_per_km);
    field(f, s, "%.4f", x->elec_wh_per_km);
    field(f, s, "%.6f", x->soc_initial);
    field(f, s, "%.6f", x->soc_final);
    fprintf(f, ",%d,%.4f,%.3e", x->trace_miss ? 1 : 0, x->max_speed_shortfall_mps,
            x->audit.residual_rel);
    field(f, isfinite(r->mpgge), "%.4f", r->mpgge);
    field(f, e, "%.0f", (double)x->engine_starts);
    field(f, e, "%.4f", x->engine_start_fuel_g);
    fprintf(f, ",%d", x->gear_shifts);
    if (st->perf)
        fprintf(f, ",%.3f,%.3f,%.2f,%.3f", t_reached(r->perf.t_0_60mph_s),
                t_reached(r->perf.t_0_100kmh_s), r->perf.top_speed_mps * HEV_MPS_TO_KMH,
                r->perf.gradeability * 100.0);
    fprintf(f, ",\n");
}

/* A table cell of width w: the value, or "-" for what the vehicle lacks. */
static void cell(FILE *f, bool has, int w, int prec, double v)
{
    if (has)
        fprintf(f, " %*.*f", w, prec, v);
    else
        fprintf(f, " %*s", w, "-");
}

static void table_row(FILE *f, const study *st, const char *cycle, const study_values *v,
                      const study_result *r)
{
    fprintf(f, "%-12s %-14s", cycle, r->ems);
    for (int i = 0; i < v->n; ++i)
        fprintf(f, " %14.14s", v->text[i]);
    if (r->status != CLI_EXIT_OK) {
        fprintf(f, " failed: %s\n", r->error);
        return;
    }
    const hev_results *x = &r->r;
    const bool e = r->has_engine, s = r->has_store;
    cell(f, e, 10, 3, x->fuel_l_per_100km);
    cell(f, e, 10, 3, x->fuel_l_per_100km_soc_corrected);
    cell(f, e, 9, 1, x->co2_g_per_km);
    cell(f, s, 9, 1, x->elec_wh_per_km);
    cell(f, s, 8, 4, x->soc_final);
    fprintf(f, " %6s", x->trace_miss ? "yes" : "no");
    if (st->perf)
        fprintf(f, " %8.2f", r->perf.t_0_60mph_s);
    fputc('\n', f);
}

/* {"KEY":"value",...} of a point. */
static cJSON *set_json(const study_values *v)
{
    cJSON *set = cJSON_CreateObject();
    for (int i = 0; set && i < v->n; ++i)
        cJSON_AddStringToObject(set, v->ov[i].key, v->text[i]);
    return set;
}

/* One JSON Lines object: {"variant":k, ...the `run --json` keys..., "set":{...}}. */
static char *json_row(const study *st, long k, const char *cycle, const study_values *v,
                      const study_result *r, const hev_vehicle *veh)
{
    cJSON *o;
    if (r->status == CLI_EXIT_OK && veh) {
        o = cli_results_json(veh, cycle, r->ems, cli_mode(st->forward, st->dynamic), &r->r);
        cli_json_num(o, "mass_kg", r->mass_kg);
        if (r->has_perf) {
            cJSON *p = cJSON_AddObjectToObject(o, "perf");
            cli_json_num(p, "t_0_60mph_s", r->perf.t_0_60mph_s);
            cli_json_num(p, "t_0_100kmh_s", r->perf.t_0_100kmh_s);
            cli_json_num(p, "top_speed_kmh", r->perf.top_speed_mps * HEV_MPS_TO_KMH);
            cli_json_num(p, "gradeability_pct", r->perf.gradeability * 100.0);
        }
    } else {
        o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "cycle", cycle);
        cJSON_AddStringToObject(o, "ems", r->ems);
        cJSON_AddStringToObject(o, "error", r->error);
    }
    cJSON_AddItemToObject(o, "set", set_json(v));
    char *body = cJSON_PrintUnformatted(o);
    cJSON_Delete(o);
    if (!body)
        return NULL;
    size_t n = strlen(body) + 48;
    char *line = malloc(n);
    if (line) /* the variant first, so that a reader (and --resume) finds it at once */
        snprintf(line, n, "{\"variant\":%ld%s%s\n", k, body[1] == '}' ? "" : ",", body + 1);
    free(body);
    return line;
}

static char *format(const study *st, long k, const char *cycle, const study_values *v,
                    const study_result *r, const hev_vehicle *veh, sweep_fmt f)
{
    if (f == SWEEP_JSONL)
        return json_row(st, k, cycle, v, r, veh);
    text t;
    if (f == SWEEP_NONE || !text_open(&t))
        return NULL;
    if (f == SWEEP_CSV)
        csv_row(t.f, st, k, cycle, v, r);
    else
        table_row(t.f, st, cycle, v, r);
    return text_close(&t);
}

void sweep_run_variant(const study *st, long k, sweep_fmt out_fmt, sweep_fmt file_fmt,
                       sweep_row *row)
{
    memset(row, 0, sizeof *row);
    int c, e;
    long p;
    study_variant(st, k, &c, &e, &p);
    study_values v;
    study_point_values(st, p, &v);
    study_result r;
    hev_vehicle *veh = NULL;
    study_eval(st, v.ov, v.n, &st->cycle[c], st->ems[e], st->perf, &r, &veh);
    row->failed = r.status != CLI_EXIT_OK;
    if (r.status == CLI_EXIT_RESOURCE) { /* a limit: the study cannot go on as given */
        row->fatal = r.status;
        row->msg = strdup(r.error);
    }
    row->out = format(st, k, st->cycle[c].name, &v, &r, veh, out_fmt);
    row->file = format(st, k, st->cycle[c].name, &v, &r, veh, file_fmt);
    if ((out_fmt != SWEEP_NONE && !row->out) || (file_fmt != SWEEP_NONE && !row->file)) {
        row->fatal = CLI_EXIT_FAIL;
        free(row->msg);
        row->msg = strdup("out of memory (formatting a row)");
    }
    hev_vehicle_free(veh);
}

/* Whether line (a complete row of the file) is variant k of this study. */
static bool row_matches(const study *st, const char *line, sweep_fmt f, long k)
{
    int c, e;
    long p;
    study_variant(st, k, &c, &e, &p);
    study_values v;
    study_point_values(st, p, &v);
    char want[256];
    if (f == SWEEP_JSONL) {
        snprintf(want, sizeof want, "{\"variant\":%ld,", k);
        if (strncmp(line, want, strlen(want)))
            return false;
        cJSON *set = set_json(&v);
        char *s = set ? cJSON_PrintUnformatted(set) : NULL;
        cJSON_Delete(set);
        bool ok = s && strstr(line, s);
        free(s);
        snprintf(want, sizeof want, "\"cycle\":\"%s\"", st->cycle[c].name);
        return ok && strstr(line, want);
    }
    snprintf(want, sizeof want, "%ld,%s,", k, st->cycle[c].name);
    if (strncmp(line, want, strlen(want)))
        return false;
    const char *q = strchr(line + strlen(want), ','); /* after the strategy */
    for (int i = 0; q && i < v.n; ++i) {
        size_t n = strlen(v.text[i]);
        if (strncmp(q + 1, v.text[i], n) || q[1 + n] != ',')
            return false;
        q += 1 + n;
    }
    return q != NULL;
}

/* Reads the whole file at path into *buf (NUL-terminated). */
static int read_all(const char *path, char **buf, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return errno == ENOENT ? 1 : -1;
    text t;
    if (!text_open(&t)) {
        fclose(f);
        return -1;
    }
    char chunk[65536];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, f)) > 0)
        fwrite(chunk, 1, n, t.f);
    bool bad = ferror(f);
    fclose(f);
    *buf = text_close(&t);
    *len = *buf ? strlen(*buf) : 0;
    return bad || !*buf ? -1 : 0;
}

int sweep_resume_scan(const study *st, const char *path, sweep_fmt f, long *done)
{
    *done = 0;
    char *buf = NULL;
    size_t len = 0;
    int got = read_all(path, &buf, &len);
    if (got == 1)
        return CLI_EXIT_OK;
    if (got < 0) {
        free(buf);
        return cli_usage_error("sweep: --resume %s: cannot read the file (%s)", path,
                               strerror(errno ? errno : EIO));
    }
    int rc = CLI_EXIT_OK;
    size_t pos = 0, keep = 0;
    char *head = sweep_header(st, f);
    if (head && len) {
        size_t hl = strlen(head);
        if (len < hl || strncmp(buf, head, hl))
            rc = cli_usage_error("sweep: --resume %s: its header is not this study's (other "
                                 "keys or options); give a new file",
                                 path);
        pos = keep = hl;
    }
    while (rc == CLI_EXIT_OK && pos < len) {
        char *nl = memchr(buf + pos, '\n', len - pos);
        if (!nl) /* an interrupted last line: written again */
            break;
        *nl = '\0';
        if (*done >= st->n_variants || !row_matches(st, buf + pos, f, *done))
            rc = cli_usage_error("sweep: --resume %s: row %ld is not variant %ld of this study "
                                 "(other values, seed or order); give a new file",
                                 path, *done + 1, *done);
        pos = (size_t)(nl - buf) + 1;
        if (rc == CLI_EXIT_OK) {
            keep = pos;
            ++*done;
        }
    }
    free(head);
    free(buf);
    if (rc == CLI_EXIT_OK && keep < len && truncate(path, (off_t)keep) != 0)
        rc = cli_usage_error("sweep: --resume %s: cannot cut its unfinished last line (%s)",
                             path, strerror(errno));
    return rc;
}
