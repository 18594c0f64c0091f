/*
** rotor_dyn.c - the seed-parallel motor's rotor speed as a state in the
** dynamic run (rotor_dyn.h, docs/dynamic.md).
*/
#include "sim/rotor_dyn.h"

#include <math.h>
#include <string.h>

#include "hevsim/numerics.h"

/* Speeds that agree within this share (of 1 rad/s + the rotor's speed) need
** no synchronisation: a mode change at rest, a crank from a stopped rotor. */
#define ROTOR_TOL 1e-9

void dyn_rotor_init(dyn_rotor *r, const hev_vehicle *veh, bool dynamic)
{
    memset(r, 0, sizeof *r);
    r->active = dynamic && veh->arch == HEV_ARCH_PARALLEL && veh->has_motor;
    r->motor = &veh->motor;
    r->j = veh->motor.inertia;
    r->tie = DYN_ROTOR_RING;
}

dyn_rotor_tie dyn_rotor_tie_of(const hev_eval *ev, bool cranking, double w_crank, double *w_k)
{
    *w_k = ev->mot_speed;
    switch (ev->clutch) {
    case 111:
        return DYN_ROTOR_WILLIS;
    case 110:
        if (cranking)
            *w_k = w_crank; /* the crank's record leaves the motor to the engine */
        return DYN_ROTOR_ENGINE;
    case 101:
        return DYN_ROTOR_FREE;
    default: /* 011, or at rest with nothing engaged (the rotor at rest with the ring) */
        return DYN_ROTOR_RING;
    }
}

bool dyn_rotor_syncing_for(const dyn_rotor *r, dyn_rotor_tie tie)
{
    return r->active && r->tie == DYN_ROTOR_SYNC && r->goal == tie;
}

/* The largest torque magnitude the motor has everywhere on the way from
** speed a to speed b (within its speed range): regenerating while the rotor
** slows, motoring while it speeds up, both through zero (each limit falls
** with the speed, so it is read where the way is fastest). */
static double path_torque(const hev_motor_def *m, double a, double b)
{
    if (a * b >= 0.0 && fabs(b) <= fabs(a))
        return hev_motor_max_regen_torque(m, a);
    const double up = hev_motor_max_torque(m, b);
    return a * b >= 0.0 ? up : hev_fmin(hev_motor_max_regen_torque(m, a), up);
}

/* The envelope a torque t of fixed sign keeps everywhere on the way from
** speed a to speed b: regenerating where t opposes the speed, motoring
** where it drives it, both through zero, each read where the way is
** fastest (both limits fall with the speed). */
static double envelope_on_path(const hev_motor_def *m, double t, double a, double b)
{
    const double w = hev_fmax(fabs(a), fabs(b));
    const double regen = hev_motor_max_regen_torque(m, w), drive = hev_motor_max_torque(m, w);
    if (a * b < 0.0)
        return hev_fmin(regen, drive);
    return t * (a + b) < 0.0 ? regen : drive;
}

bool dyn_rotor_must_sync(dyn_rotor *r, dyn_rotor_tie tie, double w_k, double dt)
{
    if (!r->active)
        return false;
    w_k = hev_clamp(w_k, -r->motor->max_speed, r->motor->max_speed); /* its range */
    const bool arrived = r->tie == DYN_ROTOR_SYNC && r->arrived && r->goal == tie;
    r->closing = false;
    if (tie == DYN_ROTOR_FREE || r->tie == tie || arrived ||
        fabs(w_k - r->w) <= ROTOR_TOL * (1.0 + fabs(r->w))) {
        r->tie = tie; /* 101 only opens clutch 2; else the speeds agree: it engages */
        return false;
    }
    /* within half a step at the motor's torque: the clutch closes in this
    ** step (the step's time rounded to the nearer, not the next, step) and
    ** the motor gives the rest on top of the mode's torque */
    const double tau = path_torque(r->motor, r->w, w_k);
    if (r->j * fabs(w_k - r->w) <= 0.5 * tau * dt) {
        r->tie = tie;
        r->closing = true;
        return false;
    }
    if (r->tie != DYN_ROTOR_SYNC)
        ++r->syncs;
    r->tie = DYN_ROTOR_SYNC;
    r->goal = tie;
    r->target = w_k;
    r->arrived = false;
    return true;
}

