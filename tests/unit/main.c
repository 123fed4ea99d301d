/* main.c -- runs every unit test listed in tests.def; a test fails when a
 * check fails or when it makes no check. */
#include <stdio.h>
#include <stdlib.h>

#include "check.h"

int check_failures;
int check_count;

int unit_keep_step(void *user, const fcsim_step *s)
{
    unit_steps *k = user;
    if (k->n == k->cap) {
        size_t cap = k->cap ? 2 * k->cap : 256;
        fcsim_step *p = realloc(k->s, cap * sizeof *p);
        if (!p)
            return 1;
        k->s = p;
        k->cap = cap;
    }
    k->s[k->n++] = *s;
    return 0;
}

#define T(name) void test_##name(void);
#include "tests.def"
#undef T

int main(void)
{
    static const struct {
        const char *name;
        void (*fn)(void);
    } tests[] = {
#define T(name) {#name, test_##name},
#include "tests.def"
#undef T
    };
    size_t i, passed = 0, failed = 0;
    for (i = 0; i < sizeof tests / sizeof tests[0]; i++) {
        check_failures = 0;
        check_count = 0;
        tests[i].fn();
        if (check_failures) {
            failed++;
            printf("FAIL unit/%s (%d of %d checks)\n", tests[i].name,
                   check_failures, check_count);
        } else if (check_count == 0) {
            failed++;
            printf("FAIL unit/%s: made no check\n", tests[i].name);
        } else {
            passed++;
            printf("ok   unit/%s\n", tests[i].name);
        }
    }
    printf("%zu passed, %zu failed\n", passed, failed);
    return failed ? 1 : 0;
}
