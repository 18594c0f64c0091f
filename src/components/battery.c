/* battery.c - battery pack equivalent circuit, SOC and thermal step (battery.h). */
#include "hevsim/battery.h"

#include <math.h>
#include <pthread.h>
#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/units.h"
#include "components/store_common.h"
#include "components/store_math.h"

/* Table 3.3 (seed p. 57): 4.4 A*h pack of 40 series cells, 25 degC, BOL. */
static const double t33_soc[11] = {0, .1, .2, .3, .4, .5, .6, .7, .8, .9, 1};
static const double t33_voc[11] = {106.24, 116.36, 125.04, 132.44, 138.72, 144.04,
                                   148.6,  152.52, 155.96, 159.08, 162.08};
static const double t33_rohm_chg[11] = {0.0988, 0.0944, 0.0904, 0.0876, 0.0852, 0.0836,
                                        0.0820, 0.0812, 0.0804, 0.0800, 0.0792};
static const double t33_rohm_dis[11] = {0.1128, 0.1024, 0.0956, 0.0916, 0.0888, 0.0868,
                                        0.0852, 0.0836, 0.0824, 0.0816, 0.082};
static const double t33_rdyn_chg[11] = {0.8488, 0.7076, 0.5852, 0.4816, 0.3956, 0.3276,
                                        0.2764, 0.2420, 0.2240, 0.2220, 0.2356};
static const double t33_rdyn_dis[11] = {0.4396, 0.4280, 0.3904, 0.3408, 0.2892, 0.2436,
                                        0.2088, 0.1856, 0.1724, 0.1652, 0.156};
static const double t33_cdyn_chg[11] = {73.6,  86.1,  97.6,  108.0, 117.5, 125.7,
                                        132.9, 139.0, 143.9, 147.6, 150.1};
static const double t33_cdyn_dis[11] = {43.8,  63.8,  80.5,  94.3,  105.5, 114.7,
                                        122.0, 128.0, 132.9, 137.2, 141.2};

/* Pack-level column -> cell table over (SOC, one temperature). */
static void cell_table(hev_table2d *t, const double *pack, double factor)
{
    double z[11];
    const double temp = 25.0 + HEV_CELSIUS_K;
    for (int i = 0; i < 11; ++i)
        z[i] = pack[i] * factor;
    hev_table2d_init(t, 11, t33_soc, 1, &temp, z, NULL, HEV_OOR_CLAMP, HEV_OOR_CLAMP,
                     "table3.3", NULL);
}

/* The default pack, built once (constants only, the same every time). */
static hev_battery_def default_battery;
static pthread_once_t default_battery_once = PTHREAD_ONCE_INIT;

static void default_battery_build(void)
{
    hev_battery_def d;
    memset(&d, 0, sizeof d);
    strcpy(d.name, "seed_table33");
    const double ns = 40.0;
    cell_table(&d.v_oc_chg, t33_voc, 1.0 / ns);
    cell_table(&d.v_oc_dis, t33_voc, 1.0 / ns);
    cell_table(&d.r_ohm_chg, t33_rohm_chg, 1.0 / ns);
    cell_table(&d.r_ohm_dis, t33_rohm_dis, 1.0 / ns);
    cell_table(&d.r_dyn_chg, t33_rdyn_chg, 1.0 / ns);
    cell_table(&d.r_dyn_dis, t33_rdyn_dis, 1.0 / ns);
    cell_table(&d.c_dyn_chg, t33_cdyn_chg, ns);
    cell_table(&d.c_dyn_dis, t33_cdyn_dis, ns);
    hev_table2d_constant(&d.eta_chg, 1.0);
    d.capacity_ah = 4.4;
    d.n_series = 40;
    d.n_parallel = 1;
    /* Assumptions (not in the seed), see docs/battery.md. */
    d.v_cell_min = 2.5;
    d.v_cell_max = 4.2;
    d.i_cell_max_chg = 200.0;
    d.i_cell_max_dis = 200.0;
    d.soc_min = 0.0;
    d.soc_max = 1.0;
    d.cell_mass = 0.25;
    d.extra_mass = 0.0;
    d.cell_volume = 0.0;
    d.specific_heat = 1000.0;
    d.h_bat = 10.0;
    d.t_coolant = 25.0 + HEV_CELSIUS_K;
    d.d_entropy = 0.0;
    default_battery = d;
}

