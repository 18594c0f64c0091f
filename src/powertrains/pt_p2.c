/*
** pt_p2.c - P2 parallel hybrid: engine -disconnect clutch- motor (on the
** transmission input shaft) -> torque converter, or a launch element when
** there is none -> step-ratio gearbox -> final drive -> wheels. The motor and
** the store share the bus; the accessories are electrical (a DC-DC, no
** alternator), drawn from the bus. docs/p2.md.
**
** Backward, quasi-static. Per step, from the wheel demand:
**  1. gear: the persistent shift controller's command (st->gear_cmd), or
**     without one its rules for one step (shift.h, Eqs. 3.80-3.82) with the
**     load rate against the engine + motor (engine on, HEV_SHIFT_HYBRID) or
**     the motor (EV); then an up-shift against over-speed and a kick-down
**     when the gear cannot carry the torque (not in a dynamic run).
**  2. gearbox backward (Eqs. 3.74-3.75), then the converter (Eqs.
**     3.65-3.73) to the motor shaft (= pump): locked on the controller's
**     command (else above the schedule's lock-up speed), the steady K-factor
**     point unlocked, braking: locked above its coasting speed, else no
**     torque (the friction brakes stop the car). Without a converter the
**     motor shaft is the gearbox input.
**  3. the machines on the shaft (speed w_s, torque tau_s):
**     - engine off: clutch open, the engine at rest; the motor alone drives
**       (EV) or regenerates through the brake blending (brakes.h);
**     - engine on, propelling: clutch closed, the engine turns with the
**       shaft; below its idle speed the clutch slips with the engine at
**       w_idle (the launch: slip loss tau_e (w_idle - w_s), a transmission
**       loss). The engine gives the request p / w_e within its torque curve,
**       the motor the rest, tau_m = tau_s - tau_e. Where the motor's envelope
**       or the store cannot take that, the engine's torque moves so that the
**       demand is still met (up to its curve): the request is honoured only
**       as far as the wheels and the bus allow (flagged);
**     - engine on, braking or coasting: the clutch opens, the engine idles
**       (idle fuel), the motor regenerates;
**     - at rest: the gearbox in neutral (documented choice: the AT's forward
**       clutch open, no creep); engine on: clutch closed, it runs at w_idle
**       and charges through the motor.
** Losses: engine from its fuel map, motor from its map, transmission =
** gearbox + clutch slip, converter, final drive from the driveline.
** Bus balance (W, > 0 drawn): p_mot_elec + P_acc + p_batt = 0.
*/
#include <math.h>
#include <stdbool.h>

#include "hevsim/numerics.h"
#include "powertrains/pt_internal.h"

/* The operating point between the final drive and the motor shaft. */
typedef struct p2_pt {
    int gear;
    double w_fd, tau_fd; /* gearbox output, rad/s, N*m */
    double w_in, tau_in; /* gearbox input (converter turbine), rad/s, N*m */
    double w_s, tau_s;   /* motor shaft (converter pump), rad/s, N*m */
    bool locked;         /* converter locked (true without one) */
    bool open;           /* converter passes no torque (braking below its coasting speed) */
    double s;            /* converter speed ratio when unlocked, - */
} p2_pt;

/* The engine's torque for the shaft at its speed w: maximum less its own
** accessories, 0 outside [0, w_max]. */
static double p2_eng_tmax(const hev_vehicle *veh, double w)
{
    const hev_engine_def *e = &veh->engine;
    if (w > e->w_max)
        return 0.0;
    const double t = hev_engine_max_torque(e, w) - hev_engine_access_torque(e, w);
    return t > 0.0 ? t : 0.0;
}

/* Engine speed coupled to shaft speed w: the shaft's, never below idle (the
** clutch slips there). */
static double p2_engine_speed(const hev_vehicle *veh, double w)
{
    return w > veh->engine.w_idle ? w : veh->engine.w_idle;
}

