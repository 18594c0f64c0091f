/*
** pt_power_split.c - power-split HEV: one-mode input-split ECVT (Prius-like,
** MODELS.md section 6, seed Sections 2.4 and 3.5.1, Figs. 2.16 and 3.30):
**   engine -> carrier; MG1 -> sun; ring -> output shaft <- MG2 (reduction
**   mg2_ratio = w_MG2/w_ring); output shaft -> final drive (the vehicle's
**   driveline, ratio = w_ring/w_wheel) -> wheels; MG1, MG2 and the store on
**   one DC bus.
**
** Engine on (p_engine >= 0): the engine runs at the operating-line speed for
** p_engine, torque p_engine/w. The set's steady, lossless balance (ecvt.h,
** hev_ecvt_solve) gives
**     tau_MG1 = -N_S/(N_S+N_R) * tau_eng,   tau_ring,pg = N_R/(N_S+N_R) * tau_eng
** and the sun speed from Eq. 3.50,
**     w_MG1 = ((N_S+N_R) w_eng - N_R w_ring)/N_S,
** so the engine speed is independent of the vehicle speed (the MG1 speed
** command of hev_ecvt_mg1_speed). MG2 supplies the rest of the ring torque:
**     tau_MG2 = (tau_ring,demand - tau_ring,pg)/mg2_ratio.
** Engine off (p_engine < 0): the carrier stands still and MG1 spins freely
** (no torque) at w_MG1 = -N_R/N_S w_ring; MG2 alone drives or regenerates.
**
** MG1 speed rule (documented choice, docs/powertrains.md): the engine speed is
** kept inside [(N_R w_ring - N_S w1max)/(N_S+N_R), (N_R w_ring + N_S w1max)/(N_S+N_R)],
** the speeds at which MG1 turns at -w1max / +w1max (w1max its max speed):
** at high vehicle speed the engine speed is RAISED above the operating line
** (torque = p/w, same power); at standstill it is capped. With the engine
** off, if MG1 would overspeed, the unfuelled engine is spun (fuel cut) at the
** lowest speed keeping MG1 at -w1max; its closed-throttle drag (Eqs.
** 3.2-3.6, hev_engine_cct at the thermostat temperature) is the engine loss.
**
** Braking: MG2 regenerates within its envelope (and the engine's ring
** torque if it runs), the friction brakes take the rest through the
** vehicle's blending rule (brakes.h). Store limits: charging above the
** store's room first reduces the engine power (HEV_PT_BUS_IMBALANCE), then
** the regen (more friction); discharging beyond its limit reduces MG2's
** traction torque (shortfall).
**
** Bus balance (W, > 0 drawn): p_gen_elec (MG1) + p_mot_elec (MG2) + P_acc +
** p_batt = 0. Losses: MG1/MG2 from their maps (P_elec - P_shaft), engine
** from its fuel map (fuel power - brake power), final drive from the
** driveline; the set is lossless (the seed's model).
*/
#include <math.h>
#include <stdbool.h>

#include "hevsim/numerics.h"
#include "powertrains/pt_internal.h"

/* Engine operating point chosen for a request. */
typedef struct ps_engine {
    double w;     /* carrier speed, rad/s (>= 0) */
    double tau;   /* torque the engine applies to the carrier, N*m (< 0: drag, unfuelled) */
    bool fuelled; /* running (fuel, emissions) */
} ps_engine;

static double mg_elec(const void *ctx, double tau, double w)
{
    return hev_motor_drive_power((const hev_motor_def *)ctx, tau, w);
}

/* Engine shaft torque available to the set at w: map maximum less the
** engine's own accessories (hev_pt_engine_run adds them back). */
static double eng_tmax(const hev_vehicle *veh, double w)
{
    double t = hev_engine_max_torque(&veh->engine, w) - hev_engine_access_torque(&veh->engine, w);
    return t > 0.0 ? t : 0.0;
}

