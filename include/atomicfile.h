/* atomicfile.h: write a whole file or nothing (atomicfile.c).
 *
 * A file is written as PATH.part, synced to disk (fsync), renamed to PATH and its folder
 * synced, so that PATH holds either its old content or all of the new one, also after a crash
 * or a kill. Without sync (taga run --no-sync, for throwaway runs) the two fsyncs are left out:
 * a kill still leaves the old or the new file whole; a power loss may not. Every file taga writes goes through here: the run's files (output.c), a saved
 * state (snapshot.c), --dump (dump.c), floquet.json; outdir.c syncs the folders it swaps with atomic_sync_path. */
#ifndef TAGA_ATOMICFILE_H
#define TAGA_ATOMICFILE_H

#include <stddef.h>
#include <stdio.h>

#include "ytree.h"

#define ATOMIC_PATH_MAX 4200 /* characters of PATH.part, with its terminating zero */

/* A file being written as a stream. f is where to write, from atomic_open until atomic_commit
 * or atomic_abort (then NULL); part is PATH.part, the file on disk until then. */
typedef struct {
    FILE *f;
    int sync; /* fsync the file and its folder (atomic_open's sync) */
    char path[ATOMIC_PATH_MAX];
    char part[ATOMIC_PATH_MAX];
} atomic_file;

/* Create PATH.part for writing, a new file (O_EXCL, O_NOFOLLOW: a regular file left there by a
 * killed run is removed first; a link, FIFO or device there is refused): 0, or -1 with err
 * ("cannot write PATH.part: reason"). sync: 1 to fsync at atomic_commit, 0 not to. */
int atomic_open(atomic_file *a, const char *path, int sync, yt_error *err);
/* Flush, sync (if asked) and close the stream, then rename PATH.part to PATH and sync the folder: 0, or
 * -1 with err when any of that, or an earlier write to f, failed (the .part file is removed). */
int atomic_commit(atomic_file *a, yt_error *err);
/* Close the stream, if it is open, and remove PATH.part. */
void atomic_abort(atomic_file *a);

/* The whole of a buffer: n bytes of buf as PATH, as atomic_open, fwrite and atomic_commit do.
 * Returns 0, or -1 with err ("cannot write FILE: reason"; the .part file is removed). */
int atomic_write(const char *path, const void *buf, size_t n, int sync, yt_error *err);

/* rename(from, to), only over nothing or a regular file (outcheck.h checks every output before
 * a command starts; this is the last look): 0, or -1 with err ("cannot write TO: reason"). */
int atomic_rename(const char *from, const char *to, yt_error *err);

/* fsync a file or a folder by its path: 0, or -1 with errno. */
int atomic_sync_path(const char *path);
/* fsync the folder that holds path (the part before its last '/'; "." when it has none), so
 * that a rename into it survives a crash: 0, or -1 with errno. */
int atomic_sync_parent(const char *path);

#endif
