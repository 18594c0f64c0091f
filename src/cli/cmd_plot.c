/*
** cmd_plot.c - `hevsim plot CSV [--out FIG.svg|FIG.png] [--x COLUMN]
** [--y COL1,COL2+COL3,...] [--title T]`: one stacked panel per y entry
** ('+' overlays columns in one panel), drawn with PLplot's C API (svg
** driver for .svg, pngcairo for .png). Also used by `hevsim run --plot`.
** See docs/plots.md.
*/
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <plplot.h>

#include "cli.h"
#include "cli_opt.h"
#include "cli_out.h"
#include "plot.h"

#if defined(__SANITIZE_ADDRESS__)
/*
** LeakSanitizer: PLplot's pngcairo path keeps fontconfig's font cache and
** libltdl's handle of the loaded driver until the process ends (caches of
** those libraries, not hevsim allocations); the svg path leaks nothing.
*/
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\nleak:libltdl.so\n";
}
const char *__lsan_default_options(void);
const char *__lsan_default_options(void)
{
    return "print_suppressions=0";
}
#endif

#define PLOT_MAX_PANELS 16
#define PLOT_MAX_SERIES 8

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

/* Copies s for PLplot, whose text escape character '#' must be doubled. */
static void pl_text(char *dst, size_t size, const char *s)
{
    size_t n = 0;
    for (; *s && n + 2 < size; ++s) {
        if (*s == '#')
            dst[n++] = '#';
        dst[n++] = *s;
    }
    dst[n] = '\0';
}

static void axis_label(char *dst, size_t size, const char *quantity, const char *unit)
{
    char raw[256];
    if (unit[0])
        snprintf(raw, sizeof raw, "%s (%s)", quantity, unit);
    else
        snprintf(raw, sizeof raw, "%s", quantity);
    pl_text(dst, size, raw);
}

/* ---- panels ------------------------------------------------------------------ */

typedef struct panel {
    int n;
    int col[PLOT_MAX_SERIES];
} panel;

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
static void default_panels(const plot_table *t, int xc, panel *p, int *np)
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
            pl_text(buf, size, legends[i].legend);
            return buf;
        }
    col_text d;
    describe(col, &d);
    pl_text(buf, size, d.quantity);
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

/* Colour map 0: background, axes, grid, then the series (colour-blind safe). */
enum { C_BG, C_AXES, C_GRID, C_SERIES };
static const PLINT cmap_r[] = {255, 0, 215, 230, 0, 213, 0, 204, 86, 120};
static const PLINT cmap_g[] = {255, 0, 215, 159, 114, 94, 158, 121, 180, 120};
static const PLINT cmap_b[] = {255, 0, 215, 0, 178, 0, 115, 167, 233, 120};
#define N_CMAP ((PLINT)(sizeof cmap_r / sizeof cmap_r[0]))
#define N_SERIES_COLOURS (N_CMAP - C_SERIES)

/* Page layout in pixels; CH: character height scale. */
#define CH 0.72
enum { PG_W = 1000, PG_TOP = 84, PG_PANEL = 170, PG_GAP = 34, PG_BOTTOM = 70,
       PG_LEFT = 110, PG_RIGHT = 28,
       PG_REF_H = PG_TOP + 5 * PG_PANEL + 4 * PG_GAP + PG_BOTTOM };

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

static bool have_device(const char *dev)
{
    enum { NDEV = 128 };
    const char *menu[NDEV], *names[NDEV];
    const char **pm = menu, **pn = names;
    int n = NDEV;
    plgDevs(&pm, &pn, &n);
    for (int i = 0; i < n; ++i)
        if (names[i] && !strcmp(names[i], dev))
            return true;
    return false;
}

