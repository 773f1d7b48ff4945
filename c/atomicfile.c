/* atomicfile.c: write a whole file or nothing (include/atomicfile.h). */
#include "atomicfile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* fsync the folder that holds path, so that a rename into it survives a crash */
static int sync_folder(const char *path)
{
    char dir[4200];
    const char *slash = strrchr(path, '/');
    if (!slash) snprintf(dir, sizeof dir, ".");
    else snprintf(dir, sizeof dir, "%.*s", slash == path ? 1 : (int)(slash - path), path);
    int fd = open(dir, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    int rc = fsync(fd), e = errno;
    close(fd);
    errno = e;
    return rc;
}

int atomic_write(const char *path, const void *buf, size_t n, yt_error *err)
{
    char part[4200];
    if (snprintf(part, sizeof part, "%s.part", path) >= (int)sizeof part) {
        yt_fail(err, "cannot write %s: %s", path, strerror(ENAMETOOLONG));
        return -1;
    }
    int fd = open(part, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) {
        yt_fail(err, "cannot write %s: %s", part, strerror(errno));
        return -1;
    }
    const unsigned char *p = buf;
    size_t off = 0;
    int e = 0;
    while (off < n && !e) {
        ssize_t w = write(fd, p + off, n - off);
        if (w < 0 && errno == EINTR) continue;
        if (w < 0) e = errno;
        else if (w == 0) e = ENOSPC;
        else off += (size_t)w;
    }
    if (!e && fsync(fd)) e = errno;
    if (close(fd) && !e) e = errno;
    int ok = !e;
    if (!ok) {
        yt_fail(err, "cannot write %s: %s", part, strerror(e));
        unlink(part);
        return -1;
    }
    if (rename(part, path)) {
        yt_fail(err, "cannot write %s: %s", path, strerror(errno));
        unlink(part);
        return -1;
    }
    if (sync_folder(path)) {
        yt_fail(err, "cannot write %s: syncing its folder: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}
