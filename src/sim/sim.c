/*
** sim.c - fixed-step drive-cycle simulation (see sim.h, docs/simulation.md).
**
** One step, in this order (hev_sim_run calls one function per phase):
**   cycle -> driver -> energy management -> powertrain -> engine coolant ->
**   store -> vehicle dynamics -> integration -> recording.
** Both modes share the step mechanics: a target end speed v1 (backward: the
** trace; forward: from the driver's force request through the body
** dynamics) gives the wheel demand at the step's midpoint speed; if the
** powertrain cannot deliver it, v1 is lowered (bisection on the delivered
** force) until it can, so the vehicle falls behind and the trace miss is
** reported. Every energy of the audit is integrated per step from the
** component that produces it.
*/
#include "hevsim/sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/numerics.h"
#include "hevsim/soc_correct.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"
#include "sim/engine_dyn.h"
#include "sim/rotor_dyn.h"
#include "sim/shift_ctl.h"

#define FMAX_N 91      /* max-force table: 0..90 m/s */
#define FMAX_DV 1.0    /* m/s */

enum { S_T, S_VTRACE, S_V, S_FW, S_PENG, S_WENG, S_TENG, S_WMOT, S_TMOT, S_WGEN, S_TGEN,
       S_PBATT, S_IBATT, S_VBATT, S_SOC, S_FUEL, S_FUELCUM, S_BRAKE, S_TSTORE, S_HSTORE,
       S_TCOOL, S_WPUMP, S_WTURB, S_NREAL };

struct hev_sim {
    const hev_vehicle *veh;
    hev_cycle cyc;            /* resampled, owned */
    hev_sim_options opt;      /* opt.limits points at lim */
    hev_limits lim;           /* the resource limits in force (limits.h) */
    const hev_ems_strategy *strategy;
    double soc0;
    int steps;
    double *real[S_NREAL];    /* series arrays, steps + 1 each (one block) */
    int *gear, *mode, *eng_state, *clutch;
    double *block;
    int *iblock;
    double dist_trace;        /* trapezoidal distance of the resampled trace, m */
    double *band_lo, *band_hi;/* EPA band of the resampled trace at each sample, m/s (once) */
    double fmax[FMAX_N];      /* largest tractive force at each speed, N (forward driver;
                                 not computed for a backward sim, which has none) */
    struct pre_step *pre;     /* demand and road-load energies of each trace step (once) */
    hev_pt_step_memo *smemo;  /* backward: each trace step's demand-only evaluations, kept
                                 across runs (powertrain.h); NULL: none */
    hev_store store;          /* working copy */
    hev_ems_state ems;
    dyn_engine dyn;           /* the engine's states (dynamic runs only) */
    dyn_rotor rotor;          /* seed-parallel's motor rotor (dynamic runs only) */
    bool ran;
};

/* What a step on the trace needs that depends on the trace only, computed
** once per sim: a backward step uses it while the vehicle is on the trace;
** a forward step takes the driver's feed-forward reference from it. */
typedef struct pre_step {
    hev_demand d;                 /* hev_demand_from_speeds of v[k] -> v[k+1] */
    double aero, rolling, grade;  /* J, the step's road-load energies (as in the run) */
} pre_step;

hev_sim_options hev_sim_options_default(void)
{
    hev_sim_options o;
    memset(&o, 0, sizeof o);
    o.mode = HEV_SIM_BACKWARD;
    o.dt = 1.0;
    o.ems = NULL;
    o.soc_initial = -1.0;
    o.record = true;
    o.check_audit = true;
    o.engine_start_temp = HEV_SIM_ENGINE_HOT;
    o.limits = NULL;
    o.soc_balance = true;
    return o;
}

/* ---- small helpers ---------------------------------------------------------- */

/* Store limits for the next step into ps; prep keeps them for that step's
** hev_store_step_power_prepared (NULL: not kept). */
static void pt_state_from_store(const hev_vehicle *veh, const hev_store *s, double dt,
                                hev_pt_state *ps, hev_store_prep *prep)
{
    if (veh->has_store) {
        hev_store_prep local;
        if (!prep)
            prep = &local;
        hev_store_prepare(s, dt, prep);
        ps->soc = hev_store_soc(s);
        ps->p_store_charge_max = prep->p_chg_max;
        ps->p_store_discharge_max = prep->p_dis_max;
    } else {
        ps->soc = 0.0;
        ps->p_store_charge_max = 0.0;
        ps->p_store_discharge_max = 0.0;
        ps->v_bus = 0.0;
    }
}

/* Largest tractive force (N) the powertrain gives at speed v with the
** engine at full power (if any) and the store limits in ps. */
static double max_force_at(const hev_vehicle *veh, const hev_pt_state *ps, double v,
                           double grade)
{
    hev_demand d;
    memset(&d, 0, sizeof d);
    d.dt = 1.0;
    d.v = v;
    d.grade = grade; /* the tyres' traction falls with cos(grade) */
    d.wheel_speed = hev_driveline_wheel_speed(&veh->driveline, v);
    d.wheel_force = 1e7;
    d.wheel_torque = hev_driveline_torque_from_force(&veh->driveline, d.wheel_force);
    hev_eval ev;
    double pe = veh->has_engine ? veh->p_engine_max : -1.0;
    if (hev_pt_eval(veh, ps, &d, pe, &ev) != HEV_OK)
        return 0.0;
    double f = ev.wheel_force - ev.brake_force;
    return f > 0.0 ? f : 0.0;
}

/* Midpoint speed of a step under a constant net drive force f (N, before road
** load) from v0: m_eff*2*(vm - v0)/dt = f - F_road(vm), road load
** A + B*vm + C*vm^2 (A: rolling at crr + grade, B: crr_speed, C: aero).
** Returns the end speed v1 = 2*vm - v0 (may be < 0: caller stops at 0). */
static double end_speed_for_force(const hev_vehicle *veh, double m, double v0, double f,
                                  double grade, double dt)
{
    const hev_body_def *b = &veh->body;
    double mg = b->mass * HEV_G0;
    const double cg = hev_grade_cos(grade), sg = hev_grade_sin(grade);
    double A = mg * (b->crr * cg + sg);
    double B = mg * b->crr_speed * cg;
    double C = 0.5 * b->air_density * b->cd * b->frontal_area;
    double k = 2.0 * m / dt;
    double rhs = k * v0 + f - A;
    double qb = B + k;
    double vm;
    if (C > 0.0) {
        double disc = qb * qb + 4.0 * C * rhs;
        vm = disc >= 0.0 ? 2.0 * rhs / (qb + sqrt(disc)) : -1.0;
    } else {
        vm = rhs / qb;
    }
    return 2.0 * vm - v0;
}

static double fmax_lookup(const hev_sim *sim, double v)
{
    double x = v / FMAX_DV;
    if (x <= 0.0)
        return sim->fmax[0];
    int i = (int)x;
    if (i >= FMAX_N - 1)
        return sim->fmax[FMAX_N - 1];
    double f = x - i;
    return sim->fmax[i] + f * (sim->fmax[i + 1] - sim->fmax[i]);
}

/* Road-load energies (J) of a step at midpoint speed vm on grade. */
static void road_energies(const hev_body_def *body, double vm, double grade, double dt,
                          double *aero, double *rolling, double *grade_j)
{
    *aero = hev_body_aero_force(body, vm) * vm * dt;
    *rolling = vm > 0.0 ? hev_body_rolling_force(body, vm, grade) * vm * dt : 0.0;
    *grade_j = hev_body_grade_force(body, grade) * vm * dt;
}

/* ---- create / free ----------------------------------------------------------- */

/* Options and strategy: dt, start temperature, the strategy by name or the
** vehicle's own, and that it supports the architecture. */
static hev_status create_check_options(const hev_vehicle *veh, const hev_sim_options *opt,
                                       const hev_ems_strategy **strat, hev_error *err)
{
    if (opt->mode != HEV_SIM_BACKWARD && opt->mode != HEV_SIM_FORWARD &&
        opt->mode != HEV_SIM_DYNAMIC)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "mode", "unknown simulation mode %d",
                             (int)opt->mode);
    if (!(opt->dt > 0.0) || !isfinite(opt->dt) || opt->dt > 10.0)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "dt",
                             "step must be in (0, 10] s, got %g s", opt->dt);
    if (!isfinite(opt->engine_start_temp) || opt->engine_start_temp > 1000.0)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "engine_start_temp",
                             "engine start temperature must be <= 1000 K (<= 0: hot), got %g",
                             opt->engine_start_temp);
    *strat = opt->ems ? hev_ems_find(opt->ems) : hev_ems_by_kind(veh->ems.kind);
    if (!*strat) {
        char list[512] = "";
        size_t n = 0;
        for (int i = 0; hev_ems_at(i) && n < sizeof list - 40; ++i) {
            int w = snprintf(list + n, sizeof list - n, "%s%s", i ? ", " : "", hev_ems_at(i)->name);
            if (w > 0)
                n += (size_t)w;
        }
        return hev_error_set(err, HEV_ERR_NOT_FOUND, NULL, 0, 0, "ems",
                             "unknown energy management '%s' (known: %s)",
                             opt->ems ? opt->ems : hev_ems_kind_name(veh->ems.kind), list);
    }
    if (!((*strat)->archs & (1u << (unsigned)veh->arch)))
        return hev_error_set(err, HEV_ERR_MODE, NULL, 0, 0, "ems",
                             "energy management '%s' does not support a %s vehicle",
                             (*strat)->name, hev_arch_name(veh->arch));
    return HEV_OK;
}

/* Bytes a sim of `steps` steps allocates (series, band, gear/mode, the
** resampled trace, the steps' demands, the object): what create allocates,
** in double so that a huge request cannot wrap. */
static double sim_bytes(double steps)
{
    const double per_sample = (S_NREAL + 2) * sizeof(double) + 4 * sizeof(int) +
                              3 * sizeof(double); /* + t, v, grade of the trace */
    return (steps + 1.0) * per_sample + steps * (double)sizeof(pre_step) +
           (double)sizeof(hev_sim);
}

double hev_sim_memory_bytes(const hev_cycle *cycle, double dt)
{
    const double steps = hev_cycle_resample_steps(cycle, dt);
    return steps >= 1.0 ? sim_bytes(steps) : 0.0;
}