static void draw(const plot_table *t, int xc, const panel *p, int np, const char *title,
                 double *ybuf, double *xbuf)
{
    const int n = t->nrow;
    const int H = PG_TOP + np * PG_PANEL + (np - 1) * PG_GAP + PG_BOTTOM;
    plspage(0.0, 0.0, PG_W, H, 0, 0);
    plscmap0(cmap_r, cmap_g, cmap_b, N_CMAP);
    plinit();
    pladv(0);
    /* PLplot's default character height grows with the page (width + height):
    ** keep the letters of a tall page as large as those of the 5-panel one */
    const double ch = CH * (PG_W + PG_REF_H) / (PG_W + H);
    plschr(0.0, ch);
    plsxax(7, 0); /* plain tick numbers up to 7 digits, no "x10^3" beside the label */
    plsyax(7, 0);

    col_text xd;
    describe(t->col[xc].name, &xd);
    char xlabel[256], ylabel[256], text[512];
    axis_label(xlabel, sizeof xlabel, xd.quantity, xd.unit);
    double xlo = HUGE_VAL, xhi = -HUGE_VAL;
    range_of(t->col[xc].v, n, xd.scale, &xlo, &xhi);
    if (!(xhi > xlo))
        padded(&xlo, &xhi, 0.0);
    for (int i = 0; i < n; ++i)
        xbuf[i] = xd.scale * t->col[xc].v[i];

    int series = 0;
    for (int k = 0; k < np; ++k) {
        const panel *q = &p[k];
        double top = PG_TOP + k * (PG_PANEL + PG_GAP);
        plvpor((double)PG_LEFT / PG_W, 1.0 - (double)PG_RIGHT / PG_W,
               1.0 - (top + PG_PANEL) / H, 1.0 - top / H);
        double ylo = HUGE_VAL, yhi = -HUGE_VAL;
        for (int s = 0; s < q->n; ++s) {
            col_text d;
            describe(t->col[q->col[s]].name, &d);
            range_of(t->col[q->col[s]].v, n, d.scale, &ylo, &yhi);
        }
        padded(&ylo, &yhi, 0.06);
        plwind(xlo, xhi, ylo, yhi);
        plcol0(C_GRID);
        plwidth(0.6);
        plbox("g", 0.0, 0, "g", 0.0, 0);
        plcol0(C_AXES);
        plwidth(1.0);
        plbox(k == np - 1 ? "bcnst" : "bcst", 0.0, 0, "bcnstv", 0.0, 0);
        panel_label(t, q, ylabel, sizeof ylabel);
        plmtex("l", 5.2, 0.5, 0.5, ylabel);

        PLINT opt[PLOT_MAX_SERIES], lcol[PLOT_MAX_SERIES], lsty[PLOT_MAX_SERIES];
        PLFLT lwid[PLOT_MAX_SERIES];
        char names[PLOT_MAX_SERIES][160];
        const char *ltext[PLOT_MAX_SERIES];
        for (int s = 0; s < q->n; ++s, ++series) {
            const plot_column *c = &t->col[q->col[s]];
            col_text d;
            describe(c->name, &d);
            for (int i = 0; i < n; ++i)
                ybuf[i] = d.scale * c->v[i];
            /* overlaid: the first (the reference, e.g. the trace) wide
            ** underneath, so that a line on top of it stays visible */
            lcol[s] = C_SERIES + series % N_SERIES_COLOURS;
            lwid[s] = q->n > 1 && s == 0 ? 4.5 : 1.4;
            lsty[s] = 1;
            opt[s] = PL_LEGEND_LINE;
            ltext[s] = legend_name(c->name, names[s], sizeof names[s]);
            plcol0(lcol[s]);
            plwidth(lwid[s]);
            plline(n, xbuf, ybuf);
        }
        plwidth(1.0);
        plcol0(C_AXES);
        if (q->n > 1) {
            PLFLT lw, lh;
            pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_ROW_MAJOR,
                     PL_POSITION_TOP | PL_POSITION_OUTSIDE, 0.25, 0.0, 0.05,
                     C_BG, C_AXES, 1, 1, q->n, q->n, opt, 0.8, 0.75, 1.5, 0.0, lcol, ltext, NULL,
                     NULL, NULL, NULL, lcol, lsty, lwid, NULL, NULL, NULL, NULL);
        }
        const char *note = panel_note(t, q);
        if (note) {
            pl_text(text, sizeof text, note);
            plschr(0.0, 0.85 * ch);
            plmtex("t", 0.8, 1.0, 1.0, text);
            plschr(0.0, ch);
        }
        if (k == 0) {
            pl_text(text, sizeof text, title);
            plschr(0.0, 1.25 * ch);
            plmtex("t", 1.9, 0.0, 0.0, text); /* above the legend's row */
            plschr(0.0, ch);
        }
        if (k == np - 1)
            plmtex("b", 3.0, 0.5, 0.5, xlabel);
    }
    plend();
}

