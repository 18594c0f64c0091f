/*
** cmd_plot.c - `hevsim plot FILE [--out FIG.svg|.png|.pdf] [--x COLUMN]
** [--y COL1,COL2+COL3,...] [--scatter] [--map engine|mg1|mg2|motor
** [--vehicle V]] [--modes] [--audit] [--title T]`: by default one stacked
** panel per y entry ('+' overlays columns in one panel), drawn with PLplot's
** C API; --map, --modes and --audit draw the figures of plot_map.c,
** plot_modes.c and plot_audit.c. Also used by `hevsim run --plot`.
** See docs/plots.md.
*/
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <plplot.h>

#include "cli.h"
#include "cli_opt.h"
#include "cli_out.h"
#include "plot.h"

/* ---- column names -> axis text -------------------------------------------- */

/*
** Unit suffixes of hevsim column names and how a figure shows them: the
** scale turns the file's value into the shown unit (speeds in km/h, powers
** in kW, forces in kN read better than m/s, W and N). Longest suffix wins.
*/
typedef struct unit_def {
    const char *suffix; /* after the last '_' (or the last few '_' parts) */
    const char *label;
    double scale;
} unit_def;

static const unit_def unit_defs[] = {
    {"g_per_s", "g/s", 1.0},       {"rad_per_s", "rad/s", 1.0},   {"g_per_km", "g/km", 1.0},
    {"wh_per_km", "Wh/km", 1.0},   {"l_per_100km", "L/100 km", 1.0},
    {"mps", "km/h", 3.6},          {"mps2", "m/s²", 1.0},         {"kmh", "km/h", 1.0},
    {"mph", "mph", 1.0},           {"rpm", "rpm", 1.0},           {"nm", "N·m", 1.0},
    {"kw", "kW", 1.0},             {"w", "kW", 1e-3},             {"kn", "kN", 1.0},
    {"n", "kN", 1e-3},             {"a", "A", 1.0},               {"v", "V", 1.0},
    {"l", "L", 1.0},               {"s", "s", 1.0},               {"pct", "%", 1.0},
    {"c", "°C", 1.0},              {"k", "K", 1.0},               {"rad", "rad", 1.0},
    {"m", "m", 1.0},               {"km", "km", 1.0},             {"kg", "kg", 1.0},
    {"g", "g", 1.0},               {"j", "kJ", 1e-3},             {"kj", "kJ", 1.0},
    {"wh", "Wh", 1.0},             {"kwh", "kWh", 1.0},           {"ah", "Ah", 1.0},
    {"ohm", "Ω", 1.0},             {"f", "F", 1.0},
};

/* Legend names for the vehicle run's speed pair (docs/simulation.md). */
static const struct {
    const char *name;
    const char *legend;
} legends[] = {
    {"speed_trace_mps", "trace (cycle)"},
    {"speed_mps", "vehicle"},
};

/* Notes printed above a panel: the sign convention of the store. */
static const struct {
    const char *name;
    const char *note;
} notes[] = {
    {"store_power_w", "> 0 charges the store"},
    {"store_current_a", "> 0 charges the store"},
};

typedef struct col_text {
    char quantity[160]; /* "engine power" */
    const char *unit;   /* "kW", or "" */
    double scale;       /* shown = scale * file value */
} col_text;

static void describe(const char *name, col_text *d)
{
    size_t len = strlen(name), best = 0;
    d->unit = "";
    d->scale = 1.0;
    for (size_t i = 0; i < sizeof unit_defs / sizeof unit_defs[0]; ++i) {
        size_t sl = strlen(unit_defs[i].suffix);
        if (sl + 1 < len && sl > best && name[len - sl - 1] == '_' &&
            !strcmp(name + len - sl, unit_defs[i].suffix)) {
            best = sl;
            d->unit = unit_defs[i].label;
            d->scale = unit_defs[i].scale;
        }
    }
    size_t q = best ? len - best - 1 : len;
    if (q >= sizeof d->quantity)
        q = sizeof d->quantity - 1;
    for (size_t i = 0; i < q; ++i)
        d->quantity[i] = name[i] == '_' ? ' ' : name[i];
    d->quantity[q] = '\0';
    if (!strcmp(name, "fuel_cum_l"))
        snprintf(d->quantity, sizeof d->quantity, "fuel used");
    if (!strcmp(name, "soc")) { /* state of charge, a fraction: shown in % */
        snprintf(d->quantity, sizeof d->quantity, "SOC");
        d->unit = "%";
        d->scale = 100.0;
    }
}