/*
** The run's size against the limits (limits.h), before anything is
** allocated: the step count of the resampled cycle, computed in double
** (hev_cycle_resample_steps) and checked before it becomes an int, then the
** memory of its arrays. *lim gets the limits in force (opt->limits, or the
** environment's).
*/
static hev_status create_check_resources(const hev_cycle *cycle, const hev_sim_options *opt,
                                         hev_limits *lim, hev_error *err)
{
    hev_status s = opt->limits ? (*lim = *opt->limits, hev_limits_validate(lim, err))
                               : hev_limits_from_env(lim, err);
    if (s != HEV_OK)
        return s;
    const double span = cycle->t[cycle->n - 1] - cycle->t[0];
    const double steps = hev_cycle_resample_steps(cycle, opt->dt);
    if (!(steps >= 1.0))
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "dt",
                             "step of %g s is longer than the cycle's span of %g s", opt->dt,
                             span);
    if (!(steps <= (double)lim->max_steps))
        return hev_error_set(err, HEV_ERR_RESOURCE, NULL, 0, 0, "dt",
                             "the run needs %.15g steps (cycle of %g s at dt = %g s), which "
                             "exceeds the limit of %lld steps (%s raises it)",
                             steps, span, opt->dt, lim->max_steps, HEV_LIMITS_ENV_STEPS);
    const double bytes = sim_bytes(steps);
    if (!(bytes <= (double)lim->max_memory_bytes))
        return hev_error_set(err, HEV_ERR_RESOURCE, NULL, 0, 0, "dt",
                             "the run's arrays need %.15g MiB (%.15g steps), which exceeds the "
                             "limit of %lld MiB (%s raises it)",
                             ceil(bytes / 1048576.0), steps,
                             lim->max_memory_bytes / 1048576LL, HEV_LIMITS_ENV_MEMORY_MB);
    return HEV_OK;
}

/* The sim's arrays: the resampled trace, one block for the series and the
** EPA band, one for gear and mode, the steps' demands. */
static hev_status create_alloc(hev_sim *sim, const hev_cycle *cycle, hev_error *err)
{
    const double dt = sim->opt.dt;
    hev_status s = hev_cycle_resample(cycle, dt, &sim->cyc);
    if (s != HEV_OK)
        return hev_error_set(err, s, NULL, 0, 0, "cycle",
                             s == HEV_ERR_NOMEM ? "out of memory for the resampled cycle "
                                                  "(%.0f steps)"
                                                : "cannot resample the cycle to %.0f steps",
                             hev_cycle_resample_steps(cycle, dt));
    snprintf(sim->cyc.name, sizeof sim->cyc.name, "%s", cycle->name);
    sim->steps = sim->cyc.n - 1;
    size_t n = (size_t)sim->cyc.n;
    sim->block = calloc(n * (S_NREAL + 2), sizeof(double));
    sim->iblock = calloc(n * 4, sizeof(int));
    sim->pre = malloc((size_t)sim->steps * sizeof *sim->pre);
    if (!sim->block || !sim->iblock || !sim->pre)
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, "cycle",
                             "out of memory for the run's series (%zu samples, %.0f MiB)", n,
                             ceil(sim_bytes((double)sim->steps) / 1048576.0));
    for (int i = 0; i < S_NREAL; ++i)
        sim->real[i] = sim->block + (size_t)i * n;
    sim->gear = sim->iblock;
    sim->mode = sim->iblock + n;
    sim->eng_state = sim->iblock + 2 * n;
    sim->clutch = sim->iblock + 3 * n;
    sim->band_lo = sim->block + (size_t)S_NREAL * n;
    sim->band_hi = sim->band_lo + n;
    return HEV_OK;
}

/*
** The step memo of a backward run (powertrain.h, hev_pt_step_memo): for the
** architectures whose zero-store estimate and engine-off point depend on the
** demand alone, one slot per trace step, so that a sim's later runs (a
** balance's, from other initial SOCs) reuse them. Optional: results are the
** same without it, so it is left out when it would not fit in the memory
** limit beside the run's arrays, or cannot be allocated.
*/
static void step_memo_alloc(hev_sim *sim)
{
    if (sim->opt.mode != HEV_SIM_BACKWARD || !hev_pt_uses_step_memo(sim->veh))
        return;
    const double bytes = (double)sim->steps * (double)sizeof(hev_pt_step_memo);
    if (sim_bytes((double)sim->steps) + bytes <= (double)sim->lim.max_memory_bytes)
        sim->smemo = calloc((size_t)sim->steps, sizeof *sim->smemo);
}

void hev_sim_forget(hev_sim *sim)
{
    if (sim && sim->smemo)
        memset(sim->smemo, 0, (size_t)sim->steps * sizeof *sim->smemo);
}

/* The forward driver's force scale (phase_driver): the powertrain's
** envelope at the initial state, per speed. A backward run has no driver. */
static void driver_force_scale(hev_sim *sim)
{
    const hev_vehicle *veh = sim->veh;
    hev_store st0 = veh->store;
    hev_pt_state ps;
    memset(&ps, 0, sizeof ps);
    pt_state_from_store(veh, &st0, sim->opt.dt, &ps, NULL);
    ps.gear = 1;
    for (int i = 0; i < FMAX_N; ++i)
        sim->fmax[i] = max_force_at(veh, &ps, i * FMAX_DV, 0.0);
}

hev_status hev_sim_create(const hev_vehicle *veh, const hev_cycle *cycle,
                          const hev_sim_options *opt_in, hev_sim **out, hev_error *err)
{
    hev_error_clear(err);
    *out = NULL;
    hev_sim_options opt = opt_in ? *opt_in : hev_sim_options_default();
    if (!veh || !cycle || cycle->n < 2)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL, "no vehicle or cycle");
    const hev_ems_strategy *strat = NULL;
    hev_limits lim;
    hev_status s = create_check_options(veh, &opt, &strat, err);
    if (s != HEV_OK || (s = create_check_resources(cycle, &opt, &lim, err)) != HEV_OK)
        return s;
    hev_sim *sim = calloc(1, sizeof *sim);
    if (!sim)
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL,
                             "out of memory for the simulation (%zu bytes)", sizeof *sim);
    sim->veh = veh;
    sim->opt = opt;
    sim->lim = lim;
    sim->opt.limits = &sim->lim; /* the limits in force, owned by the sim */
    sim->strategy = strat;
    sim->soc0 = opt.soc_initial >= 0.0 ? opt.soc_initial : veh->soc_initial;
    if ((s = create_alloc(sim, cycle, err)) != HEV_OK) {
        hev_sim_free(sim);
        return s;
    }
    const size_t n = (size_t)sim->cyc.n;
    hev_cycle_summary cs;
    sim->dist_trace = hev_cycle_stats(&sim->cyc, &cs) == HEV_OK ? cs.distance_m : 0.0;
    /* the EPA band (cycle.h helper) depends on the trace only: once per sim,
    ** on the trace as given (its breakpoints are the extremes of the
    ** piecewise-linear speed over any window; the resampled one would scan
    ** ~2 s / dt samples for each sample) */
    hev_cycle_epa_band_series(cycle, sim->cyc.t[0], opt.dt, n, sim->band_lo, sim->band_hi);
    { /* backward: the steps' demands; forward: the driver's feed-forward reference */
        const hev_cycle *c = &sim->cyc;
        for (int k = 0; k < sim->steps; ++k) {
            pre_step *q = &sim->pre[k];
            const double grade = 0.5 * (c->grade[k] + c->grade[k + 1]);
            hev_demand_from_speeds(veh, c->t[0] + k * opt.dt, opt.dt, c->v[k], c->v[k + 1],
                                   grade, &q->d);
            road_energies(&veh->body, q->d.v, grade, opt.dt, &q->aero, &q->rolling, &q->grade);
        }
    }
    step_memo_alloc(sim);
    sim->store = veh->store; /* working copy: definition once, state reset per run */
    if (opt.mode != HEV_SIM_BACKWARD)
        driver_force_scale(sim);
    *out = sim;
    return HEV_OK;
}

void hev_sim_free(hev_sim *sim)
{
    if (!sim)
        return;
    hev_ems_release(&sim->ems);
    hev_cycle_free(&sim->cyc);
    free(sim->block);
    free(sim->iblock);
    free(sim->pre);
    free(sim->smemo);
    free(sim);
}

double hev_sim_get_soc_initial(const hev_sim *sim)
{
    return sim->soc0;
}

hev_status hev_sim_set_soc_initial(hev_sim *sim, double soc)
{
    if (!sim || !(soc >= 0.0 && soc <= 1.0))
        return HEV_ERR_ARG;
    sim->soc0 = soc;
    return HEV_OK;
}

int hev_sim_steps(const hev_sim *sim) { return sim ? sim->steps : 0; }
const hev_cycle *hev_sim_cycle(const hev_sim *sim) { return sim ? &sim->cyc : NULL; }

hev_sim_series hev_sim_get_series(const hev_sim *sim)
{
    hev_sim_series r;
    memset(&r, 0, sizeof r);
    if (!sim || !sim->ran)
        return r;
    r.n = sim->cyc.n;
    r.t = sim->real[S_T];
    r.v_trace = sim->real[S_VTRACE];
    r.v = sim->real[S_V];
    r.wheel_force = sim->real[S_FW];
    r.p_engine = sim->real[S_PENG];
    r.eng_speed = sim->real[S_WENG];
    r.eng_torque = sim->real[S_TENG];
    r.mot_speed = sim->real[S_WMOT];
    r.mot_torque = sim->real[S_TMOT];
    r.gen_speed = sim->real[S_WGEN];
    r.gen_torque = sim->real[S_TGEN];
    r.p_batt = sim->real[S_PBATT];
    r.i_batt = sim->real[S_IBATT];
    r.v_batt = sim->real[S_VBATT];
    r.soc = sim->real[S_SOC];
    r.fuel_g_s = sim->real[S_FUEL];
    r.fuel_cum_l = sim->real[S_FUELCUM];
    r.brake_force = sim->real[S_BRAKE];
    r.store_temp = sim->real[S_TSTORE];
    r.store_heat = sim->real[S_HSTORE];
    r.eng_temp = sim->real[S_TCOOL];
    r.pump_speed = sim->real[S_WPUMP];
    r.turbine_speed = sim->real[S_WTURB];
    r.engine_state = sim->eng_state;
    r.clutch = sim->clutch;
    r.gear = sim->gear;
    r.mode = sim->mode;
    return r;
}

/* ---- the run ------------------------------------------------------------------ */

