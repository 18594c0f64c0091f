/* cmd_example.c - `hevsim example ID|all|list`. */
#include <string.h>

#include "cli_opt.h"
#include "cli_out.h"
#include "examples.h"

static const example_entry examples[] = {
    {"3.1", ex_engine_cranking, "engine cranking: fire time and speed after 1 s (Eq. 3.1)"},
    {"3.2", ex_engine_idle, "engine idle governor: settling and steady error (Eq. 3.21)"},
    {"3.3", ex_series_udds, "series HEV on UDDS: fuel economy, engine-shaft demand, operating line"},
    {"3.4", ex_series_us06_current, "traction motor bus current over US06 at 375 V (Eqs. 3.35-3.36)"},
    {"3.5", ex_battery_profile, "battery pack on a Fig. 3.22-like current profile: voltage and SOC range"},
    {"launch", ex_launch, "dynamic launches: conventional (start, converter slip -> lock-up, shifts), power-split (MG1 starts the engine)"},
    {"ecvt", ex_ecvt_sweep, "ECVT power-split sweep 0-120 km/h at 20 kW, 2000 rpm: MG1/MG2 speeds, torques, electrical share"},
    {NULL, NULL, NULL},
};

int cmd_example(int argc, char **argv)
{
    cli_opts o = {0};
    const cli_opt opts[] = {CLI_OPT_JSON_OUT_AS(&o, "FILE.csv", "write the example's series as CSV"), {.name = NULL}};
    const cli_optspec spec = {.cmd = "example", .opts = opts, .max_pos = -1};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    const char *id = pos.n ? pos.v[pos.n - 1] : NULL; /* the last one named */
    if (id && !strcmp(id, "list") && o.json) { /* [{"id", "summary"}, ...] */
        cJSON *arr = cJSON_CreateArray();
        for (const example_entry *e = examples; e->id; ++e) {
            cJSON *j = cJSON_CreateObject();
            cJSON_AddStringToObject(j, "id", e->id);
            cJSON_AddStringToObject(j, "summary", e->summary);
            cJSON_AddItemToArray(arr, j);
        }
        cli_print_json(arr);
        return CLI_EXIT_OK;
    }
    if (!id || !strcmp(id, "list")) {
        for (const example_entry *e = examples; e->id; ++e)
            printf("  %-8s %s\n", e->id, e->summary);
        return id ? CLI_EXIT_OK : cli_usage_error("example: give an example id (see 'hevsim example list')");
    }
    if (!strcmp(id, "all")) {
        if (o.out)
            return cli_usage_error("example all: --out needs one example id");
        rc = CLI_EXIT_OK;
        if (o.json) /* one array: [{"id", "result"}, ...] */
            printf("[");
        for (const example_entry *e = examples; e->id; ++e) {
            if (o.json)
                printf("%s{\"id\":\"%s\",\"result\":", e == examples ? "" : ",", e->id);
            else
                printf("== Example %s: %s\n", e->id, e->summary);
            fflush(stdout);
            int r = e->run(&o);
            if (r != CLI_EXIT_OK) {
                rc = r;
                if (o.json)
                    printf("null"); /* its message is on stderr */
            }
            printf(o.json ? "}" : "\n");
        }
        if (o.json)
            printf("]\n");
        return rc;
    }
    for (const example_entry *e = examples; e->id; ++e)
        if (!strcmp(e->id, id)) {
            if (o.out && (rc = cli_out_check("example", "out", o.out, NULL)) != CLI_EXIT_OK)
                return rc; /* checked before the example runs */
            return e->run(&o);
        }
    return cli_usage_error("example: unknown example '%s' (see 'hevsim example list')", id);
}
