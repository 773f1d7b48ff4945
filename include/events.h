/* events.h: the run's event history, events.csv (events.c). */
#ifndef TAGA_EVENTS_H
#define TAGA_EVENTS_H

#include "grow.h" /* tg_grow, by which the run state's arrays grow */
#include "run.h"

/* Add an event at s->t: its kind (at most sizeof tg_event.kind - 1 = 15 characters) and its
 * text from fmt (at most sizeof tg_event.detail - 1 = 191 characters). Returns 0, or -1 with
 * s->failure set when out of memory or when the kind or the text is longer than that: the
 * event is not added, and the run ends (the caller stops at s->failure, taga exits 1). A text
 * is never cut short. */
int sim_event(tg_sim *s, const char *kind, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#endif