static void axis_label(char *dst, size_t size, const char *quantity, const char *unit)
{
    char raw[256];
    if (unit[0])
        snprintf(raw, sizeof raw, "%s (%s)", quantity, unit);
    else
        snprintf(raw, sizeof raw, "%s", quantity);
    plot_text(dst, size, raw);
}

/* ---- panels ------------------------------------------------------------------ */

typedef plot_panel panel;

static bool all_zero(const plot_column *c, int n)
{
    for (int i = 0; i < n; ++i)
        if (c->v[i] != 0.0)
            return false;
    return true;
}

static void add_single(const plot_table *t, const char *name, int xc, panel *p, int *np)
{
    int c = plot_table_find(t, name);
    if (c >= 0 && c != xc && t->col[c].numeric && !all_zero(&t->col[c], t->nrow) &&
        *np < PLOT_MAX_PANELS) {
        p[*np].n = 1;
        p[*np].col[0] = c;
        ++*np;
    }
}

/*
** Default panels. A vehicle run (it has the trace and the actual speed): the
** two speeds together, engine power, store power, SOC, cumulative fuel,
** leaving out those zero throughout (a BEV's engine, a conventional car's
** store). Any other CSV: every numeric column but x.
*/
void plot_series_default(const plot_table *t, int xc, panel *p, int *np)
{
    *np = 0;
    int vt = plot_table_find(t, "speed_trace_mps"), v = plot_table_find(t, "speed_mps");
    if (vt >= 0 && v >= 0 && vt != xc && v != xc && t->col[vt].numeric && t->col[v].numeric) {
        p[0].n = 2;
        p[0].col[0] = vt;
        p[0].col[1] = v;
        *np = 1;
        static const char *const rest[] = {"engine_power_w", "store_power_w", "soc",
                                           "fuel_cum_l"};
        for (size_t i = 0; i < sizeof rest / sizeof rest[0]; ++i)
            add_single(t, rest[i], xc, p, np);
        return;
    }
    int skipped = 0;
    for (int c = 0; c < t->ncol; ++c) {
        if (c == xc || !t->col[c].numeric)
            continue;
        if (*np == PLOT_MAX_PANELS) {
            ++skipped;
            continue;
        }
        p[*np].n = 1;
        p[*np].col[0] = c;
        ++*np;
    }
    if (skipped)
        fprintf(stderr, "hevsim: plot: %s: drawing the first %d numeric columns, %d more "
                        "left out (choose with --y)\n",
                t->file, PLOT_MAX_PANELS, skipped);
}

static void list_columns(const plot_table *t)
{
    fprintf(stderr, "  columns:");
    for (int i = 0; i < t->ncol; ++i)
        fprintf(stderr, " %s%s", t->col[i].name, t->col[i].numeric ? "" : " (text)");
    fputc('\n', stderr);
}

/* Looks up a column for --x / --y; prints the error and returns -1. */
static int column_arg(const plot_table *t, const char *opt, const char *name)
{
    int c = plot_table_find(t, name);
    if (c < 0) {
        fprintf(stderr, "%s: %s: no column '%s'\n", t->file, opt, name);
        list_columns(t);
        return -1;
    }
    if (!t->col[c].numeric) {
        fprintf(stderr, "%s:%d:%d: %s: %s: column '%s' holds text, not numbers\n", t->file,
                t->col[c].first_line, t->col[c].first_col, name, opt, name);
        return -1;
    }
    return c;
}