/* Shift-controller callbacks (ctx = vehicle): maximum torques at the
** converter input shaft speed w. */
static double p2_tmax_eng(const void *ctx, double w)
{
    const hev_vehicle *veh = ctx;
    return p2_eng_tmax(veh, p2_engine_speed(veh, w));
}

static double p2_tmax_mot(const void *ctx, double w)
{
    const hev_vehicle *veh = ctx;
    return hev_motor_max_torque(&veh->motor, w);
}

static double p2_tmax_both(const void *ctx, double w)
{
    return p2_tmax_eng(ctx, w) + p2_tmax_mot(ctx, w);
}

/* The controller's schedule and callbacks (hev_pt_shift_inputs): the load
** rate against engine + motor (engine on) or the motor (EV), with the input
** speed limit lowered to 95 % of the motor's maximum and, engine on, to the
** engine's maximum speed when those are lower (the engine turns with it). */
static hev_status p2_shift_inputs(const hev_vehicle *veh, bool engine, hev_shift_def *sh,
                                  hev_shift_input *in)
{
    *sh = veh->shift;
    double wm = 0.95 * veh->motor.max_speed;
    if (engine && veh->engine.w_max < wm)
        wm = veh->engine.w_max;
    if (wm < sh->w_in_max)
        sh->w_in_max = wm;
    hev_pt_shift_input_set(in, engine ? HEV_SHIFT_HYBRID : HEV_SHIFT_EV, p2_tmax_eng, p2_tmax_mot,
                           veh);
    return HEV_OK;
}

/* The gear of the step: the command or the rule, then (unless the
** controller is strict) an up-shift against over-speed and a kick-down
** while the gear cannot carry the torque and the lower one can turn. */
static int p2_gear(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                   double w_fd, double tau_fd, bool engine)
{
    const int n = veh->gearbox.n_gears;
    hev_shift_def sh;
    hev_shift_input in;
    p2_shift_inputs(veh, engine, &sh, &in);
    int k = st->gear_cmd >= 1 && st->gear_cmd <= n
                ? st->gear_cmd
                : hev_pt_rule_gear(veh, st, d, &sh, &in, w_fd, tau_fd);
    if (st->gear_strict && st->gear_cmd > 0)
        return k; /* a dynamic run: the controller decides every shift */
    return hev_pt_gear_adjust(veh, &sh, k, w_fd, tau_fd, engine ? p2_tmax_both : p2_tmax_mot);
}

/* The converter between the motor shaft and the gearbox input, backward. */
static void p2_converter_backward(const hev_vehicle *veh, const hev_pt_state *st, p2_pt *x)
{
    const hev_tc_def *tc = &veh->torque_converter;
    if (x->tau_in < 0.0) { /* braking: locked above the coasting speed, else open */
        x->locked = x->w_in >= tc->w_coast;
        x->open = !x->locked;
        x->tau_s = x->locked ? x->tau_in * tc->eta_locked : 0.0;
        return;
    }
    x->locked = st->gear_cmd > 0 ? st->tc_lockup : x->w_in >= veh->shift.w_lock_min;
    if (x->locked) { /* the lock-up clutch may still slip (tc_slip_max, dynamic) */
        x->w_s = x->w_in + st->tc_slip_max;
        x->tau_s = x->tau_in / tc->eta_locked;
    } else if (x->tau_in > 0.0) {
        hev_tc_steady(tc, x->w_in, x->tau_in, &x->w_s, &x->tau_s, &x->s);
    }
}

/* Backward from the wheels to the motor shaft in gear g. */
static hev_status p2_backward(const hev_vehicle *veh, const hev_pt_state *st,
                              const hev_demand *d, int g, p2_pt *x)
{
    const hev_driveline_def *dl = &veh->driveline;
    memset(x, 0, sizeof *x);
    x->gear = g;
    x->w_fd = hev_driveline_shaft_speed(dl, d->v);
    x->tau_fd = hev_driveline_shaft_torque(dl, hev_driveline_torque_from_force(dl, d->wheel_force));
    hev_status s = hev_gearbox_backward(&veh->gearbox, g, x->w_fd, x->tau_fd, &x->w_in, &x->tau_in);
    if (s != HEV_OK)
        return s;
    x->w_s = x->w_in;
    x->tau_s = x->tau_in;
    x->locked = true;
    x->s = 1.0;
    if (veh->has_torque_converter)
        p2_converter_backward(veh, st, x);
    return HEV_OK;
}

