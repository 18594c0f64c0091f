/* engine.c - internal combustion engine, seed Section 3.1 (see engine.h, docs/engine.md). */
#include "hevsim/engine.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/units.h"

/* ---- fuel ----------------------------------------------------------------- */

/*
** Argonne GREET "Lower and Higher Heating Values of Gas, Liquid and Solid
** Fuels": conventional diesel 128,450 Btu/gal LHV, 3,167 g/gal, 86.5 % C;
** conventional gasoline 116,090 Btu/gal, 2,819 g/gal, 86.3 % C.
** 1 Btu = 1055.056 J, 1 US gal = 3.785411784 L.
*/
#define BTU_J 1055.05585262
static hev_fuel make_fuel(const char *name, double btu_per_gal, double g_per_gal, double c)
{
    hev_fuel f;
    memset(&f, 0, sizeof f);
    snprintf(f.name, sizeof f.name, "%s", name);
    f.density_kg_per_l = g_per_gal * 1e-3 / HEV_GALLON_US_L;
    f.lhv = btu_per_gal * BTU_J / (g_per_gal * 1e-3);
    f.carbon_fraction = c;
    return f;
}

hev_fuel hev_fuel_diesel(void) { return make_fuel("diesel", 128450.0, 3167.0, 0.865); }
hev_fuel hev_fuel_gasoline(void) { return make_fuel("gasoline", 116090.0, 2819.0, 0.863); }

/*
** Hydrogen (fuel-cell vehicles imported from FASTSim, docs/fastsim.md): LHV
** 120 MJ/kg (US DOE Hydrogen Program, "Hydrogen Fuel Basics": 120 MJ/kg
** lower heating value), no carbon. Density: liquid hydrogen at its boiling
** point, 70.8 kg/m^3 (NIST Chemistry WebBook), only so that a volume can be
** printed; the mass and the gasoline-gallon equivalent are the figures.
*/
hev_fuel hev_fuel_hydrogen(void)
{
    hev_fuel f;
    memset(&f, 0, sizeof f);
    snprintf(f.name, sizeof f.name, "hydrogen");
    f.density_kg_per_l = 0.0708;
    f.lhv = 120.0e6;
    f.carbon_fraction = 0.0;
    return f;
}

hev_status hev_fuel_by_name(const char *name, hev_fuel *out)
{
    if (!name)
        return HEV_ERR_ARG;
    if (!strcmp(name, "diesel")) {
        *out = hev_fuel_diesel();
        return HEV_OK;
    }
    if (!strcmp(name, "gasoline")) {
        *out = hev_fuel_gasoline();
        return HEV_OK;
    }
    if (!strcmp(name, "hydrogen")) {
        *out = hev_fuel_hydrogen();
        return HEV_OK;
    }
    return HEV_ERR_NOT_FOUND;
}

double hev_fuel_co2_per_kg(const hev_fuel *f)
{
    return f->carbon_fraction * HEV_M_CO2_G_MOL / HEV_M_C_G_MOL;
}

const char *hev_species_name(hev_species s)
{
    static const char *const names[HEV_SPECIES_COUNT] = {"fuel", "co", "hc", "nox", "pm"};
    return (s >= 0 && s < HEV_SPECIES_COUNT) ? names[s] : "?";
}

const char *hev_engine_mode_str(hev_engine_mode m)
{
    switch (m) {
    case HEV_ENGINE_OFF: return "off";
    case HEV_ENGINE_CRANKING: return "cranking";
    case HEV_ENGINE_IDLE: return "idle";
    case HEV_ENGINE_ON: return "on";
    }
    return "?";
}

/* ---- the seed's diesel (Example 3.1, Table 3.1) ---------------------------- */

static void table1d_set(hev_table1d *t, int n, const double *x, const double *y, double xs)
{
    memset(t, 0, sizeof *t);
    t->n = n;
    for (int i = 0; i < n; ++i) {
        t->x[i] = x[i] * xs;
        t->y[i] = y[i];
    }
    t->rule = HEV_OOR_CLAMP;
}

/* A 1-D table of temperature (degC) -> value with one breakpoint. */
static void const_vs_temp(hev_table1d *t, double temp_c, double v)
{
    hev_table1d_constant(t, v);
    t->x[0] = temp_c + HEV_CELSIUS_K;
}

/* The default engine, built once (constants only, the same every time). */
static hev_engine_def default_engine;
static pthread_once_t default_engine_once = PTHREAD_ONCE_INIT;

