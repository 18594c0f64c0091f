/*
** results_json.c - a run's results as JSON (results_json.h). The key order
** and the values are those `hevsim run --json` always printed (cJSON's own
** number format), with null for what the vehicle does not have.
*/
#include "hevsim/results_json.h"

#include <math.h>
#include <stdlib.h>

#include <cjson/cJSON.h>

#include "hevsim/ems.h"
#include "hevsim/label.h"
#include "hevsim/units.h"

hev_json_options hev_json_options_default(void)
{
    hev_json_options o = {.vehicle = NULL, .cycle = NULL, .ems = NULL,
                          .mode = HEV_SIM_BACKWARD, .pretty = false};
    return o;
}

void hev_free(void *p)
{
    free(p);
}

/* A number; non-finite, or a quantity the vehicle lacks (has false): null. */
static void num(cJSON *o, const char *key, double v, bool has)
{
    if (has && isfinite(v))
        cJSON_AddNumberToObject(o, key, v);
    else
        cJSON_AddNullToObject(o, key);
}

static void str(cJSON *o, const char *key, const char *v)
{
    if (v)
        cJSON_AddStringToObject(o, key, v);
    else
        cJSON_AddNullToObject(o, key);
}

static void add_audit(cJSON *o, const hev_audit *a)
{
    cJSON *j = cJSON_AddObjectToObject(o, "audit");
    num(j, "fuel_j", a->fuel_j, true);
    num(j, "store_j", a->store_j, true);
    num(j, "aero_j", a->aero_j, true);
    num(j, "rolling_j", a->rolling_j, true);
    num(j, "grade_j", a->grade_j, true);
    num(j, "kinetic_j", a->kinetic_j, true);
    num(j, "loss_engine_j", a->loss_engine_j, true);
    num(j, "loss_generator_j", a->loss_generator_j, true);
    num(j, "loss_motor_j", a->loss_motor_j, true);
    num(j, "rotating_j", a->rotating_j, true);
    num(j, "starter_j", a->starter_j, true);
    num(j, "loss_transmission_j", a->loss_transmission_j, true);
    num(j, "loss_converter_j", a->loss_converter_j, true);
    num(j, "loss_final_drive_j", a->loss_final_drive_j, true);
    num(j, "loss_brake_j", a->loss_brake_j, true);
    num(j, "loss_store_j", a->loss_store_j, true);
    num(j, "accessory_j", a->accessory_j, true);
    num(j, "residual_j", a->residual_j, true);
    num(j, "residual_rel", a->residual_rel, true);
}

static const char *correction_name(hev_soc_correction c)
{
    static const char *const names[] = {"none", "linear_j1711", "iterated", "not_applicable",
                                        "one_run_estimate"};
    return (c >= 0 && (size_t)c < sizeof names / sizeof names[0]) ? names[c] : NULL;
}

/* Fuel, emissions, SOC and the corrected figure (the first half of the keys). */
static void add_energy(cJSON *o, const hev_results *r, const hev_vehicle *veh, bool eng,
                       bool sto)
{
    num(o, "fuel_kg", r->fuel_kg, eng);
    num(o, "fuel_l", r->fuel_l, eng);
    num(o, "fuel_l_per_100km", r->fuel_l_per_100km, eng);
    num(o, "mpg_us", r->mpg_us, eng);
    /* gasoline-gallon equivalents of the (charge-balanced) fuel: label.h */
    num(o, "mpgge", hev_results_mpgge(r, veh), eng);
    num(o, "co2_g_per_km", r->co2_g_per_km, eng);
    num(o, "co_g_per_km", r->emis_g_per_km[HEV_SPECIES_CO], eng);
    num(o, "hc_g_per_km", r->emis_g_per_km[HEV_SPECIES_HC], eng);
    num(o, "nox_g_per_km", r->emis_g_per_km[HEV_SPECIES_NOX], eng);
    num(o, "pm_g_per_km", r->emis_g_per_km[HEV_SPECIES_PM], eng);
    num(o, "elec_wh_per_km", r->elec_wh_per_km, sto);
    num(o, "soc_initial", r->soc_initial, sto);
    num(o, "soc_final", r->soc_final, sto);
    num(o, "soc_min", r->soc_min, sto);
    num(o, "soc_max", r->soc_max, sto);
    num(o, "fuel_l_per_100km_soc_corrected", r->fuel_l_per_100km_soc_corrected, eng);
    str(o, "soc_correction", correction_name(r->soc_correction));
}

