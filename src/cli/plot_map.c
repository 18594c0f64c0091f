/*
** plot_map.c - `hevsim plot RUN.csv --map engine|mg1|mg2|motor`: the run's
** operating points, weighted by the time spent at each, on the machine's
** map: for the engine its brake-specific fuel consumption (BSFC, g/kWh)
** contours, the maximum-torque curve and the vehicle's operating line; for
** an electric machine its efficiency contours (motoring and regenerating
** quadrants) and its torque envelope. The maps are evaluated through the
** library's own look-ups (hev_engine_fuel_rate, hev_motor_efficiency), so
** the figure shows what the simulation used. Points: the speed x torque
** plane cut into cells, one filled circle per visited cell at the cell's
** time-weighted mean point, its area proportional to the time spent there
** and its colour saying the same (darker: longer).
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "cli.h"
#include "hevsim/engine.h"
#include "hevsim/motor.h"
#include "hevsim/units.h"
#include "plot.h"

#define NBX 48 /* cells of the points, speed */
#define NBY 36 /* torque */
#define NGX 90 /* contour grid */
#define NGY 70
#define NCURVE 200

struct plot_map_fig {
    bool engine;
    const hev_engine_def *eng;
    const hev_motor_def *mot;
    const hev_table1d *op_line; /* engine: speed vs power, or NULL */
    bool op_line_given;
    char what[96];          /* "engine seed_diesel_1p8" */
    double xlo, xhi, ylo, yhi; /* rpm, N*m */
    int np;                 /* visited cells */
    double px[NBX * NBY], py[NBX * NBY], pt[NBX * NBY]; /* mean rpm, N*m, seconds */
    double t_max, t_on, t_total, t_neg; /* longest cell, on, whole run, at torque < 0 */
};

/* Torque limits at speed w (rad/s, any sign): *hi above, *lo below (< 0). */
static void envelope(const plot_map_fig *f, double w, double *lo, double *hi)
{
    if (f->engine) {
        *hi = hev_engine_max_torque(f->eng, w);
        *lo = 0.0;
        return;
    }
    double a = fabs(w), m = hev_motor_max_torque(f->mot, a),
           r = hev_motor_max_regen_torque(f->mot, a);
    /* w > 0: motoring is tau > 0; w < 0: motoring is tau < 0 */
    *hi = w >= 0.0 ? m : r;
    *lo = w >= 0.0 ? -r : -m;
}

/* The CSV's speed and torque columns of the machine, numeric; NULL with
** the message printed when missing. */
static const char *machine_columns(const plot_table *t, const char *prefix, int *cs, int *ct)
{
    char sn[64], tn[64];
    snprintf(sn, sizeof sn, "%s_speed_rpm", prefix);
    snprintf(tn, sizeof tn, "%s_torque_nm", prefix);
    *cs = plot_table_find(t, sn);
    *ct = plot_table_find(t, tn);
    if (*cs < 0 || *ct < 0) {
        fprintf(stderr, "%s: --map: no column '%s' (a run's CSV has %s and %s)\n", t->file,
                *cs < 0 ? sn : tn, sn, tn);
        return NULL;
    }
    if (!t->col[*cs].numeric || !t->col[*ct].numeric) {
        const plot_column *c = !t->col[*cs].numeric ? &t->col[*cs] : &t->col[*ct];
        fprintf(stderr, "%s:%d:%d: %s: --map: the column is empty or text: the run's vehicle "
                        "has no %s\n",
                t->file, c->first_line, c->first_col, c->name, prefix);
        return NULL;
    }
    return prefix;
}

