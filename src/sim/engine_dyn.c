/*
** engine_dyn.c - the engine's states in the dynamic run (engine_dyn.h,
** docs/dynamic.md): the seed's state machine (engine.h, Eqs. 3.1-3.21) in
** the loop, on the powertrain's quasi-static operating points.
*/
#include "sim/engine_dyn.h"

#include <math.h>
#include <string.h>

#include "hevsim/motor.h"
#include "hevsim/numerics.h"

/* Example 3.1's cranking torque, N*m (the seed's motor/generator). */
#define CRANK_TORQUE_SEED 50.0
/* The crank torque is at least this multiple of the larger of the engine's
** breakaway torque and its drag at the firing speed, so that every engine
** fires (documented choice). */
#define CRANK_MARGIN 1.5
/* A conventional car's 12 V starter: electrical -> crankshaft efficiency
** (documented choice: a typical permanent-magnet starter at cranking load). */
#define STARTER_EFF 0.5
/* Up to speed: idle after firing gives way to load from this share of w_idle. */
#define READY_SHARE 0.9

/* The machine that cranks the engine and its speed ratio to the crankshaft;
** its rotor inertia, geared to the crankshaft, joins the engine's
** (J_eng + k^2 J_mot, Eqs. 3.57 and 3.60 for the planetary's mode 110). */
static void crank_machine(dyn_engine *de, const hev_vehicle *veh)
{
    de->crank_motor = NULL;
    de->k_crank = 1.0;
    de->crank_is_generator = false;
    if (veh->arch == HEV_ARCH_SERIES && veh->has_generator) {
        de->crank_motor = &veh->generator;
        de->k_crank = veh->gen_ratio;
        de->crank_is_generator = true;
    } else if (veh->arch == HEV_ARCH_POWER_SPLIT && veh->has_generator) {
        de->crank_motor = &veh->generator; /* MG1 on the sun, ring held by the wheels */
        de->k_crank = (veh->ecvt.n_ring + veh->ecvt.n_sun) / veh->ecvt.n_sun;
        de->crank_is_generator = true;
    } else if (veh->arch == HEV_ARCH_PARALLEL && veh->has_motor) {
        de->crank_motor = &veh->motor; /* mode 110: sun -> carrier, ring stationary */
        de->k_crank = (veh->planetary.n_ring + veh->planetary.n_sun) / veh->planetary.n_sun;
    } else if (veh->arch == HEV_ARCH_P2 && veh->has_motor) {
        /* the motor, through the slipping disconnect clutch while it drives
        ** the wheels: its rotor is on the far side of the slip, not geared */
        de->crank_motor = &veh->motor;
        de->crank_clutch = true;
        return;
    }
    if (de->crank_motor)
        de->def.inertia += de->k_crank * de->k_crank * de->crank_motor->inertia;
}

void dyn_engine_init(dyn_engine *de, const hev_vehicle *veh, double temp)
{
    memset(de, 0, sizeof *de);
    de->active = veh->has_engine;
    if (!de->active)
        return;
    de->def = veh->engine;
    de->j_free = veh->engine.inertia;
    de->tied = true;
    crank_machine(de, veh);
    de->j_tied = de->def.inertia;
    if (veh->arch != HEV_ARCH_PARALLEL)
        de->j_free = de->j_tied;
    const hev_engine_def *e = &veh->engine;
    const double t_hot = e->t_thermostat;
    /* to turn, it must beat the breakaway torque; to fire, the drag up to w_fire */
    const double drag = hev_fmax(hev_engine_breakaway_torque(e, t_hot),
                             hev_engine_cct(e, e->w_fire, t_hot) +
                                 hev_engine_access_torque(e, e->w_fire));
    de->crank_torque = hev_fmax(CRANK_TORQUE_SEED, CRANK_MARGIN * drag);
    de->starter_eff = STARTER_EFF;
    hev_engine_state_init(&de->def, &de->st, temp);
}

