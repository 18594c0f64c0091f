/*
** cli_out.h - the output files of one command: every path checked before
** the command runs, each written under a temporary name, all renamed into
** place only when all were written (cli_out_commit), none left behind on
** any failure (cli_out_abort).
**
** A path is refused (exit status 2, the message names the option) when it is
** empty, names a directory or anything but a regular file, when its
** directory does not exist or cannot be written, when its ending is not one
** the option takes, or when two options of the command name the same file.
** The temporary name keeps the ending ("r.svg" -> "r.tmp.PID.svg"), so a
** writer that chooses its format by the ending (the plots) writes it.
*/
#ifndef HEVSIM_CLI_OUT_H
#define HEVSIM_CLI_OUT_H

#include <stdbool.h>

#define CLI_OUT_MAX 4
#define CLI_OUT_PATH 1024 /* longest output path taken */

typedef struct cli_out {
    const char *opt;            /* the option, without "--": "out", "plot" */
    const char *path;           /* the file asked for */
    char real[CLI_OUT_PATH + 8]; /* its directory resolved + its name: same-file check */
    char tmp[CLI_OUT_PATH + 40]; /* where it is written until the commit */
    bool committed;
} cli_out;

typedef struct cli_outset {
    const char *cmd; /* message prefix: "run" */
    int n;
    cli_out f[CLI_OUT_MAX];
} cli_outset;

void cli_out_init(cli_outset *s, const char *cmd);

/*
** Checks path as the value of --opt (exts: the endings it takes, ".svg",
** NULL-ended, case-insensitive; NULL: any) and adds it to s. Returns
** CLI_EXIT_OK, else the exit status (message printed). Writes nothing.
*/
int cli_out_add(cli_outset *s, const char *opt, const char *path, const char *const *exts);

/* The same checks for a command with one output (nothing kept). */
int cli_out_check(const char *cmd, const char *opt, const char *path, const char *const *exts);

/* The temporary name of output k (the order of cli_out_add). */
const char *cli_out_tmp(const cli_outset *s, int k);

/* Renames every output into place; on a failure removes the temporary files
** and the outputs already renamed. Returns CLI_EXIT_OK or the exit status
** (message printed). */
int cli_out_commit(cli_outset *s);

/* Removes every temporary file (those not written are not there). */
void cli_out_abort(cli_outset *s);

/* Endings of the figure formats (plot.h) and of a CSV. */
extern const char *const cli_out_fig_exts[];

#endif /* HEVSIM_CLI_OUT_H */
