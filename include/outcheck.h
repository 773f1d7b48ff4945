/* outcheck: a command's outputs checked before it starts (outcheck.c).
 *
 * Every file taga writes is written aside (atomicfile.h) and renamed over its path, so whatever
 * is at the path is replaced. Before a command simulates anything it checks each output: an
 * empty path, a path ending in '/', a folder, a device, a FIFO, a socket and every symbolic link
 * (a rename replaces the link, not the file it names) are refused, and so is a named output
 * whose folder does not exist; an output that is one of the command's inputs (a parameter file,
 * each file of the extends chain, the loaded state) or another of its outputs is refused too.
 * Two paths are the same file when both exist with the same device and inode, or, when one does
 * not exist yet, when their resolved paths (realpath of the folder, then the name) are equal.
 */
#ifndef TAGA_OUTCHECK_H
#define TAGA_OUTCHECK_H

#include "ytree.h"

/* oc_output.flags */
#define OC_NAMED 1    /* named on the command line (--dump, --save-state): its folder must exist */
#define OC_IN_DIR 2   /* a file in the command's --out folder, which the command makes or replaces */

typedef struct {
    const char *path;
    const char *what; /* the option that names it, for messages: "--dump", "--out" */
    int flags;
} oc_output;

typedef struct {
    const char *path;
    const char *what; /* "the parameter file", "the state it loads (--load-state)" */
} oc_input;

/* 0, or -1 with err: "WHAT PATH: why" (bad input: the command exits 2 and writes nothing). */
int outcheck(const oc_output *out, int nout, const oc_input *in, int nin, yt_error *err);

#endif
