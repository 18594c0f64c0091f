/*
** pt_conventional.c - conventional vehicle: engine -> torque converter (or
** a launch clutch) -> step-ratio gearbox -> final drive -> wheels; no
** traction store.
**
** Documented choices (docs/vehicles.md):
**  - accessories are driven by the engine through an alternator of
**    efficiency alternator_eff (no 12 V battery buffering: the 12 V system
**    is lumped into the accessory load);
**  - the engine never stops (no stop-start): at rest and while braking it
**    idles at w_idle declutched, burning idle fuel; all braking is by the
**    friction brakes (no fuel cut-off, no engine braking);
**  - torque converter (Eqs. 3.65-3.73), when the vehicle has one: locked on
**    the transmission controller's lock-up command (Eq. 3.84; without a
**    controller, above its lock-up speed), else the steady point
**    tau_t = tau_r(s) eta_tc(s) tau_p, tau_p = (w_p/K(s))^2 (hev_tc_steady).
**    Below idle the engine turns at w_idle and the converter passes what it
**    passes there: a surplus over the demand (creep) is held by the brakes;
**  - without a converter, a launch clutch: below the speed at which the gear
**    turns the engine at w_idle the clutch slips, the engine turns at w_idle
**    and the slip power tau*(w_engine - w_gearbox_in) is a transmission loss;
**  - gear: the transmission controller of shift.h (Eqs. 3.77-3.84), its
**    load rate L = tau_in / tau_max(w_in) against the engine torque at the
**    gearbox input: the simulation's persistent controller commands it
**    (st->gear_cmd, src/sim/shift_ctl.c); without one, its rules for one
**    step from (st->gear, st->gear_time). Then, if the torque cannot be
**    given in that gear, the highest lower gear that can (kick-down), or a
**    higher one against over-speed; if none can, the gear that delivers the
**    most at full load.
*/
#include <math.h>

#include "hevsim/numerics.h"
#include "powertrains/pt_internal.h"

typedef struct gear_pt {
    double w_in, tau_in; /* gearbox input (turbine), rad/s, N*m: what the demand needs */
    double tau_t;        /* torque the converter / clutch gives the gearbox, N*m (>= tau_in) */
    double w_e;          /* engine (= pump) speed, rad/s */
    double tau_p;        /* torque into the converter pump / the clutch, N*m */
    double tau_e;        /* engine load torque (pump + alternator), N*m */
    double load;         /* load rate, - */
    double margin;       /* N*m, the engine's torque reserve tmax - tau_e */
    bool locked;         /* converter locked (or no converter) */
    bool ok;             /* torque within the engine's limit and speed range, fuel defined */
} gear_pt;

static double alt_torque(const hev_vehicle *veh, double w)
{
    return w > 0.0 ? veh->accessory_power / (veh->alternator_eff * w) : 0.0;
}

/* The converter between the engine and the gearbox input (w_in, tau_in > 0):
** pump speed and torque, the turbine torque it gives. */
static void converter_point(const hev_vehicle *veh, const hev_pt_state *st, gear_pt *gp,
                            int *seg)
{
    const hev_tc_def *tc = &veh->torque_converter;
    const double w_idle = veh->engine.w_idle;
    /* locked on the command, never below idle (the engine would lug) */
    gp->locked = (st->gear_cmd > 0 ? st->tc_lockup : gp->w_in >= veh->shift.w_lock_min) &&
                 gp->w_in >= w_idle;
    if (gp->locked) { /* still slipping while it locks up (tc_slip_max, dynamic) */
        gp->w_e = gp->w_in + st->tc_slip_max;
        gp->tau_p = gp->tau_in / tc->eta_locked;
        gp->tau_t = gp->tau_in;
        return;
    }
    double s;
    hev_tc_steady_seg(tc, gp->w_in, gp->tau_in, &gp->w_e, &gp->tau_p, &s, seg);
    gp->tau_t = gp->tau_in;
    if (gp->w_e < w_idle) { /* the engine idles: the converter passes its creep */
        const double sr = gp->w_in / w_idle;
        gp->w_e = w_idle;
        gp->tau_p = hev_tc_pump_torque(tc, w_idle, sr);
        gp->tau_t = hev_tc_gain(tc, sr) * gp->tau_p;
    }
}

