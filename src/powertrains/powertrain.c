/* powertrain.c - dispatch of hev_pt_eval to the architectures, and the
** helpers they share (see powertrain.h, pt_internal.h). */
#include "hevsim/powertrain.h"

#include <math.h>
#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/units.h"
#include "powertrains/pt_internal.h"

/* One line per architecture; NULL = not implemented (yet). */
static const hev_pt_ops *const pt_table[HEV_ARCH_COUNT] = {
    [HEV_ARCH_CONVENTIONAL] = &hev_pt_conventional_ops,
    [HEV_ARCH_SERIES] = &hev_pt_series_ops,
    [HEV_ARCH_PARALLEL] = &hev_pt_parallel_ops,
    [HEV_ARCH_POWER_SPLIT] = &hev_pt_power_split_ops,
    [HEV_ARCH_BEV] = &hev_pt_bev_ops,
    [HEV_ARCH_IDEAL_PARALLEL] = &hev_pt_ideal_parallel_ops,
    [HEV_ARCH_P2] = &hev_pt_p2_ops,
};

static const char *const arch_names[HEV_ARCH_COUNT] = {
    "conventional", "series", "parallel", "power_split", "bev", "ideal_parallel", "p2"};
static const char *const mode_names[HEV_MODE_COUNT] = {
    "standstill", "electric", "engine", "assist", "charge", "regen"};

const char *hev_arch_name(hev_arch a)
{
    return (a >= 0 && a < HEV_ARCH_COUNT) ? arch_names[a] : NULL;
}

hev_status hev_arch_from_name(const char *name, hev_arch *out)
{
    for (int i = 0; i < HEV_ARCH_COUNT; ++i)
        if (name && strcmp(name, arch_names[i]) == 0) {
            *out = (hev_arch)i;
            return HEV_OK;
        }
    return HEV_ERR_NOT_FOUND;
}

const char *hev_mode_name(hev_mode m)
{
    return (m >= 0 && m < HEV_MODE_COUNT) ? mode_names[m] : "?";
}

const hev_pt_ops *hev_pt_ops_for(hev_arch arch)
{
    return (arch >= 0 && arch < HEV_ARCH_COUNT) ? pt_table[arch] : NULL;
}

static bool demand_ok(const hev_demand *d)
{
    return isfinite(d->v) && isfinite(d->wheel_force) && isfinite(d->wheel_speed) &&
           isfinite(d->grade) && isfinite(d->dt) && d->v >= 0.0 && d->wheel_speed >= 0.0;
}

/*
** A shift in progress (Eq. 3.83) with a positive demand: the gearbox passes
** at most st->shift_torque times the force the powertrain gives at full load
** at this speed (the torque dip of the shift, src/sim/shift_ctl.c); more is
** a shortfall, evaluated at that cap.
*/
static hev_status eval_shifting(const hev_pt_ops *ops, const hev_vehicle *veh,
                                const hev_pt_state *st, const hev_demand *d, double p_engine,
                                hev_eval *ev)
{
    hev_demand dc = *d;
    dc.wheel_force = 1e7;
    dc.wheel_torque = hev_driveline_torque_from_force(&veh->driveline, dc.wheel_force);
    hev_status s = ops->eval(veh, st, &dc, p_engine, ev);
    if (s != HEV_OK)
        return s;
    const double cap = st->shift_torque * (ev->wheel_force > 0.0 ? ev->wheel_force : 0.0);
    if (d->wheel_force <= cap)
        return ops->eval(veh, st, d, p_engine, ev);
    dc.wheel_force = cap;
    dc.wheel_torque = hev_driveline_torque_from_force(&veh->driveline, cap);
    if ((s = ops->eval(veh, st, &dc, p_engine, ev)) != HEV_OK)
        return s;
    ev->shortfall_force = d->wheel_force - (ev->wheel_force - ev->brake_force);
    ev->flags |= HEV_PT_SHORTFALL;
    ev->feasible = false;
    return HEV_OK;
}

