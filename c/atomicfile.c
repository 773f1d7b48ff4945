/* atomicfile.c: write a whole file or nothing (include/atomicfile.h). */
#include "atomicfile.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int atomic_sync_path(const char *path)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    int rc = fsync(fd), e = errno;
    close(fd);
    errno = e;
    return rc;
}

int atomic_sync_parent(const char *path)
{
    char dir[ATOMIC_PATH_MAX];
    const char *slash = strrchr(path, '/');
    if (!slash) snprintf(dir, sizeof dir, ".");
    else snprintf(dir, sizeof dir, "%.*s", slash == path ? 1 : (int)(slash - path), path);
    return atomic_sync_path(dir);
}

int atomic_rename(const char *from, const char *to, yt_error *err)
{
    struct stat st;
    if (!lstat(to, &st) && !S_ISREG(st.st_mode)) { /* checked before the run; changed since */
        yt_fail(err, "cannot write %s: it is no longer a regular file (a folder, a link, a FIFO, a device or a "
                "socket: left as it is)", to);
        return -1;
    }
    if (rename(from, to)) {
        yt_fail(err, "cannot write %s: %s", to, strerror(errno));
        return -1;
    }
    return 0;
}

int atomic_open(atomic_file *a, const char *path, int sync, yt_error *err)
{
    a->f = NULL;
    a->sync = sync;
    if (snprintf(a->path, sizeof a->path, "%s", path) >= (int)sizeof a->path ||
        snprintf(a->part, sizeof a->part, "%s.part", path) >= (int)sizeof a->part) {
        yt_fail(err, "cannot write %s: %s", path, strerror(ENAMETOOLONG));
        a->path[0] = a->part[0] = 0;
        return -1;
    }
    /* a new file, never through what is at PATH.part: a regular file there is what a killed
     * run left (or a run writing the same output at the same time, whose rename then fails);
     * anything else (a link, a FIFO, a device) is refused */
    int fd = -1;
    for (int attempt = 0; fd < 0 && attempt < 2; attempt++) {
        fd = open(a->part, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        struct stat st;
        if (fd < 0 && errno == EEXIST && !attempt && !lstat(a->part, &st) && S_ISREG(st.st_mode)) unlink(a->part);
        else if (fd < 0) break;
    }
    if (fd < 0) {
        yt_fail(err, "cannot write %s: %s", a->part,
                errno == EEXIST ? "it exists and is not a regular file (remove it)" : strerror(errno));
        a->part[0] = 0; /* not ours: atomic_abort leaves it */
        return -1;
    }
    a->f = fdopen(fd, "w");
    if (!a->f) {
        int e = errno;
        close(fd);
        unlink(a->part);
        yt_fail(err, "cannot write %s: %s", a->part, strerror(e));
        return -1;
    }
    return 0;
}

/* After a failure: the .part file goes, err says why (e, an errno). */
static int failed(atomic_file *a, int e, yt_error *err)
{
    yt_fail(err, "cannot write %s: %s", a->part, strerror(e));
    unlink(a->part);
    return -1;
}

int atomic_commit(atomic_file *a, yt_error *err)
{
    FILE *f = a->f;
    a->f = NULL;
    if (!f) return failed(a, EBADF, err);
    int e = 0;
    errno = 0;
    if (fflush(f) || ferror(f)) e = errno ? errno : EIO;
    if (!e && a->sync && fsync(fileno(f))) e = errno;
    if (fclose(f) && !e) e = errno;
    if (e) return failed(a, e, err);
    if (atomic_rename(a->part, a->path, err)) {
        unlink(a->part);
        return -1;
    }
    if (a->sync && atomic_sync_parent(a->path)) {
        yt_fail(err, "cannot write %s: syncing its folder: %s", a->path, strerror(errno));
        return -1;
    }
    return 0;
}

void atomic_abort(atomic_file *a)
{
    if (!a->f) return;
    fclose(a->f);
    a->f = NULL;
    unlink(a->part);
}

int atomic_write(const char *path, const void *buf, size_t n, int sync, yt_error *err)
{
    atomic_file a;
    if (atomic_open(&a, path, sync, err)) return -1;
    errno = 0;
    if (n && fwrite(buf, 1, n, a.f) != n) {
        int e = errno ? errno : EIO;
        atomic_abort(&a);
        yt_fail(err, "cannot write %s: %s", a.part, strerror(e));
        return -1;
    }
    return atomic_commit(&a, err);
}