static void default_engine_build(void)
{
    hev_engine_def d;
    memset(&d, 0, sizeof d);
    snprintf(d.name, sizeof d.name, "seed_diesel_1p8");
    d.fuel = hev_fuel_diesel();
    d.displacement_l = 1.8;                 /* Example 3.1 */
    d.inertia = 0.2;                        /* Example 3.1 */
    d.w_idle = 770.0 * HEV_RPM_TO_RADS;     /* Example 3.2 */
    d.w_fire = 350.0 * HEV_RPM_TO_RADS;     /* Example 3.1 */
    d.w_stall = 250.0 * HEV_RPM_TO_RADS;    /* documented choice */
    d.w_max = 4500.0 * HEV_RPM_TO_RADS;     /* documented choice (MODELS.md) */

    /* Eq. 3.20 at room temperature (20 degC); the printed 30 is alpha1*d. */
    const_vs_temp(&d.alpha1, 20.0, 30.0 / d.displacement_l);
    const_vs_temp(&d.alpha2, 20.0, 17.27);
    const_vs_temp(&d.alpha3, 20.0, 28.99);
    const_vs_temp(&d.alpha4, 20.0, 98.63);

    /* Fig. 3.6(a): 0 -> 500 W linearly over 0..800 rpm, 500 W above. */
    static const double acc_rpm[] = {0.0, 800.0}, acc_w[] = {0.0, 500.0};
    table1d_set(&d.access_power, 2, acc_rpm, acc_w, HEV_RPM_TO_RADS);
    d.access_torque_const = 0.0;

    /* Documented choice after Ford's 1.8 Duratorq TDCi 115 PS rating
    ** (85 kW @ 3700 rpm, 280 N*m @ 1850-2000 rpm); docs/engine.md. */
    static const double mt_rpm[] = {600, 1000, 1250, 1500, 1850, 2000, 2500, 3000, 3700, 4000, 4500};
    static const double mt_nm[] = {100, 140, 200, 250, 280, 280, 265, 245, 219.4, 195, 150};
    table1d_set(&d.max_torque, 11, mt_rpm, mt_nm, HEV_RPM_TO_RADS);

    /* Table 3.1, mL/s; rows kW, columns rpm; 1600 rpm of 20/25 kW infeasible. */
    static const double p_kw[] = {0, 5, 10, 15, 20, 25};
    static const double n_rpm[] = {1600, 1800, 2000, 2200, 2400, 2600, 2800, 3000, 3200, 3400};
    static const double ml_s[6][10] = {
        {0.092, 0.183, 0.183, 0.366, 0.366, 0.801, 0.801, 0.985, 1.076, 1.168},
        {0.275, 0.275, 0.366, 0.710, 0.710, 0.985, 1.076, 1.168, 1.259, 1.420},
        {0.527, 0.527, 0.618, 0.893, 0.893, 1.214, 1.351, 1.420, 1.511, 1.649},
        {0.710, 0.710, 0.801, 1.168, 1.168, 1.466, 1.603, 1.695, 1.786, 1.878},
        {0.0, 1.076, 1.076, 1.466, 1.420, 1.786, 1.878, 1.992, 2.084, 2.153},
        {0.0, 1.351, 1.420, 1.695, 1.786, 2.153, 2.198, 2.290, 2.359, 2.404}};
    d.fuel_model = HEV_FUEL_MODEL_TABLE;
    d.fuel_axis = HEV_FUEL_AXIS_POWER;
    hev_table2d *m = &d.fuel_map;
    m->nx = 6;
    m->ny = 10;
    for (int i = 0; i < 6; ++i)
        m->x[i] = p_kw[i] * HEV_KW;
    for (int j = 0; j < 10; ++j)
        m->y[j] = n_rpm[j] * HEV_RPM_TO_RADS;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 10; ++j)
            m->z[i][j] = ml_s[i][j] * 1e-3 * d.fuel.density_kg_per_l; /* mL/s -> kg/s */
    m->infeasible[4][0] = m->infeasible[5][0] = 1;
    m->n_infeasible = 2;
    m->x_rule = HEV_OOR_EXTRAPOLATE; /* constant marginal fuel per kW above 25 kW */
    m->y_rule = HEV_OOR_CLAMP;
    d.willans_eta = 0.0;

    /* Emission indices at the Euro 4 diesel limits (CO 0.50, HC 0.05 = HC+NOx
    ** 0.30 - NOx 0.25, NOx 0.25, PM 0.025 g/km) for 5.4 L/100 km: docs/engine.md. */
    const double kg_per_km = 5.4 / 100.0 * d.fuel.density_kg_per_l;
    d.emission_index[HEV_SPECIES_CO] = 0.50 / kg_per_km;
    d.emission_index[HEV_SPECIES_HC] = 0.05 / kg_per_km;
    d.emission_index[HEV_SPECIES_NOX] = 0.25 / kg_per_km;
    d.emission_index[HEV_SPECIES_PM] = 0.025 / kg_per_km;
    /* Representative cold-start factors (documented choice, docs/engine.md). */
    static const double tf_c[] = {20.0, 50.0, 90.0};
    static const double tf[HEV_SPECIES_COUNT][3] = {
        {1.20, 1.08, 1.0}, {3.0, 1.6, 1.0}, {3.0, 1.6, 1.0}, {1.0, 1.0, 1.0}, {1.5, 1.2, 1.0}};
    for (int s = 0; s < HEV_SPECIES_COUNT; ++s) {
        table1d_set(&d.temp_factor[s], 3, tf_c, tf[s], 1.0);
        for (int i = 0; i < 3; ++i)
            d.temp_factor[s].x[i] += HEV_CELSIUS_K;
    }
    /* Lumped coolant (documented choice). */
    d.thermal_capacity = 60e3;
    d.coolant_fraction = 0.25;
    d.ua_ambient = 10.0;
    d.t_thermostat = 90.0 + HEV_CELSIUS_K;
    /* Example 3.2 */
    d.gov_kp = 4.0;
    d.gov_ki = 0.01;
    d.gov_kd = 0.001;
    d.gov_ts = 0.01;
    d.gov_feedforward = true; /* Eq. 3.8 */
    default_engine = d;
}

/* A copy of the one default_engine_build fills (every vehicle and engine
** file starts from it). */
hev_engine_def hev_engine_def_default(void)
{
    pthread_once(&default_engine_once, default_engine_build);
    return default_engine;
}

/* ---- validation ---------------------------------------------------------- */

static hev_status bad(hev_error *err, const char *key, const char *fmt, double v)
{
    return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key, fmt, v);
}

static hev_status table_nonneg(const hev_table1d *t, const char *key, hev_error *err)
{
    hev_status s = hev_table1d_validate(t, key, err);
    if (s != HEV_OK)
        return s;
    for (int i = 0; i < t->n; ++i)
        if (t->y[i] < 0.0)
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "value %d is %g; must be >= 0", i, t->y[i]);
    return HEV_OK;
}

/* Do two 2-D tables share their axes (breakpoints and out-of-range rules)? */
static bool same_axes(const hev_table2d *a, const hev_table2d *b)
{
    if (a->nx != b->nx || a->ny != b->ny || a->x_rule != b->x_rule || a->y_rule != b->y_rule)
        return false;
    for (int i = 0; i < a->nx; ++i)
        if (a->x[i] != b->x[i])
            return false;
    for (int j = 0; j < a->ny; ++j)
        if (a->y[j] != b->y[j])
            return false;
    return true;
}

/*
** Emission maps: each a valid 2-D table of rates >= 0 on a known axis; an
** infeasible cell only where the fuel map has one, on the fuel map's axes
** and rules (then a map's stencil touches an infeasible cell only where the
** fuel look-up's does, and the emission path never meets an infeasible
** cell the fuel path accepted). Key: emissions.map.<species>.
*/
static hev_status validate_emission_maps(const hev_engine_def *d, hev_error *err)
{
    if (d->has_emission_map[HEV_SPECIES_FUEL])
        return hev_error_set(err, HEV_ERR_KEY, NULL, 0, 0, "emissions.map",
                             "the fuel is mapped by fuel_map, not among the emission maps");
    for (int k = 1; k < HEV_SPECIES_COUNT; ++k) {
        if (!d->has_emission_map[k])
            continue;
        const hev_table2d *m = &d->emission_map[k];
        char key[64];
        snprintf(key, sizeof key, "emissions.map.%s", hev_species_name((hev_species)k));
        hev_status s = hev_table2d_validate(m, key, err);
        if (s != HEV_OK)
            return s;
        if (d->emission_axis[k] != HEV_FUEL_AXIS_POWER && d->emission_axis[k] != HEV_FUEL_AXIS_TORQUE)
            return bad(err, key, "unknown first axis %g", (double)d->emission_axis[k]);
        const bool shared = d->fuel_model == HEV_FUEL_MODEL_TABLE &&
                            d->emission_axis[k] == d->fuel_axis && same_axes(m, &d->fuel_map);
        for (int i = 0; i < m->nx; ++i)
            for (int j = 0; j < m->ny; ++j) {
                char ck[96];
                snprintf(ck, sizeof ck, "%s.g_s[%d][%d]", key, i, j);
                if (m->infeasible[i][j] && !(shared && d->fuel_map.infeasible[i][j]))
                    return hev_error_set(err, HEV_ERR_TABLE, NULL, 0, 0, ck,
                                         "infeasible cell: '~' is allowed only where "
                                         "fuel_map has '~', on the same axes and rules");
                if (!m->infeasible[i][j] && !(m->z[i][j] >= 0.0 && isfinite(m->z[i][j])))
                    return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, ck,
                                         "rate %g g/s must be >= 0", m->z[i][j]);
            }
    }
    return HEV_OK;
}