/* Parses "a,b+c,d". Returns -1 when done, else the exit code (message printed). */
static int parse_y(const plot_table *t, const char *spec, panel *p, int *np)
{
    *np = 0;
    char buf[4096];
    if (strlen(spec) >= sizeof buf)
        return cli_usage_error("plot: --y list too long");
    snprintf(buf, sizeof buf, "%s", spec);
    char *save_p = NULL;
    for (char *grp = strtok_r(buf, ",", &save_p); grp; grp = strtok_r(NULL, ",", &save_p)) {
        if (*np == PLOT_MAX_PANELS)
            return cli_usage_error("plot: --y: at most %d panels", PLOT_MAX_PANELS);
        panel *q = &p[*np];
        q->n = 0;
        char *save_c = NULL;
        for (char *nm = strtok_r(grp, "+", &save_c); nm; nm = strtok_r(NULL, "+", &save_c)) {
            if (q->n == PLOT_MAX_SERIES)
                return cli_usage_error("plot: --y: at most %d columns in one panel",
                                       PLOT_MAX_SERIES);
            int c = column_arg(t, "--y", nm);
            if (c < 0)
                return CLI_EXIT_INPUT;
            col_text a, b;
            describe(t->col[c].name, &a);
            if (q->n > 0) {
                describe(t->col[q->col[0]].name, &b);
                if (strcmp(a.unit, b.unit))
                    return cli_usage_error("plot: --y: '%s' (%s) and '%s' (%s) have different "
                                           "units; give them separate panels",
                                           t->col[q->col[0]].name, b.unit[0] ? b.unit : "none",
                                           nm, a.unit[0] ? a.unit : "none");
            }
            q->col[q->n++] = c;
        }
        if (q->n > 0)
            ++*np;
    }
    if (*np == 0)
        return cli_usage_error("plot: --y: give at least one column");
    return -1;
}

/* Y label of a panel: the words its columns' quantities start with in common
** ("speed trace" + "speed" -> "speed"), else the first column's. */
static void panel_label(const plot_table *t, const panel *q, char *dst, size_t size)
{
    col_text d0;
    describe(t->col[q->col[0]].name, &d0);
    size_t common = strlen(d0.quantity);
    for (int k = 1; k < q->n; ++k) {
        col_text d;
        describe(t->col[q->col[k]].name, &d);
        size_t i = 0;
        while (i < common && d.quantity[i] && d.quantity[i] == d0.quantity[i])
            ++i;
        /* stop at a word boundary in both */
        if (!(i == common || d0.quantity[i] == ' ') || !(d.quantity[i] == '\0' || d.quantity[i] == ' '))
            while (i > 0 && d0.quantity[i - 1] != ' ')
                --i;
        while (i > 0 && d0.quantity[i - 1] == ' ')
            --i;
        common = i;
    }
    if (common > 0)
        d0.quantity[common] = '\0';
    axis_label(dst, size, d0.quantity, d0.unit);
}

static const char *legend_name(const char *col, char *buf, size_t size)
{
    for (size_t i = 0; i < sizeof legends / sizeof legends[0]; ++i)
        if (!strcmp(col, legends[i].name)) {
            snprintf(buf, size, "%s", legends[i].legend);
            return buf;
        }
    col_text d;
    describe(col, &d);
    snprintf(buf, size, "%s", d.quantity);
    return buf;
}

static const char *panel_note(const plot_table *t, const panel *q)
{
    if (q->n != 1)
        return NULL;
    for (size_t i = 0; i < sizeof notes / sizeof notes[0]; ++i)
        if (!strcmp(t->col[q->col[0]].name, notes[i].name))
            return notes[i].note;
    return NULL;
}

/* ---- drawing ------------------------------------------------------------------- */

/* Page layout in pixels of the reference page, as fractions of an area. */
enum { PG_W = 1000, PG_TOP = 84, PG_PANEL = 170, PG_GAP = 34, PG_BOTTOM = 70,
       PG_LEFT = 110, PG_RIGHT = 28 };

static void range_of(const double *v, int n, double scale, double *lo, double *hi)
{
    for (int i = 0; i < n; ++i) {
        double x = scale * v[i];
        if (x < *lo)
            *lo = x;
        if (x > *hi)
            *hi = x;
    }
}

static void padded(double *lo, double *hi, double frac)
{
    double span = *hi - *lo;
    if (!(span > 0.0)) {
        double a = fabs(*lo) > 0.0 ? 0.05 * fabs(*lo) : 1.0;
        *lo -= a;
        *hi += a;
        return;
    }
    *lo -= frac * span;
    *hi += frac * span;
}

