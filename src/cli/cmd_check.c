/* cmd_check.c - `hevsim check FILE...`: validate data files. */
#include "cli.h"
#include "cli_opt.h"

#include "hevsim/check.h"

/*
** Every argument is a file, read by the option parser like any command's:
** `check` takes no option, so "--json" is an unknown option, not a file
** (a file named like an option is given as ./--json). Each file is checked
** and reported; the exit status is that of the first failure (cli.h).
*/
int cmd_check(int argc, char **argv)
{
    const cli_opt opts[] = {{.name = NULL}};
    const cli_optspec spec = {.cmd = "check", .opts = opts, .min_pos = 1,
                              .too_few = "give one or more files", .max_pos = -1,
                              .dash_pos = true};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    rc = CLI_EXIT_OK;
    for (int i = 0; i < pos.n; ++i) {
        hev_error err;
        if (hev_check_file(pos.v[i], &err) == HEV_OK)
            printf("%s: ok\n", pos.v[i]);
        else {
            int r = cli_fail(&err);
            if (rc == CLI_EXIT_OK)
                rc = r;
        }
    }
    return rc;
}