/* Engine speed window that keeps |w_MG1| <= w1max at ring speed w_r. */
static void ps_speed_window(const hev_vehicle *veh, double w_r, double *lo, double *hi)
{
    const double ns = veh->ecvt.n_sun, nr = veh->ecvt.n_ring, nt = ns + nr;
    const double w1 = veh->generator.max_speed;
    *lo = (nr * w_r - ns * w1) / nt;
    *hi = (nr * w_r + ns * w1) / nt;
}

/* Engine on at request p (W, >= 0); flags what limited it. */
static void ps_engine_on(const hev_vehicle *veh, double w_r, double p, ps_engine *e,
                         unsigned *flags)
{
    const hev_engine_def *eng = &veh->engine;
    const double ns = veh->ecvt.n_sun, nt = ns + veh->ecvt.n_ring;
    if (p > veh->p_engine_max) {
        p = veh->p_engine_max;
        *flags |= HEV_PT_ENGINE_LIMIT;
    }
    double lo, hi;
    ps_speed_window(veh, w_r, &lo, &hi);
    double w = hev_pt_op_speed(veh, p);
    if (w < lo) /* MG1 would overspeed backwards: raise the engine speed */
        w = lo;
    if (w > hi) /* MG1 would overspeed forwards (standstill, high power) */
        w = hi;
    if (w > eng->w_max) {
        w = eng->w_max;
        *flags |= HEV_PT_ENGINE_LIMIT;
    }
    if (w < eng->w_idle && lo <= eng->w_idle)
        w = eng->w_idle;
    double tau = w > 0.0 ? p / w : 0.0;
    double tmax = eng_tmax(veh, w);
    /* the line may sit on the full-load curve, which the engine's own
    ** accessories lower: keep the power at a higher speed (w = p/tmax(w)) */
    for (int i = 0; i < 8 && tau > tmax && w < hi && w < eng->w_max; ++i) {
        double wn = p / (tmax > 1.0 ? tmax : 1.0) * (1.0 + 1e-9);
        w = wn < hi ? wn : hi;
        if (w > eng->w_max)
            w = eng->w_max;
        tau = p / w;
        tmax = eng_tmax(veh, w);
    }
    if (tau > tmax) {
        tau = tmax;
        *flags |= HEV_PT_ENGINE_LIMIT;
    }
    /* MG1 reacts -N_S/(N_S+N_R) tau: keep it inside MG1's envelope */
    double w1 = hev_ecvt_mg1_speed(&veh->ecvt, w, w_r);
    double t1max = w1 > 0.0 ? hev_motor_max_regen_torque(&veh->generator, w1)
                            : hev_motor_max_torque(&veh->generator, w1);
    if (ns / nt * tau > t1max) {
        tau = t1max * nt / ns;
        *flags |= HEV_PT_GEN_LIMIT;
    }
    e->w = w;
    e->tau = tau;
    e->fuelled = true;
}

/* Engine off: at rest, or spun unfuelled when MG1 would overspeed. */
static void ps_engine_off(const hev_vehicle *veh, double w_r, ps_engine *e)
{
    double lo, hi;
    ps_speed_window(veh, w_r, &lo, &hi);
    e->fuelled = false;
    if (lo <= 0.0) {
        e->w = 0.0;
        e->tau = 0.0;
        return;
    }
    e->w = lo;
    e->tau = -hev_engine_cct(&veh->engine, lo, veh->engine.t_thermostat);
}