/* A copy of the one default_battery_build fills: every vehicle and store
** file starts from it, and its eight cell tables cost more than the copy. */
hev_battery_def hev_battery_def_default(void)
{
    pthread_once(&default_battery_once, default_battery_build);
    return default_battery;
}

hev_battery_state hev_battery_state_init(double soc, double temperature)
{
    hev_battery_state s = {soc, 0.0, temperature};
    return s;
}

static hev_status check_cells(const hev_table2d *t, const char *key, double lo, double hi,
                              bool lo_open, hev_error *err)
{
    hev_status s = hev_table2d_validate(t, key, err);
    if (s != HEV_OK)
        return s;
    if (t->n_infeasible)
        return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, key,
                             "battery tables may not have infeasible cells");
    for (int i = 0; i < t->nx; ++i)
        for (int j = 0; j < t->ny; ++j) {
            double z = t->z[i][j];
            if (!isfinite(z) || z > hi || z < lo || (lo_open && z == lo))
                return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                     "cell [%d][%d] = %g is outside %s%g, %g]", i, j, z,
                                     lo_open ? "(" : "[", lo, hi);
        }
    return HEV_OK;
}

hev_status hev_battery_def_validate(const hev_battery_def *d, hev_error *err)
{
    hev_status s;
    if ((s = check_cells(&d->v_oc_chg, "v_oc_chg", 0.0, 1e4, true, err)) ||
        (s = check_cells(&d->v_oc_dis, "v_oc_dis", 0.0, 1e4, true, err)) ||
        (s = check_cells(&d->r_ohm_chg, "r_ohm_chg", 0.0, 1e3, true, err)) ||
        (s = check_cells(&d->r_ohm_dis, "r_ohm_dis", 0.0, 1e3, true, err)) ||
        (s = check_cells(&d->r_dyn_chg, "r_dyn_chg", 0.0, 1e6, true, err)) ||
        (s = check_cells(&d->r_dyn_dis, "r_dyn_dis", 0.0, 1e6, true, err)) ||
        (s = check_cells(&d->c_dyn_chg, "c_dyn_chg", 0.0, 1e9, true, err)) ||
        (s = check_cells(&d->c_dyn_dis, "c_dyn_dis", 0.0, 1e9, true, err)) ||
        (s = check_cells(&d->eta_chg, "eta_chg", 0.0, 1.0, true, err)))
        return s;
    if (!(d->capacity_ah > 0.0) || !isfinite(d->capacity_ah))
        return hev_store_bad(err, "capacity_ah", "must be > 0");
    if (d->n_series < 1)
        return hev_store_bad(err, "n_series", "must be >= 1");
    if (d->n_parallel < 1)
        return hev_store_bad(err, "n_parallel", "must be >= 1");
    if (!(d->v_cell_min >= 0.0) || !(d->v_cell_max > d->v_cell_min) || !isfinite(d->v_cell_max))
        return hev_store_bad(err, "v_cell_max", "need 0 <= v_cell_min < v_cell_max");
    if (!(d->i_cell_max_chg > 0.0) || !isfinite(d->i_cell_max_chg))
        return hev_store_bad(err, "i_cell_max_chg", "must be > 0");
    if (!(d->i_cell_max_dis > 0.0) || !isfinite(d->i_cell_max_dis))
        return hev_store_bad(err, "i_cell_max_dis", "must be > 0");
    if (!(d->soc_min >= 0.0) || !(d->soc_max > d->soc_min) || !(d->soc_max <= 1.0))
        return hev_store_bad(err, "soc_max", "need 0 <= soc_min < soc_max <= 1");
    if (!(d->cell_mass > 0.0) || !isfinite(d->cell_mass))
        return hev_store_bad(err, "cell_mass", "must be > 0");
    if (!(d->extra_mass >= 0.0) || !isfinite(d->extra_mass))
        return hev_store_bad(err, "extra_mass", "must be >= 0");
    if (!(d->cell_volume >= 0.0) || !isfinite(d->cell_volume))
        return hev_store_bad(err, "cell_volume", "must be >= 0 (0 = unknown)");
    if (!(d->specific_heat > 0.0) || !isfinite(d->specific_heat))
        return hev_store_bad(err, "specific_heat", "must be > 0");
    if (!(d->h_bat >= 0.0) || !isfinite(d->h_bat))
        return hev_store_bad(err, "h_bat", "must be >= 0");
    if (!(d->t_coolant > 0.0) || !isfinite(d->t_coolant))
        return hev_store_bad(err, "t_coolant", "must be > 0 K");
    if (!isfinite(d->d_entropy))
        return hev_store_bad(err, "d_entropy", "must be finite");
    return HEV_OK;
}

