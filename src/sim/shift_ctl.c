/*
** shift_ctl.c - the run's transmission controller (shift_ctl.h).
*/
#include "sim/shift_ctl.h"

#include <math.h>
#include <string.h>

#include "hevsim/driveline.h"
#include "hevsim/gearbox.h"
#include "hevsim/torque_converter.h"

void shift_ctl_init(shift_ctl *sc, const hev_vehicle *veh)
{
    memset(sc, 0, sizeof *sc);
    sc->active = veh->has_gearbox && (veh->arch == HEV_ARCH_CONVENTIONAL ||
                                      veh->arch == HEV_ARCH_PARALLEL || veh->arch == HEV_ARCH_P2);
    hev_shift_state_init(&sc->st, 1);
    sc->s_r = 1.0;
}

/* Eqs. 3.77-3.79 backward: the torque at the converter input for the step's
** demand in gear g (0 when not propelling). *s_r: the speed ratio the
** estimate reads; quasi-static (steady: backward, forward) the converter's
** steady point for this demand (hev_tc_steady, as the powertrain will
** solve it), else the converter's state from the step before. */
static double input_torque(const shift_ctl *sc, const hev_vehicle *veh, const hev_demand *d,
                           int g, bool steady, double *s_r)
{
    *s_r = sc->s_r;
    if (!(d->wheel_force > 0.0))
        return 0.0;
    const hev_driveline_def *dl = &veh->driveline;
    const double w_fd = hev_driveline_shaft_speed(dl, d->v);
    const double tau_fd = hev_driveline_shaft_torque(dl, d->wheel_torque);
    double w_in, tau_in;
    if (hev_gearbox_backward(&veh->gearbox, g, w_fd, tau_fd, &w_in, &tau_in) != HEV_OK)
        return 0.0;
    if (!sc->locked && veh->has_torque_converter) {
        if (steady && tau_in > 0.0 && w_in > 0.0) {
            double w_p, tau_p, s;
            hev_tc_steady(&veh->torque_converter, w_in, tau_in, &w_p, &tau_p, &s);
            *s_r = s;
            return tau_p > 0.0 ? tau_p : 0.0;
        }
        const double tr = hev_tc_torque_ratio(&veh->torque_converter, sc->s_r);
        if (tr > 0.0)
            tau_in /= tr;
    }
    return tau_in > 0.0 ? tau_in : 0.0;
}

hev_status shift_ctl_step(shift_ctl *sc, const hev_vehicle *veh, const hev_demand *d,
                          bool engine_on, bool interrupt, double dt, hev_pt_state *ps)
{
    if (!sc->active)
        return HEV_OK;
    hev_shift_def sh;
    hev_shift_input in;
    if (hev_pt_shift_inputs(veh, engine_on, &sh, &in) != HEV_OK)
        return HEV_ERR_NUMERIC;
    in.w_out = hev_driveline_shaft_speed(&veh->driveline, d->v);
    /* the load rate on the torque request low-pass filtered over
    ** HEV_SHIFT_ACCEL_TAU, as for the lock-up (a driver's step-to-step
    ** corrections must not decide a shift; a step of at least the time
    ** constant takes the raw value) */
    double s_r;
    const double tau = input_torque(sc, veh, d, sc->st.gear, !interrupt, &s_r);
    const double kf = dt >= HEV_SHIFT_ACCEL_TAU ? 1.0 : dt / HEV_SHIFT_ACCEL_TAU;
    sc->tau_filt = sc->has_tau ? sc->tau_filt + kf * (tau - sc->tau_filt) : tau;
    sc->has_tau = true;
    in.tau_in = sc->tau_filt;
    in.tc_locked = sc->locked || !veh->has_torque_converter;
    in.s_r = s_r > 0.0 ? s_r : 1.0;
    if (hev_shift_step(&sh, &sc->st, &in, dt, &sc->out) != HEV_OK)
        return HEV_ERR_NUMERIC;
    ps->gear_cmd = sc->out.gear;
    ps->tc_lockup = sc->out.lockup;
    ps->shifting = interrupt && sc->out.shifting;
    ps->gear_strict = interrupt;
    /* the torque dip of a shift (documented choice, docs/dynamic.md: the seed
    ** gives its duration t_gsh, not its profile): down to nothing at mid-shift
    ** and back, |1 - 2 s| with s the elapsed share of t_gsh */
    const double s = sh.t_gsh > 0.0 ? (double)sc->st.steps_shifting * dt / sh.t_gsh : 1.0;
    ps->shift_torque = ps->shifting ? fabs(1.0 - 2.0 * (s < 1.0 ? s : 1.0)) : 1.0;
    /* locking up in a dynamic run: the slip shrinks at most at k_omega */
    const double kw = veh->has_torque_converter ? veh->torque_converter.k_w : 0.0;
    ps->tc_slip_max = interrupt && sc->out.lockup && kw > 0.0 ? fmax(sc->slip - kw * dt, 0.0) : 0.0;
    return HEV_OK;
}

void shift_ctl_after(shift_ctl *sc, const hev_eval *ev)
{
    if (!sc->active)
        return;
    if (ev->gear >= 1 && ev->gear != sc->st.gear) {
        sc->st.gear = ev->gear; /* the powertrain's kick-down / over-speed shift */
        sc->st.steps_in_gear = 0;
    }
    sc->locked = ev->tc_locked;
    const double wp = ev->tc_pump_speed, wt = ev->tc_turbine_speed;
    sc->s_r = wp > 0.0 ? wt / wp : 1.0;
    sc->slip = wp > wt ? wp - wt : 0.0;
}
