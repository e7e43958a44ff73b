/*
 * replay.c - run a fuzz target over saved inputs, without libFuzzer.
 *
 * Linked with any tests/fuzz/fuzz_*.c instead of libFuzzer's main, so the
 * seed corpus and every past crash (tests/fuzz/regress/) replay under plain
 * gcc in `make test`, and under ASan/UBSan in `make sanitize`.
 *   usage: replay FILE_OR_DIR...   (directories: every regular file in them)
 * Exit 0 when every input ran; a crash shows as the signal, as under libFuzzer.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Largest input replayed; the fuzzers run with -max_len well below this. */
#define REPLAY_MAX (1u << 20)

static int run_file(const char *path)
{
    static uint8_t buf[REPLAY_MAX];
    FILE *fp = fopen(path, "rb");
    size_t n;
    if (fp == NULL) {
        fprintf(stderr, "replay: %s: cannot open\n", path);
        return 1;
    }
    n = fread(buf, 1, sizeof buf, fp);
    if (ferror(fp) || !feof(fp)) {
        fprintf(stderr, "replay: %s: read error or larger than %u bytes\n", path, REPLAY_MAX);
        fclose(fp);
        return 1;
    }
    fclose(fp);
    /* A private copy of exactly n bytes, so ASan sees any read past the end. */
    {
        uint8_t *copy = malloc(n > 0 ? n : 1);
        if (copy == NULL)
            return 1;
        memcpy(copy, buf, n);
        (void)LLVMFuzzerTestOneInput(copy, n);
        free(copy);
    }
    return 0;
}

static int run_path(const char *path, long *count)
{
    struct stat st;
    DIR *dir;
    struct dirent *e;
    int bad = 0;
    if (stat(path, &st) != 0) {
        fprintf(stderr, "replay: %s: no such file or directory\n", path);
        return 1;
    }
    if (!S_ISDIR(st.st_mode)) {
        ++*count;
        return run_file(path);
    }
    dir = opendir(path);
    if (dir == NULL)
        return 1;
    while ((e = readdir(dir)) != NULL) {
        char full[4096];
        struct stat fst;
        if (e->d_name[0] == '.')
            continue;
        if (snprintf(full, sizeof full, "%s/%s", path, e->d_name) >= (int)sizeof full)
            continue;
        if (stat(full, &fst) == 0 && S_ISREG(fst.st_mode)) {
            ++*count;
            bad |= run_file(full);
        }
    }
    closedir(dir);
    return bad;
}

int main(int argc, char **argv)
{
    long count = 0;
    int i, bad = 0;
    for (i = 1; i < argc; i++)
        bad |= run_path(argv[i], &count);
    /* stderr: a target may have sent stdout elsewhere (fuzz_cli reads it back). */
    fprintf(stderr, "replay: %s: %ld inputs%s\n", argc > 0 ? argv[0] : "?", count,
            bad ? ", some unreadable" : "");
    return bad ? 1 : 0;
}
