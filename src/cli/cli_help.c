/*
** cli_help.c - every command's --help and the man page hevsim(1), from one
** source: the option tables of the commands (cli_opt.h) and the command
** table of main.c. `hevsim help --man` prints the page; man/hevsim.1 is that
** output (tests/cli_manpage.sh keeps the two equal).
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_opt.h"
#include "io/version_text.h"

static bool help_roff; /* set only by `hevsim help --man`, before any parse */

void cli_help_set_roff(bool on)
{
    help_roff = on;
}

bool cli_help_roff(void)
{
    return help_roff;
}

void cli_roff_puts(const char *t, FILE *f)
{
    if (*t == '.' || *t == '\'')
        fputs("\\&", f);
    for (; *t; ++t) {
        if (*t == '\\')
            fputs("\\e", f);
        else if (*t == '-')
            fputs("\\-", f);
        else
            fputc(*t, f);
    }
}

/* The value's form after the option name: "X" for a number (its unit goes
** with the description), the unit text for the rest ("FILE", "NAME|FILE"). */
static const char *metavar(const cli_opt *o)
{
    switch (o->kind) {
    case CLI_OPT_FLAG:
        return NULL;
    case CLI_OPT_INT:
        return "N";
    case CLI_OPT_DOUBLE:
        return "X";
    default:
        return o->unit ? o->unit : "VALUE";
    }
}

/* "drive cycle, s, in (0, 10] (default: udds)": what the option does, the
** unit of a number, its accepted range and its default. */
static void describe(const cli_opt *o, char *buf, size_t size)
{
    int n = snprintf(buf, size, "%s", o->help ? o->help : "");
    if ((o->kind == CLI_OPT_DOUBLE || o->kind == CLI_OPT_INT) && n >= 0 && (size_t)n < size) {
        const char *lo_b = (o->flags & CLI_OPT_OPEN_LO) ? "(" : "[";
        const char *hi_b = (o->flags & CLI_OPT_OPEN_HI) ? ")" : "]";
        if (isinf(o->hi))
            n += snprintf(buf + n, size - (size_t)n, "%s%s, %s %g", o->unit ? ", " : "",
                          o->unit ? o->unit : "", (o->flags & CLI_OPT_OPEN_LO) ? ">" : ">=",
                          o->lo);
        else
            n += snprintf(buf + n, size - (size_t)n, "%s%s, in %s%g, %g%s", o->unit ? ", " : "",
                          o->unit ? o->unit : "", lo_b, o->lo, o->hi, hi_b);
    }
    if (o->def && n >= 0 && (size_t)n < size)
        snprintf(buf + n, size - (size_t)n, " (default: %s)", o->def);
}

static void help_text(const cli_optspec *sp, const cli_command *c)
{
    printf("usage: hevsim %s%s%s [OPTIONS]\n", sp->cmd, c && c->args[0] ? " " : "",
           c ? c->args : "");
    if (c)
        printf("%s\n", c->summary);
    printf("\noptions:\n");
    for (const cli_opt *o = sp->opts; o->name; ++o) {
        if (o->flags & CLI_OPT_HIDDEN)
            continue;
        char head[96], desc[512];
        const char *mv = metavar(o);
        snprintf(head, sizeof head, "--%s%s%s", o->name, mv ? " " : "", mv ? mv : "");
        describe(o, desc, sizeof desc);
        if (strlen(head) > 24)
            printf("  %s\n  %-24s %s\n", head, "", desc);
        else
            printf("  %-24s %s\n", head, desc);
    }
    printf("  %-24s %s\n", "-h, --help", "print this help and exit");
}