/* The operating point of gear g for the final-drive input w_fd, tau_fd;
** seg: the converter solve's segment hint (hev_tc_steady_seg), NULL: none. */
static void gear_point_seg(const hev_vehicle *veh, const hev_pt_state *st, int g, double w_fd,
                           double tau_fd, gear_pt *gp, int *seg)
{
    const hev_engine_def *eng = &veh->engine;
    gp->ok = false;
    gp->load = 1e9;
    gp->margin = -1.0;
    if (hev_gearbox_backward(&veh->gearbox, g, w_fd, tau_fd, &gp->w_in, &gp->tau_in) != HEV_OK)
        return;
    if (veh->has_torque_converter && gp->tau_in > 0.0) {
        converter_point(veh, st, gp, seg);
    } else { /* launch clutch */
        gp->locked = true;
        gp->w_e = gp->w_in > eng->w_idle ? gp->w_in : eng->w_idle;
        gp->tau_p = gp->tau_t = gp->tau_in;
    }
    gp->tau_e = gp->tau_p + alt_torque(veh, gp->w_e);
    const double t_acc = hev_engine_access_torque(eng, gp->w_e);
    double tmax = hev_engine_max_torque(eng, gp->w_e) - t_acc;
    gp->load = tmax > 0.0 ? gp->tau_e / tmax : 1e9;
    gp->margin = tmax - gp->tau_e;
    gp->ok = gp->w_in <= eng->w_max && gp->w_e <= eng->w_max && gp->tau_e <= tmax;
    if (gp->ok) { /* the fuel map must be defined there (Table 3.1 has holes) */
        double kg;
        unsigned f = hev_engine_fuel_rate(eng, gp->tau_e + t_acc, gp->w_e, &kg);
        gp->ok = !(f & HEV_LOOKUP_INFEASIBLE);
    }
}

/* gear_point_seg with the run's converter segment hint (hev_pt_memo.tc_seg:
** the steady point's segment moves little from step to step; the hint
** changes no bit). */
static void gear_point(const hev_vehicle *veh, const hev_pt_state *st, int g, double w_fd,
                       double tau_fd, gear_pt *gp)
{
    gear_point_seg(veh, st, g, w_fd, tau_fd, gp, st->memo ? &st->memo->tc_seg : NULL);
}

