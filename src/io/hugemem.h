/* hugemem.h -- large arrays backed by huge pages where the system offers
 * them (internal).  A 4 KiB page fault costs 1-12 us on the benchmark
 * VMs; a whole cycle in memory (112 bytes a row) takes one per 36 rows. */
#ifndef FCSIM_HUGEMEM_H
#define FCSIM_HUGEMEM_H

#include <stddef.h>

/* Threshold below which an array is left to plain malloc. */
#define HUGEMEM_MIN ((size_t)4 << 20)

/* An uninitialized block of `bytes` for free()/realloc(): for
 * bytes >= HUGEMEM_MIN aligned to 2 MiB and advised for transparent huge
 * pages (Linux madvise(MADV_HUGEPAGE); elsewhere plain memory).  NULL when
 * out of memory. */
void *hugemem_alloc(size_t bytes);

/* Advise [p, p + bytes) for huge pages (its 2 MiB-aligned interior): after
 * a realloc moved or grew a block.  A no-op below HUGEMEM_MIN and where
 * the advice does not exist. */
void hugemem_advise(void *p, size_t bytes);

#endif
