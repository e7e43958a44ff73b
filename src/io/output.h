/*
 * output.h - the command line's output: whole lines or nothing.
 *
 * Every result row (stdout, --trace FILE) goes through a cli_out: a buffer
 * written with write(2) loops (a short write is continued, EINTR retried),
 * and only up to its last complete line, so a reader of the output never
 * sees half a line: not when the process is killed, not when the disk or
 * the pipe is full.  The first failed write is kept (cli_out_failed), every
 * later one is dropped, and cli_out_close reports it: callers stop at the
 * first failure instead of computing rows nobody can receive.
 *
 * Signals: cli_signals_install (main) catches SIGINT, SIGTERM and SIGHUP
 * with a handler that only notes the signal.  The next cli_signal_check -
 * each line put into a cli_out, each interrupted read, each solver
 * iteration - writes the rows a command holds back (cli_signal_before_end),
 * the whole lines of every open cli_out and then ends the
 * process by the same signal (so the shell sees 128 + the signal number).
 * The handler resets itself: a second signal ends the process at once, even
 * when the first one waits on a full pipe.  SIGXFSZ is ignored: a write past
 * a file-size limit fails like one on a full disk, and a failed write that
 * went out in part is cut back to the file's last whole line.
 *
 * Descriptors: cli_std_fds (main, first thing) puts /dev/null where 0, 1 or
 * 2 is closed, opened the wrong way round, so no file the program opens
 * later can take one of those numbers and receive rows or messages meant for
 * another stream; reading a closed stdin or writing a closed stdout then
 * fails and is reported.
 */
#ifndef SWARMIK_CLI_OUTPUT_H
#define SWARMIK_CLI_OUTPUT_H

#include <stdio.h>
#include <sys/types.h>

#define CLI_OUT_BUF 65536 /* bytes buffered (64 KiB: a write(2) per ~200 solve rows); a row is at most 8 KiB */

typedef struct cli_out {
    int fd;
    const char *name;    /* for messages: "the output", or a path */
    int line_mode;       /* a terminal: hand on every line at once */
    int err;             /* errno of the first failed write; 0: none */
    int registered;      /* in the list a signal flushes */
    size_t len;          /* bytes in buf */
    char buf[CLI_OUT_BUF];
} cli_out;

/* Write to fd (not opened or closed here); messages call it name. */
void cli_out_init(cli_out *o, int fd, const char *name);

/* cli_out_init on standard output, called "the output" in messages. */
void cli_out_stdout(cli_out *o);

/* Append n bytes; -1 once the output has failed (nothing more is written). */
int cli_out_write(cli_out *o, const char *s, size_t n);
int cli_out_puts(cli_out *o, const char *s);
int cli_out_printf(cli_out *o, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Write every complete line buffered so far: 0, or -1 once failed. */
int cli_out_flush(cli_out *o);

/* cli_out_flush on every open cli_out (before the input may keep the process waiting). */
void cli_out_flush_live(void);

/* 1 once a write has failed. */
int cli_out_failed(const cli_out *o);

/*
 * Write everything, leave the signal list, and report a failure on msg:
 * CLI_EXIT_OK or CLI_EXIT_IOERR.  The descriptor stays open.
 */
int cli_out_close(cli_out *o, FILE *msg);

/* A file's identity (device and inode), to tell an output that is an input. */
typedef struct cli_file_id {
    dev_t dev;
    ino_t ino;
    int valid;           /* 0: not a regular file, or unknown */
} cli_file_id;

/* The identity of an open descriptor / of a path; valid only for regular files. */
cli_file_id cli_file_id_fd(int fd);
cli_file_id cli_file_id_path(const char *path);
cli_file_id cli_file_id_stream(FILE *fp);

/* 1 when both are valid and the same file. */
int cli_same_file(cli_file_id a, cli_file_id b);

/*
 * Open path for writing into o, without truncating it first: refused (2,
 * with a message on msg that names the option opt) when it is one of the
 * n files in inputs, or standard output or error; 0 when opened and emptied;
 * also 2 when it cannot be opened (the reason on msg).
 */
int cli_out_open_file(cli_out *o, const char *path, const char *opt,
                      const cli_file_id inputs[], int n, FILE *msg);

/* Close a file opened by cli_out_open_file (after cli_out_close). */
void cli_out_close_file(cli_out *o);

/* main: /dev/null where 0, 1, 2 are closed (see above). */
void cli_std_fds(void);

/* main: catch SIGINT, SIGTERM, SIGHUP (unless they are ignored). */
void cli_signals_install(void);

/* The signal caught and not yet acted on, or 0. */
int cli_signal_pending(void);

/* If a signal is pending: whole lines out, then end by that signal. */
void cli_signal_check(void);

/*
 * Rows a command holds back (solve --follow's look-ahead window) go out
 * before a signal ends the process: cli_signal_check calls write(ctx) first,
 * once.  While a writer is set, a line put into a cli_out does not act on a
 * signal (that would cut the held rows' order); the next interrupted read or
 * solver iteration does.  NULL: none.
 */
void cli_signal_before_end(void (*write)(void *), void *ctx);

/* Flush stdout and report a write error on msg: returns 0 or CLI_EXIT_IOERR. */
int cli_finish_output(FILE *msg);

#endif
