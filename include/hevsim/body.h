/*
** body.h - vehicle body: road load and equivalent mass (MODELS.md section 7).
**
** Road load (no inertia term), theta = road slope angle in rad, + uphill:
**   F_road(v, theta) = m*g*(Crr(v)*cos(theta) + sin(theta)) + 0.5*rho*Cd*A*v*|v|
**   Crr(v) = crr + crr_speed*|v|
** Rolling resistance acts for v >= 0 as written (including standstill:
** the backward-looking convention); hevsim vehicles do not run backwards.
** Longitudinal dynamics:
**   m_eff * dv/dt = F_tractive - F_road(v, theta)
**   m_eff = m*(1 + rotating_mass_factor) + J_wheels_total / r_wheel^2
** where J_wheels_total is every rotating inertia reflected to the wheels
** (hev_driveline_inertia_at_wheels). F_tractive is the net force at the
** contact patches: drive minus friction-brake force. g = HEV_G0.
*/
#ifndef HEVSIM_BODY_H
#define HEVSIM_BODY_H

#include <math.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hev_body_def {
    double mass;          /* test mass incl. driver/cargo, kg (> 0) */
    double crr;           /* rolling-resistance coefficient, - (>= 0) */
    double crr_speed;     /* speed term of Crr, s/m (>= 0; Crr = crr + crr_speed*|v|) */
    double cd;            /* aerodynamic drag coefficient, - (>= 0) */
    double frontal_area;  /* m^2 (>= 0) */
    double air_density;   /* kg/m^3 (> 0) */
    double rotating_mass_factor; /* lumped extra equivalent mass as a fraction of mass, - (>= 0);
                                    0 when inertias are given explicitly (the default) */
    /* Tyre traction (hev_body_traction_limit): friction coefficient mu, the
    ** driven axle, its share of the static load, and the weight transfer
    ** h / L (centre-of-gravity height over wheelbase). */
    double mu;              /* tyre-road friction coefficient, - (> 0) */
    int driven_axle;        /* HEV_AXLE_FRONT, _REAR or _ALL */
    double driven_load_share; /* static share of the weight on the driven axle, (0, 1] */
    double cg_height;       /* m (>= 0) */
    double wheelbase;       /* m (> 0) */
} hev_body_def;

enum { HEV_AXLE_FRONT = 0, HEV_AXLE_REAR = 1, HEV_AXLE_ALL = 2 };

/*
** The largest tractive force the driven tyres transmit on a slope theta
** (rad), N: mu times the driven axle's normal load, which the traction
** itself shifts by F h / L (towards the rear wheels when propelling):
**   front: F = mu m g f cos(theta) / (1 + mu h / L)
**   rear:  F = mu m g f cos(theta) / (1 - mu h / L)   (f: rear share)
**   all:   F = mu m g cos(theta)
** (the static weight split plus the longitudinal load transfer of the
** accelerating body; Gillespie, Fundamentals of Vehicle Dynamics, Ch. 2).
** A rear axle with mu h / L >= 1 is limited by the front wheels lifting:
** the force at which the front load vanishes, m g cos(theta) L / h.
*/
double hev_body_traction_limit(const hev_body_def *b, double theta);

/*
** Defaults: a mid-size car. Cd 0.30, A 2.732 m^2, Crr 0.008 from FASTSim's
** 2016 Kia Optima Hybrid row (../shared/reference-vehicles); air density
** 1.2 kg/m^3 (FASTSim's value); mass 1600 kg a round mid-size test mass
** (documented choice); crr_speed 0; rotating_mass_factor 0.
*/
hev_body_def hev_body_def_default(void);
/* Checks every field; err->key names the wrong one ("body.cd"). crr_speed
** may be < 0 only as road-load coefficients give it (B < 0): the level road
** load A + B v + C v^2 must then stay positive at every speed, B^2 < 4 A C. */
hev_status hev_body_def_validate(const hev_body_def *b, hev_error *err);

