/* body.c - road load and longitudinal dynamics (see body.h, docs/vehicle-body.md). */
#include "hevsim/body.h"

#include <math.h>
#include <stdbool.h>

#include "hevsim/units.h"

hev_body_def hev_body_def_default(void)
{
    hev_body_def b;
    b.mass = 1600.0;        /* round mid-size test mass (documented choice) */
    b.crr = 0.008;          /* FASTSim 2016 Kia Optima Hybrid, wheel_rr_coef */
    b.crr_speed = 0.0;
    b.cd = 0.30;            /* same row, drag_coef */
    b.frontal_area = 2.732; /* same row, frontal_area_m2 */
    b.air_density = 1.2;    /* FASTSim air_density_kg_per_m3 */
    b.rotating_mass_factor = 0.0;
    /* traction: dry asphalt, a front-driven car with 60 % of its weight on
    ** the front axle, CG 0.55 m high, 2.7 m wheelbase (documented choices,
    ** typical of a mid-size car) */
    b.mu = 0.9;
    b.driven_axle = HEV_AXLE_FRONT;
    b.driven_load_share = 0.6;
    b.cg_height = 0.55;
    b.wheelbase = 2.7;
    return b;
}

double hev_body_traction_limit(const hev_body_def *b, double theta)
{
    const double w = b->mass * HEV_G0 * hev_grade_cos(theta), k = b->mu * b->cg_height / b->wheelbase;
    switch (b->driven_axle) {
    case HEV_AXLE_ALL:
        return b->mu * w;
    case HEV_AXLE_REAR:
        return k < 1.0 ? fmin(b->mu * w * b->driven_load_share / (1.0 - k),
                              w * b->wheelbase / b->cg_height)
                       : w * b->wheelbase / b->cg_height;
    default:
        return b->mu * w * b->driven_load_share / (1.0 + k);
    }
}

/* Whether the level road load A + B v + C v^2 stays > 0 for every v >= 0
** (with B < 0: its minimum A - B^2/(4 C) > 0). */
static bool positive_load(const hev_body_def *b)
{
    const double mg = b->mass * HEV_G0, A = mg * b->crr, B = mg * b->crr_speed;
    const double C = 0.5 * b->air_density * b->cd * b->frontal_area;
    return B >= 0.0 || B * B < 4.0 * A * C;
}

hev_status hev_body_def_validate(const hev_body_def *b, hev_error *err)
{
#define BAD(key, what) hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key, what)
    if (!(b->mass > 0.0) || !isfinite(b->mass))
        return BAD("body.mass", "must be > 0 kg");
    if (!(b->crr >= 0.0 && b->crr < 1.0))
        return BAD("body.crr", "must be in [0, 1)");
    if (!isfinite(b->crr_speed) || (b->crr_speed < 0.0 && !positive_load(b)))
        return BAD("body.crr_speed", "must be >= 0 s/m (below 0 only from road_load "
                                     "coefficients with B^2 < 4 A C)");
    if (!(b->cd >= 0.0) || !isfinite(b->cd))
        return BAD("body.cd", "must be >= 0");
    if (!(b->frontal_area >= 0.0) || !isfinite(b->frontal_area))
        return BAD("body.frontal_area", "must be >= 0 m^2");
    if (!(b->air_density > 0.0) || !isfinite(b->air_density))
        return BAD("body.air_density", "must be > 0 kg/m^3");
    if (!(b->rotating_mass_factor >= 0.0) || !isfinite(b->rotating_mass_factor))
        return BAD("body.rotating_mass_factor", "must be >= 0");
    if (!(b->mu > 0.0 && b->mu <= 3.0))
        return BAD("body.tire_friction", "must be in (0, 3]");
    if (b->driven_axle < HEV_AXLE_FRONT || b->driven_axle > HEV_AXLE_ALL)
        return BAD("body.driven_axle", "must be front, rear or all");
    if (!(b->driven_load_share > 0.0 && b->driven_load_share <= 1.0))
        return BAD("body.driven_axle_load_share", "must be in (0, 1]");
    if (!(b->cg_height >= 0.0 && b->cg_height <= 5.0))
        return BAD("body.cg_height_m", "must be in [0, 5] m");
    if (!(b->wheelbase > 0.0 && b->wheelbase <= 20.0))
        return BAD("body.wheelbase_m", "must be in (0, 20] m");
#undef BAD
    return HEV_OK;
}

double hev_body_rolling_force(const hev_body_def *b, double v, double theta)
{
    double crr = b->crr + b->crr_speed * fabs(v);
    double f = b->mass * HEV_G0 * crr * hev_grade_cos(theta);
    return v < 0.0 ? -f : f;
}