/* ".svg" -> PLplot's own svg driver (text stays text); ".png" -> pngcairo. */
static const char *device_for(const char *path)
{
    size_t n = strlen(path);
    if (n > 4) {
        char ext[5];
        for (int i = 0; i < 4; ++i) {
            char ch = path[n - 4 + (size_t)i];
            ext[i] = (char)(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
        }
        ext[4] = '\0';
        if (!strcmp(ext, ".svg"))
            return "svg";
        if (!strcmp(ext, ".png"))
            return "pngcairo";
    }
    return NULL;
}

/*
** Draws the table as the figure out (its ending picks the driver) into the
** file dest (out itself, or a command's temporary name for it), written as
** dest.tmp.PID and renamed on success, so a failure leaves nothing.
** Messages name out. Returns 0, 2 (out cannot be written) or 1 (no driver,
** no figure, out of memory).
*/
static int render(const plot_table *t, int xc, const panel *p, int np, const char *title,
                  const char *out, const char *dest)
{
    const char *dev = device_for(out);
    if (!have_device(dev)) {
        fprintf(stderr, "%s: PLplot has no '%s' output driver here%s\n", out, dev,
                !strcmp(dev, "pngcairo") ? " (install plplot-driver-cairo, or write .svg)"
                                         : "");
        return CLI_EXIT_FAIL;
    }
    char tmp[1200];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", dest, (long)getpid());
    /* PLplot retries and then exits the process when it cannot open its file:
    ** find out first */
    FILE *probe = fopen(tmp, "wb");
    if (!probe) {
        fprintf(stderr, "%s: cannot write: %s\n", out, strerror(errno));
        return CLI_EXIT_INPUT;
    }
    fclose(probe);
    double *xbuf = malloc((size_t)t->nrow * sizeof *xbuf);
    double *ybuf = malloc((size_t)t->nrow * sizeof *ybuf);
    if (!xbuf || !ybuf) {
        free(xbuf);
        free(ybuf);
        remove(tmp);
        return cli_nomem("plot", out);
    }
    plsdev(dev);
    plsfnam(tmp);
    draw(t, xc, p, np, title, ybuf, xbuf);
    free(xbuf);
    free(ybuf);
    struct stat st;
    errno = 0;
    if (stat(tmp, &st) != 0 || st.st_size == 0 || rename(tmp, dest) != 0) {
        int e = errno;
        remove(tmp);
        fprintf(stderr, "%s: PLplot wrote no figure (%s)\n", out, e ? strerror(e) : "empty");
        return CLI_EXIT_FAIL;
    }
    return CLI_EXIT_OK;
}

/* The figure's name: o->out, or the CSV's name with .svg (results.csv ->
** results.svg). */
static void figure_name(const char *csv, const plot_opts *o, char *out, size_t size)
{
    if (o->out) {
        snprintf(out, size, "%s", o->out);
        return;
    }
    size_t n = strlen(csv);
    if (n > 4 && !strcmp(csv + n - 4, ".csv"))
        snprintf(out, size, "%.*s.svg", (int)(n - 4), csv);
    else
        snprintf(out, size, "%s.svg", csv);
}

int cli_plot_csv(const char *csv, const plot_opts *o)
{
    char out[1024];
    figure_name(csv, o, out, sizeof out);
    if (!o->dest) { /* the command's own output: checked before reading */
        int r = cli_out_check("plot", "out", out, cli_out_fig_exts);
        if (r != CLI_EXIT_OK)
            return r;
    } else if (!device_for(out)) {
        return cli_usage_error("plot: --out '%s': give a .svg or .png file name", out);
    }
    plot_table t;
    hev_error err;
    if (plot_table_read(csv, &t, &err) != HEV_OK)
        return cli_fail(&err);
    int rc = CLI_EXIT_INPUT, xc = 0, np = 0;
    panel p[PLOT_MAX_PANELS];
    if (o->x) {
        if ((xc = column_arg(&t, "--x", o->x)) < 0)
            goto done;
    } else if (!t.col[0].numeric) {
        fprintf(stderr, "%s:%d:%d: %s: the first column (the default x) holds text; "
                        "choose one with --x\n",
                t.file, t.col[0].first_line, t.col[0].first_col, t.col[0].name);
        goto done;
    }
    if (o->y) {
        int r = parse_y(&t, o->y, p, &np);
        if (r >= 0) {
            rc = r;
            goto done;
        }
    } else {
        default_panels(&t, xc, p, &np);
        if (np == 0) {
            fprintf(stderr, "%s: nothing to plot: no numeric column besides '%s'\n", t.file,
                    t.col[xc].name);
            goto done;
        }
    }
    char title[600];
    if (o->title)
        snprintf(title, sizeof title, "%s", o->title);
    else {
        const char *base = strrchr(csv, '/');
        snprintf(title, sizeof title, "hevsim: %s", base ? base + 1 : csv);
    }
    rc = render(&t, xc, p, np, title, out, o->dest ? o->dest : out);
done:
    plot_table_free(&t);
    return rc;
}

bool cli_plot_format_ok(const char *path)
{
    return device_for(path) != NULL;
}

int cli_plot_run(const hev_sim *sim, const char *csv, const char *fig, const char *dest,
                 const char *vehicle, const char *cycle, const char *ems, const char *mode)
{
    char title[600];
    snprintf(title, sizeof title, "%s on %s (%s, %s-looking)", vehicle, cycle, ems,
             mode);
    plot_opts o = {.out = fig, .dest = dest, .title = title};
    if (!device_for(fig))
        return cli_usage_error("run: --plot '%s': give a .svg or .png file name", fig);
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
    const cli_opt opts[] = {
        {.name = "out", .kind = CLI_OPT_STRING, .s = &o.out, .unit = "FIG.svg|FIG.png",
         .def = "the CSV's name with .svg", .help = "figure file"},
        {.name = "x", .kind = CLI_OPT_STRING, .s = &o.x, .unit = "COLUMN",
         .def = "the first column", .help = "x axis"},
        {.name = "y", .kind = CLI_OPT_STRING, .s = &o.y, .unit = "COL1,COL2+COL3,...",
         .def = "by the kind of CSV", .help = "one panel per entry, '+' overlays"},
        {.name = "title", .kind = CLI_OPT_STRING, .s = &o.title, .flags = CLI_OPT_EMPTY_OK,
         .unit = "TEXT",
         .def = "hevsim: CSV", .help = "figure title"},
        {.name = NULL},
    };
    const cli_optspec spec = {
        .cmd = "plot", .opts = opts, .min_pos = 1,
        .too_few = "give a CSV written by hevsim (run/example/cycle --out)", .max_pos = 1,
        .too_many = "give one CSV file", .dash_pos = true};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    return cli_plot_csv(pos.v[0], &o);
}