/* The unlocked converter passing the smaller pump torque tau (> 0): its
** pump (= motor shaft) speed falls with it (Eq. 3.69 solved for w_p). */
static void p2_converter_resolve(const hev_vehicle *veh, double tau, p2_pt *x)
{
    double wp, sr;
    if (veh->has_torque_converter && !x->locked && tau > 0.0 &&
        hev_tc_solve_pump_speed(&veh->torque_converter, x->w_in, tau, &wp, &sr) == HEV_OK) {
        x->w_s = wp;
        x->s = sr;
    }
}

/*
** Forward from the torque tau (N*m) the machines give the motor shaft to
** the wheels: converter, gearbox, final drive; the friction brakes hold a
** surplus over the demand, a deficit is a shortfall.
*/
static void p2_forward(const hev_vehicle *veh, const hev_demand *d, const p2_pt *x, double tau,
                       hev_eval *ev)
{
    const hev_driveline_def *dl = &veh->driveline;
    const hev_tc_def *tc = &veh->torque_converter;
    double tau_t = tau;
    if (veh->has_torque_converter) {
        if (x->open)
            tau_t = 0.0;
        else if (x->locked)
            tau_t = tau >= 0.0 ? tau * tc->eta_locked : tau / tc->eta_locked;
        else
            tau_t = tau > 0.0 ? tau * hev_tc_gain(tc, x->s) : 0.0;
        ev->loss.converter = x->open ? 0.0 : tau * x->w_s - tau_t * x->w_in;
        ev->tc_locked = x->locked;
        ev->tc_pump_speed = x->w_s;
        ev->tc_turbine_speed = x->w_in;
    }
    hev_gearbox_output go = {0.0, 0.0, 0.0, 0.0};
    hev_gearbox_forward(&veh->gearbox, x->gear, x->w_in, tau_t, 0.0, &go);
    ev->loss.transmission += go.p_loss;
    const double tw = hev_driveline_wheel_torque(dl, go.tau_out);
    ev->wheel_force = hev_driveline_force_from_torque(dl, tw);
    ev->loss.final_drive = hev_driveline_loss(dl, tw, d->wheel_speed);
    ev->gear = x->gear;
    const double surplus = ev->wheel_force - d->wheel_force;
    const double tol = 1e-9 * (fabs(d->wheel_force) + 1.0);
    if (surplus > 0.0) {
        ev->brake_force = surplus;
        ev->loss.friction_brake = surplus * d->v;
    } else if (-surplus > tol) {
        ev->shortfall_force = -surplus;
        ev->flags |= HEV_PT_SHORTFALL;
        ev->feasible = false;
    }
}

/* The motor at torque tau on the shaft at speed w: its fields and loss. */
static void p2_motor_set(const hev_vehicle *veh, double tau, double w, hev_eval *ev)
{
    ev->mot_speed = w;
    ev->mot_torque = tau;
    ev->p_mot_elec = hev_motor_drive_power(&veh->motor, tau, w);
    ev->loss.motor = ev->p_mot_elec - tau * w;
}

/* The motor's torque window at shaft speed w (N*m): its envelope within
** what the store can give (draw) and take (feed) beside the accessories. */
static void p2_motor_window(const hev_vehicle *veh, const hev_pt_state *st, double w,
                            double *lo, double *hi)
{
    const hev_motor_def *m = &veh->motor;
    const double p_acc = veh->accessory_power;
    *hi = hev_motor_bus_torque(m, hev_motor_max_torque(m, w), w,
                                 st->p_store_discharge_max - p_acc, INFINITY);
    *lo = hev_motor_bus_torque(m, -hev_motor_max_regen_torque(m, w), w, INFINITY,
                                 st->p_store_charge_max + p_acc);
    if (*hi < 0.0)
        *hi = 0.0;
}