/* Picks the machine of which ("engine", "mg1"/"generator", "mg2"/"motor");
** returns the CSV column prefix or NULL (message printed). */
static const char *pick_machine(plot_map_fig *f, const hev_vehicle *veh, const char *which)
{
    if (!strcmp(which, "engine")) {
        if (!veh->has_engine) {
            fprintf(stderr, "plot: --map engine: vehicle '%s' has no engine\n", veh->name);
            return NULL;
        }
        f->engine = true;
        f->eng = &veh->engine;
        f->op_line = &veh->op_line;
        f->op_line_given = veh->op_line_given;
        snprintf(f->what, sizeof f->what, "engine %s", veh->engine.name);
        return "engine";
    }
    bool gen = !strcmp(which, "mg1") || !strcmp(which, "generator");
    if (!gen && strcmp(which, "mg2") && strcmp(which, "motor")) {
        cli_usage_error("plot: --map '%s': give engine, mg1 (the generator), mg2 or motor "
                        "(the traction motor)", which);
        return NULL;
    }
    if (gen ? !veh->has_generator : !veh->has_motor) {
        fprintf(stderr, "plot: --map %s: vehicle '%s' has no %s\n", which, veh->name,
                gen ? "generator (MG1)" : "traction motor (MG2)");
        return NULL;
    }
    f->mot = gen ? &veh->generator : &veh->motor;
    snprintf(f->what, sizeof f->what, "%s %s", gen ? "generator (MG1)" : "motor (MG2)",
             f->mot->name);
    return gen ? "generator" : "motor";
}

/* The engine_state column when the machine is the engine and the CSV has it. */
static const plot_column *state_column(const plot_map_fig *f, const plot_table *t)
{
    int ce = plot_table_find(t, "engine_state");
    return f->engine && ce >= 0 && t->col[ce].numeric ? &t->col[ce] : NULL;
}

/* Sample i counts when the machine runs: the engine when its state says it
** idles or is on (2, 3; not off or cranking) if the CSV has it, else when
** the machine turns or carries torque. */
static bool sample_on(const plot_column *ec, const plot_column *s, const plot_column *q, int i)
{
    return ec ? ec->v[i] >= 2.0 : (s->v[i] != 0.0 || q->v[i] != 0.0);
}

/* Axis ranges: the machine's whole speed and torque range and every
** running point. */
static void axis_ranges(plot_map_fig *f, const plot_table *t, const plot_column *s,
                        const plot_column *q)
{
    const int n = t->nrow;
    const plot_column *ec = state_column(f, t);
    const double wmax = f->engine ? f->eng->w_max : f->mot->max_speed;
    double smin = 0.0, smax = wmax * HEV_RADS_TO_RPM, tmin = 0.0, tmax = 0.0;
    for (int k = 0; k <= NCURVE; ++k) {
        double lo, hi;
        envelope(f, wmax * k / NCURVE, &lo, &hi);
        tmax = fmax(tmax, hi);
        tmin = fmin(tmin, lo);
    }
    bool neg_speed = false;
    double smin_on = HUGE_VAL;
    for (int i = 1; i < n; ++i) {
        if (!sample_on(ec, s, q, i))
            continue;
        smin = fmin(smin, s->v[i]);
        smin_on = fmin(smin_on, s->v[i]);
        smax = fmax(smax, s->v[i]);
        tmin = fmin(tmin, q->v[i]);
        tmax = fmax(tmax, q->v[i]);
        neg_speed |= s->v[i] < 0.0;
    }
    if (neg_speed && !f->engine)
        smin = fmin(smin, -wmax * HEV_RADS_TO_RPM);
    if (f->engine) /* from a little below idle (or the lowest running point) */
        smin = fmin(0.8 * f->eng->w_idle * HEV_RADS_TO_RPM, smin_on);
    double ts = tmax - tmin;
    f->xlo = smin;
    f->xhi = smax * 1.02;
    f->ylo = tmin - (tmin < 0.0 ? 0.04 * ts : 0.0);
    f->yhi = tmax + 0.06 * ts;
}