/* One synchronising step: the rotor driven toward its target (see .h). */
static void sync_step(dyn_rotor *r, double p_lo, double dt, hev_eval *ev, double *rot_j)
{
    const hev_motor_def *m = r->motor;
    const double w0 = r->w, dw = r->target - w0;
    double tau = copysign(path_torque(m, w0, r->target), dw);
    if (tau == 0.0) {
        /* no torque to bring it there (a store that cannot give the spin-up):
        ** the clutch closes on the difference, its energy unbooked (counted) */
        ++r->forced;
        r->tie = r->goal;
        r->w = r->target;
        ev->mot_speed = r->w;
        return;
    }
    /* the store's floor: what it can still give the motor (a surplus fed
    ** back beyond its charge limit the motor dissipates, fit_store_limits);
    ** the draw is read at the step's mean speed, which the torque moves */
    const double draw_max = ev->p_batt - p_lo;
    double w1, wm;
    for (int i = 0;; ++i) {
        const double reach = tau * dt / r->j;
        w1 = fabs(reach) >= fabs(dw) ? r->target : w0 + reach;
        tau = r->j * (w1 - w0) / dt;
        wm = 0.5 * (w0 + w1);
        const double t2 = hev_motor_bus_torque(m, tau, wm, draw_max, INFINITY);
        if (t2 == tau || i == 3)
            break; /* (a lower torque lowers the mean speed's draw: a few passes) */
        tau = t2;
    }
    const double pe = hev_motor_drive_power(m, tau, wm);
    const double e = 0.5 * r->j * (w1 * w1 - w0 * w0); /* = tau wm dt */
    ev->mot_speed = w1;
    ev->mot_torque = tau;
    ev->p_mot_elec += pe;
    ev->p_batt -= pe;
    ev->loss.motor += pe - e / dt;
    *rot_j = e;
    r->arrived = w1 == r->target;
    r->w = w1;
    r->sync_s += dt;
}

/* The electric power inertia torque tj adds to the motor's ts over a step
** of dt from the rotor's speed, W (read at the step's mean speed). */
static double inertia_draw(const hev_motor_def *m, const dyn_rotor *r, double ts, double tj,
                           double dt)
{
    const double wm = r->w + 0.5 * tj * dt / r->j;
    return hev_motor_drive_power(m, ts + tj, wm) - hev_motor_drive_power(m, ts, wm);
}

/* The share of inertia torque tj whose added draw fits the store's room
** (W; bisection): no more than the store can still give, the rotor lags. */
static double inertia_within(const hev_motor_def *m, const dyn_rotor *r, double ts, double tj,
                             double dt, double room)
{
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (inertia_draw(m, r, ts, mid * tj, dt) > room)
            hi = mid;
        else
            lo = mid;
    }
    return lo * tj;
}

/*
** An engaged step whose mass did not carry the rotor: the motor gives the
** rotor's inertia torque J (w_k - w)/dt on top of the evaluation's torque,
** within its envelope over the step's speeds and what the store can still give (beyond
** either the rotor lags the mode's speed by what is left, and the step is
** flagged); the electric power it adds is read at the step's mean rotor
** speed, where its mechanical power is the kinetic energy change over dt.
*/
static void follow_step(dyn_rotor *r, double w_k, double p_lo, double dt, hev_eval *ev,
                        double *rot_j)
{
    const hev_motor_def *m = r->motor;
    const double w0 = r->w, ts = ev->mot_torque;
    w_k = hev_clamp(w_k, -m->max_speed, m->max_speed); /* beyond its range it lags */
    double tj = r->j * (w_k - w0) / dt;
    const double t = ts + tj;
    const double lim = envelope_on_path(m, t, w0, w_k);
    if (fabs(t) > lim) {
        tj = copysign(lim, t) - ts;
        if (tj * (w_k - w0) < 0.0)
            tj = 0.0; /* the evaluation's own torque at the limit: the rotor holds */
        ev->flags |= HEV_PT_MOTOR_LIMIT;
    }
    const double room = ev->p_batt - p_lo;
    if (inertia_draw(m, r, ts, tj, dt) > room) {
        tj = inertia_within(m, r, ts, tj, dt, room);
        ev->flags |= HEV_PT_STORE_LIMIT;
    }
    const double w1 = tj == r->j * (w_k - w0) / dt ? w_k : w0 + tj * dt / r->j;
    const double e = 0.5 * r->j * (w1 * w1 - w0 * w0), wm = 0.5 * (w0 + w1);
    /* the inertia torque's power at the mean speed, where it is e/dt exactly */
    const double dp = hev_motor_drive_power(m, ts + tj, wm) - hev_motor_drive_power(m, ts, wm);
    ev->p_batt -= dp;
    ev->loss.motor += dp - e / dt;
    ev->p_mot_elec += dp;
    ev->mot_torque = ts + tj;
    ev->mot_speed = w1;
    *rot_j = e;
    r->w = w1;
}

void dyn_rotor_apply(dyn_rotor *r, double w_k, bool in_mass, bool cranking, double p_lo,
                     double dt, hev_eval *ev, double *rot_j)
{
    *rot_j = 0.0;
    if (!r->active)
        return;
    if (r->tie == DYN_ROTOR_SYNC) {
        sync_step(r, p_lo, dt, ev, rot_j);
    } else if (r->tie == DYN_ROTOR_FREE) {
        ev->mot_speed = r->w; /* declutched, the sun held: it keeps its speed */
    } else if ((in_mass || cranking) && !r->closing) {
        r->w = w_k; /* the step's mass, or the engine's inertia (110), books it */
        ev->mot_speed = w_k;
    } else {
        follow_step(r, w_k, p_lo, dt, ev, rot_j);
        r->closing = false;
    }
}