double hev_battery_capacity_ah(const hev_battery_def *d)
{
    return d->capacity_ah * d->n_parallel;
}

double hev_battery_mass(const hev_battery_def *d)
{
    return hev_pack_mass(d->cell_mass, d->n_series, d->n_parallel, d->extra_mass);
}

double hev_battery_volume(const hev_battery_def *d)
{
    return hev_pack_volume(d->cell_volume, d->n_series, d->n_parallel);
}

void hev_battery_voltage_limits(const hev_battery_def *d, double *v_min, double *v_max)
{
    hev_pack_voltage_window(d->v_cell_min, d->v_cell_max, d->n_series, v_min, v_max);
}

void hev_battery_current_max(const hev_battery_def *d, double *i_chg, double *i_dis)
{
    *i_chg = d->i_cell_max_chg * d->n_parallel;
    *i_dis = d->i_cell_max_dis * d->n_parallel;
}

/*
** Bilinear stencil of a table at (x, y), with the same out-of-range rules as
** hev_table2d_lookup (battery tables have no infeasible cells: validated).
*/
typedef struct axis_memo {
    int n;           /* breakpoints of the axis last located (0: none yet) */
    hev_oor rule;
    int lo;          /* its interval */
    double q, xlo, xhi, t; /* query, x[lo], x[lo+1], weight found */
} axis_memo;

typedef struct stencil {
    int i, j, i1, j1;
    double w00, w10, w01, w11;
    axis_memo mx, my; /* the previous table's location on each axis */
} stencil;

/* hint: an interval index to try first (the previous table's): tables on the
** same grid then skip the binary search; any other grid still gets it right. */
static inline int find(const double *x, int n, double q, hev_oor rule, int hint, double *w)
{
    if (n == 1) {
        *w = 0.0;
        return 0;
    }
    int lo = 0, hi = n - 1;
    if (q <= x[0]) {
        hi = 1;
    } else if (q >= x[n - 1]) {
        lo = n - 2;
    } else if (hint >= 0 && hint < n - 1 && x[hint] <= q && q < x[hint + 1]) {
        lo = hint;
    } else {
        while (hi - lo > 1) {
            int mid = (lo + hi) / 2;
            if (x[mid] <= q)
                lo = mid;
            else
                hi = mid;
        }
    }
    double t = (q - x[lo]) / (x[lo + 1] - x[lo]);
    if (rule == HEV_OOR_CLAMP)
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    *w = t;
    return lo;
}

/*
** find, reusing the previous table's result when it must be the same: find's
** (lo, t) depends only on n, the rule, q and x[lo], x[lo+1] (each of its
** branches picks lo from those: q <= x[0] gives lo = 0, q >= x[n-1] gives
** lo = n-2, else the unique x[lo] <= q < x[lo+1]), so a table whose axis
** has the same n and the same two breakpoints there gets the same numbers
** (the charge and discharge tables of a pack usually share one SOC grid).
*/
static inline int find_memo(const double *x, int n, double q, hev_oor rule, axis_memo *m, double *w)
{
    if (n > 1 && m->n == n && m->rule == rule && m->q == q && x[m->lo] == m->xlo &&
        x[m->lo + 1] == m->xhi) {
        *w = m->t;
        return m->lo;
    }
    int lo = find(x, n, q, rule, m->n == n ? m->lo : -1, w);
    if (n > 1) {
        m->n = n;
        m->rule = rule;
        m->lo = lo;
        m->q = q;
        m->xlo = x[lo];
        m->xhi = x[lo + 1];
        m->t = *w;
    }
    return lo;
}