/* The engine idling declutched (braking, coasting): idle fuel, no load. */
static void p2_engine_idle(const hev_vehicle *veh, double p, hev_eval *ev)
{
    ev->flags |= HEV_PT_ENGINE_IDLE | (p > 0.0 ? HEV_PT_ENGINE_LIMIT : 0u);
    if (hev_pt_engine_run(veh, NULL, veh->engine.w_idle, 0.0, ev) & HEV_LOOKUP_INFEASIBLE) {
        ev->flags |= HEV_PT_ENGINE_LIMIT;
        ev->feasible = false;
    }
}

/*
** Clutch open (engine off or idling): the motor alone on the shaft. EV
** within its window (a deficit is a shortfall); braking, regeneration
** within the window through the brake blending, the friction brakes the
** rest.
*/
static hev_status p2_motor_only(const hev_vehicle *veh, const hev_pt_state *st,
                                const hev_demand *d, p2_pt *x, hev_eval *ev)
{
    double lo, hi, tau = 0.0;
    p2_motor_window(veh, st, x->w_s, &lo, &hi);
    if (x->tau_s > 0.0) {
        tau = x->tau_s;
        if (tau > hi) {
            tau = hi;
            ev->flags |= hi < hev_motor_max_torque(&veh->motor, x->w_s) ? HEV_PT_STORE_LIMIT
                                                                         : HEV_PT_MOTOR_LIMIT;
            p2_converter_resolve(veh, tau, x);
            p2_motor_window(veh, st, x->w_s, &lo, &hi);
            tau = tau < hi ? tau : hi;
        }
    } else if (x->tau_s < 0.0 && !x->open) {
        /* the regen the wheels can get: the window's floor forward to them */
        const hev_driveline_def *dl = &veh->driveline;
        hev_eval probe;
        hev_pt_eval_clear(&probe);
        p2_forward(veh, d, x, lo, &probe);
        const double tw_max = -hev_driveline_torque_from_force(dl, probe.wheel_force);
        hev_brake_in bin = {hev_driveline_torque_from_force(dl, d->wheel_force), d->v,
                            d->wheel_speed, tw_max > 0.0 ? tw_max : 0.0};
        hev_brake_out bout;
        hev_brake_blend(&veh->brakes, &bin, &bout);
        double w_in, tau_in;
        if (hev_gearbox_backward(&veh->gearbox, x->gear, x->w_fd,
                                 hev_driveline_shaft_torque(dl, bout.regen_torque), &w_in,
                                 &tau_in) != HEV_OK)
            return HEV_ERR_NUMERIC;
        tau = veh->has_torque_converter ? tau_in * veh->torque_converter.eta_locked : tau_in;
        tau = tau > lo ? tau : lo;
        if (lo > -hev_motor_max_regen_torque(&veh->motor, x->w_s))
            ev->flags |= HEV_PT_STORE_LIMIT;
    }
    p2_motor_set(veh, tau, x->w_s, ev);
    p2_forward(veh, d, x, tau, ev);
    return HEV_OK;
}

/* Engine torque request at speed w within its curve (flagged when cut). */
static double p2_engine_request(const hev_vehicle *veh, double p, double w, hev_eval *ev)
{
    const double tmax = p2_eng_tmax(veh, w);
    double tau = w > 0.0 ? p / w : 0.0;
    if (tau > tmax) {
        tau = tmax;
        ev->flags |= HEV_PT_ENGINE_LIMIT;
    }
    return tau > 0.0 ? tau : 0.0;
}

