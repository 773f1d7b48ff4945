/* sources.h: every value in a parameter file carries its source (sources.c). */
#ifndef TAGA_SOURCES_H
#define TAGA_SOURCES_H

#include <stdio.h>

/* The kinds a source must start with. */
extern const char *const TG_SOURCE_KINDS[];

/* Report every value of the file without a source, or whose source is not of a known kind.
 * Returns the number of problems (-1 if the file cannot be read). */
int sources_check_file(const char *path, FILE *report);
/* The sources that --set values gave (in the resolved tree `root`), checked as in a file:
 * the count of problems, reported to `report`. */
struct ynode;
int sources_check_sets(const struct ynode *root, FILE *report);

#endif