static void stencil_of(const hev_table2d *t, double x, double y, stencil *s)
{
    double u, v;
    s->i = find_memo(t->x, t->nx, x, t->x_rule, &s->mx, &u);
    s->j = find_memo(t->y, t->ny, y, t->y_rule, &s->my, &v);
    s->i1 = t->nx > 1 ? s->i + 1 : s->i;
    s->j1 = t->ny > 1 ? s->j + 1 : s->j;
    s->w00 = (1.0 - u) * (1.0 - v);
    s->w10 = u * (1.0 - v);
    s->w01 = (1.0 - u) * v;
    s->w11 = u * v;
}

static double apply(const hev_table2d *t, const stencil *s)
{
    return s->w00 * t->z[s->i][s->j] + s->w10 * t->z[s->i1][s->j] +
           s->w01 * t->z[s->i][s->j1] + s->w11 * t->z[s->i1][s->j1];
}

/* The general (2-D) case of value, kept out of line. */
static double value_2d(const hev_table2d *t, double x, double y, stencil *s)
{
    if (t->nx == 1 && t->ny == 1)
        return t->z[0][0];
    stencil_of(t, x, y, s);
    return apply(t, s);
}

/* Value of t at (x, y); s carries the previous table's location. One
** temperature column (Table 3.3) is 1-D in SOC: when the previous table's
** interval and weight hold for this one (find_memo's rule), inline. */
static inline double value(const hev_table2d *t, double x, double y, stencil *s)
{
    if (t->ny == 1 && t->nx > 1) {
        const axis_memo *m = &s->mx;
        if (m->n == t->nx && m->rule == t->x_rule && m->q == x && t->x[m->lo] == m->xlo &&
            t->x[m->lo + 1] == m->xhi) {
            const double u = m->t;
            return (1.0 - u) * t->z[m->lo][0] + u * t->z[m->lo + 1][0];
        }
        double u;
        int i = find_memo(t->x, t->nx, x, t->x_rule, &s->mx, &u);
        return (1.0 - u) * t->z[i][0] + u * t->z[i + 1][0];
    }
    return value_2d(t, x, y, s);
}

static void params_at_s(const hev_battery_def *d, double soc, double temp, bool charge,
                        hev_battery_params *p, stencil *sp);

void hev_battery_params_at(const hev_battery_def *d, double soc, double temp, bool charge,
                           hev_battery_params *p)
{
    stencil s;
    memset(&s, 0, sizeof s);
    params_at_s(d, soc, temp, charge, p, &s);
}

/* hev_battery_params_at with the location memo s carried in and out. */
static void params_at_s(const hev_battery_def *d, double soc, double temp, bool charge,
                        hev_battery_params *p, stencil *sp)
{
    const double ns = d->n_series, np = d->n_parallel, rs = ns / np;
    double eta = 1.0;
    /* Eqs. 3.38-3.41: parameter set by the sign of the current. */
    const hev_table2d *tv = charge ? &d->v_oc_chg : &d->v_oc_dis;
    const hev_table2d *t0 = charge ? &d->r_ohm_chg : &d->r_ohm_dis;
    const hev_table2d *t1 = charge ? &d->r_dyn_chg : &d->r_dyn_dis;
    const hev_table2d *tc = charge ? &d->c_dyn_chg : &d->c_dyn_dis;
    const double v = value(tv, soc, temp, sp);
    double r0, r1, c1;
    const axis_memo *m = &sp->mx;
    if (tv->ny == 1 && tv->nx > 1) {
        /* value() left tv's SOC location (n, rule, lo, x[lo], x[lo+1], weight
        ** at q = soc) in the memo; a table with the same n, rule and the
        ** same two breakpoints there gets the same interval and weight
        ** (find_memo's rule), so its value is the same interpolation:
        ** read the memo once instead of per table */
        const int n = m->n, lo = m->lo;
        const hev_oor rule = m->rule;
        const double xlo = m->xlo, xhi = m->xhi, u = m->t;
#define SAME_AT(t) ((t)->ny == 1 && (t)->nx == n && (t)->x_rule == rule && (t)->x[lo] == xlo && \
                    (t)->x[lo + 1] == xhi)
#define AT(t) ((1.0 - u) * (t)->z[lo][0] + u * (t)->z[lo + 1][0])
        r0 = SAME_AT(t0) ? AT(t0) : value(t0, soc, temp, sp);
        r1 = SAME_AT(t1) ? AT(t1) : value(t1, soc, temp, sp);
        c1 = SAME_AT(tc) ? AT(tc) : value(tc, soc, temp, sp);
#undef SAME_AT
#undef AT
    } else {
        r0 = value(t0, soc, temp, sp);
        r1 = value(t1, soc, temp, sp);
        c1 = value(tc, soc, temp, sp);
    }
    if (charge)
        eta = value(&d->eta_chg, soc, temp, sp);
    p->v_oc = v * ns;
    p->r_ohm = r0 * rs;
    p->r_dyn = r1 * rs;
    p->c_dyn = c1 / rs;
    p->eta = eta;
    p->cap_c = d->capacity_ah * np * 3600.0;
    p->charge = charge;
}