hev_status hev_engine_def_validate(const hev_engine_def *d, hev_error *err)
{
    hev_status s;
    if (!(d->fuel.density_kg_per_l > 0.0 && d->fuel.density_kg_per_l < 2.0))
        return bad(err, "fuel.density_kg_per_l", "%g must be in (0, 2) kg/L", d->fuel.density_kg_per_l);
    if (!(d->fuel.lhv > 0.0 && isfinite(d->fuel.lhv)))
        return bad(err, "fuel.lhv_mj_per_kg", "%g must be > 0", d->fuel.lhv);
    if (!(d->fuel.carbon_fraction >= 0.0 && d->fuel.carbon_fraction <= 1.0)) /* 0: hydrogen */
        return bad(err, "fuel.carbon_fraction", "%g must be in [0, 1]", d->fuel.carbon_fraction);
    if (!(d->displacement_l > 0.0 && d->displacement_l < 100.0))
        return bad(err, "displacement_l", "%g must be in (0, 100) L", d->displacement_l);
    if (!(d->inertia > 0.0 && isfinite(d->inertia)))
        return bad(err, "inertia_kg_m2", "%g must be > 0", d->inertia);
    if (!(d->w_stall > 0.0 && d->w_stall < d->w_fire))
        return bad(err, "stall_speed_rpm", "%g rpm must be > 0 and below the firing speed",
                   d->w_stall * HEV_RADS_TO_RPM);
    if (!(d->w_fire < d->w_idle))
        return bad(err, "firing_speed_rpm", "%g rpm must be below the idle speed",
                   d->w_fire * HEV_RADS_TO_RPM);
    if (!(d->w_idle < d->w_max && isfinite(d->w_max)))
        return bad(err, "idle_speed_rpm", "%g rpm must be below max_speed_rpm",
                   d->w_idle * HEV_RADS_TO_RPM);
    if ((s = table_nonneg(&d->alpha1, "closed_throttle.static_nm", err)) ||
        (s = table_nonneg(&d->alpha2, "closed_throttle.coulomb_nm", err)) ||
        (s = table_nonneg(&d->alpha3, "closed_throttle.viscous_nm", err)) ||
        (s = table_nonneg(&d->alpha4, "closed_throttle.compression_nm", err)) ||
        (s = table_nonneg(&d->access_power, "accessories.power_w", err)) ||
        (s = table_nonneg(&d->max_torque, "max_torque.torque_nm", err)))
        return s;
    if (!(d->access_torque_const >= 0.0 && isfinite(d->access_torque_const)))
        return bad(err, "accessory_torque_nm", "%g must be >= 0", d->access_torque_const);
    if (!(hev_engine_max_torque(d, d->w_idle) > 0.0))
        return bad(err, "max_torque.torque_nm", "max torque at idle speed is %g; must be > 0",
                   hev_engine_max_torque(d, d->w_idle));
    if (d->fuel_model == HEV_FUEL_MODEL_TABLE) {
        if ((s = hev_table2d_validate(&d->fuel_map, "fuel_map", err)))
            return s;
        for (int i = 0; i < d->fuel_map.nx; ++i)
            for (int j = 0; j < d->fuel_map.ny; ++j)
                if (!d->fuel_map.infeasible[i][j] && !(d->fuel_map.z[i][j] >= 0.0)) {
                    char key[64];
                    snprintf(key, sizeof key, "fuel_map.fuel[%d][%d]", i, j);
                    return bad(err, key, "fuel rate %g must be >= 0", d->fuel_map.z[i][j]);
                }
    } else if (d->fuel_model == HEV_FUEL_MODEL_WILLANS) {
        if (!(d->willans_eta > 0.0 && d->willans_eta <= 1.0))
            return bad(err, "willans.indicated_efficiency", "%g must be in (0, 1]", d->willans_eta);
        if (!(d->willans_fmep[0] >= 0.0) || !isfinite(d->willans_fmep[1]) ||
            !isfinite(d->willans_fmep[2]))
            return bad(err, "willans.fmep_bar", "constant term %g must be >= 0",
                       d->willans_fmep[0] * 1e-5);
    } else {
        return bad(err, "fuel_model", "unknown fuel model %g", (double)d->fuel_model);
    }
    for (int k = 0; k < HEV_SPECIES_COUNT; ++k) {
        char key[64];
        snprintf(key, sizeof key, "emissions.temp_factor.%s", hev_species_name((hev_species)k));
        if ((s = table_nonneg(&d->temp_factor[k], key, err)))
            return s;
        if (k != HEV_SPECIES_FUEL && !(d->emission_index[k] >= 0.0 && isfinite(d->emission_index[k]))) {
            snprintf(key, sizeof key, "emissions.index_g_per_kg.%s", hev_species_name((hev_species)k));
            return bad(err, key, "%g must be >= 0", d->emission_index[k]);
        }
    }
    if ((s = validate_emission_maps(d, err)))
        return s;
    if (!(d->thermal_capacity > 0.0 && isfinite(d->thermal_capacity)))
        return bad(err, "thermal.capacity_kj_per_k", "%g must be > 0", d->thermal_capacity * 1e-3);
    if (!(d->coolant_fraction >= 0.0 && d->coolant_fraction <= 1.0))
        return bad(err, "thermal.coolant_fraction", "%g must be in [0, 1]", d->coolant_fraction);
    if (!(d->ua_ambient >= 0.0 && isfinite(d->ua_ambient)))
        return bad(err, "thermal.ua_w_per_k", "%g must be >= 0", d->ua_ambient);
    if (!(d->t_thermostat > 0.0 && isfinite(d->t_thermostat)))
        return bad(err, "thermal.thermostat_c", "%g must be above absolute zero",
                   d->t_thermostat - HEV_CELSIUS_K);
    if (!(d->gov_ts > 0.0 && d->gov_ts < 10.0))
        return bad(err, "governor.sample_time_s", "%g must be in (0, 10) s", d->gov_ts);
    if (!(d->gov_kp >= 0.0 && isfinite(d->gov_kp)))
        return bad(err, "governor.kp", "%g must be >= 0", d->gov_kp);
    if (!(d->gov_ki >= 0.0 && isfinite(d->gov_ki)))
        return bad(err, "governor.ki", "%g must be >= 0", d->gov_ki);
    if (!(d->gov_kd >= 0.0 && isfinite(d->gov_kd)))
        return bad(err, "governor.kd", "%g must be >= 0", d->gov_kd);
    return HEV_OK;
}

/* ---- static characteristics ------------------------------------------------ */

double hev_engine_max_torque(const hev_engine_def *d, double w)
{
    if (!(w >= 0.0) || w > d->w_max)
        return 0.0;
    return hev_table1d_eval(&d->max_torque, w); /* Eq. 3.14 */
}

