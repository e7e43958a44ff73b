/* input.c - opening the files a command reads (see input.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include "input.h"
#include "output.h"
#include "report.h"

/* An input that is also standard output or error: refused, it would read what it writes. */
static int is_an_output(cli_file_id id)
{
    return cli_same_file(id, cli_file_id_fd(STDOUT_FILENO)) ||
           cli_same_file(id, cli_file_id_fd(STDERR_FILENO));
}

int cli_open_input(FILE *msg, const char *path, const char **name, FILE **fp)
{
    struct stat st;
    int fl;
    *fp = NULL;
    if (path == NULL || strcmp(path, "-") == 0) {
        *name = CLI_STDIN_NAME;
        fl = fcntl(STDIN_FILENO, F_GETFL);
        if (fl == -1 || (fl & O_ACCMODE) == O_WRONLY) {
            cli_error(msg, "%s: cannot read: standard input is closed", *name);
            return CLI_EXIT_NOINPUT;
        }
        if (fstat(STDIN_FILENO, &st) == 0 && S_ISDIR(st.st_mode)) {
            cli_error(msg, "%s: cannot read: %s", *name, strerror(EISDIR));
            return CLI_EXIT_NOINPUT;
        }
        if (is_an_output(cli_file_id_fd(STDIN_FILENO))) {
            cli_error(msg, "%s: refused: standard input is also the output file", *name);
            return CLI_EXIT_USAGE;
        }
        *fp = stdin;
        return 0;
    }
    *name = path;
    *fp = fopen(path, "r");
    if (*fp == NULL) {
        cli_error(msg, "%s: cannot open: %s", path, strerror(errno));
        return CLI_EXIT_NOINPUT;
    }
    /* fopen opens a directory; reading it fails later with no clear reason. */
    if (fstat(fileno(*fp), &st) == 0 && S_ISDIR(st.st_mode)) {
        cli_error(msg, "%s: cannot open: %s", path, strerror(EISDIR));
        fclose(*fp);
        *fp = NULL;
        return CLI_EXIT_NOINPUT;
    }
    if (is_an_output(cli_file_id_stream(*fp))) {
        cli_error(msg, "%s: refused: the file is also the standard output or error", path);
        fclose(*fp);
        *fp = NULL;
        return CLI_EXIT_USAGE;
    }
    return 0;
}

void cli_close_input(FILE *fp)
{
    if (fp != NULL && fp != stdin)
        fclose(fp);
}