hev_status hev_pt_eval(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                       double p_engine, hev_eval *ev)
{
    if (!veh || !st || !d || !ev || !isfinite(p_engine) || !demand_ok(d))
        return HEV_ERR_ARG;
    const hev_pt_ops *ops = hev_pt_ops_for(veh->arch);
    if (!ops)
        return HEV_ERR_MODE;
    /* the tyres: traction on the driven axle, braking on all four (body.h) */
    const double c = hev_grade_cos(d->grade); /* (vehicle.h: level limits) */
    const double f_drive = veh->f_traction_flat * c, f_brake = veh->f_brake_flat * c;
    hev_demand dc = *d;
    const bool capped = d->wheel_force > f_drive || d->wheel_force < -f_brake;
    if (capped) {
        dc.wheel_force = d->wheel_force > 0.0 ? f_drive : -f_brake;
        dc.wheel_torque = hev_driveline_torque_from_force(&veh->driveline, dc.wheel_force);
    }
    hev_status s = st->shifting && dc.wheel_force > 0.0
                       ? eval_shifting(ops, veh, st, &dc, p_engine, ev)
                       : ops->eval(veh, st, &dc, p_engine, ev);
    if (s == HEV_OK && capped) {
        ev->shortfall_force = fabs(d->wheel_force - (ev->wheel_force - ev->brake_force));
        ev->flags |= HEV_PT_SHORTFALL | HEV_PT_TRACTION_LIMIT;
        ev->feasible = false;
    }
    if (s == HEV_OK)
        hev_pt_classify(d, ev);
    return s;
}

hev_status hev_pt_shift_inputs(const hev_vehicle *veh, bool engine_on, hev_shift_def *sh,
                               hev_shift_input *in)
{
    const hev_pt_ops *ops = veh ? hev_pt_ops_for(veh->arch) : NULL;
    if (!ops || !sh || !in)
        return HEV_ERR_ARG;
    if (!ops->shift_inputs || !veh->has_gearbox)
        return HEV_ERR_MODE;
    return ops->shift_inputs(veh, engine_on, sh, in);
}

hev_status hev_pt_engine_power_range(const hev_vehicle *veh, const hev_pt_state *st,
                                     const hev_demand *d, double *pmin, double *pmax)
{
    if (!veh || !st || !d || !pmin || !pmax)
        return HEV_ERR_ARG;
    *pmin = *pmax = -1.0;
    const hev_pt_ops *ops = hev_pt_ops_for(veh->arch);
    if (!ops)
        return HEV_ERR_MODE;
    if (!veh->has_engine)
        return HEV_OK;
    if (ops->range)
        return ops->range(veh, st, d, pmin, pmax);
    *pmin = 0.0;
    *pmax = veh->p_engine_max;
    return HEV_OK;
}

double hev_pt_engine_power_for_zero_store(const hev_vehicle *veh, const hev_pt_state *st,
                                          const hev_demand *d)
{
    const hev_pt_ops *ops = veh ? hev_pt_ops_for(veh->arch) : NULL;
    if (!ops || !veh->has_engine)
        return -1.0;
    if (!ops->zero_store)
        return 0.0;
    const bool pure = ops->step_memo == PT_MEMO_PURE ||
                      (ops->step_memo == PT_MEMO_PROPELLING && d->wheel_force >= 0.0);
    hev_pt_step_memo *m = pure ? hev_pt_step_slot(st, d) : NULL;
    if (m && (m->have & 1u))
        return m->zero_store;
    const double p = ops->zero_store(veh, st, d);
    if (m) {
        m->zero_store = p;
        m->have |= 1u;
    }
    return p;
}

bool hev_pt_uses_step_memo(const hev_vehicle *veh)
{
    const hev_pt_ops *ops = veh ? hev_pt_ops_for(veh->arch) : NULL;
    return ops && ops->step_memo != PT_MEMO_NONE;
}

void hev_demand_from_speeds(const hev_vehicle *veh, double t, double dt, double v0, double v1,
                            double grade, hev_demand *d)
{
    hev_demand_from_speeds_m(veh, veh->m_eff, t, dt, v0, v1, grade, d);
}

bool hev_pt_rotor_in_mass(const hev_vehicle *veh, const hev_pt_state *st)
{
    return veh->arch == HEV_ARCH_PARALLEL && veh->has_motor && veh->has_gearbox &&
           (veh->has_torque_converter ? st->tc_lockup : true) && !st->rotor_booked;
}

