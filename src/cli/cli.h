/*
** cli.h - the hevsim command line: one cmd_* function per subcommand.
** Exit status: 0 success, 1 simulation-level failure (e.g. audit), 2 bad
** input (file, key, argument).
*/
#ifndef HEVSIM_CLI_H
#define HEVSIM_CLI_H

#include <stdbool.h>
#include <stdio.h>

#include <cjson/cJSON.h>

#include "hevsim/status.h"

#define CLI_EXIT_OK 0
#define CLI_EXIT_FAIL 1
#define CLI_EXIT_INPUT 2

typedef struct cli_command {
    const char *name;
    int (*run)(int argc, char **argv); /* argv[0] is the subcommand name */
    const char *usage;                 /* one line: arguments */
    const char *summary;               /* one line: what it does */
} cli_command;

/* Subcommands (each in its own cmd_*.c). */
int cmd_check(int argc, char **argv);
int cmd_example(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_run(int argc, char **argv);   /* cmd_run.c */
int cmd_balance(int argc, char **argv); /* cmd_balance.c (control) */
int cmd_list(int argc, char **argv);  /* cmd_list.c */
int cmd_bench(int argc, char **argv); /* cmd_bench.c */
int cmd_perf(int argc, char **argv);  /* cmd_bench.c */
int cmd_battery(int argc, char **argv);
int cmd_cycle(int argc, char **argv);
int cmd_hppc(int argc, char **argv);
int cmd_chemistry(int argc, char **argv);
int cmd_plot(int argc, char **argv); /* cmd_plot.c (PLplot figures) */

/* Prints the formatted error to stderr; returns CLI_EXIT_INPUT. */
int cli_fail(const hev_error *err);
/* Prints "hevsim: message" to stderr; returns CLI_EXIT_INPUT. */
int cli_usage_error(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
/* The common options --json and --out FILE (CLI_OPT_JSON_OUT, cli_opt.h). */
typedef struct cli_opts {
    bool json;
    const char *out; /* --out FILE (CSV) or NULL */
} cli_opts;
/* Prints a cJSON object to stdout (one line) and deletes it. */
void cli_print_json(cJSON *obj);
/* Adds a number to a JSON object; non-finite values become null (never NaN). */
void cli_json_num(cJSON *obj, const char *key, double v);

#endif /* HEVSIM_CLI_H */
