/* snapio.h: one list of fields for saving and loading a state (snapshot.c).
 *
 * Every block that keeps state across steps describes it once, as calls of snap_bytes on its
 * fields; the same calls append them to a buffer when saving and copy them back when
 * loading, so the two directions cannot drift apart. */
#ifndef TAGA_SNAPIO_H
#define TAGA_SNAPIO_H

#include <stddef.h>

typedef struct {
    int loading;
    unsigned char *buf;
    size_t len, cap, pos;
    int failed; /* out of memory, or a read past the end */
} snap_io;

void snap_bytes(snap_io *io, void *ptr, size_t n);
#define SNAP(io, field) snap_bytes((io), &(field), sizeof(field))
/* A growable array (pointer, count, capacity): its count, then its elements. */
void snap_array(snap_io *io, void **ptr, size_t *n, size_t *cap, size_t size);

#endif