double hev_pt_rotating_mass(const hev_vehicle *veh, const hev_pt_state *st, bool propelling,
                            bool engine_external)
{
    if (!veh->has_gearbox ||
        (veh->arch != HEV_ARCH_CONVENTIONAL && veh->arch != HEV_ARCH_PARALLEL &&
         veh->arch != HEV_ARCH_P2))
        return 0.0;
    const int n = veh->gearbox.n_gears;
    int g = st->gear_cmd >= 1 ? st->gear_cmd : st->gear;
    g = g < 1 ? 1 : (g > n ? n : g);
    double j = veh->has_torque_converter ? veh->torque_converter.j_tc : 0.0;
    const bool coupled = veh->has_torque_converter ? st->tc_lockup : true;
    if (veh->arch == HEV_ARCH_CONVENTIONAL && propelling && coupled && !engine_external)
        j += veh->engine.inertia;
    if (veh->arch == HEV_ARCH_P2 && coupled) /* the motor on the converter's input */
        j += veh->motor.inertia +
             (st->engine_on && propelling && !engine_external ? veh->engine.inertia : 0.0);
    if (hev_pt_rotor_in_mass(veh, st)) {
        /* seed-parallel: clutches 2 and 3 tie the motor (sun) to the ring =
        ** the converter's input in 011 and, at the engine's speed, in 111:
        ** w_mot = -(N_R/N_S) w_ring (Eqs. 3.50, 3.52-3.53; J_tx_in of
        ** Eqs. 3.53 and 3.64) */
        const double kr = veh->planetary.n_ring / veh->planetary.n_sun;
        j += kr * kr * veh->motor.inertia;
    }
    const double k = hev_gearbox_ratio(&veh->gearbox, g) * veh->driveline.ratio /
                     veh->driveline.wheel_radius;
    return j * k * k;
}

void hev_demand_from_speeds_m(const hev_vehicle *veh, double m_eff, double t, double dt,
                              double v0, double v1, double grade, hev_demand *d)
{
    memset(d, 0, sizeof *d);
    d->t = t;
    d->dt = dt;
    d->grade = grade;
    if (v0 < 0.0)
        v0 = 0.0;
    if (v1 < 0.0)
        v1 = 0.0;
    /* The step's powers are taken at the midpoint speed with the mean
    ** acceleration, so that m_eff*a*v*dt is exactly the kinetic energy change
    ** 1/2 m_eff (v1^2 - v0^2): the audit's kinetic term closes exactly. */
    d->v = 0.5 * (v0 + v1);
    d->a = (v1 - v0) / dt;
    d->wheel_speed = hev_driveline_wheel_speed(&veh->driveline, d->v);
    if (v0 == 0.0 && v1 == 0.0) {
        /* at rest the brakes hold the vehicle: no tractive demand */
        d->wheel_force = 0.0;
    } else {
        d->wheel_force = hev_body_tractive_force(&veh->body, m_eff, d->v, d->a, grade);
    }
    d->wheel_torque = hev_driveline_torque_from_force(&veh->driveline, d->wheel_force);
}

/* ---- helpers ------------------------------------------------------------- */

void hev_pt_memo_clear(hev_pt_memo *m)
{
    if (m)
        memset(m, 0, sizeof *m);
}

double hev_pt_op_speed(const hev_vehicle *veh, double p)
{
    return hev_table1d_eval(&veh->op_line, p);
}

unsigned hev_pt_engine_run(const hev_vehicle *veh, hev_pt_memo *memo, double w, double tau_load,
                           hev_eval *ev)
{
    const hev_engine_def *eng = &veh->engine;
    double tau_acc = hev_engine_access_torque(eng, w); /* Eq. 3.10 */
    double tau_map = tau_load + tau_acc;
    double g[HEV_SPECIES_COUNT];
    /* Eqs. 3.15-3.19 with the hot factors lambda_x (cold starts: sim.c) */
    unsigned f = hev_engine_emission_rates_memo(eng, tau_map, w, veh->lambda_hot, g,
                                                memo ? memo->rates : NULL);
    if (f & HEV_LOOKUP_INFEASIBLE)
        return f;
    double fuel = g[HEV_SPECIES_FUEL] * 1e-3; /* g/s -> kg/s */
    ev->engine_on = true;
    ev->eng_speed = w;
    ev->eng_torque = tau_load;
    ev->p_engine = tau_load * w;
    ev->fuel_kg_s = fuel;
    ev->p_fuel = fuel * eng->fuel.lhv;
    for (int i = 0; i < HEV_SPECIES_COUNT; ++i)
        ev->emis_g_s[i] = g[i];
    ev->co2_g_s = fuel * veh->co2_per_kg_fuel * 1e3;
    /* The fuel energy not delivered as brake power (map torque includes the
    ** engine's own accessories) is the engine's loss. */
    ev->loss.engine = ev->p_fuel - tau_map * w;
    ev->loss.accessory += tau_acc * w;
    if ((f & HEV_LOOKUP_OUT_OF_RANGE) && veh->fuel_top_power > 0.0 &&
        tau_map * w > veh->fuel_top_power)
        ev->flags |= HEV_PT_MAP_EXTRAPOLATED;
    return f;
}

