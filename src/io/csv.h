/*
 * csv.h - the CSV reader of the command line: bounded lines, split fields.
 *
 * Lines hold at most CLI_LINE_MAX bytes (not counting the line end).  A
 * longer line is reported by cli_reader_next and skipped whole, never cut
 * into rows.  "\r\n" line ends are accepted; '#' comment lines and blank
 * lines are skipped by the callers that allow them.  Fields are split on
 * ',', blanks around a field are dropped, and a field may be quoted
 * RFC 4180 style ("a ""b"", c" is one field).
 *
 * Input is read in blocks of CLI_IN_BUF bytes into the reader's own buffer:
 * with fread on the FILE*, or, after cli_reader_direct, with read(2) on its
 * descriptor, which returns what a pipe or terminal has without waiting for
 * a whole block (fread would wait).  Every function works on any FILE*, so a
 * fuzzer can feed one opened with fmemopen; cli_csv_split works on a plain
 * string.
 */
#ifndef SWARMIK_CLI_CSV_H
#define SWARMIK_CLI_CSV_H

#include <stdio.h>

#define CLI_LINE_MAX 4096  /* bytes in one line, the line end not counted */
#define CLI_MAX_FIELDS 64  /* fields in one row */
#define CLI_IN_BUF 16384   /* bytes read at a time */
/* An over-long line is skipped up to its end, but no further than this:
 * input with no line end in sight (/dev/zero, a binary) stops the reading. */
#define CLI_SKIP_MAX (256L * CLI_LINE_MAX)
/* Messages about one input; the rest are counted and the count is given. */
#define CLI_MAX_REPORTS 100

typedef enum cli_line {
    CLI_LINE_OK = 0,   /* a line is in reader->buf */
    CLI_LINE_EOF,      /* no more lines */
    CLI_LINE_TOOLONG,  /* the line was longer than CLI_LINE_MAX: skipped */
    CLI_LINE_NUL,      /* the line held a NUL byte: skipped */
    CLI_LINE_IOERR     /* reading failed, or the input is not text (reported): stop */
} cli_line;

typedef struct cli_reader {
    FILE *fp;
    int fd;                     /* read(2) from it (cli_reader_direct); -1: fread on fp */
    int may_block;              /* fd is not a regular file: a read may wait */
    int eof;                    /* the input has ended */
    size_t at, end;             /* the bytes read and not yet taken: in[at..end) */
    size_t nul_at;              /* the first NUL byte of in at or after where it was
                                 * searched from (end: none); see has_nul in csv.c */
    const char *name;           /* for messages: a path or "<stdin>" */
    FILE *msg;                  /* where they go (cli_report); NULL: nowhere */
    long line;                  /* number of the line last read, from 1 */
    int err;                    /* errno of a failed read; 0: none */
    long reports;               /* messages about this input so far (cli_reader_report) */
    int strict;                 /* 1: a bad line stops the reading (for the messages' wording) */
    size_t len;                 /* its length */
    char buf[CLI_LINE_MAX + 1]; /* the line, NUL-terminated, without its end */
    char in[CLI_IN_BUF];        /* input read ahead */
} cli_reader;

/* Read fp; messages about its lines name it name and go to msg (NULL: none). */
void cli_reader_init(cli_reader *r, FILE *fp, const char *name, FILE *msg);

/*
 * Read fp's descriptor directly from now on (when it has one), for a stream
 * nothing has read from yet (bytes stdio holds would be skipped); a stream
 * already at its end stays there.  Before a read that may wait (fp is not a
 * regular file), every output hands on its whole lines (cli_out_flush_live):
 * answers to the input so far are never held back waiting for more input.
 */
void cli_reader_direct(cli_reader *r);

/*
 * Read the next line.  A UTF-8 byte order mark before the first line is
 * dropped.  A read interrupted by a signal lets cli_signal_check act.
 */
cli_line cli_reader_next(cli_reader *r);

/* Report what is wrong with a line cli_reader_next returned as st (TOOLONG, NUL,
 * IOERR); returns st, or CLI_LINE_IOERR when the input cannot be read further. */
cli_line cli_reader_check(cli_reader *r, cli_line st);

/* The next line that is not blank or a '#' comment; messages for skipped bad lines. */
cli_line cli_reader_next_data(cli_reader *r);

/*
 * "swarmik: NAME:LINE: what" for this input (line 0: no line), at most
 * CLI_MAX_REPORTS of them; control bytes are shown escaped.
 */
void cli_reader_report(cli_reader *r, long line, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* After the last message: how many were not shown, if any. */
void cli_reader_summary(cli_reader *r);

/* 1 when the line is empty, all blanks, or a '#' comment. */
int cli_line_is_skippable(const char *line);

/*
 * Split line in place into fields (at most max of them are stored).
 * Returns the number of fields in the line, which may exceed max, or -1
 * for a quoted field that is not closed or is followed by junk.
 */
int cli_csv_split(char *line, char *fields[], int max);

/* The same for a line of len bytes with no NUL before line[len] (which is one):
 * a line cli_reader_next returned as CLI_LINE_OK, with r->len. */
int cli_csv_split_len(char *line, size_t len, char *fields[], int max);

#endif
