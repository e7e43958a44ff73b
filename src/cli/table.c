/* table.c - CSV input with a header (see table.h). */
#include <string.h>
#include "cli.h"
#include "table.h"

int cli_table_begin(cli_table *t, FILE *fp, const char *name, FILE *msg)
{
    cli_line st;
    int n, i;
    cli_reader_init(&t->in, fp, name, msg);
    t->ncols = 0;
    t->header_line = 0;
    t->ordinal = 0;
    t->good = 0;
    t->ioerr = 0;
    st = cli_reader_next_data(&t->in);
    if (st == CLI_LINE_EOF) {
        cli_report(msg, name, 0, "empty input: no header line");
        return CLI_EXIT_DATAERR;
    }
    if (st != CLI_LINE_OK) {
        cli_report(msg, name, t->in.line, "cannot read the header line");
        return CLI_EXIT_DATAERR;
    }
    t->header_line = t->in.line;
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
    n = cli_csv_split(t->in.buf, t->fields, CLI_MAX_FIELDS);
    if (n < 0) {
        cli_report(t->in.msg, t->in.name, t->in.line, "unterminated quoted field");
        return -1;
    }
    if (n != t->ncols) {
        cli_report(t->in.msg, t->in.name, t->in.line, "%s fields: %d, the header has %d",
                   n < t->ncols ? "too few" : "too many", n, t->ncols);
        return -1;
    }
    t->good++;
    return 1;
}

int cli_table_end(cli_table *t)
{
    if (t->ioerr)
        return CLI_EXIT_DATAERR;
    if (t->ordinal == 0) {
        cli_report(t->in.msg, t->in.name, t->header_line, "no data rows after the header");
        return CLI_EXIT_DATAERR;
    }
    return 0;
}
