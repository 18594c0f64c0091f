/*
** pt_parallel.c - the seed's conceptual hybrid of Figs. 3.25-3.26 (MODELS.md
** section 5): engine -clutch 1- carrier; motor -clutch 2- sun; ring -clutch 3-
** transmission input shaft (tx) -> torque converter (pump = tx, turbine =
** gearbox input) -> step-ratio gearbox -> final drive (the vehicle's
** driveline) -> wheels. The motor and the store share the bus.
**
** Backward, quasi-static (every relation steady; inertias in the vehicle's
** equivalent mass only). Per step, from the wheel demand:
**  1. gear: the shift controller's rules (shift.h, Eqs. 3.80-3.82) from the
**     previous gear st->gear and the time in it, load rate against the
**     engine (engine on) or the motor (engine off) reflected to the tx
**     shaft; then a kick-down if the gear cannot carry the torque.
**  2. gearbox backward (Eqs. 3.74-3.75, efficiency by power direction).
**  3. torque converter: locked when the turbine speed >= the shift
**     schedule's lock-up speed (propelling) or >= its coasting speed
**     (braking: below it no torque passes, the friction brakes stop the car);
**     unlocked: the steady point tau_t = tau_r(s)*eta_tc(s)*tau_p,
**     tau_p = (w_p/K(s))^2, s = w_t/w_p (Eqs. 3.65-3.69), solved for s.
**  4. clutch mode (Table 3.4), evaluated by hev_pg_eval (an invalid command
**     is returned as its HEV_ERR_MODE, never applied silently):
**     - standstill, engine off: 011 with no torque;
**     - standstill, engine on: 110 stationary charging (engine -> carrier ->
**       sun -> motor), w_mot = (N_S+N_R)/N_S w_eng, tau_mot = -N_S/(N_S+N_R) tau_eng;
**     - engine off: 011, EV (propelling) or regenerative braking:
**       w_mot = -(N_R/N_S) w_tx, tau_mot = -(N_S/N_R) tau_tx (Eqs. 3.52-3.53);
**     - engine on, propelling: 111 (hybrid drive / engine drives + motor
**       charges): the set's static balance ties the engine torque to the
**       load, tau_eng = (N_S+N_R)/N_R tau_tx, tau_mot = -N_S/(N_S+N_R) tau_eng;
**       the engine speed is the free variable: w_eng = p_engine/tau_eng (the
**       request is honoured), limited to [w_idle, w_max], to the motor's speed
**       window |w_mot| <= w_mot_max (Eq. 3.50) and by the engine's torque
**       curve; the motor takes the difference P_mot = P_tx - P_eng, the
**       store covers its electrical power. When 111 is not possible (motor
**       envelope, store limits) -> 101, engine only (sun held):
**       w_eng = N_R/(N_S+N_R) w_tx, if w_eng >= w_idle.
**     - engine on, braking or coasting: the engine idles declutched (clutch 1
**       open, idle fuel), the set regenerates in 011. A dynamic run's shift
**       torque dip is neither: an engaged engine stays in 111 through it
**       (par_eval, par_engine_drive).
** Losses: engine from its fuel map, motor from its map, transmission =
** converter + gearbox + planetary mesh, final drive from the driveline.
** Bus balance (W, > 0 drawn): p_mot_elec + P_acc + p_batt = 0.
*/
#include <math.h>
#include <stdbool.h>

#include "hevsim/numerics.h"
#include "powertrains/pt_internal.h"

/* Gear-side operating point (gearbox input = converter turbine). */
typedef struct par_tx {
    int gear;
    double w_fd, tau_fd;   /* gearbox output (final-drive input), rad/s, N*m */
    double w_t, tau_t;     /* turbine = gearbox input, rad/s, N*m */
    double w_p, tau_p;     /* pump = tx input shaft = ring, rad/s, N*m */
    bool locked;           /* converter locked */
    bool open;             /* converter passes no torque (braking below coasting speed) */
    double s;              /* speed ratio when unlocked */
} par_tx;

static double eng_tmax(const hev_vehicle *veh, double w)
{
    double t = hev_engine_max_torque(&veh->engine, w) - hev_engine_access_torque(&veh->engine, w);
    return t > 0.0 ? t : 0.0;
}

/* Maximum tx-shaft torques (shift.h callbacks, ctx = vehicle). */
static double tmax_mot_tx(const void *ctx, double w_tx)
{
    const hev_vehicle *veh = ctx;
    double k = veh->planetary.n_ring / veh->planetary.n_sun;
    return k * hev_motor_max_torque(&veh->motor, k * w_tx);
}

static double tmax_eng_tx(const void *ctx, double w_tx)
{
    const hev_vehicle *veh = ctx;
    double kr = veh->planetary.n_ring / (veh->planetary.n_sun + veh->planetary.n_ring);
    double w = kr * w_tx; /* the engine speed of 101 at this tx speed */
    if (w < veh->engine.w_idle)
        w = veh->engine.w_idle;
    return kr * eng_tmax(veh, w);
}

