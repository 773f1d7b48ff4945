/* outdir.c: a run's folder, locked and replaced whole (see include/outdir.h). */
#define _GNU_SOURCE /* renameat2 */
#include "outdir.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomicfile.h"

static int owned(const tg_outdir *d, const char *name)
{
    for (int i = 0; i < d->nnames; i++) {
        size_t l = strlen(d->names[i]);
        if (!strncmp(name, d->names[i], l) && (!name[l] || !strcmp(name + l, ".part"))) return 1;
    }
    return 0;
}

static int mkdir_p(const char *dir)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = 0;
        if (mkdir(buf, 0777) && errno != EEXIST) return -1;
        *p = '/';
    }
    if (mkdir(buf, 0777) && errno != EEXIST) return -1;
    return 0;
}

/* Move every entry of `from` that is not a run's file into `to`; -1 on the first failure. */
static int carry_others(const tg_outdir *d, const char *from, const char *to)
{
    DIR *dh = opendir(from);
    if (!dh) return errno == ENOENT ? 0 : -1;
    struct dirent *e;
    int rc = 0;
    char a[8700], b[8700];
    while ((e = readdir(dh))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") || owned(d, e->d_name)) continue;
        snprintf(a, sizeof a, "%s/%s", from, e->d_name);
        snprintf(b, sizeof b, "%s/%s", to, e->d_name);
        if (rename(a, b)) { rc = -1; break; }
    }
    closedir(dh);
    return rc;
}

/* Remove a folder holding only a run's files: 0, or -1 when something else is in it. */
static int remove_run_folder(const tg_outdir *d, const char *dir)
{
    DIR *dh = opendir(dir);
    if (!dh) return errno == ENOENT ? 0 : -1;
    struct dirent *e;
    char a[8700];
    while ((e = readdir(dh))) {
        if (!owned(d, e->d_name)) continue;
        snprintf(a, sizeof a, "%s/%s", dir, e->d_name);
        unlink(a);
    }
    closedir(dh);
    return rmdir(dir) && errno != ENOENT ? -1 : 0;
}