/* I == 0 relaxes with the set matching the sign of V_dyn (documented choice). */
static bool use_charge_set(double current, double v_dyn)
{
    return current > 0.0 || (current == 0.0 && v_dyn > 0.0);
}

double hev_battery_voltage(const hev_battery_def *d, const hev_battery_state *st, double i)
{
    hev_battery_params p;
    hev_battery_params_at(d, st->soc, st->temperature, use_charge_set(i, st->v_dyn), &p);
    return p.v_oc + i * p.r_ohm + st->v_dyn; /* Eq. 3.37 */
}

/* Limit flags of a step with current i from the present state (parameters p). */
static unsigned step_flags(const hev_battery_def *d, const hev_battery_state *st,
                           const hev_battery_params *p, double i, double v_start,
                           double v_end, double soc1)
{
    double vmin, vmax, ic, id;
    hev_battery_voltage_limits(d, &vmin, &vmax);
    hev_battery_current_max(d, &ic, &id);
    const double tol = HEV_STORE_TOL;
    (void)p;
    unsigned f = hev_store_vi_flags(v_start, v_end, vmin, vmax, i, ic, id);
    if (i > 0.0 && soc1 > d->soc_max + tol && soc1 > st->soc)
        f |= HEV_STORE_LIM_SOC_MAX;
    if (i < 0.0 && soc1 < d->soc_min - tol)
        f |= HEV_STORE_LIM_SOC_MIN;
    return f;
}

/*
** The step proper, with parameters p frozen at the start state. Fills every
** energy (exact for constant current) and advances the state.
*/
static void step_core(const hev_battery_def *d, hev_battery_state *st,
                      const hev_battery_params *p, const hev_rc_step *coeffs, double i,
                      double dt, hev_store_out *o)
{
    hev_rc_step rc;
    if (coeffs)
        rc = *coeffs; /* already computed for these parameters and dt */
    else
        hev_rc_coeffs(p->r_dyn, p->c_dyn, dt, &rc);
    hev_rc_apply(st->v_dyn, i, p->r_dyn, p->c_dyn, dt, &rc); /* Eqs. 3.40-3.41, exact */
    const double v0 = p->v_oc + i * p->r_ohm;                /* Eqs. 3.37, 3.39 */
    const double q = i * dt;                                 /* C through the terminals */
    const double eta = i > 0.0 ? p->eta : 1.0;               /* Eq. 3.43: on charge only */
    const double inv_dt = 1.0 / dt;
    const double soc1 = st->soc + eta * q / p->cap_c;        /* Eq. 3.43, exact */

    memset(o, 0, sizeof *o);
    o->current = i;
    o->v_oc = p->v_oc;
    o->v_start = v0 + st->v_dyn;
    o->v_end = v0 + rc.v1;
    o->v_terminal = v0 + rc.int_v * inv_dt;
    o->e_ohmic = i * i * p->r_ohm * dt;                      /* Eq. 3.45 */
    o->e_terminal = p->v_oc * q + o->e_ohmic + i * rc.int_v;
    o->power = o->e_terminal * inv_dt;
    o->e_stored = p->v_oc * eta * q;
    o->e_coulombic = p->v_oc * (1.0 - eta) * q;
    o->e_rc_heat = rc.heat;                                  /* Eqs. 3.46-3.47: V_dyn^2/R_dyn */
    o->e_rc_cap = rc.e_cap;
    o->limit_flags = step_flags(d, st, p, i, o->v_start, o->v_end, soc1);

    /* Eqs. 3.44-3.49: lumped thermal, reversible heat dS*I*eta*T/F per cell. */
    const double mc = hev_battery_mass(d) * d->specific_heat;
    const double k = d->d_entropy * i * eta * d->n_series * (1.0 / HEV_FARADAY_SEED);
    const double qirr = (o->e_ohmic + o->e_rc_heat) * inv_dt;
    double t1, int_t;
    hev_thermal_step(st->temperature, qirr, k, d->h_bat, d->t_coolant, mc, dt, &t1, &int_t);
    o->heat = qirr;
    o->e_reversible = k * int_t;
    o->e_dissipated = d->h_bat * (d->t_coolant * dt - int_t);

    st->soc = soc1;
    st->v_dyn = rc.v1;
    st->temperature = t1;
    o->soc = soc1;
    o->temperature = t1;
}