double hev_engine_cct(const hev_engine_def *d, double w, double temp)
{
    if (!(w > 0.0))
        return 0.0;
    const double r = w / d->w_max;
    /* Eqs. 3.4-3.6: Coulomb + viscous + compression, as magnitudes. */
    return hev_table1d_eval(&d->alpha2, temp) + hev_table1d_eval(&d->alpha3, temp) * r +
           hev_table1d_eval(&d->alpha4, temp) * r * r;
}

double hev_engine_breakaway_torque(const hev_engine_def *d, double temp)
{
    return hev_table1d_eval(&d->alpha1, temp) * d->displacement_l; /* Eq. 3.3 */
}

#define ACCESS_W_GUARD 1.0 /* rad/s: below it the accessory torque is P(wg)/wg */

double hev_engine_access_torque(const hev_engine_def *d, double w)
{
    const double wg = w > ACCESS_W_GUARD ? w : ACCESS_W_GUARD;
    return d->access_torque_const + hev_table1d_eval(&d->access_power, wg) / wg; /* Eq. 3.10 */
}

/* Friction torque of the Willans model, fmep * Vd / (4 pi), N*m (four-stroke). */
static double willans_friction(const hev_engine_def *d, double w)
{
    const double n = w * HEV_RADS_TO_RPM * 1e-3; /* krpm */
    const double fmep = d->willans_fmep[0] + d->willans_fmep[1] * n + d->willans_fmep[2] * n * n;
    return fmep * d->displacement_l * 1e-3 / (4.0 * HEV_PI);
}

/* Hot fuel at brake torque tb >= 0 without the torque-limit check. */
static unsigned fuel_hot_raw(const hev_engine_def *d, double tb, double w, double *kg_s)
{
    if (d->fuel_model == HEV_FUEL_MODEL_WILLANS) {
        double pf = (tb + willans_friction(d, w)) * w / d->willans_eta;
        *kg_s = pf > 0.0 ? pf / d->fuel.lhv : 0.0;
        return HEV_LOOKUP_OK;
    }
    double x = d->fuel_axis == HEV_FUEL_AXIS_POWER ? tb * w : tb;
    const double xe = d->fuel_map.x[d->fuel_map.nx - 1];
    if (x > xe && x <= xe + 1e-12 * fabs(xe))
        x = xe; /* tau * w round-off at the last power row is not extrapolation */
    double z = 0.0;
    unsigned f = hev_table2d_lookup(&d->fuel_map, x, w, &z);
    *kg_s = (f & HEV_LOOKUP_INFEASIBLE) ? 0.0 : (z > 0.0 ? z : 0.0);
    return f;
}

unsigned hev_engine_fuel_rate(const hev_engine_def *d, double tb, double w, double *kg_s)
{
    *kg_s = 0.0;
    if (!(w >= 0.0) || w > d->w_max * (1.0 + 1e-12) || !isfinite(tb))
        return HEV_LOOKUP_INFEASIBLE;
    if (w == 0.0)
        return HEV_LOOKUP_OK;
    if (tb > hev_engine_max_torque(d, w) * (1.0 + 1e-12))
        return HEV_LOOKUP_INFEASIBLE;
    if (tb >= 0.0)
        return fuel_hot_raw(d, tb, w, kg_s);
    if (d->fuel_model == HEV_FUEL_MODEL_WILLANS)
        return fuel_hot_raw(d, tb, w, kg_s); /* linear in tb down to -friction */
    /* Partly fuelled below zero brake torque: scale the zero-torque fuel. */
    const double cct = hev_engine_cct(d, w, d->t_thermostat);
    double z0;
    unsigned f = fuel_hot_raw(d, 0.0, w, &z0);
    const double share = cct > 0.0 ? hev_clamp((tb + cct) / cct, 0.0, 1.0) : 0.0;
    *kg_s = z0 * share;
    return f;
}

double hev_engine_temp_factor(const hev_engine_def *d, hev_species s, double temp)
{
    if (s < 0 || s >= HEV_SPECIES_COUNT)
        return 1.0;
    return hev_table1d_eval(&d->temp_factor[s], temp);
}

double hev_engine_coolant_step(const hev_engine_def *d, double temp, double fuel_power,
                               double ambient_temp, double dt)
{
    /* Lumped coolant: C dT/dt = f P_fuel - UA (T - T_amb), exact over dt. */
    const double q = d->coolant_fraction * fuel_power;
    double t1;
    if (d->ua_ambient > 0.0)
        t1 = ambient_temp + hev_lag_step(temp - ambient_temp, q / d->ua_ambient,
                                         d->thermal_capacity / d->ua_ambient, dt);
    else
        t1 = temp + q * dt / d->thermal_capacity;
    if (t1 > d->t_thermostat && temp <= d->t_thermostat)
        t1 = d->t_thermostat; /* thermostat opens: radiator rejects the rest */
    else if (t1 > temp && temp > d->t_thermostat)
        t1 = temp;
    return t1;
}

/*
** Hot map rate g_x_hot of species k, g/s, at brake torque tb and speed w
** where the hot fuel is hot (kg/s): no fuel, no emissions (0); at tb >= 0
** the map's bilinear value (its out-of-range rule applied); below zero
** brake torque the engine is partly fuelled (hev_engine_fuel_rate), so the
** zero-torque value is scaled as the fuel is, hot / hot(0). A stencil that
** touches an infeasible cell gives 0: validation allows such cells only
** where the fuel map has them on the same axes, so the fuel look-up is
** infeasible there first and hot is 0 already.
*/
static double emis_map_rate(const hev_engine_def *d, int k, double tb, double w, double hot)
{
    if (!(hot > 0.0))
        return 0.0;
    double scale = 1.0;
    if (tb < 0.0) {
        double hot0 = 0.0;
        unsigned f0 = hev_engine_fuel_rate(d, 0.0, w, &hot0);
        scale = (!(f0 & HEV_LOOKUP_INFEASIBLE) && hot0 > 0.0) ? hev_clamp(hot / hot0, 0.0, 1.0)
                                                               : 0.0;
        tb = 0.0;
    }
    const hev_table2d *m = &d->emission_map[k];
    const double x = d->emission_axis[k] == HEV_FUEL_AXIS_POWER ? tb * w : tb;
    double z = 0.0;
    if (hev_table2d_lookup(m, x, w, &z) & HEV_LOOKUP_INFEASIBLE)
        return 0.0;
    return z > 0.0 ? z * scale : 0.0;
}

/* g_x_hot * lam for CO..PM: the map where the species has one, else EI_x *
** hot (this product, in this order, is the index path of before the maps). */
static void species_rates(const hev_engine_def *d, double tb, double w, double hot,
                          const double lam[HEV_SPECIES_COUNT], double g_s[HEV_SPECIES_COUNT])
{
    for (int k = 1; k < HEV_SPECIES_COUNT; ++k)
        g_s[k] = d->has_emission_map[k] ? emis_map_rate(d, k, tb, w, hot) * lam[k]
                                        : d->emission_index[k] * hot * lam[k];
}

