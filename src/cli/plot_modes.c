/*
** plot_modes.c - `hevsim plot RUN.csv --modes`: the run's operating mode
** and gear against time, under its speed. The `mode` column is text: its
** names become rows (the library's modes in their order, hev_mode_name,
** then any other name met), each step a bar of its mode's colour; the gear
** is drawn as steps (row i holds the step that ends at its time, so it
** applies from the row before). Each row's label gives the time in it.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "cli.h"
#include "hevsim/powertrain.h"
#include "hevsim/units.h"
#include "plot.h"

struct plot_modes_fig {
    const plot_table *t;
    plot_codes modes;
    const plot_column *time, *speed, *trace, *gear;
    double mode_s[PLOT_MAX_NAMES];
    int gear_lo, gear_hi;
};

static const plot_column *num(const plot_table *t, const char *name)
{
    int c = plot_table_find(t, name);
    return c >= 0 && t->col[c].numeric ? &t->col[c] : NULL;
}

int plot_modes_prepare(const char *path, const plot_table *t, plot_modes_fig **out)
{
    *out = NULL;
    int cm = plot_table_find(t, "mode");
    const plot_column *time = num(t, "time_s");
    if (cm < 0 || !time) {
        fprintf(stderr, "%s: --modes: no column '%s' (give a run's CSV: hevsim run ... --out)\n",
                t->file, cm < 0 ? "mode" : "time_s");
        return CLI_EXIT_INPUT;
    }
    if (t->col[cm].numeric) {
        fprintf(stderr, "%s:%d:%d: mode: --modes: the mode column holds numbers, expected "
                        "mode names\n", t->file, t->col[cm].first_line, t->col[cm].first_col);
        return CLI_EXIT_INPUT;
    }
    plot_modes_fig *f = calloc(1, sizeof *f);
    if (!f)
        return cli_nomem("plot", "--modes");
    const char *order[HEV_MODE_COUNT + 1];
    for (int i = 0; i < HEV_MODE_COUNT; ++i)
        order[i] = hev_mode_name((hev_mode)i);
    order[HEV_MODE_COUNT] = NULL;
    hev_error err;
    if (plot_codes_read(path, t, cm, order, &f->modes, &err) != HEV_OK) {
        free(f);
        return cli_fail(&err);
    }
    f->t = t;
    f->time = time;
    f->speed = num(t, "speed_mps");
    f->trace = num(t, "speed_trace_mps");
    f->gear = num(t, "gear");
    f->gear_lo = 1 << 30;
    f->gear_hi = -(1 << 30);
    for (int i = 1; i < t->nrow; ++i) {
        f->mode_s[f->modes.code[i]] += time->v[i] - time->v[i - 1];
        if (f->gear) {
            int g = (int)lround(f->gear->v[i]);
            f->gear_lo = g < f->gear_lo ? g : f->gear_lo;
            f->gear_hi = g > f->gear_hi ? g : f->gear_hi;
        }
    }
    if (f->gear && f->gear_hi <= f->gear_lo)
        f->gear = NULL; /* one gear throughout: no stepped gearbox to show */
    *out = f;
    return CLI_EXIT_OK;
}

void plot_modes_free(plot_modes_fig *f)
{
    if (!f)
        return;
    plot_codes_free(&f->modes);
    free(f);
}

/* Map-0 colour of a mode by name (the same mode always the same colour). */
static int mode_colour(const char *name, int k)
{
    static const char *const names[] = {"standstill", "electric", "engine", "assist", "charge",
                                        "regen"};
    static const int col[] = {PLOT_C_GRID, PLOT_C_SERIES + 3, PLOT_C_SERIES + 0,
                              PLOT_C_SERIES + 1, PLOT_C_SERIES + 4, PLOT_C_SERIES + 5};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i)
        if (!strcmp(name, names[i]))
            return col[i];
    return plot_series_colour(k);
}

static void draw_speed(const plot_modes_fig *f, double x0, double x1)
{
    const plot_table *t = f->t;
    double hi = 1.0;
    for (int i = 0; i < t->nrow; ++i) {
        hi = fmax(hi, HEV_MPS_TO_KMH * (f->speed ? f->speed->v[i] : 0.0));
        hi = fmax(hi, HEV_MPS_TO_KMH * (f->trace ? f->trace->v[i] : 0.0));
    }
    plwind(x0, x1, 0.0, 1.08 * hi);
    plcol0(PLOT_C_GRID);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    plcol0(PLOT_C_AXES);
    plbox("bcst", 0.0, 0, "bcnstv", 0.0, 0);
    plmtex("l", 5.0, 0.5, 0.5, "speed (km/h)");
    PLFLT *y = malloc((size_t)t->nrow * sizeof *y);
    const plot_column *c = f->speed ? f->speed : f->trace;
    if (!y || !c) {
        free(y);
        return;
    }
    for (int i = 0; i < t->nrow; ++i)
        y[i] = HEV_MPS_TO_KMH * c->v[i];
    plcol0(PLOT_C_SERIES + 1);
    plwidth(1.4);
    plline(t->nrow, f->time->v, y);
    plwidth(1.0);
    free(y);
}

