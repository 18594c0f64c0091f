/*
** vehicle.c - a vehicle's defaults per architecture and the precomputation
** done once at load (see vehicle.h, docs/vehicles.md): the data the
** powertrains and strategies read. Reading vehicle files is in
** src/io/vehicle_io.c.
*/
#include "hevsim/vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "hevsim/units.h"
#include "powertrains/pt_internal.h"

/* ---- defaults ------------------------------------------------------------- */

/* Every component at its default and the architecture's components and
** default strategy switched on (see vehicle.h). */
hev_vehicle *hev_vehicle_new(hev_arch arch)
{
    hev_vehicle *v = calloc(1, sizeof *v);
    if (!v)
        return NULL;
    snprintf(v->name, sizeof v->name, "%s", hev_arch_name(arch) ? hev_arch_name(arch) : "?");
    v->arch = arch;
    v->body = hev_body_def_default();
    v->driveline = hev_driveline_def_default();
    v->brakes = hev_brake_def_default();
    v->driver = hev_driver_def_default();
    v->engine = hev_engine_def_default();
    v->generator = hev_motor_def_default();
    v->motor = hev_motor_def_default();
    v->gen_ratio = 1.0;
    v->motor_ratio = 1.0;
    v->temperature = 25.0 + HEV_CELSIUS_K;
    hev_battery_def bd = hev_battery_def_default();
    v->soc_initial = 0.6;
    hev_store_init_battery(&v->store, &bd, v->soc_initial, v->temperature);
    v->gearbox = hev_gearbox_def_default();
    v->shift = hev_shift_def_default();
    v->torque_converter = hev_tc_def_default();
    v->planetary = hev_planetary_def_default();
    v->ecvt = hev_ecvt_def_default();
    v->accessory_power = 300.0;
    v->alternator_eff = 0.6;
    v->soc_min = 0.3;
    v->soc_max = 0.8;
    v->ems = hev_ems_params_default();
    switch (arch) {
    case HEV_ARCH_CONVENTIONAL:
        v->has_engine = v->has_gearbox = true;
        v->ems.kind = HEV_EMS_ENGINE;
        break;
    case HEV_ARCH_SERIES:
        v->has_engine = v->has_generator = v->has_motor = v->has_store = true;
        v->ems.kind = HEV_EMS_THERMOSTAT;
        break;
    case HEV_ARCH_PARALLEL:
        v->has_engine = v->has_motor = v->has_store = v->has_gearbox = true;
        v->has_torque_converter = v->has_planetary = true;
        v->ems.kind = HEV_EMS_RULE;
        break;
    case HEV_ARCH_POWER_SPLIT:
        v->has_engine = v->has_generator = v->has_motor = v->has_store = v->has_ecvt = true;
        v->ems.kind = HEV_EMS_RULE;
        break;
    case HEV_ARCH_IDEAL_PARALLEL:
        v->has_engine = v->has_motor = v->has_store = true;
        v->ems.kind = HEV_EMS_RULE;
        break;
    case HEV_ARCH_P2:
        v->has_engine = v->has_motor = v->has_store = v->has_gearbox = true;
        v->ems.kind = HEV_EMS_RULE;
        break;
    case HEV_ARCH_BEV:
    default:
        v->has_motor = v->has_store = true;
        v->ems.kind = HEV_EMS_ELECTRIC;
        break;
    }
    return v;
}

void hev_vehicle_free(hev_vehicle *veh)
{
    free(veh);
}

/* ---- precomputation ------------------------------------------------------------ */

/*
** Validates every component the vehicle has; a complaint is named by the
** component ("motor: ...") and keeps the component's key when it gives one.
*/
static hev_status validate_components(const hev_vehicle *veh, hev_error *err)
{
    hev_error e;
    hev_error_clear(&e);
#define VALIDATE(call, what)                                                             \
    do {                                                                                 \
        if ((call) != HEV_OK)                                                            \
            return hev_error_set(err, e.status, veh->path, 0, 0, e.key[0] ? e.key : what, \
                                 "%s: %s", what, e.message);                             \
    } while (0)
    VALIDATE(hev_body_def_validate(&veh->body, &e), "body");
    VALIDATE(hev_driveline_def_validate(&veh->driveline, &e), "driveline");
    VALIDATE(hev_brake_def_validate(&veh->brakes, &e), "brakes");
    VALIDATE(hev_driver_def_validate(&veh->driver, &e), "driver");
    VALIDATE(hev_ems_params_validate(&veh->ems, &e), "ems");
    if (veh->has_engine)
        VALIDATE(hev_engine_def_validate(&veh->engine, &e), "engine");
    if (veh->has_motor)
        VALIDATE(hev_motor_def_validate(&veh->motor, &e), "motor");
    if (veh->has_generator)
        VALIDATE(hev_motor_def_validate(&veh->generator, &e), "generator");
    if (veh->has_store)
        VALIDATE(hev_store_validate(&veh->store, &e), "store");
    if (veh->has_gearbox)
        VALIDATE(hev_gearbox_def_validate(&veh->gearbox, &e), "gearbox");
#undef VALIDATE
    return HEV_OK;
}

