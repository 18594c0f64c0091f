/*
** scale.c - component scaling for design studies (see scale.h and
** docs/sweep.md "Scaling rules"). The rules re-derive FASTSim's: its maps
** are efficiency versus the fraction of rated power (NREL/fastsim,
** fastsim/vehicle.py, __post_init__: fc_kw_out_array = fc_max_kw *
** fc_perc_out_array) and its component masses are linear in the rated power
** (set_veh_mass: fc_max_kw / fc_kw_per_kg, mc_pe_kg_per_kw * mc_max_kw).
** Nothing is copied; the FASTSim constants are the two defaults of scale.h.
*/
#include "hevsim/scale.h"

#include <math.h>
#include <stdio.h>

#include "hevsim/battery.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

/*
** The largest tau(w)*w of a piecewise-linear curve up to w_top: on each
** segment tau = a + b w, so P(w) = a w + b w^2 is a parabola whose top
** -a / (2 b) (b < 0) may lie inside the segment; beyond the last breakpoint
** the table holds its end value (clamp) up to w_top.
*/
static double curve_peak_power(const hev_table1d *t, double w_top)
{
    double best = 0.0;
    for (int i = 0; i < t->n; ++i) {
        double w0 = t->x[i], w1 = i + 1 < t->n ? t->x[i + 1] : w_top;
        double t0 = t->y[i], t1 = i + 1 < t->n ? t->y[i + 1] : t->y[i];
        if (w0 >= w_top)
            break;
        if (w1 > w_top) { /* cut the segment at w_top */
            t1 = t0 + (t1 - t0) * (w_top - w0) / (w1 - w0);
            w1 = w_top;
        }
        if (!(w1 > w0))
            continue;
        double b = (t1 - t0) / (w1 - w0), a = t0 - b * w0;
        double cand[3] = {w0, w1, b < 0.0 ? -a / (2.0 * b) : w0};
        for (int j = 0; j < 3; ++j)
            if (cand[j] >= w0 && cand[j] <= w1 && cand[j] > 0.0)
                best = fmax(best, (a + b * cand[j]) * cand[j]);
    }
    return best;
}

double hev_engine_def_peak_power(const hev_engine_def *def)
{
    return curve_peak_power(&def->max_torque, def->w_max);
}

double hev_motor_def_peak_power(const hev_motor_def *def)
{
    return curve_peak_power(&def->max_torque, def->max_speed);
}

static void scale_y(hev_table1d *t, double k)
{
    for (int i = 0; i < t->n; ++i)
        t->y[i] *= k;
}

static hev_status bad_factor(hev_error *err, const char *key, double k)
{
    return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                         "scale factor %g must be a finite number > 0", k);
}

/*
** Engine: torque curve, friction torques (alpha2-4; alpha1 is per litre and
** follows the displacement), displacement (the Willans friction power is
** fmep * Vd * w / 4 pi, so the Willans fuel power scales exactly by k), the
** map's load axis and fuel rate (a table map: fuel'(k x, w) = k fuel(x, w),
** the same efficiency at the same speed and fraction of load), inertia,
** governor gains (J and every torque x k: the same idle dynamics), coolant
** heat capacity and loss (fuel power x k: the same warm-up).
*/
hev_status hev_engine_def_scale(hev_engine_def *d, double k, hev_error *err)
{
    if (!(k > 0.0) || !isfinite(k))
        return bad_factor(err, "engine", k);
    scale_y(&d->max_torque, k);
    scale_y(&d->alpha2, k);
    scale_y(&d->alpha3, k);
    scale_y(&d->alpha4, k);
    d->displacement_l *= k;
    d->inertia *= k;
    d->gov_kp *= k;
    d->gov_ki *= k;
    d->gov_kd *= k;
    d->thermal_capacity *= k;
    d->ua_ambient *= k;
    if (d->fuel_model == HEV_FUEL_MODEL_TABLE) {
        for (int i = 0; i < d->fuel_map.nx; ++i) {
            d->fuel_map.x[i] *= k;
            for (int j = 0; j < d->fuel_map.ny; ++j)
                d->fuel_map.z[i][j] *= k;
        }
    }
    return hev_engine_def_validate(d, err);
}

/*
** Machine: both torque envelopes and the maps' torque axis (the same
** efficiency at the same speed and fraction of peak torque), spin losses,
** rotor inertia; the out-of-map loss fits are refitted to the scaled maps.
*/
hev_status hev_motor_def_scale(hev_motor_def *d, double k, hev_error *err)
{
    if (!(k > 0.0) || !isfinite(k))
        return bad_factor(err, "motor", k);
    scale_y(&d->max_torque, k);
    scale_y(&d->max_regen_torque, k);
    for (int j = 0; j < d->eff_motor.ny; ++j)
        d->eff_motor.y[j] *= k;
    for (int j = 0; j < d->eff_regen.ny; ++j)
        d->eff_regen.y[j] *= k;
    d->spin_static *= k;
    d->spin_viscous *= k;
    d->spin_coulomb *= k;
    d->inertia *= k;
    return hev_motor_def_prepare(d, err);
}