/* A panel's height: x/y points get a square-ish one. */
static int panel_px(bool scatter)
{
    return scatter ? 3 * PG_PANEL : PG_PANEL;
}

/* The figure height in reference pixels for np panels. */
static int series_height(int np, bool scatter)
{
    return PG_TOP + np * panel_px(scatter) + (np - 1) * PG_GAP + PG_BOTTOM;
}

typedef struct series_ctx {
    const plot_table *t;
    int xc;
    bool scatter;
    double xlo, xhi;
    double *xbuf, *ybuf;
    int series; /* colours used so far */
} series_ctx;

/*
** The y label beside the current viewport, its letters shrunk when it is
** longer than the panel is high (small panels of `hevsim report`); the
** length is estimated as plot_draw.c's text_len does (0.72 of the letters'
** height per character).
*/
static void fit_mtex_left(const char *label, double ch)
{
    PLFLT sx0, sx1, sy0, sy1, vx0, vx1, vy0, vy1, def, cur;
    plgspa(&sx0, &sx1, &sy0, &sy1);
    plgvpd(&vx0, &vx1, &vy0, &vy1);
    plgchr(&def, &cur);
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)label; *p; ++p)
        n += (*p & 0xC0) != 0x80;
    const double room = 0.95 * (vy1 - vy0) * (sy1 - sy0), len = 0.72 * cur * n;
    if (len > room && len > 0.0)
        plschr(0.0, ch * room / len);
    plmtex("l", 5.2 * (len > room ? len / room : 1.0), 0.5, 0.5, label);
    plschr(0.0, ch);
}

/* A panel of the engine_state column alone: its ticks are the states. */
static bool state_panel(const plot_table *t, const plot_panel *q)
{
    return q->n == 1 && !strcmp(t->col[q->col[0]].name, "engine_state");
}

/*
** PLplot's label callback for the engine_state axis: the whole numbers
** 0..3 are the dynamic engine's states (hev_engine_mode, engine.h),
** written short so that "cranking" does not run into the axis label.
*/
static void state_tick(PLINT axis, PLFLT value, char *label, PLINT length, PLPointer data)
{
    (void)data;
    static const char *const names[] = {"off", "crank", "idle", "on"};
    const double k = floor(value + 0.5);
    const bool named = axis == PL_Y_AXIS && fabs(value - k) < 1e-6 && k >= 0.0 && k <= 3.0;
    snprintf(label, (size_t)length, "%s", named ? names[(int)k] : "");
}

/*
** One panel: grid, box, label, its series (the first of an overlay wide
** underneath, so that a line on top of it stays visible; scatter: points),
** a legend row above it when it overlays, and its sign note.
*/
static void draw_panel(series_ctx *c, const panel *q, bool last, double ch)
{
    const plot_table *t = c->t;
    const int n = t->nrow;
    double ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (int s = 0; s < q->n; ++s) {
        col_text d;
        describe(t->col[q->col[s]].name, &d);
        range_of(t->col[q->col[s]].v, n, d.scale, &ylo, &yhi);
    }
    padded(&ylo, &yhi, 0.06);
    plwind(c->xlo, c->xhi, ylo, yhi);
    plcol0(PLOT_C_GRID);
    plwidth(0.6);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    plcol0(PLOT_C_AXES);
    plwidth(1.0);
    if (state_panel(t, q)) { /* one tick per state, named (state_tick) */
        plslabelfunc(state_tick, NULL);
        plbox(last ? "bcnst" : "bcst", 0.0, 0, "bcntvo", 1.0, 0);
        plslabelfunc(NULL, NULL);
    } else {
        plbox(last ? "bcnst" : "bcst", 0.0, 0, "bcnstv", 0.0, 0);
    }
    char ylabel[256], names[PLOT_MAX_SERIES][160];
    panel_label(t, q, ylabel, sizeof ylabel);
    fit_mtex_left(ylabel, ch);
    plot_key keys[PLOT_MAX_SERIES];
    for (int s = 0; s < q->n; ++s, ++c->series) {
        const plot_column *col = &t->col[q->col[s]];
        col_text d;
        describe(col->name, &d);
        for (int i = 0; i < n; ++i)
            c->ybuf[i] = d.scale * col->v[i];
        keys[s] = (plot_key){legend_name(col->name, names[s], sizeof names[s]),
                             plot_series_colour(c->series),
                             c->scatter ? 0.0 : q->n > 1 && s == 0 ? 4.5 : 1.4,
                             c->scatter ? (s == 0 ? 17 : 4) : -1};
        plcol0(keys[s].colour);
        if (c->scatter) {
            plssym(0.0, s == 0 ? 0.55 : 0.75);
            plpoin(n, c->xbuf, c->ybuf, keys[s].symbol);
        } else {
            plwidth(keys[s].width);
            plline(n, c->xbuf, c->ybuf);
        }
    }
    plwidth(1.0);
    plcol0(PLOT_C_AXES);
    const char *note = panel_note(t, q);
    char text[256];
    if (note) {
        plot_text(text, sizeof text, note);
        plschr(0.0, 0.85 * ch);
        plmtex("t", 0.8, 1.0, 1.0, text);
        plschr(0.0, ch);
    }
    if (last) {
        col_text xd;
        describe(t->col[c->xc].name, &xd);
        axis_label(text, sizeof text, xd.quantity, xd.unit);
        plmtex("b", 3.0, 0.5, 0.5, text);
    }
    if (q->n > 1) { /* keys in page units: last, it moves the viewport */
        PLFLT vx0, vx1, vy0, vy1;
        plgvpd(&vx0, &vx1, &vy0, &vy1);
        plot_legend_row(keys, q->n, vx0 + 0.3 * (vx1 - vx0), vx1, vy1 + 0.006, ch);
    }
}