/*
** Bins the running samples: row i holds the step ending at its time, of
** length t[i] - t[i-1]. A sample counts when the machine turns or carries
** torque (the engine: when its state says it runs, if the CSV has it).
*/
static void bin_points(plot_map_fig *f, const plot_table *t, const plot_column *s,
                       const plot_column *q)
{
    static double cw[NBX][NBY], cx[NBX][NBY], cy[NBX][NBY];
    memset(cw, 0, sizeof cw);
    memset(cx, 0, sizeof cx);
    memset(cy, 0, sizeof cy);
    int ct = plot_table_find(t, "time_s");
    const plot_column *tc = ct >= 0 && t->col[ct].numeric ? &t->col[ct] : NULL;
    const plot_column *ec = state_column(f, t);
    for (int i = 1; i < t->nrow; ++i) {
        double dt = tc ? tc->v[i] - tc->v[i - 1] : 1.0;
        f->t_total += dt;
        if (!sample_on(ec, s, q, i) || !(dt > 0.0))
            continue;
        f->t_on += dt;
        if (q->v[i] < 0.0)
            f->t_neg += dt;
        int bx = (int)((s->v[i] - f->xlo) / (f->xhi - f->xlo) * NBX);
        int by = (int)((q->v[i] - f->ylo) / (f->yhi - f->ylo) * NBY);
        bx = bx < 0 ? 0 : bx >= NBX ? NBX - 1 : bx;
        by = by < 0 ? 0 : by >= NBY ? NBY - 1 : by;
        cw[bx][by] += dt;
        cx[bx][by] += dt * s->v[i];
        cy[bx][by] += dt * q->v[i];
    }
    f->np = 0;
    for (int i = 0; i < NBX; ++i)
        for (int j = 0; j < NBY; ++j)
            if (cw[i][j] > 0.0) {
                f->px[f->np] = cx[i][j] / cw[i][j];
                f->py[f->np] = cy[i][j] / cw[i][j];
                f->pt[f->np] = cw[i][j];
                f->t_max = fmax(f->t_max, cw[i][j]);
                ++f->np;
            }
}

int plot_map_prepare(const plot_table *t, const hev_vehicle *veh, const char *which,
                     plot_map_fig **out)
{
    *out = NULL;
    plot_map_fig *f = calloc(1, sizeof *f);
    if (!f)
        return cli_nomem("plot", "--map");
    const char *prefix = pick_machine(f, veh, which);
    int cs, ctq;
    if (!prefix || !machine_columns(t, prefix, &cs, &ctq)) {
        free(f);
        return CLI_EXIT_INPUT;
    }
    axis_ranges(f, t, &t->col[cs], &t->col[ctq]);
    bin_points(f, t, &t->col[cs], &t->col[ctq]);
    *out = f;
    return CLI_EXIT_OK;
}

void plot_map_free(plot_map_fig *f)
{
    free(f);
}

/* ---- drawing --------------------------------------------------------------- */

/* Where a map value comes from: its table, outside its breakpoints (the
** table's rule or fitted model), an infeasible cell. */
enum { SRC_MAP, SRC_OUTSIDE, SRC_INFEASIBLE };

/* Inside the breakpoints of the machine's efficiency table of that quadrant. */
static bool motor_in_box(const hev_motor_def *m, double tq, double w)
{
    const hev_table2d *t = tq * w < 0.0 ? &m->eff_regen : &m->eff_motor;
    double a = fabs(w), q = fabs(tq);
    return a >= t->x[0] && a <= t->x[t->nx - 1] && q >= t->y[0] && q <= t->y[t->ny - 1];
}

/* The map's value at (rpm, N*m) inside the envelope (the torque pulled
** just inside it, so that contours end at the curve, which hides the rest):
** engine BSFC g/kWh (capped), machine efficiency %; *src: SRC_*. */
static double map_value(const plot_map_fig *f, double rpm, double tq, int *src)
{
    double w = rpm / HEV_RADS_TO_RPM, lo, hi;
    envelope(f, w, &lo, &hi);
    if (tq > 0.999 * hi)
        tq = 0.999 * hi;
    if (tq < 0.999 * lo)
        tq = 0.999 * lo;
    if (f->engine) {
        double kg_s = 0.0;
        unsigned fl = hev_engine_fuel_rate(f->eng, tq, w, &kg_s);
        *src = (fl & HEV_LOOKUP_INFEASIBLE) ? SRC_INFEASIBLE
               : (fl & HEV_LOOKUP_OUT_OF_RANGE) ? SRC_OUTSIDE : SRC_MAP;
        double p = tq * w;
        return p > 0.0 && kg_s > 0.0 ? fmin(kg_s * (1e3 * HEV_KWH_J) / p, 2000.0) : 2000.0;
    }
    *src = motor_in_box(f->mot, tq, w) ? SRC_MAP : SRC_OUTSIDE;
    return 100.0 * hev_motor_efficiency(f->mot, tq, w);
}

