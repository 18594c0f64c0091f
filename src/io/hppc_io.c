/* hppc_io.c - HPPC voltage/current records as CSV `time_s,current_a,voltage_v`:
** reading on the shared CSV reader (csv.h) and writing (see hppc.h,
** docs/hppc.md). The test and the identification are components/hppc.c. */
#include "hevsim/hppc.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/csv.h"
#include "hevsim/numerics.h"
#include "io/yaml_emit.h"

static const char *const csv_cols[3] = {"time_s", "current_a", "voltage_v"};

/*
** Record CSV: comma-separated, blanks around fields trimmed (a CR before a
** comma too), '#' comments and blank lines skipped; lines are read into a
** 4096-byte buffer, so a line of 4095 bytes or more is too long.
*/
static const hev_csv_dialect record_dialect = {
    .lead = " \t", .trail = " \t\r", .trim_line = true, .comment = '#',
    .skip_blank = true, .max_line = 4095};

hev_status hev_hppc_record_write(const hev_hppc_record *r, FILE *f)
{
    fprintf(f, "time_s,current_a,voltage_v\n");
    for (int k = 0; k < r->n; ++k)
        fprintf(f, "%.10g,%.10g,%.12g\n", r->t[k], r->current[k], r->voltage[k]);
    return ferror(f) ? HEV_ERR_IO : HEV_OK;
}

/* The header line names the three columns, in order. */
static hev_status check_header(const hev_csv_reader *rd, const char *path, hev_error *err)
{
    for (int i = 0; i < 3; ++i) {
        const hev_csv_field *f = &rd->field[i];
        if ((size_t)f->len != strlen(csv_cols[i]) || memcmp(f->s, csv_cols[i], (size_t)f->len))
            return hev_error_set(err, HEV_ERR_PARSE, path, rd->line, f->col, csv_cols[i],
                                 "header column %d must be '%s', found '%.*s'", i + 1,
                                 csv_cols[i], f->len, f->s);
    }
    return HEV_OK;
}

/* Doubles the capacity *cap of the record's arrays (4096 rows at first). */
static bool grow(hev_hppc_record *r, size_t *cap)
{
    size_t nc = *cap ? 2 * *cap : 4096;
    double *a = realloc(r->t, nc * sizeof *a);
    if (a)
        r->t = a;
    double *b = realloc(r->current, nc * sizeof *b);
    if (b)
        r->current = b;
    double *c = realloc(r->voltage, nc * sizeof *c);
    if (c)
        r->voltage = c;
    if (!a || !b || !c)
        return false;
    *cap = nc;
    return true;
}

/* A data line: three finite numbers, time after the previous row's. */
static hev_status add_row(hev_hppc_record *r, size_t *cap, const hev_csv_reader *rd,
                          const char *path, hev_error *err)
{
    double v[3];
    for (int i = 0; i < 3; ++i) {
        const hev_csv_field *f = &rd->field[i];
        hev_csv_num k = hev_csv_number(f, &v[i]);
        if (k == HEV_CSV_NUM_TINY)
            return hev_error_set(err, HEV_ERR_VALUE, path, rd->line, f->col, csv_cols[i],
                                 "'%.*s' is too small to be represented (write 0)", f->len,
                                 f->s);
        if (k != HEV_CSV_NUM_OK)
            return hev_error_set(err, HEV_ERR_VALUE, path, rd->line, f->col, csv_cols[i],
                                 "'%.*s' is not a finite number", f->len, f->s);
    }
    if (r->n > 0 && !(v[0] > r->t[r->n - 1]))
        return hev_error_set(err, HEV_ERR_VALUE, path, rd->line, 1, csv_cols[0],
                             "time must increase strictly (%g after %g)", v[0],
                             r->t[r->n - 1]);
    if ((size_t)r->n == *cap && !grow(r, cap))
        return hev_error_set(err, HEV_ERR_NOMEM, path, rd->line, 0, NULL, "out of memory");
    r->t[r->n] = v[0];
    r->current[r->n] = v[1];
    r->voltage[r->n] = v[2];
    ++r->n;
    return HEV_OK;
}

