/* xmlcheck_main.c -- `xmlcheck FILE...`: exit 0 when every file is
 * well-formed XML, else print "FILE:LINE:COL: what" and exit 1 (the
 * checker is tests/unit/xmlcheck.c; used by the plot cases). */
#include <stdio.h>
#include <stdlib.h>

#include "xmlcheck.h"

/* The whole file in a malloc'd buffer; NULL on failure. */
static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t cap = 0, n = 0, got;
    if (!f)
        return NULL;
    do {
        if (n == cap) {
            char *nb = realloc(buf, cap ? 2 * cap : 1 << 16);
            if (!nb) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
            cap = cap ? 2 * cap : 1 << 16;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
    } while (got > 0);
    if (ferror(f)) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    *len = n;
    return buf;
}

int main(int argc, char **argv)
{
    int i, bad = 0;
    if (argc < 2) {
        fprintf(stderr, "usage: xmlcheck FILE...\n");
        return 2;
    }
    for (i = 1; i < argc; i++) {
        size_t len = 0;
        char msg[256], *buf = slurp(argv[i], &len);
        if (!buf) {
            fprintf(stderr, "%s: cannot read\n", argv[i]);
            bad = 1;
            continue;
        }
        if (xml_check(buf, len, msg, sizeof msg) != 0) {
            fprintf(stderr, "%s:%s\n", argv[i], msg);
            bad = 1;
        }
        free(buf);
    }
    return bad;
}
