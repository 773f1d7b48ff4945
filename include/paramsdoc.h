/* paramsdoc.h: the parameter-file reference, written from the reader's own tables.
 *
 * `taga params-reference` prints it as Markdown; `make params-doc` writes it to
 * params/REFERENCE.md and `make lint` checks that the checked-in file is this output.
 */
#ifndef TAGA_PARAMSDOC_H
#define TAGA_PARAMSDOC_H

#include <stdio.h>

#include "pbind.h"

/* The table of the top-level blocks of a parameter file (c/params.c), read-only. */
const pb_field *params_table(void);

/* Write the reference to out: every key of every block with its kind, allowed values, range,
 * and unit (where the table holds one). 0, or -1 when out failed. The robustness groups are
 * not the tables': they are data, params/groups.yaml (groups.h). */
int paramsdoc_write(FILE *out);

#endif