/* Reads the lines of text: header, then rows. */
static hev_status read_lines(hev_hppc_record *r, const char *path, const hev_csv_text *txt,
                             hev_error *err)
{
    hev_csv_reader rd;
    hev_csv_reader_init(&rd, path, txt->s, txt->len, &record_dialect);
    bool header = false;
    size_t cap = 0;
    hev_status s = HEV_OK;
    while (s == HEV_OK && hev_csv_next(&rd, err)) {
        if (rd.nfield != 3) {
            s = hev_error_set(err, HEV_ERR_PARSE, path, rd.line, 1, NULL,
                              "expected 3 comma-separated columns (time_s,current_a,"
                              "voltage_v), found %d", rd.nfield);
        } else if (!header) {
            s = check_header(&rd, path, err);
            header = true;
        } else {
            s = add_row(r, &cap, &rd, path, err);
        }
    }
    if (s == HEV_OK)
        s = rd.status;
    if (s == HEV_OK && !header)
        s = hev_error_set(err, HEV_ERR_PARSE, path, rd.line > 0 ? rd.line : 1, 1, NULL,
                          "missing header 'time_s,current_a,voltage_v'");
    if (s == HEV_OK && r->n < 2)
        s = hev_error_set(err, HEV_ERR_VALUE, path, rd.line, 1, NULL,
                          "a record needs at least 2 rows, found %d", r->n);
    hev_csv_reader_free(&rd);
    return s;
}

hev_status hev_hppc_record_load(const char *path, hev_hppc_record *r, hev_error *err)
{
    memset(r, 0, sizeof *r);
    hev_csv_text txt;
    hev_status s = hev_csv_text_load_err(path, &txt, "cannot open", err);
    if (s != HEV_OK)
        return s;
    /* A failed read ends the record where it failed (txt.read_errno is not
    ** an error of its own): the rows before it are judged as the file. */
    s = read_lines(r, path, &txt, err);
    hev_csv_text_free(&txt);
    if (s != HEV_OK)
        hev_hppc_record_free(r);
    return s;
}

/* ---- the identified table as a battery file (libfyaml's emitter) -------- */

hev_hppc_yaml_opts hev_hppc_yaml_opts_default(void)
{
    hev_hppc_yaml_opts o;
    o.name = NULL;
    o.source = NULL;
    o.n_series = 1;
    o.n_parallel = 1;
    o.temp_c = 25.0;
    o.v_min = 0.0;
    o.v_max = 0.0;
    return o;
}

/* key: the field at byte offset off of every point. */
static void yaml_row(hev_yemit *y, struct fy_node *t, const char *key, const hev_hppc_result *r,
                     size_t off)
{
    double v[HEV_HPPC_MAX_POINTS];
    for (int i = 0; i < r->n; ++i)
        v[i] = *(const double *)((const char *)&r->p[i] + off);
    hev_yemit_nums(y, t, key, "%.10g", v, r->n, 1.0, 0.0);
}

/* Every point has both pulses and positive, finite parameters. */
static hev_status check_points(const hev_hppc_result *r, hev_error *err)
{
    for (int i = 0; i < r->n; ++i) {
        const hev_hppc_point *p = &r->p[i];
        if (!p->has_chg || !p->has_dis)
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, NULL,
                                 "no %s pulse identified at SOC %.4g %%",
                                 p->has_chg ? "discharge" : "charge", 100.0 * p->soc);
        const double v[] = {p->v_oc, p->r_ohm_chg, p->r_ohm_dis, p->r_dyn_chg,
                            p->r_dyn_dis, p->c_dyn_chg, p->c_dyn_dis};
        for (size_t k = 0; k < sizeof v / sizeof v[0]; ++k)
            if (!(v[k] > 0) || !isfinite(v[k]))
                return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, NULL,
                                     "identified parameter %zu at SOC %.4g %% is %g "
                                     "(must be > 0)", k, 100.0 * p->soc, v[k]);
    }
    return HEV_OK;
}

