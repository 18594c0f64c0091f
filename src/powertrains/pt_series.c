/*
** pt_series.c - series HEV (the seed's Examples 3.3 and 3.4):
**   engine -> generator -> DC bus <- store ; bus -> traction motor ->
**   final drive -> wheels.
** The engine runs on its operating line (speed from brake power, Fig. 3.10
** idea); the generator absorbs its shaft power within the generator's
** envelope; the traction motor delivers the wheel demand within its
** envelope; the store covers the bus difference within its power limits;
** braking regenerates through the motor (within its envelope and the
** store's charge room), friction brakes take the rest (brakes.h blending).
** Bus balance (W, > 0 drawn): p_mot_elec + p_gen_elec + P_acc + p_batt = 0.
*/
#include <math.h>

#include "hevsim/numerics.h"
#include "powertrains/pt_internal.h"

/* Generator electrical power (W, < 0 generating) for engine load power p;
** fills ev's engine/generator fields when ev != NULL. Returns false when
** the engine map is infeasible there. */
static bool gen_point(const hev_vehicle *veh, double p, hev_pt_memo *memo, hev_eval *ev,
                      double *p_elec)
{
    double we = hev_pt_op_speed(veh, p);
    double wg = veh->gen_ratio * we;
    double tau_g = wg > 0.0 ? -p / wg : 0.0;
    *p_elec = hev_motor_drive_power(&veh->generator, tau_g, wg);
    if (!ev)
        return true;
    double tau_e = we > 0.0 ? p / we : 0.0;
    unsigned f = hev_pt_engine_run(veh, memo, we, tau_e, ev);
    if (f & HEV_LOOKUP_INFEASIBLE)
        return false;
    ev->gen_speed = wg;
    ev->gen_torque = tau_g;
    ev->p_gen_elec = *p_elec;
    ev->loss.generator = *p_elec - tau_g * wg; /* = hev_motor_loss_power (motor.h) */
    return true;
}

