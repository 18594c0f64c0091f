/*
** plot_csv.c - reads a hevsim CSV (header with names and units, numeric
** rows) for `hevsim plot`, with located errors (see plot.h): the shared
** table reader of csv.h.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/units.h"
#include "plot.h"

hev_status plot_table_read(const char *path, plot_table *t, hev_error *err)
{
    return hev_csv_table_read(path, t, err);
}

void plot_table_free(plot_table *t)
{
    hev_csv_table_free(t);
}

int plot_table_find(const plot_table *t, const char *name)
{
    return hev_csv_table_find(t, name);
}

/* ---- the comment lines ---------------------------------------------------- */

/* Copies the value of "# key: value" (line of len bytes) into dst when the
** line is that key's; "-" (not applicable) gives "". */
static void meta_value(const char *line, size_t len, const char *key, char *dst, size_t size)
{
    size_t kl = strlen(key);
    if (len < kl + 4 || strncmp(line, "# ", 2) || strncmp(line + 2, key, kl) ||
        strncmp(line + 2 + kl, ": ", 2))
        return;
    const char *v = line + kl + 4;
    size_t n = len - kl - 4;
    while (n > 0 && (v[n - 1] == '\r' || v[n - 1] == ' '))
        --n;
    if (n == 1 && v[0] == '-')
        n = 0;
    if (n >= size)
        n = size - 1;
    memcpy(dst, v, n);
    dst[n] = '\0';
}

void plot_meta_read(const char *path, plot_meta *m)
{
    memset(m, 0, sizeof *m);
    hev_csv_text tx;
    if (hev_csv_text_load(path, &tx) != HEV_OK || !tx.s) {
        hev_csv_text_free(&tx);
        return;
    }
    const char *p = tx.s, *end = tx.s + tx.len;
    while (p < end && *p == '#') { /* the opening comment lines only */
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t len = (size_t)((nl ? nl : end) - p);
        meta_value(p, len, "vehicle", m->vehicle, sizeof m->vehicle);
        meta_value(p, len, "cycle", m->cycle, sizeof m->cycle);
        meta_value(p, len, "mode", m->mode, sizeof m->mode);
        meta_value(p, len, "ems", m->ems, sizeof m->ems);
        meta_value(p, len, "dt", m->dt, sizeof m->dt);
        p = nl ? nl + 1 : end;
    }
    hev_csv_text_free(&tx);
}

/* ---- a text column as codes -------------------------------------------------- */

/* The code of name (len bytes), added after the known ones if new; -1: full. */
static int code_of(plot_codes *c, const char *name, int len)
{
    if (len > (int)sizeof c->name[0] - 1)
        len = (int)sizeof c->name[0] - 1;
    for (int i = 0; i < c->nname; ++i)
        if ((int)strlen(c->name[i]) == len && !strncmp(c->name[i], name, (size_t)len))
            return i;
    if (c->nname == PLOT_MAX_NAMES)
        return -1;
    memcpy(c->name[c->nname], name, (size_t)len);
    c->name[c->nname][len] = '\0';
    return c->nname++;
}

/* The dialect of hev_csv_table_read (csv.c): blanks trimmed, '#' comments. */
static const hev_csv_dialect codes_dialect = {.lead = " \t\n\v\f\r", .trail = " \t\n\v\f\r",
                                              .comment = '#', .skip_blank = true};