/*
** The battery file (the schema of data/batteries/seed_table33.yaml): the
** pack-level tables at the identified SOCs, one temperature, and the
** record's voltage window as cell limits. Built as a libfyaml document and
** emitted, so that a name or note with quotes, colons or newlines (a record
** named we"ird.csv) is escaped.
*/
hev_status hev_hppc_write_battery_yaml(const hev_hppc_result *r, const hev_hppc_yaml_opts *o,
                                       FILE *f, hev_error *err)
{
    if (r->n < 1)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, NULL, "no SOC points identified");
    if (r->n > HEV_HPPC_MAX_POINTS)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, NULL, "too many SOC points");
    if (o->n_series < 1 || o->n_parallel < 1)
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "n_series", "must be >= 1");
    hev_status s = check_points(r, err);
    if (s != HEV_OK)
        return s;
    hev_yemit y;
    if (!hev_yemit_begin(&y))
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    hev_yemit_str(&y, NULL, "kind", "battery");
    hev_yemit_str(&y, NULL, "name", o->name ? o->name : "hppc identified");
    hev_yemit_str(&y, NULL, "source",
                  o->source ? o->source
                            : "identified by hevsim hppc identify from an HPPC voltage/current "
                              "record (docs/hppc.md)");
    hev_yemit_int(&y, NULL, "n_series", o->n_series);
    hev_yemit_int(&y, NULL, "n_parallel", o->n_parallel);
    hev_yemit_num(&y, NULL, "capacity_ah", "%.10g", r->capacity_ah / o->n_parallel);
    struct fy_node *t = hev_yemit_map(&y, NULL, "tables");
    hev_yemit_str(&y, t, "level", "pack");
    hev_yemit_str(&y, t, "out_of_range", "clamp");
    double soc[HEV_HPPC_MAX_POINTS];
    for (int i = 0; i < r->n; ++i) /* percent, 1e-6 % resolution */
        soc[i] = hev_clamp(round(r->p[i].soc * 1e8) / 1e6, 0.0, 100.0);
    hev_yemit_nums(&y, t, "soc_pct", "%.10g", soc, r->n, 1.0, 0.0);
    hev_yemit_nums(&y, t, "temp_c", "%.10g", &o->temp_c, 1, 1.0, 0.0);
    yaml_row(&y, t, "v_oc_v", r, offsetof(hev_hppc_point, v_oc));
    yaml_row(&y, t, "r_ohm_chg_ohm", r, offsetof(hev_hppc_point, r_ohm_chg));
    yaml_row(&y, t, "r_ohm_dis_ohm", r, offsetof(hev_hppc_point, r_ohm_dis));
    yaml_row(&y, t, "r_dyn_chg_ohm", r, offsetof(hev_hppc_point, r_dyn_chg));
    yaml_row(&y, t, "r_dyn_dis_ohm", r, offsetof(hev_hppc_point, r_dyn_dis));
    yaml_row(&y, t, "c_dyn_chg_f", r, offsetof(hev_hppc_point, c_dyn_chg));
    yaml_row(&y, t, "c_dyn_dis_f", r, offsetof(hev_hppc_point, c_dyn_dis));
    if (o->v_min > 0 || o->v_max > 0) {
        struct fy_node *l = hev_yemit_map(&y, NULL, "limits");
        hev_yemit_str(&y, l, "note", "voltage window spanned by the test record");
        if (o->v_min > 0)
            hev_yemit_num(&y, l, "v_cell_min_v", "%.10g", o->v_min / o->n_series);
        if (o->v_max > 0)
            hev_yemit_num(&y, l, "v_cell_max_v", "%.10g", o->v_max / o->n_series);
    }
    return hev_yemit_write(&y, f, err);
}