/* Largest engine power (<= p) whose generator torque is inside the
** generator's envelope at the operating-line speed. */
static double gen_envelope_power(const hev_vehicle *veh, double p)
{
    double we = hev_pt_op_speed(veh, p);
    double wg = veh->gen_ratio * we;
    if (p <= hev_motor_max_regen_torque(&veh->generator, wg) * wg)
        return p;
    double lo = 0.0, hi = p;
    for (int i = 0; i < 50; ++i) {
        double mid = 0.5 * (lo + hi);
        double w = veh->gen_ratio * hev_pt_op_speed(veh, mid);
        if (mid <= hev_motor_max_regen_torque(&veh->generator, w) * w)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* Largest engine power (<= p) whose generator output is at most pmax (W). */
static double gen_power_for_elec(const hev_vehicle *veh, double p, double pmax)
{
    if (pmax >= p) /* a generator never gives more than its shaft power */
        return p;
    double pe;
    gen_point(veh, p, NULL, NULL, &pe);
    if (-pe <= pmax)
        return p;
    if (pmax <= 0.0)
        return 0.0;
    double lo = 0.0, hi = p;
    for (int i = 0; i < 50; ++i) {
        double mid = 0.5 * (lo + hi);
        gen_point(veh, mid, NULL, NULL, &pe);
        if (-pe <= pmax)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

static hev_status series_eval(const hev_vehicle *veh, const hev_pt_state *st,
                              const hev_demand *d, double p_engine, hev_eval *ev)
{
    hev_pt_eval_clear(ev);
    double p_acc = veh->accessory_power;
    ev->loss.accessory = p_acc;

    /* traction motor first: regen may use the store's whole charge room
    ** (plus what the accessories take) */
    hev_pt_motor_drive(veh, st->memo, d, st->p_store_charge_max + p_acc, ev);

    if (p_engine >= 0.0) {
        double p = p_engine;
        if (p > veh->p_engine_max) {
            p = veh->p_engine_max;
            ev->flags |= HEV_PT_ENGINE_LIMIT;
            ev->feasible = false;
        }
        double pg = gen_envelope_power(veh, p);
        if (pg < p) {
            p = pg;
            ev->flags |= HEV_PT_GEN_LIMIT;
            ev->feasible = false;
        }
        /* what the bus can take from the generator: charge room + loads */
        double room = st->p_store_charge_max + p_acc + ev->p_mot_elec;
        double pr = gen_power_for_elec(veh, p, room);
        if (pr < p) {
            p = pr;
            ev->flags |= HEV_PT_STORE_LIMIT | HEV_PT_BUS_IMBALANCE;
            ev->feasible = false;
        }
        double pe;
        if (!gen_point(veh, p, st->memo, ev, &pe)) {
            ev->feasible = false; /* the operating line never gives this */
            ev->flags |= HEV_PT_ENGINE_LIMIT;
        }
    }

    /* store covers the difference; traction limited by its discharge room */
    double p_draw_max = st->p_store_discharge_max - p_acc - ev->p_gen_elec;
    if (ev->p_mot_elec > p_draw_max)
        hev_pt_motor_limit_draw(veh, d, p_draw_max, ev);
    ev->p_batt = -(ev->p_mot_elec + ev->p_gen_elec + p_acc);
    if (ev->p_batt < -st->p_store_discharge_max * (1.0 + 1e-12) ||
        ev->p_batt > st->p_store_charge_max * (1.0 + 1e-12)) {
        ev->flags |= HEV_PT_STORE_LIMIT;
        ev->feasible = false;
    }
    if (!veh->has_engine && p_engine >= 0.0)
        ev->flags |= HEV_PT_NO_ENGINE;
    return HEV_OK;
}

static hev_status series_range(const hev_vehicle *veh, const hev_pt_state *st,
                               const hev_demand *d, double *pmin, double *pmax)
{
    hev_eval ev;
    hev_pt_eval_clear(&ev);
    hev_pt_motor_drive(veh, st->memo, d, st->p_store_charge_max + veh->accessory_power, &ev);
    double p = gen_envelope_power(veh, veh->p_engine_max);
    double room = st->p_store_charge_max + veh->accessory_power + ev.p_mot_elec;
    *pmin = 0.0;
    *pmax = gen_power_for_elec(veh, p, room);
    return HEV_OK;
}

/* Engine power whose generator output covers motor + accessories (fixed point
** on the generator efficiency). */
static double series_zero_store(const hev_vehicle *veh, const hev_pt_state *st,
                                const hev_demand *d)
{
    hev_eval ev;
    hev_pt_eval_clear(&ev);
    hev_pt_motor_drive(veh, st->memo, d, st->p_store_charge_max + veh->accessory_power, &ev);
    double need = ev.p_mot_elec + veh->accessory_power; /* W the generator must give */
    if (need <= 0.0)
        return 0.0;
    /* one fixed-point pass on the generator efficiency, from a 90 % guess */
    double p = need / 0.9, pe;
    if (p > veh->p_engine_max)
        p = veh->p_engine_max;
    gen_point(veh, p, NULL, NULL, &pe);
    double eta = p > 0.0 ? -pe / p : 0.9;
    if (eta <= 0.05)
        eta = 0.05;
    p = need / eta;
    return p > veh->p_engine_max ? veh->p_engine_max : p;
}

static hev_status series_prepare(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_engine || !veh->has_generator || !veh->has_motor || !veh->has_store)
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "architecture",
                             "a series vehicle needs engine, generator, motor and store");
    if (!(veh->gen_ratio > 0.0) || !(veh->motor_ratio > 0.0))
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "generator_ratio",
                             "generator_ratio and motor_ratio must be > 0");
    return HEV_OK;
}

const hev_pt_ops hev_pt_series_ops = {HEV_ARCH_SERIES, series_prepare, series_eval,
                                      series_range, series_zero_store, NULL,
                                      PT_MEMO_PROPELLING};