/* The modes' rows: one bar per run of equal mode, the top row the first. */
static void draw_mode_rows(const plot_modes_fig *f, double x0, double x1, bool last)
{
    const int nm = f->modes.nname, n = f->t->nrow;
    const double *t = f->time->v;
    plwind(x0, x1, -0.5, nm - 0.5);
    plcol0(PLOT_C_AXES);
    plbox(last ? "bcnst" : "bcst", 0.0, 0, "bc", 0.0, 0);
    for (int i = 1; i < n;) {
        int k = f->modes.code[i], j = i;
        while (j + 1 < n && f->modes.code[j + 1] == k)
            ++j;
        double y = nm - 1 - k; /* first name on top */
        PLFLT xs[4] = {t[i - 1], t[j], t[j], t[i - 1]},
              ys[4] = {y - 0.38, y - 0.38, y + 0.38, y + 0.38};
        plcol0(mode_colour(f->modes.name[k], k));
        plfill(4, xs, ys);
        i = j + 1;
    }
    plcol0(PLOT_C_AXES);
    char lab[96];
    for (int k = 0; k < nm; ++k) {
        snprintf(lab, sizeof lab, "%s %.0f s", f->modes.name[k], f->mode_s[k]);
        plmtex("lv", 0.6, (nm - 1 - k + 0.5) / nm, 1.0, lab);
    }
}

static void draw_gears(const plot_modes_fig *f, double x0, double x1)
{
    const int n = f->t->nrow;
    plwind(x0, x1, f->gear_lo - 0.5, f->gear_hi + 0.5);
    plcol0(PLOT_C_GRID);
    plbox("g", 0.0, 0, "g", 1.0, 0);
    plcol0(PLOT_C_AXES);
    plbox("bcnst", 0.0, 0, "bcnstv", 1.0, 0);
    plmtex("l", 5.0, 0.5, 0.5, "gear");
    plcol0(PLOT_C_SERIES + 2);
    plwidth(1.6);
    /* one polyline with a corner at each shift only: row i's gear holds over
    ** [t(i-1), t(i)], so a change at row i steps at t(i-1) */
    const double *t = f->time->v, *g = f->gear->v;
    PLFLT *xs = malloc((size_t)(2 * n + 2) * sizeof *xs), *ys = malloc((size_t)(2 * n + 2) * sizeof *ys);
    if (xs && ys && n > 1) {
        int m = 0;
        xs[m] = t[0];
        ys[m++] = g[1];
        for (int i = 2; i < n; ++i)
            if (g[i] != g[i - 1]) {
                xs[m] = t[i - 1];
                ys[m++] = g[i - 1];
                xs[m] = t[i - 1];
                ys[m++] = g[i];
            }
        xs[m] = t[n - 1];
        ys[m++] = g[n - 1];
        plline(m, xs, ys);
    }
    free(xs);
    free(ys);
    plwidth(1.0);
    plcol0(PLOT_C_AXES);
}

void plot_modes_draw(const plot_modes_fig *f, const plot_area *a, const char *title,
                     const char *sub)
{
    const double w = a->x1 - a->x0, h = a->y1 - a->y0;
    const double x0 = f->time->v[0], x1 = f->time->v[f->t->nrow - 1] > x0
                                              ? f->time->v[f->t->nrow - 1] : x0 + 1.0;
    const double vx0 = a->x0 + 0.17 * w, vx1 = a->x1 - 0.03 * w;
    /* heights: speed 3, modes one per name (at least 3), gears 3 (if any) */
    const double nm = f->modes.nname < 3 ? 3 : f->modes.nname;
    const double units = 3.0 + 0.55 * nm + (f->gear ? 3.0 : 0.0);
    const double gap = 0.035 * h, top = a->y1 - 0.11 * h, bottom = a->y0 + 0.09 * h;
    const double u = (top - bottom - gap * (f->gear ? 2 : 1)) / units;
    plschr(0.0, a->ch);
    double y = top;
    plvpor(vx0, vx1, y - 3.0 * u, y);
    draw_speed(f, x0, x1);
    y -= 3.0 * u + gap;
    plvpor(vx0, vx1, y - 0.55 * nm * u, y);
    draw_mode_rows(f, x0, x1, !f->gear);
    y -= 0.55 * nm * u + gap;
    if (f->gear) {
        plvpor(vx0, vx1, y - 3.0 * u, y);
        draw_gears(f, x0, x1);
    }
    plmtex("b", 3.0, 0.5, 0.5, "time (s)");
    plot_area ta = *a;
    ta.x0 = vx0;
    plot_titles(&ta, top + 0.01 * h, title, sub);
}
