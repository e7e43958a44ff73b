/* output.c - whole-line output, signals, standard descriptors (see output.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "report.h"
#include "output.h"

#define CLI_OUT_LIVE 4

/*
 * The CLI's only mutable static state, all forced by signals: the signal
 * caught (set by the handler, nothing else happens in it), the outputs a
 * signal must flush (set by init, cleared by close, read by
 * cli_signal_check in normal context) and the rows a command holds back
 * that must go out before them (cli_signal_before_end).
 */
static volatile sig_atomic_t caught;
static cli_out *live[CLI_OUT_LIVE];
static void (*before_end)(void *); /* cli_signal_before_end's writer and its context */
static void *before_end_ctx;

static void on_signal(int sig)
{
    caught = sig;
}

/*
 * After a failed write of a chunk that began a line: the done bytes that
 * went out end in part of a line (a full disk or a file-size limit took the
 * first bytes only).  A regular file is cut back to its last whole line, so
 * a reader never sees half a row; a pipe cannot be, but a pipe takes a
 * write whole or fails before any byte.
 */
static void cut_partial_line(const cli_out *o, const char *s, size_t done)
{
    struct stat st;
    off_t end;
    size_t keep = done;
    while (keep > 0 && s[keep - 1] != '\n')
        keep--;
    if (keep == done || fstat(o->fd, &st) != 0 || !S_ISREG(st.st_mode))
        return;
    end = lseek(o->fd, 0, SEEK_CUR);
    if (end >= (off_t)(done - keep) && ftruncate(o->fd, end - (off_t)(done - keep)) != 0)
        return; /* nothing better to do: the write error is reported anyway */
}

/*
 * write(2) until all n bytes are out (a short write is continued, EINTR
 * retried); on failure, no partial line is left in a regular file.
 */
static int write_all(cli_out *o, const char *p, size_t n)
{
    const char *start = p;
    while (n > 0) {
        ssize_t w = write(o->fd, p, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            o->err = w < 0 ? errno : EIO;
            cut_partial_line(o, start, (size_t)(p - start));
            return -1;
        }
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

/* Write the first upto bytes of the buffer and keep the rest. */
static int drain(cli_out *o, size_t upto)
{
    if (o->err != 0)
        return -1;
    if (upto == 0)
        return 0;
    if (write_all(o, o->buf, upto) != 0) {
        o->len = 0;
        return -1;
    }
    memmove(o->buf, o->buf + upto, o->len - upto);
    o->len -= upto;
    return 0;
}

/* Bytes up to and including the last line end in the buffer. */
static size_t whole_lines(const cli_out *o)
{
    size_t i = o->len;
    while (i > 0 && o->buf[i - 1] != '\n')
        i--;
    return i;
}

void cli_out_init(cli_out *o, int fd, const char *name)
{
    int i, fl = fcntl(fd, F_GETFL);
    o->fd = fd;
    o->name = name;
    o->line_mode = isatty(fd);
    o->len = 0;
    o->registered = 0;
    /* A closed descriptor (or cli_std_fds's read-only stand-in): fail before any work. */
    o->err = (fl == -1 || (fl & O_ACCMODE) == O_RDONLY) ? EBADF : 0;
    for (i = 0; i < CLI_OUT_LIVE; i++)
        if (live[i] == NULL) {
            live[i] = o;
            o->registered = 1;
            break;
        }
}

void cli_out_stdout(cli_out *o)
{
    cli_out_init(o, STDOUT_FILENO, "the output");
}

int cli_out_write(cli_out *o, const char *s, size_t n)
{
    if (before_end == NULL) /* else the writer's rows first: the next read or iteration acts */
        cli_signal_check();
    if (o->err != 0)
        return -1;
    if (n > CLI_OUT_BUF - o->len && cli_out_flush(o) != 0)
        return -1;
    if (n > CLI_OUT_BUF - o->len) {
        /* Only when one line outgrows the buffer: it cannot go out whole. */
        if (drain(o, o->len) != 0)
            return -1;
        if (n > CLI_OUT_BUF)
            return write_all(o, s, n);
    }
    memcpy(o->buf + o->len, s, n);
    o->len += n;
    if (o->line_mode && memchr(s, '\n', n) != NULL)
        return cli_out_flush(o);
    return 0;
}

int cli_out_puts(cli_out *o, const char *s)
{
    return cli_out_write(o, s, strlen(s));
}

int cli_out_printf(cli_out *o, const char *fmt, ...)
{
    char tmp[4096];
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= sizeof tmp) {
        o->err = o->err != 0 ? o->err : EOVERFLOW;
        return -1;
    }
    return cli_out_write(o, tmp, (size_t)n);
}

int cli_out_flush(cli_out *o)
{
    return drain(o, whole_lines(o));
}

void cli_out_flush_live(void)
{
    int i;
    for (i = 0; i < CLI_OUT_LIVE; i++)
        if (live[i] != NULL)
            (void)cli_out_flush(live[i]);
}

int cli_out_failed(const cli_out *o)
{
    return o->err != 0;
}

int cli_out_close(cli_out *o, FILE *msg)
{
    int i;
    (void)drain(o, o->len);
    for (i = 0; i < CLI_OUT_LIVE; i++)
        if (live[i] == o)
            live[i] = NULL;
    o->registered = 0;
    if (o->err == 0)
        return CLI_EXIT_OK;
    if (o->err == EBADF)
        cli_error(msg, "cannot write %s: it is closed or not open for writing", o->name);
    else
        cli_error(msg, "error writing %s: %s", o->name, strerror(o->err));
    return CLI_EXIT_IOERR;
}

cli_file_id cli_file_id_fd(int fd)
{
    cli_file_id id;
    struct stat st;
    memset(&id, 0, sizeof id);
    if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
        id.dev = st.st_dev;
        id.ino = st.st_ino;
        id.valid = 1;
    }
    return id;
}