hev_scale hev_scale_none(void)
{
    hev_scale s = {0.0, 0.0, 0.0, 0, 0, HEV_SCALE_ENGINE_KW_PER_KG, HEV_SCALE_MOTOR_KG_PER_KW};
    return s;
}

/* One machine to new peak power p (W); *dm gets its mass change, kg. */
static hev_status scale_machine(hev_motor_def *m, double p, double kg_per_kw, const char *key,
                                double *dm, hev_error *err)
{
    double p0 = hev_motor_def_peak_power(m);
    if (!(p0 > 0.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                             "the machine has no motoring power to scale");
    hev_status s = hev_motor_def_scale(m, p / p0, err);
    if (s != HEV_OK) {
        snprintf(err->key, sizeof err->key, "%s", key);
        return s;
    }
    *dm += (p - p0) / HEV_KW * kg_per_kw;
    return HEV_OK;
}

static hev_status scale_engine(hev_vehicle *v, const hev_scale *s, double *dm, hev_error *err)
{
    const char *key = "scale.engine_power_kw";
    if (!v->has_engine)
        return hev_error_set(err, HEV_ERR_KEY, NULL, 0, 0, key, "the vehicle has no engine");
    double p0 = hev_engine_def_peak_power(&v->engine);
    if (!(p0 > 0.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                             "the engine has no power to scale");
    const double k = s->engine_power / p0;
    hev_status st = hev_engine_def_scale(&v->engine, k, err);
    if (st != HEV_OK) {
        snprintf(err->key, sizeof err->key, "%s", key);
        return st;
    }
    if (v->op_line_given) /* same speed at the same fraction of power */
        for (int i = 0; i < v->op_line.n; ++i)
            v->op_line.x[i] *= k;
    *dm += (s->engine_power - p0) / HEV_KW / s->engine_kw_per_kg;
    return HEV_OK;
}

/* The pack re-arranged to the cells asked for; *dm gets the mass change. */
static hev_status scale_cells(hev_vehicle *v, const hev_scale *s, double *dm, hev_error *err)
{
    const char *key = s->cells_series > 0 ? "scale.cells_series" : "scale.cells_parallel";
    if (!v->has_store || v->store.kind != HEV_STORE_BATTERY)
        return hev_error_set(err, HEV_ERR_KEY, NULL, 0, 0, key, "needs a battery store");
    hev_battery_def *b = &v->store.def.battery;
    const double m0 = hev_battery_mass(b);
    if (s->cells_series > 0)
        b->n_series = s->cells_series;
    if (s->cells_parallel > 0)
        b->n_parallel = s->cells_parallel;
    *dm += hev_battery_mass(b) - m0;
    return HEV_OK;
}

hev_status hev_vehicle_scale(hev_vehicle *v, const hev_scale *s, hev_error *err)
{
    double dm = 0.0;
    hev_status st = HEV_OK;
    if (!(s->engine_kw_per_kg > 0.0) || !(s->motor_kg_per_kw >= 0.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "scale",
                             "specific powers must be > 0");
    if (s->engine_power > 0.0 && (st = scale_engine(v, s, &dm, err)) != HEV_OK)
        return st;
    if (s->motor_power > 0.0) {
        if (!v->has_motor)
            return hev_error_set(err, HEV_ERR_KEY, NULL, 0, 0, "scale.motor_power_kw",
                                 "the vehicle has no motor");
        if ((st = scale_machine(&v->motor, s->motor_power, s->motor_kg_per_kw,
                                "scale.motor_power_kw", &dm, err)) != HEV_OK)
            return st;
    }
    if (s->generator_power > 0.0) {
        if (!v->has_generator)
            return hev_error_set(err, HEV_ERR_KEY, NULL, 0, 0, "scale.generator_power_kw",
                                 "the vehicle has no generator");
        if ((st = scale_machine(&v->generator, s->generator_power, s->motor_kg_per_kw,
                                "scale.generator_power_kw", &dm, err)) != HEV_OK)
            return st;
    }
    if ((s->cells_series > 0 || s->cells_parallel > 0) &&
        (st = scale_cells(v, s, &dm, err)) != HEV_OK)
        return st;
    const double m = v->body.mass + dm;
    if (!(m > 0.0) || !isfinite(m))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "scale",
                             "the scaled vehicle's mass %.1f kg (body.mass_kg %.1f %+.1f kg "
                             "of components) must be > 0",
                             m, v->body.mass, dm);
    v->body.mass = m;
    return HEV_OK;
}
