/*
** ems_fastsim.c - FASTSim's own HEV control logic as a strategy
** (`--ems fastsim`, docs/fastsim.md), for ideal_parallel vehicles.
**
** Re-derived from NREL/fastsim python/fastsim/simdrive.py (SimDrive
** set_comp_lims, set_hybrid_cont_calcs, set_fc_forced_state,
** set_hybrid_cont_decisions, set_fc_power) and rust/fastsim-core/src/
** vehicle.rs (max_regen_kwh); no code copied. Each step, from the SOC at the
** step's start and the driveline-input power P_in the demand needs:
**  - regen buffer: SOC below which the kinetic energy at the cycle speed,
**    recovered at the motor's peak efficiency x max_regen, still fits below
**    max SOC: soc_rb = max((E soc_max - 1/2 m v^2 eta_peak r_max)/E, soc_min);
**  - acceleration buffer: soc_ab = clamp(((v_b^2 - v^2)/v_b^2) min(share
**    (soc_max - soc_min), E_regen_max/E) + soc_min, soc_min, soc_max), with
**    E_regen_max the kinetic energy at 27 m/s;
**  - electric driving ("can power all electric") when soc > soc_ab, the motor
**    and store can give P_in, the speed is at most mph_fc_on and the
**    electrical demand at most kw_demand_fc_on;
**  - otherwise the motor's share follows the buffers and the pull towards the
**    engine's best-efficiency power (ess_chg/dischg_to_fc_max_eff_perc), and
**    the engine gives the rest, P_e = max(0, P_in - P_motor);
**  - minimum on time: once on, the engine stays on min_fc_time_on, in
**    FASTSim's forced states (braking: motor takes it; idle_fc_kw; best
**    efficiency point).
** Not taken: FASTSim's transient power-rise limits (fc/mc_sec_to_peak_pwr),
** the high-accessory SOC tag (aux moved to the engine below min SOC),
** roadway charging and the H2FC branches (fuel cells import as series).
*/
#include <math.h>
#include <string.h>

#include "hevsim/driveline.h"
#include "hevsim/ems.h"
#include "hevsim/ems_opt.h"
#include "hevsim/motor.h"
#include "hevsim/numerics.h"
#include "hevsim/vehicle.h"

#define FS_V_REGEN_MAX 27.0 /* m/s: vehicle.rs max_regen_kwh */

/* The values of one step FASTSim's rules read. */
typedef struct fs_step {
    double dt, soc, soc_min, soc_max, E; /* E: ess energy, J */
    double p_in, v, accel;               /* driveline input W, cycle end speed m/s */
    double aux, ess_out_max, ess_chg_max;
    double mc_max, mc_out_max, mc_in_max; /* motor mech: rated, now motoring, now braking */
    double fc_max;
} fs_step;

/* Motor electrical power (W) at mechanical power pm, at the fixed speed of
** ideal_parallel (half the maximum). */
static double mc_elec(const hev_vehicle *veh, double pm)
{
    const double wm = 0.5 * veh->motor.max_speed;
    return hev_motor_drive_power(&veh->motor, pm / wm, wm);
}

/* Mechanical power (W) whose electrical power is pe (one efficiency pass). */
static double mc_mech_for_elec(const hev_vehicle *veh, double pe)
{
    if (pe == 0.0)
        return 0.0;
    double e = mc_elec(veh, pe);
    double eff = pe > 0.0 ? (e > 0.0 ? pe / e : 1.0) : (pe != 0.0 ? e / pe : 1.0);
    return pe > 0.0 ? pe * eff : pe / eff;
}

/* Input-shaft power for the demand: propelling from the wheels through the
** driveline; braking as the engine-off evaluation's regenerating motor. */
static double input_power(const hev_vehicle *veh, const hev_pt_state *pst, const hev_demand *d,
                          hev_ems_state *st)
{
    const hev_driveline_def *dl = &veh->driveline;
    if (d->wheel_force >= 0.0) {
        double tw = hev_driveline_torque_from_force(dl, d->wheel_force);
        return hev_driveline_shaft_torque(dl, tw) * hev_driveline_shaft_speed(dl, d->v);
    }
    if (hev_pt_eval(veh, pst, d, -1.0, &st->eval) != HEV_OK)
        return 0.0;
    st->eval_valid = true;
    st->eval_p = -1.0;
    return st->eval.mot_torque * st->eval.mot_speed;
}