cli_file_id cli_file_id_path(const char *path)
{
    cli_file_id id;
    struct stat st;
    memset(&id, 0, sizeof id);
    if (path != NULL && stat(path, &st) == 0 && S_ISREG(st.st_mode)) {
        id.dev = st.st_dev;
        id.ino = st.st_ino;
        id.valid = 1;
    }
    return id;
}

cli_file_id cli_file_id_stream(FILE *fp)
{
    return cli_file_id_fd(fileno(fp));
}

int cli_same_file(cli_file_id a, cli_file_id b)
{
    return a.valid && b.valid && a.dev == b.dev && a.ino == b.ino;
}

/* What file among the inputs and the standard streams id is, or NULL. */
static const char *clash(cli_file_id id, const cli_file_id inputs[], int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (cli_same_file(id, inputs[i]))
            return "an input of this command";
    if (cli_same_file(id, cli_file_id_fd(STDOUT_FILENO)))
        return "the standard output";
    if (cli_same_file(id, cli_file_id_fd(STDERR_FILENO)))
        return "the standard error";
    return NULL;
}

int cli_out_open_file(cli_out *o, const char *path, const char *opt,
                      const cli_file_id inputs[], int n, FILE *msg)
{
    const char *what;
    cli_file_id id;
    /* No O_TRUNC yet: a file that is also an input must survive the refusal. */
    int fd = open(path, O_WRONLY | O_CREAT, 0666);
    if (fd < 0) {
        cli_error(msg, "%s %s: cannot open for writing: %s", opt, path, strerror(errno));
        return CLI_EXIT_USAGE;
    }
    id = cli_file_id_fd(fd);
    what = clash(id, inputs, n);
    if (what != NULL) {
        cli_error(msg, "%s %s: the file is also %s; refused (writing it would destroy it)", opt, path, what);
        close(fd);
        return CLI_EXIT_USAGE;
    }
    if (id.valid && ftruncate(fd, 0) != 0) {
        cli_error(msg, "%s %s: cannot empty the file: %s", opt, path, strerror(errno));
        close(fd);
        return CLI_EXIT_USAGE;
    }
    cli_out_init(o, fd, path);
    return 0;
}

void cli_out_close_file(cli_out *o)
{
    if (o->fd > STDERR_FILENO)
        close(o->fd);
    o->fd = -1;
}

void cli_std_fds(void)
{
    int fd;
    for (fd = STDIN_FILENO; fd <= STDERR_FILENO; fd++) {
        int got;
        if (fcntl(fd, F_GETFD) != -1 || errno != EBADF)
            continue;
        /* The wrong direction on purpose: any use of the closed stream fails. */
        got = open("/dev/null", fd == STDIN_FILENO ? O_WRONLY : O_RDONLY);
        if (got != fd)
            _exit(CLI_EXIT_OSERR); /* nowhere safe to say so */
    }
}

void cli_signals_install(void)
{
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction sa, old;
    size_t i;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    /* No SA_RESTART: a read blocked on a pipe or terminal returns and the reader acts. */
    sa.sa_flags = SA_RESETHAND;
    /* Past a file-size limit, write(2) fails with EFBIG instead of the
     * process dying mid-line: the output is then cut back to whole lines. */
    (void)signal(SIGXFSZ, SIG_IGN);
    for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        /* A signal the parent ignores (nohup, background jobs) stays ignored. */
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
            continue;
        (void)sigaction(sigs[i], &sa, NULL);
    }
}

int cli_signal_pending(void)
{
    return (int)caught;
}

void cli_signal_before_end(void (*write)(void *), void *ctx)
{
    before_end = write;
    before_end_ctx = ctx;
}

void cli_signal_check(void)
{
    struct sigaction dfl;
    void (*write)(void *) = before_end;
    int sig = (int)caught;
    if (sig == 0)
        return;
    caught = 0;
    before_end = NULL; /* once: its own writes end the process if a second signal comes */
    if (write != NULL)
        write(before_end_ctx);
    cli_out_flush_live();
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    (void)sigaction(sig, &dfl, NULL);
    (void)raise(sig);
    _exit(128 + sig);
}

int cli_finish_output(FILE *msg)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        if (errno == EBADF)
            cli_error(msg, "cannot write the output: it is closed or not open for writing");
        else
            cli_error(msg, "error writing the output: %s", strerror(errno));
        return CLI_EXIT_IOERR;
    }
    return CLI_EXIT_OK;
}
