/* opts.c - the option scanner (see opts.h). */
#include <stdio.h>
#include <string.h>
#include "opts.h"

void cli_opts_init(cli_opts *s, int argc, char **argv)
{
    s->argc = argc;
    s->argv = argv;
    s->index = 0;
    s->only_operands = 0;
    s->arg = NULL;
    s->word = NULL;
    s->err[0] = '\0';
}

static int is_negative_number(const char *w)
{
    return w[0] == '-' && ((w[1] >= '0' && w[1] <= '9') || (w[1] == '.' && w[2] >= '0' && w[2] <= '9'));
}

static const cli_option *find_long(const cli_option *opts, const char *name, size_t len)
{
    for (; opts->id != 0; opts++)
        if (strlen(opts->name) == len && strncmp(opts->name, name, len) == 0)
            return opts;
    return NULL;
}

static const cli_option *find_short(const cli_option *opts, char c)
{
    for (; opts->id != 0; opts++)
        if (opts->short_name != 0 && opts->short_name == c)
            return opts;
    return NULL;
}

/* The value of an option: inline (after '=' or the short letter) or the next word. */
static int take_value(cli_opts *s, const cli_option *o, const char *inline_value)
{
    if (!o->has_arg) {
        if (inline_value != NULL) {
            snprintf(s->err, sizeof s->err, "option '--%s' takes no value", o->name);
            return CLI_OPT_ERROR;
        }
        s->arg = NULL;
        return o->id;
    }
    if (inline_value != NULL) {
        s->arg = inline_value;
        return o->id;
    }
    if (s->index >= s->argc) {
        snprintf(s->err, sizeof s->err, "option '%.60s' needs a value", s->word);
        return CLI_OPT_ERROR;
    }
    s->arg = s->argv[s->index++];
    return o->id;
}

int cli_opts_next(cli_opts *s, const cli_option *opts)
{
    const char *w;
    const cli_option *o;
    if (s->index >= s->argc)
        return CLI_OPT_END;
    w = s->argv[s->index++];
    s->word = w;
    if (s->only_operands || w[0] != '-' || w[1] == '\0' || is_negative_number(w)) {
        s->arg = w;
        return CLI_OPT_OPERAND;
    }
    if (w[1] == '-') {
        const char *name = w + 2, *eq;
        if (*name == '\0') {
            /* The word after "--" is an operand whatever it looks like (no recursion). */
            s->only_operands = 1;
            if (s->index >= s->argc)
                return CLI_OPT_END;
            s->word = s->arg = s->argv[s->index++];
            return CLI_OPT_OPERAND;
        }
        eq = strchr(name, '=');
        o = find_long(opts, name, eq != NULL ? (size_t)(eq - name) : strlen(name));
        if (o == NULL) {
            snprintf(s->err, sizeof s->err, "unknown option '%.60s'", w);
            return CLI_OPT_ERROR;
        }
        return take_value(s, o, eq != NULL ? eq + 1 : NULL);
    }
    o = find_short(opts, w[1]);
    if (o == NULL) {
        snprintf(s->err, sizeof s->err, "unknown option '%.60s'", w);
        return CLI_OPT_ERROR;
    }
    if (!o->has_arg && w[2] != '\0') {
        snprintf(s->err, sizeof s->err, "option '-%c' takes no value (got '%.60s')", w[1], w);
        return CLI_OPT_ERROR;
    }
    return take_value(s, o, w[2] != '\0' ? w + 2 : NULL);
}