/*
** The largest share f of tau_fd that gear g delivers (gear_point's ok),
** with its point in *gp. Where the limit is the engine's torque, the margin
** tmax - tau_e falls smoothly with f, so regula falsi on it (the Illinois
** variant, which shrinks both ends) from the margins at f = 1 and f = 0
** finds the boundary in ~8 points instead of bisection's 50; a point whose
** ok disagrees with its margin's sign (a speed limit, a hole in the fuel
** map) makes the next trial a bisection. Either way the bracket closes to
** the old bisection's 2^-50.
*/
static double deliverable_share(const hev_vehicle *veh, const hev_pt_state *st, int g,
                                double w_fd, double tau_fd, gear_pt *gp)
{
    double lo = 0.0, hi = 1.0, m_lo = 0.0, m_hi = 0.0;
    bool have = false; /* margins at both ends, of the signs ok gave them */
    int side = 0;      /* the end the last trial replaced: -1 lo, +1 hi */
    int seg = st->memo ? st->memo->tc_seg : -1; /* the converter's segment, carried from
                                                  ** trial to trial (and from the run's memo) */
    gear_pt at_lo;     /* the point at lo, once a trial delivered */
    bool have_lo = false;
    /* both ends first, so the first trial is the secant's rather than a
    ** halving: at 10 ms steps a step's demand (reach the trace now) can be
    ** thousands of times what the engine gives, and halvings from 1/2 took
    ** a dozen trials to reach such a share */
    gear_point_seg(veh, st, g, w_fd, tau_fd, gp, &seg);
    if (!gp->ok && gp->margin < 0.0) {
        m_hi = gp->margin;
        gear_point_seg(veh, st, g, w_fd, 0.0, gp, &seg);
        if (gp->ok && gp->margin > 0.0) {
            m_lo = gp->margin;
            at_lo = *gp;
            have_lo = true;
            have = true;
        }
    }
    for (int i = 0; i < 100 && hi - lo > 0x1p-50; ++i) {
        double f = 0.5 * (lo + hi);
        if (have)
            f = lo + (hi - lo) * m_lo / (m_lo - m_hi);
        if (!(f > lo && f < hi))
            f = 0.5 * (lo + hi);
        gear_point_seg(veh, st, g, w_fd, f * tau_fd, gp, &seg);
        const double m = gp->margin;
        if (gp->ok) {
            lo = f;
            m_lo = m;
            at_lo = *gp;
            have_lo = true;
            if (m == 0.0)
                break; /* on the engine's limit exactly */
            if (side == -1)
                m_hi *= 0.5; /* Illinois: the other end stuck twice */
            side = -1;
        } else {
            hi = f;
            m_hi = m;
            if (side == 1)
                m_lo *= 0.5;
            side = 1;
        }
        have = m_lo > 0.0 && m_hi < 0.0 && (gp->ok == (m >= 0.0));
    }
    /* the point at lo: the trial's own (the segment hint changes no bit) */
    if (have_lo)
        *gp = at_lo;
    else
        gear_point_seg(veh, st, g, w_fd, lo * tau_fd, gp, &seg);
    if (st->memo)
        st->memo->tc_seg = seg;
    return lo;
}

/* Engine torque available at the gearbox input at its speed w (at least
** idle): the maximum less the engine's accessories and the alternator. */
static double conv_tmax_in(const void *ctx, double w)
{
    const hev_vehicle *veh = ctx;
    const hev_engine_def *eng = &veh->engine;
    const double we = w > eng->w_idle ? w : eng->w_idle;
    const double t = hev_engine_max_torque(eng, we) - hev_engine_access_torque(eng, we) -
                     alt_torque(veh, we);
    return t > 0.0 ? t : 0.0;
}

/* The controller's schedule and callbacks (hev_pt_shift_inputs): the load
** rate against the engine. */
static hev_status conv_shift_inputs(const hev_vehicle *veh, bool engine, hev_shift_def *sh,
                                    hev_shift_input *in)
{
    (void)engine;
    *sh = veh->shift;
    hev_pt_shift_input_set(in, HEV_SHIFT_ICE, conv_tmax_in, NULL, veh);
    return HEV_OK;
}

/* The gear for the step: the persistent controller's command
** (st->gear_cmd), or without one the controller's rules (shift.h, Eqs.
** 3.80-3.82) for one step from (st->gear, st->gear_time). */
static int select_gear(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                       double w_fd, double tau_fd)
{
    const int n = veh->gearbox.n_gears;
    if (st->gear_cmd >= 1 && st->gear_cmd <= n)
        return st->gear_cmd;
    hev_shift_def sh;
    hev_shift_input in;
    conv_shift_inputs(veh, true, &sh, &in);
    return hev_pt_rule_gear(veh, st, d, &sh, &in, w_fd, tau_fd);
}