void plot_series_draw(const plot_table *t, int xc, const panel *p, int np, bool scatter,
                      const plot_area *a, const char *title, const char *sub)
{
    const int n = t->nrow;
    series_ctx c = {.t = t, .xc = xc, .scatter = scatter, .xlo = HUGE_VAL, .xhi = -HUGE_VAL};
    c.xbuf = malloc((size_t)n * sizeof *c.xbuf);
    c.ybuf = malloc((size_t)n * sizeof *c.ybuf);
    if (!c.xbuf || !c.ybuf) { /* nothing drawn: the caller's file check says so */
        free(c.xbuf);
        free(c.ybuf);
        return;
    }
    col_text xd;
    describe(t->col[xc].name, &xd);
    range_of(t->col[xc].v, n, xd.scale, &c.xlo, &c.xhi);
    if (!(c.xhi > c.xlo))
        padded(&c.xlo, &c.xhi, 0.0);
    for (int i = 0; i < n; ++i)
        c.xbuf[i] = xd.scale * t->col[xc].v[i];
    plschr(0.0, a->ch);
    const double H = series_height(np, scatter), w = a->x1 - a->x0, h = a->y1 - a->y0;
    const int ph = panel_px(scatter);
    double top_y = a->y1;
    for (int k = 0; k < np; ++k) {
        double top = PG_TOP + k * (ph + PG_GAP);
        double vy1 = a->y1 - h * top / H, vy0 = a->y1 - h * (top + ph) / H;
        plvpor(a->x0 + w * PG_LEFT / PG_W, a->x1 - w * PG_RIGHT / PG_W, vy0, vy1);
        if (k == 0)
            top_y = vy1 + (p[0].n > 1 ? 0.025 * h * 1120.0 / H : 0.0);
        draw_panel(&c, &p[k], k == np - 1, a->ch);
    }
    plot_area ta = *a;
    ta.x0 = a->x0 + w * PG_LEFT / PG_W;
    plot_titles(&ta, top_y, title, sub);
    free(c.xbuf);
    free(c.ybuf);
}

/* The figure's name: o->out, or the input's name with .svg (results.csv ->
** results.svg), the kind of figure added for the others (results-engine.svg,
** results-modes.svg, r.json -> r-audit.svg). */
static void figure_name(const char *in, const plot_opts *o, const plot_kind *k, char *out,
                        size_t size)
{
    if (o->out) {
        snprintf(out, size, "%s", o->out);
        return;
    }
    size_t n = strlen(in);
    if (n > 4 && !strcmp(in + n - 4, ".csv"))
        n -= 4;
    else if (n > 5 && !strcmp(in + n - 5, ".json"))
        n -= 5;
    const char *kind = k->map ? k->map : k->modes ? "modes" : k->audit ? "audit" : NULL;
    snprintf(out, size, "%.*s%s%s.svg", (int)n, in, kind ? "-" : "", kind ? kind : "");
}

