/* outcome.h: events, the fall rule and the tracking the measures need (outcome.c). */
#ifndef TAGA_OUTCOME_H
#define TAGA_OUTCOME_H

#include "run.h"

/* Called after every physics step. Returns 1 when the run must stop. */
int outcome_track(tg_sim *s);
/* Close the open stride at the end of the run. */
void outcome_finish(tg_sim *s);

#endif