/* Idle with the clutch open: the friction brakes take any braking demand,
** the engine runs the alternator at w_idle. */
static hev_status conv_idle(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                            double w_fd, hev_eval *ev)
{
    const hev_engine_def *eng = &veh->engine;
    int g = d->v <= 0.0 ? 1 : select_gear(veh, st, d, w_fd, 0.0);
    ev->gear = g;
    double w = eng->w_idle;
    double ta = alt_torque(veh, w);
    if (hev_pt_engine_run(veh, st->memo, w, ta, ev) & HEV_LOOKUP_INFEASIBLE) {
        ev->feasible = false;
        ev->flags |= HEV_PT_ENGINE_LIMIT;
    }
    ev->loss.accessory += ta * w; /* alternator shaft power: accessories + its loss */
    ev->flags |= HEV_PT_ENGINE_IDLE;
    if (veh->has_torque_converter) { /* no torque through it: pump at idle, turbine geared */
        ev->tc_locked = false;
        ev->tc_pump_speed = w;
        ev->tc_turbine_speed = hev_gearbox_ratio(&veh->gearbox, g) * w_fd;
    }
    ev->wheel_force = 0.0;
    ev->brake_force = d->wheel_force < 0.0 ? -d->wheel_force : 0.0;
    ev->loss.friction_brake = ev->brake_force * d->v;
    return HEV_OK;
}

/* No gear can deliver: the gear that delivers the most at full load at the
** wheels' speed (never more than the demand). */
static int full_load_gear(const hev_vehicle *veh, const hev_pt_state *st, double w_fd,
                          double tau_fd, gear_pt *gp)
{
    int best = 1;
    double best_f = -1.0;
    for (int k = 1; k <= veh->gearbox.n_gears; ++k) {
        gear_pt q;
        double f = deliverable_share(veh, st, k, w_fd, tau_fd, &q);
        if (f > best_f) {
            best_f = f;
            best = k;
            *gp = q;
        }
    }
    return best;
}

/* The gear that drives this step and its operating point: the controller's
** choice, then a kick-down, a higher gear against over-speed, or full load
** in the best gear (flagged as an engine limit). */
static int drive_gear(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                      double w_fd, double tau_fd, gear_pt *gp, hev_eval *ev)
{
    const int n = veh->gearbox.n_gears;
    int g = select_gear(veh, st, d, w_fd, tau_fd);
    gear_point(veh, st, g, w_fd, tau_fd, gp);
    if (st->shifting || (st->gear_strict && st->gear_cmd > 0)) {
        /* a shift in progress, or the controller's gear in a dynamic run:
        ** that gear, at most its full load */
        if (!gp->ok) {
            deliverable_share(veh, st, g, w_fd, tau_fd, gp);
            ev->flags |= HEV_PT_ENGINE_LIMIT;
        }
        return g;
    }
    for (int k = g - 1; !gp->ok && k >= 1; --k) { /* kick-down */
        gear_point(veh, st, k, w_fd, tau_fd, gp);
        g = k;
    }
    for (int k = g + 1; !gp->ok && k <= n; ++k) { /* over-speed: a higher gear */
        gear_point(veh, st, k, w_fd, tau_fd, gp);
        g = k;
    }
    if (!gp->ok) { /* no gear can deliver: full load in the best one */
        g = full_load_gear(veh, st, w_fd, tau_fd, gp);
        ev->flags |= HEV_PT_ENGINE_LIMIT;
    }
    return g;
}

/* The engine not running (it is being started: only a dynamic run asks for
** this): no traction, the friction brakes hold, the accessories are fed by
** the 12 V battery (booked by the caller); a positive demand is a shortfall. */
static hev_status conv_stopped(const hev_demand *d, const hev_vehicle *veh, hev_eval *ev)
{
    ev->gear = 1;
    ev->loss.accessory = veh->accessory_power;
    ev->brake_force = d->wheel_force < 0.0 ? -d->wheel_force : 0.0;
    ev->loss.friction_brake = ev->brake_force * d->v;
    if (d->wheel_force > 1e-9) {
        ev->shortfall_force = d->wheel_force;
        ev->flags |= HEV_PT_SHORTFALL;
        ev->feasible = false;
    }
    return HEV_OK;
}