/* tx speed above which the motor would overspeed in 011. */
static double ev_tx_speed_max(const hev_vehicle *veh)
{
    return veh->motor.max_speed * veh->planetary.n_sun / veh->planetary.n_ring;
}

/* The controller's schedule and callbacks (hev_pt_shift_inputs): the load
** rate against the engine (101) or, in EV, the motor (011) reflected to the
** tx shaft, with a forced up-shift before the motor overspeeds. */
static hev_status par_shift_inputs(const hev_vehicle *veh, bool engine, hev_shift_def *sh,
                                   hev_shift_input *in)
{
    *sh = veh->shift;
    if (!engine) {
        /* EV: forced up-shift before the motor overspeeds (95 % of its limit) */
        double wm = 0.95 * ev_tx_speed_max(veh);
        if (wm < sh->w_in_max)
            sh->w_in_max = wm;
        if (sh->w_up_min > 0.9 * sh->w_in_max)
            sh->w_up_min = 0.9 * sh->w_in_max;
        if (sh->w_dn_min > 0.8 * sh->w_up_min)
            sh->w_dn_min = 0.8 * sh->w_up_min;
    }
    hev_pt_shift_input_set(in, engine ? HEV_SHIFT_ICE : HEV_SHIFT_EV, tmax_eng_tx, tmax_mot_tx,
                           veh);
    return HEV_OK;
}

/*
** The gear: the persistent controller's command (st->gear_cmd, the
** simulation's), or without one the controller's rules for one step from
** (st->gear, st->gear_time); then an up-shift against overspeed and a
** kick-down when the gear cannot carry the torque.
*/
static int par_gear(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                    double w_fd, double tau_fd, bool engine)
{
    const hev_gearbox_def *gb = &veh->gearbox;
    hev_shift_def sh;
    hev_shift_input in;
    par_shift_inputs(veh, engine, &sh, &in);
    int k;
    if (st->gear_cmd >= 1 && st->gear_cmd <= gb->n_gears) {
        k = st->gear_cmd;
    } else {
        hev_shift_state ss;
        hev_shift_state_init(&ss, st->gear >= 1 && st->gear <= gb->n_gears ? st->gear : 1);
        double dt = d->dt > 0.0 ? d->dt : 1.0;
        ss.steps_in_gear = (long)floor(st->gear_time / dt + 0.5);
        in.w_out = w_fd;
        in.tau_in = tau_fd > 0.0 ? tau_fd / hev_gearbox_ratio(gb, ss.gear) : 0.0;
        hev_shift_output out;
        if (hev_shift_step(&sh, &ss, &in, dt, &out) != HEV_OK)
            return ss.gear;
        k = out.gear;
    }
    if (st->gear_strict && st->gear_cmd > 0)
        return k; /* a dynamic run: the controller decides every shift */
    /* overspeed up-shift, kick-down (powertrain.c) */
    return hev_pt_gear_adjust(veh, &sh, k, w_fd, tau_fd, engine ? tmax_eng_tx : tmax_mot_tx);
}

/* tmax(w_p) less the converter's capacity (w_p/K(w_t/w_p))^2: falls in w_p. */
struct tc_limit_ctx {
    const hev_vehicle *veh;
    double (*tmax)(const void *, double);
    double w_t;
};

static double tc_limit_residual(double w, void *vctx)
{
    const struct tc_limit_ctx *c = vctx;
    const double sr = w > 0.0 ? c->w_t / w : 0.0;
    const double q = w / hev_tc_k_factor(&c->veh->torque_converter, sr);
    return c->tmax(c->veh, w) - q * q;
}

/*
** Unlocked converter driven by a machine that cannot give the pump torque
** the demand needs: the steady point on the machine's maximum, where the
** converter's capacity (w_p/K(s))^2 at s = w_t/w_p equals tmax(w_p)
** (Brent's method on w_p, to the 2^-48 of the bracket the bisection it
** replaced reached; the capacity rises with w_p, the maximum falls).
*/
static void tc_machine_limit(const hev_vehicle *veh, double (*tmax)(const void *, double),
                             double w_hi, par_tx *x)
{
    const hev_tc_def *tc = &veh->torque_converter;
    if (x->locked || x->open || x->tau_p <= tmax(veh, x->w_p))
        return;
    struct tc_limit_ctx c = {veh, tmax, x->w_t};
    double lo = x->w_t > 0.0 ? x->w_t : 0.0, hi = w_hi > lo ? w_hi : lo;
    double w = lo;
    if (hi > lo && tc_limit_residual(lo, &c) > 0.0) {
        if (!(tc_limit_residual(hi, &c) < 0.0))
            w = hi;
        else if (hev_root_brent(tc_limit_residual, &c, lo, hi, 0x1p-48 * (hi - lo), 200, &w) !=
                 HEV_OK)
            w = lo;
    }
    x->w_p = w;
    x->s = w > 0.0 ? x->w_t / w : 0.0;
    double q = w / hev_tc_k_factor(tc, x->s);
    x->tau_p = q * q;
}