static void step_values(const hev_vehicle *veh, const hev_pt_state *pst, const hev_demand *d,
                        hev_ems_state *st, fs_step *s)
{
    memset(s, 0, sizeof *s);
    const hev_ems_fastsim *fp = &veh->ems.fastsim;
    s->dt = d->dt;
    s->soc = pst->soc;
    s->soc_min = veh->soc_min;
    s->soc_max = veh->soc_max;
    s->E = fp->ess_energy > 0.0 ? fp->ess_energy : 1.0;
    s->p_in = input_power(veh, pst, d, st);
    s->v = d->v + 0.5 * d->a * d->dt;
    s->accel = d->a;
    s->aux = veh->accessory_power;
    s->ess_out_max = pst->p_store_discharge_max;
    s->ess_chg_max = pst->p_store_charge_max;
    const double wm = 0.5 * veh->motor.max_speed;
    /* T_max(w) * w at the motor's fixed speed: ideal_parallel's prepare has it */
    s->mc_max = veh->has_motor ? veh->ip_p_drive : hev_motor_max_torque(&veh->motor, wm) * wm;
    double elec_avail = s->ess_out_max - s->aux;
    s->mc_out_max = fp->stop_start ? 0.0
                    : elec_avail > 0.0 ? hev_fmin(s->mc_max, mc_mech_for_elec(veh, elec_avail))
                                       : 0.0;
    s->mc_in_max = hev_fmin(s->mc_max, -mc_mech_for_elec(veh, -s->ess_chg_max));
    if (s->mc_in_max < 0.0)
        s->mc_in_max = 0.0;
    s->fc_max = veh->p_engine_max;
}

/* The buffers: regen and acceleration SOC, and what the store should give
** (> 0) or take between them (FASTSim's ess_accel_regen_dischg_kw). */
static void buffers(const hev_vehicle *veh, const fs_step *s, double *soc_rb, double *soc_ab,
                    double *p_ar, double *p_rb_dis, double *p_rb_chg, double *p_ab_chg,
                    double *p_ab_dis)
{
    const hev_ems_fastsim *fp = &veh->ems.fastsim;
    const double m = veh->body.mass;
    const double e_rg = 0.5 * m * s->v * s->v * fp->mc_peak_eff * fp->max_regen;
    *soc_rb = hev_fmax((s->E * s->soc_max - e_rg) / s->E, s->soc_min);
    *p_rb_dis = hev_fmin(s->ess_out_max, hev_fmax(0.0, (s->soc - *soc_rb) * s->E / s->dt));
    *p_rb_chg = hev_fmin(hev_fmax(0.0, (*soc_rb - s->soc) * s->E / s->dt), s->ess_chg_max);
    const double vb = fp->accel_buffer_speed;
    double ab = s->soc_min;
    if (vb > 0.0) {
        const double e_max = 0.5 * m * FS_V_REGEN_MAX * FS_V_REGEN_MAX;
        double share = hev_fmin(fp->accel_buffer_share * (s->soc_max - s->soc_min), e_max / s->E);
        ab = (vb * vb - s->v * s->v) / (vb * vb) * share + s->soc_min;
    }
    *soc_ab = hev_clamp(hev_fmax(ab, s->soc_min), s->soc_min, s->soc_max);
    *p_ab_chg = hev_fmax(0.0, (*soc_ab - s->soc) * s->E / s->dt);
    *p_ab_dis = hev_fmin(hev_fmax(0.0, (s->soc - *soc_ab) * s->E / s->dt), s->ess_out_max);
    double p;
    if (*soc_rb < *soc_ab)
        p = (s->soc - 0.5 * (*soc_rb + *soc_ab)) * s->E / s->dt;
    else if (s->soc > *soc_rb)
        p = *p_rb_dis;
    else if (s->soc < *soc_ab)
        p = -*p_ab_chg;
    else
        p = 0.0;
    *p_ar = hev_fmax(hev_fmin(p, s->ess_out_max), -s->ess_chg_max);
}

/*
** The store power asked when the engine is on (FASTSim's ess_kw_if_fc_req),
** from the buffers and the pull towards the engine's best-efficiency power.
*/
static double ess_if_engine(const hev_vehicle *veh, const fs_step *s, double soc_rb,
                            double soc_ab, double p_ar, double p_rb_dis, double p_rb_chg,
                            double p_ab_chg, double p_ab_dis)
{
    const hev_ems_fastsim *fp = &veh->ems.fastsim;
    /* the motor's electrical power that would put the engine at its best
    ** point, with FASTSim's signs (simdrive.py mc_elec_in_kw_for_max_fc_eff) */
    const double t_out = s->p_in > 0.0 ? s->p_in * veh->driveline.eff_drive
                                       : s->p_in / veh->driveline.eff_drive;
    const double gap = hev_fmin(fabs(t_out - fp->max_fc_eff), s->mc_max);
    const double mc_e = t_out < fp->max_fc_eff ? -mc_elec(veh, gap) : mc_elec(veh, gap);
    double want = -mc_e;
    want *= want > 0.0 ? fp->dischg_to_fc_max_eff : fp->chg_to_fc_max_eff;
    const double cap = hev_fmin(s->ess_out_max, mc_elec(veh, s->mc_out_max) + s->aux);
    double x;
    if (soc_ab > soc_rb)
        x = hev_fmax(-s->ess_chg_max, p_ar);
    else if (p_rb_dis > 0.0)
        x = hev_fmax(-s->ess_chg_max, hev_fmin(p_ar, hev_fmax(p_rb_dis, want)));
    else if (p_ab_chg > 0.0)
        x = hev_fmax(-s->ess_chg_max, hev_fmax(-p_rb_chg, hev_fmin(-p_ab_chg, want)));
    else if (want > 0.0)
        x = hev_fmax(-s->ess_chg_max, hev_fmin(want, p_ab_dis));
    else
        x = hev_fmax(-s->ess_chg_max, hev_fmax(want, -p_rb_chg));
    return hev_fmin(cap, x);
}