unsigned hev_engine_emission_rates_lam(const hev_engine_def *d, double tb, double w,
                                       const double lam[HEV_SPECIES_COUNT],
                                       double g_s[HEV_SPECIES_COUNT])
{
    double hot;
    unsigned f = hev_engine_fuel_rate(d, tb, w, &hot);
    /* Eqs. 3.15-3.19, as hev_engine_emission_rates */
    g_s[HEV_SPECIES_FUEL] = 1e3 * hot * lam[HEV_SPECIES_FUEL];
    species_rates(d, tb, w, hot, lam, g_s);
    return f;
}

unsigned hev_engine_emission_rates_memo(const hev_engine_def *d, double tb, double w,
                                        const double lam[HEV_SPECIES_COUNT],
                                        double g_s[HEV_SPECIES_COUNT], hev_engine_rates_memo *m)
{
    if (!m)
        return hev_engine_emission_rates_lam(d, tb, w, lam, g_s);
    const unsigned long long kt = hev_double_bits(tb), kw = hev_double_bits(w);
    if (m->def == d && m->tb == kt && m->w == kw && memcmp(m->lam, lam, sizeof m->lam) == 0) {
        memcpy(g_s, m->g, sizeof m->g);
        return m->flags;
    }
    const unsigned f = hev_engine_emission_rates_lam(d, tb, w, lam, g_s);
    m->def = d;
    m->tb = kt;
    m->w = kw;
    memcpy(m->lam, lam, sizeof m->lam);
    m->flags = f;
    memcpy(m->g, g_s, sizeof m->g);
    return f;
}

unsigned hev_engine_emission_rates(const hev_engine_def *d, double tb, double w, double temp,
                                   double g_s[HEV_SPECIES_COUNT])
{
    double lam[HEV_SPECIES_COUNT];
    for (int k = 0; k < HEV_SPECIES_COUNT; ++k)
        lam[k] = hev_engine_temp_factor(d, (hev_species)k, temp);
    /* Eqs. 3.15-3.19: lambda_x(T) * g_x_hot(tau, w). */
    return hev_engine_emission_rates_lam(d, tb, w, lam, g_s);
}

double hev_engine_brake_efficiency(const hev_engine_def *d, double tb, double w)
{
    double m;
    unsigned f = hev_engine_fuel_rate(d, tb, w, &m);
    const double p = tb * w;
    if ((f & HEV_LOOKUP_INFEASIBLE) || !(m > 0.0) || !(p > 0.0))
        return 0.0;
    return p / (m * d->fuel.lhv);
}

/* hev_engine_fuel_rate with the torque limit at w given (tmax =
** hev_engine_max_torque(d, w)): the same checks and the same fuel. */
static unsigned fuel_rate_tmax(const hev_engine_def *d, double tb, double w, double tmax,
                               double *kg_s)
{
    *kg_s = 0.0;
    if (!(w >= 0.0) || w > d->w_max * (1.0 + 1e-12) || !isfinite(tb))
        return HEV_LOOKUP_INFEASIBLE;
    if (w == 0.0)
        return HEV_LOOKUP_OK;
    if (tb > tmax * (1.0 + 1e-12))
        return HEV_LOOKUP_INFEASIBLE;
    if (tb >= 0.0 || d->fuel_model == HEV_FUEL_MODEL_WILLANS)
        return fuel_hot_raw(d, tb, w, kg_s);
    return hev_engine_fuel_rate(d, tb, w, kg_s); /* partly fuelled: the full path */
}

double hev_engine_curve_best_efficiency(const hev_engine_def *d, int n)
{
    double best = 0.0;
    const double w0 = d->w_idle, w1 = d->w_max;
    int hint = -1;
    for (int k = 0; k <= n; ++k) {
        const double w = w0 + (w1 - w0) * k / (double)n;
        /* hev_engine_max_torque, the rising speeds read forward */
        const double t = !(w >= 0.0) || w > d->w_max
                             ? 0.0
                             : hev_table1d_eval_from(&d->max_torque, w, &hint);
        /* hev_engine_brake_efficiency(d, t, w); a Willans engine's fuel as
        ** fuel_hot_raw computes it, inline (t is the limit: t >= 0, feasible
        ** when w is in range and t finite) */
        double m;
        unsigned f;
        if (d->fuel_model == HEV_FUEL_MODEL_WILLANS && w > 0.0 &&
            !(w > d->w_max * (1.0 + 1e-12)) && isfinite(t) && t >= 0.0) {
            const double pf = (t + willans_friction(d, w)) * w / d->willans_eta;
            m = pf > 0.0 ? pf / d->fuel.lhv : 0.0;
            f = HEV_LOOKUP_OK;
        } else {
            f = fuel_rate_tmax(d, t, w, t, &m);
        }
        const double p = t * w;
        const double eta =
            (f & HEV_LOOKUP_INFEASIBLE) || !(m > 0.0) || !(p > 0.0) ? 0.0 : p / (m * d->fuel.lhv);
        best = fmax(best, eta);
    }
    return best;
}

/* ---- operating line --------------------------------------------------------- */

/* Fuel for power p at speed w if feasible (torque limit, map); false otherwise. */
static bool fuel_at_power(const hev_engine_def *d, double p, double w, double *kg_s)
{
    if (!(w > 0.0))
        return false;
    unsigned f = hev_engine_fuel_rate(d, p / w, w, kg_s);
    return !(f & HEV_LOOKUP_INFEASIBLE);
}

/* Is the straight segment (p0,w0)-(p1,w1) feasible at 16 interior points? */
static bool segment_ok(const hev_engine_def *d, double p0, double w0, double p1, double w1)
{
    double m;
    for (int k = 1; k < 16; ++k) {
        const double t = k / 16.0;
        if (!fuel_at_power(d, p0 + t * (p1 - p0), w0 + t * (w1 - w0), &m))
            return false;
    }
    return true;
}

#define OL_SPEEDS 256

/* The candidate speeds: a uniform grid on [wlo, whi] plus the fuel map's own
** breakpoints inside it, sorted. Returns how many. */
static int ol_speeds(const hev_engine_def *d, double wlo, double whi, double *ws)
{
    int nw = 0;
    for (int k = 0; k < OL_SPEEDS; ++k)
        ws[nw++] = wlo + (whi - wlo) * k / (OL_SPEEDS - 1);
    if (d->fuel_model == HEV_FUEL_MODEL_TABLE)
        for (int j = 0; j < d->fuel_map.ny; ++j) {
            const double wj = d->fuel_map.y[j];
            if (!(wj > wlo && wj < whi))
                continue;
            int k = nw++;
            while (k > 0 && ws[k - 1] > wj) { /* insertion keeps ws sorted */
                ws[k] = ws[k - 1];
                --k;
            }
            ws[k] = wj;
        }
    return nw;
}