/* What a step's evaluation needs besides its demand: the vehicle, the
** powertrain state, the step's start time, length, start speed, grade and
** the energy manager's engine power. */
typedef struct step_ctx {
    const hev_vehicle *veh;
    const hev_pt_state *ps;
    double t, dt, v0, grade, p_eng;
    double m;               /* kg, the step's equivalent mass (hev_pt_rotating_mass) */
} step_ctx;

/*
** The step split in two quasi-static points, the moving one (mv, for the
** fraction w of the step) and the standing one (rest, for the remainder):
** every power (fuel, emissions, store, engine, machines, forces, losses) is
** the time average, so each point's own balance carries over to the step.
** Speeds, torques, gear and mode stay the moving point's.
*/
static void eval_mix_rest(hev_eval *mv, const hev_eval *rest, double w)
{
    const double u = 1.0 - w;
#define MIX(f) (mv->f = w * mv->f + u * rest->f)
    MIX(fuel_kg_s);
    MIX(p_fuel);
    for (int i = 0; i < HEV_SPECIES_COUNT; ++i)
        MIX(emis_g_s[i]);
    MIX(co2_g_s);
    MIX(p_batt);
    MIX(p_engine);
    MIX(p_gen_elec);
    MIX(p_mot_elec);
    MIX(wheel_force);
    MIX(brake_force);
    MIX(loss.engine);
    MIX(loss.generator);
    MIX(loss.motor);
    MIX(loss.transmission);
    MIX(loss.converter);
    MIX(loss.final_drive);
    MIX(loss.friction_brake);
    MIX(loss.accessory);
#undef MIX
    mv->engine_on = mv->engine_on || rest->engine_on;
    mv->flags |= rest->flags;
    mv->feasible = mv->feasible && rest->feasible;
}

/*
** The end of a step that fell behind its target (docs/simulation.md, "The
** step"): the powertrain delivered the net force f = wheel - brake at the
** midpoint speed vm of the point it was evaluated at, so the body's energy
** equation gives the end speed:
**   1/2 m v1^2 = 1/2 m v0^2 + f vm dt - E_road(vm, dt).
** The kinetic energy of the state is then exactly what the delivered force
** and the road loads leave (no tolerance of the powertrain's "met" test, no
** demand the powertrain did not deliver, enters the audit). When that energy
** would be negative the vehicle stops within the step, at
**   tau = dt * 1/2 m v0^2 / (E_road - f vm dt)  (< dt),
** moving at vm with the force f until then and standing, held by the
** brakes, for the rest: the step is the time average of the moving point
** and the powertrain at rest (same engine power). It never rolls back.
*/
static hev_status settle_behind(const step_ctx *c, hev_demand *d, hev_eval *ev, double *v1,
                                double *t_move)
{
    const hev_vehicle *veh = c->veh;
    const double m = c->m, vm = d->v, dt = c->dt;
    const double f = ev->wheel_force - ev->brake_force;
    double ea, er, eg;
    road_energies(&veh->body, vm, c->grade, dt, &ea, &er, &eg);
    const double e_road = ea + er + eg;
    const double ek0 = 0.5 * m * c->v0 * c->v0;
    const double ek1 = ek0 + f * vm * dt - e_road;
    *t_move = dt;
    if (ek1 >= 0.0) {
        *v1 = sqrt(2.0 * ek1 / m);
        return HEV_OK;
    }
    *v1 = 0.0;
    const double tau = dt * ek0 / (e_road - f * vm * dt);
    hev_demand dr;
    hev_eval rest;
    hev_demand_from_speeds(veh, c->t, dt, 0.0, 0.0, c->grade, &dr);
    hev_status s = hev_pt_eval(veh, c->ps, &dr, c->p_eng, &rest);
    if (s != HEV_OK)
        return s;
    if (!(tau > 0.0)) { /* did not move at all: the whole step at rest */
        *t_move = 0.0;
        *d = dr;
        *ev = rest;
        ev->flags |= HEV_PT_SHORTFALL;
        return HEV_OK;
    }
    *t_move = tau;
    eval_mix_rest(ev, &rest, tau / dt);
    /* the demand of the moving part: the force it had, over tau */
    d->a = -c->v0 / tau;
    d->wheel_force = f;
    d->wheel_torque = hev_driveline_torque_from_force(&veh->driveline, f);
    return HEV_OK;
}

/*
** eval_step's search for the highest target the powertrain meets, in the
** bracket (good, bad) (met, short). The force the powertrain delivers at a
** short target hardly depends on the target within a step (only through
** the midpoint speed), so a line through the last two short points' forces
** predicts it, and the end speed that force gives (end_speed_for_force, a
** closed form) is the boundary to second order in the short points'
** distances from it: try a quarter of the tolerance below it; when that is
** met, probe three quarters above it, which closes the bracket. A probe met
** too says the short points are still too far for the line: the next trial
** is an eighth of the bracket above the met end, a short point near the
** boundary (halving the bracket, as before, only halved that distance and
** the line's error with it: 30 trials a step in the seed-parallel car's
** starts on the move). A line that puts the boundary at the met end is
** stuck (the powertrain meets a little more than its full-load force, by its
** own tolerance on "met"): probes step up from the met end, four times
** higher each time, and once one overshoots, bisection closes that small
** bracket. A line beyond the short end, or far below the met end, is a
** bisection. Whatever the trial, the bracket stays (met, short), and the
** search ends when it is within the tolerance, as before; usually four to
** eight evaluations.
*/
typedef struct shortfall_search {
    double good, bad;     /* m/s, the bracket */
    double f_bad, v_prev; /* N, the force delivered at bad; m/s, the short point before */
    double f_prev;        /* N, the force delivered there */
    bool have_prev;       /* a second short point is known */
    int last;             /* the last trial: 0 bisection, near point or short, 1 model met,
                             2 probe, 3 probe met */
    bool stuck;           /* the line put the boundary at the met end: probes step up */
    bool grown;           /* the last probe stepped up from a met one */
    bool bisect;          /* a step up overshot: bisection to the end */
    double up;            /* m/s, the last probe's height above the met end */
} shortfall_search;

static double shortfall_trial(const step_ctx *c, shortfall_search *q, double tol)
{
    const double mid = 0.5 * (q->good + q->bad);
    if (q->bisect)
        return mid;
    if (q->last == 1 || (q->last == 3 && q->stuck)) {
        /* just above the model's met point, or a probe that was met too while
        ** the line is stuck (the powertrain's own tolerance on "met" lets it
        ** meet a little more than its full-load force): four times higher */
        q->grown = q->last == 3;
        q->up = q->grown ? 4.0 * q->up : 0.75 * tol;
        q->last = 2;
        const double v = q->good + q->up;
        return v < q->bad ? v : mid;
    }
    if (q->last == 3) { /* the probe was met too: a short point near the boundary */
        q->last = 0;
        return q->good + 0.125 * (q->bad - q->good);
    }
    const double slope = q->have_prev ? (q->f_bad - q->f_prev) / (q->bad - q->v_prev) : 0.0;
    double v = q->bad;
    for (int i = 0; i < 4; ++i)
        v = end_speed_for_force(c->veh, c->m, c->v0, q->f_bad + slope * (v - q->bad), c->grade,
                                c->dt);
    if (v <= q->good + tol && v >= q->good - 0.125 * (q->bad - q->good)) {
        /* the line puts the boundary at the met end (within the tolerance
        ** above it, or a little below: far below, or no end speed at all, it
        ** is no guide and the trial is a bisection) */
        q->stuck = true;
        q->grown = false;
        q->up = 0.75 * tol;
        q->last = 2;
        return q->good + q->up;
    }
    v -= 0.25 * tol;
    if (!(v > q->good && v < q->bad))
        return mid;
    q->last = 1;
    return v;
}

/* Books the trial v's evaluation in the search. */
static void shortfall_update(shortfall_search *q, double v, const hev_eval *em)
{
    if (em->flags & HEV_PT_SHORTFALL) {
        q->v_prev = q->bad;
        q->f_prev = q->f_bad;
        q->have_prev = true;
        q->bad = v;
        q->f_bad = em->wheel_force - em->brake_force;
        if (q->last == 2 && q->grown)
            q->bisect = true; /* the bracket is now a few probes wide: the line is no help */
        q->last = 0; /* a model step next (a short probe closed the bracket) */
    } else {
        q->good = v;
        if (q->last == 2)
            q->last = 3; /* the probe was met too: a near point (or, stuck, a higher probe) */
    }
}

/*
** Evaluates the powertrain for the step v0 -> v1; on a shortfall lowers v1
** (or raises it, for unmet braking) by bisection until the demand is met,
** then settles the end speed on the force actually delivered
** (settle_behind). *behind: the step fell short of its target; *t_move: the
** time the vehicle moved (dt unless it stopped within the step).
*/
static hev_status eval_step(const step_ctx *c, double *v1, hev_demand *d,
                            const hev_ems_state *ems, hev_eval *ev, bool *behind,
                            double *t_move)
{
    const hev_vehicle *veh = c->veh;
    const double t = c->t, dt = c->dt, v0 = c->v0, grade = c->grade;
    *behind = false;
    *t_move = dt;
    /* d holds the demand of v0 -> *v1 already (computed for the EMS); the
    ** EMS may have evaluated exactly this point (same ps, d, p_eng) */
    hev_status s = HEV_OK;
    if (ems->eval_valid && ems->eval_p == c->p_eng)
        *ev = ems->eval;
    else
        s = hev_pt_eval(veh, c->ps, d, c->p_eng, ev);
    if (s != HEV_OK || !(ev->flags & HEV_PT_SHORTFALL))
        return s;
    *behind = true;
    /* coasting end speed: zero drive force; deliverable unless the store
    ** cannot even feed the accessories, or the vehicle would stop (and roll
    ** back) within the step: then the coast point at rest (v1 = 0) still
    ** asks for a positive force (settle_behind stops it within the step) */
    double vc = end_speed_for_force(veh, c->m, v0, 0.0, grade, dt);
    if (vc < 0.0)
        vc = 0.0;
    double bad = *v1, good = vc;
    hev_demand dg;
    hev_eval eg;
    hev_demand_from_speeds_m(veh, c->m, t, dt, v0, good, grade, &dg);
    if ((s = hev_pt_eval(veh, c->ps, &dg, c->p_eng, &eg)) != HEV_OK)
        return s;
    /* unless nothing can be delivered (then the coast point is kept), the
    ** highest target the powertrain meets, between it and the coast point */
    shortfall_search q = {.good = good, .bad = bad, .f_bad = ev->wheel_force - ev->brake_force};
    for (int i = 0; !(eg.flags & HEV_PT_SHORTFALL) && i < 80; ++i) {
        const double tol = 1e-12 * (1.0 + fabs(q.good));
        if (!(fabs(q.bad - q.good) > tol))
            break;
        const double mid = shortfall_trial(c, &q, tol);
        hev_demand dm;
        hev_eval em;
        hev_demand_from_speeds_m(veh, c->m, t, dt, v0, mid, grade, &dm);
        if ((s = hev_pt_eval(veh, c->ps, &dm, c->p_eng, &em)) != HEV_OK)
            return s;
        shortfall_update(&q, mid, &em);
        if (!(em.flags & HEV_PT_SHORTFALL)) {
            dg = dm;
            eg = em;
        }
    }
    *d = dg;
    *ev = eg;
    ev->flags |= HEV_PT_SHORTFALL; /* the step fell short of its target */
    return settle_behind(c, d, ev, v1, t_move);
}