/*
** Road load by coefficients (EPA's target coefficients, coast-down fits):
**   F_road(v) = A + B v + C v^2 on a level road,
** in SI (A N, B N/(m/s), C N/(m/s)^2), as an alternative to Crr and Cd A.
** Sets the model's own terms so that hev_body_road_force is exactly that
** polynomial on the level: crr = A / (m g), crr_speed = B / (m g),
** cd = 2 C / rho with frontal_area = 1 m^2 (the product Cd A carries C; the
** 1 m^2 is a unit, not a measurement). On a slope theta the rolling terms
** scale with cos(theta) like the normal load, A and B included. The mass
** (b->mass) is the test mass the coefficients were measured at: set it and
** the air density first; it still gives the inertia and the grade force.
** A later mass change (scale.*) scales A and B with it, as rolling
** resistance does. Errors (HEV_ERR_VALUE, err->key "body.road_load.a" ...):
** A not in [0, m g), C < 0, a non-finite value, B < 0 with B^2 >= 4 A C
** (a load that would vanish or turn negative at some speed).
*/
hev_status hev_body_set_road_load(hev_body_def *b, double a, double bb, double c,
                                  hev_error *err);
/* Units of road-load coefficients in a vehicle file (body.road_load.units). */
typedef enum hev_road_load_units {
    HEV_ROAD_LOAD_N_MPS = 0,  /* N, N/(m/s), N/(m/s)^2 */
    HEV_ROAD_LOAD_LBF_MPH = 1 /* lbf, lbf/mph, lbf/mph^2 (EPA's test car lists) */
} hev_road_load_units;
/* Coefficients in units -> SI (A N, B N s/m, C N s^2/m^2), into si[3]. */
void hev_road_load_to_si(hev_road_load_units units, double a, double bb, double c,
                         double si[3]);

/* Road load, N, at speed v (m/s) and slope angle theta (rad), no inertia term. */
double hev_body_road_force(const hev_body_def *b, double v, double theta);
/* Parts of the road load, N: rolling, aerodynamic, grade (sum = road force). */
double hev_body_rolling_force(const hev_body_def *b, double v, double theta);
double hev_body_aero_force(const hev_body_def *b, double v);
double hev_body_grade_force(const hev_body_def *b, double theta);

/* cos and sin of a grade angle theta (rad) without libm's calls on a level
** road: glibc's cos(+-0) is 1 and sin(+-0) is +-0 exactly, so these are
** libm's values (most of a cycle is level, and road load is asked several
** times per step). */
static inline double hev_grade_cos(double theta)
{
    return theta == 0.0 ? 1.0 : cos(theta);
}

static inline double hev_grade_sin(double theta)
{
    return theta == 0.0 ? theta : sin(theta);
}

/*
** Equivalent (translational) mass, kg: m*(1 + rotating_mass_factor) +
** j_at_wheels / r_wheel^2, with j_at_wheels in kg*m^2 and r_wheel in m.
*/
double hev_body_equiv_mass(const hev_body_def *b, double j_at_wheels, double r_wheel);

/* Tractive force (N) needed to have acceleration a (m/s^2) at speed v, slope theta:
** F = F_road(v, theta) + m_eff * a. */
double hev_body_tractive_force(const hev_body_def *b, double m_eff, double v,
                               double a, double theta);
/* The inverse: acceleration (m/s^2) from net tractive force F (N). */
double hev_body_accel(const hev_body_def *b, double m_eff, double v, double force,
                      double theta);

/*
** One forward step of the longitudinal dynamics over dt with a constant
** drive force f_drive (N, any sign) and a friction-brake force magnitude
** f_brake (N, >= 0), returning the speed at the end (m/s). Semi-analytic:
** explicit Euler on the acceleration evaluated at v, except that braking,
** rolling resistance and drag never reverse the vehicle: if the speed would
** cross zero and the resisting forces could hold it, it stops at 0 (a
** stopped vehicle stays stopped unless f_drive exceeds grade + static
** rolling resistance). *dist (m, may be NULL) gets the trapezoidal distance.
*/
double hev_body_step(const hev_body_def *b, double m_eff, double v, double f_drive,
                     double f_brake, double theta, double dt, double *dist);

/*
** Closed-form coast-down on a level road with crr_speed = 0 (for tests and
** checks): with F/m_eff = -(a + c*v^2), a = m*g*crr/m_eff, c = 0.5*rho*Cd*A/m_eff,
**   v(t) = sqrt(a/c)*tan(atan(v0*sqrt(c/a)) - sqrt(a*c)*t)  until it reaches 0
** at t_stop = atan(v0*sqrt(c/a))/sqrt(a*c); 0 after. Falls back to the limits
** a -> 0 (v0/(1 + c*v0*t)) or c -> 0 (v0 - a*t). m/s.
*/
double hev_body_coastdown_speed(const hev_body_def *b, double m_eff, double v0, double t);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_BODY_H */
