#define _POSIX_C_SOURCE 200809L
/* cli_util.c - shared command-line helpers (see cli.h). */
#include "cli.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/ems.h"
#include "hevsim/suggest.h"
#include "hevsim/vehicle.h"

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

typedef struct name_list {
    const char *v[128];
    size_t n;
} name_list;

static void add_listed(const char *name, const char *path, void *ctx)
{
    (void)path;
    name_list *l = ctx;
    if (l->n < sizeof l->v / sizeof l->v[0])
        l->v[l->n++] = strdup(name);
}

/*
** The names a misspelt vehicle, cycle or strategy is compared with: the
** shipped vehicles and the cycles on the search path as `hevsim list` shows
** them, the strategies of the EMS table.
*/
static void known_names(cli_name_kind kind, name_list *l)
{
    l->n = 0;
    if (kind == CLI_NAME_VEHICLE)
        hev_vehicle_list(add_listed, l);
    else if (kind == CLI_NAME_CYCLE)
        hev_cycle_list(add_listed, l);
    else
        for (int i = 0; hev_ems_at(i) && l->n < sizeof l->v / sizeof l->v[0]; ++i)
            l->v[l->n++] = strdup(hev_ems_at(i)->name);
}

int cli_fail_lookup(const hev_error *err, cli_name_kind kind, const char *word)
{
    const int rc = cli_fail(err);
    if (err->status == HEV_ERR_NOT_FOUND)
        cli_did_you_mean(kind, word);
    return rc;
}

void cli_did_you_mean(cli_name_kind kind, const char *word)
{
    if (!word)
        return;
    name_list l;
    known_names(kind, &l);
    const char *near = hev_suggest(word, l.v, l.n);
    if (near)
        fprintf(stderr, "hevsim: did you mean '%s'?\n", near);
    for (size_t i = 0; i < l.n; ++i)
        free((char *)l.v[i]);
}
