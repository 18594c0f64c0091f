/*
** pt_ideal_parallel.c - the power-coupled parallel HEV of FASTSim's model
** (docs/fastsim.md): engine and motor add their shaft powers at the
** driveline input through an ideal, lossless coupling that matches any
** speeds (FASTSim models no machine speed: its fuel converter and motor
** have efficiencies by output-power fraction only, and its transmission is
** one efficiency).
**
**   engine --\
**             (+) -> driveline (ratio, efficiency) -> wheels
**   motor  --/        ^ store -> bus -> motor
**
** The engine runs on its operating line (with a power-axis fuel map the
** speed does not change its fuel); the motor runs at a fixed speed, half its
** maximum speed, where the envelope written by the importer gives its full
** power. Power balance at the driveline input:
**   P_in = P_engine + P_motor_mech,
** bus (W, > 0 drawn): p_mot_elec + P_acc + p_batt = 0. So the engine can
** charge the store at standstill (P_in = 0), as FASTSim's HEV does.
** Braking: regen through the motor within its envelope, the store's room
** and the brake blending (brakes.h); the friction brakes take the rest.
** Without motor and store it is FASTSim's conventional vehicle: the engine
** drives the accessories through the alternator (alternator_efficiency)
** and the wheels.
*/
#include <math.h>

#include "hevsim/numerics.h"
#include "powertrains/pt_internal.h"

/* The motor's fixed speed (rad/s): half its maximum. */
static double motor_speed(const hev_vehicle *veh)
{
    return 0.5 * veh->motor.max_speed;
}

/* Motor electrical power (W) at mechanical power pm (W) at speed wm. */
static double motor_elec(const hev_vehicle *veh, double pm, double wm)
{
    return hev_motor_drive_power(&veh->motor, pm / wm, wm);
}