/*
** What a run carries from one step to the next: the powertrain's view of the
** state, the store's limits for the step ahead, the driver, the engine
** coolant and the running totals the results and the audit are made of.
*/
typedef struct run_state {
    hev_pt_state ps;
    hev_pt_memo memo;       /* envelope look-ups shared by a step's evaluations (powertrain.h) */
    hev_pt_drive_memo drive;/* the traction motor's point, shared the same way (memo.drive) */
    hev_engine_rates_memo rates; /* dynamic: the engine's last fuel query, which its speed
                                    state asks again when the speed holds (memo.rates) */
    hev_store_prep prep;    /* the store's limits for the step ahead, reused by its step */
    hev_driver_state drv;
    hev_driver_def drv_def; /* the vehicle's driver without its own feed-forward */
    double f_brake_max;     /* N, friction brakes at the tyres */
    double v;               /* m/s, vehicle speed at the step's start */
    double t_hot, t_cool;   /* K, engine thermostat and coolant temperatures */
    double cold_extra_kg;   /* kg, fuel burnt above the hot maps' rate */
    bool was_on;            /* engine on in the previous step */
    /* accumulators (J, kg, g, s, m) */
    hev_audit A;
    double fuel_kg, co2, emis[HEV_SPECIES_COUNT], dist;
    double e_term, regen, soc_init, soc_min, soc_max;
    double e_eng_shaft, e_gen_in, e_gen_out, e_chg_term, e_chg_stored;
    double pdem_min, pdem_max; /* W, bus demand (motor + accessories) */
    double peng_min, peng_max; /* W, engine brake power while on */
    int starts;
    double st_max, i_min, i_max, u_min, u_max;
    int shifts;             /* gear changes */
    shift_ctl sc;           /* the transmission controller (stepped gearboxes) */
} run_state;

/* One step's working values, handed from phase to phase. */
typedef struct step_vals {
    int k;
    double t;                /* s, the step's start: t0 + k*dt */
    double vr0, vr1, grade;  /* trace speeds at both ends (m/s), mean grade (rad) */
    double v1;               /* m/s, the end speed the step aims at, then reaches */
    bool behind;             /* the step fell short of its target (eval_step) */
    double t_move;           /* s, the time the vehicle moved: dt unless it stopped within */
    double acc_shed;         /* W, accessory load the store could not feed (shed_accessories) */
    const pre_step *pre;     /* the trace's precomputed step while on the trace, else NULL */
    const pre_step *trace;   /* the same for its road loads, which the step's mass (pre NULL
                                when the gear adds rotating mass) does not change */
    hev_demand d;
    double p_eng;            /* W, the energy manager's engine power (< 0: its own choice) */
    double p_eng_ems;        /* W, the same as the engine's states passed it (phase_ems) */
    bool want_on;            /* the energy manager wants the engine running (dynamic) */
    double m;                /* kg, the step's equivalent mass: m_eff + the geared rotating parts */
    hev_eval ev;
    hev_store_out so;
    dyn_engine_book dyn;     /* the engine's states' energies (dynamic runs) */
    bool crank_waits;        /* a crank waits for the motor's rotor (dynamic seed-parallel) */
    double rotor_j;          /* J, the rotor's kinetic energy change the simulation books
                                (rotor_dyn.h) */
} step_vals;

/* ---- the run's start --------------------------------------------------------- */

/*
** Initial state: the store at the run's initial SOC (its definition was
** copied at create: the vehicle does not change while the sim exists,
** sim.h), the strategy, the driver, the powertrain state, the engine coolant
** and sample 0 of the series.
*/
static hev_status run_begin(hev_sim *sim, run_state *rs, hev_results *res, hev_error *err)
{
    const hev_vehicle *veh = sim->veh;
    const double dt = sim->opt.dt;
    const hev_cycle *cyc = &sim->cyc;
    memset(res, 0, sizeof *res);
    memset(rs, 0, sizeof *rs);
    res->dt = dt;
    res->steps = sim->steps;
    res->store_depleted_s = -1.0;
    sim->store.state = veh->store.state;
    if (veh->has_store) {
        if (sim->store.kind == HEV_STORE_BATTERY)
            sim->store.state.battery = hev_battery_state_init(sim->soc0, veh->temperature);
        else
            sim->store.state.ultracap =
                hev_ultracap_state_at_soc(&sim->store.def.ultracap, sim->soc0, veh->temperature);
    }
    hev_ems_release(&sim->ems);
    hev_ems_context ctx = {cyc, dt, sim->soc0, sim->opt.mode != HEV_SIM_BACKWARD};
    hev_status s = hev_ems_init_limited(sim->strategy, veh, &veh->ems, &ctx, &sim->lim,
                                        sim_bytes((double)sim->steps), &sim->ems, err);
    if (s != HEV_OK)
        return s;
    hev_driver_reset(&rs->drv);
    /* the driver gets a model-based feed-forward (road load + inertia of the
    ** trace over the powertrain's maximum force, phase_driver), which already
    ** holds the trace acceleration: its own kff term would count it twice */
    rs->drv_def = veh->driver;
    rs->drv_def.kff = 0.0;
    hev_pt_memo_clear(&rs->memo);
    rs->memo.drive = &rs->drive; /* (empty: rs was zeroed) */
    rs->ps.memo = &rs->memo;
    pt_state_from_store(veh, &sim->store, dt, &rs->ps, &rs->prep);
    rs->ps.v_bus = veh->has_store ? hev_store_voltage(&sim->store) : 0.0;
    rs->ps.gear = 1;
    rs->soc_init = veh->has_store ? hev_store_soc(&sim->store) : 0.0;
    rs->v = cyc->v[0];
    /* engine coolant (cold start, docs/simulation.md): below the hot
    ** temperature the coolant follows the engine's warm-up model and the fuel
    ** and emission rates of the (hot-map) evaluation are multiplied by
    ** lambda_x(T)/lambda_x(T_hot), Eqs. 3.15-3.19. A coolant at or above T_hot
    ** is warm and held there for the rest of the run. */
    rs->t_hot = veh->has_engine ? veh->engine.t_thermostat : 0.0;
    if (veh->has_engine)
        rs->t_cool = sim->opt.engine_start_temp > 0.0 ? sim->opt.engine_start_temp : rs->t_hot;
    res->cold_start = veh->has_engine && rs->t_cool < rs->t_hot;
    if (sim->opt.mode == HEV_SIM_DYNAMIC) {
        dyn_engine_init(&sim->dyn, veh, rs->t_hot);
        rs->memo.rates = &rs->rates; /* (empty: rs was zeroed) */
        sim->dyn.rates = &rs->rates;
    }
    dyn_rotor_init(&sim->rotor, veh, sim->opt.mode == HEV_SIM_DYNAMIC);
    shift_ctl_init(&rs->sc, veh);
    res->engine_temp_initial = rs->t_cool;
    rs->f_brake_max = veh->brakes.max_torque / veh->driveline.wheel_radius;
    rs->soc_min = rs->soc_max = rs->soc_init;
    rs->pdem_min = rs->peng_min = INFINITY;
    rs->pdem_max = rs->peng_max = -INFINITY;
    double **R = sim->real;
    R[S_T][0] = cyc->t[0];
    R[S_VTRACE][0] = cyc->v[0];
    R[S_V][0] = rs->v;
    R[S_SOC][0] = rs->soc_init;
    R[S_VBATT][0] = rs->ps.v_bus;
    R[S_TSTORE][0] = veh->has_store ? hev_store_temperature(&sim->store) : 0.0;
    R[S_TCOOL][0] = rs->t_cool;
    res->store_temp_initial = R[S_TSTORE][0];
    rs->st_max = R[S_TSTORE][0];
    rs->i_min = rs->u_min = INFINITY;
    rs->i_max = rs->u_max = -INFINITY;
    sim->gear[0] = 1;
    return HEV_OK;
}

/* ---- the step's phases, in their order ------------------------------------------ */

/* cycle: the trace at both ends of the step; time from the counter. */
static void phase_cycle(const hev_sim *sim, int k, step_vals *st)
{
    const hev_cycle *cyc = &sim->cyc;
    st->k = k;
    st->t = cyc->t[0] + k * sim->opt.dt;
    st->vr0 = cyc->v[k];
    st->vr1 = cyc->v[k + 1];
    st->grade = 0.5 * (cyc->grade[k] + cyc->grade[k + 1]);
}

/*
** driver: the end speed the step aims at. Backward: the trace itself.
** Forward: the PI driver's accelerator / brake (with a feed-forward from the
** trace's own demand over the largest force at this speed) as a force, and
** the body dynamics under that force.
*/
/*
** The driver's feedback within one step's reach: a unit of u changes the
** end speed by up to g = F*dt/m (F the larger of the drive force fm and the
** brake force it commands per unit of u), so a proportional gain above 1/g
** overshoots the error within the step and, at twice that, diverges (the
** gains are tuned for 0.1 s steps: a 1 s forward run rang between full
** throttle and full brake). Beyond 1/g both gains are scaled to it (the PI's
** zero is kept); at the defaults and 0.1 s steps the bound is far away.
*/
static void driver_gain_bound(hev_driver_def *d, double m, double fm, double fb, double dt)
{
    const double g = hev_fmax(fm, d->brake_scale * fb) * dt / m;
    if (!(g > 0.0) || !(d->kp * g > 1.0))
        return;
    const double r = 1.0 / (d->kp * g);
    d->kp *= r;
    d->ki *= r;
}