hev_status hev_battery_step_current(const hev_battery_def *d, hev_battery_state *st,
                                    double current, double dt, hev_store_out *out)
{
    if (hev_store_bad_input(current, dt))
        return HEV_ERR_ARG;
    hev_battery_params p;
    hev_battery_params_at(d, st->soc, st->temperature, use_charge_set(current, st->v_dyn), &p);
    step_core(d, st, &p, NULL, current, dt, out);
    return HEV_OK;
}

/* Limits of one direction: current bound (A, signed, 0 if none), which limit
** binds, and the quadratic P(I) = reff*I^2 + b*I of the step. */
typedef struct dir_limit {
    hev_battery_params p;
    hev_rc_step rc; /* RC coefficients of p over dt */
    double i_lim;   /* A, signed (>= 0 charge, <= 0 discharge) */
    unsigned flag;  /* binding HEV_STORE_LIM_* */
    double reff, b; /* Ohm, V */
} dir_limit;

static void direction_limit_s(const hev_battery_def *d, const hev_battery_state *st, double dt,
                              bool charge, dir_limit *L, stencil *sp)
{
    hev_battery_params *p = &L->p;
    params_at_s(d, st->soc, st->temperature, charge, p, sp);
    hev_rc_coeffs(p->r_dyn, p->c_dyn, dt, &L->rc);
    const hev_rc_step rc = L->rc;
    double vmin, vmax, ic, id;
    hev_battery_voltage_limits(d, &vmin, &vmax);
    hev_battery_current_max(d, &ic, &id);
    const double vd0 = st->v_dyn;
    /* V_end(I) = V_oc + I*(R_ohm + R_dyn*om) + vd0*a; V_start(I) = V_oc + I*R_ohm + vd0. */
    const double s_end = p->r_ohm + p->r_dyn * rc.om;
    L->reff = p->r_ohm + p->r_dyn * rc.one_m_g;
    L->b = p->v_oc + rc.g * vd0;
    if (charge) {
        double lim = ic;
        unsigned f = HEV_STORE_LIM_I_CHG;
        double c1 = (vmax - p->v_oc - vd0 * rc.a) / s_end;
        double c2 = (vmax - p->v_oc - vd0) / p->r_ohm;
        double c3 = (d->soc_max - st->soc) * p->cap_c / (p->eta * dt);
        if (c1 < lim) { lim = c1; f = HEV_STORE_LIM_V_MAX; }
        if (c2 < lim) { lim = c2; f = HEV_STORE_LIM_V_MAX; }
        if (c3 < lim) { lim = c3; f = HEV_STORE_LIM_SOC_MAX; }
        L->i_lim = lim > 0.0 ? lim : 0.0;
        L->flag = f;
    } else {
        double lim = -id;
        unsigned f = HEV_STORE_LIM_I_DIS;
        double c1 = (vmin - p->v_oc - vd0 * rc.a) / s_end;
        double c2 = (vmin - p->v_oc - vd0) / p->r_ohm;
        double c3 = -(st->soc - d->soc_min) * p->cap_c / dt;
        if (c1 > lim) { lim = c1; f = HEV_STORE_LIM_V_MIN; }
        if (c2 > lim) { lim = c2; f = HEV_STORE_LIM_V_MIN; }
        if (c3 > lim) { lim = c3; f = HEV_STORE_LIM_SOC_MIN; }
        L->i_lim = lim < 0.0 ? lim : 0.0;
        L->flag = f;
    }
}

static void direction_limit(const hev_battery_def *d, const hev_battery_state *st, double dt,
                            bool charge, dir_limit *L)
{
    stencil s;
    memset(&s, 0, sizeof s);
    direction_limit_s(d, st, dt, charge, L, &s);
}

