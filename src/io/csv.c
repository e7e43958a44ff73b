/* csv.c - bounded line reader and CSV field splitter (see csv.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdarg.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "csv.h"
#include "report.h"
#include "output.h"

void cli_reader_init(cli_reader *r, FILE *fp, const char *name, FILE *msg)
{
    r->fp = fp;
    r->fd = -1;
    r->may_block = 0;
    r->eof = 0;
    r->at = r->end = r->nul_at = 0;
    r->name = name;
    r->msg = msg;
    r->line = 0;
    r->len = 0;
    r->err = 0;
    r->reports = 0;
    r->strict = 0;
    r->buf[0] = '\0';
}

void cli_reader_report(cli_reader *r, long line, const char *fmt, ...)
{
    va_list ap;
    if (r->reports++ >= CLI_MAX_REPORTS)
        return;
    va_start(ap, fmt);
    cli_vreport(r->msg, r->name, line, fmt, ap);
    va_end(ap);
}

void cli_reader_summary(cli_reader *r)
{
    if (r->reports > CLI_MAX_REPORTS)
        cli_report(r->msg, r->name, 0, "%ld more messages about this input not shown (at most %d are)",
                   r->reports - CLI_MAX_REPORTS, CLI_MAX_REPORTS);
    r->reports = CLI_MAX_REPORTS < r->reports ? CLI_MAX_REPORTS : r->reports;
}

void cli_reader_direct(cli_reader *r)
{
    struct stat st;
    int fd = fileno(r->fp);
    if (feof(r->fp)) {
        r->eof = 1; /* read to its end already (e.g. stdin as --robot -) */
        return;
    }
    if (fd < 0)
        return; /* not a descriptor (fmemopen): stdio it is */
    r->fd = fd;
    r->may_block = !(fstat(fd, &st) == 0 && S_ISREG(st.st_mode));
}

/*
 * Refill r->in: the bytes read (> 0), 0 at the end, -1 after a failed read
 * (r->err; it stays failed).  A read cut short by a signal (EINTR: the
 * handlers do not restart) lets the signal act, else goes on.  Before a
 * read that may wait (a pipe, a terminal), every output hands on its whole
 * lines: the rows of the input so far reach the reader before more input
 * is waited for.
 */
static long fill(cli_reader *r)
{
    long n;
    const char *z;
    r->at = r->end = r->nul_at = 0;
    if (r->err != 0)
        return -1;
    if (r->eof)
        return 0;
    for (;;) {
        if (r->fd >= 0) {
            if (r->may_block)
                cli_out_flush_live();
            n = (long)read(r->fd, r->in, sizeof r->in);
            if (n >= 0)
                break;
            if (errno != EINTR) {
                r->err = errno != 0 ? errno : EIO;
                return -1;
            }
        } else {
            n = (long)fread(r->in, 1, sizeof r->in, r->fp);
            if (!ferror(r->fp))
                break;
            if (errno != EINTR) {
                r->err = errno != 0 ? errno : EIO;
                if (n == 0)
                    return -1;
                break; /* the bytes before the failure first */
            }
            clearerr(r->fp);
            if (n > 0)
                break;
        }
        cli_signal_check();
    }
    cli_signal_check();
    r->eof = n == 0;
    r->end = (size_t)n;
    z = memchr(r->in, '\0', r->end);
    r->nul_at = z != NULL ? (size_t)(z - r->in) : r->end;
    return n;
}

/*
 * 1 when in[from..from+len) holds a NUL byte.  The block is searched once when
 * it is read, not a line at a time: in[from..nul_at) holds none as long as
 * nul_at >= from (the search started at or before from, and from only grows
 * until the next fill); once the reading has passed it, the next is searched.
 */
static int has_nul(cli_reader *r, size_t from, size_t len)
{
    if (r->nul_at < from) {
        const char *z = memchr(r->in + from, '\0', r->end - from);
        r->nul_at = z != NULL ? (size_t)(z - r->in) : r->end;
    }
    return r->nul_at < from + len;
}

/* Drop the rest of an over-long line: 0, or -1 when no line end comes within CLI_SKIP_MAX. */
static int skip_rest(cli_reader *r)
{
    long left = CLI_SKIP_MAX;
    while (left > 0) {
        const char *p = r->in + r->at, *nl;
        size_t avail = r->end - r->at;
        if (avail == 0) {
            if (fill(r) <= 0)
                return 0;
            continue;
        }
        if (avail > (size_t)left)
            avail = (size_t)left;
        nl = memchr(p, '\n', avail);
        if (nl != NULL) {
            r->at += (size_t)(nl - p) + 1;
            return 0;
        }
        r->at += avail;
        left -= (long)avail;
    }
    return -1;
}

#define BOM "\xEF\xBB\xBF"

/* A UTF-8 byte order mark before the first line: not part of the header. */
static void drop_bom(cli_reader *r, size_t *n)
{
    if (r->line == 1 && *n >= 3 && memcmp(r->buf, BOM, 3) == 0) {
        memmove(r->buf, r->buf + 3, *n - 3);
        *n -= 3;
    }
}