/* The panels of --y or the default set; -1 when found, else the exit code. */
static int series_panels(const plot_table *t, const plot_opts *o, int *xc, panel *p, int *np)
{
    *xc = 0;
    if (o->x) {
        if ((*xc = column_arg(t, "--x", o->x)) < 0)
            return CLI_EXIT_INPUT;
    } else if (!t->col[0].numeric) {
        fprintf(stderr, "%s:%d:%d: %s: the first column (the default x) holds text; "
                        "choose one with --x\n",
                t->file, t->col[0].first_line, t->col[0].first_col, t->col[0].name);
        return CLI_EXIT_INPUT;
    }
    if (o->y)
        return parse_y(t, o->y, p, np);
    plot_series_default(t, *xc, p, np);
    if (*np == 0) {
        fprintf(stderr, "%s: nothing to plot: no numeric column besides '%s'\n", t->file,
                t->col[*xc].name);
        return CLI_EXIT_INPUT;
    }
    return -1;
}

/* The stacked panels of the CSV as figure out. */
static int plot_series_file(const plot_table *t, const plot_opts *o, bool scatter,
                            const char *title, const char *sub, const char *out)
{
    int xc, np = 0;
    panel p[PLOT_MAX_PANELS];
    int r = series_panels(t, o, &xc, p, &np);
    if (r >= 0)
        return r;
    const int H = series_height(np, scatter) + (sub[0] ? 22 : 0);
    plot_page pg;
    if ((r = plot_page_begin(&pg, out, o->dest, PG_W, H)) != CLI_EXIT_OK)
        return r;
    const double top = (double)(sub[0] ? 22 : 0) / H;
    const plot_area a = {0.0, 1.0, 0.0, 1.0 - top, plot_char_scale(PG_W, H)};
    plot_series_draw(t, xc, p, np, scatter, &a, title, sub);
    return plot_page_end(&pg);
}

/* The figure's two title lines: --title or "VEHICLE on CYCLE: what" (the
** CSV's comment lines) or "hevsim: FILE"; then the run's figures. */
static void figure_titles(const char *csv, const plot_opts *o, const plot_table *t,
                          const char *what, char *title, size_t tsize, char *sub,
                          size_t ssize)
{
    plot_meta m;
    plot_meta_read(csv, &m);
    bool named = !o->title && m.vehicle[0];
    if (o->title)
        snprintf(title, tsize, "%s", o->title);
    else if (named)
        snprintf(title, tsize, "%s on %s: %s", m.vehicle, m.cycle[0] ? m.cycle : "?", what);
    else {
        const char *base = strrchr(csv, '/');
        snprintf(title, tsize, "hevsim: %s", base ? base + 1 : csv);
    }
    plot_subtitle(&m, t, !named, sub, ssize);
}

/* --map: the vehicle (--vehicle, else the CSV's), its map, the figure. */
static int plot_map_file(const char *csv, const plot_table *t, const plot_opts *o,
                         const plot_kind *k, const char *out)
{
    plot_meta m;
    plot_meta_read(csv, &m);
    const char *vname = k->vehicle ? k->vehicle : m.vehicle;
    if (!vname[0]) {
        fprintf(stderr, "%s: --map: the CSV does not say which vehicle ran (no '# vehicle:' "
                        "line); give --vehicle NAME|FILE\n", t->file);
        return CLI_EXIT_INPUT;
    }
    hev_vehicle *veh = NULL;
    hev_error err;
    if (hev_vehicle_load_by_name(vname, &veh, &err) != HEV_OK) {
        int rc = cli_fail(&err);
        if (!k->vehicle)
            fprintf(stderr, "%s: --map: the run's vehicle '%s' (from its '# vehicle:' line) "
                            "was not found: give its file with --vehicle FILE\n", t->file,
                    vname);
        return rc;
    }
    plot_map_fig *f = NULL;
    int rc = plot_map_prepare(t, veh, k->map, &f);
    if (rc == CLI_EXIT_OK) {
        char title[600], sub[600], what[96];
        snprintf(what, sizeof what, "%s operating points", k->map);
        figure_titles(csv, o, t, what, title, sizeof title, sub, sizeof sub);
        plot_page pg;
        if ((rc = plot_page_begin(&pg, out, o->dest, 1000, 800)) == CLI_EXIT_OK) {
            const plot_area a = {0.0, 1.0, 0.0, 1.0, plot_char_scale(1000, 800)};
            plot_map_draw(f, &a, title, sub);
            rc = plot_page_end(&pg);
        }
    }
    plot_map_free(f);
    hev_vehicle_free(veh);
    return rc;
}

