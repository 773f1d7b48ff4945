/* grow.c: growable arrays (see include/grow.h). */
#include "grow.h"

#include <stdint.h>
#include <stdlib.h>

void *grow_to(void *a, size_t *cap, size_t need, size_t size, size_t first)
{
    if (need <= *cap) return a;
    if (size == 0) return NULL;
    size_t c = *cap ? *cap : (first ? first : 1);
    while (c < need) {
        if (c > SIZE_MAX / 2) return NULL;
        c *= 2;
    }
    if (c > SIZE_MAX / size) return NULL;
    void *b = realloc(a, c * size);
    if (!b) return NULL;
    *cap = c;
    return b;
}

void *tg_grow(void *a, size_t *cap, size_t n, size_t size)
{
    if (n == SIZE_MAX) return NULL;
    return grow_to(a, cap, n + 1, size, 64);
}