static void phase_driver(const hev_sim *sim, run_state *rs, step_vals *st)
{
    if (sim->opt.mode == HEV_SIM_BACKWARD) {
        st->v1 = st->vr1;
        return;
    }
    const double dt = sim->opt.dt;
    const hev_demand *dref = &sim->pre[st->k].d; /* the trace's own step */
    double fm = fmax_lookup(sim, rs->v);
    hev_driver_def dd = rs->drv_def;
    /* the trace's own force as the driver's command, the inverse of the
    ** force it commands below: u fm driving, u brake_scale f_brake_max
    ** braking (hev_driver_step's brake = -u brake_scale) */
    double uff = dref->wheel_force >= 0.0 ? (fm > 0.0 ? dref->wheel_force / fm : 0.0)
                                          : dref->wheel_force / (dd.brake_scale * rs->f_brake_max);
    hev_driver_in din = {st->vr0, st->vr1, rs->v, uff};
    hev_driver_out dout;
    driver_gain_bound(&dd, sim->veh->m_eff, fm, rs->f_brake_max, dt);
    hev_driver_step(&dd, &rs->drv, &din, dt, &dout);
    double f = dout.accel > 0.0 ? dout.accel * fm : -dout.brake * rs->f_brake_max;
    st->v1 = end_speed_for_force(sim->veh, sim->veh->m_eff, rs->v, f, st->grade, dt);
    if (st->v1 < 0.0)
        st->v1 = 0.0;
    if (rs->v <= 0.0 && f <= 0.0)
        st->v1 = 0.0;
}

/* The seed-parallel rotor's speed while it cranks the engine in 110. */
static double rotor_crank_speed(const hev_sim *sim)
{
    return sim->dyn.k_crank * sim->dyn.st.speed;
}

/* The step taken with clutch 2 open while the rotor synchronises
** (rotor_dyn.h): the rotor leaves the step's mass, which the demand of the
** same target is computed again with. */
static void step_declutch(hev_sim *sim, run_state *rs, step_vals *st)
{
    const hev_vehicle *veh = sim->veh;
    rs->ps.syncing = rs->ps.rotor_booked = true;
    sim->ems.eval_valid = false; /* its evaluation had the clutches closed */
    st->m = veh->m_eff + hev_pt_rotating_mass(veh, &rs->ps, st->d.wheel_force > 0.0, true);
    st->pre = NULL;
    hev_demand_from_speeds_m(veh, st->m, st->t, sim->opt.dt, rs->v, st->v1, st->grade, &st->d);
}

/* energy management: the demand of the target (precomputed while backward
** and on the trace), and the strategy's decision on it. */
static hev_status phase_ems(hev_sim *sim, run_state *rs, step_vals *st, hev_error *err)
{
    const hev_vehicle *veh = sim->veh;
    const bool fwd = sim->opt.mode != HEV_SIM_BACKWARD;
    st->pre = !fwd && rs->v == st->vr0 ? &sim->pre[st->k] : NULL;
    st->trace = st->pre;
    if (st->pre)
        st->d = st->pre->d;
    else
        hev_demand_from_speeds(veh, st->t, sim->opt.dt, rs->v, st->v1, st->grade, &st->d);
    st->p_eng = -1.0;
    rs->ps.syncing = false; /* the step is taken engaged unless its rotor must synchronise */
    st->crank_waits = false;
    /* the transmission controller samples the step (gear, lock-up, shift) */
    hev_status s = shift_ctl_step(&rs->sc, veh, &st->d, rs->ps.engine_on,
                                  sim->opt.mode == HEV_SIM_DYNAMIC, sim->opt.dt, &rs->ps);
    if (s != HEV_OK)
        return hev_error_set(err, s, NULL, 0, 0, "shift", "transmission controller failed at "
                             "t = %g s", st->t);
    /* the parts the gear ties to the wheels join the step's mass (the
    ** seed-parallel rotor only in 011 while dynamic: rotor_dyn.h) */
    const bool dyn = sim->opt.mode == HEV_SIM_DYNAMIC;
    rs->ps.rotor_booked = sim->rotor.active && sim->rotor.tie != DYN_ROTOR_RING;
    st->m = veh->m_eff + hev_pt_rotating_mass(veh, &rs->ps, st->d.wheel_force > 0.0, dyn);
    if (st->m != veh->m_eff) {
        st->pre = NULL;
        hev_demand_from_speeds_m(veh, st->m, st->t, sim->opt.dt, rs->v, st->v1, st->grade,
                                 &st->d);
    }
    /* on the trace, the step memo's slot of this step (kept across runs) */
    rs->memo.step = st->pre && sim->smemo ? &sim->smemo[st->k] : NULL;
    s = hev_ems_decide(veh, &veh->ems, &sim->ems, &rs->ps, &st->d, &st->p_eng);
    if (s != HEV_OK)
        return hev_error_set(err, s, NULL, 0, 0, "ems", "energy management failed at t = %g s",
                             st->t);
    /* dynamic: the decision goes through the engine's states (a start
    ** takes the time it takes: the engine off until it runs) */
    st->want_on = st->p_eng >= 0.0;
    if (dyn && !st->want_on &&
        (dyn_engine_starting(&sim->dyn) || dyn_rotor_syncing_for(&sim->rotor, DYN_ROTOR_ENGINE))) {
        /* a start under way runs to its end (an engine controller does not
        ** abort a crank, nor the synchronisation it waits for): on, for the
        ** energy manager's hold times too */
        st->want_on = true;
        hev_ems_keep_on(&sim->ems, sim->opt.dt);
    }
    if (dyn)
        st->p_eng = dyn_engine_gate(&sim->dyn, veh, st->p_eng, sim->opt.dt);
    st->p_eng_ems = st->p_eng;
    /* seed-parallel cranks in 110, which takes the ring off the wheels */
    rs->ps.cranking = dyn && veh->arch == HEV_ARCH_PARALLEL &&
                      dyn_engine_cranks(&sim->dyn, st->want_on);
    sim->dyn.tied = veh->arch != HEV_ARCH_PARALLEL || rs->ps.cranking;
    if (rs->ps.cranking)
        sim->ems.eval_valid = false; /* its evaluation had the ring on the wheels */
    if (rs->ps.cranking &&
        dyn_rotor_must_sync(&sim->rotor, DYN_ROTOR_ENGINE, rotor_crank_speed(sim), sim->opt.dt)) {
        /* 110 needs the rotor at the crank's speed first: the crank waits */
        rs->ps.cranking = sim->dyn.tied = false;
        st->crank_waits = true;
        step_declutch(sim, rs, st);
    }
    return HEV_OK;
}

/*
** The step's store power against the store's limits for this step
** (docs/simulation.md, "A store that runs empty", "A full store"), with the
** store's own acceptance test (hev_store_limit_edge, store.h),
** so a point it would accept is left alone:
**  - beyond the discharge limit the store cannot feed the bus: the
**    accessories are fed first and traction gets what is left (the
**    powertrains' own rule), so once traction is at zero what is still
**    missing is accessory load, which goes unmet (shed): ev's store power is
**    raised to the limit, its accessory consumption lowered by the same
**    amount, the step is a shortfall. Returns the power shed (W).
**  - beyond the charge limit (a full store, and a machine that must
**    generate: MG1 holding a spun engine at its speed limit, or round-off
**    of a regen cut to the store's room), the surplus is dissipated in the
**    machine that generates it (loss-maximising control: the generator if
**    it generates, else the motor), booked as that machine's loss.
** More shed than the accessory load is left for the store step to refuse
** (an inconsistency of the powertrain, reported as an error).
*/
static double fit_store_limits(const hev_vehicle *veh, const hev_pt_state *ps, hev_eval *ev)
{
    if (!veh->has_store)
        return 0.0;
    const double pd = ps->p_store_discharge_max, pc = ps->p_store_charge_max;
    if (ev->p_batt > hev_store_limit_edge(pc)) {
        const double surplus = ev->p_batt - pc;
        ev->p_batt = pc;
        if (ev->p_gen_elec < 0.0)
            ev->loss.generator += surplus;
        else
            ev->loss.motor += surplus;
        ev->flags |= HEV_PT_STORE_LIMIT | HEV_PT_BUS_IMBALANCE;
        return 0.0;
    }
    if (!(ev->p_batt < -hev_store_limit_edge(pd)))
        return 0.0;
    double cut = -pd - ev->p_batt;
    if (cut > veh->accessory_power)
        cut = veh->accessory_power; /* more is not accessory load: the store step says so */
    ev->p_batt += cut;
    ev->loss.accessory -= cut;
    ev->flags |= HEV_PT_SHORTFALL | HEV_PT_STORE_LIMIT;
    ev->feasible = false;
    return cut;
}

/* Is ev's store power beyond the discharge limit by more than the
** accessories fit_store_limits may shed (the store's own acceptance test)? */
static bool beyond_store_shed(const hev_vehicle *veh, const hev_pt_state *ps, const hev_eval *ev)
{
    if (!veh->has_store)
        return false;
    const double pd = ps->p_store_discharge_max;
    return ev->p_batt + veh->accessory_power < -hev_store_limit_edge(pd);
}

/*
** The step's evaluation from the target (v1, d): eval_step, and where an
** engine point's machines need more than the store can give even with the
** accessories shed (a generator motoring at a store's floor), the step
** taken with the engine off instead, from the same target (the powertrain
** meets the store's limits then).
*/
static hev_status powertrain_eval(hev_sim *sim, run_state *rs, step_vals *st, double v1,
                                  const hev_demand *d)
{
    const step_ctx c = {sim->veh, &rs->ps, st->t, sim->opt.dt, rs->v, st->grade, st->p_eng, st->m};
    hev_status s = eval_step(&c, &st->v1, &st->d, &sim->ems, &st->ev, &st->behind, &st->t_move);
    if (s == HEV_OK && st->p_eng >= 0.0 && beyond_store_shed(sim->veh, &rs->ps, &st->ev)) {
        st->v1 = v1;
        st->d = *d;
        st->p_eng = -1.0;
        const step_ctx off = {sim->veh, &rs->ps, st->t, sim->opt.dt, rs->v, st->grade, -1.0, st->m};
        s = eval_step(&off, &st->v1, &st->d, &sim->ems, &st->ev, &st->behind, &st->t_move);
    }
    return s;
}