/* The operating line's power at speed w (bisection on the line, which
** rises with power), W. */
static double line_power_at(const hev_vehicle *veh, double w)
{
    double lo = 0.0, hi = veh->p_engine_max;
    if (w <= hev_table1d_eval(&veh->op_line, lo))
        return lo;
    if (w >= hev_table1d_eval(&veh->op_line, hi))
        return hi;
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (hev_table1d_eval(&veh->op_line, mid) < w)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* The request moved along the operating line as far as the inertia allows. */
static double line_limited(const dyn_engine *de, const hev_vehicle *veh, double p_req, double dt)
{
    const hev_engine_def *e = &veh->engine;
    const double w0 = de->st.speed, J = de->j_tied;
    const double w_req = hev_table1d_eval(&veh->op_line, p_req);
    const double up = 0.5 * (hev_engine_max_torque(e, w0) - hev_engine_access_torque(e, w0));
    const double w_hi = w0 + (up > 0.0 ? up : 0.0) * dt / J;
    /* slowing down, the request stands: the engine gives the lower power at
    ** once, its shaft runs down on its own (run_on) */
    return w_req > w_hi ? line_power_at(veh, w_hi) : p_req;
}

double dyn_engine_gate(dyn_engine *de, const hev_vehicle *veh, double p_req, double dt)
{
    if (!de->active)
        return p_req;
    if (!(p_req >= 0.0))
        return -1.0;
    const bool on_line = veh->arch == HEV_ARCH_SERIES || veh->arch == HEV_ARCH_POWER_SPLIT;
    if (de->st.mode == HEV_ENGINE_ON ||
        (de->st.mode == HEV_ENGINE_IDLE && de->st.speed >= READY_SHARE * veh->engine.w_idle))
        return on_line ? line_limited(de, veh, p_req, dt) : p_req;
    return -1.0;
}

bool dyn_engine_starting(const dyn_engine *de)
{
    return de->active && de->starting;
}

bool dyn_engine_cranks(const dyn_engine *de, bool want_on)
{
    return de->active && want_on &&
           (de->st.mode == HEV_ENGINE_OFF || de->st.mode == HEV_ENGINE_CRANKING);
}

/* Energies of one apply, summed over the machine's sub-steps, J. */
typedef struct sub_sums {
    double fuel_kg, fuel_j, emis_g[HEV_SPECIES_COUNT], co2_g;
    double crank_mech_j, crank_elec_j, access_j, load_j, rot_j;
    double react_mech_j, react_elec_j; /* power split: MG2's part of the crank */
    double slip_j; /* P2: the disconnect clutch's slip while it cranks */
} sub_sums;

/* The crank machine's electrical energy for mechanical work w_j at mean
** engine speed wm over h (motor.h map at the machine's own speed). */
static double crank_electric(const dyn_engine *de, double tau, double wm, double h)
{
    if (!de->crank_motor)
        return tau * wm * h / de->starter_eff;
    const double p = hev_motor_elec_power(de->crank_motor, tau / de->k_crank, wm * de->k_crank);
    return hev_fmax(p, tau * wm) * h; /* a map never gives more than it takes */
}

/*
** The power-split car's crank on the move (Table 3.4's 110 does not apply:
** the ring turns with the wheels). MG1 on the sun gives tau_s = tau_c N_S/
** (N_R + N_S) at w_s = ((N_R + N_S) w_c - N_R w_r)/N_S (Willis), and the set
** pulls the ring back by tau_s N_R/N_S, which MG2 makes up so the wheels
** keep their torque (Eq. 3.50's speed relation and its torque balance,
** MODELS.md section 6: "MG1 starts the ICE"). The two shafts' powers sum to
** the crank's, tau_c w_c:
** the wheels' share comes through MG2. Each machine's electricity is read
** from its map (MG2's as the change at its speed); at rest (w_r = 0) it is
** the 110 crank.
*/
static void crank_split(const dyn_engine *de, const hev_vehicle *veh, double tau, double wm,
                        double h, sub_sums *s)
{
    const hev_ecvt_def *set = &veh->ecvt;
    const double ts = tau / de->k_crank, wr = de->ring_speed;
    const double ws = wm * de->k_crank - set->n_ring / set->n_sun * wr;
    const double p1 = hev_motor_elec_power(de->crank_motor, ts, ws);
    s->crank_elec_j += hev_fmax(p1, ts * ws) * h;
    const double tr = ts * set->n_ring / set->n_sun, t2 = tr / set->mg2_ratio;
    const double w2 = wr * set->mg2_ratio, t0 = de->mg2_torque;
    const double dp2 = hev_motor_elec_power(&veh->motor, t0 + t2, w2) -
                       hev_motor_elec_power(&veh->motor, t0, w2);
    s->react_mech_j += tr * wr * h;
    s->react_elec_j += hev_fmax(dp2, tr * wr) * h;
}

/* run_free's sub-steps over dt: of at most the governor's sample time. */
static int sub_steps(const hev_engine_def *d, double dt)
{
    return dt <= d->gov_ts * (1.0 + 1e-9) ? 1 : (int)ceil(dt / d->gov_ts - 1e-9);
}

/*
** The machine unloaded (off, cranking, idle) or idling against load_torque,
** in sub-steps of at most the governor's sample time, each booked from the
** machine's own torques: fuel in, crank work in, rotating energy, accessory
** and load work out; the remainder is the engine's loss (combustion and
** Eq. 3.2 friction).
*/
static hev_status run_free(dyn_engine *de, const hev_vehicle *veh, bool want_on,
                           double load_torque, double dt, sub_sums *s)
{
    if (!want_on && de->st.mode == HEV_ENGINE_OFF && de->st.speed == 0.0) {
        de->state_s[HEV_ENGINE_OFF] += dt; /* at rest and left there: nothing moves */
        return HEV_OK;
    }
    const int n = sub_steps(&de->def, dt);
    const double h = dt / n;
    hev_engine_inputs in;
    memset(&in, 0, sizeof in);
    in.run = want_on;
    const double tau_c = de->crank_motor ? de->crank_tau_step : de->crank_torque;
    in.starter_torque = tau_c;
    in.ambient_temp = veh->temperature;
    in.idle_load = load_torque;
    for (int i = 0; i < n; ++i) {
        const double w0 = de->st.speed;
        const hev_engine_mode m0 = de->st.mode;
        const bool cranked = want_on && (m0 == HEV_ENGINE_OFF || m0 == HEV_ENGINE_CRANKING);
        de->def.inertia = de->tied ? de->j_tied : de->j_free;
        const hev_engine_def *d = &de->def;
        de->st.coolant_temp = d->t_thermostat; /* hot maps: sim.c applies cold factors */
        if (want_on && m0 == HEV_ENGINE_OFF) {
            ++de->starts;
            de->starting = true;
        }
        hev_engine_outputs o;
        if (hev_engine_step(d, &de->st, &in, h, &o) != HEV_OK)
            return HEV_ERR_NUMERIC;
        const double w1 = de->st.speed, wm = 0.5 * (w0 + w1);
        if (cranked && de->crank_clutch) {
            /* the clutch passes the crank torque at the motor's speed (at
            ** least the engine's: at rest the motor turns with it, the
            ** gearbox in neutral); the slip tau (w_mot - w) is its loss */
            const double wc = hev_fmax(de->crank_w_mot, wm);
            s->crank_mech_j += tau_c * wm * h;
            s->crank_elec_j += crank_electric(de, tau_c, wc, h);
            s->slip_j += tau_c * (wc - wm) * h;
        } else if (cranked) {
            s->crank_mech_j += tau_c * wm * h;
            if (veh->arch == HEV_ARCH_POWER_SPLIT && de->crank_motor)
                crank_split(de, veh, tau_c, wm, h, s);
            else
                s->crank_elec_j += crank_electric(de, tau_c, wm, h);
        }
        s->fuel_kg += o.fuel_rate * h;
        s->fuel_j += o.fuel_power * h;
        for (int k = 1; k < HEV_SPECIES_COUNT; ++k)
            s->emis_g[k] += o.emissions_g_s[k] * h;
        s->co2_g += o.co2_g_s * h;
        s->access_j += o.torque_access * wm * h;
        if (o.mode == HEV_ENGINE_IDLE)
            s->load_j += load_torque * wm * h;
        s->rot_j += 0.5 * d->inertia * (w1 * w1 - w0 * w0);
        de->state_s[o.mode] += h;
        if (de->starting)
            de->start_fuel_kg += o.fuel_rate * h;
        if (o.mode == HEV_ENGINE_IDLE && w1 >= READY_SHARE * veh->engine.w_idle)
            de->starting = false; /* run up: the start is over */
    }
    return HEV_OK;
}

/* ev's engine part from the free run's sums (replacing the evaluation's). */
static void book_free(dyn_engine *de, const hev_vehicle *veh, const sub_sums *s,
                      double load_torque, bool eval_on, double dt, hev_eval *ev,
                      dyn_engine_book *bk)
{
    ev->fuel_kg_s = s->fuel_kg / dt;
    ev->p_fuel = s->fuel_j / dt;
    ev->emis_g_s[HEV_SPECIES_FUEL] = 1e3 * ev->fuel_kg_s;
    for (int k = 1; k < HEV_SPECIES_COUNT; ++k)
        ev->emis_g_s[k] = s->emis_g[k] / dt;
    ev->co2_g_s = s->co2_g / dt;
    ev->loss.engine = (s->fuel_j + s->crank_mech_j - s->rot_j - s->access_j - s->load_j) / dt;
    ev->loss.accessory += (s->access_j + s->load_j) / dt;
    /* MG2's part of a power-split crank (crank_split): its own loss */
    ev->p_batt -= s->react_elec_j / dt;
    ev->loss.motor += (s->react_elec_j - s->react_mech_j) / dt;
    ev->p_mot_elec += s->react_elec_j / dt;
    de->start_energy_j += s->react_elec_j;
    /* P2: the disconnect clutch slips while the motor cranks through it */
    ev->loss.transmission += s->slip_j / dt;
    const double crank_loss =
        (s->crank_elec_j - (s->crank_mech_j - s->react_mech_j) - s->slip_j) / dt;
    if (de->crank_motor) {
        ev->p_batt -= s->crank_elec_j / dt;
        if (de->crank_is_generator)
            ev->loss.generator += crank_loss;
        else
            ev->loss.motor += crank_loss;
    } else {
        bk->starter_j += s->crank_elec_j;
        ev->loss.motor += crank_loss; /* the starter is an electric motor */
    }
    de->start_energy_j += s->crank_elec_j;
    bk->rotating_j += s->rot_j;
    const bool running = de->st.mode == HEV_ENGINE_IDLE || de->st.mode == HEV_ENGINE_ON;
    ev->engine_on = running;
    ev->eng_speed = de->st.speed;
    ev->eng_torque = de->st.mode == HEV_ENGINE_IDLE ? load_torque : 0.0;
    ev->p_engine = s->load_j / dt;
    /* a conventional car's engine not running: the 12 V battery feeds the
    ** accessories (the powertrain booked them, conv_eval) */
    if (veh->arch == HEV_ARCH_CONVENTIONAL && !eval_on)
        bk->starter_j += veh->accessory_power * dt;
}

/* Power split: the ring's speed, which turns with MG2 through its gear. */
static double ring_speed_of(const hev_vehicle *veh, const hev_eval *ev)
{
    return ev->mot_speed / veh->ecvt.mg2_ratio;
}

/* The generator's (MG1's) speed with the engine at w_e: Willis' relation
** with the ring (power split, Eq. 3.50), or its gear (series). */
static double generator_speed(const hev_vehicle *veh, double w_e, const hev_eval *ev)
{
    if (veh->arch == HEV_ARCH_POWER_SPLIT)
        return hev_ecvt_mg1_speed(&veh->ecvt, w_e, ring_speed_of(veh, ev));
    return veh->gen_ratio * w_e;
}

/*
** The generator (MG1) of an engine on the operating line (series, power
** split) at the engine's own speed w1 where the evaluation put it at
** another: the line's speed (the engine runs down, faster, or lags a rise,
** slower), or the engine-off point's (the engine spins down after a stop,
** or up to idle after it fires). The generator keeps the evaluation's torque,
** so the ring and MG2 (or the traction motor) keep theirs, and turns at the
** speed the engine gives it; its electrical power there (spin loss
** included) replaces the evaluation's, so a run-down's kinetic energy is
** generated instead of lost in the engine. False (ev unchanged) where the
** machine's envelope or the store's window [p_lo, p_hi] (W, > 0 charges)
** cannot take that point.
*/
static bool generator_follows(const hev_vehicle *veh, double w1, double p_lo, double p_hi,
                              hev_eval *ev)
{
    const hev_motor_def *g = &veh->generator;
    const double tg = ev->gen_torque;
    const double wg = generator_speed(veh, w1, ev);
    const double lim =
        tg * wg < 0.0 ? hev_motor_max_regen_torque(g, wg) : hev_motor_max_torque(g, wg);
    if (!(fabs(tg) <= lim))
        return false;
    const double pe = hev_motor_drive_power(g, tg, wg);
    const double pb = ev->p_batt - (pe - ev->p_gen_elec);
    if (!isfinite(pe) || !(pb >= p_lo && pb <= p_hi))
        return false;
    ev->gen_speed = wg;
    ev->p_gen_elec = pe;
    ev->loss.generator = pe - tg * wg;
    ev->p_batt = pb;
    return true;
}

/*
** On (Eqs. 3.10-3.14) at the powertrain's point (speed wt, brake torque te):
** the inertia torque tau_a = J (w1 - w0)/dt is asked of the engine on top
** of load and accessories, limited by the torque reserve tau_max(wt) - te -
** tau_acc (the speed then lags the point), and the fuel is read at the
** whole torque. The rotating energy 1/2 J (w1^2 - w0^2) is booked; the
** engine's loss is the map's fuel power less the work it delivers.
*/
static void run_on(dyn_engine *de, const hev_vehicle *veh, double p_batt_min, double p_batt_max,
                   double dt, hev_eval *ev, dyn_engine_book *bk)
{
    const hev_engine_def *e = &veh->engine;
    const double J = de->j_free; /* seed-parallel: rotor_dyn books the motor */
    const double w0 = de->st.speed;
    const double wt = ev->eng_speed, te = ev->eng_torque;
    const double acc = hev_engine_access_torque(e, wt);
    const double want = J * (wt - w0) / dt, tmax = hev_engine_max_torque(e, wt);
    /* on the operating line (series, power split) the gate already bounded
    ** the speed's rise; what the engine's torque cannot give of it, the
    ** generator / MG1 gives from the bus (deficit d, at the machine's map
    ** efficiency neglected: documented). A geared engine lags instead. */
    const bool on_line = veh->arch == HEV_ARCH_SERIES || veh->arch == HEV_ARCH_POWER_SPLIT;
    double ta = on_line ? hev_fmin(want, 0.5 * (tmax - acc)) : hev_fmin(want, tmax - te - acc);
    ta = hev_fmax(ta, -(te + acc)); /* the shaft's energy feeds the load, never the map below 0 */
    double d = on_line && te + acc + ta > tmax ? (te + acc + ta - tmax) * wt : 0.0;
    const double room = ev->p_batt - p_batt_min; /* what the store can still give, W */
    if (d > 0.0 && d > 0.99 * room) { /* no more than the store can give: the speed lags */
        d = room > 0.0 ? 0.99 * room : 0.0;
        ta = tmax - te - acc + d / hev_fmax(wt, 1e-9);
    }
    double w1 = w0 + ta * dt / J;
    if (w1 < 0.0) {
        w1 = 0.0;
        ta = -J * w0 / dt;
    }
    double g[HEV_SPECIES_COUNT];
    if (hev_engine_emission_rates_memo(e, te + acc + ta - d / hev_fmax(wt, 1e-9), wt,
                                       veh->lambda_hot, g, de->rates) &
        HEV_LOOKUP_INFEASIBLE) { /* no fuel defined there: the speed holds */
        w1 = w0;
        ta = 0.0;
    } else {
        ev->fuel_kg_s = g[HEV_SPECIES_FUEL] * 1e-3;
        ev->p_fuel = ev->fuel_kg_s * e->fuel.lhv;
        for (int i = 0; i < HEV_SPECIES_COUNT; ++i)
            ev->emis_g_s[i] = g[i];
        ev->co2_g_s = ev->fuel_kg_s * veh->co2_per_kg_fuel * 1e3;
    }
    if (ta < want || d > 0.0)
        ev->flags |= HEV_PT_ENGINE_LIMIT;
    const double rot = 0.5 * J * (w1 * w1 - w0 * w0);
    ev->p_batt -= d;
    bk->rotating_j += rot;
    /* off the line's speed: the shaft delivers the evaluation's torque at
    ** its own speed, the generator takes the difference */
    const bool off_line = on_line && w1 != wt && w1 > 0.0 &&
                          generator_follows(veh, w1, p_batt_min, p_batt_max, ev);
    ev->loss.engine = ev->p_fuel - (te + acc) * wt - rot / dt + d;
    if (off_line) {
        ev->loss.engine -= te * (w1 - wt);
        ev->eng_speed = w1;
        ev->p_engine = te * w1;
    } else if (on_line && w1 > 0.0) { /* its speed is the state: the same power at that speed */
        ev->eng_torque = te * wt / w1;
        ev->eng_speed = w1;
    }
    de->st.mode = HEV_ENGINE_ON;
    de->st.speed = w1;
    de->starting = false;
    de->state_s[HEV_ENGINE_ON] += dt;
}

/*
** The crank's electrical draw, W, at crank torque tau (crankshaft) with the
** engine at speed w: P2 through its slipping clutch at the motor's speed
** (at least the engine's); the power split's MG1 and MG2 as crank_split
** books them; else the crank machine at its geared speed (crank_electric).
*/
static double crank_draw(const dyn_engine *de, const hev_vehicle *veh, double tau, double w)
{
    if (de->crank_clutch)
        return hev_motor_elec_power(de->crank_motor, tau, hev_fmax(de->crank_w_mot, w));
    if (veh->arch == HEV_ARCH_POWER_SPLIT) {
        sub_sums s;
        memset(&s, 0, sizeof s);
        crank_split(de, veh, tau, w, 1.0, &s);
        return s.crank_elec_j + s.react_elec_j;
    }
    return crank_electric(de, tau, w, 1.0);
}

/* The speed crank_torque_within takes the draw at (full torque tau, sub-step h). */
static double crank_draw_speed(const dyn_engine *de, const hev_vehicle *veh, double tau,
                               double h)
{
    double wc = hev_fmax(veh->engine.w_fire, de->st.speed);
    if (!de->crank_clutch)
        wc += 0.5 * tau * h / de->j_tied;
    return wc;
}

/*
** The crank torque of the step: the full crank torque unless its draw would
** take the store beyond what it can give (room, W); then the largest torque
** within it (bisection; the start takes longer; none with no room: the
** engine waits). The draw is taken at the highest speed a cranked sub-step
** can average: the firing speed (or the engine's, if higher), plus, but for
** P2 whose clutch sets the speed, half a sub-step's rise under the full
** torque (h = dt/n of run_free).
*/
static double crank_torque_within(const dyn_engine *de, const hev_vehicle *veh, double room,
                                  double h)
{
    const double tau = de->crank_torque;
    const double wc = crank_draw_speed(de, veh, tau, h);
    if (crank_draw(de, veh, tau, wc) <= room)
        return tau;
    double lo = 0.0, hi = tau;
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (crank_draw(de, veh, mid, wc) <= room)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

double dyn_engine_crank_reserve(const dyn_engine *de, const hev_vehicle *veh, bool want_on,
                                double dt)
{
    if (!de->crank_motor || !dyn_engine_cranks(de, want_on))
        return 0.0;
    const double tau = de->crank_torque;
    const double h = dt / sub_steps(&de->def, dt);
    const double p = crank_draw(de, veh, tau, crank_draw_speed(de, veh, tau, h));
    return p > 0.0 && isfinite(p) ? p : 0.0;
}

hev_status dyn_engine_apply(dyn_engine *de, const hev_vehicle *veh, bool want_on, double w_sync,
                            double p_batt_min, double p_batt_max, double dt, hev_eval *ev,
                            dyn_engine_book *bk)
{
    memset(bk, 0, sizeof *bk);
    if (!de->active)
        return HEV_OK;
    if (w_sync > 0.0 && ev->engine_on && (ev->flags & HEV_PT_ENGINE_IDLE) &&
        de->st.mode == HEV_ENGINE_ON) {
        /* shifting: the engine follows the new gear's speed, unloaded but for
        ** what its idle point drives (the alternator); re-read at that speed */
        const double load = ev->eng_torque, we = ev->eng_speed;
        ev->loss.accessory -= hev_engine_access_torque(&veh->engine, we) * we;
        ev->eng_speed = w_sync;
        if (ev->tc_pump_speed > 0.0)
            ev->tc_pump_speed = w_sync; /* the pump turns with the engine */
        ev->eng_torque = load;
        ev->p_engine = load * w_sync;
        ev->loss.accessory += hev_engine_access_torque(&veh->engine, w_sync) * w_sync +
                              load * (w_sync - we);
        ev->flags &= ~(unsigned)HEV_PT_ENGINE_IDLE;
        run_on(de, veh, p_batt_min, p_batt_max, dt, ev, bk);
        return HEV_OK;
    }
    if (ev->engine_on && !(ev->flags & HEV_PT_ENGINE_IDLE)) {
        run_on(de, veh, p_batt_min, p_batt_max, dt, ev, bk);
        return HEV_OK;
    }
    double load = 0.0;
    const bool eval_on = ev->engine_on;
    if (eval_on) { /* an idle point: the governor holds it, against its load */
        const double we = ev->eng_speed;
        load = ev->eng_torque > 0.0 ? ev->eng_torque : 0.0;
        ev->loss.accessory -= hev_engine_access_torque(&veh->engine, we) * we + load * we;
    }
    const bool split = veh->arch == HEV_ARCH_POWER_SPLIT && de->crank_motor;
    if (split) { /* the ring turns with the wheels: crank_split */
        de->ring_speed = ring_speed_of(veh, ev);
        de->mg2_torque = ev->mot_torque;
    }
    sub_sums s;
    memset(&s, 0, sizeof s);
    if (de->crank_clutch)
        de->crank_w_mot = fabs(ev->mot_speed);
    if (de->crank_motor && dyn_engine_cranks(de, want_on))
        de->crank_tau_step = crank_torque_within(de, veh, ev->p_batt - p_batt_min,
                                                 dt / sub_steps(&de->def, dt));
    hev_status st = run_free(de, veh, want_on, load, dt, &s);
    if (st != HEV_OK)
        return st;
    book_free(de, veh, &s, load, eval_on, dt, ev, bk);
    if (split && s.crank_mech_j > 0.0) { /* the machines as they crank (the record) */
        const hev_ecvt_def *set = &veh->ecvt;
        const double ts = de->crank_tau_step / de->k_crank;
        ev->gen_torque = ts;
        ev->gen_speed = generator_speed(veh, de->st.speed, ev);
        ev->mot_torque += ts * set->n_ring / set->n_sun / set->mg2_ratio;
    } else if ((veh->arch == HEV_ARCH_POWER_SPLIT || veh->arch == HEV_ARCH_SERIES) &&
               ev->gen_torque == 0.0 && de->st.speed > 0.0) {
        /* the generator turns with the engine: a series crank's (book_free
        ** booked its power), or an unloaded one (the engine spinning down
        ** after a stop, up to idle after it fires; without spin loss it
        ** draws nothing there either, so only the record's kinematics change) */
        if (s.crank_mech_j > 0.0)
            ev->gen_speed = generator_speed(veh, de->st.speed, ev);
        else
            generator_follows(veh, de->st.speed, p_batt_min, p_batt_max, ev);
    }
    return HEV_OK;
}