/* Backward through final drive, gearbox and converter for gear g. */
static hev_status par_backward(const hev_vehicle *veh, const hev_pt_state *st,
                               const hev_demand *d, int g, par_tx *x)
{
    const hev_driveline_def *dl = &veh->driveline;
    const hev_tc_def *tc = &veh->torque_converter;
    x->gear = g;
    x->w_fd = dl->ratio * d->wheel_speed;
    double tw = hev_driveline_torque_from_force(dl, d->wheel_force);
    x->tau_fd = hev_driveline_shaft_torque(dl, tw);
    hev_status s = hev_gearbox_backward(&veh->gearbox, g, x->w_fd, x->tau_fd, &x->w_t, &x->tau_t);
    if (s != HEV_OK)
        return s;
    x->open = false;
    x->s = 1.0;
    if (x->tau_t >= 0.0) {
        /* the controller's lock-up command (Eq. 3.84), else its speed rule */
        x->locked = st->gear_cmd > 0 ? st->tc_lockup : x->w_t >= veh->shift.w_lock_min;
        if (x->locked) { /* still slipping while it locks up (tc_slip_max, dynamic) */
            x->w_p = x->w_t + st->tc_slip_max;
            x->tau_p = x->tau_t / tc->eta_locked;
        } else if (x->tau_t > 0.0) {
            hev_tc_steady_seg(tc, x->w_t, x->tau_t, &x->w_p, &x->tau_p, &x->s,
                              st->memo ? &st->memo->tc_seg : NULL);
        } else {
            x->w_p = x->w_t;
            x->tau_p = 0.0;
        }
    } else {
        x->locked = x->w_t >= tc->w_coast;
        x->open = !x->locked;
        x->w_p = x->w_t;
        x->tau_p = x->locked ? x->tau_t * tc->eta_locked : 0.0;
    }
    return HEV_OK;
}

/* Forward from the tx shaft (pump) torque to the wheels; fills the
** transmission/final-drive losses, wheel force and brakes/shortfall. */
static void par_forward(const hev_vehicle *veh, const hev_demand *d, const par_tx *x,
                        double tau_tx, double p_mesh_loss, hev_eval *ev)
{
    const hev_driveline_def *dl = &veh->driveline;
    const hev_tc_def *tc = &veh->torque_converter;
    double tau_t;
    if (x->open)
        tau_t = 0.0;
    else if (x->locked)
        tau_t = tau_tx >= 0.0 ? tau_tx * tc->eta_locked : tau_tx / tc->eta_locked;
    else
        tau_t = tau_tx > 0.0 ? tau_tx * hev_tc_gain(tc, x->s) : 0.0;
    double p_tc = x->open ? 0.0 : tau_tx * x->w_p - tau_t * x->w_t;
    hev_gearbox_output go = {0.0, 0.0, 0.0, 0.0};
    hev_gearbox_forward(&veh->gearbox, x->gear, x->w_t, tau_t, 0.0, &go);
    ev->loss.transmission = go.p_loss + p_mesh_loss;
    ev->loss.converter = p_tc;
    double tw = hev_driveline_wheel_torque(dl, go.tau_out);
    ev->wheel_force = hev_driveline_force_from_torque(dl, tw);
    ev->loss.final_drive = hev_driveline_loss(dl, tw, d->wheel_speed);
    ev->gear = x->gear;
    ev->tc_locked = x->locked;
    ev->tc_pump_speed = x->w_p;
    ev->tc_turbine_speed = x->w_t;
    double excess = ev->wheel_force - d->wheel_force;
    double fb_max = hev_driveline_force_from_torque(dl, veh->brakes.max_torque);
    if (excess > 0.0) {
        ev->brake_force = excess < fb_max ? excess : fb_max;
        ev->loss.friction_brake = ev->brake_force * d->v;
        excess -= ev->brake_force;
    }
    if (fabs(excess) > 1e-9 * (fabs(d->wheel_force) + 1.0)) {
        ev->shortfall_force = fabs(excess);
        ev->flags |= HEV_PT_SHORTFALL;
        ev->feasible = false;
    }
}

