/*
** pt_bev.c - battery-electric vehicle: store -> traction motor -> final
** drive -> wheels; regen through the motor within its envelope and the
** store's charge room, friction brakes the rest. Bus balance (W, > 0
** drawn): p_mot_elec + P_acc + p_batt = 0. p_engine is ignored (no engine;
** a request >= 0 is flagged HEV_PT_NO_ENGINE).
*/
#include "powertrains/pt_internal.h"

static hev_status bev_eval(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                           double p_engine, hev_eval *ev)
{
    hev_pt_eval_clear(ev);
    double p_acc = veh->accessory_power;
    ev->loss.accessory = p_acc;
    /* one evaluation per step: no drive memo to share */
    hev_pt_motor_drive(veh, NULL, d, st->p_store_charge_max + p_acc, ev);
    double p_draw_max = st->p_store_discharge_max - p_acc;
    if (ev->p_mot_elec > p_draw_max)
        hev_pt_motor_limit_draw(veh, d, p_draw_max, ev);
    ev->p_batt = -(ev->p_mot_elec + p_acc);
    if (ev->p_batt < -st->p_store_discharge_max * (1.0 + 1e-12)) {
        ev->flags |= HEV_PT_STORE_LIMIT;
        ev->feasible = false;
    }
    if (p_engine >= 0.0)
        ev->flags |= HEV_PT_NO_ENGINE;
    return HEV_OK;
}

static hev_status bev_prepare(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_motor || !veh->has_store)
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "architecture",
                             "a bev needs motor and store");
    veh->has_engine = false;
    return HEV_OK;
}

const hev_pt_ops hev_pt_bev_ops = {HEV_ARCH_BEV, bev_prepare, bev_eval, NULL, NULL, NULL,
                                   PT_MEMO_NONE};
