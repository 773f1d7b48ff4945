/* events.h: the run's event history, events.csv (events.c). */
#ifndef TAGA_EVENTS_H
#define TAGA_EVENTS_H

#include "run.h"

/* Add an event at s->t. Returns 0, or -1 when out of memory (the event is lost, and so is the
 * run: the caller ends it). */
int sim_event(tg_sim *s, const char *kind, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* Grow a (pointer, capacity) array to hold n + 1 elements: the new pointer, or NULL. */
void *tg_grow(void *a, size_t *cap, size_t n, size_t size);

#endif
