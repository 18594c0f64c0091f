/*
** cmd_chemistry.c - `hevsim chemistry [NAME|FILE] [--energy-kwh E --power-kw P
** --voltage V] [--cell-ah A] [--pick min|mid|max] [--ev] [--json]`:
** lists the chemistry presets (Tables 2.1-2.5), shows one, or sizes a pack.
*/
#include <stdlib.h>
#include <string.h>

#include "cli_out.h"
#include "hevsim/battery_yaml.h"
#include "hevsim/io.h"
#include "cli.h"
#include "cli_opt.h"
#include "hevsim/battery.h"
#include "hevsim/chemistry.h"
#include "hevsim/units.h"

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

typedef struct chem_args {
    cli_opts o;
    const char *name, *pick_s;
    double e_kwh, p_kw, volt, cell_ah;
    bool ev, sizing;
    hev_range_pick pick;
} chem_args;

/* Returns -1 when parsed, else the exit code (message printed). */
static int parse(int argc, char **argv, chem_args *a)
{
    *a = (chem_args){.pick_s = "min", .e_kwh = -1, .p_kw = -1, .volt = -1, .cell_ah = 0};
    const cli_opt opts[] = {
        CLI_OPT_JSON_OUT_AS(&a->o, "FILE.yaml", "sizing: write the sized pack as a battery file"),
        {.name = "energy-kwh", .kind = CLI_OPT_DOUBLE, .d = &a->e_kwh, .lo = 1e-6, .hi = 1e6,
         .unit = "kWh", .help = "sizing (with --power-kw and --voltage): pack energy"},
        {.name = "power-kw", .kind = CLI_OPT_DOUBLE, .d = &a->p_kw, .lo = 1e-6, .hi = 1e6,
         .unit = "kW", .help = "sizing: 10-s pack power"},
        {.name = "voltage", .kind = CLI_OPT_DOUBLE, .d = &a->volt, .lo = 1e-3, .hi = 1e5,
         .unit = "V", .help = "sizing: nominal pack voltage"},
        {.name = "cell-ah", .kind = CLI_OPT_DOUBLE, .d = &a->cell_ah, .lo = 1e-6, .hi = 1e6,
         .unit = "A*h", .def = "chosen by the sizing", .help = "sizing: cell capacity"},
        {.name = "pick", .kind = CLI_OPT_STRING, .s = &a->pick_s, .unit = "min|mid|max",
         .def = "min", .help = "which end of the table ranges"},
        {.name = "ev", .kind = CLI_OPT_FLAG, .b = &a->ev,
         .help = "the EV column of the tables instead of the HEV one"},
        {.name = NULL},
    };
    const cli_optspec spec = {.cmd = "chemistry", .opts = opts, .max_pos = 1,
                              .too_many = "one chemistry only"};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    a->name = pos.n ? pos.v[0] : NULL;
    if (!strcmp(a->pick_s, "min")) a->pick = HEV_RANGE_MIN;
    else if (!strcmp(a->pick_s, "mid")) a->pick = HEV_RANGE_MID;
    else if (!strcmp(a->pick_s, "max")) a->pick = HEV_RANGE_MAX;
    else return cli_usage_error("chemistry: --pick must be min, mid or max");
    a->sizing = a->e_kwh > 0 || a->p_kw > 0 || a->volt > 0;
    if (a->sizing && !(a->e_kwh > 0 && a->p_kw > 0 && a->volt > 0))
        return cli_usage_error("chemistry: sizing needs --energy-kwh, --power-kw and --voltage");
    if (a->sizing && !a->name)
        return cli_usage_error("chemistry: name the chemistry to size a pack with");
    if (a->o.out && !a->sizing)
        return cli_usage_error("chemistry: --out writes a sized pack: give --energy-kwh, "
                               "--power-kw and --voltage");
    if (a->o.out && (rc = cli_out_check("chemistry", "out", a->o.out, NULL)) != CLI_EXIT_OK)
        return rc;
    return -1;
}

