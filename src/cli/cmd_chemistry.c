/*
** cmd_chemistry.c - `hevsim chemistry [NAME|FILE] [--energy-kwh E --power-kw P
** --voltage V] [--cell-ah A] [--pick min|mid|max] [--ev] [--json]`:
** lists the chemistry presets (Tables 2.1-2.5), shows one, or sizes a pack.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hevsim/battery.h"
#include "hevsim/chemistry.h"
#include "hevsim/units.h"

static int num_opt(int argc, char **argv, int *i, double lo, double hi, double *out)
{
    if (*i + 1 >= argc)
        return cli_usage_error("chemistry: %s needs a value", argv[*i]);
    char *end;
    double v = strtod(argv[*i + 1], &end);
    if (end == argv[*i + 1] || *end || !isfinite(v) || v < lo || v > hi)
        return cli_usage_error("chemistry: %s: '%s' is not a number in [%g, %g]", argv[*i],
                               argv[*i + 1], lo, hi);
    *out = v;
    ++*i;
    return CLI_EXIT_OK;
}

static void json_range(cJSON *j, const char *key, hev_range r, double scale)
{
    cJSON *a = cJSON_AddArrayToObject(j, key);
    cJSON_AddItemToArray(a, cJSON_CreateNumber(r.min * scale));
    cJSON_AddItemToArray(a, cJSON_CreateNumber(r.max * scale));
}

static cJSON *chem_json(const hev_chemistry *c)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "name", c->name);
    cJSON_AddStringToObject(j, "description", c->description);
    json_range(j, "specific_energy_wh_kg", c->cell.specific_energy, 1);
    json_range(j, "energy_density_wh_l", c->cell.energy_density, 1);
    json_range(j, "specific_power_w_kg", c->cell.specific_power, 1);
    json_range(j, "round_trip_pct", c->cell.round_trip_eff, 100);
    json_range(j, "self_discharge_pct_month", c->cell.self_discharge, 100);
    json_range(j, "cycle_life", c->cell.cycle_life, 1);
    cli_json_num(j, "nominal_voltage_v", c->cell.nominal_voltage.min);
    cli_json_num(j, "ocv_0_v", hev_table1d_eval(&c->ocv, 0.0));
    cli_json_num(j, "ocv_50_v", hev_table1d_eval(&c->ocv, 0.5));
    cli_json_num(j, "ocv_100_v", hev_table1d_eval(&c->ocv, 1.0));
    if (c->has_cathode) {
        cJSON_AddStringToObject(j, "cathode", c->cathode.compound);
        cli_json_num(j, "cathode_potential_v", c->cathode.potential);
        json_range(j, "cathode_mah_g", c->cathode.specific_capacity, 1);
        json_range(j, "cathode_wh_kg", c->cathode.specific_energy, 1);
    }
    return j;
}

static void chem_print(const hev_chemistry *c, bool header)
{
    if (header)
        printf("%-10s %-11s %-11s %-11s %-9s %-9s %-10s %6s  %s\n", "name", "Wh/kg", "Wh/L",
               "W/kg", "trip %", "sd %/mo", "cycles", "V_nom", "OCV 0/50/100 % (V)");
    char b[6][32];
    const hev_range r[6] = {c->cell.specific_energy, c->cell.energy_density,
                            c->cell.specific_power, c->cell.round_trip_eff,
                            c->cell.self_discharge, c->cell.cycle_life};
    const double sc[6] = {1, 1, 1, 100, 100, 1};
    for (int i = 0; i < 6; ++i)
        snprintf(b[i], sizeof b[i], "%g-%g", r[i].min * sc[i], r[i].max * sc[i]);
    printf("%-10s %-11s %-11s %-11s %-9s %-9s %-10s %6.2f  %.2f/%.2f/%.2f\n", c->name, b[0],
           b[1], b[2], b[3], b[4], b[5], c->cell.nominal_voltage.min,
           hev_table1d_eval(&c->ocv, 0.0), hev_table1d_eval(&c->ocv, 0.5),
           hev_table1d_eval(&c->ocv, 1.0));
}

int cmd_chemistry(int argc, char **argv)
{
    cli_opts o = {0};
    const char *name = NULL, *pick_s = "min";
    double e_kwh = -1, p_kw = -1, volt = -1, cell_ah = 0;
    bool ev = false;
    for (int i = 1; i < argc; ++i) {
        int rc = CLI_EXIT_OK;
        if (cli_common_opt(argc, argv, &i, &o))
            continue;
        if (!strcmp(argv[i], "--energy-kwh")) rc = num_opt(argc, argv, &i, 1e-6, 1e6, &e_kwh);
        else if (!strcmp(argv[i], "--power-kw")) rc = num_opt(argc, argv, &i, 1e-6, 1e6, &p_kw);
        else if (!strcmp(argv[i], "--voltage")) rc = num_opt(argc, argv, &i, 1e-3, 1e5, &volt);
        else if (!strcmp(argv[i], "--cell-ah")) rc = num_opt(argc, argv, &i, 1e-6, 1e6, &cell_ah);
        else if (!strcmp(argv[i], "--pick") && i + 1 < argc) pick_s = argv[++i];
        else if (!strcmp(argv[i], "--ev")) ev = true;
        else if (argv[i][0] == '-') return cli_usage_error("chemistry: unknown option '%s'", argv[i]);
        else if (!name) name = argv[i];
        else return cli_usage_error("chemistry: one chemistry only");
        if (rc != CLI_EXIT_OK)
            return rc;
    }
    if (o.out)
        return cli_usage_error("chemistry: --out is not used by this command");
    hev_range_pick pick;
    if (!strcmp(pick_s, "min")) pick = HEV_RANGE_MIN;
    else if (!strcmp(pick_s, "mid")) pick = HEV_RANGE_MID;
    else if (!strcmp(pick_s, "max")) pick = HEV_RANGE_MAX;
    else return cli_usage_error("chemistry: --pick must be min, mid or max");
    const bool sizing = e_kwh > 0 || p_kw > 0 || volt > 0;
    if (sizing && !(e_kwh > 0 && p_kw > 0 && volt > 0))
        return cli_usage_error("chemistry: sizing needs --energy-kwh, --power-kw and --voltage");
    if (sizing && !name)
        return cli_usage_error("chemistry: name the chemistry to size a pack with");
    hev_error err;
    hev_error_clear(&err);
    hev_chemistry ch;
    if (!name) { /* list */
        cJSON *arr = o.json ? cJSON_CreateArray() : NULL;
        for (int i = 0; hev_chemistry_names[i]; ++i) {
            if (hev_chemistry_load(hev_chemistry_names[i], &ch, &err) != HEV_OK) {
                if (arr)
                    cJSON_Delete(arr);
                return cli_fail(&err);
            }
            if (arr)
                cJSON_AddItemToArray(arr, chem_json(&ch));
            else
                chem_print(&ch, i == 0);
        }
        if (arr) {
            cJSON *j = cJSON_CreateObject();
            cJSON_AddItemToObject(j, "chemistries", arr);
            cli_print_json(j);
        } else {
            printf("(cell level, HEV column for Li-ion; Tables 2.1, 2.2, 2.5; OCV curves "
                   "representative, Fig. 2.13)\n");
        }
        return CLI_EXIT_OK;
    }
    if (hev_chemistry_load(name, &ch, &err) != HEV_OK)
        return cli_fail(&err);
    if (!sizing) {
        if (o.json) {
            cli_print_json(chem_json(&ch));
        } else {
            chem_print(&ch, true);
            printf("%s\n", ch.description);
            if (ch.has_cathode)
                printf("cathode %s (%s): %g V vs Li, %g-%g mAh/g, %g-%g Wh/kg (Table 2.3)\n",
                       ch.cathode.compound, ch.cathode.structure, ch.cathode.potential,
                       ch.cathode.specific_capacity.min, ch.cathode.specific_capacity.max,
                       ch.cathode.specific_energy.min, ch.cathode.specific_energy.max);
            printf("cell voltage limits %g .. %g V\n", ch.v_min, ch.v_max);
        }
        return CLI_EXIT_OK;
    }
    hev_sizing_req req = {e_kwh * HEV_KWH_J, p_kw * HEV_KW, volt, cell_ah, pick, ev};
    hev_sizing z;
    hev_battery_def *def = malloc(sizeof *def);
    if (!def)
        return CLI_EXIT_FAIL;
    if (hev_chemistry_size_pack(&ch, &req, &z, def, &err) != HEV_OK) {
        free(def);
        return cli_fail(&err);
    }
    const char *bind = z.binding == HEV_SIZING_POWER ? "power" : "energy";
    if (o.json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "chemistry", ch.name);
        cJSON_AddStringToObject(j, "binding", bind);
        cli_json_num(j, "n_series", z.n_series);
        cli_json_num(j, "n_parallel", z.n_parallel);
        cli_json_num(j, "cell_capacity_ah", z.cell_capacity_ah);
        cli_json_num(j, "mass_kg", z.mass);
        cli_json_num(j, "mass_for_energy_kg", z.mass_for_energy);
        cli_json_num(j, "mass_for_power_kg", z.mass_for_power);
        cli_json_num(j, "energy_kwh", z.energy / HEV_KWH_J);
        cli_json_num(j, "power_kw", z.power / HEV_KW);
        cli_json_num(j, "power_simulated_kw", z.power_simulated / HEV_KW);
        cli_json_num(j, "pack_voltage_v", z.pack_voltage);
        cli_json_num(j, "specific_energy_wh_kg", z.specific_energy);
        cli_json_num(j, "specific_power_w_kg", z.specific_power);
        cli_json_num(j, "r_10s_cell_ohm", z.r_10s_cell);
        cli_print_json(j);
    } else {
        printf("%s pack for %g kWh, %g kW at %g V (%s ends of the %s ranges)\n", ch.name, e_kwh,
               p_kw, volt, pick_s, ev ? "EV" : "HEV");
        printf("  %d series x %d parallel cells of %.4g A*h, %.1f V nominal\n", z.n_series,
               z.n_parallel, z.cell_capacity_ah, z.pack_voltage);
        printf("  mass %.2f kg (energy needs %.2f kg at %g Wh/kg, power %.2f kg at %g W/kg): "
               "%s binds\n", z.mass, z.mass_for_energy, z.specific_energy, z.mass_for_power,
               z.specific_power, bind);
        printf("  energy %.3f kWh, 10-s power %.2f kW (simulated peak at 50 %% SOC %.2f kW), "
               "cell R_10s %.4g Ohm\n", z.energy / HEV_KWH_J, z.power / HEV_KW,
               z.power_simulated / HEV_KW, z.r_10s_cell);
    }
    free(def);
    return CLI_EXIT_OK;
}