/* The engine's contour levels: the best BSFC of the grid plus steps. */
static int engine_levels(double best, double *lv)
{
    static const double add[] = {5, 10, 20, 35, 50, 75, 100, 150, 250, 400};
    double b = 5.0 * ceil(best / 5.0);
    int n = 0;
    for (size_t i = 0; i < sizeof add / sizeof add[0]; ++i)
        lv[n++] = b + add[i];
    return n;
}

typedef struct map_grid {
    PLFLT z[NGX][NGY], xg[NGX], yg[NGY];
    unsigned char src[NGX][NGY];
} map_grid;

/*
** The map on the contour grid; an infeasible point takes the value of the
** nearest feasible one below it in torque (so that no contour crowds
** along the cell's edge: the cell is whited out afterwards). *best: the
** best value inside the envelope and the map, at (*bx, *by).
*/
static void fill_grid(const plot_map_fig *f, map_grid *g, double *best, double *bx, double *by)
{
    double glo = f->engine ? 0.02 * f->yhi : f->ylo, ghi = f->yhi;
    /* up to the top speed, where the torque limit falls to zero */
    const double wtop = (f->engine ? f->eng->w_max : f->mot->max_speed) * HEV_RADS_TO_RPM;
    const double gxlo = fmax(f->xlo, -wtop), gxhi = fmin(f->xhi, wtop) * 0.9999;
    *best = f->engine ? HUGE_VAL : -HUGE_VAL;
    for (int i = 0; i < NGX; ++i) {
        g->xg[i] = gxlo + (gxhi - gxlo) * i / (NGX - 1);
        for (int j = 0; j < NGY; ++j) {
            g->yg[j] = glo + (ghi - glo) * j / (NGY - 1);
            double w = g->xg[i] / HEV_RADS_TO_RPM, lo, hi;
            envelope(f, w, &lo, &hi);
            int src;
            g->z[i][j] = map_value(f, g->xg[i], g->yg[j], &src);
            g->src[i][j] = (unsigned char)src;
            if (src == SRC_INFEASIBLE) {
                g->z[i][j] = j > 0 ? g->z[i][j - 1] : 2000.0;
                continue;
            }
            bool inside = g->yg[j] <= hi && g->yg[j] >= lo && fabs(w) > 0.0 && src == SRC_MAP;
            if (inside && (f->engine ? g->z[i][j] < *best : g->z[i][j] > *best)) {
                *best = g->z[i][j];
                *bx = g->xg[i];
                *by = g->yg[j];
            }
        }
    }
}

/* Grid cells whose corners all have source src, filled with colour (runs
** along the torque axis merged into one rectangle). */
static void shade_cells(const map_grid *g, int src, int colour)
{
    plcol0(colour);
    for (int i = 0; i + 1 < NGX; ++i)
        for (int j = 0; j + 1 < NGY;) {
            int k = j;
            while (k + 1 < NGY && g->src[i][k] == src && g->src[i + 1][k] == src &&
                   g->src[i][k + 1] == src && g->src[i + 1][k + 1] == src)
                ++k;
            if (k > j) {
                PLFLT xs[4] = {g->xg[i], g->xg[i + 1], g->xg[i + 1], g->xg[i]},
                      ys[4] = {g->yg[j], g->yg[j], g->yg[k], g->yg[k]};
                plfill(4, xs, ys);
                j = k;
            } else
                ++j;
        }
}

