/*
** main.c - the hevsim command: dispatch to subcommands.
** With no arguments it runs the built-in default job (see default_job()).
*/
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "hevsim/version.h"

/* `hevsim version` and `hevsim --version`: "hevsim X.Y.Z", the library's
** version (hev_version), which the command is built with. */
static int cmd_version(int argc, char **argv)
{
    if (argc == 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("usage: hevsim version (or hevsim --version)\n"
               "  prints \"hevsim X.Y.Z\", the version of libhevsim it runs on\n");
        return CLI_EXIT_OK;
    }
    if (argc > 1)
        return cli_usage_error("version: takes no arguments");
    printf("hevsim %s\n", hev_version());
    return CLI_EXIT_OK;
}

static const cli_command commands[] = {
    {"check", cmd_check, "FILE...", "validate component and vehicle files"},
    {"run", cmd_run, "VEHICLE --cycle CYCLE [--forward] [--ems NAME] [--dt S] [--soc S] [--out F.csv] [--plot F.svg] [--json]",
     "simulate a vehicle over a drive cycle"},
    {"balance", cmd_balance, "VEHICLE --cycle CYCLE [--ems NAME] [--dt S] [--json]",
     "SOC-corrected fuel economy: iterated initial SOC and SAE J1711-style"},
    {"sweep", cmd_sweep,
     "VEHICLE [--cycle C1,C2] [--ems E1,E2] --set KEY=V1,V2,... [--set ...] [--design lhs:N|random:N --range KEY=LO:HI [--seed S]] [--perf] [--forward] [--dt S] [--jobs N] [--quiet] [--out F.csv|F.jsonl | --resume F] [--json]",
     "design study: every combination of cycles, strategies and vehicle-file values"},
    {"optimize", cmd_optimize,
     "VEHICLE [--cycle C1,C2] (--minimize|--maximize) KEY --vary KEY=LO:HI [--vary ...] [--subject-to \"KEY<=V\"] [--set KEY=V] [--max-evals N] [--out hist.csv] [--json]",
     "derivative-free optimisation of vehicle-file values (NLopt COBYLA)"},
    {"list", cmd_list, "[--json]", "list shipped vehicles and cycles found"},
    {"bench", cmd_bench, "VEHICLE --cycle CYCLE [--forward] [--runs N] [--json]",
     "time a simulation in-process"},
    {"perf", cmd_perf, "VEHICLE [--grade-speed-kmh V] [--json]", "0-60 mph, 0-100 km/h, gradeability, top speed"},
    {"example", cmd_example, "ID [--json] [--out FILE]", "run a worked example of the seed"},
    {"battery", cmd_battery, "FILE [peak-power|round-trip|summary] [--soc S] [--temp-c T] [--c-rate C] [--pulse-s P] [--json]", "battery characterization by simulation"},
    {"cycle", cmd_cycle, "NAME|FILE [--json] [--dt S] [--out FILE]", "drive-cycle statistics (and resampled CSV)"},
    {"hppc", cmd_hppc, "generate [--pack FILE] [--dt S] --out FILE.csv | identify FILE.csv [--capacity-ah X] [--series N] [--out FILE.yaml] [--json]", "HPPC test (Fig. 3.20): generate on a pack, identify parameters"},
    {"chemistry", cmd_chemistry, "[NAME] [--energy-kwh E --power-kw P --voltage V] [--cell-ah A] [--json]", "chemistry presets (Tables 2.1-2.5) and pack sizing"},
    {"version", cmd_version, "(or hevsim --version)", "print the version: hevsim X.Y.Z"},
    {"plot", cmd_plot, "CSV [--out FIG.svg|FIG.png] [--x COLUMN] [--y COL1,COL2+COL3,...] [--title T]", "draw a hevsim CSV as stacked panels (PLplot)"},
};
static const int n_commands = (int)(sizeof commands / sizeof commands[0]);

static void usage(FILE *f)
{
    fprintf(f, "usage: hevsim COMMAND [ARGS]\n\ncommands:\n");
    for (int i = 0; i < n_commands; ++i)
        fprintf(f, "  hevsim %s %s\n      %s\n", commands[i].name, commands[i].usage,
                commands[i].summary);
    fprintf(f, "\nWith no command, hevsim runs its built-in default job.\n"
               "\nExit status (every command):\n"
               "  0  ok\n"
               "  1  a run failed on valid input (the energy audit does not close, out of "
               "memory)\n"
               "  2  bad input or usage: a file, key, value, option or output path "
               "(file:line:col: key: what)\n"
               "  3  a resource limit would be exceeded (the message names the limit and how "
               "to raise it)\n"
               "A failed command leaves no output file behind.\n");
}

/* The built-in default: the seed's series HEV of Example 3.3 on UDDS
** (`hevsim run seed-series --cycle udds`); the worked examples are
** `hevsim example all`. */
static int default_job(void)
{
    char *argv[] = {"run", "seed-series", "--cycle", "udds", NULL};
    return cmd_run(4, argv);
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return default_job();
    if (!strcmp(argv[1], "-h") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "help")) {
        usage(stdout);
        return CLI_EXIT_OK;
    }
    if (!strcmp(argv[1], "--version"))
        return cmd_version(argc - 1, argv + 1);
    for (int i = 0; i < n_commands; ++i)
        if (!strcmp(argv[1], commands[i].name))
            return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "hevsim: unknown command '%s'\n\n", argv[1]);
    usage(stderr);
    return CLI_EXIT_INPUT;
}
