/* cli_util.c - shared command-line helpers (see cli.h). */
#include "cli.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>

int cli_fail(const hev_error *err)
{
    char buf[1600];
    hev_error_format(err, buf, sizeof buf);
    fprintf(stderr, "%s\n", buf);
    return CLI_EXIT_INPUT;
}

int cli_usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("hevsim: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return CLI_EXIT_INPUT;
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
