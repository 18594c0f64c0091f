/*
** store_math.h - private: exact closed-form step of a current-driven R || C
** branch and of a lumped thermal mass, shared by battery.c and ultracap.c.
**
** RC branch (Eqs. 3.40-3.41): C*dv/dt = I - v/R with I constant over dt:
**   v(t) = v_inf + (v0 - v_inf)*e^(-t/tau),  v_inf = I*R,  tau = R*C.
** Closed forms over [0, dt] (a = e^(-dt/tau), om = 1 - a = -expm1(-dt/tau)):
**   int v dt      = v_inf*dt + d*tau*om,                     d = v0 - v_inf
**   int v^2/R dt  = (v_inf^2*dt + 2*v_inf*d*tau*om + d^2*tau*(1 - a^2)/2)/R
**   1/2*C*(v1^2 - v0^2),  and I*int v dt = heat + capacitor energy change.
*/
#ifndef HEV_STORE_MATH_H
#define HEV_STORE_MATH_H

#include <math.h>

typedef struct hev_rc_step {
    double a;      /* e^(-dt/tau) */
    double om;     /* 1 - a */
    double g;      /* tau*om/dt: weight of v0 in the step-average of v */
    double one_m_g;/* 1 - g, accurate for dt << tau */
    double xm;     /* x - om, x = dt/tau (accurate for small x) */
    double f;      /* x - om - om^2/2 (accurate for small x) */
    double tau;    /* s */
    double v1;     /* V, branch voltage at the step's end */
    double int_v;  /* V*s, integral of v over the step */
    double heat;   /* J, integral of v^2/R over the step */
    double e_cap;  /* J, 1/2*C*(v1^2 - v0^2) */
} hev_rc_step;

/*
** Only the coefficients (no current yet). Written in v0 and v_inf = I*R
** separately (v(t) = v0*e + I*R*(1 - e)) so that a huge R (ultracap
** leakage, tau ~ 1e6 s and more) loses no digits:
**   v1 = v0*a + I*R*om,  int v = v0*tau*om + I*R*tau*(x - om),
**   int v^2/R = C*v0^2*om*(1 + a)/2 + v0*I*tau*om^2 + I^2*R*tau*(x - om - om^2/2).
*/
static inline void hev_rc_coeffs(double r, double c, double dt, hev_rc_step *s)
{
    double tau = r * c, x = dt / tau;
    s->tau = tau;
    if (x > 0.5) { /* one transcendental either way, no cancellation */
        s->a = exp(-x);
        s->om = 1.0 - s->a;
    } else {
        s->om = -expm1(-x);
        s->a = 1.0 - s->om;
    }
    if (x < 1e-3) { /* series: x - om and x - om - om^2/2 */
        s->xm = x * x * (0.5 - x / 6.0 + x * x / 24.0 - x * x * x / 120.0);
        s->f = x * x * x * (1.0 / 3.0 - x / 4.0 + 7.0 * x * x / 60.0 - x * x * x / 24.0);
    } else {
        s->xm = x - s->om;
        s->f = x - s->om - 0.5 * s->om * s->om;
    }
    const double inv_x = 1.0 / x;
    s->g = s->om * inv_x;
    s->one_m_g = s->xm * inv_x;
}

/* Full step for current i from v0; coefficients must be filled by hev_rc_coeffs. */
static inline void hev_rc_apply(double v0, double i, double r, double c, double dt,
                                hev_rc_step *s)
{
    (void)dt;
    const double tau = s->tau;
    s->v1 = v0 * s->a + i * r * s->om;
    s->int_v = v0 * tau * s->om + i * r * tau * s->xm;
    s->heat = 0.5 * c * v0 * v0 * s->om * (1.0 + s->a) + v0 * i * tau * s->om * s->om +
              i * i * r * tau * s->f;
    s->e_cap = 0.5 * c * (s->v1 - v0) * (s->v1 + v0);
}

/*
** Lumped thermal mass over dt with constant irreversible heat q (W), a heat
** source linear in temperature k*T (W, the reversible heat, k in W/K) and
** exchange h*(tc - T):  mc*dT/dt = q + k*T + h*(tc - T).  Exact:
**   T1 = T0 + A*phi/mc,  int T dt = T0*dt + A*psi/mc,  A = q + h*tc - (h - k)*T0,
**   phi = (1 - e^(-lam*dt))/lam,  psi = (dt - phi)/lam,  lam = (h - k)/mc
** (series for small lam*dt, so lam = 0 and lam < 0 are fine).
*/
static inline void hev_thermal_step(double t0, double q, double k, double h, double tc,
                                    double mc, double dt, double *t1, double *int_t)
{
    const double inv_mc = 1.0 / mc;
    double lam = (h - k) * inv_mc, x = lam * dt, phi, psi;
    if (fabs(x) < 1e-3) {
        phi = dt * (1.0 - x / 2.0 + x * x / 6.0 - x * x * x / 24.0 + x * x * x * x / 120.0);
        psi = dt * dt * (0.5 - x / 6.0 + x * x / 24.0 - x * x * x / 120.0 + x * x * x * x / 720.0);
    } else {
        phi = -expm1(-x) / lam;
        psi = (dt - phi) / lam;
    }
    double A = q + h * tc - (h - k) * t0;
    *t1 = t0 + A * phi * inv_mc;
    *int_t = t0 * dt + A * psi * inv_mc;
}

#endif /* HEV_STORE_MATH_H */
