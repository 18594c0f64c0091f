/*
** driver.h - a driver model for forward-looking simulation (MODELS.md s. 7).
**
** The driver is a PI controller on speed error with feed-forward, looking
** one step ahead on the trace: at step k (time t) the feed-forward asks for
** the acceleration that takes the trace from v_ref(t) to v_ref(t + dt), and
** the PI corrects the tracking error at t (an integral of the look-ahead
** error would integrate the trace's own increments and wind up on ramps).
**   e     = v_ref - v                                   (m/s)
**   a_ref = (v_ref_next - v_ref) / dt                   (m/s^2)
**   u     = u_ff + kff*a_ref + kp*e + ki*I               (-)
**   I    <- I + e*dt, with anti-windup (below)
** u is saturated to [-1/brake_scale, 1]: accelerator = max(u, 0),
** brake = min(1, brake_scale*max(-u, 0)). With brake_scale = F_drive_max /
** F_brake_max, u reads as "net force / F_drive_max" on both sides, so one set
** of gains serves driving and braking.
** u_ff is an optional feed-forward from the caller (e.g. the road load plus
** inertia force for a_ref divided by the powertrain's maximum force, as a
** model-based driver would anticipate; 0 if unused).
** Anti-windup:
**   HEV_AW_CLAMP     conditional integration: the integral is frozen while
**                    u is saturated and e would drive it further out;
**   HEV_AW_BACKCALC  back-calculation: I += dt*(e + (u_sat - u)/(ki*t_track));
**   HEV_AW_NONE      plain integration (for comparison in tests only).
** Standstill: when v_ref and v_ref_next are both 0 and v < stop_speed, the
** driver holds the brake at stop_brake and resets the integral.
*/
#ifndef HEVSIM_DRIVER_H
#define HEVSIM_DRIVER_H

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum hev_antiwindup {
    HEV_AW_CLAMP = 0,
    HEV_AW_BACKCALC = 1,
    HEV_AW_NONE = 2
} hev_antiwindup;

typedef struct hev_driver_def {
    double kp;          /* proportional gain, 1/(m/s) */
    double ki;          /* integral gain, 1/m  (command per m/s per s) */
    double kff;         /* feed-forward gain on trace acceleration, s^2/m */
    double brake_scale; /* brake command per unit of negative u, - (> 0) */
    hev_antiwindup antiwindup;
    double t_track;     /* back-calculation tracking time constant, s (> 0) */
    double stop_speed;  /* below this speed with a zero trace the vehicle is "stopped", m/s */
    double stop_brake;  /* brake command held at standstill, - [0, 1] */
} hev_driver_def;

/*
** Gains for a vehicle (documented tuning rule, docs/vehicle-body.md):
**   tau = max(0.6 s, 1.5*dt)      closed-loop time constant of the P part
**   kp  = m_eff / (f_drive_max*tau),  ki = kp / 5 s,
**   kff = m_eff / f_drive_max  (the inertia force of a_ref, as a command),
**   brake_scale = f_drive_max / f_brake_max,  CLAMP, t_track = 1 s,
**   stop_speed 0.1 m/s, stop_brake 0.3.
** m_eff kg, forces N (> 0): the full-accelerator and full-brake forces at the
** wheels; dt the step, s. The loop gain per step kp*f_drive_max*dt/m_eff =
** dt/tau <= 2/3 < 1, so the discrete loop does not oscillate at any dt.
*/
hev_driver_def hev_driver_def_for_vehicle(double m_eff, double f_drive_max,
                                          double f_brake_max, double dt);
/* hev_driver_def_for_vehicle(1630 kg, 5000 N, 17860 N, 0.1 s): the default
** mid-size car of body.h/driveline.h/brakes.h with a 5 kN drive limit. */
hev_driver_def hev_driver_def_default(void);
hev_status hev_driver_def_validate(const hev_driver_def *d, hev_error *err);

typedef struct hev_driver_state {
    double integral;    /* integral of speed error, m */
} hev_driver_state;

typedef struct hev_driver_in {
    double v_ref;       /* trace speed at the start of the step, m/s */
    double v_ref_next;  /* trace speed at the end of the step (look-ahead), m/s */
    double v;           /* actual vehicle speed, m/s */
    double u_ff;        /* caller's feed-forward command, - (0 if unused) */
} hev_driver_in;

typedef struct hev_driver_out {
    double accel;       /* accelerator command, - [0, 1] */
    double brake;       /* brake command, - [0, 1] */
    double u;           /* saturated command, - [-1/brake_scale, 1] */
    double u_unsat;     /* command before saturation, - */
    double error;       /* tracking error v_ref - v, m/s */
} hev_driver_out;

/* Zeroes the state. */
void hev_driver_reset(hev_driver_state *s);
/* One step over dt (> 0) s. No allocation, no globals. */
void hev_driver_step(const hev_driver_def *d, hev_driver_state *s,
                     const hev_driver_in *in, double dt, hev_driver_out *out);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_DRIVER_H */
