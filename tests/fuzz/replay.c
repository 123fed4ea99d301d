/* replay.c -- feed committed fuzz inputs to the harnesses without
 * libFuzzer (regression tests for crashers).
 *
 *   replay DIR            every file of DIR/corpus/NAME/ and every
 *                         DIR/crashers/NAME-* (file, or every file of that
 *                         folder) goes to target NAME, each in a child
 *                         process with a 10 s alarm, so that one crash
 *                         does not hide the others.  Last line:
 *                         "N passed, M failed".
 *   replay -t NAME FILE...  run the files in this process (for gdb).
 *
 * The harnesses are compiled with -DLLVMFuzzerTestOneInput=fuzz_entry_NAME
 * (see targets.def), so they all link into this one program. */
#include <dirent.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#define FUZZ_TARGET(name) int fuzz_entry_##name(const uint8_t *, size_t);
#include "targets.def"
#undef FUZZ_TARGET

typedef int (*entry_fn)(const uint8_t *, size_t);

static const struct target {
    const char *name;
    entry_fn fn;
} targets[] = {
#define FUZZ_TARGET(name) {#name, fuzz_entry_##name},
#include "targets.def"
#undef FUZZ_TARGET
};
#define N_TARGETS (sizeof targets / sizeof targets[0])

static int passed, failed;

static const struct target *find_target(const char *name, size_t len)
{
    size_t i;
    for (i = 0; i < N_TARGETS; i++)
        if (strlen(targets[i].name) == len &&
            strncmp(targets[i].name, name, len) == 0)
            return &targets[i];
    return NULL;
}

/* Read a whole file; NULL on error. */
static uint8_t *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t cap = 0, n = 0;
    if (!f)
        return NULL;
    for (;;) {
        size_t got;
        if (n == cap) {
            uint8_t *nb;
            cap = cap ? 2 * cap : 4096;
            nb = realloc(buf, cap);
            if (!nb) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0)
            break;
    }
    fclose(f);
    *len = n;
    return buf;
}

static int run_one(const struct target *t, const char *path)
{
    size_t len = 0;
    uint8_t *data = slurp(path, &len);
    if (!data) {
        fprintf(stderr, "replay: cannot read %s\n", path);
        return 1;
    }
    t->fn(data, len);
    free(data);
    return 0;
}

/* Run one input in a child; count and report. */
static void replay_file(const struct target *t, const char *path)
{
    pid_t pid;
    int status;
    fflush(NULL);
    pid = fork();
    if (pid < 0) {
        perror("replay: fork");
        exit(2);
    }
    if (pid == 0) {
        alarm(10);
        _exit(run_one(t, path));
    }
    if (waitpid(pid, &status, 0) < 0) {
        perror("replay: waitpid");
        exit(2);
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        passed++;
        return;
    }
    failed++;
    if (WIFSIGNALED(status))
        printf("FAIL %s %s: signal %d%s\n", t->name, path, WTERMSIG(status),
               WTERMSIG(status) == SIGALRM ? " (timeout)" : "");
    else
        printf("FAIL %s %s: exit %d\n", t->name, path, WEXITSTATUS(status));
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Sorted entries of a folder (without . and ..); *n set; NULL if none. */
static char **list_dir(const char *dir, size_t *n)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char **v = NULL;
    size_t cap = 0;
    *n = 0;
    if (!d)
        return NULL;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.')
            continue;
        if (*n == cap) {
            char **nv;
            cap = cap ? 2 * cap : 64;
            nv = realloc(v, cap * sizeof *v);
            if (!nv)
                exit(2);
            v = nv;
        }
        v[*n] = malloc(strlen(e->d_name) + 1);
        if (!v[*n])
            exit(2);
        strcpy(v[*n], e->d_name);
        (*n)++;
    }
    closedir(d);
    if (*n)
        qsort(v, *n, sizeof *v, cmp_str);
    return v;
}

static void free_list(char **v, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        free(v[i]);
    free(v);
}

static char *join(const char *a, const char *b)
{
    char *p = malloc(strlen(a) + strlen(b) + 2);
    if (!p)
        exit(2);
    sprintf(p, "%s/%s", a, b);
    return p;
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* A file, or every file of a folder (one level). */
static void replay_path(const struct target *t, const char *path)
{
    size_t n, i;
    char **v;
    if (!is_dir(path)) {
        replay_file(t, path);
        return;
    }
    v = list_dir(path, &n);
    for (i = 0; i < n; i++) {
        char *p = join(path, v[i]);
        if (!is_dir(p))
            replay_file(t, p);
        free(p);
    }
    free_list(v, n);
}

int main(int argc, char **argv)
{
    char *dir, **v;
    size_t i, n;
    if (argc >= 3 && strcmp(argv[1], "-t") == 0) {
        const struct target *t = find_target(argv[2], strlen(argv[2]));
        int k, rc = 0;
        if (!t) {
            fprintf(stderr, "replay: no target '%s'\n", argv[2]);
            return 2;
        }
        for (k = 3; k < argc; k++)
            rc |= run_one(t, argv[k]);
        return rc;
    }
    if (argc != 2) {
        fprintf(stderr, "usage: replay DIR | replay -t TARGET FILE...\n");
        return 2;
    }
    for (i = 0; i < N_TARGETS; i++) {
        char *sub = join("corpus", targets[i].name);
        dir = join(argv[1], sub);
        replay_path(&targets[i], dir);
        free(dir);
        free(sub);
    }
    dir = join(argv[1], "crashers");
    v = list_dir(dir, &n);
    for (i = 0; i < n; i++) {
        const char *dash = strchr(v[i], '-');
        const struct target *t =
            dash ? find_target(v[i], (size_t)(dash - v[i])) : NULL;
        char *p = join(dir, v[i]);
        if (t) {
            replay_path(t, p);
        } else if (strcmp(v[i], "README.md") != 0) {
            printf("FAIL %s: no target named by the part before '-'\n", p);
            failed++;
        }
        free(p);
    }
    free_list(v, n);
    free(dir);
    printf("fuzz replay: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
