/* report.c - messages: "swarmik: FILE:LINE: what", control bytes escaped (see report.h). */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "report.h"

/* Control bytes of a message (from the input, echoed) as C escapes: never raw to a terminal. */
static void put_escaped(FILE *msg, const char *s)
{
    char out[2048];
    size_t n = 0;
    for (; *s != '\0' && n + 5 < sizeof out; s++) {
        unsigned char c = (unsigned char)*s;
        if (c >= 0x20 && c != 0x7f) {
            out[n++] = (char)c;
            continue;
        }
        out[n++] = '\\';
        if (c == '\r' || c == '\t' || c == '\n')
            out[n++] = (char)(c == '\r' ? 'r' : c == '\t' ? 't' : 'n');
        else
            n += (size_t)snprintf(out + n, sizeof out - n, "x%02x", c);
    }
    out[n++] = '\n';
    out[n] = '\0';
    fputs(out, msg);
}

void cli_vreport(FILE *msg, const char *file, long line, const char *fmt, va_list ap)
{
    char text[1536];
    size_t n;
    if (msg == NULL)
        return;
    if (line > 0)
        snprintf(text, sizeof text, "swarmik: %s:%ld: ", file, line);
    else
        snprintf(text, sizeof text, "swarmik: %s: ", file);
    n = strlen(text);
    vsnprintf(text + n, sizeof text - n, fmt, ap);
    put_escaped(msg, text);
}

void cli_report(FILE *msg, const char *file, long line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    cli_vreport(msg, file, line, fmt, ap);
    va_end(ap);
}

void cli_error(FILE *msg, const char *fmt, ...)
{
    char text[1536];
    va_list ap;
    if (msg == NULL)
        return;
    strcpy(text, "swarmik: ");
    va_start(ap, fmt);
    vsnprintf(text + 9, sizeof text - 9, fmt, ap);
    va_end(ap);
    put_escaped(msg, text);
}