/* DIR must be a folder of a run: no folders in it, few other files. */
static int check_final(const tg_outdir *d, yt_error *err)
{
    struct stat st;
    if (lstat(d->final, &st)) {
        if (errno == ENOENT) return 0;
        yt_fail(err, "--out %s: %s", d->final, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        yt_fail(err, "--out %s: exists and is not a folder", d->final);
        return -1;
    }
    /* the earlier run's folder is replaced whole and its files removed, which a folder that is
     * not writable forbids: the exchange alone would succeed and leave it behind as the
     * temporary folder, blocking every later run */
    if (access(d->final, W_OK | X_OK)) {
        yt_fail(err, "--out %s: the folder of an earlier run is not writable (%s); a run replaces its folder whole: "
                "make it writable (chmod u+w) or choose another --out", d->final, strerror(errno));
        return -1;
    }
    DIR *dh = opendir(d->final);
    if (!dh) {
        yt_fail(err, "--out %s: cannot read the folder: %s", d->final, strerror(errno));
        return -1;
    }
    struct dirent *e;
    int others = 0, rc = 0;
    char a[8700];
    while ((e = readdir(dh))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") || owned(d, e->d_name)) continue;
        snprintf(a, sizeof a, "%s/%s", d->final, e->d_name);
        if (!lstat(a, &st) && S_ISDIR(st.st_mode)) {
            yt_fail(err, "--out %s: holds the folder %s; a run's folder holds its results and is replaced whole: "
                    "choose another --out", d->final, e->d_name);
            rc = -1;
            break;
        }
        if (++others > OUTDIR_MAX_OTHER) {
            yt_fail(err, "--out %s: holds more than %d files a run does not write; a run's folder holds its results "
                    "and is replaced whole: choose another --out", d->final, OUTDIR_MAX_OTHER);
            rc = -1;
            break;
        }
    }
    closedir(dh);
    return rc;
}

static int take_lock(tg_outdir *d, yt_error *err)
{
    for (int attempt = 0; attempt < 10; attempt++) {
        int fd = open(d->lock, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0) {
            yt_fail(err, "--out %s: cannot create the lock file %s: %s", d->final, d->lock, strerror(errno));
            return -1;
        }
        if (flock(fd, LOCK_EX | LOCK_NB)) {
            int e = errno;
            char pid[32] = "";
            ssize_t n = read(fd, pid, sizeof pid - 1);
            pid[n > 0 ? n : 0] = 0;
            pid[strcspn(pid, "\n")] = 0;
            close(fd);
            if (e == EWOULDBLOCK)
                yt_fail(err, "--out %s: another taga run%s%s%s is writing into this folder (it holds %s); wait for it "
                        "to end or choose another --out", d->final, pid[0] ? " (pid " : "", pid, pid[0] ? ")" : "",
                        d->lock);
            else yt_fail(err, "--out %s: cannot lock %s: %s", d->final, d->lock, strerror(e));
            return -1;
        }
        /* the lock file may have been removed by the run that held it: lock the file in place */
        struct stat a, b;
        if (fstat(fd, &a) == 0 && stat(d->lock, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
            char pid[32];
            int n = snprintf(pid, sizeof pid, "%ld\n", (long)getpid());
            if (ftruncate(fd, 0) == 0 && write(fd, pid, (size_t)n) != n) { /* only informative */ }
            d->lock_fd = fd;
            return 0;
        }
        close(fd);
    }
    yt_fail(err, "--out %s: cannot lock %s (it keeps being replaced)", d->final, d->lock);
    return -1;
}

int outdir_begin(tg_outdir *d, const char *dir, const char *const *names, int nnames, int sync, yt_error *err)
{
    memset(d, 0, sizeof *d);
    d->lock_fd = -1;
    d->sync = sync;
    d->names = names;
    d->nnames = nnames;
    size_t len = strlen(dir);
    while (len > 1 && dir[len - 1] == '/') len--;
    if (len == 0 || len > OUTDIR_MAX_PATH) {
        yt_fail(err, "--out '%s': not a usable folder name", dir);
        return -1;
    }
    snprintf(d->final, sizeof d->final, "%.*s", (int)len, dir);
    const char *slash = strrchr(d->final, '/');
    const char *base = slash ? slash + 1 : d->final;
    if (!*base || !strcmp(base, ".") || !strcmp(base, "..")) {
        yt_fail(err, "--out %s: name the run's own folder (it is replaced whole), not . or .. or /", dir);
        return -1;
    }
    char parent[OUTDIR_MAX_PATH + 1];
    if (slash == d->final) snprintf(parent, sizeof parent, "/");
    else if (slash) snprintf(parent, sizeof parent, "%.*s", (int)(slash - d->final), d->final);
    else snprintf(parent, sizeof parent, ".");
    snprintf(d->tmp, sizeof d->tmp, "%.2000s/.%.2000s.taga-tmp", parent, base);
    snprintf(d->lock, sizeof d->lock, "%.2000s/.%.2000s.lock", parent, base);
    if (mkdir_p(parent)) {
        yt_fail(err, "--out %s: cannot create the folder %s: %s", dir, parent, strerror(errno));
        return -1;
    }
    if (take_lock(d, err)) return -1;
    if (check_final(d, err)) { outdir_end(d); return -1; }
    /* what a killed run left: its files go, anything carried over goes back */
    struct stat st;
    if (lstat(d->tmp, &st) == 0) {
        if (S_ISDIR(st.st_mode) && carry_others(d, d->tmp, d->final) && errno == ENOENT) {
            mkdir(d->final, 0777);
            carry_others(d, d->tmp, d->final);
        }
        /* one that is not writable (an earlier version left a read-only run's folder there) */
        int gone = S_ISDIR(st.st_mode) && (!remove_run_folder(d, d->tmp) ||
                                           (!chmod(d->tmp, (st.st_mode & 07777) | S_IRWXU) &&
                                            !remove_run_folder(d, d->tmp)));
        if (!gone) {
            yt_fail(err, "--out %s: cannot clear the temporary folder %s left by an earlier run; remove it", dir, d->tmp);
            outdir_end(d);
            return -1;
        }
    }
    if (mkdir(d->tmp, 0777)) {
        yt_fail(err, "--out %s: cannot create %s: %s", dir, d->tmp, strerror(errno));
        outdir_end(d);
        return -1;
    }
    return 0;
}

int outdir_commit(tg_outdir *d, yt_error *err)
{
    if (d->sync && atomic_sync_path(d->tmp)) {
        yt_fail(err, "cannot sync %s: %s", d->tmp, strerror(errno));
        return -1;
    }
    struct stat st;
    if (lstat(d->final, &st) == 0) {
        /* the files a run does not write stay with the folder */
        if (carry_others(d, d->final, d->tmp)) {
            int e = errno;
            carry_others(d, d->tmp, d->final);
            yt_fail(err, "cannot move the other files of %s into the new run's folder: %s", d->final, strerror(e));
            return -1;
        }
        if (renameat2(AT_FDCWD, d->tmp, AT_FDCWD, d->final, RENAME_EXCHANGE) == 0) {
            remove_run_folder(d, d->tmp); /* now the previous run's folder */
        } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
            /* a file system without atomic exchange: two renames */
            char old[8700];
            snprintf(old, sizeof old, "%.4090s.old", d->tmp);
            if (rename(d->final, old) || rename(d->tmp, d->final)) {
                int e = errno;
                rename(old, d->final);
                carry_others(d, d->tmp, d->final);
                yt_fail(err, "cannot move %s into place of %s: %s", d->tmp, d->final, strerror(e));
                return -1;
            }
            remove_run_folder(d, old);
        } else {
            int e = errno;
            carry_others(d, d->tmp, d->final);
            yt_fail(err, "cannot move %s into place of %s: %s", d->tmp, d->final, strerror(e));
            return -1;
        }
    } else if (rename(d->tmp, d->final)) {
        yt_fail(err, "cannot move %s into place of %s: %s", d->tmp, d->final, strerror(errno));
        return -1;
    }
    if (d->sync && atomic_sync_parent(d->final)) { /* the folder of DIR and of the temporary folder */
        yt_fail(err, "cannot sync the folder of %s: %s", d->final, strerror(errno));
        return -1;
    }
    return 0;
}

void outdir_end(tg_outdir *d)
{
    if (d->tmp[0]) remove_run_folder(d, d->tmp);
    if (d->lock_fd >= 0) {
        unlink(d->lock); /* while still holding it: a waiting run then locks a file in place */
        close(d->lock_fd);
        d->lock_fd = -1;
    }
}
