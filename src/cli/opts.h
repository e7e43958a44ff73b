/*
 * opts.h - a small command-line option scanner (no globals, no output).
 *
 * Long options "--name value" and "--name=value", short "-x value" and
 * "-xvalue", "--" ends the options.  Operands may come between options; a
 * word like "-30" or "-.5" is an operand (a negative angle), not an option.
 * Works on any argv-like array, so it can be fuzzed.
 */
#ifndef SWARMIK_CLI_OPTS_H
#define SWARMIK_CLI_OPTS_H

typedef struct cli_option {
    const char *name;  /* long name without "--" */
    char short_name;   /* 0 for none */
    int has_arg;       /* 1: takes a value */
    int id;            /* returned by cli_opts_next, > 0 */
} cli_option;

#define CLI_OPT_END 0       /* no more words */
#define CLI_OPT_OPERAND (-1) /* scan->arg is an operand */
#define CLI_OPT_ERROR (-2)  /* scan->err says why */

typedef struct cli_opts {
    int argc;
    char **argv;
    int index;              /* next word */
    int only_operands;      /* after "--" */
    const char *arg;        /* the value or operand */
    const char *word;       /* the option as written, for messages */
    char err[160];
} cli_opts;

void cli_opts_init(cli_opts *s, int argc, char **argv);

/* The next option's id, CLI_OPT_OPERAND, CLI_OPT_END or CLI_OPT_ERROR; opts ends with a zero id. */
int cli_opts_next(cli_opts *s, const cli_option *opts);

#endif
