/* cmd_check.c - `hevsim check FILE...`: validate data files. */
#include "cli.h"

#include "hevsim/check.h"

int cmd_check(int argc, char **argv)
{
    if (argc < 2)
        return cli_usage_error("check: give one or more files");
    int rc = CLI_EXIT_OK;
    for (int i = 1; i < argc; ++i) {
        hev_error err;
        if (hev_check_file(argv[i], &err) == HEV_OK)
            printf("%s: ok\n", argv[i]);
        else
            rc = cli_fail(&err);
    }
    return rc;
}
