/* big.h -- zeroed room for the run's large arrays (the stiffness band, G,
 * the solves' right-hand sides), advised to the kernel for transparent
 * huge pages where it has them: a 2 MiB page is one fault where 4 KiB
 * pages are 512, and on virtual machines each fault is costly.  Blocks
 * below BIG_MIN bytes come from calloc. */
#ifndef RECIP_BIG_H
#define RECIP_BIG_H

#include <stddef.h>

#define BIG_MIN ((size_t)1 << 20)

/* n * size zeroed bytes, aligned to 64, or NULL (out of memory, or n *
 * size overflows).  Free with big_free alone. */
void *big_calloc(size_t n, size_t size);

/* Free p from big_calloc (NULL allowed); returns NULL. */
void *big_free(void *p);

#endif