int hev_pt_gear_adjust(const hev_vehicle *veh, const hev_shift_def *sh, int k, double w_fd,
                       double tau_fd, hev_tmax_fn tmax)
{
    const hev_gearbox_def *gb = &veh->gearbox;
    while (k < gb->n_gears && hev_gearbox_ratio(gb, k) * w_fd > sh->w_in_max)
        ++k;
    for (; k > 1 && tau_fd > 0.0; --k) {
        const double g = hev_gearbox_ratio(gb, k);
        if (tau_fd / (g * hev_gearbox_eta(gb, k)) <= tmax(veh, g * w_fd) ||
            hev_gearbox_ratio(gb, k - 1) * w_fd > sh->w_in_max)
            break;
    }
    return k;
}

double hev_pt_hybrid_begin(const hev_vehicle *veh, double p_engine, hev_eval *ev)
{
    hev_pt_eval_clear(ev);
    ev->loss.accessory = veh->accessory_power;
    double p = p_engine;
    if (p_engine >= 0.0 && p > veh->p_engine_max) {
        p = veh->p_engine_max;
        ev->flags |= HEV_PT_ENGINE_LIMIT;
        ev->feasible = false;
    }
    return p;
}

void hev_pt_hybrid_close(const hev_vehicle *veh, const hev_pt_state *st, hev_eval *ev)
{
    ev->p_batt = -(ev->p_mot_elec + veh->accessory_power);
    if (ev->p_batt < -st->p_store_discharge_max * (1.0 + 1e-12) ||
        ev->p_batt > st->p_store_charge_max * (1.0 + 1e-12)) {
        ev->flags |= HEV_PT_STORE_LIMIT;
        ev->feasible = false;
    }
}

void hev_pt_shift_input_set(hev_shift_input *in, hev_shift_source source, hev_tmax_fn eng,
                            hev_tmax_fn mot, const hev_vehicle *veh)
{
    memset(in, 0, sizeof *in);
    in->source = source;
    in->tc_locked = true;
    in->s_r = 1.0;
    in->eng_tmax = eng;
    in->eng_ctx = eng ? veh : NULL;
    in->mot_tmax = mot;
    in->mot_ctx = mot ? veh : NULL;
}

int hev_pt_rule_gear(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                     const hev_shift_def *sh, hev_shift_input *in, double w_fd, double tau_fd)
{
    const int n = veh->gearbox.n_gears;
    hev_shift_state ss;
    hev_shift_state_init(&ss, st->gear < 1 ? 1 : (st->gear > n ? n : st->gear));
    const double dt = d->dt > 0.0 ? d->dt : 1.0;
    ss.steps_in_gear = (long)floor(st->gear_time / dt + 0.5);
    double w_in = 0.0, tau_in = 0.0;
    if (tau_fd > 0.0)
        hev_gearbox_backward(&veh->gearbox, ss.gear, w_fd, tau_fd, &w_in, &tau_in);
    in->w_out = w_fd;
    in->tau_in = tau_in > 0.0 ? tau_in : 0.0;
    hev_shift_output out;
    if (hev_shift_step(sh, &ss, in, dt, &out) != HEV_OK)
        return ss.gear;
    return out.gear;
}

/* Motor at torque tau (N*m) geared to the wheels; friction brake force
** f_brake (N, >= 0). Fills the dependent fields. */
static void motor_set(const hev_vehicle *veh, const hev_demand *d, double tau, double f_brake,
                      hev_eval *ev)
{
    const hev_driveline_def *dl = &veh->driveline;
    double wm = ev->mot_speed;
    ev->mot_torque = tau;
    ev->p_mot_elec = hev_motor_drive_power(&veh->motor, tau, wm);
    /* motor.h: loss = P_elec - P_mech (hev_motor_loss_power), without a
    ** second map look-up */
    ev->loss.motor = ev->p_mot_elec - tau * wm;
    double tw = hev_driveline_wheel_torque(dl, tau * veh->motor_ratio);
    ev->wheel_force = hev_driveline_force_from_torque(dl, tw);
    ev->loss.final_drive = hev_driveline_loss(dl, tw, d->wheel_speed);
    ev->brake_force = f_brake;
    ev->loss.friction_brake = f_brake * d->v;
    double net = ev->wheel_force - f_brake;
    double miss = d->wheel_force - net;
    /* a shortfall is a traction deficit (or unmet braking) beyond round-off */
    double tol = 1e-9 * (fabs(d->wheel_force) + 1.0);
    ev->shortfall_force = fabs(miss) > tol ? fabs(miss) : 0.0;
    if (ev->shortfall_force > 0.0) {
        ev->flags |= HEV_PT_SHORTFALL;
        ev->feasible = false;
    }
}