/*
** Largest braking mechanical power magnitude (<= pmax, W) whose electrical
** output fed to the bus is at most room (W). The output rises with the
** braking power up to the envelope (power-fraction maps, efficiency > 0), so
** bisection is sound.
*/
static double regen_mech_for_room(const hev_vehicle *veh, double wm, double pmax, double room,
                                  double out_max)
{
    if (room < 0.0)
        room = 0.0;
    if (out_max <= room) /* out_max = -motor_elec(veh, -pmax, wm) */
        return pmax;
    double lo = 0.0, hi = pmax;
    for (int i = 0; i < 60; ++i) {
        double mid = 0.5 * (lo + hi);
        if (-motor_elec(veh, -mid, wm) <= room)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* Largest motoring mechanical power (<= pmax, W) drawing at most draw (W);
** draw_max = motor_elec(veh, pmax, wm). */
static double drive_mech_for_draw(const hev_vehicle *veh, double wm, double pmax, double draw,
                                  double draw_max)
{
    if (draw_max <= draw)
        return pmax;
    if (draw <= 0.0)
        return 0.0;
    double lo = 0.0, hi = pmax;
    for (int i = 0; i < 60; ++i) {
        double mid = 0.5 * (lo + hi);
        if (motor_elec(veh, mid, wm) <= draw)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* Motor limits at this step: largest motoring (*up) and braking (*dn,
** magnitude) mechanical powers, W, within the envelope and the store. */
static void motor_limits(const hev_vehicle *veh, const hev_pt_state *st, double *up, double *dn)
{
    *up = *dn = 0.0;
    if (!veh->has_motor || !veh->has_store)
        return;
    const double p_acc = veh->accessory_power;
    /* the envelope and its electrical powers at the fixed speed: ip_prepare's */
    const double wm = motor_speed(veh);
    *up = drive_mech_for_draw(veh, wm, veh->ip_p_drive, st->p_store_discharge_max - p_acc,
                              veh->ip_e_drive);
    *dn = regen_mech_for_room(veh, wm, veh->ip_p_regen, st->p_store_charge_max + p_acc,
                              veh->ip_e_regen);
}

/*
** The coupling's input speed (rad/s) for a driving (p_pos) or braking power:
** an ideal power coupling gives no force at rest, so when driving it slips
** like a launch device below the shaft speed of LAUNCH_V (its input turns
** at that speed; the slip is booked as transmission loss). Braking uses the
** true speed (regen has faded out there anyway).
*/
#define LAUNCH_V 0.1 /* m/s */
static double coupling_speed(const hev_vehicle *veh, const hev_demand *d, bool p_pos)
{
    const double ws = hev_driveline_shaft_speed(&veh->driveline, d->v);
    const double w0 = hev_driveline_shaft_speed(&veh->driveline, LAUNCH_V);
    return p_pos && ws < w0 ? w0 : ws;
}

/* Input-shaft power (W) the driveline needs for the wheel torque tw at the
** demand's speed. */
static double shaft_power(const hev_vehicle *veh, const hev_demand *d, double tw)
{
    return hev_driveline_shaft_torque(&veh->driveline, tw) * coupling_speed(veh, d, tw > 0.0);
}

/* Wheel force (N) the driveline delivers for an input-shaft power p (W). */
static double force_for_shaft_power(const hev_vehicle *veh, const hev_demand *d, double p)
{
    const double ws = coupling_speed(veh, d, p > 0.0);
    if (!(ws > 0.0))
        return 0.0;
    double tw = hev_driveline_wheel_torque(&veh->driveline, p / ws);
    return hev_driveline_force_from_torque(&veh->driveline, tw);
}

/*
** The wheel demand as input-shaft power and the friction brake force: when
** braking, the shaft absorbs at most absorb (W; motor braking capacity less
** the engine's power) and the blending rule of brakes.h splits the rest.
*/
static double shaft_demand(const hev_vehicle *veh, const hev_demand *d, double absorb,
                           double *f_brake)
{
    const hev_driveline_def *dl = &veh->driveline;
    double tw_dem = hev_driveline_torque_from_force(dl, d->wheel_force);
    *f_brake = 0.0;
    if (d->wheel_force >= 0.0)
        return shaft_power(veh, d, tw_dem);
    const double ws = hev_driveline_shaft_speed(dl, d->v);
    double regen_wheel_max = 0.0;
    if (ws > 0.0 && absorb > 0.0)
        regen_wheel_max = fabs(hev_driveline_wheel_torque(dl, -absorb / ws));
    hev_brake_in bin = {tw_dem, d->v, d->wheel_speed, regen_wheel_max};
    hev_brake_out bout;
    hev_brake_blend(&veh->brakes, &bin, &bout);
    *f_brake = hev_driveline_force_from_torque(dl, -bout.friction_torque);
    return shaft_power(veh, d, bout.regen_torque);
}

/* Sets the motor fields for mechanical power pm (W). */
static void motor_set(const hev_vehicle *veh, double pm, hev_eval *ev)
{
    if (!veh->has_motor)
        return;
    const double wm = motor_speed(veh);
    ev->mot_speed = wm;
    ev->mot_torque = pm / wm;
    ev->p_mot_elec = hev_motor_drive_power(&veh->motor, ev->mot_torque, wm);
    ev->loss.motor = ev->p_mot_elec - ev->mot_torque * wm;
}

/* Runs the engine at brake power p (W) on its operating line. */
static void engine_set(const hev_vehicle *veh, double p, hev_eval *ev)
{
    double we = hev_pt_op_speed(veh, p);
    unsigned f = hev_pt_engine_run(veh, NULL, we, we > 0.0 ? p / we : 0.0, ev);
    if (f & HEV_LOOKUP_INFEASIBLE) {
        ev->flags |= HEV_PT_ENGINE_LIMIT;
        ev->feasible = false;
    }
}

/* The delivered force, its losses and the shortfall for input-shaft power
** p_in (W) and friction brake force f_brake (N). */
static void wheels_set(const hev_vehicle *veh, const hev_demand *d, double p_in, double f_brake,
                       hev_eval *ev)
{
    const hev_driveline_def *dl = &veh->driveline;
    ev->wheel_force = force_for_shaft_power(veh, d, p_in);
    double tw = hev_driveline_torque_from_force(dl, ev->wheel_force);
    ev->loss.final_drive = hev_driveline_loss(dl, tw, d->wheel_speed);
    const double wc = coupling_speed(veh, d, p_in > 0.0);
    const double ws = hev_driveline_shaft_speed(dl, d->v);
    if (p_in > 0.0 && wc > ws) /* launch slip */
        ev->loss.transmission = p_in / wc * (wc - ws);
    ev->brake_force = f_brake;
    ev->loss.friction_brake = f_brake * d->v;
    double miss = d->wheel_force - (ev->wheel_force - f_brake);
    double tol = 1e-9 * (fabs(d->wheel_force) + 1.0);
    if (miss > tol) { /* a traction deficit */
        ev->shortfall_force = miss;
        ev->flags |= HEV_PT_SHORTFALL;
        ev->feasible = false;
    } else if (miss < -tol) { /* more than asked: the friction brakes take it */
        ev->brake_force -= miss;
        ev->loss.friction_brake = ev->brake_force * d->v;
    }
}

/* Engine shaft power the accessories take without a store (alternator). */
static double acc_mech(const hev_vehicle *veh)
{
    return veh->has_store ? 0.0 : veh->accessory_power / veh->alternator_eff;
}

static hev_status ip_eval(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                          double p_engine, hev_eval *ev)
{
    hev_pt_eval_clear(ev);
    const double p_acc = veh->has_store ? veh->accessory_power : 0.0;
    const double p_alt = acc_mech(veh);
    ev->loss.accessory = veh->has_store ? p_acc : p_alt;
    double up, dn;
    motor_limits(veh, st, &up, &dn);
    double pe = 0.0;
    if (p_engine >= 0.0 && veh->has_engine) {
        pe = p_engine;
        if (pe > veh->p_engine_max) {
            pe = veh->p_engine_max;
            ev->flags |= HEV_PT_ENGINE_LIMIT;
            ev->feasible = false;
        }
    } else if (p_engine >= 0.0) {
        ev->flags |= HEV_PT_NO_ENGINE;
    }
    double f_brake;
    double p_in = shaft_demand(veh, d, dn - (pe - p_alt), &f_brake);
    double pm = p_in - (pe - p_alt);
    if (!veh->has_motor) { /* conventional: the engine alone */
        if (pe < p_alt || pm > 1e-9 * (fabs(p_in) + 1.0)) {
            ev->flags |= HEV_PT_ENGINE_LIMIT; /* a shortfall (wheels_set) */
            if (pe < p_alt)
                ev->feasible = false;
        }
        pm = 0.0; /* an excess goes to the friction brakes (wheels_set) */
    } else if (pm > up) { /* the motor cannot add more: a shortfall */
        const bool by_store = up < veh->ip_p_drive;
        pm = up;
        ev->flags |= by_store ? HEV_PT_STORE_LIMIT : HEV_PT_MOTOR_LIMIT;
    } else if (pm < -dn) { /* the motor cannot absorb the engine's surplus */
        double pe_max = p_in + dn + p_alt;
        pe = pe_max > 0.0 ? pe_max : 0.0;
        pm = p_in - (pe - p_alt);
        if (pm < -dn)
            pm = -dn;
        ev->flags |= HEV_PT_STORE_LIMIT | HEV_PT_BUS_IMBALANCE;
        ev->feasible = false;
    }
    if (p_engine >= 0.0 && veh->has_engine)
        engine_set(veh, pe, ev);
    motor_set(veh, pm, ev);
    wheels_set(veh, d, pe - p_alt + pm, f_brake, ev);
    if (!veh->has_store)
        return HEV_OK;
    ev->p_batt = -(ev->p_mot_elec + p_acc);
    if (ev->p_batt < -st->p_store_discharge_max * (1.0 + 1e-12) - 1e-9 ||
        ev->p_batt > st->p_store_charge_max * (1.0 + 1e-12) + 1e-9) {
        ev->flags |= HEV_PT_STORE_LIMIT;
        ev->feasible = false;
    }
    return HEV_OK;
}

static hev_status ip_range(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                           double *pmin, double *pmax)
{
    double up, dn, f_brake;
    motor_limits(veh, st, &up, &dn);
    double p_in = shaft_demand(veh, d, dn, &f_brake);
    double hi = (veh->has_motor ? p_in + dn : fmax(p_in, 0.0)) + acc_mech(veh);
    *pmin = 0.0;
    *pmax = hev_clamp(hi, 0.0, veh->p_engine_max);
    return HEV_OK;
}

/* Engine power that leaves the store idle: the motor then supplies only
** what its electrical side gives the accessories back, i.e. it generates
** P_acc (one pass on its efficiency at that power). */
static double ip_zero_store(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d)
{
    double up, dn, f_brake;
    motor_limits(veh, st, &up, &dn);
    double p_in = shaft_demand(veh, d, dn, &f_brake);
    if (!veh->has_motor) /* braking is friction's: the engine drives the alternator */
        return hev_clamp(fmax(p_in, 0.0) + acc_mech(veh), 0.0, veh->p_engine_max);
    double pm = 0.0;
    if (veh->has_motor && veh->accessory_power > 0.0)
        pm = -veh->ip_regen_for_acc; /* regen_mech_for_room(..., P_acc): ip_prepare's */
    double p = p_in - pm;
    return hev_clamp(p, 0.0, veh->p_engine_max);
}

static hev_status ip_prepare(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_engine || veh->has_motor != veh->has_store)
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "architecture",
                             "an ideal_parallel vehicle needs an engine, and a motor and "
                             "a store (or neither: conventional)");
    if (!veh->has_motor)
        return HEV_OK;
    const double wm = motor_speed(veh);
    if (!(wm > 0.0) || !(hev_motor_max_torque(&veh->motor, wm) > 0.0))
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "motor",
                             "ideal_parallel runs the motor at half its maximum speed, where "
                             "its envelope must give torque");
    /* what every step asks of the motor at its fixed speed, once */
    veh->ip_p_drive = hev_motor_max_torque(&veh->motor, wm) * wm;
    veh->ip_p_regen = hev_motor_max_regen_torque(&veh->motor, wm) * wm;
    veh->ip_e_drive = motor_elec(veh, veh->ip_p_drive, wm);
    veh->ip_e_regen = -motor_elec(veh, -veh->ip_p_regen, wm);
    veh->ip_regen_for_acc = veh->accessory_power > 0.0
                                ? regen_mech_for_room(veh, wm, veh->ip_p_regen,
                                                      veh->accessory_power, veh->ip_e_regen)
                                : 0.0;
    return HEV_OK;
}

const hev_pt_ops hev_pt_ideal_parallel_ops = {HEV_ARCH_IDEAL_PARALLEL, ip_prepare, ip_eval,
                                              ip_range, ip_zero_store, NULL, PT_MEMO_NONE};