/* The chosen machine point through hev_pg_eval; motor electrical side. */
static hev_status par_machines(const hev_vehicle *veh, const hev_demand *d, hev_pg_mode mode,
                               double w_e, double tau_e, double w_m, double tau_m,
                               hev_pg_result *r, hev_eval *ev)
{
    hev_pg_input in = {mode, w_e, tau_e, 0.0, w_m, tau_m, 0.0, 0.0, 0.0, d->v};
    hev_status s = hev_pg_eval(&veh->planetary, &in, r);
    if (s != HEV_OK) {
        ev->feasible = false;
        return s; /* an invalid clutch command is an error, not a silent fix */
    }
    static const int digits[8] = {0, 0, 0, 11, 0, 101, 110, 111}; /* hev_pg_clutch bits */
    ev->clutch = digits[hev_pg_mode_clutch(mode) & 7];
    ev->mot_speed = r->w_mot;
    ev->mot_torque = r->tau_mot;
    ev->p_mot_elec = hev_motor_drive_power(&veh->motor, r->tau_mot, r->w_mot);
    ev->loss.motor = ev->p_mot_elec - r->p_mot;
    return HEV_OK;
}

/* Motor torque in 011 for tx torque tau_tx (and back). */
static double m011_torque(const hev_planetary_def *pg, double tau_tx)
{
    return -(pg->n_sun / pg->n_ring) * tau_tx;
}

static void engine_idle(const hev_vehicle *veh, hev_eval *ev)
{
    ev->flags |= HEV_PT_ENGINE_IDLE;
    if (hev_pt_engine_run(veh, NULL, veh->engine.w_idle, 0.0, ev) & HEV_LOOKUP_INFEASIBLE) {
        ev->flags |= HEV_PT_ENGINE_LIMIT;
        ev->feasible = false;
    }
}

