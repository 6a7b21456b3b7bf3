/* big.c -- zeroed room for large arrays (see big.h). */
#define _DEFAULT_SOURCE             /* MAP_ANONYMOUS, MADV_HUGEPAGE */
#include "big.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

/* AddressSanitizer and valgrind's memcheck watch calloc's blocks (bounds,
 * leaks), not mappings: under ASan every block is calloc's, and
 * RECIP_TEST_CALLOC=1 does the same for memcheck (tests/check_valgrind). */
#if defined(__SANITIZE_ADDRESS__)
#define BIG_CALLOC_ONLY 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BIG_CALLOC_ONLY 1
#endif
#endif

/* 1 if a block of len bytes gets a mapping of its own. */
static int big_mapped(size_t len)
{
#ifdef BIG_CALLOC_ONLY
    (void)len;
    return 0;
#else
    static int calloc_only = -1;
    if (calloc_only < 0) {
        const char *e = getenv("RECIP_TEST_CALLOC");
        calloc_only = e && strcmp(e, "1") == 0;
    }
    return !calloc_only && len >= BIG_MIN;
#endif
}

/* Each block starts with a header of BIG_HDR bytes: the length mapped, 0
 * when the block came from calloc. */
#define BIG_HDR ((size_t)64)

/* The huge page's size on x86-64 (the mapping is aligned to it: a block
 * not aligned faults its ragged first and last 2 MiB page by page). */
#define BIG_PAGE ((size_t)2 << 20)

/* A mapping of len bytes (a multiple of BIG_PAGE) aligned to BIG_PAGE,
 * or NULL. */
static void *big_map(size_t len)
{
    char *p = mmap(NULL, len + BIG_PAGE, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                   -1, 0);
    size_t head;
    if (p == MAP_FAILED) return NULL;
    head = (BIG_PAGE - (size_t)((uintptr_t)p % BIG_PAGE)) % BIG_PAGE;
    if (head) munmap(p, head);
    if (BIG_PAGE - head) munmap(p + head + len, BIG_PAGE - head);
    return p + head;
}

void *big_calloc(size_t n, size_t size)
{
    size_t len, *h;
    if (size && n > (SIZE_MAX - 2 * BIG_PAGE) / size) return NULL;
    len = n * size + BIG_HDR;
#ifdef MAP_ANONYMOUS
    if (big_mapped(len)) {
        len = (len + BIG_PAGE - 1) / BIG_PAGE * BIG_PAGE;
        if (!(h = big_map(len))) return NULL;
#ifdef MADV_HUGEPAGE
        (void)madvise(h, len, MADV_HUGEPAGE);    /* advice: refused is fine */
#endif
        *h = len;
        return (char *)h + BIG_HDR;
    }
#endif
    if (!(h = calloc(1, len))) return NULL;
    *h = 0;
    return (char *)h + BIG_HDR;
}

void *big_free(void *p)
{
    size_t *h;
    if (!p) return NULL;
    h = (size_t *)(void *)((char *)p - BIG_HDR);
#ifdef MAP_ANONYMOUS
    if (*h) {
        munmap(h, *h);
        return NULL;
    }
#endif
    free(h);
    return NULL;
}
