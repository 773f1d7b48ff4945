/* snapio.c: the one list of fields for saving and loading a state (see include/snapio.h). */
#include "snapio.h"

#include <stdlib.h>
#include <string.h>

void snap_bytes(snap_io *io, void *ptr, size_t n)
{
    if (io->failed) return;
    if (io->loading) {
        if (io->pos + n > io->len) { io->failed = 1; return; }
        memcpy(ptr, io->buf + io->pos, n);
        io->pos += n;
        return;
    }
    if (io->len + n > io->cap) {
        size_t cap = io->cap ? io->cap : 1 << 16;
        while (cap < io->len + n) cap *= 2;
        unsigned char *b = realloc(io->buf, cap);
        if (!b) { io->failed = 1; return; }
        io->buf = b;
        io->cap = cap;
    }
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
        if (count) {
            *ptr = malloc(count * size);
            if (!*ptr) { io->failed = 1; return; }
            *cap = count;
        }
        *n = count;
    }
    if (count) snap_bytes(io, *ptr, count * size);
}
