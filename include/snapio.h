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

/* A state's bytes are mostly zeros (fixed-size parameter tables): the file holds them as
 * runs. zeros_pack: n bytes as records (zeros, literals: two 32-bit counts, then the literal
 * bytes), after the whole length (64 bits); a run of fewer than 8 zeros stays literal. A new
 * buffer (*out, *out_n; caller frees), or -1 when out of memory. zeros_unpack: the bytes back,
 * at most `max` of them; -1 when the input is not such records (cut short, counts past its end
 * or past max, or lengths that do not add up) or memory runs out. */
int zeros_pack(const unsigned char *in, size_t n, unsigned char **out, size_t *out_n);
int zeros_unpack(const unsigned char *in, size_t n, size_t max, unsigned char **out, size_t *out_n);

#endif