/*
** Engine on, clutch closed, propelling: the engine gives p / w_e, the motor
** the rest within its window; where the window cuts the motor, the engine's
** torque moves to meet the demand (up to its curve). A slipping clutch
** (shaft below idle) books tau_e (w_e - w_s) as transmission loss.
*/
static hev_status p2_hybrid_drive(const hev_vehicle *veh, const hev_pt_state *st,
                                  const hev_demand *d, double p, p2_pt *x, hev_eval *ev)
{
    const p2_pt x0 = *x;
    double w_e = p2_engine_speed(veh, x->w_s);
    double tau_e = p2_engine_request(veh, p, w_e, ev);
    double lo, hi;
    p2_motor_window(veh, st, x->w_s, &lo, &hi);
    double tau_m = x->tau_s - tau_e;
    if (tau_m > hi) { /* the motor cannot give the rest: more from the engine */
        tau_m = hi;
        tau_e = fmin(x->tau_s - hi, p2_eng_tmax(veh, w_e));
        ev->flags |= HEV_PT_MOTOR_LIMIT;
    } else if (tau_m < lo) { /* it cannot take the surplus: less from the engine */
        tau_m = lo;
        tau_e = x->tau_s - lo;
        ev->flags |= lo > -hev_motor_max_regen_torque(&veh->motor, x->w_s) ? HEV_PT_STORE_LIMIT
                                                                           : HEV_PT_MOTOR_LIMIT;
    }
    const double tau = tau_e + tau_m;
    if (tau < x->tau_s) { /* a deficit: the converter's point at the torque given */
        ev->flags |= HEV_PT_ENGINE_LIMIT;
        p2_converter_resolve(veh, tau, x);
        w_e = p2_engine_speed(veh, x->w_s);
        tau_e = fmin(tau_e, p2_eng_tmax(veh, w_e));
        p2_motor_window(veh, st, x->w_s, &lo, &hi); /* at the shaft's new speed */
        tau_m = hev_clamp(tau - tau_e, lo, hi);
    }
    if (hev_pt_engine_run(veh, st->memo, w_e, tau_e, ev) & HEV_LOOKUP_INFEASIBLE) {
        /* no fuel there (a map's unreachable cells): EV, the engine idling
        ** declutched; the request is not executed */
        *x = x0;
        p2_engine_idle(veh, p, ev);
        ev->flags |= HEV_PT_ENGINE_LIMIT;
        const hev_status s = p2_motor_only(veh, st, d, x, ev);
        ev->feasible = false;
        return s;
    }
    ev->loss.transmission = tau_e * (w_e - x->w_s); /* clutch slip (0 when closed) */
    p2_motor_set(veh, tau_m, x->w_s, ev);
    p2_forward(veh, d, x, tau_e + tau_m, ev);
    return HEV_OK;
}

/* At rest, gearbox in neutral: the engine (if on) at idle charges through
** the motor within its window. */
static hev_status p2_standstill(const hev_vehicle *veh, const hev_pt_state *st, bool on,
                                double p, hev_eval *ev)
{
    ev->gear = 1;
    if (!on)
        return HEV_OK;
    const double w = veh->engine.w_idle;
    double tau_e = p2_engine_request(veh, p, w, ev), lo, hi;
    p2_motor_window(veh, st, w, &lo, &hi);
    if (-tau_e < lo) {
        tau_e = -lo;
        ev->flags |= HEV_PT_STORE_LIMIT;
    }
    if (hev_pt_engine_run(veh, st->memo, w, tau_e, ev) & HEV_LOOKUP_INFEASIBLE) {
        ev->flags |= HEV_PT_ENGINE_LIMIT;
        ev->feasible = false;
        return HEV_OK;
    }
    if (tau_e == 0.0)
        ev->flags |= HEV_PT_ENGINE_IDLE;
    p2_motor_set(veh, -tau_e, w, ev);
    return HEV_OK;
}

