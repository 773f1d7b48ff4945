/* grow.h: growable arrays (grow.c), free of ODE and of every block of the model.
 *
 * An array is a pointer, a count and a capacity, both counted in elements; its owner keeps all
 * three. Growing doubles the capacity (starting from a first capacity when it is 0) until it
 * holds what is asked, so that appending n elements one by one copies O(n) of them. The
 * helpers keep no state of their own: the run state, the CVODE input log, the state buffer of
 * a snapshot and the parameter tree all grow through them.
 */
#ifndef TAGA_GROW_H
#define TAGA_GROW_H

#include <stddef.h>

/* Room for `need` elements of `size` bytes (size > 0) in the array a of capacity *cap: a itself
 * when *cap >= need; otherwise a reallocated to a capacity of `first` (when *cap is 0) or *cap,
 * doubled as often as it takes to reach need, and *cap set to it. Returns the pointer to use
 * from then on, or NULL when out of memory or when the size in bytes would not fit a size_t:
 * then a and *cap are left as they were (a is still the caller's to free). need >= 1 (need 0
 * returns a as it is, NULL for an array never allocated). */
void *grow_to(void *a, size_t *cap, size_t need, size_t size, size_t first);

/* Room for one element more than the n (n <= *cap) that a holds: grow_to(a, cap, n + 1, size,
 * 64). The arrays of the run state (events, touchdowns, strides, state changes) grow by it. */
void *tg_grow(void *a, size_t *cap, size_t n, size_t size);

#endif