/* Checks the vehicle's own numbers: the SOC window, the initial SOC and
** the accessory load. */
static hev_status validate_vehicle_numbers(const hev_vehicle *veh, hev_error *err)
{
    if (!(veh->soc_min >= 0.0 && veh->soc_min < veh->soc_max && veh->soc_max <= 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "soc_min",
                             "need 0 <= soc_min < soc_max <= 1");
    if (!(veh->soc_initial >= 0.0 && veh->soc_initial <= 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "soc_initial",
                             "must be in [0, 1]");
    if (!(veh->accessory_power >= 0.0 && isfinite(veh->accessory_power)))
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "accessory_power_w",
                             "must be >= 0");
    return HEV_OK;
}

/*
** Rotating inertia at the wheels: wheels + final drive + (series, BEV)
** the traction motor reflected through its reduction + (stepped gearbox)
** the gearbox's own inertia at its output (J_gr of Eq. 3.76). What turns
** faster in a lower gear (converter turbine, a coupled engine) is gear
** dependent: the simulation adds it per step (hev_pt_rotating_mass). Then
** the equivalent translational mass.
*/
static void prepare_inertia(hev_vehicle *veh)
{
    double j_up = 0.0;
    if (veh->has_motor && (veh->arch == HEV_ARCH_SERIES || veh->arch == HEV_ARCH_BEV))
        j_up = veh->motor.inertia * veh->motor_ratio * veh->motor_ratio;
    if (veh->has_gearbox &&
        (veh->arch == HEV_ARCH_CONVENTIONAL || veh->arch == HEV_ARCH_PARALLEL ||
         veh->arch == HEV_ARCH_P2))
        j_up += veh->gearbox.j_gear;
    veh->j_wheels = hev_driveline_inertia_at_wheels(&veh->driveline, j_up);
    veh->m_eff = hev_body_equiv_mass(&veh->body, veh->j_wheels, veh->driveline.wheel_radius);
}

/* The tyres' limits on the level (body.h): every evaluation scales them by
** the cosine of its slope (each of the three axle formulas is linear in the
** normal load m g cos(theta)). */
static void prepare_traction(hev_vehicle *veh)
{
    veh->f_traction_flat = hev_body_traction_limit(&veh->body, 0.0);
    veh->f_brake_flat = veh->body.mu * veh->body.mass * HEV_G0;
}

/*
** A line given in the file: every point up to the engine's reach (p_top,
** the top of the derived best line) must be feasible; the top power is
** where the line meets full load.
*/
static hev_status check_given_line(hev_vehicle *veh, double p_top, hev_error *err)
{
    veh->p_engine_max = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        double p = p_top * i / 1000.0;
        double w = hev_table1d_eval(&veh->op_line, p);
        double tau = w > 0.0 ? p / w : 0.0;
        const double acc = hev_engine_access_torque(&veh->engine, w); /* used twice */
        double tmax = hev_engine_max_torque(&veh->engine, w) - acc;
        if (tau > tmax)
            break;
        double kg;
        unsigned f = hev_engine_fuel_rate(&veh->engine, tau + acc, w, &kg);
        if (f & HEV_LOOKUP_INFEASIBLE)
            return hev_error_set(err, HEV_ERR_INFEASIBLE, veh->path, 0, 0,
                                 "operating_line",
                                 "the line passes an infeasible engine point at %.2f kW, "
                                 "%.0f rpm", p / 1e3, w * HEV_RADS_TO_RPM);
        veh->p_engine_max = p;
    }
    return HEV_OK;
}

/* The engine's operating line (derived, or the file's checked) and the
** largest brake power on it. */
static hev_status prepare_engine_line(hev_vehicle *veh, hev_error *err)
{
    hev_table1d best;
    hev_status s = hev_engine_operating_line(&veh->engine, &best);
    if (s != HEV_OK)
        return hev_error_set(err, s, veh->path, 0, 0, "engine",
                             "cannot derive the engine's operating line");
    double p_top = best.x[best.n - 1];
    if (veh->op_line_given)
        return check_given_line(veh, p_top, err);
    veh->op_line = best;
    veh->p_engine_max = p_top;
    return HEV_OK;
}

/* The point of best brake efficiency on the operating line (400 steps up
** to its largest power). */
static void prepare_engine_best(hev_vehicle *veh)
{
    veh->p_engine_best = 0.0;
    veh->eta_engine_best = 0.0;
    for (int i = 0; i < 400; ++i) {
        double p = veh->p_engine_max * (i + 1) / 400.0;
        double w = hev_table1d_eval(&veh->op_line, p);
        double eta = hev_engine_brake_efficiency(&veh->engine, p / w, w);
        if (eta > veh->eta_engine_best) {
            veh->eta_engine_best = eta;
            veh->p_engine_best = p;
        }
    }
}

