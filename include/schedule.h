/* schedule.h: changes during a run (schedule.c). */
#ifndef TAGA_SCHEDULE_H
#define TAGA_SCHEDULE_H

#include "run.h"
#include "ytree.h"

int schedule_init(tg_sim *s, yt_error *err);
void schedule_apply(tg_sim *s);  /* parameter changes, before sensing */
void schedule_forces(tg_sim *s); /* scheduled external forces */
void schedule_free(tg_sim *s);
/* When change i fired (s), or -1 if it has not. */
double schedule_fired(const tg_sim *s, int i);
/* The value change i acts on now (its first number, the body's mass, or 1/0 for a force). */
double schedule_value(const tg_sim *s, int i);

/* 1 when a change that has not fired yet fires at this step (before it runs). */
int schedule_would_fire(const tg_sim *s);
int schedule_fired_flag(const tg_sim *s, int i);
/* The furthest root x seen while a change waited for a place: 1 and *x, or 0 if none did. */
int schedule_x_max(const tg_sim *s, double *x);
/* Copy every number the first nsched changes may change (their targets, by their place in
 * tg_params) from `from` into `to`; -1 when one of them is not finite (snapshot.c). */
int schedule_copy_numbers(const tg_sim *s, tg_params *to, const tg_params *from, int nsched);
/* Every scheduled set and scale checked before the run by the reader's own rules: its end
 * values, in the files' tree at their paths, bound again (schedule.c). 0, or -1 with err naming
 * the change's file and line, the change and what the reader says of the value. */
int schedule_check_values(const ynode *root, const tg_params *p, const tg_registry *reg, yt_error *err);
/* Save or load the schedule's position (snapshot.c); nsched_saved changes in the state (the
 * first of this run's: a run that goes on from a state may add changes after them). */
#include "snapio.h"
int schedule_io(tg_sim *s, snap_io *io, int nsched_saved);
#endif
