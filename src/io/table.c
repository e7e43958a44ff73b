/* table.c - CSV input with a header (see table.h). */
#include <string.h>
#include "report.h"
#include "table.h"

/* Like cli_reader_next_data, but keeps the last '#' comment line (a header commented out?). */
static cli_line next_header(cli_table *t)
{
    cli_line st;
    for (;;) {
        const char *p;
        st = cli_reader_next(&t->in);
        if (st != CLI_LINE_OK || !cli_line_is_skippable(t->in.buf))
            break;
        for (p = t->in.buf; *p == ' ' || *p == '\t'; p++)
            ;
        if (*p == '#') {
            t->comment_line = t->in.line;
            snprintf(t->comment, sizeof t->comment, "%s", p + 1);
        }
    }
    if (st == CLI_LINE_OK)
        return st;
    return cli_reader_check(&t->in, st);
}

void cli_table_hint(cli_table *t, const char *name)
{
    char names[sizeof t->comment], *f[CLI_MAX_FIELDS];
    int i, n;
    if (t->comment_line == 0)
        return;
    memcpy(names, t->comment, sizeof names);
    n = cli_csv_split(names, f, CLI_MAX_FIELDS);
    for (i = 0; i < n && i < CLI_MAX_FIELDS; i++)
        if (strcmp(f[i], name) == 0) {
            cli_report(t->in.msg, t->in.name, t->comment_line,
                       "this line names '%s' but starts with '#': it is a comment, not the header", name);
            return;
        }
}

int cli_table_begin(cli_table *t, FILE *fp, const char *name, FILE *msg)
{
    cli_line st;
    int n, i;
    cli_reader_init(&t->in, fp, name, msg);
    cli_reader_direct(&t->in); /* fk's and solve's inputs: opened for the table alone */
    t->ncols = 0;
    t->header_line = 0;
    t->ordinal = 0;
    t->good = 0;
    t->ioerr = 0;
    t->comment_line = 0;
    t->comment[0] = '\0';
    st = next_header(t);
    if (st == CLI_LINE_EOF) {
        cli_report(msg, name, 0, "empty input: no header line");
        return CLI_EXIT_DATAERR;
    }
    if (st != CLI_LINE_OK) {
        if (t->in.reports == 0)
            cli_report(msg, name, t->in.line, "cannot read the header line");
        return CLI_EXIT_DATAERR;
    }
    t->header_line = t->in.line;
    if (strchr(t->in.buf, '\r') != NULL) {
        cli_report(msg, name, t->in.line, "the header line holds a carriage return (CR): are the "
                   "line ends CR only? Convert them to LF, e.g. tr '\\r' '\\n'");
        return CLI_EXIT_DATAERR;
    }
    memcpy(t->header, t->in.buf, t->in.len + 1);
    n = cli_csv_split(t->header, t->names, CLI_MAX_FIELDS);
    if (n < 0) {
        cli_report(msg, name, t->in.line, "header: unterminated quoted field");
        return CLI_EXIT_DATAERR;
    }
    if (n > CLI_MAX_FIELDS) {
        cli_report(msg, name, t->in.line, "header has %d columns, at most %d are supported", n, CLI_MAX_FIELDS);
        return CLI_EXIT_DATAERR;
    }
    for (i = 0; i < n; i++)
        if (t->names[i][0] == '\0') {
            cli_report(msg, name, t->in.line, "header: column %d has no name", i + 1);
            return CLI_EXIT_DATAERR;
        }
    t->ncols = n;
    return 0;
}

int cli_table_column(cli_table *t, const char *name)
{
    int i, found = -1;
    for (i = 0; i < t->ncols; i++) {
        if (strcmp(t->names[i], name) != 0)
            continue;
        if (found >= 0) {
            cli_report(t->in.msg, t->in.name, t->header_line, "header: column '%s' appears twice", name);
            return -2;
        }
        found = i;
    }
    return found;
}

int cli_table_next(cli_table *t)
{
    cli_line st = cli_reader_next_data(&t->in);
    int n;
    if (st == CLI_LINE_EOF)
        return 0;
    t->ordinal++;
    if (st == CLI_LINE_IOERR) {
        t->ioerr = 1;
        return 0;
    }
    if (st != CLI_LINE_OK)
        return -1;
    n = cli_csv_split_len(t->in.buf, t->in.len, t->fields, CLI_MAX_FIELDS);
    if (n < 0) {
        cli_reader_report(&t->in, t->in.line, "unterminated quoted field");
        return -1;
    }
    if (n != t->ncols) {
        cli_reader_report(&t->in, t->in.line, "%s fields: %d, the header has %d",
                   n < t->ncols ? "too few" : "too many", n, t->ncols);
        return -1;
    }
    t->good++;
    return 1;
}

int cli_table_end(cli_table *t)
{
    cli_reader_summary(&t->in);
    if (t->ioerr)
        return CLI_EXIT_DATAERR;
    if (t->ordinal == 0) {
        cli_report(t->in.msg, t->in.name, t->header_line, "no data rows after the header");
        return CLI_EXIT_DATAERR;
    }
    return 0;
}
