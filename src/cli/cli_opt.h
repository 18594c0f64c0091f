/*
** cli_opt.h - the one option parser of the hevsim subcommands, on glibc's
** getopt_long. A subcommand declares a table of its options (cli_opt: long
** name, kind of value, where it goes, accepted range, texts for a later
** generated --help) and a cli_optspec (message prefix, how many positional
** arguments it takes), then calls cli_opt_parse(), which stores every value
** and hands back the positional arguments in order.
**
** Only long options: "--name VALUE" or "--name=VALUE", and --help / -h,
** which every command takes: it prints the command's usage and its table
** (cli_help_print) and the parse returns CLI_EXIT_OK. Arguments are read
** strictly left to right and the first error stops the parse, printed as
** "hevsim: CMD: ..." (exit status CLI_EXIT_INPUT): an unknown option (with
** the nearest name of the table: "did you mean '--cycle'?"), an
** abbreviated one, "--", a missing value ("option '--NAME' needs a value"), a number
** that is not one (empty, trailing text, overflow, subnormal) or is outside
** its range, one positional argument too many, too few at the end.
*/
#ifndef HEVSIM_CLI_OPT_H
#define HEVSIM_CLI_OPT_H

#include <stdbool.h>
#include <stdio.h>

typedef enum cli_opt_kind {
    CLI_OPT_FLAG,   /* no value: *b = true */
    CLI_OPT_STRING, /* *s = the value (points into argv); not empty unless
                    ** CLI_OPT_EMPTY_OK */
    CLI_OPT_DOUBLE, /* *d = the value: a decimal number (sign, digits, point,
                    ** exponent; nothing else), finite, not subnormal, in lo..hi */
    CLI_OPT_INT,    /* *i = the value: a whole decimal number in lo..hi */
    CLI_OPT_CALL    /* call(opt, value): values that need more than storing
                    ** (lists, repeated options kept in order, checks made
                    ** as the option is met) */
} cli_opt_kind;

/* cli_opt.flags */
#define CLI_OPT_OPEN_LO 1u /* lo itself is refused: (lo, ... */
#define CLI_OPT_OPEN_HI 2u /* hi itself is refused: ..., hi) */
#define CLI_OPT_EMPTY_OK 4u /* STRING: an empty value is taken (else refused) */
#define CLI_OPT_HIDDEN 8u  /* parsed but not listed by --help (e.g. an --out the command
                           ** refuses with its own message) */

typedef struct cli_opt cli_opt;
struct cli_opt {
    const char *name; /* without "--"; NULL ends a table */
    cli_opt_kind kind;
    union { /* where the value goes, by kind */
        bool *b;
        const char **s;
        double *d;
        int *i;
        void *ctx; /* CLI_OPT_CALL: for call(), as opt->ctx */
    };
    double lo, hi;   /* DOUBLE, INT: accepted range (closed unless flags say) */
    unsigned flags;  /* CLI_OPT_OPEN_LO | CLI_OPT_OPEN_HI | CLI_OPT_EMPTY_OK */
    /* DOUBLE, INT: message for a refused value, after "CMD: --NAME"; a "%s"
    ** in it is replaced by the value. NULL: ": '%s' is not a number in
    ** [lo, hi]" ("a whole number" for INT). */
    const char *bad;
    /* CLI_OPT_CALL: returns CLI_EXIT_OK, or an exit code (message printed). */
    int (*call)(const cli_opt *opt, const char *value);
    /* For the generated --help and man page (cli_help_print). */
    const char *unit; /* the value's unit or form: "s", "kW", "FILE.csv" */
    const char *def;  /* its default, as text; NULL: none */
    const char *help; /* one line: what it does */
};

typedef struct cli_optspec {
    const char *cmd;      /* message prefix: "battery", "hppc identify" */
    const char *val_cmd;  /* prefix of the messages about a value (missing, bad
                          ** number); NULL: cmd */
    const cli_opt *opts;  /* the table, ended by an entry without name */
    int min_pos;          /* positional arguments needed */
    const char *too_few;  /* message when fewer are given (no "%s") */
    int max_pos;          /* positional arguments allowed; -1: any number */
    const char *too_many; /* message for one more ("%s": it); NULL:
                          ** "unexpected argument '%s'" */
    const char *unknown;  /* message for an unknown option ("%s": it); NULL:
                          ** "unknown option '%s'" */
    bool dash_pos;        /* a lone "-" is a positional argument, not an unknown option */
    /* Optional: vets the k-th (0-based) positional argument as it is met;
    ** returns CLI_EXIT_OK, or an exit code (message printed). */
    int (*check_pos)(int k, const char *arg);
} cli_optspec;

typedef struct cli_args {
    int n;
    char **v; /* the positional arguments in order */
} cli_args;

/*
** Parses argv[1..argc-1] (argv[0]: the subcommand) against spec. Returns -1
** when parsed (values stored, pos filled), else the exit code (message
** printed). The positional arguments are gathered in place at argv[1..n]
** (pos->v = argv + 1), as GNU getopt itself reorders argv. Resets getopt's
** state first, so a process may parse several times.
*/
int cli_opt_parse(const cli_optspec *spec, int argc, char **argv, cli_args *pos);

/*
** Prints the help of the command spec describes: usage (the positional
** arguments of cli_command_find(spec->cmd)), its summary, and every option
** of the table but the hidden ones with its value's form, unit, range and
** default. As text (--help), or as roff for the man page when
** cli_help_set_roff(true) (hevsim help --man).
*/
void cli_help_print(const cli_optspec *spec);
void cli_help_set_roff(bool on);
bool cli_help_roff(void);
/* Text escaped for roff (backslashes, hyphens as \-, a leading dot or quote). */
void cli_roff_puts(const char *text, FILE *f);

/* The table entries for --json and --out FILE into a cli_opts (cli.h), which
** most subcommands take. */
#define CLI_OPT_JSON_OUT(o) CLI_OPT_JSON_OUT_AS(o, "FILE", "write the output file")
/* The same with --out's form and what it writes, for --help. */
#define CLI_OPT_JSON_OUT_AS(o, form, what)                                                     \
    {.name = "json", .kind = CLI_OPT_FLAG, .b = &(o)->json,                                    \
     .help = "print one JSON object instead of text"},                                         \
    {.name = "out", .kind = CLI_OPT_STRING, .s = &(o)->out, .unit = form, .help = what}

/* --json alone, for the commands that write no file (a given --out is
** refused by the command, with its own message). */
#define CLI_OPT_JSON_ONLY(o)                                                                   \
    {.name = "json", .kind = CLI_OPT_FLAG, .b = &(o)->json,                                    \
     .help = "print one JSON object instead of text"},                                         \
    {.name = "out", .kind = CLI_OPT_STRING, .s = &(o)->out, .flags = CLI_OPT_HIDDEN}

#endif /* HEVSIM_CLI_OPT_H */