/* Contours of the map over the torque range of the grid (the engine: above
** zero torque, where BSFC exists), labelled, over grey where the values
** lie outside the map's breakpoints; infeasible cells white. */
static void draw_contours(const plot_map_fig *f, double ch, double *best, double *bx,
                          double *by)
{
    static map_grid g;
    fill_grid(f, &g, best, bx, by);
    shade_cells(&g, SRC_OUTSIDE, PLOT_C_SHADE);
    PLFLT *rows[NGX];
    for (int i = 0; i < NGX; ++i)
        rows[i] = g.z[i];
    double lv[16];
    int nl = 0;
    if (f->engine)
        nl = engine_levels(*best, lv);
    else {
        static const double ml[] = {70, 80, 85, 88, 90, 92, 94, 95, 96, 97};
        for (size_t i = 0; i < sizeof ml / sizeof ml[0]; ++i)
            if (ml[i] < *best)
                lv[nl++] = ml[i];
    }
    PLcGrid cg = {g.xg, g.yg, NULL, NGX, NGY, 0};
    plcol0(PLOT_C_SERIES + 1); /* blue */
    plwidth(1.0);
    pl_setcontlabelformat(4, 3);
    pl_setcontlabelparam(0.006, 0.5 * ch, 0.25, 1); /* labels as large as the page's letters */
    plcont((PLFLT_MATRIX)rows, NGX, NGY, 1, NGX, 1, NGY, lv, nl, pltr1, &cg);
    pl_setcontlabelparam(0.006, 0.45, 0.25, 0);
    shade_cells(&g, SRC_INFEASIBLE, PLOT_C_BG);
}

/* Whites out what lies outside the torque envelope, then draws its curves. */
static void draw_envelope(const plot_map_fig *f)
{
    PLFLT xs[NCURVE + 3], hi[NCURVE + 3], lo[NCURVE + 3];
    for (int k = 0; k <= NCURVE; ++k) {
        xs[k] = f->xlo + (f->xhi - f->xlo) * k / NCURVE;
        double l, h;
        envelope(f, xs[k] / HEV_RADS_TO_RPM, &l, &h);
        hi[k] = h;
        lo[k] = l;
    }
    PLFLT px[NCURVE + 3], py[NCURVE + 3];
    for (int side = 0; side < 2; ++side) {
        for (int k = 0; k <= NCURVE; ++k) {
            px[k] = xs[k];
            py[k] = side ? lo[k] : hi[k];
        }
        px[NCURVE + 1] = f->xhi;
        px[NCURVE + 2] = f->xlo;
        py[NCURVE + 1] = py[NCURVE + 2] = side ? f->ylo : f->yhi;
        plcol0(PLOT_C_BG);
        plfill(NCURVE + 3, px, py);
    }
    plcol0(PLOT_C_AXES);
    plwidth(2.6);
    plline(NCURVE + 1, xs, hi);
    if (!f->engine)
        plline(NCURVE + 1, xs, lo);
    plwidth(1.0);
}

/* The engine's operating line (speed vs power) as torque vs speed. */
static void draw_op_line(const plot_map_fig *f)
{
    const hev_table1d *ol = f->op_line;
    if (!ol || ol->n < 2)
        return;
    PLFLT xs[NCURVE + 1], ys[NCURVE + 1];
    int n = 0;
    double p0 = ol->x[0], p1 = ol->x[ol->n - 1];
    for (int k = 0; k <= NCURVE; ++k) {
        double p = p0 + (p1 - p0) * k / NCURVE, w = hev_table1d_eval(ol, p);
        if (!(w > 0.0))
            continue;
        xs[n] = w * HEV_RADS_TO_RPM;
        ys[n] = p / w;
        ++n;
    }
    plcol0(PLOT_C_SERIES + 2); /* vermillion */
    plwidth(2.2);
    pllsty(3);
    plline(n, xs, ys);
    pllsty(1);
    plwidth(1.0);
}

/* A filled circle of radius r mm at world (x, y): kx, ky world units per mm. */
static void disc(double x, double y, double r, double kx, double ky, double shade)
{
    enum { NS = 20 };
    PLFLT xs[NS + 1], ys[NS + 1];
    for (int k = 0; k <= NS; ++k) {
        double a = 2.0 * 3.14159265358979323846 * k / NS;
        xs[k] = x + r * kx * cos(a);
        ys[k] = y + r * ky * sin(a);
    }
    plcol1(shade);
    plfill(NS, xs, ys);
    plcol0(PLOT_C_AXES);
    plwidth(0.4);
    plline(NS + 1, xs, ys);
    plwidth(1.0);
}

