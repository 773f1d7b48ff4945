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