/* Dynamic seed-parallel: the strategy chose on free evaluations; the step's
** own keeps a running engine's speed within what its inertia reaches (its
** state, engine_dyn.h; hev_pt_state.engine_inertial, cleared after it). */
static void engine_speed_state(hev_sim *sim, run_state *rs)
{
    const hev_engine_mode em = sim->dyn.st.mode;
    if (sim->opt.mode != HEV_SIM_DYNAMIC || !sim->dyn.active ||
        sim->veh->arch != HEV_ARCH_PARALLEL || (em != HEV_ENGINE_ON && em != HEV_ENGINE_IDLE))
        return;
    rs->ps.engine_speed = sim->dyn.st.speed;
    rs->ps.engine_inertial = true;
    sim->ems.eval_valid = false; /* its evaluation had the speed free */
}

/* A clutch mode that moves the seed-parallel rotor's speed waits for it
** (rotor_dyn.h): the step is taken again, declutched, from its target v1. */
static hev_status rotor_mode_change(hev_sim *sim, run_state *rs, step_vals *st, double v1)
{
    if (!sim->rotor.active || rs->ps.syncing)
        return HEV_OK;
    double wk;
    const dyn_rotor_tie tie =
        dyn_rotor_tie_of(&st->ev, rs->ps.cranking, rotor_crank_speed(sim), &wk);
    if (!dyn_rotor_must_sync(&sim->rotor, tie, wk, sim->opt.dt))
        return HEV_OK;
    st->v1 = v1;
    st->p_eng = st->p_eng_ems;
    step_declutch(sim, rs, st);
    const hev_demand dd = st->d;
    return powertrain_eval(sim, rs, st, v1, &dd);
}

/* A shift in progress (dynamic): the input speed of the gear being engaged,
** at least idle, that the clutches bring the engine to; 0 otherwise. */
static double sync_speed(const hev_vehicle *veh, const hev_pt_state *ps, const hev_demand *d)
{
    if (!ps->shifting || !veh->has_gearbox || veh->arch != HEV_ARCH_CONVENTIONAL)
        return 0.0;
    const double w = hev_gearbox_ratio(&veh->gearbox, ps->gear_cmd) *
                     hev_driveline_shaft_speed(&veh->driveline, d->v);
    return w > veh->engine.w_idle ? w : veh->engine.w_idle;
}

/* powertrain: what can be delivered (v1 lowered on a shortfall, eval_step;
** accessories shed when the store cannot feed them, fit_store_limits). */
static hev_status phase_powertrain(hev_sim *sim, run_state *rs, step_vals *st, hev_error *err)
{
    const hev_vehicle *veh = sim->veh;
    const double v1 = st->v1;
    const hev_demand d = st->d;
    const double pd = rs->ps.p_store_discharge_max;
    const bool dyn = sim->opt.mode == HEV_SIM_DYNAMIC;
    const bool want_on = st->want_on && !st->crank_waits; /* what the engine is told */
    /* a dynamic start keeps its crank's draw from traction (the drive gives
    ** way for the crank's tenths of a second; dyn_engine_crank_reserve) */
    const double reserve = dyn ? dyn_engine_crank_reserve(&sim->dyn, veh, want_on,
                                                          sim->opt.dt) : 0.0;
    if (reserve > 0.0 && veh->has_store) {
        rs->ps.p_store_discharge_max = pd > reserve ? pd - reserve : 0.0;
        sim->ems.eval_valid = false; /* its evaluation had the whole store */
    }
    engine_speed_state(sim, rs);
    hev_status s = powertrain_eval(sim, rs, st, v1, &d);
    if (s == HEV_OK)
        s = rotor_mode_change(sim, rs, st, v1);
    rs->ps.p_store_discharge_max = pd;
    rs->ps.engine_inertial = false;
    const double p_lo = veh->has_store ? -rs->ps.p_store_discharge_max : 0.0;
    if (s == HEV_OK && dyn)
        s = dyn_engine_apply(&sim->dyn, veh, want_on, sync_speed(veh, &rs->ps, &st->d), p_lo,
                             veh->has_store ? rs->ps.p_store_charge_max : 0.0, sim->opt.dt,
                             &st->ev, &st->dyn);
    else
        memset(&st->dyn, 0, sizeof st->dyn);
    if (s != HEV_OK)
        return hev_error_set(err, s, NULL, 0, 0, "powertrain",
                             "powertrain evaluation failed at t = %g s", st->t);
    st->rotor_j = 0.0;
    if (sim->rotor.active) { /* in a crank the rotor turns with the engine (110) */
        double wk;
        dyn_rotor_tie_of(&st->ev, rs->ps.cranking, rotor_crank_speed(sim), &wk);
        dyn_rotor_apply(&sim->rotor, wk, hev_pt_rotor_in_mass(veh, &rs->ps), rs->ps.cranking,
                        p_lo, sim->opt.dt, &st->ev, &st->rotor_j);
    }
    shift_ctl_after(&rs->sc, &st->ev);
    st->acc_shed = fit_store_limits(veh, &rs->ps, &st->ev);
    return HEV_OK;
}

/*
** engine coolant: cold-start factors at the step's start temperature, the
** extra fuel energy booked as engine loss (the audit stays closed), then the
** warm-up model from the fuel power actually burnt (Eqs. 3.15-3.19).
*/
static void phase_engine_coolant(const hev_sim *sim, run_state *rs, step_vals *st)
{
    const hev_vehicle *veh = sim->veh;
    hev_eval *ev = &st->ev;
    if (!veh->has_engine)
        return;
    if (rs->t_cool != rs->t_hot && ev->p_fuel > 0.0) {
        const hev_engine_def *eng = &veh->engine;
        double r[HEV_SPECIES_COUNT];
        for (int i = 0; i < HEV_SPECIES_COUNT; ++i) {
            double lh = veh->lambda_hot[i];
            /* a species with a zero hot factor has no hot rate to scale */
            r[i] = lh > 0.0 ? hev_engine_temp_factor(eng, (hev_species)i, rs->t_cool) / lh : 1.0;
        }
        const double rf = r[HEV_SPECIES_FUEL];
        const double p_hot = ev->p_fuel, m_hot = ev->fuel_kg_s;
        ev->fuel_kg_s *= rf;
        ev->p_fuel *= rf;
        ev->co2_g_s *= rf; /* CO2 from the fuel's carbon */
        for (int i = 0; i < HEV_SPECIES_COUNT; ++i)
            ev->emis_g_s[i] *= r[i];
        ev->loss.engine += ev->p_fuel - p_hot;
        rs->cold_extra_kg += (ev->fuel_kg_s - m_hot) * sim->opt.dt;
    }
    if (rs->t_cool < rs->t_hot)
        rs->t_cool = hev_engine_coolant_step(&veh->engine, rs->t_cool, ev->p_fuel,
                                             veh->temperature, sim->opt.dt);
}

/* store: the terminal power the bus needs, with the limits prepared for
** this step. fit_store_limits kept it within them, so a refusal here is an
** inconsistency of the powertrain (reported, HEV_ERR_LIMIT), not a store
** that ran empty (a result: the vehicle falls behind). */
static hev_status phase_store(hev_sim *sim, run_state *rs, step_vals *st, hev_error *err)
{
    memset(&st->so, 0, sizeof st->so);
    if (!sim->veh->has_store)
        return HEV_OK;
    hev_status s =
        hev_store_step_power_prepared(&sim->store, &rs->prep, st->ev.p_batt, sim->opt.dt, &st->so);
    if (s != HEV_OK)
        return hev_error_set(err, s == HEV_ERR_LIMIT ? HEV_ERR_LIMIT : s, NULL, 0, 0, "store",
                             "store refuses %.6g W at t = %g s (SOC %.4f, limit %.6g W): the "
                             "powertrain went beyond the store's limit (internal error)",
                             st->ev.p_batt, st->t, hev_store_soc(&sim->store), st->so.p_limit);
    return HEV_OK;
}

/* vehicle dynamics: road loads and kinetic energy over the step. */
static void phase_dynamics(const hev_sim *sim, run_state *rs, const step_vals *st)
{
    const hev_vehicle *veh = sim->veh;
    double ea, er, eg;
    if (st->trace && !st->behind && st->v1 == st->vr1) { /* the step stayed on the trace */
        ea = st->trace->aero;
        er = st->trace->rolling;
        eg = st->trace->grade;
    } else {
        road_energies(&veh->body, st->d.v, st->grade, st->t_move, &ea, &er, &eg);
    }
    rs->A.aero_j += ea;
    rs->A.rolling_j += er;
    rs->A.grade_j += eg;
    const double dv2 = st->v1 * st->v1 - rs->v * rs->v;
    rs->A.kinetic_j += 0.5 * veh->m_eff * dv2;
    /* the work on the parts the gear ties to the wheels (their energy at the
    ** speed the gear gives them; what a shift changes is the clutches') */
    rs->A.rotating_j += 0.5 * (st->m - veh->m_eff) * dv2;
}

