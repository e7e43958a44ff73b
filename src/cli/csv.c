/* csv.c - bounded line reader and CSV field splitter (see csv.h). */
#include <string.h>
#include "csv.h"
#include "cli.h"

void cli_reader_init(cli_reader *r, FILE *fp, const char *name, FILE *msg)
{
    r->fp = fp;
    r->name = name;
    r->msg = msg;
    r->line = 0;
    r->len = 0;
    r->buf[0] = '\0';
}

/* Drop the rest of an over-long line. */
static void skip_rest(FILE *fp)
{
    int c;
    while ((c = getc(fp)) != EOF && c != '\n')
        ;
}

cli_line cli_reader_next(cli_reader *r)
{
    size_t n = 0;
    int c, nul = 0;
    while ((c = getc(r->fp)) != EOF && c != '\n') {
        /* buf[CLI_LINE_MAX] may take the '\r' of a full-length CRLF line, dropped below. */
        if (n > CLI_LINE_MAX || (n == CLI_LINE_MAX && c != '\r')) {
            skip_rest(r->fp);
            r->line++;
            r->len = 0;
            r->buf[0] = '\0';
            return CLI_LINE_TOOLONG;
        }
        if (c == '\0')
            nul = 1;
        r->buf[n++] = (char)c;
    }
    if (c == EOF && ferror(r->fp))
        return CLI_LINE_IOERR;
    if (c == EOF && n == 0)
        return CLI_LINE_EOF;
    r->line++;
    if (n > 0 && r->buf[n - 1] == '\r')
        n--;
    r->buf[n] = '\0';
    r->len = n;
    return nul ? CLI_LINE_NUL : CLI_LINE_OK;
}

int cli_line_is_skippable(const char *line)
{
    while (*line == ' ' || *line == '\t')
        line++;
    return *line == '\0' || *line == '#';
}

cli_line cli_reader_next_data(cli_reader *r)
{
    for (;;) {
        cli_line st = cli_reader_next(r);
        switch (st) {
        case CLI_LINE_OK:
            if (!cli_line_is_skippable(r->buf))
                return CLI_LINE_OK;
            break;
        case CLI_LINE_TOOLONG:
            cli_report(r->msg, r->name, r->line, "line longer than %d bytes, skipped", CLI_LINE_MAX);
            return st;
        case CLI_LINE_NUL:
            cli_report(r->msg, r->name, r->line, "line holds a NUL byte, skipped");
            return st;
        case CLI_LINE_IOERR:
            cli_report(r->msg, r->name, r->line + 1, "read error");
            return st;
        case CLI_LINE_EOF:
            return st;
        }
    }
}

static int blank(char c)
{
    return c == ' ' || c == '\t';
}

/* One quoted field starting at *p (on the quote): unescape in place. */
static int take_quoted(char **p, char **field)
{
    char *in = *p + 1, *out = *p + 1;
    *field = out;
    for (;;) {
        if (*in == '\0')
            return -1;
        if (*in == '"') {
            if (in[1] != '"')
                break;
            in++;
        }
        *out++ = *in++;
    }
    in++;
    *out = '\0';
    while (blank(*in))
        in++;
    if (*in != ',' && *in != '\0')
        return -1;
    *p = in;
    return 0;
}

/* One plain field: blanks trimmed, ends at ',' or the end. */
static void take_plain(char **p, char **field)
{
    char *s = *p, *e;
    while (*s != ',' && *s != '\0')
        s++;
    e = s;
    while (e > *p && blank(e[-1]))
        e--;
    *field = *p;
    *p = s;
    /* s keeps the separator; the trailing blanks (if any) end the field. */
    if (e < s)
        *e = '\0';
}

int cli_csv_split(char *line, char *fields[], int max)
{
    char *p = line;
    int n = 0;
    for (;;) {
        char *field;
        char sep;
        while (blank(*p))
            p++;
        if (*p == '"') {
            if (take_quoted(&p, &field) != 0)
                return -1;
        } else {
            take_plain(&p, &field);
        }
        sep = *p;
        if (sep == ',')
            *p++ = '\0';
        if (n < max)
            fields[n] = field;
        n++;
        if (sep != ',')
            return n;
    }
}