static void help_roff_out(const cli_optspec *sp, const cli_command *c)
{
    FILE *f = stdout;
    fputs(".SS \"", f);
    cli_roff_puts(sp->cmd, f);
    if (c && c->args[0]) {
        fputs(" \\fI", f);
        cli_roff_puts(c->args, f);
        fputs("\\fR", f);
    }
    fputs("\"\n", f);
    if (c) {
        cli_roff_puts(c->summary, f);
        fputs(".\n", f);
    }
    for (const cli_opt *o = sp->opts; o->name; ++o) {
        if (o->flags & CLI_OPT_HIDDEN)
            continue;
        char desc[512];
        const char *mv = metavar(o);
        fputs(".TP\n\\fB\\-\\-", f);
        cli_roff_puts(o->name, f);
        fputs("\\fR", f);
        if (mv) {
            fputs(" \\fI", f);
            cli_roff_puts(mv, f);
            fputs("\\fR", f);
        }
        fputs("\n", f);
        describe(o, desc, sizeof desc);
        cli_roff_puts(desc, f);
        fputs("\n", f);
    }
}

void cli_help_print(const cli_optspec *sp)
{
    const cli_command *c = cli_command_find(sp->cmd);
    if (help_roff)
        help_roff_out(sp, c);
    else
        help_text(sp, c);
}

/* ---- hevsim help [COMMAND] [--man] ------------------------------------------ */

/* The exit statuses of every command (cli.h), for `hevsim help` and the page. */
static const struct {
    int code;
    const char *text;
} exit_codes[] = {
    {0, "ok. A run that misses the trace is a result, and so is a store that runs empty: "
        "the vehicle falls behind and the miss is reported"},
    {1, "a run failed on valid input: the energy audit does not close, a numerical failure, "
        "out of memory"},
    {2, "bad input or usage: a file, key, value, option, override or output path "
        "(file:line:col: key: what is wrong)"},
    {3, "a resource limit would be exceeded (steps, grid sizes, memory): the message names "
        "the limit and the variable that raises it"},
};

static void usage_text(FILE *f)
{
    int n;
    const cli_command *cmds = cli_commands(&n);
    fprintf(f, "usage: hevsim COMMAND [ARGS] [OPTIONS]\n\ncommands:\n");
    for (int i = 0; i < n; ++i)
        if (cmds[i].run)
            fprintf(f, "  hevsim %s %s\n      %s\n", cmds[i].name, cmds[i].args, cmds[i].summary);
    fprintf(f, "\n'hevsim COMMAND --help' lists a command's options with their units and "
               "defaults;\noptions take their value as the next argument or after '='.\n"
               "With no command, hevsim runs its built-in default job.\n"
               "\nExit status (every command):\n");
    for (size_t i = 0; i < sizeof exit_codes / sizeof exit_codes[0]; ++i)
        fprintf(f, "  %d  %s\n", exit_codes[i].code, exit_codes[i].text);
    fprintf(f, "A failed command leaves no output file behind.\n");
}

void cli_usage(FILE *f)
{
    usage_text(f);
}

static const char man_head[] =
    ".\\\" hevsim(1) - generated by `hevsim help --man` from the command and option\n"
    ".\\\" tables of src/cli (do not edit: tests/cli_manpage.sh compares the two).\n"
    ".TH HEVSIM 1 \"2026-12-17\" \"hevsim %s\" \"User Commands\"\n"
    ".SH NAME\nhevsim \\- hybrid electric vehicle modelling and simulation\n"
    ".SH SYNOPSIS\n.B hevsim\n.RI [ COMMAND\n.RI [ ARGS ...]\n.RI [ OPTIONS ...]]\n"
    ".SH DESCRIPTION\n.B hevsim\nsimulates hybrid, conventional and battery-electric "
    "vehicles over drive\ncycles with the models of W. Liu,\n"
    ".IR \"Hybrid Electric Vehicle System Modeling and Control\" ,\n"
    "Sections 2.3\\(en3.5: fuel and energy use, emissions, battery current,\n"
    "voltage, SOC and temperature, and whether the vehicle follows the trace,\n"
    "with an energy audit that must close on every run.\n"
    "With no command it runs its built-in default job (the seed's series HEV on\nUDDS).\n"
    ".PP\nEvery command takes\n.B \\-\\-help\n(or\n.BR \\-h )\n"
    "and prints its options with their units and defaults.\n"
    "Options take their value as the next argument or after\n.BR = .\n"
    "An unknown option or key is answered with the nearest known one.\n"
    "A bad input is reported as\n.IR file:line:col: \" \" key: \" what is wrong\"\n"
    "(or with the option or\n.B \\-\\-set\nit came from), and no output file is left behind.\n"
    ".SH COMMANDS\n";