/*
** The conventional car's evaluation: idle below a positive demand, else the
** engine drives the wheels through the converter (or launch clutch) and the
** chosen gear; a delivered force below the demand is a shortfall, a creep
** surplus is braked.
*/
static hev_status conv_eval(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                            double p_engine, hev_eval *ev)
{
    /* the engine follows the demand; it is always on once started (p_engine
    ** >= 0 from every strategy; < 0 only while a dynamic run starts it) */
    hev_pt_eval_clear(ev);
    ev->tc_locked = true;
    if (p_engine < 0.0)
        return conv_stopped(d, veh, ev);
    const hev_driveline_def *dl = &veh->driveline;
    double w_fd = hev_driveline_shaft_speed(dl, d->v);
    double tw = hev_driveline_torque_from_force(dl, d->wheel_force);
    if (d->wheel_force <= 0.0)
        return conv_idle(veh, st, d, w_fd, ev);

    double tau_fd = hev_driveline_shaft_torque(dl, tw);
    gear_pt gp;
    int g = drive_gear(veh, st, d, w_fd, tau_fd, &gp, ev);
    if (!gp.ok) { /* not even zero torque in any gear (the engine would over-speed):
                  ** declutched at idle, nothing delivered */
        hev_status s = conv_idle(veh, st, d, w_fd, ev);
        ev->shortfall_force = d->wheel_force;
        ev->flags |= HEV_PT_SHORTFALL | HEV_PT_ENGINE_LIMIT;
        ev->feasible = false;
        return s;
    }
    ev->gear = g;
    hev_gearbox_output go;
    if (hev_gearbox_forward(&veh->gearbox, g, gp.w_in, gp.tau_t, 0.0, &go) != HEV_OK)
        return HEV_ERR_NUMERIC;
    hev_pt_engine_run(veh, st->memo, gp.w_e, gp.tau_e, ev); /* gp.ok: the map has it */
    ev->loss.accessory += alt_torque(veh, gp.w_e) * gp.w_e;
    if (veh->has_torque_converter) {
        ev->tc_locked = gp.locked;
        ev->tc_pump_speed = gp.w_e;
        ev->tc_turbine_speed = gp.w_in;
        ev->loss.converter = gp.tau_p * gp.w_e - gp.tau_t * gp.w_in;
        ev->loss.transmission = go.p_loss;
    } else { /* launch clutch slip + gearbox loss */
        ev->loss.transmission = gp.tau_p * (gp.w_e - gp.w_in) + go.p_loss;
    }
    double tw_del = hev_driveline_wheel_torque(dl, go.tau_out);
    ev->wheel_force = hev_driveline_force_from_torque(dl, tw_del);
    ev->loss.final_drive = hev_driveline_loss(dl, tw_del, d->wheel_speed);
    double miss = d->wheel_force - ev->wheel_force;
    if (miss < 0.0) { /* creep beyond the demand: the brakes hold it */
        ev->brake_force = -miss;
        ev->loss.friction_brake = ev->brake_force * d->v;
    } else if (miss > 1e-9 * (fabs(d->wheel_force) + 1.0)) {
        ev->shortfall_force = miss;
        ev->flags |= HEV_PT_SHORTFALL;
        ev->feasible = false;
    }
    return HEV_OK;
}

static hev_status conv_prepare(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_engine || !veh->has_gearbox)
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "architecture",
                             "a conventional vehicle needs engine and gearbox");
    if (!(veh->alternator_eff > 0.0 && veh->alternator_eff <= 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "alternator_efficiency",
                             "must be in (0, 1]");
    hev_shift_def_set_gearbox(&veh->shift, &veh->gearbox);
    hev_error e;
    hev_error_clear(&e);
    if (veh->has_torque_converter && hev_tc_def_validate(&veh->torque_converter, &e) != HEV_OK)
        return hev_error_set(err, e.status, veh->path, 0, 0, "torque_converter", "%s: %s",
                             e.key, e.message);
    return HEV_OK;
}

const hev_pt_ops hev_pt_conventional_ops = {HEV_ARCH_CONVENTIONAL, conv_prepare, conv_eval,
                                            NULL, NULL, conv_shift_inputs, PT_MEMO_NONE};