/* integration, 1/2: the step's energies, fuel, emissions and distance, and
** the counters of the engine, the modes and the shortfalls. */
static void integrate_totals(const hev_sim *sim, run_state *rs, const step_vals *st,
                             hev_results *res)
{
    const hev_vehicle *veh = sim->veh;
    const double dt = sim->opt.dt;
    const hev_eval *ev = &st->ev;
    const hev_store_out *so = &st->so;
    hev_audit *A = &rs->A;
    A->fuel_j += ev->p_fuel * dt;
    A->store_j += -so->e_stored;
    A->loss_store_j += so->e_ohmic + so->e_rc_heat + so->e_rc_cap + so->e_coulombic + so->e_leak;
    A->loss_engine_j += ev->loss.engine * dt;
    A->loss_generator_j += ev->loss.generator * dt;
    A->loss_motor_j += ev->loss.motor * dt;
    A->loss_transmission_j += ev->loss.transmission * dt;
    A->loss_converter_j += ev->loss.converter * dt;
    A->loss_final_drive_j += ev->loss.final_drive * dt;
    A->loss_brake_j += ev->loss.friction_brake * dt;
    A->accessory_j += ev->loss.accessory * dt;
    A->starter_j += st->dyn.starter_j;
    A->rotating_j += st->dyn.rotating_j + st->rotor_j;
    rs->fuel_kg += ev->fuel_kg_s * dt;
    rs->co2 += ev->co2_g_s * dt;
    for (int i = 0; i < HEV_SPECIES_COUNT; ++i)
        rs->emis[i] += ev->emis_g_s[i] * dt;
    rs->dist += st->d.v * st->t_move;
    rs->e_term += so->e_terminal;
    if (so->e_terminal > 0.0) {
        rs->e_chg_term += so->e_terminal;
        rs->e_chg_stored += so->e_stored;
        if (st->d.wheel_force < 0.0)
            rs->regen += so->e_terminal;
    }
    if (ev->engine_on) {
        rs->e_eng_shaft += ev->p_engine * dt;
        if (ev->p_gen_elec < 0.0) {
            rs->e_gen_in += ev->p_engine * dt;
            rs->e_gen_out += -ev->p_gen_elec * dt;
        }
        res->engine_on_s += dt;
        if (!rs->was_on)
            ++rs->starts;
    }
    rs->was_on = ev->engine_on;
    if (veh->has_engine && sim->opt.mode != HEV_SIM_DYNAMIC) /* dynamic: the machine counts */
        res->engine_state_s[!ev->engine_on ? 0 : (ev->flags & HEV_PT_ENGINE_IDLE) ? 2 : 3] += dt;
    const double pdem = ev->p_mot_elec + veh->accessory_power;
    rs->pdem_min = pdem < rs->pdem_min ? pdem : rs->pdem_min;
    rs->pdem_max = pdem > rs->pdem_max ? pdem : rs->pdem_max;
    if (ev->engine_on) {
        rs->peng_min = ev->p_engine < rs->peng_min ? ev->p_engine : rs->peng_min;
        rs->peng_max = ev->p_engine > rs->peng_max ? ev->p_engine : rs->peng_max;
    }
    res->time_in_mode_s[ev->mode] += dt;
    if (ev->flags & HEV_PT_MAP_EXTRAPOLATED)
        res->map_extrapolated_s += dt;
    if (ev->flags & HEV_PT_SHORTFALL) {
        res->infeasible_s += dt;
        /* the store at its discharge limit with the demand unmet: the first
        ** such step is when the store ran empty (or out of power) */
        const double pd = rs->ps.p_store_discharge_max;
        if (veh->has_store && res->store_depleted_s < 0.0 &&
            ev->p_batt <= -pd * (1.0 - 1e-9) + 1e-6)
            res->store_depleted_s = st->t;
    }
    res->accessory_unmet_j += st->acc_shed * dt;
}

/* integration, 2/2: the next step's state (gear, engine, store limits,
** bus voltage, speed) and the SOC range. */
static void integrate_state(const hev_sim *sim, run_state *rs, const step_vals *st)
{
    const hev_vehicle *veh = sim->veh;
    const hev_eval *ev = &st->ev;
    hev_pt_state *ps = &rs->ps;
    if (ev->gear == ps->gear)
        ps->gear_time += sim->opt.dt;
    else
        ps->gear_time = 0.0;
    if (ev->gear > 0 && ps->gear > 0 && ev->gear != ps->gear)
        ++rs->shifts;
    ps->gear = ev->gear > 0 ? ev->gear : ps->gear;
    ps->engine_on = ev->engine_on;
    ps->engine_speed = ev->eng_speed;
    pt_state_from_store(veh, &sim->store, sim->opt.dt, ps, &rs->prep);
    ps->v_bus = st->so.v_end; /* terminal voltage at the step's end */
    rs->v = st->v1;
    if (veh->has_store) {
        double sc = ps->soc;
        if (sc < rs->soc_min)
            rs->soc_min = sc;
        if (sc > rs->soc_max)
            rs->soc_max = sc;
    }
}

/* recording: sample k+1 (the step's end) of the series, and the store's
** temperature, current and voltage ranges. */
static void phase_record(hev_sim *sim, run_state *rs, const step_vals *st)
{
    const hev_vehicle *veh = sim->veh;
    const hev_eval *ev = &st->ev;
    const hev_store_out *so = &st->so;
    double **R = sim->real;
    const int j = st->k + 1;
    R[S_T][j] = sim->cyc.t[0] + j * sim->opt.dt;
    R[S_VTRACE][j] = st->vr1;
    R[S_V][j] = rs->v;
    R[S_FW][j] = st->d.wheel_force;
    R[S_PENG][j] = ev->p_engine;
    R[S_WENG][j] = ev->eng_speed;
    R[S_TENG][j] = ev->eng_torque;
    R[S_WMOT][j] = ev->mot_speed;
    R[S_TMOT][j] = ev->mot_torque;
    R[S_WGEN][j] = ev->gen_speed;
    R[S_TGEN][j] = ev->gen_torque;
    R[S_PBATT][j] = ev->p_batt;
    R[S_IBATT][j] = so->current;
    R[S_VBATT][j] = so->v_terminal;
    R[S_SOC][j] = rs->ps.soc;
    R[S_FUEL][j] = ev->fuel_kg_s * 1e3;
    R[S_FUELCUM][j] = veh->has_engine ? rs->fuel_kg / veh->engine.fuel.density_kg_per_l : 0.0;
    R[S_BRAKE][j] = ev->brake_force;
    R[S_TSTORE][j] = so->temperature;
    R[S_HSTORE][j] = (so->e_ohmic + so->e_rc_heat + so->e_leak + so->e_reversible) / sim->opt.dt;
    R[S_TCOOL][j] = rs->t_cool;
    if (veh->has_store) {
        if (so->temperature > rs->st_max)
            rs->st_max = so->temperature;
        /* fmin / fmax without the libm calls: the same result for a
        ** non-NaN first argument (never NaN: starts at +-INFINITY),
        ** including signed zeros (the second argument on a tie) and a
        ** NaN second argument (ignored) */
        rs->i_min = !(so->current <= rs->i_min) ? rs->i_min : so->current;
        rs->i_max = !(so->current >= rs->i_max) ? rs->i_max : so->current;
        rs->u_min = !(so->v_terminal <= rs->u_min) ? rs->u_min : so->v_terminal;
        rs->u_max = !(so->v_terminal >= rs->u_max) ? rs->u_max : so->v_terminal;
    }
    R[S_WPUMP][j] = ev->tc_pump_speed;
    R[S_WTURB][j] = ev->tc_turbine_speed;
    sim->gear[j] = ev->gear;
    sim->mode[j] = (int)ev->mode;
    sim->clutch[j] = ev->clutch;
    sim->eng_state[j] = !veh->has_engine ? 0
                        : sim->opt.mode == HEV_SIM_DYNAMIC ? (int)sim->dyn.st.mode
                        : !ev->engine_on ? 0
                        : (ev->flags & HEV_PT_ENGINE_IDLE) ? 2 : 3;
}

/* ---- results ------------------------------------------------------------------ */

/* Totals per distance: fuel, CO2 and emissions, electricity, SOC, engine,
** store ranges and the engine coolant. */
static void results_totals(const hev_sim *sim, const run_state *rs, hev_results *res)
{
    const hev_vehicle *veh = sim->veh;
    const double dist = rs->dist;
    res->duration_s = sim->steps * sim->opt.dt;
    res->distance_m = dist;
    res->distance_trace_m = sim->dist_trace;
    const double km = dist / 1000.0;
    res->fuel_kg = rs->fuel_kg;
    res->fuel_l = veh->has_engine ? rs->fuel_kg / veh->engine.fuel.density_kg_per_l : 0.0;
    res->fuel_l_per_100km = km > 0.0 ? res->fuel_l / km * 100.0 : 0.0;
    res->mpg_us = res->fuel_l > 0.0 ? (dist / HEV_MILE_M) / (res->fuel_l / HEV_GALLON_US_L) : 0.0;
    res->co2_g = rs->co2;
    res->co2_g_per_km = km > 0.0 ? rs->co2 / km : 0.0;
    for (int i = 0; i < HEV_SPECIES_COUNT; ++i) {
        res->emis_g[i] = rs->emis[i];
        res->emis_g_per_km[i] = km > 0.0 ? rs->emis[i] / km : 0.0;
    }
    res->store_terminal_out_j = -rs->e_term;
    res->elec_wh_per_km = km > 0.0 ? -rs->e_term / HEV_WH_J / km : 0.0;
    res->regen_j = rs->regen;
    res->soc_initial = rs->soc_init;
    res->soc_final = veh->has_store ? hev_store_soc(&sim->store) : 0.0;
    res->soc_min = rs->soc_min;
    res->soc_max = rs->soc_max;
    res->engine_starts = rs->starts;
    res->gear_shifts = rs->shifts;
    if (sim->opt.mode == HEV_SIM_DYNAMIC && sim->dyn.active) {
        const dyn_engine *de = &sim->dyn;
        res->engine_starts = de->starts;
        res->engine_start_fuel_g = de->start_fuel_kg * 1e3;
        res->engine_start_energy_j = de->start_energy_j;
        for (int i = 0; i < DYN_ENG_NSTATES; ++i)
            res->engine_state_s[i] = de->state_s[i];
    }
    res->motor_syncs = sim->rotor.active ? sim->rotor.syncs : 0;
    res->motor_sync_s = sim->rotor.active ? sim->rotor.sync_s : 0.0;
    res->motor_sync_forced = sim->rotor.active ? sim->rotor.forced : 0;
    res->bus_demand_min_w = veh->has_motor && isfinite(rs->pdem_min) ? rs->pdem_min : 0.0;
    res->bus_demand_max_w = veh->has_motor && isfinite(rs->pdem_max) ? rs->pdem_max : 0.0;
    res->engine_power_min_w = isfinite(rs->peng_min) ? rs->peng_min : 0.0;
    res->engine_power_max_w = isfinite(rs->peng_max) ? rs->peng_max : 0.0;
    if (veh->has_store && sim->steps > 0) {
        res->store_current_min_a = rs->i_min;
        res->store_current_max_a = rs->i_max;
        res->store_voltage_min_v = rs->u_min;
        res->store_voltage_max_v = rs->u_max;
        res->store_temp_max = rs->st_max;
        res->store_temp_final = hev_store_temperature(&sim->store);
    } else {
        res->store_temp_max = res->store_temp_final = res->store_temp_initial;
    }
    res->engine_temp_final = rs->t_cool;
    res->cold_fuel_extra_kg = rs->cold_extra_kg;
}

