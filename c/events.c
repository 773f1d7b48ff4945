/* events.c: the run's event history (events.csv; see include/events.h). */
#include "events.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int sim_event(tg_sim *s, const char *kind, const char *fmt, ...)
{
    tg_event e;
    memset(&e, 0, sizeof e); /* a saved state holds the whole record */
    e.t = s->t;
    int nk = snprintf(e.kind, sizeof e.kind, "%s", kind);
    va_list ap;
    va_start(ap, fmt);
    int nd = vsnprintf(e.detail, sizeof e.detail, fmt, ap);
    va_end(ap);
    if (nk < 0 || (size_t)nk >= sizeof e.kind || nd < 0 || (size_t)nd >= sizeof e.detail) {
        s->failure = "an event's kind or text is longer than events.csv keeps (15 and 191 characters)";
        return -1;
    }
    tg_event *ev = tg_grow(s->ev, &s->capev, s->nev, sizeof *s->ev);
    if (!ev) {
        s->failure = "out of memory (events)";
        return -1;
    }
    s->ev = ev;
    s->ev[s->nev++] = e;
    return 0;
}
