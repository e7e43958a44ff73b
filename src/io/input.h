/* input.h - opening the files a command reads. */
#ifndef SWARMIK_IO_INPUT_H
#define SWARMIK_IO_INPUT_H

#include <stdio.h>

/*
 * Open FILE for reading ("-" or NULL is stdin) into *fp: 0, or after a
 * message on msg CLI_EXIT_NOINPUT (cannot open, a directory, stdin closed)
 * or CLI_EXIT_USAGE (the file is also standard output or error: reading
 * what it writes would never end, or read an emptied file).
 */
int cli_open_input(FILE *msg, const char *path, const char **name, FILE **fp);
void cli_close_input(FILE *fp);

#endif