/* Engine and store ranges and temperatures. */
static void add_parts(cJSON *o, const hev_results *r, const hev_vehicle *veh, bool eng,
                      bool sto)
{
    num(o, "engine_starts", r->engine_starts, eng);
    num(o, "engine_on_s", r->engine_on_s, eng);
    num(o, "engine_start_fuel_g", r->engine_start_fuel_g, eng);
    num(o, "engine_start_energy_j", r->engine_start_energy_j, eng);
    if (eng) {
        cJSON *es = cJSON_AddObjectToObject(o, "engine_state_s");
        static const char *const names[4] = {"off", "cranking", "idle", "on"};
        for (int i = 0; i < 4; ++i)
            num(es, names[i], r->engine_state_s[i], true);
    } else {
        cJSON_AddNullToObject(o, "engine_state_s");
    }
    num(o, "engine_power_min_w", r->engine_power_min_w, eng);
    num(o, "engine_power_max_w", r->engine_power_max_w, eng);
    num(o, "bus_demand_min_w", r->bus_demand_min_w, veh ? veh->has_motor : true);
    num(o, "bus_demand_max_w", r->bus_demand_max_w, veh ? veh->has_motor : true);
    num(o, "gear_shifts", r->gear_shifts, true);
    const bool sp = veh ? veh->arch == HEV_ARCH_PARALLEL : true; /* its clutch modes */
    num(o, "motor_syncs", r->motor_syncs, sp);
    num(o, "motor_sync_s", r->motor_sync_s, sp);
    num(o, "motor_sync_forced", r->motor_sync_forced, sp);
    num(o, "map_extrapolated_s", r->map_extrapolated_s, eng);
    if (eng)
        cJSON_AddBoolToObject(o, "cold_start", r->cold_start);
    else
        cJSON_AddNullToObject(o, "cold_start");
    num(o, "engine_temp_initial_c", r->engine_temp_initial - HEV_CELSIUS_K, eng);
    num(o, "engine_temp_final_c", r->engine_temp_final - HEV_CELSIUS_K, eng);
    /* the fuel's density: the vehicle's, else the run's own kg per L */
    const double kg_per_l = veh ? veh->engine.fuel.density_kg_per_l
                                : (r->fuel_l > 0.0 ? r->fuel_kg / r->fuel_l : NAN);
    num(o, "cold_fuel_extra_l", r->cold_fuel_extra_kg == 0.0 ? 0.0 : r->cold_fuel_extra_kg / kg_per_l,
        eng);
    num(o, "store_current_min_a", r->store_current_min_a, sto);
    num(o, "store_current_max_a", r->store_current_max_a, sto);
    num(o, "store_voltage_min_v", r->store_voltage_min_v, sto);
    num(o, "store_voltage_max_v", r->store_voltage_max_v, sto);
    num(o, "store_temp_initial_c", r->store_temp_initial - HEV_CELSIUS_K, sto);
    num(o, "store_temp_max_c", r->store_temp_max - HEV_CELSIUS_K, sto);
    num(o, "store_temp_final_c", r->store_temp_final - HEV_CELSIUS_K, sto);
}

/* The whole object, in the documented key order (docs/cli.md). */
static cJSON *results_object(const hev_results *r, const hev_json_options *o)
{
    const hev_vehicle *veh = o->vehicle;
    const bool eng = veh ? veh->has_engine : r->soc_correction != HEV_SOCCOR_NOT_APPLICABLE;
    const bool sto = veh ? veh->has_store : r->soc_correction != HEV_SOCCOR_NONE;
    cJSON *j = cJSON_CreateObject();
    if (!j)
        return NULL;
    str(j, "vehicle", veh ? veh->name : NULL);
    str(j, "architecture", veh ? hev_arch_name(veh->arch) : NULL);
    str(j, "cycle", o->cycle);
    str(j, "ems", o->ems ? o->ems : veh ? hev_ems_kind_name(veh->ems.kind) : NULL);
    str(j, "mode", o->mode == HEV_SIM_DYNAMIC   ? "dynamic"
                   : o->mode == HEV_SIM_FORWARD ? "forward"
                                                : "backward");
    num(j, "dt_s", r->dt, true);
    cJSON_AddNumberToObject(j, "steps", r->steps);
    num(j, "duration_s", r->duration_s, true);
    num(j, "distance_km", r->distance_m / 1000.0, true);
    num(j, "distance_trace_km", r->distance_trace_m / 1000.0, true);
    add_energy(j, r, veh, eng, sto);
    add_parts(j, r, veh, eng, sto);
    cJSON *m = cJSON_AddObjectToObject(j, "time_in_mode_s");
    for (int i = 0; i < HEV_MODE_COUNT; ++i)
        num(m, hev_mode_name((hev_mode)i), r->time_in_mode_s[i], true);
    cJSON_AddBoolToObject(j, "trace_miss", r->trace_miss);
    cJSON_AddNumberToObject(j, "trace_miss_samples", r->trace_miss_samples);
    num(j, "max_speed_shortfall_mps", r->max_speed_shortfall_mps, true);
    num(j, "distance_error_m", r->distance_error_m, true);
    /* a result, not an error (docs/simulation.md): null when it never happened */
    num(j, "store_depleted_s", r->store_depleted_s, r->store_depleted_s >= 0.0);
    num(j, "accessory_unmet_j", r->accessory_unmet_j, true);
    num(j, "audit_residual_rel", r->audit.residual_rel, true);
    add_audit(j, &r->audit);
    return j;
}

char *hev_results_to_json(const hev_results *r, const hev_json_options *opt, hev_error *err)
{
    hev_error_clear(err);
    if (!r) {
        hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL, "no results");
        return NULL;
    }
    const hev_json_options o = opt ? *opt : hev_json_options_default();
    cJSON *j = results_object(r, &o);
    char *s = j ? (o.pretty ? cJSON_Print(j) : cJSON_PrintUnformatted(j)) : NULL;
    cJSON_Delete(j);
    if (!s)
        hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "out of memory (results JSON)");
    return s;
}

size_t hev_results_size(void)
{
    return sizeof(hev_results);
}
