/* summary.h: summary.json of a run (summary.c). */
#ifndef TAGA_SUMMARY_H
#define TAGA_SUMMARY_H

#include <jansson.h>

#include "run.h"

/* The summary as JSON (without the wall-clock and file fields, which main adds); NULL when out
 * of memory. */
json_t *summary_json(const tg_sim *s);

#endif
