/* cmd_list.c - `hevsim list [--json]`: shipped vehicles and the cycles on
** the search path. */
#include <string.h>

#include "cli.h"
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
    for (int i = 1; i < argc; ++i) {
        if (cli_common_opt(argc, argv, &i, &o))
            continue;
        return cli_usage_error("list: unknown argument '%s'", argv[i]);
    }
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
