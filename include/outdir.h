/* outdir: the folder of one run, locked, written aside and put in place whole (outdir.c).
 *
 * `taga run --out DIR` takes an exclusive lock (flock) on DIR's lock file, a sibling named
 * .DIR.lock (a second run into DIR fails at once), writes into the temporary sibling folder
 * .DIR.taga-tmp, and when every file is complete and synced to disk swaps that folder into
 * place (one rename), so DIR always holds one whole run: the previous complete result stays
 * until the new one is complete. Files in DIR that a run does not write (a log, a figure) are
 * kept. A DIR that holds a folder, or more than OUTDIR_MAX_OTHER other files, is refused: a
 * run's folder holds its results. The files in the temporary folder are written whole by
 * atomicfile.h, which also syncs the folders swapped here.
 */
#ifndef TAGA_OUTDIR_H
#define TAGA_OUTDIR_H

#include "ytree.h"

#define OUTDIR_MAX_OTHER 32
#define OUTDIR_MAX_PATH 2000 /* characters of --out */

typedef struct tg_outdir_s {
    char final[4096]; /* DIR, without trailing slashes */
    char tmp[4096];   /* where the run writes */
    char lock[4096];
    int lock_fd;
    const char *const *names; /* the files a run writes (NAME and NAME.part belong to it) */
    int nnames;
    int sync; /* fsync the folders swapped (outdir_begin's sync) */
} tg_outdir;

/* Lock DIR and make its temporary folder (a stale one of a killed run is cleared); sync: 1 to
 * fsync the folders at outdir_commit (atomicfile.h), 0 not to. */
int outdir_begin(tg_outdir *d, const char *dir, const char *const *names, int nnames, int sync, yt_error *err);
/* Put the temporary folder in place of DIR (the files in it must be complete and synced). */
int outdir_commit(tg_outdir *d, yt_error *err);
/* Remove what is left of the temporary folder and release the lock. */
void outdir_end(tg_outdir *d);

#endif