/*
** The best fuel of every power level p[0..n-1] (rising) over the speeds
** ws[0..nw-1], as best[i]/wbest[i] (best INFINITY: no feasible speed).
** The same comparisons as trying every (level, speed) pair with
** fuel_at_power, level by level over the speeds in order: the loops are
** swapped (each level still sees the speeds in the same order), and per
** speed what depends only on the speed is found once: the torque limit
** tmax[k], the Willans friction or the map's speed interval, and the map's
** torque interval walked forward as the levels rise (hev_table2d_lookup_rising:
** the same intervals a search finds).
** Torque p/w rises with p, so past the torque limit every higher level is
** infeasible at that speed too.
*/
static void ol_best(const hev_engine_def *d, const double *ws, const double *tmax, int nw,
                    const double *p, int n, double *best, double *wbest)
{
    const hev_table2d *fm = &d->fuel_map;
    const bool table = d->fuel_model == HEV_FUEL_MODEL_TABLE;
    const bool by_power = d->fuel_axis == HEV_FUEL_AXIS_POWER;
    const double xe = table ? fm->x[fm->nx - 1] : 0.0;
    for (int i = 0; i < n; ++i) {
        best[i] = INFINITY;
        wbest[i] = 0.0;
    }
    for (int k = 0; k < nw; ++k) {
        const double w = ws[k];
        /* hev_engine_fuel_rate's speed checks (fuel_at_power: w > 0) */
        if (!(w > 0.0) || w > d->w_max * (1.0 + 1e-12))
            continue;
        const double tlim = tmax[k] * (1.0 + 1e-12);
        const hev_table_at ay = table ? hev_table_axis_at(fm->y, fm->ny, w, fm->y_rule, -1)
                                      : (hev_table_at){0, 0.0, HEV_LOOKUP_OK};
        const double fric = table ? 0.0 : willans_friction(d, w);
        /* the map's queries of this speed, looked up together (rising) */
        double xs[HEV_TABLE1D_MAX], zs[HEV_TABLE1D_MAX];
        unsigned fl[HEV_TABLE1D_MAX];
        int at[HEV_TABLE1D_MAX], nq = 0;
        for (int i = 0; i < n && i < HEV_TABLE1D_MAX; ++i) {
            const double tb = p[i] / w;
            double m;
            if (!isfinite(tb))
                continue;
            if (tb > tlim)
                break; /* and every higher level */
            if (!(tb >= 0.0)) {
                if (!fuel_at_power(d, p[i], w, &m))
                    continue;
            } else if (!table) { /* fuel_hot_raw's Willans line */
                const double pf = (tb + fric) * w / d->willans_eta;
                m = pf > 0.0 ? pf / d->fuel.lhv : 0.0;
            } else { /* fuel_hot_raw on the map: its query, for below */
                double x = by_power ? tb * w : tb;
                if (x > xe && x <= xe + 1e-12 * fabs(xe))
                    x = xe;
                xs[nq] = x;
                at[nq++] = i;
                continue;
            }
            if (m < best[i] * (1.0 - 1e-12)) {
                best[i] = m;
                wbest[i] = w;
            }
        }
        /* each level is compared once per speed, so doing the map's ones
        ** after the others of this speed keeps every level's order */
        hev_table2d_lookup_rising(fm, xs, nq, ay, zs, fl);
        for (int q = 0; q < nq; ++q) {
            if (fl[q] & HEV_LOOKUP_INFEASIBLE)
                continue;
            const double m = zs[q] > 0.0 ? zs[q] : 0.0;
            const int i = at[q];
            if (m < best[i] * (1.0 - 1e-12)) {
                best[i] = m;
                wbest[i] = w;
            }
        }
    }
}

hev_status hev_engine_operating_line(const hev_engine_def *d, hev_table1d *out)
{
    double wlo = d->w_idle, whi = d->w_max;
    if (d->fuel_model == HEV_FUEL_MODEL_TABLE) { /* stay on measured data */
        wlo = fmax(wlo, d->fuel_map.y[0]);
        whi = fmin(whi, d->fuel_map.y[d->fuel_map.ny - 1]);
    }
    if (!(whi > wlo))
        return HEV_ERR_TABLE;
    double ws[OL_SPEEDS + HEV_TABLE2D_MAX], tmax[OL_SPEEDS + HEV_TABLE2D_MAX];
    const int nw = ol_speeds(d, wlo, whi, ws);
    double pmax = 0.0;
    int hint = -1;
    for (int k = 0; k < nw; ++k) { /* hev_engine_max_torque, the rising speeds read forward */
        const double w = ws[k];
        tmax[k] = !(w >= 0.0) || w > d->w_max ? 0.0
                                               : hev_table1d_eval_from(&d->max_torque, w, &hint);
        pmax = fmax(pmax, tmax[k] * w);
    }
    const int n = HEV_TABLE1D_MAX;
    double p[HEV_TABLE1D_MAX], best[HEV_TABLE1D_MAX], wbest[HEV_TABLE1D_MAX];
    for (int i = 0; i < n; ++i) /* the top level just below pmax: one speed reaches it */
        p[i] = pmax * (1.0 - 1e-9) * i / (n - 1);
    ol_best(d, ws, tmax, nw, p, n, best, wbest);
    hev_table1d t;
    memset(&t, 0, sizeof t);
    t.rule = HEV_OOR_CLAMP;
    for (int i = 0; i < n; ++i) {
        if (!isfinite(best[i]))
            continue; /* no feasible speed for this power */
        t.x[t.n] = p[i];
        t.y[t.n] = wbest[i];
        ++t.n;
    }
    if (t.n < 2)
        return HEV_ERR_INFEASIBLE;
    /* Interpolation between levels must stay feasible: raise the lower
    ** level's speed to the upper one's where it would not (backward pass). */
    for (int i = t.n - 2; i >= 0; --i) {
        if (segment_ok(d, t.x[i], t.y[i], t.x[i + 1], t.y[i + 1]))
            continue;
        double m;
        if (fuel_at_power(d, t.x[i], t.y[i + 1], &m) &&
            segment_ok(d, t.x[i], t.y[i + 1], t.x[i + 1], t.y[i + 1]))
            t.y[i] = t.y[i + 1];
        else
            return HEV_ERR_INFEASIBLE;
    }
    *out = t;
    return HEV_OK;
}

/* ---- dynamic model -------------------------------------------------------- */

void hev_engine_state_init(const hev_engine_def *d, hev_engine_state *st, double temp)
{
    memset(st, 0, sizeof *st);
    st->mode = HEV_ENGINE_OFF;
    st->speed = 0.0;
    st->coolant_temp = temp;
    st->gov_clock = d->gov_ts; /* sample at the first idle step */
}

/*
** Free shaft over dt, Eq. 3.1 / 3.13 with tau_a = J dw/dt: drive torque
** against load, accessories and tau_cct. Semi-implicit: viscous and
** compression terms at the new speed (the quadratic linearised as
** alpha4 w0 w1 / wmax^2); Coulomb and accessories at the old speed. A shaft
** at rest stays at rest until drive - load exceeds the breakaway torque
** (Eq. 3.3, MODELS.md Interpretation); friction never reverses it.
*/
static double shaft_free(const hev_engine_def *d, double temp, double w0, double drive,
                         double load, double dt)
{
    const double net_static = drive - load;
    if (w0 <= 0.0 && !(net_static > hev_engine_breakaway_torque(d, temp)))
        return 0.0;
    const double a2 = hev_table1d_eval(&d->alpha2, temp);
    const double a3 = hev_table1d_eval(&d->alpha3, temp);
    const double a4 = hev_table1d_eval(&d->alpha4, temp);
    const double wm = d->w_max, h = dt / d->inertia;
    const double w0p = w0 > 0.0 ? w0 : 0.0;
    const double explicit_part = drive - load - hev_engine_access_torque(d, w0p) - a2;
    const double k = a3 / wm + a4 * w0p / (wm * wm);
    double w1 = (w0p + h * explicit_part) / (1.0 + h * k);
    return w1 > 0.0 ? w1 : 0.0;
}

