/*
** plot_csv.c - reads a hevsim CSV (header with names and units, numeric
** rows) for `hevsim plot`, with located errors (see plot.h).
*/
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"

/* One field of a line: [b, e) after trimming blanks; col is 1-based. */
typedef struct field {
    char *b;
    char *e;
    int col;
} field;

/*
** Splits line in place at commas (no quoting: hevsim writes none). Returns
** the number of fields found, storing at most cap of them.
*/
static int split(char *line, field *f, int cap)
{
    int n = 0;
    char *p = line;
    for (;;) {
        char *b = p;
        while (*p && *p != ',')
            ++p;
        char *e = p;
        while (b < e && isspace((unsigned char)*b))
            ++b;
        while (e > b && isspace((unsigned char)e[-1]))
            --e;
        if (n < cap) {
            f[n].b = b;
            f[n].e = e;
            f[n].col = (int)(b - line) + 1;
        }
        ++n;
        if (!*p)
            break;
        ++p;
    }
    return n;
}

/* Strips the line end (\n, \r\n); true if nothing but blanks remains. */
static bool chomp_blank(char *line)
{
    size_t n = strlen(line);
    while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r'))
        line[--n] = '\0';
    for (size_t i = 0; i < n; ++i)
        if (!isspace((unsigned char)line[i]))
            return false;
    return true;
}

/* A number filling the whole field: 1 finite, 2 a number but not finite
** (nan, inf, overflow), 0 not a number. */
static int parse_num(const field *f, double *v)
{
    if (f->b == f->e)
        return 0;
    char save = *f->e;
    *f->e = '\0';
    char *end = NULL;
    errno = 0;
    double x = strtod(f->b, &end);
    int r = end != f->e ? 0 : errno == ERANGE || !isfinite(x) ? 2 : 1;
    *f->e = save;
    *v = x;
    return r;
}

void plot_table_free(plot_table *t)
{
    if (!t)
        return;
    for (int i = 0; i < t->ncol; ++i) {
        free(t->col[i].name);
        free(t->col[i].v);
    }
    free(t->col);
    memset(t, 0, sizeof *t);
}

int plot_table_find(const plot_table *t, const char *name)
{
    for (int i = 0; i < t->ncol; ++i)
        if (!strcmp(t->col[i].name, name))
            return i;
    return -1;
}

static hev_status read_header(plot_table *t, char *line, field *f, int cap, hev_error *err)
{
    int n = split(line, f, cap);
    if (n > cap)
        return hev_error_set(err, HEV_ERR_PARSE, t->file, 1, f[cap - 1].col, NULL,
                             "more than %d columns", cap);
    t->col = calloc((size_t)n, sizeof *t->col);
    if (!t->col)
        return hev_error_set(err, HEV_ERR_NOMEM, t->file, 1, 1, NULL, "out of memory");
    for (int i = 0; i < n; ++i) {
        size_t len = (size_t)(f[i].e - f[i].b);
        if (len == 0)
            return hev_error_set(err, HEV_ERR_PARSE, t->file, 1, f[i].col, NULL,
                                 "column %d has no name", i + 1);
        char *name = malloc(len + 1);
        if (!name)
            return hev_error_set(err, HEV_ERR_NOMEM, t->file, 1, f[i].col, NULL,
                                 "out of memory");
        memcpy(name, f[i].b, len);
        name[len] = '\0';
        t->col[i].name = name;
        t->col[i].header_col = f[i].col;
        t->ncol = i + 1;
        for (int j = 0; j < i; ++j)
            if (!strcmp(t->col[j].name, name))
                return hev_error_set(err, HEV_ERR_PARSE, t->file, 1, f[i].col, name,
                                     "column name repeated (first at column %d)",
                                     t->col[j].header_col);
        /* a header of numbers is a missing header */
        double x;
        if (parse_num(&f[i], &x) == 1)
            return hev_error_set(err, HEV_ERR_PARSE, t->file, 1, f[i].col, NULL,
                                 "'%s' is a number: the first line must name the columns",
                                 name);
    }
    return HEV_OK;
}