/* Electrical power (W) a motor braking with torque magnitude t feeds the bus
** (Eqs. 3.30, 3.36). */
static double regen_out(const hev_motor_def *m, double wm, double t)
{
    return -hev_motor_drive_power(m, -t, wm);
}

/*
** Largest regenerating torque magnitude (<= tmax) whose electrical output
** (W fed to the bus) is at most pmax. The output w*t - P_loss(t) is concave
** in t: at low speed it peaks and then falls, and beyond the peak more
** braking torque would draw power from the bus (plugging). Braking there only
** wastes energy, so regen stays within [0, t_peak] and the friction brakes
** take the rest; on [0, t_peak] the output rises, so bisection is sound.
** Only evaluated at the limits (peak search only when the output falls at tmax).
*/
static double regen_torque_for_power(const hev_motor_def *m, double wm, double tmax, double pmax)
{
    double cap = tmax;
    const double f_tmax = regen_out(m, wm, tmax);
    double f_cap = f_tmax;
    if (f_tmax < regen_out(m, wm, tmax * (1.0 - 1e-6))) {
        const double gr = 0.6180339887498949; /* golden-section search for the peak */
        double a = 0.0, b = tmax;
        double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
        double f1 = regen_out(m, wm, x1), f2 = regen_out(m, wm, x2);
        for (int i = 0; i < 60; ++i) {
            if (f1 < f2) {
                a = x1; x1 = x2; f1 = f2;
                x2 = a + gr * (b - a);
                f2 = regen_out(m, wm, x2);
            } else {
                b = x2; x2 = x1; f2 = f1;
                x1 = b - gr * (b - a);
                f1 = regen_out(m, wm, x1);
            }
        }
        cap = a;
        f_cap = regen_out(m, wm, cap);
    }
    if (f_cap <= pmax)
        return cap;
    double lo = 0.0, hi = cap;
    bool lo_tested = false;
    for (int i = 0; i < 60; ++i) {
        double mid = 0.5 * (lo + hi);
        /* converged to adjacent doubles: every further pass repeats this one */
        if (mid == hi || (mid == lo && lo_tested))
            break;
        if (regen_out(m, wm, mid) <= pmax) {
            lo = mid;
            lo_tested = true;
        } else {
            hi = mid;
        }
    }
    return lo;
}

static void motor_drive(const hev_vehicle *veh, const hev_demand *d, double regen_elec_max,
                        hev_eval *ev);

/* True when the drive memo holds the point of (veh, d, regen room):
** braking reads the room, propelling does not. */
static bool drive_memo_hit(const hev_pt_drive_memo *m, const hev_vehicle *veh,
                           const hev_demand *d, double regen_elec_max)
{
    return m->veh == veh && memcmp(&m->d, d, sizeof *d) == 0 &&
           (d->wheel_force >= 0.0 ||
            memcmp(&m->regen_max, &regen_elec_max, sizeof regen_elec_max) == 0);
}

void hev_pt_motor_drive(const hev_vehicle *veh, hev_pt_memo *memo, const hev_demand *d,
                        double regen_elec_max, hev_eval *ev)
{
    hev_pt_drive_memo *m = memo ? memo->drive : NULL;
    const double acc = ev->loss.accessory; /* the one field a caller may have set */
    if (m && drive_memo_hit(m, veh, d, regen_elec_max)) {
        *ev = m->ev;
        ev->loss.accessory = acc;
        return;
    }
    /* propelling, the point is the same from run to run: the step memo's */
    hev_pt_step_memo *sm = d->wheel_force >= 0.0 ? hev_pt_step_slot_of(memo, d) : NULL;
    if (sm && (sm->have & 2u)) {
        *ev = sm->point;
        ev->loss.accessory = acc;
    } else {
        motor_drive(veh, d, regen_elec_max, ev);
        if (sm) {
            sm->point = *ev;
            sm->have |= 2u;
        }
    }
    if (m) {
        m->veh = veh;
        m->d = *d;
        m->regen_max = regen_elec_max;
        m->ev = *ev;
    }
}

