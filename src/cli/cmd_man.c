/*
 * cmd_man.c - swarmik man [TOPIC]: the full reference, the man page as text.
 *
 * The text is swarmik.1 itself, turned into lines at build time
 * (mk/man2c.awk), so the reference is there where no man is installed.
 * TOPIC is a command (its part of COMMANDS) or a section's name (PATHS,
 * "exit status", ...), in any case; without one, the whole page.
 */
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "output.h"

/* The page's lines, NULL-terminated: generated from swarmik.1 (mk/man2c.awk). */
extern const char *const cli_man_lines[];

/* A heading's level: 1 for a section (column 0), 2 for a command (column 3), else 0. */
static int heading(const char *s)
{
    if (s[0] != ' ' && s[0] != '\0')
        return 1;
    if (strncmp(s, "   ", 3) == 0 && s[3] != ' ' && s[3] != '\0')
        return 2;
    return 0;
}

static int lower(unsigned char c)
{
    return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

/* ASCII case-insensitive equality (the topics are ASCII). */
static int same_word(const char *a, const char *b)
{
    for (; *a != '\0' && *b != '\0'; a++, b++)
        if (lower((unsigned char)*a) != lower((unsigned char)*b))
            return 0;
    return *a == *b;
}

/* The index of TOPIC's heading, or -1. */
static int find_topic(const char *topic)
{
    int i, level;
    for (i = 0; cli_man_lines[i] != NULL; i++) {
        level = heading(cli_man_lines[i]);
        if (level != 0 && same_word(cli_man_lines[i] + (level == 2 ? 3 : 0), topic))
            return i;
    }
    return -1;
}

void cli_help_man(FILE *out)
{
    fprintf(out, "usage: swarmik man [TOPIC]\n\n"
                 "The full reference (the man page swarmik.1) as text, readable where no man\n"
                 "is installed: all of it, or one TOPIC: a command (solve, fk, sample, robot)\n"
                 "or a section (e.g. paths, urdf, 'robot files', 'exit status').\n");
}

static void list_topics(FILE *out)
{
    int i, level;
    fprintf(out, "topics:");
    for (i = 0; cli_man_lines[i] != NULL; i++) {
        level = heading(cli_man_lines[i]);
        if (level != 0)
            fprintf(out, " '%s'", cli_man_lines[i] + (level == 2 ? 3 : 0));
    }
    fprintf(out, "\n");
}

int cli_cmd_man(int argc, char **argv, FILE *msg)
{
    int i, first = 0, level = 0;
    if (argc > 0 && (strcmp(argv[0], "--help") == 0 || strcmp(argv[0], "-h") == 0)) {
        cli_help_man(stdout);
        return cli_finish_output(msg);
    }
    if (argc > 1) {
        cli_error(msg, "man takes one TOPIC, got '%s' after '%s'", argv[1], argv[0]);
        return CLI_EXIT_USAGE;
    }
    if (argc == 1) {
        first = find_topic(argv[0]);
        if (first < 0) {
            cli_error(msg, "man: no topic '%s'", argv[0]);
            if (msg != NULL)
                list_topics(msg);
            return CLI_EXIT_USAGE;
        }
        level = heading(cli_man_lines[first]);
    }
    for (i = first; cli_man_lines[i] != NULL; i++) {
        int h = heading(cli_man_lines[i]);
        if (level != 0 && i > first && h != 0 && h <= level)
            break;
        puts(cli_man_lines[i]);
    }
    return cli_finish_output(msg);
}