/* Eq. 3.21 governor, sampled every Ts; returns the held, limited torque. */
static double governor(const hev_engine_def *d, hev_engine_state *st, double w, double temp,
                       double load, double dt)
{
    st->gov_clock += dt;
    if (st->gov_clock + 1e-9 * d->gov_ts >= d->gov_ts) {
        st->gov_clock = fmod(st->gov_clock, d->gov_ts);
        if (st->gov_clock > d->gov_ts * (1.0 - 1e-9))
            st->gov_clock = 0.0;
        const double e = d->w_idle - w;
        if (!st->gov_primed) { /* no derivative kick on the first sample */
            st->gov_prev_err = e;
            st->gov_primed = true;
        }
        const double ref = d->gov_feedforward
                               ? hev_engine_access_torque(d, w) + hev_engine_cct(d, w, temp) + load
                               : 0.0; /* Eq. 3.8 */
        const double tmax = hev_engine_max_torque(d, w);
        const double sum_new = st->gov_sum + d->gov_ts * e;
        double tau = ref + d->gov_kp * e + d->gov_ki * sum_new +
                     d->gov_kd * (e - st->gov_prev_err) / d->gov_ts;
        /* Conditional integration: hold the sum while saturated the same way. */
        if (!((tau > tmax && e > 0.0) || (tau < 0.0 && e < 0.0)))
            st->gov_sum = sum_new;
        st->gov_prev_err = e;
        st->gov_torque = hev_clamp(tau, 0.0, tmax);
    }
    return hev_clamp(st->gov_torque, 0.0, hev_engine_max_torque(d, w));
}

/* Fuel at brake torque tb in the step: like hev_engine_fuel_rate, but at an
** infeasible map cell the nearest feasible speed breakpoint above is used
** (*w_used: the speed the fuel, and so the emission maps, are read at). */
static unsigned step_fuel(const hev_engine_def *d, double tb, double w, double *kg_s,
                          double *w_used)
{
    *w_used = w;
    unsigned f = hev_engine_fuel_rate(d, tb, w, kg_s);
    if (!(f & HEV_LOOKUP_INFEASIBLE) || d->fuel_model != HEV_FUEL_MODEL_TABLE)
        return f;
    for (int j = 0; j < d->fuel_map.ny; ++j) {
        const double wj = d->fuel_map.y[j];
        if (wj <= w)
            continue;
        const double x = d->fuel_axis == HEV_FUEL_AXIS_POWER ? tb * w : tb;
        double z;
        if (!(hev_table2d_lookup(&d->fuel_map, x, wj, &z) & HEV_LOOKUP_INFEASIBLE)) {
            *kg_s = z > 0.0 ? z : 0.0;
            *w_used = wj;
            return f;
        }
    }
    return f;
}

/* The governor restarts (unprimed, empty sum, a sample due) on entering idle. */
static void governor_restart(const hev_engine_def *d, hev_engine_state *st)
{
    st->gov_primed = false;
    st->gov_sum = 0.0;
    st->gov_clock = d->gov_ts;
}

/* Transitions driven by the inputs: run/stop, and on <-> idle by the clutch
** and the torque demand. */
static hev_engine_mode mode_from_inputs(const hev_engine_def *d, hev_engine_state *st,
                                        const hev_engine_inputs *in)
{
    hev_engine_mode mode = st->mode;
    if (!in->run)
        mode = HEV_ENGINE_OFF;
    else if (mode == HEV_ENGINE_OFF)
        mode = HEV_ENGINE_CRANKING;
    if (mode == HEV_ENGINE_IDLE && (in->clutched || in->torque_demand > 0.0))
        mode = HEV_ENGINE_ON;
    else if (mode == HEV_ENGINE_ON && !in->clutched && !(in->torque_demand > 0.0))
        mode = HEV_ENGINE_IDLE;
    if (mode != HEV_ENGINE_IDLE)
        governor_restart(d, st);
    return mode;
}

/* The shaft over one step: end speed, generated and brake torques, the speed
** the maps are read at, the shortfall against the demand, the limit flag. */
typedef struct shaft_step {
    double w1, tau_gen, tb_out, shortfall, w_eval;
    bool limited;
} shaft_step;

/* Eq. 3.1 (cranking) / Eq. 3.7 (off): no combustion. Clutched, the speed is
** imposed and the driveline supplies the torque. */
static void shaft_unfired(const hev_engine_def *d, hev_engine_mode mode,
                          const hev_engine_inputs *in, double w0, double temp, double dt,
                          shaft_step *sh)
{
    const double h = d->inertia / dt;
    const double starter = mode == HEV_ENGINE_CRANKING ? fmax(in->starter_torque, 0.0) : 0.0;
    if (in->clutched) {
        sh->w1 = in->shaft_speed;
        sh->w_eval = sh->w1;
        sh->tb_out = -(hev_engine_access_torque(d, sh->w1) + hev_engine_cct(d, sh->w1, temp)) -
                     h * (sh->w1 - w0);
        if (sh->w1 <= 0.0)
            sh->tb_out = 0.0;
    } else {
        sh->w1 = shaft_free(d, temp, w0, starter, 0.0, dt);
    }
}

/* Eqs. 3.10-3.14: fired and loaded, clutched (speed imposed) or on a free
** shaft (e.g. a generator). */
static void shaft_on(const hev_engine_def *d, const hev_engine_inputs *in, double w0, double temp,
                     double dt, shaft_step *sh)
{
    if (in->clutched) {
        sh->w1 = in->shaft_speed;
        sh->w_eval = sh->w1;
        const double ta = d->inertia / dt * (sh->w1 - w0); /* Eq. 3.12 */
        const double acc = hev_engine_access_torque(d, sh->w1);
        const double cct = hev_engine_cct(d, sh->w1, temp);
        const double req = in->torque_demand + acc + cct + ta; /* Eq. 3.13 */
        const double tmax = hev_engine_max_torque(d, sh->w1);
        sh->tau_gen = hev_clamp(req, 0.0, tmax); /* Eq. 3.14 */
        sh->limited = req > tmax;
        sh->tb_out = sh->tau_gen - acc - cct - ta;
        sh->shortfall = fmax(0.0, in->torque_demand - sh->tb_out);
    } else {
        const double acc = hev_engine_access_torque(d, w0), cct = hev_engine_cct(d, w0, temp);
        const double req = in->torque_demand + acc + cct;
        const double tmax = hev_engine_max_torque(d, w0);
        sh->tau_gen = hev_clamp(req, 0.0, tmax);
        sh->limited = req > tmax;
        sh->tb_out = in->torque_demand;
        sh->shortfall = fmax(0.0, req - sh->tau_gen);
        sh->w1 = shaft_free(d, temp, w0, sh->tau_gen, in->torque_demand, dt);
    }
}

