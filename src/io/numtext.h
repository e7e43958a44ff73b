/*
 * numtext.h - numbers as text: strict parsing of the input's fields and
 * options, and the shortest round-trip text of the output's.
 */
#ifndef SWARMIK_IO_NUMTEXT_H
#define SWARMIK_IO_NUMTEXT_H

#include <stddef.h>
#include <stdint.h>

/* Outcome of parsing one number. */
typedef enum cli_num {
    CLI_NUM_OK = 0,
    CLI_NUM_EMPTY,     /* nothing there */
    CLI_NUM_SYNTAX,    /* not a number, or junk after it */
    CLI_NUM_NOTFINITE, /* nan, inf, or beyond double */
    CLI_NUM_RANGE,     /* outside the range asked for (integers) */
    CLI_NUM_FLOAT      /* finite, but beyond float in the float build */
} cli_num;

/* A short phrase for a cli_num ("is not a number", ...). */
const char *cli_num_phrase(cli_num r);

/*
 * A finite decimal number, the whole string (leading and trailing blanks
 * allowed), that also fits the build's swarmik_real.
 */
cli_num cli_parse_real(const char *s, double *out);

/* An integer in [min, max], the whole string. */
cli_num cli_parse_long(const char *s, long min, long max, long *out);

/* An unsigned 64-bit integer (ids and seeds), decimal, no sign. */
cli_num cli_parse_u64(const char *s, uint64_t *out);

/* The --seed option's value: 0, or -1 with the usage message in err. */
int cli_parse_seed(const char *arg, uint64_t *seed, char *err, size_t errlen);

/*
 * Numbers in the output: the fewest significant digits (15..17 in double,
 * 6..9 in float) that read back to exactly the value written, so answers
 * keep their precision through a CSV (the text of "%.Ng", made by
 * shortest.c without printf or strtod).  Appends to buf at *pos (bounded by
 * cap); returns 0, or -1 when buf is full.
 */
int cli_put_real(char *buf, size_t cap, size_t *pos, double v);
int cli_put_str(char *buf, size_t cap, size_t *pos, const char *s);

/* One byte, as cli_put_str would append it: a row's separators, inline (a
 * row has a score of them, and a call cost a third of a short field). */
static inline int cli_put_char(char *buf, size_t cap, size_t *pos, char c)
{
    if (*pos >= cap || cap - *pos < 2) {
        if (*pos < cap)
            buf[*pos] = '\0';
        return -1;
    }
    buf[*pos] = c;
    buf[++*pos] = '\0';
    return 0;
}
int cli_put_u64(char *buf, size_t cap, size_t *pos, uint64_t v);
int cli_put_long(char *buf, size_t cap, size_t *pos, long v);

/* An output line being built (a row of solve, reach): bad once anything did not fit. */
typedef struct cli_row_text {
    char buf[8192];
    size_t pos;
    int bad;
} cli_row_text;

/* ",v" and its kin: the line's next field. */
static inline void cli_row_real(cli_row_text *t, double v)
{
    t->bad |= cli_put_char(t->buf, sizeof t->buf, &t->pos, ',');
    t->bad |= cli_put_real(t->buf, sizeof t->buf, &t->pos, v);
}

static inline void cli_row_long(cli_row_text *t, long v)
{
    t->bad |= cli_put_char(t->buf, sizeof t->buf, &t->pos, ',');
    t->bad |= cli_put_long(t->buf, sizeof t->buf, &t->pos, v);
}

#endif