double hev_body_aero_force(const hev_body_def *b, double v)
{
    return 0.5 * b->air_density * b->cd * b->frontal_area * v * fabs(v);
}

double hev_body_grade_force(const hev_body_def *b, double theta)
{
    return b->mass * HEV_G0 * hev_grade_sin(theta);
}

double hev_body_road_force(const hev_body_def *b, double v, double theta)
{
    return hev_body_rolling_force(b, v, theta) + hev_body_grade_force(b, theta) +
           hev_body_aero_force(b, v);
}

double hev_body_equiv_mass(const hev_body_def *b, double j_at_wheels, double r_wheel)
{
    double m = b->mass * (1.0 + b->rotating_mass_factor);
    if (r_wheel > 0.0)
        m += j_at_wheels / (r_wheel * r_wheel);
    return m;
}

double hev_body_tractive_force(const hev_body_def *b, double m_eff, double v,
                               double a, double theta)
{
    return hev_body_road_force(b, v, theta) + m_eff * a;
}

double hev_body_accel(const hev_body_def *b, double m_eff, double v, double force,
                      double theta)
{
    return (force - hev_body_road_force(b, v, theta)) / m_eff;
}

double hev_body_step(const hev_body_def *b, double m_eff, double v, double f_drive,
                     double f_brake, double theta, double dt, double *dist)
{
    if (v < 0.0)
        v = 0.0;
    double a = (f_drive - (f_brake > 0.0 ? f_brake : 0.0) -
                hev_body_road_force(b, v, theta)) / m_eff;
    double v1 = v + a * dt;
    double d;
    if (v1 < 0.0) {
        /* Resisting forces stop the vehicle within the step; it does not reverse. */
        double t_stop = a < 0.0 ? v / (-a) : 0.0;
        d = 0.5 * v * t_stop;
        v1 = 0.0;
    } else {
        d = 0.5 * (v + v1) * dt;
    }
    if (dist)
        *dist = d;
    return v1;
}

double hev_body_coastdown_speed(const hev_body_def *b, double m_eff, double v0, double t)
{
    double a = b->mass * HEV_G0 * b->crr / m_eff;
    double c = 0.5 * b->air_density * b->cd * b->frontal_area / m_eff;
    if (v0 <= 0.0)
        return 0.0;
    if (t <= 0.0)
        return v0;
    if (c <= 0.0) {
        double v = v0 - a * t;
        return v > 0.0 ? v : 0.0;
    }
    if (a <= 0.0)
        return v0 / (1.0 + c * v0 * t);
    double k = sqrt(a * c);
    double phi = atan(v0 * sqrt(c / a));
    if (t >= phi / k)
        return 0.0;
    return sqrt(a / c) * tan(phi - k * t);
}

void hev_road_load_to_si(hev_road_load_units units, double a, double bb, double c, double si[3])
{
    const double f = units == HEV_ROAD_LOAD_LBF_MPH ? HEV_LBF_N : 1.0;
    const double v = units == HEV_ROAD_LOAD_LBF_MPH ? HEV_MPH_TO_MPS : 1.0;
    si[0] = a * f;
    si[1] = bb * f / v;
    si[2] = c * f / (v * v);
}

/*
** Road load by coefficients: the polynomial's terms become the model's
** own (body.h), so that every user of the body - the road force, the
** simulation's implicit speed step, the audit's rolling and aero terms -
** sees exactly A + B v + C v^2 on the level without a second code path.
*/
hev_status hev_body_set_road_load(hev_body_def *b, double a, double bb, double c,
                                  hev_error *err)
{
#define BAD(key, ...) hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key, __VA_ARGS__)
    const double mg = b->mass * HEV_G0;
    if (!(mg > 0.0) || !isfinite(mg) || !(b->air_density > 0.0))
        return BAD("body.mass", "set the mass (and air density) before the road load");
    if (!isfinite(a) || a < 0.0 || a >= mg)
        return BAD("body.road_load.a", "A = %g N must be in [0, m g = %g N)", a, mg);
    if (!isfinite(bb))
        return BAD("body.road_load.b", "B must be a finite number");
    if (!isfinite(c) || c < 0.0)
        return BAD("body.road_load.c", "C = %g N/(m/s)^2 must be >= 0", c);
    if (bb < 0.0 && !(bb * bb < 4.0 * a * c))
        return BAD("body.road_load.b",
                   "B = %g N/(m/s) < 0 with B^2 >= 4 A C: the road load A + B v + C v^2 "
                   "would reach zero at %g m/s", bb, c > 0.0 ? -bb / (2.0 * c) : a / -bb);
#undef BAD
    b->crr = a / mg;
    b->crr_speed = bb / mg;
    b->cd = 2.0 * c / b->air_density;
    b->frontal_area = 1.0;
    return HEV_OK;
}
