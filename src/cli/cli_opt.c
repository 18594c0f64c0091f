/* cli_opt.c - the subcommands' option parser on getopt_long (see cli_opt.h). */
#include "cli_opt.h"

#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hevsim/suggest.h"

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

/*
** An unknown argument: the command's message, and for something spelt like
** an option ("--cyle", "--cyle=us06") the nearest option of the table by
** edit distance (suggest.h), hidden ones and --help included.
*/
static int unknown(const cli_optspec *sp, const char *arg)
{
    const char *names[CLI_OPT_MAX + 2];
    size_t n = 0;
    for (const cli_opt *o = sp->opts; o->name && n < CLI_OPT_MAX; ++o)
        names[n++] = o->name;
    names[n++] = "help";
    char word[HEV_SUGGEST_MAX_LEN + 1] = "";
    if (!strncmp(arg, "--", 2) && arg[2]) {
        snprintf(word, sizeof word, "%s", arg + 2);
        word[strcspn(word, "=")] = '\0';
    } else if (arg[0] == '-' && arg[1] && arg[1] != '-') {
        snprintf(word, sizeof word, "%s", arg + 1); /* "-cycle": one dash */
    }
    const char *near = word[0] ? hev_suggest(word, names, n) : NULL;
    if (!near && word[0] && arg[1] != '-')
        for (size_t i = 0; i < n && !near; ++i)
            if (!strcmp(word, names[i]))
                near = names[i]; /* "-cycle" for "--cycle" */
    say(sp->cmd, NULL, sp->unknown ? sp->unknown : "unknown option '%s'", arg);
    if (near)
        fprintf(stderr, "hevsim: %s: did you mean '--%s'?\n", sp->cmd, near);
    return CLI_EXIT_INPUT;
}

static bool in_range(const cli_opt *o, double v)
{
    const bool lo_ok = (o->flags & CLI_OPT_OPEN_LO) ? v > o->lo : v >= o->lo;
    const bool hi_ok = (o->flags & CLI_OPT_OPEN_HI) ? v < o->hi : v <= o->hi;
    return lo_ok && hi_ok;
}

/*
** True if text is a plain decimal number as a user types it: an optional
** sign, digits with at most one point, an optional exponent. Leaves out what
** strtod would also take (leading blanks, "inf", "nan", hex) so that only
** numbers reach it.
*/
static bool decimal_text(const char *t, bool integer)
{
    if (*t == '+' || *t == '-')
        ++t;
    int digits = 0, points = 0;
    for (; (*t >= '0' && *t <= '9') || (*t == '.' && !integer); ++t) {
        if (*t == '.')
            ++points;
        else
            ++digits;
    }
    if (digits == 0 || points > 1)
        return false;
    if (!integer && (*t == 'e' || *t == 'E')) {
        ++t;
        if (*t == '+' || *t == '-')
            ++t;
        if (!(*t >= '0' && *t <= '9'))
            return false;
        while (*t >= '0' && *t <= '9')
            ++t;
    }
    return *t == '\0';
}

/*
** Reads a DOUBLE or INT value into its destination. The whole text must be
** the number (an empty one is refused), finite and not subnormal, without
** overflow or underflow (strtod's ERANGE: 1e999, 1e-320), an INT without
** overflow (99999999999), and in the option's range. Any refusal names the
** option and shows the value.
*/
static int store_number(const char *cmd, const cli_opt *o, const char *value)
{
    char *end = NULL;
    bool ok = decimal_text(value, o->kind == CLI_OPT_INT);
    double v = 0.0;
    errno = 0;
    if (ok && o->kind == CLI_OPT_DOUBLE) {
        v = strtod(value, &end);
        ok = *end == '\0' && errno == 0 && isfinite(v) && fpclassify(v) != FP_SUBNORMAL;
    } else if (ok) {
        const long l = strtol(value, &end, 10);
        ok = *end == '\0' && errno == 0 && l >= INT_MIN && l <= INT_MAX;
        v = (double)l;
    }
    if (!ok || !in_range(o, v)) {
        char text[128];
        if (!o->bad)
            snprintf(text, sizeof text, ": '%%s' is not a%s number in [%g, %g]",
                     o->kind == CLI_OPT_INT ? " whole" : "", o->lo, o->hi);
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
        if (!value[0] && !(o->flags & CLI_OPT_EMPTY_OK))
            return say(cmd, o->name, " needs a value, got ''", "");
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
** True if the arguments ask for help: "--help" or "-h" as an argument of
** its own, not as the value of an option ("--title -h" is a title). Asked
** for anywhere, help wins over any other argument, right or wrong.
*/
static bool wants_help(const cli_optspec *sp, int argc, char **argv)
{
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h"))
            return true;
        if (!strcmp(a, "--"))
            return false;
        for (const cli_opt *o = sp->opts; o->name; ++o)
            if (o->kind != CLI_OPT_FLAG && !strncmp(a, "--", 2) && !strcmp(a + 2, o->name)) {
                ++i; /* its value */
                break;
            }
    }
    return false;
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
    if (wants_help(sp, argc, argv)) {
        cli_help_print(sp);
        return CLI_EXIT_OK;
    }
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
            if (c == ':') /* "option '--cycle' needs a value" */
                return cli_usage_error("%s: option '--%s' needs a value", vcmd, sp->opts[k].name);
            rc = store(vcmd, &sp->opts[k], optarg);
        }
        if (rc != CLI_EXIT_OK)
            return rc;
    }
}
