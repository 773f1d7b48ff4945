/* dump.h: `taga run --dump FILE`, the blocks of Taga's diagram as the simulator computed them
 * (dump.c): a CSV for checking the equations from outside (tests/test_published_equations.py).
 *
 * One row before the first step (the blocks evaluated at the initial state, before any ground
 * force is known), one after each of the first DUMP_FIRST_STEPS steps, then one per trace row.
 * In a row after a step: the sensed quantities that step used (segment angles and rates, joint
 * angles and rates, contacts, which foot is in front, the global states, phi and its rate), the
 * neuron states after it (u, v, y = f(u)), and what the step computed: S, Q (from y and the
 * states), the rhythmic muscle torques, and per joint the rhythmic, impedance, passive and
 * total torque. Numbers with 17 significant digits. The file appears whole when the run ends.
 */
#ifndef TAGA_DUMP_H
#define TAGA_DUMP_H

#include <stdio.h>

#include "atomicfile.h"
#include "run.h"
#include "ytree.h"

#define DUMP_FIRST_STEPS 3

typedef struct {
    FILE *f;           /* file.f while open, else NULL */
    atomic_file file;  /* FILE.part until dump_close renames it (atomicfile.h) */
} tg_dump;

/* Open FILE.part (atomic_open; sync: fsync it at the end) and write the header; -1 with err. */
int dump_open(tg_dump *d, const char *path, const tg_params *p, int sync, yt_error *err);
/* One row of the run's present state. */
void dump_row(tg_dump *d, const tg_sim *s);
/* Rename FILE.part to FILE when ok (else remove it); -1 with err when writing failed. */
int dump_close(tg_dump *d, int ok, yt_error *err);

#endif
