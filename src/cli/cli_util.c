/* cli_util.c - shared command-line helpers (see cli.h). */
#include "cli.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>

/*
** The exit-status contract of cli.h in one place: every command maps a
** failure through here, so the same status means the same exit status in
** every command.
*/
int cli_exit_status(hev_status s, bool in_run)
{
    switch (s) {
    case HEV_OK:
        return CLI_EXIT_OK;
    case HEV_ERR_RESOURCE:
        return CLI_EXIT_RESOURCE;
    case HEV_ERR_NOMEM:
    case HEV_ERR_AUDIT:
        return CLI_EXIT_FAIL;
    default:
        return in_run ? CLI_EXIT_FAIL : CLI_EXIT_INPUT;
    }
}

/* Prints err; its status gives the exit status (an unset one: bad input). */
static int report(const hev_error *err, bool in_run)
{
    char buf[1600];
    hev_error_format(err, buf, sizeof buf);
    fprintf(stderr, "%s\n", buf);
    const hev_status s = err->status;
    if (s <= HEV_OK || s >= HEV_STATUS_COUNT) /* a failure reported without its status */
        return in_run ? CLI_EXIT_FAIL : CLI_EXIT_INPUT;
    return cli_exit_status(s, in_run);
}

int cli_fail(const hev_error *err)
{
    return report(err, false);
}

int cli_fail_run(const hev_error *err)
{
    return report(err, true);
}

int cli_nomem(const char *cmd, const char *what)
{
    fprintf(stderr, "hevsim: %s: out of memory (%s)\n", cmd, what);
    return cli_exit_status(HEV_ERR_NOMEM, true);
}

int cli_usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("hevsim: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return cli_exit_status(HEV_ERR_ARG, false);
}

void cli_print_json(cJSON *obj)
{
    char *s = cJSON_PrintUnformatted(obj);
    if (s) {
        puts(s);
        free(s);
    }
    cJSON_Delete(obj);
}

void cli_json_num(cJSON *obj, const char *key, double v)
{
    if (isfinite(v))
        cJSON_AddNumberToObject(obj, key, v);
    else
        cJSON_AddNullToObject(obj, key);
}