static int plot_modes_file(const char *csv, const plot_table *t, const plot_opts *o,
                           const char *out)
{
    plot_modes_fig *f = NULL;
    int rc = plot_modes_prepare(csv, t, &f);
    if (rc != CLI_EXIT_OK)
        return rc;
    char title[600], sub[600];
    figure_titles(csv, o, t, "modes and gears", title, sizeof title, sub, sizeof sub);
    plot_page pg;
    if ((rc = plot_page_begin(&pg, out, o->dest, 1000, 700)) == CLI_EXIT_OK) {
        const plot_area a = {0.0, 1.0, 0.0, 1.0, plot_char_scale(1000, 700)};
        plot_modes_draw(f, &a, title, sub);
        rc = plot_page_end(&pg);
    }
    plot_modes_free(f);
    return rc;
}

/* --audit: the `run --json` file's audit as bars. */
static int plot_audit_file(const char *json, const plot_opts *o, const char *out)
{
    hev_audit au;
    char title[600], sub[600];
    int rc = plot_audit_from_json(json, &au, title, sizeof title, sub, sizeof sub);
    if (rc != CLI_EXIT_OK)
        return rc;
    if (o->title)
        snprintf(title, sizeof title, "%s", o->title);
    plot_page pg;
    if ((rc = plot_page_begin(&pg, out, o->dest, 1000, 760)) == CLI_EXIT_OK) {
        const plot_area a = {0.0, 1.0, 0.0, 1.0, plot_char_scale(1000, 760)};
        plot_audit_draw(&au, &a, title, sub);
        rc = plot_page_end(&pg);
    }
    return rc;
}

/* Options that belong to another kind of figure: refused, naming them. */
static int kind_conflicts(const plot_opts *o, const plot_kind *k)
{
    int kinds = (k->map != NULL) + k->modes + k->audit;
    if (kinds > 1)
        return cli_usage_error("plot: give one of --map, --modes and --audit");
    if (kinds && (o->x || o->y || k->scatter))
        return cli_usage_error("plot: --x, --y and --scatter draw time series or x/y pairs, "
                               "not --%s", k->map ? "map" : k->modes ? "modes" : "audit");
    if (k->vehicle && !k->map)
        return cli_usage_error("plot: --vehicle names the vehicle of --map");
    return -1;
}

int cli_plot_csv(const char *csv, const plot_opts *o)
{
    const plot_kind k = {0};
    return cli_plot_file(csv, o, &k);
}

int cli_plot_file(const char *csv, const plot_opts *o, const plot_kind *k)
{
    int rc = kind_conflicts(o, k);
    if (rc >= 0)
        return rc;
    char out[1024];
    figure_name(csv, o, k, out, sizeof out);
    if (!o->dest) { /* the command's own output: checked before reading */
        int r = cli_out_check("plot", "out", out, plot_fig_exts);
        if (r != CLI_EXIT_OK)
            return r;
    } else if (!plot_device_for(out)) {
        return cli_usage_error("plot: --out '%s': give a .svg, .png or .pdf file name", out);
    }
    if (k->audit)
        return plot_audit_file(csv, o, out);
    plot_table t;
    hev_error err;
    if (plot_table_read(csv, &t, &err) != HEV_OK)
        return cli_fail(&err);
    if (k->map)
        rc = plot_map_file(csv, &t, o, k, out);
    else if (k->modes)
        rc = plot_modes_file(csv, &t, o, out);
    else {
        char title[600], sub[600], what[200];
        const char *x = o->x ? o->x : t.col[0].name;
        if (k->scatter)
            snprintf(what, sizeof what, "x/y points");
        else if (!strcmp(x, "time_s"))
            snprintf(what, sizeof what, "time series");
        else
            snprintf(what, sizeof what, "against %s", x);
        figure_titles(csv, o, &t, what, title, sizeof title, sub, sizeof sub);
        rc = plot_series_file(&t, o, k->scatter, title, sub, out);
    }
    plot_table_free(&t);
    return rc;
}