static const char man_tail[] =
    ".SH ENVIRONMENT\n.TP\n.B HEVSIM_DATA_PATH\n"
    "Colon-separated folders searched for shipped data (vehicles, components)\n"
    "before the built-in data folder.\n.TP\n.B HEVSIM_CYCLE_PATH\n"
    "Colon-separated folders searched for cycles by name.\n.TP\n.B HEVSIM_SHARED_DIR\n"
    "The shared reference data (drive cycles).\n.TP\n"
    ".BR HEVSIM_MAX_STEPS \", \" HEVSIM_MAX_DP_POINTS \", \" HEVSIM_MAX_DP_CELLS \", \" "
    "HEVSIM_MAX_MEMORY_MB\n"
    "Raise the resource limits (defaults 10000000 steps, 5001 and 10000000 for\n"
    "the dynamic-programming grid, 4096 MiB).\n"
    ".SH SEE ALSO\nThe documentation pages under\n.I docs/\n"
    "of the source tree: one per model,\n.I cli.md\nfor the command line and\n"
    ".I reliability.md\nfor the contract.\n";

/* The page: fixed prose, then each command's section from its own --help
** in roff, then the exit statuses. */
static int man_page(void)
{
    printf(man_head, HEV_VERSION_STRING);
    int n;
    const cli_command *cmds = cli_commands(&n);
    cli_help_set_roff(true);
    for (int i = 0; i < n; ++i) {
        const cli_command *c = &cmds[i];
        const char *sub = strchr(c->name, ' ');
        int (*run)(int, char **) = c->run;
        char name[64], help[] = "--help";
        snprintf(name, sizeof name, "%s", sub ? sub + 1 : c->name);
        if (sub) { /* "hppc generate": the group's run with the subcommand */
            for (int j = 0; j < n; ++j)
                if (!strncmp(cmds[j].name, c->name, (size_t)(sub - c->name)) &&
                    cmds[j].name[sub - c->name] == '\0')
                    run = cmds[j].run;
            char *argv[] = {(char *)"group", name, help, NULL};
            run(3, argv);
        } else if (!c->group) {
            char *argv[] = {name, help, NULL};
            run(2, argv);
        }
    }
    cli_help_set_roff(false);
    printf(".SH EXIT STATUS\n");
    for (size_t i = 0; i < sizeof exit_codes / sizeof exit_codes[0]; ++i) {
        printf(".TP\n.B %d\n", exit_codes[i].code);
        cli_roff_puts(exit_codes[i].text, stdout);
        printf(".\n");
    }
    printf(".PP\nA failed command leaves no output file behind.\n");
    fputs(man_tail, stdout);
    return CLI_EXIT_OK;
}

int cli_help_main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "--man") && argc == 2)
        return man_page();
    if (argc == 2 && argv[1][0] != '-') {
        const cli_command *c = cli_command_find(argv[1]);
        if (!c || !c->run)
            return cli_usage_error("help: unknown command '%s'", argv[1]);
        char help[] = "--help";
        char *av[] = {argv[1], help, NULL};
        return c->run(2, av);
    }
    if (argc > 1)
        return cli_usage_error("help: give a command name or --man, got '%s'", argv[1]);
    usage_text(stdout);
    return CLI_EXIT_OK;
}

int cli_help_group(const char *group)
{
    int n;
    const cli_command *cmds = cli_commands(&n);
    const size_t len = strlen(group);
    const cli_command *g = cli_command_find(group);
    printf("usage: hevsim %s SUBCOMMAND [ARGS] [OPTIONS]\n%s\n\nsubcommands:\n", group,
           g ? g->summary : "");
    for (int i = 0; i < n; ++i)
        if (!strncmp(cmds[i].name, group, len) && cmds[i].name[len] == ' ')
            printf("  hevsim %s %s\n      %s\n", cmds[i].name, cmds[i].args, cmds[i].summary);
    printf("\n'hevsim %s SUBCOMMAND --help' lists its options.\n", group);
    return CLI_EXIT_OK;
}