/*
** Fills ev for engine point e, MG2 torque t2 (N*m) and friction brake force
** fb (N): kinematics and torque split from hev_ecvt_solve (final drive = the
** vehicle's driveline, so the set is solved at the ring). fuel = false is
** the balance only (the zero-store estimate, ps_zero_store, reads p_batt;
** ps_eval_x's store-limit branches also mot_torque and the flags ps_point
** set): only those are written, with the full fill's numbers.
*/
static hev_status ps_fill(const hev_vehicle *veh, const hev_demand *d, const ps_engine *e,
                          double t2, bool fuel, hev_pt_memo *memo, hev_eval *ev)
{
    const hev_driveline_def *dl = &veh->driveline;
    const hev_ecvt_def *set = &veh->ecvt;
    const hev_ecvt_machines mach = {mg_elec, &veh->generator, mg_elec, &veh->motor, 1.0, 1.0};
    const double nt = set->n_sun + set->n_ring;
    double w_r = dl->ratio * d->wheel_speed;
    /* solved at the ring (at_ring): the driveline is the final drive */
    hev_ecvt_input in = {.w_eng = e->w,
                         .tau_eng = e->tau,
                         .w_wheel = w_r,
                         .tau_wheel = set->n_ring / nt * e->tau + set->mg2_ratio * t2,
                         .at_ring = true};
    hev_ecvt_result r;
    hev_status s = hev_ecvt_solve(set, &mach, &in, &r);
    if (s != HEV_OK)
        return s;
    double acc = veh->accessory_power;
    if (!fuel) {
        /* balance only: the bus balance below, as p_gen_elec + p_mot_elec + acc */
        ev->mot_torque = r.tau_mg2;
        ev->p_batt = -(r.p_mg1_elec + r.p_mg2_elec + acc);
        return HEV_OK;
    }
    unsigned keep = ev->flags;
    hev_pt_eval_clear(ev);
    ev->flags = keep;
    ev->loss.accessory = acc;
    if (e->fuelled) {
        unsigned f = hev_pt_engine_run(veh, memo, e->w, e->tau, ev);
        if (f & HEV_LOOKUP_INFEASIBLE)
            return HEV_ERR_INFEASIBLE; /* callers choose feasible torques */
    } else {
        ev->eng_speed = e->w;
        ev->eng_torque = e->tau;
        ev->p_engine = e->tau * e->w;
        ev->loss.engine = -ev->p_engine; /* closed-throttle drag of the spun engine */
    }
    ev->gen_speed = r.w_mg1;
    ev->gen_torque = r.tau_mg1;
    ev->p_gen_elec = r.p_mg1_elec;
    ev->loss.generator = r.p_mg1_elec - r.p_mg1;
    ev->mot_speed = r.w_mg2;
    ev->mot_torque = r.tau_mg2;
    ev->mot_torque_demand = r.tau_mg2;
    ev->p_mot_elec = r.p_mg2_elec;
    ev->loss.motor = r.p_mg2_elec - r.p_mg2;
    double tw = hev_driveline_wheel_torque(dl, r.tau_ring_demand);
    ev->wheel_force = hev_driveline_force_from_torque(dl, tw);
    ev->loss.final_drive = hev_driveline_loss(dl, tw, d->wheel_speed);
    ev->p_batt = -(ev->p_gen_elec + ev->p_mot_elec + acc);

    /* friction brakes take any excess over the demand (braking, or engine
    ** torque MG2 cannot absorb); a deficit is a shortfall */
    double excess = ev->wheel_force - d->wheel_force;
    double tol = 1e-9 * (fabs(d->wheel_force) + 1.0);
    if (excess > 0.0) { /* (at rest the brakes hold the ring: no power) */
        const double fb_max = hev_driveline_force_from_torque(dl, veh->brakes.max_torque);
        ev->brake_force = excess < fb_max ? excess : fb_max;
        ev->loss.friction_brake = ev->brake_force * d->v;
        excess -= ev->brake_force;
    }
    double miss = fabs(excess);
    if (miss > tol) {
        ev->shortfall_force = miss;
        ev->flags |= HEV_PT_SHORTFALL;
        ev->feasible = false;
    }
    return HEV_OK;
}