bool cli_plot_format_ok(const char *path)
{
    return plot_device_for(path) != NULL;
}

int cli_plot_run(const hev_sim *sim, const char *csv, const char *fig, const char *dest,
                 const char *vehicle, const char *cycle, const char *ems, const char *mode)
{
    (void)ems; /* the CSV's comment lines say them, and the subtitle shows them */
    (void)mode;
    char title[600];
    snprintf(title, sizeof title, "%s on %s: time series", vehicle, cycle);
    plot_opts o = {.out = fig, .dest = dest, .title = title};
    if (!cli_plot_format_ok(fig))
        return cli_usage_error("run: --plot '%s': give a .svg, .png or .pdf file name", fig);
    if (csv)
        return cli_plot_csv(csv, &o);
    char tmp[1200];
    snprintf(tmp, sizeof tmp, "%s.csv.tmp.%ld", dest, (long)getpid());
    hev_error err;
    if (hev_sim_write_csv(sim, tmp, &err) != HEV_OK) {
        snprintf(err.file, sizeof err.file, "%s", fig);
        return cli_fail(&err);
    }
    int rc = cli_plot_csv(tmp, &o);
    remove(tmp);
    return rc;
}

int cmd_plot(int argc, char **argv)
{
    plot_opts o = {0};
    plot_kind k = {0};
    const cli_opt opts[] = {
        {.name = "out", .kind = CLI_OPT_STRING, .s = &o.out, .unit = "FIG.svg|.png|.pdf",
         .def = "the input's name with .svg (-engine.svg, -modes.svg, -audit.svg ...)",
         .help = "figure file (the ending picks the format)"},
        {.name = "x", .kind = CLI_OPT_STRING, .s = &o.x, .unit = "COLUMN",
         .def = "the first column", .help = "x axis"},
        {.name = "y", .kind = CLI_OPT_STRING, .s = &o.y, .unit = "COL1,COL2+COL3,...",
         .def = "by the kind of CSV", .help = "one panel per entry, '+' overlays"},
        {.name = "scatter", .kind = CLI_OPT_FLAG, .b = &k.scatter,
         .help = "draw the points of each x/y pair, not lines joining them"},
        {.name = "map", .kind = CLI_OPT_STRING, .s = &k.map, .unit = "engine|mg1|mg2|motor",
         .help = "the run's time-weighted operating points on the engine's BSFC map or a "
                 "machine's efficiency map"},
        {.name = "vehicle", .kind = CLI_OPT_STRING, .s = &k.vehicle, .unit = "NAME|FILE",
         .def = "the CSV's '# vehicle:' line", .help = "the vehicle whose maps --map draws"},
        {.name = "modes", .kind = CLI_OPT_FLAG, .b = &k.modes,
         .help = "the mode and gear timeline of a run CSV"},
        {.name = "audit", .kind = CLI_OPT_FLAG, .b = &k.audit,
         .help = "the energy audit's bars, from a `hevsim run --json` file"},
        {.name = "title", .kind = CLI_OPT_STRING, .s = &o.title, .flags = CLI_OPT_EMPTY_OK,
         .unit = "TEXT", .def = "VEHICLE on CYCLE, or hevsim: FILE", .help = "figure title"},
        {.name = NULL},
    };
    const cli_optspec spec = {
        .cmd = "plot", .opts = opts, .min_pos = 1,
        .too_few = "give a CSV written by hevsim (run/example/cycle --out), or a run's "
                   "--json file with --audit",
        .max_pos = 1, .too_many = "give one file", .dash_pos = true};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    return cli_plot_file(pos.v[0], &o, &k);
}
