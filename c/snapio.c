/* snapio.c: the one list of fields for saving and loading a state (see include/snapio.h). */
#include "snapio.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"

void snap_bytes(snap_io *io, void *ptr, size_t n)
{
    if (io->failed || n == 0) return;
    if (io->loading) {
        if (io->pos + n > io->len) { io->failed = 1; return; }
        memcpy(ptr, io->buf + io->pos, n);
        io->pos += n;
        return;
    }
    unsigned char *b = n > SIZE_MAX - io->len ? NULL : grow_to(io->buf, &io->cap, io->len + n, 1, 1 << 16);
    if (!b) { io->failed = 1; return; }
    io->buf = b;
    memcpy(io->buf + io->len, ptr, n);
    io->len += n;
}

void snap_array(snap_io *io, void **ptr, size_t *n, size_t *cap, size_t size)
{
    size_t count = *n;
    SNAP(io, count);
    if (io->failed) return;
    if (io->loading) {
        if (count > (io->len - io->pos) / (size ? size : 1)) { io->failed = 1; return; }
        free(*ptr);
        *ptr = NULL;
        *n = *cap = 0;
        if (count) { /* exactly as large as it is: a first capacity of count */
            *ptr = grow_to(NULL, cap, count, size, count);
            if (!*ptr) { io->failed = 1; return; }
        }
        *n = count;
    }
    if (count) snap_bytes(io, *ptr, count * size);
}

#define MIN_ZEROS 8 /* a record's two counts cost 8 bytes: shorter zero runs stay literal */

static size_t zeros_at(const unsigned char *in, size_t i, size_t n)
{
    size_t z = 0;
    while (i + z < n && !in[i + z] && z < UINT32_MAX) z++;
    return z;
}

static void put32(unsigned char *b, size_t v)
{
    for (int k = 0; k < 4; k++) b[k] = (unsigned char)(v >> (8 * k));
}

static uint64_t get(const unsigned char *b, int bytes)
{
    uint64_t v = 0;
    for (int k = 0; k < bytes; k++) v |= (uint64_t)b[k] << (8 * k);
    return v;
}

int zeros_pack(const unsigned char *in, size_t n, unsigned char **out, size_t *out_n)
{
    /* at worst one record for all: 8 + 8 + n bytes */
    if (n > SIZE_MAX - 16) return -1;
    unsigned char *b = malloc(n + 16), *w = b;
    if (!b) return -1;
    for (int k = 0; k < 8; k++) *w++ = (unsigned char)((uint64_t)n >> (8 * k));
    size_t i = 0;
    while (i < n) { /* a record: its zeros (a run of MIN_ZEROS or more), then the literals up
                     * to the next such run; so only the first record costs more than it saves */
        size_t z = zeros_at(in, i, n);
        if (z < MIN_ZEROS) z = 0;
        size_t j = i + z, l = 0;
        while (j + l < n && l < UINT32_MAX) {
            size_t run = zeros_at(in, j + l, n);
            if (run >= MIN_ZEROS) break;
            l += run ? run : 1;
        }
        if (l > UINT32_MAX) l = UINT32_MAX;
        if ((size_t)(w - b) + 8 + l > n + 16) { /* past 4 GB only: a record of split literals */
            free(b);
            return -1;
        }
        put32(w, z);
        put32(w + 4, l);
        memcpy(w + 8, in + j, l);
        w += 8 + l;
        i = j + l;
    }
    *out = b;
    *out_n = (size_t)(w - b);
    return 0;
}

int zeros_unpack(const unsigned char *in, size_t n, size_t max, unsigned char **out, size_t *out_n)
{
    if (n < 8) return -1;
    uint64_t total = get(in, 8);
    if (total > max) return -1;
    unsigned char *b = malloc(total ? (size_t)total : 1);
    if (!b) return -1;
    size_t r = 8, w = 0;
    while (r < n) {
        if (n - r < 8) break;
        uint64_t z = get(in + r, 4), l = get(in + r + 4, 4);
        r += 8;
        if (z > total - w || l > total - w - z || l > n - r) break;
        memset(b + w, 0, (size_t)z);
        memcpy(b + w + z, in + r, (size_t)l);
        w += (size_t)(z + l);
        r += (size_t)l;
    }
    if (r != n || w != total) {
        free(b);
        return -1;
    }
    *out = b;
    *out_n = w;
    return 0;
}