/* World units per mm of the current viewport and window. */
static void world_per_mm(double *kx, double *ky)
{
    PLFLT sx0, sx1, sy0, sy1, vx0, vx1, vy0, vy1, wx0, wx1, wy0, wy1;
    plgspa(&sx0, &sx1, &sy0, &sy1);
    plgvpd(&vx0, &vx1, &vy0, &vy1);
    plgvpw(&wx0, &wx1, &wy0, &wy1);
    *kx = (wx1 - wx0) / ((vx1 - vx0) * (sx1 - sx0));
    *ky = (wy1 - wy0) / ((vy1 - vy0) * (sy1 - sy0));
}

/* Radius (mm) and shade of a cell of t seconds: area and darkness grow
** with the time. rmax: the longest cell's radius. */
static double point_radius(double t, double tmax, double rmax)
{
    return fmax(0.35, rmax * sqrt(t / tmax));
}

/* The points, the longest first so that short ones stay visible on top. */
static void draw_points(const plot_map_fig *f, double rmax)
{
    static int order[NBX * NBY];
    for (int i = 0; i < f->np; ++i)
        order[i] = i;
    for (int i = 1; i < f->np; ++i) /* insertion sort, longest first */
        for (int j = i; j > 0 && f->pt[order[j]] > f->pt[order[j - 1]]; --j) {
            int s = order[j];
            order[j] = order[j - 1];
            order[j - 1] = s;
        }
    double kx, ky;
    world_per_mm(&kx, &ky);
    for (int k = 0; k < f->np; ++k) {
        int i = order[k];
        double q = sqrt(f->pt[i] / f->t_max);
        disc(f->px[i], f->py[i], point_radius(f->pt[i], f->t_max, rmax), kx, ky, 0.15 + 0.85 * q);
    }
}

/* Light yellow to dark blue-purple (cmap1), for the time spent. */
static void time_colours(void)
{
    PLFLT pos[] = {0.0, 0.5, 1.0}, r[] = {1.0, 0.35, 0.2}, g[] = {0.85, 0.65, 0.1},
          b[] = {0.3, 0.55, 0.45}, al[] = {0.85, 0.85, 0.85};
    plscmap1la(1, 3, pos, r, g, b, al, NULL);
}