static hev_status p2_eval(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                          double p_engine, hev_eval *ev)
{
    const double p = hev_pt_hybrid_begin(veh, p_engine, ev);
    const bool on = p_engine >= 0.0;
    ev->tc_locked = !veh->has_torque_converter; /* p2_forward sets it with one */
    hev_status s = HEV_OK;
    if (d->v <= 0.0 && d->wheel_force == 0.0) {
        s = p2_standstill(veh, st, on, p, ev);
    } else {
        const hev_driveline_def *dl = &veh->driveline;
        const double w_fd = hev_driveline_shaft_speed(dl, d->v);
        const double tau_fd =
            hev_driveline_shaft_torque(dl, hev_driveline_torque_from_force(dl, d->wheel_force));
        p2_pt x;
        if ((s = p2_backward(veh, st, d, p2_gear(veh, st, d, w_fd, tau_fd, on), &x)) != HEV_OK)
            return s;
        if (on && x.tau_s > 0.0 && p2_engine_speed(veh, x.w_s) <= veh->engine.w_max) {
            s = p2_hybrid_drive(veh, st, d, p, &x, ev); /* clutch closed */
        } else {
            if (on)
                p2_engine_idle(veh, p, ev);
            s = p2_motor_only(veh, st, d, &x, ev);
        }
    }
    if (s != HEV_OK)
        return s;
    hev_pt_hybrid_close(veh, st, ev); /* powertrain.c */
    return HEV_OK;
}

/* The shaft point of the step's demand in the engine-on gear (moving, the
** demand positive); false otherwise. */
static bool p2_drive_point(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                           p2_pt *x)
{
    if (d->v <= 0.0 && d->wheel_force == 0.0)
        return false;
    const hev_driveline_def *dl = &veh->driveline;
    const double w_fd = hev_driveline_shaft_speed(dl, d->v);
    const double tau_fd =
        hev_driveline_shaft_torque(dl, hev_driveline_torque_from_force(dl, d->wheel_force));
    return p2_backward(veh, st, d, p2_gear(veh, st, d, w_fd, tau_fd, true), x) == HEV_OK &&
           x->tau_s > 0.0;
}

/* The engine powers worth trying: at rest what the motor and store can take
** at idle; propelling with the clutch closed, 0 up to the engine's curve at
** the coupled speed; otherwise the engine can only idle. */
static hev_status p2_range(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                           double *pmin, double *pmax)
{
    *pmin = 0.0;
    *pmax = 0.0;
    double w = veh->engine.w_idle;
    p2_pt x;
    if (!(d->v <= 0.0 && d->wheel_force == 0.0)) {
        if (!p2_drive_point(veh, st, d, &x))
            return HEV_OK;
        w = p2_engine_speed(veh, x.w_s);
        *pmax = p2_eng_tmax(veh, w) * w;
    } else {
        double lo, hi;
        p2_motor_window(veh, st, w, &lo, &hi);
        *pmax = fmin(p2_eng_tmax(veh, w), -lo) * w;
    }
    *pmax = hev_clamp(*pmax, 0.0, veh->p_engine_max);
    return HEV_OK;
}

/* Engine power that leaves the motor covering only the accessories: the
** engine's share of the shaft power plus the accessories at a typical motor
** efficiency (0.9, as for the seed-parallel car). */
static double p2_zero_store(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d)
{
    p2_pt x;
    if (!p2_drive_point(veh, st, d, &x))
        return 0.0;
    const double p = x.tau_s * p2_engine_speed(veh, x.w_s) + veh->accessory_power / 0.9;
    return hev_clamp(p, 0.0, veh->p_engine_max);
}

static hev_status p2_prepare(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_engine || !veh->has_motor || !veh->has_store || !veh->has_gearbox)
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "architecture",
                             "a p2 vehicle needs engine, motor, store and gearbox");
    hev_error e;
    hev_error_clear(&e);
    if (veh->has_torque_converter && hev_tc_def_validate(&veh->torque_converter, &e) != HEV_OK)
        return hev_error_set(err, e.status, veh->path, 0, 0, "torque_converter", "%s: %s",
                             e.key, e.message);
    hev_shift_def_set_gearbox(&veh->shift, &veh->gearbox);
    if (hev_shift_def_validate(&veh->shift, &e) != HEV_OK)
        return hev_error_set(err, e.status, veh->path, 0, 0, "shift", "%s: %s", e.key,
                             e.message);
    return HEV_OK;
}

const hev_pt_ops hev_pt_p2_ops = {HEV_ARCH_P2, p2_prepare, p2_eval, p2_range, p2_zero_store,
                                  p2_shift_inputs, PT_MEMO_NONE};