/* Appends row values (numeric columns) at index t->nrow, growing the arrays. */
static hev_status add_row(plot_table *t, const field *f, int line, int *cap, hev_error *err)
{
    if (t->nrow == *cap) {
        int nc = *cap ? 2 * *cap : 1024;
        for (int i = 0; i < t->ncol; ++i) {
            if (!t->col[i].numeric)
                continue;
            double *v = realloc(t->col[i].v, (size_t)nc * sizeof *v);
            if (!v)
                return hev_error_set(err, HEV_ERR_NOMEM, t->file, line, 1, NULL,
                                     "out of memory");
            t->col[i].v = v;
        }
        *cap = nc;
    }
    for (int i = 0; i < t->ncol; ++i) {
        if (!t->col[i].numeric)
            continue;
        double x;
        if (parse_num(&f[i], &x) != 1) {
            int len = (int)(f[i].e - f[i].b);
            if (len == 0)
                return hev_error_set(err, HEV_ERR_PARSE, t->file, line, f[i].col,
                                     t->col[i].name, "empty value, expected a number");
            return hev_error_set(err, HEV_ERR_PARSE, t->file, line, f[i].col, t->col[i].name,
                                 "'%.*s' is not a finite number", len > 40 ? 40 : len,
                                 f[i].b);
        }
        t->col[i].v[t->nrow] = x;
    }
    t->nrow++;
    return HEV_OK;
}

#define PLOT_MAX_COLUMNS 512

static hev_status read_all(FILE *fp, plot_table *t, field *f, hev_error *err)
{
    char *line = NULL;
    size_t size = 0;
    int lineno = 0, cap = 0;
    bool have_header = false;
    hev_status s = HEV_OK;
    while (getline(&line, &size, fp) != -1) {
        ++lineno;
        if (chomp_blank(line)) {
            if (!have_header) {
                s = hev_error_set(err, HEV_ERR_PARSE, t->file, lineno, 1, NULL,
                                  "blank line where the header (column names) should be");
                break;
            }
            continue; /* blank lines between or after rows are harmless */
        }
        if (!have_header) {
            if ((s = read_header(t, line, f, PLOT_MAX_COLUMNS, err)) != HEV_OK)
                break;
            have_header = true;
            continue;
        }
        int n = split(line, f, PLOT_MAX_COLUMNS);
        if (n != t->ncol) {
            int col = n > t->ncol && t->ncol < PLOT_MAX_COLUMNS ? f[t->ncol].col
                                                                 : (int)strlen(line) + 1;
            s = hev_error_set(err, HEV_ERR_PARSE, t->file, lineno, col, NULL,
                              "%d field%s, the header names %d columns", n,
                              n == 1 ? "" : "s", t->ncol);
            break;
        }
        if (t->nrow == 0) /* the first row decides which columns are numbers */
            for (int i = 0; i < t->ncol; ++i) {
                double x;
                t->col[i].numeric = parse_num(&f[i], &x) != 0;
                t->col[i].first_line = lineno;
                t->col[i].first_col = f[i].col;
            }
        if ((s = add_row(t, f, lineno, &cap, err)) != HEV_OK)
            break;
    }
    if (s == HEV_OK && ferror(fp))
        s = hev_error_set(err, HEV_ERR_IO, t->file, 0, 0, NULL, "read error: %s",
                          strerror(errno));
    else if (s == HEV_OK && !have_header)
        s = hev_error_set(err, HEV_ERR_PARSE, t->file, 1, 1, NULL,
                          "empty file: expected a header naming the columns");
    else if (s == HEV_OK && t->nrow == 0)
        s = hev_error_set(err, HEV_ERR_PARSE, t->file, lineno + 1, 1, NULL,
                          "no data rows after the header");
    free(line);
    return s;
}

hev_status plot_table_read(const char *path, plot_table *t, hev_error *err)
{
    hev_error_clear(err);
    memset(t, 0, sizeof *t);
    snprintf(t->file, sizeof t->file, "%s", path);
    FILE *fp = fopen(path, "r");
    if (!fp)
        return hev_error_set(err, HEV_ERR_IO, path, 0, 0, NULL, "cannot read: %s",
                             strerror(errno));
    field *f = malloc(PLOT_MAX_COLUMNS * sizeof *f);
    hev_status s = f ? read_all(fp, t, f, err)
                     : hev_error_set(err, HEV_ERR_NOMEM, path, 0, 0, NULL, "out of memory");
    free(f);
    fclose(fp);
    if (s != HEV_OK)
        plot_table_free(t);
    return s;
}