static double quad_power(const dir_limit *L, double i)
{
    return L->reff * i * i + L->b * i;
}

/* Power limit magnitude of a direction, with the maximum-power point cap. */
static double direction_power(dir_limit *L, bool charge)
{
    if (charge) {
        double pw = quad_power(L, L->i_lim);
        return pw > 0.0 ? pw : 0.0;
    }
    double i_mp = -L->b / (2.0 * L->reff); /* dP/dI = 0 */
    if (i_mp > 0.0)
        i_mp = 0.0;
    if (L->i_lim < i_mp) {
        L->i_lim = i_mp;
        L->flag = HEV_STORE_LIM_P_MAX;
    }
    double pw = -quad_power(L, L->i_lim);
    return pw > 0.0 ? pw : 0.0;
}

hev_status hev_battery_current_limits(const hev_battery_def *d, const hev_battery_state *st,
                                      double dt, double *i_chg_max, double *i_dis_max)
{
    if (hev_store_bad_input(st->soc, dt))
        return HEV_ERR_ARG;
    dir_limit c, k;
    direction_limit(d, st, dt, true, &c);
    direction_limit(d, st, dt, false, &k);
    if (i_chg_max)
        *i_chg_max = c.i_lim;
    if (i_dis_max)
        *i_dis_max = -k.i_lim;
    return HEV_OK;
}

hev_status hev_battery_power_limits(const hev_battery_def *d, const hev_battery_state *st,
                                    double dt, double *p_chg_max, double *p_dis_max)
{
    if (hev_store_bad_input(st->soc, dt))
        return HEV_ERR_ARG;
    dir_limit c, k;
    direction_limit(d, st, dt, true, &c);
    direction_limit(d, st, dt, false, &k);
    if (p_chg_max)
        *p_chg_max = direction_power(&c, true);
    if (p_dis_max)
        *p_dis_max = direction_power(&k, false);
    return HEV_OK;
}

/*
** The step at power (!= 0) in the direction of limit L whose power limit is
** pmax (direction_power): refused beyond pmax, else at the current that
** gives it. Shared by hev_battery_step_power and its prepared form.
*/
static hev_status step_within(const hev_battery_def *d, hev_battery_state *st,
                              const dir_limit *L, double pmax, double power, double dt,
                              hev_store_out *out)
{
    const bool charge = power > 0.0;
    if (hev_store_beyond(power, pmax)) {
        hev_store_out_refused(out, L->flag, st->soc, st->temperature);
        out->p_limit = charge ? pmax : -pmax;
        return HEV_ERR_LIMIT;
    }
    double i;
    /* No root, or not finite: only at the maximum-power point itself (round-off). */
    if (!hev_store_current_for_power(L->reff, L->b, power, &i) || !isfinite(i))
        i = L->i_lim;
    /* Within the round-off tolerance above: never beyond the current bound. */
    if (charge ? i > L->i_lim : i < L->i_lim)
        i = L->i_lim;
    step_core(d, st, &L->p, &L->rc, i, dt, out);
    out->p_limit = charge ? pmax : -pmax;
    return HEV_OK;
}

hev_status hev_battery_step_power(const hev_battery_def *d, hev_battery_state *st,
                                  double power, double dt, hev_store_out *out)
{
    if (hev_store_bad_input(power, dt))
        return HEV_ERR_ARG;
    if (power == 0.0)
        return hev_battery_step_current(d, st, 0.0, dt, out);
    const bool charge = power > 0.0;
    dir_limit L;
    direction_limit(d, st, dt, charge, &L);
    const double pmax = direction_power(&L, charge); /* (may cap L at the MPP) */
    return step_within(d, st, &L, pmax, power, dt, out);
}

/* ---- prepared limits (see battery.h) -------------------------------------- */

_Static_assert(sizeof(dir_limit) <= sizeof(((hev_battery_prep *)0)->priv[0]),
               "hev_battery_prep.priv too small for dir_limit");

static bool same_state(const hev_battery_state *a, const hev_battery_state *b)
{
    return a->soc == b->soc && a->v_dyn == b->v_dyn && a->temperature == b->temperature;
}

