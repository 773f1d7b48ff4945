/* events.c: the run's event history (events.csv) and the growable arrays of the run state. */
#include "events.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void *tg_grow(void *a, size_t *cap, size_t n, size_t size)
{
    if (n < *cap) return a;
    size_t c = *cap ? 2 * *cap : 64;
    void *b = realloc(a, c * size);
    if (!b) return NULL;
    *cap = c;
    return b;
}

int sim_event(tg_sim *s, const char *kind, const char *fmt, ...)
{
    tg_event *ev = tg_grow(s->ev, &s->capev, s->nev, sizeof *s->ev);
    if (!ev) {
        s->failure = "out of memory (events)";
        return -1;
    }
    s->ev = ev;
    tg_event *e = &s->ev[s->nev++];
    e->t = s->t;
    snprintf(e->kind, sizeof e->kind, "%s", kind);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->detail, sizeof e->detail, fmt, ap);
    va_end(ap);
    return 0;
}
