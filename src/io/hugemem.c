/* hugemem.c -- large arrays on huge pages (Linux transparent huge pages in
 * "madvise" mode, the default of several distributions). */
#define _DEFAULT_SOURCE /* MADV_HUGEPAGE is not POSIX */
#include "io/hugemem.h"

#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>

#define HUGE_PAGE ((size_t)2 << 20)

void hugemem_advise(void *p, size_t bytes)
{
#ifdef MADV_HUGEPAGE
    uintptr_t lo = ((uintptr_t)p + HUGE_PAGE - 1) & ~(uintptr_t)(HUGE_PAGE - 1);
    uintptr_t hi = ((uintptr_t)p + bytes) & ~(uintptr_t)(HUGE_PAGE - 1);
    if (bytes >= HUGEMEM_MIN && hi > lo)
        (void)madvise((void *)lo, hi - lo, MADV_HUGEPAGE); /* advice only */
#else
    (void)p;
    (void)bytes;
#endif
}

void *hugemem_alloc(size_t bytes)
{
    void *p;
    if (bytes < HUGEMEM_MIN)
        return malloc(bytes ? bytes : 1);
    if (bytes > SIZE_MAX - HUGE_PAGE)
        return NULL;
    /* a multiple of the alignment, as C11 aligned_alloc asks */
    p = aligned_alloc(HUGE_PAGE, (bytes + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1));
    if (p)
        hugemem_advise(p, bytes);
    return p;
}