/*
** Reads the rows again (the table keeps no text) and codes column col's
** fields; the table was read from the same file, so the rows and their
** fields are those it checked.
*/
hev_status plot_codes_read(const char *path, const plot_table *t, int col,
                           const char *const *order, plot_codes *c, hev_error *err)
{
    memset(c, 0, sizeof *c);
    for (int i = 0; order && order[i]; ++i)
        code_of(c, order[i], (int)strlen(order[i]));
    c->code = calloc((size_t)(t->nrow > 0 ? t->nrow : 1), sizeof *c->code);
    if (!c->code)
        return hev_error_set(err, HEV_ERR_NOMEM, path, 0, 0, NULL, "out of memory");
    hev_csv_text tx;
    hev_status s = hev_csv_text_load_err(path, &tx, "cannot open", err);
    if (s != HEV_OK) {
        plot_codes_free(c);
        return s;
    }
    hev_csv_reader r;
    hev_csv_reader_init(&r, path, tx.s, tx.len, &codes_dialect);
    int row = -1; /* the header first */
    while (s == HEV_OK && hev_csv_next(&r, err)) {
        if (row >= 0 && row < t->nrow && col < r.nfield) {
            const hev_csv_field *f = &r.field[col];
            int k = code_of(c, f->s, f->len);
            if (k < 0)
                s = hev_error_set(err, HEV_ERR_PARSE, path, r.line, f->col, t->col[col].name,
                                  "more than %d different values: not a mode column",
                                  PLOT_MAX_NAMES);
            else
                c->code[row] = k;
        }
        ++row;
    }
    if (s == HEV_OK)
        s = r.status;
    if (s == HEV_OK && row != t->nrow)
        s = hev_error_set(err, HEV_ERR_IO, path, 0, 0, NULL, "the file changed while read");
    hev_csv_reader_free(&r);
    hev_csv_text_free(&tx);
    if (s != HEV_OK)
        plot_codes_free(c);
    return s;
}

void plot_codes_free(plot_codes *c)
{
    free(c->code);
    memset(c, 0, sizeof *c);
}

/* ---- the run's figures ------------------------------------------------------- */

static const plot_column *numeric_col(const plot_table *t, const char *name)
{
    int c = plot_table_find(t, name);
    return c >= 0 && t->col[c].numeric ? &t->col[c] : NULL;
}

void plot_headline(const plot_table *t, char *buf, size_t size)
{
    buf[0] = '\0';
    const plot_column *tc = numeric_col(t, "time_s"), *vc = numeric_col(t, "speed_mps");
    if (!tc || !vc || t->nrow < 2)
        return;
    const plot_column *fc = numeric_col(t, "fuel_cum_l"), *pc = numeric_col(t, "store_power_w"),
                      *sc = numeric_col(t, "soc");
    double dist = 0.0, e_out = 0.0;
    for (int i = 1; i < t->nrow; ++i) {
        double dt = tc->v[i] - tc->v[i - 1];
        dist += vc->v[i] * dt;
        if (pc)
            e_out -= pc->v[i] * dt; /* > 0 charges the store */
    }
    const double km = dist / 1000.0;
    size_t n = (size_t)snprintf(buf, size, "%.2f km", km);
    const double fuel = fc ? fc->v[t->nrow - 1] : 0.0;
    if (n < size && km > 0.0 && fuel > 0.0)
        n += (size_t)snprintf(buf + n, size - n, ", %.2f L/100 km%s", fuel / km * 100.0,
                              sc ? " (not SOC-corrected)" : "");
    else if (n < size && km > 0.0 && pc)
        n += (size_t)snprintf(buf + n, size - n, ", %.1f Wh/km", e_out / HEV_WH_J / km);
    if (n < size && sc)
        snprintf(buf + n, size - n, ", SOC %.1f -> %.1f %%", 100.0 * sc->v[0],
                 100.0 * sc->v[t->nrow - 1]);
}

void plot_subtitle(const plot_meta *m, const plot_table *t, bool names, char *buf,
                   size_t size)
{
    char head[256];
    plot_headline(t, head, sizeof head);
    size_t n = 0;
    buf[0] = '\0';
    const bool how = m->ems[0] || m->mode[0] || m->dt[0]; /* "(ems, mode, dt S)" */
    if (m->vehicle[0] && names)
        n = (size_t)snprintf(buf, size, "%s on %s%s", m->vehicle, m->cycle[0] ? m->cycle : "?",
                             how ? " " : "");
    if (how && n < size)
        n += (size_t)snprintf(buf + n, size - n, "(%s%s%s%s%s)", m->ems,
                              m->ems[0] && (m->mode[0] || m->dt[0]) ? ", " : "", m->mode,
                              m->mode[0] && m->dt[0] ? ", " : "", m->dt[0] ? "dt " : "");
    if (how && m->dt[0] && n > 0 && n < size) { /* the step before the ')' */
        --n;
        n += (size_t)snprintf(buf + n, size - n, "%s)", m->dt);
    }
    if (head[0] && n < size)
        snprintf(buf + n, size - n, "%s%s", n ? ": " : "", head);
}