/*
** MG2 torque for the demand with the engine at e; t2reg_cap / t2drv_cap cap
** MG2's regen / traction torque magnitudes (N*m) below its envelope. MG2's
** envelope at the step's speed goes through the state's memo (the same
** values for every evaluation of the step).
*/
static double ps_mg2_torque(const hev_vehicle *veh, const hev_demand *d, const ps_engine *e,
                            double t2reg_cap, double t2drv_cap, hev_pt_memo *memo,
                            unsigned *flags)
{
    const hev_motor_def *mg2 = &veh->motor;
    const hev_driveline_def *dl = &veh->driveline;
    const hev_ecvt_def *x = &veh->ecvt;
    const double k2 = x->mg2_ratio;
    double w_r = dl->ratio * d->wheel_speed;
    double w2 = k2 * w_r;
    /* MG2's envelope: the side the point needs (the other stays open) */
    double tau_pg = x->n_ring / (x->n_sun + x->n_ring) * e->tau;
    bool need_regen = d->wheel_force < 0.0 || tau_pg > 0.0;
    double t2max = d->wheel_force >= 0.0
                       ? hev_pt_memo_envelope(memo, mg2, w2, false)
                       : 1e30;
    double t2reg = need_regen
                       ? hev_pt_memo_envelope(memo, mg2, w2, true)
                       : 1e30;
    if (t2drv_cap < t2max)
        t2max = t2drv_cap;
    if (t2reg_cap < t2reg)
        t2reg = t2reg_cap;
    double tw_dem = hev_driveline_torque_from_force(dl, d->wheel_force);
    double t2;
    if (d->v <= 0.0 && d->wheel_force == 0.0) {
        t2 = 0.0; /* at rest the brakes hold the wheels (and the engine's ring torque) */
    } else if (d->wheel_force >= 0.0) {
        t2 = (hev_driveline_shaft_torque(dl, tw_dem) - tau_pg) / k2;
        if (t2 > t2max) {
            t2 = t2max;
            *flags |= HEV_PT_MOTOR_LIMIT;
        }
    } else {
        /* braking: most negative ring torque MG2 (+ engine) can give */
        double ring_min = tau_pg - k2 * t2reg;
        double regen_wheel_max =
            ring_min < 0.0 ? -hev_driveline_wheel_torque(dl, ring_min) : 0.0;
        hev_brake_in bin = {tw_dem, d->v, d->wheel_speed, regen_wheel_max};
        hev_brake_out bout;
        hev_brake_blend(&veh->brakes, &bin, &bout);
        t2 = (hev_driveline_shaft_torque(dl, bout.regen_torque) - tau_pg) / k2;
        if (t2 > t2max)
            t2 = t2max;
    }
    if (t2 < -t2reg)
        t2 = -t2reg;
    return t2;
}

/* Point at request p (< 0: off) with MG2 caps; fills ev. */
static hev_status ps_point(const hev_vehicle *veh, const hev_demand *d, double p, double t2reg_cap,
                           double t2drv_cap, bool fuel, hev_pt_memo *memo, ps_engine *e,
                           hev_eval *ev)
{
    unsigned flags = 0;
    double w_r = veh->driveline.ratio * d->wheel_speed;
    if (p >= 0.0)
        ps_engine_on(veh, w_r, p, e, &flags);
    else
        ps_engine_off(veh, w_r, e);
    double t2 = ps_mg2_torque(veh, d, e, t2reg_cap, t2drv_cap, memo, &flags);
    ev->flags = flags;
    return ps_fill(veh, d, e, t2, fuel, memo, ev);
}