/* Everything the engine's evaluations read: operating line, best point,
** fuel map top, CO2 per kg of fuel and the hot temperature factors (zero
** powers without an engine). */
static hev_status prepare_engine(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_engine) {
        veh->p_engine_max = 0.0;
        veh->p_engine_best = 0.0;
        veh->eta_engine_best = 0.0;
        veh->co2_per_kg_fuel = 0.0;
        return HEV_OK;
    }
    hev_status s = prepare_engine_line(veh, err);
    if (s != HEV_OK)
        return s;
    prepare_engine_best(veh);
    veh->fuel_top_power = veh->engine.fuel_model == HEV_FUEL_MODEL_TABLE &&
                                  veh->engine.fuel_axis == HEV_FUEL_AXIS_POWER
                              ? veh->engine.fuel_map.x[veh->engine.fuel_map.nx - 1]
                              : 0.0;
    veh->co2_per_kg_fuel = hev_fuel_co2_per_kg(&veh->engine.fuel);
    for (int k = 0; k < HEV_SPECIES_COUNT; ++k)
        veh->lambda_hot[k] =
            hev_engine_temp_factor(&veh->engine, (hev_species)k, veh->engine.t_thermostat);
    return HEV_OK;
}

/*
** The store's window and initial state: the vehicle's SOC window narrows
** the battery's own (the store's power limits then keep every step inside
** it), and the initial SOC must lie in it.
*/
static hev_status prepare_store(hev_vehicle *veh, hev_error *err)
{
    if (!veh->has_store)
        return HEV_OK;
    if (veh->store.kind == HEV_STORE_BATTERY) {
        hev_battery_def *bd = &veh->store.def.battery;
        if (veh->soc_min > bd->soc_min)
            bd->soc_min = veh->soc_min;
        if (veh->soc_max < bd->soc_max)
            bd->soc_max = veh->soc_max;
    }
    if (veh->soc_initial < veh->soc_min || veh->soc_initial > veh->soc_max)
        return hev_error_set(err, HEV_ERR_VALUE, veh->path, 0, 0, "soc_initial",
                             "%.3f is outside the SOC window [%.3f, %.3f]", veh->soc_initial,
                             veh->soc_min, veh->soc_max);
    if (veh->store.kind == HEV_STORE_BATTERY)
        veh->store.state.battery = hev_battery_state_init(veh->soc_initial, veh->temperature);
    else
        veh->store.state.ultracap =
            hev_ultracap_state_at_soc(&veh->store.def.ultracap, veh->soc_initial,
                                      veh->temperature);
    return HEV_OK;
}

/* Validates, then precomputes in order: inertia, engine, store, and last
** the architecture's own preparation. */
hev_status hev_vehicle_prepare(hev_vehicle *veh, hev_error *err)
{
    const hev_pt_ops *ops = hev_pt_ops_for(veh->arch);
    if (!ops)
        return hev_error_set(err, HEV_ERR_MODE, veh->path, 0, 0, "architecture",
                             "architecture '%s' is not implemented yet",
                             hev_arch_name(veh->arch));
    hev_status s;
    if ((s = validate_components(veh, err)) != HEV_OK ||
        (s = validate_vehicle_numbers(veh, err)) != HEV_OK)
        return s;
    prepare_inertia(veh);
    prepare_traction(veh);
    hev_tc_def_prepare(&veh->torque_converter); /* (the default one without a converter) */
    if ((s = prepare_engine(veh, err)) != HEV_OK || (s = prepare_store(veh, err)) != HEV_OK)
        return s;
    return ops->prepare ? ops->prepare(veh, err) : HEV_OK;
}

/* ---- read-only accessors (vehicle.h) ---------------------------------------- */

const char *hev_vehicle_name(const hev_vehicle *veh) { return veh->name; }
const char *hev_vehicle_path(const hev_vehicle *veh) { return veh->path; }
hev_arch hev_vehicle_arch(const hev_vehicle *veh) { return veh->arch; }
double hev_vehicle_mass(const hev_vehicle *veh) { return veh->body.mass; }
bool hev_vehicle_has_engine(const hev_vehicle *veh) { return veh->has_engine; }
bool hev_vehicle_has_store(const hev_vehicle *veh) { return veh->has_store; }
bool hev_vehicle_has_motor(const hev_vehicle *veh) { return veh->has_motor; }
bool hev_vehicle_has_gearbox(const hev_vehicle *veh) { return veh->has_gearbox; }

const hev_engine_def *hev_vehicle_engine(const hev_vehicle *veh)
{
    return veh->has_engine ? &veh->engine : NULL;
}

double hev_vehicle_engine_idle_speed(const hev_vehicle *veh)
{
    return veh->has_engine ? veh->engine.w_idle : 0.0;
}

double hev_vehicle_engine_max_speed(const hev_vehicle *veh)
{
    return veh->has_engine ? veh->engine.w_max : 0.0;
}