/*
** SOC correction (SAE J1711-style, linear): the net chemical energy the
** store gave (A.store_j) is charged back at the run's own engine-to-store
** efficiency: engine brake efficiency x generator efficiency x store charge
** efficiency, all averaged over this run. The iterated balance is
** soc_correct.c's.
*/
static void results_soc_correction(const hev_vehicle *veh, const run_state *rs,
                                   hev_results *res)
{
    if (!veh->has_engine) {
        res->soc_correction = HEV_SOCCOR_NOT_APPLICABLE;
        res->fuel_l_per_100km_soc_corrected = 0.0;
        return;
    }
    if (!veh->has_store) {
        res->soc_correction = HEV_SOCCOR_NONE;
        res->fuel_l_per_100km_soc_corrected = res->fuel_l_per_100km;
        return;
    }
    const double km = rs->dist / 1000.0;
    double eta_e = rs->A.fuel_j > 0.0 ? rs->e_eng_shaft / rs->A.fuel_j : veh->eta_engine_best;
    if (!(eta_e > 0.05))
        eta_e = veh->eta_engine_best > 0.05 ? veh->eta_engine_best : 0.3;
    double eta_g = rs->e_gen_in > 0.0 ? rs->e_gen_out / rs->e_gen_in : 0.9;
    double eta_s = rs->e_chg_term > 0.0 ? rs->e_chg_stored / rs->e_chg_term : 0.95;
    double eta = eta_e * eta_g * eta_s;
    res->soc_correction_eff = eta;
    double fuel_corr = rs->fuel_kg + rs->A.store_j / (eta * veh->engine.fuel.lhv);
    if (fuel_corr < 0.0)
        fuel_corr = 0.0;
    double l = fuel_corr / veh->engine.fuel.density_kg_per_l;
    res->fuel_l_per_100km_soc_corrected = km > 0.0 ? l / km * 100.0 : 0.0;
    res->soc_correction = HEV_SOCCOR_ONE_RUN; /* hev_sim_balance gives the balanced one */
}

/* Trace miss: the definitions of hev_cycle_trace_check (cycle.h) with the
** band precomputed at create; every sample counts. */
static void results_trace_miss(const hev_sim *sim, hev_results *res)
{
    const double *v = sim->real[S_V], *t = sim->real[S_T];
    const double dt = sim->opt.dt;
    int misses = 0;
    bool in_run = false;
    double run_start = 0.0, longest = 0.0, shortfall = 0.0;
    for (int j = 0; j < sim->cyc.n; ++j) {
        double lo = sim->band_lo[j], hi = sim->band_hi[j];
        if (v[j] < lo || v[j] > hi) {
            ++misses;
            if (!in_run) {
                in_run = true;
                run_start = t[j];
            }
            if (t[j] - run_start + dt > longest)
                longest = t[j] - run_start + dt;
        } else {
            in_run = false;
        }
        if (lo - v[j] > shortfall)
            shortfall = lo - v[j];
    }
    res->trace_miss = misses > 0;
    res->trace_miss_samples = misses;
    res->longest_miss_s = longest;
    res->max_speed_shortfall_mps = shortfall;
    res->distance_error_m = res->distance_m - res->distance_trace_m;
    res->distance_error_rel =
        res->distance_trace_m > 0.0 ? res->distance_error_m / res->distance_trace_m : 0.0;
}

/* Energy audit: what went in (fuel, store) against where it went (road
** loads, kinetic energy, every loss); HEV_ERR_AUDIT when it does not close. */
static hev_status results_audit(const hev_sim *sim, const run_state *rs, hev_results *res,
                                hev_error *err)
{
    hev_audit A = rs->A;
    A.left_j = A.fuel_j + A.store_j + A.starter_j;
    A.right_j = A.aero_j + A.rolling_j + A.grade_j + A.kinetic_j + A.rotating_j + A.loss_engine_j +
                A.loss_generator_j + A.loss_motor_j + A.loss_transmission_j + A.loss_converter_j +
                A.loss_final_drive_j + A.loss_brake_j + A.loss_store_j + A.accessory_j;
    A.residual_j = A.left_j - A.right_j;
    /* relative to the largest energy that enters or leaves: the potential
    ** and kinetic energy a descent or a slowing vehicle releases count as
    ** inputs too (rolling down a hill with the brakes on, fuel and store
    ** are ~0 while the flows are large) */
    double scale = fmax(fmax(fabs(A.left_j), fabs(A.right_j)),
                        fmax(fmax(fabs(A.grade_j), fabs(A.kinetic_j)), 1.0));
    A.residual_rel = fabs(A.residual_j) / scale;
    res->audit = A;
    if (sim->opt.check_audit && !(A.residual_rel <= HEV_AUDIT_TOL))
        return hev_error_set(err, HEV_ERR_AUDIT, NULL, 0, 0, "audit",
                             "energy audit does not close: residual %.6g J (%.3g relative, "
                             "tolerance %g)", A.residual_j, A.residual_rel, HEV_AUDIT_TOL);
    return HEV_OK;
}

/* ---- the run ------------------------------------------------------------------ */

/*
** The run: its start, then each step as its phases in order (cycle ->
** driver -> energy management -> powertrain -> engine coolant -> store ->
** vehicle dynamics -> integration -> recording), then the results.
*/
hev_status hev_sim_run(hev_sim *sim, hev_results *res, hev_error *err)
{
    hev_error_clear(err);
    run_state rs;
    hev_status s = run_begin(sim, &rs, res, err);
    if (s != HEV_OK)
        return s;
    for (int k = 0; k < sim->steps; ++k) {
        step_vals st;
        phase_cycle(sim, k, &st);
        phase_driver(sim, &rs, &st);
        if ((s = phase_ems(sim, &rs, &st, err)) != HEV_OK ||
            (s = phase_powertrain(sim, &rs, &st, err)) != HEV_OK)
            return s;
        phase_engine_coolant(sim, &rs, &st);
        if ((s = phase_store(sim, &rs, &st, err)) != HEV_OK)
            return s;
        phase_dynamics(sim, &rs, &st);
        integrate_totals(sim, &rs, &st, res);
        integrate_state(sim, &rs, &st);
        phase_record(sim, &rs, &st);
    }
    sim->ran = true;
    results_totals(sim, &rs, res);
    results_soc_correction(sim->veh, &rs, res);
    results_trace_miss(sim, res);
    return results_audit(sim, &rs, res, err);
}

hev_sim_info hev_sim_get_info(const hev_sim *sim)
{
    hev_sim_info i = {sim->veh, &sim->cyc, sim->strategy ? sim->strategy->name : NULL,
                      sim->opt.mode, sim->opt.dt};
    return i;
}

hev_status hev_simulate(const hev_vehicle *veh, const hev_cycle *cycle,
                        const hev_sim_options *opt, hev_results *res, hev_error *err)
{
    hev_sim *sim = NULL;
    hev_status s = hev_sim_create(veh, cycle, opt, &sim, err);
    if (s != HEV_OK)
        return s;
    s = hev_sim_run(sim, res, err);
    /* the charge-balanced figure, as hevsim reports it (soc_correct.h) */
    if (s == HEV_OK && (!opt || opt->soc_balance))
        s = hev_sim_balance(sim, veh, res, err);
    hev_sim_free(sim);
    return s;
}

/* ---- performance tests ------------------------------------------------------------ */

hev_status hev_perf_run(const hev_vehicle *veh, double dt, double grade_speed_mps,
                        hev_perf *out, hev_error *err)
{
    hev_error_clear(err);
    if (!veh || !out || !(dt > 0.0))
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL, "bad arguments");
    memset(out, 0, sizeof *out);
    hev_store st = veh->store;
    hev_pt_state ps;
    memset(&ps, 0, sizeof ps);
    pt_state_from_store(veh, &st, dt, &ps, NULL);
    ps.gear = 1;
    /* full-accelerator run from rest on the level: the largest tractive force
    ** at the step's midpoint speed (two fixed-point passes), store limits at
    ** the initial state (a short test) */
    const double v60 = 60.0 * HEV_MPH_TO_MPS, v100 = 100.0 * HEV_KMH_TO_MPS;
    out->t_0_60mph_s = -1.0;
    out->t_0_100kmh_s = -1.0;
    double v = 0.0;
    int n = (int)(60.0 / dt);
    for (int k = 0; k < n && (out->t_0_60mph_s < 0.0 || out->t_0_100kmh_s < 0.0); ++k) {
        double vm = v, v1 = v;
        for (int it = 0; it < 3; ++it) {
            double f = max_force_at(veh, &ps, vm, 0.0);
            v1 = end_speed_for_force(veh, veh->m_eff, v, f, 0.0, dt);
            if (v1 < v)
                v1 = v;
            vm = 0.5 * (v + v1);
        }
        double t0 = k * dt;
        if (out->t_0_60mph_s < 0.0 && v1 >= v60)
            out->t_0_60mph_s = t0 + dt * (v60 - v) / (v1 - v);
        if (out->t_0_100kmh_s < 0.0 && v1 >= v100)
            out->t_0_100kmh_s = t0 + dt * (v100 - v) / (v1 - v);
        v = v1;
    }
    /* top speed: highest v with max force >= road load (scan, then bisection) */
    double lo = 0.0, hi = -1.0;
    for (double x = 0.5; x <= 120.0; x += 0.5) {
        if (max_force_at(veh, &ps, x, 0.0) >= hev_body_road_force(&veh->body, x, 0.0))
            lo = x;
        else {
            hi = x;
            break;
        }
    }
    if (hi > 0.0) {
        for (int i = 0; i < 40; ++i) {
            double mid = 0.5 * (lo + hi);
            if (max_force_at(veh, &ps, mid, 0.0) >= hev_body_road_force(&veh->body, mid, 0.0))
                lo = mid;
            else
                hi = mid;
        }
    }
    out->top_speed_mps = lo;
    /* gradeability: largest steady slope at grade_speed_mps */
    out->grade_speed_mps = grade_speed_mps;
    /* the largest force at the slope itself: the traction limit falls with it */
    double th_lo = 0.0, th_hi = 1.2;
    if (max_force_at(veh, &ps, grade_speed_mps, 0.0) <
        hev_body_road_force(&veh->body, grade_speed_mps, 0.0)) {
        out->gradeability = 0.0;
    } else {
        for (int i = 0; i < 60; ++i) {
            double mid = 0.5 * (th_lo + th_hi);
            if (max_force_at(veh, &ps, grade_speed_mps, mid) >=
                hev_body_road_force(&veh->body, grade_speed_mps, mid))
                th_lo = mid;
            else
                th_hi = mid;
        }
        out->gradeability = tan(th_lo);
    }
    return HEV_OK;
}
