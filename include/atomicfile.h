/* atomicfile.h: write a whole file or nothing (atomicfile.c). */
#ifndef TAGA_ATOMICFILE_H
#define TAGA_ATOMICFILE_H

#include <stddef.h>

#include "ytree.h"

/* Write n bytes of buf to PATH.part, sync it, rename it to path and sync the folder, so that
 * path holds either its old content or all of buf, also after a crash. Returns 0, or -1 with
 * err ("cannot write FILE: reason"; the .part file is removed). */
int atomic_write(const char *path, const void *buf, size_t n, yt_error *err);

#endif