/* Every preset: a table, or {"chemistries": [...]}. */
static int list_all(bool json)
{
    hev_error err;
    hev_error_clear(&err);
    hev_chemistry ch;
    cJSON *arr = json ? cJSON_CreateArray() : NULL;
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

/* One preset: its table row and details, or its JSON object. */
static void show_one(const hev_chemistry *ch, bool json)
{
    if (json) {
        cli_print_json(chem_json(ch));
        return;
    }
    chem_print(ch, true);
    printf("%s\n", ch->description);
    if (ch->has_cathode)
        printf("cathode %s (%s): %g V vs Li, %g-%g mAh/g, %g-%g Wh/kg (Table 2.3)\n",
               ch->cathode.compound, ch->cathode.structure, ch->cathode.potential,
               ch->cathode.specific_capacity.min, ch->cathode.specific_capacity.max,
               ch->cathode.specific_energy.min, ch->cathode.specific_energy.max);
    printf("cell voltage limits %g .. %g V\n", ch->v_min, ch->v_max);
}

/* The sized pack as JSON or text. */
static void sizing_print(const hev_chemistry *ch, const chem_args *a, const hev_sizing *z,
                         bool json)
{
    const char *bind = z->binding == HEV_SIZING_POWER ? "power" : "energy";
    if (json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "chemistry", ch->name);
        cJSON_AddStringToObject(j, "binding", bind);
        cli_json_num(j, "n_series", z->n_series);
        cli_json_num(j, "n_parallel", z->n_parallel);
        cli_json_num(j, "cell_capacity_ah", z->cell_capacity_ah);
        cli_json_num(j, "mass_kg", z->mass);
        cli_json_num(j, "mass_for_energy_kg", z->mass_for_energy);
        cli_json_num(j, "mass_for_power_kg", z->mass_for_power);
        cli_json_num(j, "energy_kwh", z->energy / HEV_KWH_J);
        cli_json_num(j, "power_kw", z->power / HEV_KW);
        cli_json_num(j, "power_simulated_kw", z->power_simulated / HEV_KW);
        cli_json_num(j, "pack_voltage_v", z->pack_voltage);
        cli_json_num(j, "specific_energy_wh_kg", z->specific_energy);
        cli_json_num(j, "specific_power_w_kg", z->specific_power);
        cli_json_num(j, "r_10s_cell_ohm", z->r_10s_cell);
        cli_print_json(j);
        return;
    }
    printf("%s pack for %g kWh, %g kW at %g V (%s ends of the %s ranges)\n", ch->name, a->e_kwh,
           a->p_kw, a->volt, a->pick_s, a->ev ? "EV" : "HEV");
    printf("  %d series x %d parallel cells of %.4g A*h, %.1f V nominal\n", z->n_series,
           z->n_parallel, z->cell_capacity_ah, z->pack_voltage);
    printf("  mass %.2f kg (energy needs %.2f kg at %g Wh/kg, power %.2f kg at %g W/kg): "
           "%s binds\n", z->mass, z->mass_for_energy, z->specific_energy, z->mass_for_power,
           z->specific_power, bind);
    printf("  energy %.3f kWh, 10-s power %.2f kW (simulated peak at 50 %% SOC %.2f kW), "
           "cell R_10s %.4g Ohm\n", z->energy / HEV_KWH_J, z->power / HEV_KW,
           z->power_simulated / HEV_KW, z->r_10s_cell);
}

/* --out: the sized pack as a battery file a vehicle can name (battery_yaml.h). */
static int write_pack(const hev_chemistry *ch, const chem_args *a, const hev_battery_def *def)
{
    char src[512];
    snprintf(src, sizeof src,
             "sized by 'hevsim chemistry %s --energy-kwh %g --power-kw %g --voltage %g "
             "--pick %s%s' from the chemistry's table ranges (docs/chemistry.md)",
             ch->name, a->e_kwh, a->p_kw, a->volt, a->pick_s, a->ev ? " --ev" : "");
    hev_error err;
    hev_error_clear(&err);
    hev_outfile of;
    if (hev_outfile_open(&of, a->o.out, &err) != HEV_OK)
        return cli_fail(&err);
    if (hev_battery_def_write_yaml(def, src, of.f, &err) != HEV_OK) {
        hev_outfile_abort(&of);
        return cli_fail_run(&err);
    }
    if (hev_outfile_commit(&of, &err) != HEV_OK)
        return cli_fail(&err);
    return CLI_EXIT_OK;
}

/* Sizes a pack of ch for the requested energy, power and voltage. */
static int size_pack(const hev_chemistry *ch, const chem_args *a)
{
    hev_sizing_req req = {a->e_kwh * HEV_KWH_J, a->p_kw * HEV_KW, a->volt, a->cell_ah, a->pick,
                          a->ev};
    hev_sizing z;
    hev_error err;
    hev_error_clear(&err);
    hev_battery_def *def = malloc(sizeof *def);
    if (!def)
        return cli_nomem("chemistry", "the sized pack");
    if (hev_chemistry_size_pack(ch, &req, &z, def, &err) != HEV_OK) {
        free(def);
        return cli_fail(&err);
    }
    int rc = a->o.out ? write_pack(ch, a, def) : CLI_EXIT_OK;
    if (rc == CLI_EXIT_OK)
        sizing_print(ch, a, &z, a->o.json);
    free(def);
    return rc;
}

int cmd_chemistry(int argc, char **argv)
{
    chem_args a;
    int rc = parse(argc, argv, &a);
    if (rc >= 0)
        return rc;
    if (!a.name)
        return list_all(a.o.json);
    hev_error err;
    hev_error_clear(&err);
    hev_chemistry ch;
    if (hev_chemistry_load(a.name, &ch, &err) != HEV_OK)
        return cli_fail(&err);
    if (!a.sizing) {
        show_one(&ch, a.o.json);
        return CLI_EXIT_OK;
    }
    return size_pack(&ch, &a);
}