/* Fuel and emissions (Eqs. 3.15-3.19) at the brake torque tau_gen - tau_cct. */
static void step_emissions(const hev_engine_def *d, double tau_gen, double w_eval, double temp,
                           hev_engine_outputs *out)
{
    double hot = 0.0, tb = 0.0, w_used = w_eval;
    unsigned flags = 0;
    if (tau_gen > 0.0) {
        tb = tau_gen - hev_engine_cct(d, w_eval, temp);
        flags = step_fuel(d, tb, w_eval, &hot, &w_used);
    }
    double lam[HEV_SPECIES_COUNT];
    for (int k = 0; k < HEV_SPECIES_COUNT; ++k)
        lam[k] = hev_engine_temp_factor(d, (hev_species)k, temp);
    const double fuel = hot * lam[HEV_SPECIES_FUEL];
    out->emissions_g_s[HEV_SPECIES_FUEL] = 1e3 * fuel;
    species_rates(d, tb, w_used, hot, lam, out->emissions_g_s);
    out->co2_g_s = 1e3 * fuel * hev_fuel_co2_per_kg(&d->fuel);
    out->fuel_rate = fuel;
    out->fuel_power = fuel * d->fuel.lhv;
    out->lookup_flags = flags;
}

/*
** One step no longer than the governor's sample time: the inputs' mode
** transitions, the shaft in that mode, the speed-driven transitions (fires
** at w_fire, stalls below w_stall), fuel and emissions, the coolant.
*/
static void step_one(const hev_engine_def *d, hev_engine_state *st, const hev_engine_inputs *in,
                     double dt, hev_engine_outputs *out)
{
    memset(out, 0, sizeof *out);
    const double temp = st->coolant_temp, w0 = st->speed;
    hev_engine_mode mode = mode_from_inputs(d, st, in);
    shaft_step sh = {w0, 0.0, 0.0, 0.0, w0, false};
    switch (mode) {
    case HEV_ENGINE_OFF:
    case HEV_ENGINE_CRANKING:
        shaft_unfired(d, mode, in, w0, temp, dt, &sh);
        break;
    case HEV_ENGINE_IDLE: /* Eqs. 3.8-3.9 / 3.21: governor holds the idle speed, clutch open */
        sh.tau_gen = governor(d, st, w0, temp, fmax(in->idle_load, 0.0), dt);
        sh.limited = sh.tau_gen >= hev_engine_max_torque(d, w0) * (1.0 - 1e-12);
        sh.w1 = shaft_free(d, temp, w0, sh.tau_gen, fmax(in->idle_load, 0.0), dt);
        sh.tb_out = fmax(in->idle_load, 0.0);
        break;
    case HEV_ENGINE_ON:
        shaft_on(d, in, w0, temp, dt, &sh);
        break;
    }
    if (mode == HEV_ENGINE_CRANKING && sh.w1 >= d->w_fire) {
        out->fired = true; /* the engine fires: governor (or load) from now on */
        mode = (in->clutched || in->torque_demand > 0.0) ? HEV_ENGINE_ON : HEV_ENGINE_IDLE;
        governor_restart(d, st);
    } else if ((mode == HEV_ENGINE_IDLE || mode == HEV_ENGINE_ON) && sh.w1 < d->w_stall) {
        out->stalled = true;
        mode = HEV_ENGINE_OFF;
    }
    step_emissions(d, sh.tau_gen, sh.w_eval, temp, out);
    const double t1 = hev_engine_coolant_step(d, temp, out->fuel_power, in->ambient_temp, dt);
    st->mode = mode;
    st->speed = sh.w1;
    st->coolant_temp = t1;
    out->mode = mode;
    out->speed = sh.w1;
    out->torque_gen = sh.tau_gen;
    out->torque_brake = sh.tb_out;
    out->shortfall = sh.shortfall;
    out->limited = sh.limited;
    out->torque_cct = hev_engine_cct(d, sh.w_eval, temp);
    out->torque_access = sh.w_eval > 0.0 ? hev_engine_access_torque(d, sh.w_eval) : 0.0;
    out->coolant_temp = t1;
}

/*
** A step longer than Ts is split into n = ceil(dt/Ts) equal sub-steps so the
** governor keeps its own sample rate (and stays stable for any caller's dt);
** an imposed shaft speed is ramped linearly over the sub-steps. Rates and
** torques are returned as means over dt, flags OR-ed, the rest at the end.
*/
hev_status hev_engine_step(const hev_engine_def *d, hev_engine_state *st,
                           const hev_engine_inputs *in, double dt, hev_engine_outputs *out)
{
    if (!(dt > 0.0) || !isfinite(dt) || !isfinite(in->starter_torque) ||
        !isfinite(in->torque_demand) || !isfinite(in->ambient_temp) || !isfinite(in->idle_load) ||
        (in->clutched && !(in->shaft_speed >= 0.0 && isfinite(in->shaft_speed)))) {
        memset(out, 0, sizeof *out);
        out->mode = st->mode;
        out->speed = st->speed;
        out->coolant_temp = st->coolant_temp;
        return HEV_ERR_ARG;
    }
    if (dt <= d->gov_ts * (1.0 + 1e-9)) {
        step_one(d, st, in, dt, out);
        return HEV_OK;
    }
    const double r = dt / d->gov_ts;
    const int n = r > 1e6 ? 1000000 : (int)ceil(r - 1e-9);
    const double h = dt / n, w_start = st->speed;
    hev_engine_inputs sub = *in;
    hev_engine_outputs o, acc;
    memset(&acc, 0, sizeof acc);
    for (int k = 1; k <= n; ++k) {
        if (in->clutched)
            sub.shaft_speed = w_start + (in->shaft_speed - w_start) * k / n;
        step_one(d, st, &sub, h, &o);
        acc.fired |= o.fired;
        acc.stalled |= o.stalled;
        acc.limited |= o.limited;
        acc.lookup_flags |= o.lookup_flags;
        acc.torque_gen += o.torque_gen / n;
        acc.torque_brake += o.torque_brake / n;
        acc.shortfall += o.shortfall / n;
        acc.torque_cct += o.torque_cct / n;
        acc.torque_access += o.torque_access / n;
        acc.fuel_rate += o.fuel_rate / n;
        acc.fuel_power += o.fuel_power / n;
        acc.co2_g_s += o.co2_g_s / n;
        for (int s = 0; s < HEV_SPECIES_COUNT; ++s)
            acc.emissions_g_s[s] += o.emissions_g_s[s] / n;
    }
    acc.mode = o.mode;
    acc.speed = o.speed;
    acc.coolant_temp = o.coolant_temp;
    *out = acc;
    return HEV_OK;
}
