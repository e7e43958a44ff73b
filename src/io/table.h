/*
 * table.h - a CSV input with a header row, read one data row at a time.
 *
 * The first line that is not blank or a '#' comment is the header.  Every
 * data row must have as many fields as the header; a row that does not, or
 * that is too long, is reported (FILE:LINE: what) and skipped.  Works on
 * any FILE*, so it can be fuzzed through fmemopen.
 */
#ifndef SWARMIK_CLI_TABLE_H
#define SWARMIK_CLI_TABLE_H

#include "csv.h"

typedef struct cli_table {
    cli_reader in;
    char header[CLI_LINE_MAX + 1];   /* the header line; names point into it */
    char *names[CLI_MAX_FIELDS];
    int ncols;
    long header_line;                /* its line number, for messages */
    char *fields[CLI_MAX_FIELDS];    /* the current row, pointing into in.buf */
    long ordinal;                    /* data rows met so far, bad ones included */
    long good;                       /* rows returned */
    int ioerr;                       /* reading failed (reported) */
    long comment_line;               /* the last '#' line before the header (0: none) */
    char comment[256];               /* its start, for cli_table_hint */
} cli_table;

/*
 * Read the header.  0, or CLI_EXIT_DATAERR after a message (empty input, bad
 * header).  This and every later message about the table go to msg (NULL: none).
 * fp must not have been read from: the table reads its descriptor directly
 * (cli_reader_direct).
 */
int cli_table_begin(cli_table *t, FILE *fp, const char *name, FILE *msg);

/* The index of column name: -1 when absent; a message and -2 when it appears twice. */
int cli_table_column(cli_table *t, const char *name);

/*
 * After a message that column name is missing: when a '#' comment line
 * before the header names it, say that the line was read as a comment.
 */
void cli_table_hint(cli_table *t, const char *name);

/* 1: a row is in t->fields; 0: the end; -1: a bad line, reported and skipped. */
int cli_table_next(cli_table *t);

/* At the end: CLI_EXIT_DATAERR after a read error or (with a message) no data rows, else 0. */
int cli_table_end(cli_table *t);

#endif
