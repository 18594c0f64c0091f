/* cli_opt.c - the subcommands' option parser on getopt_long (see cli_opt.h). */
#include "cli_opt.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

#define CLI_OPT_MAX 32     /* entries in one table */
#define CLI_OPT_VAL0 0x100 /* getopt_long's code of entry i: CLI_OPT_VAL0 + i (above any char) */

/*
** Prints "hevsim: CMD: " + ("--NAME" when name) + text with its first "%s"
** replaced by arg. The texts come from the tables, so they are not used as
** printf formats. Returns CLI_EXIT_INPUT.
*/
static int say(const char *cmd, const char *name, const char *text, const char *arg)
{
    const char *p = strstr(text, "%s");
    const int head = p ? (int)(p - text) : (int)strlen(text);
    return cli_usage_error("%s: %s%s%.*s%s%s", cmd, name ? "--" : "", name ? name : "", head,
                           text, p ? arg : "", p ? p + 2 : "");
}

static int unknown(const cli_optspec *sp, const char *arg)
{
    return say(sp->cmd, NULL, sp->unknown ? sp->unknown : "unknown option '%s'", arg);
}

static bool in_range(const cli_opt *o, double v)
{
    const bool lo_ok = (o->flags & CLI_OPT_OPEN_LO) ? v > o->lo : v >= o->lo;
    const bool hi_ok = (o->flags & CLI_OPT_OPEN_HI) ? v < o->hi : v <= o->hi;
    return lo_ok && hi_ok;
}

/*
** Reads a DOUBLE or INT value into its destination. The whole text must be
** the number (strtod / strtol, base 10), finite and in range; CLI_OPT_LAX
** reads as the checks that came before this parser did (cli_opt.h).
*/
static int store_number(const char *cmd, const cli_opt *o, const char *value)
{
    const bool lax = (o->flags & CLI_OPT_LAX) != 0;
    char *end;
    bool ok;
    double v;
    if (o->kind == CLI_OPT_DOUBLE) {
        v = strtod(value, &end);
        ok = (end != value || lax) && *end == '\0' && isfinite(v);
    } else {
        errno = 0;
        const long l = strtol(value, &end, 10);
        v = (double)l;
        ok = lax || (end != value && *end == '\0' && errno == 0);
    }
    if (!ok || !in_range(o, v)) {
        char text[128];
        if (!o->bad)
            snprintf(text, sizeof text, ": '%%s' is not a number in [%g, %g]", o->lo, o->hi);
        return say(cmd, o->name, o->bad ? o->bad : text, value);
    }
    if (o->kind == CLI_OPT_DOUBLE)
        *o->d = v;
    else
        *o->i = (int)v;
    return CLI_EXIT_OK;
}

static int store(const char *cmd, const cli_opt *o, const char *value)
{
    switch (o->kind) {
    case CLI_OPT_FLAG:
        *o->b = true;
        return CLI_EXIT_OK;
    case CLI_OPT_STRING:
        *o->s = value;
        return CLI_EXIT_OK;
    case CLI_OPT_DOUBLE:
    case CLI_OPT_INT:
        return store_number(cmd, o, value);
    case CLI_OPT_CALL:
        return o->call(o, value);
    }
    return CLI_EXIT_INPUT;
}

static int positional(const cli_optspec *sp, cli_args *pos, char *arg)
{
    if (!strcmp(arg, "-") && !sp->dash_pos)
        return unknown(sp, arg);
    if (sp->max_pos >= 0 && pos->n >= sp->max_pos)
        return say(sp->cmd, NULL, sp->too_many ? sp->too_many : "unexpected argument '%s'", arg);
    if (sp->check_pos) {
        int rc = sp->check_pos(pos->n, arg);
        if (rc != CLI_EXIT_OK)
            return rc;
    }
    pos->v[pos->n++] = arg; /* argv[1 + n]: at or before arg, already read */
    return CLI_EXIT_OK;
}

/* True if arg spells "--name" or "--name=..." (getopt_long also takes an
** unambiguous abbreviation, which the command line never did). */
static bool spelled_out(const char *arg, const char *name)
{
    const size_t n = strlen(name);
    return !strncmp(arg, "--", 2) && !strncmp(arg + 2, name, n) &&
           (arg[2 + n] == '\0' || arg[2 + n] == '=');
}

/*
** getopt_long with "-:": every non-option comes back in order as code 1
** (no permutation), a missing value as ':'; opterr = 0, the messages are
** ours. There are no short options, so each call reads exactly the element
** argv[optind] (optind 0, glibc's full re-initialisation, reads 1).
*/
int cli_opt_parse(const cli_optspec *sp, int argc, char **argv, cli_args *pos)
{
    struct option lopt[CLI_OPT_MAX + 1];
    int n = 0;
    for (; sp->opts[n].name; ++n) {
        if (n == CLI_OPT_MAX)
            return cli_usage_error("%s: too many options in its table (internal)", sp->cmd);
        lopt[n] = (struct option){sp->opts[n].name,
                                  sp->opts[n].kind == CLI_OPT_FLAG ? no_argument
                                                                   : required_argument,
                                  NULL, CLI_OPT_VAL0 + n};
    }
    lopt[n] = (struct option){NULL, 0, NULL, 0};
    pos->n = 0;
    pos->v = argv + 1;
    opterr = 0;
    optind = 0;
    for (;;) {
        const int cur = optind > 0 ? optind : 1;
        if (cur < argc && !strcmp(argv[cur], "--")) /* getopt's end of options: not ours */
            return unknown(sp, argv[cur]);
        const int c = getopt_long(argc, argv, "-:", lopt, NULL);
        if (c == -1)
            return pos->n < sp->min_pos ? cli_usage_error("%s: %s", sp->cmd, sp->too_few) : -1;
        int rc;
        if (c == 1) {
            rc = positional(sp, pos, argv[cur]);
        } else {
            const int k = (c == ':' ? optopt : c) - CLI_OPT_VAL0;
            if (k < 0 || k >= n || !spelled_out(argv[cur], sp->opts[k].name))
                return unknown(sp, argv[cur]);
            const char *vcmd = sp->val_cmd ? sp->val_cmd : sp->cmd;
            if (c == ':')
                return say(vcmd, sp->opts[k].name, " needs a value", "");
            rc = store(vcmd, &sp->opts[k], optarg);
        }
        if (rc != CLI_EXIT_OK)
            return rc;
    }
}
