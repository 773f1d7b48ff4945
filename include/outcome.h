/* outcome.h: events, the fall rule and the tracking the measures need (outcome.c). */
#ifndef TAGA_OUTCOME_H
#define TAGA_OUTCOME_H

#include "run.h"

/* Called after every physics step. Returns 1 when the run must stop: the walker's doing (an
 * explosion, stop_after_fall after a fall) or outcome.stop_when_converged's rule, which is then
 * s->stop_reason. */
int outcome_track(tg_sim *s);
/* The stop rule (outcome.stop_when_converged) at the end of the last step, under the run's
 * parameters: STOP_CONVERGED (a stride closed on this step and the gait converged with it),
 * STOP_HORIZON (the horizon rule's horizon has passed) or STOP_NONE. It changes nothing, so a
 * state saved where it stopped a run can continue a run with another rule (snapshot.c). */
int outcome_stop_rule(const tg_sim *s);
/* At the end of the run: close the open stride, and record the stop rule's "stop" event (the
 * event comes after the state is saved, for the same reason). */
void outcome_finish(tg_sim *s);

#endif