/* Engine torque at speed w reduced until the fuel map has it (Table 3.1's
** unreachable cells). */
static double feasible_torque(const hev_vehicle *veh, double w, double tau)
{
    double kg;
    if (!(hev_engine_fuel_rate(&veh->engine, tau + hev_engine_access_torque(&veh->engine, w), w,
                               &kg) & HEV_LOOKUP_INFEASIBLE))
        return tau;
    double lo = 0.0, hi = tau;
    for (int i = 0; i < 40; ++i) {
        double mid = 0.5 * (lo + hi);
        if (hev_engine_fuel_rate(&veh->engine, mid + hev_engine_access_torque(&veh->engine, w), w,
                                 &kg) & HEV_LOOKUP_INFEASIBLE)
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

/* The engine can give shaft torque tau at w (torque curve and fuel map). */
static bool engine_can(const hev_vehicle *veh, double w, double tau)
{
    double kg;
    return tau <= eng_tmax(veh, w) &&
           !(hev_engine_fuel_rate(&veh->engine, tau + hev_engine_access_torque(&veh->engine, w),
                                  w, &kg) &
             HEV_LOOKUP_INFEASIBLE);
}

/* ---- modes ------------------------------------------------------------------ */

/* 110 at standstill: engine -> motor -> store. */
static hev_status par_standstill_charge(const hev_vehicle *veh, const hev_pt_state *st,
                                        const hev_demand *d, double p, hev_eval *ev)
{
    const hev_planetary_def *pg = &veh->planetary;
    const double ns = pg->n_sun, nt = ns + pg->n_ring;
    const hev_engine_def *eng = &veh->engine;
    double w = hev_pt_op_speed(veh, p);
    double w_cap = veh->motor.max_speed * ns / nt; /* motor speed limit in 110 */
    if (w > w_cap) {
        w = w_cap;
        ev->flags |= HEV_PT_MOTOR_LIMIT;
    }
    if (w < eng->w_idle)
        w = eng->w_idle;
    double tau = w > 0.0 ? p / w : 0.0;
    double tmax = eng_tmax(veh, w);
    if (tau > tmax) {
        tau = tmax;
        ev->flags |= HEV_PT_ENGINE_LIMIT;
    }
    double wm = nt / ns * w;
    double tm = -ns / nt * tau;
    double treg = hev_motor_max_regen_torque(&veh->motor, wm);
    if (-tm > treg) {
        tm = -treg;
        ev->flags |= HEV_PT_MOTOR_LIMIT;
    }
    double tm_bus = hev_motor_bus_torque(&veh->motor, tm, wm, 1e300,
                                    st->p_store_charge_max + veh->accessory_power);
    if (tm_bus != tm) {
        tm = tm_bus;
        ev->flags |= HEV_PT_STORE_LIMIT | HEV_PT_BUS_IMBALANCE;
        ev->feasible = false;
    }
    tau = feasible_torque(veh, w, -nt / ns * tm);
    tm = -ns / nt * tau;
    hev_pg_result r;
    hev_status s = par_machines(veh, d, HEV_PG_STATIONARY_CHARGE, w, tau, wm, tm, &r, ev);
    if (s != HEV_OK)
        return s;
    if (hev_pt_engine_run(veh, st->memo, w, r.tau_eng, ev) & HEV_LOOKUP_INFEASIBLE)
        return HEV_ERR_INFEASIBLE;
    ev->loss.transmission = r.p_loss;
    ev->gear = 1;
    return HEV_OK;
}

/* 011: EV or regen through the motor (engine off or idling declutched). */
static hev_status par_011(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                          const par_tx *x0, hev_eval *ev)
{
    const hev_planetary_def *pg = &veh->planetary;
    const hev_motor_def *m = &veh->motor;
    par_tx x = *x0;
    double k = pg->n_ring / pg->n_sun;
    double wm = -k * x.w_p;
    double tm = m011_torque(pg, x.tau_p);
    double p_acc = veh->accessory_power;
    if (x.tau_p > 0.0) {
        /* EV: motor turns backwards (w_mot < 0) and drives with tau_mot < 0 */
        double tmax = hev_motor_max_torque(m, wm);
        if (-tm > tmax) {
            tm = -tmax;
            ev->flags |= HEV_PT_MOTOR_LIMIT;
        }
        double tb = hev_motor_bus_torque(m, tm, wm, st->p_store_discharge_max - p_acc, 1e300);
        if (tb != tm) {
            tm = tb;
            ev->flags |= HEV_PT_STORE_LIMIT;
        }
        /* limited: the converter's point at the smaller pump torque. The
        ** motor's speed moves with it (a slipping converter's pump speed
        ** follows its torque), so where the store's limit binds again at the
        ** new speed the point is limited and solved again (the magnitudes
        ** only fall: a few passes) */
        const double draw_max = st->p_store_discharge_max - p_acc;
        for (int it = 0; it < 30 && tm != m011_torque(pg, x.tau_p); ++it) {
            double tau_p = -k * tm;
            if (!x.locked && tau_p > 0.0) {
                double wp, sr;
                if (hev_tc_solve_pump_speed(&veh->torque_converter, x.w_t, tau_p, &wp, &sr) ==
                    HEV_OK) {
                    x.w_p = wp;
                    x.s = sr;
                }
            }
            x.tau_p = tau_p;
            wm = -k * x.w_p;
            double t2 = hev_motor_max_torque(m, wm);
            if (-tm > t2)
                tm = -t2;
            double tb2 = hev_motor_bus_torque(m, tm, wm, draw_max, 1e300);
            if (tb2 == tm)
                break; /* within the store's limit at the new speed: done */
            tm = tb2;
            ev->flags |= HEV_PT_STORE_LIMIT;
        }
    } else if (x.tau_p < 0.0) {
        /* regen through the brake blending: regen capacity at the wheels */
        const hev_driveline_def *dl = &veh->driveline;
        double treg = hev_motor_max_regen_torque(m, wm);
        double tb = hev_motor_bus_torque(m, treg, wm, 1e300, st->p_store_charge_max + p_acc);
        if (tb < treg)
            ev->flags |= HEV_PT_STORE_LIMIT;
        /* tx torque of full regen and the wheel torque it gives (coast direction) */
        double tau_tx_min = -k * tb;
        hev_gearbox_output go;
        hev_gearbox_forward(&veh->gearbox, x.gear, x.w_t, tau_tx_min / veh->torque_converter.eta_locked,
                            0.0, &go);
        double regen_wheel_max = -hev_driveline_wheel_torque(dl, go.tau_out);
        if (regen_wheel_max < 0.0)
            regen_wheel_max = 0.0;
        double tw_dem = hev_driveline_torque_from_force(dl, d->wheel_force);
        hev_brake_in bin = {tw_dem, d->v, d->wheel_speed, regen_wheel_max};
        hev_brake_out bout;
        hev_brake_blend(&veh->brakes, &bin, &bout);
        double tau_fd = hev_driveline_shaft_torque(dl, bout.regen_torque);
        double w_t, tau_t;
        if (hev_gearbox_backward(&veh->gearbox, x.gear, x.w_fd, tau_fd, &w_t, &tau_t) != HEV_OK)
            return HEV_ERR_NUMERIC;
        x.tau_p = tau_t * veh->torque_converter.eta_locked;
        tm = m011_torque(pg, x.tau_p);
        if (tm > tb)
            tm = tb;
    } else {
        tm = 0.0;
    }
    hev_pg_result r;
    hev_pg_mode mode = tm * wm < 0.0 ? HEV_PG_REGEN : HEV_PG_EV;
    hev_status s = par_machines(veh, d, mode, 0.0, 0.0, wm, tm, &r, ev);
    if (s != HEV_OK)
        return s;
    par_forward(veh, d, &x, r.tau_tx, r.p_loss, ev);
    return HEV_OK;
}

/* 111 (or 101) with the engine on and the tx shaft propelling. */
static hev_status par_engine_drive(const hev_vehicle *veh, const hev_pt_state *st,
                                   const hev_demand *d, double p, const par_tx *x0,
                                   hev_eval *ev)
{
    const hev_planetary_def *pg = &veh->planetary;
    const hev_engine_def *eng = &veh->engine;
    const hev_motor_def *m = &veh->motor;
    const double ns = pg->n_sun, nr = pg->n_ring, nt = ns + nr;
    par_tx x = *x0;
    double p_acc = veh->accessory_power;
    double tau_e = nt / nr * x.tau_p; /* static balance of the set */
    /* engine speed: honour the request, inside [w_idle, w_max] and the motor window */
    double w_m_max = m->max_speed;
    double lo = (nr * x.w_p - ns * w_m_max) / nt, hi = (nr * x.w_p + ns * w_m_max) / nt;
    if (lo < eng->w_idle)
        lo = eng->w_idle;
    if (hi > eng->w_max)
        hi = eng->w_max;
    double w_mech = nr / nt * x.w_p; /* motor at rest: 101's engine speed */
    bool can101 = w_mech >= eng->w_idle && w_mech <= eng->w_max;
    double w = tau_e > 0.0 ? p / tau_e : lo;
    if (w < lo || w > hi)
        ev->flags |= HEV_PT_ENGINE_LIMIT;
    w = lo <= hi ? hev_clamp(w, lo, hi) : hi;
    double top = hi;
    if (st->engine_inertial && d->dt > 0.0) {
        /* a dynamic run: the speed is the engine's state; over the step it
        ** reaches what its torque reserve (rising) or the load and its
        ** accessories (falling) move its own inertia to (Eq. 3.12) */
        const double w0 = st->engine_speed, k = d->dt / eng->inertia;
        const double up = w0 + hev_fmax(eng_tmax(veh, w0) - tau_e, 0.0) * k;
        const double dn = w0 - (tau_e + hev_engine_access_torque(eng, w0)) * k;
        if (st->shifting) {
            /* through a shift's torque dip the tied torque falls to nothing,
            ** and P/tau would race the engine toward the motor's speed
            ** window: the speed rises no further than the operating line's
            ** for the request (documented choice, docs/dynamic.md) */
            const double cap = hev_fmax(w0, hev_pt_op_speed(veh, p));
            if (tau_e <= 0.0 || w > cap)
                w = lo <= hi ? hev_clamp(cap, lo, hi) : hi;
        }
        if (w < dn || w > up)
            ev->flags |= HEV_PT_ENGINE_LIMIT;
        w = hev_clamp(w, dn, up);
        top = hev_fmin(hi, up);
    }
    /* torque curve and fuel map (Table 3.1's unreachable cells): the load is
    ** fixed, so a higher speed may be needed */
    if (!engine_can(veh, w, tau_e) && top > w) {
        double wb = w;
        for (int i = 1; i <= 24 && !engine_can(veh, wb, tau_e); ++i)
            wb = w + (top - w) * i / 24.0;
        if (engine_can(veh, wb, tau_e)) {
            w = wb;
            ev->flags |= HEV_PT_ENGINE_LIMIT;
        }
    }
    bool use101 = false;
    double wm = hev_pg_sun_speed(pg, w, x.w_p);
    double tm = -ns / nt * tau_e;
    if (lo > hi || fabs(tm) > (tm * wm >= 0.0 ? hev_motor_max_torque(m, wm)
                                              : hev_motor_max_regen_torque(m, wm))) {
        use101 = can101;
        ev->flags |= HEV_PT_MOTOR_LIMIT;
    } else {
        double pe = hev_motor_drive_power(m, tm, wm);
        if (pe > st->p_store_discharge_max - p_acc || -pe > st->p_store_charge_max + p_acc) {
            ev->flags |= HEV_PT_STORE_LIMIT;
            use101 = can101;
        }
    }
    if (use101) {
        w = w_mech;
        wm = 0.0;
        tm = 0.0;
    }
    double tmax = eng_tmax(veh, w);
    double tau_fz = feasible_torque(veh, w, tau_e < tmax ? tau_e : tmax);
    if (tau_fz < tau_e) {
        /* the engine cannot carry the load: deliver what it can (shortfall) */
        ev->flags |= HEV_PT_ENGINE_LIMIT;
        tau_e = tau_fz;
        x.tau_p = nr / nt * tau_e;
        if (!x.locked && x.tau_p > 0.0) {
            double wp, sr;
            if (hev_tc_solve_pump_speed(&veh->torque_converter, x.w_t, x.tau_p, &wp, &sr) ==
                HEV_OK) {
                x.w_p = wp;
                x.s = sr;
            }
        }
        if (use101)
            w = nr / nt * x.w_p;
        else if (w < (nr * x.w_p - ns * w_m_max) / nt)
            w = (nr * x.w_p - ns * w_m_max) / nt;
        wm = use101 ? 0.0 : hev_pg_sun_speed(pg, w, x.w_p);
        tm = use101 ? 0.0 : -ns / nt * tau_e;
    }
    hev_pg_result r;
    hev_status s;
    if (use101) {
        s = par_machines(veh, d, HEV_PG_ENGINE_ONLY, w, tau_e, 0.0, 0.0, &r, ev);
    } else {
        hev_pg_mode mode = tm * wm > 0.0 ? HEV_PG_HYBRID_DRIVE : HEV_PG_ENGINE_CHARGE;
        s = par_machines(veh, d, mode, w, tau_e, wm, tm, &r, ev);
    }
    if (s != HEV_OK)
        return s;
    if (hev_pt_engine_run(veh, st->memo, w, tau_e, ev) & HEV_LOOKUP_INFEASIBLE)
        return HEV_ERR_INFEASIBLE;
    par_forward(veh, d, &x, r.tau_tx, r.p_loss, ev);
    return HEV_OK;
}

/*
** Nothing reaches the transmission: Table 3.4's 110 while the motor cranks
** the engine (st->cranking, a dynamic run: sun -> carrier, the ring
** stationary and clutch 3 open), or clutch 2 open while the motor
** synchronises its rotor (st->syncing; the sun free, the set passes no
** torque; a running engine idles declutched). The friction brakes take a
** braking demand, a driving one is not met; the accessories come from the
** bus. The crank's own energy (the motor at (N_R + N_S)/N_S times the engine
** speed) and the rotor's are booked by the simulation.
*/
static hev_status par_declutched(const hev_vehicle *veh, const hev_pt_state *st,
                                 const hev_demand *d, bool on, hev_eval *ev)
{
    ev->gear = st->gear_cmd > 0 ? st->gear_cmd : (st->gear > 0 ? st->gear : 1); /* engaged, idle */
    ev->clutch = st->syncing ? 1 : 110; /* syncing: clutch 3 alone */
    ev->brake_force = d->wheel_force < 0.0 ? -d->wheel_force : 0.0;
    ev->loss.friction_brake = ev->brake_force * d->v;
    ev->p_batt = -veh->accessory_power;
    if (d->wheel_force > 1e-9 * (fabs(d->wheel_force) + 1.0)) {
        ev->shortfall_force = d->wheel_force;
        ev->flags |= HEV_PT_SHORTFALL;
        ev->feasible = false;
    }
    if (on && st->syncing)
        engine_idle(veh, ev);
    return HEV_OK;
}

static hev_status par_eval(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                           double p_engine, hev_eval *ev)
{
    double p_acc = veh->accessory_power;
    bool on = p_engine >= 0.0;
    double p = hev_pt_hybrid_begin(veh, p_engine, ev); /* powertrain.c */
    if ((st->cranking && !on) || st->syncing)
        return par_declutched(veh, st, d, on, ev);
    hev_status s = HEV_OK;
    if (d->v <= 0.0 && d->wheel_force == 0.0) {
        /* at rest: brakes hold the car; 110 charging or nothing */
        ev->gear = 1;
        if (on)
            s = par_standstill_charge(veh, st, d, p, ev);
    } else {
        const hev_driveline_def *dl = &veh->driveline;
        double w_fd = dl->ratio * d->wheel_speed;
        double tau_fd =
            hev_driveline_shaft_torque(dl, hev_driveline_torque_from_force(dl, d->wheel_force));
        int g = par_gear(veh, st, d, w_fd, tau_fd, on);
        par_tx x;
        if ((s = par_backward(veh, st, d, g, &x)) != HEV_OK)
            return s;
        if (on)
            tc_machine_limit(veh, tmax_eng_tx,
                             veh->engine.w_max * (veh->planetary.n_sun + veh->planetary.n_ring) /
                                 veh->planetary.n_ring,
                             &x);
        else
            tc_machine_limit(veh, tmax_mot_tx, ev_tx_speed_max(veh), &x);
        /* a shift's torque dip (shifting: a dynamic run) passes nothing at
        ** mid-shift: an engine engaged with the set (its rotor tied to the
        ** engine, so the simulation books it: 111 or 101) stays engaged at
        ** the set's tied torque, zero, in the step's evaluation and the
        ** strategy's alike; the sign of round-off in that zero demand must
        ** not declutch it and send the rotor to 011's speed and back */
        const bool dip = on && st->shifting && st->rotor_booked && !st->cranking && !x.open &&
                         d->wheel_force > -1e-6 && x.tau_p <= 0.0;
        if (dip)
            x.tau_p = 0.0;
        if (on && (x.tau_p > 0.0 || dip) && !x.open) {
            s = par_engine_drive(veh, st, d, p, &x, ev);
            if (s == HEV_ERR_INFEASIBLE) {
                /* no engine point carries this load: EV with the engine idling */
                unsigned fl = ev->flags;
                hev_pt_eval_clear(ev);
                ev->loss.accessory = p_acc;
                ev->flags = fl | HEV_PT_ENGINE_LIMIT;
                engine_idle(veh, ev);
                s = par_011(veh, st, d, &x, ev);
                ev->feasible = false;
            }
        } else {
            if (on) {
                engine_idle(veh, ev); /* clutch 1 open: idles, no load */
                if (p > 0.0)
                    ev->flags |= HEV_PT_ENGINE_LIMIT;
            }
            s = par_011(veh, st, d, &x, ev);
        }
    }
    if (s != HEV_OK)
        return s;
    hev_pt_hybrid_close(veh, st, ev); /* powertrain.c */
    return HEV_OK;
}

static hev_status par_range(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                            double *pmin, double *pmax)
{
    const hev_planetary_def *pg = &veh->planetary;
    const double ns = pg->n_sun, nr = pg->n_ring, nt = ns + nr;
    *pmin = 0.0;
    *pmax = veh->p_engine_max;
    if (d->v <= 0.0 && d->wheel_force == 0.0) {
        double w = veh->motor.max_speed * ns / nt;
        double pw = eng_tmax(veh, w) * w;
        double room = st->p_store_charge_max + veh->accessory_power;
        *pmax = pw < room ? pw : room;
        if (*pmax > veh->p_engine_max)
            *pmax = veh->p_engine_max;
        return HEV_OK;
    }
    const hev_driveline_def *dl = &veh->driveline;
    double w_fd = dl->ratio * d->wheel_speed;
    double tau_fd =
        hev_driveline_shaft_torque(dl, hev_driveline_torque_from_force(dl, d->wheel_force));
    par_tx x;
    if (par_backward(veh, st, d, par_gear(veh, st, d, w_fd, tau_fd, true), &x) != HEV_OK ||
        x.tau_p <= 0.0 || x.open) {
        *pmax = 0.0; /* the engine can only idle */
        return HEV_OK;
    }
    double tau_e = nt / nr * x.tau_p;
    double hi = (nr * x.w_p + ns * veh->motor.max_speed) / nt;
    double lo = (nr * x.w_p - ns * veh->motor.max_speed) / nt;
    if (hi > veh->engine.w_max)
        hi = veh->engine.w_max;
    if (lo < veh->engine.w_idle)
        lo = veh->engine.w_idle;
    *pmin = tau_e * lo;
    *pmax = tau_e * hi;
    if (*pmax > veh->p_engine_max)
        *pmax = veh->p_engine_max;
    if (*pmin > *pmax)
        *pmin = *pmax;
    return HEV_OK;
}

/* Engine power that leaves the motor covering only the accessories: the tx
** shaft power plus the accessories at a typical motor efficiency. */
static double par_zero_store(const hev_vehicle *veh, const hev_pt_state *st,
                             const hev_demand *d)
{
    if (d->v <= 0.0 && d->wheel_force == 0.0)
        return 0.0;
    const hev_driveline_def *dl = &veh->driveline;
    double w_fd = dl->ratio * d->wheel_speed;
    double tau_fd =
        hev_driveline_shaft_torque(dl, hev_driveline_torque_from_force(dl, d->wheel_force));
    par_tx x;
    if (par_backward(veh, st, d, par_gear(veh, st, d, w_fd, tau_fd, true), &x) != HEV_OK ||
        x.tau_p <= 0.0 || x.open)
        return 0.0;
    double p = x.tau_p * x.w_p + veh->accessory_power / 0.9;
    return hev_clamp(p, 0.0, veh->p_engine_max);
}

static hev_status par_prepare(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_engine || !veh->has_motor || !veh->has_store || !veh->has_gearbox)
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "architecture",
                             "a parallel vehicle needs engine, motor, store and gearbox");
    hev_error e;
    hev_error_clear(&e);
    if (hev_planetary_def_validate(&veh->planetary, &e) != HEV_OK)
        return hev_error_set(err, e.status, veh->path, 0, 0, "planetary", "%s: %s", e.key,
                             e.message);
    if (hev_tc_def_validate(&veh->torque_converter, &e) != HEV_OK)
        return hev_error_set(err, e.status, veh->path, 0, 0, "torque_converter", "%s: %s",
                             e.key, e.message);
    hev_shift_def_set_gearbox(&veh->shift, &veh->gearbox);
    if (hev_shift_def_validate(&veh->shift, &e) != HEV_OK)
        return hev_error_set(err, e.status, veh->path, 0, 0, "shift", "%s: %s", e.key,
                             e.message);
    veh->has_torque_converter = veh->has_planetary = true;
    return HEV_OK;
}

const hev_pt_ops hev_pt_parallel_ops = {HEV_ARCH_PARALLEL, par_prepare, par_eval, par_range,
                                        par_zero_store, par_shift_inputs, PT_MEMO_NONE};
