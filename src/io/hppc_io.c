/* hppc_io.c - HPPC voltage/current records as CSV `time_s,current_a,voltage_v`:
** reading on the shared CSV reader (csv.h) and writing (see hppc.h,
** docs/hppc.md). The test and the identification are components/hppc.c. */
#include "hevsim/hppc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/csv.h"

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