/* The motor's mechanical power when FASTSim's minimum on time holds the
** engine on although the motor alone could drive (its forced states). */
static double forced_motor(const hev_vehicle *veh, const fs_step *s)
{
    const hev_ems_fastsim *fp = &veh->ems.fastsim;
    if (s->p_in < 0.0)
        return s->p_in;
    if (fp->max_fc_eff == s->p_in)
        return 0.0;
    if (fp->idle_fc > s->p_in && s->accel >= 0.0)
        return s->p_in - fp->idle_fc;
    if (fp->max_fc_eff > s->p_in)
        return 0.0;
    return s->p_in - fp->max_fc_eff;
}

static hev_status fastsim_decide(const hev_vehicle *veh, const hev_ems_params *p,
                                 hev_ems_state *st, const hev_pt_state *pst,
                                 const hev_demand *d, double *p_engine)
{
    fs_step s;
    step_values(veh, pst, d, st, &s);
    double soc_rb, soc_ab, p_ar, p_rb_dis, p_rb_chg, p_ab_chg, p_ab_dis;
    buffers(veh, &s, &soc_rb, &soc_ab, &p_ar, &p_rb_dis, &p_rb_chg, &p_ab_chg, &p_ab_dis);
    const double elec_req = s.p_in > 0.0 ? mc_elec(veh, hev_fmin(s.p_in, s.mc_max)) + s.aux : 0.0;
    const bool all_elec = soc_ab < s.soc && s.p_in - 1e-3 <= s.mc_out_max &&
                          elec_req < s.ess_out_max - s.aux && s.v - 1e-9 <= p->v_engine_on &&
                          elec_req <= p->p_on_threshold;
    const double t_prev = st->scratch[0]; /* FASTSim's fc_time_on of the last step */
    const bool forced = t_prev > 0.0 && t_prev < p->t_min_on - s.dt;
    double mc;
    if (forced && all_elec) {
        mc = forced_motor(veh, &s);
    } else if (s.p_in <= 0.0) {
        double regen = -hev_fmin(s.mc_in_max, -s.p_in);
        if (all_elec) {
            mc = regen;
        } else {
            double e = ess_if_engine(veh, &s, soc_rb, soc_ab, p_ar, p_rb_dis, p_rb_chg, p_ab_chg,
                                     p_ab_dis);
            mc = hev_fmin(regen, hev_fmax(-s.fc_max, mc_mech_for_elec(veh, e - s.aux)));
        }
    } else if (all_elec) {
        mc = s.p_in;
    } else {
        double e = ess_if_engine(veh, &s, soc_rb, soc_ab, p_ar, p_rb_dis, p_rb_chg, p_ab_chg,
                                 p_ab_dis);
        double help = hev_fmax(s.p_in - s.fc_max, -s.mc_in_max);
        mc = hev_fmax(help, mc_mech_for_elec(veh, e - s.aux));
    }
    double fc = hev_fmin(s.fc_max, hev_fmax(0.0, s.p_in - mc));
    const bool off = all_elec && !forced && fc == 0.0;
    st->scratch[0] = off ? 0.0 : t_prev + s.dt;
    *p_engine = off ? -1.0 : fc;
    return HEV_OK;
}

static hev_status fastsim_init(const hev_vehicle *veh, const hev_ems_params *p,
                               const hev_ems_context *ctx, hev_ems_state *st, hev_error *err)
{
    (void)p;
    (void)ctx;
    if (!(veh->ems.fastsim.ess_energy > 0.0))
        return hev_error_set(err, HEV_ERR_KEY, veh->path, 0, 0, "ems.fastsim.ess_max_kwh",
                             "the fastsim strategy needs FASTSim's control parameters "
                             "(ems: fastsim:, written by `hevsim import fastsim`)");
    st->scratch[0] = 0.0;
    return HEV_OK;
}

const hev_ems_strategy hev_ems_strategy_fastsim = {
    "fastsim", HEV_EMS_FASTSIM, 1u << HEV_ARCH_IDEAL_PARALLEL,
    "FASTSim's HEV control: electric below mph_fc_on / kw_demand_fc_on above the "
    "acceleration buffer, minimum on time, SOC buffers (docs/fastsim.md)",
    fastsim_init, fastsim_decide, NULL};