/* The key column right of the plot: what each mark is, in page units. */
static void draw_key(const plot_map_fig *f, const plot_area *a, double x0, double ytop,
                     double best, double rmax)
{
    PLFLT def, cur;
    plgchr(&def, &cur);
    PLFLT sx0, sx1, sy0, sy1;
    plgspa(&sx0, &sx1, &sy0, &sy1);
    const double line = 1.9 * cur / (sy1 - sy0), w = a->x1 - x0 - 0.01;
    char s[160];
    double y = ytop;
    plot_page_text(x0, y, 0.0, a->ch, w, f->engine ? "BSFC (g/kWh)" : "efficiency (%)");
    y -= line;
    plot_page_text(x0, y, 0.0, 0.85 * a->ch, w, "thin blue contours");
    y -= line;
    plot_page_text(x0, y, 0.0, 0.85 * a->ch, w,
                   f->engine ? "grey: outside the fuel map's" : "grey: outside the map's");
    y -= 0.8 * line;
    plot_page_text(x0, y, 0.0, 0.85 * a->ch, w,
                   f->engine ? "breakpoints (its rule applies)" : "breakpoints (fitted losses)");
    y -= 1.4 * line;
    plot_page_text(x0, y, 0.0, 0.85 * a->ch, w,
                   f->engine ? "thick: maximum torque" : "thick: torque limits");
    y -= line;
    if (f->engine && f->op_line) {
        plot_page_text(x0, y, 0.0, 0.85 * a->ch, w,
                       f->op_line_given ? "dashed: operating line (vehicle file)"
                                        : "dashed: operating line (best BSFC)");
        y -= line;
    }
    snprintf(s, sizeof s, "star: best %s %.0f %s", f->engine ? "BSFC" : "efficiency", best,
             f->engine ? "g/kWh" : "%");
    plot_page_text(x0, y, 0.0, 0.85 * a->ch, w, s);
    y -= 1.6 * line;
    if (!(f->t_max > 0.0)) { /* no running sample: no sizes to show */
        plot_page_text(x0, y, 0.0, a->ch, w, f->engine ? "the engine never ran" : "never turned");
        return;
    }
    plot_page_text(x0, y, 0.0, a->ch, w, "time at a point:");
    y -= line;
    plot_page_text(x0, y, 0.0, 0.85 * a->ch, w, "circle area and shade");
    y -= 0.9 * line;
    const double shown[] = {1.0, 0.25, 0.04};
    double pw = sx1 - sx0, ph = sy1 - sy0;
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
    for (size_t k = 0; k < sizeof shown / sizeof shown[0]; ++k) {
        double t = shown[k] * f->t_max, r = point_radius(t, f->t_max, rmax);
        y -= fmax(r / ph, 0.5 * line) + 0.3 * line;
        disc(x0 + rmax / pw, y, r, 1.0 / pw, 1.0 / ph, 0.15 + 0.85 * sqrt(shown[k]));
        snprintf(s, sizeof s, "%.1f s", t);
        plot_page_text(x0 + 2.4 * rmax / pw, y - 0.3 * line, 0.0, 0.85 * a->ch, w, s);
        y -= fmax(r / ph, 0.5 * line);
    }
    y -= 1.2 * line;
    snprintf(s, sizeof s, "%s on %.0f s of %.0f s", f->engine ? "running" : "turning or loaded",
             f->t_on, f->t_total);
    plot_page_text(x0, y, 0.0, 0.85 * a->ch, w, s);
    if (f->t_neg > 0.0) {
        y -= line;
        snprintf(s, sizeof s, "%.0f s at torque < 0%s", f->t_neg,
                 f->engine ? " (motored, no BSFC)" : "");
        plot_page_text(x0, y, 0.0, 0.85 * a->ch, w, s);
    }
}

void plot_map_draw(const plot_map_fig *f, const plot_area *a, const char *title,
                   const char *sub)
{
    const double w = a->x1 - a->x0, h = a->y1 - a->y0;
    const double vx0 = a->x0 + 0.1 * w, vx1 = a->x0 + 0.72 * w, vy0 = a->y0 + 0.1 * h,
                 vy1 = a->y1 - 0.12 * h;
    plschr(0.0, a->ch);
    time_colours();
    plvpor(vx0, vx1, vy0, vy1);
    plwind(f->xlo, f->xhi, f->ylo, f->yhi);
    double best = 0.0, bx = 0.0, by = 0.0;
    draw_contours(f, a->ch, &best, &bx, &by);
    draw_envelope(f);
    plcol0(PLOT_C_GRID);
    plwidth(0.5);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    plwidth(1.0);
    if (f->engine)
        draw_op_line(f);
    PLFLT sx0, sx1, sy0, sy1;
    plgspa(&sx0, &sx1, &sy0, &sy1);
    const double rmax = 0.022 * (vx1 - vx0) * (sx1 - sx0);
    draw_points(f, rmax);
    PLFLT bxs[1] = {bx}, bys[1] = {by};
    plcol0(PLOT_C_SERIES + 2);
    plssym(0.0, 2.2 * a->ch);
    plpoin(1, bxs, bys, 18); /* a star */
    plcol0(PLOT_C_AXES);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    char lab[200];
    snprintf(lab, sizeof lab, "%s speed (rpm)", f->engine ? "engine" : "shaft");
    plmtex("b", 3.0, 0.5, 0.5, lab);
    snprintf(lab, sizeof lab, "%s torque (N·m)", f->engine ? "brake" : "shaft");
    plmtex("l", 5.0, 0.5, 0.5, lab);
    plot_text(lab, sizeof lab, f->what);
    plmtex("t", 1.0, 0.0, 0.0, lab); /* clear of the frame, descenders included */
    draw_key(f, a, vx1 + 0.02 * w, vy1 - 0.01 * h, best, rmax);
    plot_area ta = *a;
    ta.x0 = vx0;
    plot_titles(&ta, vy1 + 0.045 * h, title, sub);
}