static hev_status ps_eval_x(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                            double p_engine, bool fuel, hev_eval *ev)
{
    const double big = 1e30;
    const double pc = st->p_store_charge_max, pd = st->p_store_discharge_max;
    /* engine off: the point depends on the demand alone (a step memo may
    ** hold it); within the store's limits it is the evaluation */
    hev_pt_step_memo *m = p_engine < 0.0 && fuel ? hev_pt_step_slot(st, d) : NULL;
    if (m && (m->have & 2u) && !(m->point.p_batt > pc * (1.0 + 1e-12)) &&
        !(m->point.p_batt < -pd * (1.0 + 1e-12))) {
        *ev = m->point;
        return HEV_OK;
    }
    ps_engine e;
    hev_status s = ps_point(veh, d, p_engine, big, big, fuel, st->memo, &e, ev);
    if (s != HEV_OK)
        return s;
    if (m && !(m->have & 2u)) {
        m->point = *ev;
        m->have |= 2u;
    }
    unsigned lim = ev->flags & (HEV_PT_ENGINE_LIMIT | HEV_PT_GEN_LIMIT);

    if (ev->p_batt > pc * (1.0 + 1e-12)) {
        /* the store cannot take it: less engine power first (bisection) */
        unsigned extra = HEV_PT_STORE_LIMIT;
        if (e.fuelled && e.tau > 0.0) {
            extra |= HEV_PT_BUS_IMBALANCE;
            double lo = 0.0, hi = e.tau * e.w;
            if ((s = ps_point(veh, d, 0.0, big, big, fuel, st->memo, &e, ev)) != HEV_OK)
                return s;
            if (ev->p_batt <= pc) {
                for (int i = 0; i < 40; ++i) {
                    double mid = 0.5 * (lo + hi);
                    if ((s = ps_point(veh, d, mid, big, big, fuel, st->memo, &e, ev)) != HEV_OK)
                        return s;
                    if (ev->p_batt <= pc)
                        lo = mid;
                    else
                        hi = mid;
                }
                s = ps_point(veh, d, lo, big, big, fuel, st->memo, &e, ev);
            } else {
                p_engine = 0.0;
            }
        }
        if (s == HEV_OK && ev->p_batt > pc * (1.0 + 1e-12) && ev->mot_torque < 0.0) {
            /* then less regen (friction takes it) */
            double lo = 0.0, hi = -ev->mot_torque;
            double p_now = e.fuelled ? e.tau * e.w : -1.0;
            for (int i = 0; i < 50; ++i) {
                double mid = 0.5 * (lo + hi);
                if ((s = ps_point(veh, d, p_now, mid, big, fuel, st->memo, &e, ev)) != HEV_OK)
                    return s;
                if (ev->p_batt <= pc)
                    lo = mid;
                else
                    hi = mid;
            }
            s = ps_point(veh, d, p_now, lo, big, fuel, st->memo, &e, ev);
        }
        if (s != HEV_OK)
            return s;
        ev->flags |= extra | lim;
        ev->feasible = false;
    } else if (ev->p_batt < -pd * (1.0 + 1e-12) && ev->mot_torque > 0.0) {
        /* the store cannot deliver: less MG2 traction (shortfall) */
        double lo = 0.0, hi = ev->mot_torque;
        double p_now = p_engine >= 0.0 ? p_engine : -1.0;
        for (int i = 0; i < 50; ++i) {
            double mid = 0.5 * (lo + hi);
            if ((s = ps_point(veh, d, p_now, big, mid, fuel, st->memo, &e, ev)) != HEV_OK)
                return s;
            if (ev->p_batt >= -pd)
                lo = mid;
            else
                hi = mid;
        }
        if ((s = ps_point(veh, d, p_now, big, lo, fuel, st->memo, &e, ev)) != HEV_OK)
            return s;
        ev->flags |= HEV_PT_STORE_LIMIT | lim;
        ev->feasible = false;
    }
    if (ev->p_batt < -pd * (1.0 + 1e-12) || ev->p_batt > pc * (1.0 + 1e-12)) {
        ev->flags |= HEV_PT_STORE_LIMIT;
        ev->feasible = false;
    }
    if (ev->flags & HEV_PT_ENGINE_LIMIT && p_engine > veh->p_engine_max)
        ev->feasible = false;
    return HEV_OK;
}

static hev_status ps_eval(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                          double p_engine, hev_eval *ev)
{
    return ps_eval_x(veh, st, d, p_engine, true, ev);
}

