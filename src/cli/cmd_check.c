/* cmd_check.c - `hevsim check FILE... [--json]`: validate data files. */
#include "cli.h"
#include "cli_opt.h"

#include "hevsim/check.h"

/*
** Every argument is a file, read by the option parser like any command's:
** "--json" is the option (a file named like an option is given as
** ./--json). Each file is checked and reported (text: "FILE: ok" on stdout,
** the error on stderr; --json: one object {"files": [{"file", "ok",
** "status", "error"}]} on stdout, the errors on stderr as well); the exit
** status is that of the first failure (cli.h).
*/
int cmd_check(int argc, char **argv)
{
    cli_opts o = {0};
    const cli_opt opts[] = {CLI_OPT_JSON_ONLY(&o), {.name = NULL}};
    const cli_optspec spec = {.cmd = "check", .opts = opts, .min_pos = 1,
                              .too_few = "give one or more files", .max_pos = -1,
                              .dash_pos = true};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    if (o.out)
        return cli_usage_error("check: --out is not used by this command");
    cJSON *obj = o.json ? cJSON_CreateObject() : NULL;
    cJSON *files = obj ? cJSON_AddArrayToObject(obj, "files") : NULL;
    rc = CLI_EXIT_OK;
    for (int i = 0; i < pos.n; ++i) {
        hev_error err;
        const bool ok = hev_check_file(pos.v[i], &err) == HEV_OK;
        if (ok && !files)
            printf("%s: ok\n", pos.v[i]);
        if (files) {
            cJSON *f = cJSON_CreateObject();
            cJSON_AddStringToObject(f, "file", pos.v[i]);
            cJSON_AddBoolToObject(f, "ok", ok);
            if (!ok) {
                char buf[1600];
                hev_error_format(&err, buf, sizeof buf);
                cJSON_AddStringToObject(f, "status", hev_status_str(err.status));
                cJSON_AddStringToObject(f, "error", buf);
            }
            cJSON_AddItemToArray(files, f);
        }
        if (!ok) {
            int r = cli_fail(&err);
            if (rc == CLI_EXIT_OK)
                rc = r;
        }
    }
    if (obj)
        cli_print_json(obj);
    return rc;
}