/* The line is longer than CLI_LINE_MAX: skipped (buf[1] says whether NUL bytes were met). */
static cli_line too_long(cli_reader *r, int nul)
{
    r->line++;
    r->len = 0;
    r->buf[0] = '\0';
    r->buf[1] = nul ? '\1' : '\0';
    if (skip_rest(r) != 0) {
        cli_reader_report(r, r->line, "no line end within %ld bytes: not a text file? "
                          "Reading stopped", CLI_SKIP_MAX);
        return CLI_LINE_IOERR;
    }
    return CLI_LINE_TOOLONG;
}

/*
 * A line holds at most CLI_LINE_MAX bytes, or CLI_LINE_MAX and a '\r' (of
 * its "\r\n"); the byte after those ends it (too long) unless it is the '\n'.
 */
cli_line cli_reader_next(cli_reader *r)
{
    size_t n = 0;
    int nul = 0;
    for (;;) {
        const char *p = r->in + r->at, *nl;
        size_t avail = r->end - r->at, take;
        long got;
        if (avail == 0) {
            got = fill(r);
            if (got < 0)
                return CLI_LINE_IOERR;
            if (got == 0 && n == 0)
                return CLI_LINE_EOF;
            if (got == 0)
                break; /* a last line without its line end */
            continue;
        }
        nl = memchr(p, '\n', avail);
        take = nl != NULL ? (size_t)(nl - p) : avail;
        if (n + take > CLI_LINE_MAX) {
            /* k: the line's first byte beyond the bound (one further when the byte at
             * CLI_LINE_MAX is a '\r', which buf may take: dropped below with the "\r\n") */
            size_t k = CLI_LINE_MAX;
            if ((n > CLI_LINE_MAX ? r->buf[CLI_LINE_MAX] : p[CLI_LINE_MAX - n]) == '\r')
                k++;
            if (n + take > k) {
                nul |= has_nul(r, r->at, k - n);
                r->at += k - n + 1; /* that byte goes with the rest of the line */
                return too_long(r, nul);
            }
        }
        nul |= has_nul(r, r->at, take);
        memcpy(r->buf + n, p, take);
        n += take;
        r->at += take;
        if (nl != NULL) {
            r->at++;
            break;
        }
    }
    r->line++;
    drop_bom(r, &n);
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

/* NUL bytes at every other place, or a UTF-16 byte order mark: UTF-16 text. */
static int looks_utf16(const cli_reader *r, size_t len)
{
    const unsigned char *b = (const unsigned char *)r->buf;
    size_t i, even = 0, odd = 0;
    if (r->line == 1 && len >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) || (b[0] == 0xFE && b[1] == 0xFF)))
        return 1;
    for (i = 0; i < len; i++) {
        if (b[i] != 0)
            continue;
        if (i % 2)
            odd++;
        else
            even++;
    }
    return len >= 4 && (even + 1 >= len / 2 || odd + 1 >= len / 2);
}

cli_line cli_reader_check(cli_reader *r, cli_line st)
{
    const char *what = r->strict ? "stopped (--strict)" : "skipped";
    switch (st) {
    case CLI_LINE_TOOLONG:
        cli_reader_report(r, r->line, "line longer than %d bytes, %s", CLI_LINE_MAX, what);
        break;
    case CLI_LINE_NUL:
        if (looks_utf16(r, r->len)) {
            cli_reader_report(r, r->line, "the input looks like UTF-16 (NUL bytes between the "
                              "characters); convert it to UTF-8, e.g. iconv -f UTF-16 -t UTF-8. "
                              "Reading stopped");
            return CLI_LINE_IOERR;
        }
        cli_reader_report(r, r->line, "line holds a NUL byte, %s", what);
        break;
    case CLI_LINE_IOERR:
        if (r->err != 0)
            cli_reader_report(r, r->line + 1, "read error: %s", strerror(r->err));
        break;
    case CLI_LINE_OK:
    case CLI_LINE_EOF:
        break;
    }
    return st;
}

cli_line cli_reader_next_data(cli_reader *r)
{
    for (;;) {
        cli_line st = cli_reader_next(r);
        if (st == CLI_LINE_OK && !cli_line_is_skippable(r->buf))
            return st; /* the common case: nothing to check */
        if (st != CLI_LINE_OK)
            return cli_reader_check(r, st);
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

/* One plain field: blanks trimmed, ends at the next ',' before end or at end
 * (memchr: the line's length is known, and a field has no NUL before it). */
static void take_plain(char **p, char *end, char **field)
{
    char *s = memchr(*p, ',', (size_t)(end - *p)), *e;
    if (s == NULL)
        s = end;
    e = s;
    while (e > *p && blank(e[-1]))
        e--;
    *field = *p;
    *p = s;
    /* s keeps the separator; the trailing blanks (if any) end the field. */
    if (e < s)
        *e = '\0';
}

int cli_csv_split_len(char *line, size_t len, char *fields[], int max)
{
    char *p = line, *end = line + len;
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
            take_plain(&p, end, &field);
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

int cli_csv_split(char *line, char *fields[], int max)
{
    return cli_csv_split_len(line, strlen(line), fields, max);
}