/* Largest engine power worth asking: the engine's (within the MG1 speed
** window at this ring speed) and what the wheels and the store can take. */
static hev_status ps_range(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                           double *pmin, double *pmax)
{
    double w_r = veh->driveline.ratio * d->wheel_speed;
    double lo, hi;
    ps_speed_window(veh, w_r, &lo, &hi);
    double pe = veh->p_engine_max;
    double w_top = hev_pt_op_speed(veh, pe);
    if (w_top > hi)
        pe = eng_tmax(veh, hi) * hi;
    double tw = hev_driveline_torque_from_force(&veh->driveline, d->wheel_force);
    double p_ring = hev_driveline_shaft_torque(&veh->driveline, tw) * w_r;
    double sink = (p_ring > 0.0 ? p_ring : 0.0) + st->p_store_charge_max + veh->accessory_power;
    *pmin = 0.0;
    *pmax = pe < sink ? pe : sink;
    if (*pmax < 0.0)
        *pmax = 0.0;
    return HEV_OK;
}

/* Engine power that keeps the store about idle: the ring power plus
** accessories, with one linearised correction from an evaluation. */
static double ps_zero_store(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d)
{
    double w_r = veh->driveline.ratio * d->wheel_speed;
    double tw = hev_driveline_torque_from_force(&veh->driveline, d->wheel_force);
    double p_ring = hev_driveline_shaft_torque(&veh->driveline, tw) * w_r;
    double p0 = (p_ring > 0.0 ? p_ring : 0.0) + veh->accessory_power;
    if (p0 > veh->p_engine_max)
        p0 = veh->p_engine_max;
    hev_pt_state s2 = *st;
    s2.p_store_charge_max = s2.p_store_discharge_max = 1e30; /* no limits: just the balance */
    hev_eval ev;
    if (ps_eval_x(veh, &s2, d, p0, false, &ev) != HEV_OK)
        return p0;
    /* d(p_batt)/d(p_engine) is close to 1 (MG2 draw saved or MG1 output
    ** gained at the machines' efficiency): 0.93 as a typical value */
    double p = p0 - ev.p_batt / 0.93;
    return hev_clamp(p, 0.0, veh->p_engine_max);
}

static hev_status ps_prepare(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_engine || !veh->has_generator || !veh->has_motor || !veh->has_store)
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "architecture",
                             "a power_split vehicle needs engine, generator (MG1), motor "
                             "(MG2) and store");
    hev_error e;
    hev_error_clear(&e);
    if (hev_ecvt_def_validate(&veh->ecvt, &e) != HEV_OK)
        return hev_error_set(err, e.status, veh->path, 0, 0, "ecvt", "%s: %s", e.key,
                             e.message);
    /* the vehicle's driveline is the ring-to-wheel stage (ratio and
    ** efficiencies): the ECVT file must agree on the ratio and carry no
    ** second final-drive loss */
    if (fabs(veh->driveline.ratio - veh->ecvt.fd_ratio) > 1e-9 * veh->ecvt.fd_ratio)
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "driveline",
                             "driveline.ratio %g must equal the ECVT's final_drive_ratio %g "
                             "(the driveline is the ring-to-wheel stage)",
                             veh->driveline.ratio, veh->ecvt.fd_ratio);
    if (veh->ecvt.fd_eta != 1.0)
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "ecvt",
                             "final_drive_efficiency must be 1 in a vehicle (the driveline's "
                             "efficiencies apply)");
    /* MG2 is always geared to the wheels: its rotor inertia joins the
    ** equivalent mass (engine and MG1 are not: their speeds are chosen) */
    double k2 = veh->ecvt.mg2_ratio;
    veh->j_wheels = hev_driveline_inertia_at_wheels(&veh->driveline, veh->motor.inertia * k2 * k2);
    veh->m_eff = hev_body_equiv_mass(&veh->body, veh->j_wheels, veh->driveline.wheel_radius);
    return HEV_OK;
}

const hev_pt_ops hev_pt_power_split_ops = {HEV_ARCH_POWER_SPLIT, ps_prepare, ps_eval, ps_range,
                                           ps_zero_store, NULL, PT_MEMO_PURE};