static void motor_drive(const hev_vehicle *veh, const hev_demand *d, double regen_elec_max,
                        hev_eval *ev)
{
    const hev_driveline_def *dl = &veh->driveline;
    const hev_motor_def *m = &veh->motor;
    double gm = veh->motor_ratio;
    double wm = gm * hev_driveline_shaft_speed(dl, d->v);
    ev->mot_speed = wm;
    double tw_dem = hev_driveline_torque_from_force(dl, d->wheel_force);
    if (d->wheel_force >= 0.0) {
        double tau = hev_driveline_shaft_torque(dl, tw_dem) / gm;
        ev->mot_torque_demand = tau;
        double tmax = hev_motor_max_torque(m, wm);
        if (tau > tmax) {
            tau = tmax;
            ev->flags |= HEV_PT_MOTOR_LIMIT;
        }
        motor_set(veh, d, tau, 0.0, ev);
        return;
    }
    /* braking: regen within the motor envelope and the bus's room, friction
    ** the rest (brakes.h blending) */
    double tr = hev_motor_max_regen_torque(m, wm);
    if (regen_elec_max < 0.0)
        regen_elec_max = 0.0;
    double tr_bus = regen_torque_for_power(m, wm, tr, regen_elec_max);
    if (tr_bus < tr)
        ev->flags |= HEV_PT_STORE_LIMIT;
    double regen_wheel_max = fabs(hev_driveline_wheel_torque(dl, -tr_bus * gm));
    hev_brake_in bin = {tw_dem, d->v, d->wheel_speed, regen_wheel_max};
    hev_brake_out bout;
    hev_brake_blend(&veh->brakes, &bin, &bout);
    double tau = hev_driveline_shaft_torque(dl, bout.regen_torque) / gm;
    if (tau < -tr_bus) /* round-off guard on the envelope */
        tau = -tr_bus;
    ev->mot_torque_demand = hev_driveline_shaft_torque(dl, tw_dem) / gm;
    double f_brake = hev_driveline_force_from_torque(dl, -bout.friction_torque);
    motor_set(veh, d, tau, f_brake, ev);
    /* the friction brake takes exactly what regen does not (unless saturated) */
    if (bout.unmet <= 0.0) {
        double fb = ev->wheel_force - d->wheel_force;
        if (fb >= 0.0) {
            ev->brake_force = fb;
            ev->loss.friction_brake = fb * d->v;
            ev->shortfall_force = 0.0;
            ev->flags &= ~(unsigned)HEV_PT_SHORTFALL;
        }
    }
}

void hev_pt_motor_limit_draw(const hev_vehicle *veh, const hev_demand *d, double p_elec_max,
                             hev_eval *ev)
{
    const hev_motor_def *m = &veh->motor;
    double wm = ev->mot_speed;
    if (ev->p_mot_elec <= p_elec_max)
        return;
    ev->flags |= HEV_PT_STORE_LIMIT;
    /* a regenerating (or idle) motor feeds the bus: less regen would only
    ** draw more; what the store still cannot give is accessory load
    ** (shed by the simulation, docs/simulation.md) */
    if (ev->mot_torque <= 0.0)
        return;
    double tau;
    if (hev_motor_drive_power(m, 0.0, wm) > p_elec_max) {
        tau = 0.0;
    } else {
        double lo = 0.0, hi = ev->mot_torque;
        for (int i = 0; i < 60; ++i) {
            double mid = 0.5 * (lo + hi);
            if (hev_motor_drive_power(m, mid, wm) <= p_elec_max)
                lo = mid;
            else
                hi = mid;
        }
        tau = lo;
    }
    motor_set(veh, d, tau, ev->brake_force, ev);
}

void hev_pt_classify(const hev_demand *d, hev_eval *ev)
{
    const double thr = 200.0; /* W: store "idle" band for the mode statistics */
    if (d->v <= 1e-6 && d->a <= 1e-9)
        ev->mode = HEV_MODE_STANDSTILL;
    else if (!ev->engine_on)
        ev->mode = d->wheel_force < 0.0 ? HEV_MODE_REGEN : HEV_MODE_ELECTRIC;
    else if (ev->p_batt > thr)
        ev->mode = HEV_MODE_CHARGE;
    else if (ev->p_batt < -thr)
        ev->mode = HEV_MODE_ASSIST;
    else
        ev->mode = HEV_MODE_ENGINE;
}