hev_status hev_battery_prepare(const hev_battery_def *d, const hev_battery_state *st, double dt,
                               hev_battery_prep *prep)
{
    prep->valid = false;
    prep->p_chg_max = prep->p_dis_max = 0.0;
    if (hev_store_bad_input(st->soc, dt))
        return HEV_ERR_ARG;
    dir_limit c, k;
    stencil sp; /* one location of (SOC, T) for both sets */
    sp.mx.n = sp.my.n = 0; /* empty memos: every use checks n first (find_memo, value) */
    direction_limit_s(d, st, dt, true, &c, &sp);
    direction_limit_s(d, st, dt, false, &k, &sp);
    prep->p_chg_max = direction_power(&c, true);  /* (both as hev_battery_power_limits) */
    prep->p_dis_max = direction_power(&k, false);
    memcpy(prep->priv[0], &c, sizeof c);
    memcpy(prep->priv[1], &k, sizeof k);
    prep->st = *st;
    prep->dt = dt;
    prep->valid = true;
    return HEV_OK;
}

/* hev_battery_step_power with its direction_limit + direction_power taken
** from prep (same state and dt: the same numbers). */
hev_status hev_battery_step_power_prepared(const hev_battery_def *d, hev_battery_state *st,
                                           const hev_battery_prep *prep, double power,
                                           double dt, hev_store_out *out)
{
    if (!prep || !prep->valid || prep->dt != dt || !same_state(&prep->st, st))
        return hev_battery_step_power(d, st, power, dt, out);
    if (hev_store_bad_input(power, dt))
        return HEV_ERR_ARG;
    dir_limit L;
    if (power == 0.0) {
        /* hev_battery_step_current(0): the set by V_dyn's sign, its RC
        ** coefficients over dt are the prepared direction's */
        memcpy(&L, prep->priv[use_charge_set(0.0, st->v_dyn) ? 0 : 1], sizeof L);
        step_core(d, st, &L.p, &L.rc, 0.0, dt, out);
        return HEV_OK;
    }
    const bool charge = power > 0.0;
    memcpy(&L, prep->priv[charge ? 0 : 1], sizeof L);
    return step_within(d, st, &L, charge ? prep->p_chg_max : prep->p_dis_max, power, dt, out);
}

hev_status hev_battery_step_voltage(const hev_battery_def *d, hev_battery_state *st,
                                    double voltage, double dt, hev_store_out *out)
{
    if (hev_store_bad_input(voltage, dt))
        return HEV_ERR_ARG;
    hev_battery_params p;
    hev_rc_step rc;
    double i = 0.0;
    bool found = false;
    for (int pass = 0; pass < 2 && !found; ++pass) {
        const bool charge = pass == 0;
        hev_battery_params_at(d, st->soc, st->temperature, charge, &p);
        hev_rc_coeffs(p.r_dyn, p.c_dyn, dt, &rc);
        /* V_end = V_oc + I*(R_ohm + R_dyn*(1 - a)) + V_dyn0*a = voltage. */
        i = (voltage - p.v_oc - st->v_dyn * rc.a) / (p.r_ohm + p.r_dyn * rc.om);
        found = charge ? i > 0.0 : i < 0.0;
    }
    if (!found) { /* between the charge and discharge rest voltages */
        i = 0.0;
        hev_battery_params_at(d, st->soc, st->temperature, use_charge_set(0.0, st->v_dyn), &p);
        hev_rc_coeffs(p.r_dyn, p.c_dyn, dt, &rc);
    }
    double vmin, vmax, ic, id;
    hev_battery_voltage_limits(d, &vmin, &vmax);
    hev_battery_current_max(d, &ic, &id);
    unsigned f = hev_store_vi_flags(voltage, voltage, vmin, vmax, i, ic, id);
    const double soc1 = st->soc + (i > 0.0 ? p.eta : 1.0) * i * dt / p.cap_c;
    if (i > 0.0 && soc1 > d->soc_max + HEV_STORE_TOL)
        f |= HEV_STORE_LIM_SOC_MAX;
    if (i < 0.0 && soc1 < d->soc_min - HEV_STORE_TOL)
        f |= HEV_STORE_LIM_SOC_MIN;
    if (f) {
        hev_store_out_refused(out, f, st->soc, st->temperature);
        out->current = i;
        return HEV_ERR_LIMIT;
    }
    step_core(d, st, &p, &rc, i, dt, out);
    out->limit_flags = 0; /* V_start may differ from the held voltage: not a limit */
    return HEV_OK;
}
