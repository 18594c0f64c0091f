/* cmd_list.c - `hevsim list [--json]`: shipped vehicles and the cycles on
** the search path. */
#include "cli.h"
#include "cli_opt.h"
#include "hevsim/cycle.h"
#include "hevsim/vehicle.h"

static void add_name(const char *name, const char *path, void *ctx)
{
    (void)path;
    cJSON_AddItemToArray((cJSON *)ctx, cJSON_CreateString(name));
}

int cmd_list(int argc, char **argv)
{
    cli_opts o = {0};
    const cli_opt opts[] = {CLI_OPT_JSON_ONLY(&o), /* --out is refused below */
                            {.name = NULL}};
    const cli_optspec spec = {.cmd = "list", .opts = opts, .max_pos = 0,
                              .too_many = "unknown argument '%s'",
                              .unknown = "unknown argument '%s'"};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    if (o.out)
        return cli_usage_error("list: --out is not used by this command");
    cJSON *obj = cJSON_CreateObject();
    cJSON *veh = cJSON_AddArrayToObject(obj, "vehicles");
    cJSON *cyc = cJSON_AddArrayToObject(obj, "cycles");
    hev_vehicle_list(add_name, veh);
    hev_cycle_list(add_name, cyc);
    if (o.json) {
        cli_print_json(obj);
        return CLI_EXIT_OK;
    }
    printf("vehicles (hevsim run NAME):\n");
    cJSON *it;
    cJSON_ArrayForEach(it, veh) printf("  %s\n", it->valuestring);
    printf("cycles (--cycle NAME):\n");
    cJSON_ArrayForEach(it, cyc) printf("  %s\n", it->valuestring);
    cJSON_Delete(obj);
    return CLI_EXIT_OK;
}
